/*
 * study.c - bead-count convergence studies of a case's frequency checks.
 */
#include "verify_impl.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct tb_study {
  char error[1024];
  int nhistories;
  tb_study_history histories[TB_CASE_MAX_CHECKS];
  char columns[TB_CASE_MAX_CHECKS][2 * TB_NAME_MAX];
  int nmodes;
  tb_study_mode modes[TB_CASE_MAX_CHECKS];
  char names[TB_CASE_MAX_CHECKS][TB_NAME_MAX];
  char expected_from[TB_CASE_MAX_CHECKS][2 * TB_NAME_MAX];
  bool passed;
  /* Set by tb_study_begin: the resolutions and which checks are the modes. */
  int count;
  int beads[TB_STUDY_MAX_RESOLUTIONS];
  int idx[TB_CASE_MAX_CHECKS];
  /* Each resolution's own outcome (tb_study_resolution writes only its own
   * slot, so that distinct resolutions may run on distinct threads). */
  int res_status[TB_STUDY_MAX_RESOLUTIONS];
  char res_error[TB_STUDY_MAX_RESOLUTIONS][1024];
  /* A study of histories (tb_study_histories_begin): its axis and levels,
   * and each resolution's record of the studied columns, row-major
   * (t, then each column), until tb_study_histories_end. */
  bool of_histories;
  tb_study_axis axis;
  double levels[TB_STUDY_MAX_RESOLUTIONS];
  double *series[TB_STUDY_MAX_RESOLUTIONS];
  size_t rows[TB_STUDY_MAX_RESOLUTIONS];
};

static void drop_series(tb_study *s)
{
  for (int r = 0; r < TB_STUDY_MAX_RESOLUTIONS; r++) {
    free(s->series[r]);
    s->series[r] = NULL;
    s->rows[r] = 0;
  }
}

__attribute__((format(printf, 3, 4))) static int sfail(tb_study *s, int status, const char *fmt, ...)
{
  char raw[sizeof s->error];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(raw, sizeof raw, fmt, ap);
  va_end(ap);
  tb_sanitize(s->error, sizeof s->error, raw);
  return status;
}

tb_study *tb_study_create(void) { return calloc(1, sizeof(tb_study)); }
void tb_study_free(tb_study *s)
{
  if (s) drop_series(s);
  free(s);
}
const char *tb_study_error(const tb_study *s) { return s ? s->error : "no study (NULL)"; }
int tb_study_passed(const tb_study *s) { return s && (s->nmodes > 0 || s->nhistories > 0) && s->passed; }
int tb_study_mode_count(const tb_study *s) { return s ? s->nmodes : 0; }
int tb_study_history_count(const tb_study *s) { return s ? s->nhistories : 0; }

const tb_study_history *tb_study_history_at(const tb_study *s, int i)
{
  return s && i >= 0 && i < s->nhistories ? &s->histories[i] : NULL;
}

const tb_study_mode *tb_study_mode_at(const tb_study *s, int i)
{
  return s && i >= 0 && i < s->nmodes ? &s->modes[i] : NULL;
}

