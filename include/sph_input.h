/* What a user gets for bad input: one line on rank 0, "sphwave: error: <what>, <accepted>", and exit status 1,
   instead of PETSc's error banner (kept with -debug, and always for internal faults); and an option that nothing
   read is an error at start-up, with the closest valid name. */
#ifndef SPHWAVE_INPUT_H
#define SPHWAVE_INPUT_H
#include <petscsys.h>

/* Installs the one-line handler for input errors (PETSc's codes for wrong, out-of-range or incompatible
   arguments, user input and files), unless -debug is given, and the exit's communicator (collective, once). */
PetscErrorCode InputErrorsInstall(void);
/* An error ends the run (main, after the error's report, with the exit status it will return): at several ranks
   the ranks meet in a barrier on a communicator of its own; if they do not all arrive within `seconds` (the error
   was raised on some ranks while the others wait in a collective or step on), MPI_Abort ends every rank with the
   status. Returns status when all arrived, so the run can finalise as usual. */
int InputErrorExit(int status, double seconds);
/* Whether an input error was raised (main then exits with status 1). */
PetscBool InputErrorRaised(void);
/* Every option in the database that nothing read and that is sphwave's (one of its prefixes, or within two edits
   of one of its names) is an error naming the closest name (collective; call once every option has been read).
   With -options_left the same list is a warning instead, and PETSc reports at exit as usual. */
PetscErrorCode InputCheckUnusedOptions(MPI_Comm comm);
/* Warnings (rank 0, the run goes on) for a resolution that cannot give a usable answer: fewer than 5 spacings over
   the representative depth H, a sound speed below 10 times the free-fall speed sqrt(2 g H). */
PetscErrorCode InputWarnResolution(MPI_Comm comm, PetscReal H, PetscReal dx, PetscReal c0, PetscReal g);
/* Warning (rank 0) for a wall whose rows hold under 95 % of the kernel weight a fluid particle next to it should
   see there (sph_kernel_wall_share): 1 row at h >= 1.5 dx; with pressure walls (-sph_wall adami), also for rows
   that do not fill the support of a particle on the wall's surface, ceil(2 hcoef) (3 rows at h = 1.3 dx). */
PetscErrorCode InputWarnWallRows(MPI_Comm comm, PetscInt rows, PetscReal hcoef, PetscBool pressure_walls,
                                 PetscInt kernel);
/* The closest of n names to s by edit distance (for the suggestions; pure, for the tests); NULL if none is
   within max edits. */
const char *InputClosestName(const char *s, const char *const *names, PetscInt n, PetscInt max);
#endif
