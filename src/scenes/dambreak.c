/* Dam break of Martin & Moyce (1952): a column a wide and n^2 a high (n^2 = 2 by default) against the back wall,
   collapsing along a dry bed; -dambreak_drop lifts it off the bed, so it falls first (a high drop of a column).
   Obstacles on the bed (-obstacle_rect, -obstacle_poly1..8, as in the flume) make Monaghan's (1994) dam break over
   a wedge. Writes the surge front as front.csv: t, x_front, T = t sqrt(2g/a), Z = x_front/a. */
#include "sph_flume.h"

#define DAMBREAK_MAX_OBSTACLES 8

typedef struct {
  TankGeometry tank;
  PetscReal    a, height, drop, dx;
  PetscInt     nobst;
  SPHPolygon   obst[DAMBREAK_MAX_OBSTACLES];
  PetscInt     obst_body[DAMBREAK_MAX_OBSTACLES];
  FILE        *front;
} DamBreakCtx;

static PetscReal DamBreakSurface(void *ctx, PetscReal x)
{
  const DamBreakCtx *c = (const DamBreakCtx *)ctx;
  return x <= c->a && c->drop == 0 ? c->height : -PETSC_MAX_REAL;
}

static PetscErrorCode DamBreakLay(Scene *scene, const SPHParams *par, ParticleSink *sink)
{
  DamBreakCtx *c = (DamBreakCtx *)scene->ctx;

  PetscFunctionBeginUser;
  /* a column in free fall carries no pressure: a lifted one starts at rest density */
  PetscCall(
      TankLayFluidBlock(par, 0.0, c->a, c->drop, c->drop + c->height, c->drop == 0 ? PETSC_TRUE : PETSC_FALSE, sink));
  PetscCall(TankLayWalls(&c->tank, par, DamBreakSurface, c, sink));
  for (PetscInt o = 0; o < c->nobst; o++)
    PetscCall(SolidLayPolygon(&c->obst[o], par, c->obst_body[o], NULL, NULL, sink));
  PetscFunctionReturn(0);
}

/* The tank's test, and fluid beyond the first row of an obstacle has gone through it. */
static PetscBool DamBreakLeaked(const Scene *scene, PetscReal t, PetscReal x, PetscReal y)
{
  const DamBreakCtx *c = (const DamBreakCtx *)scene->ctx;
  return TankLeaked(scene, t, x, y) || SolidsLeaked(c->obst, c->nobst, c->dx, x, y) ? PETSC_TRUE : PETSC_FALSE;
}

/* The front is the leading edge of the foremost fluid particle's cell (x + dx/2), so Z = 1 at t = 0; particles
   that splashed over the end wall do not count. */
