/* Particle shifting beyond the seed (-sph_shift): after each step a fluid particle moves a little down the gradient of
   the particle concentration, which keeps the particles evenly spread where the flow would string them out or
   cluster them (the noise that a wave's pressure loses its height to). The displacement is Skillen et al.'s (2013)
   form of Lind et al. (2012), as DualSPHysics has it: dr = -A h |v| dt grad C, grad C = sum_j V_j grad_i W_ij.
   At the free surface grad C points into the water only because the kernel is cut off there, so only its part along
   the surface is kept (Lind et al.'s free-surface treatment): the surface is found, and its normal taken, from the
   smallest eigenvalue of M = sum_j V_j (r_j - r_i) (x) grad_i W_ij and its eigenvector (Marrone et al. 2010: 1
   inside the fluid, about 1/2 on a flat surface, near 0 for a lone particle). Pure functions: no MPI, no PETSc. */
#ifndef SPHWAVE_SHIFT_H
#define SPHWAVE_SHIFT_H
#include <math.h>
#include "sph_kernel.h"

/* The sums per particle: grad C (2), M (Mxx, Mxy, Myy), and the gradients of vx, vy and rho over the fluid
   neighbours (2 each) that carry a shifted particle's values to where it goes. */
enum { SPH_SHIFT_SUMS = 11 };

/* One pair of the shifting sums, dx = x_i - x_j, F = (1/r) dW/dr, Vi, Vj = m/rho: for i and for j, grad C =
   sum V grad_i W_ij (grad_j W_ji = -grad_i W_ij), M = sum V (r_j - r_i) (x) grad_i W_ij (the same term for both),
   and, when both are fluid (fluid != 0), grad f = sum V (f_j - f_i) grad_i W_ij for f = vx, vy, rho (the same sign
   for both). fi, fj: (vx, vy, rho). */
static inline void sph_iact_shift(double F, double dx, double dy, double Vi, double Vj, int fluid, const double fi[3],
                                  const double fj[3], double si[SPH_SHIFT_SUMS], double sj[SPH_SHIFT_SUMS])
{
  const double gx = F * dx, gy = F * dy, axx = -F * dx * dx, axy = -F * dx * dy, ayy = -F * dy * dy;
  si[0] += Vj * gx;
  si[1] += Vj * gy;
  si[2] += Vj * axx;
  si[3] += Vj * axy;
  si[4] += Vj * ayy;
  sj[0] -= Vi * gx;
  sj[1] -= Vi * gy;
  sj[2] += Vi * axx;
  sj[3] += Vi * axy;
  sj[4] += Vi * ayy;
  if (fluid)
    for (int k = 0; k < 3; k++) {
      const double df = fj[k] - fi[k];
      si[5 + 2 * k] += Vj * df * gx;
      si[6 + 2 * k] += Vj * df * gy;
      sj[5 + 2 * k] += Vi * df * gx;
      sj[6 + 2 * k] += Vi * df * gy;
    }
}

/* A shifted particle's values at its new place, to first order (Lind et al. 2012): f += dr . grad f, the gradient
   corrected by M^-1 where M is well conditioned (smallest eigenvalue over 1/2: exact for a linear field), raw where
   the support is cut off. */
static inline void sph_shift_carry(const double s[SPH_SHIFT_SUMS], const double dr[2], double *vx, double *vy,
                                   double *rho)
{
  const double a = s[2], b = s[3], d = s[4], det = a * d - b * b, m = 0.5 * (a + d),
               lam = m - sqrt(0.25 * (a - d) * (a - d) + b * b);
  double e[2]      = {dr[0], dr[1]}; /* dr . M^-1 (M symmetric) */
  if (lam > 0.5 && det > 0) {
    e[0] = (d * dr[0] - b * dr[1]) / det;
    e[1] = (-b * dr[0] + a * dr[1]) / det;
  }
  *vx += e[0] * s[5] + e[1] * s[6];
  *vy += e[0] * s[7] + e[1] * s[8];
  *rho += e[0] * s[9] + e[1] * s[10];
}

/* The smallest eigenvalue of M's symmetric part and its unit eigenvector n. */
static inline double sph_shift_surface(const double s[5], double n[2])
{
  const double a = s[2], b = s[3], d = s[4], m = 0.5 * (a + d), q = sqrt(0.25 * (a - d) * (a - d) + b * b), lam = m - q;
  /* (M - lam I) n = 0: take the larger of its two rows' perpendiculars, which is well conditioned */
  double nx = b, ny = lam - a;
  if (fabs(a - d) < 1e-300 && fabs(b) < 1e-300) {
    nx = 0;
    ny = 1;
  } /* isotropic: any direction */
  else if (nx * nx + ny * ny < (lam - d) * (lam - d) + b * b) {
    nx = lam - d;
    ny = b;
  }
  {
    const double l = sqrt(nx * nx + ny * ny);
    n[0]           = l > 0 ? nx / l : 0;
    n[1]           = l > 0 ? ny / l : 1;
  }
  return lam;
}

/* The displacement dr of a fluid particle with speed |v| over the step dt from its sums s (sph_iact_shift), A the
   coefficient (DualSPHysics' 2), h the smoothing length; s: the particle's sums (its first 5 entries). fs: the
   surface's threshold on the smallest eigenvalue: below fs only the part of the shift along the surface is kept, above
   fs + 0.2 all of it, blended in between; a particle whose eigenvalue is under 0.2 (a splash, a lone drop) is not
   shifted. */
static inline void sph_shift_displacement(double A, double h, double speed, double dt, const double s[5], double fs,
                                          double dr[2])
{
  double       n[2];
  const double lam = sph_shift_surface(s, n), c = -A * h * speed * dt;
  double       w = (lam - fs) / 0.2;
  dr[0] = dr[1] = 0;
  if (lam < 0.2) return;
  w = w < 0 ? 0 : (w > 1 ? 1 : w);
  {
    const double gn = s[0] * n[0] + s[1] * n[1]; /* grad C's normal part, kept only inside the fluid */
    dr[0]           = c * (s[0] - (1 - w) * gn * n[0]);
    dr[1]           = c * (s[1] - (1 - w) * gn * n[1]);
  }
}
#endif
