/* Plane geometry of solid regions (beach, obstacles): closed polygons, either orientation. Pure functions. */
#ifndef SPHWAVE_GEOMETRY_H
#define SPHWAVE_GEOMETRY_H
#include <math.h>

#define SPH_POLY_MAX 64 /* vertices per polygon */

typedef struct {
  int    n;
  double x[SPH_POLY_MAX], y[SPH_POLY_MAX];
  int    wet[SPH_POLY_MAX]; /* edge k (vertex k to k+1) faces the fluid and gets boundary particles */
} SPHPolygon;

/* Twice the signed area: > 0 for counter-clockwise vertices. */
static inline double sph_polygon_area2(const SPHPolygon *P)
{
  double a = 0;
  for (int k = 0; k < P->n; k++) {
    const int l = (k + 1) % P->n;
    a += P->x[k] * P->y[l] - P->x[l] * P->y[k];
  }
  return a;
}

/* Even-odd rule. */
static inline int sph_polygon_contains(const SPHPolygon *P, double x, double y)
{
  int in = 0;
  for (int k = 0, l = P->n - 1; k < P->n; l = k++) {
    if ((P->y[k] > y) != (P->y[l] > y)) {
      const double xc = P->x[l] + (y - P->y[l]) * (P->x[k] - P->x[l]) / (P->y[k] - P->y[l]);
      if (x < xc) in = !in;
    }
  }
  return in;
}

/* Distance from (x, y) to the segment (ax, ay)-(bx, by). */
static inline double sph_segment_distance(double ax, double ay, double bx, double by, double x, double y)
{
  const double ex = bx - ax, ey = by - ay, L2 = ex * ex + ey * ey;
  double       t  = L2 > 0 ? ((x - ax) * ex + (y - ay) * ey) / L2 : 0.0;
  t               = t < 0 ? 0 : (t > 1 ? 1 : t);
  const double dx = x - (ax + t * ex), dy = y - (ay + t * ey);
  return sqrt(dx * dx + dy * dy);
}

/* Signed distance to the polygon's outline: negative inside the solid. */
static inline double sph_polygon_signed_distance(const SPHPolygon *P, double x, double y)
{
  double d = INFINITY;
  for (int k = 0; k < P->n; k++) {
    const int    l = (k + 1) % P->n;
    const double e = sph_segment_distance(P->x[k], P->y[k], P->x[l], P->y[l], x, y);
    if (e < d) d = e;
  }
  return sph_polygon_contains(P, x, y) ? -d : d;
}
/* Signed distance from (x, y) to the polygon's wet edges (negative inside the solid; the edges it shares with
   another solid are not wet, so a point is never sent out through a seam into its neighbour) and the unit normal n
   pointing out of the solid there: from the nearest point towards (x, y) outside, away from it inside; on the edge
   itself, its outward normal. INFINITY without wet edges. */
static inline double sph_polygon_nearest(const SPHPolygon *P, double x, double y, double n[2])
{
  const double sgn  = sph_polygon_area2(P) > 0 ? 1.0 : -1.0; /* outward normal of edge e: sgn (ey, -ex) / |e| */
  double       best = INFINITY, qx = x, qy = y, ex = 1, ey = 0;
  for (int k = 0; k < P->n; k++) {
    const int l = (k + 1) % P->n;
    if (!P->wet[k]) continue;
    const double ax = P->x[k], ay = P->y[k], bx = P->x[l] - ax, by = P->y[l] - ay, L2 = bx * bx + by * by;
    double       t  = L2 > 0 ? ((x - ax) * bx + (y - ay) * by) / L2 : 0.0;
    t               = t < 0 ? 0 : (t > 1 ? 1 : t);
    const double px = ax + t * bx, py = ay + t * by, d2 = (x - px) * (x - px) + (y - py) * (y - py);
    if (d2 < best) {
      best = d2;
      qx   = px;
      qy   = py;
      ex   = bx;
      ey   = by;
    }
  }
  if (best == INFINITY) {
    n[0] = 0;
    n[1] = 1;
    return INFINITY;
  }
  {
    const int    in = sph_polygon_contains(P, x, y);
    const double d = sqrt(best), s = in ? -1.0 : 1.0;
    if (d > 1e-12 * (1.0 + fabs(x) + fabs(y))) {
      n[0] = s * (x - qx) / d;
      n[1] = s * (y - qy) / d;
    } else {
      const double L = sqrt(ex * ex + ey * ey);
      n[0]           = L > 0 ? sgn * ey / L : 0.0;
      n[1]           = L > 0 ? -sgn * ex / L : 1.0;
    }
    return s * d;
  }
}

