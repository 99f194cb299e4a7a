/*
 * sweep.c - parameter sweeps (tb_runner.h, "parameter sweeps"): the spec
 * (YAML, libfyaml, "file:line: field: problem" messages as case files
 * have), the runs' cases (run options through tb_case_set_run/_beads, other
 * values by a dotted path into the case's YAML, emitted and parsed again so
 * that every value is checked as the file's own), the runs on the pool of
 * tb_runner_run_many, the journal that makes a sweep resumable, and the
 * CSV and JSON outputs.
 */
#include "runner_impl.h"
#include "tb_runner.h"
#include "tb_version.h"

#include <errno.h>
#include <fcntl.h>
#include <libfyaml.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#define MAX_PARAMS 16
#define MAX_RUNS 100000      /* runs of one sweep */
#define MAX_COLUMNS 32       /* recorded columns */
#define MAX_SPEC_BYTES (1 << 20)
#define TEXT_MAX 128         /* a value's text */

typedef enum { P_RTOL, P_INTEGRATOR, P_BEADS, P_T_END, P_DT_OUT, P_PATH } param_kind;

typedef struct {
  char name[128];
  param_kind kind;
  int line;
  int count;
  char (*text)[TEXT_MAX]; /* each value as written (or generated) */
  double *num;            /* its number (NAN: not a number) */
} param;

typedef struct {
  int done;               /* finished: from the journal or run now */
  int failed;
  char *error;            /* a failed run's message */
  double *v;              /* nvalues */
} run_result;

struct tb_sweep {
  pthread_mutex_t journal_lock; /* first: what tb_sweep_parse resets follows it */
  char error[2048];
  char source[512];
  char name[128], description[512];
  char case_source[1024]; /* the base case's name in messages */
  char *case_text;
  size_t case_len;
  tb_case *base;
  bool zip, any_path;
  int nparams;
  param params[MAX_PARAMS];
  int nruns;
  int nchecks;
  char checks[TB_CASE_MAX_CHECKS][TB_NAME_MAX];
  int ncols;
  char cols[MAX_COLUMNS][128];
  int nvalues;
  unsigned long long hash;
  int line_parameters;
  double *cost;           /* each run's expected cost (simulated time x point masses), for the start order */
  /* execute */
  run_result *runs;
  int failed, resumed;
  char csv_path[4096], json_path[4096], journal_path[4096];
  int journal_fd;
  int journal_status;     /* the first failed append */
  const tb_sweep_options *opts;
  int *todo;
};

/* snprintf, for messages that may be cut at their buffer's size. */
__attribute__((format(printf, 3, 4))) static int sp(char *out, size_t n, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  const int r = vsnprintf(out, n, fmt, ap);
  va_end(ap);
  return r;
}

__attribute__((format(printf, 3, 4))) static int sfail(tb_sweep *s, int status, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(s->error, sizeof s->error, fmt, ap);
  va_end(ap);
  return status;
}

static int at(tb_sweep *s, int line, const char *field, const char *problem)
{
  return sfail(s, TB_RUNNER_ECASE, "%s:%d: %s: %s", s->source, line, field, problem);
}

/* ---- YAML helpers (verify/case.c's style) ---- */

static int node_line(struct fy_node *n, int fallback)
{
  if (n && fy_node_get_type(n) == FYNT_SCALAR) {
    const struct fy_mark *m = fy_token_start_mark(fy_node_get_scalar_token(n));
    if (m) return m->line + 1;
  }
  if (n && fy_node_get_type(n) != FYNT_SCALAR) {
    void *it = NULL;
    if (fy_node_get_type(n) == FYNT_MAPPING) {
      struct fy_node_pair *pair = fy_node_mapping_iterate(n, &it);
      return pair ? node_line(fy_node_pair_key(pair), fallback) : fallback;
    }
    return node_line(fy_node_sequence_iterate(n, &it), fallback);
  }
  return fallback;
}

/* A scalar's text into out (NUL-terminated): 0, or -1 when n is not a
 * scalar or too long. */
static int scalar_text(struct fy_node *n, char *out, size_t size)
{
  size_t len;
  const char *t = n && fy_node_get_type(n) == FYNT_SCALAR ? fy_node_get_scalar(n, &len) : NULL;
  if (!t || len + 1 > size) return -1;
  memcpy(out, t, len);
  out[len] = 0;
  return 0;
}

static struct fy_node *lookup(struct fy_node *map, const char *key, int *line)
{
  void *it = NULL;
  struct fy_node_pair *pair;
  while ((pair = fy_node_mapping_iterate(map, &it))) {
    size_t len;
    const char *k = fy_node_get_scalar(fy_node_pair_key(pair), &len);
    if (k && strlen(key) == len && !strncmp(k, key, len)) {
      if (line) *line = node_line(fy_node_pair_key(pair), *line);
      return fy_node_pair_value(pair);
    }
  }
  return NULL;
}

static int check_keys(tb_sweep *s, struct fy_node *map, int line, const char *where, const char *const *allowed)
{
  void *it = NULL;
  struct fy_node_pair *pair;
  while ((pair = fy_node_mapping_iterate(map, &it))) {
    char key[128] = "?";
    scalar_text(fy_node_pair_key(pair), key, sizeof key);
    bool ok = false;
    for (int i = 0; allowed[i]; i++) ok |= !strcmp(allowed[i], key);
    char field[300];
    sp(field, sizeof field, "%s%s%s", where, *where ? "." : "", key);
    if (!ok) return at(s, node_line(fy_node_pair_key(pair), line), field, "unknown key");
    void *it2 = NULL;
    struct fy_node_pair *other;
    while ((other = fy_node_mapping_iterate(map, &it2)) && other != pair) {
      char k2[128] = "";
      scalar_text(fy_node_pair_key(other), k2, sizeof k2);
      if (!strcmp(k2, key)) return at(s, node_line(fy_node_pair_key(pair), line), field, "given twice");
    }
  }
  return 0;
}

/* A number as case files write them (strtod syntax, the whole scalar). */
static int to_number(const char *t, double *v)
{
  char *end;
  errno = 0;
  *v = strtod(t, &end);
  return *t && !*end && !errno && isfinite(*v) ? 0 : -1;
}

/* A value for a case file: %.17g as YAML 1.1 and 1.2 both read it as a
 * number (a point before the exponent, a signed exponent). */
/* The shortest %.Ng (N = 15, 16, 17) that reads back as v. */
static void shortest(double v, char *out, size_t size)
{
  for (int digits = 15; digits <= 17; digits++) {
    sp(out, size, "%.*g", digits, v);
    if (strtod(out, NULL) == v) return;
  }
}

/* A value for a case file: as YAML 1.1 and 1.2 both read it as a number (a
 * point before the exponent, a signed exponent). */
static void portable(double v, char *out, size_t size)
{
  char buf[64];
  shortest(v, buf, sizeof buf);
  char *e = strchr(buf, 'e');
  if (e && !memchr(buf, '.', (size_t)(e - buf))) {
    sp(out, size, "%.*s.0%s", (int)(e - buf), buf, e);
  } else {
    sp(out, size, "%s", buf);
  }
}

static unsigned long long fnv1a(unsigned long long h, const char *p, size_t n)
{
  for (size_t i = 0; i < n; i++) h = (h ^ (unsigned char)p[i]) * 1099511628211ull;
  return h;
}