int tb_study_begin(tb_study *s, const tb_case *base, const int *beads, int count)
{
  if (!s) return TB_VERIFY_EINVAL;
  drop_series(s);
  s->of_histories = false;
  s->nmodes = s->nhistories = 0;
  s->count = 0;
  s->passed = false;
  s->error[0] = 0;
  const tb_case_spec *c = tb_case_get(base);
  if (!c || !beads) return sfail(s, TB_VERIFY_EINVAL, "tb_study_run: no case, bead counts or simulator");
  if (count < 2 || count > TB_STUDY_MAX_RESOLUTIONS)
    return sfail(s, TB_VERIFY_EINVAL, "beads: give 2 to %d bead counts", TB_STUDY_MAX_RESOLUTIONS);
  for (int r = 0; r < count; r++)
    if (beads[r] < 1 || beads[r] > TB_CASE_MAX_BEADS || (r && beads[r] <= beads[r - 1]))
      return sfail(s, TB_VERIFY_EINVAL, "beads: %d: the counts must increase, each from 1 to %d", beads[r],
                   TB_CASE_MAX_BEADS);
  bool massive = false;
  for (int k = 0; k < c->nsegments; k++) massive |= c->segments[k].mass > 0;
  if (!massive)
    return sfail(s, TB_VERIFY_ECASE, "%s:%d: tether: a convergence study needs a segment with mass and beads", c->source,
                 c->tether_line);
  int nmodes = 0;
  for (int i = 0; i < c->nchecks; i++)
    if (c->checks[i].measure == TB_MEASURE_FREQUENCY) s->idx[nmodes++] = i;
  if (!nmodes) {
    return sfail(s, TB_VERIFY_ECASE, "%s:%d: checks: a convergence study needs frequency checks (one per mode)",
                 c->source, c->checks_line);
  }
  for (int m = 0; m < nmodes; m++) {
    const tb_check_spec *k = &c->checks[s->idx[m]];
    snprintf(s->names[m], sizeof s->names[m], "%s", k->name);
    snprintf(s->expected_from[m], sizeof s->expected_from[m], "%s", k->expected);
    s->modes[m] = (tb_study_mode){.name = s->names[m], .expected_from = s->expected_from[m], .count = count,
                                  .every_n = k->every_n};
  }
  for (int r = 0; r < count; r++) {
    s->beads[r] = beads[r];
    s->res_status[r] = TB_VERIFY_EINVAL;
    snprintf(s->res_error[r], sizeof s->res_error[r], "N = %d: not run", beads[r]);
  }
  s->count = count;
  s->nmodes = nmodes;
  return TB_VERIFY_OK;
}

__attribute__((format(printf, 4, 5))) static int rfail(tb_study *s, int r, int status, const char *fmt, ...)
{
  char raw[sizeof s->res_error[r]];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(raw, sizeof raw, fmt, ap);
  va_end(ap);
  tb_sanitize(s->res_error[r], sizeof s->res_error[r], raw);
  return s->res_status[r] = status;
}

int tb_study_resolution(tb_study *s, const tb_case *base, int r, tb_simulate_fn simulate, tb_linear_modes_fn linear_modes,
                        void *user)
{
  if (!s || s->of_histories || r < 0 || r >= s->count) return TB_VERIFY_EINVAL;
  const tb_case_spec *c = tb_case_get(base);
  if (!c || !simulate) return rfail(s, r, TB_VERIFY_EINVAL, "tb_study_run: no case, bead counts or simulator");
  tb_case *cr = tb_case_create();
  tb_table *t = tb_table_create();
  tb_verification *v = tb_verification_create();
  int status = cr && t && v ? TB_VERIFY_OK : rfail(s, r, TB_VERIFY_ENOMEM, "out of memory");
  if (v) tb_verification_set_linear_modes(v, linear_modes, user);
  if (!status) tb_case_copy(cr, base);
  if (!status && tb_case_set_beads(cr, s->beads[r])) status = rfail(s, r, TB_VERIFY_EINVAL, "%s", tb_case_error(cr));
  char msg[1024] = "";
  if (!status && simulate(cr, t, user, msg, sizeof msg))
    status = rfail(s, r, TB_VERIFY_EPROVIDER, "%s (N = %d): %s", c->id, s->beads[r], msg);
  if (!status && tb_verification_run(v, cr, t))
    status = rfail(s, r, TB_VERIFY_ERECORD, "N = %d: %s", s->beads[r], tb_verification_error(v));
  for (int m = 0; !status && m < s->nmodes; m++) {
    const tb_check_result *res = tb_verification_result(v, s->idx[m]);
    tb_study_mode *sm = &s->modes[m];
    sm->beads[r] = s->beads[r];
    sm->measured[r] = res->measured;
    sm->expected[r] = res->expected;
    sm->passed[r] = res->passed;
  }
  if (!status) s->res_status[r] = TB_VERIFY_OK, s->res_error[r][0] = 0;
  tb_case_free(cr);
  tb_table_free(t);
  tb_verification_free(v);
  return status;
}

