/* Still water at rest in a tank, started hydrostatic: it should stay still (a check of walls and pressure). */
#include "sph_scene.h"

typedef struct {
  TankGeometry tank;
  PetscReal    depth;
} StillCtx;

static PetscReal StillSurface(void *ctx, PetscReal x)
{
  (void)x;
  return ((StillCtx *)ctx)->depth;
}

static PetscErrorCode StillLay(Scene *scene, const SPHParams *par, ParticleSink *sink)
{
  StillCtx *c = (StillCtx *)scene->ctx;

  PetscFunctionBeginUser;
  PetscCall(TankLayFluidBlock(par, 0.0, c->tank.length, 0.0, c->depth, PETSC_TRUE, sink));
  PetscCall(TankLayWalls(&c->tank, par, StillSurface, c, sink));
  PetscFunctionReturn(0);
}

PetscErrorCode SceneCreate_Still(MPI_Comm comm, const SPHParams *par, Scene *scene)
{
  StillCtx *c;

  PetscFunctionBeginUser;
  PetscCall(PetscNew(&c));
  PetscCall(TankGeometryFromOptions(comm, par, &c->tank, 0.8, 0.6));
  c->depth = 0.4;
  PetscOptionsBegin(comm, NULL, "Still water", "sphwave");
  PetscCall(PetscOptionsReal("-tank_depth", "Still-water depth (m), rounded to a multiple of -sph_dx", "", c->depth,
                             &c->depth, NULL));
  PetscOptionsEnd();
  PetscCheck(c->depth > 0 && c->depth <= c->tank.height, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-tank_depth %g must be in (0, -tank_height = %g] m", (double)c->depth, (double)c->tank.height);
  c->depth          = PetscMax(1.0, round(c->depth / par->dx)) * par->dx;
  scene->ctx        = c;
  scene->H          = c->depth;
  scene->lay        = StillLay;
  scene->body_force = SceneBodyForceGravity;
  TankSetExtent(&c->tank, par, scene);
  PetscCall(TankAddSolids(&c->tank, par, PETSC_FALSE, SPH_NO_BODY, scene));
  PetscFunctionReturn(0);
}
