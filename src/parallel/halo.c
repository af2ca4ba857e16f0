/* Ghost exchange: copies of owned particles within the ghost radius of each neighbour's box, sent point to point.
   Messages are tagged by direction, so they pair up even if one rank is a neighbour in several directions. */
#include <string.h>
#include "sph_parallel.h"

PetscErrorCode HaloCreate(MPI_Comm comm, PetscReal radius, PetscInt fields, Halo *halo)
{
  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(halo, sizeof(*halo)));
  PetscCallMPI(MPI_Comm_dup(comm, &halo->comm));
  halo->radius = radius;
  halo->fields = fields;
  for (PetscInt k = 0; k < SPHParticleNumFields; k++) {
    const ParticleField *f = &SPHParticleFields[k];
    if (!(f->flags & halo->fields)) continue;
    halo->field[halo->nfield++] = k;
    halo->recoff[k]             = halo->recsize;
    halo->recsize += ParticleFieldSize(f);
    if (!(f->flags & SPH_FIELD_STATE)) continue;
    PetscCheck(f->type == PETSC_REAL, comm, PETSC_ERR_PLIB,
               "Field %s changes every step but is not real: a refresh sends reals", f->name);
    halo->sfield[halo->nsfield++] = k;
    halo->nstate += f->bs;
  }
  halo->recsize = (halo->recsize + 7) / 8 * 8; /* records stay 8-byte aligned */
  PetscCheck(halo->nstate * sizeof(PetscReal) <= halo->recsize, comm, PETSC_ERR_PLIB,
             "A refresh record must fit the buffers of the records");
  PetscFunctionReturn(0);
}

PetscErrorCode HaloDestroy(Halo *halo)
{
  PetscFunctionBeginUser;
  PetscCall(PetscFree(halo->sbuf));
  PetscCall(PetscFree(halo->sidx));
  PetscCall(PetscFree(halo->svals));
  PetscCall(PetscFree(halo->rvals));
  PetscCall(PetscFree(halo->rbuf));
  for (PetscInt k = 0; k < SPHParticleNumFields; k++)
    PetscCall(PetscFree(*ParticleFieldSlot(&halo->ghost, &SPHParticleFields[k])));
  if (halo->comm != MPI_COMM_NULL) PetscCallMPI(MPI_Comm_free(&halo->comm));
  PetscFunctionReturn(0);
}

static inline PetscBool WithinBox(const PetscReal b[4], PetscReal x, PetscReal y, PetscReal r2)
{
  const PetscReal ex = x < b[0] ? b[0] - x : (x > b[1] ? x - b[1] : 0.0);
  const PetscReal ey = y < b[2] ? b[2] - y : (y > b[3] ? y - b[3] : 0.0);
  return ex * ex + ey * ey < r2 ? PETSC_TRUE : PETSC_FALSE;
}

/* Grows a buffer only when it is too small, so the step loop does not allocate once sizes have settled. */
static PetscErrorCode Reserve(char **buf, PetscInt *cap, PetscInt need, size_t recsize)
{
  PetscFunctionBeginUser;
  if (need <= *cap) PetscFunctionReturn(0);
  PetscCall(PetscFree(*buf));
  *cap = ParticleCapacity(*cap, need);
  PetscCall(PetscMalloc((size_t)*cap * recsize, buf));
  PetscFunctionReturn(0);
}

/* Copies particle p of every ghost field of P into a record, or back (unpack). */
static inline void PackRecord(const Halo *halo, const ParticleView *P, PetscInt p, char *rec)
{
  for (PetscInt i = 0; i < halo->nfield; i++) {
    const PetscInt       k  = halo->field[i];
    const ParticleField *f  = &SPHParticleFields[k];
    const size_t         sz = ParticleFieldSize(f);
    memcpy(rec + halo->recoff[k], (const char *)ParticleFieldArray(P, f) + (size_t)p * sz, sz);
  }
}

