/* Snapshot writer: one HDF5 file per snapshot written collectively with parallel HDF5 (MPI-IO), plus a temporal
   XDMF collection <dir>/sphwave.xmf kept by rank 0 so ParaView can open the whole run as a time series. */
/* mkdir/stat are POSIX, not C11: request them explicitly because -std=c11 hides them in glibc. */
#define _POSIX_C_SOURCE 200809L
#include "snapshot.h"
#include "sph_files.h"

#include <errno.h>
#include <hdf5.h>
#include "sph_hdf5.h"
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>

#if !defined(H5_HAVE_PARALLEL)
#  error "snapshot.c needs a parallel HDF5 build (libhdf5-openmpi-dev)"
#endif

#define XMF_NAME "sphwave.xmf"

struct _p_SnapshotWriter {
  MPI_Comm    comm; /* private duplicate so our collectives never mix with the caller's traffic */
  PetscMPIInt rank;
  char        dir[PETSC_MAX_PATH_LEN];
  /* rank 0 only: concatenated <Grid> elements of all snapshots written so far */
  char  *grids;
  size_t glen, gcap;
  /* scratch buffers, grown on demand and reused across calls */
  double  *buf3; /* 3n doubles: padded xyz vectors, also reused for PetscReal->double packing */
  size_t   cap3;
  int32_t *ibuf; /* n int32: Kind (if PetscInt is not int32) and Rank */
  size_t   capi;
};

/* ---------------------------------------------------------------------------------------------------------------- */
/* Helpers                                                                                                          */

/* Grow *buf to hold at least n elements of size sz; grows by 25% extra so slowly rising particle counts do not
   reallocate on every snapshot. Contents are not preserved (buffers are refilled before each use). */
static PetscErrorCode GrowBuffer(void **buf, size_t *cap, size_t n, size_t sz)
{
  PetscFunctionBeginUser;
  if (n > *cap) {
    size_t ncap = n + n / 4 + 16;
    PetscCall(PetscFree(*buf));
    PetscCall(PetscMalloc(ncap * sz, buf));
    *cap = ncap;
  }
  PetscFunctionReturn(0);
}

/* Append printf-formatted text to the rank-0 grid buffer. */
static PetscErrorCode GridsAppend(SnapshotWriter w, const char fmt[], ...)
{
  va_list ap;
  int     n;

  PetscFunctionBeginUser;
  va_start(ap, fmt);
  n = vsnprintf(NULL, 0, fmt, ap);
  va_end(ap);
  PetscCheck(n >= 0, PETSC_COMM_SELF, PETSC_ERR_SYS, "vsnprintf failed");
  if (w->glen + (size_t)n + 1 > w->gcap) {
    size_t ncap = 2 * (w->glen + (size_t)n + 1);
    PetscCall(PetscRealloc(ncap, &w->grids));
    w->gcap = ncap;
  }
  va_start(ap, fmt);
  (void)vsnprintf(w->grids + w->glen, w->gcap - w->glen, fmt, ap);
  va_end(ap);
  w->glen += (size_t)n;
  PetscFunctionReturn(0);
}

/* Rank 0: rewrite the whole collection into a temp file and rename it over sphwave.xmf, so a reader (ParaView
   polling the file during a run) never sees a half-written document. */
static PetscErrorCode WriteXmfFile(SnapshotWriter w)
{
  char  path[PETSC_MAX_PATH_LEN], tmp[PETSC_MAX_PATH_LEN];
  FILE *fp;
  int   bad;

  PetscFunctionBeginUser;
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/%s", w->dir, XMF_NAME));
  PetscCall(PetscSNPrintf(tmp, sizeof(tmp), "%s/.%s.tmp", w->dir, XMF_NAME));
  fp = fopen(tmp, "w");
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "Cannot open %s: %s", tmp, strerror(errno));
  fputs("<?xml version=\"1.0\" ?>\n"
        "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
        "<Xdmf Version=\"2.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
        " <Domain>\n"
        "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n",
        fp);
  if (w->glen) fwrite(w->grids, 1, w->glen, fp);
  fputs("  </Grid>\n"
        " </Domain>\n"
        "</Xdmf>\n",
        fp);
  bad = ferror(fp);
  bad = (fclose(fp) != 0) || bad; /* fclose flushes: a full disk shows up here */
  if (bad) {
    (void)remove(tmp);
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "Error writing %s", tmp);
  }
  PetscCheck(rename(tmp, path) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "rename(%s, %s) failed: %s", tmp, path,
             strerror(errno));
  PetscFunctionReturn(0);
}

