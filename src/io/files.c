/* mkdir and stat are POSIX, not C11: request them explicitly because -std=c11 hides them in glibc. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include "sph_files.h"

static void Failed(char *failed, size_t n, const char *name)
{
  if (n == 0) return;
  strncpy(failed, name, n - 1);
  failed[n - 1] = 0;
}

int SPHMakeDirs(const char *path, char *failed, size_t n)
{
  char        tmp[4096];
  size_t      len = strlen(path);
  struct stat st;

  Failed(failed, n, path);
  if (len == 0) return ENOENT;
  if (len >= sizeof(tmp)) return ENAMETOOLONG;
  memcpy(tmp, path, len + 1);
  while (len > 1 && tmp[len - 1] == '/') tmp[--len] = 0;
  for (size_t i = 1; i <= len; i++)
    if (tmp[i] == '/' || tmp[i] == 0) {
      const char c = tmp[i];
      tmp[i]       = 0;
      /* EEXIST covers both "already a directory" and "a file is in the way": stat below tells them apart */
      if (mkdir(tmp, 0777) != 0 && errno != EEXIST) {
        const int e = errno;
        Failed(failed, n, tmp);
        return e;
      }
      tmp[i] = c;
    }
  if (stat(tmp, &st) != 0) return errno;
  return S_ISDIR(st.st_mode) ? 0 : ENOTDIR;
}
