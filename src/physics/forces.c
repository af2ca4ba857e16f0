#include "sph_forces.h"
#include "sph_eos.h"
#include "sph_kernel.h"
#include "sph_pairloop.h"
#include "sph_scene.h"

typedef struct {
  const PetscReal *vx, *vy, *rho, *p, *m;
  const PetscInt  *kind;
  PetscReal       *drho, *ax, *ay, *mu;
  PetscReal        h, eta2, alpha_c0, beta; /* viscosity: Pi = (-alpha c0 mu + beta mu^2) / rho_bar */
} RateCtx;

/* One pair of eq. 4; visc is a compile-time constant at each call site, so the inviscid variant has no viscosity
   code at all. */
static inline __attribute__((always_inline)) void PairRates(RateCtx *c, PetscInt i, PetscInt j, PetscReal dx, PetscReal dy, PetscReal r2, const int visc)
{
  if (c->kind[i] != SPH_KIND_FLUID && c->kind[j] != SPH_KIND_FLUID) return;
  const PetscReal r = PetscSqrtReal(r2), F = sph_kernel_f(r, c->h);
  const PetscReal gx = F * dx, gy = F * dy; /* grad_i W_ij */
  const PetscReal vx = c->vx[i] - c->vx[j], vy = c->vy[i] - c->vy[j];
  const PetscReal vg = vx * gx + vy * gy, vr = vx * dx + vy * dy;
  const PetscReal ri = c->rho[i], rj = c->rho[j], mi = c->m[i], mj = c->m[j];
  const PetscReal muij = c->h * vr / (r2 + c->eta2);
  PetscReal       P = c->p[i] / (ri * ri) + c->p[j] / (rj * rj);

  if (visc && vr < 0) P += (-c->alpha_c0 * muij + c->beta * muij * muij) * 2.0 / (ri + rj);
  c->drho[i] += mj * vg;
  c->drho[j] += mi * vg;
  c->ax[i] -= mj * P * gx;
  c->ay[i] -= mj * P * gy;
  c->ax[j] += mi * P * gx;
  c->ay[j] += mi * P * gy;
  {
    const PetscReal amu = PetscAbsReal(muij);
    if (amu > c->mu[i]) c->mu[i] = amu;
    if (amu > c->mu[j]) c->mu[j] = amu;
  }
}

static inline __attribute__((always_inline)) void PairInviscid(void *ctx, PetscInt i, PetscInt j, PetscReal dx, PetscReal dy, PetscReal r2)
{
  PairRates((RateCtx *)ctx, i, j, dx, dy, r2, 0);
}

static inline __attribute__((always_inline)) void PairViscous(void *ctx, PetscInt i, PetscInt j, PetscReal dx, PetscReal dy, PetscReal r2)
{
  PairRates((RateCtx *)ctx, i, j, dx, dy, r2, 1);
}

static void SumsInviscid(const CellList *cl, PetscReal rc2, RateCtx *c) { CellListForEachPair(cl, rc2, c, PairInviscid); }
static void SumsViscous(const CellList *cl, PetscReal rc2, RateCtx *c) { CellListForEachPair(cl, rc2, c, PairViscous); }

PetscErrorCode SPHComputeRates(CellList *cl, const SPHParams *par)
{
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
  c.alpha_c0 = par->alpha * par->c0;
  c.beta     = par->beta;
  if (par->alpha > 0 || par->beta > 0) SumsViscous(cl, rc2, &c);
  else SumsInviscid(cl, rc2, &c);
  PetscFunctionReturn(0);
}
