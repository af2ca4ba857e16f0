#include "sph_forces.h"
#include "sph_diffusion.h"
#include "sph_eos.h"
#include "sph_kernel.h"
#include "sph_pairloop.h"
#include "sph_scene.h"

typedef struct {
  const PetscReal *vx, *vy, *rho, *p, *m;
  const PetscInt  *kind;
  PetscReal       *drho, *ax, *ay, *mu;
  PetscReal        h, eta2, alpha_c0[2], beta[2]; /* viscosity: Pi = (-alpha c0 mu + beta mu^2) / rho_bar; [1] fluid-boundary */
  PetscReal        dcoef, hydro[2];        /* diffusion: 2 delta h c0; rho0/c0^2 (-f) for the hydrostatic part */
  const PetscReal *L;                      /* kernel gradient correction per slot (Lxx, Lxy, Lyy) */
} RateCtx;

/* One pair of eq. 4; visc and diff are compile-time constants at each call site, so a variant without viscosity
   or density diffusion has none of their code. diff: 0 none, 1 Molteni-Colagrossi, 2 with Fourtakas' correction. */
static inline __attribute__((always_inline)) void PairRates(RateCtx *c, PetscInt i, PetscInt j, PetscReal dx, PetscReal dy, PetscReal r2, const int visc, const int diff, const int kgc)
{
  if (c->kind[i] != SPH_KIND_FLUID && c->kind[j] != SPH_KIND_FLUID) return;
  const PetscReal r = PetscSqrtReal(r2), F = sph_kernel_f(r, c->h);
  const PetscReal gx = F * dx, gy = F * dy; /* grad_i W_ij */
  PetscReal       Gx = gx, Gy = gy;         /* the gradient in the momentum equation: corrected by (L_i + L_j)/2 */
  if (kgc) {
    const PetscReal *Li = &c->L[3 * i], *Lj = &c->L[3 * j];
    Gx = 0.5 * ((Li[0] + Lj[0]) * gx + (Li[1] + Lj[1]) * gy);
    Gy = 0.5 * ((Li[1] + Lj[1]) * gx + (Li[2] + Lj[2]) * gy);
  }
  const PetscReal vx = c->vx[i] - c->vx[j], vy = c->vy[i] - c->vy[j];
  const PetscReal vg = vx * gx + vy * gy, vr = vx * dx + vy * dy;
  const PetscReal ri = c->rho[i], rj = c->rho[j], mi = c->m[i], mj = c->m[j];
  const PetscReal muij = c->h * vr / (r2 + c->eta2);
  PetscReal       P = c->p[i] / (ri * ri) + c->p[j] / (rj * rj);

  if (visc && vr < 0) {
    const int b = c->kind[i] != SPH_KIND_FLUID || c->kind[j] != SPH_KIND_FLUID;
    P += (-c->alpha_c0[b] * muij + c->beta[b] * muij * muij) * 2.0 / (ri + rj);
  }
  c->drho[i] += mj * vg;
  c->drho[j] += mi * vg;
  if (diff && c->kind[i] == SPH_KIND_FLUID && c->kind[j] == SPH_KIND_FLUID) {
    const PetscReal dh = diff == 2 ? c->hydro[0] * dx + c->hydro[1] * dy : 0.0; /* rho^H_j - rho^H_i */
    c->drho[i] += sph_diffusion_rate(c->dcoef, ri, rj, mj, dh, F, r2, c->eta2);
    c->drho[j] += sph_diffusion_rate(c->dcoef, rj, ri, mi, -dh, F, r2, c->eta2);
  }
  c->ax[i] -= mj * P * Gx;
  c->ay[i] -= mj * P * Gy;
  c->ax[j] += mi * P * Gx;
  c->ay[j] += mi * P * Gy;
  {
    const PetscReal amu = PetscAbsReal(muij);
    if (amu > c->mu[i]) c->mu[i] = amu;
    if (amu > c->mu[j]) c->mu[j] = amu;
  }
}

/* One instantiation of the generic pair loop per (viscosity, diffusion, correction) variant. */
#define SPH_SUMS(NAME, VISC, DIFF, KGC) \
  static inline __attribute__((always_inline)) void Pair##NAME(void *ctx, PetscInt i, PetscInt j, PetscReal dx, PetscReal dy, PetscReal r2) \
  { \
    PairRates((RateCtx *)ctx, i, j, dx, dy, r2, VISC, DIFF, KGC); \
  } \
  static void Sums##NAME(const CellList *cl, PetscReal rc2, RateCtx *c) { CellListForEachPair(cl, rc2, c, Pair##NAME); }
SPH_SUMS(Inviscid, 0, 0, 0)
SPH_SUMS(Viscous, 1, 0, 0)
SPH_SUMS(InviscidMC, 0, 1, 0)
SPH_SUMS(ViscousMC, 1, 1, 0)
SPH_SUMS(InviscidMCH, 0, 2, 0)
SPH_SUMS(ViscousMCH, 1, 2, 0)
SPH_SUMS(InviscidK, 0, 0, 1)
SPH_SUMS(ViscousK, 1, 0, 1)
SPH_SUMS(InviscidMCK, 0, 1, 1)
SPH_SUMS(ViscousMCK, 1, 1, 1)
SPH_SUMS(InviscidMCHK, 0, 2, 1)
SPH_SUMS(ViscousMCHK, 1, 2, 1)
#undef SPH_SUMS

/* ---- kernel gradient correction (Bonet & Lok 1999), an option beyond the seed: L_i = M_i^-1 with
   M_i = sum_j V_j (r_j - r_i) (x) grad_i W_ij, so that the corrected gradient is exact for linear fields ---- */
