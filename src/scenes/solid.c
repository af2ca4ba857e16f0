/* Solids made of boundary particles: rows parallel to each wet edge of a polygon (beach, obstacles), so sloping and
   polygonal walls are as tight as the straight walls of the tank. */
#include "sph_options.h"
#include "sph_flume.h"

/* A hash of laid points on a dx/2 grid over the polygon's box, to skip near-duplicates where rows of two edges
   meet (corners) or overlap (solids thinner than two sets of rows). */
typedef struct {
  PetscReal  x0, y0, w;
  PetscInt   nx, ny;
  PetscInt  *head, *next;
  PetscReal *px, *py;
  PetscInt   n, cap;
} PointHash;

static PetscInt HashCell(const PointHash *H, PetscReal x, PetscReal y)
{
  PetscInt i = (PetscInt)PetscFloorReal((x - H->x0) / H->w), j = (PetscInt)PetscFloorReal((y - H->y0) / H->w);
  i = PetscMax(0, PetscMin(H->nx - 1, i));
  j = PetscMax(0, PetscMin(H->ny - 1, j));
  return i + H->nx * j;
}

static PetscBool HashNear(const PointHash *H, PetscReal x, PetscReal y, PetscReal r)
{
  const PetscInt c = HashCell(H, x, y), ci = c % H->nx, cj = c / H->nx;
  for (PetscInt j = PetscMax(0, cj - 2); j <= PetscMin(H->ny - 1, cj + 2); j++)
    for (PetscInt i = PetscMax(0, ci - 2); i <= PetscMin(H->nx - 1, ci + 2); i++)
      for (PetscInt p = H->head[i + H->nx * j]; p >= 0; p = H->next[p]) {
        const PetscReal dx = H->px[p] - x, dy = H->py[p] - y;
        if (dx * dx + dy * dy < r * r) return PETSC_TRUE;
      }
  return PETSC_FALSE;
}

static PetscErrorCode HashAdd(PointHash *H, PetscReal x, PetscReal y)
{
  PetscFunctionBeginUser;
  if (H->n == H->cap) {
    PetscInt   ncap = ParticleCapacity(H->cap, H->n + 1), *nn;
    PetscReal *nx, *ny;
    PetscCall(PetscMalloc3(ncap, &nn, ncap, &nx, ncap, &ny));
    PetscCall(PetscArraycpy(nn, H->next, H->n));
    PetscCall(PetscArraycpy(nx, H->px, H->n));
    PetscCall(PetscArraycpy(ny, H->py, H->n));
    PetscCall(PetscFree3(H->next, H->px, H->py));
    H->next = nn;
    H->px   = nx;
    H->py   = ny;
    H->cap  = ncap;
  }
  {
    const PetscInt c = HashCell(H, x, y);
    H->px[H->n]      = x;
    H->py[H->n]      = y;
    H->next[H->n]    = H->head[c];
    H->head[c]       = H->n++;
  }
  PetscFunctionReturn(0);
}

PetscErrorCode SolidLayPolygon(const SPHPolygon *P, const SPHParams *par, PetscInt body,
                               PetscReal (*surface)(void *, PetscReal), void *ctx, ParticleSink *sink)
{
  const PetscReal dx = par->dx, orient = sph_polygon_area2(P) > 0 ? 1.0 : -1.0;
  PointHash       H;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(&H, sizeof(H)));
  H.x0 = H.y0 = PETSC_MAX_REAL;
  {
    PetscReal x1 = -PETSC_MAX_REAL, y1 = -PETSC_MAX_REAL;
    for (int k = 0; k < P->n; k++) {
      H.x0 = PetscMin(H.x0, P->x[k]);
      H.y0 = PetscMin(H.y0, P->y[k]);
      x1   = PetscMax(x1, P->x[k]);
      y1   = PetscMax(y1, P->y[k]);
    }
    H.w  = 0.5 * dx;
    H.nx = (PetscInt)((x1 - H.x0) / H.w) + 1;
    H.ny = (PetscInt)((y1 - H.y0) / H.w) + 1;
  }
  PetscCall(PetscMalloc1(H.nx * H.ny, &H.head));
  for (PetscInt c = 0; c < H.nx * H.ny; c++) H.head[c] = -1;
  for (int k = 0; k < P->n; k++) {
    const int       l  = (k + 1) % P->n;
    const PetscReal ex = P->x[l] - P->x[k], ey = P->y[l] - P->y[k], len = PetscSqrtReal(ex * ex + ey * ey);
    if (!P->wet[k] || len <= 0) continue;
    {
      const PetscInt  n  = PetscMax(1, (PetscInt)round(len / dx));
      const PetscReal nx = -orient * ey / len, ny = orient * ex / len; /* inward normal */
      for (PetscInt r = 0; r < par->wall_rows; r++)
        for (PetscInt m = 0; m < n; m++) {
          const PetscReal s = (m + 0.5) / n, off = (r + 0.5) * dx;
          const PetscReal x = P->x[k] + s * ex + off * nx, y = P->y[k] + s * ey + off * ny;
          if (!sph_polygon_contains(P, x, y) || HashNear(&H, x, y, 0.5 * dx)) continue;
          PetscCall(HashAdd(&H, x, y));
          {
            const PetscReal top = surface ? surface(ctx, x) : -PETSC_MAX_REAL;
            PetscCall(sink->emit(sink, x, y, SPH_KIND_BOUNDARY, body, HydrostaticDensity(par, top - y)));
          }
        }
    }
  }
  PetscCall(PetscFree(H.head));
  PetscCall(PetscFree3(H.next, H.px, H.py));
  PetscFunctionReturn(0);
}