/* The bytes of a resolution: this, then per mode its value there (a study
 * of frequencies) or its record of t and the studied columns (of histories). */
typedef struct {
  char magic[8];
  int index, of_histories, count, status;
  unsigned long long rows;
  char error[1024];
} saved_resolution;
typedef struct {
  int beads, passed;
  double measured, expected;
} saved_mode;
static const char resolution_magic[8] = "tbres02";

/* The size of the body after the header. */
static size_t saved_body(const tb_study *s, unsigned long long rows)
{
  return s->of_histories ? (size_t)rows * ((size_t)s->nhistories + 1) * sizeof(double)
                         : (size_t)s->nmodes * sizeof(saved_mode);
}

int tb_study_resolution_save(const tb_study *s, int r, void **bytes, size_t *size)
{
  if (!s || r < 0 || r >= s->count || !bytes || !size) return TB_VERIFY_EINVAL;
  saved_resolution h = {.index = r, .of_histories = s->of_histories,
                        .count = s->of_histories ? s->nhistories : s->nmodes, .status = s->res_status[r],
                        .rows = s->of_histories ? s->rows[r] : 0};
  memcpy(h.magic, resolution_magic, sizeof h.magic);
  memcpy(h.error, s->res_error[r], sizeof h.error);
  if (s->of_histories && !s->series[r]) h.rows = 0; /* failed, or not run here */
  const size_t body = saved_body(s, h.rows);
  char *b = malloc(sizeof h + body + 1);
  if (!b) return TB_VERIFY_ENOMEM;
  memcpy(b, &h, sizeof h);
  if (s->of_histories) {
    if (body) memcpy(b + sizeof h, s->series[r], body);
  } else {
    for (int m = 0; m < s->nmodes; m++) {
      const tb_study_mode *sm = &s->modes[m];
      const saved_mode one = {sm->beads[r], sm->passed[r], sm->measured[r], sm->expected[r]};
      memcpy(b + sizeof h + (size_t)m * sizeof one, &one, sizeof one);
    }
  }
  *bytes = b;
  *size = sizeof h + body;
  return TB_VERIFY_OK;
}

int tb_study_resolution_restore(tb_study *s, int r, const void *bytes, size_t size)
{
  if (!s || r < 0 || r >= s->count || !bytes) return TB_VERIFY_EINVAL;
  saved_resolution h;
  if (size < sizeof h) return sfail(s, TB_VERIFY_EINVAL, "tb_study_resolution_restore: not a saved resolution");
  memcpy(&h, bytes, sizeof h);
  const int count = s->of_histories ? s->nhistories : s->nmodes;
  if (memcmp(h.magic, resolution_magic, sizeof h.magic) || h.index != r || h.of_histories != s->of_histories ||
      h.count != count || h.rows > (unsigned long long)(size / sizeof(double)) || size != sizeof h + saved_body(s, h.rows))
    return sfail(s, TB_VERIFY_EINVAL, "tb_study_resolution_restore: not resolution %d of this study", r);
  const char *body = (const char *)bytes + sizeof h;
  if (s->of_histories) {
    double *x = NULL;
    if (h.rows && !(x = malloc(size - sizeof h))) return sfail(s, TB_VERIFY_ENOMEM, "out of memory");
    if (x) memcpy(x, body, size - sizeof h);
    free(s->series[r]);
    s->series[r] = x;
    s->rows[r] = (size_t)h.rows;
  } else {
    for (int m = 0; m < s->nmodes; m++) {
      saved_mode one;
      memcpy(&one, body + (size_t)m * sizeof one, sizeof one);
      tb_study_mode *sm = &s->modes[m];
      sm->beads[r] = one.beads;
      sm->passed[r] = one.passed;
      sm->measured[r] = one.measured;
      sm->expected[r] = one.expected;
    }
  }
  s->res_status[r] = h.status;
  h.error[sizeof h.error - 1] = 0;
  memcpy(s->res_error[r], h.error, sizeof h.error);
  return TB_VERIFY_OK;
}

