/* The pair interactions of the SPH sums, as pure functions of two particles' values (in the manner of SWIFT's
   hydro_iact.h): they know nothing of cell lists, ranks or slots. A caller visits each pair once and passes the
   two particles' accumulators; a one-sided sum passes a scratch accumulator for j.
   - sph_iact_rates: seed eq. 4 (continuity and momentum, Monaghan's artificial viscosity Pi_ij), with density
     diffusion and the kernel gradient correction as options beyond the seed;
   - sph_iact_correction and sph_correction_finish: the kernel gradient correction matrix (Bonet & Lok 1999). */
#ifndef SPHWAVE_IACT_H
#define SPHWAVE_IACT_H
#include "sph_particles.h"
#include "sph_kernel.h"
#include "sph_diffusion.h"

/* What the sums read of one particle. */
typedef struct {
  PetscReal  vx, vy, rho, p, m;
  PetscInt64 kind;  /* 64 bits: the vector loop compares it in a lane (sph_iact4.h) */
  PetscReal  pr, V; /* p / rho^2 and m / rho, per particle rather than per pair: sph_part_derive */
} SPHPart;

/* The values a pair reads that depend on one particle only, computed once per evaluation (the same expressions as
   per pair, so the sums are bit for bit the same). */
static inline void sph_part_derive(SPHPart *a)
{
  a->pr = a->p / (a->rho * a->rho);
  a->V  = a->m / a->rho;
}

/* What the sums accumulate for one particle: drho/dt, dv/dt (pressure and viscous parts) and
   mu = max_j h|v_ij.r_ij|/(r_ij^2 + eta^2), which sets the viscous time-step criterion. */
typedef struct {
  PetscReal drho, ax, ay, mu;
} SPHRate;

/* Constants of the pair sums, derived once per evaluation from the parameters. */
typedef struct {
  PetscReal h, eta2;              /* eta^2 = 0.01 h^2 */
  PetscReal alpha_c0[2], beta[2]; /* viscosity Pi = (-alpha c0 mu + beta mu^2) / rho_bar; [1] fluid-boundary pairs */
  PetscReal nu4[2];               /* laminar viscosity: 4 nu; [1] fluid-boundary pairs */
  PetscReal dcoef, hydro[2];      /* diffusion: 2 delta h c0; rho0/c0^2 (-f) for the hydrostatic part */
  PetscReal hk[2];                /* its slope at the pair's density: hk[0] + hk[1] (rho_i + rho_j) (sph_diffusion.h) */
  PetscReal kf[6];                /* the kernel's constants: sph_kernel_f_r2 */
} SPHIactConsts;

/* One pair of eq. 4, dx = x_i - x_j, r2 = |dx|^2 < 4 h^2. visc, diff and kgc are compile-time constants at each
   call site, so a variant without viscosity, diffusion or correction has none of their code. visc: bit 1
   Monaghan's Pi_ij, bit 2 the laminar term of Lo & Shao (2002), m_j 4 nu r.grad W / ((rho_i + rho_j)(r^2 + eta^2))
   v_ij, on the uncorrected gradient as in DualSPHysics. diff: 0 none,
   1 Molteni-Colagrossi, 2 with Fourtakas' hydrostatic correction. Li, Lj: correction matrices (Lxx, Lxy, Lyy),
   read only with kgc. Boundary-boundary pairs contribute nothing (rigid walls). pi and pj carry sph_part_derive's
   values. */
static inline __attribute__((always_inline)) void sph_iact_rates(const SPHIactConsts *c, const SPHPart *pi,
                                                                 const SPHPart *pj, const PetscReal *Li,
                                                                 const PetscReal *Lj, PetscReal dx, PetscReal dy,
                                                                 PetscReal r2, SPHRate *ri, SPHRate *rj, const int visc,
                                                                 const int diff, const int kgc)
{
  if (pi->kind != SPH_KIND_FLUID && pj->kind != SPH_KIND_FLUID) return;
  const PetscReal F  = sph_kernel_f_r2(r2, c->kf);
  const PetscReal gx = F * dx, gy = F * dy; /* grad_i W_ij */
  PetscReal       Gx = gx, Gy = gy;         /* the gradient in the momentum equation: corrected by (L_i + L_j)/2 */
  if (kgc) {
    Gx = 0.5 * ((Li[0] + Lj[0]) * gx + (Li[1] + Lj[1]) * gy);
    Gy = 0.5 * ((Li[1] + Lj[1]) * gx + (Li[2] + Lj[2]) * gy);
  }
  const PetscReal vx = pi->vx - pj->vx, vy = pi->vy - pj->vy;
  const PetscReal vg = vx * gx + vy * gy, vr = vx * dx + vy * dy;
  const PetscReal rhoi = pi->rho, rhoj = pj->rho, mi = pi->m, mj = pj->m;
  const PetscReal muij = c->h * vr / (r2 + c->eta2);
  PetscReal       P    = pi->pr + pj->pr;

  const int b = pi->kind != SPH_KIND_FLUID || pj->kind != SPH_KIND_FLUID;
  if (visc & 1) { /* computed for every pair and kept for approaching ones: a select rather than a 50/50 branch */
    const PetscReal Pv = P + (-c->alpha_c0[b] * muij + c->beta[b] * muij * muij) * 2.0 / (rhoi + rhoj);
    P                  = sph_select(vr < 0, Pv, P);
  }
  ri->drho += mj * vg;
  rj->drho += mi * vg;
  if (diff && pi->kind == SPH_KIND_FLUID && pj->kind == SPH_KIND_FLUID) {
    const PetscReal dh = diff == 2 ? (c->hydro[0] * dx + c->hydro[1] * dy) * (c->hk[0] + c->hk[1] * (rhoi + rhoj))
                                   : 0.0; /* rho^H_j - rho^H_i */
    ri->drho += sph_diffusion_rate_v(c->dcoef, rhoi, rhoj, pj->V, dh, F, r2, c->eta2);
    rj->drho += sph_diffusion_rate_v(c->dcoef, rhoj, rhoi, pi->V, -dh, F, r2, c->eta2);
  }
  ri->ax -= mj * P * Gx;
  ri->ay -= mj * P * Gy;
  rj->ax += mi * P * Gx;
  rj->ay += mi * P * Gy;
  if (visc & 2) {
    const PetscReal K = c->nu4[b] * F * r2 / ((rhoi + rhoj) * (r2 + c->eta2)); /* F < 0: v_i relaxes towards v_j */
    ri->ax += mj * K * vx;
    ri->ay += mj * K * vy;
    rj->ax -= mi * K * vx;
    rj->ay -= mi * K * vy;
  }
  {
    const PetscReal amu = PetscAbsReal(muij);
    if (amu > ri->mu) ri->mu = amu;
    if (amu > rj->mu) rj->mu = amu;
  }
}

