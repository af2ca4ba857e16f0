/* Run-up as the waterline of the connected water body: the film's thickness at stations along a plane beach, and
   the highest point reached from the toe through stations whose film is at least a stated thickness. Beside it,
   runup.csv keeps the highest fluid particle within two spacings of the slope, which a lone particle sets.
   Pure functions of their arguments (no MPI, no PETSc): the caller sums the stations over the ranks. */
#ifndef SPHWAVE_RUNUP_H
#define SPHWAVE_RUNUP_H
#include <math.h>

/* The 1-D cubic spline (support 2 hs, weight 2/(3 hs) at 0) that spreads a particle's area along the slope: with
   hs the particle spacing its sum over a row of particles one spacing apart is exactly 1, so a layer of particles
   one spacing thick reads one spacing. */
static inline double sph_runup_w1(double r, double hs)
{
  const double q = fabs(r) / hs;
  if (q >= 2.0) return 0.0;
  if (q >= 1.0) return (2.0 - q) * (2.0 - q) * (2.0 - q) / (6.0 * hs);
  return (2.0 / 3.0 - q * q + 0.5 * q * q * q) / hs;
}

/* A point (x, y) in the beach's coordinates: s along the slope from the toe (x_toe, y_toe), n along its upward
   normal; slope = tan(beta). */
static inline void sph_runup_coords(double x, double y, double x_toe, double y_toe, double slope, double *s, double *n)
{
  const double c = 1.0 / sqrt(1.0 + slope * slope), dx = x - x_toe, dy = y - y_toe;
  *s = (dx + slope * dy) * c;
  *n = (dy - slope * dx) * c;
}

/* Adds one particle of area V at (s, n) to the film thickness of the stations s_k = k ds, k in [0, nst): only a
   particle within cap of the slope counts (a jet or a drop above the film does not). */
static inline void sph_runup_add(double *film, int nst, double ds, double hs, double cap, double s, double n, double V)
{
  if (n > cap) return;
  int k0 = (int)ceil((s - 2.0 * hs) / ds), k1 = (int)floor((s + 2.0 * hs) / ds);
  if (k0 < 0) k0 = 0;
  if (k1 > nst - 1) k1 = nst - 1;
  for (int k = k0; k <= k1; k++) film[k] += V * sph_runup_w1(s - k * ds, hs);
}

/* The waterline: going up from station 0 (under water), the position along the slope where the film first thins
   below thick, linear between the last station at or above it and the first below; -1 if station 0 is already
   thinner, the last station's position if the film never thins. */
static inline double sph_runup_waterline(const double *film, int nst, double ds, double thick)
{
  if (nst < 1 || film[0] < thick) return -1.0;
  for (int k = 1; k < nst; k++)
    if (film[k] < thick) return (k - 1 + (film[k - 1] - thick) / (film[k - 1] - film[k])) * ds;
  return (nst - 1) * ds;
}
#endif