int tb_study_end(tb_study *s, double expect_order, double order_tolerance)
{
  if (!s) return TB_VERIFY_EINVAL;
  s->passed = false;
  if (!s->count || s->of_histories) {
    s->nmodes = 0;
    return s->error[0] ? TB_VERIFY_EINVAL : sfail(s, TB_VERIFY_EINVAL, "tb_study_end: no study of frequencies begun");
  }
  const int count = s->count;
  /* the first failure in the order of the resolutions, whatever order they ran in */
  for (int r = 0; r < count; r++)
    if (s->res_status[r]) {
      memcpy(s->error, s->res_error[r], sizeof s->error); /* the same size, sanitized already */
      s->nmodes = 0;
      return s->res_status[r];
    }
  bool failed = false;
  for (int m = 0; m < s->nmodes; m++) {
    tb_study_mode *sm = &s->modes[m];
    for (int r = 0; r < count; r++)
      if (sm->every_n && !sm->passed[r]) failed = true;
    /* A continuum value does not depend on N: fit the errors against it; a
     * bead-model reference does, and then the fit is of the measured values
     * alone (successive differences). */
    bool same = true;
    for (int r = 1; r < count; r++) same &= sm->expected[r] == sm->expected[0];
    double N[TB_STUDY_MAX_RESOLUTIONS];
    for (int r = 0; r < count; r++) N[r] = s->beads[r];
    sm->fitted = tb_convergence_fit(N, sm->measured, count, same ? sm->expected[0] : NAN, &sm->fit) == TB_COMPARE_OK;
    sm->order_ok = 1;
    if (sm->fitted && !isnan(expect_order) && !sm->every_n)
      sm->order_ok = fabs(sm->fit.order - expect_order) <= order_tolerance;
    if (!sm->order_ok) failed = true;
  }
  s->passed = !failed;
  return TB_VERIFY_OK;
}

int tb_study_run(tb_study *s, const tb_case *base, const int *beads, int count, double expect_order,
                 double order_tolerance, tb_simulate_fn simulate, tb_linear_modes_fn linear_modes, void *user,
                 tb_study_progress_fn progress, void *progress_user)
{
  if (!s) return TB_VERIFY_EINVAL;
  if (!simulate) {
    s->nmodes = s->count = 0;
    s->passed = false;
    return sfail(s, TB_VERIFY_EINVAL, "tb_study_run: no case, bead counts or simulator");
  }
  int status = tb_study_begin(s, base, beads, count);
  if (status) return status;
  for (int r = 0; r < count; r++) {
    if (progress) progress(r, count, beads[r], progress_user);
    if (tb_study_resolution(s, base, r, simulate, linear_modes, user)) break; /* tb_study_end reports it */
  }
  return tb_study_end(s, expect_order, order_tolerance);
}

/* The simulated record of case cr into *t (a fresh table), or a status. */
/* What a level is called in messages: "N = 16" or "rtol = 1e-08". */
static void level_name(const tb_study *s, int r, char *what, size_t n)
{
  snprintf(what, n, s->axis == TB_STUDY_IN_BEADS ? "N = %.0f" : "rtol = %g", s->levels[r]);
}