static inline void UnpackRecord(const Halo *halo, const char *rec, ParticleView *P, PetscInt p)
{
  for (PetscInt i = 0; i < halo->nfield; i++) {
    const PetscInt       k  = halo->field[i];
    const ParticleField *f  = &SPHParticleFields[k];
    const size_t         sz = ParticleFieldSize(f);
    memcpy((char *)ParticleFieldArray(P, f) + (size_t)p * sz, rec + halo->recoff[k], sz);
  }
}

/* A refresh's records: the state fields of the particles idx[0..n) of P, one field at a time (a loop the compiler
   unrolls on bs, instead of a copy per field and particle), nstate reals per record. */
static void PackState(const Halo *halo, const ParticleView *P, PetscInt n, const PetscInt *idx, PetscReal *buf)
{
  PetscInt off = 0;
  for (PetscInt i = 0; i < halo->nsfield; i++) {
    const ParticleField *f  = &SPHParticleFields[halo->sfield[i]];
    const PetscReal     *a  = (const PetscReal *)ParticleFieldArray(P, f);
    const PetscInt       ns = halo->nstate;
    if (f->bs == 2)
      for (PetscInt r = 0; r < n; r++) {
        buf[ns * r + off]     = a[2 * idx[r]];
        buf[ns * r + off + 1] = a[2 * idx[r] + 1];
      }
    else
      for (PetscInt r = 0; r < n; r++)
        for (PetscInt b = 0; b < f->bs; b++) buf[ns * r + off + b] = a[f->bs * idx[r] + b];
    off += f->bs;
  }
}

/* The state fields of ghosts [0..n) from their records. */
static void UnpackState(const Halo *halo, const PetscReal *buf, PetscInt n, ParticleView *G)
{
  PetscInt off = 0;
  for (PetscInt i = 0; i < halo->nsfield; i++) {
    const ParticleField *f  = &SPHParticleFields[halo->sfield[i]];
    PetscReal           *a  = (PetscReal *)ParticleFieldArray(G, f);
    const PetscInt       ns = halo->nstate;
    if (f->bs == 2)
      for (PetscInt g = 0; g < n; g++) {
        a[2 * g]     = buf[ns * g + off];
        a[2 * g + 1] = buf[ns * g + off + 1];
      }
    else
      for (PetscInt g = 0; g < n; g++)
        for (PetscInt b = 0; b < f->bs; b++) a[f->bs * g + b] = buf[ns * g + off + b];
    off += f->bs;
  }
}

/* Ghost arrays of the view, grown only when the ghost count grows. */
static PetscErrorCode ReserveGhosts(Halo *halo, PetscInt n)
{
  PetscFunctionBeginUser;
  halo->ghost.comm = halo->comm;
  halo->ghost.n    = n;
  if (n <= halo->cap_ghost) PetscFunctionReturn(0);
  halo->cap_ghost = ParticleCapacity(halo->cap_ghost, n);
  for (PetscInt k = 0; k < SPHParticleNumFields; k++) {
    const ParticleField *f = &SPHParticleFields[k];
    if (!(f->flags & halo->fields)) continue;
    PetscCall(PetscFree(*ParticleFieldSlot(&halo->ghost, f)));
    PetscCall(PetscMalloc((size_t)halo->cap_ghost * ParticleFieldSize(f), ParticleFieldSlot(&halo->ghost, f)));
  }
  PetscFunctionReturn(0);
}

/* Where each direction's sent and received entries start, from the counts of the last HaloExchange. */
static void Offsets(const Halo *halo, PetscInt soff[10], PetscInt roff[10])
{
  soff[0] = roff[0] = 0;
  for (int k = 0; k < 9; k++) {
    soff[k + 1] = soff[k] + halo->nsend[k];
    roff[k + 1] = roff[k] + halo->nrecv[k];
  }
}

/* The packed records to the neighbours (by direction, as counted in nsend/nrecv) and the received ones unpacked
   into the ghost view; tags from base. */
