static const char help[] =
    "sphwave: a 2-D numerical wave tank by Smoothed Particle Hydrodynamics (Dalrymple & Knio 2001).\n"
    "Run a scene with:  mpirun -n 2 sphwave -options_file input/breaking.opts [-option value ...]\n"
    "Options are grouped as -sph_* (scheme), -tank_* and -<scene>_* (geometry), -output_* (files).\n\n";

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include "sph_sim.h"
#include "sph_probes.h"
#include "sph_input.h"

/* Everything between PETSc's start and end, so that main can turn an input error into exit status 1. */
static PetscErrorCode Main(void)
{
  Sim      *sim = NULL;
  PetscBool has_help, dry = PETSC_FALSE;

  PetscFunctionBeginUser;
  PetscCall(PetscOptionsHasHelp(NULL, &has_help));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-dry_run", &dry, NULL)); /* print the plan and stop */
  PetscCall(SimCreate(PETSC_COMM_WORLD, &sim));
  if (has_help || dry) { /* the measurement options too: listed by -help, checked for typos by -dry_run */
    Probes pr;
    PetscCall(ProbesSetFromOptions(sim->comm, &sim->par, &sim->scene, &pr));
    PetscCall(ProbesDestroy(&pr));
  }
  if (has_help) { /* nothing to run */
  } else if (dry) {
    PetscCall(InputCheckUnusedOptions(sim->comm));
    PetscCall(SimPlan(sim));
  } else
    PetscCall(SimRun(sim));
  PetscCall(SimDestroy(&sim));
  if (has_help)
    PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                          "\nPETSc's own options (solvers, logging, debugging): sphwave -help -help_petsc\n"));
  PetscFunctionReturn(0);
}

/* -help shows sphwave's options first: PETSc would print its generic options at start-up, before them, so -help is
   kept from PETSc and set again afterwards; -help -help_petsc gives PETSc's own list as well, first. */
static PetscBool TakeHelp(int *argc, char **argv)
{
  PetscBool found = PETSC_FALSE, petsc = PETSC_FALSE;
  int       k, m                       = 1;

  for (k = 1; k < *argc; k++)
    if (!strcmp(argv[k], "-help_petsc")) petsc = PETSC_TRUE;
  if (petsc) return PETSC_FALSE;
  for (k = 1; k < *argc; k++) {
    if (!strcmp(argv[k], "-help") || !strcmp(argv[k], "--help") || !strcmp(argv[k], "-h"))
      found = PETSC_TRUE;
    else
      argv[m++] = argv[k];
  }
  *argc   = m;
  argv[m] = NULL;
  return found;
}

/* A mistyped -options_file is the commonest first error; PETSc would report it inside its banner, with every option
   "left". Checked before PETSc starts (on MPI started here, finalized after PETSc): argv's index of the file name
   that cannot be read, its errno in *err, or 0. */
static int UnreadableOptionsFile(int argc, char **argv, int *err)
{
  for (int k = 1; k < argc; k++) {
    FILE *f;
    if (strcmp(argv[k], "-options_file")) continue;
    if (k + 1 >= argc) {
      *err = EINVAL;
      return k;
    }
    f = fopen(argv[k + 1], "r");
    if (!f) {
      *err = errno;
      return k + 1;
    }
    fclose(f);
  }
  return 0;
}

int main(int argc, char **argv)
{
  PetscErrorCode  ierr;
  const PetscBool ours = TakeHelp(&argc, argv);
  int             bad, err = 0, rank = 0;

  if (MPI_Init(&argc, &argv) != MPI_SUCCESS) return 1;
  bad = UnreadableOptionsFile(argc, argv, &err);
  if (bad) {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    if (rank == 0) {
      if (err == EINVAL)
        fprintf(stderr, "sphwave: error: -options_file needs a file name\n");
      else
        fprintf(stderr, "sphwave: error: -options_file %s: cannot read it (%s)\n", argv[bad], strerror(err));
    }
    MPI_Finalize();
    return 1;
  }
  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  if (ours) {
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s", help));
    PetscCall(PetscOptionsSetValue(NULL, "-help", NULL));
  }
  PetscCall(InputErrorsInstall());
  PetscCall(SimSignalsInstall()); /* after PetscInitialize, which installs PETSc's handler of SIGTERM */
  ierr = Main();
  if (ierr && InputErrorRaised()) { /* the one line is printed: no banner, status 1 */
    (void)InputErrorExit(1, 5.0);   /* an error of one rank ends all of them */
    (void)PetscFinalize();
    MPI_Finalize();
    return 1;
  }
  if (ierr) return InputErrorExit((int)ierr, 5.0); /* PETSc's report of an internal fault is printed */
  PetscCall(PetscFinalize());
  MPI_Finalize();
  return 0;
}
