/* The rectangular tank shared by the scenes: sizes, walls of boundary particles, hydrostatic fluid blocks.
   Walls continue the fluid lattice: the first wall row sits dx/2 outside the wall surface, the first fluid row dx/2
   inside it, a full spacing apart (half a spacing starves the lowest fluid row of pressure). */
#include "sph_scene.h"
#include "sph_eos.h"

/* Sizes are whole multiples of dx so that walls and fluid share one lattice. */
static PetscReal RoundToLattice(PetscReal L, PetscReal dx) { return PetscMax(1.0, round(L / dx)) * dx; }

PetscErrorCode TankGeometryFromOptions(MPI_Comm comm, const SPHParams *par, TankGeometry *tank,
                                       PetscReal default_length, PetscReal default_height)
{
  PetscFunctionBeginUser;
  tank->length       = default_length;
  tank->height       = default_height;
  tank->endwall_body = SPH_NO_BODY;
  PetscOptionsBegin(comm, NULL, "Tank", "sphwave");
  PetscCall(PetscOptionsReal("-tank_length", "Interior length of the tank (m)", "", tank->length, &tank->length, NULL));
  PetscCall(PetscOptionsReal("-tank_height", "Height of the tank walls (m)", "", tank->height, &tank->height, NULL));
  PetscOptionsEnd();
  PetscCheck(tank->length > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-tank_length %g must be > 0 m", (double)tank->length);
  PetscCheck(tank->height > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-tank_height %g must be > 0 m", (double)tank->height);
  tank->length = RoundToLattice(tank->length, par->dx);
  tank->height = RoundToLattice(tank->height, par->dx);
  PetscFunctionReturn(0);
}

void TankSetExtent(const TankGeometry *tank, const SPHParams *par, Scene *scene)
{
  const PetscReal L = tank->length, Ht = tank->height;
  const PetscReal wall = par->wall_rows * par->dx, margin = 2.0 * par->h;

  scene->lo[0] = -wall - margin;
  scene->lo[1] = -wall - margin;
  scene->hi[0] = L + wall + margin;
  scene->hi[1] = Ht + 0.5 * Ht + margin; /* headroom for splashes above the walls */
  /* a fluid particle beyond the first row of wall particles, below the top row of the walls, went through a wall
     (one that splashed onto the top of a wall and sits in its top row has not) */
  scene->tank_lo[0] = -0.5 * par->dx;
  scene->tank_lo[1] = -0.5 * par->dx;
  scene->tank_hi[0] = L + 0.5 * par->dx;
  scene->tank_hi[1] = Ht;
  scene->leak_top   = Ht - 0.5 * par->dx;
  scene->leaked     = TankLeaked;
}

PetscBool TankLeaked(const Scene *scene, PetscReal t, PetscReal x, PetscReal y)
{
  (void)t;
  return y < scene->leak_top && !(x >= scene->tank_lo[0] && x <= scene->tank_hi[0] && y >= scene->tank_lo[1])
             ? PETSC_TRUE
             : PETSC_FALSE;
}

PetscReal HydrostaticDensity(const SPHParams *par, PetscReal depth)
{
  if (depth <= 0) return par->rho0;
  return sph_eos_density(par->rho0 * par->g * depth, par->rho0, par->B, par->gamma);
}

PetscErrorCode TankLayFluidBlock(const SPHParams *par, PetscReal x0, PetscReal x1, PetscReal y0, PetscReal y1,
                                 PetscBool hydrostatic, ParticleSink *sink)
{
  const PetscReal dx = par->dx;
  const PetscInt  i0 = (PetscInt)round(x0 / dx), i1 = (PetscInt)round(x1 / dx), j0 = (PetscInt)round(y0 / dx),
                 nj   = (PetscInt)round(y1 / dx);
  const PetscReal top = nj * dx;

  PetscFunctionBeginUser;
  for (PetscInt j = j0; j < nj; j++)
    for (PetscInt i = i0; i < i1; i++) {
      const PetscReal y = (j + 0.5) * dx;
      PetscCall(sink->emit(sink, (i + 0.5) * dx, y, SPH_KIND_FLUID, SPH_NO_BODY,
                           hydrostatic ? HydrostaticDensity(par, top - y) : par->rho0));
    }
  PetscFunctionReturn(0);
}

PetscErrorCode TankLayWalls(const TankGeometry *tank, const SPHParams *par, PetscReal (*surface)(void *, PetscReal),
                            void *ctx, ParticleSink *sink)
{
  const PetscReal dx = par->dx;
  const PetscInt  nx = (PetscInt)round(tank->length / dx), ny = (PetscInt)round(tank->height / dx);
  const PetscInt  R = par->wall_rows;

  PetscFunctionBeginUser;
  /* every lattice point within R rows outside the interior: corners are filled as well */
  for (PetscInt j = -R; j < ny; j++)
    for (PetscInt i = -R; i < nx + R; i++) {
      const PetscReal x = (i + 0.5) * dx, y = (j + 0.5) * dx;
      if (i >= 0 && i < nx && j >= 0) continue;
      const PetscReal top = surface ? surface(ctx, x) : -PETSC_MAX_REAL;
      PetscCall(sink->emit(sink, x, y, SPH_KIND_BOUNDARY, i >= nx && j >= 0 ? tank->endwall_body : SPH_NO_BODY,
                           HydrostaticDensity(par, top - y)));
    }
  PetscFunctionReturn(0);
}

PetscErrorCode TankAddSolids(const TankGeometry *tank, const SPHParams *par, PetscBool roof, PetscInt body,
                             Scene *scene)
{
  const PetscReal L = tank->length, Ht = tank->height, w = par->wall_rows * par->dx;
  SPHPolygon      P;

  PetscFunctionBeginUser;
  /* the walls stand on the bed and the roof rests on them: the edges they share are seams, not wet */
  sph_polygon_rect(-w, 0.0, 0.0, Ht, &P); /* left */
  P.wet[SPH_RECT_BOTTOM] = 0;
  P.wet[SPH_RECT_TOP]    = !roof;
  PetscCall(SceneAddSolid(scene, &P, body));
  sph_polygon_rect(L, 0.0, L + w, Ht, &P); /* right */
  P.wet[SPH_RECT_BOTTOM] = 0;
  P.wet[SPH_RECT_TOP]    = !roof;
  PetscCall(SceneAddSolid(scene, &P, body));
  sph_polygon_rect(-w, -w, L + w, 0.0, &P); /* bed */
  PetscCall(SceneAddSolid(scene, &P, body));
  if (roof) {
    sph_polygon_rect(-w, Ht, L + w, Ht + w, &P);
    PetscCall(SceneAddSolid(scene, &P, body));
  }
  PetscFunctionReturn(0);
}
