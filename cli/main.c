/* tetherbench: the command line. Thin: it parses arguments, calls the
 * libraries (tetherbench::verify and ::runner) and prints. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/stat.h>
#include <unistd.h>

#include "json.h"
#include "tb_compare.h"
#include "tb_runner.h"
#include "tb_simulator.h"
#include "tb_verify.h"

enum { EXIT_PASS = 0, EXIT_CHECK_FAILED = 1, EXIT_BAD_INPUT = 2 };

static const char usage[] =
  "usage: tetherbench COMMAND [ARGS]\n"
  "\n"
  "Analytic benchmark solutions for space-tether simulators, and checks of\n"
  "simulations against them.\n"
  "\n"
  "commands:\n"
  "  list [--json]                          built-in cases and analytic solutions\n"
  "  show CASE [--initial-state] [--json]   everything a case specifies, resolved, in full precision\n"
  "  database [NAME] [--json]               the data base of standard orbits and systems, with\n"
  "                                         derived quantities (orbit rate, tension, frequencies)\n"
  "  analytic NAME [key=value ...] [--json] evaluate a closed-form solution\n"
  "  analytic NAME [key=value ...] --history FILE.csv [--dt-out SECONDS] [--t-end SECONDS]\n"
  "                                         its functions of time (the crawl laws' dl, dl_rate,\n"
  "                                         dl_accel) at t = 0, dt (default 1 s), ... to --t-end\n"
  "                                         (default: its duration), as uniform CSV ('-': stdout)\n"
  "  analytic bead-model-modes case=CASE [beads=N] [modes=K] [--json]\n"
  "                                         exact modes of the linearised bead model\n"
  "  run CASE [run options] [-o FILE.csv]   simulate CASE, write the uniform CSV ('-o -': stdout)\n"
  "  spectrum FILE.csv --column COL [--peaks K] [--json]\n"
  "                                         spectral lines of a column\n"
  "  check CASE [run options] [--json]      simulate CASE and run its checks\n"
  "  validate CASE FILE.csv [--json] [--junit FILE.xml]\n"
  "                                         run CASE's checks on any simulator's output\n"
  "  suite [CASE ...] [--jobs N] [--json] [--quiet] [--junit FILE.xml] [--mpi]\n"
  "                                         check every built-in case (or the CASEs given),\n"
  "                                         print a table\n"
  "  converge CASE --beads N1,N2,... [--expect-order P[:TOL]] [--jobs N] [run options]\n"
  "           [--json] [--junit FILE.xml] [--mpi]\n"
  "                                         bead-count convergence of CASE's frequency checks;\n"
  "                                         a case without them (or with --columns A,B,...):\n"
  "                                         self-convergence of the histories of its reference\n"
  "                                         checks' columns (successive differences, order,\n"
  "                                         Richardson error of the finest run with error bars)\n"
  "  converge CASE --rtols R1,R2,... [--columns A,B,...] [--expect-order P[:TOL]] [...]\n"
  "                                         the same self-convergence in rtol (decreasing)\n"
  "  report [CASE ...] -o REPORT.html [--simulator DIR ...] [--results DIR [--reuse]] [--jobs N]\n"
  "         [--no-studies]                  the suite's simulator and third-party result sets\n"
  "                                         (DIR: manifest.yaml, CASE-ID.csv) on the cases, as one\n"
  "                                         HTML page with plots, and REPORT.json, REPORT.md\n"
  "                                         (docs/reports.md); --results: keep the suite's records\n"
  "                                         (--reuse: check those already there, not run again);\n"
  "                                         --no-studies: without the convergence studies and\n"
  "                                         the work-precision runs\n"
  "  sweep SPEC.yaml [-o PREFIX] [--jobs N] [--resume] [--quiet] [--mpi]\n"
  "                                         run a case many times with values varied (run\n"
  "                                         options, any case value by a dotted path) and\n"
  "                                         record checks, CPU, steps and column statistics in\n"
  "                                         PREFIX.csv and PREFIX.json (default PREFIX: the\n"
  "                                         sweep's name); each finished run is journaled in\n"
  "                                         PREFIX.journal: --resume skips those; --mpi (under\n"
  "                                         mpirun, a -DTB_MPI=ON build): runs spread over the\n"
  "                                         job's processes (docs/sweeps.md)\n"
  "  reference CASE -o FILE.csv [--against REF.csv] [run options]\n"
  "                                         regenerate CASE's reference output with its error\n"
  "                                         estimates; --against: agree with REF within them\n"
  "  reference --all [-d DIR] [--against REFDIR] [--jobs N] [--quiet]\n"
  "                                         every built-in case's reference, DIR/ID/reference.csv\n"
  "                                         (DIR: reference); --against: each agrees with\n"
  "                                         REFDIR/ID/reference.csv\n"
  "\n"
  "CASE is a built-in case id (see 'list') or the path of a YAML case file.\n"
  "run options (override the case's run: section):\n"
  "  --integrator bdf|adams|erk|dirk|auto   --max-order K (bdf, adams)   --rtol X\n"
  "  --dirk-stages 7|8 (dirk's table: ESDIRK5(4)7L[2]SA, or ARK5(4)8L[2]SA, the default)\n"
  "  --t-end SECONDS   --dt-out SECONDS\n"
  "  --max-output-mb N (default 1024)   --quiet (no progress line)\n"
  "--junit FILE.xml (suite, validate, converge): also write the checks as a JUnit\n"
  "  XML report for CI (a testsuite per case, a testcase per check), whether\n"
  "  they pass or fail; written atomically (docs/user-guide.md, 'CI integration').\n"
  "--jobs N (suite, converge, sweep, report, reference --all): run N cases (bead\n"
  "  counts or tolerances, runs, references) at a time on worker threads;\n"
  "  default: the number of processors online. The output is the same for any\n"
  "  N, in the same order, except the timing fields (CPU s, wall s, cpu_seconds).\n"
  "--mpi (suite, converge, sweep; a -DTB_MPI=ON build): under mpirun, the runs\n"
  "  spread over the processes (process 0 hands them out and prints); the same\n"
  "  output as --jobs 1 (docs/sweeps.md, 'Over MPI').\n"
  "\n"
  "exit status: 0 passed, 1 a check failed (sweep: a run failed), 2 bad usage or\n"
  "bad input.\n"
  "Documentation: docs/ (user guide: docs/user-guide.md; cases: docs/cases.md;\n"
  "formats: docs/output-format.md).\n";

static int usage_error(const char *fmt, const char *arg)
{
  fputs("tetherbench: ", stderr);
  fprintf(stderr, fmt, arg);
  fputs("\n(see 'tetherbench --help')\n", stderr);
  return EXIT_BAD_INPUT;
}

/* The last error message printed (without its newline), for the JUnit
 * report's <error> of a case that could not be checked. */
static char last_error[16384];

/* Prints a message (fmt ends in a newline) to err; one printed to stderr
 * is also kept in last_error, which a JUnit report's error testcase
 * quotes. Only the main thread prints to stderr: a suite's workers print
 * to their own buffers, so last_error is never shared. */
__attribute__((format(printf, 2, 3))) static void report_to(FILE *err, const char *fmt, ...)
{
  va_list ap, copy;
  va_start(ap, fmt);
  va_copy(copy, ap);
  vfprintf(err, fmt, ap); /* in full, however long */
  if (err == stderr) {
    vsnprintf(last_error, sizeof last_error, fmt, copy);
    const size_t n = strlen(last_error);
    if (n && last_error[n - 1] == '\n') last_error[n - 1] = 0;
  }
  va_end(copy);
  va_end(ap);
}
#define errorf(...) report_to(stderr, __VA_ARGS__)

/* A user's or a file's text for the terminal: bytes that are not printable
 * ASCII as \xHH, so nothing echoed can be an escape sequence. */
static const char *printable(const char *s, char *buf, size_t n)
{
  size_t o = 0;
  for (; *s && o + 5 < n; s++) {
    const unsigned char c = (unsigned char)*s;
    if (c >= 0x20 && c < 0x7f) buf[o++] = (char)c;
    else o += (size_t)snprintf(buf + o, n - o, "\\x%02x", c);
  }
  buf[o] = 0;
  return buf;
}

/* ---- progress on a terminal ---- */

typedef struct {
  const char *label;
  bool shown;
  double last; /* monotonic seconds of the last line drawn, 0: none yet */
} progress_state;