int tb_study_histories_begin(tb_study *s, const tb_case *base, tb_study_axis axis, const double *levels, int count,
                             const char *const *columns, int ncolumns)
{
  if (!s) return TB_VERIFY_EINVAL;
  drop_series(s);
  s->nmodes = s->nhistories = 0;
  s->count = 0;
  s->of_histories = true;
  s->passed = false;
  s->error[0] = 0;
  const tb_case_spec *c = tb_case_get(base);
  if (!c || !levels) return sfail(s, TB_VERIFY_EINVAL, "tb_study_run_histories: no case, levels or simulator");
  if (axis != TB_STUDY_IN_BEADS && axis != TB_STUDY_IN_RTOL)
    return sfail(s, TB_VERIFY_EINVAL, "tb_study_run_histories: axis %d is neither beads nor rtol", (int)axis);
  /* three resolutions: two differences are the fewest an order is fitted from */
  if (count < 3 || count > TB_STUDY_MAX_RESOLUTIONS)
    return sfail(s, TB_VERIFY_EINVAL, "%s: give 3 to %d levels", axis ? "rtol" : "beads", TB_STUDY_MAX_RESOLUTIONS);
  for (int r = 0; r < count; r++) {
    const bool ok = axis == TB_STUDY_IN_BEADS
                        ? levels[r] >= 1 && levels[r] <= TB_CASE_MAX_BEADS && levels[r] == floor(levels[r]) &&
                              (!r || levels[r] > levels[r - 1])
                        : levels[r] > 0 && levels[r] < 1 && (!r || levels[r] < levels[r - 1]);
    if (!ok && axis == TB_STUDY_IN_BEADS)
      return sfail(s, TB_VERIFY_EINVAL, "beads: %g: the counts must increase, each a whole number from 1 to %d",
                   levels[r], TB_CASE_MAX_BEADS);
    if (!ok) return sfail(s, TB_VERIFY_EINVAL, "rtol: %g: the tolerances must decrease, each in (0, 1)", levels[r]);
  }
  bool massive = false;
  for (int k = 0; k < c->nsegments; k++) massive |= c->segments[k].mass > 0;
  if (axis == TB_STUDY_IN_BEADS && !massive)
    return sfail(s, TB_VERIFY_ECASE, "%s:%d: tether: a study in beads needs a segment with mass and beads", c->source,
                 c->tether_line);
  if (columns && ncolumns > 0) {
    if (ncolumns > TB_CASE_MAX_CHECKS)
      return sfail(s, TB_VERIFY_EINVAL, "columns: %d given, at most %d", ncolumns, TB_CASE_MAX_CHECKS);
    for (int k = 0; k < ncolumns; k++) {
      if (!columns[k] || !columns[k][0] || strlen(columns[k]) >= sizeof s->columns[0] || !strcmp(columns[k], "t")) {
        s->nhistories = 0;
        return sfail(s, TB_VERIFY_EINVAL, "columns: '%s' is not a column to study", columns[k] ? columns[k] : "");
      }
      snprintf(s->columns[s->nhistories++], sizeof s->columns[0], "%s", columns[k]);
    }
  } else {
    for (int i = 0; i < c->nchecks; i++) {
      if (strcmp(c->checks[i].expected, "reference") || !strcmp(c->checks[i].column, "state")) continue;
      bool seen = false; /* a column's peak and history are both reference checks */
      for (int h = 0; h < s->nhistories; h++) seen |= !strcmp(s->columns[h], c->checks[i].column);
      if (!seen) snprintf(s->columns[s->nhistories++], sizeof s->columns[0], "%s", c->checks[i].column);
    }
    if (!s->nhistories)
      return sfail(s, TB_VERIFY_ECASE, "%s:%d: checks: no reference checks: name the columns to study", c->source,
                   c->checks_line);
  }
  for (int h = 0; h < s->nhistories; h++)
    s->histories[h] = (tb_study_history){.column = s->columns[h], .count = count};
  s->axis = axis;
  for (int r = 0; r < count; r++) {
    s->levels[r] = levels[r];
    char what[64];
    level_name(s, r, what, sizeof what);
    s->res_status[r] = TB_VERIFY_EINVAL;
    snprintf(s->res_error[r], sizeof s->res_error[r], "%s: not run", what);
  }
  s->count = count;
  return TB_VERIFY_OK;
}

