/* Checkpoint and restart. The one io module that reads the whole simulation: a checkpoint is its state.
   The file: /particles holds one dataset per SPH_FIELD_CHECKPOINT field of the table (N rows, each rank's slab in
   its local order, the ranks one after the other); /run holds the
   options of the run, the XDMF elements of its snapshots and the names of its CSV files; attributes of / hold the
   scalars. A restart at the same rank count reads each rank's own slab back in the same order and the same cuts of
   the domain, so it continues bit for bit; at another count each rank reads a contiguous share and the particles
   migrate to their owners under cuts balanced anew. */
#include <errno.h>
#include <signal.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <hdf5.h>
#include "sph_sim.h"
#include "sph_checkpoint.h"
#include "sph_csv.h"
#include "sph_files.h"

#if !defined(PETSC_USE_REAL_DOUBLE)
  #error "checkpoint.c writes PetscReal as double"
#endif

#define H5CHK(e) \
  do { \
    if ((e) < 0) SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "HDF5 call failed: %s", #e); \
  } while (0)

#define CHECKPOINT_FORMAT "sphwave checkpoint 1"

static hid_t MemType(PetscDataType t)
{
  if (t == PETSC_REAL) return H5T_NATIVE_DOUBLE;
  if (t == PETSC_INT64) return H5T_NATIVE_INT64;
#if defined(PETSC_USE_64BIT_INDICES)
  return H5T_NATIVE_INT64;
#else
  return H5T_NATIVE_INT;
#endif
}

PetscErrorCode CheckpointOptionsRead(MPI_Comm comm, const SPHParams *par, CheckpointOptions *ck)
{
  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(ck, sizeof(*ck)));
  PetscCall(PetscStrncpy(ck->dir, par->output_dir, sizeof(ck->dir)));
  PetscOptionsBegin(comm, NULL, "Checkpoint and restart", "sphwave");
  PetscCall(PetscOptionsReal("-checkpoint_interval", "Simulated time between checkpoints (s); 0: none", "", ck->interval, &ck->interval, NULL));
  PetscCall(PetscOptionsReal("-checkpoint_wall", "Wall-clock time between checkpoints (min); 0: none", "", ck->wall, &ck->wall, NULL));
  PetscCall(PetscOptionsString("-checkpoint_dir", "Directory of checkpoint.h5 and checkpoint.prev.h5; default -output_dir", "", ck->dir, ck->dir, sizeof(ck->dir), NULL));
  PetscCall(PetscOptionsString("-restart", "Continue the run of this checkpoint file (give the options the run was started with)", "", ck->restart, ck->restart, sizeof(ck->restart), NULL));
  PetscOptionsEnd();
  PetscCheck(ck->interval >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-checkpoint_interval %g must be >= 0 s", (double)ck->interval);
  PetscCheck(ck->wall >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-checkpoint_wall %g must be >= 0 min", (double)ck->wall);
  PetscCheck(strlen(ck->dir) + 32 < sizeof(ck->dir), comm, PETSC_ERR_ARG_OUTOFRANGE, "-checkpoint_dir %s is too long", ck->dir);
  PetscCall(PetscTime(&ck->last));
  PetscFunctionReturn(0);
}

/* ---- signals: the handler only records which one came; the run acts on it at the end of a step ---- */
static volatile sig_atomic_t caught = 0;

static void OnSignal(int sig) { caught = sig; }

PetscErrorCode CheckpointSignalsInstall(void)
{
  struct sigaction sa;

  PetscFunctionBeginUser;
  memset(&sa, 0, sizeof(sa));
  sa.sa_handler = OnSignal;
  sa.sa_flags   = SA_RESTART; /* a signal during I/O or MPI must not fail the call */
  sigemptyset(&sa.sa_mask);
  PetscCheck(sigaction(SIGTERM, &sa, NULL) == 0 && sigaction(SIGUSR1, &sa, NULL) == 0, PETSC_COMM_SELF, PETSC_ERR_SYS, "Cannot install the signal handler: %s", strerror(errno));
  PetscFunctionReturn(0);
}

const char *CheckpointSignalName(int sig) { return sig == SIGTERM ? "TERM" : (sig == SIGUSR1 ? "USR1" : "?"); }

PetscErrorCode CheckpointDue(Sim *sim, PetscBool *write, int *sig)
{
  CheckpointOptions *ck   = &sim->ckpt;
  int                f[2] = {(int)caught, 0};

  PetscFunctionBeginUser;
  if (ck->wall > 0 && sim->rank == 0) { /* rank 0's clock decides, so the ranks agree */
    PetscLogDouble now;
    PetscCall(PetscTime(&now));
    f[1] = now - ck->last >= 60.0 * ck->wall;
  }
  /* one reduction of two ints per step: a signal to any rank (Slurm signals all, mpirun forwards USR1) stops all */
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, f, 2, MPI_INT, MPI_MAX, sim->comm));
  *sig   = f[0];
  *write = f[0] || f[1] ? PETSC_TRUE : PETSC_FALSE;
  if (ck->interval > 0 && sim->t >= sim->run.next_ckpt - 1e-9 * PetscMax(1.0, sim->run.next_ckpt)) *write = PETSC_TRUE;
  PetscFunctionReturn(0);
}

