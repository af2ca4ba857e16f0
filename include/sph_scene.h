/* A scene is data: an options file plus a builder that lays particles and describes the tank.
   The step loop never asks which scene it runs; it calls these hooks. */
#ifndef SPHWAVE_SCENE_H
#define SPHWAVE_SCENE_H
#include "sph_params.h"

enum { SPH_KIND_FLUID = 0, SPH_KIND_BOUNDARY = 1 };

/* Where a builder sends the particles it lays, in a deterministic order (the order defines the global ids). */
typedef struct ParticleSink {
  PetscErrorCode (*emit)(struct ParticleSink *, PetscReal x, PetscReal y, PetscInt kind, PetscReal rho);
  void *ctx;
} ParticleSink;

struct Sim;

typedef struct Scene {
  char      name[64];
  PetscReal lo[2], hi[2];           /* extent of the cell grid, m: every particle should stay inside */
  PetscReal tank_lo[2], tank_hi[2]; /* bounds of the first wall rows and the wall top: fluid below tank_hi[1] and
                                       outside [tank_lo, tank_hi] has leaked through a wall */
  PetscReal H;                      /* representative depth for the equation of state, m */
  void     *ctx;
  /* lays every particle once (called on every rank; the sink keeps those the rank owns) */
  PetscErrorCode (*lay)(struct Scene *, const SPHParams *, ParticleSink *);
  /* body force per unit mass at time t (gravity, or a moving frame's apparent gravity) */
  PetscErrorCode (*body_force)(struct Scene *, const SPHParams *, PetscReal t, PetscReal f[2]);
  /* optional: called at every diagnostics time, collective (e.g. the dam-break front) */
  PetscErrorCode (*monitor)(struct Scene *, struct Sim *, PetscBool final);
  PetscErrorCode (*destroy)(struct Scene *);
} Scene;

/* Reads -scene NAME and builds it. */
PetscErrorCode SceneCreateFromOptions(MPI_Comm comm, const SPHParams *par, Scene *scene);
PetscErrorCode SceneDestroy(Scene *scene);

/* Builders, one file each. */
PetscErrorCode SceneCreate_DamBreak(MPI_Comm comm, const SPHParams *par, Scene *scene);
PetscErrorCode SceneCreate_Still(MPI_Comm comm, const SPHParams *par, Scene *scene);

/* Gravity along -y (src/scenes/gravity.c). */
PetscErrorCode SceneBodyForceGravity(Scene *scene, const SPHParams *par, PetscReal t, PetscReal f[2]);

/* Shared pieces of the rectangular tank (src/scenes/tank.c). */
typedef struct {
  PetscReal length, height; /* interior [0, length] x [0, height], m */
} TankGeometry;
/* Reads -tank_length and -tank_height, rounded to whole multiples of dx so walls and fluid share one lattice. */
PetscErrorCode TankGeometryFromOptions(MPI_Comm comm, const SPHParams *par, TankGeometry *tank, PetscReal default_length, PetscReal default_height);
/* Cell-grid extent and interior of the tank (walls outside the interior, headroom above). */
void           TankSetExtent(const TankGeometry *tank, const SPHParams *par, Scene *scene);
/* Density that the Tait equation gives at the given depth below a free surface (rho0 at or above it). */
PetscReal      HydrostaticDensity(const SPHParams *par, PetscReal depth);
/* Fluid on the lattice (i + 1/2) dx filling [x0, x1] x [0, y1], hydrostatic below y1. */
PetscErrorCode TankLayFluidBlock(const SPHParams *par, PetscReal x0, PetscReal x1, PetscReal y1, ParticleSink *sink);
/* wall_rows rows of boundary particles on the left, right and bottom walls, continuing the fluid lattice;
   surface(x) gives the free-surface height above x for the hydrostatic start (NULL: none). */
PetscErrorCode TankLayWalls(const TankGeometry *tank, const SPHParams *par, PetscReal (*surface)(void *, PetscReal), void *ctx, ParticleSink *sink);
#endif
