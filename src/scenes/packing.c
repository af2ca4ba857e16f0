#include "sph_packing.h"

/* Cell list over the box around the movable points (plus one support), rebuilt each iteration: points move. */
typedef struct {
  PetscReal x0, y0, w;
  PetscInt  nx, ny;
  PetscInt *start, *idx;
} PackCells;

static PetscInt PackCell(const PackCells *C, PetscReal x, PetscReal y)
{
  const PetscInt i = (PetscInt)PetscFloorReal((x - C->x0) / C->w), j = (PetscInt)PetscFloorReal((y - C->y0) / C->w);
  if (i < 0 || j < 0 || i >= C->nx || j >= C->ny) return -1;
  return i + C->nx * j;
}

static void PackCellsBuild(PackCells *C, const SPHPackSet *S)
{
  const PetscInt nc = C->nx * C->ny;
  for (PetscInt c = 0; c <= nc; c++) C->start[c] = 0;
  for (PetscInt p = 0; p < S->n; p++) {
    const PetscInt c = PackCell(C, S->x[p], S->y[p]);
    if (c >= 0) C->start[c + 1]++;
  }
  for (PetscInt c = 0; c < nc; c++) C->start[c + 1] += C->start[c];
  for (PetscInt p = 0; p < S->n; p++) { /* counting sort: start[c] runs to the end of cell c ... */
    const PetscInt c = PackCell(C, S->x[p], S->y[p]);
    if (c >= 0) C->idx[C->start[c]++] = p;
  }
  for (PetscInt c = nc; c > 0; c--) C->start[c] = C->start[c - 1]; /* ... so shift it back one cell */
  C->start[0] = 0;
}

PetscErrorCode SPHPack(SPHPackSet *S, PetscReal dx, PetscInt iters,
                       PetscReal (*clearance)(void *, PetscReal, PetscReal), void *ctx, PetscReal min_clear,
                       PetscInt *done, PetscReal *last)
{
  PackCells       C;
  PetscInt        nm = 0, *mv;
  PetscReal      *sx, *sy, x1 = -PETSC_MAX_REAL, y1 = -PETSC_MAX_REAL;
  const PetscReal rc = 1.5 * dx, cap = 0.1 * dx;

  PetscFunctionBeginUser;
  *done = 0;
  *last = 0;
  C.x0 = C.y0 = PETSC_MAX_REAL;
  for (PetscInt p = 0; p < S->n; p++)
    if (S->movable[p]) {
      nm++;
      C.x0 = PetscMin(C.x0, S->x[p]);
      C.y0 = PetscMin(C.y0, S->y[p]);
      x1   = PetscMax(x1, S->x[p]);
      y1   = PetscMax(y1, S->y[p]);
    }
  if (!nm) PetscFunctionReturn(0);
  C.w = rc;
  C.x0 -= 2 * rc;
  C.y0 -= 2 * rc;
  C.nx = (PetscInt)((x1 + 2 * rc - C.x0) / C.w) + 1;
  C.ny = (PetscInt)((y1 + 2 * rc - C.y0) / C.w) + 1;
  PetscCall(PetscMalloc2(C.nx * C.ny + 1, &C.start, S->n, &C.idx));
  PetscCall(PetscMalloc3(nm, &mv, nm, &sx, nm, &sy));
  nm = 0;
  for (PetscInt p = 0; p < S->n; p++)
    if (S->movable[p]) mv[nm++] = p;
  for (PetscInt it = 0; it < iters; it++) {
    PetscReal big = 0;
    PackCellsBuild(&C, S);
    for (PetscInt q = 0; q < nm; q++) { /* Jacobi: every shift from the same positions */
      const PetscInt i = mv[q], c = PackCell(&C, S->x[i], S->y[i]), ci = c % C.nx, cj = c / C.nx;
      PetscReal      gx = 0, gy = 0;
      sx[q] = sy[q] = 0;
      if (c < 0 || ci < 1 || cj < 1 || ci > C.nx - 2 || cj > C.ny - 2) continue; /* drifted off the box: stays */
      for (PetscInt bj = cj - 1; bj <= cj + 1; bj++)
        for (PetscInt bi = ci - 1; bi <= ci + 1; bi++) {
          const PetscInt b = bi + C.nx * bj;
          for (PetscInt k = C.start[b]; k < C.start[b + 1]; k++) {
            const PetscInt  j   = C.idx[k];
            const PetscReal ddx = S->x[i] - S->x[j], ddy = S->y[i] - S->y[j], r2 = ddx * ddx + ddy * ddy;
            if (j == i || r2 >= rc * rc) continue;
            {
              const PetscReal r = PetscSqrtReal(r2), f = r > 0 ? (1.0 - r / rc) / r : 0.0; /* push apart, along r_ij */
              gx += f * ddx;
              gy += f * ddy;
            }
          }
        }
      {
        PetscReal ux = 0.1 * rc * gx, uy = 0.1 * rc * gy, u = PetscSqrtReal(ux * ux + uy * uy);
        if (u > cap) {
          ux *= cap / u;
          uy *= cap / u;
        }
        sx[q] = ux;
        sy[q] = uy;
      }
    }
    for (PetscInt q = 0; q < nm; q++) {
      const PetscInt  i  = mv[q];
      const PetscReal nx = S->x[i] + sx[q], ny = S->y[i] + sy[q];
      if (clearance) { /* never toward a wall closer than min_clear (a point laid closer may still move away) */
        const PetscReal cn = clearance(ctx, nx, ny);
        if (cn < min_clear && cn < clearance(ctx, S->x[i], S->y[i])) continue;
      }
      S->x[i] = nx;
      S->y[i] = ny;
      big     = PetscMax(big, PetscSqrtReal(sx[q] * sx[q] + sy[q] * sy[q]));
    }
    *done = it + 1;
    *last = big;
    if (big < 1e-4 * dx) break;
  }
  PetscCall(PetscFree3(mv, sx, sy));
  PetscCall(PetscFree2(C.start, C.idx));
  PetscFunctionReturn(0);
}
