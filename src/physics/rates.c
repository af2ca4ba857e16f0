/* The variant table of the SPH sums and the slot data they run on. The physics of a pair is in sph_iact.h. */
#include "sph_rates.h"
#include "sph_eos.h"
#include "sph_pairloop.h"
#include "sph_iact4.h"
#include "sph_shift.h"

PetscErrorCode SPHSlotsDestroy(SPHSlots *S)
{
  PetscFunctionBeginUser;
  PetscCall(PetscFree(S->mem));
  PetscCall(PetscFree(S->L));
  PetscCall(PetscFree(S->wall));
  PetscCall(PetscFree(S->shift));
  PetscCall(PetscFree(S->gid));
  PetscCall(PetscFree(S->nbr));
  PetscFunctionReturn(0);
}

/* Room for the neighbours of any one particle of this cell list, and the ordering ids of every slot. */
static PetscErrorCode ReserveOrdered(SPHSlots *S, const CellList *cl)
{
  const PetscInt need = CellListStencilMax(cl);

  PetscFunctionBeginUser;
  if (need > S->nbrcap) {
    PetscCall(PetscFree(S->nbr));
    S->nbrcap = ParticleCapacity(S->nbrcap, need);
    PetscCall(PetscMalloc1(S->nbrcap, &S->nbr));
  }
  PetscFunctionReturn(0);
}

/* What changes from one evaluation to the next: particle k of P into slot a. */
static inline void SlotMoving(SPHPart *a, const ParticleView *P, PetscInt k)
{
  a->vx  = P->v[2 * k];
  a->vy  = P->v[2 * k + 1];
  a->rho = P->rho[k];
}

PetscErrorCode SPHSlotsGather(SPHSlots *S, const CellList *cl, const ParticleView *own, const ParticleView *ghost)
{
  PetscFunctionBeginUser;
  if (cl->n > S->cap) { /* grown only when the counts grow */
    PetscCall(PetscFree(S->mem));
    PetscCall(PetscFree(S->gid));
    S->cap = cl->cap;
    /* records on cache lines (PETSc aligns to 16 bytes), so that the vector loop's loads never straddle two */
    PetscCall(PetscMalloc((size_t)S->cap * (sizeof(SPHPart) + sizeof(SPHRate)) + 64, &S->mem));
    S->part = (SPHPart *)(((uintptr_t)S->mem + 63) & ~(uintptr_t)63);
    S->rate = (SPHRate *)(S->part + S->cap);
    if (S->ordered) PetscCall(PetscMalloc1(S->cap, &S->gid));
  }
  if (S->ordered) {
    PetscCheck(cl->n == cl->nowned || ghost->gid, PETSC_COMM_SELF, PETSC_ERR_ORDER,
               "The reproducible mode needs the ghosts' global ids (HaloCreate with SPH_FIELD_ORDER)");
    for (PetscInt s = 0; s < cl->n; s++) {
      const PetscInt q = cl->src[s];
      S->gid[s]        = q < cl->nowned ? own->gid[q] : ghost->gid[q - cl->nowned];
    }
    PetscCall(ReserveOrdered(S, cl));
  }
  for (PetscInt s = 0; s < cl->n; s++) {
    const PetscInt      q = cl->src[s];
    const ParticleView *P = q < cl->nowned ? own : ghost;
    const PetscInt      k = q < cl->nowned ? q : q - cl->nowned;
    SlotMoving(&S->part[s], P, k);
    S->part[s].p    = 0.0;
    S->part[s].m    = P->m[k];
    S->part[s].kind = P->kind[k];
  }
  PetscFunctionReturn(0);
}

void SPHSlotsRefresh(SPHSlots *S, const CellList *cl, const ParticleView *own, const ParticleView *ghost)
{
  for (PetscInt s = 0; s < cl->n; s++) {
    const PetscInt q = cl->src[s];
    SlotMoving(&S->part[s], q < cl->nowned ? own : ghost, q < cl->nowned ? q : q - cl->nowned);
  }
}

