static const char help[] = "sphwave: a 2-D numerical wave tank by Smoothed Particle Hydrodynamics (Dalrymple & Knio 2001).\n"
                           "Run a scene with:  mpirun -n 2 sphwave -options_file input/breaking.opts [-option value ...]\n"
                           "Options are grouped as -sph_* (scheme), -tank_* and -<scene>_* (geometry), -output_* (files).\n\n";

#include "sph_sim.h"
#include "sph_probes.h"

int main(int argc, char **argv)
{
  Sim      *sim = NULL;
  PetscBool has_help;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCall(PetscOptionsHasHelp(NULL, &has_help));
  PetscCall(SimCreate(PETSC_COMM_WORLD, &sim));
  if (!has_help) PetscCall(SimRun(sim));
  else { /* list the measurement options too */
    Probes pr;
    PetscCall(ProbesSetFromOptions(sim->comm, &sim->par, &sim->scene, &pr));
    PetscCall(ProbesDestroy(&pr));
  }
  PetscCall(SimDestroy(&sim));
  PetscCall(PetscFinalize());
  return 0;
}
