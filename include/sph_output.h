/* What a run writes: snapshots (HDF5 + XDMF), diagnostics.csv, summary.json. */
#ifndef SPHWAVE_OUTPUT_H
#define SPHWAVE_OUTPUT_H
#include "sph_sim.h"
#include "snapshot.h"

typedef struct {
  SnapshotWriter snap;
  PetscInt       nsnap;
  PetscReal     *pbuf;    /* pressure for the snapshot, grown as needed */
  PetscInt       pcap;
  FILE          *diag;    /* rank 0 only */
} Output;

PetscErrorCode OutputCreate(Sim *sim, Output *out);
PetscErrorCode OutputDestroy(Output *out);
PetscErrorCode OutputSnapshot(Sim *sim, Output *out);
/* One diagnostics.csv row (collective): time, dt, steps, fluid particles, energies, max |v|, max |rho/rho0 - 1|,
   and fluid particles outside the tank (leaked through a wall). */
PetscErrorCode OutputDiagnostics(Sim *sim, Output *out);
PetscErrorCode OutputSummary(Sim *sim, PetscLogDouble wall);
/* The whole run: steps to tfinal (or -sph_max_steps) with output, progress line and summary. */
PetscErrorCode SimRun(Sim *sim);
#endif