void SPHIactConstsSet(const SPHParams *par, const PetscReal f[2], SPHIactConsts *k)
{
  k->h           = par->h;
  k->eta2        = 0.01 * par->h * par->h;
  k->alpha_c0[0] = par->alpha * par->c0;
  k->beta[0]     = par->beta;
  k->alpha_c0[1] = par->visc_boundary * k->alpha_c0[0];
  k->beta[1]     = par->visc_boundary * par->beta;
  k->nu4[0]      = 4.0 * par->nu;
  k->nu4[1]      = par->visc_boundary * k->nu4[0];
  k->dcoef       = 2.0 * par->delta * par->h * par->c0;
  k->hydro[0]    = -par->rho0 / (par->c0 * par->c0) * f[0];
  k->hydro[1]    = -par->rho0 / (par->c0 * par->c0) * f[1];
  sph_diffusion_hydro_slope(par->gamma, par->rho0, k->hk);
  sph_kernel_f_consts((int)par->kernel, par->h, k->kf);
}

typedef struct {
  const SPHPart   *part;
  SPHRate         *rate;
  const PetscReal *L;
  SPHIactConsts    k;
} RatesCtx;

/* One instantiation of the generic pair loop per (viscosity, diffusion, correction) variant; viscosity: none,
   artificial (Pi_ij), laminar, both. */
