/*
 * atomic.c - the runner's atomic output files (runner_impl.h): temporary
 * file in the target's directory, fsync, rename.
 */
#include "runner_impl.h"

#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

__attribute__((format(printf, 3, 4))) static int afail(char *message, size_t length, const char *fmt, ...)
{
  if (message && length) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(message, length, fmt, ap);
    va_end(ap);
  }
  return -1;
}

static const char *file_kind(mode_t mode)
{
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

/* The directory part of path ("." for a bare name); NULL: out of memory. */
static char *dir_of(const char *path)
{
  const char *slash = strrchr(path, '/');
  if (!slash) return strdup(".");
  if (slash == path) return strdup("/");
  const size_t n = (size_t)(slash - path);
  char *d = malloc(n + 1);
  if (d) {
    memcpy(d, path, n);
    d[n] = 0;
  }
  return d;
}

/* An existing target must be a regular file. */
static int check_target(const char *path, char *message, size_t length)
{
  struct stat st;
  if (lstat(path, &st) == 0) {
    if (!S_ISREG(st.st_mode))
      return afail(message, length, "%s: exists and is %s, not a regular file: refusing to replace it", path,
                   file_kind(st.st_mode));
    return 0;
  }
  if (errno == ENOENT) return 0;
  return afail(message, length, "%s: cannot check the output path: %s", path, strerror(errno));
}

int tb_atomic_check(const char *path, char *message, size_t length)
{
  if (!path || !*path) return afail(message, length, "the path is empty");
  if (check_target(path, message, length)) return -1;
  char *dir = dir_of(path);
  if (!dir) return afail(message, length, "out of memory");
  struct stat st;
  int status = 0;
  if (stat(dir, &st) != 0 || (errno = ENOTDIR, !S_ISDIR(st.st_mode)) || access(dir, W_OK | X_OK) != 0)
    status = afail(message, length, "%s: cannot create the output file in %s: %s", path, dir, strerror(errno));
  free(dir);
  return status;
}

int tb_atomic_open(tb_atomic_file *a, const char *path, char *message, size_t length)
{
  *a = (tb_atomic_file){0};
  if (tb_atomic_check(path, message, length)) return -1;
  const size_t n = strlen(path);
  a->path = strdup(path);
  a->tmp = malloc(n + sizeof ".tmpXXXXXX");
  if (!a->path || !a->tmp) {
    tb_atomic_abort(a);
    return afail(message, length, "out of memory");
  }
  memcpy(a->tmp, path, n);
  memcpy(a->tmp + n, ".tmpXXXXXX", sizeof ".tmpXXXXXX");
  const int fd = mkstemp(a->tmp);
  if (fd < 0) {
    const int e = errno;
    free(a->tmp);
    a->tmp = NULL;
    tb_atomic_abort(a);
    char *dir = dir_of(path);
    afail(message, length, "%s: cannot create the output file in %s: %s", path, dir ? dir : ".", strerror(e));
    free(dir);
    return -1;
  }
  fchmod(fd, 0644); /* mkstemp's 0600 is for temporaries; this is a file to share */
  a->f = fdopen(fd, "w");
  if (!a->f) {
    const int e = errno;
    close(fd);
    tb_atomic_abort(a);
    return afail(message, length, "%s: cannot open the output stream: %s", path, strerror(e));
  }
  return 0;
}

int tb_atomic_commit(tb_atomic_file *a, char *message, size_t length)
{
  if (!a->f || !a->tmp) {
    tb_atomic_abort(a);
    return afail(message, length, "the output file is not open");
  }
  errno = 0;
  int status = 0;
  if (ferror(a->f) || fflush(a->f) != 0 || fsync(fileno(a->f)) != 0)
    status = afail(message, length, "%s: cannot write the output file: %s", a->path, strerror(errno ? errno : EIO));
  if (fclose(a->f) != 0 && !status)
    status = afail(message, length, "%s: cannot write the output file: %s", a->path, strerror(errno));
  a->f = NULL;
  /* The path may have been replaced by something else meanwhile. */
  if (!status) status = check_target(a->path, message, length);
  if (!status && rename(a->tmp, a->path) != 0)
    status = afail(message, length, "%s: cannot rename %s into place: %s", a->path, a->tmp, strerror(errno));
  if (!status) {
    free(a->tmp); /* renamed: nothing to remove */
    a->tmp = NULL;
  }
  tb_atomic_abort(a);
  return status;
}

void tb_atomic_abort(tb_atomic_file *a)
{
  if (a->f) fclose(a->f);
  if (a->tmp) unlink(a->tmp);
  free(a->tmp);
  free(a->path);
  *a = (tb_atomic_file){0};
}
