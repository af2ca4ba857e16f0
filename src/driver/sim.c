/* The time step, phase by phase. Data flows one way: migrate (only when needed) -> halo -> cell list -> sums ->
   predictor -> bodies -> halo -> cell list -> sums -> corrector -> final values -> bodies. */
#include "sph_sim.h"
#include "sph_integrator.h"

SimEvents SimLogEvents;

PetscErrorCode SimRegisterEvents(void)
{
  static PetscClassId classid;

  PetscFunctionBeginUser;
  if (classid) PetscFunctionReturn(0);
  PetscCall(PetscClassIdRegister("SPH", &classid));
  PetscCall(PetscLogEventRegister("SPHLay", classid, &SimLogEvents.lay));
  PetscCall(PetscLogEventRegister("SPHMigrate", classid, &SimLogEvents.migrate));
  PetscCall(PetscLogEventRegister("SPHHalo", classid, &SimLogEvents.halo));
  PetscCall(PetscLogEventRegister("SPHCellList", classid, &SimLogEvents.celllist));
  PetscCall(PetscLogEventRegister("SPHRates", classid, &SimLogEvents.rates));
  PetscCall(PetscLogEventRegister("SPHIntegrate", classid, &SimLogEvents.integrate));
  PetscCall(PetscLogEventRegister("SPHOutput", classid, &SimLogEvents.output));
  PetscFunctionReturn(0);
}

