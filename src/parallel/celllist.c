/* Rank-local cell list: a counting sort of owned plus ghost particles over the owned cells and one ring. */
#include "sph_parallel.h"

PetscErrorCode CellListCreate(const Decomp *dec, CellList *cl)
{
  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(cl, sizeof(*cl)));
  cl->gx = dec->xm + 2;
  cl->gy = dec->ym + 2;
  PetscCall(PetscCalloc5(cl->gx * cl->gy + 1, &cl->start, cl->gx * cl->gy, &cl->nown, cl->gx * cl->gy, &cl->cursor, cl->gx * cl->gy, &cl->fend, cl->gx * cl->gy, &cl->bcursor));
  PetscFunctionReturn(0);
}

PetscErrorCode CellListDestroy(CellList *cl)
{
  PetscFunctionBeginUser;
  PetscCall(PetscFree5(cl->cell, cl->src, cl->slot, cl->x, cl->y));
  PetscCall(PetscFree5(cl->start, cl->nown, cl->cursor, cl->fend, cl->bcursor));
  PetscFunctionReturn(0);
}

static PetscErrorCode Reserve(CellList *cl, PetscInt n)
{
  PetscFunctionBeginUser;
  if (n <= cl->cap) PetscFunctionReturn(0);
  PetscCall(PetscFree5(cl->cell, cl->src, cl->slot, cl->x, cl->y));
  cl->cap = n + n / 4 + 64;
  PetscCall(PetscMalloc5(cl->cap, &cl->cell, cl->cap, &cl->src, cl->cap, &cl->slot, cl->cap, &cl->x, cl->cap, &cl->y));
  PetscFunctionReturn(0);
}

PetscErrorCode CellListBuild(CellList *cl, const Decomp *dec, PetscInt n, const PetscReal *x, const PetscInt *kind, PetscInt ng, const PetscReal *xg, const PetscInt *kindg)
{
  const PetscInt  ntot = n + ng, ncell = cl->gx * cl->gy;
  const PetscReal iw0 = 1.0 / dec->w[0], iw1 = 1.0 / dec->w[1];

  PetscFunctionBeginUser;
  PetscCall(Reserve(cl, ntot));
  cl->n      = ntot;
  cl->nowned = n;
  for (PetscInt c = 0; c <= ncell; c++) cl->start[c] = 0;
  for (PetscInt c = 0; c < ncell; c++) cl->nown[c] = cl->fend[c] = 0;
  for (PetscInt q = 0; q < ntot; q++) {
    const PetscReal *r = q < n ? &x[2 * q] : &xg[2 * (q - n)];
    const PetscInt   c = DecompCellIndex((r[0] - dec->lo[0]) * iw0 - dec->xs + 1, cl->gx) + cl->gx * DecompCellIndex((r[1] - dec->lo[1]) * iw1 - dec->ys + 1, cl->gy);
    const PetscInt   k = q < n ? (kind ? kind[q] : SPH_KIND_FLUID) : (kindg ? kindg[q - n] : SPH_KIND_FLUID);
    cl->cell[q] = k == SPH_KIND_FLUID ? c : -1 - c; /* the sign keeps the kind for the scatter */
    cl->start[c + 1]++;
    if (k == SPH_KIND_FLUID) cl->fend[c]++;
    if (q < n) cl->nown[c]++;
  }
  for (PetscInt c = 0; c < ncell; c++) cl->start[c + 1] += cl->start[c];
  for (PetscInt c = 0; c < ncell; c++) {
    cl->cursor[c]  = cl->start[c];
    cl->fend[c]   += cl->start[c];
    cl->bcursor[c] = cl->fend[c];
  }
  for (PetscInt q = 0; q < ntot; q++) {
    const PetscReal *r = q < n ? &x[2 * q] : &xg[2 * (q - n)];
    const PetscInt   c = cl->cell[q];
    const PetscInt   s = c >= 0 ? cl->cursor[c]++ : cl->bcursor[-1 - c]++;
    cl->x[s]    = r[0];
    cl->y[s]    = r[1];
    cl->src[s]  = q;
    cl->slot[q] = s;
  }
  PetscFunctionReturn(0);
}