#define SPH_SUMS(NAME, VISC, DIFF, KGC)                                                                               \
  static inline __attribute__((always_inline)) void Pair##NAME(void *ctx, PetscInt i, PetscInt j, PetscReal dx,       \
                                                               PetscReal dy, PetscReal r2)                            \
  {                                                                                                                   \
    RatesCtx *c = (RatesCtx *)ctx;                                                                                    \
    sph_iact_rates(&c->k, &c->part[i], &c->part[j], KGC ? &c->L[3 * i] : NULL, KGC ? &c->L[3 * j] : NULL, dx, dy, r2, \
                   &c->rate[i], &c->rate[j], VISC, DIFF, KGC);                                                        \
  }                                                                                                                   \
  static void Sums##NAME(const CellList *cl, PetscReal rc2, RatesCtx *c)                                              \
  {                                                                                                                   \
    if (cl->listed)                                                                                                   \
      CellListForEachListedPair(cl, rc2, c, Pair##NAME);                                                              \
    else                                                                                                              \
      CellListForEachPair(cl, rc2, c, Pair##NAME);                                                                    \
  }                                                                                                                   \
  static inline __attribute__((always_inline)) void OneSided##NAME(void *ctx, PetscInt i, PetscInt j, PetscReal dx,   \
                                                                   PetscReal dy, PetscReal r2)                        \
  {                                                                                                                   \
    RatesCtx *c      = (RatesCtx *)ctx;                                                                               \
    SPHRate   unused = {0, 0, 0, 0};                                                                                  \
    sph_iact_rates(&c->k, &c->part[i], &c->part[j], KGC ? &c->L[3 * i] : NULL, KGC ? &c->L[3 * j] : NULL, dx, dy, r2, \
                   &c->rate[i], &unused, VISC, DIFF, KGC);                                                            \
  }                                                                                                                   \
  static void Ordered##NAME(const CellList *cl, const SPHSlots *S, PetscReal rc2, RatesCtx *c)                        \
  {                                                                                                                   \
    CellListForEachNeighbourInOrder(cl, S->gid, S->nbr, rc2, 0, c, OneSided##NAME);                                   \
  }
SPH_SUMS(Inviscid, 0, 0, 0)
SPH_SUMS(Viscous, 1, 0, 0)
SPH_SUMS(Laminar, 2, 0, 0)
SPH_SUMS(ViscousLaminar, 3, 0, 0)
SPH_SUMS(InviscidMC, 0, 1, 0)
SPH_SUMS(ViscousMC, 1, 1, 0)
SPH_SUMS(LaminarMC, 2, 1, 0)
SPH_SUMS(ViscousLaminarMC, 3, 1, 0)
SPH_SUMS(InviscidMCH, 0, 2, 0)
SPH_SUMS(ViscousMCH, 1, 2, 0)
SPH_SUMS(LaminarMCH, 2, 2, 0)
SPH_SUMS(ViscousLaminarMCH, 3, 2, 0)
SPH_SUMS(InviscidK, 0, 0, 1)
SPH_SUMS(ViscousK, 1, 0, 1)
SPH_SUMS(LaminarK, 2, 0, 1)
SPH_SUMS(ViscousLaminarK, 3, 0, 1)
SPH_SUMS(InviscidMCK, 0, 1, 1)
SPH_SUMS(ViscousMCK, 1, 1, 1)
SPH_SUMS(LaminarMCK, 2, 1, 1)
SPH_SUMS(ViscousLaminarMCK, 3, 1, 1)
SPH_SUMS(InviscidMCHK, 0, 2, 1)
SPH_SUMS(ViscousMCHK, 1, 2, 1)
SPH_SUMS(LaminarMCHK, 2, 2, 1)
SPH_SUMS(ViscousLaminarMCHK, 3, 2, 1)
#undef SPH_SUMS

#if SPH_HAVE_IACT4
#  define SPH_SUMS4(NAME, VISC, DIFF, KGC)                                        \
    static void Sums4##NAME(const CellList *cl, PetscReal rc2, RatesCtx *c)       \
    {                                                                             \
      sph_rates_listed4(cl, c->part, c->rate, &c->k, c->L, rc2, VISC, DIFF, KGC); \
    }
SPH_SUMS4(Inviscid, 0, 0, 0)
SPH_SUMS4(Viscous, 1, 0, 0)
SPH_SUMS4(Laminar, 2, 0, 0)
SPH_SUMS4(ViscousLaminar, 3, 0, 0)
SPH_SUMS4(InviscidMC, 0, 1, 0)
SPH_SUMS4(ViscousMC, 1, 1, 0)
SPH_SUMS4(LaminarMC, 2, 1, 0)
SPH_SUMS4(ViscousLaminarMC, 3, 1, 0)
SPH_SUMS4(InviscidMCH, 0, 2, 0)
SPH_SUMS4(ViscousMCH, 1, 2, 0)
SPH_SUMS4(LaminarMCH, 2, 2, 0)
SPH_SUMS4(ViscousLaminarMCH, 3, 2, 0)
SPH_SUMS4(InviscidK, 0, 0, 1)
SPH_SUMS4(ViscousK, 1, 0, 1)
SPH_SUMS4(LaminarK, 2, 0, 1)
SPH_SUMS4(ViscousLaminarK, 3, 0, 1)
SPH_SUMS4(InviscidMCK, 0, 1, 1)
SPH_SUMS4(ViscousMCK, 1, 1, 1)
SPH_SUMS4(LaminarMCK, 2, 1, 1)
SPH_SUMS4(ViscousLaminarMCK, 3, 1, 1)
SPH_SUMS4(InviscidMCHK, 0, 2, 1)
SPH_SUMS4(ViscousMCHK, 1, 2, 1)
SPH_SUMS4(LaminarMCHK, 2, 2, 1)
SPH_SUMS4(ViscousLaminarMCHK, 3, 2, 1)
#  undef SPH_SUMS4
#endif

typedef struct {
  const SPHPart   *part;
  SPHRate         *sums; /* num in drho, den in mu: the rates are free until SPHComputeRates zeroes them */
  PetscReal        h, f[2];
  int              kernel;
  const PetscReal *fw; /* per owned particle, or NULL: f for all */
  const PetscInt  *src;
} WallCtx;

/* The body force the wall slot s (owned) extrapolates with. */
static inline const PetscReal *WallForce(const PetscReal *f, const PetscReal *fw, const PetscInt *src, PetscInt s)
{
  return fw ? &fw[2 * src[s]] : f;
}

/* i a boundary particle, j fluid */
static inline __attribute__((always_inline)) void PairWall(void *ctx, PetscInt i, PetscInt j, PetscReal dx,
                                                           PetscReal dy, PetscReal r2)
{
  WallCtx *c = (WallCtx *)ctx;
  sph_iact_wall(c->kernel, c->h, WallForce(c->f, c->fw, c->src, i), c->part[j].p, c->part[j].rho, dx, dy, r2,
                &c->sums[i].drho, &c->sums[i].mu);
}

static void SumsWall(const CellList *cl, PetscReal rc2, WallCtx *c)
{
  CellListForEachBoundaryFluidPair(cl, rc2, c, PairWall);
}
static void OrderedWall(const CellList *cl, const SPHSlots *S, PetscReal rc2, WallCtx *c)
{
  CellListForEachNeighbourInOrder(cl, S->gid, S->nbr, rc2, 1, c, PairWall);
}

PetscErrorCode SPHComputeWallDensity(SPHSlots *S, const CellList *cl, const SPHParams *par, const PetscReal f[2],
                                     const PetscReal *fw)
{
  WallCtx    c;
  PetscReal *rho;

  PetscFunctionBeginUser;
  if (S->Wcap < S->cap) {
    PetscCall(PetscFree(S->wall));
    S->Wcap = S->cap;
    PetscCall(PetscCalloc1(S->Wcap, &S->wall));
  }
  rho = S->wall;
  if (cl->wlisted && !S->ordered) { /* the wall pairs' list: each fluid partner's pressure as the cells' loop has it */
    const PetscReal rc2 = 4.0 * par->h * par->h,
                    dry = sph_eos_density(sph_wall_pressure(0.0, 0.0), par->rho0, par->B, par->gamma);
    for (PetscInt k = 0; k < cl->wn; k++) {
      const PetscInt   s   = cl->wslot[k];
      const PetscReal *fs  = WallForce(f, fw, cl->src, s);
      PetscReal        num = 0, den = 0;
      for (PetscInt t = cl->wstart[k]; t < cl->wstart[k + 1]; t++) {
        const PetscInt  j  = cl->wj[t];
        const PetscReal dx = cl->x[s] - cl->x[j], dy = cl->y[s] - cl->y[j], r2 = dx * dx + dy * dy;
        if (r2 < rc2)
          sph_iact_wall((int)par->kernel, par->h, fs, sph_eos_pressure(S->part[j].rho, par->rho0, par->B, par->gamma),
                        S->part[j].rho, dx, dy, r2, &num, &den);
      }
      rho[s] = cl->wstart[k + 1] > cl->wstart[k]
                   ? sph_eos_density(sph_wall_pressure(num, den), par->rho0, par->B, par->gamma)
                   : dry; /* dry: no root */
    }
    PetscFunctionReturn(0);
  }
  for (PetscInt s = 0; s < cl->n; s++) {
    if (S->part[s].kind == SPH_KIND_FLUID)
      S->part[s].p = sph_eos_pressure(S->part[s].rho, par->rho0, par->B, par->gamma);
    S->rate[s].drho = S->rate[s].mu = 0.0;
  }
  c.part   = S->part;
  c.sums   = S->rate;
  c.h      = par->h;
  c.kernel = (int)par->kernel;
  c.f[0]   = f[0];
  c.f[1]   = f[1];
  c.fw     = fw;
  c.src    = cl->src;
  if (S->ordered)
    OrderedWall(cl, S, 4.0 * par->h * par->h, &c);
  else
    SumsWall(cl, 4.0 * par->h * par->h, &c);
  for (PetscInt c = 0; c < cl->gx * cl->gy; c++) /* each cell's boundary slots follow its fluid */
    for (PetscInt s = cl->fend[c]; s < cl->start[c + 1]; s++)
      if (cl->src[s] < cl->nowned)
        rho[s] = sph_eos_density(sph_wall_pressure(S->rate[s].drho, S->rate[s].mu), par->rho0, par->B, par->gamma);
  PetscFunctionReturn(0);
}

void SPHWallApply(SPHSlots *S, const CellList *cl)
{
  const PetscReal *rho = S->wall;
  for (PetscInt c = 0; c < cl->gx * cl->gy; c++)
    for (PetscInt s = cl->fend[c]; s < cl->start[c + 1]; s++) S->part[s].rho = rho[s];
}

typedef struct {
  const SPHPart *part;
  PetscReal     *M, *G; /* Mxx Mxy Myy and the kernel sum per slot */
  PetscReal      h;
  int            kernel;
} CorrCtx;

static inline __attribute__((always_inline)) void PairCorrection(void *ctx, PetscInt i, PetscInt j, PetscReal dx,
                                                                 PetscReal dy, PetscReal r2)
{
  CorrCtx *c = (CorrCtx *)ctx;
  sph_iact_correction(c->kernel, c->h, &c->part[i], &c->part[j], dx, dy, r2, &c->M[3 * i], &c->M[3 * j], &c->G[i],
                      &c->G[j]);
}

static void SumsCorrection(const CellList *cl, PetscReal rc2, CorrCtx *c)
{
  if (cl->listed)
    CellListForEachListedPair(cl, rc2, c, PairCorrection);
  else
    CellListForEachPair(cl, rc2, c, PairCorrection);
}

static inline __attribute__((always_inline)) void OneSidedCorrection(void *ctx, PetscInt i, PetscInt j, PetscReal dx,
                                                                     PetscReal dy, PetscReal r2)
{
  CorrCtx  *c     = (CorrCtx *)ctx;
  PetscReal Mj[3] = {0, 0, 0}, Gj = 0;
  sph_iact_correction(c->kernel, c->h, &c->part[i], &c->part[j], dx, dy, r2, &c->M[3 * i], Mj, &c->G[i], &Gj);
}

static void OrderedCorrection(const CellList *cl, const SPHSlots *S, PetscReal rc2, CorrCtx *c)
{
  CellListForEachNeighbourInOrder(cl, S->gid, S->nbr, rc2, 0, c, OneSidedCorrection);
}

PetscErrorCode SPHComputeCorrection(SPHSlots *S, const CellList *cl, const SPHParams *par)
{
  CorrCtx c;

  PetscFunctionBeginUser;
  if (S->Lcap < S->cap) {
    PetscCall(PetscFree(S->L));
    S->Lcap = S->cap;
    PetscCall(PetscMalloc1(4 * S->Lcap, &S->L)); /* 3 per slot, then the kernel sums */
  }
  c.part   = S->part;
  c.h      = par->h;
  c.kernel = (int)par->kernel;
  c.M      = S->L;
  c.G      = S->L + 3 * S->Lcap;
  PetscCall(PetscArrayzero(S->L, 4 * S->Lcap));
  if (S->ordered)
    OrderedCorrection(cl, S, 4.0 * par->h * par->h, &c);
  else
    SumsCorrection(cl, 4.0 * par->h * par->h, &c);
  for (PetscInt q = 0; q < cl->nowned; q++) {
    const PetscInt s = cl->slot[q];
    sph_correction_finish(&S->L[3 * s], c.G[s], &S->part[s], (int)par->kernel, par->h);
  }
  PetscFunctionReturn(0);
}

typedef struct {
  const SPHPart *part;
  PetscReal     *s;
  PetscReal      h;
  int            kernel;
} ShiftCtx;

static inline __attribute__((always_inline)) void PairShift(void *ctx, PetscInt i, PetscInt j, PetscReal dx,
                                                            PetscReal dy, PetscReal r2)
{
  ShiftCtx       *c = (ShiftCtx *)ctx;
  const SPHPart  *a = &c->part[i], *b = &c->part[j];
  const PetscReal fa[3] = {a->vx, a->vy, a->rho}, fb[3] = {b->vx, b->vy, b->rho};
  sph_iact_shift(sph_kern_f(c->kernel, PetscSqrtReal(r2), c->h), dx, dy, a->m / a->rho, b->m / b->rho,
                 a->kind == SPH_KIND_FLUID && b->kind == SPH_KIND_FLUID, fa, fb, &c->s[SPH_SHIFT_SUMS * i],
                 &c->s[SPH_SHIFT_SUMS * j]);
}

static inline __attribute__((always_inline)) void OneSidedShift(void *ctx, PetscInt i, PetscInt j, PetscReal dx,
                                                                PetscReal dy, PetscReal r2)
{
  ShiftCtx       *c = (ShiftCtx *)ctx;
  const SPHPart  *a = &c->part[i], *b = &c->part[j];
  const PetscReal fa[3] = {a->vx, a->vy, a->rho}, fb[3] = {b->vx, b->vy, b->rho};
  PetscReal       unused[SPH_SHIFT_SUMS];
  sph_iact_shift(sph_kern_f(c->kernel, PetscSqrtReal(r2), c->h), dx, dy, a->m / a->rho, b->m / b->rho,
                 a->kind == SPH_KIND_FLUID && b->kind == SPH_KIND_FLUID, fa, fb, &c->s[SPH_SHIFT_SUMS * i], unused);
}

PetscErrorCode SPHComputeShift(SPHSlots *S, const CellList *cl, const SPHParams *par)
{
  ShiftCtx        c;
  const PetscReal rc2 = 4.0 * par->h * par->h;

  PetscFunctionBeginUser;
  if (S->Scap < S->cap) {
    PetscCall(PetscFree(S->shift));
    S->Scap = S->cap;
    PetscCall(PetscMalloc1(SPH_SHIFT_SUMS * S->Scap, &S->shift));
  }
  PetscCall(PetscArrayzero(S->shift, SPH_SHIFT_SUMS * S->Scap));
  c.part   = S->part;
  c.s      = S->shift;
  c.h      = par->h;
  c.kernel = (int)par->kernel;
  if (S->ordered)
    CellListForEachNeighbourInOrder(cl, S->gid, S->nbr, rc2, 0, &c, OneSidedShift);
  else if (cl->listed)
    CellListForEachListedPair(cl, rc2, &c, PairShift);
  else
    CellListForEachPair(cl, rc2, &c, PairShift);
  PetscFunctionReturn(0);
}

static inline __attribute__((always_inline)) void PairCount(void *ctx, PetscInt i, PetscInt j, PetscReal dx,
                                                            PetscReal dy, PetscReal r2)
{
  (void)i;
  (void)j;
  (void)dx;
  (void)dy;
  (void)r2;
  (*(PetscInt64 *)ctx)++;
}

void SPHPairCounts(const CellList *cl, PetscReal h, PetscInt64 *candidates, PetscInt64 *within)
{
  *candidates = *within = 0;
  if (cl->listed) { /* the sums test the listed pairs */
    *candidates = cl->pstart[cl->n];
    CellListForEachListedPair(cl, 4.0 * h * h, within, PairCount);
    return;
  }
  CellListForEachPair(cl, PETSC_MAX_REAL, candidates, PairCount);
  CellListForEachPair(cl, 4.0 * h * h, within, PairCount);
}

const char *SPHRatesLoop(const SPHParams *par)
{
  if (par->reproducible) return "ordered";
  if (par->list_skin <= 0) return "cells";
  return SPH_HAVE_IACT4 && par->simd ? "vector4" : "listed";
}

PetscErrorCode SPHComputeRates(SPHSlots *S, const CellList *cl, const SPHParams *par, const PetscReal f[2])
{
  static void (*const sums[2][4][3])(const CellList *, PetscReal, RatesCtx *) = {
      {{SumsInviscid, SumsInviscidMC, SumsInviscidMCH},
       {SumsViscous, SumsViscousMC, SumsViscousMCH},
       {SumsLaminar, SumsLaminarMC, SumsLaminarMCH},
       {SumsViscousLaminar, SumsViscousLaminarMC, SumsViscousLaminarMCH}},
      {{SumsInviscidK, SumsInviscidMCK, SumsInviscidMCHK},
       {SumsViscousK, SumsViscousMCK, SumsViscousMCHK},
       {SumsLaminarK, SumsLaminarMCK, SumsLaminarMCHK},
       {SumsViscousLaminarK, SumsViscousLaminarMCK, SumsViscousLaminarMCHK}}};
  static void (*const ordered[2][4][3])(const CellList *, const SPHSlots *, PetscReal, RatesCtx *) = {
      {{OrderedInviscid, OrderedInviscidMC, OrderedInviscidMCH},
       {OrderedViscous, OrderedViscousMC, OrderedViscousMCH},
       {OrderedLaminar, OrderedLaminarMC, OrderedLaminarMCH},
       {OrderedViscousLaminar, OrderedViscousLaminarMC, OrderedViscousLaminarMCH}},
      {{OrderedInviscidK, OrderedInviscidMCK, OrderedInviscidMCHK},
       {OrderedViscousK, OrderedViscousMCK, OrderedViscousMCHK},
       {OrderedLaminarK, OrderedLaminarMCK, OrderedLaminarMCHK},
       {OrderedViscousLaminarK, OrderedViscousLaminarMCK, OrderedViscousLaminarMCHK}}};
  RatesCtx        c;
  const PetscReal rc2  = 4.0 * par->h * par->h;
  const int       visc = (par->alpha > 0 || par->beta > 0 ? 1 : 0) | (par->nu > 0 ? 2 : 0),
            diff       = par->delta > 0 ? (par->delta_hydrostatic ? 2 : 1) : 0;

  PetscFunctionBeginUser;
  PetscCheck(!par->kgc || S->Lcap >= S->cap, PETSC_COMM_SELF, PETSC_ERR_ORDER,
             "-sph_kgc: SPHComputeCorrection must run before SPHComputeRates");
  for (PetscInt s = 0; s < cl->n; s++) {
    S->part[s].p = sph_eos_pressure(S->part[s].rho, par->rho0, par->B, par->gamma);
    sph_part_derive(&S->part[s]);
    S->rate[s].drho = S->rate[s].ax = S->rate[s].ay = S->rate[s].mu = 0.0;
  }
  c.part = S->part;
  c.rate = S->rate;
  c.L    = S->L;
  SPHIactConstsSet(par, f, &c.k);
#if SPH_HAVE_IACT4
  static void (*const sums4[2][4][3])(const CellList *, PetscReal, RatesCtx *) = {
      {{Sums4Inviscid, Sums4InviscidMC, Sums4InviscidMCH},
       {Sums4Viscous, Sums4ViscousMC, Sums4ViscousMCH},
       {Sums4Laminar, Sums4LaminarMC, Sums4LaminarMCH},
       {Sums4ViscousLaminar, Sums4ViscousLaminarMC, Sums4ViscousLaminarMCH}},
      {{Sums4InviscidK, Sums4InviscidMCK, Sums4InviscidMCHK},
       {Sums4ViscousK, Sums4ViscousMCK, Sums4ViscousMCHK},
       {Sums4LaminarK, Sums4LaminarMCK, Sums4LaminarMCHK},
       {Sums4ViscousLaminarK, Sums4ViscousLaminarMCK, Sums4ViscousLaminarMCHK}}};
  if (par->simd && cl->listed && !S->ordered) {
    sums4[par->kgc ? 1 : 0][visc][diff](cl, rc2, &c);
    PetscFunctionReturn(0);
  }
#endif
  if (S->ordered)
    ordered[par->kgc ? 1 : 0][visc][diff](cl, S, rc2, &c);
  else
    sums[par->kgc ? 1 : 0][visc][diff](cl, rc2, &c);
  PetscFunctionReturn(0);
}

void SPHAddBodyForces(SPHSlots *S, const CellList *cl, const PetscReal f[2], const SPHFrameState *st)
{
  for (PetscInt s = 0; s < cl->n; s++) { /* in slot order, which streams; ghosts' rates are never used */
    if (S->part[s].kind == SPH_KIND_FLUID && cl->src[s] < cl->nowned) {
      S->rate[s].ax += f[0];
      S->rate[s].ay += f[1];
    }
  }
  if (!st) return;
  for (PetscInt q = 0; q < cl->nowned; q++) {
    const PetscInt s = cl->slot[q];
    if (S->part[s].kind == SPH_KIND_FLUID) {
      const double x[2] = {cl->x[s], cl->y[s]}, v[2] = {S->part[s].vx, S->part[s].vy};
      double       a[2];
      sph_frame_inertial(st, x, v, a);
      S->rate[s].ax += a[0];
      S->rate[s].ay += a[1];
    }
  }
}
