/* Sloshing tank (the seed's Fig. 1): a rectangular tank, closed by a roof unless -tank_roof false, partly filled.
   As in the seed, the tank stays fixed in the computation and the body force carries its motion (sph_frame.h).
   Surge: the tank moves along x as X(t) = A r(t) sin(2 pi t / T + phase), r a half-cosine ramp over -slosh_ramp,
   or as a CSV time series; the fluid feels -X''. Roll: the tank turns about a pivot by theta(t), a ramped sine or
   a time series; the fluid feels the rotated gravity and, unless -slosh_frame gravity (the paper's choice), the
   Euler, centrifugal and Coriolis terms. -slosh_frame lab computes the same surge in the laboratory instead: the
   tank's walls are a moving body under plain gravity, and gauges and probes move with the tank. Free sloshing: the
   surface starts tilted in the first mode, eta = a cos(pi x / L), in a tank at rest (linear theory: omega^2 = g k
   tanh(k h), k = pi / L). Writes slosh_motion.csv: t, X, V, X'', theta, theta', theta''. */
#include "sph_scene.h"

/* A ramped sine, or a time series when file is set. */
typedef struct {
  PetscReal amp, period, phase, ramp; /* amplitude (m or rad), period (s), phase (rad), ramp (s) */
  PetscBool file;
  SPHSeries series;
} SloshDrive;

typedef struct {
  TankGeometry tank;
  PetscReal    depth, tilt; /* still-water depth h and first-mode amplitude a, m */
  SloshDrive   surge, roll;
  PetscReal    pivot[2];
  PetscBool    roof, full_frame, lab;
  PetscReal    dx, g;
  PetscReal    X0;        /* lab: the surge at t = 0, where the walls are laid */
  PetscInt     tank_body; /* lab: the walls as one moving body */
  FILE        *motion;
} SloshCtx;

/* lab: the tank's walls are laid as a moving body (kind and body replaced on the way to the rank's sink). */
typedef struct {
  ParticleSink *inner;
  PetscInt      body;
} SloshLabSink;

static PetscErrorCode SloshLabEmit(ParticleSink *s, PetscReal x, PetscReal y, PetscInt kind, PetscInt body,
                                   PetscReal rho)
{
  SloshLabSink *l = (SloshLabSink *)s->ctx;

  PetscFunctionBeginUser;
  (void)body;
  PetscCall(l->inner->emit(l->inner, x, y, kind == SPH_KIND_FLUID ? kind : SPH_KIND_MOVING,
                           kind == SPH_KIND_FLUID ? SPH_NO_BODY : l->body, rho));
  PetscFunctionReturn(0);
}

/* Value, rate and second derivative of a drive at time t. */
static void SloshDriveEval(const SloshDrive *d, PetscReal t, PetscReal *X, PetscReal *V, PetscReal *A)
{
  PetscReal r = 1, r1 = 0, r2 = 0;
  if (d->file) {
    double x, v, a;
    sph_series_eval(&d->series, t, &x, &v, &a);
    *X = x, *V = v, *A = a;
    return;
  }
  if (d->amp == 0 || d->period <= 0) {
    *X = *V = *A = 0;
    return;
  }
  const PetscReal w = 2.0 * PETSC_PI / d->period, s = PetscSinReal(w * t + d->phase),
                  co = PetscCosReal(w * t + d->phase);
  if (d->ramp > 0 && t < d->ramp) {
    const PetscReal k = PETSC_PI / d->ramp;
    r                 = 0.5 * (1.0 - PetscCosReal(k * t));
    r1                = 0.5 * k * PetscSinReal(k * t);
    r2                = 0.5 * k * k * PetscCosReal(k * t);
  }
  *X = d->amp * r * s;
  *V = d->amp * (r1 * s + r * w * co);
  *A = d->amp * (r2 * s + 2.0 * r1 * w * co - r * w * w * s);
}

static void SloshState(const SloshCtx *c, PetscReal t, SPHFrameState *st, PetscReal surge[3])
{
  SloshDriveEval(&c->surge, t, &surge[0], &surge[1], &surge[2]);
  SloshDriveEval(&c->roll, t, &st->theta, &st->omega, &st->alpha);
  st->accel[0] = surge[2];
  st->accel[1] = 0;
  st->pivot[0] = c->pivot[0];
  st->pivot[1] = c->pivot[1];
  st->g        = c->g;
}

static PetscErrorCode SloshBodyForce(Scene *scene, const SPHParams *par, PetscReal t, PetscReal f[2])
{
  SPHFrameState st;
  PetscReal     surge[3];
  double        u[2];

  PetscFunctionBeginUser;
  (void)par;
  SloshState((const SloshCtx *)scene->ctx, t, &st, surge);
  sph_frame_uniform(&st, u);
  f[0] = u[0];
  f[1] = u[1];
  PetscFunctionReturn(0);
}

