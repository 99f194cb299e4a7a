/*
 * verification.c - a case's checks on a record: what `tetherbench validate`
 * runs on any simulator's file and `check` on the suite's own.
 */
#include "verify_impl.h"
#include "record.h"

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_interp.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include <gsl/gsl_multifit.h>

/* Metadata is compared with the case to this relative precision: the file
 * should carry the case's constants as written (17 digits round-trip them). */
#define META_TOLERANCE 1e-12
/* Spectral lines weaker than this fraction of the strongest are not matched
 * to a predicted frequency (docs/cases.md, "Checks"). */
#define LINE_FLOOR 1e-6
#define MAX_PEAKS 8
#define MAX_MODES 4096

struct tb_verification {
  char error[1024];
  tb_linear_modes_fn linear_modes;
  void *linear_modes_user;
  int count;
  tb_check_result results[TB_CASE_MAX_CHECKS + 1];
  bool passed;
  /* the linearised model's modes, computed once per run when needed */
  double *modes;
  int nmodes;
};

__attribute__((format(printf, 3, 4))) static int vfail(tb_verification *v, int status, const char *fmt, ...)
{
  char raw[sizeof v->error];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(raw, sizeof raw, fmt, ap);
  va_end(ap);
  tb_sanitize(v->error, sizeof v->error, raw);
  return status;
}

tb_verification *tb_verification_create(void) { return calloc(1, sizeof(tb_verification)); }

void tb_verification_free(tb_verification *v)
{
  if (!v) return;
  free(v->modes);
  free(v);
}

const char *tb_verification_error(const tb_verification *v) { return v ? v->error : "no verification (NULL)"; }

int tb_verification_set_linear_modes(tb_verification *v, tb_linear_modes_fn fn, void *user)
{
  if (!v) return TB_VERIFY_EINVAL;
  v->linear_modes = fn;
  v->linear_modes_user = user;
  return TB_VERIFY_OK;
}

int tb_verification_count(const tb_verification *v) { return v ? v->count : 0; }

const tb_check_result *tb_verification_result(const tb_verification *v, int i)
{
  return v && i >= 0 && i < v->count ? &v->results[i] : NULL;
}

int tb_verification_passed(const tb_verification *v) { return v && v->count > 0 && v->passed; }

static const char metadata_reason[] =
    "the file's metadata must describe the case's physical situation (docs/output-format.md)";

/* The bytes of a verdict: this header, then per result the result (its
 * reason pointer cleared) and where its reason is. */
typedef struct {
  char magic[8];
  int count, passed;
} saved_head;
static const char saved_magic[8] = "tbverd1";

int tb_verification_save(const tb_verification *v, const tb_case *c, void **bytes, size_t *size)
{
  const tb_case_spec *cs = tb_case_get(c);
  if (!v || !cs || !bytes || !size) return TB_VERIFY_EINVAL;
  const size_t one = sizeof(tb_check_result) + sizeof(int);
  char *b = malloc(sizeof(saved_head) + (size_t)v->count * one);
  if (!b) return TB_VERIFY_ENOMEM;
  saved_head h = {.count = v->count, .passed = v->passed};
  memcpy(h.magic, saved_magic, sizeof h.magic);
  memcpy(b, &h, sizeof h);
  for (int i = 0; i < v->count; i++) {
    tb_check_result r = v->results[i];
    /* -1: no reason, -2: the metadata check's, else the case's check k */
    int where = r.reason == metadata_reason ? -2 : -1;
    for (int k = 0; k < cs->nchecks && where == -1; k++)
      if (r.reason == cs->checks[k].reason) where = k;
    r.reason = NULL;
    memcpy(b + sizeof h + (size_t)i * one, &r, sizeof r);
    memcpy(b + sizeof h + (size_t)i * one + sizeof r, &where, sizeof where);
  }
  *bytes = b;
  *size = sizeof h + (size_t)v->count * one;
  return TB_VERIFY_OK;
}

int tb_verification_restore(tb_verification *v, const tb_case *c, const void *bytes, size_t size)
{
  const tb_case_spec *cs = tb_case_get(c);
  if (!v || !cs || !bytes) return TB_VERIFY_EINVAL;
  const size_t one = sizeof(tb_check_result) + sizeof(int);
  saved_head h;
  if (size < sizeof h) return vfail(v, TB_VERIFY_EINVAL, "tb_verification_restore: not a saved verdict");
  memcpy(&h, bytes, sizeof h);
  if (memcmp(h.magic, saved_magic, sizeof h.magic) || h.count < 0 || h.count > TB_CASE_MAX_CHECKS + 1 ||
      size != sizeof h + (size_t)h.count * one)
    return vfail(v, TB_VERIFY_EINVAL, "tb_verification_restore: not a saved verdict");
  tb_check_result results[TB_CASE_MAX_CHECKS + 1];
  for (int i = 0; i < h.count; i++) {
    int where;
    memcpy(&results[i], (const char *)bytes + sizeof h + (size_t)i * one, sizeof results[i]);
    memcpy(&where, (const char *)bytes + sizeof h + (size_t)i * one + sizeof results[i], sizeof where);
    if (where < -2 || where >= cs->nchecks)
      return vfail(v, TB_VERIFY_EINVAL, "tb_verification_restore: a verdict on another case");
    results[i].reason = where == -2 ? metadata_reason : where >= 0 ? cs->checks[where].reason : NULL;
    results[i].name[sizeof results[i].name - 1] = 0;
    results[i].hint[sizeof results[i].hint - 1] = 0;
  }
  memcpy(v->results, results, (size_t)h.count * sizeof results[0]);
  v->count = h.count;
  v->passed = h.passed != 0;
  return TB_VERIFY_OK;
}

/* ---- the record against the case ---- */

/* Where a metadata key is (or would be: line 1 of a file). */
static const char *meta_at(const tb_table *t, const char *key, char *buf, size_t n)
{
  const size_t l = tb_table_meta_line(t, key);
  return tb_record_at(t, l ? l : tb_table_row_line(t, 0) ? 1 : 0, buf, n);
}

static const char *row_at(const tb_table *t, size_t row, char *buf, size_t n)
{
  return tb_record_at(t, tb_table_row_line(t, row), buf, n);
}

static int match_case(tb_verification *v, const tb_case_spec *c, const tb_table *t)
{
  const char *id = tb_table_meta(t, "case");
  char at[600];
  if (!id)
    return vfail(v, TB_VERIFY_ERECORD, "%s: case: the metadata line '# case: %s' is missing (docs/output-format.md)",
                 meta_at(t, "case", at, sizeof at), c->id);
  if (strcmp(id, c->id) != 0)
    return vfail(v, TB_VERIFY_ERECORD, "%s: case: the file is for case '%s', not '%s'", meta_at(t, "case", at, sizeof at),
                 id, c->id);
  return 0;
}

/* Rows used: those at t <= t_end; the record must start at 0 and reach the
 * case's run length (its last sample at or after t_end - dt_out). */
static int match_time(tb_verification *v, const tb_case_spec *c, const tb_table *t, size_t *rows)
{
  const double *tt = tb_table_column(t, "t");
  const size_t n = tb_table_rows(t);
  const double dt = c->run.dt_out, t_end = c->run.t_end;
  if (!tt || n == 0) return vfail(v, TB_VERIFY_ERECORD, "%s: t: no rows", tb_table_name(t));
  char at[600];
  if (fabs(tt[0]) > 1e-9 * dt)
    return vfail(v, TB_VERIFY_ERECORD, "%s: t: the record starts at %.9g s; the case starts at t = 0",
                 row_at(t, 0, at, sizeof at), tt[0]);
  size_t k = 0;
  while (k < n && tt[k] <= t_end * (1 + 1e-12) + 1e-9 * dt) k++;
  const double need = t_end - dt * (1 + 1e-9);
  if (tt[k - 1] < need) {
    char unit[96];
    if (!isnan(c->run.orbits)) snprintf(unit, sizeof unit, " (%g orbits of %.6f s)", c->run.orbits, c->run.period);
    else unit[0] = 0;
    return vfail(v, TB_VERIFY_ERECORD,
                 "%s: t: the record ends at %.9g s; the case runs to %.9g s%s: its last sample must be at or "
                 "after t_end - dt_out = %.9g s",
                 row_at(t, k - 1, at, sizeof at), tt[k - 1], t_end, unit, t_end - dt);
  }
  *rows = k;
  return 0;
}

