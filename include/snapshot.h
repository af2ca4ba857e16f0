/* Snapshot output: one HDF5 file per snapshot written collectively by all ranks, plus a temporal XDMF
   collection (<dir>/sphwave.xmf) that ParaView opens as a time series. */
#ifndef SPHWAVE_SNAPSHOT_H
#define SPHWAVE_SNAPSHOT_H
#include <petscsys.h>

/* Rank-local particle data to write; arrays are SoA except x and v, which are interleaved (x0,y0,x1,y1,...). */
typedef struct {
  PetscInt          n;    /* local particle count (may be 0 on some ranks) */
  const PetscReal  *x;    /* 2n: position, m */
  const PetscReal  *v;    /* 2n: velocity, m/s */
  const PetscReal  *rho;  /* n: density, kg/m^3 */
  const PetscReal  *p;    /* n: pressure, Pa */
  const PetscInt   *kind; /* n: 0 fluid, 1 boundary */
  const PetscInt64 *gid;  /* n: global id */
} SnapshotData;

typedef struct _p_SnapshotWriter *SnapshotWriter;

/* Collective. Creates dir if missing and starts (truncates) <dir>/sphwave.xmf. */
PetscErrorCode SnapshotWriterCreate(MPI_Comm comm, const char dir[], SnapshotWriter *w);
/* Collective. Writes <dir>/snap_%06d.h5 (index) with group /Step_%06d holding datasets Coordinates (N x 3, z = 0),
   Velocity (N x 3, z = 0), Density (N), Pressure (N), Kind (N, int32), GlobalID (N, int64), Rank (N, int32), and
   attribute Time; then rank 0 appends the grid to sphwave.xmf (well-formed after every call). */
PetscErrorCode SnapshotWriterWrite(SnapshotWriter w, PetscInt index, PetscReal time, const SnapshotData *d);
PetscErrorCode SnapshotWriterDestroy(SnapshotWriter *w);
#endif