static PetscErrorCode DamBreakMonitor(Scene *scene, const SPHParams *par, const ParticleView *P, PetscReal t,
                                      PetscBool final)
{
  DamBreakCtx *c   = (DamBreakCtx *)scene->ctx;
  PetscReal    loc = -PETSC_MAX_REAL, xf;
  PetscMPIInt  rank;

  PetscFunctionBeginUser;
  (void) final;
  for (PetscInt p = 0; p < P->n; p++)
    if (P->kind[p] == SPH_KIND_FLUID && P->x[2 * p] <= scene->tank_hi[0] && P->x[2 * p] > loc) loc = P->x[2 * p];
  PetscCallMPI(MPI_Allreduce(&loc, &xf, 1, MPIU_REAL, MPI_MAX, P->comm));
  PetscCallMPI(MPI_Comm_rank(P->comm, &rank));
  xf += 0.5 * par->dx;
  if (rank == 0) {
    PetscCall(SceneOpenCSV(par, "front.csv", "t,x_front,T,Z", &c->front));
    fprintf(c->front, "%.8e,%.8e,%.6f,%.6f\n", (double)t, (double)xf, (double)(t * PetscSqrtReal(2.0 * par->g / c->a)),
            (double)(xf / c->a));
    fflush(c->front);
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode DamBreakDestroy(Scene *scene)
{
  DamBreakCtx *c = (DamBreakCtx *)scene->ctx;

  PetscFunctionBeginUser;
  if (c) PetscCall(CSVClose(&c->front));
  PetscFunctionReturn(0);
}

PetscErrorCode SceneCreate_DamBreak(MPI_Comm comm, const SPHParams *par, Scene *scene)
{
  DamBreakCtx *c;
  PetscReal    a = 0.05715, height = -1, drop = 0; /* Martin & Moyce's a = 2.25 in */

  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, NULL, "Dam break", "sphwave");
  PetscCall(
      PetscOptionsReal("-dambreak_width", "Column width a (m), rounded to a multiple of -sph_dx", "", a, &a, NULL));
  PetscCall(PetscOptionsReal("-dambreak_height", "Column height (m); default 2a", "", height, &height, NULL));
  PetscCall(PetscOptionsReal("-dambreak_drop",
                             "Height of the column's base above the bed (m), rounded to a multiple of -sph_dx; 0 "
                             "(default) stands it on the bed",
                             "", drop, &drop, NULL));
  PetscOptionsEnd();
  PetscCheck(drop >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-dambreak_drop %g must be >= 0 m", (double)drop);
  PetscCheck(a > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-dambreak_width %g must be > 0 m", (double)a);
  if (height <= 0) height = 2.0 * a;
  PetscCall(PetscNew(&c));
  PetscCall(TankGeometryFromOptions(comm, par, &c->tank, 8.0 * a, 1.5 * (height + drop)));
  c->a      = PetscMax(1.0, round(a / par->dx)) * par->dx;
  c->height = PetscMax(1.0, round(height / par->dx)) * par->dx;
  c->drop   = round(drop / par->dx) * par->dx;
  PetscCheck(c->a < c->tank.length && c->drop + c->height <= c->tank.height, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "The column (-dambreak_width %g, -dambreak_height %g, -dambreak_drop %g m) must fit in the tank "
             "(-tank_length %g, -tank_height %g m)",
             (double)c->a, (double)c->height, (double)c->drop, (double)c->tank.length, (double)c->tank.height);
  scene->ctx        = c;
  scene->H          = c->drop + c->height; /* B from the largest speed, sqrt(2 g H), that the fall reaches */
  scene->lay        = DamBreakLay;
  scene->body_force = SceneBodyForceGravity;
  scene->monitor    = DamBreakMonitor;
  scene->destroy    = DamBreakDestroy;
  TankSetExtent(&c->tank, par, scene);
  PetscCall(SceneAddBody(comm, scene, "end_wall", PETSC_FALSE, &c->tank.endwall_body)); /* the wall the surge hits */
  c->dx = par->dx;
  {
    const PetscReal box[4] = {0, c->tank.length, 0, c->tank.height};
    PetscCall(SolidObstaclesFromOptions(comm, box, &c->nobst, c->obst, DAMBREAK_MAX_OBSTACLES));
  }
  for (PetscInt o = 0; o < c->nobst; o++) {
    char      name[32];
    PetscReal clear = PETSC_MAX_REAL;
    /* the column's lattice must sit half a spacing or more clear of every obstacle */
    for (PetscInt j = (PetscInt)round(c->drop / par->dx); (j + 0.5) * par->dx < c->drop + c->height; j++)
      for (PetscInt i = 0; (i + 0.5) * par->dx < c->a; i++)
        clear = PetscMin(clear, sph_polygon_signed_distance(&c->obst[o], (i + 0.5) * par->dx, (j + 0.5) * par->dx));
    PetscCheck(clear >= 0.5 * par->dx * (1.0 - 1e-9), comm, PETSC_ERR_ARG_OUTOFRANGE,
               "Obstacle %" PetscInt_FMT
               " overlaps the column (x in [0, %g] m, y in [%g, %g] m): move it at least half a spacing (%g m) away",
               o + 1, (double)c->a, (double)c->drop, (double)(c->drop + c->height), (double)(0.5 * par->dx));
    PetscCall(PetscSNPrintf(name, sizeof(name), "obstacle%" PetscInt_FMT, o + 1));
    PetscCall(SceneAddBody(comm, scene, name, PETSC_FALSE, &c->obst_body[o]));
  }
  if (c->nobst) scene->leaked = DamBreakLeaked;
  PetscCall(TankAddSolids(&c->tank, par, PETSC_FALSE, SPH_NO_BODY, scene));
  for (PetscInt o = 0; o < c->nobst; o++) PetscCall(SceneAddSolid(scene, &c->obst[o], SPH_NO_BODY));
  PetscFunctionReturn(0);
}
