/* A prescribed motion read from a CSV file of two columns, time (s) and value (sph_series.h): rank 0 reads it,
   every rank builds the same spline. */
#include <ctype.h>
#include <stdlib.h>
#include "sph_scene.h"

PetscErrorCode SceneLoadMotion(MPI_Comm comm, const char *option, const char *path, PetscReal scale, SPHSeries *s)
{
  PetscMPIInt rank;
  PetscInt    n = 0, cap = 0, bad = 0;
  double     *buf = NULL;
  int         err;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (!rank) {
    FILE *f = fopen(path, "r");
    char  line[1024];
    if (f) {
      PetscInt lineno = 0;
      while (fgets(line, sizeof(line), f)) {
        char  *p = line, *q;
        double t, y;
        lineno++;
        while (isspace((unsigned char)*p)) p++;
        if (!*p || *p == '#' || isalpha((unsigned char)*p)) continue; /* blank, comment or header */
        t = strtod(p, &q);
        if (q == p) {
          bad = lineno;
          break;
        }
        p = q;
        while (isspace((unsigned char)*p) || *p == ',' || *p == ';') p++;
        y = strtod(p, &q);
        if (q == p) {
          bad = lineno;
          break;
        }
        if (n == cap) {
          cap = ParticleCapacity(cap, n + 1);
          buf = realloc(buf, 2 * (size_t)cap * sizeof(double));
          PetscCheck(buf, PETSC_COMM_SELF, PETSC_ERR_MEM, "Out of memory reading %s", path);
        }
        buf[2 * n]     = t;
        buf[2 * n + 1] = y * scale;
        n++;
      }
      fclose(f);
    } else
      n = -1;
  }
  PetscCallMPI(MPI_Bcast(&n, 1, MPIU_INT, 0, comm));
  PetscCallMPI(MPI_Bcast(&bad, 1, MPIU_INT, 0, comm));
  PetscCheck(n >= 0, comm, PETSC_ERR_FILE_OPEN, "%s %s: cannot open the file", option, path);
  PetscCheck(!bad, comm, PETSC_ERR_FILE_UNEXPECTED,
             "%s %s: line %" PetscInt_FMT " is not two numbers (time in s, value)", option, path, bad);
  PetscCheck(n >= 2, comm, PETSC_ERR_FILE_UNEXPECTED,
             "%s %s: %" PetscInt_FMT " samples; at least 2 rows of time (s), value are needed", option, path, n);
  if (rank) buf = malloc(2 * (size_t)n * sizeof(double));
  PetscCheck(buf, PETSC_COMM_SELF, PETSC_ERR_MEM, "Out of memory for %s", path);
  PetscCallMPI(MPI_Bcast(buf, (PetscMPIInt)(2 * n), MPI_DOUBLE, 0, comm));
  {
    double *t = malloc((size_t)n * sizeof(double)), *y = malloc((size_t)n * sizeof(double));
    PetscCheck(t && y, PETSC_COMM_SELF, PETSC_ERR_MEM, "Out of memory for %s", path);
    for (PetscInt k = 0; k < n; k++) {
      t[k] = buf[2 * k];
      y[k] = buf[2 * k + 1];
    }
    err = sph_series_create((int)n, t, y, s);
    free(t);
    free(y);
  }
  free(buf);
  PetscCheck(err != -2, PETSC_COMM_SELF, PETSC_ERR_MEM, "Out of memory for %s", path);
  PetscCheck(err == 0, comm, PETSC_ERR_FILE_UNEXPECTED, "%s %s: the times must increase strictly from row to row",
             option, path);
  PetscFunctionReturn(0);
}
