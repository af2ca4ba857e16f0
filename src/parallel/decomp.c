/* Decomposition: a DMDA is only the logical cell grid; it decides which rank owns which block of cells, and goes
   once read. */
#include "sph_parallel.h"

/* Splits n cells into p consecutive ranges of nearly equal weight, each at least one cell: counts[] gets the sizes. */
static void BalanceRanges(const PetscReal *w, PetscInt n, PetscInt p, PetscInt *counts)
{
  PetscReal total = 0, acc = 0;
  PetscInt  start = 0;
  for (PetscInt i = 0; i < n; i++) total += w[i];
  for (PetscInt r = 0; r < p; r++) {
    PetscInt end = start + 1;
    if (r == p - 1)
      end = n;
    else {
      const PetscReal target = total * (r + 1) / p;
      acc += w[start];
      while (end < n - (p - 1 - r) && acc + 0.5 * w[end] < target) acc += w[end++];
    }
    counts[r] = end - start;
    start     = end;
  }
}

PetscErrorCode DecompGridSize(const PetscReal lo[2], const PetscReal hi[2], PetscReal minwidth, PetscInt *M,
                              PetscInt *N)
{
  PetscFunctionBeginUser;
  *M = (PetscInt)PetscFloorReal((hi[0] - lo[0]) / minwidth);
  *N = (PetscInt)PetscFloorReal((hi[1] - lo[1]) / minwidth);
  PetscFunctionReturn(0);
}

/* A DMDA with the rank grid kept and cuts where the work per cell column (wx) and row (wy) balances. */
static PetscErrorCode Cut(Decomp *dec, const PetscReal *wx, const PetscReal *wy, DM *da)
{
  PetscInt *lxw, *lyw;

  PetscFunctionBeginUser;
  PetscCall(PetscMalloc2(dec->pm, &lxw, dec->pn, &lyw));
  BalanceRanges(wx, dec->M, dec->pm, lxw);
  BalanceRanges(wy, dec->N, dec->pn, lyw);
  PetscCall(DMDACreate2d(dec->comm, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DMDA_STENCIL_BOX, dec->M, dec->N, dec->pm,
                         dec->pn, 1, 1, lxw, lyw, da));
  PetscCall(DMSetUp(*da));
  PetscCall(PetscFree2(lxw, lyw));
  PetscFunctionReturn(0);
}

/* Everything the rest of the code reads, from the DMDA: owned cells, rank grid, ownership starts, neighbours and
   their boxes. The DMDA then goes: its scatters and local-to-global map cost about 85 bytes per cell (38 MB over
   the 1 M-particle dam break's tank), and nothing reads it afterwards. */
static PetscErrorCode Finish(Decomp *dec, DM *da)
{
  const PetscInt    *lx, *ly;
  const PetscMPIInt *nb;
  PetscMPIInt        rank;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(dec->comm, &rank));
  PetscCall(DMDAGetCorners(*da, &dec->xs, &dec->ys, NULL, &dec->xm, &dec->ym, NULL));
  PetscCall(DMDAGetInfo(*da, NULL, NULL, NULL, NULL, &dec->pm, &dec->pn, NULL, NULL, NULL, NULL, NULL, NULL, NULL));
  PetscCall(DMDAGetOwnershipRanges(*da, &lx, &ly, NULL));
  PetscCall(PetscFree2(dec->cx, dec->cy));
  PetscCall(PetscMalloc2(dec->pm + 1, &dec->cx, dec->pn + 1, &dec->cy));
  dec->cx[0] = dec->cy[0] = 0;
  for (PetscInt i = 0; i < dec->pm; i++) dec->cx[i + 1] = dec->cx[i] + lx[i];
  for (PetscInt j = 0; j < dec->pn; j++) dec->cy[j + 1] = dec->cy[j] + ly[j];
  dec->pi = rank % dec->pm; /* DMDA ranks are x-fastest */
  dec->pj = rank / dec->pm;
  PetscCall(DMDAGetNeighbors(*da, &nb));
  for (int k = 0; k < 9; k++) {
    const PetscInt ox = k % 3 - 1, oy = k / 3 - 1, qi = dec->pi + ox, qj = dec->pj + oy;
    dec->nb[k] = nb[k];
    if (nb[k] < 0) continue;
    dec->box[k][0] = dec->lo[0] + dec->w[0] * dec->cx[qi];
    dec->box[k][1] = dec->lo[0] + dec->w[0] * dec->cx[qi + 1];
    dec->box[k][2] = dec->lo[1] + dec->w[1] * dec->cy[qj];
    dec->box[k][3] = dec->lo[1] + dec->w[1] * dec->cy[qj + 1];
  }
  PetscCall(DMDestroy(da));
  PetscFunctionReturn(0);
}

