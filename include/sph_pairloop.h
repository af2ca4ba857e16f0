/* The one generic pair loop over the cell list, written once and instantiated for each interaction (density and
   force sums, neighbour counts in the tests) by inlining a static pair function. Each pair closer than sqrt(rc2)
   with at least one owned side is visited exactly once: owned-owned pairs are halved, owned-ghost pairs are
   computed here for the owned side and on the ghost's rank for the other. Pairs of two boundary particles are never
   visited (the cell list puts each cell's fluid first). */
#ifndef SPHWAVE_PAIRLOOP_H
#define SPHWAVE_PAIRLOOP_H
#include "sph_parallel.h"

typedef void (*SPHPairFn)(void *ctx, PetscInt i, PetscInt j, PetscReal dx, PetscReal dy, PetscReal r2);

static inline __attribute__((always_inline)) void CellListForEachPair(const CellList *cl, PetscReal rc2, void *ctx, SPHPairFn fn)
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
        if (!cl->nown[c] && !cl->nown[d]) continue;
        if (fend[c] == start[c] && fend[d] == start[d]) continue; /* no fluid on either side */
        for (PetscInt i = start[c]; i < start[c + 1]; i++) {
          const PetscReal xi = x[i], yi = y[i];
          const int       oi = src[i] < nowned;
          /* a boundary particle i (after the cell's fluid) meets only the fluid of d */
          const PetscInt  jend = i < fend[c] ? start[d + 1] : fend[d];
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

/* Every (owned boundary particle i, fluid particle j) pair closer than sqrt(rc2), from i's side only (full stencil):
   for sums that only the boundary particles need. */
static inline __attribute__((always_inline)) void CellListForEachBoundaryFluidPair(const CellList *cl, PetscReal rc2, void *ctx, SPHPairFn fn)
{
  const PetscInt   gx = cl->gx, gy = cl->gy;
  const PetscReal *x = cl->x, *y = cl->y;
  const PetscInt  *src = cl->src, *start = cl->start, *fend = cl->fend, nowned = cl->nowned;

  for (PetscInt cj = 0; cj < gy; cj++) {
    for (PetscInt ci = 0; ci < gx; ci++) {
      const PetscInt c = ci + gx * cj;
      if (!cl->nown[c] || fend[c] == start[c + 1]) continue; /* no owned particles or no boundary particles */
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
#endif