static PetscErrorCode SloshFrame(Scene *scene, const SPHParams *par, PetscReal t, SPHFrameState *st)
{
  PetscReal surge[3];

  PetscFunctionBeginUser;
  (void)par;
  SloshState((const SloshCtx *)scene->ctx, t, st, surge);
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
  const PetscInt  nx = (PetscInt)round(c->tank.length / dx), ny = (PetscInt)round(c->tank.height / dx),
                 R = par->wall_rows;

  SloshLabSink l   = {sink, c->tank_body};
  ParticleSink lab = {SloshLabEmit, &l}, *walls = c->lab ? &lab : sink;

  PetscFunctionBeginUser;
  for (PetscInt i = 0; i < nx; i++) { /* the lattice below the tilted surface, hydrostatic below it */
    const PetscReal x = (i + 0.5) * dx, s = SloshSurface(c, x);
    for (PetscInt j = 0; (j + 0.5) * dx < s && j < ny; j++)
      PetscCall(sink->emit(sink, x, (j + 0.5) * dx, SPH_KIND_FLUID, SPH_NO_BODY,
                           HydrostaticDensity(par, s - (j + 0.5) * dx)));
  }
  PetscCall(TankLayWalls(&c->tank, par, SloshSurface, c, walls));
  if (c->roof)
    for (PetscInt j = ny; j < ny + R; j++)
      for (PetscInt i = -R; i < nx + R; i++)
        PetscCall(walls->emit(walls, (i + 0.5) * dx, (j + 0.5) * dx, SPH_KIND_BOUNDARY, SPH_NO_BODY, par->rho0));
  PetscFunctionReturn(0);
}

/* The tank's displacement in the laboratory since t = 0 (lab). */
static PetscReal SloshLabShift(const SloshCtx *c, PetscReal t)
{
  PetscReal X, V, A;
  SloshDriveEval(&c->surge, t, &X, &V, &A);
  return X - c->X0;
}

static PetscErrorCode SloshLabMotion(Scene *scene, PetscInt body, PetscReal t, RigidMotion *m)
{
  const SloshCtx *c = (const SloshCtx *)scene->ctx;
  PetscReal       X, V, A;

  PetscFunctionBeginUser;
  (void)body;
  PetscCall(PetscMemzero(m, sizeof(*m)));
  SloshDriveEval(&c->surge, t, &X, &V, &A);
  m->disp[0] = X - c->X0;
  m->vel[0]  = V;
  m->acc[0]  = A;
  PetscFunctionReturn(0);
}

static void SloshCarry(const Scene *scene, PetscReal t, PetscReal d[2])
{
  d[0] = SloshLabShift((const SloshCtx *)scene->ctx, t);
  d[1] = 0;
}

/* With a roof nothing may pass beyond the first rows of any wall; open, splashes may leave over the walls. In the
   laboratory frame the test moves with the tank. */
static PetscBool SloshLeaked(const Scene *scene, PetscReal t, PetscReal x, PetscReal y)
{
  const SloshCtx *c = (const SloshCtx *)scene->ctx;
  if (c->lab) x -= SloshLabShift(c, t);
  if (c->roof && y > c->tank.height + 0.5 * c->dx) return PETSC_TRUE;
  if (c->roof)
    return x < scene->tank_lo[0] || x > scene->tank_hi[0] || y < scene->tank_lo[1] ? PETSC_TRUE : PETSC_FALSE;
  return TankLeaked(scene, t, x, y);
}

static PetscErrorCode SloshMonitor(Scene *scene, const SPHParams *par, const ParticleView *P, PetscReal t,
                                   PetscBool final)
{
  SloshCtx     *c = (SloshCtx *)scene->ctx;
  PetscMPIInt   rank;
  SPHFrameState st;
  PetscReal     X[3];

  PetscFunctionBeginUser;
  (void) final;
  PetscCallMPI(MPI_Comm_rank(P->comm, &rank));
  if (rank) PetscFunctionReturn(0);
  PetscCall(SceneOpenCSV(par, "slosh_motion.csv", "t,X,V,A,theta_rad,omega_rad_s,alpha_rad_s2", &c->motion));
  SloshState(c, t, &st, X);
  fprintf(c->motion, "%.8e,%.8e,%.8e,%.8e,%.8e,%.8e,%.8e\n", (double)t, (double)X[0], (double)X[1], (double)X[2],
          st.theta, st.omega, st.alpha);
  fflush(c->motion);
  PetscFunctionReturn(0);
}

