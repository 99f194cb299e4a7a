/*
 * test_fix_integrator.c - tb_runner_fix_integrator: a case that names
 * `auto` gets the method auto picks at its own rtol and dt_out, so a study
 * in rtol keeps one method on both sides of rtol 1e-10 (where auto's rule
 * changes its choice); a case that names a method keeps it.
 */
#include <string.h>

#include "tb_runner.h"
#include "tb_test.h"

static tb_case *load(const char *id)
{
  tb_case *c = tb_case_create();
  cr_assert_eq(tb_case_load(c, id), TB_VERIFY_OK, "%s", tb_case_error(c));
  return c;
}

static void fixed(const char *id, double rtol, const char *want)
{
  tb_case *c = load(id);
  tb_runner *r = tb_runner_create();
  cr_assert_str_eq(tb_case_get(c)->run.integrator, "auto");
  cr_assert_eq(tb_case_set_run(c, NULL, rtol, NAN, NAN), TB_VERIFY_OK);
  char picked[16] = "";
  cr_assert_eq(tb_runner_fix_integrator(r, c, picked, sizeof picked), TB_RUNNER_OK, "%s", tb_runner_error(r));
  cr_assert_str_eq(picked, want, "%s at rtol %g", id, rtol);
  cr_assert_str_eq(tb_case_get(c)->run.integrator, want);
  /* a study then changes only the rtol: the method stays */
  cr_assert_eq(tb_case_set_run(c, NULL, 1e-13, NAN, NAN), TB_VERIFY_OK);
  cr_assert_str_eq(tb_case_get(c)->run.integrator, want);
  tb_runner_free(r);
  tb_case_free(c);
}

/* modes-lateral-free: an undamped 8-bead chain whose fastest mode (50
 * rad/s) turns 1000 rad between its 20 s rows, so the rule picks dirk at
 * rtol >= 1e-10 and bdf below (docs/simulator.md, "Choosing the
 * integrator"); wg1-out-of-plane has two bodies: bdf. */
Test(fix_integrator, auto_is_resolved_once_at_the_case_rtol)
{
  fixed("modes-lateral-free", 1e-8, "dirk");   /* the case's own rtol: dirk */
  fixed("modes-lateral-free", 1e-11, "bdf");   /* below 1e-10 the rule picks bdf */
  fixed("wg1-out-of-plane", 1e-13, "bdf");     /* two bodies */
}

Test(fix_integrator, a_named_method_is_kept)
{
  tb_case *c = load("wg1-out-of-plane");
  tb_runner *r = tb_runner_create();
  cr_assert_eq(tb_case_set_run(c, "adams", NAN, NAN, NAN), TB_VERIFY_OK);
  char picked[16] = "";
  cr_assert_eq(tb_runner_fix_integrator(r, c, picked, sizeof picked), TB_RUNNER_OK);
  cr_assert_str_eq(picked, "adams");
  cr_assert_str_eq(tb_case_get(c)->run.integrator, "adams");
  cr_assert_eq(tb_runner_fix_integrator(r, NULL, picked, sizeof picked), TB_RUNNER_EINVAL);
  cr_assert_eq(tb_runner_fix_integrator(NULL, c, picked, sizeof picked), TB_RUNNER_EINVAL);
  tb_runner_free(r);
  tb_case_free(c);
}