/* The packed records of rec bytes each, sbuf by direction to rbuf by direction (tags base + direction). */
static PetscErrorCode SendRecords(Halo *halo, const Decomp *dec, int base, size_t rec)
{
  PetscInt    soff[10], roff[10];
  MPI_Request req[16];
  int         nreq = 0;

  PetscFunctionBeginUser;
  Offsets(halo, soff, roff);
  for (int k = 0; k < 9; k++) {
    if (k == 4 || dec->nb[k] < 0 || !halo->nrecv[k]) continue;
    PetscCallMPI(MPI_Irecv(halo->rbuf + (size_t)roff[k] * rec, (PetscMPIInt)((size_t)halo->nrecv[k] * rec), MPI_BYTE,
                           dec->nb[k], base + 8 - k, halo->comm, &req[nreq++]));
  }
  for (int k = 0; k < 9; k++) {
    if (k == 4 || dec->nb[k] < 0 || !halo->nsend[k]) continue;
    PetscCallMPI(MPI_Isend(halo->sbuf + (size_t)soff[k] * rec, (PetscMPIInt)((size_t)halo->nsend[k] * rec), MPI_BYTE,
                           dec->nb[k], base + k, halo->comm, &req[nreq++]));
  }
  PetscCallMPI(MPI_Waitall(nreq, req, MPI_STATUSES_IGNORE));
  PetscFunctionReturn(0);
}

PetscErrorCode HaloExchange(Halo *halo, const Decomp *dec, const ParticleView *P)
{
  const PetscInt   n   = P->n;
  const PetscReal *x   = P->x;
  const PetscReal  r2  = halo->radius * halo->radius;
  const PetscReal *own = dec->box[4];
  PetscInt         soff[10], roff[10], total = 0;
  MPI_Request      req[16];
  int              nreq = 0;

  PetscFunctionBeginUser;
  for (int k = 0; k < 9; k++) halo->nsend[k] = halo->nrecv[k] = 0;
  {
    PetscBool alone = PETSC_TRUE; /* one rank: nothing to look at, nothing to send */
    for (int k = 0; k < 9; k++)
      if (k != 4 && dec->nb[k] >= 0) alone = PETSC_FALSE;
    if (alone) {
      halo->nghost = 0;
      PetscFunctionReturn(0);
    }
  }
  /* pass 1: count. Only particles near the rank's own faces can be within the radius of a neighbour's box. */
  for (PetscInt p = 0; p < n; p++) {
    const PetscReal px = x[2 * p], py = x[2 * p + 1];
    if (px > own[0] + halo->radius && px < own[1] - halo->radius && py > own[2] + halo->radius &&
        py < own[3] - halo->radius)
      continue;
    for (int k = 0; k < 9; k++)
      if (k != 4 && dec->nb[k] >= 0 && WithinBox(dec->box[k], px, py, r2)) halo->nsend[k]++;
  }
  soff[0] = 0;
  for (int k = 0; k < 9; k++) soff[k + 1] = soff[k] + halo->nsend[k];
  if (soff[9] > halo->cap_send) {
    PetscCall(PetscFree(halo->sidx));
    PetscCall(Reserve(&halo->sbuf, &halo->cap_send, soff[9], halo->recsize));
    PetscCall(PetscMalloc1(halo->cap_send, &halo->sidx));
  }
  /* pass 2: pack by direction */
  {
    PetscInt fill[9];
    for (int k = 0; k < 9; k++) fill[k] = soff[k];
    for (PetscInt p = 0; p < n; p++) {
      const PetscReal px = x[2 * p], py = x[2 * p + 1];
      if (px > own[0] + halo->radius && px < own[1] - halo->radius && py > own[2] + halo->radius &&
          py < own[3] - halo->radius)
        continue;
      for (int k = 0; k < 9; k++) {
        if (k == 4 || dec->nb[k] < 0 || !WithinBox(dec->box[k], px, py, r2)) continue;
        halo->sidx[fill[k]] = p;
        PackRecord(halo, P, p, halo->sbuf + (size_t)fill[k]++ * halo->recsize);
      }
    }
  }
  /* counts: a message sent in direction k arrives from direction 8-k, so both sides use tag k */
  for (int k = 0; k < 9; k++) {
    halo->nrecv[k] = 0;
    if (k == 4 || dec->nb[k] < 0) continue;
    PetscCallMPI(MPI_Irecv(&halo->nrecv[k], 1, MPIU_INT, dec->nb[k], 8 - k, halo->comm, &req[nreq++]));
  }
  for (int k = 0; k < 9; k++) {
    if (k == 4 || dec->nb[k] < 0) continue;
    PetscCallMPI(MPI_Isend(&halo->nsend[k], 1, MPIU_INT, dec->nb[k], k, halo->comm, &req[nreq++]));
  }
  PetscCallMPI(MPI_Waitall(nreq, req, MPI_STATUSES_IGNORE));
  roff[0] = 0;
  for (int k = 0; k < 9; k++) roff[k + 1] = roff[k] + halo->nrecv[k];
  total = roff[9];
  PetscCall(Reserve(&halo->rbuf, &halo->cap_recv, total, halo->recsize));
  halo->nghost = total;
  PetscCall(ReserveGhosts(halo, total));
  PetscCall(SendRecords(halo, dec, 16, halo->recsize));
  for (PetscInt g = 0; g < total; g++) UnpackRecord(halo, halo->rbuf + (size_t)g * halo->recsize, &halo->ghost, g);
  PetscFunctionReturn(0);
}

