/*
 * report.c - `tetherbench report` (tb_runner.h, "Reports"): the suite's
 * own simulator and third-party result sets checked on the same cases, as
 * one self-contained HTML page, JSON and Markdown. Plots are drawn by
 * gnuplot (set terminal svg) when it is on PATH and embedded inline.
 */
#define _GNU_SOURCE
#include "runner_impl.h"
#include "tb_runner.h"
#include "tb_version.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <spawn.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

extern char **environ;
extern const char tb_builtin_manifest[]; /* builtin_manifest.c */

#define PLOT_POINTS 1500 /* per curve: min and max of each of 750 buckets, enough for a 900 px wide plot */

enum { CELL_PASS = 0, CELL_FAIL = 1, CELL_ERROR = 2, CELL_NOT_RUN = 3 };
static const char *const cell_words[] = {"pass", "fail", "error", "not run"};

typedef struct {
  int state;
  char *message;        /* why the record could not be checked */
  char *csv;            /* the record's path, NULL: none */
  int nresults;
  tb_check_result results[TB_CASE_MAX_CHECKS + 4]; /* the case's checks and what the engine adds (metadata) */
  double cpu;           /* the suite's own runs: CPU seconds */
} cell;

typedef struct {
  tb_manifest m;
  char *dir;            /* NULL: the suite's own */
  int counts[4];
} simulator;

typedef struct study_result study_result;
typedef struct work_precision work_precision;
typedef struct plot plot;

struct tb_report {
  char error[2048];
  char *notes;
  size_t notes_length;
  FILE *notes_f;
  int nsim, ncases;
  simulator *sims;
  tb_case **cases;
  cell *cells;          /* [case * nsim + sim] */
  char **unknown;       /* files of result sets named after no case of the report */
  int nunknown;
  char gnuplot[4096];   /* "" when not found */
  char *tmpdir;
  double cpu_per_orbit, wall;
  int worst;
  char *paths[3];
  plot *plots;          /* case i's: plots[plot_base[i] .. plot_base[i + 1] - 1] */
  int *plot_base;
  int nplots;
  study_result *studies; /* NSTUDIES, or NULL: --no-studies */
  work_precision *wp;    /* NULL: --no-studies */
};

__attribute__((format(printf, 3, 4))) static int fail(tb_report *r, int status, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(r->error, sizeof r->error, fmt, ap);
  va_end(ap);
  return status;
}

tb_report *tb_report_create(void) { return calloc(1, sizeof(tb_report)); }

static void free_extras(tb_report *r);

static void clear(tb_report *r)
{
  free_extras(r);
  for (int i = 0; i < r->ncases * r->nsim && r->cells; i++) {
    free(r->cells[i].message);
    free(r->cells[i].csv);
  }
  for (int i = 0; i < r->ncases && r->cases; i++) tb_case_free(r->cases[i]);
  for (int i = 0; i < r->nsim && r->sims; i++) free(r->sims[i].dir);
  for (int i = 0; i < r->nunknown; i++) free(r->unknown[i]);
  for (int i = 0; i < 3; i++) free(r->paths[i]), r->paths[i] = NULL;
  free(r->unknown);
  free(r->cells);
  free(r->cases);
  free(r->sims);
  if (r->notes_f) fclose(r->notes_f);
  free(r->notes);
  r->notes = NULL;
  r->notes_f = NULL;
  r->cells = NULL;
  r->cases = NULL;
  r->sims = NULL;
  r->unknown = NULL;
  r->nsim = r->ncases = r->nunknown = 0;
}

void tb_report_free(tb_report *r)
{
  if (!r) return;
  clear(r);
  free(r);
}

const char *tb_report_error(const tb_report *r) { return r ? r->error : "no report (NULL)"; }
int tb_report_simulator_count(const tb_report *r) { return r ? r->nsim : 0; }
const char *tb_report_simulator_name(const tb_report *r, int i)
{
  return r && i >= 0 && i < r->nsim ? r->sims[i].m.name : NULL;
}
int tb_report_simulator_counts(const tb_report *r, int i, int *passed, int *failed, int *errors, int *not_run)
{
  if (!r || i < 0 || i >= r->nsim) return TB_RUNNER_EINVAL;
  const int *c = r->sims[i].counts;
  if (passed) *passed = c[CELL_PASS];
  if (failed) *failed = c[CELL_FAIL];
  if (errors) *errors = c[CELL_ERROR];
  if (not_run) *not_run = c[CELL_NOT_RUN];
  return TB_RUNNER_OK;
}
int tb_report_worst(const tb_report *r) { return r ? r->worst : 1; }
const char *tb_report_notes(const tb_report *r) { return r && r->notes ? r->notes : ""; }
const char *tb_report_path(const tb_report *r, int which) { return r && which >= 0 && which < 3 ? r->paths[which] : NULL; }

__attribute__((format(printf, 2, 3))) static void note(tb_report *r, const char *fmt, ...)
{
  if (!r->notes_f) return;
  va_list ap;
  va_start(ap, fmt);
  vfprintf(r->notes_f, fmt, ap);
  va_end(ap);
  fputc('\n', r->notes_f);
  fflush(r->notes_f);
}

