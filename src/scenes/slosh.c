/* Sloshing tank (the seed's Fig. 1): a rectangular tank, closed by a roof unless -tank_roof false, partly filled.
   As in the seed, the tank stays fixed in the computation and the body force carries its motion. Surge: the tank
   moves as X(t) = A r(t) sin(2 pi t / T), r a half-cosine ramp over -slosh_ramp, and the fluid feels the apparent
   gravity (-X''(t), -g). Free sloshing: the surface starts tilted in the first mode, eta = a cos(pi x / L), in a
   tank at rest (linear theory: omega^2 = g k tanh(k h), k = pi / L). Writes slosh_motion.csv: t, X, V, X''. */
#include "sph_scene.h"

typedef struct {
  TankGeometry tank;
  PetscReal    depth, tilt;        /* still-water depth h and first-mode amplitude a, m */
  PetscReal    amp, period, ramp;  /* surge: A (m), T (s), ramp (s) */
  PetscBool    roof;
  PetscReal    dx;
  FILE        *motion;
} SloshCtx;

/* Tank displacement, velocity and acceleration at time t. */
static void SloshMotion(const SloshCtx *c, PetscReal t, PetscReal *X, PetscReal *V, PetscReal *A)
{
  PetscReal r = 1, r1 = 0, r2 = 0;
  if (c->amp == 0 || c->period <= 0) {
    *X = *V = *A = 0;
    return;
  }
  const PetscReal w = 2.0 * PETSC_PI / c->period, s = PetscSinReal(w * t), co = PetscCosReal(w * t);
  if (c->ramp > 0 && t < c->ramp) {
    const PetscReal k = PETSC_PI / c->ramp;
    r  = 0.5 * (1.0 - PetscCosReal(k * t));
    r1 = 0.5 * k * PetscSinReal(k * t);
    r2 = 0.5 * k * k * PetscCosReal(k * t);
  }
  *X = c->amp * r * s;
  *V = c->amp * (r1 * s + r * w * co);
  *A = c->amp * (r2 * s + 2.0 * r1 * w * co - r * w * w * s);
}

static PetscErrorCode SloshBodyForce(Scene *scene, const SPHParams *par, PetscReal t, PetscReal f[2])
{
  PetscReal X, V, A;

  PetscFunctionBeginUser;
  SloshMotion((const SloshCtx *)scene->ctx, t, &X, &V, &A);
  f[0] = -A; /* the frame accelerates with the tank */
  f[1] = -par->g;
  PetscFunctionReturn(0);
}

static PetscReal SloshSurface(void *ctx, PetscReal x)
{
  const SloshCtx *c = (const SloshCtx *)ctx;
  return c->depth + c->tilt * PetscCosReal(PETSC_PI * x / c->tank.length);
}

static PetscErrorCode SloshLay(Scene *scene, const SPHParams *par, ParticleSink *sink)
{
  SloshCtx       *c  = (SloshCtx *)scene->ctx;
  const PetscReal dx = par->dx;
  const PetscInt  nx = (PetscInt)round(c->tank.length / dx), ny = (PetscInt)round(c->tank.height / dx), R = par->wall_rows;

  PetscFunctionBeginUser;
  for (PetscInt i = 0; i < nx; i++) { /* the lattice below the tilted surface, hydrostatic below it */
    const PetscReal x = (i + 0.5) * dx, s = SloshSurface(c, x);
    for (PetscInt j = 0; (j + 0.5) * dx < s && j < ny; j++) PetscCall(sink->emit(sink, x, (j + 0.5) * dx, SPH_KIND_FLUID, SPH_NO_BODY, HydrostaticDensity(par, s - (j + 0.5) * dx)));
  }
  PetscCall(TankLayWalls(&c->tank, par, SloshSurface, c, sink));
  if (c->roof)
    for (PetscInt j = ny; j < ny + R; j++)
      for (PetscInt i = -R; i < nx + R; i++) PetscCall(sink->emit(sink, (i + 0.5) * dx, (j + 0.5) * dx, SPH_KIND_BOUNDARY, SPH_NO_BODY, par->rho0));
  PetscFunctionReturn(0);
}

/* With a roof nothing may pass beyond the first rows of any wall; open, splashes may leave over the walls. */
static PetscBool SloshLeaked(const Scene *scene, PetscReal t, PetscReal x, PetscReal y)
{
  const SloshCtx *c = (const SloshCtx *)scene->ctx;
  if (c->roof && y > c->tank.height + 0.5 * c->dx) return PETSC_TRUE;
  if (c->roof) return x < scene->tank_lo[0] || x > scene->tank_hi[0] || y < scene->tank_lo[1] ? PETSC_TRUE : PETSC_FALSE;
  return TankLeaked(scene, t, x, y);
}

