/*
 * tb_runner.h - the suite's own simulator as the verification engine's
 * provider: builds a tetherbench::simulator system from a case
 * (tetherbench::verify), runs it into the uniform CSV, and supplies the
 * linearised bead model's modes and simulated records to checks and
 * convergence studies.
 *
 * Conventions, as in every tetherbench library: int status codes,
 * TB_RUNNER_OK (0) or this library's range -500 to -599 (tb_runner_strerror);
 * an opaque handle whose last failure's message tb_runner_error() holds;
 * messages about what a case file says are "file:line: field: problem";
 * NULL checks at every entry point. A runner may be used by one thread at a
 * time; distinct runners are independent, and tb_runner_run_many runs many
 * cases on a pool of threads, a runner each.
 */
#ifndef TB_RUNNER_H
#define TB_RUNNER_H

#include "tb_simulator.h"
#include "tb_verify.h"

#ifdef __cplusplus
extern "C" {
#endif

enum {
  TB_RUNNER_OK = 0,
  TB_RUNNER_EINVAL = -501,   /* bad argument */
  TB_RUNNER_ECASE = -502,    /* the case cannot be simulated as written (file:line: field: problem) */
  TB_RUNNER_ESIM = -503,     /* the simulation failed (the integrator's reason) */
  TB_RUNNER_EIO = -504,      /* the output cannot be written (the OS reason) */
  TB_RUNNER_ELIMIT = -505,   /* the output would exceed the size limit */
  TB_RUNNER_ESTOPPED = -506, /* the progress callback stopped the run */
  TB_RUNNER_ENOMEM = -507
};
const char *tb_runner_strerror(int status);

typedef struct tb_runner tb_runner;
tb_runner *tb_runner_create(void);
void tb_runner_free(tb_runner *r);
const char *tb_runner_error(const tb_runner *r);

/* Progress of simulations (tb_simulator.h); NULL: none. */
int tb_runner_set_progress(tb_runner *r, tb_progress_fn fn, void *user);
/* Largest output file a simulation may write, bytes (default 1 GiB, the
 * estimate is checked before running); 0: no limit. */
int tb_runner_set_output_limit(tb_runner *r, double bytes);
/* The largest order of bdf and adams for every run (tb_run_options.max_order;
 * default 0: the method's own, 5 and 12). */
int tb_runner_set_max_order(tb_runner *r, int max_order);
/* on non-zero: every run measures where its time went (tb_system_set_time_split);
 * default 0. */
int tb_runner_set_time_split(tb_runner *r, int on);
/* dirk's table for every run: 8 (default) or 7 stages (tb_system_set_dirk_stages). */
int tb_runner_set_dirk_stages(tb_runner *r, int stages);

/* The case's system, prepared (caller frees it with tb_system_free). */
int tb_runner_build(tb_runner *r, const tb_case *c, tb_system **system);
/* A case whose run section names `auto` gets the integrator auto picks for
 * it at its own rtol and dt_out, written into the case, so that a study that
 * changes the rtol keeps one method (auto may pick another on either side of
 * rtol 1e-10). Any other case is left as it is. picked (may be NULL)
 * receives the integrator's name. */
int tb_runner_fix_integrator(tb_runner *r, tb_case *c, char *picked, size_t length);
/* Simulates the case with its run section into csv_path (atomically; "-" is
 * standard output). stats may be NULL. */
int tb_runner_simulate(tb_runner *r, const tb_case *c, const char *csv_path, tb_run_stats *stats);
/* The oscillatory modes of the case's linearised bead model (rad/s,
 * ascending): the count written, or a negative status. */
int tb_runner_linear_modes(tb_runner *r, const tb_case *c, int max_modes, double *omega);

/* Regenerates case c's reference output (reference/README.md): simulates
 * it with its run section (bdf where it names auto: the estimate below
 * rests on BDF's error falling about as rtol), and again at 10 times its
 * rtol; writes path
 * atomically in the uniform format with t and the column of every check
 * whose expected is "reference", every row of the run, and each column's
 * error estimate |run - run at 10 rtol| / max |run| (the "error_estimate.COL"
 * metadata). c's run section is as it was on return. Fills errors[0 ..
 * max_columns - 1] (may be NULL) with those estimates, in the order of the
 * checks; returns the number of columns or a negative status. */
int tb_runner_reference(tb_runner *r, tb_case *c, const char *path, double *errors, int max_columns);

/* The provider callbacks of tb_verify.h, user = a tb_runner. */
int tb_runner_provide_modes(const tb_case *c, int max_modes, double *omega, void *runner, char *message,
                            size_t length);
int tb_runner_provide_record(const tb_case *c, tb_table *out, void *runner, char *message, size_t length);

/* ---- JUnit XML reports ----
 *
 * Check results as a JUnit XML report for CI systems (docs/user-guide.md,
 * "CI integration: JUnit XML"; the schema the tests hold it to:
 * tests/cli/junit.xsd). A report is a <testsuites name=...> of
 * <testsuite>s, one per case (or convergence study), each opened with
 * tb_junit_begin_suite and closed with tb_junit_end_suite:
 *   - tb_junit_add_verification: a <testcase classname=SUITE name=CHECK>
 *     per check; a failed one holds <failure message=... type="tolerance">
 *     with the measured and expected values, the error, the tolerance and
 *     its reason (and the likely cause in its text); one that does not apply
 *     (n/a) <skipped message=HINT/>. The numbers are also the testsuite's
 *     <property name="CHECK.measured" value="%.17g"/> (.expected, .error,
 *     .tolerance; .result: pass, fail or n/a).
 *   - tb_junit_add_study: a testcase per frequency check of a convergence
 *     study: failed when its fitted order is not the expected one (type
 *     "order") or when an every_n check fails at some N (type "every-n");
 *     skipped when no order could be fitted. Properties CHECK.order,
 *     .order_stderr, .extrapolated, .extrapolation_error, .expected_order,
 *     .order_tolerance, and CHECK.N<beads>.measured, .expected, .error, .result.
 *   - tb_junit_add_error: a testcase NAME holding <error message=... type=...>,
 *     for a case that could not be checked (bad input, a failed run).
 *   - tb_junit_property: a <property> of the open testsuite (e.g. the file
 *     checked).
 * Counts (tests, failures, errors, skipped) are summed per testsuite and
 * over the report; time attributes are seconds with 3 decimals (a
 * testsuite's: as given to tb_junit_end_suite; a testcase's 0; the
 * report's: their sum), and are the only part of the output that varies
 * between runs on the same inputs. Text is escaped (tb_junit_escape).
 * tb_junit_write writes the report atomically (a temporary file in path's
 * directory renamed into place; an existing path must be a regular file);
 * tb_junit_check_path says beforehand whether that can work. Statuses:
 * TB_RUNNER_EINVAL (misuse: a suite not open, or still open at write),
 * _EIO (the file cannot be written: path and the OS's reason), _ENOMEM.
 */
typedef struct tb_junit tb_junit;
/* A report named name (the <testsuites name>); NULL when out of memory. */
tb_junit *tb_junit_create(const char *name);
void tb_junit_free(tb_junit *j);
const char *tb_junit_error(const tb_junit *j);
int tb_junit_check_path(tb_junit *j, const char *path);
int tb_junit_begin_suite(tb_junit *j, const char *name);
int tb_junit_property(tb_junit *j, const char *name, const char *value);
int tb_junit_add_verification(tb_junit *j, const tb_verification *v);
/* expect_order, order_tolerance: as given to tb_study_run (NAN: none expected). */
int tb_junit_add_study(tb_junit *j, const tb_study *st, double expect_order, double order_tolerance);
int tb_junit_add_error(tb_junit *j, const char *name, const char *type, const char *message);
/* Closes the open testsuite; seconds: its time attribute (CPU seconds; NAN: 0). */
int tb_junit_end_suite(tb_junit *j, double seconds);
int tb_junit_write(tb_junit *j, const char *path);

/* text escaped for XML 1.0 attribute values and character data: & < > " '
 * as entity references, tab, newline and carriage return as character
 * references (kept in attributes), and every byte XML 1.0 does not allow
 * (other control characters, DEL, bytes that are not well-formed UTF-8,
 * U+FFFE, U+FFFF) as the four characters \xHH. Writes at most size - 1
 * characters and a NUL to out (out may be NULL when size is 0) and returns
 * the length of the whole escaped text, as snprintf. text NULL: "". */
size_t tb_junit_escape(char *out, size_t size, const char *text);

/* ---- many runs on a pool of worker threads ----
 *
 * tb_runner_run_many runs jobs 0 .. count - 1 on `threads` worker threads
 * (pthreads). Each worker has its own tb_runner, made with the settings of
 * the template (output limit, max order; not its progress callback), and
 * each run builds its own system (its own SUNDIALS context, KLU solver and
 * state): a job uses only its runner and its own slot of the caller's data.
 * Workers take the next job as they become free (dynamic scheduling: runs
 * differ in cost by orders of magnitude), in the order of `start_order`
 * when given (e.g. the most expensive first). Whatever the number of
 * threads or the order they run in, `done` is called for 0, 1, 2, ... in
 * that order, each as soon as that job and every earlier one have finished,
 * so a caller that prints its results there prints the same bytes for any
 * number of threads. All callbacks but `run` are called on the caller's
 * thread, one at a time, never under the pool's lock.
 */

/* Where a pool stands, for a progress line. */
typedef struct {
  int total;       /* jobs */
  int done;        /* finished (failed ones included) */
  int running;
  int failed;      /* finished with a nonzero status from `run` */
  double elapsed;  /* wall seconds since the start */
  double remaining; /* estimated wall seconds left (from the jobs finished and the simulated time
                     * the running ones have reached); NAN: no estimate yet */
} tb_jobs_progress;

typedef struct {
  int threads;   /* worker threads; 0: tb_runner_default_threads(); never more than count */
  /* Runs job index on runner r (the worker's own), on a worker thread;
   * returns 0, or nonzero to count the job as failed (the pool goes on). */
  int (*run)(int index, tb_runner *r, void *user);
  /* May be NULL. started: job index is about to run (in the order the jobs
   * start); done: job index has finished with run's status (in index order). */
  void (*started)(int index, void *user);
  void (*done)(int index, int status, void *user);
  /* May be NULL: called when a job starts or finishes, and about every
   * 0.2 s while jobs run. */
  void (*progress)(const tb_jobs_progress *p, void *user);
  void *user;
  /* May be NULL (index order): a permutation of 0 .. count - 1, the order
   * in which jobs are started. */
  const int *start_order;
  /* Over MPI only (tb_runner_run_many_mpi; may be NULL otherwise). pack:
   * on the process that ran job index, its result as bytes (*bytes from
   * malloc, freed by the pool), after which the job's own storage there may
   * be released; nonzero: out of memory. unpack: on process 0, puts those
   * bytes back where done will find them; nonzero: they are not a result of
   * job index. The processes must be the same build (the bytes are memory
   * images, not a portable format). */
  int (*pack)(int index, void *user, void **bytes, size_t *size);
  int (*unpack)(int index, void *user, const void *bytes, size_t size);
} tb_jobs;

/* The number of online processors (sysconf(_SC_NPROCESSORS_ONLN)), at
 * least 1: the default number of worker threads. */
int tb_runner_default_threads(void);

/* A rough cost of simulating case c, for starting the longest runs first:
 * its simulated time times its point masses (bodies and beads); 0 for
 * NULL. It does not see the tolerance or the integrator. */
double tb_runner_cost_estimate(const tb_case *c);
/* A start order (tb_jobs.start_order) for jobs of these costs: the most
 * expensive first, ties in index order, so that a long job started last
 * does not run on alone. From malloc (the caller frees); NULL when count <
 * 2 or out of memory (then index order serves). */
int *tb_runner_longest_first(const double *cost, int count);

/* Runs every job (see above); settings: the template runner (NULL: the
 * defaults). Returns TB_RUNNER_OK once every job has run and been reported,
 * whatever the jobs returned, or TB_RUNNER_EINVAL (bad arguments: no run
 * function, count < 0, threads < 0, start_order not a permutation) or
 * TB_RUNNER_ENOMEM (no runner or thread could be made) before any job ran;
 * the message is the template's tb_runner_error() when there is one. */
int tb_runner_run_many(tb_runner *settings, int count, const tb_jobs *jobs);

/* ---- Over the processes of an MPI job (docs/sweeps.md, "Over MPI") ----
 *
 * A build configured with -DTB_MPI=ON (OpenMPI); in other builds these
 * return TB_RUNNER_EINVAL with a message saying so.
 *
 * tb_runner_mpi_start: MPI_Init_thread (MPI_THREAD_FUNNELED: only the
 * calling thread makes MPI calls) unless MPI is initialised already; this
 * process's rank and the job's size (MPI_COMM_WORLD). tb_runner_mpi_stop:
 * MPI_Finalize, when MPI is initialised and not finalised yet.
 *
 * tb_runner_run_many_mpi: tb_runner_run_many's jobs spread over the
 * processes, called by every process with the same count (checked: a
 * mismatch gives TB_RUNNER_EINVAL on every process, nothing run) and
 * jobs->pack and ->unpack set. Process 0 hands job indices, in start_order
 * when given, one at a time to the other processes as they become free
 * (dynamic load balancing; process 0 runs none itself), puts each result
 * back with unpack and calls started, done (in index order, as
 * tb_runner_run_many does) and progress; the others call only run and pack,
 * one job at a time (threads is not used). One process alone:
 * tb_runner_run_many. A process that dies ends the MPI job: mpirun reports
 * it and exits nonzero (MPI's default error handler), nothing hangs.
 */
int tb_runner_mpi_start(int *rank, int *size, char *message, size_t length);
void tb_runner_mpi_stop(void);
int tb_runner_run_many_mpi(tb_runner *settings, int count, const tb_jobs *jobs);

/* ---- Reports: the suite and third-party result sets (docs/reports.md) ----
 *
 * tb_report_make runs the suite's own simulator on the cases (all the
 * built-in ones, or those given) on a pool of threads, checks each result
 * set DIR (DIR/manifest.yaml, a simulator manifest, tb_manifest_load; and
 * DIR/CASE-ID.csv, a record per case in the uniform format: a case with no
 * file is "not run", a file named after no case of the report is noted),
 * and writes one self-contained HTML page (CSS and SVG inline, no
 * scripts), the same results as JSON and as Markdown: PATH, and PATH with
 * .html replaced by (or followed by) .json and .md, each atomically.
 * Sections: a summary (cases passed per simulator), the simulators'
 * manifests and attribute matrix with the abbreviation key, per case its
 * description and a table of every check per simulator (measured,
 * expected, error, tolerance, result) and plots overlaid across the
 * simulators (SVG drawn by gnuplot; without gnuplot the page says so in
 * place of each plot, and every number is still given): the time history
 * of each checked column; the amplitude spectrum (tb_spectrum_amplitude)
 * of each column a frequency check reads, the checks' expected
 * frequencies as vertical lines, with each record's strongest line and
 * its offset from the nearest predicted one; the difference from the
 * reference output (tb_reference_difference) of each column a
 * max-deviation check against the reference reads, its tolerance as a
 * band, with each record's largest departure. Then, unless no_studies,
 * convergence studies of the suite's simulator: modes-longitudinal-fixed's
 * frequencies in beads (tb_study_run: errors against the continuum, their
 * runs on the pool), and self-convergence of histories
 * (tb_study_run_histories: wg2-bowed-tether in beads, wg3-massless in
 * rtol); fitted orders with standard errors, log-log plots. Last a timing section (the
 * only part that changes between runs on the same inputs; between
 * "<!-- timing:begin -->" and "<!-- timing:end -->" in HTML and Markdown,
 * the last member "timing" on a line of its own in JSON) holding the CPU
 * seconds per orbit of the suite's simulator with 10 masses, measured
 * (one orbit of the data base's tss1 system with 8 beads), each run's,
 * and unless no_studies work-precision: wg3-massless with each integrator
 * (bdf, adams, erk, dirk) at rtol 1e-6, 1e-8, 1e-10, error against a bdf
 * run at 1e-13 and CPU seconds, table and log-log plot. The studies'
 * verdicts are shown; they do not count in tb_report_worst.
 *
 * Statuses: TB_RUNNER_OK when the files are written (whatever the checks
 * found: tb_report_worst); TB_RUNNER_ECASE (a case, a manifest or a result
 * set cannot be read: the message names the file), _EIO (a file cannot be
 * written), _EINVAL, _ENOMEM; the message in tb_report_error.
 */
typedef struct {
  const char *const *cases;       /* built-in ids or case files; NULL (ncases 0): every built-in case */
  int ncases;
  const char *const *result_sets; /* third-party result set directories */
  int nresult_sets;
  const char *results_dir;        /* where the suite's own records are kept (CASE-ID.csv); NULL: a
                                     temporary directory, removed */
  int jobs;                       /* worker threads; 0: tb_runner_default_threads() */
  const char *gnuplot;            /* the gnuplot program; NULL: "gnuplot" looked up on PATH */
  int no_studies;                 /* leave out the convergence studies and the work-precision runs */
  int reuse;                      /* with results_dir: a case whose record is there already (written by
                                     this version for that case id: its "case" and "generator"
                                     metadata) is checked from it, not run again; its CPU is NAN */
} tb_report_options;

typedef struct tb_report tb_report;
tb_report *tb_report_create(void);
void tb_report_free(tb_report *r);
const char *tb_report_error(const tb_report *r);
int tb_report_make(tb_report *r, const tb_report_options *options, const char *html_path);
/* After a successful make: the simulators (0: the suite's own), and each
 * one's cases passed, failed (a check failed), not checkable (the record
 * cannot be read or checked, or the run failed), not run. */
int tb_report_simulator_count(const tb_report *r);
const char *tb_report_simulator_name(const tb_report *r, int index);
int tb_report_simulator_counts(const tb_report *r, int index, int *passed, int *failed, int *errors, int *not_run);
/* 0 when every record checked passed, 1 when a check failed or a record
 * could not be checked (missing records do not count). */
int tb_report_worst(const tb_report *r);
/* What the report noted, one line each ("" when nothing): files named after
 * no case, gnuplot not found. */
const char *tb_report_notes(const tb_report *r);
/* The paths written. */
const char *tb_report_path(const tb_report *r, int which); /* 0 html, 1 json, 2 md */
/* ---- parameter sweeps ----
 *
 * A sweep (docs/sweeps.md) runs one base case (a built-in id or a case
 * file) many times with some of its values varied, and records per run each
 * check's measured value, rel_error and pass, the simulation's CPU seconds
 * and steps, and the max, min, mean and final value of chosen columns. The
 * spec is a YAML file:
 *
 *   sweep: NAME                 # the default output prefix
 *   description: TEXT           # optional
 *   case: ID-OR-PATH            # a path relative to the spec's directory
 *   combine: product            # or zip (every list of one length)
 *   parameters:                 # in this order; product: the last varies fastest
 *     integrator: [bdf, adams]  # a list of values
 *     rtol: {log: [1.0e-6, 1.0e-10], count: 5}
 *     bodies.subsatellite.mass: {linear: [100, 1000], count: 4}
 *   record:                     # optional
 *     checks: [NAME, ...]       # default: every check of the base case
 *     columns: [line.theta]     # statistics of these columns
 *
 * A parameter is a run option (rtol, integrator, beads, t_end, dt_out: as
 * the command's options) or a dotted path to a scalar of the case file
 * (mapping keys; in a list, an entry's name or its index:
 * bodies.subsatellite.mass, tether.tether.EA, initial.in_plane_deg); the
 * last key of a path may be one the file leaves out. Every run's case is
 * built and checked when the spec is read, so a value the case refuses is a
 * "spec:line: field: problem" error before anything runs.
 *
 * tb_sweep_execute runs the runs on tb_runner_run_many's pool and writes
 * OUT.csv and OUT.json atomically, rows in run order whatever the number of
 * threads: byte-identical for any thread count apart from the cpu_seconds
 * values. Each finished run is appended (and fsync'd) to OUT.journal as it
 * completes; with resume, the runs a journal of the same spec (a hash of
 * the spec and the base case's text) holds are not run again. A failed run
 * records its message and the sweep goes on. Statuses: TB_RUNNER_ECASE (the
 * spec or a run's case, "file:line: field: problem"), _EIO (a file: path
 * and the OS's reason; a journal of another spec), _EINVAL, _ENOMEM.
 */
typedef struct tb_sweep tb_sweep;
tb_sweep *tb_sweep_create(void);
void tb_sweep_free(tb_sweep *s);
const char *tb_sweep_error(const tb_sweep *s);
/* Reads a spec file; tb_sweep_parse from memory (source: its name in
 * messages; dir: where a relative case path is, NULL: "."). */
int tb_sweep_load(tb_sweep *s, const char *path);
int tb_sweep_parse(tb_sweep *s, const char *source, const char *text, size_t length, const char *dir);
const char *tb_sweep_name(const tb_sweep *s);
int tb_sweep_count(const tb_sweep *s);      /* runs */
int tb_sweep_parameter_count(const tb_sweep *s);
const char *tb_sweep_parameter_name(const tb_sweep *s, int p);
/* The text of run index's value of parameter p (as written, or the
 * generated value of a range at %.17g), NULL when out of range. */
const char *tb_sweep_value(const tb_sweep *s, int index, int p);
/* Run index's case (the base case with the run's values) into out;
 * callable from many threads at once (on distinct out). */
int tb_sweep_case(const tb_sweep *s, int index, tb_case *out, char *message, size_t length);
/* The spec's hash (FNV-1a 64 of the spec's and the base case's text). */
unsigned long long tb_sweep_hash(const tb_sweep *s);

typedef struct {
  int threads;          /* tb_jobs.threads */
  const char *output;   /* prefix of OUT.csv, OUT.json, OUT.journal; NULL: the sweep's name */
  int resume;           /* skip the runs a matching OUT.journal holds */
  /* May be NULL: the pool's progress (main thread). */
  void (*progress)(const tb_jobs_progress *p, void *user);
  /* May be NULL: each run run now (not resumed) once finished, in run
   * order, on the main thread; message NULL when the run succeeded. */
  void (*run_done)(int index, const char *message, void *user);
  void *user;
} tb_sweep_options;

/* Runs the sweep (settings: the template runner, NULL: the defaults).
 * TB_RUNNER_OK once every run has run (failed or not: tb_sweep_failed) and
 * the outputs are written. */
int tb_sweep_execute(tb_sweep *s, tb_runner *settings, const tb_sweep_options *o);
/* The same over the processes of an MPI job (a build with -DTB_MPI=ON;
 * otherwise TB_RUNNER_EINVAL): every process calls it with its own sweep
 * read from the same spec (loaded: whether that read succeeded; when it did
 * not, every process returns TB_RUNNER_ECASE). It calls tb_runner_mpi_start
 * (MPI_Init unless done already); the caller ends MPI with
 * tb_runner_mpi_stop. Rank 0 reads the journal, hands out the runs still to
 * run through tb_runner_run_many_mpi (one at a time to the other ranks as
 * they become free; rank 0 runs none itself), journals each result as it
 * arrives and writes the outputs, the same bytes as tb_sweep_execute apart
 * from cpu_seconds; the others run one run at a time (threads is not used)
 * and return TB_RUNNER_OK. run_done and progress: rank 0 only, run_done in
 * run order. *rank: this process's rank. One process alone:
 * tb_sweep_execute. */
int tb_sweep_execute_mpi(tb_sweep *s, int loaded, tb_runner *settings, const tb_sweep_options *o, int *rank);
int tb_sweep_failed(const tb_sweep *s);     /* runs that failed (after execute) */
int tb_sweep_resumed(const tb_sweep *s);    /* runs taken from the journal */
/* The paths written by the last execute (valid until the next). */
const char *tb_sweep_csv_path(const tb_sweep *s);
const char *tb_sweep_json_path(const tb_sweep *s);

#ifdef __cplusplus
}
#endif
#endif
