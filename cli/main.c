/* tetherbench: the command line. Thin: parsing, printing, exit codes. */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "analytic_cmd.h"
#include "case.h"
#include "checks.h"
#include "json.h"
#include "tb_compare.h"
#include "tb_simulator.h"

#ifndef TB_VERSION
#define TB_VERSION "unknown"
#endif

enum { EXIT_PASS = 0, EXIT_CHECK_FAILED = 1, EXIT_BAD_INPUT = 2 };

static const char usage[] =
  "usage: tetherbench COMMAND [ARGS]\n"
  "\n"
  "Analytic benchmark solutions for space-tether simulators, and checks of\n"
  "simulations against them.\n"
  "\n"
  "commands:\n"
  "  list [--json]                          built-in cases and analytic solutions\n"
  "  analytic NAME [key=value ...] [--json] evaluate a closed-form solution\n"
  "  analytic bead-model-modes case=CASE [beads=N] [modes=K] [--json]\n"
  "                                         exact modes of the linearised bead model\n"
  "  run CASE [options] [-o FILE.csv]       simulate CASE, write the uniform CSV\n"
  "  spectrum FILE.csv --column COL [--peaks K] [--json]\n"
  "                                         spectral lines of a column\n"
  "  check CASE [options] [--json]          simulate CASE and compare with its analytic solution\n"
  "  validate CASE FILE.csv [--json]        run CASE's checks on another simulator's output\n"
  "  suite [--json]                         run every built-in check, print a table\n"
  "  converge CASE --beads N1,N2,... [--expect-order P[:TOL]] [run options] [--json]\n"
  "                                         bead-count convergence of CASE's frequency checks\n"
  "\n"
  "CASE is a built-in case id (see 'list') or the path of a YAML case file.\n"
  "run/check options (override the case's run: section):\n"
  "  --integrator bdf|adams|erk   --rtol X   --t-end SECONDS   --dt-out SECONDS\n"
  "\n"
  "exit status: 0 passed, 1 a check failed, 2 bad usage or bad input.\n"
  "Documentation: docs/ (user guide: docs/user-guide.md; formats: docs/output-format.md).\n";

static int usage_error(const char *fmt, const char *arg)
{
  fputs("tetherbench: ", stderr);
  fprintf(stderr, fmt, arg);
  fputs("\n(see 'tetherbench --help')\n", stderr);
  return EXIT_BAD_INPUT;
}

/* ---- option parsing shared by run / check ---- */

typedef struct {
  const char *case_arg;
  const char *output;
  const char *integrator;
  double rtol, t_end, dt_out;
  bool json;
} run_args;

static int parse_double(const char *opt, const char *text, double *v)
{
  char *end;
  *v = strtod(text, &end);
  if (!*text || *end || !(*v > 0) || isinf(*v)) {
    fprintf(stderr, "tetherbench: %s: '%s' is not a positive number\n", opt, text);
    return -1;
  }
  return 0;
}

static int parse_run_args(int argc, char **argv, run_args *a, bool allow_output)
{
  *a = (run_args){.rtol = NAN, .t_end = NAN, .dt_out = NAN};
  for (int i = 0; i < argc; i++) {
    const char *o = argv[i];
    const bool has_value = i + 1 < argc;
    if (!strcmp(o, "--json")) a->json = true;
    else if (!strcmp(o, "--integrator") && has_value) a->integrator = argv[++i];
    else if (!strcmp(o, "--rtol") && has_value) {
      if (parse_double(o, argv[++i], &a->rtol)) return -1;
    } else if (!strcmp(o, "--t-end") && has_value) {
      if (parse_double(o, argv[++i], &a->t_end)) return -1;
    } else if (!strcmp(o, "--dt-out") && has_value) {
      if (parse_double(o, argv[++i], &a->dt_out)) return -1;
    } else if (allow_output && !strcmp(o, "-o") && has_value) a->output = argv[++i];
    else if (o[0] == '-') {
      fprintf(stderr, "tetherbench: unknown option or missing value: %s\n", o);
      return -1;
    } else if (!a->case_arg) a->case_arg = o;
    else {
      fprintf(stderr, "tetherbench: unexpected argument: %s\n", o);
      return -1;
    }
  }
  if (!a->case_arg) {
    fprintf(stderr, "tetherbench: give a CASE (built-in id or YAML file; see 'tetherbench list')\n");
    return -1;
  }
  if (a->integrator && tb_integrator_parse(a->integrator) < 0) {
    fprintf(stderr, "tetherbench: --integrator: '%s' is not one of bdf, adams, erk\n", a->integrator);
    return -1;
  }
  return 0;
}

