/*
 * test_study.c - self-convergence studies of histories (tb_study_run_histories)
 * with a synthetic simulator whose error law is known: x_h(t) = x*(t) +
 * C h^p g(t), h = 1/N in beads or rtol in rtol.
 */
#include "verify_test.h"

typedef struct {
  double order;      /* p of the synthetic error */
  int in_rtol;       /* h = rtol, else h = 1/N */
  int rows_follow_n; /* 1: the record's row count depends on the level (a broken study) */
  int calls;
} fake_law;

static int fake_simulate(const tb_case *c, tb_table *out, void *user, char *message, size_t length)
{
  fake_law *law = user;
  const tb_case_spec *s = tb_case_get(c);
  int beads = 0;
  for (int k = 0; k < s->nsegments; k++)
    if (s->segments[k].mass > 0) beads = s->segments[k].beads;
  const double h = law->in_rtol ? s->run.rtol : 1.0 / beads;
  law->calls++;
  size_t rows = 101 + (law->rows_follow_n > 0 ? (size_t)(law->calls) : 0);
  double t[202], theta[202], phi[202], bow[202];
  for (size_t i = 0; i < rows; i++) {
    t[i] = 10.0 * (double)i;
    const double err = 0.5 * pow(h, law->order);
    theta[i] = 0.1 * sin(1e-3 * t[i]) + err * cos(2e-3 * t[i]);
    phi[i] = 0.2 * cos(1e-3 * t[i]) - 3 * err * sin(3e-3 * t[i] + 0.25);
    bow[i] = 5.0 + 7 * err;
  }
  (void)message;
  (void)length;
  return tb_table_add_column(out, "t", t, rows) || tb_table_add_column(out, "line.theta", theta, rows) ||
         tb_table_add_column(out, "line.phi", phi, rows) || tb_table_add_column(out, "line.bow_in", bow, rows) ||
         tb_table_add_column(out, "line.bow_out", bow, rows) || tb_table_add_column(out, "subsatellite.x", bow, rows) ||
         tb_table_add_column(out, "subsatellite.y", bow, rows) || tb_table_add_column(out, "subsatellite.z", bow, rows);
}

static tb_case *load(const char *id)
{
  tb_case *c = tb_case_create();
  cr_assert_eq(tb_case_load(c, id), TB_VERIFY_OK, "%s", tb_case_error(c));
  return c;
}

Test(study, histories_in_beads)
{
  tb_case *c = load("wg2-bowed-tether"); /* rtol 1e-10, 16 beads: the fake reads h = 1/N */
  tb_study *s = tb_study_create();
  fake_law law = {.order = 2};
  const double beads[4] = {8, 16, 32, 64};
  cr_assert_eq(tb_study_run_histories(s, c, TB_STUDY_IN_BEADS, beads, 4, NULL, 0, 2.0, 0.1, fake_simulate, &law,
                                      NULL, NULL),
               TB_VERIFY_OK, "%s", tb_study_error(s));
  cr_assert_eq(law.calls, 4);
  /* the reference checks' columns, in the case's order */
  cr_assert_eq(tb_study_history_count(s), 7);
  cr_assert_str_eq(tb_study_history_at(s, 0)->column, "line.theta");
  cr_assert_str_eq(tb_study_history_at(s, 3)->column, "line.bow_out");
  cr_assert_str_eq(tb_study_history_at(s, 6)->column, "subsatellite.z");
  /* max over the rows of each column's |C g(t)|: theta's 0.5 cos(2e-3 t) at t = 0; phi's 1.5 sin(3e-3 t + 0.25)
     peaks at t = 440 s, a row (rows every 10 s); the rest's 3.5 is constant */
  const double peak[7] = {0.5, 1.5 * fabs(sin(3e-3 * 440 + 0.25)), 3.5, 3.5, 3.5, 3.5, 3.5};
  for (int h = 0; h < 7; h++) {
    const tb_study_history *sh = tb_study_history_at(s, h);
    cr_assert(sh->fitted, "%s", sh->fit.message);
    /* an exact power law: the order to round-off of logs of ~1e-4 differences */
    cr_assert(fabs(sh->fit.order - 2.0) < 1e-9, "%s: order %.15g", sh->column, sh->fit.order);
    /* Richardson is exact for an exact power law: the finest record's true error */
    const double want = peak[h] * pow(64, -2);
    cr_assert(fabs(sh->fit.extrap_error - want) < 1e-9 * want, "%s: estimate %.17g want %.17g", sh->column,
              sh->fit.extrap_error, want);
    /* no residual: the error bars close on the estimate */
    cr_assert(sh->error_low <= sh->fit.extrap_error * (1 + 1e-6) && sh->error_high >= sh->fit.extrap_error * (1 - 1e-6));
    cr_assert(sh->order_ok);
  }
  cr_assert(tb_study_passed(s));

  /* negative control: a first-order simulator fails an expected order of 2 */
  law = (fake_law){.order = 1};
  cr_assert_eq(tb_study_run_histories(s, c, TB_STUDY_IN_BEADS, beads, 4, NULL, 0, 2.0, 0.1, fake_simulate, &law,
                                      NULL, NULL),
               TB_VERIFY_OK);
  cr_assert(fabs(tb_study_history_at(s, 0)->fit.order - 1.0) < 1e-9);
  cr_assert(!tb_study_history_at(s, 0)->order_ok);
  cr_assert(!tb_study_passed(s));
  /* with no order expected the same study passes and reports order 1 */
  cr_assert_eq(tb_study_run_histories(s, c, TB_STUDY_IN_BEADS, beads, 4, NULL, 0, NAN, 0.1, fake_simulate, &law,
                                      NULL, NULL),
               TB_VERIFY_OK);
  cr_assert(tb_study_passed(s));
  tb_study_free(s);
  tb_case_free(c);
}

