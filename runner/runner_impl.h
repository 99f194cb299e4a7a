/*
 * runner_impl.h - internal to tetherbench::runner (not installed): the
 * atomic output file that the reference outputs (runner.c) and the JUnit
 * reports (junit.c) are written through.
 *
 * A file is written as a temporary file in the target's directory
 * (mkstemp: path.tmpXXXXXX, given mode 0644 as a file to share), flushed,
 * fsync'd and renamed into place: a failed or interrupted write leaves an
 * existing file as it was. As the simulator's CSV output
 * (simulator/output.c), an existing path must be a regular file: never a
 * directory, device, FIFO or symbolic link (as root, rename() would replace
 * /dev/null). Messages name the path and the OS's reason.
 */
#ifndef TB_RUNNER_IMPL_H
#define TB_RUNNER_IMPL_H

#include <stddef.h>
#include <stdio.h>

#define TB_RUNNER_HIDDEN __attribute__((visibility("hidden")))

typedef struct {
  FILE *f;      /* write here between open and commit */
  char *path;   /* the target */
  char *tmp;    /* the temporary file, NULL once renamed or removed */
} tb_atomic_file;

/* Whether path can be written (before doing work whose result goes there):
 * not empty, not an existing non-regular file, in a directory that exists
 * and may be written. 0, or -1 with the reason in message. */
TB_RUNNER_HIDDEN int tb_atomic_check(const char *path, char *message, size_t length);
/* Creates the temporary file: 0, or -1 with the reason (nothing left behind). */
TB_RUNNER_HIDDEN int tb_atomic_open(tb_atomic_file *a, const char *path, char *message, size_t length);
/* Flushes, syncs and renames the file into place; on failure removes the
 * temporary file. Either way a is released. 0, or -1 with the reason. */
TB_RUNNER_HIDDEN int tb_atomic_commit(tb_atomic_file *a, char *message, size_t length);
/* Removes the temporary file and releases a (any state, also zeroed). */
TB_RUNNER_HIDDEN void tb_atomic_abort(tb_atomic_file *a);

#endif