/* ---- reading a spec ---- */

tb_sweep *tb_sweep_create(void)
{
  tb_sweep *s = calloc(1, sizeof *s);
  if (!s) return NULL;
  s->journal_fd = -1;
  pthread_mutex_init(&s->journal_lock, NULL);
  return s;
}

static void clear_runs(tb_sweep *s)
{
  if (s->runs)
    for (int i = 0; i < s->nruns; i++) {
      free(s->runs[i].error);
      free(s->runs[i].v);
    }
  free(s->runs);
  s->runs = NULL;
  free(s->todo);
  s->todo = NULL;
}

static void clear(tb_sweep *s)
{
  clear_runs(s);
  for (int p = 0; p < s->nparams; p++) {
    free(s->params[p].text);
    free(s->params[p].num);
  }
  s->nparams = 0;
  free(s->case_text);
  s->case_text = NULL;
  tb_case_free(s->base);
  s->base = NULL;
  free(s->cost);
  s->cost = NULL;
  s->nruns = 0;
}

void tb_sweep_free(tb_sweep *s)
{
  if (!s) return;
  clear(s);
  pthread_mutex_destroy(&s->journal_lock);
  free(s);
}

const char *tb_sweep_error(const tb_sweep *s) { return s ? s->error : "no sweep (NULL)"; }
const char *tb_sweep_name(const tb_sweep *s) { return s ? s->name : NULL; }
int tb_sweep_count(const tb_sweep *s) { return s ? s->nruns : 0; }
int tb_sweep_parameter_count(const tb_sweep *s) { return s ? s->nparams : 0; }
const char *tb_sweep_parameter_name(const tb_sweep *s, int p)
{
  return s && p >= 0 && p < s->nparams ? s->params[p].name : NULL;
}
unsigned long long tb_sweep_hash(const tb_sweep *s) { return s ? s->hash : 0; }
int tb_sweep_failed(const tb_sweep *s) { return s ? s->failed : 0; }
int tb_sweep_resumed(const tb_sweep *s) { return s ? s->resumed : 0; }
const char *tb_sweep_csv_path(const tb_sweep *s) { return s ? s->csv_path : NULL; }
const char *tb_sweep_json_path(const tb_sweep *s) { return s ? s->json_path : NULL; }

/* Which value of parameter p run index has. */
static int value_index(const tb_sweep *s, int index, int p)
{
  if (s->zip) return index;
  int stride = 1;
  for (int q = s->nparams - 1; q > p; q--) stride *= s->params[q].count;
  return (index / stride) % s->params[p].count;
}

const char *tb_sweep_value(const tb_sweep *s, int index, int p)
{
  if (!s || p < 0 || p >= s->nparams || index < 0 || index >= s->nruns) return NULL;
  return s->params[p].text[value_index(s, index, p)];
}

static int alloc_values(tb_sweep *s, param *pa, int count)
{
  pa->count = count;
  pa->text = calloc((size_t)count, sizeof *pa->text);
  pa->num = calloc((size_t)count, sizeof *pa->num);
  return pa->text && pa->num ? 0 : sfail(s, TB_RUNNER_ENOMEM, "%s: out of memory", s->source);
}

/* A range {linear|log: [from, to], count: N}. */
static int parse_range(tb_sweep *s, struct fy_node *m, int line, const char *field, param *pa)
{
  static const char *const keys[] = {"linear", "log", "count", NULL};
  if (check_keys(s, m, line, field, keys)) return TB_RUNNER_ECASE;
  int l1 = line, l2 = line, l3 = line;
  struct fy_node *lin = lookup(m, "linear", &l1), *lg = lookup(m, "log", &l2), *cn = lookup(m, "count", &l3);
  char f[300];
  if (!!lin == !!lg) return at(s, line, field, "give one of linear: [FROM, TO] or log: [FROM, TO] (with count: N)");
  struct fy_node *ends = lin ? lin : lg;
  sp(f, sizeof f, "%s.%s", field, lin ? "linear" : "log");
  double a, b, n;
  char t[TEXT_MAX];
  if (fy_node_get_type(ends) != FYNT_SEQUENCE || fy_node_sequence_item_count(ends) != 2 ||
      scalar_text(fy_node_sequence_get_by_index(ends, 0), t, sizeof t) || to_number(t, &a) ||
      scalar_text(fy_node_sequence_get_by_index(ends, 1), t, sizeof t) || to_number(t, &b))
    return at(s, lin ? l1 : l2, f, "must be a list of two numbers [FROM, TO]");
  if (lg && !(a > 0 && b > 0)) return at(s, l2, f, "a log range needs positive ends");
  sp(f, sizeof f, "%s.count", field);
  if (!cn || scalar_text(cn, t, sizeof t) || to_number(t, &n) || n != floor(n) || n < 2 || n > MAX_RUNS)
    return at(s, cn ? l3 : line, f, cn ? "must be a whole number from 2 to 100000" : "missing");
  if (alloc_values(s, pa, (int)n)) return TB_RUNNER_ENOMEM;
  for (int k = 0; k < pa->count; k++) {
    const double f_ = (double)k / (n - 1);
    double v = lin ? a + (b - a) * f_ : pow(10, log10(a) + (log10(b) - log10(a)) * f_);
    if (k == 0) v = a;
    if (k == pa->count - 1) v = b;
    /* at 15 significant digits: 500, not 499.99999999999994 from pow */
    char t15[64];
    sp(t15, sizeof t15, "%.15g", v);
    pa->num[k] = strtod(t15, NULL);
    portable(pa->num[k], pa->text[k], TEXT_MAX);
  }
  return 0;
}

static int parse_parameter(tb_sweep *s, struct fy_node *key, struct fy_node *value, param *pa)
{
  int line = node_line(key, s->line_parameters);
  pa->line = line;
  char field[300];
  if (scalar_text(key, pa->name, sizeof pa->name) || !*pa->name)
    return at(s, line, "parameters", "a parameter's name must be a short text (a run option or a dotted path)");
  sp(field, sizeof field, "parameters.%s", pa->name);
  static const char *const options[] = {"rtol", "integrator", "beads", "t_end", "dt_out"};
  pa->kind = P_PATH;
  for (int k = 0; k < 5; k++)
    if (!strcmp(pa->name, options[k])) pa->kind = (param_kind)k;
  if (pa->kind == P_PATH) {
    const char *n = pa->name;
    if (!strchr(n, '.') || n[0] == '.' || n[strlen(n) - 1] == '.' || strstr(n, ".."))
      return at(s, line, field,
                "not a run option (rtol, integrator, beads, t_end, dt_out) nor a dotted path to a value of the case "
                "(e.g. bodies.subsatellite.mass)");
    s->any_path = true;
  }
  if (fy_node_get_type(value) == FYNT_MAPPING) {
    if (pa->kind == P_INTEGRATOR) return at(s, line, field, "an integrator is a list of names, not a range");
    if (parse_range(s, value, line, field, pa)) return TB_RUNNER_ECASE;
  } else if (fy_node_get_type(value) == FYNT_SEQUENCE) {
    const int n = fy_node_sequence_item_count(value);
    if (n < 1 || n > MAX_RUNS) return at(s, line, field, "give 1 to 100000 values");
    if (alloc_values(s, pa, n)) return TB_RUNNER_ENOMEM;
    for (int k = 0; k < n; k++) {
      struct fy_node *item = fy_node_sequence_get_by_index(value, k);
      char f[340];
      sp(f, sizeof f, "%s[%d]", field, k);
      const int il = node_line(item, line);
      if (scalar_text(item, pa->text[k], TEXT_MAX) || !*pa->text[k])
        return at(s, il, f, "must be a scalar value (a number or a name)");
      if (strpbrk(pa->text[k], ",\"\n\r\t")) return at(s, il, f, "a value may not hold a comma, quote or line break");
      pa->num[k] = NAN;
      double v;
      if (!to_number(pa->text[k], &v)) pa->num[k] = v;
      if (pa->kind != P_INTEGRATOR && pa->kind != P_PATH && isnan(pa->num[k]))
        return at(s, il, f, "must be a number");
      if (pa->kind == P_INTEGRATOR && tb_integrator_parse(pa->text[k]) < 0) {
        char m[200];
        sp(m, sizeof m, "'%s' is not one of %s", pa->text[k], TB_INTEGRATOR_NAMES);
        return at(s, il, f, m);
      }
    }
  } else {
    return at(s, line, field, "must be a list [A, B, ...] or a range {linear|log: [FROM, TO], count: N}");
  }
  if (pa->kind == P_BEADS)
    for (int k = 0; k < pa->count; k++)
      if (pa->num[k] != floor(pa->num[k]) || pa->num[k] < 1 || pa->num[k] > TB_CASE_MAX_BEADS)
        return at(s, line, field, "a bead count is a whole number from 1 to 1024");
  return 0;
}