static double monotonic_seconds(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Called at every output row: redraws at most 5 times a second (a line per
 * row would send megabytes to a slow terminal). */
static int show_progress(const tb_progress *p, void *user)
{
  progress_state *s = user;
  const double now = monotonic_seconds();
  if (s->last == 0) s->last = now; /* the first line after 0.2 s: none for a quick run */
  if (now - s->last < 0.2) return 0;
  s->last = now;
  const double f = p->t_end > 0 ? p->t / p->t_end : 0;
  char left[48] = "";
  if (f > 1e-3 && f < 1) snprintf(left, sizeof left, ", ~%.0f s left", p->cpu_seconds * (1 - f) / f);
  fprintf(stderr, "\r\033[K%s: %5.1f%%  t = %.6g of %.6g s, %ld steps, %.1f CPU s%s", s->label, 100 * f, p->t,
          p->t_end, p->steps, p->cpu_seconds, left);
  s->shown = true;
  return 0;
}

static void end_progress(progress_state *s)
{
  if (s->shown) fputs("\r\033[K", stderr);
  s->shown = false;
  s->last = 0;
}

/* The progress line of many runs on worker threads (tb_runner_run_many):
 * drawn by the pool's progress callback on the main thread. */
typedef struct {
  const char *label;
  bool shown;
} jobs_display;

static void show_jobs(const tb_jobs_progress *p, void *user)
{
  jobs_display *d = user;
  if (p->done == p->total) {
    if (d->shown) fputs("\r\033[K", stderr);
    d->shown = false;
    return;
  }
  char left[48] = "";
  if (!isnan(p->remaining)) snprintf(left, sizeof left, ", ~%.0f s left", p->remaining);
  fprintf(stderr, "\r\033[K%s: %d of %d done, %d running, %d failed, %.0f s%s", d->label, p->done, p->total,
          p->running, p->failed, p->elapsed, left);
  d->shown = true;
}

/* Before printing anything else: the progress line goes (the next call of
 * show_jobs draws it again). */
static void clear_jobs(jobs_display *d)
{
  if (d->shown) fputs("\r\033[K", stderr);
  d->shown = false;
}

/* --jobs N: a whole number of worker threads, 1 to 4096. */
static int parse_jobs(const char *cmd, const char *text, int *jobs)
{
  char *end;
  if (*jobs) {
    fprintf(stderr, "tetherbench: %s: --jobs: given twice\n", cmd);
    return -1;
  }
  errno = 0;
  const long v = strtol(text, &end, 10);
  if (!*text || *end || errno || v < 1 || v > 4096) {
    fprintf(stderr,
            "tetherbench: %s: --jobs: '%s' is not a number of worker threads: give a whole number from 1 to "
            "4096 (default: the %d processors online)\n",
            cmd, text, tb_runner_default_threads());
    return -1;
  }
  *jobs = (int)v;
  return 0;
}

/* ---- run options shared by run / check / converge ---- */

typedef struct {
  const char *case_arg, *output, *integrator;
  double rtol, t_end, dt_out, max_output_mb, max_order, dirk_stages;
  bool json, quiet, initial_state;
} run_args;

static int parse_positive(const char *opt, const char *text, double *v)
{
  char *end;
  if (!isnan(*v)) {
    fprintf(stderr, "tetherbench: %s: given twice\n", opt);
    return -1;
  }
  *v = strtod(text, &end);
  if (!*text || *end || !(*v > 0) || isinf(*v)) {
    fprintf(stderr, "tetherbench: %s: '%s' is not a positive number\n", opt, text);
    return -1;
  }
  return 0;
}

/* allowed: which of -o, --initial-state the command takes. */
static int parse_run_args(int argc, char **argv, run_args *a, bool allow_output, bool allow_state)
{
  *a = (run_args){.rtol = NAN, .t_end = NAN, .dt_out = NAN, .max_output_mb = NAN, .max_order = NAN,
               .dirk_stages = NAN};
  for (int i = 0; i < argc; i++) {
    const char *o = argv[i];
    const bool has_value = i + 1 < argc;
    if (!strcmp(o, "--json")) a->json = true;
    else if (!strcmp(o, "--quiet")) a->quiet = true;
    else if (allow_state && !strcmp(o, "--initial-state")) a->initial_state = true;
    else if (!strcmp(o, "--integrator") && has_value) {
      if (a->integrator) return fprintf(stderr, "tetherbench: --integrator: given twice\n"), -1;
      a->integrator = argv[++i];
    } else if (!strcmp(o, "--rtol") && has_value) {
      if (parse_positive(o, argv[++i], &a->rtol)) return -1;
    } else if (!strcmp(o, "--t-end") && has_value) {
      if (parse_positive(o, argv[++i], &a->t_end)) return -1;
    } else if (!strcmp(o, "--dt-out") && has_value) {
      if (parse_positive(o, argv[++i], &a->dt_out)) return -1;
    } else if (!strcmp(o, "--max-output-mb") && has_value) {
      if (parse_positive(o, argv[++i], &a->max_output_mb)) return -1;
    } else if (!strcmp(o, "--max-order") && has_value) {
      if (parse_positive(o, argv[++i], &a->max_order)) return -1;
      if (a->max_order != floor(a->max_order) || a->max_order > 12)
        return fprintf(stderr, "tetherbench: --max-order: '%s' is not an order (1 to 5 for bdf, 1 to 12 for adams)\n",
                       argv[i]), -1;
    } else if (!strcmp(o, "--dirk-stages") && has_value) {
      if (parse_positive(o, argv[++i], &a->dirk_stages)) return -1;
      if (a->dirk_stages != 7 && a->dirk_stages != 8)
        return fprintf(stderr, "tetherbench: --dirk-stages: '%s' is not 7 or 8\n", argv[i]), -1;
    } else if (allow_output && !strcmp(o, "-o") && has_value) {
      if (a->output) return fprintf(stderr, "tetherbench: -o: given twice\n"), -1;
      a->output = argv[++i];
      if (!*a->output) return fprintf(stderr, "tetherbench: -o: the path is empty\n"), -1;
    } else if (o[0] == '-' && o[1]) {
      fprintf(stderr, "tetherbench: unknown option or missing value: %s\n", o);
      return -1;
    } else if (!a->case_arg) {
      a->case_arg = o;
    } else {
      fprintf(stderr, "tetherbench: unexpected argument: %s\n", o);
      return -1;
    }
  }
  if (!a->case_arg) {
    fprintf(stderr, "tetherbench: give a CASE (built-in id or YAML file; see 'tetherbench list')\n");
    return -1;
  }
  return 0;
}

/* Loads the case and applies the command's overrides; prints what is wrong
 * on err. */
static tb_case *load_case_to(FILE *err, const char *arg, const run_args *a)
{
  tb_case *c = tb_case_create();
  if (!c) {
    report_to(err, "tetherbench: out of memory\n");
    return NULL;
  }
  if (tb_case_load(c, arg)) {
    report_to(err, "%s\n", tb_case_error(c));
    tb_case_free(c);
    return NULL;
  }
  if (a && (a->integrator || !isnan(a->rtol) || !isnan(a->t_end) || !isnan(a->dt_out)) &&
      tb_case_set_run(c, a->integrator, a->rtol, a->t_end, a->dt_out)) {
    /* The engine names the field; the user typed an option. A dt_out
     * that only --t-end made wrong (longer than the run, too many rows) is
     * the case's: the option to blame is --t-end. */
    const char *m = tb_case_error(c);
    const bool dt = !strncmp(m, "dt_out", 6);
    const char *opt = !strncmp(m, "rtol", 4) ? "--rtol" : !strncmp(m, "t_end", 5) ? "--t-end"
                      : dt ? (isnan(a->dt_out) ? "--t-end" : "--dt-out") : "--integrator";
    const char *colon = strchr(m, ':');
    if (dt && isnan(a->dt_out)) report_to(err, "tetherbench: %s: the case's %s\n", opt, m);
    else report_to(err, "tetherbench: %s:%s\n", opt, colon ? colon + 1 : m);
    tb_case_free(c);
    return NULL;
  }
  if (a && a->integrator && tb_integrator_parse(a->integrator) < 0) {
    report_to(err, "tetherbench: --integrator: '%s' is not one of %s\n", a->integrator, TB_INTEGRATOR_NAMES);
    tb_case_free(c);
    return NULL;
  }
  return c;
}

static tb_case *load_case(const char *arg, const run_args *a) { return load_case_to(stderr, arg, a); }

static tb_runner *make_runner(const run_args *a, progress_state *ps)
{
  tb_runner *r = tb_runner_create();
  if (!r) return NULL;
  if (!a->quiet && isatty(STDERR_FILENO)) tb_runner_set_progress(r, show_progress, ps);
  /* --help's default, in the option's unit (MB, not the library's 1 GiB) */
  tb_runner_set_output_limit(r, (isnan(a->max_output_mb) ? 1024 : a->max_output_mb) * 1e6);
  if (!isnan(a->max_order)) tb_runner_set_max_order(r, (int)a->max_order);
  if (!isnan(a->dirk_stages)) tb_runner_set_dirk_stages(r, (int)a->dirk_stages);
  return r;
}

/* A failed simulation's message. The runner's output problems are about
 * options, not the case file: an output path (-o, or the default ID.csv),
 * the size limit (--max-output-mb). */
static void print_runner_error_to(FILE *err, const tb_runner *r, int status, const char *output_option)
{
  const char *m = tb_runner_error(r);
  if (status == TB_RUNNER_ELIMIT) report_to(err, "tetherbench: --max-output-mb: %s\n", m);
  else if (status == TB_RUNNER_EINVAL) report_to(err, "tetherbench: %s\n", m);
  else if (status == TB_RUNNER_EIO && output_option) report_to(err, "tetherbench: %s: %s\n", output_option, m);
  else if (status == TB_RUNNER_EIO) report_to(err, "tetherbench: %s\n", m);
  else report_to(err, "%s\n", m);
}

static void print_runner_error(const tb_runner *r, int status, const char *output_option)
{
  print_runner_error_to(stderr, r, status, output_option);
}

/* Exit status of a runner failure: the user's input (2) or a failed run (1). */
static int runner_exit(int status)
{
  return status == TB_RUNNER_ESIM ? EXIT_CHECK_FAILED : EXIT_BAD_INPUT;
}

/* ---- list / show ---- */

static void print_solution(const tb_solution *s)
{
  printf("  %-20s %s\n", s->name, s->summary);
  for (int k = 0; k < s->nkeys; k++) {
    const tb_solution_key *key = &s->keys[k];
    if (key->choices) {
      printf("      %-16s %s (default %s)\n", key->name, key->help, key->choices[(int)key->fallback]);
    } else if (isnan(key->fallback)) {
      printf("      %-16s %s\n", key->name, key->help);
    } else {
      printf("      %-16s %s (default %.17g)\n", key->name, key->help, key->fallback);
    }
  }
}

static int cmd_list(int argc, char **argv)
{
  const bool json = argc > 0 && !strcmp(argv[0], "--json");
  if (argc > (json ? 1 : 0)) return usage_error("list: unexpected argument %s", argv[json ? 1 : 0]);
  tb_case *c = tb_case_create();
  if (!c) return EXIT_BAD_INPUT;
  tb_json j;
  if (json) {
    tb_json_begin(&j, stdout);
    tb_json_object(&j, NULL);
    tb_json_array(&j, "cases");
  } else {
    printf("built-in cases (tetherbench show ID prints one in full):\n");
  }
  for (int i = 0; i < tb_case_builtin_count(); i++) {
    const bool ok = tb_case_load(c, tb_case_builtin_id(i)) == TB_VERIFY_OK;
    const tb_case_spec *s = tb_case_get(c);
    if (json) {
      tb_json_object(&j, NULL);
      tb_json_string(&j, "id", tb_case_builtin_id(i));
      if (ok) tb_json_string(&j, "description", s->description);
      tb_json_close_object(&j);
    } else if (ok) {
      printf("  %-30s %s\n", s->id, s->description);
    } else {
      printf("  %-30s (invalid: %s)\n", tb_case_builtin_id(i), tb_case_error(c));
    }
  }
  tb_case_free(c);
  if (json) {
    tb_json_close_array(&j);
    tb_json_array(&j, "analytic");
    for (int i = 0; i < tb_solution_count(); i++) {
      const tb_solution *s = tb_solution_at(i);
      tb_json_object(&j, NULL);
      tb_json_string(&j, "name", s->name);
      tb_json_string(&j, "summary", s->summary);
      tb_json_array(&j, "keys");
      for (int k = 0; k < s->nkeys; k++) tb_json_string(&j, NULL, s->keys[k].name);
      tb_json_close_array(&j);
      tb_json_close_object(&j);
    }
    tb_json_close_array(&j);
    tb_json_close_object(&j);
    tb_json_end(&j);
    return EXIT_PASS;
  }
  printf("\nanalytic solutions (tetherbench analytic NAME key=value ...):\n");
  for (int i = 0; i < tb_solution_count(); i++) print_solution(tb_solution_at(i));
  printf("  %-20s %s\n      %-16s %s\n      %-16s %s\n      %-16s %s\n", "bead-model-modes",
         "exact modes of the linearised bead model of a case", "case", "built-in id or YAML file", "beads",
         "bead count of the massive segment (default: the case's)", "modes", "number of modes (default 10)");
  return EXIT_PASS;
}

static const char *ring_name(tb_ring r)
{
  return r == TB_RING_ALONG ? "longitudinal" : r == TB_RING_ACROSS ? "in-plane" : r == TB_RING_NORMAL ? "out-of-plane" : "none";
}

/* " (data base NAME)" after a value the case took from the data base. */
static const char *from_db(const tb_case_spec *s, unsigned bit)
{
  static char buf[TB_NAME_MAX + 32];
  const bool orbit = bit <= TB_FROM_DATABASE_INCLINATION;
  if (!(s->from_database & bit)) return "";
  snprintf(buf, sizeof buf, "  (data base %s)", orbit ? s->orbit_name : s->system);
  return buf;
}

static const struct {
  unsigned bit;
  const char *name;
} db_fields[] = {
  {TB_FROM_DATABASE_MU, "gravity.mu"},     {TB_FROM_DATABASE_RE, "gravity.Re"},
  {TB_FROM_DATABASE_J2, "gravity.J2"},     {TB_FROM_DATABASE_J3, "gravity.J3"},
  {TB_FROM_DATABASE_J4, "gravity.J4"},     {TB_FROM_DATABASE_RADIUS, "orbit.radius"},
  {TB_FROM_DATABASE_ECCENTRICITY, "orbit.eccentricity"}, {TB_FROM_DATABASE_INCLINATION, "orbit.inclination"},
  {TB_FROM_DATABASE_BODIES, "bodies"},     {TB_FROM_DATABASE_LENGTH, "tether.length"},
  {TB_FROM_DATABASE_EA, "tether.EA"},      {TB_FROM_DATABASE_DAMPING, "tether.damping"},
  {TB_FROM_DATABASE_MASS, "tether.mass"},
};

static int cmd_show(int argc, char **argv)
{
  run_args a;
  if (parse_run_args(argc, argv, &a, false, true)) return EXIT_BAD_INPUT;
  tb_case *c = load_case(a.case_arg, &a);
  if (!c) return EXIT_BAD_INPUT;
  const tb_case_spec *s = tb_case_get(c);
  tb_system *sys = NULL;
  tb_runner *r = NULL;
  if (a.initial_state) {
    r = tb_runner_create();
    const int st = r ? tb_runner_build(r, c, &sys) : TB_RUNNER_ENOMEM;
    if (st) {
      fprintf(stderr, "%s\n", r ? tb_runner_error(r) : "out of memory");
      tb_runner_free(r);
      tb_case_free(c);
      return EXIT_BAD_INPUT;
    }
  }
  const double n0 = sqrt(s->gravity.mu / (s->radius * s->radius * s->radius));
  if (a.json) {
    tb_json j;
    tb_json_begin(&j, stdout);
    tb_json_object(&j, NULL);
    tb_json_string(&j, "id", s->id);
    tb_json_string(&j, "description", s->description);
    if (s->from_database) {
      tb_json_object(&j, "database");
      if (s->orbit_name[0]) tb_json_string(&j, "orbit", s->orbit_name);
      if (s->system[0]) tb_json_string(&j, "system", s->system);
      tb_json_array(&j, "fields");
      for (size_t q = 0; q < sizeof db_fields / sizeof db_fields[0]; q++)
        if (s->from_database & db_fields[q].bit) tb_json_string(&j, NULL, db_fields[q].name);
      tb_json_close_array(&j);
      tb_json_close_object(&j);
    }
    tb_json_object(&j, "gravity");
    tb_json_number(&j, "mu", s->gravity.mu);
    tb_json_number(&j, "Re", s->gravity.Re);
    tb_json_number(&j, "J2", s->gravity.J2);
    tb_json_number(&j, "J3", s->gravity.J3);
    tb_json_number(&j, "J4", s->gravity.J4);
    tb_json_close_object(&j);
    tb_json_object(&j, "orbit");
    tb_json_number(&j, "radius", s->radius);
    tb_json_number(&j, "eccentricity", s->eccentricity);
    tb_json_number(&j, "inclination", s->inclination);
    tb_json_number(&j, "n0", n0);
    tb_json_close_object(&j);
    tb_json_array(&j, "bodies");
    for (int i = 0; i < s->nbodies; i++) {
      tb_json_object(&j, NULL);
      tb_json_string(&j, "name", s->bodies[i].name);
      if (isinf(s->bodies[i].mass)) tb_json_string(&j, "mass", "inf");
      else tb_json_number(&j, "mass", s->bodies[i].mass);
      if (s->bodies[i].cd > 0) {
        tb_json_object(&j, "drag");
        tb_json_number(&j, "cd", s->bodies[i].cd);
        tb_json_number(&j, "area", s->bodies[i].area);
        tb_json_close_object(&j);
      }
      tb_json_close_object(&j);
    }
    tb_json_close_array(&j);
    tb_json_array(&j, "tether");
    for (int k = 0; k < s->nsegments; k++) {
      const tb_case_segment *g = &s->segments[k];
      tb_json_object(&j, NULL);
      tb_json_string(&j, "name", g->name);
      tb_json_number(&j, "length", g->length);
      tb_json_number(&j, "EA", g->EA);
      tb_json_number(&j, "damping", g->damping);
      if (g->damper_stiffness > 0) {
        tb_json_object(&j, "damper");
        tb_json_number(&j, "stiffness", g->damper_stiffness);
        tb_json_number(&j, "dashpot", g->damper_dashpot);
        if (g->damper_series) tb_json_string(&j, "arrangement", "series");
        tb_json_close_object(&j);
      }
      tb_json_number(&j, "mass", g->mass);
      if (g->mass > 0) {
        tb_json_number(&j, "beads", g->beads);
        tb_json_string(&j, "discretisation", g->discretisation == TB_DISCRETISATION_NODE ? "node" : "cell");
      }
      tb_json_close_object(&j);
    }
    tb_json_close_array(&j);
    if (s->environment.active) {
      /* docs/cases.md, "Environment" */
      tb_json_object(&j, "environment");
      tb_json_number(&j, "epoch_jd", s->environment.epoch_jd);
      tb_json_number(&j, "raan", s->environment.raan);
      tb_json_number(&j, "earth_rate", s->environment.earth_rate);
      if (s->environment.drag) {
        tb_json_object(&j, "atmosphere");
        tb_json_string(&j, "model", "exponential");
        tb_json_number(&j, "density", s->environment.density);
        tb_json_number(&j, "altitude", s->environment.altitude);
        tb_json_number(&j, "scale_height", s->environment.scale_height);
        tb_json_close_object(&j);
      }
      tb_json_object(&j, "tether");
      tb_json_number(&j, "diameter", s->environment.tether_diameter);
      tb_json_number(&j, "cd", s->environment.tether_cd);
      tb_json_number(&j, "density", s->environment.tether_density);
      tb_json_close_object(&j);
      if (s->environment.thermal) {
        tb_json_object(&j, "thermal");
        tb_json_number(&j, "absorptivity", s->environment.absorptivity);
        tb_json_number(&j, "emissivity", s->environment.emissivity);
        tb_json_number(&j, "heat_capacity", s->environment.heat_capacity);
        tb_json_number(&j, "expansion", s->environment.expansion);
        tb_json_number(&j, "temperature", s->environment.temperature0);
        tb_json_number(&j, "solar_constant", s->environment.solar_constant);
        tb_json_number(&j, "earth_ir", s->environment.earth_ir);
        tb_json_number(&j, "albedo", s->environment.albedo);
        tb_json_close_object(&j);
      }
      tb_json_close_object(&j);
    }
    tb_json_object(&j, "initial");
    tb_json_number(&j, "in_plane", s->initial.theta);
    tb_json_number(&j, "out_of_plane", s->initial.phi);
    tb_json_number(&j, "in_plane_rate", s->initial.theta_rate);
    tb_json_number(&j, "out_of_plane_rate", s->initial.phi_rate);
    tb_json_number(&j, "stretch", s->initial.stretch);
    tb_json_array(&j, "rings");
    for (int q = 0; q < s->initial.nrings; q++) {
      tb_json_object(&j, NULL);
      tb_json_string(&j, "direction", ring_name(s->initial.rings[q].direction));
      tb_json_array(&j, "legendre");
      for (int k = 0; k < s->initial.rings[q].terms; k++) tb_json_number(&j, NULL, s->initial.rings[q].coeffs[k]);
      tb_json_close_array(&j);
      tb_json_close_object(&j);
    }
    tb_json_close_array(&j);
    if (s->initial.impulse_body >= 0) {
      tb_json_object(&j, "impulse");
      tb_json_string(&j, "body", s->bodies[s->initial.impulse_body].name);
      tb_json_array(&j, "dv");
      for (int k = 0; k < 3; k++) tb_json_number(&j, NULL, s->initial.impulse[k]);
      tb_json_close_array(&j);
      tb_json_close_object(&j);
    }
    tb_json_close_object(&j);
    tb_json_object(&j, "run");
    tb_json_number(&j, "t_end", s->run.t_end);
    tb_json_number(&j, "dt_out", s->run.dt_out);
    tb_json_number(&j, "orbits", s->run.orbits);
    tb_json_number(&j, "period", s->run.period);
    tb_json_string(&j, "integrator", s->run.integrator);
    tb_json_number(&j, "rtol", s->run.rtol);
    tb_json_close_object(&j);
    tb_json_array(&j, "checks");
    for (int i = 0; i < s->nchecks; i++) {
      const tb_check_spec *k = &s->checks[i];
      tb_json_object(&j, NULL);
      tb_json_string(&j, "name", k->name);
      tb_json_string(&j, "measure", tb_measure_name(k->measure));
      tb_json_string(&j, "column", k->column);
      tb_json_string(&j, "expected", k->expected);
      tb_json_number(&j, "tolerance", k->tolerance);
      tb_json_string(&j, "reason", k->reason);
      tb_json_close_object(&j);
    }
    tb_json_close_array(&j);
    if (sys) {
      tb_json_number(&j, "orbit_rate", tb_system_orbit_rate(sys));
      tb_json_array(&j, "initial_state");
      for (int i = 0; i < tb_system_body_count(sys); i++) {
        double p[3], v[3];
        tb_system_initial_body_state(sys, i, p, v);
        tb_json_array(&j, NULL);
        for (int q = 0; q < 3; q++) tb_json_number(&j, NULL, p[q]);
        for (int q = 0; q < 3; q++) tb_json_number(&j, NULL, v[q]);
        tb_json_close_array(&j);
      }
      tb_json_close_array(&j);
    }
    tb_json_close_object(&j);
    tb_json_end(&j);
  } else {
    printf("case %s (%s)\n  %s\n", s->id, s->source, s->description);
    if (s->from_database) {
      printf("data base (tetherbench database NAME):");
      if (s->orbit_name[0]) printf(" orbit %s (gravity and orbit)", s->orbit_name);
      if (s->system[0]) printf("%s system %s (bodies and tether)", s->orbit_name[0] ? "," : "", s->system);
      printf("; the values it gave are marked, the others are the case's\n");
    }
    printf("gravity\n  mu %.17g m^3/s^2%s\n", s->gravity.mu, from_db(s, TB_FROM_DATABASE_MU));
    printf("  Re %.17g m%s\n", s->gravity.Re, from_db(s, TB_FROM_DATABASE_RE));
    printf("  J2 %.17g%s\n", s->gravity.J2, from_db(s, TB_FROM_DATABASE_J2));
    printf("  J3 %.17g%s\n", s->gravity.J3, from_db(s, TB_FROM_DATABASE_J3));
    printf("  J4 %.17g%s\n", s->gravity.J4, from_db(s, TB_FROM_DATABASE_J4));
    printf("orbit (the CM starts at the ascending node, at perigee)\n  radius %.17g m (altitude %.17g m)%s\n",
           s->radius, s->radius - s->gravity.Re, from_db(s, TB_FROM_DATABASE_RADIUS));
    printf("  eccentricity %.17g%s\n", s->eccentricity, from_db(s, TB_FROM_DATABASE_ECCENTRICITY));
    printf("  inclination %.17g rad (%.17g deg)%s\n", s->inclination, s->inclination * 180 / M_PI,
           from_db(s, TB_FROM_DATABASE_INCLINATION));
    printf("  n0 = sqrt(mu/R^3) %.17g rad/s\n", n0);
    printf("bodies, lower end first\n");
    for (int i = 0; i < s->nbodies; i++) {
      printf("  %-20s %.17g kg%s", s->bodies[i].name, s->bodies[i].mass, from_db(s, TB_FROM_DATABASE_BODIES));
      if (s->bodies[i].cd > 0) printf(", drag cd %.17g, area %.17g m^2", s->bodies[i].cd, s->bodies[i].area);
      printf("\n");
    }
    printf("tether segments\n");
    for (int k = 0; k < s->nsegments; k++) {
      const tb_case_segment *g = &s->segments[k];
      printf("  %-20s length %.17g m, EA %.17g N, damping %.17g N s", g->name, g->length, g->EA, g->damping);
      if (g->damper_stiffness > 0 && g->damper_series)
        printf(", series damper: spring %.17g N/m in parallel with dashpot %.17g N s/m, the unit in series with the "
               "tether", g->damper_stiffness, g->damper_dashpot);
      else if (g->damper_stiffness > 0)
        printf(", damper: spring %.17g N/m in series with dashpot %.17g N s/m", g->damper_stiffness, g->damper_dashpot);
      if (g->mass > 0)
        printf(", mass %.17g kg in %d %s beads", g->mass, g->beads,
               g->discretisation == TB_DISCRETISATION_NODE ? "node" : "cell");
      if (s->system[0]) {
        printf("  (data base %s:", s->system);
        const char *sep = " ";
        static const struct {
          unsigned bit;
          const char *what;
        } t[] = {{TB_FROM_DATABASE_LENGTH, "name, length"},
                 {TB_FROM_DATABASE_EA, "EA"},
                 {TB_FROM_DATABASE_DAMPING, "damping"},
                 {TB_FROM_DATABASE_MASS, "mass"}};
        for (size_t q = 0; q < sizeof t / sizeof t[0]; q++)
          if (s->from_database & t[q].bit) printf("%s%s", sep, t[q].what), sep = ", ";
        printf(")");
      }
      printf("\n");
    }
    if (s->environment.active) {
      const tb_case_environment *e = &s->environment;
      printf("environment (docs/cases.md, 'Environment'; docs/environment.md)\n");
      printf("  epoch JD %.17g (TT), raan %.17g rad, earth rate %.17g rad/s\n", e->epoch_jd, e->raan, e->earth_rate);
      if (e->drag)
        printf("  atmosphere: exponential, %.17g kg/m^3 at %.17g m, scale height %.17g m\n", e->density, e->altitude,
               e->scale_height);
      printf("  tether: diameter %.17g m, cd %.17g, density %.17g kg/m^3\n", e->tether_diameter, e->tether_cd,
             e->tether_density);
      if (e->thermal)
        printf("  thermal: absorptivity %.17g, emissivity %.17g, heat capacity %.17g J/(kg K), expansion %.17g /K, "
               "%.17g K at t = 0, solar constant %.17g W/m^2, Earth infrared %.17g W/m^2, albedo %.17g\n",
               e->absorptivity, e->emissivity, e->heat_capacity, e->expansion, e->temperature0, e->solar_constant,
               e->earth_ir, e->albedo);
    }
    printf("initial state (docs/cases.md, 'Initial state')\n  in-plane %.17g rad, out-of-plane %.17g rad\n"
           "  rates %.17g, %.17g rad/s\n  stretch %.17g m\n",
           s->initial.theta, s->initial.phi, s->initial.theta_rate, s->initial.phi_rate, s->initial.stretch);
    for (int q = 0; q < s->initial.nrings; q++) {
      printf("  ring %s, Legendre coefficients (m):", ring_name(s->initial.rings[q].direction));
      for (int k = 0; k < s->initial.rings[q].terms; k++) printf(" %.17g", s->initial.rings[q].coeffs[k]);
      printf("\n");
    }
    if (s->initial.impulse_body >= 0)
      printf("  impulse on %s at t = 0: dv %.17g, %.17g, %.17g m/s (radial, along-track, orbit normal)\n",
             s->bodies[s->initial.impulse_body].name, s->initial.impulse[0], s->initial.impulse[1],
             s->initial.impulse[2]);
    printf("run\n  t_end %.17g s", s->run.t_end);
    if (!isnan(s->run.orbits))
      printf(" (%g orbits of the Kepler period 2 pi sqrt(a^3/mu) = %.17g s)", s->run.orbits, s->run.period);
    printf("\n  output every %.17g s: rows at k dt_out, k = 0 .. %.0f\n  suite's simulator: %s, rtol %g\n",
           s->run.dt_out, floor(s->run.t_end / s->run.dt_out * (1 + 1e-12) + 1e-9), s->run.integrator, s->run.rtol);
    printf("checks\n");
    for (int i = 0; i < s->nchecks; i++) {
      const tb_check_spec *k = &s->checks[i];
      printf("  %s: %s of %s against %s, tolerance %g\n    (%s)\n", k->name, tb_measure_name(k->measure), k->column,
             k->expected, k->tolerance, k->reason);
    }
    if (sys) {
      printf("initial state of the suite's simulator (offset from the CM, inertial velocity offset; ORF axes)\n"
             "  orbit rate of the relative equilibrium n = %.17g rad/s\n", tb_system_orbit_rate(sys));
      printf("  %-4s %24s %24s %24s %24s %24s %24s\n", "body", "x [m]", "y [m]", "z [m]", "vx [m/s]", "vy [m/s]",
             "vz [m/s]");
      for (int i = 0; i < tb_system_body_count(sys); i++) {
        double p[3], v[3];
        tb_system_initial_body_state(sys, i, p, v);
        printf("  %-4d %24.17g %24.17g %24.17g %24.17g %24.17g %24.17g\n", i, p[0], p[1], p[2], v[0], v[1], v[2]);
      }
    }
  }
  tb_system_free(sys);
  tb_runner_free(r);
  tb_case_free(c);
  return EXIT_PASS;
}

/* ---- database ---- */

static void json_orbit(tb_json *j, const tb_database_orbit *o)
{
  tb_json_object(j, NULL);
  tb_json_string(j, "name", o->name);
  tb_json_string(j, "description", o->description);
  tb_json_string(j, "source", o->source);
  tb_json_number(j, "line", o->line);
  tb_json_object(j, "gravity");
  tb_json_number(j, "mu", o->gravity.mu);
  tb_json_number(j, "Re", o->gravity.Re);
  tb_json_number(j, "J2", o->gravity.J2);
  tb_json_number(j, "J3", o->gravity.J3);
  tb_json_number(j, "J4", o->gravity.J4);
  tb_json_close_object(j);
  tb_json_number(j, "altitude", o->altitude);
  tb_json_number(j, "radius", o->radius);
  tb_json_number(j, "eccentricity", o->eccentricity);
  tb_json_number(j, "inclination", o->inclination);
  const double a = o->radius / (1 - o->eccentricity);
  tb_json_object(j, "derived");
  tb_json_number(j, "n", sqrt(o->gravity.mu / (o->radius * o->radius * o->radius)));
  tb_json_number(j, "period", 2 * M_PI * sqrt(a * a * a / o->gravity.mu));
  tb_json_close_object(j);
  tb_json_close_object(j);
}

static void print_orbit(const tb_database_orbit *o)
{
  const double a = o->radius / (1 - o->eccentricity), n = sqrt(o->gravity.mu / (o->radius * o->radius * o->radius));
  printf("orbit %s (testcases/database.yaml:%d)\n  %s\n  source: %s\n", o->name, o->line, o->description, o->source);
  printf("  gravity: mu %.17g m^3/s^2, Re %.17g m, J2 %.17g, J3 %.17g, J4 %.17g\n", o->gravity.mu, o->gravity.Re,
         o->gravity.J2, o->gravity.J3, o->gravity.J4);
  printf("  radius %.17g m (altitude %.17g m), eccentricity %.17g, inclination %.17g rad (%.17g deg)\n", o->radius,
         o->radius - o->gravity.Re, o->eccentricity, o->inclination, o->inclination * 180 / M_PI);
  printf("  derived:\n    %-44s %.17g rad/s\n    %-44s %.17g s\n", "orbit rate n = sqrt(mu/R^3)", n,
         "Kepler period 2 pi sqrt(a^3/mu)", 2 * M_PI * sqrt(a * a * a / o->gravity.mu));
}

static void json_system(tb_json *j, const tb_database_system *s, const tb_database_derived *d)
{
  tb_json_object(j, NULL);
  tb_json_string(j, "name", s->name);
  tb_json_string(j, "description", s->description);
  tb_json_string(j, "source", s->source);
  tb_json_number(j, "line", s->line);
  tb_json_string(j, "orbit", s->orbit);
  tb_json_array(j, "bodies");
  for (int i = 0; i < s->nbodies; i++) {
    tb_json_object(j, NULL);
    tb_json_string(j, "name", s->bodies[i].name);
    tb_json_number(j, "mass", s->bodies[i].mass);
    tb_json_close_object(j);
  }
  tb_json_close_array(j);
  if (s->nsegments > 1) {
    /* a chain: its segments, and what the rigid chain gives each */
    tb_json_array(j, "tether");
    for (int k = 0; k < s->nsegments; k++) {
      tb_json_object(j, NULL);
      tb_json_string(j, "name", s->segments[k].name);
      tb_json_number(j, "length", s->segments[k].length);
      tb_json_number(j, "diameter", s->diameters[k]);
      tb_json_number(j, "EA", s->segments[k].EA);
      tb_json_number(j, "mass", s->segments[k].mass);
      tb_json_number(j, "damping", s->segments[k].damping);
      tb_json_close_object(j);
    }
    tb_json_close_array(j);
    tb_json_object(j, "derived");
    tb_json_number(j, "n", d->n);
    tb_json_number(j, "period", d->period);
    tb_json_array(j, "segments");
    for (int k = 0; k < d->nsegments; k++) {
      tb_json_object(j, NULL);
      tb_json_string(j, "name", s->segments[k].name);
      tb_json_number(j, "area", d->segments[k].area);
      tb_json_number(j, "modulus", d->segments[k].modulus);
      tb_json_number(j, "tension", d->segments[k].tension);
      tb_json_number(j, "strain", d->segments[k].strain);
      tb_json_close_object(j);
    }
    tb_json_close_array(j);
    tb_json_close_object(j);
    tb_json_close_object(j);
    return;
  }
  tb_json_object(j, "tether");
  tb_json_string(j, "name", s->tether.name);
  tb_json_number(j, "length", s->tether.length);
  tb_json_number(j, "diameter", s->diameter);
  tb_json_number(j, "EA", s->tether.EA);
  tb_json_number(j, "mass", s->tether.mass);
  tb_json_number(j, "damping", s->tether.damping);
  tb_json_close_object(j);
  tb_json_object(j, "derived");
  const struct {
    const char *name;
    double v;
  } f[] = {{"n", d->n},
           {"period", d->period},
           {"reduced_mass", d->reduced_mass},
           {"area", d->area},
           {"linear_density", d->linear_density},
           {"material_density", d->material_density},
           {"modulus", d->modulus},
           {"tension", d->tension},
           {"stretch", d->stretch},
           {"strain", d->strain},
           {"EA_over_tension", s->tether.EA / d->tension},
           {"tension_massive", d->tension_massive},
           {"tension_upper", d->tension_upper},
           {"tension_lower", d->tension_lower},
           {"stretch_massive", d->stretch_massive},
           {"K", d->K},
           {"stretched_length", d->stretched_length},
           {"omega_in", d->omega_in},
           {"omega_out", d->omega_out},
           {"omega_libration", d->omega_libration},
           {"omega_out_finite", d->omega_out_finite},
           {"omega_bobbing", d->omega_bobbing},
           {"bobbing_period", d->bobbing_period},
           {"omega_longitudinal", d->omega_longitudinal},
           {"omega_longitudinal_massive", d->omega_longitudinal_massive}};
  for (size_t k = 0; k < sizeof f / sizeof f[0]; k++) tb_json_number(j, f[k].name, f[k].v);
  tb_json_close_object(j);
  tb_json_close_object(j);
}

static void print_system(const tb_database_system *s, const tb_database_derived *d)
{
  printf("system %s (testcases/database.yaml:%d)\n  %s\n  source: %s\n", s->name, s->line, s->description, s->source);
  printf("  bodies, lower end first\n");
  for (int i = 0; i < s->nbodies; i++) printf("    %-20s %.17g kg\n", s->bodies[i].name, s->bodies[i].mass);
  if (s->nsegments > 1) {
    printf("  tether: %d massless segments, lower end first\n", s->nsegments);
    for (int k = 0; k < s->nsegments; k++)
      printf("    %-20s length %.17g m, diameter %.17g m, EA %.17g N, damping %.17g N s\n", s->segments[k].name,
             s->segments[k].length, s->diameters[k], s->segments[k].EA, s->segments[k].damping);
    printf("  derived, on orbit %s (spherical gravity, the chain rigid on the local vertical):\n", s->orbit);
    printf("    %-44s %.17g rad/s\n", "orbit rate n = sqrt(mu/R^3)", d->n);
    printf("    %-44s %.17g s\n", "Kepler period 2 pi sqrt(a^3/mu)", d->period);
    for (int k = 0; k < d->nsegments; k++)
      printf("    %-20s modulus %.6g Pa, tension 3 n^2 sum m_j (x_j - x_cm) %.6g N, strain %.4g\n",
             s->segments[k].name, d->segments[k].modulus, d->segments[k].tension, d->segments[k].strain);
    return;
  }
  printf("  tether %s: length %.17g m, diameter %.17g m, EA %.17g N, mass %.17g kg, damping %.17g N s\n",
         s->tether.name, s->tether.length, s->diameter, s->tether.EA, s->tether.mass, s->tether.damping);
  printf("  derived, on orbit %s (spherical gravity, the tether on the local vertical):\n", s->orbit);
#define ROW(label, fmt, ...) printf("    %-44s " fmt "\n", label, __VA_ARGS__)
  ROW("orbit rate n = sqrt(mu/R^3)", "%.17g rad/s", d->n);
  ROW("Kepler period 2 pi sqrt(a^3/mu)", "%.17g s", d->period);
  ROW("reduced mass m_r = m1 m2/(m1 + m2)", "%.17g kg", d->reduced_mass);
  ROW("cross-section pi d^2/4", "%.17g m^2", d->area);
  ROW("linear density m_t/L", "%.17g kg/m", d->linear_density);
  ROW("material density m_t/(L pi d^2/4)", "%.17g kg/m^3", d->material_density);
  ROW("effective modulus EA/(pi d^2/4)", "%.17g Pa", d->modulus);
  ROW("tension, massless dumbbell 3 n^2 L m_r", "%.17g N", d->tension);
  ROW("stretch T L/EA (strain T/EA)", "%.17g m (%.17g)", d->stretch, d->strain);
  ROW("EA / tension", "%.17g", s->tether.EA / d->tension);
  ROW("tension with the tether's mass, at the CM", "%.17g N", d->tension_massive);
  ROW("  at the upper, lower end body", "%.17g N, %.17g N", d->tension_upper, d->tension_lower);
  ROW("stretch with the tether's mass", "%.17g m", d->stretch_massive);
  ROW("elastic-dumbbell K = EA/(L m_r n^2)", "%.17g", d->K);
  ROW("elastic-dumbbell stretched_length", "%.17g m", d->stretched_length);
  ROW("libration, rigid: in plane sqrt(3) n", "%.17g rad/s", d->omega_in);
  ROW("libration, rigid: out of plane 2 n", "%.17g rad/s", d->omega_out);
  ROW("elastic-dumbbell omega_libration", "%.17g rad/s", d->omega_libration);
  ROW("elastic-dumbbell omega_out", "%.17g rad/s", d->omega_out_finite);
  ROW("bobbing sqrt(EA/(L m_r))", "%.17g rad/s (period %.17g s)", d->omega_bobbing, d->bobbing_period);
  ROW("elastic-dumbbell omega_longitudinal", "%.17g rad/s", d->omega_longitudinal);
  if (s->tether.mass > 0) ROW("longitudinal-modes omega[1] (tether's mass)", "%.17g rad/s", d->omega_longitudinal_massive);
#undef ROW
}

static int cmd_database(int argc, char **argv)
{
  bool json = false;
  const char *name = NULL;
  for (int i = 0; i < argc; i++) {
    if (!strcmp(argv[i], "--json")) json = true;
    else if (argv[i][0] == '-' && argv[i][1]) return usage_error("database: unknown option %s", argv[i]);
    else if (!name) name = argv[i];
    else return usage_error("database: unexpected argument %s", argv[i]);
  }
  tb_database *db = tb_database_create();
  if (!db || tb_database_load(db)) {
    fprintf(stderr, "%s\n", db ? tb_database_error(db) : "tetherbench: out of memory");
    tb_database_free(db);
    return EXIT_BAD_INPUT;
  }
  if (name && !tb_database_find_orbit(db, name) && !tb_database_find_system(db, name)) {
    char known[512], pn[256];
    tb_database_names(db, known, sizeof known);
    fprintf(stderr, "tetherbench database: '%s' is not in the data base (known: %s)\n", printable(name, pn, sizeof pn),
            known);
    tb_database_free(db);
    return EXIT_BAD_INPUT;
  }
  /* every system's derived quantities first: a failure prints nothing else */
  tb_database_derived d[TB_DATABASE_MAX_ENTRIES];
  for (int i = 0; i < tb_database_system_count(db); i++)
    if (tb_database_derive(db, tb_database_system_at(db, i)->name, NULL, &d[i])) {
      fprintf(stderr, "testcases/database.yaml: %s\n", tb_database_error(db));
      tb_database_free(db);
      return EXIT_BAD_INPUT;
    }
  tb_json j;
  if (json) {
    tb_json_begin(&j, stdout);
    tb_json_object(&j, NULL);
    tb_json_array(&j, "orbits");
  }
  bool first = true;
  for (int i = 0; i < tb_database_orbit_count(db); i++) {
    const tb_database_orbit *o = tb_database_orbit_at(db, i);
    if (name && strcmp(name, o->name)) continue;
    if (json) json_orbit(&j, o);
    else printf("%s", first ? "" : "\n"), print_orbit(o);
    first = false;
  }
  if (json) {
    tb_json_close_array(&j);
    tb_json_array(&j, "systems");
  }
  for (int i = 0; i < tb_database_system_count(db); i++) {
    const tb_database_system *s = tb_database_system_at(db, i);
    if (name && strcmp(name, s->name)) continue;
    if (json) json_system(&j, s, &d[i]);
    else printf("%s", first ? "" : "\n"), print_system(s, &d[i]);
    first = false;
  }
  if (json) {
    tb_json_close_array(&j);
    tb_json_close_object(&j);
    tb_json_end(&j);
  }
  tb_database_free(db);
  return EXIT_PASS;
}

/* ---- analytic ---- */

typedef struct {
  const char *path;  /* --history FILE.csv ("-": standard output) */
  double dt, t_end;  /* --dt-out, --t-end; NAN: not given */
} history_args;

/* The most rows a history may have (at 17 digits a row of four columns is
 * about 100 bytes: 100 MB). */
#define HISTORY_MAX_ROWS 1000000

/* `analytic NAME ... --history FILE.csv`: the solution's series outputs (its
 * functions of the key t) at t = 0, dt, 2 dt, ... up to t_end (default: the
 * solution's duration output) as a uniform CSV, with the solution and its
 * keys as metadata. The table checks the columns and writes atomically. */
static int write_history(const tb_solution *s, double *keys, unsigned char *given, const tb_solution_result *summary,
                         const history_args *h)
{
  int kt = -1, nseries = 0;
  for (int k = 0; k < s->nkeys; k++)
    if (!strcmp(s->keys[k].name, "t")) kt = k;
  for (int i = 0; i < s->noutputs; i++) nseries += s->outputs[i].kind == TB_OUTPUT_SERIES;
  if (kt < 0 || !nseries) {
    fprintf(stderr, "tetherbench analytic %s: --history: this solution has no function of time (key t)\n", s->name);
    return EXIT_BAD_INPUT;
  }
  if (given[kt]) {
    fprintf(stderr, "tetherbench analytic %s: --history samples t itself: leave out t=\n", s->name);
    return EXIT_BAD_INPUT;
  }
  double t_end = h->t_end;
  for (int i = 0; isnan(t_end) && i < summary->count; i++)
    if (!strcmp(summary->outputs[i].name, "duration")) t_end = summary->outputs[i].v[0];
  if (isnan(t_end)) {
    fprintf(stderr, "tetherbench analytic %s: --history: give --t-end SECONDS\n", s->name);
    return EXIT_BAD_INPUT;
  }
  const double dt = isnan(h->dt) ? 1.0 : h->dt;
  /* rows at k dt, the last at or just past t_end */
  const double steps = ceil(t_end / dt * (1 - 1e-12));
  if (!(steps + 1 <= HISTORY_MAX_ROWS)) {
    fprintf(stderr, "tetherbench analytic %s: --history: %.0f rows at --dt-out %g s to %g s (at most %d)\n", s->name,
            steps + 1, dt, t_end, HISTORY_MAX_ROWS);
    return EXIT_BAD_INPUT;
  }
  const size_t rows = (size_t)steps + 1;
  double *col = malloc((size_t)(nseries + 1) * rows * sizeof *col);
  tb_table *t = tb_table_create();
  if (!col || !t) {
    free(col);
    tb_table_free(t);
    fputs("tetherbench: out of memory\n", stderr);
    return EXIT_BAD_INPUT;
  }
  given[kt] = 1;
  int status = EXIT_PASS;
  for (size_t row = 0; row < rows && status == EXIT_PASS; row++) {
    keys[kt] = (double)row * dt;
    col[row] = keys[kt];
    tb_solution_result r;
    if (tb_solution_evaluate(s, keys, given, &r)) {
      fprintf(stderr, "tetherbench analytic %s: t = %g: %s\n", s->name, keys[kt], r.message);
      status = EXIT_BAD_INPUT;
    }
    for (int i = 0, c = 1; status == EXIT_PASS && i < s->noutputs; i++)
      if (s->outputs[i].kind == TB_OUTPUT_SERIES) col[(size_t)c++ * rows + row] = r.outputs[i].v[0];
  }
  char value[64];
  bool radius_given = false;
  for (int k = 0; k < s->nkeys; k++) radius_given |= !strcmp(s->keys[k].name, "radius") && given[k];
  int ts = status == EXIT_PASS ? tb_table_add_column(t, "t", col, rows) : 0;
  for (int i = 0, c = 1; !ts && status == EXIT_PASS && i < s->noutputs; i++)
    if (s->outputs[i].kind == TB_OUTPUT_SERIES) ts = tb_table_add_column(t, s->outputs[i].name, col + (size_t)c++ * rows, rows);
  if (!ts && status == EXIT_PASS) ts = tb_table_set_meta(t, "solution", s->name);
  if (!ts && status == EXIT_PASS) ts = tb_table_set_meta(t, "generator", "tetherbench " TB_VERSION_STRING);
  for (int k = 0; !ts && status == EXIT_PASS && k < s->nkeys; k++) {
    if (k == kt || isnan(keys[k])) continue; /* t is the column; NAN: a key not given and without default */
    if (!strcmp(s->keys[k].name, "altitude") && radius_given) continue; /* the orbit is the radius */
    if (s->keys[k].choices) snprintf(value, sizeof value, "%s", s->keys[k].choices[(int)keys[k]]);
    else snprintf(value, sizeof value, "%.17g", keys[k]);
    char key[80];
    snprintf(key, sizeof key, "%s.%s", s->name, s->keys[k].name);
    ts = tb_table_set_meta(t, key, value);
  }
  if (!ts && status == EXIT_PASS) ts = tb_table_write(t, h->path);
  if (ts) {
    fprintf(stderr, "tetherbench analytic %s: %s\n", s->name, tb_table_error(t));
    status = EXIT_BAD_INPUT;
  } else if (status == EXIT_PASS && strcmp(h->path, "-")) {
    fprintf(stderr, "%s: wrote %s (%zu rows, t = 0 to %.17g s)\n", s->name, h->path, rows, col[rows - 1]);
  }
  free(col);
  tb_table_free(t);
  return status;
}

static int cmd_analytic(int argc, char **argv, bool json)
{
  if (argc < 1) {
    fprintf(stderr, "tetherbench analytic: give a solution name (see 'tetherbench list')\n");
    return EXIT_BAD_INPUT;
  }
  const tb_solution *s = tb_solution_find(argv[0]);
  if (!s) {
    fprintf(stderr, "tetherbench analytic: unknown solution '%s' (see 'tetherbench list')\n", argv[0]);
    return EXIT_BAD_INPUT;
  }
  double keys[TB_SOLUTION_MAX_KEYS];
  unsigned char given[TB_SOLUTION_MAX_KEYS] = {0};
  for (int k = 0; k < s->nkeys; k++) keys[k] = s->keys[k].fallback;
  history_args h = {NULL, NAN, NAN};
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--history") || !strcmp(argv[i], "--dt-out") || !strcmp(argv[i], "--t-end")) {
      if (i + 1 >= argc) return usage_error("analytic: %s needs a value", argv[i]);
      const char *opt = argv[i++];
      if (!strcmp(opt, "--history")) {
        if (h.path) return usage_error("analytic: %s: given twice", opt);
        h.path = argv[i];
      } else if (parse_positive(opt, argv[i], !strcmp(opt, "--dt-out") ? &h.dt : &h.t_end)) {
        return EXIT_BAD_INPUT;
      }
      continue;
    }
    const char *eq = strchr(argv[i], '=');
    int k = -1;
    for (int q = 0; eq && q < s->nkeys; q++)
      if (strlen(s->keys[q].name) == (size_t)(eq - argv[i]) && !strncmp(s->keys[q].name, argv[i], (size_t)(eq - argv[i])))
        k = q;
    if (k < 0) {
      fprintf(stderr, "tetherbench analytic %s: '%s' is not key=value with a key of this solution:\n", s->name, argv[i]);
      for (int q = 0; q < s->nkeys; q++) fprintf(stderr, "  %-16s %s\n", s->keys[q].name, s->keys[q].help);
      return EXIT_BAD_INPUT;
    }
    if (given[k]) {
      fprintf(stderr, "tetherbench analytic %s: %s: given twice\n", s->name, s->keys[k].name);
      return EXIT_BAD_INPUT;
    }
    const char *text = eq + 1;
    bool ok = false;
    if (s->keys[k].choices) {
      for (int q = 0; s->keys[k].choices[q]; q++)
        if (!strcmp(text, s->keys[k].choices[q])) keys[k] = q, ok = true;
    } else {
      char *end;
      keys[k] = strtod(text, &end);
      ok = *text && !*end && !isnan(keys[k]);
    }
    if (!ok) {
      fprintf(stderr, "tetherbench analytic %s: %s: bad value '%s' (%s)\n", s->name, s->keys[k].name, text,
              s->keys[k].help);
      return EXIT_BAD_INPUT;
    }
    given[k] = 1;
  }
  tb_solution_result r;
  if (tb_solution_evaluate(s, keys, given, &r)) {
    fprintf(stderr, "tetherbench analytic %s: %s\n", s->name, r.message);
    return EXIT_BAD_INPUT;
  }
  if (!h.path && (!isnan(h.dt) || !isnan(h.t_end)))
    return usage_error("analytic: --dt-out and --t-end go with --history FILE.csv%s", "");
  if (h.path) return write_history(s, keys, given, &r, &h);
  const int ialt = 2, irad = 3; /* orbit solutions: altitude or radius, as given */
  const bool orbit = s->nkeys > irad && !strcmp(s->keys[irad].name, "radius");
  if (json) {
    tb_json j;
    tb_json_begin(&j, stdout);
    tb_json_object(&j, NULL);
    tb_json_string(&j, "name", s->name);
    tb_json_object(&j, "params");
    for (int k = 0; k < s->nkeys; k++) {
      if (orbit && ((k == irad && !given[irad]) || (k == ialt && given[irad]))) continue;
      if (s->keys[k].choices) tb_json_string(&j, s->keys[k].name, s->keys[k].choices[(int)keys[k]]);
      else tb_json_number(&j, s->keys[k].name, keys[k]);
    }
    tb_json_close_object(&j);
    tb_json_object(&j, "results");
    for (int i = 0; i < r.count; i++) {
      if (r.outputs[i].n == 1 && s->outputs[i].count == 1) {
        tb_json_number(&j, r.outputs[i].name, r.outputs[i].v[0]);
        continue;
      }
      tb_json_array(&j, r.outputs[i].name);
      for (int q = 0; q < r.outputs[i].n; q++) tb_json_number(&j, NULL, r.outputs[i].v[q]);
      tb_json_close_array(&j);
    }
    tb_json_close_object(&j);
    tb_json_close_object(&j);
    tb_json_end(&j);
    return EXIT_PASS;
  }
  printf("%s\n", s->name);
  for (int i = 0; i < r.count; i++)
    for (int q = 0; q < r.outputs[i].n; q++) {
      char label[64];
      if (r.outputs[i].n == 1 && s->outputs[i].count == 1) snprintf(label, sizeof label, "%s", r.outputs[i].name);
      else snprintf(label, sizeof label, "%s[%d]", r.outputs[i].name, q + 1);
      printf("  %-20s %.17g %s\n", label, r.outputs[i].v[q], r.outputs[i].unit);
    }
  return EXIT_PASS;
}