static void apply_overrides(tb_case *c, const run_args *a)
{
  if (a->integrator) c->run.integrator = (tb_integrator)tb_integrator_parse(a->integrator);
  if (!isnan(a->rtol)) c->run.rtol = a->rtol;
  if (!isnan(a->t_end)) c->run.t_end = a->t_end;
  if (!isnan(a->dt_out)) c->run.dt_out = a->dt_out;
}

/* Progress on a terminal only, so that logs and pipes stay clean. */
static int progress(double t, double t_end, void *user)
{
  const char *id = user;
  fprintf(stderr, "\r%s: %5.1f%% (t = %.0f of %.0f s)", id, 100.0 * t / t_end, t, t_end);
  if (t >= t_end) fputs("\r\033[K", stderr);
  return 0;
}

/* Simulates c into csv_path. Returns an exit status. */
static int simulate(tb_case *c, const char *csv_path, tb_run_stats *stats)
{
  char err[768];
  tb_system *sys = tb_case_build(c, err, sizeof err);
  if (!sys) {
    fprintf(stderr, "%s\n", err);
    return EXIT_BAD_INPUT;
  }
  bool tty = isatty(STDERR_FILENO);
  int s = tb_system_run(sys, &c->run, csv_path, tty ? progress : NULL, c->id, stats);
  if (s != TB_SIM_OK) fprintf(stderr, "%s: %s\n", c->source, tb_system_error(sys));
  tb_system_free(sys);
  /* Bad parameters and unwritable output are the user's to fix (2); a run
   * that fails to integrate is a failed check (1). */
  return s == TB_SIM_OK ? EXIT_PASS : (s == TB_SIM_EINVAL || s == TB_SIM_EIO ? EXIT_BAD_INPUT : EXIT_CHECK_FAILED);
}

/* ---- commands ---- */

static int cmd_list(int argc, char **argv)
{
  bool json = argc > 0 && !strcmp(argv[0], "--json");
  if (argc > (json ? 1 : 0)) return usage_error("list: unexpected argument %s", argv[json ? 1 : 0]);
  if (json) {
    tb_json j;
    tb_json_begin(&j, stdout);
    tb_json_object(&j, NULL);
    tb_json_array(&j, "cases");
    for (int i = 0; i < tb_builtin_case_count; i++) {
      tb_case c;
      char err[512];
      tb_json_object(&j, NULL);
      tb_json_string(&j, "id", tb_builtin_cases[i].id);
      if (!tb_case_load(tb_builtin_cases[i].id, &c, err, sizeof err)) tb_json_string(&j, "description", c.description);
      tb_json_close_object(&j);
    }
    tb_json_close_array(&j);
    tb_json_array(&j, "analytic");
    tb_analytic_list(stdout, true, &j);
    tb_json_close_array(&j);
    tb_json_close_object(&j);
    tb_json_end(&j);
    return EXIT_PASS;
  }
  printf("built-in cases:\n");
  for (int i = 0; i < tb_builtin_case_count; i++) {
    tb_case c;
    char err[512];
    if (tb_case_load(tb_builtin_cases[i].id, &c, err, sizeof err)) printf("  %-28s (invalid: %s)\n", tb_builtin_cases[i].id, err);
    else printf("  %-28s %s\n", c.id, c.description);
  }
  printf("\nanalytic solutions (tetherbench analytic NAME key=value ...):\n");
  tb_analytic_list(stdout, false, NULL);
  printf("  %-20s %s\n      %-16s %s\n      %-16s %s\n      %-16s %s\n", "bead-model-modes",
         "exact modes of the linearised bead model of a case", "case", "built-in id or YAML file", "beads",
         "bead count of the massive segment (default: the case's)", "modes", "number of modes (default 10)");
  return EXIT_PASS;
}