/* Rank 0: append the <Grid> of one snapshot to the in-memory collection. */
static PetscErrorCode GridsAddSnapshot(SnapshotWriter w, const char h5name[], const char grp[], double time,
                                       long long N, const SnapshotData *d)
{
  PetscFunctionBeginUser;
  PetscCall(GridsAppend(w, "   <Grid Name=\"%s\" GridType=\"Uniform\">\n", grp + 1));
  PetscCall(GridsAppend(w, "    <Time Value=\"%.17g\"/>\n", time));
  /* SWIFT and the Xdmf library write both NumberOfElements and Dimensions for Polyvertex; readers differ in which they
   * use. */
  PetscCall(GridsAppend(
      w, "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"%lld\" Dimensions=\"%lld\"/>\n", N, N));
  PetscCall(GridsAppend(w, "    <Geometry GeometryType=\"XYZ\">\n"));
  PetscCall(GridsAppend(w,
                        "     <DataItem Dimensions=\"%lld 3\" NumberType=\"Float\" Precision=\"8\" "
                        "Format=\"HDF\">%s:%s/Coordinates</DataItem>\n",
                        N, h5name, grp));
  PetscCall(GridsAppend(w, "    </Geometry>\n"));
  for (PetscInt i = 0; i <= d->nfield; i++) { /* the fields, then Rank */
    const char     *name = i < d->nfield ? d->field[i].name : "Rank";
    const PetscBool vec  = i < d->nfield && d->field[i].bs > 1;
    const PetscBool real = i < d->nfield && d->field[i].type == PETSC_REAL;
    const int       prec = real || (i < d->nfield && d->field[i].type == PETSC_INT64) ? 8 : 4;
    char            dims[64];
    if (vec)
      PetscCall(PetscSNPrintf(dims, sizeof(dims), "%lld 3", N));
    else
      PetscCall(PetscSNPrintf(dims, sizeof(dims), "%lld", N));
    PetscCall(GridsAppend(w, "    <Attribute Name=\"%s\" AttributeType=\"%s\" Center=\"Node\">\n", name,
                          vec ? "Vector" : "Scalar"));
    PetscCall(GridsAppend(
        w, "     <DataItem Dimensions=\"%s\" NumberType=\"%s\" Precision=\"%d\" Format=\"HDF\">%s:%s/%s</DataItem>\n",
        dims, real ? "Float" : "Int", prec, h5name, grp, name));
    PetscCall(GridsAppend(w, "    </Attribute>\n"));
  }
  PetscCall(GridsAppend(w, "   </Grid>\n"));
  PetscFunctionReturn(0);
}

/* Collective: create dataset name (N x bs, or N if bs == 1) in grp and write this rank's rows [off, off+nloc).
   Every rank must call this, also with nloc == 0, because dataset creation and collective writes are collective. */
static PetscErrorCode WriteDataset(hid_t grp, hid_t dxpl, const char name[], hid_t ftype, hid_t mtype, int bs,
                                   hsize_t N, hsize_t off, hsize_t nloc, const void *buf)
{
  const int rnk      = bs > 1 ? 2 : 1;
  hsize_t   dims[2]  = {N, (hsize_t)bs};
  hsize_t   start[2] = {off, 0};
  hsize_t   count[2] = {nloc, (hsize_t)bs};
  hid_t     fs, ms, dcpl, ds;
  double    dummy = 0; /* H5Dwrite rejects a NULL buffer even when nothing is selected */

  PetscFunctionBeginUser;
  PetscCheck(nloc == 0 || buf, PETSC_COMM_SELF, PETSC_ERR_ARG_NULL, "No data for %s on a rank with %llu particles",
             name, (unsigned long long)nloc);
  H5CHK(fs = H5Screate_simple(rnk, dims, NULL));
  H5CHK(ms = H5Screate_simple(rnk, count, NULL));
  H5CHK(dcpl = H5Pcreate(H5P_DATASET_CREATE));
  /* Parallel HDF5 allocates contiguous storage at creation; skip the fill pass since every element is written. */
  H5CHK(H5Pset_fill_time(dcpl, H5D_FILL_TIME_NEVER));
  H5CHK(ds = H5Dcreate2(grp, name, ftype, fs, H5P_DEFAULT, dcpl, H5P_DEFAULT));
  if (nloc > 0) {
    H5CHK(H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count, NULL));
  } else {
    H5CHK(H5Sselect_none(fs));
    H5CHK(H5Sselect_none(ms));
  }
  /* An empty contiguous dataset has no file storage (address undefined) and HDF5 1.10 fails a collective write to
     it with "addr overflow". N is global, so all ranks skip together and the calls stay matched. */
  if (N > 0) H5CHK(H5Dwrite(ds, mtype, ms, fs, dxpl, nloc > 0 ? buf : (const void *)&dummy));
  H5CHK(H5Dclose(ds));
  H5CHK(H5Pclose(dcpl));
  H5CHK(H5Sclose(ms));
  H5CHK(H5Sclose(fs));
  PetscFunctionReturn(0);
}