static int parse_names(tb_sweep *s, struct fy_node *list, int line, const char *field, char *names, size_t width,
                       int max, int *count)
{
  if (fy_node_get_type(list) != FYNT_SEQUENCE) return at(s, line, field, "must be a list of names");
  const int n = fy_node_sequence_item_count(list);
  if (n > max) return at(s, line, field, "too many names");
  for (int k = 0; k < n; k++) {
    struct fy_node *item = fy_node_sequence_get_by_index(list, k);
    char *out = names + (size_t)k * width;
    if (scalar_text(item, out, width) || !*out || strpbrk(out, ",\"\n\r\t "))
      return at(s, node_line(item, line), field, "a name without commas, quotes or blanks");
  }
  *count = n;
  return 0;
}

/* The base case's text: a built-in case's, or the file's. */
static int read_base(tb_sweep *s, const char *arg, const char *dir, int line)
{
  for (int i = 0; i < tb_case_builtin_count(); i++)
    if (!strcmp(tb_case_builtin_id(i), arg)) {
      s->case_text = strdup(tb_case_builtin_text(i));
      if (!s->case_text) return sfail(s, TB_RUNNER_ENOMEM, "out of memory");
      s->case_len = strlen(s->case_text);
      sp(s->case_source, sizeof s->case_source, "testcases/%s.yaml", arg);
      return 0;
    }
  if (arg[0] == '/' || !dir || !*dir) sp(s->case_source, sizeof s->case_source, "%s", arg);
  else sp(s->case_source, sizeof s->case_source, "%s/%s", dir, arg);
  FILE *f = fopen(s->case_source, "rb");
  if (!f) {
    char m[1400];
    sp(m, sizeof m, "'%s': no built-in case of that id and %s: %s", arg, s->case_source, strerror(errno));
    return at(s, line, "case", m);
  }
  s->case_text = malloc(TB_CASE_MAX_BYTES + 1);
  if (!s->case_text) return fclose(f), sfail(s, TB_RUNNER_ENOMEM, "out of memory");
  s->case_len = fread(s->case_text, 1, TB_CASE_MAX_BYTES, f);
  s->case_text[s->case_len] = 0;
  const bool bad = ferror(f);
  fclose(f);
  if (bad) return at(s, line, "case", "the case file cannot be read");
  return 0;
}

static int parse_root(tb_sweep *s, struct fy_node *root, const char *dir)
{
  if (!root || fy_node_get_type(root) != FYNT_MAPPING)
    return at(s, 1, "sweep", "a sweep spec is a mapping (sweep:, case:, parameters:, ...)");
  static const char *const keys[] = {"sweep", "description", "case", "combine", "parameters", "record", NULL};
  if (check_keys(s, root, 1, "", keys)) return TB_RUNNER_ECASE;
  int line = 1;
  struct fy_node *n = lookup(root, "sweep", &line);
  if (!n) return at(s, 1, "sweep", "missing (the sweep's name)");
  if (scalar_text(n, s->name, sizeof s->name) || !*s->name || strpbrk(s->name, "/\\ \t\n\"',"))
    return at(s, line, "sweep", "a name: letters, digits, '-', '_', '.' (the outputs' default prefix)");
  line = 1;
  if ((n = lookup(root, "description", &line)) && scalar_text(n, s->description, sizeof s->description))
    return at(s, line, "description", "a text of at most 511 bytes");
  line = 1;
  char case_arg[1024];
  if (!(n = lookup(root, "case", &line))) return at(s, 1, "case", "missing (a built-in case id or a case file)");
  if (scalar_text(n, case_arg, sizeof case_arg) || !*case_arg) return at(s, line, "case", "a case id or path");
  const int case_line = line;
  int status = read_base(s, case_arg, dir, line);
  if (status) return status;
  s->base = tb_case_create();
  if (!s->base) return sfail(s, TB_RUNNER_ENOMEM, "out of memory");
  if (tb_case_parse(s->base, s->case_source, s->case_text, s->case_len))
    return sfail(s, TB_RUNNER_ECASE, "%s:%d: case: %s", s->source, case_line, tb_case_error(s->base));
  line = 1;
  if ((n = lookup(root, "combine", &line))) {
    char t[16] = "";
    scalar_text(n, t, sizeof t);
    if (!strcmp(t, "zip")) s->zip = true;
    else if (strcmp(t, "product")) return at(s, line, "combine", "must be product or zip");
  }
  line = 1;
  if (!(n = lookup(root, "parameters", &line))) return at(s, 1, "parameters", "missing (the values to vary)");
  s->line_parameters = line;
  if (fy_node_get_type(n) != FYNT_MAPPING || fy_node_mapping_item_count(n) < 1)
    return at(s, line, "parameters", "a mapping NAME: VALUES of at least one parameter");
  if (fy_node_mapping_item_count(n) > MAX_PARAMS) return at(s, line, "parameters", "at most 16 parameters");
  void *it = NULL;
  struct fy_node_pair *pair;
  while ((pair = fy_node_mapping_iterate(n, &it))) {
    param *pa = &s->params[s->nparams++];
    if ((status = parse_parameter(s, fy_node_pair_key(pair), fy_node_pair_value(pair), pa))) return status;
    for (int q = 0; q < s->nparams - 1; q++)
      if (!strcmp(s->params[q].name, pa->name)) {
        char f[300];
        sp(f, sizeof f, "parameters.%s", pa->name);
        return at(s, pa->line, f, "given twice");
      }
  }
  long runs = s->zip ? s->params[0].count : 1;
  for (int p = 0; p < s->nparams; p++) {
    if (s->zip && s->params[p].count != runs) {
      char f[300], m[200];
      sp(f, sizeof f, "parameters.%s", s->params[p].name);
      sp(m, sizeof m, "%d values, %s has %ld (combine: zip takes lists of one length)", s->params[p].count,
               s->params[0].name, runs);
      return at(s, s->params[p].line, f, m);
    }
    if (!s->zip) runs *= s->params[p].count;
    if (runs > MAX_RUNS) return at(s, s->line_parameters, "parameters", "more than 100000 runs");
  }
  s->nruns = (int)runs;
  /* what is recorded */
  const tb_case_spec *base = tb_case_get(s->base);
  s->nchecks = base->nchecks;
  for (int k = 0; k < base->nchecks; k++) sp(s->checks[k], TB_NAME_MAX, "%s", base->checks[k].name);
  line = 1;
  if ((n = lookup(root, "record", &line))) {
    const int rl = line;
    if (fy_node_get_type(n) != FYNT_MAPPING) return at(s, line, "record", "a mapping (checks:, columns:)");
    static const char *const rkeys[] = {"checks", "columns", NULL};
    if (check_keys(s, n, line, "record", rkeys)) return TB_RUNNER_ECASE;
    struct fy_node *c;
    line = rl;
    if ((c = lookup(n, "checks", &line))) {
      if (parse_names(s, c, line, "record.checks", &s->checks[0][0], TB_NAME_MAX, TB_CASE_MAX_CHECKS, &s->nchecks))
        return TB_RUNNER_ECASE;
      for (int k = 0; k < s->nchecks; k++) {
        bool found = false;
        for (int q = 0; q < base->nchecks; q++) found |= !strcmp(base->checks[q].name, s->checks[k]);
        if (!found) {
          char m[300];
          sp(m, sizeof m, "'%s' is not a check of %s", s->checks[k], base->id);
          return at(s, line, "record.checks", m);
        }
      }
    }
    line = rl;
    if ((c = lookup(n, "columns", &line)) &&
        parse_names(s, c, line, "record.columns", &s->cols[0][0], sizeof s->cols[0], MAX_COLUMNS, &s->ncols))
      return TB_RUNNER_ECASE;
  }
  s->nvalues = 3 * s->nchecks + 2 + 4 * s->ncols;
  /* every run's case, now: a value the case refuses is the spec's error;
   * and its cost, to start the longest runs first */
  tb_case *c = tb_case_create();
  s->cost = calloc((size_t)s->nruns, sizeof *s->cost);
  if (!c || !s->cost) {
    tb_case_free(c);
    return sfail(s, TB_RUNNER_ENOMEM, "out of memory");
  }
  char m[1500];
  for (int i = 0; i < s->nruns && !status; i++) {
    if (tb_sweep_case(s, i, c, m, sizeof m)) {
      status = sfail(s, TB_RUNNER_ECASE, "%s:%d: parameters: run %d: %s", s->source, s->line_parameters, i, m);
      break;
    }
    s->cost[i] = tb_runner_cost_estimate(c);
  }
  tb_case_free(c);
  return status;
}