static int cmd_run(int argc, char **argv)
{
  run_args a;
  if (parse_run_args(argc, argv, &a, true)) return EXIT_BAD_INPUT;
  if (a.json) return usage_error("run: %s is not an option of run", "--json");
  tb_case c;
  char err[768];
  if (tb_case_load(a.case_arg, &c, err, sizeof err)) {
    fprintf(stderr, "%s\n", err);
    return EXIT_BAD_INPUT;
  }
  apply_overrides(&c, &a);
  char path[300];
  if (a.output) snprintf(path, sizeof path, "%s", a.output);
  else snprintf(path, sizeof path, "%s.csv", c.id);
  tb_run_stats st;
  int status = simulate(&c, path, &st);
  if (status == EXIT_PASS)
    fprintf(stderr, "%s: wrote %s (%ld steps, %.3f CPU s, %s, rtol %g)\n", c.id, path, st.steps, st.cpu_seconds,
            tb_integrator_name(c.run.integrator), c.run.rtol);
  return status;
}

static int cmd_spectrum(int argc, char **argv)
{
  const char *file = NULL, *column = NULL;
  int npeaks = 5;
  bool json = false;
  for (int i = 0; i < argc; i++) {
    if (!strcmp(argv[i], "--json")) json = true;
    else if (!strcmp(argv[i], "--column") && i + 1 < argc) column = argv[++i];
    else if (!strcmp(argv[i], "--peaks") && i + 1 < argc) {
      char *end;
      long k = strtol(argv[++i], &end, 10);
      if (*end || k < 1 || k > 64) return usage_error("spectrum: --peaks: '%s' is not an integer from 1 to 64", argv[i]);
      npeaks = (int)k;
    } else if (argv[i][0] == '-') return usage_error("spectrum: unknown option or missing value: %s", argv[i]);
    else if (!file) file = argv[i];
    else return usage_error("spectrum: unexpected argument: %s", argv[i]);
  }
  if (!file || !column) return usage_error("%s", "spectrum: give FILE.csv and --column COL");
  char err[768];
  tb_table *t = tb_table_read(file, err, sizeof err);
  if (!t) {
    fprintf(stderr, "%s\n", err);
    return EXIT_BAD_INPUT;
  }
  const double *x = tb_table_column(t, column), *tt = tb_table_column(t, "t");
  const size_t rows = tb_table_rows(t);
  if (!x) {
    fprintf(stderr, "%s: %s: no such column\n", file, column);
    tb_table_free(t);
    return EXIT_BAD_INPUT;
  }
  tb_peak peaks[64];
  const double dt = rows > 1 ? (tt[rows - 1] - tt[0]) / (double)(rows - 1) : 0;
  for (size_t i = 0; i < rows; i++)
    if (fabs(tt[i] - tt[0] - (double)i * dt) > 1e-6 * dt) {
      fprintf(stderr, "%s: t: not uniformly sampled near t = %.9g\n", file, tt[i]);
      tb_table_free(t);
      return EXIT_BAD_INPUT;
    }
  int np = tb_spectrum_peaks(x, rows, dt, tt[0], npeaks, peaks, err, sizeof err);
  tb_table_free(t);
  if (np < 0) {
    fprintf(stderr, "%s: %s: %s\n", file, column, err);
    return EXIT_BAD_INPUT;
  }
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
    printf("%s: %d line%s\n  %-24s %-24s %-12s %s\n", column, np, np == 1 ? "" : "s", "omega [rad/s]", "amplitude",
           "phase [rad]", "period [s]");
    for (int i = 0; i < np; i++)
      printf("  %-24.17g %-24.17g %-12.8f %.10g\n", peaks[i].omega, peaks[i].amplitude, peaks[i].phase,
             2 * M_PI / peaks[i].omega);
  }
  return EXIT_PASS;
}

/* One case's check document / table lines. Returns an exit status. */
static void table_header(void);

