/* Predictor-corrector of Monaghan (1994), seed eqs. 7-10, for dq/dt = -gamma q + F.
   Predictor and corrector share one formula (eqs. 8, 9) and differ only in which F they are given. */
#ifndef SPHWAVE_INTEGRATOR_H
#define SPHWAVE_INTEGRATOR_H

/* q^{n+1/2} = (q^n + dt/2 F) / (1 + gamma dt/2): eq. 8 with F = F^n, eq. 9 with F = F^{n+1/2}. */
static inline double sph_pc_half(double qn, double F, double gamma, double dt)
{
  return (qn + 0.5 * dt * F) / (1.0 + 0.5 * gamma * dt);
}

/* q^{n+1} = 2 q^{n+1/2} - q^n, eq. 10. */
static inline double sph_pc_final(double qhalf, double qn) { return 2.0 * qhalf - qn; }
#endif