/* `analytic bead-model-modes case=CASE [beads=N] [modes=K] [--json]` */
static int cmd_bead_modes(int argc, char **argv, bool json)
{
  const char *case_arg = NULL;
  long beads = 0, modes = 10;
  for (int i = 0; i < argc; i++) {
    char *end;
    if (!strncmp(argv[i], "case=", 5) && !case_arg) case_arg = argv[i] + 5;
    else if (!strncmp(argv[i], "beads=", 6) && !beads && (beads = strtol(argv[i] + 6, &end, 10), !*end) && beads >= 1 &&
             beads <= TB_CASE_MAX_BEADS)
      ;
    else if (!strncmp(argv[i], "modes=", 6) && (modes = strtol(argv[i] + 6, &end, 10), !*end) && modes >= 1 &&
             modes <= 4096)
      ;
    else
      return usage_error("analytic bead-model-modes: '%s' is not case=CASE, beads=N (1..1024) or modes=K (1..4096), "
                         "each once", argv[i]);
  }
  if (!case_arg) return usage_error("%s", "analytic bead-model-modes: give case=CASE (built-in id or YAML file)");
  tb_case *c = load_case(case_arg, NULL);
  if (!c) return EXIT_BAD_INPUT;
  if (beads && tb_case_set_beads(c, (int)beads)) {
    fprintf(stderr, "tetherbench: %s\n", tb_case_error(c));
    tb_case_free(c);
    return EXIT_BAD_INPUT;
  }
  const tb_case_spec *s = tb_case_get(c);
  tb_runner *r = tb_runner_create();
  double *w = malloc((size_t)modes * sizeof *w);
  tb_system *sys = NULL;
  int nm = r && w ? tb_runner_linear_modes(r, c, (int)modes, w) : TB_RUNNER_ENOMEM;
  if (nm >= 0 && tb_runner_build(r, c, &sys)) nm = TB_RUNNER_ECASE;
  int status = EXIT_PASS;
  if (nm < 0) {
    fprintf(stderr, "%s\n", r ? tb_runner_error(r) : "out of memory");
    status = EXIT_BAD_INPUT;
  } else {
    const double n = tb_system_orbit_rate(sys);
    int nb = 0;
    const char *disc = NULL;
    for (int k = 0; k < s->nsegments; k++)
      if (s->segments[k].mass > 0) nb = s->segments[k].beads,
                                   disc = s->segments[k].discretisation == TB_DISCRETISATION_NODE ? "node" : "cell";
    if (json) {
      tb_json j;
      tb_json_begin(&j, stdout);
      tb_json_object(&j, NULL);
      tb_json_string(&j, "name", "bead-model-modes");
      tb_json_object(&j, "params");
      tb_json_string(&j, "case", s->id);
      if (nb) tb_json_number(&j, "beads", nb);
      tb_json_close_object(&j);
      tb_json_object(&j, "results");
      tb_json_number(&j, "n", n);
      tb_json_array(&j, "omega");
      for (int i = 0; i < nm; i++) tb_json_number(&j, NULL, w[i]);
      tb_json_close_array(&j);
      tb_json_close_object(&j);
      tb_json_close_object(&j);
      tb_json_end(&j);
    } else {
      printf("bead-model-modes of %s%s (orbit rate n = %.17g rad/s)\n", s->id, nb ? "" : " (massless segments)", n);
      if (nb) printf("  beads %d (%s)\n", nb, disc);
      for (int i = 0; i < nm; i++)
        printf("  omega[%d]%*s %.17g rad/s  (%.9g n)\n", i + 1, i + 1 < 10 ? 11 : 10, "", w[i], w[i] / n);
    }
  }
  tb_system_free(sys);
  free(w);
  tb_runner_free(r);
  tb_case_free(c);
  return status;
}