static PetscErrorCode SloshMonitor(Scene *scene, const SPHParams *par, const ParticleView *P, PetscReal t, PetscBool final)
{
  SloshCtx   *c = (SloshCtx *)scene->ctx;
  PetscMPIInt rank;
  PetscReal   X, V, A;

  PetscFunctionBeginUser;
  (void)final;
  PetscCallMPI(MPI_Comm_rank(P->comm, &rank));
  if (rank) PetscFunctionReturn(0);
  PetscCall(SceneOpenCSV(par, "slosh_motion.csv", "t,X,V,A", &c->motion));
  SloshMotion(c, t, &X, &V, &A);
  fprintf(c->motion, "%.8e,%.8e,%.8e,%.8e\n", (double)t, (double)X, (double)V, (double)A);
  fflush(c->motion);
  PetscFunctionReturn(0);
}

static PetscErrorCode SloshDestroy(Scene *scene)
{
  SloshCtx *c = (SloshCtx *)scene->ctx;

  PetscFunctionBeginUser;
  if (c && c->motion) fclose(c->motion);
  PetscFunctionReturn(0);
}

PetscErrorCode SceneCreate_Slosh(MPI_Comm comm, const SPHParams *par, Scene *scene)
{
  SloshCtx *c;

  PetscFunctionBeginUser;
  PetscCall(PetscNew(&c));
  PetscCall(TankGeometryFromOptions(comm, par, &c->tank, 1.73, 1.15)); /* Faltinsen et al. (2000) */
  c->depth = 0.6;
  c->roof  = PETSC_TRUE;
  c->ramp  = -1;
  PetscOptionsBegin(comm, NULL, "Sloshing tank", "sphwave");
  PetscCall(PetscOptionsReal("-tank_depth", "Still-water depth h (m), rounded to a multiple of -sph_dx", "", c->depth, &c->depth, NULL));
  PetscCall(PetscOptionsBool("-tank_roof", "Close the tank with a roof of boundary particles at -tank_height", "", c->roof, &c->roof, NULL));
  PetscCall(PetscOptionsReal("-slosh_tilt", "Initial surface in the first mode, a cos(pi x / L): a (m); 0 flat", "", c->tilt, &c->tilt, NULL));
  PetscCall(PetscOptionsReal("-slosh_amplitude", "Surge of the tank X(t) = A sin(2 pi t / T): A (m); 0 at rest", "", c->amp, &c->amp, NULL));
  PetscCall(PetscOptionsReal("-slosh_period", "Surge period T (s)", "", c->period, &c->period, NULL));
  PetscCall(PetscOptionsReal("-slosh_ramp", "Surge ramp (s): the amplitude grows over it as a half cosine; default one period", "", c->ramp, &c->ramp, NULL));
  PetscOptionsEnd();
  PetscCheck(c->depth > 0 && c->depth < c->tank.height, comm, PETSC_ERR_ARG_OUTOFRANGE, "-tank_depth %g must be in (0, -tank_height = %g) m", (double)c->depth, (double)c->tank.height);
  PetscCheck(PetscAbsReal(c->tilt) < PetscMin(c->depth, c->tank.height - c->depth), comm, PETSC_ERR_ARG_OUTOFRANGE, "-slosh_tilt %g must be smaller in size than the depth and the headroom (%g m)", (double)c->tilt, (double)PetscMin(c->depth, c->tank.height - c->depth));
  PetscCheck(c->amp == 0 || c->period > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-slosh_period %g must be > 0 s with -slosh_amplitude %g", (double)c->period, (double)c->amp);
  if (c->ramp < 0) c->ramp = c->period;
  c->depth = PetscMax(1.0, round(c->depth / par->dx)) * par->dx;
  c->dx    = par->dx;
  scene->ctx         = c;
  scene->H           = c->depth;
  scene->lay         = SloshLay;
  scene->body_force  = SloshBodyForce;
  scene->monitor     = SloshMonitor;
  scene->destroy     = SloshDestroy;
  scene->still_level = c->depth;
  TankSetExtent(&c->tank, par, scene);
  scene->roof   = c->roof;
  scene->leaked = SloshLeaked;
  if (c->roof) scene->hi[1] = c->tank.height + (par->wall_rows + 1) * par->dx + 2.0 * par->h;
  PetscFunctionReturn(0);
}