int tb_study_histories_resolution(tb_study *s, const tb_case *base, int r, tb_simulate_fn simulate, void *user)
{
  if (!s || !s->of_histories || r < 0 || r >= s->count) return TB_VERIFY_EINVAL;
  if (!tb_case_get(base) || !simulate)
    return rfail(s, r, TB_VERIFY_EINVAL, "tb_study_histories_resolution: no case or simulator");
  char what[64];
  level_name(s, r, what, sizeof what);
  tb_case *cr = tb_case_create();
  tb_table *t = tb_table_create();
  int status = cr && t ? TB_VERIFY_OK : rfail(s, r, TB_VERIFY_ENOMEM, "out of memory");
  if (!status) {
    tb_case_copy(cr, base);
    /* The study runs no checks; a check's bead column may not exist at another N. */
    cr->spec.nchecks = 0;
    const int set = s->axis == TB_STUDY_IN_BEADS ? tb_case_set_beads(cr, (int)s->levels[r])
                                                 : tb_case_set_run(cr, NULL, s->levels[r], NAN, NAN);
    if (set) status = rfail(s, r, TB_VERIFY_EINVAL, "%s", tb_case_error(cr));
  }
  char msg[1024] = "";
  if (!status && simulate(cr, t, user, msg, sizeof msg))
    status = rfail(s, r, TB_VERIFY_EPROVIDER, "%s (%s): %s", tb_case_get(base)->id, what, msg);
  const double *time = status ? NULL : tb_table_column(t, "t");
  if (!status && !time) status = rfail(s, r, TB_VERIFY_ERECORD, "%s: the record has no t column", what);
  for (int h = 0; h < s->nhistories && !status; h++)
    if (!tb_table_column(t, s->columns[h]))
      status = rfail(s, r, TB_VERIFY_ERECORD, "%s: the record has no column %s", what, s->columns[h]);
  if (!status) {
    /* keep only t and the studied columns, row-major */
    const size_t rows = tb_table_rows(t), width = (size_t)s->nhistories + 1;
    double *x = malloc((rows ? rows : 1) * width * sizeof *x);
    if (!x) {
      status = rfail(s, r, TB_VERIFY_ENOMEM, "out of memory");
    } else {
      for (size_t i = 0; i < rows; i++) x[i * width] = time[i];
      for (int h = 0; h < s->nhistories; h++) {
        const double *col = tb_table_column(t, s->columns[h]);
        for (size_t i = 0; i < rows; i++) x[i * width + 1 + (size_t)h] = col[i];
      }
      free(s->series[r]);
      s->series[r] = x;
      s->rows[r] = rows;
      s->res_status[r] = TB_VERIFY_OK;
      s->res_error[r][0] = 0;
    }
  }
  tb_case_free(cr);
  tb_table_free(t);
  return status;
}

