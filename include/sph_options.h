/* Option helpers shared by the scenes and the instruments. */
#ifndef SPHWAVE_OPTIONS_H
#define SPHWAVE_OPTIONS_H
#include <petscsys.h>

/* A list of reals whose default is empty, inside PetscOptionsBegin/End: -help shows "<none>" (PETSc would show
   the first entry of the scratch array the list is read into). */
#define SPHOptionsRealList(opt, text, v, n, set)                                               \
  do {                                                                                         \
    if (PetscOptionsObject->printhelp) {                                                       \
      PetscCall((*PetscHelpPrintf)(PetscOptionsObject->comm, "  %s <none>: %s\n", opt, text)); \
      *(n)   = 0;                                                                              \
      *(set) = PETSC_FALSE;                                                                    \
    } else                                                                                     \
      PetscCall(PetscOptionsRealArray(opt, text, "", v, n, set));                              \
  } while (0)
#endif