/* One fluid-boundary pair of the wall extrapolation (Adami, Hu & Adams 2012, eq. 27): adds to the boundary
   particle's sums num = sum_f W_bf (p_f + rho_f f.(r_b - r_f)) and den = sum_f W_bf; dx = x_b - x_f, f the body
   force per unit mass less the wall's own acceleration (g - a_w in their notation). */
static inline __attribute__((always_inline)) void sph_iact_wall(int kernel, PetscReal h, const PetscReal f[2],
                                                                PetscReal pf, PetscReal rhof, PetscReal dx,
                                                                PetscReal dy, PetscReal r2, PetscReal *num,
                                                                PetscReal *den)
{
  const PetscReal W = sph_kern_w(kernel, PetscSqrtReal(r2), h);
  *num += W * (pf + rhof * (f[0] * dx + f[1] * dy));
  *den += W;
}

/* The boundary particle's pressure from its sums: the Shepard mean, never below 0 so that a wall never pulls the
   fluid in; 0 without fluid around. */
static inline PetscReal sph_wall_pressure(PetscReal num, PetscReal den) { return den > 0 && num > 0 ? num / den : 0.0; }

/* One pair of the correction sums M_i = sum_j V_j (r_j - r_i) (x) grad_i W_ij (Mxx, Mxy, Myy) and the kernel sum
   G_i = sum_j V_j W_ij, V = m/rho. Pairs of two boundary particles are skipped: boundaries keep L = I. */
static inline __attribute__((always_inline)) void sph_iact_correction(int kernel, PetscReal h, const SPHPart *pi,
                                                                      const SPHPart *pj, PetscReal dx, PetscReal dy,
                                                                      PetscReal r2, PetscReal *Mi, PetscReal *Mj,
                                                                      PetscReal *Gi, PetscReal *Gj)
{
  if (pi->kind != SPH_KIND_FLUID && pj->kind != SPH_KIND_FLUID) return;
  const PetscReal r = PetscSqrtReal(r2), F = sph_kern_f(kernel, r, h), W = sph_kern_w(kernel, r, h);
  const PetscReal Vi = pi->m / pi->rho, Vj = pj->m / pj->rho;
  const PetscReal axx = -F * dx * dx, axy = -F * dx * dy, ayy = -F * dy * dy; /* (r_j - r_i) (x) grad_i W_ij */
  Mi[0] += Vj * axx;
  Mi[1] += Vj * axy;
  Mi[2] += Vj * ayy;
  Mj[0] += Vi * axx;
  Mj[1] += Vi * axy;
  Mj[2] += Vi * ayy;
  *Gi += Vj * W;
  *Gj += Vi * W;
}

/* Turns the summed M of particle i into L_i = M^-1 in place: the full correction inside the fluid, none at the
   free surface and on boundaries (their support is cut off), blended in between by the kernel sum, G plus the
   particle's own V W(0), from 0.7 to 0.95. */
static inline void sph_correction_finish(PetscReal *M, PetscReal G, const SPHPart *pi, int kernel, PetscReal h)
{
  const PetscReal gam = G + pi->m / pi->rho * sph_kern_w(kernel, 0.0, h), det = M[0] * M[2] - M[1] * M[1];
  PetscReal       w = pi->kind == SPH_KIND_FLUID && det > 0 ? (gam - 0.7) / 0.25 : 0.0;
  w                 = w < 0 ? 0 : (w > 1 ? 1 : w);
  {
    const PetscReal ixx = w > 0 ? M[2] / det : 1, ixy = w > 0 ? -M[1] / det : 0, iyy = w > 0 ? M[0] / det : 1;
    M[0] = (1 - w) + w * ixx;
    M[1] = w * ixy;
    M[2] = (1 - w) + w * iyy;
  }
}
#endif