/* Metadata that contradicts the case: a failed check "metadata" naming every
 * disagreement (the file simulated another physical situation). */
static void match_metadata(tb_verification *v, const tb_case_spec *c, const tb_table *t)
{
  struct {
    const char *key;
    double value;
  } want[TB_CASE_MAX_BODIES + 5];
  int n = 0;
  want[n].key = "mu", want[n++].value = c->gravity.mu;
  want[n].key = "Re", want[n++].value = c->gravity.Re;
  want[n].key = "J2", want[n++].value = c->gravity.J2;
  want[n].key = "J3", want[n++].value = c->gravity.J3;
  want[n].key = "J4", want[n++].value = c->gravity.J4;
  char keys[TB_CASE_MAX_BODIES][TB_NAME_MAX + 16];
  for (int i = 0; i < c->nbodies; i++) {
    /* a body next to a massive segment carries part of its mass in a bead model */
    bool lumped = false;
    for (int k = i - 1; k <= i; k++) lumped |= k >= 0 && k < c->nsegments && c->segments[k].mass > 0;
    if (lumped) continue;
    snprintf(keys[i], sizeof keys[i], "body.%s.mass", c->bodies[i].name);
    want[n].key = keys[i], want[n++].value = c->bodies[i].mass;
  }
  tb_check_result *r = &v->results[v->count];
  memset(r, 0, sizeof *r);
  snprintf(r->name, sizeof r->name, "metadata");
  r->reason = metadata_reason;
  r->tolerance = META_TOLERANCE;
  r->passed = 1;
  r->applicable = 1;
  size_t used = 0;
  for (int k = 0; k < n; k++) {
    const char *text = tb_table_meta(t, want[k].key);
    if (!text) continue;
    char *end;
    const double got = strtod(text, &end);
    const double w = want[k].value;
    const double err = isinf(w) ? (got == w ? 0 : INFINITY) : w != 0 ? fabs(got - w) / fabs(w) : fabs(got);
    if (*end == 0 && err <= META_TOLERANCE) continue;
    if (r->passed) {
      r->measured = got;
      r->expected = w;
      r->rel_error = *end ? INFINITY : err;
      r->passed = 0;
    }
    char safe[64], line[32] = "";
    tb_sanitize(safe, sizeof safe, text);
    if (tb_table_meta_line(t, want[k].key)) snprintf(line, sizeof line, "line %zu: ", tb_table_meta_line(t, want[k].key));
    used += (size_t)snprintf(r->hint + used, used < sizeof r->hint ? sizeof r->hint - used : 0,
                             "%s%s%s is %s in the file, %.17g in the case", used ? "; " : "", line, want[k].key, safe, w);
    if (used >= sizeof r->hint) used = sizeof r->hint - 1;
  }
  if (!r->passed) v->count++;
}

/* ---- spectral lines ---- */

static int uniform_dt(tb_verification *v, const tb_case_spec *c, const tb_table *t, size_t rows, double *dt)
{
  const double *tt = tb_table_column(t, "t");
  if (rows < 16)
    return vfail(v, TB_VERIFY_ERECORD, "%s: t: %zu rows are too few for a spectrum (at least 16)", tb_table_name(t), rows);
  *dt = (tt[rows - 1] - tt[0]) / (double)(rows - 1);
  for (size_t i = 0; i < rows; i++)
    if (fabs(tt[i] - tt[0] - (double)i * *dt) > 1e-6 * *dt)
    {
      char at[600];
      return vfail(v, TB_VERIFY_ERECORD, "%s: t: not uniformly sampled near t = %.9g s (the spectral checks need a "
                   "fixed interval)", row_at(t, i, at, sizeof at), tt[i]);
    }
  if (*dt > c->run.dt_out * (1 + 1e-9))
    return vfail(v, TB_VERIFY_ERECORD, "%s: t: sampled every %.9g s; the case's checks need %.9g s or finer",
                 tb_table_name(t), *dt, c->run.dt_out);
  return 0;
}

/* The line of x nearest omega_hint among those at least LINE_FLOOR of the strongest. */
static int nearest_line(tb_verification *v, const tb_table *t, const double *x, size_t rows, double dt, double t0,
                        double omega_hint, const char *column, tb_peak *line)
{
  tb_peak peaks[MAX_PEAKS];
  tb_spectrum *s = tb_spectrum_create();
  if (!s) return vfail(v, TB_VERIFY_ENOMEM, "out of memory");
  const int np = tb_spectrum_analyse(s, x, rows, dt, t0, MAX_PEAKS, peaks);
  if (np < 0) {
    const int st = vfail(v, TB_VERIFY_ERECORD, "%s: %s: %s", tb_table_name(t), column, tb_spectrum_error(s));
    tb_spectrum_free(s);
    return st;
  }
  tb_spectrum_free(s);
  if (np == 0) return vfail(v, TB_VERIFY_ERECORD, "%s: %s: no spectral line found (is the column constant?)", tb_table_name(t), column);
  int best = 0;
  for (int i = 1; i < np; i++)
    if (peaks[i].amplitude >= LINE_FLOOR * peaks[0].amplitude &&
        fabs(peaks[i].omega - omega_hint) < fabs(peaks[best].omega - omega_hint))
      best = i;
  *line = peaks[best];
  return 0;
}

/* ---- expected values ---- */

/* The frequency at which a solution's line is looked for: the output itself
 * for frequencies; for an amplitude or a decay rate, the solution's matching
 * frequency output ("omega", or omega_X for decay_X). */
static int line_frequency(const tb_expectation *x, const tb_case *c, double *omega, char *why, size_t whylen)
{
  if (x->kind == TB_OUTPUT_FREQUENCY) return tb_expectation_value(x, c, 0, omega, why, whylen);
  const char *name = x->solution->outputs[x->output].name;
  char want[96];
  if (!strncmp(name, "decay_", 6)) snprintf(want, sizeof want, "omega_%s", name + 6);
  else snprintf(want, sizeof want, "omega");
  tb_expectation f = *x;
  f.output = -1;
  for (int i = 0; i < x->solution->noutputs; i++)
    if (!strcmp(x->solution->outputs[i].name, want)) f.output = i;
  if (f.output < 0) {
    snprintf(why, whylen, "%s has no %s to find the line at", x->solution->name, want);
    return -1;
  }
  f.kind = TB_OUTPUT_FREQUENCY;
  return tb_expectation_value(&f, c, 0, omega, why, whylen);
}

static int bead_model_value(tb_verification *v, const tb_case *c, const tb_expectation *x, double *value)
{
  char why[512];
  tb_expectation inner = *x;
  inner.bead_model = false;
  double target;
  if (tb_expectation_value(&inner, c, 0, &target, why, sizeof why))
    return vfail(v, TB_VERIFY_ECASE, "%s: expected: %s", tb_case_get(c)->source, why);
  if (!v->linear_modes)
    return vfail(v, TB_VERIFY_EPROVIDER,
                 "%s: expected: bead-model: needs the linearised bead model, which this program does not provide "
                 "(tetherbench::runner does)", tb_case_get(c)->source);
  if (!v->modes) {
    v->modes = malloc(MAX_MODES * sizeof *v->modes);
    if (!v->modes) return vfail(v, TB_VERIFY_ENOMEM, "out of memory");
    char msg[512] = "";
    const int nm = v->linear_modes(c, MAX_MODES, v->modes, v->linear_modes_user, msg, sizeof msg);
    if (nm <= 0) {
      free(v->modes);
      v->modes = NULL;
      return vfail(v, TB_VERIFY_EPROVIDER, "%s: expected: bead-model: %s", tb_case_get(c)->source,
                   nm == 0 ? "the linearised model has no oscillatory mode" : msg);
    }
    v->nmodes = nm;
  }
  /* the linearised model's mode nearest the continuum one: the "precise
   * numerical" reference for this N */
  int best = 0;
  for (int i = 1; i < v->nmodes; i++)
    if (fabs(v->modes[i] - target) < fabs(v->modes[best] - target)) best = i;
  *value = v->modes[best];
  return 0;
}