PetscErrorCode HaloRefresh(Halo *halo, const Decomp *dec, const ParticleView *P)
{
  PetscInt nsent = 0;

  PetscFunctionBeginUser;
  for (int k = 0; k < 9; k++) nsent += halo->nsend[k];
  PackState(halo, P, nsent, halo->sidx, (PetscReal *)halo->sbuf); /* the buffers hold a full record per ghost */
  PetscCall(SendRecords(halo, dec, 48, (size_t)halo->nstate * sizeof(PetscReal)));
  UnpackState(halo, (const PetscReal *)halo->rbuf, halo->nghost, &halo->ghost);
  PetscFunctionReturn(0);
}

PetscErrorCode HaloUpdateSlots(Halo *halo, const Decomp *dec, const CellList *cl, PetscInt nc, PetscReal *byslot)
{
  PetscInt    soff[10], roff[10];
  MPI_Request req[16];
  int         nreq = 0;

  PetscFunctionBeginUser;
  Offsets(halo, soff, roff);
  if (nc * soff[9] > halo->cap_vals) {
    PetscCall(PetscFree(halo->svals));
    halo->cap_vals = nc * soff[9] + nc * soff[9] / 4 + 64;
    PetscCall(PetscMalloc1(halo->cap_vals, &halo->svals));
  }
  if (nc * roff[9] > halo->cap_rvals) {
    PetscCall(PetscFree(halo->rvals));
    halo->cap_rvals = nc * roff[9] + nc * roff[9] / 4 + 64;
    PetscCall(PetscMalloc1(halo->cap_rvals, &halo->rvals));
  }
  for (PetscInt r = 0; r < soff[9]; r++)
    for (PetscInt c = 0; c < nc; c++) halo->svals[nc * r + c] = byslot[nc * cl->slot[halo->sidx[r]] + c];
  for (int k = 0; k < 9; k++) {
    if (k == 4 || dec->nb[k] < 0 || !halo->nrecv[k]) continue;
    PetscCallMPI(MPI_Irecv(halo->rvals + nc * roff[k], (PetscMPIInt)(nc * halo->nrecv[k]), MPIU_REAL, dec->nb[k],
                           32 + 8 - k, halo->comm, &req[nreq++]));
  }
  for (int k = 0; k < 9; k++) {
    if (k == 4 || dec->nb[k] < 0 || !halo->nsend[k]) continue;
    PetscCallMPI(MPI_Isend(halo->svals + nc * soff[k], (PetscMPIInt)(nc * halo->nsend[k]), MPIU_REAL, dec->nb[k],
                           32 + k, halo->comm, &req[nreq++]));
  }
  PetscCallMPI(MPI_Waitall(nreq, req, MPI_STATUSES_IGNORE));
  for (PetscInt g = 0; g < roff[9]; g++)
    for (PetscInt c = 0; c < nc; c++) byslot[nc * cl->slot[cl->nowned + g] + c] = halo->rvals[nc * g + c];
  PetscFunctionReturn(0);
}