int tb_sweep_parse(tb_sweep *s, const char *source, const char *text, size_t length, const char *dir)
{
  if (!s) return TB_RUNNER_EINVAL;
  clear(s);
  memset((char *)s + offsetof(tb_sweep, error), 0, sizeof *s - offsetof(tb_sweep, error));
  s->journal_fd = -1;
  if (!source || !text) return sfail(s, TB_RUNNER_EINVAL, "tb_sweep_parse: NULL argument");
  sp(s->source, sizeof s->source, "%s", source);
  if (length > MAX_SPEC_BYTES) return at(s, 1, "file", "larger than 1 MiB");
  if (memchr(text, 0, length)) return at(s, 1, "file", "holds a NUL byte: not a YAML text");
  struct fy_diag_cfg dcfg;
  fy_diag_cfg_default(&dcfg);
  dcfg.fp = NULL;
  dcfg.output_fn = NULL;
  struct fy_diag *diag = fy_diag_create(&dcfg);
  if (!diag) return sfail(s, TB_RUNNER_ENOMEM, "%s: cannot create the YAML parser", s->source);
  fy_diag_set_collect_errors(diag, true);
  struct fy_parse_cfg cfg = {.flags = FYPCF_QUIET | FYPCF_COLLECT_DIAG | FYPCF_ALLOW_DUPLICATE_KEYS, .diag = diag};
  struct fy_document *doc = fy_document_build_from_string(&cfg, text, length);
  int status;
  if (!doc || fy_diag_got_error(diag)) {
    void *it = NULL;
    struct fy_diag_error *e = fy_diag_errors_iterate(diag, &it);
    status = e ? sfail(s, TB_RUNNER_ECASE, "%s:%d: yaml: %s", s->source, e->line + 1, e->msg)
               : at(s, 1, "yaml", "not a YAML document");
  } else {
    status = parse_root(s, fy_document_root(doc), dir ? dir : ".");
    if (!status) {
      s->hash = fnv1a(fnv1a(14695981039346656037ull, text, length), "\n", 1);
      s->hash = fnv1a(s->hash, s->case_text, s->case_len);
    }
  }
  fy_document_destroy(doc);
  fy_diag_destroy(diag);
  if (status) clear(s);
  else s->error[0] = 0;
  return status;
}

int tb_sweep_load(tb_sweep *s, const char *path)
{
  if (!s) return TB_RUNNER_EINVAL;
  if (!path) return sfail(s, TB_RUNNER_EINVAL, "tb_sweep_load: NULL argument");
  FILE *f = fopen(path, "rb");
  if (!f) return sfail(s, TB_RUNNER_EIO, "%s: cannot open: %s", path, strerror(errno));
  char *text = malloc(MAX_SPEC_BYTES + 2);
  if (!text) return fclose(f), sfail(s, TB_RUNNER_ENOMEM, "out of memory");
  const size_t n = fread(text, 1, MAX_SPEC_BYTES + 1, f);
  const bool bad = ferror(f);
  fclose(f);
  if (bad) return free(text), sfail(s, TB_RUNNER_EIO, "%s: cannot be read", path);
  char dir[4096];
  sp(dir, sizeof dir, "%s", path);
  char *slash = strrchr(dir, '/');
  if (slash) *slash = 0;
  else sp(dir, sizeof dir, ".");
  const int status = tb_sweep_parse(s, path, text, n, dir);
  free(text);
  return status;
}

/* ---- a run's case ---- */

