/*
 * test_slack.c - the slack-intervals check (verify/verification.c) against
 * a simulator that ignores the tension-only law: the suite's own simulator
 * with every segment pushing when compressed
 * (tb_system_set_tension_only_off), on wg3-impulse-slack. Its tether
 * never goes slack, so every one of the reference's intervals is missing
 * and the check must fail, naming the first; the same simulator with the
 * law kept passes (the control's other half: the switch alone makes the
 * difference).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tb_runner.h"
#include "tb_simulator_internal.h"
#include "tb_test.h"

/* The case's record by the suite's simulator, pushing or not, and the
 * verdict of slack_intervals on it; the record's smallest tension. */
static const tb_check_result *slack_verdict(tb_runner *r, const tb_case *c, int pushes, double rtol,
                                            tb_verification *v, double *min_tension, long *transitions)
{
  tb_system *sys = NULL;
  cr_assert_eq(tb_runner_build(r, c, &sys), TB_RUNNER_OK, "%s", tb_runner_error(r));
  cr_assert_eq(tb_system_set_tension_only_off(sys, pushes), TB_SIM_OK);
  const tb_case_spec *s = tb_case_get(c);
  char path[] = "/tmp/tb-slack-XXXXXX";
  const int fd = mkstemp(path);
  cr_assert_geq(fd, 0);
  close(fd);
  /* bdf: what the case's auto picks at its rtol 1e-13 */
  const tb_run_options o = {TB_INTEGRATOR_BDF, rtol, s->run.t_end, s->run.dt_out, 0};
  tb_run_stats st;
  cr_assert_eq(tb_system_run(sys, &o, path, NULL, NULL, &st), TB_SIM_OK, "%s", tb_system_error(sys));
  *transitions = st.slack_transitions;
  tb_system_free(sys);
  tb_table *t = tb_table_create();
  cr_assert_eq(tb_table_load(t, path), TB_COMPARE_OK, "%s", tb_table_error(t));
  remove(path);
  const double *T = tb_table_column(t, "tether.tension");
  cr_assert(T);
  *min_tension = INFINITY;
  for (size_t i = 0; i < tb_table_rows(t); i++) *min_tension = fmin(*min_tension, T[i]);
  cr_assert_eq(tb_verification_run(v, c, t), TB_VERIFY_OK, "%s", tb_verification_error(v));
  tb_table_free(t);
  for (int i = 0; i < tb_verification_count(v); i++)
    if (!strcmp(tb_verification_result(v, i)->name, "slack_intervals")) return tb_verification_result(v, i);
  cr_assert_fail("the case has no check slack_intervals");
  return NULL;
}

Test(slack, a_tether_that_pushes_fails_slack_intervals)
{
  tb_runner *r = tb_runner_create();
  tb_case *c = tb_case_create();
  cr_assert_eq(tb_case_load(c, "wg3-impulse-slack"), TB_VERIFY_OK, "%s", tb_case_error(c));
  tb_verification *v = tb_verification_create();
  double low;
  long transitions;
  const tb_check_result *k = slack_verdict(r, c, 0, tb_case_get(c)->run.rtol, v, &low, &transitions);
  cr_log_info("tension-only: slack_intervals %g s (tolerance %g s), smallest tension %g N, %ld transitions", k->measured,
              k->tolerance, low, transitions);
  cr_assert(k->passed, "the suite's simulator passes: %g s", k->measured);
  /* its own reference's rows and rule (rtol and sampling of the reference) */
  cr_assert_eq(k->measured, 0.0);
  cr_assert_eq(low, 0.0, "a tension-only tether's tension is never below zero, and zero while slack");
  /* the root finding on the strain located every transition: two for each
   * of the 56 slack intervals (tests/cli/slack_intervals.py counts them in
   * the record) */
  cr_assert_eq(transitions, 112, "%ld slack/taut transitions located", transitions);
  k = slack_verdict(r, c, 1, tb_case_get(c)->run.rtol, v, &low, &transitions);
  cr_log_info("pushing: slack_intervals %g, smallest tension %g N; %s", k->measured, low, k->hint);
  /* the pushing tether is compressed where the other goes slack: the
   * bobbing's 25.7 m (2 m/s over 0.0777 rad/s) about the 13.3 m static
   * stretch reaches 12.4 m below l0, EA/l0 times that 37 N */
  cr_assert_lt(low, -10.0, "the switch makes the tether push: smallest tension %g N", low);
  cr_assert_not(k->passed);
  cr_assert(strstr(k->hint, "slack interval 1 of the reference's 56") && strstr(k->hint, "is missing") &&
                strstr(k->hint, "the record has 0 slack intervals"),
            "the message names the first interval: %s", k->hint);
  tb_verification_free(v);
  tb_case_free(c);
  tb_runner_free(r);
}

/* The slack intervals converge in rtol through the 56 slack phases, with
 * no stall: bdf at rtol 1e-9 .. 1e-12 against the rtol 1e-13 reference
 * (measured 0.019, 4.2e-3, 5.8e-4, 6.9e-5 s: a factor 4.5, 7.2 and 8.4 per
 * decade, BDF's rtol^(q/(q+1)) at its higher orders where the kinks cost
 * it its order locally: orders 0.65, 0.86, 0.92); every run locates all
 * 112 transitions. A factor 4 per decade is order 0.6, below each step's;
 * an integration that stalls at the kinks gives about 1. */
Test(slack, slack_intervals_converge_in_rtol)
{
  tb_runner *r = tb_runner_create();
  tb_case *c = tb_case_create();
  cr_assert_eq(tb_case_load(c, "wg3-impulse-slack"), TB_VERIFY_OK, "%s", tb_case_error(c));
  tb_verification *v = tb_verification_create();
  const double rtols[] = {1e-9, 1e-10, 1e-11, 1e-12};
  double shift[4];
  for (int q = 0; q < 4; q++) {
    double low;
    long transitions;
    const tb_check_result *k = slack_verdict(r, c, 0, rtols[q], v, &low, &transitions);
    shift[q] = k->measured;
    cr_log_info("rtol %.0e: slack intervals within %.3e s of the reference, %ld transitions", rtols[q], shift[q],
                transitions);
    cr_assert(k->passed, "rtol %g: %g s", rtols[q], shift[q]);
    cr_assert_eq(transitions, 112, "rtol %g: %ld transitions", rtols[q], transitions);
    if (q > 0) cr_assert_geq(shift[q - 1] / shift[q], 4.0, "rtol %g: %g s after %g s", rtols[q], shift[q], shift[q - 1]);
  }
  /* the rtol 1e-12 run is the reference's error estimate (the case's reason) */
  cr_assert_leq(shift[3], 7.0e-5, "%g s", shift[3]);
  tb_verification_free(v);
  tb_case_free(c);
  tb_runner_free(r);
}
