/* Standalone smoke test for the snapshot writer: each rank builds a small fake particle set and writes three
   snapshots; tests/check_output.py then validates the HDF5 files and the XDMF collection (also with ParaView).
   Usage: mpiexec -n P ./test_snapshot [outdir]   (default outdir: snaptest_out) */
#include "snapshot.h"

int main(int argc, char **argv)
{
  const PetscReal times[3] = {0.0, 0.5, 1.0};
  PetscMPIInt     rank, size;
  PetscInt        n, first = 0;
  PetscReal      *x, *v, *rho, *p;
  PetscInt       *kind;
  PetscInt64     *gid;
  SnapshotWriter  w;
  SnapshotData    d;
  const char     *dir = "snaptest_out";

  /* Take the directory before PetscInitialize so PETSc never sees it as an option. */
  if (argc > 1 && argv[1][0] != '-') dir = argv[1];
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));

  /* rank r owns 10 + r particles; with 3+ ranks, rank 1 is empty to exercise the zero-particle path */
  n = (size >= 3 && rank == 1) ? 0 : 10 + rank;
  for (PetscMPIInt r = 0; r < rank; r++) first += (size >= 3 && r == 1) ? 0 : 10 + r;

  PetscCall(PetscMalloc6(2 * n, &x, 2 * n, &v, n, &rho, n, &p, n, &kind, n, &gid));
  for (PetscInt i = 0; i < n; i++) {
    PetscInt64 g = first + i;
    gid[i]       = g;
    x[2 * i + 0] = (PetscReal)g;
    x[2 * i + 1] = 2.0 * (PetscReal)g;
    v[2 * i + 0] = 0.1 * (PetscReal)g;
    v[2 * i + 1] = -0.1 * (PetscReal)g;
    rho[i]       = 1000.0 + (PetscReal)g;
    p[i]         = 10.0 * (PetscReal)g;
    kind[i]      = (PetscInt)(g % 2);
  }
  d.n        = n;
  d.x        = x;
  d.nfield   = 5;
  d.field[0] = (SnapshotField){"Velocity", 2, PETSC_REAL, v};
  d.field[1] = (SnapshotField){"Density", 1, PETSC_REAL, rho};
  d.field[2] = (SnapshotField){"Pressure", 1, PETSC_REAL, p};
  d.field[3] = (SnapshotField){"Kind", 1, PETSC_INT, kind};
  d.field[4] = (SnapshotField){"GlobalID", 1, PETSC_INT64, gid};

  PetscCall(SnapshotWriterCreate(PETSC_COMM_WORLD, dir, &w));
  for (PetscInt s = 0; s < 3; s++) {
    /* move particles a little between steps so the time series is visibly different */
    for (PetscInt i = 0; i < 2 * n; i++) x[i] += v[i] * 0.5 * (PetscReal)(s > 0);
    PetscCall(SnapshotWriterWrite(w, 10 * s, times[s], &d));
  }
  PetscCall(SnapshotWriterDestroy(&w));
  PetscCall(PetscFree6(x, v, rho, p, kind, gid));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "test_snapshot: wrote 3 snapshots to %s on %d ranks\n", dir, size));
  PetscCall(PetscFinalize());
  return 0;
}
