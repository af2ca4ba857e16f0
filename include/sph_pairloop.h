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
        if (!cl->owned[c] && !cl->owned[d]) continue;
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

/* The candidates of the pair list, the one rule CellListBuildPairs and CellListForEachListedPair share (they must
   agree bit for bit): a slot i of cell c meets, in this order, the slots after it in c, then those of the east,
   north-west, north and north-east cells (each inside the grid, and c or it holding an owned particle): all of
   them if i is fluid, their fluid if not. Lists them for cell c: jf[] for its fluid, the slots after i from
   jf[i + 1 - start[c]] on (*self: the cell's own slots at the front of jf, 0 if it has none there), jb[] for the
   others. jf and jb need room for 5 times the fullest cell. */
static inline void CellListCandidates(const CellList *cl, PetscInt ci, PetscInt cj, PetscInt *jf, PetscInt *nf, PetscInt *self, PetscInt *jb, PetscInt *nb)
{
  static const int off[5][2] = {{0, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  const PetscInt   gx = cl->gx, c = ci + gx * cj;
  PetscInt         a = 0, z = 0;

  *self = 0;
  for (int o = 0; o < 5; o++) {
    const PetscInt di = ci + off[o][0], dj = cj + off[o][1], d = di + gx * dj;
    if (di < 0 || di >= gx || dj >= cl->gy || (!cl->owned[c] && !cl->owned[d])) continue;
    for (PetscInt j = cl->start[d]; j < cl->start[d + 1]; j++) jf[a++] = j;
    if (o == 0) *self = a;
    else
      for (PetscInt j = cl->start[d]; j < cl->fend[d]; j++) jb[z++] = j;
  }
  *nf = a;
  *nb = z;
}

/* k (1 to 64) bits of the pair list from bit b on, the first in the lowest bit. */
static inline uint64_t CellListBits(const uint64_t *w, PetscInt64 b, int k)
{
  const PetscInt64 q = b >> 6;
  const int        s = (int)(b & 63);
  uint64_t         v = w[q] >> s;
  if (s && s + k > 64) v |= w[q + 1] << (64 - s);
  return k == 64 ? v : v & ((UINT64_C(1) << k) - 1);
}

/* The same pairs from the pair list (CellListBuildPairs), those closer than sqrt(rc2) now, in the list's order: slot
   i, then its candidates' order. */
static inline __attribute__((always_inline)) void CellListForEachListedPair(const CellList *cl, PetscReal rc2, void *ctx, SPHPairFn fn)
{
  const PetscInt   gx = cl->gx, gy = cl->gy;
  const PetscReal *x = cl->x, *y = cl->y;
  const PetscInt  *start = cl->start, *fend = cl->fend;
  const uint64_t  *bits = cl->pbits;
  PetscInt        *jf = cl->jscratch, *jb = jf + 5 * cl->maxcell;
  PetscInt64       b = 0;

  for (PetscInt cj = 0; cj < gy; cj++) {
    for (PetscInt ci = 0; ci < gx; ci++) {
      const PetscInt c = ci + gx * cj;
      PetscInt       nf, self, nb;
      if (start[c] == start[c + 1]) continue;
      CellListCandidates(cl, ci, cj, jf, &nf, &self, jb, &nb);
      for (PetscInt i = start[c]; i < start[c + 1]; i++) {
        const PetscReal xi = x[i], yi = y[i];
        const PetscInt  k0 = i < fend[c] && self ? i + 1 - start[c] : 0;
        const PetscInt *seq = i < fend[c] ? jf + k0 : jb, len = i < fend[c] ? nf - k0 : nb;
        for (PetscInt k = 0; k < len; k += 64) {
          const int m = len - k < 64 ? (int)(len - k) : 64;
          uint64_t  w = CellListBits(bits, b, m);
          b += m;
          for (; w; w &= w - 1) {
            const PetscInt  j  = seq[k + __builtin_ctzll(w)];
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
static inline __attribute__((always_inline)) void CellListForEachNeighbourInOrder(const CellList *cl, const PetscInt64 *gid, SPHNeighbour *buf, PetscReal rc2, int boundary_only, void *ctx, SPHPairFn fn)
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
        PetscInt        n = 0;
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
