/* Density diffusion in the continuity equation (Molteni & Colagrossi 2009), an option beyond the seed's scheme:
   drho_i/dt += 2 delta h c0 sum_j (rho_j - rho_i - rho^H_ji) (-F_ij) r_ij^2/(r_ij^2 + eta^2) m_j/rho_j,
   with grad_i W_ij = F_ij (r_i - r_j), F_ij <= 0, so density flows from dense to light particles. rho^H_ji is the
   hydrostatic part of rho_j - rho_i (Fourtakas et al. 2019), which the plain term would otherwise diffuse away and
   so let the bed pressure drift; linearised, rho^H_ji = (rho0/c0^2) (-f . (r_i - r_j)) with f the body force
   (exact to (rho0 g 2h / B)^2 ~ 1e-8). Pure function of the pair. */
#ifndef SPHWAVE_DIFFUSION_H
#define SPHWAVE_DIFFUSION_H

/* coef = 2 delta h c0; F = (1/r) dW/dr at r; drho_h = rho^H_j - rho^H_i (0 without the correction). */
static inline double sph_diffusion_rate(double coef, double rho_i, double rho_j, double m_j, double drho_h, double F, double r2, double eta2)
{
  return coef * (rho_j - rho_i - drho_h) * (-F) * (r2 / (r2 + eta2)) * (m_j / rho_j);
}

/* The same with j's volume V_j = m_j / rho_j computed beforehand (bit for bit the same value). */
static inline double sph_diffusion_rate_v(double coef, double rho_i, double rho_j, double V_j, double drho_h, double F, double r2, double eta2)
{
  return coef * (rho_j - rho_i - drho_h) * (-F) * (r2 / (r2 + eta2)) * V_j;
}
#endif