/* Whether the record is of the case's own bead model: the beads of every
 * massive segment are there (SEG.b1 .. SEG.bN, no SEG.bN+1) and, where the
 * file gives bead masses, they are the case's. A simulator with another
 * discretisation (more beads, finite elements, a continuum) is checked
 * against the continuum, not against this N's linearised model. */
static bool same_discretisation(const tb_case_spec *c, const tb_table *t)
{
  for (int k = 0; k < c->nsegments; k++) {
    const tb_case_segment *s = &c->segments[k];
    if (!(s->mass > 0)) continue;
    char name[3 * TB_NAME_MAX];
    snprintf(name, sizeof name, "%s.b%d.x", s->name, s->beads);
    if (!tb_table_column(t, name)) return false;
    snprintf(name, sizeof name, "%s.b%d.x", s->name, s->beads + 1);
    if (tb_table_column(t, name)) return false;
    const int N = s->beads;
    const bool node = s->discretisation == TB_DISCRETISATION_NODE;
    const double m1 = c->nbodies == 0 ? (node ? 0.5 * s->mass / (N - 1) : s->mass / N) : (node ? s->mass / (N + 1) : s->mass / N);
    snprintf(name, sizeof name, "body.%s.b1.mass", s->name);
    const char *text = tb_table_meta(t, name);
    if (text && !(fabs(strtod(text, NULL) - m1) <= 1e-12 * m1)) return false;
  }
  return true;
}

static bool massive_case(const tb_case_spec *c)
{
  for (int k = 0; k < c->nsegments; k++)
    if (c->segments[k].mass > 0) return true;
  return false;
}

/* A diagnosis for a failed frequency check: the value a simulator missing a
 * known physical term would produce. */
static void diagnose(const tb_case_spec *c, const tb_expectation *x, double measured, double expected, char *out,
                     size_t n)
{
  if (x->zero || x->bead_model || x->kind != TB_OUTPUT_FREQUENCY) return;
  const char *sol = x->solution->name, *o = x->solution->outputs[x->output].name;
  const double n0 = sqrt(c->gravity.mu / (c->radius * c->radius * c->radius));
  double rigid = NAN;
  const char *what = NULL;
  if (!strcmp(sol, "elastic-dumbbell") && !strcmp(o, "omega_libration"))
    rigid = sqrt(3.0) * n0, what = "the rigid small-amplitude value sqrt(3) n: the finite-length (octupole) term "
                                   "delta L/R, or the elastic stretch, is missing";
  else if (!strcmp(sol, "elastic-dumbbell") && !strcmp(o, "omega_out"))
    rigid = 2.0 * n0, what = "the rigid small-amplitude value 2 n: the finite-length (octupole) term delta L/R is missing";
  else if (!strcmp(sol, "j2-libration") && !strcmp(o, "omega_in"))
    rigid = sqrt(3.0) * n0, what = "sqrt(3) sqrt(mu/R^3), the value without J2: is J2 in the simulated field?";
  else if (!strcmp(sol, "j2-libration") && !strcmp(o, "omega_out"))
    rigid = 2.0 * n0, what = "2 sqrt(mu/R^3), the value without J2: is J2 in the simulated field?";
  if (what && fabs(measured - rigid) < 0.1 * fabs(expected - rigid))
    snprintf(out, n, "the measured frequency is within %.2g of %s; ", fabs(measured - rigid) / rigid, what);
}

/* Points of the local interpolating polynomial between reference rows:
 * degree 7. On wg1-out-of-plane's 5 s rows it errs by 6.4e-10 (theta) and
 * 1.5e-11 (phi) of the largest value halfway between rows, where a natural
 * cubic spline errs by 8e-9 inside and 8e-6 at the ends. */
#define REFERENCE_POINTS 8

/* The reference column rv (n rows at times rt, increasing) at time x: the
 * row's own value at a row's time, else the polynomial through the
 * REFERENCE_POINTS nearest rows (GSL). */
static double reference_at(const double *rt, const double *rv, size_t n, double x, gsl_interp *poly)
{
  size_t lo = 0, hi = n - 1; /* rt[lo] <= x <= rt[hi] */
  while (hi - lo > 1) {
    const size_t mid = lo + (hi - lo) / 2;
    if (rt[mid] <= x) lo = mid;
    else hi = mid;
  }
  const double tol = 1e-9 * fmax(1.0, fabs(x));
  if (fabs(x - rt[lo]) <= tol) return rv[lo];
  if (fabs(x - rt[hi]) <= tol) return rv[hi];
  const size_t m = REFERENCE_POINTS < n ? REFERENCE_POINTS : n;
  size_t first = lo + 1 >= m / 2 ? lo + 1 - m / 2 : 0;
  if (first + m > n) first = n - m;
  /* the window's times increase (the table reader refuses a t that does
   * not): GSL's error handler is never reached */
  gsl_interp_init(poly, rt + first, rv + first, m);
  return gsl_interp_eval(poly, rt + first, rv + first, x, NULL);
}

/* Whether t (times of a record, increasing) holds every reference row
 * time in its span: then a history is compared at those rows only. Between
 * them the reference is known only through its polynomial, which across a
 * control law's acceleration step (MHT, MIMCL) errs by up to 3e-3 of the
 * largest value, far more than the integration: a record every 1 s of
 * elevator-mimcl-4km is within 2.1e-8 of the reference at its rows and
 * 2.9e-3 between them. */
static bool holds_reference_rows(const double *rt, size_t n, const double *t, size_t rows)
{
  if (!rows) return false;
  size_t j = 0;
  for (size_t i = 0; i < n; i++) {
    if (rt[i] < t[0] || rt[i] > t[rows - 1]) continue;
    const double tol = 1e-9 * fmax(1.0, fabs(rt[i]));
    while (j < rows && t[j] < rt[i] - tol) j++;
    if (j == rows || fabs(t[j] - rt[i]) > tol) return false;
  }
  return true;
}

/* Whether x is one of the reference's row times (rt increasing). */
static bool is_reference_time(const double *rt, size_t n, double x)
{
  size_t lo = 0, hi = n;
  while (hi - lo > 1) {
    const size_t mid = lo + (hi - lo) / 2;
    if (rt[mid] <= x) lo = mid;
    else hi = mid;
  }
  const double tol = 1e-9 * fmax(1.0, fabs(x));
  return fabs(x - rt[lo]) <= tol || (lo + 1 < n && fabs(x - rt[lo + 1]) <= tol);
}

typedef struct {
  const double *t, *x;
  size_t n;
  gsl_interp *poly;
} peak_curve;

static double minus_curve(double s, void *p)
{
  const peak_curve *c = p;
  return -reference_at(c->t, c->x, c->n, s, c->poly);
}

/* The maximum of the local polynomial (reference_at) between the rows
 * either side of row k, a strict local maximum of the rows: GSL's Brent
 * minimiser on the bracket (t[k-1], t[k], t[k+1]). */