/* The polygon's bounding box {x0, x1, y0, y1}. */
static inline void sph_polygon_box(const SPHPolygon *P, double box[4])
{
  box[0] = box[2] = INFINITY;
  box[1] = box[3] = -INFINITY;
  for (int k = 0; k < P->n; k++) {
    box[0] = fmin(box[0], P->x[k]);
    box[1] = fmax(box[1], P->x[k]);
    box[2] = fmin(box[2], P->y[k]);
    box[3] = fmax(box[3], P->y[k]);
  }
}

/* A rectangle [x0, x1] x [y0, y1] as a counter-clockwise polygon, every edge wet: its edges in order are the
   bottom, the right, the top and the left. */
static inline void sph_polygon_rect(double x0, double y0, double x1, double y1, SPHPolygon *P)
{
  P->n    = 4;
  P->x[0] = x0;
  P->y[0] = y0;
  P->x[1] = x1;
  P->y[1] = y0;
  P->x[2] = x1;
  P->y[2] = y1;
  P->x[3] = x0;
  P->y[3] = y1;
  for (int k = 0; k < 4; k++) P->wet[k] = 1;
}
enum { SPH_RECT_BOTTOM = 0, SPH_RECT_RIGHT = 1, SPH_RECT_TOP = 2, SPH_RECT_LEFT = 3 };

/* Orientation of c about the line a-b: > 0 left, < 0 right. */
static inline double sph_orient(double ax, double ay, double bx, double by, double cx, double cy)
{
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

/* Whether the interiors of A and B meet (touching along an edge or at a corner does not count), and a point where
   (*x, *y): edges that cross properly, a vertex of one strictly inside the other, or a point just inside an edge of
   one that lies inside the other (identical or nested outlines). */
static inline int sph_polygons_overlap(const SPHPolygon *A, const SPHPolygon *B, double *x, double *y)
{
  const SPHPolygon *P[2] = {A, B};
  for (int k = 0; k < A->n; k++) {
    const int ka = (k + 1) % A->n;
    for (int l = 0; l < B->n; l++) {
      const int    lb = (l + 1) % B->n;
      const double o1 = sph_orient(A->x[k], A->y[k], A->x[ka], A->y[ka], B->x[l], B->y[l]),
                   o2 = sph_orient(A->x[k], A->y[k], A->x[ka], A->y[ka], B->x[lb], B->y[lb]);
      const double o3 = sph_orient(B->x[l], B->y[l], B->x[lb], B->y[lb], A->x[k], A->y[k]),
                   o4 = sph_orient(B->x[l], B->y[l], B->x[lb], B->y[lb], A->x[ka], A->y[ka]);
      if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) {
        const double t = o3 / (o3 - o4);
        *x             = A->x[k] + t * (A->x[ka] - A->x[k]);
        *y             = A->y[k] + t * (A->y[ka] - A->y[k]);
        return 1;
      }
    }
  }
  for (int w = 0; w < 2; w++) {
    const SPHPolygon *S = P[w], *O = P[1 - w];
    const double      sgn = sph_polygon_area2(S) > 0 ? 1.0 : -1.0;
    for (int k = 0; k < S->n; k++) {
      const int    l  = (k + 1) % S->n;
      const double ex = S->x[l] - S->x[k], ey = S->y[l] - S->y[k], L = sqrt(ex * ex + ey * ey), eps = 1e-6 * L;
      const double mx = 0.5 * (S->x[k] + S->x[l]) - sgn * ey / L * eps,
                   my = 0.5 * (S->y[k] + S->y[l]) + sgn * ex / L * eps;
      if (sph_polygon_signed_distance(O, S->x[k], S->y[k]) < -eps) {
        *x = S->x[k];
        *y = S->y[k];
        return 1;
      }
      if (L > 0 && sph_polygon_contains(O, mx, my) && sph_polygon_signed_distance(O, mx, my) < -0.5 * eps) {
        *x = mx;
        *y = my;
        return 1;
      }
    }
  }
  return 0;
}
#endif
