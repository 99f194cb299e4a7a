/*
 * tb_stream.h - internal to the libraries (not installed): opening a file
 * for reading without hanging on a FIFO that nobody writes to.
 *
 * open(2) on a FIFO blocks until a writer opens it, for ever if none does
 * (found by probing: `validate CASE fifo` hung). The file is opened
 * non-blocking; a FIFO then waits, with poll(2), at most TB_STREAM_FIFO_WAIT
 * seconds for its first data or its writer's hang-up, and fails with
 * ETIMEDOUT otherwise. Blocking is restored for the reads, so a pipe being
 * written (a process substitution) is read to its end.
 */
#ifndef TB_STREAM_H
#define TB_STREAM_H

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#define TB_STREAM_FIFO_WAIT 30 /* s */

static inline FILE *tb_stream_open(const char *path)
{
  const int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return NULL;
  struct stat st;
  int err = 0;
  if (fstat(fd, &st) != 0) err = errno;
  if (!err && S_ISFIFO(st.st_mode)) {
    struct pollfd p = {fd, POLLIN, 0};
    const int r = poll(&p, 1, TB_STREAM_FIFO_WAIT * 1000);
    if (r == 0) err = ETIMEDOUT;
    else if (r < 0) err = errno;
  }
  const int flags = err ? -1 : fcntl(fd, F_GETFL);
  if (!err && (flags < 0 || fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) < 0)) err = errno;
  FILE *f = err ? NULL : fdopen(fd, "rb");
  if (!f) {
    if (!err) err = errno;
    close(fd);
    errno = err;
  }
  return f;
}

#endif