/* Fill out with n 3-vectors (a0, a1, 0) from an interleaved 2-D PetscReal array. */
static void Pad3(double *out, const PetscReal *in, PetscInt n)
{
  for (PetscInt i = 0; i < n; i++) {
    out[3 * i + 0] = (double)in[2 * i + 0];
    out[3 * i + 1] = (double)in[2 * i + 1];
    out[3 * i + 2] = 0.0;
  }
}

/* Write an n-vector of PetscReal as a double dataset, packing only if PetscReal is not double. */
static PetscErrorCode WriteRealScalar(SnapshotWriter w, hid_t grp, hid_t dxpl, const char name[], const PetscReal *a,
                                      PetscInt n, hsize_t N, hsize_t off)
{
  const void *buf = a;

  PetscFunctionBeginUser;
#if !defined(PETSC_USE_REAL_DOUBLE)
  for (PetscInt i = 0; i < n; i++) w->buf3[i] = (double)a[i];
  buf = w->buf3;
#else
  (void)w;
#endif
  PetscCall(WriteDataset(grp, dxpl, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 1, N, off, (hsize_t)n, buf));
  PetscFunctionReturn(0);
}

/* ---------------------------------------------------------------------------------------------------------------- */
/* Public interface                                                                                                 */

PetscErrorCode SnapshotWriterCreate(MPI_Comm comm, const char dir[], SnapshotWriter *w)
{
  SnapshotWriter sw;
  PetscErrorCode ierr0                      = 0;
  int            errno0                     = 0;
  char           failed[PETSC_MAX_PATH_LEN] = "";

  PetscFunctionBeginUser;
  /* PetscValidPointer lives in a private PETSc header in 3.18, so check by hand. */
  PetscCheck(dir && w, PETSC_COMM_SELF, PETSC_ERR_ARG_NULL, "Null argument");
  /* leave room for "/snap_NNNNNN.h5" so file names are never silently truncated */
  PetscCheck(strlen(dir) + 32 < PETSC_MAX_PATH_LEN, PETSC_COMM_SELF, PETSC_ERR_ARG_SIZ,
             "Output directory name too long: %s", dir);
  PetscCall(PetscNew(&sw));
  PetscCallMPI(MPI_Comm_dup(comm, &sw->comm));
  PetscCallMPI(MPI_Comm_rank(sw->comm, &sw->rank));
  PetscCall(PetscStrncpy(sw->dir, dir, sizeof(sw->dir)));
  { /* HDF5's own error stack only with -debug: a failed write is reported as one line */
    PetscBool debug = PETSC_FALSE;
    PetscCall(PetscOptionsHasName(NULL, NULL, "-debug", &debug));
    if (!debug) H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  }
  /* Only rank 0 touches the file system here; share its result so all ranks fail together instead of
     the others hanging in the next collective. */
  if (sw->rank == 0) {
    errno0 = SPHMakeDirs(sw->dir, failed, sizeof(failed));
    if (!errno0) ierr0 = WriteXmfFile(sw); /* truncate: start an empty (but valid) collection */
  }
  PetscCallMPI(MPI_Bcast(&errno0, 1, MPI_INT, 0, sw->comm));
  PetscCheck(!errno0, sw->comm, PETSC_ERR_FILE_OPEN, "-output_dir %s: cannot create the directory %s (%s)", dir, failed,
             strerror(errno0));
  PetscCallMPI(MPI_Bcast(&ierr0, 1, MPI_INT, 0, sw->comm));
  PetscCheck(!ierr0, sw->comm, PETSC_ERR_FILE_OPEN, "-output_dir %s: cannot write %s/sphwave.xmf", dir, dir);
  PetscCallMPI(MPI_Barrier(sw->comm)); /* directory exists for everybody before any rank opens a file in it */
  *w = sw;
  PetscFunctionReturn(0);
}

