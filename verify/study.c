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

int tb_study_run(tb_study *s, const tb_case *base, const int *beads, int count, double expect_order,
                 double order_tolerance, tb_simulate_fn simulate, tb_linear_modes_fn linear_modes, void *user,
                 tb_study_progress_fn progress, void *progress_user)
{
  if (!s) return TB_VERIFY_EINVAL;
  s->nmodes = 0;
  s->passed = false;
  s->error[0] = 0;
  const tb_case_spec *c = tb_case_get(base);
  if (!c || !beads || !simulate) return sfail(s, TB_VERIFY_EINVAL, "tb_study_run: no case, bead counts or simulator");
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
  int idx[TB_CASE_MAX_CHECKS];
  for (int i = 0; i < c->nchecks; i++)
    if (c->checks[i].measure == TB_MEASURE_FREQUENCY) idx[s->nmodes++] = i;
  if (!s->nmodes) {
    return sfail(s, TB_VERIFY_ECASE, "%s:%d: checks: a convergence study needs frequency checks (one per mode)",
                 c->source, c->checks_line);
  }
  for (int m = 0; m < s->nmodes; m++) {
    const tb_check_spec *k = &c->checks[idx[m]];
    snprintf(s->names[m], sizeof s->names[m], "%s", k->name);
    snprintf(s->expected_from[m], sizeof s->expected_from[m], "%s", k->expected);
    s->modes[m] = (tb_study_mode){.name = s->names[m], .expected_from = s->expected_from[m], .count = count,
                                  .every_n = k->every_n};
  }
  tb_case *cr = tb_case_create();
  tb_table *t = tb_table_create();
  tb_verification *v = tb_verification_create();
  int status = cr && t && v ? TB_VERIFY_OK : sfail(s, TB_VERIFY_ENOMEM, "out of memory");
  if (v) tb_verification_set_linear_modes(v, linear_modes, user);
  bool failed = false;
  for (int r = 0; status == TB_VERIFY_OK && r < count; r++) {
    tb_case_copy(cr, base);
    if (tb_case_set_beads(cr, beads[r])) {
      status = sfail(s, TB_VERIFY_EINVAL, "%s", tb_case_error(cr));
      break;
    }
    if (progress) progress(r, count, beads[r], progress_user);
    char msg[1024] = "";
    tb_table_free(t);
    t = tb_table_create();
    if (!t) {
      status = sfail(s, TB_VERIFY_ENOMEM, "out of memory");
      break;
    }
    const int sim = simulate(cr, t, user, msg, sizeof msg);
    if (sim) {
      status = sfail(s, TB_VERIFY_EPROVIDER, "%s (N = %d): %s", c->id, beads[r], msg);
      break;
    }
    if (tb_verification_run(v, cr, t)) {
      status = sfail(s, TB_VERIFY_ERECORD, "N = %d: %s", beads[r], tb_verification_error(v));
      break;
    }
    for (int m = 0; m < s->nmodes; m++) {
      const tb_check_result *res = tb_verification_result(v, idx[m]);
      tb_study_mode *sm = &s->modes[m];
      sm->beads[r] = beads[r];
      sm->measured[r] = res->measured;
      sm->expected[r] = res->expected;
      sm->passed[r] = res->passed;
      if (sm->every_n && !res->passed) failed = true;
    }
  }
  tb_case_free(cr);
  tb_table_free(t);
  tb_verification_free(v);
  if (status) {
    s->nmodes = 0;
    return status;
  }
  for (int m = 0; m < s->nmodes; m++) {
    tb_study_mode *sm = &s->modes[m];
    /* A continuum value does not depend on N: fit the errors against it; a
     * bead-model reference does, and then the fit is of the measured values
     * alone (successive differences). */
    bool same = true;
    for (int r = 1; r < count; r++) same &= sm->expected[r] == sm->expected[0];
    double N[TB_STUDY_MAX_RESOLUTIONS];
    for (int r = 0; r < count; r++) N[r] = beads[r];
    sm->fitted = tb_convergence_fit(N, sm->measured, count, same ? sm->expected[0] : NAN, &sm->fit) == TB_COMPARE_OK;
    sm->order_ok = 1;
    if (sm->fitted && !isnan(expect_order) && !sm->every_n)
      sm->order_ok = fabs(sm->fit.order - expect_order) <= order_tolerance;
    if (!sm->order_ok) failed = true;
  }
  s->passed = !failed;
  return TB_VERIFY_OK;
}