typedef struct {
  const PetscReal *m, *rho;
  const PetscInt  *kind;
  PetscReal       *M, *G; /* Mxx Mxy Myy and the kernel sum sum_j V_j W_ij per slot */
  PetscReal        h;
} CorrCtx;

static inline __attribute__((always_inline)) void PairCorrection(void *ctx, PetscInt i, PetscInt j, PetscReal dx, PetscReal dy, PetscReal r2)
{
  CorrCtx *c = (CorrCtx *)ctx;
  if (c->kind[i] != SPH_KIND_FLUID && c->kind[j] != SPH_KIND_FLUID) return; /* boundaries keep L = I */
  const PetscReal r = PetscSqrtReal(r2), F = sph_kernel_f(r, c->h), W = sph_kernel_w(r, c->h);
  const PetscReal Vi = c->m[i] / c->rho[i], Vj = c->m[j] / c->rho[j];
  const PetscReal axx = -F * dx * dx, axy = -F * dx * dy, ayy = -F * dy * dy; /* (r_j - r_i) (x) grad_i W_ij */
  c->M[3 * i] += Vj * axx; c->M[3 * i + 1] += Vj * axy; c->M[3 * i + 2] += Vj * ayy;
  c->M[3 * j] += Vi * axx; c->M[3 * j + 1] += Vi * axy; c->M[3 * j + 2] += Vi * ayy;
  c->G[i] += Vj * W;
  c->G[j] += Vi * W;
}

static void SumsCorrection(const CellList *cl, PetscReal rc2, CorrCtx *c) { CellListForEachPair(cl, rc2, c, PairCorrection); }

PetscErrorCode SPHComputeCorrection(CellList *cl, const SPHParams *par)
{
  CorrCtx c;

  PetscFunctionBeginUser;
  if (cl->Lcap < cl->cap) {
    PetscCall(PetscFree(cl->L));
    cl->Lcap = cl->cap;
    PetscCall(PetscMalloc1(4 * cl->Lcap, &cl->L)); /* 3 per slot, then the kernel sums */
  }
  c.m = cl->m; c.rho = cl->rho; c.kind = cl->kind; c.h = par->h;
  c.M = cl->L;
  c.G = cl->L + 3 * cl->Lcap;
  PetscCall(PetscArrayzero(cl->L, 4 * cl->Lcap));
  SumsCorrection(cl, 4.0 * par->h * par->h, &c);
  for (PetscInt q = 0; q < cl->nowned; q++) {
    const PetscInt  s = cl->slot[q];
    PetscReal      *M = &cl->L[3 * s];
    const PetscReal gam = c.G[s] + cl->m[s] / cl->rho[s] * sph_kernel_w(0.0, par->h), det = M[0] * M[2] - M[1] * M[1];
    /* full correction inside the fluid, none at the free surface and on boundaries (their support is cut off),
       blended in between by the kernel sum */
    PetscReal w = cl->kind[s] == SPH_KIND_FLUID && det > 0 ? (gam - 0.7) / 0.25 : 0.0;
    w = w < 0 ? 0 : (w > 1 ? 1 : w);
    {
      const PetscReal ixx = w > 0 ? M[2] / det : 1, ixy = w > 0 ? -M[1] / det : 0, iyy = w > 0 ? M[0] / det : 1;
      M[0] = (1 - w) + w * ixx;
      M[1] = w * ixy;
      M[2] = (1 - w) + w * iyy;
    }
  }
  PetscFunctionReturn(0);
}

PetscErrorCode SPHComputeRates(CellList *cl, const SPHParams *par, const PetscReal f[2])
{
  static void (*const sums[2][2][3])(const CellList *, PetscReal, RateCtx *) = {
    {{SumsInviscid, SumsInviscidMC, SumsInviscidMCH}, {SumsViscous, SumsViscousMC, SumsViscousMCH}},
    {{SumsInviscidK, SumsInviscidMCK, SumsInviscidMCHK}, {SumsViscousK, SumsViscousMCK, SumsViscousMCHK}}};
  RateCtx         c;
  const PetscReal rc2 = 4.0 * par->h * par->h;

  PetscFunctionBeginUser;
  for (PetscInt s = 0; s < cl->n; s++) {
    cl->p[s]    = sph_eos_pressure(cl->rho[s], par->rho0, par->B, par->gamma);
    cl->drho[s] = cl->ax[s] = cl->ay[s] = cl->mu[s] = 0.0;
  }
  c.vx = cl->vx; c.vy = cl->vy; c.rho = cl->rho; c.p = cl->p; c.m = cl->m; c.kind = cl->kind;
  c.drho = cl->drho; c.ax = cl->ax; c.ay = cl->ay; c.mu = cl->mu;
  c.h        = par->h;
  c.eta2     = 0.01 * par->h * par->h;
  c.alpha_c0[0] = par->alpha * par->c0;
  c.beta[0]     = par->beta;
  c.alpha_c0[1] = par->visc_boundary * c.alpha_c0[0];
  c.beta[1]     = par->visc_boundary * par->beta;
  c.dcoef    = 2.0 * par->delta * par->h * par->c0;
  c.hydro[0] = -par->rho0 / (par->c0 * par->c0) * f[0];
  c.hydro[1] = -par->rho0 / (par->c0 * par->c0) * f[1];
  {
    const int visc = par->alpha > 0 || par->beta > 0, diff = par->delta > 0 ? (par->delta_hydrostatic ? 2 : 1) : 0;
    c.L = cl->L;
    sums[par->kgc ? 1 : 0][visc][diff](cl, rc2, &c);
  }
  PetscFunctionReturn(0);
}
