/* Cubic spline kernel of Monaghan & Lattanzio (1985), seed eq. 6, 2-D normalisation 10/(7 pi h^2), support 2h.
   Pure functions: no MPI, no PETSc objects, so unit tests call them directly. */
#ifndef SPHWAVE_KERNEL_H
#define SPHWAVE_KERNEL_H
#include <math.h>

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
/* F with its constants computed once: kf[0] = sigma / h^2, kf[1] = -0.75 sigma / h (sph_kernel_f_consts); the
   same operations in the same order as sph_kernel_f, so the same bits. */
static inline void sph_kernel_f_consts(double h, double kf[2])
{
  const double s = sph_kernel_sigma(h);
  kf[0] = s / (h * h);
  kf[1] = -0.75 * s / h;
}

static inline double sph_kernel_f_pre(double r, double h, const double kf[2])
{
  const double q = r / h;
  if (q < 1.0) return kf[0] * (-3.0 + 2.25 * q);
  if (q < 2.0) { const double t = 2.0 - q; return kf[1] * t * t / r; }
  return 0.0;
}
#endif