/* ---- HDF5 helpers: every rank calls each of them with the same names, sizes and attribute values ---- */
static PetscErrorCode AttrWrite(hid_t loc, const char *name, hid_t type, hsize_t n, const void *v)
{
  hid_t s, a;

  PetscFunctionBeginUser;
  H5CHK(s = n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, NULL));
  H5CHK(a = H5Acreate2(loc, name, type == H5T_NATIVE_DOUBLE ? H5T_IEEE_F64LE : H5T_STD_I64LE, s, H5P_DEFAULT, H5P_DEFAULT));
  H5CHK(H5Awrite(a, type, v));
  H5CHK(H5Aclose(a));
  H5CHK(H5Sclose(s));
  PetscFunctionReturn(0);
}

static PetscErrorCode AttrReal(hid_t loc, const char *name, PetscReal v) { return AttrWrite(loc, name, H5T_NATIVE_DOUBLE, 1, &v); }
static PetscErrorCode AttrInt(hid_t loc, const char *name, PetscInt64 v) { return AttrWrite(loc, name, H5T_NATIVE_INT64, 1, &v); }

/* Reads n values of attribute name; a missing one or one of another size means the file is not a checkpoint of
   this version. */
static PetscErrorCode AttrRead(MPI_Comm comm, const char *file, hid_t loc, const char *name, hid_t type, hsize_t n, void *v)
{
  hid_t    a, s;
  hssize_t np;

  PetscFunctionBeginUser;
  PetscCheck(H5Aexists(loc, name) > 0, comm, PETSC_ERR_FILE_UNEXPECTED, "-restart %s: not a sphwave checkpoint (no attribute %s)", file, name);
  H5CHK(a = H5Aopen(loc, name, H5P_DEFAULT));
  H5CHK(s = H5Aget_space(a));
  H5CHK(np = H5Sget_simple_extent_npoints(s));
  PetscCheck((hsize_t)np == n, comm, PETSC_ERR_FILE_UNEXPECTED, "-restart %s: attribute %s has %lld values, expected %llu", file, name, (long long)np, (unsigned long long)n);
  H5CHK(H5Aread(a, type, v));
  H5CHK(H5Sclose(s));
  H5CHK(H5Aclose(a));
  PetscFunctionReturn(0);
}

/* Collective: dataset name of N rows of bs values; this rank writes rows [off, off + n) from buf. */
static PetscErrorCode WriteRows(hid_t loc, hid_t dxpl, const char *name, hid_t ftype, hid_t mtype, hsize_t bs, hsize_t N, hsize_t off, hsize_t n, const void *buf)
{
  const int rnk = bs > 1 ? 2 : 1;
  hsize_t   dims[2] = {N, bs}, start[2] = {off, 0}, count[2] = {n, bs};
  hid_t     fs, ms, dcpl, ds;
  double    dummy = 0; /* H5Dwrite rejects NULL even with nothing selected */

  PetscFunctionBeginUser;
  H5CHK(fs = H5Screate_simple(rnk, dims, NULL));
  H5CHK(ms = H5Screate_simple(rnk, count, NULL));
  H5CHK(dcpl = H5Pcreate(H5P_DATASET_CREATE));
  H5CHK(H5Pset_fill_time(dcpl, H5D_FILL_TIME_NEVER));
  H5CHK(ds = H5Dcreate2(loc, name, ftype, fs, H5P_DEFAULT, dcpl, H5P_DEFAULT));
  if (n > 0) H5CHK(H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count, NULL));
  else {
    H5CHK(H5Sselect_none(fs));
    H5CHK(H5Sselect_none(ms));
  }
  if (N > 0) H5CHK(H5Dwrite(ds, mtype, ms, fs, dxpl, n > 0 && buf ? buf : (const void *)&dummy)); /* HDF5 1.10 fails on an empty dataset */
  H5CHK(H5Dclose(ds));
  H5CHK(H5Pclose(dcpl));
  H5CHK(H5Sclose(ms));
  H5CHK(H5Sclose(fs));
  PetscFunctionReturn(0);
}