static PetscErrorCode SloshDestroy(Scene *scene)
{
  SloshCtx *c = (SloshCtx *)scene->ctx;

  PetscFunctionBeginUser;
  if (c) PetscCall(CSVClose(&c->motion));
  if (c && c->surge.file) sph_series_destroy(&c->surge.series);
  if (c && c->roll.file) sph_series_destroy(&c->roll.series);
  PetscFunctionReturn(0);
}

/* A drive's file (scale: to m or rad) or its sine's checks; the ramp defaults to one period. */
static PetscErrorCode SloshDriveSetUp(MPI_Comm comm, SloshDrive *d, const char *file, const char *file_opt,
                                      const char *amp_opt, const char *period_opt, PetscReal scale)
{
  PetscFunctionBeginUser;
  if (file[0]) {
    PetscCall(SceneLoadMotion(comm, file_opt, file, scale, &d->series));
    d->file = PETSC_TRUE;
  }
  PetscCheck(d->amp == 0 || d->period > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "%s %g must be > 0 s with %s %g", period_opt,
             (double)d->period, amp_opt, (double)d->amp);
  PetscCheck(!d->file || d->amp == 0, comm, PETSC_ERR_ARG_INCOMP, "%s and %s are exclusive: give one of them", file_opt,
             amp_opt);
  if (d->ramp < 0) d->ramp = d->period;
  PetscFunctionReturn(0);
}

