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

static void clear(tb_report *r)
{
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
} run_state;

static int run_job(int index, tb_runner *runner, void *user)
{
  run_state *x = user;
  tb_report *r = x->r;
  cell *c = &r->cells[index * r->nsim];
  char path[4096];
  snprintf(path, sizeof path, "%s/%s.csv", x->dir, tb_case_get(r->cases[index])->id);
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

/* A rough cost of a run: the simulated time times the point masses. */
static double run_cost(const tb_case *c)
{
  const tb_case_spec *s = tb_case_get(c);
  int masses = s->nbodies;
  for (int k = 0; k < s->nsegments; k++) masses += s->segments[k].mass > 0 ? s->segments[k].beads : 0;
  return s->run.t_end * masses;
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

/* Draws column col of case ci across the simulators into a malloc'ed SVG
 * element (NULL: no simulator's record has the column, or gnuplot failed:
 * *why says which). */
static char *plot_column(tb_report *r, int ci, const char *col, int plot_id, const char **why)
{
  *why = "no record has this column";
  char script[4096], svg[4096];
  snprintf(script, sizeof script, "%s/plot.gp", r->tmpdir);
  snprintf(svg, sizeof svg, "%s/plot.svg", r->tmpdir);
  FILE *g = fopen(script, "w");
  if (!g) return *why = "cannot write the plot's script", NULL;
  fprintf(g, "set terminal svg size 900,340 font \"sans,11\" background \"white\"\n");
  fputs("set output ", g);
  put_gp(g, svg);
  fputs("\nset title ", g);
  put_gp(g, col);
  fputs(" noenhanced\nset xlabel \"t (s)\"\nset ylabel ", g);
  put_gp(g, col);
  fputs(" noenhanced\nset key outside right top noenhanced\nset grid\nset format y \"%.4g\"\nplot ", g);
  int curves = 0;
  for (int si = 0; si < r->nsim; si++) {
    const cell *c = &r->cells[ci * r->nsim + si];
    if (!c->csv || c->state == CELL_NOT_RUN) continue;
    tb_table *t = tb_table_create();
    if (t && !tb_table_load(t, c->csv)) {
      const double *tt = tb_table_column(t, "t"), *x = tb_table_column(t, col);
      char data[4096];
      snprintf(data, sizeof data, "%s/curve%d.dat", r->tmpdir, si);
      if (tt && x && !write_curve(data, tt, x, tb_table_rows(t))) {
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
  if (fclose(g) || !curves) return NULL;
  /* gnuplot SCRIPT, its output into a log (its messages, if it fails) */
  char log[4096];
  snprintf(log, sizeof log, "%s/gnuplot.log", r->tmpdir);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log, O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  char *argv[] = {(char *)"gnuplot", script, NULL};
  pid_t pid;
  remove(svg);
  int ok = posix_spawn(&pid, r->gnuplot, &fa, NULL, argv, environ) == 0;
  posix_spawn_file_actions_destroy(&fa);
  int wstatus = 0;
  if (ok) ok = waitpid(pid, &wstatus, 0) == pid && WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0;
  for (int si = 0; si < r->nsim; si++) {
    char data[4096];
    snprintf(data, sizeof data, "%s/curve%d.dat", r->tmpdir, si);
    remove(data);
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

static void write_html(tb_report *r, FILE *f, char **plots, const char **plot_why, const int *plot_base)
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
    const char *cols[TB_CASE_MAX_CHECKS];
    const int nc = check_columns(cs, cols);
    for (int k = 0; k < nc; k++) {
      const int p = plot_base[i] + k;
      fputs("<figure class=\"plot\">\n", f);
      if (plots[p]) fputs(plots[p], f);
      else
        fputs("<p class=\"noplot\">plot of ", f), put_html(f, cols[k]), fputs(" not drawn: ", f),
          put_html(f, plot_why[p]), fputs("</p>", f);
      fputs("\n<figcaption>", f), put_html(f, cols[k]), fputs(" against t, every simulator</figcaption>\n</figure>\n", f);
    }
    fputs("</section>\n", f);
  }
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
  for (int i = 0; i < r->ncases; i++)
    fputs("<tr><td>", f), put_html(f, tb_case_get(r->cases[i])->id),
      fprintf(f, "</td><td class=\"n\">%.3f</td></tr>\n", r->cells[i * r->nsim].cpu);
  fprintf(f, "</table>\n<p>report made in %.1f s (wall)</p>\n</div>\n<!-- timing:end -->\n</body>\n</html>\n", r->wall);
}

static void write_md(tb_report *r, FILE *f, const char **plot_why, char **plots, const int *plot_base)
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
    const char *cols[TB_CASE_MAX_CHECKS];
    const int nc = check_columns(cs, cols);
    for (int k = 0; k < nc; k++)
      if (!plots[plot_base[i] + k])
        fputs("\nplot of ", f), put_md(f, cols[k]), fputs(" not drawn: ", f), put_md(f, plot_why[plot_base[i] + k]),
          fputs("\n", f);
  }
  if (r->nunknown) {
    fputs("\n## Files not checked\n\n", f);
    for (int k = 0; k < r->nunknown; k++) fputs("- ", f), put_md(f, r->unknown[k]), fputs("\n", f);
  }
  fputs("\n<!-- timing:begin -->\n## Timing\n\nThis section alone changes from one report to the next.\n\n", f);
  fprintf(f, "tetherbench, CPU seconds per orbit with 10 masses: %s; report made in %.1f s (wall).\n",
          num(b1, sizeof b1, r->cpu_per_orbit), r->wall);
  fputs("<!-- timing:end -->\n", f);
}

static void write_json(tb_report *r, FILE *f, char **plots, const int *plot_base)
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
    const char *cols[TB_CASE_MAX_CHECKS];
    const int nc = check_columns(cs, cols);
    for (int k = 0; k < nc; k++) {
      fputs(k ? ",{\"column\":" : "{\"column\":", f), put_json(f, cols[k]);
      fprintf(f, ",\"drawn\":%s}", plots[plot_base[i] + k] ? "true" : "false");
    }
    fputs("]}", f);
  }
  fputs("],\n\"not_checked\":[", f);
  for (int k = 0; k < r->nunknown; k++) fputs(k ? "," : "", f), put_json(f, r->unknown[k]);
  fprintf(f, "],\n\"gnuplot\":%s,\n", r->gnuplot[0] ? "true" : "false");
  fputs("\"timing\":{\"cpu_per_orbit_10_masses\":", f);
  json_number(f, r->cpu_per_orbit);
  fputs(",\"cases\":{", f);
  for (int i = 0; i < r->ncases; i++)
    fputs(i ? "," : "", f), put_json(f, tb_case_get(r->cases[i])->id), fputc(':', f),
      json_number(f, r->cells[i * r->nsim].cpu);
  fprintf(f, "},\"wall_seconds\":%.3f}\n}\n", r->wall);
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
  run_state x = {r, records};
  /* the longest runs first (as suite does): one started last would run on alone */
  int *order = malloc((size_t)r->ncases * sizeof *order);
  if (!order) return fail(r, TB_RUNNER_ENOMEM, "out of memory");
  for (int i = 0; i < r->ncases; i++) order[i] = i;
  for (int i = 1; i < r->ncases; i++)
    for (int k = i; k > 0 && run_cost(r->cases[order[k]]) > run_cost(r->cases[order[k - 1]]); k--) {
      const int t = order[k];
      order[k] = order[k - 1];
      order[k - 1] = t;
    }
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
  int nplots = 0;
  int *plot_base = calloc((size_t)r->ncases + 1, sizeof *plot_base);
  if (!plot_base) return fail(r, TB_RUNNER_ENOMEM, "out of memory");
  for (int i = 0; i < r->ncases; i++) {
    const char *cols[TB_CASE_MAX_CHECKS];
    plot_base[i] = nplots;
    nplots += check_columns(tb_case_get(r->cases[i]), cols);
  }
  char **plots = calloc((size_t)nplots + 1, sizeof *plots);
  const char **why = calloc((size_t)nplots + 1, sizeof *why);
  int status = TB_RUNNER_OK;
  if (!plots || !why) status = fail(r, TB_RUNNER_ENOMEM, "out of memory");
  for (int i = 0; !status && i < r->ncases; i++) {
    const char *cols[TB_CASE_MAX_CHECKS];
    const int nc = check_columns(tb_case_get(r->cases[i]), cols);
    for (int k = 0; k < nc; k++) {
      const int p = plot_base[i] + k;
      if (!r->gnuplot[0]) {
        why[p] = "gnuplot was not found on PATH (install gnuplot-nox)";
        continue;
      }
      plots[p] = plot_column(r, i, cols[k], p, &why[p]);
      if (!plots[p] && !strcmp(why[p], "gnuplot failed"))
        note(r, "%s: plot of %s: gnuplot failed", tb_case_get(r->cases[i])->id, cols[k]);
    }
  }
  r->wall = now_seconds() - w0;
  for (int k = 0; !status && k < 3; k++) {
    tb_atomic_file a;
    if (tb_atomic_open(&a, r->paths[k], message, sizeof message)) {
      status = fail(r, TB_RUNNER_EIO, "%s", message);
      break;
    }
    if (k == 0) write_html(r, a.f, plots, why, plot_base);
    else if (k == 1) write_json(r, a.f, plots, plot_base);
    else write_md(r, a.f, why, plots, plot_base);
    if (tb_atomic_commit(&a, message, sizeof message)) status = fail(r, TB_RUNNER_EIO, "%s", message);
  }
  for (int p = 0; plots && p < nplots; p++) free(plots[p]);
  free(plots);
  free(why);
  free(plot_base);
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
