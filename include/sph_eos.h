/* Tait equation of state, seed eq. 5: p = B ((rho/rho0)^gamma - 1). Pure functions. */
#ifndef SPHWAVE_EOS_H
#define SPHWAVE_EOS_H
#include <math.h>

/* gamma = 7 is by far the common case: an integer power is several times cheaper than pow(). */
static inline double sph_eos_pressure(double rho, double rho0, double B, double gamma)
{
  const double r = rho / rho0;
  if (gamma == 7.0) {
    const double r2 = r * r, r3 = r2 * r;
    return B * (r3 * r3 * r - 1.0);
  }
  return B * (pow(r, gamma) - 1.0);
}

/* Inverse: the density that gives pressure p (used for the hydrostatic start). */
static inline double sph_eos_density(double p, double rho0, double B, double gamma)
{
  return rho0 * pow(1.0 + p / B, 1.0 / gamma);
}

/* c = sqrt(dp/drho) = sqrt(gamma B / rho0 (rho/rho0)^(gamma-1)). */
static inline double sph_eos_sound_speed(double rho, double rho0, double B, double gamma)
{
  return sqrt(gamma * B / rho0 * pow(rho / rho0, gamma - 1.0));
}

/* B = coef * rho0 g H / gamma, the seed's choice with coef = 200 (c0 = sqrt(coef g H)). */
static inline double sph_eos_tait_b(double coef, double rho0, double g, double H, double gamma)
{
  return coef * rho0 * g * H / gamma;
}
#endif
