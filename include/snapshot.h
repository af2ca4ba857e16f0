/* Snapshot output: one HDF5 file per snapshot written collectively by all ranks, plus a temporal XDMF
   collection (<dir>/sphwave.xmf) that ParaView opens as a time series. */
#ifndef SPHWAVE_SNAPSHOT_H
#define SPHWAVE_SNAPSHOT_H
#include <petscsys.h>

/* One per-particle dataset: n x bs values of type PETSC_REAL (bs 1, or 2 written as a padded 3-vector), PETSC_INT
   (written as int32) or PETSC_INT64. */
typedef struct {
  const char   *name;
  PetscInt      bs;
  PetscDataType type;
  const void   *data;
} SnapshotField;

#define SNAPSHOT_MAX_FIELDS 16

/* Rank-local particle data to write: positions (interleaved x0, y0, x1, y1, ...) and any fields. */
typedef struct {
  PetscInt         n; /* local particle count (may be 0 on some ranks) */
  const PetscReal *x; /* 2n: position, m */
  PetscInt         nfield;
  SnapshotField    field[SNAPSHOT_MAX_FIELDS];
} SnapshotData;

typedef struct _p_SnapshotWriter *SnapshotWriter;

/* Collective. Creates dir if missing and starts (truncates) <dir>/sphwave.xmf. */
PetscErrorCode SnapshotWriterCreate(MPI_Comm comm, const char dir[], SnapshotWriter *w);
/* Collective. Writes <dir>/snap_%06d.h5 (index) with group /Step_%06d holding datasets Coordinates (N x 3, z = 0),
   one per field (vectors N x 3 with z = 0), Rank (N, int32), and attribute Time; then rank 0 appends the grid to
   sphwave.xmf (well-formed after every call). Every rank passes the same fields in the same order. */
PetscErrorCode SnapshotWriterWrite(SnapshotWriter w, PetscInt index, PetscReal time, const SnapshotData *d);
PetscErrorCode SnapshotWriterDestroy(SnapshotWriter *w);
/* The <Grid> elements of the snapshots written so far (rank 0; "" elsewhere), for a checkpoint. */
PetscErrorCode SnapshotWriterGetGrids(SnapshotWriter w, const char **grids);
/* Collective: a restart continues the series: rank 0 takes grids (the checkpoint's) as the snapshots written so
   far and rewrites sphwave.xmf with them. */
PetscErrorCode SnapshotWriterSetGrids(SnapshotWriter w, const char *grids);
#endif
