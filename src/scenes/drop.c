/* Dropping columns (the seed's RESULTS): a block of fluid, from a single particle to a large column, let fall from
   rest onto the bed of a tank. The seed observes that a single particle bounces elastically from the boundary
   rows while a large column behaves like a fluid. Writes drop.csv: t, fluid count, centroid height, mean vertical
   velocity, lowest and highest fluid particle; scripts/drop_columns.py turns it into a rebound height ratio. */
#include "sph_scene.h"

typedef struct {
  TankGeometry tank;
  PetscReal    x, width, height, base; /* centre, width, height and height of the base above the bed, m */
  FILE        *csv;
} DropCtx;

static PetscErrorCode DropLay(Scene *scene, const SPHParams *par, ParticleSink *sink)
{
  DropCtx *c = (DropCtx *)scene->ctx;

  PetscFunctionBeginUser;
  /* in free fall there is no pressure: the block starts at rest density, at rest */
  PetscCall(TankLayFluidBlock(par, c->x - 0.5 * c->width, c->x + 0.5 * c->width, c->base, c->base + c->height,
                              PETSC_FALSE, sink));
  PetscCall(TankLayWalls(&c->tank, par, NULL, NULL, sink));
  PetscFunctionReturn(0);
}

static PetscErrorCode DropMonitor(Scene *scene, const SPHParams *par, const ParticleView *P, PetscReal t,
                                  PetscBool final)
{
  DropCtx    *c      = (DropCtx *)scene->ctx;
  PetscReal   sum[3] = {0, 0, 0}, ext[2] = {PETSC_MAX_REAL, PETSC_MAX_REAL}; /* count, sum y, sum vy; -min y, max y */
  PetscMPIInt rank;

  PetscFunctionBeginUser;
  (void) final;
  for (PetscInt p = 0; p < P->n; p++)
    if (P->kind[p] == SPH_KIND_FLUID) {
      const PetscReal y = P->x[2 * p + 1];
      sum[0] += 1;
      sum[1] += y;
      sum[2] += P->v[2 * p + 1];
      ext[0] = PetscMin(ext[0], y);
      ext[1] = PetscMin(ext[1], -y);
    }
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, sum, 3, MPIU_REAL, MPI_SUM, P->comm));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, ext, 2, MPIU_REAL, MPI_MIN, P->comm));
  PetscCallMPI(MPI_Comm_rank(P->comm, &rank));
  if (rank == 0 && sum[0] > 0) {
    PetscCall(SceneOpenCSV(par, "drop.csv", "t,n_fluid,y_centroid,vy_mean,y_min,y_max", &c->csv));
    fprintf(c->csv, "%.8e,%.0f,%.8e,%.8e,%.8e,%.8e\n", (double)t, (double)sum[0], (double)(sum[1] / sum[0]),
            (double)(sum[2] / sum[0]), (double)ext[0], (double)-ext[1]);
    fflush(c->csv);
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode DropDestroy(Scene *scene)
{
  DropCtx *c = (DropCtx *)scene->ctx;

  PetscFunctionBeginUser;
  if (c) PetscCall(CSVClose(&c->csv));
  PetscFunctionReturn(0);
}

PetscErrorCode SceneCreate_Drop(MPI_Comm comm, const SPHParams *par, Scene *scene)
{
  DropCtx  *c;
  PetscReal dx = par->dx;

  PetscFunctionBeginUser;
  PetscCall(PetscNew(&c));
  PetscCall(TankGeometryFromOptions(comm, par, &c->tank, 0.4, 0.4));
  c->x      = -1;
  c->width  = 0.1;
  c->height = 0.1;
  c->base   = 0.1;
  PetscOptionsBegin(comm, NULL, "Dropping column", "sphwave");
  PetscCall(PetscOptionsReal(
      "-drop_width",
      "Width of the block (m), rounded to a multiple of -sph_dx (one spacing: a single column of particles)", "",
      c->width, &c->width, NULL));
  PetscCall(PetscOptionsReal("-drop_height",
                             "Height of the block (m), rounded to a multiple of -sph_dx (one spacing: a single row)",
                             "", c->height, &c->height, NULL));
  PetscCall(PetscOptionsReal("-drop_base",
                             "Height of the block's base above the bed (m), rounded to a multiple of -sph_dx", "",
                             c->base, &c->base, NULL));
  PetscCall(
      PetscOptionsReal("-drop_x", "Centre of the block (m); default the middle of the tank", "", c->x, &c->x, NULL));
  PetscOptionsEnd();
  PetscCheck(c->width > 0 && c->height > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-drop_width %g and -drop_height %g must be > 0 m", (double)c->width, (double)c->height);
  PetscCheck(c->base >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-drop_base %g must be >= 0 m", (double)c->base);
  c->width  = PetscMax(1.0, round(c->width / dx)) * dx;
  c->height = PetscMax(1.0, round(c->height / dx)) * dx;
  c->base   = round(c->base / dx) * dx;
  if (c->x < 0) c->x = 0.5 * c->tank.length;
  /* the block's left edge on the lattice, so that a width of one spacing is one column of particles */
  c->x = (round((c->x - 0.5 * c->width) / dx)) * dx + 0.5 * c->width;
  PetscCheck(c->x - 0.5 * c->width >= 0 && c->x + 0.5 * c->width <= c->tank.length &&
                 c->base + c->height <= c->tank.height,
             comm, PETSC_ERR_ARG_OUTOFRANGE,
             "The block (-drop_x %g, -drop_width %g, -drop_height %g, -drop_base %g m) must fit in the tank "
             "(-tank_length %g, -tank_height %g m)",
             (double)c->x, (double)c->width, (double)c->height, (double)c->base, (double)c->tank.length,
             (double)c->tank.height);
  scene->ctx        = c;
  scene->H          = c->base + c->height; /* B from the speed of the fall, sqrt(2 g H) */
  scene->lay        = DropLay;
  scene->body_force = SceneBodyForceGravity;
  scene->monitor    = DropMonitor;
  scene->destroy    = DropDestroy;
  TankSetExtent(&c->tank, par, scene);
  PetscCall(TankAddSolids(&c->tank, par, PETSC_FALSE, SPH_NO_BODY, scene));
  PetscFunctionReturn(0);
}