static void refine_peak(const double *t, const double *x, size_t n, size_t k, gsl_interp *poly, double *value,
                        double *when)
{
  *value = x[k];
  *when = t[k];
  peak_curve pc = {t, x, n, poly};
  gsl_function f = {minus_curve, &pc};
  gsl_min_fminimizer *m = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
  if (!m) return;
  /* the bracket holds: -x[k] is below both neighbours (the caller's test) */
  if (gsl_min_fminimizer_set_with_values(m, &f, t[k], -x[k], t[k - 1], -x[k - 1], t[k + 1], -x[k + 1]) == GSL_SUCCESS) {
    /* a peak's time is defined to about sqrt(value error / curvature):
     * 1e-12 of the bracket is far below that */
    const double eps = 1e-12 * (t[k + 1] - t[k - 1]);
    for (int it = 0; it < 200; it++) {
      if (gsl_min_fminimizer_iterate(m) != GSL_SUCCESS) break;
      if (gsl_min_test_interval(gsl_min_fminimizer_x_lower(m), gsl_min_fminimizer_x_upper(m), eps, 0.0) == GSL_SUCCESS)
        break;
    }
    *when = gsl_min_fminimizer_x_minimum(m);
    *value = -gsl_min_fminimizer_f_minimum(m);
  }
  gsl_min_fminimizer_free(m);
}

/* The largest value of column x (n rows at times t, increasing) and its
 * time, between rows too: every strict local maximum of the rows refined
 * (refine_peak), so that records sampled differently find the same peak
 * (the highest row need not be next to the highest peak: a peak between
 * two rows is lower there). The end rows count as they are. A column with
 * a value that is not finite has NAN for both. */
static void column_peak(const double *t, const double *x, size_t n, gsl_interp *poly, double *value, double *when)
{
  *value = -INFINITY;
  *when = NAN;
  for (size_t i = 0; i < n; i++)
    if (!isfinite(x[i])) {
      /* never passes; and GSL's minimiser would stop the program on it */
      *value = *when = NAN;
      return;
    }
  for (size_t i = 0; i < n; i++) {
    double v = x[i], w = t[i];
    if (i > 0 && i + 1 < n && x[i] > x[i - 1] && x[i] > x[i + 1]) refine_peak(t, x, n, i, poly, &v, &w);
    if (v > *value) {
      *value = v;
      *when = w;
    }
  }
}

int tb_column_peak(const double *t, const double *x, size_t n, double *value, double *when)
{
  if (!t || !x || n < REFERENCE_POINTS) return TB_VERIFY_EINVAL;
  gsl_interp *poly = gsl_interp_alloc(gsl_interp_polynomial, REFERENCE_POINTS);
  if (!poly) return TB_VERIFY_ENOMEM;
  column_peak(t, x, n, poly, value, when);
  gsl_interp_free(poly);
  return TB_VERIFY_OK;
}

/* ---- slack intervals ---- */

/* The crossing time on the taut side of a zero-tension run: the zero of
 * the straight line through the two taut rows next to it (p the one next
 * to the run, q the one beyond), limited to the span from row p to the
 * run's nearest row (at time edge); where that line does not fall towards
 * zero (one taut row only, or the tension rising towards the run) the
 * middle of that span. A tension-only segment's tension is EA strain, and
 * the strain crosses zero at a nonzero rate: the line through the taut
 * rows is its first-order Taylor model, where the slack rows (all zero)
 * carry no information. */
static double slack_crossing(double tp, double xp, double tq, double xq, bool have_q, double edge)
{
  if (!have_q || !(xq > xp) || !(xp > 0)) return 0.5 * (tp + edge);
  const double z = tp - xp * (tq - tp) / (xq - xp);
  const double lo = fmin(tp, edge), hi = fmax(tp, edge);
  return fmin(hi, fmax(lo, z));
}

int tb_column_slack_intervals(const double *t, const double *x, size_t n, double *start, double *end, size_t max,
                              size_t *count)
{
  if (!t || !x || !count || n < 2 || (max && (!start || !end))) return TB_VERIFY_EINVAL;
  size_t k = 0;
  for (size_t i = 0; i < n;) {
    /* a row is slack when its tension is zero; a negative one is a push,
     * which a tension-only segment cannot carry: not slack */
    if (x[i] != 0) {
      i++;
      continue;
    }
    size_t j = i;
    while (j < n && x[j] == 0) j++; /* rows i .. j-1 slack */
    double s, e;
    if (i == 0) s = t[0];
    else s = slack_crossing(t[i - 1], x[i - 1], i >= 2 ? t[i - 2] : 0, i >= 2 ? x[i - 2] : 0, i >= 2 && x[i - 2] != 0,
                            t[i]);
    if (j == n) e = t[n - 1];
    else e = slack_crossing(t[j], x[j], j + 1 < n ? t[j + 1] : 0, j + 1 < n ? x[j + 1] : 0, j + 1 < n && x[j + 1] != 0,
                            t[j - 1]);
    if (k < max) {
      start[k] = s;
      end[k] = e;
    }
    k++;
    i = j;
  }
  *count = k;
  return TB_VERIFY_OK;
}

typedef struct {
  double *start, *end;
  size_t n;
} slack_list;

static int slack_list_of(const double *t, const double *x, size_t n, slack_list *l)
{
  l->start = l->end = NULL;
  l->n = 0;
  size_t count = 0;
  if (n < 2) return TB_VERIFY_OK;
  tb_column_slack_intervals(t, x, n, NULL, NULL, 0, &count);
  if (!count) return TB_VERIFY_OK;
  l->start = malloc(count * sizeof *l->start);
  l->end = malloc(count * sizeof *l->end);
  if (!l->start || !l->end) {
    free(l->start);
    free(l->end);
    l->start = l->end = NULL;
    return TB_VERIFY_ENOMEM;
  }
  tb_column_slack_intervals(t, x, n, l->start, l->end, count, &l->n);
  return TB_VERIFY_OK;
}

/* The record's intervals (m) against the reference's (r), paired by
 * overlap: each reference interval must overlap exactly one of the
 * record's and that one no other. The largest shift of a start or an end
 * (s) into *measured, INFINITY when the pairing fails; note says which
 * interval is missing, split, extra or (on a shift) moved most. */
static void compare_slack(const slack_list *r, const slack_list *m, double *measured, char *note, size_t notelen)
{
  *measured = 0;
  note[0] = 0;
  size_t j = 0; /* the record's first interval not yet paired */
  double worst = -1;
  for (size_t k = 0; k < r->n; k++) {
    /* record intervals wholly before this reference interval overlap none */
    if (j < m->n && m->end[j] < r->start[k]) {
      *measured = INFINITY;
      snprintf(note, notelen, "the record's tension is zero from %.3f to %.3f s, where the reference's is not "
               "(between its intervals %zu and %zu); the record has %zu slack intervals, the reference %zu", m->start[j],
               m->end[j], k, k + 1, m->n, r->n);
      return;
    }
    size_t over = 0;
    while (j + over < m->n && m->start[j + over] <= r->end[k]) over++;
    if (over == 0) {
      *measured = INFINITY;
      snprintf(note, notelen, "slack interval %zu of the reference's %zu (%.3f to %.3f s) is missing: the record's "
               "tension is not zero in it (the record has %zu slack intervals)", k + 1, r->n, r->start[k], r->end[k],
               m->n);
      return;
    }
    if (over > 1) {
      *measured = INFINITY;
      snprintf(note, notelen, "slack interval %zu of the reference's %zu (%.3f to %.3f s) is split: the record's "
               "tension is zero from %.3f to %.3f s and again from %.3f s", k + 1, r->n, r->start[k], r->end[k],
               m->start[j], m->end[j], m->start[j + 1]);
      return;
    }
    if (k + 1 < r->n && m->end[j] >= r->start[k + 1]) {
      *measured = INFINITY;
      snprintf(note, notelen, "slack intervals %zu and %zu of the reference's %zu (%.3f to %.3f s and %.3f to %.3f "
               "s) are one in the record (%.3f to %.3f s): its tension does not rise between them", k + 1, k + 2, r->n,
               r->start[k], r->end[k], r->start[k + 1], r->end[k + 1], m->start[j], m->end[j]);
      return;
    }
    const double ds = m->start[j] - r->start[k], de = m->end[j] - r->end[k];
    const double d = fmax(fabs(ds), fabs(de));
    if (d > worst) {
      worst = d;
      const bool at_end = fabs(de) >= fabs(ds);
      snprintf(note, notelen, "slack interval %zu of %zu (the reference's %.3f to %.3f s): the record's %s at %.9g s, "
               "%.3g s %s", k + 1, r->n, r->start[k], r->end[k], at_end ? "ends" : "starts",
               at_end ? m->end[j] : m->start[j], d, (at_end ? de : ds) > 0 ? "later" : "earlier");
    }
    j++;
  }
  if (j < m->n) {
    *measured = INFINITY;
    snprintf(note, notelen, "the record's tension is zero from %.3f to %.3f s, after the reference's last slack "
             "interval; the record has %zu slack intervals, the reference %zu", m->start[j], m->end[j], m->n, r->n);
    return;
  }
  *measured = worst < 0 ? 0 : worst;
}

