/* The HDF5 call check the io modules share (snapshots, checkpoints). */
#ifndef SPHWAVE_HDF5_H
#define SPHWAVE_HDF5_H
#include <hdf5.h>
#include <petscsys.h>

/* PETSc 3.18 has no public PetscCallHDF5; HDF5 signals failure with any negative herr_t/hid_t. */
#define H5CHK(e)                                                                      \
  do {                                                                                \
    if ((e) < 0) SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "HDF5 call failed: %s", #e); \
  } while (0)
#endif
