/* Cubic spline kernel of Monaghan & Lattanzio (1985), seed eq. 6, 2-D normalisation 10/(7 pi h^2), support 2h.
   Pure functions: no MPI, no PETSc objects, so unit tests call them directly. */
#ifndef SPHWAVE_KERNEL_H
#define SPHWAVE_KERNEL_H
#include <math.h>
#include <stdint.h>
#include <string.h>

static inline double sph_kernel_sigma(double h) { return 10.0 / (7.0 * M_PI * h * h); }

/* W(r, h) of eq. 6. */
static inline double sph_kernel_w(double r, double h)
{
  const double q = r / h, s = sph_kernel_sigma(h);
  if (q < 1.0) return s * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
  if (q < 2.0) { const double t = 2.0 - q; return 0.25 * s * t * t * t; }
  return 0.0;
}

/* dW/dr. */
static inline double sph_kernel_dwdr(double r, double h)
{
  const double q = r / h, s = sph_kernel_sigma(h);
  if (q < 1.0) return s / h * (-3.0 * q + 2.25 * q * q);
  if (q < 2.0) { const double t = 2.0 - q; return -0.75 * s / h * t * t; }
  return 0.0;
}

/* F(r) = (1/r) dW/dr, so grad_i W_ij = F(r_ij) (r_i - r_j). Written without the division for q < 1 so that it is
   finite at r = 0; callers pass r > 0 for q >= 1 (guaranteed since then r >= h). */
static inline double sph_kernel_f(double r, double h)
{
  const double q = r / h, s = sph_kernel_sigma(h);
  if (q < 1.0) return s / (h * h) * (-3.0 + 2.25 * q);
  if (q < 2.0) { const double t = 2.0 - q; return -0.75 * s / h * t * t / r; }
  return 0.0;
}
/* F from r^2 as the pair sums use it, constants computed once (sph_kernel_f_consts): kf = {sigma / h^2,
   -0.75 sigma / h, 1 / h, h^2}. The branch tests r^2 rather than q, so it is decided without waiting for the square
   root, and q = r (1/h) saves a division: the same function as sph_kernel_f to a few ulp, not the same bits. */
static inline void sph_kernel_f_consts(double h, double kf[4])
{
  const double s = sph_kernel_sigma(h);
  kf[0] = s / (h * h);
  kf[1] = -0.75 * s / h;
  kf[2] = 1.0 / h;
  kf[3] = h * h;
}

/* c ? a : b without a branch (the compiler turns a plain ?: of two computed values back into one): for choices
   the branch predictor cannot learn, such as which piece of the kernel a pair falls in. */
static inline double sph_select(int c, double a, double b)
{
  uint64_t ua, ub;
  const uint64_t m = (uint64_t)0 - (uint64_t)(c != 0);
  double         r;
  memcpy(&ua, &a, sizeof ua);
  memcpy(&ub, &b, sizeof ub);
  ua = (ua & m) | (ub & ~m);
  memcpy(&r, &ua, sizeof r);
  return r;
}

static inline double sph_kernel_f_r2(double r2, const double kf[4])
{
  const double r = sqrt(r2), q = r * kf[2], t = 2.0 - q;
  const double inner = kf[0] * (-3.0 + 2.25 * q), outer = kf[1] * t * t / r;
  return sph_select(r2 < kf[3], inner, sph_select(q < 2.0, outer, 0.0));
}
/* The share of the kernel's weight in a wall of `rows` rows that a particle on the first fluid row sees, of what
   a wall as deep as the support would give: walls continue the lattice (spacing dx, h = hcoef dx), the first wall
   row a spacing from the particle. 0.96 for 1 row at h = 1.3 dx, 0.975 for 2 rows at h = 2 dx, 0.73 for 1 row. */
static inline double sph_kernel_wall_share(double hcoef, int rows)
{
  double in = 0, all = 0;
  for (int j = 1; j <= (int)ceil(2 * hcoef); j++) {
    double row = 0;
    for (int i = -(int)ceil(2 * hcoef); i <= (int)ceil(2 * hcoef); i++) row += sph_kernel_w(sqrt((double)(i * i + j * j)), hcoef);
    all += row;
    if (j <= rows) in += row;
  }
  return all > 0 ? in / all : 1.0;
}
#endif