static int evaluate_case(tb_case *c, const char *csv_path, const char *table_name, double cpu, tb_json *j,
                         bool print_table, bool print_header)
{
  char err[768];
  tb_table *t = tb_table_read(csv_path, err, sizeof err);
  if (!t) {
    fprintf(stderr, "%s\n", err);
    return EXIT_BAD_INPUT;
  }
  if (print_header) table_header();
  tb_check_result r[TB_CASE_MAX_CHECKS];
  int s = tb_checks_evaluate(c, t, table_name, r, err, sizeof err);
  tb_table_free(t);
  if (s) {
    fprintf(stderr, "%s\n", err);
    return EXIT_BAD_INPUT;
  }
  bool passed = true;
  for (int i = 0; i < c->nchecks; i++) passed &= r[i].passed;
  if (j) {
    tb_json_object(j, NULL);
    tb_json_string(j, "case", c->id);
    tb_json_bool(j, "passed", passed);
    tb_json_array(j, "checks");
    for (int i = 0; i < c->nchecks; i++) {
      tb_json_object(j, NULL);
      tb_json_string(j, "name", r[i].name);
      tb_json_number(j, "measured", r[i].measured);
      tb_json_number(j, "expected", r[i].expected);
      tb_json_number(j, "rel_error", r[i].rel_error);
      tb_json_number(j, "tolerance", r[i].tolerance);
      tb_json_bool(j, "passed", r[i].passed);
      tb_json_close_object(j);
    }
    tb_json_close_array(j);
    if (!isnan(cpu)) tb_json_number(j, "cpu_seconds", cpu);
    tb_json_close_object(j);
  }
  if (print_table)
    for (int i = 0; i < c->nchecks; i++)
      printf("%-30s %-22s %-6s %22.15g %22.15g %9.2e %8.1e\n", i == 0 ? c->id : "", r[i].name,
             r[i].passed ? "pass" : "FAIL", r[i].measured, r[i].expected, r[i].rel_error, r[i].tolerance);
  return passed ? EXIT_PASS : EXIT_CHECK_FAILED;
}

static void table_header(void)
{
  printf("%-30s %-22s %-6s %22s %22s %9s %8s\n", "case", "check", "result", "measured", "expected", "rel.err",
         "tol");
}

/* A private temporary file for a simulation that only the checks read. */
static int temp_csv(char *path, size_t n)
{
  const char *dir = getenv("TMPDIR");
  snprintf(path, n, "%s/tetherbench-XXXXXX", dir && *dir ? dir : "/tmp");
  int fd = mkstemp(path);
  if (fd < 0) return -1;
  close(fd);
  return 0;
}

static int check_case(tb_case *c, tb_json *j, bool print_table, double *cpu_out)
{
  char path[512];
  if (temp_csv(path, sizeof path)) {
    fprintf(stderr, "tetherbench: cannot create a temporary file (TMPDIR?)\n");
    return EXIT_BAD_INPUT;
  }
  if (c->nchecks == 0) {
    fprintf(stderr, "%s: checks: the case has no checks\n", c->source);
    remove(path);
    return EXIT_BAD_INPUT;
  }
  tb_run_stats st;
  int status = simulate(c, path, &st);
  if (status == EXIT_PASS) {
    char name[300];
    snprintf(name, sizeof name, "%s (simulated)", c->id);
    status = evaluate_case(c, path, name, st.cpu_seconds, j, print_table, false);
    if (cpu_out) *cpu_out = st.cpu_seconds;
  }
  remove(path);
  return status;
}

static int cmd_check(int argc, char **argv)
{
  run_args a;
  if (parse_run_args(argc, argv, &a, false)) return EXIT_BAD_INPUT;
  tb_case c;
  char err[768];
  if (tb_case_load(a.case_arg, &c, err, sizeof err)) {
    fprintf(stderr, "%s\n", err);
    return EXIT_BAD_INPUT;
  }
  apply_overrides(&c, &a);
  tb_json j;
  if (a.json) tb_json_begin(&j, stdout);
  else table_header();
  double cpu = NAN;
  int status = check_case(&c, a.json ? &j : NULL, !a.json, &cpu);
  if (a.json) tb_json_end(&j);
  else if (status != EXIT_BAD_INPUT) printf("%s: %s (%.2f CPU s)\n", c.id, status ? "FAILED" : "passed", cpu);
  return status;
}