static double now_seconds(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---- gnuplot on PATH ---- */

static void find_program(const char *name, char *out, size_t n)
{
  *out = 0;
  if (strchr(name, '/')) {
    if (access(name, X_OK) == 0) snprintf(out, n, "%s", name);
    return;
  }
  const char *path = getenv("PATH");
  if (!path) return;
  char *copy = strdup(path);
  if (!copy) return;
  char *save = NULL;
  for (char *d = strtok_r(copy, ":", &save); d; d = strtok_r(NULL, ":", &save)) {
    char full[4096];
    struct stat st;
    snprintf(full, sizeof full, "%s/%s", *d ? d : ".", name);
    if (stat(full, &st) == 0 && S_ISREG(st.st_mode) && access(full, X_OK) == 0) {
      snprintf(out, n, "%s", full);
      break;
    }
  }
  free(copy);
}

/* ---- the suite's own runs, on the pool ---- */

typedef struct {
  tb_report *r;
  const char *dir;
  bool reuse;
} run_state;

/* --reuse: whether path holds this version's record of case id (its
 * metadata say so; the checks then find whatever else is wrong with it). */
static bool reusable(const char *path, const char *id)
{
  tb_table *t = tb_table_create();
  char generator[64];
  snprintf(generator, sizeof generator, "tetherbench %s", tb_version());
  bool ok = t && access(path, R_OK) == 0 && !tb_table_load(t, path);
  const char *cid = ok ? tb_table_meta(t, "case") : NULL, *gen = ok ? tb_table_meta(t, "generator") : NULL;
  ok = ok && cid && gen && !strcmp(cid, id) && !strcmp(gen, generator);
  tb_table_free(t);
  return ok;
}

static int run_job(int index, tb_runner *runner, void *user)
{
  run_state *x = user;
  tb_report *r = x->r;
  cell *c = &r->cells[index * r->nsim];
  char path[4096];
  snprintf(path, sizeof path, "%s/%s.csv", x->dir, tb_case_get(r->cases[index])->id);
  if (x->reuse && reusable(path, tb_case_get(r->cases[index])->id)) {
    c->cpu = NAN; /* an earlier run's: not timed here */
    c->csv = strdup(path);
    return 0;
  }
  tb_run_stats st = {0};
  const int s = tb_runner_simulate(runner, r->cases[index], path, &st);
  c->cpu = st.cpu_seconds;
  if (s) {
    c->state = CELL_ERROR;
    c->message = strdup(tb_runner_error(runner));
    return 1;
  }
  c->csv = strdup(path);
  return 0;
}

/* The CPU seconds per orbit of the suite's simulator with 10 masses: the
 * data base's tss1 system, 8 beads between its two end bodies, one orbit. */
static double measure_cpu_per_orbit(tb_runner *runner, const char *dir)
{
  static const char text[] = "id: cpu-per-orbit-10-masses\n"
                             "description: one orbit of tss1 with 8 beads (10 masses), timed\n"
                             "system: tss1\n"
                             "orbit: tss1-orbit\n"
                             "tether_overrides: {beads: 8}\n"
                             "initial: {in_plane_deg: 10}\n"
                             "run: {orbits: 1, dt_out: 20, integrator: bdf, rtol: 1.0e-10}\n";
  tb_case *c = tb_case_create();
  double cpu = NAN;
  if (c && !tb_case_parse(c, "cpu-per-orbit", text, sizeof text - 1)) {
    char path[4096];
    snprintf(path, sizeof path, "%s/cpu-per-orbit.csv", dir);
    tb_run_stats st = {0};
    if (!tb_runner_simulate(runner, c, path, &st)) cpu = st.cpu_seconds;
    remove(path);
  }
  tb_case_free(c);
  return cpu;
}

/* ---- checking records ---- */

static void check_record(tb_report *r, tb_runner *runner, int ci, int si)
{
  cell *c = &r->cells[ci * r->nsim + si];
  if (!c->csv) return;
  tb_table *t = tb_table_create();
  tb_verification *v = tb_verification_create();
  if (!t || !v) {
    c->state = CELL_ERROR;
    c->message = strdup("out of memory");
  } else if (tb_table_load(t, c->csv)) {
    c->state = CELL_ERROR;
    c->message = strdup(tb_table_error(t));
  } else {
    tb_verification_set_linear_modes(v, tb_runner_provide_modes, runner);
    if (tb_verification_run(v, r->cases[ci], t)) {
      c->state = CELL_ERROR;
      c->message = strdup(tb_verification_error(v));
    } else {
      c->state = tb_verification_passed(v) ? CELL_PASS : CELL_FAIL;
      const int n = tb_verification_count(v), room = (int)(sizeof c->results / sizeof c->results[0]);
      c->nresults = n < room ? n : room;
      for (int k = 0; k < c->nresults; k++) c->results[k] = *tb_verification_result(v, k);
    }
  }
  tb_table_free(t);
  tb_verification_free(v);
}

/* ---- result sets ---- */

static int by_string(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

static int scan_result_set(tb_report *r, int si)
{
  const char *dir = r->sims[si].dir;
  DIR *d = opendir(dir);
  if (!d) return fail(r, TB_RUNNER_ECASE, "%s: cannot read the result set: %s", dir, strerror(errno));
  char **names = NULL;
  size_t n = 0, cap = 0;
  struct dirent *e;
  while ((e = readdir(d))) {
    const size_t len = strlen(e->d_name);
    if (len < 5 || strcmp(e->d_name + len - 4, ".csv")) continue;
    if (n == cap) {
      cap = cap ? 2 * cap : 32;
      char **grown = realloc(names, cap * sizeof *names);
      if (!grown) break;
      names = grown;
    }
    names[n++] = strdup(e->d_name);
  }
  closedir(d);
  if (n) qsort(names, n, sizeof *names, by_string); /* readdir's order is the file system's */
  for (size_t i = 0; i < n; i++) {
    if (!names[i]) continue;
    names[i][strlen(names[i]) - 4] = 0;
    int found = -1;
    for (int k = 0; k < r->ncases; k++)
      if (!strcmp(tb_case_get(r->cases[k])->id, names[i])) found = k;
    char path[4096];
    snprintf(path, sizeof path, "%s/%s.csv", dir, names[i]);
    if (found >= 0) {
      r->cells[found * r->nsim + si].csv = strdup(path);
    } else {
      char **grown = realloc(r->unknown, (size_t)(r->nunknown + 1) * sizeof *grown);
      if (grown) {
        r->unknown = grown;
        r->unknown[r->nunknown++] = strdup(path);
      }
      bool builtin = false;
      for (int k = 0; k < tb_case_builtin_count(); k++) builtin |= !strcmp(tb_case_builtin_id(k), names[i]);
      note(r, "%s: %s", path,
           builtin ? "a built-in case that is not in this report (not checked)" : "no case of that id (not checked)");
    }
    free(names[i]);
  }
  free(names);
  return TB_RUNNER_OK;
}

/* ---- writing: escapes ---- */

static void put_html(FILE *f, const char *text)
{
  char buf[1024];
  const size_t n = tb_junit_escape(buf, sizeof buf, text ? text : "");
  if (n < sizeof buf) {
    fputs(buf, f);
    return;
  }
  char *big = malloc(n + 1);
  if (!big) return;
  tb_junit_escape(big, n + 1, text);
  fputs(big, f);
  free(big);
}

static void put_md(FILE *f, const char *text)
{
  for (const char *s = text ? text : ""; *s; s++) {
    if (*s == '|' || *s == '\\' || *s == '*' || *s == '_' || *s == '`' || *s == '<' || *s == '[')
      fputc('\\', f), fputc(*s, f);
    else if (*s == '\n' || *s == '\r' || *s == '\t') fputc(' ', f);
    else fputc(*s, f);
  }
}

static void put_json(FILE *f, const char *text)
{
  fputc('"', f);
  for (const unsigned char *s = (const unsigned char *)(text ? text : ""); *s; s++) {
    if (*s == '"' || *s == '\\') fprintf(f, "\\%c", *s);
    else if (*s == '\n') fputs("\\n", f);
    else if (*s < 0x20 || *s == 0x7f) fprintf(f, "\\u%04x", *s);
    else fputc(*s, f);
  }
  fputc('"', f);
}

static void json_number(FILE *f, double v)
{
  if (isfinite(v)) fprintf(f, "%.17g", v);
  else fputs("null", f);
}

static const char *num(char *buf, size_t n, double v)
{
  if (isnan(v)) snprintf(buf, n, "-");
  else snprintf(buf, n, "%.6g", v);
  return buf;
}

/* ---- plots ---- */

/* The columns case ci's checks read (not "state"), each once. */
static int check_columns(const tb_case_spec *s, const char **cols)
{
  int n = 0;
  for (int k = 0; k < s->nchecks; k++) {
    if (!strcmp(s->checks[k].column, "state")) continue;
    bool seen = false;
    for (int i = 0; i < n; i++) seen |= !strcmp(cols[i], s->checks[k].column);
    if (!seen) cols[n++] = s->checks[k].column;
  }
  return n;
}

/* t and x as at most PLOT_POINTS points: the smallest and the largest value
 * of each bucket of rows, in time order. */
static int write_curve(const char *path, const double *t, const double *x, size_t rows)
{
  FILE *f = fopen(path, "w");
  if (!f) return -1;
  const size_t buckets = PLOT_POINTS / 2;
  const size_t step = rows > PLOT_POINTS ? (rows + buckets - 1) / buckets : 1;
  for (size_t b = 0; b < rows; b += step) {
    const size_t end = b + step < rows ? b + step : rows;
    if (step == 1) {
      if (isfinite(x[b])) fprintf(f, "%.9g %.9g\n", t[b], x[b]);
      continue;
    }
    size_t lo = b, hi = b;
    for (size_t i = b; i < end; i++) {
      if (!isfinite(x[i])) continue;
      if (!isfinite(x[lo]) || x[i] < x[lo]) lo = i;
      if (!isfinite(x[hi]) || x[i] > x[hi]) hi = i;
    }
    const size_t first = lo < hi ? lo : hi, second = lo < hi ? hi : lo;
    if (isfinite(x[first])) fprintf(f, "%.9g %.9g\n", t[first], x[first]);
    if (second != first && isfinite(x[second])) fprintf(f, "%.9g %.9g\n", t[second], x[second]);
  }
  return fclose(f) ? -1 : 0;
}

/* gnuplot's string: no quotes or backslashes inside. */
static void put_gp(FILE *f, const char *text)
{
  fputc('"', f);
  for (const char *s = text; *s; s++) fputc(*s == '"' || *s == '\\' || (unsigned char)*s < 0x20 ? '\'' : *s, f);
  fputc('"', f);
}

/* The rows of case ci's table: its checks, then what a record's checks
 * added (the metadata check of a record whose metadata disagrees). */
static int check_names(const tb_report *r, int ci, const char **names)
{
  const tb_case_spec *cs = tb_case_get(r->cases[ci]);
  int n = 0;
  for (int k = 0; k < cs->nchecks; k++) names[n++] = cs->checks[k].name;
  for (int s = 0; s < r->nsim; s++) {
    const cell *c = &r->cells[ci * r->nsim + s];
    for (int j = 0; j < c->nresults && n < 2 * TB_CASE_MAX_CHECKS; j++) {
      bool seen = false;
      for (int i = 0; i < n; i++) seen |= !strcmp(names[i], c->results[j].name);
      if (!seen) names[n++] = c->results[j].name;
    }
  }
  return n;
}

static const tb_check_result *find_result(const cell *c, const char *name)
{
  for (int j = 0; j < c->nresults; j++)
    if (!strcmp(c->results[j].name, name)) return &c->results[j];
  return NULL;
}

/* ---- plots: gnuplot ---- */

/* The plot kinds of a case, in the page's order. */
enum { PLOT_HISTORY = 0, PLOT_SPECTRUM = 1, PLOT_DIFFERENCE = 2 };
static const char *const plot_kinds[] = {"history", "spectrum", "difference"};

#define MAX_LINES TB_CASE_MAX_CHECKS
#define SPECTRUM_PAD 16 /* zero-padding: the strongest line's bin within 1/32 of the record's bins */

/* One plot of a case and the numbers it shows (per simulator; NAN: the
 * simulator has no curve in it). */
struct plot {
  int kind;
  const char *column;
  char *svg;            /* NULL: not drawn, why says why */
  const char *why;
  /* spectrum: the predicted lines (the frequency checks' expected values,
   * equal ones merged) and per simulator the strongest line in the plot,
   * the nearest predicted one and the record's bin 2 pi / T */
  int nlines;
  double line[MAX_LINES];
  char line_names[MAX_LINES][256];
  double *peak, *nearest, *bin;
  /* difference: the check's tolerance and per simulator max |x - ref| / max |ref| */
  double tolerance;
  double *deviation;
};

static char *data_path(const tb_report *r, int k, char *buf, size_t n)
{
  snprintf(buf, n, "%s/data%d.dat", r->tmpdir, k);
  return buf;
}

/* A plot's script: the svg terminal, the output, title and axis labels.
 * The caller adds its settings and plot command and calls run_gnuplot. */
static FILE *plot_script(tb_report *r, int height, const char *title, const char *xlabel, const char *ylabel)
{
  char script[4096], svg[4096];
  snprintf(script, sizeof script, "%s/plot.gp", r->tmpdir);
  snprintf(svg, sizeof svg, "%s/plot.svg", r->tmpdir);
  FILE *g = fopen(script, "w");
  if (!g) return NULL;
  fprintf(g, "set terminal svg size 900,%d font \"sans,11\" background \"white\"\nset output ", height);
  put_gp(g, svg);
  fputs("\nset title ", g), put_gp(g, title);
  fputs(" noenhanced\nset xlabel ", g), put_gp(g, xlabel);
  fputs(" noenhanced\nset ylabel ", g), put_gp(g, ylabel);
  fputs(" noenhanced\nset key outside right top noenhanced\nset grid\n", g);
  return g;
}

/* Runs gnuplot on the script plot_script wrote (g, closed here) and
 * returns its SVG element, malloc'ed, with gnuplot's ids made unique in the
 * page by plot_id; NULL with *why. Removes data files 0 .. ndata - 1. */
static char *run_gnuplot(tb_report *r, FILE *g, int ndata, int plot_id, const char **why)
{
  char script[4096], svg[4096], log[4096];
  snprintf(script, sizeof script, "%s/plot.gp", r->tmpdir);
  snprintf(svg, sizeof svg, "%s/plot.svg", r->tmpdir);
  snprintf(log, sizeof log, "%s/gnuplot.log", r->tmpdir);
  int ok = !fclose(g);
  if (ok) {
    /* gnuplot SCRIPT, its output into a log (its messages, if it fails) */
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log, O_WRONLY | O_CREAT | O_TRUNC, 0600);
    posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
    char *argv[] = {(char *)"gnuplot", script, NULL};
    pid_t pid;
    remove(svg);
    ok = posix_spawn(&pid, r->gnuplot, &fa, NULL, argv, environ) == 0;
    posix_spawn_file_actions_destroy(&fa);
    int wstatus = 0;
    if (ok) ok = waitpid(pid, &wstatus, 0) == pid && WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0;
  }
  for (int k = 0; k < ndata; k++) {
    char data[4096];
    remove(data_path(r, k, data, sizeof data));
  }
  if (!ok) return *why = "gnuplot failed", NULL;
  FILE *f = fopen(svg, "r");
  if (!f) return *why = "gnuplot wrote no plot", NULL;
  char *text = NULL, *out = NULL;
  size_t len = 0, outlen = 0;
  FILE *o = open_memstream(&out, &outlen);
  char chunk[65536];
  FILE *m = open_memstream(&text, &len);
  size_t k;
  while (m && (k = fread(chunk, 1, sizeof chunk, f)) > 0) fwrite(chunk, 1, k, m);
  fclose(f);
  if (m) fclose(m);
  if (!o || !text) {
    if (o) fclose(o);
    free(out);
    free(text);
    return *why = "out of memory", NULL;
  }
  /* inline: from <svg on, the canvas's ids made unique in the page */
  const char *s = strstr(text, "<svg");
  if (!s) s = text;
  char prefix[32];
  snprintf(prefix, sizeof prefix, "\"tbplot%d_", plot_id);
  while (*s) {
    if (!strncmp(s, "\"gnuplot_", 9)) {
      fputs(prefix, o);
      s += 9;
    } else {
      fputc(*s++, o);
    }
  }
  fclose(o);
  free(text);
  remove(svg);
  return out;
}

/* The rows of a record up to the case's t_end (validate uses no more). */
static size_t rows_to_end(const tb_case_spec *cs, const tb_table *t)
{
  const double *tt = tb_table_column(t, "t");
  size_t n = tb_table_rows(t);
  while (n && tt[n - 1] > cs->run.t_end * (1 + 1e-12) + 1e-9) n--;
  return n;
}

/* Draws column col of case ci across the simulators (the time history). */
static char *plot_column(tb_report *r, int ci, const char *col, int plot_id, const char **why)
{
  *why = "no record has this column";
  FILE *g = plot_script(r, 340, col, "t (s)", col);
  if (!g) return *why = "cannot write the plot's script", NULL;
  fputs("set format y \"%.4g\"\nplot ", g);
  int curves = 0;
  for (int si = 0; si < r->nsim; si++) {
    const cell *c = &r->cells[ci * r->nsim + si];
    if (!c->csv || c->state == CELL_NOT_RUN) continue;
    tb_table *t = tb_table_create();
    if (t && !tb_table_load(t, c->csv)) {
      const double *tt = tb_table_column(t, "t"), *x = tb_table_column(t, col);
      char data[4096];
      if (tt && x && !write_curve(data_path(r, si, data, sizeof data), tt, x, tb_table_rows(t))) {
        fputs(curves ? ", " : "", g);
        put_gp(g, data);
        fputs(" using 1:2 with lines lw 1.5 title ", g);
        put_gp(g, r->sims[si].m.name);
        curves++;
      }
    }
    tb_table_free(t);
  }
  fputs("\n", g);
  if (!curves) {
    fclose(g);
    for (int si = 0; si < r->nsim; si++) {
      char data[4096];
      remove(data_path(r, si, data, sizeof data));
    }
    return NULL;
  }
  return run_gnuplot(r, g, r->nsim, plot_id, why);
}

static bool reference_check(const tb_check_spec *k)
{
  return k->measure == TB_MEASURE_MAX_DEVIATION && !strcmp(k->expected, "reference");
}

/* The plots of case ci into p (room for 3 TB_CASE_MAX_CHECKS): the time
 * history of each checked column, the spectrum of each column a frequency
 * check reads, the difference from the reference of each column a
 * max-deviation check against the reference reads (each column once per
 * kind, in check order). */
static int case_plots(const tb_case_spec *s, plot *p)
{
  const char *cols[TB_CASE_MAX_CHECKS];
  int n = 0;
  const int nc = check_columns(s, cols);
  for (int k = 0; k < nc; k++) p[n++] = (plot){.kind = PLOT_HISTORY, .column = cols[k], .tolerance = NAN};
  for (int kind = PLOT_SPECTRUM; kind <= PLOT_DIFFERENCE; kind++)
    for (int k = 0; k < s->nchecks; k++) {
      const tb_check_spec *c = &s->checks[k];
      if (kind == PLOT_SPECTRUM ? c->measure != TB_MEASURE_FREQUENCY : !reference_check(c)) continue;
      bool seen = false;
      for (int i = 0; i < n; i++) seen |= p[i].kind == kind && !strcmp(p[i].column, c->column);
      if (!seen) p[n++] = (plot){.kind = kind, .column = c->column, .tolerance = kind == PLOT_DIFFERENCE ? c->tolerance : NAN};
    }
  return n;
}

static double *nan_array(int n)
{
  double *a = malloc((size_t)n * sizeof *a);
  for (int i = 0; a && i < n; i++) a[i] = NAN;
  return a;
}

/* A uniformly sampled record's interval (NAN: not uniform, as the
 * spectral checks require). */
static double uniform_dt(const double *t, size_t n)
{
  if (n < 16) return NAN;
  const double dt = (t[n - 1] - t[0]) / (double)(n - 1);
  for (size_t i = 1; i < n; i++)
    if (fabs(t[i] - t[i - 1] - dt) > 1e-6 * dt) return NAN;
  return dt;
}

/* The predicted lines of a spectrum plot: the expected values of the
 * frequency checks on its column, every simulator's (a bead-model
 * expectation is the record's), equal ones (1e-6) merged, in check order. */
static void predicted_lines(const tb_report *r, int ci, plot *p)
{
  const tb_case_spec *cs = tb_case_get(r->cases[ci]);
  p->nlines = 0;
  for (int k = 0; k < cs->nchecks; k++) {
    const tb_check_spec *ck = &cs->checks[k];
    if (ck->measure != TB_MEASURE_FREQUENCY || strcmp(ck->column, p->column)) continue;
    for (int si = 0; si < r->nsim; si++) {
      const tb_check_result *x = find_result(&r->cells[ci * r->nsim + si], ck->name);
      if (!x || !x->applicable || !(isfinite(x->expected) && x->expected > 0)) continue;
      int j = 0;
      while (j < p->nlines && fabs(p->line[j] - x->expected) > 1e-6 * x->expected) j++;
      if (j == p->nlines && j < MAX_LINES) {
        p->line[j] = x->expected;
        snprintf(p->line_names[j], sizeof p->line_names[j], "%s", ck->name);
        p->nlines++;
      } else if (j < p->nlines && !strstr(p->line_names[j], ck->name)) {
        const size_t l = strlen(p->line_names[j]);
        snprintf(p->line_names[j] + l, sizeof p->line_names[j] - l, ", %s", ck->name);
      }
    }
  }
}

/* The amplitude spectrum of the column in every simulator's record (the
 * compare library's, tb_spectrum_amplitude), log amplitude, the predicted
 * lines dashed; fills p's numbers; draws when gnuplot is there. */
static void plot_spectrum(tb_report *r, int ci, plot *p, int plot_id)
{
  const tb_case_spec *cs = tb_case_get(r->cases[ci]);
  p->why = "no record has this column, uniformly sampled";
  predicted_lines(r, ci, p);
  double top = 0;
  for (int j = 0; j < p->nlines; j++) top = fmax(top, p->line[j]);
  double *om[64] = {0}, *am[64] = {0};
  size_t nb[64] = {0};
  double xmax = INFINITY, ymax = 0;
  for (int si = 0; si < r->nsim && si < 64; si++) {
    const cell *c = &r->cells[ci * r->nsim + si];
    if (!c->csv || c->state == CELL_NOT_RUN) continue;
    tb_table *t = tb_table_create();
    if (t && !tb_table_load(t, c->csv)) {
      const double *tt = tb_table_column(t, "t"), *x = tb_table_column(t, p->column);
      const size_t n = tt && x ? rows_to_end(cs, t) : 0;
      const double dt = n ? uniform_dt(tt, n) : NAN;
      bool finite = isfinite(dt);
      for (size_t i = 0; finite && i < n; i++) finite = isfinite(x[i]);
      const size_t bins = finite ? tb_spectrum_amplitude_bins(n, SPECTRUM_PAD) : 0;
      if (bins && (om[si] = malloc(bins * sizeof(double))) && (am[si] = malloc(bins * sizeof(double))) &&
          !tb_spectrum_amplitude(x, n, dt, SPECTRUM_PAD, om[si], am[si])) {
        nb[si] = bins;
        p->bin[si] = 2 * M_PI / ((double)n * dt);
        /* the plot: up to twice the highest predicted line, within Nyquist */
        xmax = fmin(xmax, top > 0 ? fmin(2 * top, om[si][bins - 1]) : om[si][bins - 1]);
      }
    }
    tb_table_free(t);
  }
  /* each record's strongest line in the plot's band (above DC) */
  for (int si = 0; si < r->nsim && si < 64; si++) {
    size_t best = 0;
    for (size_t k = 1; k < nb[si] && om[si][k] <= xmax; k++)
      if (!best || am[si][k] > am[si][best]) best = k;
    if (!best) continue;
    p->peak[si] = om[si][best];
    ymax = fmax(ymax, am[si][best]);
    for (int j = 0; j < p->nlines; j++)
      if (isnan(p->nearest[si]) || fabs(p->line[j] - p->peak[si]) < fabs(p->nearest[si] - p->peak[si]))
        p->nearest[si] = p->line[j];
  }
  FILE *g = NULL;
  int curves = 0;
  if (r->gnuplot[0] && ymax > 0) {
    char title[512];
    snprintf(title, sizeof title, "amplitude spectrum of %s", p->column);
    g = plot_script(r, 340, title, "omega (rad/s)", "amplitude");
  }
  if (g) {
    const double ylo = ymax * 1e-7, yhi = ymax * 3;
    fprintf(g, "set key below\nset logscale y\nset format y \"%%.0e\"\nset format x \"%%.4g\"\nset xrange [0:%.9g]\n"
               "set yrange [%.9g:%.9g]\nplot ", xmax, ylo, yhi);
    for (int si = 0; si < r->nsim && si < 64; si++) {
      if (!nb[si] || isnan(p->peak[si])) continue;
      char data[4096];
      FILE *d = fopen(data_path(r, si, data, sizeof data), "w");
      if (!d) continue;
      /* at most PLOT_POINTS points: each bucket's largest (the lines are the peaks) */
      size_t last = 1;
      while (last < nb[si] && om[si][last] <= xmax) last++;
      const size_t step = last > PLOT_POINTS ? (last + PLOT_POINTS - 1) / PLOT_POINTS : 1;
      for (size_t b = 1; b < last; b += step) {
        size_t hi = b;
        for (size_t k = b; k < b + step && k < last; k++)
          if (am[si][k] > am[si][hi]) hi = k;
        fprintf(d, "%.9g %.9g\n", om[si][hi], fmax(am[si][hi], ylo));
      }
      if (fclose(d)) continue;
      fputs(curves ? ", " : "", g);
      put_gp(g, data);
      fputs(" using 1:2 with lines lw 1.5 title ", g);
      put_gp(g, r->sims[si].m.name);
      curves++;
    }
    for (int j = 0; j < p->nlines; j++) {
      char data[4096];
      FILE *d = fopen(data_path(r, r->nsim + j, data, sizeof data), "w");
      if (!d) continue;
      fprintf(d, "%.9g %.9g\n%.9g %.9g\n", p->line[j], ylo, p->line[j], yhi);
      if (fclose(d)) continue;
      char title[300];
      snprintf(title, sizeof title, "predicted: %s", p->line_names[j]);
      fputs(curves ? ", " : "", g);
      put_gp(g, data);
      fputs(" using 1:2 with lines dt 2 lw 1.5 lc rgb \"#333333\" title ", g);
      put_gp(g, title);
      curves++;
    }
    fputs("\n", g);
    p->svg = run_gnuplot(r, g, r->nsim + p->nlines, plot_id, &p->why);
  }
  for (int si = 0; si < 64; si++) free(om[si]), free(am[si]);
}

/* Each simulator's departure from the case's reference in the column
 * (tb_reference_difference), with the check's tolerance as a band. */
static void plot_difference(tb_report *r, int ci, plot *p, int plot_id)
{
  const tb_case_spec *cs = tb_case_get(r->cases[ci]);
  p->why = "no record has this column";
  FILE *g = NULL;
  if (r->gnuplot[0]) {
    char title[512];
    snprintf(title, sizeof title, "%s: difference from the reference", p->column);
    g = plot_script(r, 340, title, "t (s)", "(x - reference) / max |reference|");
    if (g) fputs("set format y \"%.2g\"\n", g);
  }
  char *cmd = NULL;
  size_t cmdlen = 0;
  FILE *pc = g ? open_memstream(&cmd, &cmdlen) : NULL;
  int curves = 0;
  double t_last = 0;
  for (int si = 0; si < r->nsim; si++) {
    const cell *c = &r->cells[ci * r->nsim + si];
    if (!c->csv || c->state == CELL_NOT_RUN) continue;
    tb_table *t = tb_table_create();
    if (t && !tb_table_load(t, c->csv)) {
      const double *tt = tb_table_column(t, "t"), *x = tb_table_column(t, p->column);
      const size_t n = tt && x ? rows_to_end(cs, t) : 0;
      double *d = n ? malloc(n * sizeof *d) : NULL;
      if (d && !tb_reference_difference(cs->id, p->column, tt, x, n, d)) {
        double dev = 0;
        for (size_t i = 0; i < n; i++)
          if (!isnan(d[i])) dev = fmax(dev, fabs(d[i]));
        p->deviation[si] = dev;
        t_last = fmax(t_last, tt[n - 1]);
        char data[4096];
        if (pc && !write_curve(data_path(r, si, data, sizeof data), tt, d, n)) {
          fputs(", ", pc);
          put_gp(pc, data);
          /* the simulator's colour of the other plots (the band is not a curve of theirs) */
          fprintf(pc, " using 1:2 with lines lw 1.5 lc %d title ", curves + 1);
          put_gp(pc, r->sims[si].m.name);
          curves++;
        }
      }
      free(d);
    }
    tb_table_free(t);
  }
  if (pc) fclose(pc);
  if (g && curves) {
    /* the band first, under the curves */
    char band[4096];
    FILE *b = fopen(data_path(r, r->nsim, band, sizeof band), "w");
    if (b) fprintf(b, "0 %.9g %.9g\n%.9g %.9g %.9g\n", -p->tolerance, p->tolerance, t_last, -p->tolerance,
                   p->tolerance), fclose(b);
    char title[128];
    snprintf(title, sizeof title, "tolerance +-%.3g", p->tolerance);
    fprintf(g, "set xrange [0:%.9g]\nplot ", t_last), put_gp(g, band);
    fputs(" using 1:2:3 with filledcurves fc rgb \"#c8dcf0\" fs solid 0.6 title ", g), put_gp(g, title);
    fputs(cmd, g), fputs("\n", g);
    p->svg = run_gnuplot(r, g, r->nsim + 1, plot_id, &p->why);
  } else if (g) {
    fclose(g);
    for (int si = 0; si <= r->nsim; si++) {
      char data[4096];
      remove(data_path(r, si, data, sizeof data));
    }
  }
  free(cmd);
}

/* ---- convergence studies and work-precision (tb_report_options.no_studies) ---- */

/* Quick studies (2.7 s, 1.3 s and 0.2 s of CPU): the bead model's
 * frequencies against the continuum's, error against beads (as the ctest
 * converge_longitudinal_fixed, its runs on the pool); the node chain's order in
 * beads over wg2's first 600 s (as the ctest converge_wg2_beads, at levels
 * a factor sqrt(2) apart: four differences, so the order has a standard
 * error), and the integration's order in rtol on wg3-massless (as
 * converge_wg3_massless_rtol, with bdf: its band is BDF's orders 3 to 5,
 * and auto runs adams on that impulse). */
typedef struct {
  const char *id;
  tb_study_axis axis;
  int count;
  double levels[5];
  double t_end;             /* NAN: the case's */
  int ncolumns;
  const char *columns[4];   /* none: the reference checks' columns */
  double expect_order, order_tolerance;
  int modes;                /* 1: the frequency checks' study in beads (tb_study_run), their errors
                               against the continuum's frequencies; 0: histories */
  const char *integrator;   /* NULL: the case's */
} study_spec;

static const study_spec study_specs[] = {
  {"modes-longitudinal-fixed", TB_STUDY_IN_BEADS, 3, {8, 16, 32}, NAN, 0, {NULL}, 2, 0.25, 1, NULL},
  {"wg2-bowed-tether", TB_STUDY_IN_BEADS, 5, {16, 23, 32, 45, 64}, 600, 4,
   {"line.theta", "line.phi", "subsatellite.x", "subsatellite.z"}, 2, 0.25, 0, NULL},
  {"wg3-massless", TB_STUDY_IN_RTOL, 4, {1e-7, 1e-9, 1e-11, 1e-13}, NAN, 0, {NULL}, 0.85, 0.15, 0, "bdf"},
};
#define NSTUDIES (int)(sizeof study_specs / sizeof study_specs[0])

struct study_result {
  tb_study *st;             /* NULL: skipped or failed (message) */
  char message[512];
  char *svg;
  const char *why;
  double cpu;
};

typedef struct {
  tb_study *st;
  const tb_case *c;
} modes_job;

static int modes_job_run(int index, tb_runner *runner, void *user)
{
  const modes_job *x = user;
  return tb_study_resolution(x->st, x->c, index, tb_runner_provide_record, tb_runner_provide_modes, runner) != 0;
}

/* The frequency study, its bead counts on the pool (the largest first);
 * whatever the threads, tb_study_end's results are tb_study_run's. */
static int run_modes_study(tb_study *st, const tb_case *c, const study_spec *sp, tb_runner *runner, int jobs)
{
  int beads[TB_STUDY_MAX_RESOLUTIONS], order[TB_STUDY_MAX_RESOLUTIONS];
  for (int q = 0; q < sp->count; q++) beads[q] = (int)sp->levels[q], order[q] = sp->count - 1 - q;
  modes_job x = {st, c};
  const tb_jobs pool = {.threads = jobs, .run = modes_job_run, .user = &x, .start_order = order};
  int rs = tb_study_begin(st, c, beads, sp->count);
  if (!rs && tb_runner_run_many(runner, sp->count, &pool)) return -1;
  if (!rs) rs = tb_study_end(st, sp->expect_order, sp->order_tolerance);
  return rs;
}

static void run_studies(tb_report *r, tb_runner *runner, int jobs)
{
  for (int k = 0; k < NSTUDIES; k++) {
    const study_spec *sp = &study_specs[k];
    study_result *sr = &r->studies[k];
    tb_case *c = tb_case_create();
    tb_study *st = tb_study_create();
    const clock_t c0 = clock();
    if (!c || !st) {
      snprintf(sr->message, sizeof sr->message, "out of memory");
    } else if (tb_case_load(c, sp->id) || tb_case_set_run(c, sp->integrator, NAN, sp->t_end, NAN)) {
      snprintf(sr->message, sizeof sr->message, "%s", tb_case_error(c));
    } else if (sp->modes && run_modes_study(st, c, sp, runner, jobs)) {
      snprintf(sr->message, sizeof sr->message, "%s", tb_study_error(st)[0] ? tb_study_error(st) : tb_runner_error(runner));
    } else if (!sp->modes && tb_study_run_histories(st, c, sp->axis, sp->levels, sp->count, sp->ncolumns ? sp->columns : NULL,
                                      sp->ncolumns, sp->expect_order, sp->order_tolerance, tb_runner_provide_record,
                                      runner, NULL, NULL)) {
      snprintf(sr->message, sizeof sr->message, "%s", tb_study_error(st));
    } else {
      sr->st = st;
      st = NULL;
    }
    sr->cpu = (double)(clock() - c0) / CLOCKS_PER_SEC;
    tb_study_free(st);
    tb_case_free(c);
  }
}

/* The fitted line through a column's successive differences: log d =
 * log C - p log N, C the least-squares intercept at the fitted slope (the
 * fit's own: the intercept is mean(log d) + p mean(log N)). */
static double fit_constant(const tb_study_history *h, tb_study_axis axis)
{
  double s = 0;
  const int m = h->count - 1;
  for (int i = 0; i < m; i++) {
    const double N = axis == TB_STUDY_IN_BEADS ? h->level[i] : 1 / h->level[i];
    s += log(h->difference[i]) + h->fit.order * log(N);
  }
  return exp(s / m);
}

static bool history_plotted(const tb_study_history *h)
{
  bool ok = h->fitted && isfinite(h->fit.order);
  for (int i = 0; ok && i + 1 < h->count; i++) ok = h->difference[i] > 0;
  return ok;
}

/* A frequency check of the study fitted against a value that does not
 * depend on N (the continuum's): its errors are plotted. */
static bool mode_plotted(const tb_study_mode *m)
{
  bool ok = m->fitted && isfinite(m->fit.order) && m->count > 1 && m->expected[0] == m->expected[m->count - 1];
  for (int i = 0; ok && i < m->count; i++) ok = m->measured[i] != m->expected[i];
  return ok;
}

static double mode_error(const tb_study_mode *m, int i) { return fabs(m->measured[i] - m->expected[i]) / fabs(m->expected[i]); }

/* A study plot's curve: points (data) and fitted line (fit) in colour lc,
 * the key naming the quantity and its order with its standard error. */
static void put_order_curve(FILE *g, const char *data, const char *fit, const char *name, const tb_convergence *c,
                            int lc, int *curves)
{
  char key[256];
  if (isnan(c->order_stderr)) snprintf(key, sizeof key, "%s: order %.3f", name, c->order);
  else snprintf(key, sizeof key, "%s: order %.3f +- %.3f", name, c->order, c->order_stderr);
  fprintf(g, "%s", *curves ? ", " : "");
  put_gp(g, data);
  fprintf(g, " using 1:2 with points pt 7 ps 1 lc %d title ", lc);
  put_gp(g, key);
  fputs(", ", g);
  put_gp(g, fit);
  fprintf(g, " using 1:2 with lines dt 2 lw 1.5 lc %d notitle", lc);
  ++*curves;
}

/* Ends a study plot: draws it, or with no curve drops its script and the
 * nd data files. */
static void end_study_plot(tb_report *r, FILE *g, int nd, int curves, int plot_id, study_result *sr)
{
  fputs("\n", g);
  if (!curves) {
    fclose(g);
    for (int i = 0; i < nd; i++) {
      char data[4096];
      remove(data_path(r, i, data, sizeof data));
    }
    return;
  }
  sr->svg = run_gnuplot(r, g, nd, plot_id, &sr->why);
}

/* Relative errors against beads, log-log, each with its fitted line. */
static void plot_modes_study(tb_report *r, int k, int plot_id)
{
  const study_spec *sp = &study_specs[k];
  study_result *sr = &r->studies[k];
  char title[256];
  snprintf(title, sizeof title, "%s: frequencies against beads", sp->id);
  FILE *g = plot_script(r, 380, title, "beads N", "|omega - omega continuum| / omega continuum");
  if (!g) return;
  fputs("set logscale xy\nset format y \"%.0e\"\nset key below\nset xtics (", g);
  for (int i = 0; i < sp->count; i++) fprintf(g, "%s\"%g\" %g", i ? ", " : "", sp->levels[i], sp->levels[i]);
  fprintf(g, ")\nset xrange [%g:%g]\nplot ", sp->levels[0] / 1.3, sp->levels[sp->count - 1] * 1.3);
  int curves = 0, nd = 0;
  for (int m = 0; m < tb_study_mode_count(sr->st); m++) {
    const tb_study_mode *sm = tb_study_mode_at(sr->st, m);
    if (!mode_plotted(sm)) continue;
    char data[4096], fit[4096];
    FILE *d = fopen(data_path(r, nd++, data, sizeof data), "w");
    FILE *f = fopen(data_path(r, nd++, fit, sizeof fit), "w");
    if (d && f) {
      /* log e = log C - p log N, C the least-squares intercept at the fitted slope */
      double lc = 0;
      for (int i = 0; i < sm->count; i++) lc += log(mode_error(sm, i)) + sm->fit.order * log((double)sm->beads[i]);
      lc /= sm->count;
      for (int i = 0; i < sm->count; i++) {
        fprintf(d, "%d %.9g\n", sm->beads[i], mode_error(sm, i));
        fprintf(f, "%d %.9g\n", sm->beads[i], exp(lc) * pow(sm->beads[i], -sm->fit.order));
      }
    }
    if (d) fclose(d);
    if (f) fclose(f);
    if (d && f) put_order_curve(g, data, fit, sm->name, &sm->fit, m + 1, &curves);
  }
  end_study_plot(r, g, nd, curves, plot_id, sr);
}

/* Successive differences (over each column's max |x|) against the
 * resolution, log-log, each with its fitted line; the order in the key. */
static void plot_study(tb_report *r, int k, int plot_id)
{
  const study_spec *sp = &study_specs[k];
  study_result *sr = &r->studies[k];
  sr->why = sr->st ? "no column has an order to draw" : sr->message;
  if (!sr->st) return;
  if (!r->gnuplot[0]) {
    sr->why = "gnuplot was not found on PATH (install gnuplot-nox)";
    return;
  }
  if (sp->modes) {
    plot_modes_study(r, k, plot_id);
    return;
  }
  char title[256];
  snprintf(title, sizeof title, "%s: self-convergence in %s", sp->id, sp->axis == TB_STUDY_IN_BEADS ? "beads" : "rtol");
  FILE *g = plot_script(r, 380, title, sp->axis == TB_STUDY_IN_BEADS ? "beads N" : "rtol",
                        "max |x - x previous| / max |x|");
  if (!g) return;
  fputs("set logscale xy\nset format y \"%.0e\"\nset key below\n", g);
  if (sp->axis == TB_STUDY_IN_RTOL) /* finer to the right, as in beads; the differences at levels 0 .. count - 2 */
    fprintf(g, "set xrange [%g:%g]\nset format x \"%%.0e\"\n", sp->levels[0] * 3, sp->levels[sp->count - 2] / 3);
  else fputs("set xtics (", g);
  for (int i = 0; sp->axis == TB_STUDY_IN_BEADS && i < sp->count; i++)
    fprintf(g, "%s\"%g\" %g", i ? ", " : "", sp->levels[i], sp->levels[i]);
  if (sp->axis == TB_STUDY_IN_BEADS)
    fprintf(g, ")\nset xrange [%g:%g]\n", sp->levels[0] / 1.3, sp->levels[sp->count - 1] * 1.3);
  fputs("plot ", g);
  int curves = 0, nd = 0;
  for (int h = 0; h < tb_study_history_count(sr->st); h++) {
    const tb_study_history *sh = tb_study_history_at(sr->st, h);
    if (!history_plotted(sh)) continue;
    const double scale = sh->scale > 0 ? sh->scale : 1;
    char data[4096], fit[4096];
    FILE *d = fopen(data_path(r, nd++, data, sizeof data), "w");
    FILE *f = fopen(data_path(r, nd++, fit, sizeof fit), "w");
    if (d && f) {
      const double C = fit_constant(sh, sp->axis);
      for (int i = 0; i + 1 < sh->count; i++) {
        const double N = sp->axis == TB_STUDY_IN_BEADS ? sh->level[i] : 1 / sh->level[i];
        fprintf(d, "%.9g %.9g\n", sh->level[i], sh->difference[i] / scale);
        fprintf(f, "%.9g %.9g\n", sh->level[i], C * pow(N, -sh->fit.order) / scale);
      }
    }
    if (d) fclose(d);
    if (f) fclose(f);
    if (d && f) put_order_curve(g, data, fit, sh->column, &sh->fit, h + 1, &curves);
  }
  end_study_plot(r, g, nd, curves, plot_id, sr);
}

/* Work-precision: one small case (wg3-massless, one orbit) with each
 * integrator at a few rtols, the error against a bdf run at 1e-13: the
 * largest over its reference checks' columns of max_t |x - x tight| /
 * max |x tight|. */
static const char *const wp_integrators[] = {"bdf", "adams", "erk", "dirk"};
static const double wp_rtols[] = {1e-6, 1e-8, 1e-10};
#define WP_CASE "wg3-massless"
#define WP_TIGHT 1e-13
#define WP_NI (int)(sizeof wp_integrators / sizeof wp_integrators[0])
#define WP_NR (int)(sizeof wp_rtols / sizeof wp_rtols[0])

struct work_precision {
  double error[WP_NI][WP_NR], cpu[WP_NI][WP_NR];
  long steps[WP_NI][WP_NR];
  char message[512];        /* "" when measured */
  char *svg;
  const char *why;
};

static int wp_run(tb_report *r, tb_runner *runner, const tb_case *base, const char *integrator, double rtol,
                  tb_table *out, tb_run_stats *stats)
{
  char path[4096];
  snprintf(path, sizeof path, "%s/work-precision.csv", r->tmpdir);
  tb_case *c = tb_case_create();
  int s = !c || tb_case_copy(c, base) || tb_case_set_run(c, integrator, rtol, NAN, NAN);
  if (!s) s = tb_runner_simulate(runner, c, path, stats);
  if (s) snprintf(r->wp->message, sizeof r->wp->message, "%s %s rtol %g: %s", WP_CASE, integrator, rtol,
                  c ? tb_runner_error(runner) : "out of memory");
  if (!s && tb_table_load(out, path)) {
    s = 1;
    snprintf(r->wp->message, sizeof r->wp->message, "%s", tb_table_error(out));
  }
  remove(path);
  tb_case_free(c);
  return s;
}

static void run_work_precision(tb_report *r, tb_runner *runner)
{
  work_precision *wp = r->wp;
  tb_case *c = tb_case_create();
  tb_table *tight = tb_table_create(), *t = tb_table_create();
  tb_run_stats st = {0};
  if (!c || !tight || !t) snprintf(wp->message, sizeof wp->message, "out of memory");
  else if (tb_case_load(c, WP_CASE)) snprintf(wp->message, sizeof wp->message, "%s", tb_case_error(c));
  else if (!wp_run(r, runner, c, "bdf", WP_TIGHT, tight, &st)) {
    const tb_case_spec *cs = tb_case_get(c);
    for (int i = 0; i < WP_NI && !wp->message[0]; i++)
      for (int k = 0; k < WP_NR && !wp->message[0]; k++) {
        if (wp_run(r, runner, c, wp_integrators[i], wp_rtols[k], t, &st)) break;
        double err = 0;
        for (int q = 0; q < cs->nchecks; q++) {
          if (!reference_check(&cs->checks[q])) continue;
          const double *a = tb_table_column(t, cs->checks[q].column), *b = tb_table_column(tight, cs->checks[q].column);
          const size_t n = tb_table_rows(t) < tb_table_rows(tight) ? tb_table_rows(t) : tb_table_rows(tight);
          double d = 0, scale = 0;
          for (size_t j = 0; a && b && j < n; j++) d = fmax(d, fabs(a[j] - b[j])), scale = fmax(scale, fabs(b[j]));
          err = fmax(err, scale > 0 ? d / scale : d);
        }
        wp->error[i][k] = err;
        wp->cpu[i][k] = st.cpu_seconds;
        wp->steps[i][k] = st.steps;
      }
  }
  tb_table_free(t);
  tb_table_free(tight);
  tb_case_free(c);
}

static void plot_work_precision(tb_report *r, int plot_id)
{
  work_precision *wp = r->wp;
  wp->why = wp->message[0] ? wp->message : "gnuplot was not found on PATH (install gnuplot-nox)";
  if (wp->message[0] || !r->gnuplot[0]) return;
  FILE *g = plot_script(r, 380, "work-precision: " WP_CASE ", one orbit", "CPU seconds",
                        "error against bdf at rtol 1e-13");
  if (!g) return;
  fputs("set key below\nset logscale xy\nset format y \"%.0e\"\nset format x \"%.2g\"\nplot ", g);
  int nd = 0;
  for (int i = 0; i < WP_NI; i++) {
    char data[4096];
    FILE *d = fopen(data_path(r, nd++, data, sizeof data), "w");
    if (!d) continue;
    for (int k = 0; k < WP_NR; k++)
      if (wp->error[i][k] > 0 && wp->cpu[i][k] > 0) fprintf(d, "%.9g %.9g\n", wp->cpu[i][k], wp->error[i][k]);
    fclose(d);
    fputs(i ? ", " : "", g);
    put_gp(g, data);
    fputs(" using 1:2 with linespoints pt 7 lw 1.5 title ", g);
    put_gp(g, wp_integrators[i]);
  }
  fputs("\n", g);
  wp->svg = run_gnuplot(r, g, nd, plot_id, &wp->why);
}

/* ---- the documents ---- */

static const char css[] =
  "body{font-family:sans-serif;margin:1.5em auto;max-width:1150px;color:#222;line-height:1.4}"
  "table{border-collapse:collapse;margin:.6em 0}th,td{border:1px solid #bbb;padding:.2em .5em;text-align:left}"
  "th{background:#eee}td.n{text-align:right;font-family:monospace}"
  ".pass{background:#d8f0d8}.fail{background:#f6c8c8}.error{background:#f6e0b0}.notrun{background:#e4e4e4;color:#555}"
  "h2{border-bottom:2px solid #ccc;margin-top:2em}figure{margin:.8em 0}svg{max-width:100%;height:auto}"
  ".noplot{border:1px dashed #999;padding:1em;color:#555}.timing{background:#f4f4ff;padding:.5em 1em}"
  "code{background:#f2f2f2}table.attributes td,table.attributes th{padding:.15em .3em;font-size:90%;text-align:center}"
  "ul.key{columns:2;font-size:90%}";

static const char *cell_class(int state)
{
  static const char *const c[] = {"pass", "fail", "error", "notrun"};
  return c[state];
}

static const char *interactive_word(int v) { return v < 0 ? "-" : v ? "yes" : "no"; }

static void manifest_fields(const tb_manifest *m, const char **names, const char **values, int *n, char *cpu,
                            size_t cpulen)
{
  int k = 0;
  if (m->cpu_measured) snprintf(cpu, cpulen, "measured (see Timing)");
  else if (isnan(m->cpu_per_orbit)) snprintf(cpu, cpulen, "-");
  else snprintf(cpu, cpulen, "%.6g", m->cpu_per_orbit);
#define F(label, v) (names[k] = (label), values[k] = (v), k++)
  F("institute", m->institute);
  F("features", m->features);
  F("derived from", m->derived_from);
  F("stage", m->stage);
  F("language", m->language);
  F("availability", m->availability);
  F("outputs", m->outputs);
  F("interactive", interactive_word(m->interactive));
  F("documentation", m->documentation);
  F("CPU s per orbit, 10 masses", cpu);
  F("category", m->category);
#undef F
  *n = k;
}

static const char *attribute_mark(const tb_manifest *m, int a)
{
  const tb_manifest_attribute *at = tb_manifest_attribute_at(a);
  const int v = m->attributes[a];
  if (at->graded) return v == 2 ? "C" : v == 1 ? "S" : "";
  return v ? "x" : "";
}

/* ---- the new sections, in the three documents ---- */

static const char *study_axis_word(const study_spec *sp) { return sp->axis == TB_STUDY_IN_BEADS ? "beads" : "rtol"; }

/* "16, 32, 64" or "1e-07, 1e-09, ..." */
static void study_levels(const study_spec *sp, char *buf, size_t n)
{
  size_t o = 0;
  buf[0] = 0;
  for (int i = 0; i < sp->count && o < n; i++) o += (size_t)snprintf(buf + o, n - o, "%s%g", i ? ", " : "", sp->levels[i]);
}

static void html_plot(const tb_report *r, FILE *f, const plot *p)
{
  char b1[64], b2[64], b3[64], b4[64];
  fprintf(f, "<figure class=\"plot %s\">\n", plot_kinds[p->kind]);
  if (p->svg) fputs(p->svg, f);
  else
    fputs("<p class=\"noplot\">plot of ", f), put_html(f, p->column),
      fputs(p->kind == PLOT_HISTORY ? "" : p->kind == PLOT_SPECTRUM ? " (spectrum)" : " (difference)", f),
      fputs(" not drawn: ", f), put_html(f, p->why), fputs("</p>", f);
  fputs("\n<figcaption>", f), put_html(f, p->column);
  if (p->kind == PLOT_HISTORY) fputs(" against t, every simulator", f);
  else if (p->kind == PLOT_SPECTRUM)
    fputs(": amplitude spectrum (Hann window, zero-padded), every simulator; dashed: the lines the frequency checks "
          "predict", f);
  else fputs(" minus the reference output, over the reference's largest |value|, every simulator; the band: the "
             "check's tolerance", f);
  fputs("</figcaption>\n</figure>\n", f);
  if (p->kind == PLOT_SPECTRUM) {
    fputs("<p class=\"lines\">predicted lines (rad/s):", f);
    for (int j = 0; j < p->nlines; j++)
      fputs(j ? "; " : " ", f), put_html(f, p->line_names[j]), fprintf(f, " %s", num(b1, sizeof b1, p->line[j]));
    fputs(p->nlines ? "</p>\n" : " none</p>\n", f);
    fputs("<table class=\"spectrum\">\n<tr><th>simulator</th><th>strongest line (rad/s)</th><th>nearest predicted "
          "(rad/s)</th><th>offset (record bins)</th><th>record bin 2&pi;/T (rad/s)</th></tr>\n", f);
    for (int s = 0; s < r->nsim; s++) {
      if (isnan(p->peak[s])) continue;
      fputs("<tr><td>", f), put_html(f, r->sims[s].m.name);
      fprintf(f, "</td><td class=\"n\">%s</td><td class=\"n\">%s</td><td class=\"n\">%s</td><td class=\"n\">%s</td></tr>\n",
              num(b1, sizeof b1, p->peak[s]), num(b2, sizeof b2, p->nearest[s]),
              num(b3, sizeof b3, (p->peak[s] - p->nearest[s]) / p->bin[s]), num(b4, sizeof b4, p->bin[s]));
    }
    fputs("</table>\n", f);
  } else if (p->kind == PLOT_DIFFERENCE) {
    fputs("<table class=\"difference\">\n<tr><th>simulator</th><th>max |x - reference| / max |reference|</th>"
          "<th>tolerance</th><th>band</th></tr>\n", f);
    for (int s = 0; s < r->nsim; s++) {
      if (isnan(p->deviation[s])) continue;
      const bool in = p->deviation[s] <= p->tolerance;
      fputs("<tr><td>", f), put_html(f, r->sims[s].m.name);
      fprintf(f, "</td><td class=\"n\">%s</td><td class=\"n\">%s</td><td class=\"%s\">%s</td></tr>\n",
              num(b1, sizeof b1, p->deviation[s]), num(b2, sizeof b2, p->tolerance), in ? "pass" : "fail",
              in ? "within" : "exceeds");
    }
    fputs("</table>\n", f);
  }
}

/* A frequency study's table: each check's relative error per bead count,
 * the order and the Richardson value (as converge prints them). */
static void html_modes_study(FILE *f, const study_spec *sp, const study_result *sr)
{
  char b1[64], b2[64], b3[64];
  fputs("<table class=\"study\">\n<tr><th>check</th><th>expected from</th>", f);
  for (int i = 0; i < sp->count; i++) fprintf(f, "<th>error, N = %g</th>", sp->levels[i]);
  fputs("<th>order</th><th>&plusmn;</th><th>Richardson (rad/s)</th><th>result</th></tr>\n", f);
  for (int m = 0; m < tb_study_mode_count(sr->st); m++) {
    const tb_study_mode *sm = tb_study_mode_at(sr->st, m);
    fputs("<tr><td>", f), put_html(f, sm->name), fputs("</td><td>", f), put_html(f, sm->expected_from), fputs("</td>", f);
    for (int i = 0; i < sm->count; i++) fprintf(f, "<td class=\"n\">%s</td>", num(b1, sizeof b1, mode_error(sm, i)));
    fprintf(f, "<td class=\"n\">%s</td><td class=\"n\">%s</td><td class=\"n\">%s</td><td class=\"%s\">%s</td></tr>\n",
            sm->fitted ? num(b1, sizeof b1, sm->fit.order) : "-", sm->fitted ? num(b2, sizeof b2, sm->fit.order_stderr) : "-",
            sm->fitted ? num(b3, sizeof b3, sm->fit.extrapolated) : "-", sm->order_ok ? "pass" : "fail",
            sm->every_n ? (sm->order_ok ? "passes at every N" : "FAILS at some N")
                        : sm->order_ok ? "as expected" : "NOT as expected");
  }
  fputs("</table>\n", f);
}

static void html_studies(const tb_report *r, FILE *f)
{
  char b1[64], b2[64], b3[64], levels[256];
  fputs("<h2 id=\"studies\">Convergence studies</h2>\n", f);
  if (!r->studies) {
    fputs("<p>Not run (<code>--no-studies</code>).</p>\n", f);
    return;
  }
  fputs("<p>Self-convergence of the suite's simulator (<code>tetherbench converge</code>): each column's largest "
        "difference between successive resolutions, d, over its largest |value|, and the order p fitted to d ~ N^-p "
        "(N: beads, or 1/rtol) with its standard error; for the frequency checks, each check's error against the "
        "continuum's frequency (a bead-model check, exact at every N, must pass at every N instead).</p>\n", f);
  for (int k = 0; k < NSTUDIES; k++) {
    const study_spec *sp = &study_specs[k];
    const study_result *sr = &r->studies[k];
    study_levels(sp, levels, sizeof levels);
    fprintf(f, "<h3 id=\"study-%s-%s\">%s in %s</h3>\n<p>%s: %s", sp->id, study_axis_word(sp), sp->id,
            study_axis_word(sp), study_axis_word(sp), levels);
    if (isfinite(sp->t_end)) fprintf(f, "; t_end %g s", sp->t_end);
    if (sp->integrator) fprintf(f, "; integrator %s", sp->integrator);
    fprintf(f, "; expected order %g &plusmn; %g.</p>\n", sp->expect_order, sp->order_tolerance);
    if (!sr->st) {
      fputs("<p class=\"error\">the study could not be made: ", f), put_html(f, sr->message), fputs("</p>\n", f);
      continue;
    }
    if (sp->modes) html_modes_study(f, sp, sr);
    else {
    fputs("<table class=\"study\">\n<tr><th>column</th>", f);
    for (int i = 0; i + 1 < sp->count; i++) fprintf(f, "<th>d(%g, %g)</th>", sp->levels[i], sp->levels[i + 1]);
    fputs("<th>order</th><th>&plusmn;</th><th>finest error (Richardson)</th><th>result</th></tr>\n", f);
    for (int h = 0; h < tb_study_history_count(sr->st); h++) {
      const tb_study_history *sh = tb_study_history_at(sr->st, h);
      const double scale = sh->scale > 0 ? sh->scale : 1;
      fputs("<tr><td>", f), put_html(f, sh->column), fputs("</td>", f);
      for (int i = 0; i + 1 < sh->count; i++) fprintf(f, "<td class=\"n\">%s</td>", num(b1, sizeof b1, sh->difference[i] / scale));
      fprintf(f, "<td class=\"n\">%s</td><td class=\"n\">%s</td><td class=\"n\">%s</td><td class=\"%s\">%s</td></tr>\n",
              sh->fitted ? num(b1, sizeof b1, sh->fit.order) : "-", sh->fitted ? num(b2, sizeof b2, sh->fit.order_stderr) : "-",
              sh->fitted ? num(b3, sizeof b3, sh->fit.extrap_error / scale) : "-", sh->order_ok ? "pass" : "fail",
              sh->order_ok ? "as expected" : "NOT as expected");
    }
    fputs("</table>\n", f);
    }
    fputs("<figure class=\"plot convergence\">\n", f);
    if (sr->svg) fputs(sr->svg, f);
    else fputs("<p class=\"noplot\">plot of the study not drawn: ", f), put_html(f, sr->why), fputs("</p>", f);
    fputs(sp->modes ? "\n<figcaption>each frequency's error against beads, log-log; dashed: the fitted order</figcaption>\n"
                      "</figure>\n"
                    : "\n<figcaption>successive differences against the resolution, log-log; dashed: the fitted order"
                      "</figcaption>\n</figure>\n", f);
  }
}

static void html_work_precision(const tb_report *r, FILE *f)
{
  char b1[64], b2[64];
  if (!r->wp) {
    fputs("<p>Work-precision: not run (<code>--no-studies</code>).</p>\n", f);
    return;
  }
  const work_precision *wp = r->wp;
  fputs("<h3 id=\"work-precision\">Work-precision</h3>\n<p>" WP_CASE " (one orbit) with each integrator at a few "
        "rtols: the error is the largest over the reference checks' columns of max |x - x tight| / max |x tight|, x "
        "tight from bdf at rtol 1e-13; CPU seconds of one run.</p>\n", f);
  if (wp->message[0]) {
    fputs("<p class=\"error\">not measured: ", f), put_html(f, wp->message), fputs("</p>\n", f);
    return;
  }
  fputs("<table class=\"work-precision\">\n<tr><th>integrator</th><th>rtol</th><th>error</th><th>CPU s</th>"
        "<th>steps</th></tr>\n", f);
  for (int i = 0; i < WP_NI; i++)
    for (int k = 0; k < WP_NR; k++)
      fprintf(f, "<tr><td>%s</td><td class=\"n\">%g</td><td class=\"n\">%s</td><td class=\"n\">%s</td>"
              "<td class=\"n\">%ld</td></tr>\n", wp_integrators[i], wp_rtols[k], num(b1, sizeof b1, wp->error[i][k]),
              num(b2, sizeof b2, wp->cpu[i][k]), wp->steps[i][k]);
  fputs("</table>\n<figure class=\"plot work-precision\">\n", f);
  if (wp->svg) fputs(wp->svg, f);
  else fputs("<p class=\"noplot\">plot of work-precision not drawn: ", f), put_html(f, wp->why), fputs("</p>", f);
  fputs("\n<figcaption>error against CPU seconds, log-log, one curve per integrator</figcaption>\n</figure>\n", f);
}

static void md_plot(const tb_report *r, FILE *f, const plot *p)
{
  char b1[64], b2[64], b3[64], b4[64];
  if (!p->svg)
    fputs("\nplot of ", f), put_md(f, p->column),
      fputs(p->kind == PLOT_HISTORY ? "" : p->kind == PLOT_SPECTRUM ? " (spectrum)" : " (difference)", f),
      fputs(" not drawn: ", f), put_md(f, p->why), fputs("\n", f);
  if (p->kind == PLOT_SPECTRUM) {
    fputs("\nSpectrum of ", f), put_md(f, p->column), fputs(", predicted lines (rad/s):", f);
    for (int j = 0; j < p->nlines; j++)
      fputs(j ? "; " : " ", f), put_md(f, p->line_names[j]), fprintf(f, " %s", num(b1, sizeof b1, p->line[j]));
    fputs(p->nlines ? "\n" : " none\n", f);
    fputs("\n| simulator | strongest line (rad/s) | nearest predicted (rad/s) | offset (record bins) | record bin (rad/s) |\n"
          "|---|---|---|---|---|\n", f);
    for (int s = 0; s < r->nsim; s++) {
      if (isnan(p->peak[s])) continue;
      fputs("| ", f), put_md(f, r->sims[s].m.name);
      fprintf(f, " | %s | %s | %s | %s |\n", num(b1, sizeof b1, p->peak[s]), num(b2, sizeof b2, p->nearest[s]),
              num(b3, sizeof b3, (p->peak[s] - p->nearest[s]) / p->bin[s]), num(b4, sizeof b4, p->bin[s]));
    }
  } else if (p->kind == PLOT_DIFFERENCE) {
    fputs("\nDifference of ", f), put_md(f, p->column), fputs(" from the reference:\n\n| simulator | max \\|x - "
                                                            "reference\\| / max \\|reference\\| | tolerance | band |\n|---|---|---|---|\n", f);
    for (int s = 0; s < r->nsim; s++) {
      if (isnan(p->deviation[s])) continue;
      fputs("| ", f), put_md(f, r->sims[s].m.name);
      fprintf(f, " | %s | %s | %s |\n", num(b1, sizeof b1, p->deviation[s]), num(b2, sizeof b2, p->tolerance),
              p->deviation[s] <= p->tolerance ? "within" : "exceeds");
    }
  }
}

static void md_studies(const tb_report *r, FILE *f)
{
  char b1[64], b2[64], b3[64], levels[256];
  fputs("\n## Convergence studies\n", f);
  if (!r->studies) {
    fputs("\nNot run (--no-studies).\n", f);
    return;
  }
  for (int k = 0; k < NSTUDIES; k++) {
    const study_spec *sp = &study_specs[k];
    const study_result *sr = &r->studies[k];
    study_levels(sp, levels, sizeof levels);
    fprintf(f, "\n### %s in %s\n\n%s: %s", sp->id, study_axis_word(sp), study_axis_word(sp), levels);
    if (isfinite(sp->t_end)) fprintf(f, "; t\\_end %g s", sp->t_end);
    if (sp->integrator) fprintf(f, "; integrator %s", sp->integrator);
    fprintf(f, "; expected order %g +- %g.\n", sp->expect_order, sp->order_tolerance);
    if (!sr->st) {
      fputs("\nthe study could not be made: ", f), put_md(f, sr->message), fputs("\n", f);
      continue;
    }
    if (sp->modes) {
      fputs("\n| check | expected from |", f);
      for (int i = 0; i < sp->count; i++) fprintf(f, " error, N = %g |", sp->levels[i]);
      fputs(" order | +- | Richardson (rad/s) | result |\n|---|---|", f);
      for (int i = 0; i < sp->count; i++) fputs("---|", f);
      fputs("---|---|---|---|\n", f);
      for (int m = 0; m < tb_study_mode_count(sr->st); m++) {
        const tb_study_mode *sm = tb_study_mode_at(sr->st, m);
        fputs("| ", f), put_md(f, sm->name), fputs(" | ", f), put_md(f, sm->expected_from), fputs(" |", f);
        for (int i = 0; i < sm->count; i++) fprintf(f, " %s |", num(b1, sizeof b1, mode_error(sm, i)));
        fprintf(f, " %s | %s | %s | %s |\n", sm->fitted ? num(b1, sizeof b1, sm->fit.order) : "-",
                sm->fitted ? num(b2, sizeof b2, sm->fit.order_stderr) : "-",
                sm->fitted ? num(b3, sizeof b3, sm->fit.extrapolated) : "-",
                sm->every_n ? (sm->order_ok ? "passes at every N" : "FAILS at some N")
                            : sm->order_ok ? "as expected" : "NOT as expected");
      }
      if (!sr->svg) fputs("\nplot of the study not drawn: ", f), put_md(f, sr->why), fputs("\n", f);
      continue;
    }
    fputs("\n| column |", f);
    for (int i = 0; i + 1 < sp->count; i++) fprintf(f, " d(%g, %g) |", sp->levels[i], sp->levels[i + 1]);
    fputs(" order | +- | finest error (Richardson) | result |\n|---|", f);
    for (int i = 0; i + 1 < sp->count; i++) fputs("---|", f);
    fputs("---|---|---|---|\n", f);
    for (int h = 0; h < tb_study_history_count(sr->st); h++) {
      const tb_study_history *sh = tb_study_history_at(sr->st, h);
      const double scale = sh->scale > 0 ? sh->scale : 1;
      fputs("| ", f), put_md(f, sh->column), fputs(" |", f);
      for (int i = 0; i + 1 < sh->count; i++) fprintf(f, " %s |", num(b1, sizeof b1, sh->difference[i] / scale));
      fprintf(f, " %s | %s | %s | %s |\n", sh->fitted ? num(b1, sizeof b1, sh->fit.order) : "-",
              sh->fitted ? num(b2, sizeof b2, sh->fit.order_stderr) : "-",
              sh->fitted ? num(b3, sizeof b3, sh->fit.extrap_error / scale) : "-",
              sh->order_ok ? "as expected" : "NOT as expected");
    }
    if (!sr->svg) fputs("\nplot of the study not drawn: ", f), put_md(f, sr->why), fputs("\n", f);
  }
}

static void md_work_precision(const tb_report *r, FILE *f)
{
  char b1[64], b2[64];
  if (!r->wp) {
    fputs("\nWork-precision: not run (--no-studies).\n", f);
    return;
  }
  const work_precision *wp = r->wp;
  fputs("\n### Work-precision\n\n" WP_CASE " (one orbit); error against bdf at rtol 1e-13.\n", f);
  if (wp->message[0]) {
    fputs("\nnot measured: ", f), put_md(f, wp->message), fputs("\n", f);
    return;
  }
  fputs("\n| integrator | rtol | error | CPU s | steps |\n|---|---|---|---|---|\n", f);
  for (int i = 0; i < WP_NI; i++)
    for (int k = 0; k < WP_NR; k++)
      fprintf(f, "| %s | %g | %s | %s | %ld |\n", wp_integrators[i], wp_rtols[k], num(b1, sizeof b1, wp->error[i][k]),
              num(b2, sizeof b2, wp->cpu[i][k]), wp->steps[i][k]);
  if (!wp->svg) fputs("\nplot of work-precision not drawn: ", f), put_md(f, wp->why), fputs("\n", f);
}

static void json_plot(const tb_report *r, FILE *f, const plot *p)
{
  fputs("{\"column\":", f), put_json(f, p->column);
  fprintf(f, ",\"kind\":\"%s\",\"drawn\":%s", plot_kinds[p->kind], p->svg ? "true" : "false");
  if (p->kind == PLOT_SPECTRUM) {
    fputs(",\"lines\":[", f);
    for (int j = 0; j < p->nlines; j++)
      fputs(j ? ",{\"checks\":" : "{\"checks\":", f), put_json(f, p->line_names[j]), fputs(",\"omega\":", f),
        json_number(f, p->line[j]), fputc('}', f);
    fputs("],\"simulators\":[", f);
    for (int s = 0, n = 0; s < r->nsim; s++) {
      if (isnan(p->peak[s])) continue;
      fputs(n++ ? ",{\"simulator\":" : "{\"simulator\":", f), put_json(f, r->sims[s].m.name);
      fputs(",\"peak_omega\":", f), json_number(f, p->peak[s]);
      fputs(",\"nearest_line\":", f), json_number(f, p->nearest[s]);
      fputs(",\"record_bin\":", f), json_number(f, p->bin[s]);
      fputs(",\"offset_bins\":", f), json_number(f, (p->peak[s] - p->nearest[s]) / p->bin[s]);
      fputc('}', f);
    }
    fputc(']', f);
  } else if (p->kind == PLOT_DIFFERENCE) {
    fputs(",\"tolerance\":", f), json_number(f, p->tolerance);
    fputs(",\"simulators\":[", f);
    for (int s = 0, n = 0; s < r->nsim; s++) {
      if (isnan(p->deviation[s])) continue;
      fputs(n++ ? ",{\"simulator\":" : "{\"simulator\":", f), put_json(f, r->sims[s].m.name);
      fputs(",\"max_deviation\":", f), json_number(f, p->deviation[s]);
      fprintf(f, ",\"within\":%s}", p->deviation[s] <= p->tolerance ? "true" : "false");
    }
    fputc(']', f);
  }
  fputc('}', f);
}

static void json_studies(const tb_report *r, FILE *f)
{
  fputs(",\n\"studies\":[", f);
  for (int k = 0; r->studies && k < NSTUDIES; k++) {
    const study_spec *sp = &study_specs[k];
    const study_result *sr = &r->studies[k];
    fputs(k ? ",\n{\"case\":" : "\n{\"case\":", f), put_json(f, sp->id);
    fprintf(f, ",\"axis\":\"%s\",\"levels\":[", study_axis_word(sp));
    for (int i = 0; i < sp->count; i++) fputs(i ? "," : "", f), json_number(f, sp->levels[i]);
    fputs("],\"t_end\":", f), json_number(f, sp->t_end);
    fputs(",\"expected_order\":", f), json_number(f, sp->expect_order);
    fputs(",\"order_tolerance\":", f), json_number(f, sp->order_tolerance);
    fprintf(f, ",\"drawn\":%s", sr->svg ? "true" : "false");
    if (!sr->st) {
      fputs(",\"message\":", f), put_json(f, sr->message), fputs(sp->modes ? ",\"modes\":[]}" : ",\"columns\":[]}", f);
      continue;
    }
    if (sp->modes) {
      /* converge --json's members */
      fputs(",\"modes\":[", f);
      for (int m = 0; m < tb_study_mode_count(sr->st); m++) {
        const tb_study_mode *sm = tb_study_mode_at(sr->st, m);
        fputs(m ? ",{\"name\":" : "{\"name\":", f), put_json(f, sm->name);
        fputs(",\"expected_from\":", f), put_json(f, sm->expected_from);
        fputs(",\"per_beads\":[", f);
        for (int i = 0; i < sm->count; i++) {
          fprintf(f, "%s{\"beads\":%d,\"measured\":", i ? "," : "", sm->beads[i]);
          json_number(f, sm->measured[i]);
          fputs(",\"expected\":", f), json_number(f, sm->expected[i]);
          fputs(",\"error\":", f), json_number(f, mode_error(sm, i));
          fprintf(f, ",\"passed\":%s}", sm->passed[i] ? "true" : "false");
        }
        fputs("],\"order\":", f), json_number(f, sm->fitted ? sm->fit.order : NAN);
        fputs(",\"order_stderr\":", f), json_number(f, sm->fitted ? sm->fit.order_stderr : NAN);
        fputs(",\"extrapolated\":", f), json_number(f, sm->fitted ? sm->fit.extrapolated : NAN);
        fputs(",\"extrapolation_error\":", f), json_number(f, sm->fitted ? sm->fit.extrap_error : NAN);
        fprintf(f, ",\"plotted\":%s,\"passed\":%s}", mode_plotted(sm) ? "true" : "false", sm->order_ok ? "true" : "false");
      }
      fputs("]}", f);
      continue;
    }
    fputs(",\"columns\":[", f);
    for (int h = 0; h < tb_study_history_count(sr->st); h++) {
      const tb_study_history *sh = tb_study_history_at(sr->st, h);
      fputs(h ? ",{\"column\":" : "{\"column\":", f), put_json(f, sh->column);
      fputs(",\"differences\":[", f);
      for (int i = 0; i + 1 < sh->count; i++) fputs(i ? "," : "", f), json_number(f, sh->difference[i]);
      fputs("],\"scale\":", f), json_number(f, sh->scale);
      fputs(",\"order\":", f), json_number(f, sh->fitted ? sh->fit.order : NAN);
      fputs(",\"order_stderr\":", f), json_number(f, sh->fitted ? sh->fit.order_stderr : NAN);
      fputs(",\"error_estimate\":", f), json_number(f, sh->fitted ? sh->fit.extrap_error : NAN);
      fprintf(f, ",\"passed\":%s}", sh->order_ok ? "true" : "false");
    }
    fputs("]}", f);
  }
  fputs("]", f);
}

/* Part of the timing line of the JSON. */
static void json_work_precision(const tb_report *r, FILE *f)
{
  fputs(",\"studies_cpu_seconds\":", f);
  if (!r->studies) fputs("null", f);
  else {
    double cpu = 0;
    for (int k = 0; k < NSTUDIES; k++) cpu += r->studies[k].cpu;
    json_number(f, cpu);
  }
  fputs(",\"work_precision\":", f);
  if (!r->wp) {
    fputs("null", f);
    return;
  }
  const work_precision *wp = r->wp;
  fputs("{\"case\":\"" WP_CASE "\",\"tight_rtol\":", f), json_number(f, WP_TIGHT);
  fprintf(f, ",\"drawn\":%s", wp->svg ? "true" : "false");
  if (wp->message[0]) fputs(",\"message\":", f), put_json(f, wp->message);
  fputs(",\"runs\":[", f);
  for (int i = 0; !wp->message[0] && i < WP_NI; i++)
    for (int k = 0; k < WP_NR; k++) {
      fprintf(f, "%s{\"integrator\":\"%s\",\"rtol\":", i || k ? "," : "", wp_integrators[i]);
      json_number(f, wp_rtols[k]);
      fputs(",\"error\":", f), json_number(f, wp->error[i][k]);
      fputs(",\"cpu_seconds\":", f), json_number(f, wp->cpu[i][k]);
      fprintf(f, ",\"steps\":%ld}", wp->steps[i][k]);
    }
  fputs("]}", f);
}

static void free_extras(tb_report *r)
{
  for (int k = 0; r->plots && k < r->nplots; k++) {
    plot *p = &r->plots[k];
    free(p->svg), free(p->peak), free(p->nearest), free(p->bin), free(p->deviation);
  }
  free(r->plots);
  free(r->plot_base);
  for (int k = 0; r->studies && k < NSTUDIES; k++) tb_study_free(r->studies[k].st), free(r->studies[k].svg);
  free(r->studies);
  if (r->wp) free(r->wp->svg);
  free(r->wp);
  r->plots = NULL;
  r->plot_base = NULL;
  r->nplots = 0;
  r->studies = NULL;
  r->wp = NULL;
}

static void write_html(tb_report *r, FILE *f)
{
  char b1[64], b2[64], b3[64], b4[64];
  fputs("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>tetherbench report</title>\n"
        "<style>", f);
  fputs(css, f);
  fputs("</style>\n</head>\n<body>\n<h1>tetherbench report</h1>\n", f);
  fprintf(f, "<p>tetherbench %s: %d case%s, %d simulator%s. Every check's tolerance and its reason are the case's "
          "(<code>tetherbench show CASE</code>).</p>\n",
          tb_version(), r->ncases, r->ncases == 1 ? "" : "s", r->nsim, r->nsim == 1 ? "" : "s");
  /* summary */
  fputs("<h2 id=\"summary\">Summary</h2>\n<table class=\"summary\">\n<tr><th>cases</th>", f);
  for (int s = 0; s < r->nsim; s++) fputs("<th>", f), put_html(f, r->sims[s].m.name), fputs("</th>", f);
  fputs("</tr>\n", f);
  static const char *const rows[] = {"passed", "failed", "could not be checked", "not run"};
  for (int k = 0; k < 4; k++) {
    fprintf(f, "<tr><td>%s</td>", rows[k]);
    for (int s = 0; s < r->nsim; s++) fprintf(f, "<td class=\"n\">%d</td>", r->sims[s].counts[k]);
    fputs("</tr>\n", f);
  }
  fputs("</table>\n<table class=\"overview\">\n<tr><th>case</th>", f);
  for (int s = 0; s < r->nsim; s++) fputs("<th>", f), put_html(f, r->sims[s].m.name), fputs("</th>", f);
  fputs("</tr>\n", f);
  for (int i = 0; i < r->ncases; i++) {
    const char *id = tb_case_get(r->cases[i])->id;
    fputs("<tr><td><a href=\"#case-", f), put_html(f, id), fputs("\">", f), put_html(f, id), fputs("</a></td>", f);
    for (int s = 0; s < r->nsim; s++) {
      const int st = r->cells[i * r->nsim + s].state;
      fprintf(f, "<td class=\"%s\">%s</td>", cell_class(st), cell_words[st]);
    }
    fputs("</tr>\n", f);
  }
  fputs("</table>\n", f);
  /* simulators */
  fputs("<h2 id=\"simulators\">Simulators</h2>\n<table class=\"manifests\">\n<tr><th></th>", f);
  for (int s = 0; s < r->nsim; s++) fputs("<th>", f), put_html(f, r->sims[s].m.name), fputs("</th>", f);
  fputs("</tr>\n", f);
  const char *names[16], *values[16][16];
  char cpu[16][64];
  int nf = 0;
  for (int s = 0; s < r->nsim && s < 16; s++) manifest_fields(&r->sims[s].m, names, values[s], &nf, cpu[s], sizeof cpu[s]);
  for (int k = 0; k < nf; k++) {
    fprintf(f, "<tr><th>%s</th>", names[k]);
    for (int s = 0; s < r->nsim && s < 16; s++) fputs("<td>", f), put_html(f, values[s][k]), fputs("</td>", f);
    fputs("</tr>\n", f);
  }
  fputs("<tr><th>result set</th>", f);
  for (int s = 0; s < r->nsim; s++)
    fputs("<td>", f), put_html(f, r->sims[s].dir ? r->sims[s].dir : "run by this report"), fputs("</td>", f);
  fputs("</tr>\n</table>\n<h3 id=\"attributes\">Attribute matrix</h3>\n<table class=\"attributes\">\n<tr><th>simulator</th>", f);
  const int na = tb_manifest_attribute_count();
  for (int a = 0; a < na; a++) fprintf(f, "<th>%s</th>", tb_manifest_attribute_at(a)->abbrev);
  fputs("</tr>\n", f);
  for (int s = 0; s < r->nsim; s++) {
    fputs("<tr><td>", f), put_html(f, r->sims[s].m.name), fputs("</td>", f);
    for (int a = 0; a < na; a++) fprintf(f, "<td>%s</td>", attribute_mark(&r->sims[s].m, a));
    fputs("</tr>\n", f);
  }
  fputs("</table>\n<p>Key: x: modelled; environment: S simple, C complex, blank not modelled.</p>\n<ul class=\"key\">\n", f);
  for (int a = 0; a < na; a++)
    fprintf(f, "<li><b>%s</b> %s (<code>%s: %s</code>)</li>\n", tb_manifest_attribute_at(a)->abbrev,
            tb_manifest_attribute_at(a)->meaning, tb_manifest_attribute_at(a)->group, tb_manifest_attribute_at(a)->item);
  fputs("</ul>\n", f);
  /* cases */
  fputs("<h2 id=\"cases\">Cases</h2>\n", f);
  for (int i = 0; i < r->ncases; i++) {
    const tb_case_spec *cs = tb_case_get(r->cases[i]);
    fputs("<section class=\"case\">\n<h3 id=\"case-", f), put_html(f, cs->id), fputs("\">", f), put_html(f, cs->id);
    fputs("</h3>\n<p>", f), put_html(f, cs->description), fputs("</p>\n", f);
    fputs("<table class=\"checks\">\n<tr><th>check</th><th>simulator</th><th>measured</th><th>expected</th>"
          "<th>error</th><th>tolerance</th><th>result</th></tr>\n", f);
    const char *rowname[2 * TB_CASE_MAX_CHECKS];
    const int nrows = check_names(r, i, rowname);
    for (int k = 0; k < nrows; k++)
      for (int s = 0; s < r->nsim; s++) {
        const cell *c = &r->cells[i * r->nsim + s];
        fputs("<tr><td>", f), put_html(f, rowname[k]), fputs("</td><td>", f), put_html(f, r->sims[s].m.name);
        fputs("</td>", f);
        const tb_check_result *x = find_result(c, rowname[k]);
        if (x) {
          const char *word = !x->applicable ? "n/a" : x->passed ? "pass" : "FAIL";
          fprintf(f, "<td class=\"n\">%s</td><td class=\"n\">%s</td><td class=\"n\">%s</td><td class=\"n\">%s</td>"
                  "<td class=\"%s\">%s</td>",
                  num(b1, sizeof b1, x->measured), num(b2, sizeof b2, x->expected), num(b3, sizeof b3, x->rel_error),
                  num(b4, sizeof b4, x->tolerance), !x->applicable ? "notrun" : x->passed ? "pass" : "fail", word);
        } else if (c->state == CELL_PASS || c->state == CELL_FAIL) {
          fputs("<td colspan=\"4\"></td><td class=\"notrun\">-</td>", f); /* checked: no such check on this record */
        } else {
          fprintf(f, "<td colspan=\"4\"></td><td class=\"%s\">%s</td>", cell_class(c->state), cell_words[c->state]);
        }
        fputs("</tr>\n", f);
      }
    fputs("</table>\n", f);
    for (int k = 0; k < cs->nchecks; k++)
      fputs("<p class=\"reason\"><b>", f), put_html(f, cs->checks[k].name), fputs("</b>: tolerance: ", f),
        put_html(f, cs->checks[k].reason), fputs("</p>\n", f);
    for (int s = 0; s < r->nsim; s++) {
      const cell *c = &r->cells[i * r->nsim + s];
      if (c->state == CELL_ERROR)
        fputs("<p class=\"error\">", f), put_html(f, r->sims[s].m.name), fputs(": could not be checked: ", f),
          put_html(f, c->message), fputs("</p>\n", f);
      for (int j = 0; j < c->nresults; j++)
        if (c->results[j].applicable && !c->results[j].passed)
          fputs("<p class=\"fail\">", f), put_html(f, r->sims[s].m.name), fputs(": ", f),
            put_html(f, c->results[j].name), fputs(" failed; likely cause: ", f), put_html(f, c->results[j].hint),
            fputs("</p>\n", f);
    }
    for (int k = r->plot_base[i]; k < r->plot_base[i + 1]; k++) html_plot(r, f, &r->plots[k]);
    fputs("</section>\n", f);
  }
  html_studies(r, f);
  if (r->nunknown) {
    fputs("<h2 id=\"unused\">Files not checked</h2>\n<ul>\n", f);
    for (int k = 0; k < r->nunknown; k++)
      fputs("<li>", f), put_html(f, r->unknown[k]), fputs(": named after no case of this report</li>\n", f);
    fputs("</ul>\n", f);
  }
  fputs("<!-- timing:begin -->\n<h2 id=\"timing\">Timing</h2>\n<div class=\"timing\">\n<p>This section alone changes "
        "from one report to the next on the same inputs.</p>\n", f);
  fprintf(f, "<p>tetherbench, CPU seconds per orbit with 10 masses (tss1, 8 beads, one orbit, bdf rtol 1e-10): %s</p>\n",
          num(b1, sizeof b1, r->cpu_per_orbit));
  fputs("<table><tr><th>case</th><th>tetherbench CPU s</th></tr>\n", f);
  for (int i = 0; i < r->ncases; i++) {
    const double case_cpu = r->cells[i * r->nsim].cpu;
    fputs("<tr><td>", f), put_html(f, tb_case_get(r->cases[i])->id);
    if (isnan(case_cpu)) fputs("</td><td class=\"n\">reused (--reuse)</td></tr>\n", f);
    else fprintf(f, "</td><td class=\"n\">%.3f</td></tr>\n", case_cpu);
  }
  fputs("</table>\n", f);
  html_work_precision(r, f);
  fprintf(f, "<p>report made in %.1f s (wall)</p>\n</div>\n<!-- timing:end -->\n</body>\n</html>\n", r->wall);
}

static void write_md(tb_report *r, FILE *f)
{
  char b1[64], b2[64], b3[64], b4[64];
  fprintf(f, "# tetherbench report\n\ntetherbench %s: %d case%s, %d simulator%s. The plots are in the HTML report.\n\n",
          tb_version(), r->ncases, r->ncases == 1 ? "" : "s", r->nsim, r->nsim == 1 ? "" : "s");
  fputs("## Summary\n\n| cases |", f);
  for (int s = 0; s < r->nsim; s++) fputc(' ', f), put_md(f, r->sims[s].m.name), fputs(" |", f);
  fputs("\n|---|", f);
  for (int s = 0; s < r->nsim; s++) fputs("---|", f);
  static const char *const rows[] = {"passed", "failed", "could not be checked", "not run"};
  for (int k = 0; k < 4; k++) {
    fprintf(f, "\n| %s |", rows[k]);
    for (int s = 0; s < r->nsim; s++) fprintf(f, " %d |", r->sims[s].counts[k]);
  }
  fputs("\n\n## Simulators\n\n| simulator |", f);
  const int na = tb_manifest_attribute_count();
  for (int a = 0; a < na; a++) fprintf(f, " %s |", tb_manifest_attribute_at(a)->abbrev);
  fputs("\n|---|", f);
  for (int a = 0; a < na; a++) fputs("---|", f);
  for (int s = 0; s < r->nsim; s++) {
    fputs("\n| ", f), put_md(f, r->sims[s].m.name), fputs(" |", f);
    for (int a = 0; a < na; a++) fprintf(f, " %s |", attribute_mark(&r->sims[s].m, a));
  }
  fputs("\n\nKey: x modelled; environment: S simple, C complex.", f);
  for (int a = 0; a < na; a++)
    fprintf(f, "%s%s: %s", a ? "; " : " ", tb_manifest_attribute_at(a)->abbrev, tb_manifest_attribute_at(a)->meaning);
  fputs(".\n\n## Cases\n", f);
  for (int i = 0; i < r->ncases; i++) {
    const tb_case_spec *cs = tb_case_get(r->cases[i]);
    fputs("\n### ", f), put_md(f, cs->id), fputs("\n\n", f), put_md(f, cs->description);
    fputs("\n\n| check | simulator | measured | expected | error | tolerance | result |\n|---|---|---|---|---|---|---|\n", f);
    const char *rowname[2 * TB_CASE_MAX_CHECKS];
    const int nrows = check_names(r, i, rowname);
    for (int k = 0; k < nrows; k++)
      for (int s = 0; s < r->nsim; s++) {
        const cell *c = &r->cells[i * r->nsim + s];
        fputs("| ", f), put_md(f, rowname[k]), fputs(" | ", f), put_md(f, r->sims[s].m.name), fputs(" |", f);
        const tb_check_result *x = find_result(c, rowname[k]);
        if (x)
          fprintf(f, " %s | %s | %s | %s | %s |\n", num(b1, sizeof b1, x->measured), num(b2, sizeof b2, x->expected),
                  num(b3, sizeof b3, x->rel_error), num(b4, sizeof b4, x->tolerance),
                  !x->applicable ? "n/a" : x->passed ? "pass" : "FAIL");
        else
          fprintf(f, " | | | | %s |\n", c->state == CELL_PASS || c->state == CELL_FAIL ? "-" : cell_words[c->state]);
      }
    for (int s = 0; s < r->nsim; s++) {
      const cell *c = &r->cells[i * r->nsim + s];
      if (c->state == CELL_ERROR)
        fputs("\n", f), put_md(f, r->sims[s].m.name), fputs(": could not be checked: ", f), put_md(f, c->message),
          fputs("\n", f);
    }
    for (int k = r->plot_base[i]; k < r->plot_base[i + 1]; k++) md_plot(r, f, &r->plots[k]);
  }
  md_studies(r, f);
  if (r->nunknown) {
    fputs("\n## Files not checked\n\n", f);
    for (int k = 0; k < r->nunknown; k++) fputs("- ", f), put_md(f, r->unknown[k]), fputs("\n", f);
  }
  fputs("\n<!-- timing:begin -->\n## Timing\n\nThis section alone changes from one report to the next.\n\n", f);
  fprintf(f, "tetherbench, CPU seconds per orbit with 10 masses: %s; report made in %.1f s (wall).\n",
          num(b1, sizeof b1, r->cpu_per_orbit), r->wall);
  md_work_precision(r, f);
  fputs("<!-- timing:end -->\n", f);
}

static void write_json(tb_report *r, FILE *f)
{
  fputs("{\"tetherbench\":", f), put_json(f, tb_version());
  fputs(",\n\"simulators\":[", f);
  for (int s = 0; s < r->nsim; s++) {
    const tb_manifest *m = &r->sims[s].m;
    fputs(s ? ",\n{" : "\n{", f);
    fputs("\"name\":", f), put_json(f, m->name);
    fputs(",\"result_set\":", f);
    if (r->sims[s].dir) put_json(f, r->sims[s].dir);
    else fputs("null", f);
    const char *names[16], *values[16];
    char cpu[64];
    int nf;
    manifest_fields(m, names, values, &nf, cpu, sizeof cpu);
    for (int k = 0; k < nf; k++) {
      if (!strncmp(names[k], "CPU", 3)) continue;
      char key[64]; /* the manifest's key: derived_from */
      snprintf(key, sizeof key, "%s", names[k]);
      for (char *q = key; *q; q++)
        if (*q == ' ') *q = '_';
      fputc(',', f), put_json(f, key), fputc(':', f), put_json(f, values[k]);
    }
    fputs(",\"cpu_per_orbit_10_masses\":", f);
    if (m->cpu_measured) fputs("\"measured\"", f);
    else json_number(f, m->cpu_per_orbit);
    fputs(",\"attributes\":{", f);
    for (int a = 0; a < tb_manifest_attribute_count(); a++)
      fprintf(f, "%s\"%s\":\"%s\"", a ? "," : "", tb_manifest_attribute_at(a)->abbrev, attribute_mark(m, a));
    fprintf(f, "},\"passed\":%d,\"failed\":%d,\"errors\":%d,\"not_run\":%d}", r->sims[s].counts[0],
            r->sims[s].counts[1], r->sims[s].counts[2], r->sims[s].counts[3]);
  }
  fputs("],\n\"cases\":[", f);
  for (int i = 0; i < r->ncases; i++) {
    const tb_case_spec *cs = tb_case_get(r->cases[i]);
    fputs(i ? ",\n{" : "\n{", f);
    fputs("\"case\":", f), put_json(f, cs->id), fputs(",\"description\":", f), put_json(f, cs->description);
    fputs(",\"results\":[", f);
    for (int s = 0; s < r->nsim; s++) {
      const cell *c = &r->cells[i * r->nsim + s];
      fputs(s ? ",{" : "{", f);
      fputs("\"simulator\":", f), put_json(f, r->sims[s].m.name);
      fprintf(f, ",\"result\":\"%s\"", cell_words[c->state]);
      if (c->message) fputs(",\"message\":", f), put_json(f, c->message);
      fputs(",\"checks\":[", f);
      for (int j = 0; j < c->nresults; j++) {
        const tb_check_result *x = &c->results[j];
        fputs(j ? ",{\"name\":" : "{\"name\":", f), put_json(f, x->name);
        fputs(",\"measured\":", f), json_number(f, x->measured);
        fputs(",\"expected\":", f), json_number(f, x->expected);
        fputs(",\"rel_error\":", f), json_number(f, x->rel_error);
        fputs(",\"tolerance\":", f), json_number(f, x->tolerance);
        fprintf(f, ",\"passed\":%s,\"applicable\":%s}", x->passed ? "true" : "false", x->applicable ? "true" : "false");
      }
      fputs("]}", f);
    }
    fputs("],\"plots\":[", f);
    for (int k = r->plot_base[i]; k < r->plot_base[i + 1]; k++)
      fputs(k > r->plot_base[i] ? "," : "", f), json_plot(r, f, &r->plots[k]);
    fputs("]}", f);
  }
  fputs("]", f);
  json_studies(r, f);
  fputs(",\n\"not_checked\":[", f);
  for (int k = 0; k < r->nunknown; k++) fputs(k ? "," : "", f), put_json(f, r->unknown[k]);
  fprintf(f, "],\n\"gnuplot\":%s,\n", r->gnuplot[0] ? "true" : "false");
  fputs("\"timing\":{\"cpu_per_orbit_10_masses\":", f);
  json_number(f, r->cpu_per_orbit);
  fputs(",\"cases\":{", f);
  for (int i = 0; i < r->ncases; i++)
    fputs(i ? "," : "", f), put_json(f, tb_case_get(r->cases[i])->id), fputc(':', f),
      json_number(f, r->cells[i * r->nsim].cpu);
  fputs("}", f);
  json_work_precision(r, f);
  fprintf(f, ",\"wall_seconds\":%.3f}\n}\n", r->wall);
}

/* PATH, and PATH with .html replaced by ext (or followed by it). */
static char *sibling(const char *path, const char *ext)
{
  const size_t n = strlen(path);
  const size_t base = n > 5 && !strcmp(path + n - 5, ".html") ? n - 5 : n;
  char *s = malloc(base + strlen(ext) + 1);
  if (s) memcpy(s, path, base), strcpy(s + base, ext);
  return s;
}

static void remove_tree(const char *dir)
{
  DIR *d = opendir(dir);
  if (!d) return;
  struct dirent *e;
  while ((e = readdir(d))) {
    if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
    char p[4096];
    snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
    remove(p);
  }
  closedir(d);
  rmdir(dir);
}

static int make(tb_report *r, const tb_report_options *o, const char *html_path, const double w0)
{
  char message[1024];
  r->paths[0] = strdup(html_path);
  r->paths[1] = sibling(html_path, ".json");
  r->paths[2] = sibling(html_path, ".md");
  for (int k = 0; k < 3; k++) {
    if (!r->paths[k]) return fail(r, TB_RUNNER_ENOMEM, "out of memory");
    if (tb_atomic_check(r->paths[k], message, sizeof message)) return fail(r, TB_RUNNER_EIO, "%s", message);
  }
  /* simulators: the suite's own, then each result set */
  r->nsim = 1 + o->nresult_sets;
  r->sims = calloc((size_t)r->nsim, sizeof *r->sims);
  if (!r->sims) return fail(r, TB_RUNNER_ENOMEM, "out of memory");
  if (tb_manifest_parse(&r->sims[0].m, "testcases/simulators/tetherbench.yaml", tb_builtin_manifest,
                        strlen(tb_builtin_manifest), 1, message, sizeof message))
    return fail(r, TB_RUNNER_ECASE, "%s", message);
  for (int s = 1; s < r->nsim; s++) {
    const char *dir = o->result_sets[s - 1];
    struct stat st;
    if (stat(dir, &st) || !S_ISDIR(st.st_mode))
      return fail(r, TB_RUNNER_ECASE, "%s: not a directory (a result set is a directory of CASE-ID.csv and manifest.yaml)",
                  dir);
    r->sims[s].dir = strdup(dir);
    char mpath[4096];
    snprintf(mpath, sizeof mpath, "%s/manifest.yaml", dir);
    if (access(mpath, F_OK))
      return fail(r, TB_RUNNER_ECASE, "%s: no manifest.yaml (the simulator's manifest, docs/reports.md)", dir);
    if (tb_manifest_load(&r->sims[s].m, mpath, 0, message, sizeof message)) return fail(r, TB_RUNNER_ECASE, "%s", message);
    for (int k = 0; k < s; k++)
      if (!strcmp(r->sims[k].m.name, r->sims[s].m.name))
        return fail(r, TB_RUNNER_ECASE, "%s: name: '%s' is also the name of %s: the report's columns need distinct names",
                    mpath, r->sims[s].m.name, k ? r->sims[k].dir : "the suite's own simulator");
  }
  /* cases */
  r->ncases = o->ncases > 0 ? o->ncases : tb_case_builtin_count();
  r->cases = calloc((size_t)r->ncases, sizeof *r->cases);
  r->cells = calloc((size_t)r->ncases * (size_t)r->nsim, sizeof *r->cells);
  if (!r->cases || !r->cells) return fail(r, TB_RUNNER_ENOMEM, "out of memory");
  for (int i = 0; i < r->ncases; i++) {
    const char *arg = o->ncases > 0 ? o->cases[i] : tb_case_builtin_id(i);
    if (!(r->cases[i] = tb_case_create())) return fail(r, TB_RUNNER_ENOMEM, "out of memory");
    if (tb_case_load(r->cases[i], arg)) return fail(r, TB_RUNNER_ECASE, "%s", tb_case_error(r->cases[i]));
    for (int k = 0; k < i; k++)
      if (!strcmp(tb_case_get(r->cases[k])->id, tb_case_get(r->cases[i])->id))
        return fail(r, TB_RUNNER_ECASE, "%s: case %s is given twice", arg, tb_case_get(r->cases[i])->id);
    for (int s = 0; s < r->nsim; s++) r->cells[i * r->nsim + s].state = CELL_NOT_RUN;
  }
  for (int s = 1; s < r->nsim; s++)
    if (scan_result_set(r, s)) return TB_RUNNER_ECASE;
  /* a scratch directory: plots, and the records when no results_dir is given */
  const char *tmp = getenv("TMPDIR");
  char tpl[4096];
  snprintf(tpl, sizeof tpl, "%s/tetherbench-report-XXXXXX", tmp && *tmp ? tmp : "/tmp");
  if (!mkdtemp(tpl)) return fail(r, TB_RUNNER_EIO, "cannot create a temporary directory in %s (TMPDIR): %s",
                                 tmp && *tmp ? tmp : "/tmp", strerror(errno));
  r->tmpdir = strdup(tpl);
  if (!r->tmpdir) return remove_tree(tpl), fail(r, TB_RUNNER_ENOMEM, "out of memory");
  const char *records = o->results_dir ? o->results_dir : r->tmpdir;
  if (o->results_dir) {
    struct stat st;
    if (stat(o->results_dir, &st) || !S_ISDIR(st.st_mode) || access(o->results_dir, W_OK | X_OK))
      return fail(r, TB_RUNNER_EIO, "%s: --results: not a directory that can be written", o->results_dir);
  }
  /* the suite's own runs */
  run_state x = {r, records, o->reuse && o->results_dir};
  /* the longest runs first (as suite does): one started last would run on alone */
  double *costs = malloc((size_t)(r->ncases > 0 ? r->ncases : 1) * sizeof *costs);
  if (!costs) return fail(r, TB_RUNNER_ENOMEM, "out of memory");
  for (int i = 0; i < r->ncases; i++) costs[i] = tb_runner_cost_estimate(r->cases[i]);
  int *order = tb_runner_longest_first(costs, r->ncases); /* NULL: index order */
  free(costs);
  const tb_jobs pool = {.threads = o->jobs, .run = run_job, .user = &x, .start_order = order};
  tb_runner *settings = tb_runner_create();
  if (!settings) return fail(r, TB_RUNNER_ENOMEM, "out of memory");
  int st = tb_runner_set_output_limit(settings, 1024 * 1e6);
  if (!st) st = tb_runner_run_many(settings, r->ncases, &pool);
  free(order);
  if (st) {
    fail(r, st, "%s", tb_runner_error(settings));
    tb_runner_free(settings);
    return st;
  }
  r->cpu_per_orbit = measure_cpu_per_orbit(settings, r->tmpdir);
  for (int i = 0; i < r->ncases; i++)
    for (int s = 0; s < r->nsim; s++) check_record(r, settings, i, s);
  if (!o->no_studies) {
    r->studies = calloc(NSTUDIES, sizeof *r->studies);
    r->wp = calloc(1, sizeof *r->wp);
    if (!r->studies || !r->wp) {
      tb_runner_free(settings);
      return fail(r, TB_RUNNER_ENOMEM, "out of memory");
    }
    run_studies(r, settings, o->jobs);
    run_work_precision(r, settings);
  }
  tb_runner_free(settings);
  r->worst = 0;
  for (int i = 0; i < r->ncases; i++)
    for (int s = 0; s < r->nsim; s++) {
      const int state = r->cells[i * r->nsim + s].state;
      r->sims[s].counts[state]++;
      if (state == CELL_FAIL || state == CELL_ERROR) r->worst = 1;
    }
  /* plots */
  find_program(o->gnuplot ? o->gnuplot : "gnuplot", r->gnuplot, sizeof r->gnuplot);
  if (!r->gnuplot[0])
    note(r, "gnuplot was not found on PATH: the report has no plots (install gnuplot-nox, scripts/install-deps)");
  int status = TB_RUNNER_OK;
  r->plot_base = calloc((size_t)r->ncases + 1, sizeof *r->plot_base);
  r->plots = calloc((size_t)r->ncases * 3 * TB_CASE_MAX_CHECKS + 1, sizeof *r->plots);
  if (!r->plot_base || !r->plots) return fail(r, TB_RUNNER_ENOMEM, "out of memory");
  for (int i = 0; i < r->ncases; i++) {
    r->plot_base[i] = r->nplots;
    const int n = case_plots(tb_case_get(r->cases[i]), r->plots + r->nplots);
    for (int k = 0; k < n; k++) {
      plot *p = &r->plots[r->nplots + k];
      p->peak = nan_array(r->nsim), p->nearest = nan_array(r->nsim), p->bin = nan_array(r->nsim);
      p->deviation = nan_array(r->nsim);
      if (!p->peak || !p->nearest || !p->bin || !p->deviation) status = fail(r, TB_RUNNER_ENOMEM, "out of memory");
    }
    r->nplots += n;
  }
  r->plot_base[r->ncases] = r->nplots;
  for (int i = 0; !status && i < r->ncases; i++)
    for (int k = r->plot_base[i]; k < r->plot_base[i + 1]; k++) {
      plot *p = &r->plots[k];
      /* the numbers of spectra and differences are made without gnuplot too */
      if (p->kind == PLOT_SPECTRUM) plot_spectrum(r, i, p, k);
      else if (p->kind == PLOT_DIFFERENCE) plot_difference(r, i, p, k);
      else if (r->gnuplot[0]) p->svg = plot_column(r, i, p->column, k, &p->why);
      if (!r->gnuplot[0]) p->why = "gnuplot was not found on PATH (install gnuplot-nox)";
      else if (!p->svg && p->why && !strcmp(p->why, "gnuplot failed"))
        note(r, "%s: plot of %s (%s): gnuplot failed", tb_case_get(r->cases[i])->id, p->column, plot_kinds[p->kind]);
    }
  for (int k = 0; !status && r->studies && k < NSTUDIES; k++) plot_study(r, k, r->nplots + k);
  if (!status && r->wp) plot_work_precision(r, r->nplots + NSTUDIES);
  r->wall = now_seconds() - w0;
  for (int k = 0; !status && k < 3; k++) {
    tb_atomic_file a;
    if (tb_atomic_open(&a, r->paths[k], message, sizeof message)) {
      status = fail(r, TB_RUNNER_EIO, "%s", message);
      break;
    }
    if (k == 0) write_html(r, a.f);
    else if (k == 1) write_json(r, a.f);
    else write_md(r, a.f);
    if (tb_atomic_commit(&a, message, sizeof message)) status = fail(r, TB_RUNNER_EIO, "%s", message);
  }
  return status;
}

int tb_report_make(tb_report *r, const tb_report_options *o, const char *html_path)
{
  if (!r) return TB_RUNNER_EINVAL;
  clear(r);
  r->error[0] = 0;
  if (!o || !html_path || (o->ncases > 0 && !o->cases) || (o->nresult_sets > 0 && !o->result_sets) || o->jobs < 0)
    return fail(r, TB_RUNNER_EINVAL, "tb_report_make: bad arguments");
  r->notes_f = open_memstream(&r->notes, &r->notes_length);
  const double w0 = now_seconds();
  const int status = make(r, o, html_path, w0);
  if (r->tmpdir) {
    if (!o->results_dir) {
      for (int i = 0; i < r->ncases * r->nsim && r->cells; i++)
        if (i % r->nsim == 0 && r->cells[i].csv) remove(r->cells[i].csv);
    }
    remove_tree(r->tmpdir);
    free(r->tmpdir);
    r->tmpdir = NULL;
  }
  if (r->notes_f) fflush(r->notes_f);
  return status;
}
