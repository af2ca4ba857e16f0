/* The file system's one helper the io modules share: a directory tree created on demand. */
#ifndef SPHWAVE_FILES_H
#define SPHWAVE_FILES_H
#include <stddef.h>

/* mkdir -p: creates every missing component of path (existing directories are fine). Returns 0, or the errno of
   the component that could not be made (ENOTDIR if path itself is something else than a directory), its name in
   failed[n]. Not collective: one rank calls it and shares the result, so that all ranks fail together. */
int SPHMakeDirs(const char *path, char *failed, size_t n);
#endif