/* The largest departure of a record's column from the case's reference
 * output, over the largest |reference|, compared at the record's times
 * (reference_at), with expected 0; or for the peak measures the record's
 * peak (value or time) and the reference's. Times outside the reference
 * are refused. */
static int reference_deviation(tb_verification *v, const tb_case_spec *c, const tb_check_spec *k, const double *tt,
                               const double *col, size_t rows, double *measured, double *expected, char *note,
                               size_t notelen)
{
  const char *text = tb_reference_text(c->id);
  if (!text)
    return vfail(v, TB_VERIFY_ECASE,
                 "%s:%d: expected: there is no reference output for '%s' (make one with tetherbench reference; "
                 "reference/README.md)", c->source, k->line, c->id);
  tb_table *ref = tb_table_create();
  if (!ref) return vfail(v, TB_VERIFY_ENOMEM, "out of memory");
  char name[160];
  snprintf(name, sizeof name, "reference/%s/reference.csv", c->id);
  int status = TB_VERIFY_OK;
  if (tb_table_parse(ref, name, text, strlen(text))) {
    status = vfail(v, TB_VERIFY_ERECORD, "%s", tb_table_error(ref));
  } else {
    const double *rt = tb_table_column(ref, "t"), *rv = tb_table_column(ref, k->column);
    const size_t n = tb_table_rows(ref);
    if (!rt || !rv || n < REFERENCE_POINTS) {
      status = vfail(v, TB_VERIFY_ECASE, "%s:%d: column: the reference output %s has no %s (or no t, or fewer than "
                     "%d rows)", c->source, k->line, name, k->column, REFERENCE_POINTS);
    } else if (rows && (tt[0] < rt[0] || tt[rows - 1] > rt[n - 1] + (rt[n - 1] - rt[n - 2]))) {
      status = vfail(v, TB_VERIFY_ERECORD, "record: t from %g to %g s: the reference covers %g to %g s only", tt[0],
                     tt[rows - 1], rt[0], rt[n - 1]);
    } else {
      /* The reference's last row is the last of its sampling before the
       * run's end; a record sampled more finely goes on to the end: its
       * rows after the reference's last are not compared. */
      while (rows && tt[rows - 1] > rt[n - 1]) rows--;
      gsl_interp *poly = gsl_interp_alloc(gsl_interp_polynomial, REFERENCE_POINTS);
      if (!poly) {
        status = vfail(v, TB_VERIFY_ENOMEM, "out of memory");
      } else {
        if (k->measure == TB_MEASURE_SLACK_INTERVALS) {
          /* the same rule on both: at the same rows its error is common to them */
          slack_list ms, es;
          bool finite = true;
          for (size_t i = 0; i < rows; i++) finite &= isfinite(col[i]) != 0;
          *measured = NAN; /* a value that is not finite: never passes */
          if (finite) {
            if (slack_list_of(tt, col, rows, &ms) || slack_list_of(rt, rv, n, &es)) {
              status = vfail(v, TB_VERIFY_ENOMEM, "out of memory");
              free(ms.start);
              free(ms.end);
            } else {
              compare_slack(&es, &ms, measured, note, notelen);
              free(ms.start);
              free(ms.end);
              free(es.start);
              free(es.end);
            }
          }
          *expected = 0;
        } else if (k->measure == TB_MEASURE_PEAK || k->measure == TB_MEASURE_PEAK_TIME) {
          double mv, mt, ev, et;
          column_peak(tt, col, rows, poly, &mv, &mt);
          column_peak(rt, rv, n, poly, &ev, &et);
          const bool value = k->measure == TB_MEASURE_PEAK;
          *measured = value ? mv : mt;
          *expected = value ? ev : et;
        } else {
          double dev = 0, amp = 0;
          for (size_t i = 0; i < n; i++) amp = fmax(amp, fabs(rv[i]));
          const bool at_rows = holds_reference_rows(rt, n, tt, rows);
          for (size_t i = 0; i < rows; i++) {
            if (at_rows && !is_reference_time(rt, n, tt[i])) continue;
            const double d = fabs(col[i] - reference_at(rt, rv, n, tt[i], poly));
            dev = isnan(d) || isnan(dev) ? NAN : fmax(dev, d);
          }
          *measured = amp > 0 ? dev / amp : dev;
          *expected = 0;
        }
        gsl_interp_free(poly);
      }
    }
  }
  tb_table_free(ref);
  return status;
}

int tb_reference_difference(const char *id, const char *column, const double *t, const double *x, size_t rows,
                            double *diff)
{
  if (!id || !column || (rows && (!t || !x || !diff))) return TB_VERIFY_EINVAL;
  const char *text = tb_reference_text(id);
  if (!text) return TB_VERIFY_ECASE;
  tb_table *ref = tb_table_create();
  if (!ref) return TB_VERIFY_ENOMEM;
  int status = TB_VERIFY_ECASE;
  if (!tb_table_parse(ref, "reference", text, strlen(text))) {
    const double *rt = tb_table_column(ref, "t"), *rv = tb_table_column(ref, column);
    const size_t n = tb_table_rows(ref);
    gsl_interp *poly = rt && rv && n >= REFERENCE_POINTS ? gsl_interp_alloc(gsl_interp_polynomial, REFERENCE_POINTS)
                                                         : NULL;
    if (poly) {
      /* the scale and the values as reference_deviation's, so that the
       * largest |diff| is a max-deviation check's measured value exactly */
      double amp = 0;
      for (size_t i = 0; i < n; i++) amp = fmax(amp, fabs(rv[i]));
      const bool at_rows = holds_reference_rows(rt, n, t, rows);
      for (size_t i = 0; i < rows; i++) {
        const bool compared = t[i] >= rt[0] && t[i] <= rt[n - 1] && (!at_rows || is_reference_time(rt, n, t[i]));
        const double d = !compared ? NAN : x[i] - reference_at(rt, rv, n, t[i], poly);
        diff[i] = amp > 0 ? d / amp : d;
      }
      gsl_interp_free(poly);
      status = TB_VERIFY_OK;
    } else if (rt && rv && n >= REFERENCE_POINTS) {
      status = TB_VERIFY_ENOMEM;
    }
  }
  tb_table_free(ref);
  return status;
}

/* ---- the windowed measures ---- */

/* Zero padding of band-amplitude's spectrum: bins 1/16 of the window's own
 * 2 pi / T apart, so a line between bins is read within 1 % (Hann). */
#define BAND_PAD 16

/* x over rows [a, b) less its least-squares quadratic in time (GSL), into
 * r[0 .. b - a): the slow part (a quasi-static response, a thermal
 * relaxation) would leak into the band through the window. */