/* Sets the scalar at the dotted path in doc to text. */
static int set_path(struct fy_document *doc, const char *path, const char *text, char *m, size_t ml)
{
  char buf[128];
  sp(buf, sizeof buf, "%s", path);
  struct fy_node *n = fy_document_root(doc);
  char *save = NULL, *part = strtok_r(buf, ".", &save);
  char done[128] = "";
  while (part) {
    char *next = strtok_r(NULL, ".", &save);
    if (!n) break; /* done: the path to the entry not found */
    const int dl = (int)strlen(done);
    sp(done + dl, sizeof done - (size_t)dl, "%s%s", dl ? "." : "", part);
    if (fy_node_get_type(n) == FYNT_MAPPING) {
      struct fy_node_pair *pair = fy_node_mapping_lookup_pair_by_string(n, part, FY_NT);
      if (!next) {
        struct fy_node *v = fy_node_create_scalar_copy(doc, text, FY_NT);
        if (!v) return sp(m, ml, "out of memory"), -1;
        if (pair) {
          if (fy_node_get_type(fy_node_pair_value(pair)) != FYNT_SCALAR)
            return sp(m, ml, "%s: the case's value there is not a scalar", done), -1;
          if (!fy_node_pair_set_value(pair, v)) return 0;
        } else {
          struct fy_node *k = fy_node_create_scalar_copy(doc, part, FY_NT);
          if (k && !fy_node_mapping_append(n, k, v)) return 0;
        }
        return sp(m, ml, "%s: cannot be set", done), -1;
      }
      n = pair ? fy_node_pair_value(pair) : NULL;
    } else if (fy_node_get_type(n) == FYNT_SEQUENCE) {
      struct fy_node *found = NULL, *item;
      void *it = NULL;
      char *end;
      const long k = strtol(part, &end, 10);
      if (!*end && k >= 0) found = fy_node_sequence_get_by_index(n, (int)k);
      while (!found && (item = fy_node_sequence_iterate(n, &it))) {
        char name[TB_NAME_MAX];
        struct fy_node *nm = fy_node_get_type(item) == FYNT_MAPPING ? fy_node_mapping_lookup_by_string(item, "name", FY_NT) : NULL;
        if (nm && !scalar_text(nm, name, sizeof name) && !strcmp(name, part)) found = item;
      }
      if (!next) return sp(m, ml, "%s: a list entry, not a value", done), -1;
      n = found;
    } else {
      n = NULL;
    }
    part = next;
  }
  return sp(m, ml, "%s: the case has no such entry (a path: mapping keys, list entries by name or index)",
                  done), -1;
}

/* The base case with path values set, emitted and parsed again. */
static int path_case(const tb_sweep *s, int index, tb_case *out, char *m, size_t ml)
{
  struct fy_parse_cfg cfg = {.flags = FYPCF_QUIET};
  struct fy_document *doc = fy_document_build_from_string(&cfg, s->case_text, s->case_len);
  if (!doc) return sp(m, ml, "%s: cannot be read again", s->case_source), -1;
  int status = 0;
  for (int p = 0; p < s->nparams && !status; p++)
    if (s->params[p].kind == P_PATH) {
      char why[400];
      if (set_path(doc, s->params[p].name, s->params[p].text[value_index(s, index, p)], why, sizeof why)) {
        sp(m, ml, "parameters.%s: %s", s->params[p].name, why);
        status = -1;
      }
    }
  char *text = status ? NULL : fy_emit_document_to_string(doc, FYECF_MODE_BLOCK);
  fy_document_destroy(doc);
  if (status) return status;
  if (!text) return sp(m, ml, "out of memory"), -1;
  if (tb_case_parse(out, s->case_source, text, strlen(text))) {
    sp(m, ml, "%s", tb_case_error(out));
    status = -1;
  }
  free(text);
  return status;
}

int tb_sweep_case(const tb_sweep *s, int index, tb_case *out, char *m, size_t ml)
{
  char scratch[8];
  if (!m || !ml) m = scratch, ml = sizeof scratch;
  if (!s || !out || index < 0 || index >= s->nruns) return sp(m, ml, "bad argument"), TB_RUNNER_EINVAL;
  if (s->any_path ? path_case(s, index, out, m, ml) : tb_case_copy(out, s->base)) {
    if (!s->any_path) sp(m, ml, "%s", tb_case_error(out));
    return TB_RUNNER_ECASE;
  }
  const char *integrator = NULL;
  double rtol = NAN, t_end = NAN, dt_out = NAN;
  int beads = 0;
  for (int p = 0; p < s->nparams; p++) {
    const int k = value_index(s, index, p);
    const param *pa = &s->params[p];
    switch (pa->kind) {
    case P_RTOL: rtol = pa->num[k]; break;
    case P_INTEGRATOR: integrator = pa->text[k]; break;
    case P_BEADS: beads = (int)pa->num[k]; break;
    case P_T_END: t_end = pa->num[k]; break;
    case P_DT_OUT: dt_out = pa->num[k]; break;
    case P_PATH: break;
    }
  }
  if ((integrator || !isnan(rtol) || !isnan(t_end) || !isnan(dt_out)) &&
      tb_case_set_run(out, integrator, rtol, t_end, dt_out))
    return sp(m, ml, "%s", tb_case_error(out)), TB_RUNNER_ECASE;
  if (beads && tb_case_set_beads(out, beads)) return sp(m, ml, "%s", tb_case_error(out)), TB_RUNNER_ECASE;
  return TB_RUNNER_OK;
}

/* ---- running ---- */

/* The parameters of run index as "name=value ...". */
static void run_key(const tb_sweep *s, int index, char *out, size_t size)
{
  size_t o = 0;
  out[0] = 0;
  for (int p = 0; p < s->nparams && o < size; p++)
    o += (size_t)sp(out + o, size - o, "%s%s=%s", p ? " " : "", s->params[p].name,
                          s->params[p].text[value_index(s, index, p)]);
}

static void journal_append(tb_sweep *s, int index)
{
  const run_result *r = &s->runs[index];
  size_t size = 8192 + (size_t)s->nvalues * 26 + (r->error ? strlen(r->error) : 0);
  char *line = malloc(size);
  if (!line) {
    s->journal_status = TB_RUNNER_ENOMEM;
    return;
  }
  char key[4096];
  run_key(s, index, key, sizeof key);
  size_t o = (size_t)sp(line, size, "run\t%d\t%s\t%s\t", index, key, r->failed ? "failed" : "ok");
  for (int k = 0; k < s->nvalues; k++) o += (size_t)sp(line + o, size - o, "%s%.17g", k ? " " : "", r->v[k]);
  line[o++] = '\t';
  for (const char *e = r->error ? r->error : ""; *e && o + 2 < size; e++)
    line[o++] = *e == '\t' || *e == '\n' || *e == '\r' ? ' ' : *e;
  line[o++] = '\n';
  pthread_mutex_lock(&s->journal_lock);
  if (s->journal_fd >= 0 && (write(s->journal_fd, line, o) != (ssize_t)o || fsync(s->journal_fd)) &&
      !s->journal_status)
    s->journal_status = TB_RUNNER_EIO;
  pthread_mutex_unlock(&s->journal_lock);
  free(line);
}