/* ---- run ---- */

static int cmd_run(int argc, char **argv)
{
  run_args a;
  if (parse_run_args(argc, argv, &a, true, false)) return EXIT_BAD_INPUT;
  if (a.json) return usage_error("run: %s is not an option of run", "--json");
  tb_case *c = load_case(a.case_arg, &a);
  if (!c) return EXIT_BAD_INPUT;
  const tb_case_spec *s = tb_case_get(c);
  char *path = NULL;
  if (a.output) {
    path = strdup(a.output);
  } else {
    path = malloc(strlen(s->id) + 5);
    if (path) sprintf(path, "%s.csv", s->id);
  }
  progress_state ps = {s->id, false, 0};
  tb_runner *r = path ? make_runner(&a, &ps) : NULL;
  if (!r) {
    fprintf(stderr, "tetherbench: out of memory\n");
    free(path);
    tb_case_free(c);
    return EXIT_BAD_INPUT;
  }
  tb_run_stats st;
  const int status = tb_runner_simulate(r, c, path, &st);
  end_progress(&ps);
  if (status) print_runner_error(r, status, a.output ? "-o" : NULL);
  else if (!a.quiet || strcmp(path, "-")) {
    char slack[64] = "", passes[40] = "";
    if (st.slack_transitions) snprintf(slack, sizeof slack, ", %ld slack/taut transitions", st.slack_transitions);
    if (st.bead_passes) snprintf(passes, sizeof passes, ", %ld beads passed", st.bead_passes);
    /* dirk's table depends on the system: named */
    const bool table = st.integrator == TB_INTEGRATOR_DIRK && st.method;
    fprintf(stderr, "%s: wrote %s (%ld steps, %.3f CPU s, %.3f s of it writing, %s%s%s, rtol %g%s%s)\n", s->id, path,
            st.steps, st.cpu_seconds, st.output_seconds, tb_integrator_name(st.integrator), table ? " " : "",
            table ? st.method : "", s->run.rtol, slack, passes);
  }
  tb_runner_free(r);
  free(path);
  tb_case_free(c);
  return status ? runner_exit(status) : EXIT_PASS;
}

/* ---- spectrum ---- */