Test(study, histories_in_rtol_with_named_columns)
{
  tb_case *c = load("libration-in-1km"); /* massless, no reference checks: columns named */
  tb_study *s = tb_study_create();
  fake_law law = {.order = 0.85, .in_rtol = 1};
  const double rtol[4] = {1e-6, 1e-8, 1e-10, 1e-12};
  const char *cols[1] = {"line.phi"};
  cr_assert_eq(tb_study_run_histories(s, c, TB_STUDY_IN_RTOL, rtol, 4, cols, 1, 1.0, 0.25, fake_simulate, &law, NULL,
                                      NULL),
               TB_VERIFY_OK, "%s", tb_study_error(s));
  const tb_study_history *sh = tb_study_history_at(s, 0);
  cr_assert_eq(tb_study_history_count(s), 1);
  cr_assert_str_eq(sh->column, "line.phi");
  cr_assert(fabs(sh->fit.order - 0.85) < 1e-9, "order %.15g", sh->fit.order);
  cr_assert(sh->level[3] == 1e-12);
  cr_assert(sh->order_ok && tb_study_passed(s)); /* 0.85 is within 0.25 of 1 */
  /* without named columns this case has nothing to study */
  cr_assert_eq(tb_study_run_histories(s, c, TB_STUDY_IN_RTOL, rtol, 4, NULL, 0, NAN, 0, fake_simulate, &law, NULL,
                                      NULL),
               TB_VERIFY_ECASE);
  cr_assert(strstr(tb_study_error(s), "no reference checks"), "%s", tb_study_error(s));
  /* nor a study in beads: it is massless */
  const double beads[3] = {2, 4, 8};
  cr_assert_eq(tb_study_run_histories(s, c, TB_STUDY_IN_BEADS, beads, 3, cols, 1, NAN, 0, fake_simulate, &law, NULL,
                                      NULL),
               TB_VERIFY_ECASE);
  cr_assert(strstr(tb_study_error(s), "needs a segment with mass"), "%s", tb_study_error(s));
  tb_study_free(s);
  tb_case_free(c);
}

Test(study, histories_refuse_what_cannot_be_differenced)
{
  tb_case *c = load("wg2-bowed-tether");
  tb_study *s = tb_study_create();
  const double beads[3] = {8, 16, 32};
  fake_law law = {.order = 2, .rows_follow_n = 1};
  cr_assert_eq(tb_study_run_histories(s, c, TB_STUDY_IN_BEADS, beads, 3, NULL, 0, NAN, 0, fake_simulate, &law, NULL,
                                      NULL),
               TB_VERIFY_ERECORD);
  cr_assert(strstr(tb_study_error(s), "must share their rows"), "%s", tb_study_error(s));
  cr_assert_eq(tb_study_history_count(s), 0);
  law = (fake_law){.order = 2};
  const char *missing[1] = {"tether.s3.tension"};
  cr_assert_eq(tb_study_run_histories(s, c, TB_STUDY_IN_BEADS, beads, 3, missing, 1, NAN, 0, fake_simulate, &law,
                                      NULL, NULL),
               TB_VERIFY_ERECORD);
  cr_assert(strstr(tb_study_error(s), "no column tether.s3.tension"), "%s", tb_study_error(s));
  const double down[3] = {16, 8, 32}, two[2] = {8, 16}, rtol_up[3] = {1e-8, 1e-6, 1e-10};
  cr_assert_eq(tb_study_run_histories(s, c, TB_STUDY_IN_BEADS, down, 3, NULL, 0, NAN, 0, fake_simulate, &law, NULL,
                                      NULL),
               TB_VERIFY_EINVAL);
  cr_assert(strstr(tb_study_error(s), "must increase"), "%s", tb_study_error(s));
  cr_assert_eq(tb_study_run_histories(s, c, TB_STUDY_IN_BEADS, two, 2, NULL, 0, NAN, 0, fake_simulate, &law, NULL,
                                      NULL),
               TB_VERIFY_EINVAL);
  cr_assert(strstr(tb_study_error(s), "give 3 to"), "%s", tb_study_error(s));
  cr_assert_eq(tb_study_run_histories(s, c, TB_STUDY_IN_RTOL, rtol_up, 3, NULL, 0, NAN, 0, fake_simulate, &law, NULL,
                                      NULL),
               TB_VERIFY_EINVAL);
  cr_assert(strstr(tb_study_error(s), "must decrease"), "%s", tb_study_error(s));
  const char *bad[1] = {"t"};
  cr_assert_eq(tb_study_run_histories(s, c, TB_STUDY_IN_BEADS, beads, 3, bad, 1, NAN, 0, fake_simulate, &law, NULL,
                                      NULL),
               TB_VERIFY_EINVAL);
  tb_study_free(s);
  tb_case_free(c);
}