/* Hands particles to their owners once one may leave the skin; the slots then refer to the old local order. */
static PetscErrorCode PhaseMigrate(Sim *sim)
{
  PetscBool migrated;

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(SimLogEvents.migrate, 0, 0, 0, 0));
  PetscCall(MigrateIfNeeded(&sim->mig, sim->sw, &sim->dec, sim->vmax_prev, sim->step, sim->t, &migrated));
  if (migrated) sim->rates_valid = PETSC_FALSE;
  PetscCall(PetscLogEventEnd(SimLogEvents.migrate, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

/* Rates of the current particles at time t: halo, cell list, sums of eq. 4, then the body force on the fluid. */
static PetscErrorCode Evaluate(Sim *sim, PetscReal t)
{
  ParticleView P;
  PetscReal    f[2];

  PetscFunctionBeginUser;
  PetscCall(sim->scene.body_force(&sim->scene, &sim->par, t, f));
  PetscCall(SimGetParticles(sim, &P));
  PetscCall(PetscLogEventBegin(SimLogEvents.halo, 0, 0, 0, 0));
  PetscCall(HaloExchange(&sim->halo, &sim->dec, &P));
  PetscCall(PetscLogEventEnd(SimLogEvents.halo, 0, 0, 0, 0));
  PetscCall(PetscLogEventBegin(SimLogEvents.celllist, 0, 0, 0, 0));
  PetscCall(CellListBuild(&sim->cl, &sim->dec, P.n, P.x, sim->halo.nghost, sim->halo.ghost.x));
  PetscCall(SPHSlotsGather(&sim->slots, &sim->cl, &P, &sim->halo.ghost));
  PetscCall(PetscLogEventEnd(SimLogEvents.celllist, 0, 0, 0, 0));
  PetscCall(SimRestoreParticles(sim, &P));
  PetscCall(PetscLogEventBegin(SimLogEvents.rates, 0, 0, 0, 0));
  if (sim->par.kgc) { /* the correction of owned particles, then their ghosts' from the owners */
    PetscCall(SPHComputeCorrection(&sim->slots, &sim->cl, &sim->par));
    PetscCall(HaloUpdateSlots(&sim->halo, &sim->dec, &sim->cl, 3, sim->slots.L));
  }
  PetscCall(SPHComputeRates(&sim->slots, &sim->cl, &sim->par, f));
  sim->rates_valid = PETSC_TRUE;
  for (PetscInt q = 0; q < sim->cl.nowned; q++) { /* ghosts' rates are never used */
    const PetscInt s = sim->cl.slot[q];
    if (sim->slots.part[s].kind == SPH_KIND_FLUID) {
      sim->slots.rate[s].ax += f[0];
      sim->slots.rate[s].ay += f[1];
    }
  }
  PetscCall(PetscLogEventEnd(SimLogEvents.rates, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

/* Monaghan's criteria: force sqrt(h/|a|) and acoustic-viscous h/(c0 + max_j h|v_ij.r_ij|/r_ij^2), times the CFL. */
static PetscErrorCode PhaseTimeStep(Sim *sim, PetscReal *dt)
{
  const CellList *cl = &sim->cl;
  const PetscReal h  = sim->par.h;
  PetscReal       loc = PETSC_MAX_REAL, glob;

  PetscFunctionBeginUser;
  for (PetscInt q = 0; q < cl->nowned; q++) {
    const PetscInt s = cl->slot[q];
    const SPHRate *r = &sim->slots.rate[s];
    PetscReal      d = h / (sim->par.c0 + r->mu);
    if (sim->slots.part[s].kind == SPH_KIND_FLUID) {
      const PetscReal a = PetscSqrtReal(r->ax * r->ax + r->ay * r->ay);
      if (a > 0) d = PetscMin(d, PetscSqrtReal(h / a));
    }
    if (d < loc) loc = d;
  }
  PetscCallMPI(MPI_Allreduce(&loc, &glob, 1, MPIU_REAL, MPI_MIN, sim->comm));
  glob *= sim->par.cfl;
  PetscCheck(glob > 0 && !PetscIsInfOrNanReal(glob), sim->comm, PETSC_ERR_FP, "Time step %g s at step %" PetscInt_FMT " is not positive and finite: the run has blown up", (double)glob, sim->step);
  if (sim->par.tfinal > sim->t && sim->t + glob > sim->par.tfinal) glob = sim->par.tfinal - sim->t;
  *dt = glob;
  PetscFunctionReturn(0);
}

/* Density of a non-fluid particle after an update: optionally never below rho0, DualSPHysics' rule that keeps
   boundaries from pulling fluid in by tension (beyond the seed; off by default). */
static inline PetscReal BoundaryDensity(const SPHParams *par, PetscReal rho) { return par->boundary_clamp && rho < par->rho0 ? par->rho0 : rho; }

/* Predictor, eq. 8: keeps the stage-n values, then every stage-n+1/2 value from stage-n rates (x moves with v^n). */
static PetscErrorCode PhasePredict(Sim *sim, PetscReal dt)
{
  ParticleView   P;
  const SPHRate *rate = sim->slots.rate;
  const PetscInt *slot = sim->cl.slot;

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(SimLogEvents.integrate, 0, 0, 0, 0));
  PetscCall(SimGetParticles(sim, &P));
  if (P.n > sim->cap) { /* grown only when the local count grows */
    PetscCall(PetscFree3(sim->x0, sim->v0, sim->rho0));
    sim->cap = P.n + P.n / 4 + 64;
    PetscCall(PetscMalloc3(2 * sim->cap, &sim->x0, 2 * sim->cap, &sim->v0, sim->cap, &sim->rho0));
  }
  PetscCall(PetscArraycpy(sim->x0, P.x, 2 * P.n));
  PetscCall(PetscArraycpy(sim->v0, P.v, 2 * P.n));
  PetscCall(PetscArraycpy(sim->rho0, P.rho, P.n));
  for (PetscInt p = 0; p < P.n; p++) {
    const SPHRate *r = &rate[slot[p]];
    P.rho[p] = sph_pc_half(sim->rho0[p], r->drho, 0.0, dt);
    if (P.kind[p] != SPH_KIND_FLUID) {
      P.rho[p] = BoundaryDensity(&sim->par, P.rho[p]);
      continue;
    }
    P.x[2 * p]     = sph_pc_half(sim->x0[2 * p], sim->v0[2 * p], 0.0, dt);
    P.x[2 * p + 1] = sph_pc_half(sim->x0[2 * p + 1], sim->v0[2 * p + 1], 0.0, dt);
    P.v[2 * p]     = sph_pc_half(sim->v0[2 * p], r->ax, 0.0, dt);
    P.v[2 * p + 1] = sph_pc_half(sim->v0[2 * p + 1], r->ay, 0.0, dt);
  }
  PetscCall(SimRestoreParticles(sim, &P));
  PetscCall(PetscLogEventEnd(SimLogEvents.integrate, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

/* Corrector, eq. 9 with gamma = 0: q^{n+1/2} = q^n + dt/2 rate^{n+1/2}; x moves with v^{n+1/2}; fixed boundaries
   keep x and v. */
static PetscErrorCode PhaseCorrect(Sim *sim, PetscReal dt)
{
  ParticleView    P;
  const SPHRate  *rate = sim->slots.rate;
  const PetscInt *slot = sim->cl.slot;

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(SimLogEvents.integrate, 0, 0, 0, 0));
  PetscCall(SimGetParticles(sim, &P));
  for (PetscInt p = 0; p < P.n; p++) {
    const SPHRate *r = &rate[slot[p]];
    P.rho[p] = sph_pc_half(sim->rho0[p], r->drho, 0.0, dt);
    if (P.kind[p] != SPH_KIND_FLUID) {
      P.rho[p] = BoundaryDensity(&sim->par, P.rho[p]);
      continue;
    }
    P.v[2 * p]     = sph_pc_half(sim->v0[2 * p], r->ax, 0.0, dt);
    P.v[2 * p + 1] = sph_pc_half(sim->v0[2 * p + 1], r->ay, 0.0, dt);
    P.x[2 * p]     = sph_pc_half(sim->x0[2 * p], P.v[2 * p], 0.0, dt);
    P.x[2 * p + 1] = sph_pc_half(sim->x0[2 * p + 1], P.v[2 * p + 1], 0.0, dt);
  }
  PetscCall(SimRestoreParticles(sim, &P));
  PetscCall(PetscLogEventEnd(SimLogEvents.integrate, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

/* Eq. 10, q^{n+1} = 2 q^{n+1/2} - q^n; then the damping zone (after the step, so the scheme of eqs. 7-10 is
   untouched outside it) and the fastest speed, which bounds the next step's drift for the migration test. */
static PetscErrorCode PhaseFinish(Sim *sim, PetscReal dt)
{
  ParticleView       P;
  const DampingZone *zone = &sim->scene.damping;
  const PetscBool    damp = zone->rate > 0;
  PetscReal          vmax2 = 0;

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(SimLogEvents.integrate, 0, 0, 0, 0));
  PetscCall(SimGetParticles(sim, &P));
  for (PetscInt p = 0; p < P.n; p++) {
    P.rho[p] = sph_pc_final(P.rho[p], sim->rho0[p]);
    if (P.kind[p] != SPH_KIND_FLUID) {
      P.rho[p] = BoundaryDensity(&sim->par, P.rho[p]);
      continue;
    }
    for (int d = 0; d < 2; d++) {
      P.x[2 * p + d] = sph_pc_final(P.x[2 * p + d], sim->x0[2 * p + d]);
      P.v[2 * p + d] = sph_pc_final(P.v[2 * p + d], sim->v0[2 * p + d]);
    }
    if (damp) {
      const PetscReal f = sph_damping_factor(zone, P.x[2 * p], dt);
      P.v[2 * p] *= f;
      P.v[2 * p + 1] *= f;
    }
    vmax2 = PetscMax(vmax2, P.v[2 * p] * P.v[2 * p] + P.v[2 * p + 1] * P.v[2 * p + 1]);
  }
  PetscCall(SimRestoreParticles(sim, &P));
  sim->vmax_prev = PetscSqrtReal(vmax2);
  PetscCall(PetscLogEventEnd(SimLogEvents.integrate, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

/* Moving boundary particles take their body's prescribed rigid motion at time t (only scenes with a wavemaker). */
static PetscErrorCode PhaseMoveBodies(Sim *sim, PetscReal t)
{
  ParticleView P;
  RigidMotion  rm[SPH_MAX_BODIES];
  Scene       *sc = &sim->scene;

  PetscFunctionBeginUser;
  if (!sim->nmoving) PetscFunctionReturn(0);
  PetscCall(PetscLogEventBegin(SimLogEvents.integrate, 0, 0, 0, 0));
  for (PetscInt b = 0; b < sc->nbody; b++)
    if (sc->body[b].moving) PetscCall(sc->motion(sc, b, t, &rm[b]));
  PetscCall(SimGetParticles(sim, &P));
  for (PetscInt p = 0; p < P.n; p++)
    if (P.kind[p] == SPH_KIND_MOVING) RigidMotionApply(&rm[P.body[p]], &P.xb[2 * p], &P.x[2 * p], &P.v[2 * p]);
  PetscCall(SimRestoreParticles(sim, &P));
  PetscCall(PetscLogEventEnd(SimLogEvents.integrate, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode SimStep(Sim *sim)
{
  const PetscReal t = sim->t;
  PetscReal       dt;

  PetscFunctionBeginUser;
  PetscCall(PhaseMigrate(sim));
  PetscCall(Evaluate(sim, t));                /* rates at stage n */
  PetscCall(PhaseTimeStep(sim, &dt));
  PetscCall(PhasePredict(sim, dt));           /* eq. 8 */
  PetscCall(PhaseMoveBodies(sim, t + 0.5 * dt));
  PetscCall(Evaluate(sim, t + 0.5 * dt));     /* rates at stage n+1/2 */
  PetscCall(PhaseCorrect(sim, dt));           /* eq. 9 */
  PetscCall(PhaseFinish(sim, dt));            /* eq. 10 */
  PetscCall(PhaseMoveBodies(sim, t + dt));
  sim->dt = dt;
  sim->t  = t + dt;
  sim->step++;
  PetscFunctionReturn(0);
}

PetscErrorCode SimBodyForces(Sim *sim, PetscReal F[][2])
{
  ParticleView    P;
  const SPHRate  *rate;
  PetscReal       loc[2 * SPH_MAX_BODIES];

  PetscFunctionBeginUser;
  if (!sim->rates_valid) PetscCall(Evaluate(sim, sim->t)); /* at t = 0, before the first step */
  rate = sim->slots.rate;
  PetscCall(PetscArrayzero(loc, 2 * SPH_MAX_BODIES));
  PetscCall(SimGetParticles(sim, &P));
  for (PetscInt p = 0; p < P.n; p++) {
    const PetscInt b = P.body[p];
    if (b < 0 || P.kind[p] == SPH_KIND_FLUID) continue;
    loc[2 * b] += P.m[p] * rate[sim->cl.slot[p]].ax;
    loc[2 * b + 1] += P.m[p] * rate[sim->cl.slot[p]].ay;
  }
  PetscCall(SimRestoreParticles(sim, &P));
  PetscCallMPI(MPI_Allreduce(loc, &F[0][0], 2 * (PetscMPIInt)sim->scene.nbody, MPIU_REAL, MPI_SUM, sim->comm));
  PetscFunctionReturn(0);
}

PetscErrorCode SimDestroy(Sim **simp)
{
  Sim *sim = *simp;

  PetscFunctionBeginUser;
  if (!sim) PetscFunctionReturn(0);
  PetscCall(PetscFree3(sim->x0, sim->v0, sim->rho0));
  PetscCall(DMDestroy(&sim->sw));
  PetscCall(SPHSlotsDestroy(&sim->slots));
  PetscCall(CellListDestroy(&sim->cl));
  PetscCall(HaloDestroy(&sim->halo));
  PetscCall(MigratorDestroy(&sim->mig));
  PetscCall(DecompDestroy(&sim->dec));
  PetscCall(SceneDestroy(&sim->scene));
  PetscCall(PetscFree(sim));
  *simp = NULL;
  PetscFunctionReturn(0);
}