static int cmd_spectrum(int argc, char **argv)
{
  const char *file = NULL, *column = NULL;
  int npeaks = 0;
  bool json = false;
  for (int i = 0; i < argc; i++) {
    if (!strcmp(argv[i], "--json")) json = true;
    else if (!strcmp(argv[i], "--column") && i + 1 < argc) {
      if (column) return usage_error("spectrum: %s: given twice", "--column");
      column = argv[++i];
    } else if (!strcmp(argv[i], "--peaks") && i + 1 < argc) {
      char *end;
      const long k = strtol(argv[++i], &end, 10);
      if (npeaks) return usage_error("spectrum: %s: given twice", "--peaks");
      if (*end || k < 1 || k > 64) return usage_error("spectrum: --peaks: '%s' is not an integer from 1 to 64", argv[i]);
      npeaks = (int)k;
    } else if (argv[i][0] == '-' && argv[i][1]) return usage_error("spectrum: unknown option or missing value: %s", argv[i]);
    else if (!file) file = argv[i];
    else return usage_error("spectrum: unexpected argument: %s", argv[i]);
  }
  if (!npeaks) npeaks = 5;
  if (!file || !column) return usage_error("%s", "spectrum: give FILE.csv and --column COL");
  tb_table *t = tb_table_create();
  tb_spectrum *sp = tb_spectrum_create();
  int status = EXIT_BAD_INPUT;
  tb_peak peaks[64];
  int np = -1;
  if (!t || !sp) {
    fprintf(stderr, "tetherbench: out of memory\n");
  } else if (tb_table_set_accept_plain(t, 1) || tb_table_load(t, file)) {
    fprintf(stderr, "%s\n", tb_table_error(t));
  } else {
    char pf0[1024];
    if (tb_table_is_plain(t))
      fprintf(stderr, "%s: a plain CSV (no '# tetherbench-csv: 1' line): read by its header row, no metadata\n",
              printable(file, pf0, sizeof pf0));
    const double *x = tb_table_column(t, column), *tt = tb_table_column(t, "t");
    const size_t rows = tb_table_rows(t);
    const double dt = rows > 1 ? (tt[rows - 1] - tt[0]) / (double)(rows - 1) : 0;
    size_t bad = 0;
    for (size_t i = 0; x && i < rows && !bad; i++)
      if (fabs(tt[i] - tt[0] - (double)i * dt) > 1e-6 * dt) bad = i + 1;
    char pc[256], pf[1024];
    if (!x) fprintf(stderr, "%s: %s: no such column\n", printable(file, pf, sizeof pf), printable(column, pc, sizeof pc));
    else if (bad)
      fprintf(stderr, "%s:%zu: t: not uniformly sampled near t = %.9g s\n", file, tb_table_row_line(t, bad - 1), tt[bad - 1]);
    else if ((np = tb_spectrum_analyse(sp, x, rows, dt, tt[0], npeaks, peaks)) < 0)
      fprintf(stderr, "%s: %s: %s\n", file, column, tb_spectrum_error(sp));
    else status = EXIT_PASS;
  }
  tb_table_free(t);
  tb_spectrum_free(sp);
  if (status) return status;
  if (json) {
    tb_json j;
    tb_json_begin(&j, stdout);
    tb_json_object(&j, NULL);
    tb_json_string(&j, "column", column);
    tb_json_array(&j, "peaks");
    for (int i = 0; i < np; i++) {
      tb_json_object(&j, NULL);
      tb_json_number(&j, "omega", peaks[i].omega);
      tb_json_number(&j, "amplitude", peaks[i].amplitude);
      tb_json_number(&j, "phase", peaks[i].phase);
      tb_json_close_object(&j);
    }
    tb_json_close_array(&j);
    tb_json_close_object(&j);
    tb_json_end(&j);
  } else {
    char pc[256];
    printf("%s: %d line%s\n  %-24s %-24s %-12s %s\n", printable(column, pc, sizeof pc), np, np == 1 ? "" : "s",
           "omega [rad/s]", "amplitude",
           "phase [rad]", "period [s]");
    for (int i = 0; i < np; i++)
      printf("  %-24.17g %-24.17g %-12.8f %.10g\n", peaks[i].omega, peaks[i].amplitude, peaks[i].phase,
             2 * M_PI / peaks[i].omega);
  }
  return EXIT_PASS;
}

/* ---- checks: check, validate, suite ---- */

static void table_header(void)
{
  printf("%-30s %-22s %-6s %22s %22s %9s %8s\n", "case", "check", "result", "measured", "expected", "rel.err", "tol");
}

/* Prints (or writes as JSON) one case's verdict; returns its exit status. */
static int report(const tb_case_spec *s, const tb_verification *v, double cpu, tb_json *j, bool table)
{
  const bool passed = tb_verification_passed(v);
  if (j) {
    tb_json_object(j, NULL);
    tb_json_string(j, "case", s->id);
    tb_json_bool(j, "passed", passed);
    tb_json_array(j, "checks");
    for (int i = 0; i < tb_verification_count(v); i++) {
      const tb_check_result *r = tb_verification_result(v, i);
      tb_json_object(j, NULL);
      tb_json_string(j, "name", r->name);
      tb_json_number(j, "measured", r->measured);
      tb_json_number(j, "expected", r->expected);
      tb_json_number(j, "rel_error", r->rel_error);
      tb_json_number(j, "tolerance", r->tolerance);
      tb_json_bool(j, "passed", r->passed);
      tb_json_bool(j, "applicable", r->applicable);
      tb_json_string(j, "reason", r->reason);
      if (!r->passed) tb_json_string(j, "hint", r->hint);
      tb_json_close_object(j);
    }
    tb_json_close_array(j);
    if (!isnan(cpu)) tb_json_number(j, "cpu_seconds", cpu);
    tb_json_close_object(j);
  }
  if (table) {
    for (int i = 0; i < tb_verification_count(v); i++) {
      const tb_check_result *r = tb_verification_result(v, i);
      printf("%-30s %-22s %-6s %22.15g %22.15g %9.2e %8.1e\n", i == 0 ? s->id : "", r->name,
             !r->applicable ? "n/a" : r->passed ? "pass" : "FAIL", r->measured, r->expected, r->rel_error, r->tolerance);
    }
    for (int i = 0; i < tb_verification_count(v); i++) {
      const tb_check_result *r = tb_verification_result(v, i);
      if (!r->applicable) printf("  %s: %s\n", r->name, r->hint);
      if (r->passed) continue;
      printf("  %s failed: %.3g against a tolerance of %.3g\n    tolerance: %s\n    likely cause: %s\n", r->name,
             r->rel_error, r->tolerance, r->reason, r->hint);
    }
  }
  return passed ? EXIT_PASS : EXIT_CHECK_FAILED;
}

/* Verifies case c on table t; bad input is printed and gives 2. */
/* The JUnit report's testcase for a case that could not be checked: the
 * message just printed (last_error); status: the exit status it gives. */
static int junit_case_error(tb_junit *ju, int status)
{
  if (ju) tb_junit_add_error(ju, "checks", status == EXIT_BAD_INPUT ? "bad-input" : "run-failed", last_error);
  return status;
}

/* Verifies case c on table t; bad input is printed and gives 2. ju: the
 * JUnit report's open testsuite (NULL: none). */
static int verify_table(const tb_case *c, const tb_table *t, tb_runner *r, double cpu, tb_json *j, bool table,
                        bool header, tb_junit *ju)
{
  tb_verification *v = tb_verification_create();
  if (!v) {
    errorf("tetherbench: out of memory\n");
    return junit_case_error(ju, EXIT_BAD_INPUT);
  }
  tb_verification_set_linear_modes(v, tb_runner_provide_modes, r);
  int status;
  if (tb_verification_run(v, c, t)) {
    errorf("%s\n", tb_verification_error(v));
    status = junit_case_error(ju, EXIT_BAD_INPUT);
  } else {
    if (header) table_header();
    status = report(tb_case_get(c), v, cpu, j, table);
    if (ju) tb_junit_add_verification(ju, v);
  }
  tb_verification_free(v);
  return status;
}

/* Simulates c into a private temporary file with runner r and verifies it:
 * *v (the caller frees it) holds the verdict when the checks ran. Messages
 * go to err; ps (may be NULL): the progress line to end before them.
 * Returns the case's exit status. */
static int run_case(const tb_case *c, tb_runner *r, FILE *err, progress_state *ps, tb_verification **v, double *cpu)
{
  const tb_case_spec *s = tb_case_get(c);
  *v = NULL;
  *cpu = 0;
  if (s->nchecks == 0) {
    report_to(err, "%s:%d: checks: the case has no checks\n", s->source, s->checks_line);
    return EXIT_BAD_INPUT;
  }
  const char *dir = getenv("TMPDIR");
  char path[4096];
  snprintf(path, sizeof path, "%s/tetherbench-XXXXXX", dir && *dir ? dir : "/tmp");
  const int fd = mkstemp(path);
  if (fd < 0) {
    report_to(err, "tetherbench: cannot create a temporary file in %s (TMPDIR)\n", dir && *dir ? dir : "/tmp");
    return EXIT_BAD_INPUT;
  }
  close(fd);
  tb_table *t = tb_table_create();
  tb_verification *ver = tb_verification_create();
  int status = EXIT_BAD_INPUT;
  tb_run_stats st = {0};
  if (!t || !ver) {
    report_to(err, "tetherbench: out of memory\n");
  } else {
    const int rs = tb_runner_simulate(r, c, path, &st);
    if (ps) end_progress(ps);
    if (rs) {
      print_runner_error_to(err, r, rs, NULL);
      status = runner_exit(rs);
    } else if (tb_table_load(t, path)) {
      report_to(err, "%s\n", tb_table_error(t));
    } else {
      tb_verification_set_linear_modes(ver, tb_runner_provide_modes, r);
      if (tb_verification_run(ver, c, t)) {
        report_to(err, "%s\n", tb_verification_error(ver));
      } else {
        status = tb_verification_passed(ver) ? EXIT_PASS : EXIT_CHECK_FAILED;
        *v = ver;
        ver = NULL;
      }
    }
  }
  *cpu = st.cpu_seconds;
  remove(path);
  tb_table_free(t);
  tb_verification_free(ver);
  return status;
}

/* check: run_case on the command's own runner, and the report. */
static int check_case(const tb_case *c, const run_args *a, tb_json *j, bool table, bool header, double *cpu)
{
  progress_state ps = {tb_case_get(c)->id, false, 0};
  tb_runner *r = make_runner(a, &ps);
  if (!r) {
    fprintf(stderr, "tetherbench: out of memory\n");
    return EXIT_BAD_INPUT;
  }
  tb_verification *v;
  double run_cpu;
  int status = run_case(c, r, stderr, &ps, &v, &run_cpu);
  if (v) {
    if (header) table_header();
    status = report(tb_case_get(c), v, run_cpu, j, table);
  }
  if (cpu) *cpu = run_cpu;
  tb_verification_free(v);
  tb_runner_free(r);
  return status;
}

/* reference CASE -o FILE [--against FILE] [run options] */
/* What a regenerated reference says: the file written (on err) and each
 * column's error estimate (on out). */
static void reference_written(FILE *out, FILE *err, const tb_case_spec *s, const char *path, const double *estimate,
                              int ncol)
{
  if (s->reference.continuum) {
    char counts[64];
    int n = 0;
    for (int i = 0; i < s->reference.nbeads; i++)
      n += snprintf(counts + n, sizeof counts - (size_t)n, "%s%d", i ? ", " : "", s->reference.beads[i]);
    report_to(err, "%s: wrote %s (the continuum: %d beads, rtol %g; error estimates from %s beads (Richardson) and a "
              "run at 10 rtol)\n", s->id, path, s->reference.beads[s->reference.nbeads - 1], s->run.rtol, counts);
  } else {
    report_to(err, "%s: wrote %s (rtol %g; error estimates from a run at 10 rtol)\n", s->id, path, s->run.rtol);
  }
  for (int k = 0, j = 0; k < s->nchecks && j < ncol; k++) {
    bool first = !strcmp(s->checks[k].expected, "reference");
    for (int i = 0; i < k && first; i++)
      first = strcmp(s->checks[i].expected, "reference") || strcmp(s->checks[i].column, s->checks[k].column);
    if (first) fprintf(out, "  %-24s error estimate %.3g\n", s->checks[k].column, estimate[j++]);
  }
}

/* --against: whether the reference at path agrees with the one at against,
 * within their error estimates: an exit status. */
static int reference_against(FILE *out, FILE *err, const char *against, const char *path)
{
  tb_table *x = tb_table_create(), *y = tb_table_create();
  char report[2048];
  int agree = -1;
  if (!x || !y) report_to(err, "tetherbench: out of memory\n");
  else if (tb_table_load(x, against)) report_to(err, "%s\n", tb_table_error(x));
  else if (tb_table_load(y, path)) report_to(err, "%s\n", tb_table_error(y));
  else if ((agree = tb_reference_agree(x, y, report, sizeof report)) < 0) report_to(err, "%s: %s\n", against, report);
  else fprintf(out, "against %s:\n%s", against, report);
  tb_table_free(x);
  tb_table_free(y);
  return agree < 0 ? EXIT_BAD_INPUT : agree ? EXIT_PASS : EXIT_CHECK_FAILED;
}

static int *longest_first(const char *const *cases, int n, int jobs);

/* reference --all: every built-in case with reference checks is a job of
 * tb_runner_run_many; what each says is kept in its slot and printed in
 * case order. */
typedef struct {
  const char *id;
  int status;
  char *out, *err;
  size_t out_length, err_length;
} reference_slot;

typedef struct {
  reference_slot *slots;
  const char *dir, *against;
  int worst;
  jobs_display display;
} reference_state;

static int reference_job(int index, tb_runner *r, void *user)
{
  reference_state *x = user;
  reference_slot *s = &x->slots[index];
  s->status = EXIT_BAD_INPUT;
  FILE *out = open_memstream(&s->out, &s->out_length), *err = open_memstream(&s->err, &s->err_length);
  if (!out || !err) {
    if (out) fclose(out);
    if (err) fclose(err);
    return 1;
  }
  char path[4096];
  const int n = snprintf(path, sizeof path, "%s/%s", x->dir, s->id);
  tb_case *c = load_case_to(err, s->id, NULL);
  if (!c) {
    /* load_case_to said why */
  } else if (n < 0 || (size_t)n + sizeof "/reference.csv" > sizeof path) {
    report_to(err, "tetherbench: reference: -d: %s: the path is too long\n", x->dir);
  } else if (mkdir(path, 0755) && errno != EEXIST) {
    report_to(err, "tetherbench: reference: -d: %s: cannot be made: %s\n", path, strerror(errno));
  } else {
    strcat(path, "/reference.csv");
    double estimate[TB_CASE_MAX_CHECKS];
    const int ncol = tb_runner_reference(r, c, path, estimate, TB_CASE_MAX_CHECKS);
    if (ncol < 0) {
      print_runner_error_to(err, r, ncol, "-d");
      s->status = runner_exit(ncol);
    } else {
      fprintf(out, "%s\n", s->id);
      reference_written(out, err, tb_case_get(c), path, estimate, ncol);
      s->status = EXIT_PASS;
      if (x->against) {
        char ref[4096];
        if (snprintf(ref, sizeof ref, "%s/%s/reference.csv", x->against, s->id) >= (int)sizeof ref)
          report_to(err, "tetherbench: reference: --against: %s: the path is too long\n", x->against),
              s->status = EXIT_BAD_INPUT;
        else
          s->status = reference_against(out, err, ref, path);
      }
    }
  }
  tb_case_free(c);
  if (fclose(out) | fclose(err)) s->status = EXIT_BAD_INPUT;
  return s->status != EXIT_PASS;
}

static void reference_done(int index, int job_status, void *user)
{
  (void)job_status;
  reference_state *x = user;
  reference_slot *s = &x->slots[index];
  clear_jobs(&x->display);
  if (!s->out || !s->err) fprintf(stderr, "tetherbench: %s: out of memory\n", s->id);
  if (s->err) fwrite(s->err, 1, s->err_length, stderr);
  if (s->out) fwrite(s->out, 1, s->out_length, stdout);
  fflush(stdout);
  if (s->status > x->worst) x->worst = s->status;
  free(s->out);
  free(s->err);
  s->out = s->err = NULL;
}

static void reference_progress(const tb_jobs_progress *p, void *user)
{
  show_jobs(p, &((reference_state *)user)->display);
}

/* Whether built-in case id has a check against a reference output. */
static bool has_reference_checks(const char *id)
{
  char *text = NULL;
  size_t length = 0;
  FILE *quiet = open_memstream(&text, &length);
  tb_case *c = quiet ? load_case_to(quiet, id, NULL) : NULL;
  if (quiet) fclose(quiet);
  free(text);
  const tb_case_spec *s = tb_case_get(c);
  bool has = false;
  for (int k = 0; s && k < s->nchecks; k++) has |= !strcmp(s->checks[k].expected, "reference");
  tb_case_free(c);
  return has;
}

static int reference_all(int argc, char **argv)
{
  const char *dir = "reference", *against = NULL;
  bool quiet = false;
  int jobs = 0;
  for (int i = 0; i < argc; i++) {
    if (!strcmp(argv[i], "--all")) continue;
    if (!strcmp(argv[i], "--quiet")) quiet = true;
    else if (!strcmp(argv[i], "-d") && i + 1 < argc) dir = argv[++i];
    else if (!strcmp(argv[i], "--against") && i + 1 < argc) against = argv[++i];
    else if (!strcmp(argv[i], "--jobs") && i + 1 < argc) {
      if (parse_jobs("reference", argv[++i], &jobs)) return EXIT_BAD_INPUT;
    } else {
      return usage_error("reference --all: unexpected argument %s (the cases' own run sections are used)", argv[i]);
    }
  }
  if (!*dir) return usage_error("reference: -d: the directory is %s", "empty");
  struct stat st;
  if (stat(dir, &st) || !S_ISDIR(st.st_mode))
    return usage_error("reference: -d: %s: not a directory", dir);
  const int nbuiltin = tb_case_builtin_count();
  reference_slot *slots = calloc((size_t)nbuiltin, sizeof *slots);
  if (!slots) return fprintf(stderr, "tetherbench: out of memory\n"), EXIT_BAD_INPUT;
  int n = 0;
  for (int i = 0; i < nbuiltin; i++)
    if (has_reference_checks(tb_case_builtin_id(i))) slots[n++].id = tb_case_builtin_id(i);
  reference_state x = {slots, dir, against, EXIT_PASS, {"reference", false}};
  const char **ids = malloc((size_t)(n > 0 ? n : 1) * sizeof *ids);
  for (int i = 0; ids && i < n; i++) ids[i] = slots[i].id;
  int *order = ids ? longest_first(ids, n, jobs) : NULL;
  free(ids);
  const tb_jobs pool = {.threads = jobs, .run = reference_job, .done = reference_done,
                        .progress = !quiet && isatty(STDERR_FILENO) ? reference_progress : NULL, .user = &x,
                        .start_order = order};
  const double w0 = monotonic_seconds();
  tb_runner *settings = tb_runner_create();
  int ps = settings ? tb_runner_set_output_limit(settings, 1024 * 1e6) : TB_RUNNER_ENOMEM;
  if (!ps) ps = tb_runner_run_many(settings, n, &pool);
  clear_jobs(&x.display);
  if (ps) {
    fprintf(stderr, "tetherbench: reference: %s\n", settings ? tb_runner_error(settings) : "out of memory");
    x.worst = EXIT_BAD_INPUT;
  } else {
    fprintf(stderr, "reference: %d cases in %s (%.1f s wall)\n", n, dir, monotonic_seconds() - w0);
  }
  tb_runner_free(settings);
  free(order);
  free(slots);
  return x.worst;
}

