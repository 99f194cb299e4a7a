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

/* Seconds on CLOCK_MONOTONIC: wall time for progress and estimates. */
TB_RUNNER_HIDDEN double tb_monotonic_seconds(void);
/* The settings a pool's runners take from its template (output limit, max
 * order; not the progress callback); from NULL: nothing. */
typedef struct tb_runner tb_runner;
TB_RUNNER_HIDDEN void tb_runner_copy_settings(tb_runner *to, const tb_runner *from);
/* Sets r's message (r may be NULL) and returns status. */
TB_RUNNER_HIDDEN int tb_runner_fail(tb_runner *r, int status, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

#endif
