/* Runs one Check suite inside PetscInitialize/PetscFinalize, for serial unit tests of library code that allocates
   with PETSc. Returns the process exit code: 0 when every test passed. */
#ifndef SPHWAVE_CHECK_PETSC_MAIN_H
#define SPHWAVE_CHECK_PETSC_MAIN_H
#include <check.h>
#include <petscsys.h>

static inline int CheckRunWithPetsc(int *argc, char ***argv, Suite *s)
{
  SRunner *sr;
  int      nf;

  if (PetscInitialize(argc, argv, NULL, NULL)) return 1;
  sr = srunner_create(s);
  srunner_run_all(sr, CK_NORMAL);
  nf = srunner_ntests_failed(sr);
  srunner_free(sr);
  if (PetscFinalize()) return 1;
  return nf == 0 ? 0 : 1;
}
#endif
