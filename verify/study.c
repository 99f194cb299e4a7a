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
};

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
void tb_study_free(tb_study *s) { free(s); }
const char *tb_study_error(const tb_study *s) { return s ? s->error : "no study (NULL)"; }
int tb_study_passed(const tb_study *s) { return s && s->nmodes > 0 && s->passed; }
int tb_study_mode_count(const tb_study *s) { return s ? s->nmodes : 0; }

const tb_study_mode *tb_study_mode_at(const tb_study *s, int i)
{
  return s && i >= 0 && i < s->nmodes ? &s->modes[i] : NULL;
}

int tb_study_begin(tb_study *s, const tb_case *base, const int *beads, int count)
{
  if (!s) return TB_VERIFY_EINVAL;
  s->nmodes = 0;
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
  if (!s || r < 0 || r >= s->count) return TB_VERIFY_EINVAL;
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

int tb_study_end(tb_study *s, double expect_order, double order_tolerance)
{
  if (!s) return TB_VERIFY_EINVAL;
  s->passed = false;
  if (!s->count) {
    s->nmodes = 0;
    return s->error[0] ? TB_VERIFY_EINVAL : sfail(s, TB_VERIFY_EINVAL, "tb_study_end: no study begun");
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