static int cmd_validate(int argc, char **argv)
{
  bool json = false;
  const char *case_arg = NULL, *file = NULL;
  for (int i = 0; i < argc; i++) {
    if (!strcmp(argv[i], "--json")) json = true;
    else if (argv[i][0] == '-') return usage_error("validate: unknown option %s", argv[i]);
    else if (!case_arg) case_arg = argv[i];
    else if (!file) file = argv[i];
    else return usage_error("validate: unexpected argument %s", argv[i]);
  }
  if (!file) return usage_error("%s", "validate: give CASE and FILE.csv");
  tb_case c;
  char err[768];
  if (tb_case_load(case_arg, &c, err, sizeof err)) {
    fprintf(stderr, "%s\n", err);
    return EXIT_BAD_INPUT;
  }
  tb_json j;
  if (json) tb_json_begin(&j, stdout);
  int status = evaluate_case(&c, file, file, NAN, json ? &j : NULL, !json, !json);
  if (json) tb_json_end(&j);
  else if (status != EXIT_BAD_INPUT) printf("%s on %s: %s\n", c.id, file, status ? "FAILED" : "passed");
  return status;
}

/* `analytic bead-model-modes case=CASE [beads=N] [modes=K] [--json]`: the
 * exact modes of the linearised bead model of a case (tb_system_linear_modes). */
static int cmd_bead_modes(int argc, char **argv)
{
  const char *case_arg = NULL;
  long beads = 0, modes = 10;
  bool json = false;
  for (int i = 0; i < argc; i++) {
    char *end;
    if (!strcmp(argv[i], "--json")) json = true;
    else if (!strncmp(argv[i], "case=", 5)) case_arg = argv[i] + 5;
    else if (!strncmp(argv[i], "beads=", 6) && (beads = strtol(argv[i] + 6, &end, 10), !*end) && beads >= 1 &&
             beads <= TB_CASE_MAX_BEADS)
      ;
    else if (!strncmp(argv[i], "modes=", 6) && (modes = strtol(argv[i] + 6, &end, 10), !*end) && modes >= 1 &&
             modes <= 4096)
      ;
    else
      return usage_error("analytic bead-model-modes: '%s' is not case=CASE, beads=N (1..1024) or modes=K (1..4096)",
                         argv[i]);
  }
  if (!case_arg) return usage_error("%s", "analytic bead-model-modes: give case=CASE (built-in id or YAML file)");
  tb_case c;
  char err[768];
  if (tb_case_load(case_arg, &c, err, sizeof err)) {
    fprintf(stderr, "%s\n", err);
    return EXIT_BAD_INPUT;
  }
  if (beads) tb_case_set_beads(&c, (int)beads);
  tb_system *sys = tb_case_build(&c, err, sizeof err);
  if (!sys) {
    fprintf(stderr, "%s\n", err);
    return EXIT_BAD_INPUT;
  }
  double *w = malloc((size_t)modes * sizeof *w);
  int nm = w ? tb_system_linear_modes(sys, (int)modes, w) : -1;
  if (nm < 0) {
    fprintf(stderr, "%s: %s\n", c.source, w ? tb_system_error(sys) : "out of memory");
    free(w);
    tb_system_free(sys);
    return EXIT_BAD_INPUT;
  }
  const tb_case_segment *ms = tb_case_massive_segment(&c);
  if (json) {
    tb_json j;
    tb_json_begin(&j, stdout);
    tb_json_object(&j, NULL);
    tb_json_string(&j, "name", "bead-model-modes");
    tb_json_object(&j, "params");
    tb_json_string(&j, "case", c.id);
    if (ms) tb_json_number(&j, "beads", ms->beads);
    tb_json_close_object(&j);
    tb_json_object(&j, "results");
    tb_json_number(&j, "n", tb_system_orbit_rate(sys));
    tb_json_array(&j, "omega");
    for (int i = 0; i < nm; i++) tb_json_number(&j, NULL, w[i]);
    tb_json_close_array(&j);
    tb_json_close_object(&j);
    tb_json_close_object(&j);
    tb_json_end(&j);
  } else {
    printf("bead-model-modes of %s%s (orbit rate n = %.15g rad/s)\n", c.id, ms ? "" : " (massless segments)",
           tb_system_orbit_rate(sys));
    if (ms) printf("  beads %d (%s)\n", ms->beads, ms->discretisation == TB_DISCRETISATION_NODE ? "node" : "cell");
    for (int i = 0; i < nm; i++)
      printf("  omega[%d]%*s %.15g rad/s  (%.6g n)\n", i + 1, i + 1 < 10 ? 11 : 10, "", w[i],
             w[i] / tb_system_orbit_rate(sys));
  }
  free(w);
  tb_system_free(sys);
  return EXIT_PASS;
}