static int cmd_reference(int argc, char **argv)
{
  for (int i = 0; i < argc; i++)
    if (!strcmp(argv[i], "--all")) return reference_all(argc, argv);
  const char *against = NULL;
  char **rest = malloc((size_t)(argc + 1) * sizeof *rest);
  if (!rest) return fprintf(stderr, "tetherbench: out of memory\n"), EXIT_BAD_INPUT;
  int n = 0;
  for (int i = 0; i < argc; i++) {
    if (!strcmp(argv[i], "--against") && i + 1 < argc && !against) against = argv[++i];
    else rest[n++] = argv[i];
  }
  rest[n] = NULL;
  run_args a;
  int code = parse_run_args(n, rest, &a, true, false) ? EXIT_BAD_INPUT : EXIT_PASS;
  if (!code && a.json) code = usage_error("reference: %s is not an option of reference", "--json");
  if (!code && (!a.output || !strcmp(a.output, "-")))
    code = usage_error("reference: %s", "-o FILE is required (e.g. -o reference/ID/reference.csv)");
  tb_case *c = code ? NULL : load_case(a.case_arg, &a);
  if (!code && !c) code = EXIT_BAD_INPUT;
  free(rest);
  if (code) return code;
  const tb_case_spec *s = tb_case_get(c);
  progress_state ps = {s->id, false, 0};
  tb_runner *r = make_runner(&a, &ps);
  if (!r) {
    tb_case_free(c);
    return fprintf(stderr, "tetherbench: out of memory\n"), EXIT_BAD_INPUT;
  }
  double err[TB_CASE_MAX_CHECKS];
  const int ncol = tb_runner_reference(r, c, a.output, err, TB_CASE_MAX_CHECKS);
  end_progress(&ps);
  code = EXIT_PASS;
  if (ncol < 0) {
    print_runner_error(r, ncol, "-o");
    code = runner_exit(ncol);
  } else {
    reference_written(stdout, stderr, s, a.output, err, ncol);
  }
  if (!code && against) code = reference_against(stdout, stderr, against, a.output);
  tb_runner_free(r);
  tb_case_free(c);
  return code;
}

/* --junit FILE: takes the option at argv[*i] (a value must follow); -1:
 * printed, bad usage. */
static int take_junit(int argc, char **argv, int *i, const char **path)
{
  if (*path) return fprintf(stderr, "tetherbench: --junit: given twice\n"), -1;
  if (*i + 1 >= argc) return fprintf(stderr, "tetherbench: unknown option or missing value: --junit\n"), -1;
  *path = argv[++*i];
  if (!**path) return fprintf(stderr, "tetherbench: --junit: the path is empty\n"), -1;
  return 0;
}

/* The report for --junit path, its path checked now (before any work):
 * NULL with the message printed when it cannot be written. */
static tb_junit *junit_open(const char *path, const char *name, bool *failed)
{
  *failed = false;
  if (!path) return NULL;
  tb_junit *ju = tb_junit_create(name);
  if (!ju) fprintf(stderr, "tetherbench: out of memory\n");
  else if (tb_junit_check_path(ju, path)) fprintf(stderr, "tetherbench: --junit: %s\n", tb_junit_error(ju));
  else return ju;
  tb_junit_free(ju);
  *failed = true;
  return NULL;
}

/* Writes and frees the report; the command's status, or 2 when the report
 * cannot be written. */
static int junit_close(tb_junit *ju, const char *path, int status)
{
  if (!ju) return status;
  if (tb_junit_write(ju, path)) {
    fprintf(stderr, "tetherbench: --junit: %s\n", tb_junit_error(ju));
    status = EXIT_BAD_INPUT;
  }
  tb_junit_free(ju);
  return status;
}

static int cmd_check(int argc, char **argv)
{
  run_args a;
  if (parse_run_args(argc, argv, &a, false, false)) return EXIT_BAD_INPUT;
  tb_case *c = load_case(a.case_arg, &a);
  if (!c) return EXIT_BAD_INPUT;
  tb_json j;
  if (a.json) tb_json_begin(&j, stdout);
  double cpu = NAN;
  const int status = check_case(c, &a, a.json ? &j : NULL, !a.json, !a.json, &cpu);
  if (a.json && status != EXIT_BAD_INPUT) tb_json_end(&j);
  else if (!a.json && status != EXIT_BAD_INPUT)
    printf("%s: %s (%.2f CPU s)\n", tb_case_get(c)->id, status ? "FAILED" : "passed", cpu);
  tb_case_free(c);
  return status;
}

static int cmd_validate(int argc, char **argv)
{
  bool json = false;
  const char *case_arg = NULL, *file = NULL, *junit = NULL;
  for (int i = 0; i < argc; i++) {
    if (!strcmp(argv[i], "--json")) json = true;
    else if (!strcmp(argv[i], "--junit")) {
      if (take_junit(argc, argv, &i, &junit)) return EXIT_BAD_INPUT;
    } else if (argv[i][0] == '-' && argv[i][1]) return usage_error("validate: unknown option %s", argv[i]);
    else if (!case_arg) case_arg = argv[i];
    else if (!file) file = argv[i];
    else return usage_error("validate: unexpected argument %s", argv[i]);
  }
  if (!file) return usage_error("%s", "validate: give CASE and FILE.csv");
  bool bad_report;
  tb_junit *ju = junit_open(junit, "tetherbench validate", &bad_report);
  if (bad_report) return EXIT_BAD_INPUT;
  const clock_t c0 = clock();
  tb_case *c = load_case(case_arg, NULL);
  if (ju) {
    tb_junit_begin_suite(ju, c ? tb_case_get(c)->id : case_arg);
    tb_junit_property(ju, "file", file);
  }
  tb_table *t = c ? tb_table_create() : NULL;
  tb_runner *r = c ? tb_runner_create() : NULL;
  int status = EXIT_BAD_INPUT;
  tb_json j;
  if (!c) {
    junit_case_error(ju, status);
  } else if (!t || !r) {
    errorf("tetherbench: out of memory\n");
    junit_case_error(ju, status);
  } else if (tb_table_load(t, file)) {
    errorf("%s\n", tb_table_error(t));
    junit_case_error(ju, status);
  } else {
    if (json) tb_json_begin(&j, stdout);
    status = verify_table(c, t, r, NAN, json ? &j : NULL, !json, !json, ju);
    if (json && status != EXIT_BAD_INPUT) tb_json_end(&j);
    else if (!json && status != EXIT_BAD_INPUT)
      printf("%s on %s: %s\n", tb_case_get(c)->id, file, status ? "FAILED" : "passed");
  }
  if (ju) tb_junit_end_suite(ju, (double)(clock() - c0) / CLOCKS_PER_SEC);
  tb_table_free(t);
  tb_runner_free(r);
  tb_case_free(c);
  return junit_close(ju, junit, status);
}

/* suite: each case is a job of tb_runner_run_many; its slot holds what the
 * job found until the main thread prints it, in case order. */
typedef struct {
  const char *arg;       /* built-in id or YAML path */
  tb_case *c;
  tb_verification *v;    /* the verdict, when the checks ran */
  int status;            /* the case's exit status */
  double cpu;
  char *messages;        /* what the case has to say on standard error */
  size_t length;
} suite_slot;

typedef struct {
  suite_slot *slots;
  tb_json *j;            /* --json, or NULL: the table */
  tb_junit *ju;          /* --junit, or NULL */
  int worst, passed, failed;
  jobs_display display;
} suite_state;

/* On a worker thread: loads and checks one case into its slot. */
static int suite_job(int index, tb_runner *r, void *user)
{
  suite_slot *s = &((suite_state *)user)->slots[index];
  s->status = EXIT_BAD_INPUT;
  FILE *err = open_memstream(&s->messages, &s->length);
  if (!err) return 1; /* said by suite_done */
  s->c = load_case_to(err, s->arg, NULL);
  if (s->c) s->status = run_case(s->c, r, err, NULL, &s->v, &s->cpu);
  if (fclose(err)) s->status = EXIT_BAD_INPUT;
  return s->status != EXIT_PASS;
}

/* On the main thread, in case order: what the case's job found. */
static void suite_done(int index, int job_status, void *user)
{
  (void)job_status;
  suite_state *x = user;
  suite_slot *s = &x->slots[index];
  clear_jobs(&x->display);
  if (!s->messages) fprintf(stderr, "tetherbench: %s: out of memory\n", s->arg);
  else fwrite(s->messages, 1, s->length, stderr);
  if (s->v) report(tb_case_get(s->c), s->v, s->cpu, x->j, !x->j);
  if (x->ju) {
    tb_junit_begin_suite(x->ju, s->c ? tb_case_get(s->c)->id : s->arg);
    if (s->v) {
      tb_junit_add_verification(x->ju, s->v);
    } else {
      /* the case's own messages, its last line first: what went wrong */
      char *m = s->messages && s->length ? s->messages : NULL;
      if (m && m[s->length - 1] == '\n') m[s->length - 1] = 0;
      tb_junit_add_error(x->ju, "checks", s->status == EXIT_BAD_INPUT ? "bad-input" : "run-failed",
                         m ? m : "out of memory");
    }
    tb_junit_end_suite(x->ju, s->cpu);
  }
  if (s->status == EXIT_PASS) x->passed++;
  else x->failed++;
  if (s->status > x->worst) x->worst = s->status;
  fflush(stdout);
  tb_verification_free(s->v);
  tb_case_free(s->c);
  free(s->messages);
  *s = (suite_slot){s->arg, NULL, NULL, s->status, 0, NULL, 0};
}

/* Over MPI, on the process that ran the case: its slot as bytes (status,
 * CPU, the messages, the verdict saved against the case), then released. */
typedef struct {
  int status, has_verdict;
  double cpu;
  size_t length, verdict_size;
} suite_packed;

static int suite_pack(int index, void *user, void **bytes, size_t *size)
{
  suite_slot *s = &((suite_state *)user)->slots[index];
  void *verdict = NULL;
  suite_packed h = {s->status, s->v != NULL, s->cpu, s->messages ? s->length : 0, 0};
  if (s->v && tb_verification_save(s->v, s->c, &verdict, &h.verdict_size)) return -1;
  char *b = malloc(sizeof h + h.length + h.verdict_size);
  if (b) {
    memcpy(b, &h, sizeof h);
    if (h.length) memcpy(b + sizeof h, s->messages, h.length);
    if (h.verdict_size) memcpy(b + sizeof h + h.length, verdict, h.verdict_size);
    *bytes = b;
    *size = sizeof h + h.length + h.verdict_size;
  }
  free(verdict);
  tb_verification_free(s->v);
  tb_case_free(s->c);
  free(s->messages);
  *s = (suite_slot){s->arg, NULL, NULL, s->status, 0, NULL, 0};
  return b ? 0 : -1;
}

/* On process 0: the slot back from those bytes (the case read again here,
 * for its id and the reasons the verdict points to). */
static int suite_unpack(int index, void *user, const void *bytes, size_t size)
{
  suite_slot *s = &((suite_state *)user)->slots[index];
  suite_packed h;
  if (size < sizeof h) return -1;
  memcpy(&h, bytes, sizeof h);
  if (size != sizeof h + h.length + h.verdict_size || !h.has_verdict != !h.verdict_size) return -1;
  const char *b = bytes;
  s->status = h.status;
  s->cpu = h.cpu;
  if (!(s->messages = malloc(h.length + 1))) return -1;
  memcpy(s->messages, b + sizeof h, h.length);
  s->messages[h.length] = 0;
  s->length = h.length;
  char *text = NULL;
  size_t length = 0;
  FILE *quiet = open_memstream(&text, &length); /* what it says, the process that ran it said */
  s->c = quiet ? load_case_to(quiet, s->arg, NULL) : NULL;
  if (quiet) fclose(quiet);
  free(text);
  if (h.has_verdict) {
    s->v = tb_verification_create();
    if (!s->c || !s->v || tb_verification_restore(s->v, s->c, b + sizeof h + h.length, h.verdict_size)) return -1;
  }
  return 0;
}

/* A rough cost of checking case arg, for starting the longest runs first:
 * the simulated time times the point masses (bodies and beads); 0 for a case
 * that does not load (its job says why). */
static double suite_cost(const char *arg)
{
  /* its messages are its job's to print: kept here in a buffer dropped unread */
  char *text = NULL;
  size_t length = 0;
  FILE *quiet = open_memstream(&text, &length);
  tb_case *c = quiet ? load_case_to(quiet, arg, NULL) : NULL;
  if (quiet) fclose(quiet);
  free(text);
  const double cost = tb_runner_cost_estimate(c);
  tb_case_free(c);
  return cost;
}

/* On several threads the longest runs start first (the output stays in
 * case order): a long one started last would run on alone. The order of
 * cases[0 .. n - 1] to start them in (malloc'd), or NULL: index order. */
static int *longest_first(const char *const *cases, int n, int jobs)
{
  const int threads = jobs ? jobs : tb_runner_default_threads();
  if (threads < 2 || n < 2) return NULL;
  double *costs = malloc((size_t)n * sizeof *costs);
  for (int i = 0; costs && i < n; i++) costs[i] = suite_cost(cases[i]);
  int *order = tb_runner_longest_first(costs, n);
  free(costs);
  return order;
}

static void suite_progress(const tb_jobs_progress *p, void *user) { show_jobs(p, &((suite_state *)user)->display); }

/* --mpi: MPI started, this process's rank; or a message and false. */
static bool start_mpi(const char *command, int *rank)
{
  char m[256];
  int size;
  if (!tb_runner_mpi_start(rank, &size, m, sizeof m)) return true;
  fprintf(stderr, "tetherbench: %s: --mpi: %s\n", command, m);
  return false;
}

static int cmd_suite(int argc, char **argv)
{
  bool json = false, quiet = false, mpi = false;
  const char *junit = NULL;
  int jobs = 0, ncases = 0;
  const char **cases = malloc(((size_t)argc + (size_t)tb_case_builtin_count()) * sizeof *cases);
  if (!cases) return fprintf(stderr, "tetherbench: out of memory\n"), EXIT_BAD_INPUT;
  for (int i = 0; i < argc; i++) {
    if (!strcmp(argv[i], "--json")) json = true;
    else if (!strcmp(argv[i], "--quiet")) quiet = true;
    else if (!strcmp(argv[i], "--mpi")) mpi = true;
    else if (!strcmp(argv[i], "--jobs") && i + 1 < argc) {
      if (parse_jobs("suite", argv[++i], &jobs)) return free(cases), EXIT_BAD_INPUT;
    } else if (!strcmp(argv[i], "--junit")) {
      if (take_junit(argc, argv, &i, &junit)) return free(cases), EXIT_BAD_INPUT;
    } else if (argv[i][0] == '-' && argv[i][1]) {
      free(cases);
      return usage_error("suite: unexpected argument %s", argv[i]);
    } else {
      cases[ncases++] = argv[i];
    }
  }
  if (!ncases)
    for (int i = 0; i < tb_case_builtin_count(); i++) cases[ncases++] = tb_case_builtin_id(i);
  /* Under MPI the outputs are process 0's; the others run cases and send
   * their results to it. */
  int rank = 0;
  if (mpi && !start_mpi("suite", &rank)) return free(cases), EXIT_BAD_INPUT;
  if (rank) json = false, junit = NULL;
  bool bad_report;
  tb_junit *ju = junit_open(junit, "tetherbench suite", &bad_report);
  if (bad_report) return free(cases), EXIT_BAD_INPUT;
  suite_slot *slots = calloc((size_t)ncases, sizeof *slots);
  if (!slots) return free(cases), tb_junit_free(ju), fprintf(stderr, "tetherbench: out of memory\n"), EXIT_BAD_INPUT;
  for (int i = 0; i < ncases; i++) slots[i].arg = cases[i];
  tb_json j;
  if (json) {
    tb_json_begin(&j, stdout);
    tb_json_object(&j, NULL);
    tb_json_array(&j, "cases");
  } else if (!rank) {
    table_header();
  }
  fflush(stdout);
  suite_state x = {slots, json ? &j : NULL, ju, EXIT_PASS, 0, 0, {"suite", false}};
  int *order = longest_first(cases, ncases, mpi ? 2 : jobs);
  const tb_jobs pool = {.threads = jobs, .run = suite_job, .done = suite_done,
                        .progress = !quiet && isatty(STDERR_FILENO) ? suite_progress : NULL, .user = &x,
                        .start_order = order, .pack = suite_pack, .unpack = suite_unpack};
  const double w0 = monotonic_seconds();
  const clock_t c0 = clock();
  /* the settings of every case's runner: --help's default output limit (MB) */
  tb_runner *settings = tb_runner_create();
  int ps = settings ? tb_runner_set_output_limit(settings, 1024 * 1e6) : TB_RUNNER_ENOMEM;
  if (!ps) ps = mpi ? tb_runner_run_many_mpi(settings, ncases, &pool) : tb_runner_run_many(settings, ncases, &pool);
  clear_jobs(&x.display);
  if (ps) {
    fprintf(stderr, "tetherbench: suite: %s\n", settings ? tb_runner_error(settings) : "out of memory");
    x.worst = EXIT_BAD_INPUT;
  }
  tb_runner_free(settings);
  if (mpi) tb_runner_mpi_stop();
  if (rank) {
    /* a process that ran cases for process 0: its outputs are process 0's */
    free(order), free(slots), free(cases);
    tb_junit_free(ju);
    return ps ? EXIT_BAD_INPUT : EXIT_PASS;
  }
  if (json) {
    tb_json_close_array(&j);
    tb_json_bool(&j, "passed", x.worst == EXIT_PASS);
    tb_json_close_object(&j);
    tb_json_end(&j);
  } else {
    /* CPU: every thread's; the wall time shows what --jobs gained */
    printf("\nsuite: %d passed, %d failed (%.1f CPU s, %.1f s wall)\n", x.passed, x.failed,
           (double)(clock() - c0) / CLOCKS_PER_SEC, monotonic_seconds() - w0);
  }
  free(order);
  free(slots);
  free(cases);
  /* bad input (2) outranks a failed check (1) */
  return junit_close(ju, junit, x.worst);
}