PetscErrorCode SnapshotWriterWrite(SnapshotWriter w, PetscInt index, PetscReal time, const SnapshotData *d)
{
  char           h5name[64], grpname[64], path[PETSC_MAX_PATH_LEN];
  int64_t        nloc, off = 0, N = 0;
  hid_t          fapl, f, grp, dxpl, as, at;
  double         t = (double)time;
  PetscMPIInt    rank;
  PetscErrorCode ierr0 = 0;

  PetscFunctionBeginUser;
  PetscCheck(w && d, PETSC_COMM_SELF, PETSC_ERR_ARG_NULL, "Null argument");
  rank = w->rank;
  PetscCheck(index >= 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "Snapshot index %" PetscInt_FMT " is negative",
             index);
  PetscCheck(d->n >= 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "Local particle count %" PetscInt_FMT " is negative",
             d->n);
  /* Arrays may be NULL only on ranks without particles; catch it here rather than as a segfault while packing. */
  PetscCheck(d->nfield >= 0 && d->nfield <= SNAPSHOT_MAX_FIELDS, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
             "SnapshotData has %" PetscInt_FMT " fields (at most %d)", d->nfield, SNAPSHOT_MAX_FIELDS);
  PetscCheck(d->n == 0 || d->x, PETSC_COMM_SELF, PETSC_ERR_ARG_NULL,
             "SnapshotData has no positions for %" PetscInt_FMT " particles", d->n);
  for (PetscInt i = 0; i < d->nfield; i++) {
    const SnapshotField *fl = &d->field[i];
    PetscCheck(d->n == 0 || fl->data, PETSC_COMM_SELF, PETSC_ERR_ARG_NULL,
               "Snapshot field %s is NULL for %" PetscInt_FMT " particles", fl->name, d->n);
    PetscCheck((fl->type == PETSC_REAL && (fl->bs == 1 || fl->bs == 2)) ||
                   ((fl->type == PETSC_INT || fl->type == PETSC_INT64) && fl->bs == 1),
               PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG,
               "Snapshot field %s: only real scalars and 2-vectors and integer scalars are written", fl->name);
  }
  nloc = (int64_t)d->n;
  PetscCallMPI(MPI_Exscan(&nloc, &off, 1, MPI_INT64_T, MPI_SUM, w->comm));
  if (rank == 0) off = 0; /* MPI_Exscan leaves rank 0's result undefined */
  PetscCallMPI(MPI_Allreduce(&nloc, &N, 1, MPI_INT64_T, MPI_SUM, w->comm));

  PetscCall(PetscSNPrintf(h5name, sizeof(h5name), "snap_%06lld.h5", (long long)index));
  PetscCall(PetscSNPrintf(grpname, sizeof(grpname), "/Step_%06lld", (long long)index));
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/%s", w->dir, h5name));

  PetscCall(GrowBuffer((void **)&w->buf3, &w->cap3, 3 * (size_t)nloc, sizeof(double)));
  PetscCall(GrowBuffer((void **)&w->ibuf, &w->capi, (size_t)nloc, sizeof(int32_t)));

  H5CHK(fapl = H5Pcreate(H5P_FILE_ACCESS));
  H5CHK(H5Pset_fapl_mpio(fapl, w->comm, MPI_INFO_NULL));
  /* All ranks do identical metadata operations, so let HDF5 do them collectively (fewer small I/O requests). */
  H5CHK(H5Pset_all_coll_metadata_ops(fapl, 1));
  H5CHK(H5Pset_coll_metadata_write(fapl, 1));
  f = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  { /* a file that cannot be made (directory gone, disk full, a directory in its place) stops the run on every rank
       with one message; what was written before is untouched */
    int bad = f < 0, anybad;
    PetscCallMPI(MPI_Allreduce(&bad, &anybad, 1, MPI_INT, MPI_MAX, w->comm));
    if (anybad) {
      if (f >= 0) H5Fclose(f);
      H5Pclose(fapl);
      SETERRQ(w->comm, PETSC_ERR_FILE_WRITE,
              "Could not create the snapshot %s (t = %g s): the directory is gone, full or not writable, or something "
              "else has that name; the run stops here, and the %lld snapshots before it are intact and listed in %s/%s",
              path, (double)t, (long long)index, w->dir, XMF_NAME);
    }
  }
  H5CHK(H5Pclose(fapl));
  H5CHK(grp = H5Gcreate2(f, grpname, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));

  /* Attributes are metadata: every rank writes the same value collectively. */
  H5CHK(as = H5Screate(H5S_SCALAR));
  H5CHK(at = H5Acreate2(grp, "Time", H5T_IEEE_F64LE, as, H5P_DEFAULT, H5P_DEFAULT));
  H5CHK(H5Awrite(at, H5T_NATIVE_DOUBLE, &t));
  H5CHK(H5Aclose(at));
  H5CHK(H5Sclose(as));

  H5CHK(dxpl = H5Pcreate(H5P_DATASET_XFER));
  H5CHK(H5Pset_dxpl_mpio(dxpl, H5FD_MPIO_COLLECTIVE));

  Pad3(w->buf3, d->x, d->n);
  PetscCall(WriteDataset(grp, dxpl, "Coordinates", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 3, (hsize_t)N, (hsize_t)off,
                         (hsize_t)nloc, w->buf3));
  for (PetscInt i = 0; i < d->nfield; i++) {
    const SnapshotField *fl = &d->field[i];
    if (fl->type == PETSC_REAL && fl->bs == 2) {
      Pad3(w->buf3, (const PetscReal *)fl->data, d->n);
      PetscCall(WriteDataset(grp, dxpl, fl->name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 3, (hsize_t)N, (hsize_t)off,
                             (hsize_t)nloc, w->buf3));
    } else if (fl->type == PETSC_REAL) {
      PetscCall(WriteRealScalar(w, grp, dxpl, fl->name, (const PetscReal *)fl->data, d->n, (hsize_t)N, (hsize_t)off));
    } else if (fl->type == PETSC_INT64) {
      PetscCall(WriteDataset(grp, dxpl, fl->name, H5T_STD_I64LE, H5T_NATIVE_INT64, 1, (hsize_t)N, (hsize_t)off,
                             (hsize_t)nloc, fl->data));
    } else {
#if defined(PETSC_USE_64BIT_INDICES)
      for (PetscInt k = 0; k < d->n; k++) w->ibuf[k] = (int32_t)((const PetscInt *)fl->data)[k];
      PetscCall(WriteDataset(grp, dxpl, fl->name, H5T_STD_I32LE, H5T_NATIVE_INT32, 1, (hsize_t)N, (hsize_t)off,
                             (hsize_t)nloc, w->ibuf));
#else
      /* PetscInt is a plain int here, which is what H5T_NATIVE_INT describes: no copy needed. */
      PetscCall(WriteDataset(grp, dxpl, fl->name, H5T_STD_I32LE, H5T_NATIVE_INT, 1, (hsize_t)N, (hsize_t)off,
                             (hsize_t)nloc, fl->data));
#endif
    }
  }
  for (PetscInt i = 0; i < d->n; i++) w->ibuf[i] = (int32_t)rank;
  PetscCall(WriteDataset(grp, dxpl, "Rank", H5T_STD_I32LE, H5T_NATIVE_INT32, 1, (hsize_t)N, (hsize_t)off, (hsize_t)nloc,
                         w->ibuf));

  H5CHK(H5Pclose(dxpl));
  H5CHK(H5Gclose(grp));
  H5CHK(H5Fclose(f)); /* collective; the .h5 is complete on disk before the .xmf can reference it */

  if (rank == 0) {
    ierr0 = GridsAddSnapshot(w, h5name, grpname, t, (long long)N, d);
    if (!ierr0) ierr0 = WriteXmfFile(w);
  }
  /* Keep ranks in agreement about failure so the caller's error path is collective too. */
  PetscCallMPI(MPI_Bcast(&ierr0, 1, MPI_INT, 0, w->comm));
  PetscCheck(!ierr0, w->comm, PETSC_ERR_FILE_WRITE, "Could not update %s/%s", w->dir, XMF_NAME);
  PetscFunctionReturn(0);
}