/* ---- converge ---- */

#define MAX_RESOLUTIONS 16

static int parse_beads(const char *text, int *beads, int *count)
{
  *count = 0;
  const char *p = text;
  while (*p) {
    char *end;
    long v = strtol(p, &end, 10);
    if (end == p || v < 1 || v > TB_CASE_MAX_BEADS || *count == MAX_RESOLUTIONS) return -1;
    if (*count && v <= beads[*count - 1]) return -1;
    beads[(*count)++] = (int)v;
    p = end;
    if (*p == ',') p++;
    else if (*p) return -1;
  }
  return *count >= 2 ? 0 : -1;
}

static int cmd_converge(int argc, char **argv)
{
  int beads[MAX_RESOLUTIONS], nres = 0;
  double want_order = NAN, order_tol = 0.25;
  int k = 0;
  for (int i = 0; i < argc; i++) {
    if (!strcmp(argv[i], "--beads") && i + 1 < argc) {
      if (parse_beads(argv[++i], beads, &nres))
        return usage_error("converge: --beads: '%s' is not an increasing list such as 4,8,16,32", argv[i]);
    } else if (!strcmp(argv[i], "--expect-order") && i + 1 < argc) {
      char *end;
      want_order = strtod(argv[++i], &end);
      if (*end == ':') order_tol = strtod(end + 1, &end);
      if (*end || !(want_order > 0) || !(order_tol > 0))
        return usage_error("converge: --expect-order: '%s' is not P or P:TOL", argv[i]);
    } else {
      argv[k++] = argv[i];
    }
  }
  run_args a;
  if (parse_run_args(k, argv, &a, false)) return EXIT_BAD_INPUT;
  if (nres < 2) return usage_error("%s", "converge: give --beads N1,N2,... (at least two, increasing)");
  tb_case base;
  char err[768];
  if (tb_case_load(a.case_arg, &base, err, sizeof err)) {
    fprintf(stderr, "%s\n", err);
    return EXIT_BAD_INPUT;
  }
  if (!tb_case_massive_segment(&base)) {
    fprintf(stderr, "%s: tether: converge needs a segment with mass and beads\n", base.source);
    return EXIT_BAD_INPUT;
  }
  apply_overrides(&base, &a);
  int nmodes = 0, idx[TB_CASE_MAX_CHECKS];
  for (int i = 0; i < base.nchecks; i++)
    if (base.checks[i].measure == TB_MEASURE_FREQUENCY) idx[nmodes++] = i;
  if (!nmodes) {
    fprintf(stderr, "%s: checks: converge needs frequency checks (one per mode)\n", base.source);
    return EXIT_BAD_INPUT;
  }
  double measured[TB_CASE_MAX_CHECKS][MAX_RESOLUTIONS], expected[TB_CASE_MAX_CHECKS][MAX_RESOLUTIONS];
  bool held[TB_CASE_MAX_CHECKS][MAX_RESOLUTIONS];
  bool failed = false;
  for (int r = 0; r < nres; r++) {
    tb_case c = base;
    tb_case_set_beads(&c, beads[r]);
    char path[512];
    if (temp_csv(path, sizeof path)) {
      fprintf(stderr, "tetherbench: cannot create a temporary file (TMPDIR?)\n");
      return EXIT_BAD_INPUT;
    }
    fprintf(stderr, "%s: N = %d ...\n", c.id, beads[r]);
    tb_run_stats st;
    int status = simulate(&c, path, &st);
    tb_table *t = status == EXIT_PASS ? tb_table_read(path, err, sizeof err) : NULL;
    remove(path);
    if (!t) {
      if (status == EXIT_PASS) fprintf(stderr, "%s\n", err);
      return status == EXIT_PASS ? EXIT_BAD_INPUT : status;
    }
    tb_check_result res[TB_CASE_MAX_CHECKS];
    status = tb_checks_evaluate(&c, t, c.id, res, err, sizeof err);
    tb_table_free(t);
    if (status) {
      fprintf(stderr, "%s\n", err);
      return EXIT_BAD_INPUT;
    }
    for (int m = 0; m < nmodes; m++) {
      measured[m][r] = res[idx[m]].measured;
      expected[m][r] = res[idx[m]].expected;
      held[m][r] = res[idx[m]].passed;
      if (c.checks[idx[m]].every_n && !res[idx[m]].passed) failed = true;
    }
  }
  tb_json j;
  if (a.json) {
    tb_json_begin(&j, stdout);
    tb_json_object(&j, NULL);
    tb_json_string(&j, "case", base.id);
    tb_json_array(&j, "beads");
    for (int r = 0; r < nres; r++) tb_json_number(&j, NULL, beads[r]);
    tb_json_close_array(&j);
    tb_json_array(&j, "modes");
  }
  for (int m = 0; m < nmodes; m++) {
    const tb_check_spec *ck = &base.checks[idx[m]];
    /* The continuum value does not depend on N; a bead-model reference does,
     * and then the fit is of the measured values alone. */
    bool same = true;
    for (int r = 1; r < nres; r++) same &= expected[m][r] == expected[m][0];
    double Nd[MAX_RESOLUTIONS];
    for (int r = 0; r < nres; r++) Nd[r] = beads[r];
    tb_convergence fit;
    int fs = tb_convergence_fit(Nd, measured[m], nres, same ? expected[m][0] : NAN, &fit, err, sizeof err);
    bool order_ok = true;
    if (fs == 0 && !isnan(want_order) && !ck->every_n)
      order_ok = fabs(fit.order - want_order) <= order_tol;
    if (!order_ok) failed = true;
    if (a.json) {
      tb_json_object(&j, NULL);
      tb_json_string(&j, "name", ck->name);
      tb_json_string(&j, "expected_from", ck->expected);
      tb_json_array(&j, "per_beads");
      for (int r = 0; r < nres; r++) {
        tb_json_object(&j, NULL);
        tb_json_number(&j, "beads", beads[r]);
        tb_json_number(&j, "measured", measured[m][r]);
        tb_json_number(&j, "expected", expected[m][r]);
        tb_json_number(&j, "error", fabs(measured[m][r] - expected[m][r]) / fabs(expected[m][r]));
        tb_json_bool(&j, "passed", held[m][r]);
        tb_json_close_object(&j);
      }
      tb_json_close_array(&j);
      if (fs == 0) {
        tb_json_number(&j, "order", fit.order);
        tb_json_number(&j, "order_stderr", fit.order_stderr);
        tb_json_number(&j, "extrapolated", fit.extrapolated);
        tb_json_number(&j, "extrapolation_error", fit.extrap_error);
      }
      tb_json_bool(&j, "passed", order_ok);
      tb_json_close_object(&j);
      continue;
    }
    printf("%s: %s (expected: %s)\n", base.id, ck->name, ck->expected);
    printf("  %6s %24s %24s %10s %s\n", "beads", "measured [rad/s]", "expected [rad/s]", "rel.err", "check");
    for (int r = 0; r < nres; r++)
      printf("  %6d %24.16g %24.16g %10.3e %s\n", beads[r], measured[m][r], expected[m][r],
             fabs(measured[m][r] - expected[m][r]) / fabs(expected[m][r]), held[m][r] ? "pass" : "fail");
    if (fs == 0 && isnan(fit.order_stderr))
      printf("  observed order %.3f (two points)%s; Richardson: %.16g +- %.2e\n", fit.order,
             isnan(want_order) || ck->every_n ? "" : (order_ok ? " (as expected)" : " (NOT as expected)"),
             fit.extrapolated, fit.extrap_error);
    else if (fs == 0)
      printf("  observed order %.3f +- %.3f%s; Richardson: %.16g +- %.2e\n", fit.order, fit.order_stderr,
             isnan(want_order) || ck->every_n ? "" : (order_ok ? " (as expected)" : " (NOT as expected)"),
             fit.extrapolated, fit.extrap_error);
    else
      printf("  no order fit: %s\n", err);
  }
  if (a.json) {
    tb_json_close_array(&j);
    tb_json_bool(&j, "passed", !failed);
    tb_json_close_object(&j);
    tb_json_end(&j);
  } else {
    printf("converge %s: %s\n", base.id, failed ? "FAILED" : "passed");
  }
  return failed ? EXIT_CHECK_FAILED : EXIT_PASS;
}