static int detrend(const double *tt, const double *x, size_t a, size_t b, double *r)
{
  const size_t n = b - a;
  const double tm = 0.5 * (tt[a] + tt[b - 1]), h = 0.5 * (tt[b - 1] - tt[a]);
  gsl_matrix *X = gsl_matrix_alloc(n, 3), *cov = gsl_matrix_alloc(3, 3);
  gsl_vector *y = gsl_vector_alloc(n), *c = gsl_vector_alloc(3);
  gsl_multifit_linear_workspace *w = gsl_multifit_linear_alloc(n, 3);
  int st = X && cov && y && c && w ? 0 : -1;
  if (!st) {
    for (size_t i = 0; i < n; i++) {
      const double u = (tt[a + i] - tm) / h; /* in [-1, 1]: a well-conditioned design */
      gsl_matrix_set(X, i, 0, 1.0);
      gsl_matrix_set(X, i, 1, u);
      gsl_matrix_set(X, i, 2, u * u);
      gsl_vector_set(y, i, x[a + i]);
    }
    double chisq;
    st = gsl_multifit_linear(X, y, c, cov, &chisq, w);
    for (size_t i = 0; !st && i < n; i++) {
      const double u = (tt[a + i] - tm) / h;
      r[i] = x[a + i] - (gsl_vector_get(c, 0) + gsl_vector_get(c, 1) * u + gsl_vector_get(c, 2) * u * u);
    }
  }
  gsl_multifit_linear_free(w);
  gsl_vector_free(c);
  gsl_vector_free(y);
  gsl_matrix_free(cov);
  gsl_matrix_free(X);
  return st;
}

/* The phasor (cos, sin parts) of the detrended r over rows [a, b) at
 * angular frequency w, Hann-weighted, on the record's own time, so that an
 * undisturbed line has the same phasor in any window. */
typedef struct {
  const double *tt, *r; /* r[0] is row a */
  size_t a, b;
} phasor_window;

static void window_phasor(const phasor_window *q, double w, double z[2])
{
  const double T = q->tt[q->b - 1] - q->tt[q->a];
  double W = 0, cs = 0, sn = 0;
  for (size_t i = q->a; i < q->b; i++) {
    const double h = 0.5 - 0.5 * cos(2 * M_PI * (q->tt[i] - q->tt[q->a]) / T), r = q->r[i - q->a];
    W += h;
    cs += h * r * cos(w * q->tt[i]);
    sn += h * r * sin(w * q->tt[i]);
  }
  z[0] = 2 * cs / W;
  z[1] = 2 * sn / W;
}

static double minus_phasor_amplitude(double w, void *p)
{
  double z[2];
  window_phasor(p, w, z);
  return -hypot(z[0], z[1]);
}

/* band-jump: the line's frequency is the strongest in the band over the
 * window's second half (scanned at an eighth of its bin, then GSL's Brent
 * minimiser), and the measure the change of its phasor from the first half
 * to the second: an undamped mode keeps ringing, so a kick shows in its
 * phasor, not in its amplitude. NAN when out of memory. */
static double band_jump(const double *tt, const double *x, size_t lo, size_t split_before, size_t split_after, size_t hi,
                        const double band[2])
{
  double *rb = malloc((split_before - lo) * sizeof *rb), *ra = malloc((hi - split_after) * sizeof *ra);
  if (!rb || !ra || detrend(tt, x, lo, split_before, rb) || detrend(tt, x, split_after, hi, ra)) {
    free(rb);
    free(ra);
    return NAN;
  }
  phasor_window before = {tt, rb, lo, split_before}, after = {tt, ra, split_after, hi};
  const double T = tt[hi - 1] - tt[split_after], wlo = 2 * M_PI / band[1], whi = 2 * M_PI / band[0];
  const int nw = (int)ceil((whi - wlo) / (2 * M_PI / T / 8));
  double best = wlo, fbest = INFINITY;
  int ibest = 0;
  for (int i = 0; i <= nw; i++) {
    const double w = wlo + (whi - wlo) * i / (nw > 0 ? nw : 1), f = minus_phasor_amplitude(w, &after);
    if (f < fbest) fbest = f, best = w, ibest = i;
  }
  if (ibest > 0 && ibest < nw) {
    const double w0 = wlo + (whi - wlo) * (ibest - 1) / nw, w1 = wlo + (whi - wlo) * (ibest + 1) / nw;
    gsl_function f = {minus_phasor_amplitude, &after};
    gsl_min_fminimizer *m = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
    if (m && gsl_min_fminimizer_set_with_values(m, &f, best, fbest, w0, minus_phasor_amplitude(w0, &after), w1,
                                                minus_phasor_amplitude(w1, &after)) == GSL_SUCCESS) {
      /* 1e-9 of the frequency: its phase error over the window far below 1e-4 rad */
      for (int it = 0; it < 100; it++) {
        if (gsl_min_fminimizer_iterate(m) != GSL_SUCCESS) break;
        if (gsl_min_test_interval(gsl_min_fminimizer_x_lower(m), gsl_min_fminimizer_x_upper(m), 1e-9 * best, 0.0) ==
            GSL_SUCCESS)
          break;
      }
      best = gsl_min_fminimizer_x_minimum(m);
    }
    gsl_min_fminimizer_free(m);
  }
  double zb[2], za[2];
  window_phasor(&before, best, zb);
  window_phasor(&after, best, za);
  free(rb);
  free(ra);
  return hypot(za[0] - zb[0], za[1] - zb[1]);
}

/* mean, slope, mean-change, max-change, band-amplitude, band-jump,
 * crossing-time of column x over the check's window (docs/cases.md, "Checks"). The change is
 * from the record's first row, at t = 0; mean and slope subtract nothing. */
