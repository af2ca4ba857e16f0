/* The run's CSV files (diagnostics, instruments, scenes' monitors), opened by rank 0 through one door so a
   checkpoint can record how long each one was and a restart can cut each back to that length and append. */
#ifndef SPHWAVE_CSV_H
#define SPHWAVE_CSV_H
#include <stdio.h>
#include <petscsys.h>

#define SPH_MAX_CSV 16

/* Opens dir/name for writing rows. Fresh (*resumed false): truncated, and header written as its first line (NULL:
   the caller writes its own, e.g. a column per gauge). On a restart whose checkpoint recorded this file (CSVResume):
   the file cut back to its length at the checkpoint, positioned at its end, *resumed true (the header is there
   already); if the file is not there (a restart into another directory, to branch a run), it starts fresh. resumed
   may be NULL. Not collective: the rank that writes calls it. */
PetscErrorCode CSVOpen(const char *dir, const char *name, const char *header, FILE **f, PetscBool *resumed);
/* Closes a file from CSVOpen (NULL is fine). */
PetscErrorCode CSVClose(FILE **f);
/* The open files and their lengths in bytes, flushed (for a checkpoint): *n entries in names[], len[]. */
PetscErrorCode CSVLengths(PetscInt *n, const char *names[SPH_MAX_CSV], long long len[SPH_MAX_CSV]);
/* A restart: the files of the checkpoint (names separated by newlines) and their lengths; CSVOpen of one of them
   resumes it. Files the checkpoint does not name start fresh. */
PetscErrorCode CSVResume(const char *names, PetscInt n, const long long *len);
#endif