static int set_error(run_result *r, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int set_error(run_result *r, const char *fmt, ...)
{
  char m[4096];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(m, sizeof m, fmt, ap);
  va_end(ap);
  r->failed = 1;
  free(r->error);
  r->error = strdup(m);
  return 1;
}

/* Simulates, checks and measures run index into its result. */
static int run_one(tb_sweep *s, int index, tb_runner *runner, run_result *r)
{
  for (int k = 0; k < s->nvalues; k++) r->v[k] = NAN;
  tb_case *c = tb_case_create();
  tb_table *t = tb_table_create();
  tb_verification *v = tb_verification_create();
  char m[2048], path[4096];
  if (!c || !t || !v) {
    set_error(r, "out of memory");
    goto out;
  }
  if (tb_sweep_case(s, index, c, m, sizeof m)) {
    set_error(r, "%s", m);
    goto out;
  }
  const char *dir = getenv("TMPDIR");
  sp(path, sizeof path, "%s/tetherbench-sweep-XXXXXX", dir && *dir ? dir : "/tmp");
  const int fd = mkstemp(path);
  if (fd < 0) {
    set_error(r, "%s: cannot create a temporary file: %s", path, strerror(errno));
    goto out;
  }
  close(fd);
  tb_run_stats st = {0};
  const int rs = tb_runner_simulate(runner, c, path, &st);
  if (rs) {
    set_error(r, "%s", tb_runner_error(runner));
  } else if (tb_table_load(t, path)) {
    set_error(r, "%s", tb_table_error(t));
  } else {
    double *x = r->v + 3 * s->nchecks;
    x[0] = st.cpu_seconds;
    x[1] = (double)st.steps;
    x += 2;
    const size_t rows = tb_table_rows(t);
    for (int k = 0; k < s->ncols && !r->failed; k++, x += 4) {
      const double *col = tb_table_column(t, s->cols[k]);
      if (!col || !rows) {
        set_error(r, "record.columns: '%s' is not a column of the record", s->cols[k]);
        break;
      }
      double mx = -INFINITY, mn = INFINITY, sum = 0;
      for (size_t i = 0; i < rows; i++) {
        mx = fmax(mx, col[i]);
        mn = fmin(mn, col[i]);
        sum += col[i];
      }
      x[0] = mx, x[1] = mn, x[2] = sum / (double)rows, x[3] = col[rows - 1];
    }
    if (s->nchecks && !r->failed) {
      tb_verification_set_linear_modes(v, tb_runner_provide_modes, runner);
      if (tb_verification_run(v, c, t)) {
        set_error(r, "%s", tb_verification_error(v));
      } else {
        for (int k = 0; k < s->nchecks; k++)
          for (int q = 0; q < tb_verification_count(v); q++) {
            const tb_check_result *cr = tb_verification_result(v, q);
            if (strcmp(cr->name, s->checks[k])) continue;
            r->v[3 * k] = cr->measured;
            r->v[3 * k + 1] = cr->rel_error;
            r->v[3 * k + 2] = cr->applicable ? (cr->passed ? 1 : 0) : NAN;
          }
      }
    }
  }
  remove(path);
out:
  tb_verification_free(v);
  tb_table_free(t);
  tb_case_free(c);
  return r->failed;
}

static int sweep_job(int k, tb_runner *runner, void *user)
{
  tb_sweep *s = user;
  const int index = s->todo[k];
  run_result *r = &s->runs[index];
  run_one(s, index, runner, r);
  r->done = 1;
  journal_append(s, index);
  return r->failed;
}

static void sweep_done(int k, int status, void *user)
{
  (void)status;
  tb_sweep *s = user;
  const int index = s->todo[k];
  if (s->opts->run_done) s->opts->run_done(index, s->runs[index].failed ? s->runs[index].error : NULL, s->opts->user);
}

static void sweep_progress(const tb_jobs_progress *p, void *user)
{
  tb_sweep *s = user;
  s->opts->progress(p, s->opts->user);
}

/* Reads the journal: the runs it holds into s->runs; keeps its complete
 * lines (a line cut by an interruption is cut off). */
static int read_journal(tb_sweep *s, const char *header)
{
  FILE *f = fopen(s->journal_path, "r");
  if (!f) return errno == ENOENT ? 0 : sfail(s, TB_RUNNER_EIO, "%s: cannot open: %s", s->journal_path, strerror(errno));
  char *line = NULL;
  size_t cap = 0;
  ssize_t n;
  long good = 0;
  int lineno = 0, status = 0;
  while (!status && (n = getline(&line, &cap, f)) > 0) {
    lineno++;
    if (line[n - 1] != '\n') break; /* cut short */
    line[n - 1] = 0;
    if (lineno == 1) {
      if (strcmp(line, header))
        status = sfail(s, TB_RUNNER_EIO,
                       "%s:1: journal: written for another spec or base case (%s; this spec: %s): remove it, or run "
                       "without --resume to start again",
                       s->journal_path, line, header);
      good += n;
      continue;
    }
    char *save = NULL;
    char *tag = strtok_r(line, "\t", &save), *idx = strtok_r(NULL, "\t", &save), *key = strtok_r(NULL, "\t", &save),
         *st = strtok_r(NULL, "\t", &save), *vals = strtok_r(NULL, "\t", &save), *err = strtok_r(NULL, "", &save);
    char *end;
    const long index = idx ? strtol(idx, &end, 10) : -1;
    char want[4096] = "";
    if (index >= 0 && index < s->nruns) run_key(s, (int)index, want, sizeof want);
    if (!tag || strcmp(tag, "run") || index < 0 || index >= s->nruns || !key || strcmp(key, want) || !st || !vals) {
      status = sfail(s, TB_RUNNER_EIO, "%s:%d: journal: not a run of this sweep", s->journal_path, lineno);
      break;
    }
    run_result *r = &s->runs[index];
    char *p = vals;
    for (int k = 0; k < s->nvalues; k++) {
      r->v[k] = strtod(p, &end);
      if (end == p) {
        status = sfail(s, TB_RUNNER_EIO, "%s:%d: journal: %d values, this sweep records %d", s->journal_path, lineno,
                       k, s->nvalues);
        break;
      }
      p = end;
    }
    if (status) break;
    r->done = 1;
    r->failed = !strcmp(st, "failed");
    free(r->error);
    r->error = r->failed ? strdup(err ? err : "") : NULL;
    good += n;
  }
  free(line);
  fclose(f);
  if (!status && truncate(s->journal_path, (off_t)good))
    status = sfail(s, TB_RUNNER_EIO, "%s: cannot be truncated: %s", s->journal_path, strerror(errno));
  return status;
}

static void json_string(FILE *f, const char *t)
{
  fputc('"', f);
  for (const unsigned char *p = (const unsigned char *)t; *p; p++) {
    if (*p == '"' || *p == '\\') fprintf(f, "\\%c", *p);
    else if (*p < 0x20) fprintf(f, "\\u%04x", *p);
    else fputc(*p, f);
  }
  fputc('"', f);
}

static void json_number(FILE *f, double v)
{
  if (isfinite(v)) fprintf(f, "%.17g", v);
  else fputs("null", f);
}

static void csv_number(FILE *f, double v)
{
  if (isnan(v)) fputs("nan", f);
  else fprintf(f, "%.17g", v);
}

static int write_outputs(tb_sweep *s)
{
  const tb_case_spec *base = tb_case_get(s->base);
  char m[1024];
  tb_atomic_file a;
  if (tb_atomic_open(&a, s->csv_path, m, sizeof m)) return sfail(s, TB_RUNNER_EIO, "%s", m);
  FILE *f = a.f;
  fprintf(f, "# tetherbench-sweep-csv: 1\n# sweep: %s\n# case: %s\n# generator: tetherbench %s\n", s->name, base->id,
          tb_version());
  fprintf(f, "# spec_hash: %016llx\n# combine: %s\n# runs: %d\n# failed: %d\n", s->hash, s->zip ? "zip" : "product",
          s->nruns, s->failed);
  for (int i = 0; i < s->nruns; i++)
    if (s->runs[i].failed) fprintf(f, "# run.%d.error: %s\n", i, s->runs[i].error ? s->runs[i].error : "");
  fputs("index", f);
  for (int p = 0; p < s->nparams; p++) fprintf(f, ",%s", s->params[p].name);
  fputs(",status", f);
  for (int k = 0; k < s->nchecks; k++)
    fprintf(f, ",%s.measured,%s.rel_error,%s.pass", s->checks[k], s->checks[k], s->checks[k]);
  fputs(",cpu_seconds,steps", f);
  for (int k = 0; k < s->ncols; k++) fprintf(f, ",%s.max,%s.min,%s.mean,%s.final", s->cols[k], s->cols[k], s->cols[k], s->cols[k]);
  fputc('\n', f);
  for (int i = 0; i < s->nruns; i++) {
    fprintf(f, "%d", i);
    for (int p = 0; p < s->nparams; p++) {
      const int k = value_index(s, i, p);
      char t[64];
      if (isnan(s->params[p].num[k])) fprintf(f, ",%s", s->params[p].text[k]);
      else shortest(s->params[p].num[k], t, sizeof t), fprintf(f, ",%s", t);
    }
    fputs(s->runs[i].failed ? ",failed" : ",ok", f);
    for (int k = 0; k < s->nvalues; k++) fputc(',', f), csv_number(f, s->runs[i].v[k]);
    fputc('\n', f);
  }
  if (tb_atomic_commit(&a, m, sizeof m)) return sfail(s, TB_RUNNER_EIO, "%s", m);
  if (tb_atomic_open(&a, s->json_path, m, sizeof m)) return sfail(s, TB_RUNNER_EIO, "%s", m);
  f = a.f;
  fputs("{\n  \"sweep\": ", f);
  json_string(f, s->name);
  fputs(",\n  \"case\": ", f);
  json_string(f, base->id);
  fprintf(f, ",\n  \"generator\": \"tetherbench %s\",\n  \"spec_hash\": \"%016llx\",\n  \"combine\": \"%s\",\n",
          tb_version(), s->hash, s->zip ? "zip" : "product");
  fprintf(f, "  \"failed\": %d,\n  \"parameters\": [", s->failed);
  for (int p = 0; p < s->nparams; p++) fputs(p ? ", " : "", f), json_string(f, s->params[p].name);
  fputs("],\n  \"runs\": [", f);
  for (int i = 0; i < s->nruns; i++) {
    const run_result *r = &s->runs[i];
    fprintf(f, "%s\n    {\"index\": %d, \"parameters\": {", i ? "," : "", i);
    for (int p = 0; p < s->nparams; p++) {
      const int k = value_index(s, i, p);
      fputs(p ? ", " : "", f);
      json_string(f, s->params[p].name);
      fputs(": ", f);
      char t[64];
      if (isnan(s->params[p].num[k])) json_string(f, s->params[p].text[k]);
      else shortest(s->params[p].num[k], t, sizeof t), fputs(t, f);
    }
    fprintf(f, "}, \"status\": \"%s\"", r->failed ? "failed" : "ok");
    if (r->failed) fputs(", \"error\": ", f), json_string(f, r->error ? r->error : "");
    fputs(", \"checks\": [", f);
    for (int k = 0; k < s->nchecks; k++) {
      fputs(k ? ", " : "", f);
      fputs("{\"name\": ", f);
      json_string(f, s->checks[k]);
      fputs(", \"measured\": ", f);
      json_number(f, r->v[3 * k]);
      fputs(", \"rel_error\": ", f);
      json_number(f, r->v[3 * k + 1]);
      fputs(", \"passed\": ", f);
      fputs(isnan(r->v[3 * k + 2]) ? "null" : r->v[3 * k + 2] != 0 ? "true" : "false", f);
      fputc('}', f);
    }
    const double *x = r->v + 3 * s->nchecks;
    fputs("], \"cpu_seconds\": ", f);
    json_number(f, x[0]);
    fputs(", \"steps\": ", f);
    json_number(f, x[1]);
    fputs(", \"columns\": {", f);
    for (int k = 0; k < s->ncols; k++) {
      fputs(k ? ", " : "", f);
      json_string(f, s->cols[k]);
      const double *y = x + 2 + 4 * k;
      fputs(": {\"max\": ", f);
      json_number(f, y[0]);
      fputs(", \"min\": ", f);
      json_number(f, y[1]);
      fputs(", \"mean\": ", f);
      json_number(f, y[2]);
      fputs(", \"final\": ", f);
      json_number(f, y[3]);
      fputc('}', f);
    }
    fputs("}}", f);
  }
  fputs("\n  ]\n}\n", f);
  if (tb_atomic_commit(&a, m, sizeof m)) return sfail(s, TB_RUNNER_EIO, "%s", m);
  return 0;
}

/* What every execution does first: the paths, the results, the journal
 * read (resume) and opened, the runs still to run in s->todo; their number. */
static int prepare(tb_sweep *s, const tb_sweep_options *o, int *count)
{
  clear_runs(s);
  s->failed = s->resumed = 0;
  s->journal_status = 0;
  s->opts = o;
  const char *prefix = o->output && *o->output ? o->output : s->name;
  sp(s->csv_path, sizeof s->csv_path, "%s.csv", prefix);
  sp(s->json_path, sizeof s->json_path, "%s.json", prefix);
  sp(s->journal_path, sizeof s->journal_path, "%s.journal", prefix);
  char m[1024];
  if (tb_atomic_check(s->csv_path, m, sizeof m) || tb_atomic_check(s->json_path, m, sizeof m))
    return sfail(s, TB_RUNNER_EIO, "%s", m);
  s->runs = calloc((size_t)s->nruns, sizeof *s->runs);
  s->todo = calloc((size_t)s->nruns, sizeof *s->todo);
  if (!s->runs || !s->todo) return sfail(s, TB_RUNNER_ENOMEM, "out of memory");
  for (int i = 0; i < s->nruns; i++)
    if (!(s->runs[i].v = calloc((size_t)s->nvalues + 1, sizeof(double)))) return sfail(s, TB_RUNNER_ENOMEM, "out of memory");
  char header[160];
  sp(header, sizeof header, "tetherbench-sweep-journal 1 spec_hash %016llx runs %d values %d", s->hash, s->nruns,
     s->nvalues);
  const int status = o->resume ? read_journal(s, header) : 0;
  if (status) return status;
  bool fresh = true;
  for (int i = 0; i < s->nruns; i++) fresh &= !s->runs[i].done;
  s->journal_fd = open(s->journal_path, O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (fresh ? O_TRUNC : 0), 0644);
  if (s->journal_fd < 0) return sfail(s, TB_RUNNER_EIO, "%s: cannot be written: %s", s->journal_path, strerror(errno));
  if (fresh) {
    const size_t hl = strlen(header);
    header[hl] = '\n';
    if (write(s->journal_fd, header, hl + 1) != (ssize_t)(hl + 1) || fsync(s->journal_fd)) {
      close(s->journal_fd);
      s->journal_fd = -1;
      return sfail(s, TB_RUNNER_EIO, "%s: cannot be written: %s", s->journal_path, strerror(errno));
    }
  }
  *count = 0;
  for (int i = 0; i < s->nruns; i++) {
    if (s->runs[i].done) s->resumed++;
    else s->todo[(*count)++] = i;
  }
  return 0;
}

/* The positions in s->todo (count of them) in the order to start their
 * runs, the most expensive first; NULL: run order. */
static int *longest_first(const tb_sweep *s, int count)
{
  double *cost = count > 1 && s->cost ? malloc((size_t)count * sizeof *cost) : NULL;
  for (int k = 0; cost && k < count; k++) cost[k] = s->cost[s->todo[k]];
  int *order = tb_runner_longest_first(cost, count);
  free(cost);
  return order;
}

/* After every run: the journal closed, the outputs written. */
static int finish(tb_sweep *s)
{
  if (s->journal_fd >= 0) close(s->journal_fd);
  s->journal_fd = -1;
  if (s->journal_status)
    return sfail(s, TB_RUNNER_EIO, "%s: a run could not be recorded (disk full?)", s->journal_path);
  for (int i = 0; i < s->nruns; i++) s->failed += s->runs[i].failed;
  return write_outputs(s);
}

int tb_sweep_execute(tb_sweep *s, tb_runner *settings, const tb_sweep_options *o)
{
  if (!s) return TB_RUNNER_EINVAL;
  if (!o || !s->nruns) return sfail(s, TB_RUNNER_EINVAL, "tb_sweep_execute: no options, or no sweep read");
  int count;
  int status = prepare(s, o, &count);
  if (status) {
    if (s->journal_fd >= 0) close(s->journal_fd);
    s->journal_fd = -1;
    return status;
  }
  /* on one thread the order does not change the time: the runs go in run order */
  const int threads = o->threads ? o->threads : tb_runner_default_threads();
  int *order = threads > 1 ? longest_first(s, count) : NULL;
  const tb_jobs pool = {.threads = o->threads, .run = sweep_job, .done = sweep_done,
                        .progress = o->progress ? sweep_progress : NULL, .user = s, .start_order = order};
  status = count ? tb_runner_run_many(settings, count, &pool) : 0;
  free(order);
  if (status) {
    close(s->journal_fd);
    s->journal_fd = -1;
    return sfail(s, status, "%s", settings ? tb_runner_error(settings) : "the worker threads cannot start");
  }
  return finish(s);
}

/* ---- over the processes of an MPI job ---- */

#ifdef TB_MPI
#include <mpi.h>

/* A run's result as bytes (tb_jobs.pack): failed, the message's length,
 * the values, the message; the run's message is released after. */
static int sweep_pack(int k, void *user, void **bytes, size_t *size)
{
  tb_sweep *s = user;
  run_result *r = &s->runs[s->todo[k]];
  const int el = r->error ? (int)strlen(r->error) : 0;
  const int head[2] = {r->failed, el};
  const size_t values = (size_t)s->nvalues * sizeof(double);
  char *b = malloc(sizeof head + values + (size_t)el);
  if (!b) return -1;
  memcpy(b, head, sizeof head);
  memcpy(b + sizeof head, r->v, values);
  if (el) memcpy(b + sizeof head + values, r->error, (size_t)el);
  *bytes = b;
  *size = sizeof head + values + (size_t)el;
  free(r->error);
  r->error = NULL;
  return 0;
}

/* Process 0 (tb_jobs.unpack): the run's result back, journaled at once. */
static int sweep_unpack(int k, void *user, const void *bytes, size_t size)
{
  tb_sweep *s = user;
  run_result *r = &s->runs[s->todo[k]];
  int head[2];
  const size_t fixed = sizeof head + (size_t)s->nvalues * sizeof(double);
  if (size < sizeof head) return -1;
  memcpy(head, bytes, sizeof head);
  if (head[1] < 0 || size != fixed + (size_t)head[1]) return -1;
  memcpy(r->v, (const char *)bytes + sizeof head, (size_t)s->nvalues * sizeof(double));
  r->failed = head[0];
  free(r->error);
  r->error = NULL;
  if (r->failed) {
    if (!(r->error = malloc((size_t)head[1] + 1))) return -1;
    memcpy(r->error, (const char *)bytes + fixed, (size_t)head[1]);
    r->error[head[1]] = 0;
  }
  r->done = 1;
  journal_append(s, s->todo[k]);
  return 0;
}

/* A process other than 0: room for the results of the runs it may be
 * given, and the list of runs to run (process 0's, broadcast). */
static int prepare_worker(tb_sweep *s, const tb_sweep_options *o, int count)
{
  clear_runs(s);
  s->opts = o;
  s->runs = calloc((size_t)s->nruns, sizeof *s->runs);
  s->todo = calloc((size_t)(count > 0 ? count : 1), sizeof *s->todo);
  int bad = !s->runs || !s->todo;
  for (int i = 0; !bad && i < s->nruns; i++) bad = !(s->runs[i].v = calloc((size_t)s->nvalues + 1, sizeof(double)));
  return bad ? sfail(s, TB_RUNNER_ENOMEM, "out of memory") : 0;
}

int tb_sweep_execute_mpi(tb_sweep *s, int loaded, tb_runner *settings, const tb_sweep_options *o, int *rank_out)
{
  if (!s || !o || !rank_out) return TB_RUNNER_EINVAL;
  int rank, size;
  char m[256];
  if (tb_runner_mpi_start(&rank, &size, m, sizeof m)) return sfail(s, TB_RUNNER_EINVAL, "%s", m);
  *rank_out = rank;
  /* every process read the same spec: the same hash, or none runs */
  unsigned long long hash = loaded ? s->hash : 0;
  MPI_Bcast(&hash, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  int bad = !loaded || hash != s->hash || (rank == 0 && !s->nruns), any_bad = 0;
  MPI_Allreduce(&bad, &any_bad, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (any_bad) {
    if (!loaded) return TB_RUNNER_ECASE; /* s says why */
    return sfail(s, TB_RUNNER_ECASE, "%s: not the spec every process of the MPI job read", s->source);
  }
  if (size == 1) return tb_sweep_execute(s, settings, o);
  /* process 0 reads the journal and decides what is left to run */
  int plan[2] = {0, 0}; /* go, count */
  int status = 0;
  if (rank == 0) {
    status = prepare(s, o, &plan[1]);
    plan[0] = !status;
  }
  MPI_Bcast(plan, 2, MPI_INT, 0, MPI_COMM_WORLD);
  if (!plan[0]) {
    if (s->journal_fd >= 0) close(s->journal_fd);
    s->journal_fd = -1;
    return rank == 0 ? status : TB_RUNNER_OK;
  }
  if (rank != 0 && prepare_worker(s, o, plan[1])) {
    fprintf(stderr, "tetherbench: sweep: process %d: %s\n", rank, s->error);
    MPI_Abort(MPI_COMM_WORLD, 2); /* the collective below cannot go on without it */
  }
  if (plan[1]) MPI_Bcast(s->todo, plan[1], MPI_INT, 0, MPI_COMM_WORLD);
  int *order = rank == 0 ? longest_first(s, plan[1]) : NULL;
  const tb_jobs pool = {.run = sweep_job, .done = sweep_done, .progress = o->progress ? sweep_progress : NULL,
                        .user = s, .start_order = order, .pack = sweep_pack, .unpack = sweep_unpack};
  status = tb_runner_run_many_mpi(settings, plan[1], &pool);
  free(order);
  if (status) status = sfail(s, status, "%s", settings ? tb_runner_error(settings) : "the MPI pool failed");
  if (rank != 0) return status;
  const int fs = finish(s);
  return status ? status : fs;
}
#else
int tb_sweep_execute_mpi(tb_sweep *s, int loaded, tb_runner *settings, const tb_sweep_options *o, int *rank)
{
  (void)loaded, (void)settings, (void)o;
  char m[256];
  tb_runner_mpi_start(rank, NULL, m, sizeof m);
  return s ? sfail(s, TB_RUNNER_EINVAL, "--mpi: %s", m) : TB_RUNNER_EINVAL;
}
#endif