PetscErrorCode SceneCreate_Slosh(MPI_Comm comm, const SPHParams *par, Scene *scene)
{
  SloshCtx *c;
  char      surge_file[PETSC_MAX_PATH_LEN] = "", roll_file[PETSC_MAX_PATH_LEN] = "", frame[16] = "full";
  PetscReal ramp = -1, deg = PETSC_PI / 180.0;
  PetscInt  npiv = 2;
  PetscBool full, pivset = PETSC_FALSE;

  PetscFunctionBeginUser;
  PetscCall(PetscNew(&c));
  PetscCall(TankGeometryFromOptions(comm, par, &c->tank, 1.73, 1.15)); /* Faltinsen et al. (2000) */
  c->depth    = 0.6;
  c->roof     = PETSC_TRUE;
  c->pivot[0] = 0.5 * c->tank.length; /* the middle of the bed */
  c->pivot[1] = 0;
  PetscOptionsBegin(comm, NULL, "Sloshing tank", "sphwave");
  PetscCall(PetscOptionsReal("-tank_depth", "Still-water depth h (m), rounded to a multiple of -sph_dx", "", c->depth,
                             &c->depth, NULL));
  PetscCall(PetscOptionsBool("-tank_roof", "Close the tank with a roof of boundary particles at -tank_height", "",
                             c->roof, &c->roof, NULL));
  PetscCall(PetscOptionsReal("-slosh_tilt", "Initial surface in the first mode, a cos(pi x / L): a (m); 0 flat", "",
                             c->tilt, &c->tilt, NULL));
  PetscCall(PetscOptionsReal("-slosh_amplitude", "Surge of the tank X(t) = A sin(2 pi t / T + phase): A (m); 0 at rest",
                             "", c->surge.amp, &c->surge.amp, NULL));
  PetscCall(PetscOptionsReal("-slosh_period", "Surge period T (s)", "", c->surge.period, &c->surge.period, NULL));
  PetscCall(PetscOptionsReal("-slosh_phase", "Surge phase (degrees): 90 starts the tank at rest at X = A", "",
                             c->surge.phase, &c->surge.phase, NULL));
  PetscCall(PetscOptionsString("-slosh_surge_file",
                               "Surge as a CSV time series of t (s), X (m) instead of the sine (a natural cubic "
                               "spline: X'' is 0 at the first and last sample)",
                               "", surge_file, surge_file, sizeof(surge_file), NULL));
  PetscCall(PetscOptionsReal(
      "-slosh_roll_amplitude",
      "Roll of the tank theta(t) = theta0 sin(2 pi t / T + phase), counter-clockwise: theta0 (degrees); 0 none", "",
      c->roll.amp, &c->roll.amp, NULL));
  PetscCall(PetscOptionsReal("-slosh_roll_period", "Roll period T (s)", "", c->roll.period, &c->roll.period, NULL));
  PetscCall(PetscOptionsReal("-slosh_roll_phase", "Roll phase (degrees)", "", c->roll.phase, &c->roll.phase, NULL));
  PetscCall(PetscOptionsString("-slosh_roll_file",
                               "Roll as a CSV time series of t (s), theta (degrees) instead of the sine", "", roll_file,
                               roll_file, sizeof(roll_file), NULL));
  PetscCall(PetscOptionsRealArray("-slosh_pivot",
                                  "Roll axis x,y in tank coordinates (m); default the middle of the bed", "", c->pivot,
                                  &npiv, &pivset));
  PetscCall(
      PetscOptionsString("-slosh_frame",
                         "Frame of the computation: full (the tank's frame: rotated gravity, surge, Euler, "
                         "centrifugal, Coriolis), gravity (the tank's frame with the rotated gravity and surge only, "
                         "as the seed) or lab (the laboratory: the walls move with the surge under plain gravity)",
                         "", frame, frame, sizeof(frame), NULL));
  PetscCall(PetscOptionsReal("-slosh_ramp",
                             "Ramp of the surge and roll sines (s): their amplitude grows over it as a half cosine; "
                             "default one period, 0 none",
                             "", ramp, &ramp, NULL));
  PetscOptionsEnd();
  PetscCheck(c->depth > 0 && c->depth < c->tank.height, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-tank_depth %g must be in (0, -tank_height = %g) m", (double)c->depth, (double)c->tank.height);
  PetscCheck(PetscAbsReal(c->tilt) < PetscMin(c->depth, c->tank.height - c->depth), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-slosh_tilt %g must be smaller in size than the depth and the headroom (%g m)", (double)c->tilt,
             (double)PetscMin(c->depth, c->tank.height - c->depth));
  PetscCheck(!pivset || npiv == 2, comm, PETSC_ERR_ARG_SIZ, "-slosh_pivot takes two values x,y (m), got %" PetscInt_FMT,
             npiv);
  PetscCall(PetscStrcmp(frame, "full", &full));
  PetscCall(PetscStrcmp(frame, "lab", &c->lab));
  if (!full && !c->lab) {
    PetscBool grav;
    PetscCall(PetscStrcmp(frame, "gravity", &grav));
    PetscCheck(grav, comm, PETSC_ERR_ARG_OUTOFRANGE, "-slosh_frame %s is not a frame; accepted: full, gravity, lab",
               frame);
  }
  PetscCheck(PetscAbsReal(c->roll.amp) < 90, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-slosh_roll_amplitude %g must be below 90 degrees in size", (double)c->roll.amp);
  c->surge.ramp = c->roll.ramp = ramp;
  c->surge.phase *= deg;
  c->roll.amp *= deg;
  c->roll.phase *= deg;
  PetscCall(
      SloshDriveSetUp(comm, &c->surge, surge_file, "-slosh_surge_file", "-slosh_amplitude", "-slosh_period", 1.0));
  PetscCall(SloshDriveSetUp(comm, &c->roll, roll_file, "-slosh_roll_file", "-slosh_roll_amplitude",
                            "-slosh_roll_period", deg));
  PetscCheck(
      !c->lab || (!c->roll.file && c->roll.amp == 0), comm, PETSC_ERR_ARG_INCOMP,
      "-slosh_frame lab moves the walls with the surge only: give no roll (-slosh_roll_amplitude, -slosh_roll_file)");
  c->full_frame      = full;
  c->depth           = PetscMax(1.0, round(c->depth / par->dx)) * par->dx;
  c->dx              = par->dx;
  c->g               = par->g;
  scene->ctx         = c;
  scene->H           = c->depth;
  scene->lay         = SloshLay;
  scene->body_force  = SloshBodyForce;
  scene->monitor     = SloshMonitor;
  scene->destroy     = SloshDestroy;
  scene->still_level = c->depth;
  /* the per-particle terms only where the tank turns and the full frame is asked for */
  if (full && (c->roll.file || c->roll.amp != 0)) scene->frame = SloshFrame;
  TankSetExtent(&c->tank, par, scene);
  scene->roof   = c->roof;
  scene->leaked = SloshLeaked;
  if (c->roof) scene->hi[1] = c->tank.height + (par->wall_rows + 1) * par->dx + 2.0 * par->h;
  if (c->lab) { /* plain gravity; the walls carry the surge, and the cell grid covers their whole travel */
    PetscReal X, V, A, reach = 2.0 * PetscAbsReal(c->surge.amp);
    SloshDriveEval(&c->surge, 0, &X, &V, &A);
    c->X0 = X;
    if (c->surge.file) {
      reach = 0;
      for (int k = 0; k < c->surge.series.n; k++) reach = PetscMax(reach, PetscAbsReal(c->surge.series.y[k] - c->X0));
      reach += par->dx; /* the spline may swing a little past its samples */
    }
    PetscCall(SceneAddBody(comm, scene, "tank", PETSC_TRUE, &c->tank_body));
    scene->motion     = SloshLabMotion;
    scene->carry      = SloshCarry;
    scene->body_force = SceneBodyForceGravity;
    scene->lo[0] -= reach;
    scene->hi[0] += reach;
  }
  PetscCall(TankAddSolids(&c->tank, par, c->roof, c->lab ? c->tank_body : SPH_NO_BODY, scene));
  PetscFunctionReturn(0);
}