/* Collective: rows [off, off + n) of dataset name (bs values each) into buf; *N (may be NULL) gets its rows. */
static PetscErrorCode ReadRows(MPI_Comm comm, const char *file, hid_t loc, hid_t dxpl, const char *name, hid_t mtype, hsize_t bs, hsize_t off, hsize_t n, void *buf, hsize_t *N)
{
  hsize_t dims[2] = {0, 1}, start[2] = {off, 0}, count[2] = {n, bs};
  hid_t   fs, ms, ds;
  int     rnk;
  double  dummy;

  PetscFunctionBeginUser;
  PetscCheck(H5Lexists(loc, name, H5P_DEFAULT) > 0, comm, PETSC_ERR_FILE_UNEXPECTED, "-restart %s: not a sphwave checkpoint (no dataset %s)", file, name);
  H5CHK(ds = H5Dopen2(loc, name, H5P_DEFAULT));
  H5CHK(fs = H5Dget_space(ds));
  H5CHK(rnk = H5Sget_simple_extent_ndims(fs));
  H5CHK(H5Sget_simple_extent_dims(fs, dims, NULL));
  PetscCheck((rnk == 1 && bs == 1) || (rnk == 2 && dims[1] == bs), comm, PETSC_ERR_FILE_UNEXPECTED, "-restart %s: dataset %s has the wrong shape", file, name);
  if (N) *N = dims[0];
  if (buf || n == 0) {
    PetscCheck(off + n <= dims[0], PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "-restart %s: dataset %s has %llu rows, fewer than %llu", file, name, (unsigned long long)dims[0], (unsigned long long)(off + n));
    H5CHK(ms = H5Screate_simple(rnk, count, NULL));
    if (n > 0) H5CHK(H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count, NULL));
    else {
      H5CHK(H5Sselect_none(fs));
      H5CHK(H5Sselect_none(ms));
    }
    if (dims[0] > 0) H5CHK(H5Dread(ds, mtype, ms, fs, dxpl, n > 0 ? buf : (void *)&dummy));
    H5CHK(H5Sclose(ms));
  }
  H5CHK(H5Sclose(fs));
  H5CHK(H5Dclose(ds));
  PetscFunctionReturn(0);
}

/* Collective: rank 0's text as a char dataset. */
static PetscErrorCode WriteText(MPI_Comm comm, hid_t loc, hid_t dxpl, const char *name, const char *text)
{
  PetscMPIInt rank;
  long long   len = text ? (long long)strlen(text) : 0;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Bcast(&len, 1, MPI_LONG_LONG, 0, comm));
  PetscCall(WriteRows(loc, dxpl, name, H5T_NATIVE_CHAR, H5T_NATIVE_CHAR, 1, (hsize_t)len, 0, rank ? 0 : (hsize_t)len, text));
  PetscFunctionReturn(0);
}

/* Collective: the whole text dataset on every rank (PetscFree it). */
static PetscErrorCode ReadText(MPI_Comm comm, const char *file, hid_t loc, hid_t dxpl, const char *name, char **text)
{
  hsize_t N;

  PetscFunctionBeginUser;
  PetscCall(ReadRows(comm, file, loc, dxpl, name, H5T_NATIVE_CHAR, 1, 0, 0, NULL, &N));
  PetscCall(PetscCalloc1(N + 1, text));
  PetscCall(ReadRows(comm, file, loc, dxpl, name, H5T_NATIVE_CHAR, 1, 0, N, *text, NULL));
  PetscFunctionReturn(0);
}