static int cmd_suite(int argc, char **argv)
{
  bool json = argc > 0 && !strcmp(argv[0], "--json");
  if (argc > (json ? 1 : 0)) return usage_error("suite: unexpected argument %s", argv[json ? 1 : 0]);
  tb_json j;
  if (json) {
    tb_json_begin(&j, stdout);
    tb_json_object(&j, NULL);
    tb_json_array(&j, "cases");
  } else {
    table_header();
  }
  int worst = EXIT_PASS, passed = 0, failed = 0;
  clock_t c0 = clock();
  for (int i = 0; i < tb_builtin_case_count; i++) {
    tb_case c;
    char err[768];
    int s;
    if (tb_case_load(tb_builtin_cases[i].id, &c, err, sizeof err)) {
      fprintf(stderr, "%s\n", err);
      s = EXIT_BAD_INPUT;
    } else {
      if (!json && !isatty(STDOUT_FILENO)) fflush(stdout);
      s = check_case(&c, json ? &j : NULL, !json, NULL);
    }
    if (s == EXIT_PASS) passed++;
    else failed++;
    if (s > worst) worst = s;
    fflush(stdout);
  }
  if (json) {
    tb_json_close_array(&j);
    tb_json_bool(&j, "passed", worst == EXIT_PASS);
    tb_json_close_object(&j);
    tb_json_end(&j);
  } else {
    printf("\nsuite: %d passed, %d failed (%.1f CPU s)\n", passed, failed, (double)(clock() - c0) / CLOCKS_PER_SEC);
  }
  /* A failed check outranks nothing: bad input (2) is reported as such. */
  return worst;
}