static PetscErrorCode PolygonCheck(MPI_Comm comm, const char *opt, const SPHPolygon *P)
{
  PetscFunctionBeginUser;
  PetscCheck(P->n >= 3, comm, PETSC_ERR_ARG_OUTOFRANGE, "%s needs at least 3 vertices (x,y pairs), got %d", opt, P->n);
  PetscCheck(PetscAbsReal(sph_polygon_area2(P)) > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "%s encloses no area", opt);
  PetscFunctionReturn(0);
}

PetscBool SolidsLeaked(const SPHPolygon *P, PetscInt n, PetscReal dx, PetscReal x, PetscReal y)
{
  for (PetscInt s = 0; s < n; s++)
    if (sph_polygon_signed_distance(&P[s], x, y) < -0.5 * dx * (1.0 + 1e-6)) return PETSC_TRUE;
  return PETSC_FALSE;
}

PetscErrorCode SolidObstaclesFromOptions(MPI_Comm comm, const PetscReal box[4], PetscInt *n, SPHPolygon *polys,
                                         PetscInt maxn)
{
  PetscReal v[2 * SPH_POLY_MAX];
  PetscInt  nv;
  PetscBool set;

  PetscFunctionBeginUser;
  *n = 0;
  PetscOptionsBegin(comm, NULL, "Obstacles (solids of boundary particles; force on each in forces.csv)", "sphwave");
  nv = 2 * SPH_POLY_MAX;
  SPHOptionsRealList("-obstacle_rect", "Rectangles x0,y0,x1,y1 (m), several in a row: x0,y0,x1,y1,x0,y0,x1,y1", v, &nv,
                     &set);
  if (set) {
    PetscCheck(nv % 4 == 0 && nv > 0, comm, PETSC_ERR_ARG_WRONG,
               "-obstacle_rect takes groups of 4 numbers x0,y0,x1,y1 (m); got %" PetscInt_FMT, nv);
    for (PetscInt r = 0; r < nv / 4; r++) {
      const PetscReal x0 = PetscMin(v[4 * r], v[4 * r + 2]), x1 = PetscMax(v[4 * r], v[4 * r + 2]);
      const PetscReal y0 = PetscMin(v[4 * r + 1], v[4 * r + 3]), y1 = PetscMax(v[4 * r + 1], v[4 * r + 3]);
      SPHPolygon     *P = &polys[*n];
      PetscCheck(*n < maxn, comm, PETSC_ERR_ARG_OUTOFRANGE, "At most %" PetscInt_FMT " obstacles", maxn);
      PetscCheck(x1 > x0 && y1 > y0, comm, PETSC_ERR_ARG_OUTOFRANGE,
                 "-obstacle_rect %" PetscInt_FMT " has no area (x0 %g, y0 %g, x1 %g, y1 %g)", r + 1, (double)v[4 * r],
                 (double)v[4 * r + 1], (double)v[4 * r + 2], (double)v[4 * r + 3]);
      sph_polygon_rect(x0, y0, x1, y1, P);
      (*n)++;
    }
  }
  for (int q = 1; q <= 8; q++) {
    char opt[32];
    PetscCall(PetscSNPrintf(opt, sizeof(opt), "-obstacle_poly%d", q));
    nv = 2 * SPH_POLY_MAX;
    SPHOptionsRealList(opt, "Closed polygon x1,y1,x2,y2,... (m), either orientation, at most 64 vertices", v, &nv,
                       &set);
    if (!set) continue;
    PetscCheck(*n < maxn, comm, PETSC_ERR_ARG_OUTOFRANGE, "At most %" PetscInt_FMT " obstacles", maxn);
    PetscCheck(nv % 2 == 0, comm, PETSC_ERR_ARG_WRONG, "%s takes x,y pairs (m); got %" PetscInt_FMT " numbers", opt,
               nv);
    {
      SPHPolygon *P = &polys[*n];
      P->n          = (int)(nv / 2);
      for (int k = 0; k < P->n; k++) {
        P->x[k]   = v[2 * k];
        P->y[k]   = v[2 * k + 1];
        P->wet[k] = 1;
      }
      PetscCall(PolygonCheck(comm, opt, P));
    }
    (*n)++;
  }
  PetscOptionsEnd();
  for (PetscInt o = 0; o < *n; o++)
    for (PetscInt p = o + 1; p < *n; p++) {
      double x, y;
      PetscCheck(!sph_polygons_overlap(&polys[o], &polys[p], &x, &y), comm, PETSC_ERR_ARG_OUTOFRANGE,
                 "Obstacles %" PetscInt_FMT " and %" PetscInt_FMT
                 " (-obstacle_rect, then -obstacle_poly1..8 in order) overlap, at (%g, %g) m: give one solid as one "
                 "polygon (-obstacle_polyN), or move them apart (touching is fine)",
                 o + 1, p + 1, x, y);
    }
  for (PetscInt o = 0; o < *n; o++)
    for (int k = 0; k < polys[o].n; k++)
      PetscCheck(polys[o].x[k] >= box[0] && polys[o].x[k] <= box[1] && polys[o].y[k] >= box[2] &&
                     polys[o].y[k] <= box[3],
                 comm, PETSC_ERR_ARG_OUTOFRANGE,
                 "Obstacle %" PetscInt_FMT " (-obstacle_rect, then -obstacle_poly1..8 in order) has a corner at (%g, "
                                           "%g) m, outside the tank [%g, %g] x [%g, %g] m",
                 o + 1, (double)polys[o].x[k], (double)polys[o].y[k], (double)box[0], (double)box[1], (double)box[2],
                 (double)box[3]);
  PetscFunctionReturn(0);
}
