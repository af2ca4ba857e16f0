/* The one generic pair loop over the cell list, written once and instantiated for each interaction (density and
   force sums, neighbour counts in the tests) by inlining a static pair function. Each pair closer than sqrt(rc2)
   with at least one owned side is visited exactly once: owned-owned pairs are halved, owned-ghost pairs are
   computed here for the owned side and on the ghost's rank for the other. Pairs of two boundary particles are never
   visited (the cell list puts each cell's fluid first). */
#ifndef SPHWAVE_PAIRLOOP_H
#define SPHWAVE_PAIRLOOP_H
#include "sph_parallel.h"

typedef void (*SPHPairFn)(void *ctx, PetscInt i, PetscInt j, PetscReal dx, PetscReal dy, PetscReal r2);

static inline __attribute__((always_inline)) void CellListForEachPair(const CellList *cl, PetscReal rc2, void *ctx,
                                                                      SPHPairFn fn)
{
  /* half stencil: the cell itself, then east, north-west, north, north-east */
  static const int off[5][2] = {{0, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  const PetscInt   gx = cl->gx, gy = cl->gy;
  const PetscReal *x = cl->x, *y = cl->y;
  const PetscInt  *src = cl->src, *start = cl->start, *fend = cl->fend, nowned = cl->nowned;

  for (PetscInt cj = 0; cj < gy; cj++) {
    for (PetscInt ci = 0; ci < gx; ci++) {
      const PetscInt c = ci + gx * cj;
      for (int o = 0; o < 5; o++) {
        const PetscInt di = ci + off[o][0], dj = cj + off[o][1];
        if (di < 0 || di >= gx || dj >= gy) continue;
        const PetscInt d = di + gx * dj;
        if (!cl->owned[c] && !cl->owned[d]) continue;
        if (fend[c] == start[c] && fend[d] == start[d]) continue; /* no fluid on either side */
        for (PetscInt i = start[c]; i < start[c + 1]; i++) {
          const PetscReal xi = x[i], yi = y[i];
          const int       oi = src[i] < nowned;
          /* a boundary particle i (after the cell's fluid) meets only the fluid of d */
          const PetscInt jend = i < fend[c] ? start[d + 1] : fend[d];
          for (PetscInt j = (o == 0 ? i + 1 : start[d]); j < jend; j++) {
            if (!oi && src[j] >= nowned) continue;
            const PetscReal dx = xi - x[j], dy = yi - y[j], r2 = dx * dx + dy * dy;
            if (r2 < rc2) fn(ctx, i, j, dx, dy, r2);
          }
        }
      }
    }
  }
}

/* The same pairs from the pair list (CellListBuildPairs), those closer than sqrt(rc2) now. */
static inline __attribute__((always_inline)) void CellListForEachListedPair(const CellList *cl, PetscReal rc2,
                                                                            void *ctx, SPHPairFn fn)
{
  const PetscReal *x = cl->x, *y = cl->y;
  const PetscInt  *pstart = cl->pstart, *pj = cl->pj, n = cl->n;

  for (PetscInt i = 0; i < n; i++) {
    const PetscReal xi = x[i], yi = y[i];
    for (PetscInt k = pstart[i]; k < pstart[i + 1]; k++) {
      const PetscInt  j  = pj[k];
      const PetscReal dx = xi - x[j], dy = yi - y[j], r2 = dx * dx + dy * dy;
      if (r2 < rc2) fn(ctx, i, j, dx, dy, r2);
    }
  }
}

/* Every (owned boundary particle i, fluid particle j) pair closer than sqrt(rc2), from i's side only (full stencil):
   for sums that only the boundary particles need. */
static inline __attribute__((always_inline)) void CellListForEachBoundaryFluidPair(const CellList *cl, PetscReal rc2,
                                                                                   void *ctx, SPHPairFn fn)
{
  const PetscInt   gx = cl->gx, gy = cl->gy;
  const PetscReal *x = cl->x, *y = cl->y;
  const PetscInt  *src = cl->src, *start = cl->start, *fend = cl->fend, nowned = cl->nowned;

  for (PetscInt cj = 0; cj < gy; cj++) {
    for (PetscInt ci = 0; ci < gx; ci++) {
      const PetscInt c = ci + gx * cj;
      if (!cl->owned[c] || fend[c] == start[c + 1]) continue; /* no owned particles or no boundary particles */
      for (PetscInt dj = cj - 1; dj <= cj + 1; dj++) {
        if (dj < 0 || dj >= gy) continue;
        for (PetscInt di = ci - 1; di <= ci + 1; di++) {
          if (di < 0 || di >= gx) continue;
          const PetscInt d = di + gx * dj;
          for (PetscInt i = fend[c]; i < start[c + 1]; i++) {
            if (src[i] >= nowned) continue;
            const PetscReal xi = x[i], yi = y[i];
            for (PetscInt j = start[d]; j < fend[d]; j++) {
              const PetscReal dx = xi - x[j], dy = yi - y[j], r2 = dx * dx + dy * dy;
              if (r2 < rc2) fn(ctx, i, j, dx, dy, r2);
            }
          }
        }
      }
    }
  }
}

/* One neighbour of the ordered loop: its global id, slot and offset. */
typedef struct {
  PetscInt64 gid;
  PetscInt   j;
  PetscReal  dx, dy, r2;
} SPHNeighbour;

/* The reproducible mode's loop: for every owned particle i (only the boundary ones with boundary_only), each
   neighbour j closer than sqrt(rc2) from i's side only (full stencil; a boundary i meets only fluid), in ascending
   global id, so that i's sums are added in the same order whichever rank owns i and whatever the local order.
   gid: per slot; buf: room for CellListStencilMax(cl) neighbours. */
static inline __attribute__((always_inline)) void
CellListForEachNeighbourInOrder(const CellList *cl, const PetscInt64 *gid, SPHNeighbour *buf, PetscReal rc2,
                                int boundary_only, void *ctx, SPHPairFn fn)
{
  const PetscInt   gx = cl->gx, gy = cl->gy;
  const PetscReal *x = cl->x, *y = cl->y;
  const PetscInt  *src = cl->src, *start = cl->start, *fend = cl->fend, nowned = cl->nowned;

  for (PetscInt cj = 0; cj < gy; cj++) {
    for (PetscInt ci = 0; ci < gx; ci++) {
      const PetscInt c = ci + gx * cj;
      if (!cl->owned[c]) continue;
      for (PetscInt i = boundary_only ? fend[c] : start[c]; i < start[c + 1]; i++) {
        if (src[i] >= nowned) continue;
        const PetscReal xi = x[i], yi = y[i];
        const int       fluid = i < fend[c];
        PetscInt        n     = 0;
        for (PetscInt dj = cj - 1; dj <= cj + 1; dj++) {
          if (dj < 0 || dj >= gy) continue;
          for (PetscInt di = ci - 1; di <= ci + 1; di++) {
            if (di < 0 || di >= gx) continue;
            const PetscInt d = di + gx * dj, jend = fluid ? start[d + 1] : fend[d];
            for (PetscInt j = start[d]; j < jend; j++) {
              const PetscReal dx = xi - x[j], dy = yi - y[j], r2 = dx * dx + dy * dy;
              if (r2 < rc2 && j != i) buf[n++] = (SPHNeighbour){gid[j], j, dx, dy, r2};
            }
          }
        }
        for (PetscInt a = 1; a < n; a++) { /* insertion sort: a few dozen neighbours */
          const SPHNeighbour t = buf[a];
          PetscInt           b = a;
          for (; b > 0 && buf[b - 1].gid > t.gid; b--) buf[b] = buf[b - 1];
          buf[b] = t;
        }
        for (PetscInt a = 0; a < n; a++) fn(ctx, i, buf[a].j, buf[a].dx, buf[a].dy, buf[a].r2);
      }
    }
  }
}
#endif
