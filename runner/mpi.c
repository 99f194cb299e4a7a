/*
 * mpi.c - tetherbench::runner: a pool of jobs over the processes of an MPI
 * job (tb_runner_run_many_mpi), for suite, converge and sweep under mpirun.
 *
 * Process 0 is the dispatcher: it sends one job index at a time to each
 * free process and receives (status, bytes) back, so a process that drew a
 * short run takes the next one at once (runs differ in cost by orders of
 * magnitude). Results come back in any order; done is called in index
 * order, as on threads, so the output bytes do not depend on the number of
 * processes.
 */
#include "tb_runner.h"

#include "runner_impl.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef TB_MPI
#include <mpi.h>
#include <time.h>

enum { TAG_INDEX = 11, TAG_RESULT = 12 };

int tb_runner_mpi_start(int *rank, int *size, char *message, size_t length)
{
  int initialised = 0, provided = 0;
  MPI_Initialized(&initialised);
  if (!initialised && MPI_Init_thread(NULL, NULL, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
    if (message && length) snprintf(message, length, "MPI_Init_thread failed");
    return TB_RUNNER_EINVAL;
  }
  int r = 0, n = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  if (rank) *rank = r;
  if (size) *size = n;
  return TB_RUNNER_OK;
}

void tb_runner_mpi_stop(void)
{
  int initialised = 0, finalised = 0;
  MPI_Initialized(&initialised);
  MPI_Finalized(&finalised);
  if (initialised && !finalised) MPI_Finalize();
}

/* Process 0: sends process w the next job, or -1 (stop) when none is left;
 * 1 when a job was sent. */
static int hand_out(const tb_jobs *jobs, int count, int *next, int w)
{
  const int stop = -1;
  if (*next >= count) {
    MPI_Send(&stop, 1, MPI_INT, w, TAG_INDEX, MPI_COMM_WORLD);
    return 0;
  }
  const int i = jobs->start_order ? jobs->start_order[*next] : *next;
  ++*next;
  MPI_Send(&i, 1, MPI_INT, w, TAG_INDEX, MPI_COMM_WORLD);
  if (jobs->started) jobs->started(i, jobs->user);
  return 1;
}

/* Process 0: where the pool stands, to jobs->progress (the time left from
 * the jobs finished: the others' progress is not sent); the time now. */
static double show_progress(const tb_jobs *jobs, int count, int done, int active, int failed, double t0)
{
  const double now = tb_monotonic_seconds(), elapsed = now - t0;
  if (jobs->progress) {
    const tb_jobs_progress p = {count, done, active, failed, elapsed,
                                done == count ? 0 : done ? elapsed * (count - done) / done : NAN};
    jobs->progress(&p, jobs->user);
  }
  return now;
}

/* Process 0: hands out the jobs and gathers their results. */
static int dispatch(tb_runner *settings, int count, const tb_jobs *jobs, int size)
{
  int *status = calloc((size_t)count, sizeof *status);
  unsigned char *finished = calloc((size_t)count, 1);
  if (!status || !finished) {
    free(status);
    free(finished);
    /* the others are waiting for an index: stop them before saying why */
    const int stop = -1;
    for (int w = 1; w < size; w++) MPI_Send(&stop, 1, MPI_INT, w, TAG_INDEX, MPI_COMM_WORLD);
    return TB_RUNNER_ENOMEM;
  }
  int next = 0, active = 0, emitted = 0, done = 0, failed = 0, bad = 0;
  char why[256] = "";
  const int stop = -1;
  const double t0 = tb_monotonic_seconds();
  double last = -1;
  for (int w = 1; w < size; w++) active += hand_out(jobs, count, &next, w);
  while (active) {
    MPI_Status st;
    int arrived = 0;
    /* not a blocking MPI_Probe: OpenMPI's blocking wait spins a core that
     * the other processes' runs may need */
    for (;;) {
      MPI_Iprobe(MPI_ANY_SOURCE, TAG_RESULT, MPI_COMM_WORLD, &arrived, &st);
      if (arrived) break;
      if (tb_monotonic_seconds() - last >= 0.2) last = show_progress(jobs, count, done, active, failed, t0);
      nanosleep(&(struct timespec){0, 2000000}, NULL);
    }
    int n = 0;
    MPI_Get_count(&st, MPI_BYTE, &n);
    char *b = malloc((size_t)(n > 0 ? n : 1));
    const int source = st.MPI_SOURCE;
    if (!b) {
      /* a message cannot be dropped unread, and the job cannot go on
       * without it: end the MPI job, saying why */
      fprintf(stderr, "tetherbench: out of memory for a result of %d bytes from process %d\n", n, source);
      MPI_Abort(MPI_COMM_WORLD, 2);
    }
    MPI_Recv(b, n, MPI_BYTE, source, TAG_RESULT, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    active--;
    /* a result: its index and run status, then pack's bytes */
    int head[2] = {-1, 0};
    if ((size_t)n >= sizeof head) memcpy(head, b, sizeof head);
    const int i = head[0];
    if (i < 0 || i >= count || finished[i] ||
        jobs->unpack(i, jobs->user, b + sizeof head, (size_t)n - sizeof head)) {
      if (!bad)
        snprintf(why, sizeof why, "process %d sent a result that is not one of these jobs (job %d)", source, i),
            bad = TB_RUNNER_EIO;
    } else {
      status[i] = head[1];
      finished[i] = 1;
      done++;
      failed += head[1] != 0;
    }
    free(b);
    if (bad) MPI_Send(&stop, 1, MPI_INT, source, TAG_INDEX, MPI_COMM_WORLD);
    else active += hand_out(jobs, count, &next, source);
    for (; emitted < count && finished[emitted]; emitted++)
      if (jobs->done) jobs->done(emitted, status[emitted], jobs->user);
    last = show_progress(jobs, count, done, active, failed, t0);
  }
  free(status);
  free(finished);
  return bad ? tb_runner_fail(settings, bad, "%s", why) : TB_RUNNER_OK;
}

/* The other processes: run each index received, send its result, until -1. */
static int serve(tb_runner *settings, int count, const tb_jobs *jobs)
{
  tb_runner *r = tb_runner_create();
  tb_runner_copy_settings(r, settings);
  for (;;) {
    int index;
    MPI_Recv(&index, 1, MPI_INT, 0, TAG_INDEX, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (index < 0 || index >= count) break;
    const int head[2] = {index, r ? jobs->run(index, r, jobs->user) : 1};
    void *bytes = NULL;
    size_t size = 0;
    char *b = NULL;
    if (r && !jobs->pack(index, jobs->user, &bytes, &size) && size <= (size_t)INT_MAX - sizeof head &&
        (b = malloc(sizeof head + size))) {
      memcpy(b, head, sizeof head);
      if (size) memcpy(b + sizeof head, bytes, size);
      MPI_Send(b, (int)(sizeof head + size), MPI_BYTE, 0, TAG_RESULT, MPI_COMM_WORLD);
    } else {
      /* no result to send: a result with a bad index tells process 0 so */
      const int none[2] = {-1, 1};
      MPI_Send(none, (int)sizeof none, MPI_BYTE, 0, TAG_RESULT, MPI_COMM_WORLD);
    }
    free(b);
    free(bytes);
  }
  tb_runner_free(r);
  return TB_RUNNER_OK;
}

int tb_runner_run_many_mpi(tb_runner *settings, int count, const tb_jobs *jobs)
{
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised)
    return tb_runner_fail(settings, TB_RUNNER_EINVAL, "tb_runner_run_many_mpi: MPI is not initialised (tb_runner_mpi_start)");
  int rank, size;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  /* every process must have the same jobs: compare the counts */
  const int ok = jobs && jobs->run && jobs->pack && jobs->unpack && count >= 0;
  int mine[2] = {ok ? count : -1, ok ? -count : 1}, all[2];
  MPI_Allreduce(mine, all, 2, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (all[0] < 0)
    return tb_runner_fail(settings, TB_RUNNER_EINVAL,
                          "tb_runner_run_many_mpi: on some process: no jobs, count < 0, or no pack and unpack");
  if (all[0] != -all[1])
    return tb_runner_fail(settings, TB_RUNNER_EINVAL,
                          "the processes of the MPI job do not have the same jobs (%d on one, %d on another)", all[0],
                          -all[1]);
  if (size == 1) return tb_runner_run_many(settings, count, jobs);
  if (count == 0) return TB_RUNNER_OK;
  return rank == 0 ? dispatch(settings, count, jobs, size) : serve(settings, count, jobs);
}

#else

int tb_runner_mpi_start(int *rank, int *size, char *message, size_t length)
{
  if (rank) *rank = 0;
  if (size) *size = 1;
  if (message && length) snprintf(message, length, "this tetherbench was built without MPI (configure with -DTB_MPI=ON)");
  return TB_RUNNER_EINVAL;
}

void tb_runner_mpi_stop(void) {}

int tb_runner_run_many_mpi(tb_runner *settings, int count, const tb_jobs *jobs)
{
  (void)count, (void)jobs;
  return tb_runner_fail(settings, TB_RUNNER_EINVAL, "this tetherbench was built without MPI (configure with -DTB_MPI=ON)");
}

#endif