/* ---- converge ---- */

static int parse_beads(const char *text, int *beads, int *count)
{
  *count = 0;
  const char *p = text;
  while (*p) {
    char *end;
    const long v = strtol(p, &end, 10);
    if (end == p || v < 1 || v > TB_CASE_MAX_BEADS || *count == TB_STUDY_MAX_RESOLUTIONS) return -1;
    if (*count && v <= beads[*count - 1]) return -1;
    beads[(*count)++] = (int)v;
    p = end;
    if (*p == ',') p++;
    else if (*p) return -1;
  }
  return *count >= 2 ? 0 : -1;
}

/* A study's verdict: closes its JSON document (j, its list open) or prints
 * the last line. */
static bool study_verdict(const tb_study *st, tb_json *j, const char *id)
{
  const bool ok = tb_study_passed(st);
  if (j) {
    tb_json_close_array(j);
    tb_json_bool(j, "passed", ok);
    tb_json_close_object(j);
    tb_json_end(j);
  } else {
    printf("converge %s: %s\n", id, ok ? "passed" : "FAILED");
  }
  return ok;
}

/* "1e-6,1e-8,1e-10": at least three, decreasing, each in (0, 1). */
static int parse_rtols(const char *text, double *rtol, int *count)
{
  *count = 0;
  const char *p = text;
  while (*p) {
    char *end;
    const double v = strtod(p, &end);
    if (end == p || !(v > 0 && v < 1) || *count == TB_STUDY_MAX_RESOLUTIONS) return -1;
    if (*count && !(v < rtol[*count - 1])) return -1;
    rtol[(*count)++] = v;
    p = end;
    if (*p == ',') p++;
    else if (*p) return -1;
  }
  return *count >= 3 ? 0 : -1;
}

/* "a,b,c" split in place into at most max names. */
static int parse_columns(char *text, const char **names, int max)
{
  int n = 0;
  for (char *p = text; p && *p;) {
    char *comma = strchr(p, ',');
    if (comma) *comma = '\0';
    if (!*p || n == max) return -1;
    names[n++] = p;
    p = comma ? comma + 1 : NULL;
  }
  return n;
}

/* A study of histories: each level is a job of tb_runner_run_many (or of
 * the MPI pool); tb_study_histories_resolution writes its own slot. */
typedef struct {
  tb_study *study;
  const tb_case *c;
  const double *levels;
  bool in_rtol, quiet;
  int count, case_beads;
  jobs_display display;
} history_state;

static int history_job(int index, tb_runner *r, void *user)
{
  history_state *x = user;
  return tb_study_histories_resolution(x->study, x->c, index, tb_runner_provide_record, r) != 0;
}

static void history_started(int index, void *user)
{
  history_state *x = user;
  if (x->quiet) return;
  clear_jobs(&x->display);
  const char *id = tb_case_get(x->c)->id;
  if (x->in_rtol) fprintf(stderr, "%s: rtol = %g (%d of %d) ...\n", id, x->levels[index], index + 1, x->count);
  else fprintf(stderr, "%s: N = %.0f (%d of %d) ...\n", id, x->levels[index], index + 1, x->count);
}

static void history_progress(const tb_jobs_progress *p, void *user) { show_jobs(p, &((history_state *)user)->display); }

static int history_pack(int index, void *user, void **bytes, size_t *size)
{
  return tb_study_resolution_save(((history_state *)user)->study, index, bytes, size);
}

static int history_unpack(int index, void *user, const void *bytes, size_t size)
{
  return tb_study_resolution_restore(((history_state *)user)->study, index, bytes, size);
}

/* The self-convergence study of histories: runs its levels on jobs threads
 * (or over MPI), prints it and returns the exit status; rank: this
 * process's under MPI (only process 0 prints). */
static int converge_histories(const run_args *a, tb_case *c, tb_study_axis axis, const double *levels, int nres,
                              const char *const *columns, int ncolumns, double want_order, double order_tol,
                              tb_junit *ju, int jobs, bool mpi, int rank)
{
  const tb_case_spec *s = tb_case_get(c);
  progress_state ps = {s->id, false, 0};
  tb_runner *r = make_runner(a, &ps); /* the settings of every level's runner */
  tb_study *st = tb_study_create();
  if (!r || !st) {
    errorf("tetherbench: out of memory\n");
    junit_case_error(ju, EXIT_BAD_INPUT);
    if (ju) tb_junit_end_suite(ju, 0);
    tb_runner_free(r);
    tb_study_free(st);
    return EXIT_BAD_INPUT;
  }
  history_state x = {st, c, levels, axis == TB_STUDY_IN_RTOL, a->quiet, nres, -1, {s->id, false}};
  /* On several threads the finest level, the longest run, first; whatever
   * the order, the study's results and messages are the same. */
  int order[TB_STUDY_MAX_RESOLUTIONS];
  for (int q = 0; q < nres; q++) order[q] = nres - 1 - q;
  const int threads = jobs ? jobs : tb_runner_default_threads();
  const tb_jobs pool = {.threads = jobs, .run = history_job, .started = history_started,
                        .progress = !a->quiet && isatty(STDERR_FILENO) ? history_progress : NULL, .user = &x,
                        .start_order = threads > 1 || mpi ? order : NULL, .pack = history_pack,
                        .unpack = history_unpack};
  const double w0 = monotonic_seconds();
  int rs = tb_study_histories_begin(st, c, axis, levels, nres, columns, ncolumns);
  if (!rs && axis == TB_STUDY_IN_RTOL && !strcmp(s->run.integrator, "auto")) {
    /* one method at every rtol: auto's own choice changes at rtol 1e-10 */
    char picked[16] = "";
    if (tb_runner_fix_integrator(r, c, picked, sizeof picked)) {
      errorf("tetherbench: converge: %s\n", tb_runner_error(r));
      rs = TB_VERIFY_EINVAL;
    } else if (!a->quiet && !rank) {
      fprintf(stderr, "%s: auto picks %s at the case's rtol %g, and every rtol of the study runs %s\n", s->id, picked,
              s->run.rtol, picked);
    }
  }
  bool pool_failed = false;
  if (!rs && (mpi ? tb_runner_run_many_mpi(r, nres, &pool) : tb_runner_run_many(r, nres, &pool))) {
    clear_jobs(&x.display);
    errorf("tetherbench: converge: %s\n", tb_runner_error(r));
    pool_failed = true;
  }
  clear_jobs(&x.display);
  end_progress(&ps);
  tb_runner_free(r);
  if (rank) {
    /* a process that ran levels for process 0: the study is process 0's */
    tb_study_free(st);
    return EXIT_PASS;
  }
  /* the report's time: the study's wall seconds (its runs are on several threads) */
  const double seconds = monotonic_seconds() - w0;
  if (!rs && !pool_failed) rs = tb_study_histories_end(st, want_order, order_tol);
  if (rs || pool_failed) {
    if (rs) errorf("%s\n", tb_study_error(st));
    junit_case_error(ju, EXIT_BAD_INPUT);
    if (ju) tb_junit_end_suite(ju, seconds);
    tb_study_free(st);
    return EXIT_BAD_INPUT;
  }
  if (ju) {
    tb_junit_add_study(ju, st, want_order, order_tol);
    tb_junit_end_suite(ju, seconds);
  }
  const char *axis_name = axis == TB_STUDY_IN_BEADS ? "beads" : "rtol";
  tb_json j;
  if (a->json) {
    tb_json_begin(&j, stdout);
    tb_json_object(&j, NULL);
    tb_json_string(&j, "case", s->id);
    tb_json_string(&j, "study", axis == TB_STUDY_IN_BEADS ? "self-convergence in beads" : "self-convergence in rtol");
    tb_json_array(&j, axis_name);
    for (int q = 0; q < nres; q++) tb_json_number(&j, NULL, levels[q]);
    tb_json_close_array(&j);
    tb_json_array(&j, "columns");
  }
  for (int h = 0; h < tb_study_history_count(st); h++) {
    const tb_study_history *sh = tb_study_history_at(st, h);
    const bool expect = !isnan(want_order);
    if (a->json) {
      tb_json_object(&j, NULL);
      tb_json_string(&j, "column", sh->column);
      tb_json_array(&j, "differences");
      for (int q = 0; q + 1 < nres; q++) tb_json_number(&j, NULL, sh->difference[q]);
      tb_json_close_array(&j);
      tb_json_number(&j, "scale", sh->scale);
      if (sh->fitted) {
        tb_json_number(&j, "order", sh->fit.order);
        tb_json_number(&j, "order_stderr", sh->fit.order_stderr);
        tb_json_number(&j, "error_estimate", sh->fit.extrap_error);
        tb_json_number(&j, "error_low", sh->error_low);
        tb_json_number(&j, "error_high", sh->error_high);
      } else {
        tb_json_string(&j, "fit_error", sh->fit.message);
      }
      tb_json_bool(&j, "passed", sh->order_ok);
      tb_json_close_object(&j);
      continue;
    }
    printf("%s: %s, self-convergence in %s (max |x| %.6g)\n", s->id, sh->column, axis_name, sh->scale);
    printf("  %10s %24s\n", axis_name, "max |x - x previous|");
    for (int q = 0; q < nres; q++) {
      if (q) printf("  %10g %24.6e\n", levels[q], sh->difference[q - 1]);
      else printf("  %10g %24s\n", levels[q], "");
    }
    const char *verdict = !expect ? "" : sh->order_ok ? " (as expected)" : " (NOT as expected)";
    if (!sh->fitted) printf("  no order fit: %s%s\n", sh->fit.message, verdict);
    else if (isinf(sh->fit.order)) printf("  converged beyond measurement: every difference is zero\n");
    else if (isnan(sh->fit.order_stderr))
      printf("  observed order %.3f (two differences)%s; the finest run's error (Richardson): %.3e\n", sh->fit.order,
             verdict, sh->fit.extrap_error);
    else
      printf("  observed order %.3f +- %.3f%s; the finest run's error (Richardson): %.3e (%.3e .. %.3e)\n",
             sh->fit.order, sh->fit.order_stderr, verdict, sh->fit.extrap_error, sh->error_low, sh->error_high);
  }
  const bool ok = study_verdict(st, a->json ? &j : NULL, s->id);
  tb_study_free(st);
  return ok ? EXIT_PASS : EXIT_CHECK_FAILED;
}

/* converge: each bead count is a job of tb_runner_run_many
 * (tb_study_resolution writes its own slot of the study). */
typedef struct {
  tb_study *study;
  const tb_case *c;
  const int *beads;
  int count;
  bool quiet;
  jobs_display display;
} converge_state;

static int converge_job(int index, tb_runner *r, void *user)
{
  converge_state *x = user;
  return tb_study_resolution(x->study, x->c, index, tb_runner_provide_record, tb_runner_provide_modes, r) != 0;
}

/* Over MPI: a bead count's results travel as the study's own bytes. */
static int converge_pack(int index, void *user, void **bytes, size_t *size)
{
  return tb_study_resolution_save(((converge_state *)user)->study, index, bytes, size);
}

static int converge_unpack(int index, void *user, const void *bytes, size_t size)
{
  return tb_study_resolution_restore(((converge_state *)user)->study, index, bytes, size);
}

static void converge_progress(const tb_jobs_progress *p, void *user)
{
  show_jobs(p, &((converge_state *)user)->display);
}

static void converge_started(int index, void *user)
{
  converge_state *x = user;
  if (x->quiet) return;
  clear_jobs(&x->display);
  fprintf(stderr, "%s: N = %d (%d of %d) ...\n", tb_case_get(x->c)->id, x->beads[index], index + 1, x->count);
}

static int converge_on(run_args *ap, const int *beads, int nres, const double *rtols, int nrtol,
                       const char *const *columns, int ncolumns, double want_order, double order_tol,
                       const char *junit, int jobs, bool mpi, int rank);

static int cmd_converge(int argc, char **argv)
{
  int beads[TB_STUDY_MAX_RESOLUTIONS], nres = 0, nrtol = 0, ncolumns = 0;
  double rtols[TB_STUDY_MAX_RESOLUTIONS];
  const char *columns[TB_CASE_MAX_CHECKS];
  char column_text[1024];
  const char *junit = NULL;
  double want_order = NAN, order_tol = 0.25;
  int k = 0, jobs = 0;
  bool mpi = false;
  for (int i = 0; i < argc; i++) {
    if (!strcmp(argv[i], "--mpi")) {
      mpi = true;
    } else if (!strcmp(argv[i], "--jobs") && i + 1 < argc) {
      if (parse_jobs("converge", argv[++i], &jobs)) return EXIT_BAD_INPUT;
    } else if (!strcmp(argv[i], "--beads") && i + 1 < argc) {
      if (nres) return usage_error("converge: %s: given twice", "--beads");
      if (parse_beads(argv[++i], beads, &nres))
        return usage_error("converge: --beads: '%s' is not an increasing list such as 4,8,16,32", argv[i]);
    } else if (!strcmp(argv[i], "--rtols") && i + 1 < argc) {
      if (nrtol) return usage_error("converge: %s: given twice", "--rtols");
      if (parse_rtols(argv[++i], rtols, &nrtol))
        return usage_error("converge: --rtols: '%s' is not a decreasing list of three or more such as 1e-6,1e-8,1e-10",
                           argv[i]);
    } else if (!strcmp(argv[i], "--columns") && i + 1 < argc) {
      if (ncolumns) return usage_error("converge: %s: given twice", "--columns");
      snprintf(column_text, sizeof column_text, "%s", argv[++i]);
      ncolumns = strlen(argv[i]) < sizeof column_text ? parse_columns(column_text, columns, TB_CASE_MAX_CHECKS) : -1;
      if (ncolumns <= 0)
        return usage_error("converge: --columns: '%s' is not a list of 1 to 16 column names such as line.theta,line.phi",
                           argv[i]);
    } else if (!strcmp(argv[i], "--expect-order") && i + 1 < argc) {
      char *end;
      if (!isnan(want_order)) return usage_error("converge: %s: given twice", "--expect-order");
      want_order = strtod(argv[++i], &end);
      if (*end == ':') order_tol = strtod(end + 1, &end);
      if (*end || !(want_order > 0) || !(order_tol > 0))
        return usage_error("converge: --expect-order: '%s' is not P or P:TOL", argv[i]);
    } else if (!strcmp(argv[i], "--junit")) {
      if (take_junit(argc, argv, &i, &junit)) return EXIT_BAD_INPUT;
    } else {
      argv[k++] = argv[i];
    }
  }
  run_args a;
  if (parse_run_args(k, argv, &a, false, false)) return EXIT_BAD_INPUT;
  if (nres && nrtol) return usage_error("%s", "converge: give --beads or --rtols, not both");
  if (nrtol && !isnan(a.rtol)) return usage_error("%s", "converge: --rtol and --rtols: give one");
  if (nres < 2 && !nrtol)
    return usage_error("%s", "converge: give --beads N1,N2,... (at least two, increasing) or --rtols R1,R2,R3,...");
  /* Under MPI the outputs are process 0's; the others run bead counts. */
  int rank = 0;
  if (mpi && !start_mpi("converge", &rank)) return EXIT_BAD_INPUT;
  if (rank) junit = NULL, a.json = false;
  const int rc = converge_on(&a, beads, nres, rtols, nrtol, columns, ncolumns, want_order, order_tol, junit, jobs,
                             mpi, rank);
  if (mpi) tb_runner_mpi_stop();
  return rc;
}