int main(int argc, char **argv)
{
  if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help")) {
    fputs(usage, argc < 2 ? stderr : stdout);
    return argc < 2 ? EXIT_BAD_INPUT : EXIT_PASS;
  }
  if (!strcmp(argv[1], "--version")) {
    printf("tetherbench %s\n", TB_VERSION);
    return EXIT_PASS;
  }
  const char *cmd = argv[1];
  argc -= 2;
  argv += 2;
  if (!strcmp(cmd, "list")) return cmd_list(argc, argv);
  if (!strcmp(cmd, "analytic") && argc > 0 && !strcmp(argv[0], "bead-model-modes")) return cmd_bead_modes(argc - 1, argv + 1);
  if (!strcmp(cmd, "analytic")) {
    bool json = false;
    int k = 0;
    for (int i = 0; i < argc; i++) {
      if (!strcmp(argv[i], "--json")) json = true;
      else argv[k++] = argv[i];
    }
    return tb_analytic_command(k, argv, json);
  }
  if (!strcmp(cmd, "run")) return cmd_run(argc, argv);
  if (!strcmp(cmd, "spectrum")) return cmd_spectrum(argc, argv);
  if (!strcmp(cmd, "check")) return cmd_check(argc, argv);
  if (!strcmp(cmd, "validate")) return cmd_validate(argc, argv);
  if (!strcmp(cmd, "suite")) return cmd_suite(argc, argv);
  if (!strcmp(cmd, "converge")) return cmd_converge(argc, argv);
  return usage_error("unknown command '%s'", cmd);
}