static int windowed_measure(tb_verification *v, const tb_case_spec *c, const tb_table *t, const tb_check_spec *k,
                            const double *tt, const double *x, size_t rows, double *measured)
{
  size_t lo = 0, hi = rows; /* rows [lo, hi) */
  if (!isnan(k->window[0])) {
    while (lo < rows && tt[lo] < k->window[0] - 1e-9 * fmax(1.0, k->window[0])) lo++;
    while (hi > lo && tt[hi - 1] > k->window[1] + 1e-9 * fmax(1.0, k->window[1])) hi--;
  }
  const size_t n = hi - lo;
  const size_t need = k->measure == TB_MEASURE_BAND_AMPLITUDE ? 16 : 2;
  if (n < need)
    return vfail(v, TB_VERIFY_ERECORD, "%s: check '%s': %zu rows in its window (%g to %g s), at least %zu needed",
                 tb_table_name(t), k->name, n, k->window[0], k->window[1], need);
  const double base = x[0];
  for (size_t i = lo; i < hi; i++)
    if (!isfinite(x[i])) {
      *measured = NAN; /* never passes */
      return 0;
    }
  switch (k->measure) {
  case TB_MEASURE_MEAN:
  case TB_MEASURE_MEAN_CHANGE: {
    /* trapezoids: the time mean, whatever the sampling */
    const double b = k->measure == TB_MEASURE_MEAN ? 0 : base;
    double sum = 0;
    for (size_t i = lo + 1; i < hi; i++) sum += 0.5 * (x[i] + x[i - 1] - 2 * b) * (tt[i] - tt[i - 1]);
    *measured = sum / (tt[hi - 1] - tt[lo]);
    return 0;
  }
  case TB_MEASURE_SLOPE: {
    /* least squares of x on the other column y over the window's rows:
     * sum (y - <y>)(x - <x>) / sum (y - <y>)^2, means first (no cancellation) */
    const double *y = tb_table_column(t, k->against);
    if (!y) {
      char at[600];
      return vfail(v, TB_VERIFY_ERECORD, "%s: %s: column missing from the header (needed by check '%s')",
                   tb_record_at(t, tb_table_header_line(t), at, sizeof at), k->against, k->name);
    }
    double mx = 0, my = 0;
    for (size_t i = lo; i < hi; i++) {
      if (!isfinite(y[i])) {
        *measured = NAN;
        return 0;
      }
      mx += x[i] / (double)n;
      my += y[i] / (double)n;
    }
    double sxy = 0, syy = 0;
    for (size_t i = lo; i < hi; i++) {
      sxy += (y[i] - my) * (x[i] - mx);
      syy += (y[i] - my) * (y[i] - my);
    }
    /* an `against` constant to rounding defines no slope */
    const double floor = 1e-12 * fmax(fabs(my), DBL_MIN);
    *measured = syy > (double)n * floor * floor ? sxy / syy : NAN;
    return 0;
  }
  case TB_MEASURE_BAND_JUMP: {
    /* the halves meet at the window's middle, each holding the row there */
    const double mid = 0.5 * (k->window[0] + k->window[1]), tiny = 1e-9 * fmax(1.0, mid);
    size_t sb = lo, sa = lo;
    while (sb < hi && tt[sb] <= mid + tiny) sb++;
    while (sa < hi && tt[sa] < mid - tiny) sa++;
    if (sb - lo < 16 || hi - sa < 16)
      return vfail(v, TB_VERIFY_ERECORD, "%s: check '%s': %zu and %zu rows in the halves of its window (%g to %g s), "
                   "at least 16 each needed", tb_table_name(t), k->name, sb - lo, hi - sa, k->window[0], k->window[1]);
    *measured = band_jump(tt, x, lo, sb, sa, hi, k->band);
    return 0;
  }
  case TB_MEASURE_MAX_CHANGE: {
    double m = 0;
    for (size_t i = lo; i < hi; i++) m = fmax(m, fabs(x[i] - base));
    *measured = m;
    return 0;
  }
  case TB_MEASURE_CROSSING_TIME: {
    /* the first row at or past the level, and the straight line from the
     * row before it */
    *measured = NAN;
    for (size_t i = lo; i < hi; i++) {
      const double y = (x[i] - base) / k->level;
      if (y >= 1) {
        if (i == lo) *measured = tt[i];
        else {
          const double y0 = (x[i - 1] - base) / k->level;
          *measured = tt[i - 1] + (1 - y0) / (y - y0) * (tt[i] - tt[i - 1]);
        }
        break;
      }
    }
    return 0;
  }
  default: break;
  }
  /* band-amplitude: the amplitude spectrum of the window (mean removed,
   * Hann, zero-padded), its largest bin between the band's frequencies */
  double dt;
  int st = uniform_dt(v, c, t, rows, &dt);
  if (st) return st;
  const size_t bins = tb_spectrum_amplitude_bins(n, BAND_PAD);
  double *omega = malloc(bins * sizeof *omega), *amp = malloc(bins * sizeof *amp);
  if (!omega || !amp) {
    free(omega);
    free(amp);
    return vfail(v, TB_VERIFY_ENOMEM, "out of memory");
  }
  st = tb_spectrum_amplitude(x + lo, n, dt, BAND_PAD, omega, amp);
  if (st) {
    free(omega);
    free(amp);
    return vfail(v, TB_VERIFY_ERECORD, "%s: %s: %s", tb_table_name(t), k->column, tb_compare_strerror(st));
  }
  const double wlo = 2 * M_PI / k->band[1], whi = 2 * M_PI / k->band[0];
  double best = -1;
  for (size_t i = 0; i < bins; i++)
    if (omega[i] >= wlo && omega[i] <= whi) best = fmax(best, amp[i]);
  free(omega);
  free(amp);
  if (best < 0)
    return vfail(v, TB_VERIFY_ERECORD, "%s: check '%s': the band %g to %g s holds no frequency of the window's "
                 "spectrum (sampled every %g s)", tb_table_name(t), k->name, k->band[0], k->band[1], dt);
  *measured = best;
  return 0;
}

/* ---- one check ---- */

static int evaluate(tb_verification *v, const tb_case *cs, tb_record *rec, const tb_check_spec *k, tb_check_result *r)
{
  const tb_case_spec *c = rec->spec;
  const tb_table *t = rec->table;
  const size_t rows = rec->rows;
  const double *tt = tb_table_column(t, "t");
  char why[512] = "", note[sizeof r->hint] = "";
  memset(r, 0, sizeof *r);
  snprintf(r->name, sizeof r->name, "%s", k->name);
  r->measure = k->measure;
  r->tolerance = k->tolerance;
  r->reason = k->reason;
  tb_expectation x;
  if (tb_expectation_parse(k->expected, &x, why, sizeof why))
    return vfail(v, TB_VERIFY_ECASE, "%s:%d: expected: %s", c->source, k->line, why);
  const double *col = NULL;
  if (!tb_measure_reads_state(k->measure) && !(col = tb_table_column(t, k->column))) {
    char at[600];
    return vfail(v, TB_VERIFY_ERECORD, "%s: %s: column missing from the header (needed by check '%s')",
                 tb_record_at(t, tb_table_header_line(t), at, sizeof at), k->column, k->name);
  }
  double expected = 0;
  r->applicable = 1;
  if ((x.bead_model || (x.reference && massive_case(c) && !c->reference.continuum)) && !same_discretisation(c, t)) {
    r->applicable = 0;
    r->passed = 1;
    r->measured = r->expected = r->rel_error = NAN;
    snprintf(r->hint, sizeof r->hint, "%s",
             x.bead_model ? "not applicable: the record is not of the case's bead model (another bead count or bead "
                            "masses); it is checked against the continuum instead"
                          : "not applicable: the reference output is of the case's bead model, and the record is not "
                            "(another bead count or bead masses; reference/README.md)");
    return 0;
  }
  if (x.bead_model) {
    const int s = bead_model_value(v, cs, &x, &expected);
    if (s) return s;
  } else if (x.constant) {
    expected = x.value;
  } else if (x.kind != TB_OUTPUT_SERIES && tb_expectation_value(&x, cs, 0, &expected, why, sizeof why)) {
    return vfail(v, TB_VERIFY_ECASE, "%s:%d: expected: %s", c->source, k->line, why);
  }
  /* The planar pendulum's amplitude dependence: theta'' = -(3 n^2/2) sin 2 theta
   * is a pendulum in 2 theta, whose frequency drops by (2 A)^2/16 = A^2/4
   * at amplitude A (the linearised model's mode is the A = 0 limit). */
  if (k->pendulum_correction == TB_CORRECTION_PENDULUM) expected *= 1.0 - 0.25 * c->initial.theta * c->initial.theta;
  /* Out of the plane from rest: phi'' + [(theta' + n)^2 + 3 n^2] sin phi cos phi = 0
   * is a pendulum in 2 phi at 2n (its frequency drops by phi0^2/4), and
   * the pitch it drives, theta' = (8 n phi0^2/13) (cos 4nt - cos sqrt3 nt),
   * adds 2 n theta' phi, whose part at 2n raises the stiffness by
   * (8/13) n^2 phi0^2: omega = 2n (1 - (1/4 - 1/13) phi0^2) = 2n (1 - 9 phi0^2/52)
   * (docs/analytic/libration-coupling.md). */
  if (k->pendulum_correction == TB_CORRECTION_OUT_OF_PLANE) expected *= 1.0 - 9.0 / 52.0 * c->initial.phi * c->initial.phi;
  switch (k->measure) {
  case TB_MEASURE_PEAK:
  case TB_MEASURE_PEAK_TIME: /* expected: reference (tb_check_validate) */
  case TB_MEASURE_SLACK_INTERVALS:
  case TB_MEASURE_MAX_DEVIATION: {
    r->expected = 0;
    if (x.reference) {
      const int st = reference_deviation(v, c, k, tt, col, rows, &r->measured, &r->expected, note, sizeof note);
      if (st) return st;
      break;
    }
    double dev = 0, amp = 0;
    for (size_t i = 0; i < rows; i++) {
      double e;
      if (tb_expectation_value(&x, cs, tt[i], &e, why, sizeof why))
        return vfail(v, TB_VERIFY_ECASE, "%s:%d: expected: %s", c->source, k->line, why);
      const double d = fabs(col[i] - e);
      dev = isnan(d) || isnan(dev) ? NAN : fmax(dev, d);
      amp = fmax(amp, fabs(e));
    }
    r->measured = amp > 0 ? dev / amp : dev;
    r->expected = 0;
    break;
  }
  case TB_MEASURE_FREQUENCY:
  case TB_MEASURE_AMPLITUDE:
  case TB_MEASURE_DECAY_RATE: {
    double dt = 0, omega;
    if (x.bead_model) omega = expected;
    else if (line_frequency(&x, cs, &omega, why, sizeof why))
      return vfail(v, TB_VERIFY_ECASE, "%s:%d: expected: %s", c->source, k->line, why);
    int s = uniform_dt(v, c, t, rows, &dt);
    if (s) return s;
    tb_peak a, b;
    if (k->measure != TB_MEASURE_DECAY_RATE) {
      if ((s = nearest_line(v, t, col, rows, dt, tt[0], omega, k->column, &a))) return s;
      r->measured = k->measure == TB_MEASURE_FREQUENCY ? a.omega : a.amplitude;
    } else {
      /* The same window on each half sees A(t) = A0 exp(-s t) scaled by the
       * same factor, so the ratio of the two amplitudes is exp(-s T/2). */
      const size_t half = rows / 2;
      if ((s = nearest_line(v, t, col, half, dt, tt[0], omega, k->column, &a)) ||
          (s = nearest_line(v, t, col + half, half, dt, tt[half], omega, k->column, &b)))
        return s;
      r->measured = log(a.amplitude / b.amplitude) / (tt[half] - tt[0]);
    }
    r->expected = expected;
    break;
  }
  case TB_MEASURE_MEAN:
  case TB_MEASURE_SLOPE:
  case TB_MEASURE_MEAN_CHANGE:
  case TB_MEASURE_MAX_CHANGE:
  case TB_MEASURE_BAND_AMPLITUDE:
  case TB_MEASURE_BAND_JUMP:
  case TB_MEASURE_CROSSING_TIME: {
    const int st = windowed_measure(v, c, t, k, tt, col, rows, &r->measured);
    if (st) return st;
    r->expected = x.zero ? 0 : expected;
    break;
  }
  case TB_MEASURE_MAX_OUT_OF_PLANE: {
    if (tb_record_state_columns(rec, false)) return vfail(v, TB_VERIFY_ERECORD, "%s", rec->why);
    double L0;
    r->measured = tb_record_max_out_of_plane(rec, &L0);
    r->expected = expected / L0; /* a plane offset in metres, on the measure's L0 scale */
    break;
  }
  default:
    if (tb_record_state_columns(rec, true) || tb_record_drift(rec, k->measure, &r->measured))
      return vfail(v, TB_VERIFY_ERECORD, "%s", rec->why);
    r->expected = 0;
    break;
  }
  /* Invariants expect zero: the measure is already relative to its scale. */
  r->rel_error = r->expected != 0 ? fabs(r->measured - r->expected) / fabs(r->expected) : fabs(r->measured);
  /* a lower bound (expected zero): the measure itself at least the tolerance */
  r->passed = isfinite(r->rel_error) && (k->lower_bound ? r->rel_error >= r->tolerance : r->rel_error <= r->tolerance);
  if (!r->passed && k->lower_bound && isfinite(r->rel_error)) {
    snprintf(r->hint, sizeof r->hint, "below its lower bound: %s", tb_measure_hint(k->measure));
  } else if (!r->passed) {
    char diag[256] = "";
    diagnose(c, &x, r->measured, r->expected, diag, sizeof diag);
    if (k->measure == TB_MEASURE_SLACK_INTERVALS && note[0])
      snprintf(r->hint, sizeof r->hint, "%s; %s", note, tb_measure_hint(k->measure));
    else if (!isfinite(r->rel_error))
      snprintf(r->hint, sizeof r->hint, "the measured value is not finite: a NaN or infinity in the record, or a "
               "quantity the record leaves undefined; it never passes");
    else if (x.reference && c->reference.continuum)
      snprintf(r->hint, sizeof r->hint, "the history departs from the continuous tether's (reference/%s) by more than "
               "the tolerance: a tether resolved too coarsely (the reason says how fine a model it admits), other "
               "physics or another initial state", c->id);
    else if (x.reference)
      snprintf(r->hint, sizeof r->hint, "the history departs from the reference output (reference/%s) by more than "
               "its error estimate and the allowance: different physics (gravity, masses, EA as the case gives them), "
               "another initial state (docs/cases.md), or too loose a tolerance", c->id);
    else
      snprintf(r->hint, sizeof r->hint, "%s%s", diag, tb_measure_hint(k->measure));
  }
  return 0;
}