PetscErrorCode DecompCreate(MPI_Comm comm, const PetscReal lo[2], const PetscReal hi[2], PetscReal minwidth,
                            const PetscReal *wx, const PetscReal *wy, Decomp *dec)
{
  DM da;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(dec, sizeof(*dec)));
  dec->comm = comm;
  for (int d = 0; d < 2; d++)
    PetscCheck(hi[d] > lo[d], comm, PETSC_ERR_ARG_OUTOFRANGE, "Empty domain in direction %d: [%g, %g]", d,
               (double)lo[d], (double)hi[d]);
  PetscCall(DecompGridSize(lo, hi, minwidth, &dec->M, &dec->N));
  PetscCheck(dec->M >= 1 && dec->N >= 1, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "Domain %g x %g m is smaller than one cell of %g m (2h + skin)", (double)(hi[0] - lo[0]),
             (double)(hi[1] - lo[1]), (double)minwidth);
  for (int d = 0; d < 2; d++) dec->lo[d] = lo[d];
  dec->w[0] = (hi[0] - lo[0]) / dec->M;
  dec->w[1] = (hi[1] - lo[1]) / dec->N;
  /* stencil width 1 and a box stencil give the 8 neighbour ranks; DMDA needs at least one cell per rank */
  PetscCall(DMDACreate2d(comm, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DMDA_STENCIL_BOX, dec->M, dec->N, PETSC_DECIDE,
                         PETSC_DECIDE, 1, 1, NULL, NULL, &da));
  PetscCall(DMSetUp(da));
  PetscCall(DMDAGetInfo(da, NULL, NULL, NULL, NULL, &dec->pm, &dec->pn, NULL, NULL, NULL, NULL, NULL, NULL, NULL));
  if (wx && wy) { /* PETSc's rank grid, cut where the work balances */
    PetscCall(DMDestroy(&da));
    PetscCall(Cut(dec, wx, wy, &da));
  }
  PetscCall(Finish(dec, &da));
  PetscFunctionReturn(0);
}

PetscErrorCode DecompRecut(Decomp *dec, const PetscReal *wx, const PetscReal *wy)
{
  DM da;

  PetscFunctionBeginUser;
  PetscCall(Cut(dec, wx, wy, &da));
  PetscCall(Finish(dec, &da));
  PetscFunctionReturn(0);
}

PetscErrorCode DecompDestroy(Decomp *dec)
{
  PetscFunctionBeginUser;
  PetscCall(PetscFree2(dec->cx, dec->cy));
  PetscFunctionReturn(0);
}

/* Index of the interval of starts[] (n+1 entries) that holds cell c. */
static PetscInt FindRange(const PetscInt *starts, PetscInt n, PetscInt c)
{
  PetscInt a = 0, b = n; /* starts[a] <= c < starts[b] */
  while (b - a > 1) {
    const PetscInt mid = (a + b) / 2;
    if (starts[mid] <= c)
      a = mid;
    else
      b = mid;
  }
  return a;
}

/* Half-open cells (floor) give each particle exactly one owner. */
PetscMPIInt DecompOwner(const Decomp *dec, PetscReal x, PetscReal y)
{
  const PetscInt ci = DecompCellIndex((x - dec->lo[0]) / dec->w[0], dec->M);
  const PetscInt cj = DecompCellIndex((y - dec->lo[1]) / dec->w[1], dec->N);
  return (PetscMPIInt)(FindRange(dec->cx, dec->pm, ci) + dec->pm * FindRange(dec->cy, dec->pn, cj));
}