PetscErrorCode CheckpointWrite(Sim *sim, const char *grids, char *pathout, size_t pathlen)
{
  CheckpointOptions *ck = &sim->ckpt;
  ParticleView       P;
  char               path[PETSC_MAX_PATH_LEN], tmp[PETSC_MAX_PATH_LEN], prev[PETSC_MAX_PATH_LEN], *opts, csvnames[SPH_MAX_CSV * 64] = "", failed[PETSC_MAX_PATH_LEN] = "";
  PetscInt64         nloc, off = 0, N, *slab, csvn = 0, nguarded = 0;
  long long          csvlen[SPH_MAX_CSV];
  PetscReal          vmax;
  hid_t              fapl, f, g, dxpl;
  int                err = 0;

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(SimLogEvents.checkpoint, 0, 0, 0, 0));
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/checkpoint.h5", ck->dir));
  PetscCall(PetscSNPrintf(tmp, sizeof(tmp), "%s/checkpoint.h5.tmp", ck->dir));
  PetscCall(PetscSNPrintf(prev, sizeof(prev), "%s/checkpoint.prev.h5", ck->dir));
  if (sim->rank == 0) err = SPHMakeDirs(ck->dir, failed, sizeof(failed));
  PetscCallMPI(MPI_Bcast(&err, 1, MPI_INT, 0, sim->comm));
  PetscCheck(!err, sim->comm, PETSC_ERR_FILE_OPEN, "-checkpoint_dir %s: cannot create the directory %s (%s)", ck->dir, failed, strerror(err));
  if (sim->rank == 0) { /* the CSV files as long as they are now: a restart cuts them back to this */
    const char *names[SPH_MAX_CSV];
    PetscInt    n;
    PetscCall(CSVLengths(&n, names, csvlen));
    csvn = n;
    for (PetscInt k = 0; k < n; k++) {
      PetscCall(PetscStrlcat(csvnames, names[k], sizeof(csvnames)));
      PetscCall(PetscStrlcat(csvnames, "\n", sizeof(csvnames)));
    }
  }
  PetscCallMPI(MPI_Bcast(&csvn, 1, MPIU_INT64, 0, sim->comm));
  PetscCallMPI(MPI_Bcast(csvlen, (PetscMPIInt)csvn, MPI_LONG_LONG, 0, sim->comm));
  PetscCallMPI(MPI_Allreduce(&sim->vmax_prev, &vmax, 1, MPIU_REAL, MPI_MAX, sim->comm));
  {
    PetscInt64 n = sim->nguarded;
    PetscCallMPI(MPI_Allreduce(&n, &nguarded, 1, MPIU_INT64, MPI_SUM, sim->comm));
  }

  PetscCall(SimGetParticles(sim, &P));
  nloc = P.n;
  PetscCallMPI(MPI_Exscan(&nloc, &off, 1, MPIU_INT64, MPI_SUM, sim->comm));
  if (sim->rank == 0) off = 0;
  PetscCall(PetscMalloc1(sim->size + 1, &slab));
  slab[0] = 0;
  PetscCallMPI(MPI_Allgather(&nloc, 1, MPIU_INT64, slab + 1, 1, MPIU_INT64, sim->comm));
  for (PetscMPIInt r = 0; r < sim->size; r++) slab[r + 1] += slab[r];
  N = slab[sim->size];

  H5CHK(fapl = H5Pcreate(H5P_FILE_ACCESS));
  H5CHK(H5Pset_fapl_mpio(fapl, sim->comm, MPI_INFO_NULL));
  H5CHK(H5Pset_all_coll_metadata_ops(fapl, 1));
  H5CHK(H5Pset_coll_metadata_write(fapl, 1));
  H5CHK(f = H5Fcreate(tmp, H5F_ACC_TRUNC, H5P_DEFAULT, fapl));
  H5CHK(H5Pclose(fapl));
  H5CHK(dxpl = H5Pcreate(H5P_DATASET_XFER));
  H5CHK(H5Pset_dxpl_mpio(dxpl, H5FD_MPIO_COLLECTIVE));

  { /* the scalars; the scene's hooks are pure functions of t, so t restores the wavemaker and the tank's motion */
    const PetscInt64 grid[4] = {sim->dec.M, sim->dec.N, sim->dec.pm, sim->dec.pn}, laid[2] = {sim->mig.inv.nfluid + sim->nremoved, sim->mig.inv.nbound};
    const PetscReal  geom[9] = {sim->scene.lo[0], sim->scene.lo[1], sim->scene.hi[0], sim->scene.hi[1], sim->scene.tank_lo[0], sim->scene.tank_lo[1], sim->scene.tank_hi[0], sim->scene.tank_hi[1], sim->par.dx};
    PetscInt64       cuts[2 * 1024];
    const RunCounters *rc = &sim->run;
    PetscCheck(sim->dec.pm + sim->dec.pn + 2 <= 2048, sim->comm, PETSC_ERR_SUP, "Rank grid %" PetscInt_FMT " x %" PetscInt_FMT " too large for the checkpoint", sim->dec.pm, sim->dec.pn);
    for (PetscInt i = 0; i <= sim->dec.pm; i++) cuts[i] = sim->dec.cx[i];
    for (PetscInt j = 0; j <= sim->dec.pn; j++) cuts[sim->dec.pm + 1 + j] = sim->dec.cy[j];
    {
      hid_t s, a, st;
      H5CHK(st = H5Tcopy(H5T_C_S1));
      H5CHK(H5Tset_size(st, sizeof(CHECKPOINT_FORMAT)));
      H5CHK(s = H5Screate(H5S_SCALAR));
      H5CHK(a = H5Acreate2(f, "format", st, s, H5P_DEFAULT, H5P_DEFAULT));
      H5CHK(H5Awrite(a, st, CHECKPOINT_FORMAT));
      H5CHK(H5Aclose(a));
      H5CHK(H5Sclose(s));
      H5CHK(H5Tclose(st));
    }
    PetscCall(AttrReal(f, "t", sim->t));
    PetscCall(AttrReal(f, "dt", sim->dt));
    PetscCall(AttrReal(f, "vmax_prev", vmax));
    PetscCall(AttrReal(f, "imbalance_cut", sim->imbalance_cut));
    PetscCall(AttrInt(f, "step", sim->step));
    PetscCall(AttrInt(f, "nremoved", sim->nremoved));
    PetscCall(AttrInt(f, "nguarded", nguarded));
    PetscCall(AttrInt(f, "nrebalance", sim->nrebalance));
    PetscCall(AttrInt(f, "migrations", sim->mig.count));
    PetscCall(AttrInt(f, "migrate_force", sim->mig.force));
    PetscCall(AttrInt(f, "ranks", sim->size));
    PetscCall(AttrWrite(f, "grid", H5T_NATIVE_INT64, 4, grid));
    PetscCall(AttrWrite(f, "cuts", H5T_NATIVE_INT64, (hsize_t)(sim->dec.pm + sim->dec.pn + 2), cuts));
    PetscCall(AttrWrite(f, "slab", H5T_NATIVE_INT64, (hsize_t)sim->size + 1, slab));
    PetscCall(AttrWrite(f, "laid", H5T_NATIVE_INT64, 2, laid));
    PetscCall(AttrWrite(f, "geometry", H5T_NATIVE_DOUBLE, 9, geom));
    PetscCall(AttrInt(f, "nsnap", rc->nsnap));
    PetscCall(AttrReal(f, "next_snap", rc->next_snap));
    PetscCall(AttrReal(f, "next_diag", rc->next_diag));
    PetscCall(AttrReal(f, "next_probe", rc->next_probe));
    PetscCall(AttrReal(f, "next_checkpoint", rc->next_ckpt));
    PetscCall(AttrReal(f, "runup_max", rc->runup_max));
    PetscCall(AttrReal(f, "wall_seconds", rc->wall));
    PetscCall(AttrInt(f, "restarts", rc->restarts));
    PetscCall(AttrInt(f, "csv_count", csvn));
    if (csvn) PetscCall(AttrWrite(f, "csv_bytes", H5T_NATIVE_INT64, (hsize_t)csvn, csvlen));
  }
  H5CHK(g = H5Gcreate2(f, "run", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  PetscCall(WriteText(sim->comm, g, dxpl, "scene", sim->scene.name));
  PetscCall(PetscOptionsGetAll(NULL, &opts)); /* for the record: what the run was started with */
  PetscCall(WriteText(sim->comm, g, dxpl, "options", opts));
  PetscCall(PetscFree(opts));
  PetscCall(WriteText(sim->comm, g, dxpl, "xdmf_grids", grids));
  PetscCall(WriteText(sim->comm, g, dxpl, "csv_names", csvnames));
  H5CHK(H5Gclose(g));

  H5CHK(g = H5Gcreate2(f, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  for (PetscInt k = 0; k < SPHParticleNumFields; k++) {
    const ParticleField *fl = &SPHParticleFields[k];
    const hid_t          ft = fl->type == PETSC_REAL ? H5T_IEEE_F64LE : (fl->type == PETSC_INT64 ? H5T_STD_I64LE : H5T_STD_I32LE);
    if (!(fl->flags & SPH_FIELD_CHECKPOINT)) continue;
    PetscCall(WriteRows(g, dxpl, fl->name, ft, MemType(fl->type), (hsize_t)fl->bs, (hsize_t)N, (hsize_t)off, (hsize_t)nloc, ParticleFieldArray(&P, fl)));
  }
  /* the positions at the last migration decide when the next one comes */
  H5CHK(H5Gclose(g));
  PetscCall(SimRestoreParticles(sim, &P));
  H5CHK(H5Pclose(dxpl));
  H5CHK(H5Fclose(f)); /* collective: every rank's slab is in the file */
  PetscCall(PetscFree(slab));
  if (sim->rank == 0) {
    if (access(path, F_OK) == 0 && rename(path, prev) != 0) err = errno;
    if (!err && rename(tmp, path) != 0) err = errno;
  }
  PetscCallMPI(MPI_Bcast(&err, 1, MPI_INT, 0, sim->comm));
  PetscCheck(!err, sim->comm, PETSC_ERR_FILE_WRITE, "Cannot rename %s to %s: %s", tmp, path, strerror(err));
  if (pathout) PetscCall(PetscStrncpy(pathout, path, pathlen));
  PetscCall(PetscTime(&ck->last));
  PetscCall(PetscLogEventEnd(SimLogEvents.checkpoint, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

/* The decomposition cut at the checkpoint's cell ranges: weights 1/count per cell make every range weigh 1, so the
   balancing of DecompRecut reproduces the cuts exactly. */
static PetscErrorCode RestoreCuts(Sim *sim, const PetscInt64 *cuts)
{
  Decomp    *dec = &sim->dec;
  PetscReal *wx, *wy;

  PetscFunctionBeginUser;
  PetscCall(PetscMalloc2(dec->M, &wx, dec->N, &wy));
  for (PetscInt i = 0; i < dec->pm; i++)
    for (PetscInt64 c = cuts[i]; c < cuts[i + 1]; c++) wx[c] = 1.0 / (PetscReal)(cuts[i + 1] - cuts[i]);
  for (PetscInt j = 0; j < dec->pn; j++)
    for (PetscInt64 c = cuts[dec->pm + 1 + j]; c < cuts[dec->pm + 2 + j]; c++) wy[c] = 1.0 / (PetscReal)(cuts[dec->pm + 2 + j] - cuts[dec->pm + 1 + j]);
  PetscCall(DecompRecut(dec, wx, wy));
  PetscCall(PetscFree2(wx, wy));
  for (PetscInt i = 0; i <= dec->pm; i++) PetscCheck(dec->cx[i] == cuts[i], sim->comm, PETSC_ERR_PLIB, "The checkpoint's cuts were not reproduced");
  for (PetscInt j = 0; j <= dec->pn; j++) PetscCheck(dec->cy[j] == cuts[dec->pm + 1 + j], sim->comm, PETSC_ERR_PLIB, "The checkpoint's cuts were not reproduced");
  PetscCall(CellListDestroy(&sim->cl)); /* over the new box */
  PetscCall(CellListCreate(dec, sim->halo.radius, (2.0 + sim->par.list_skin) * sim->par.h, &sim->cl));
  PetscFunctionReturn(0);
}

/* Input errors for a checkpoint that is not of this scene, naming what differs. */
static PetscErrorCode CheckScene(Sim *sim, const char *file, const char *scene, const PetscReal *geom, const PetscInt64 *laid)
{
  const char *what[9] = {"domain x0", "domain y0", "domain x1", "domain y1", "tank x0", "tank y0", "tank x1", "tank y1", "-sph_dx"};
  const PetscReal now[9] = {sim->scene.lo[0], sim->scene.lo[1], sim->scene.hi[0], sim->scene.hi[1], sim->scene.tank_lo[0], sim->scene.tank_lo[1], sim->scene.tank_hi[0], sim->scene.tank_hi[1], sim->par.dx};

  PetscFunctionBeginUser;
  PetscCheck(!strcmp(scene, sim->scene.name), sim->comm, PETSC_ERR_USER_INPUT, "-restart %s: the checkpoint is of scene %s, this run's is %s: give the options the run was started with", file, scene, sim->scene.name);
  for (int k = 0; k < 9; k++)
    PetscCheck(PetscAbsReal(geom[k] - now[k]) <= 1e-9 * PetscMax(1.0, PetscAbsReal(now[k])), sim->comm, PETSC_ERR_USER_INPUT, "-restart %s: the checkpoint's %s is %g m, this run's %g m: give the options the run was started with", file, what[k], (double)geom[k], (double)now[k]);
  PetscCheck(laid[0] == sim->mig.inv.nfluid && laid[1] == sim->mig.inv.nbound, sim->comm, PETSC_ERR_USER_INPUT, "-restart %s: the checkpoint's run laid %lld fluid + %lld boundary particles, this run %" PetscInt_FMT " + %" PetscInt_FMT ": give the options the run was started with", file, (long long)laid[0], (long long)laid[1], sim->mig.inv.nfluid, sim->mig.inv.nbound);
  PetscFunctionReturn(0);
}

PetscErrorCode CheckpointRead(Sim *sim, const char *file)
{
  hid_t        fapl, f, g, dxpl;
  int          ok = 0;
  char        *scene, *text;
  PetscInt64   grid[4], laid[2], ranks, step, nremoved, nguarded = 0, nreb, migrations, force, nsnap, restarts, csvn, *slab, *cuts, off, n;
  PetscReal    geom[9], t, dt, vmax, imb;
  long long    csvlen[SPH_MAX_CSV];
  PetscBool    same;
  ParticleView P;
  RunCounters *rc = &sim->run;

  PetscFunctionBeginUser;
  if (sim->rank == 0) ok = access(file, R_OK) == 0 ? (H5Fis_hdf5(file) > 0 ? 2 : 1) : 0;
  PetscCallMPI(MPI_Bcast(&ok, 1, MPI_INT, 0, sim->comm));
  PetscCheck(ok, sim->comm, PETSC_ERR_FILE_OPEN, "-restart %s: cannot read the file", file);
  PetscCheck(ok == 2, sim->comm, PETSC_ERR_FILE_UNEXPECTED, "-restart %s: not an HDF5 file, so not a checkpoint", file);
  H5CHK(fapl = H5Pcreate(H5P_FILE_ACCESS));
  H5CHK(H5Pset_fapl_mpio(fapl, sim->comm, MPI_INFO_NULL));
  H5CHK(H5Pset_all_coll_metadata_ops(fapl, 1));
  H5CHK(f = H5Fopen(file, H5F_ACC_RDONLY, fapl));
  H5CHK(H5Pclose(fapl));
  H5CHK(dxpl = H5Pcreate(H5P_DATASET_XFER));
  H5CHK(H5Pset_dxpl_mpio(dxpl, H5FD_MPIO_COLLECTIVE));
  PetscCheck(H5Aexists(f, "format") > 0, sim->comm, PETSC_ERR_FILE_UNEXPECTED, "-restart %s: not a sphwave checkpoint", file);
  { /* the format's version: a checkpoint of another layout is refused by name, not misread */
    char  fmt[64] = "";
    hid_t a, st;
    H5CHK(a = H5Aopen(f, "format", H5P_DEFAULT));
    H5CHK(st = H5Aget_type(a));
    if (H5Tget_class(st) == H5T_STRING && H5Tget_size(st) < sizeof(fmt) && !H5Tis_variable_str(st)) H5CHK(H5Aread(a, st, fmt));
    H5CHK(H5Tclose(st));
    H5CHK(H5Aclose(a));
    PetscCheck(!strcmp(fmt, CHECKPOINT_FORMAT), sim->comm, PETSC_ERR_FILE_UNEXPECTED, "-restart %s: a checkpoint of format \"%s\", this sphwave reads \"%s\" only", file, fmt, CHECKPOINT_FORMAT);
  }
  PetscCheck(H5Lexists(f, "run", H5P_DEFAULT) > 0, sim->comm, PETSC_ERR_FILE_UNEXPECTED, "-restart %s: not a sphwave checkpoint (no /run)", file);
  H5CHK(g = H5Gopen2(f, "run", H5P_DEFAULT));
  PetscCall(ReadText(sim->comm, file, g, dxpl, "scene", &scene));
  PetscCall(AttrRead(sim->comm, file, f, "geometry", H5T_NATIVE_DOUBLE, 9, geom));
  PetscCall(AttrRead(sim->comm, file, f, "laid", H5T_NATIVE_INT64, 2, laid));
  PetscCall(CheckScene(sim, file, scene, geom, laid));
  PetscCall(PetscFree(scene));
  PetscCall(AttrRead(sim->comm, file, f, "t", H5T_NATIVE_DOUBLE, 1, &t));
  PetscCall(AttrRead(sim->comm, file, f, "dt", H5T_NATIVE_DOUBLE, 1, &dt));
  PetscCall(AttrRead(sim->comm, file, f, "vmax_prev", H5T_NATIVE_DOUBLE, 1, &vmax));
  PetscCall(AttrRead(sim->comm, file, f, "imbalance_cut", H5T_NATIVE_DOUBLE, 1, &imb));
  PetscCall(AttrRead(sim->comm, file, f, "step", H5T_NATIVE_INT64, 1, &step));
  PetscCall(AttrRead(sim->comm, file, f, "nremoved", H5T_NATIVE_INT64, 1, &nremoved));
  if (H5Aexists(f, "nguarded") > 0) PetscCall(AttrRead(sim->comm, file, f, "nguarded", H5T_NATIVE_INT64, 1, &nguarded)); /* not in earlier checkpoints */
  PetscCall(AttrRead(sim->comm, file, f, "nrebalance", H5T_NATIVE_INT64, 1, &nreb));
  PetscCall(AttrRead(sim->comm, file, f, "migrations", H5T_NATIVE_INT64, 1, &migrations));
  PetscCall(AttrRead(sim->comm, file, f, "migrate_force", H5T_NATIVE_INT64, 1, &force));
  PetscCall(AttrRead(sim->comm, file, f, "ranks", H5T_NATIVE_INT64, 1, &ranks));
  PetscCall(AttrRead(sim->comm, file, f, "grid", H5T_NATIVE_INT64, 4, grid));
  PetscCall(PetscMalloc2(ranks + 1, &slab, grid[2] + grid[3] + 2, &cuts));
  PetscCall(AttrRead(sim->comm, file, f, "slab", H5T_NATIVE_INT64, (hsize_t)ranks + 1, slab));
  PetscCall(AttrRead(sim->comm, file, f, "cuts", H5T_NATIVE_INT64, (hsize_t)(grid[2] + grid[3] + 2), cuts));
  PetscCall(AttrRead(sim->comm, file, f, "nsnap", H5T_NATIVE_INT64, 1, &nsnap));
  PetscCall(AttrRead(sim->comm, file, f, "next_snap", H5T_NATIVE_DOUBLE, 1, &rc->next_snap));
  PetscCall(AttrRead(sim->comm, file, f, "next_diag", H5T_NATIVE_DOUBLE, 1, &rc->next_diag));
  PetscCall(AttrRead(sim->comm, file, f, "next_probe", H5T_NATIVE_DOUBLE, 1, &rc->next_probe));
  PetscCall(AttrRead(sim->comm, file, f, "next_checkpoint", H5T_NATIVE_DOUBLE, 1, &rc->next_ckpt));
  PetscCall(AttrRead(sim->comm, file, f, "runup_max", H5T_NATIVE_DOUBLE, 1, &rc->runup_max));
  PetscCall(AttrRead(sim->comm, file, f, "wall_seconds", H5T_NATIVE_DOUBLE, 1, &rc->wall));
  PetscCall(AttrRead(sim->comm, file, f, "restarts", H5T_NATIVE_INT64, 1, &restarts));
  PetscCall(AttrRead(sim->comm, file, f, "csv_count", H5T_NATIVE_INT64, 1, &csvn));
  PetscCheck(csvn >= 0 && csvn <= SPH_MAX_CSV, sim->comm, PETSC_ERR_FILE_UNEXPECTED, "-restart %s: %lld CSV files", file, (long long)csvn);
  if (csvn) PetscCall(AttrRead(sim->comm, file, f, "csv_bytes", H5T_NATIVE_INT64, (hsize_t)csvn, csvlen));
  PetscCall(ReadText(sim->comm, file, g, dxpl, "csv_names", &text));
  if (sim->rank == 0) PetscCall(CSVResume(text, (PetscInt)csvn, csvlen));
  PetscCall(PetscFree(text));
  PetscCall(ReadText(sim->comm, file, g, dxpl, "xdmf_grids", &rc->grids));
  H5CHK(H5Gclose(g));
  PetscCheck(slab[ranks] + nremoved == laid[0] + laid[1], sim->comm, PETSC_ERR_FILE_UNEXPECTED, "-restart %s: %lld particles saved and %lld removed, but %lld laid", file, (long long)slab[ranks], (long long)nremoved, (long long)(laid[0] + laid[1]));

  /* the same rank grid over the same cells: each rank takes its own slab back, in its order */
  same = ranks == sim->size && grid[0] == sim->dec.M && grid[1] == sim->dec.N && grid[2] == sim->dec.pm && grid[3] == sim->dec.pn ? PETSC_TRUE : PETSC_FALSE;
  if (same) {
    off = slab[sim->rank];
    n   = slab[sim->rank + 1] - off;
  } else {
    const PetscInt64 N = slab[ranks], q = N / sim->size, r = N % sim->size;
    off = sim->rank * q + PetscMin(sim->rank, r);
    n   = q + (sim->rank < r ? 1 : 0);
  }
  PetscCall(DMSwarmSetLocalSizes(sim->sw, (PetscInt)n, 256));
  H5CHK(g = H5Gopen2(f, "particles", H5P_DEFAULT));
  PetscCall(SimGetParticles(sim, &P));
  for (PetscInt k = 0; k < SPHParticleNumFields; k++) {
    const ParticleField *fl = &SPHParticleFields[k];
    if (!(fl->flags & SPH_FIELD_CHECKPOINT)) continue;
    PetscCall(ReadRows(sim->comm, file, g, dxpl, fl->name, MemType(fl->type), (hsize_t)fl->bs, (hsize_t)off, (hsize_t)n, ParticleFieldArray(&P, fl), NULL));
  }
  PetscCall(SimRestoreParticles(sim, &P));
  PetscCall(MigratorDestroy(&sim->mig)); /* the invariants of the checkpoint's particles */
  PetscCall(MigratorCreate(sim->sw, sim->mig.dist, sim->mig.cfl, sim->mig.h, sim->mig.c0, &sim->mig));
  H5CHK(H5Gclose(g));
  H5CHK(H5Pclose(dxpl));
  H5CHK(H5Fclose(f));

  sim->t = t; sim->dt = dt; sim->step = (PetscInt)step; sim->vmax_prev = vmax;
  sim->nremoved = (PetscInt)nremoved; sim->nrebalance = (PetscInt)nreb;
  sim->nguarded = sim->rank == 0 ? (PetscInt)nguarded : 0;
  sim->rates_valid = PETSC_FALSE;
  sim->fault.cause = SPH_HEALTHY;
  if (same) {
    PetscCall(RestoreCuts(sim, cuts));
    sim->imbalance_cut = imb;
    sim->mig.force     = force ? PETSC_TRUE : PETSC_FALSE;
  } else PetscCall(SimRedistribute(sim)); /* this run's ranks: cuts balanced on the particles as they are now */
  sim->mig.count += (PetscInt)migrations;
  rc->nsnap    = (PetscInt)nsnap;
  rc->restarts = (PetscInt)restarts + 1;
  rc->resumed  = PETSC_TRUE;
  PetscCall(PetscFree2(slab, cuts));
  PetscFunctionReturn(0);
}