/* converge once the arguments are read; rank: this process's under MPI. */
static int converge_on(run_args *ap, const int *beads, int nres, const double *rtols, int nrtol,
                       const char *const *columns, int ncolumns, double want_order, double order_tol,
                       const char *junit, int jobs, bool mpi, int rank)
{
  run_args a = *ap;
  bool bad_report;
  tb_junit *ju = junit_open(junit, "tetherbench converge", &bad_report);
  if (bad_report) return EXIT_BAD_INPUT;
  tb_case *c = load_case(a.case_arg, &a);
  if (ju) {
    char list[32 * TB_STUDY_MAX_RESOLUTIONS] = "";
    for (int q = 0, o = 0; q < nres; q++) o += snprintf(list + o, sizeof list - (size_t)o, "%s%d", q ? "," : "", beads[q]);
    for (int q = 0, o = 0; q < nrtol; q++) o += snprintf(list + o, sizeof list - (size_t)o, "%s%g", q ? "," : "", rtols[q]);
    tb_junit_begin_suite(ju, c ? tb_case_get(c)->id : a.case_arg);
    tb_junit_property(ju, nrtol ? "rtol" : "beads", list);
  }
  if (!c) {
    junit_case_error(ju, EXIT_BAD_INPUT);
    if (ju) tb_junit_end_suite(ju, 0);
    return junit_close(ju, junit, EXIT_BAD_INPUT);
  }
  const tb_case_spec *s = tb_case_get(c);
  bool has_frequency = false;
  for (int q = 0; q < s->nchecks; q++) has_frequency |= s->checks[q].measure == TB_MEASURE_FREQUENCY;
  if (nrtol || ncolumns || !has_frequency) {
    double levels[TB_STUDY_MAX_RESOLUTIONS];
    for (int q = 0; q < nres; q++) levels[q] = beads[q];
    const int rc = nrtol ? converge_histories(&a, c, TB_STUDY_IN_RTOL, rtols, nrtol, columns, ncolumns, want_order,
                                              order_tol, ju, jobs, mpi, rank)
                         : converge_histories(&a, c, TB_STUDY_IN_BEADS, levels, nres, columns, ncolumns, want_order,
                                              order_tol, ju, jobs, mpi, rank);
    tb_case_free(c);
    return junit_close(ju, junit, rc);
  }
  progress_state ps = {s->id, false, 0};
  tb_runner *r = make_runner(&a, &ps); /* the settings of every bead count's runner */
  tb_study *st = tb_study_create();
  if (!r || !st) {
    errorf("tetherbench: out of memory\n");
    junit_case_error(ju, EXIT_BAD_INPUT);
    if (ju) tb_junit_end_suite(ju, 0);
    tb_runner_free(r);
    tb_study_free(st);
    tb_case_free(c);
    return junit_close(ju, junit, EXIT_BAD_INPUT);
  }
  converge_state x = {st, c, beads, nres, a.quiet, {s->id, false}};
  /* On several threads the largest bead count, the longest run, first;
   * whatever the order, the study's results and messages are the same. */
  int order[TB_STUDY_MAX_RESOLUTIONS];
  for (int q = 0; q < nres; q++) order[q] = nres - 1 - q;
  const int threads = jobs ? jobs : tb_runner_default_threads();
  const tb_jobs pool = {.threads = jobs, .run = converge_job, .started = converge_started,
                        .progress = !a.quiet && isatty(STDERR_FILENO) ? converge_progress : NULL, .user = &x,
                        .start_order = threads > 1 || mpi ? order : NULL, .pack = converge_pack,
                        .unpack = converge_unpack};
  const double w0 = monotonic_seconds();
  int rs = tb_study_begin(st, c, beads, nres);
  if (!rs && (mpi ? tb_runner_run_many_mpi(r, nres, &pool) : tb_runner_run_many(r, nres, &pool))) {
    clear_jobs(&x.display);
    errorf("tetherbench: converge: %s\n", tb_runner_error(r));
    junit_case_error(ju, EXIT_BAD_INPUT);
    if (ju) tb_junit_end_suite(ju, 0);
    tb_runner_free(r);
    tb_study_free(st);
    tb_case_free(c);
    return junit_close(ju, junit, EXIT_BAD_INPUT);
  }
  clear_jobs(&x.display);
  if (rank) {
    /* a process that ran bead counts for process 0: the study is process 0's */
    tb_runner_free(r);
    tb_study_free(st);
    tb_case_free(c);
    tb_junit_free(ju);
    return EXIT_PASS;
  }
  /* the report's time: the study's wall seconds (its runs are on several threads) */
  const double seconds = monotonic_seconds() - w0;
  if (!rs) rs = tb_study_end(st, want_order, order_tol);
  if (rs) {
    errorf("%s\n", tb_study_error(st));
    junit_case_error(ju, EXIT_BAD_INPUT);
    if (ju) tb_junit_end_suite(ju, seconds);
    tb_runner_free(r);
    tb_study_free(st);
    tb_case_free(c);
    return junit_close(ju, junit, EXIT_BAD_INPUT);
  }
  if (ju) {
    tb_junit_add_study(ju, st, want_order, order_tol);
    tb_junit_end_suite(ju, seconds);
  }
  tb_json j;
  if (a.json) {
    tb_json_begin(&j, stdout);
    tb_json_object(&j, NULL);
    tb_json_string(&j, "case", s->id);
    tb_json_array(&j, "beads");
    for (int q = 0; q < nres; q++) tb_json_number(&j, NULL, beads[q]);
    tb_json_close_array(&j);
    tb_json_array(&j, "modes");
  }
  for (int m = 0; m < tb_study_mode_count(st); m++) {
    const tb_study_mode *sm = tb_study_mode_at(st, m);
    const bool expect = !isnan(want_order) && !sm->every_n;
    if (a.json) {
      tb_json_object(&j, NULL);
      tb_json_string(&j, "name", sm->name);
      tb_json_string(&j, "expected_from", sm->expected_from);
      tb_json_array(&j, "per_beads");
      for (int q = 0; q < nres; q++) {
        tb_json_object(&j, NULL);
        tb_json_number(&j, "beads", sm->beads[q]);
        tb_json_number(&j, "measured", sm->measured[q]);
        tb_json_number(&j, "expected", sm->expected[q]);
        tb_json_number(&j, "error", fabs(sm->measured[q] - sm->expected[q]) / fabs(sm->expected[q]));
        tb_json_bool(&j, "passed", sm->passed[q]);
        tb_json_close_object(&j);
      }
      tb_json_close_array(&j);
      if (sm->fitted) {
        tb_json_number(&j, "order", sm->fit.order);
        tb_json_number(&j, "order_stderr", sm->fit.order_stderr);
        tb_json_number(&j, "extrapolated", sm->fit.extrapolated);
        tb_json_number(&j, "extrapolation_error", sm->fit.extrap_error);
      }
      tb_json_bool(&j, "passed", sm->order_ok);
      tb_json_close_object(&j);
      continue;
    }
    printf("%s: %s (expected: %s)\n", s->id, sm->name, sm->expected_from);
    printf("  %6s %24s %24s %10s %s\n", "beads", "measured [rad/s]", "expected [rad/s]", "rel.err", "check");
    for (int q = 0; q < nres; q++)
      printf("  %6d %24.16g %24.16g %10.3e %s\n", sm->beads[q], sm->measured[q], sm->expected[q],
             fabs(sm->measured[q] - sm->expected[q]) / fabs(sm->expected[q]), sm->passed[q] ? "pass" : "fail");
    const char *verdict = !expect ? "" : sm->order_ok ? " (as expected)" : " (NOT as expected)";
    if (sm->fitted && isnan(sm->fit.order_stderr))
      printf("  observed order %.3f (two points)%s; Richardson: %.16g +- %.2e\n", sm->fit.order, verdict,
             sm->fit.extrapolated, sm->fit.extrap_error);
    else if (sm->fitted)
      printf("  observed order %.3f +- %.3f%s; Richardson: %.16g +- %.2e\n", sm->fit.order, sm->fit.order_stderr,
             verdict, sm->fit.extrapolated, sm->fit.extrap_error);
    else
      printf("  no order fit: %s\n", sm->fit.message);
  }
  const bool ok = study_verdict(st, a.json ? &j : NULL, s->id);
  tb_runner_free(r);
  tb_study_free(st);
  tb_case_free(c);
  return junit_close(ju, junit, ok ? EXIT_PASS : EXIT_CHECK_FAILED);
}

/* ---- sweep ---- */

typedef struct {
  const tb_sweep *sweep;
  jobs_display display;
} sweep_state;

static void sweep_progress(const tb_jobs_progress *p, void *user) { show_jobs(p, &((sweep_state *)user)->display); }

/* A failed run's message, in run order. */
static void sweep_run_done(int index, const char *message, void *user)
{
  sweep_state *x = user;
  if (!message) return;
  clear_jobs(&x->display);
  char key[4096] = "", buf[8192];
  size_t o = 0;
  for (int p = 0; p < tb_sweep_parameter_count(x->sweep) && o < sizeof key; p++)
    o += (size_t)snprintf(key + o, sizeof key - o, "%s%s=%s", p ? " " : "", tb_sweep_parameter_name(x->sweep, p),
                          tb_sweep_value(x->sweep, index, p));
  fprintf(stderr, "tetherbench: sweep: run %d (%s) failed: %s\n", index, key, printable(message, buf, sizeof buf));
}

static int cmd_sweep(int argc, char **argv)
{
  const char *spec = NULL, *output = NULL;
  bool resume = false, quiet = false, mpi = false;
  int jobs = 0;
  for (int i = 0; i < argc; i++) {
    if (!strcmp(argv[i], "--resume")) resume = true;
    else if (!strcmp(argv[i], "--quiet")) quiet = true;
    else if (!strcmp(argv[i], "--mpi")) mpi = true;
    else if (!strcmp(argv[i], "--jobs") && i + 1 < argc) {
      if (parse_jobs("sweep", argv[++i], &jobs)) return EXIT_BAD_INPUT;
    } else if (!strcmp(argv[i], "-o") && i + 1 < argc) {
      if (output) return usage_error("sweep: -o: given %s", "twice");
      output = argv[++i];
      if (!*output) return usage_error("sweep: -o: the prefix is empty%s", "");
    } else if (argv[i][0] == '-' && argv[i][1]) {
      return usage_error("sweep: unknown option or missing value: %s", argv[i]);
    } else if (!spec) {
      spec = argv[i];
    } else {
      return usage_error("sweep: unexpected argument %s", argv[i]);
    }
  }
  if (!spec) return usage_error("sweep: give a SPEC.yaml%s", " (docs/sweeps.md)");
  tb_sweep *sw = tb_sweep_create();
  tb_runner *settings = tb_runner_create();
  if (!sw || !settings) {
    fprintf(stderr, "tetherbench: out of memory\n");
    tb_runner_free(settings);
    tb_sweep_free(sw);
    return EXIT_BAD_INPUT;
  }
  int status = EXIT_BAD_INPUT;
  const bool loaded = !tb_sweep_load(sw, spec);
  if (!loaded) fprintf(stderr, "%s\n", tb_sweep_error(sw));
  if (loaded || mpi) {
    sweep_state x = {sw, {"sweep", false}};
    const tb_sweep_options o = {.threads = jobs, .output = output, .resume = resume,
                                .progress = !quiet && isatty(STDERR_FILENO) ? sweep_progress : NULL,
                                .run_done = sweep_run_done, .user = &x};
    tb_runner_set_output_limit(settings, 1024 * 1e6);
    const double w0 = monotonic_seconds();
    const clock_t c0 = clock();
    int rank = 0;
    const int rs = mpi ? tb_sweep_execute_mpi(sw, loaded, settings, &o, &rank) : tb_sweep_execute(sw, settings, &o);
    clear_jobs(&x.display);
    if (rs) {
      /* a spec one process could not read: that process said why */
      if (loaded) fprintf(stderr, "tetherbench: sweep: %s\n", tb_sweep_error(sw));
    } else if (rank == 0) {
      const int n = tb_sweep_count(sw), failed = tb_sweep_failed(sw), resumed = tb_sweep_resumed(sw);
      printf("sweep %s: %d runs", tb_sweep_name(sw), n);
      if (resumed) printf(" (%d from the journal)", resumed);
      /* under MPI: rank 0's own CPU (it runs nothing), the runs' is in the outputs */
      printf(", %d failed: %s, %s (%.1f CPU s, %.1f s wall)\n", failed, tb_sweep_csv_path(sw), tb_sweep_json_path(sw),
             (double)(clock() - c0) / CLOCKS_PER_SEC, monotonic_seconds() - w0);
      status = failed ? EXIT_CHECK_FAILED : EXIT_PASS;
    } else {
      status = EXIT_PASS;
    }
    if (mpi) tb_runner_mpi_stop();
  }
  tb_runner_free(settings);
  tb_sweep_free(sw);
  return status;
}

static int dispatch(int argc, char **argv);

/* report [CASE ...] -o FILE.html [--simulator DIR ...] [--results DIR [--reuse]] [--jobs N] [--no-studies]:
 * tb_report_make (runner/report.c) does the work; this prints its notes
 * and a line per simulator. */
static int cmd_report(int argc, char **argv)
{
  const char *out = NULL, *results = NULL;
  int jobs = 0, ncases = 0, nsets = 0, no_studies = 0, reuse = 0;
  const char **cases = malloc(((size_t)argc + 1) * sizeof *cases);
  const char **sets = malloc(((size_t)argc + 1) * sizeof *sets);
  int status = EXIT_BAD_INPUT;
  if (!cases || !sets) {
    fprintf(stderr, "tetherbench: out of memory\n");
    goto done;
  }
  for (int i = 0; i < argc; i++) {
    if (!strcmp(argv[i], "-o") && i + 1 < argc) out = argv[++i];
    else if (!strcmp(argv[i], "--simulator") && i + 1 < argc) sets[nsets++] = argv[++i];
    else if (!strcmp(argv[i], "--results") && i + 1 < argc) results = argv[++i];
    else if (!strcmp(argv[i], "--no-studies")) no_studies = 1;
    else if (!strcmp(argv[i], "--reuse")) reuse = 1;
    else if (!strcmp(argv[i], "--jobs") && i + 1 < argc) {
      if (parse_jobs("report", argv[++i], &jobs)) goto done;
    } else if (argv[i][0] == '-' && argv[i][1]) {
      status = usage_error("report: unexpected argument %s", argv[i]);
      goto done;
    } else {
      cases[ncases++] = argv[i];
    }
  }
  if (!out) {
    status = usage_error("%s", "report: give -o REPORT.html");
    goto done;
  }
  if (reuse && !results) {
    status = usage_error("%s", "report: --reuse: give the --results DIR of an earlier report");
    goto done;
  }
  tb_report *r = tb_report_create();
  if (!r) {
    fprintf(stderr, "tetherbench: out of memory\n");
    goto done;
  }
  const tb_report_options o = {.cases = cases, .ncases = ncases, .result_sets = sets, .nresult_sets = nsets,
                               .results_dir = results, .jobs = jobs, .no_studies = no_studies, .reuse = reuse};
  const int rs = tb_report_make(r, &o, out);
  fputs(tb_report_notes(r), stderr);
  if (rs) {
    char safe[4096];
    fprintf(stderr, "tetherbench: report: %s\n", printable(tb_report_error(r), safe, sizeof safe));
    status = rs == TB_RUNNER_ENOMEM || rs == TB_RUNNER_ECASE || rs == TB_RUNNER_EIO || rs == TB_RUNNER_EINVAL
               ? EXIT_BAD_INPUT
               : runner_exit(rs);
  } else {
    for (int s = 0; s < tb_report_simulator_count(r); s++) {
      int p, f, e, n;
      tb_report_simulator_counts(r, s, &p, &f, &e, &n);
      printf("%s: %d passed, %d failed, %d could not be checked, %d not run\n", tb_report_simulator_name(r, s), p, f,
             e, n);
    }
    printf("wrote %s, %s, %s\n", tb_report_path(r, 0), tb_report_path(r, 1), tb_report_path(r, 2));
    status = tb_report_worst(r) ? EXIT_CHECK_FAILED : EXIT_PASS;
  }
  tb_report_free(r);
done:
  free(cases);
  free(sets);
  return status;
}

/* Whatever the command printed must have reached standard output: a full
 * disk or a closed pipe's EIO is bad (lost) output, never a silent 0. */
int main(int argc, char **argv)
{
  int status = dispatch(argc, argv);
  errno = 0;
  if (fflush(stdout) != 0 || ferror(stdout)) {
    int reason = errno;
    /* A write that failed while printing (output longer than stdio's
     * buffer) left the error flag but not its errno: one more byte on the
     * already broken output tells why (a full disk, a closed pipe). */
    if (!reason) {
      clearerr(stdout);
      errno = 0;
      if (fputc('\n', stdout) == EOF || fflush(stdout) != 0) reason = errno;
    }
    /* a CSV already reported its own write error ('-o -') */
    if (status != EXIT_BAD_INPUT)
      fprintf(stderr, "tetherbench: cannot write to standard output: %s\n", strerror(reason ? reason : EIO));
    status = EXIT_BAD_INPUT;
  }
  return status;
}

static int dispatch(int argc, char **argv)
{
  if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help")) {
    fputs(usage, argc < 2 ? stderr : stdout);
    return argc < 2 ? EXIT_BAD_INPUT : EXIT_PASS;
  }
  if (!strcmp(argv[1], "--version")) {
    printf("tetherbench %s\n", tb_version());
    return EXIT_PASS;
  }
  const char *cmd = argv[1];
  argc -= 2;
  argv += 2;
  /* 'tetherbench COMMAND --help': the one usage text (it covers every command) */
  for (int i = 0; i < argc; i++)
    if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
      fputs(usage, stdout);
      return EXIT_PASS;
    }
  if (!strcmp(cmd, "list")) return cmd_list(argc, argv);
  if (!strcmp(cmd, "show")) return cmd_show(argc, argv);
  if (!strcmp(cmd, "database")) return cmd_database(argc, argv);
  if (!strcmp(cmd, "analytic")) {
    bool json = false;
    int k = 0;
    for (int i = 0; i < argc; i++) {
      if (!strcmp(argv[i], "--json")) json = true;
      else argv[k++] = argv[i];
    }
    if (k > 0 && !strcmp(argv[0], "bead-model-modes")) return cmd_bead_modes(k - 1, argv + 1, json);
    return cmd_analytic(k, argv, json);
  }
  if (!strcmp(cmd, "run")) return cmd_run(argc, argv);
  if (!strcmp(cmd, "spectrum")) return cmd_spectrum(argc, argv);
  if (!strcmp(cmd, "check")) return cmd_check(argc, argv);
  if (!strcmp(cmd, "reference")) return cmd_reference(argc, argv);
  if (!strcmp(cmd, "validate")) return cmd_validate(argc, argv);
  if (!strcmp(cmd, "suite")) return cmd_suite(argc, argv);
  if (!strcmp(cmd, "converge")) return cmd_converge(argc, argv);
  if (!strcmp(cmd, "report")) return cmd_report(argc, argv);
  if (!strcmp(cmd, "sweep")) return cmd_sweep(argc, argv);
  return usage_error("unknown command '%s'", cmd);
}