PetscErrorCode SnapshotWriterDestroy(SnapshotWriter *w)
{
  PetscFunctionBeginUser;
  if (!w || !*w) PetscFunctionReturn(0);
  PetscCall(PetscFree((*w)->grids));
  PetscCall(PetscFree((*w)->buf3));
  PetscCall(PetscFree((*w)->ibuf));
  PetscCallMPI(MPI_Comm_free(&(*w)->comm));
  PetscCall(PetscFree(*w));
  PetscFunctionReturn(0);
}

PetscErrorCode SnapshotWriterGetGrids(SnapshotWriter w, const char **grids)
{
  PetscFunctionBeginUser;
  *grids = w->rank == 0 && w->grids ? w->grids : "";
  PetscFunctionReturn(0);
}

PetscErrorCode SnapshotWriterSetGrids(SnapshotWriter w, const char *grids)
{
  PetscErrorCode ierr0 = 0;

  PetscFunctionBeginUser;
  if (w->rank == 0) {
    w->glen = 0;
    if (grids && grids[0]) ierr0 = GridsAppend(w, "%s", grids);
    if (!ierr0) ierr0 = WriteXmfFile(w);
  }
  PetscCallMPI(MPI_Bcast(&ierr0, 1, MPI_INT, 0, w->comm));
  PetscCheck(!ierr0, w->comm, PETSC_ERR_FILE_WRITE, "Could not update %s/%s", w->dir, XMF_NAME);
  PetscFunctionReturn(0);
}
