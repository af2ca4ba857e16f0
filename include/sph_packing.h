/* Packing of the fluid against sloping and polygonal walls at lay time: the fluid lattice leaves a staircase gap
   against a wall that is not aligned with it. Iterations of a soft-sphere repulsion (force 1 - r/rc, rc = 1.5 dx)
   among the particles near the wall, with the boundary particles and the rest of the lattice held fixed, spread them
   to the spacing they have on a flat bed. A monotone repulsion, unlike the SPH kernel's gradient (zero at r = 0),
   cannot leave pairs stuck close together. Pure geometry: no MPI, so every rank computes the same packing and unit
   tests call it directly. */
#ifndef SPHWAVE_PACKING_H
#define SPHWAVE_PACKING_H
#include <petscsys.h>

typedef struct {
  PetscInt   n;
  PetscReal *x, *y;
  PetscBool *movable; /* fluid near a solid; the rest (boundary, far fluid, virtual points above the surface) fixed */
} SPHPackSet;

/* Moves the movable points by dr = 0.1 rc sum_j (1 - r_ij/rc) e_ij (e_ij the unit vector from j to i), at most
   dx/10 per iteration, never moving a point toward a wall closer than min_clear (clearance(x, y): signed distance);
   stops after iters iterations or when no point moves by more than 1e-4 dx. *done: iterations run; *last: largest move
   of the last one (m). */
PetscErrorCode SPHPack(SPHPackSet *S, PetscReal dx, PetscInt iters,
                       PetscReal (*clearance)(void *, PetscReal, PetscReal), void *ctx, PetscReal min_clear,
                       PetscInt *done, PetscReal *last);
#endif