/* A fake that fails at one level (h = 1/N), as a run that diverges. */
static int failing_simulate(const tb_case *c, tb_table *out, void *user, char *message, size_t length)
{
  const int *fail_at = user;
  const tb_case_spec *s = tb_case_get(c);
  for (int k = 0; k < s->nsegments; k++)
    if (s->segments[k].mass > 0 && s->segments[k].beads == *fail_at) {
      snprintf(message, length, "diverged at N = %d", *fail_at);
      return -1;
    }
  fake_law law = {.order = 2};
  return fake_simulate(c, out, &law, message, length);
}

Test(study, histories_in_steps_any_order)
{
  /* the levels run last to first (as threads may) give tb_study_run_histories's results */
  tb_case *c = load("wg2-bowed-tether");
  tb_study *whole = tb_study_create(), *steps = tb_study_create();
  const double beads[4] = {8, 16, 32, 64};
  fake_law law = {.order = 2};
  cr_assert_eq(tb_study_run_histories(whole, c, TB_STUDY_IN_BEADS, beads, 4, NULL, 0, 2.0, 0.1, fake_simulate, &law,
                                      NULL, NULL),
               TB_VERIFY_OK, "%s", tb_study_error(whole));
  cr_assert_eq(tb_study_histories_begin(steps, c, TB_STUDY_IN_BEADS, beads, 4, NULL, 0), TB_VERIFY_OK);
  for (int r = 3; r >= 0; r--)
    cr_assert_eq(tb_study_histories_resolution(steps, c, r, fake_simulate, &law), TB_VERIFY_OK, "%s",
                 tb_study_error(steps));
  cr_assert_eq(tb_study_histories_end(steps, 2.0, 0.1), TB_VERIFY_OK, "%s", tb_study_error(steps));
  cr_assert_eq(tb_study_history_count(steps), tb_study_history_count(whole));
  for (int h = 0; h < tb_study_history_count(whole); h++) {
    const tb_study_history *a = tb_study_history_at(whole, h), *b = tb_study_history_at(steps, h);
    cr_assert_str_eq(a->column, b->column);
    cr_assert_eq(memcmp(a->difference, b->difference, sizeof a->difference), 0, "%s: the same differences", a->column);
    cr_assert_eq(memcmp(&a->fit.order, &b->fit.order, sizeof a->fit.order), 0, "%s: the same order", a->column);
  }
  cr_assert_eq(tb_study_passed(steps), tb_study_passed(whole));
  /* a level not run: the study says which, and gives no orders */
  cr_assert_eq(tb_study_histories_begin(steps, c, TB_STUDY_IN_BEADS, beads, 4, NULL, 0), TB_VERIFY_OK);
  for (int r = 0; r < 4; r++)
    if (r != 2) tb_study_histories_resolution(steps, c, r, fake_simulate, &law);
  cr_assert_neq(tb_study_histories_end(steps, NAN, 0), TB_VERIFY_OK);
  cr_assert(strstr(tb_study_error(steps), "N = 32: not run"), "%s", tb_study_error(steps));
  cr_assert_eq(tb_study_history_count(steps), 0);
  /* two failed levels, run in reverse: the message is the first level's */
  int fail_at = 16;
  cr_assert_eq(tb_study_histories_begin(steps, c, TB_STUDY_IN_BEADS, beads, 4, NULL, 0), TB_VERIFY_OK);
  for (int r = 3; r >= 0; r--) {
    fail_at = r == 3 ? 64 : 16;
    tb_study_histories_resolution(steps, c, r, failing_simulate, &fail_at);
  }
  cr_assert_eq(tb_study_histories_end(steps, NAN, 0), TB_VERIFY_EPROVIDER);
  cr_assert(strstr(tb_study_error(steps), "(N = 16): diverged at N = 16"), "%s", tb_study_error(steps));
  /* a frequency study's steps refuse a study of histories, and the other way round */
  cr_assert_eq(tb_study_histories_begin(steps, c, TB_STUDY_IN_BEADS, beads, 4, NULL, 0), TB_VERIFY_OK);
  cr_assert_eq(tb_study_resolution(steps, c, 0, fake_simulate, NULL, &law), TB_VERIFY_EINVAL);
  cr_assert_eq(tb_study_end(steps, NAN, 0), TB_VERIFY_EINVAL);
  tb_study_free(whole);
  tb_study_free(steps);
  tb_case_free(c);
}