int tb_study_histories_end(tb_study *s, double expect_order, double order_tolerance)
{
  if (!s) return TB_VERIFY_EINVAL;
  s->passed = false;
  if (!s->of_histories || !s->count) {
    s->nhistories = 0;
    return s->error[0] ? TB_VERIFY_EINVAL : sfail(s, TB_VERIFY_EINVAL, "tb_study_histories_end: no study begun");
  }
  const int count = s->count, width = s->nhistories + 1;
  int status = TB_VERIFY_OK;
  /* the first failure in the order of the levels, whatever order they ran in */
  for (int r = 0; r < count && !status; r++)
    if (s->res_status[r]) {
      memcpy(s->error, s->res_error[r], sizeof s->error); /* the same size, sanitized already */
      status = s->res_status[r];
    }
  /* Differences row by row: both records must hold the same times. */
  for (int r = 1; r < count && !status; r++) {
    char what[64];
    level_name(s, r, what, sizeof what);
    const size_t rows = s->rows[r];
    const double *x = s->series[r], *xp = s->series[r - 1];
    if (s->rows[r - 1] != rows) {
      status = sfail(s, TB_VERIFY_ERECORD, "%s: %zu rows against %zu at the previous level: the records must share their rows",
                     what, rows, s->rows[r - 1]);
      break;
    }
    for (size_t i = 0; i < rows && !status; i++)
      if (fabs(x[i * width] - xp[i * width]) > 1e-9 * fmax(1.0, fabs(x[i * width])))
        status = sfail(s, TB_VERIFY_ERECORD, "%s: row %zu at t = %.17g against %.17g at the previous level", what, i,
                       x[i * width], xp[i * width]);
    for (int h = 0; h < s->nhistories && !status; h++) {
      double d = 0;
      for (size_t i = 0; i < rows; i++) d = fmax(d, fabs(x[i * width + 1 + h] - xp[i * width + 1 + h]));
      s->histories[h].difference[r - 1] = d;
    }
  }
  for (int h = 0; h < s->nhistories && !status; h++) {
    double scale = 0;
    for (size_t i = 0; i < s->rows[count - 1]; i++) scale = fmax(scale, fabs(s->series[count - 1][i * width + 1 + h]));
    s->histories[h].scale = scale;
  }
  drop_series(s);
  if (status) {
    s->nhistories = 0;
    return status;
  }
  bool failed = false;
  for (int h = 0; h < s->nhistories; h++) {
    tb_study_history *sh = &s->histories[h];
    double N[TB_STUDY_MAX_RESOLUTIONS];
    for (int r = 0; r < count; r++) {
      sh->level[r] = s->levels[r];
      N[r] = s->axis == TB_STUDY_IN_BEADS ? s->levels[r] : 1.0 / s->levels[r];
    }
    sh->fitted = tb_convergence_fit_differences(N, sh->difference, count, &sh->fit) == TB_COMPARE_OK;
    sh->error_low = sh->error_high = NAN;
    if (sh->fitted && isfinite(sh->fit.order) && isfinite(sh->fit.order_stderr)) {
      /* Richardson's estimate d / (r^p - 1) with the order at either end of its one-sigma range */
      const double ratio = N[count - 1] / N[count - 2], d = sh->difference[count - 2];
      const double p_hi = sh->fit.order + sh->fit.order_stderr, p_lo = sh->fit.order - sh->fit.order_stderr;
      sh->error_low = d / (pow(ratio, p_hi) - 1.0);
      sh->error_high = p_lo > 0 ? d / (pow(ratio, p_lo) - 1.0) : INFINITY;
    }
    sh->order_ok = 1;
    if (!isnan(expect_order) && !(sh->fitted && isinf(sh->fit.order)))
      sh->order_ok = sh->fitted && fabs(sh->fit.order - expect_order) <= order_tolerance;
    if (!sh->order_ok) failed = true;
  }
  s->passed = !failed;
  return TB_VERIFY_OK;
}

int tb_study_run_histories(tb_study *s, const tb_case *base, tb_study_axis axis, const double *levels, int count,
                           const char *const *columns, int ncolumns, double expect_order, double order_tolerance,
                           tb_simulate_fn simulate, void *user, tb_study_progress_fn progress, void *progress_user)
{
  if (!s) return TB_VERIFY_EINVAL;
  if (!simulate) {
    s->nmodes = s->nhistories = 0;
    s->passed = false;
    return sfail(s, TB_VERIFY_EINVAL, "tb_study_run_histories: no case, levels or simulator");
  }
  int status = tb_study_histories_begin(s, base, axis, levels, count, columns, ncolumns);
  if (status) return status;
  int case_beads = -1, nmassive = 0;
  const tb_case_spec *c = tb_case_get(base);
  for (int k = 0; k < c->nsegments; k++)
    if (c->segments[k].mass > 0) case_beads = nmassive++ ? -1 : c->segments[k].beads;
  /* in turn, stopping at the first level that fails */
  for (int r = 0; r < count; r++) {
    if (progress) progress(r, count, axis == TB_STUDY_IN_BEADS ? (int)levels[r] : case_beads, progress_user);
    if (tb_study_histories_resolution(s, base, r, simulate, user)) break;
  }
  return tb_study_histories_end(s, expect_order, order_tolerance);
}
