/* Checkpoint and restart: the full state of a run in one HDF5 file (every particle's SPH_FIELD_CHECKPOINT fields,
   written in parallel, and the run's scalars and output counters), so a run stopped by a time limit or a signal
   continues, at any rank count, to the same result with its output files continued without gap or duplicate. */
#ifndef SPHWAVE_CHECKPOINT_H
#define SPHWAVE_CHECKPOINT_H
#include <petscsys.h>
#include "sph_params.h"

struct Sim;

/* What the run loop counts besides the particles; a checkpoint carries it so a restart's output goes on. */
typedef struct {
  PetscInt       nsnap;                                       /* snapshots written */
  PetscReal      next_snap, next_diag, next_probe, next_ckpt; /* next due times, simulated s */
  PetscReal      runup_max;                                   /* the run-up record's maximum so far, m */
  PetscLogDouble wall;                                        /* wall seconds of the parts of the run before this one */
  PetscInt       restarts;                                    /* times the run was continued from a checkpoint */
  PetscBool      resumed;                                     /* this part continues a checkpoint */
  char          *grids;                                       /* resumed, rank 0: XDMF elements of the snapshots so far */
} RunCounters;

typedef struct {
  PetscReal      interval;                 /* simulated s between checkpoints, 0: off */
  PetscReal      wall;                     /* wall minutes between checkpoints, 0: off */
  char           dir[PETSC_MAX_PATH_LEN];  /* where checkpoint.h5 goes */
  char           restart[PETSC_MAX_PATH_LEN]; /* -restart FILE, or "" */
  PetscLogDouble last;                     /* wall clock of the last checkpoint (or the start), rank 0 */
} CheckpointOptions;

/* Reads -checkpoint_interval, -checkpoint_wall, -checkpoint_dir and -restart. */
PetscErrorCode CheckpointOptionsRead(MPI_Comm comm, const SPHParams *par, CheckpointOptions *ck);
/* Collective: writes <dir>/checkpoint.h5 of the simulation as it is now (grids: the XDMF elements of the
   snapshots so far, from rank 0), through checkpoint.h5.tmp and a rename once every rank has closed it; the one
   before becomes checkpoint.prev.h5. path (may be NULL) gets the file's name. */
PetscErrorCode CheckpointWrite(struct Sim *sim, const char *grids, char *path, size_t len);
/* Collective, at the end of SimCreate: replaces the laid particles by the checkpoint's, distributed over this run's
   ranks, and restores time, step and counters. The scene must be the one of the checkpoint (name, spacing, extent,
   particles laid): a mismatch is an input error naming it. */
PetscErrorCode CheckpointRead(struct Sim *sim, const char *file);
/* SIGTERM and SIGUSR1 (what batch systems send before a time limit) only set a flag from now on; replaces PETSc's
   handler of SIGTERM (PETSc installs it once, in PetscInitialize, and does not touch SIGUSR1). */
PetscErrorCode CheckpointSignalsInstall(void);
/* Collective, once per step: whether a checkpoint is due (interval, wall clock or a signal, agreed by all ranks
   with one small reduction) and the signal that asks the run to stop afterwards (0: none). */
PetscErrorCode CheckpointDue(struct Sim *sim, PetscBool *write, int *sig);
/* "TERM", "USR1" */
const char    *CheckpointSignalName(int sig);
#endif
