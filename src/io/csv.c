/* One table of the run's open CSV files. It is process-wide because the files are opened by modules that know
   nothing of each other (output, probes, the scenes' monitors); only rank 0 writes CSV, so only rank 0's table is
   filled. */
#include <errno.h>
#include <string.h>
#include <unistd.h>
#include "sph_csv.h"

typedef struct {
  char  name[64];
  FILE *f;
} CSVEntry;

static CSVEntry  open_csv[SPH_MAX_CSV];
static PetscInt  nopen;
static char      resume_name[SPH_MAX_CSV][64];
static long long resume_len[SPH_MAX_CSV];
static PetscInt  nresume;

PetscErrorCode CSVResume(const char *names, PetscInt n, const long long *len)
{
  const char *s = names;

  PetscFunctionBeginUser;
  PetscCheck(n <= SPH_MAX_CSV, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "The checkpoint names %" PetscInt_FMT " CSV files (at most %d)", n, SPH_MAX_CSV);
  for (nresume = 0; nresume < n && s && *s; nresume++) {
    const char *e = strchr(s, '\n');
    size_t      l = e ? (size_t)(e - s) : strlen(s);
    PetscCheck(l < sizeof(resume_name[0]), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "A CSV name in the checkpoint is too long");
    memcpy(resume_name[nresume], s, l);
    resume_name[nresume][l] = 0;
    resume_len[nresume]     = len[nresume];
    s                       = e ? e + 1 : NULL;
  }
  PetscCheck(nresume == n, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "The checkpoint's list of CSV files is damaged");
  PetscFunctionReturn(0);
}

PetscErrorCode CSVOpen(const char *dir, const char *name, const char *header, FILE **f, PetscBool *resumedp)
{
  char      path[PETSC_MAX_PATH_LEN];
  long long len   = -1;
  PetscBool fresh = PETSC_FALSE, *resumed = resumedp ? resumedp : &fresh;

  PetscFunctionBeginUser;
  PetscCheck(nopen < SPH_MAX_CSV && strlen(name) < sizeof(open_csv[0].name), PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
             "Too many CSV files (%d) or too long a name: %s", SPH_MAX_CSV, name);
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/%s", dir, name));
  for (PetscInt k = 0; k < nresume; k++)
    if (!strcmp(resume_name[k], name)) len = resume_len[k];
  if (len >= 0 && access(path, F_OK) != 0 && errno == ENOENT) len = -1; /* a restart into another directory: new */
  if (len >= 0) { /* rows written after the checkpoint by the interrupted run go */
    long long have;
    *f = fopen(path, "r+");
    PetscCheck(*f, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "Cannot continue %s from the checkpoint: %s", path,
               strerror(errno));
    PetscCheck(fseek(*f, 0, SEEK_END) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_READ, "Cannot seek in %s", path);
    have = (long long)ftell(*f);
    PetscCheck(have >= len, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "%s has %lld bytes, fewer than the %lld it had at the checkpoint: it is not this run's", path, have,
               len);
    PetscCheck(ftruncate(fileno(*f), (off_t)len) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE,
               "Cannot cut %s back to its length at the checkpoint: %s", path, strerror(errno));
    PetscCheck(fseek(*f, (long)len, SEEK_SET) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_READ, "Cannot seek in %s", path);
    *resumed = PETSC_TRUE;
  } else {
    *f = fopen(path, "w");
    PetscCheck(*f, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "Cannot write %s (check -output_dir)", path);
    *resumed = PETSC_FALSE;
    if (header) fprintf(*f, "%s\n", header);
  }
  PetscCall(PetscStrncpy(open_csv[nopen].name, name, sizeof(open_csv[0].name)));
  open_csv[nopen++].f = *f;
  PetscFunctionReturn(0);
}

PetscErrorCode CSVClose(FILE **f)
{
  PetscFunctionBeginUser;
  if (!*f) PetscFunctionReturn(0);
  for (PetscInt k = 0; k < nopen; k++)
    if (open_csv[k].f == *f) open_csv[k] = open_csv[--nopen];
  fclose(*f);
  *f = NULL;
  PetscFunctionReturn(0);
}

PetscErrorCode CSVLengths(PetscInt *n, const char *names[SPH_MAX_CSV], long long len[SPH_MAX_CSV])
{
  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < nopen; k++) {
    PetscCheck(fflush(open_csv[k].f) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "Cannot write %s: %s",
               open_csv[k].name, strerror(errno));
    names[k] = open_csv[k].name;
    len[k]   = (long long)ftell(open_csv[k].f);
  }
  *n = nopen;
  PetscFunctionReturn(0);
}