int tb_verification_run(tb_verification *v, const tb_case *cs, const tb_table *t)
{
  if (!v) return TB_VERIFY_EINVAL;
  v->count = 0;
  v->passed = false;
  v->error[0] = 0;
  free(v->modes);
  v->modes = NULL;
  const tb_case_spec *c = tb_case_get(cs);
  if (!c || !t) return vfail(v, TB_VERIFY_EINVAL, "tb_verification_run: no case or no record");
  if (c->nchecks == 0) return vfail(v, TB_VERIFY_ECASE, "%s:%d: checks: the case has no checks", c->source, c->checks_line);
  size_t rows = 0;
  int s;
  if ((s = match_case(v, c, t)) || (s = match_time(v, c, t, &rows))) return s;
  tb_record rec = {.spec = c, .table = t, .rows = rows};
  for (int i = 0; i < c->nchecks; i++)
    if ((s = evaluate(v, cs, &rec, &c->checks[i], &v->results[v->count]))) {
      v->count = 0;
      return s;
    } else {
      v->count++;
    }
  match_metadata(v, c, t);
  v->passed = true;
  for (int i = 0; i < v->count; i++) v->passed &= v->results[i].passed != 0;
  return TB_VERIFY_OK;
}

/* ---- agreement of two reference outputs ---- */

static double error_estimate(const tb_table *t, const char *column)
{
  char key[160];
  snprintf(key, sizeof key, "error_estimate.%s", column);
  const char *v = tb_table_meta(t, key);
  char *end;
  const double e = v ? strtod(v, &end) : NAN;
  return v && end != v && e >= 0 ? e : NAN;
}

int tb_reference_agree(const tb_table *a, const tb_table *b, char *report, size_t length)
{
  if (report && length) report[0] = 0;
  if (!a || !b) return TB_VERIFY_EINVAL;
  const size_t rows = tb_table_rows(a);
  const double *ta = tb_table_column(a, "t"), *tb = tb_table_column(b, "t");
  if (!ta || !tb || rows != tb_table_rows(b)) {
    if (report && length) snprintf(report, length, "the two outputs do not have the same rows");
    return TB_VERIFY_ERECORD;
  }
  for (size_t i = 0; i < rows; i++)
    if (fabs(ta[i] - tb[i]) > 1e-9 * fmax(1.0, fabs(ta[i]))) {
      if (report && length) snprintf(report, length, "row %zu: t = %.17g and %.17g", i + 1, ta[i], tb[i]);
      return TB_VERIFY_ERECORD;
    }
  int agree = 1;
  size_t used = 0;
  for (size_t k = 0; k < tb_table_columns(a); k++) {
    const char *name = tb_table_column_name(a, k);
    if (!strcmp(name, "t")) continue;
    const double *x = tb_table_column(a, name), *y = tb_table_column(b, name);
    const double ea = error_estimate(a, name), eb = error_estimate(b, name);
    if (!y || isnan(ea) || isnan(eb)) {
      if (report && length)
        snprintf(report, length, "%s: %s", name, !y ? "missing from the second output" : "no error_estimate metadata");
      return TB_VERIFY_ERECORD;
    }
    double d = 0, m = 0;
    for (size_t i = 0; i < rows; i++) {
      d = fmax(d, fabs(x[i] - y[i]));
      m = fmax(m, fabs(x[i]));
    }
    const double rel = m > 0 ? d / m : d, bound = ea + eb;
    const bool ok = rel <= bound;
    agree &= ok;
    if (report && used < length)
      used += (size_t)snprintf(report + used, length - used, "%s: differ by %.3g, error estimates %.3g + %.3g: %s\n",
                               name, rel, ea, eb, ok ? "agree" : "DISAGREE");
  }
  return agree;
}
