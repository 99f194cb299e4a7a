/*
 * test_fix_integrator.c - tb_runner_fix_integrator: a case that names
 * `auto` gets the method auto picks at its own rtol and dt_out, so a study
 * in rtol keeps one method on both sides of rtol 1e-10 (where auto's rule
 * changes its choice); a case that names a method keeps it.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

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
 * integrator"). Starts that ring the longitudinal mode far above the
 * offsets' absolute tolerance get adams: wg1-out-of-plane, released at
 * zero tension 8.9 m short of its quasi-static length (8.9e9 times the
 * tolerance at rtol 1e-13), wg3-impulse, whose 0.5 m/s along the line rings
 * the top piece by 0.20 m (1.2e10), and modes-longitudinal-fixed's 5e-5 m
 * ring (5e6); wg1's two bodies and tether from the tilted quasi-static
 * stretch of libration-in-tss (2e-3: round-off) get bdf. */
Test(fix_integrator, auto_is_resolved_once_at_the_case_rtol)
{
  fixed("modes-lateral-free", 1e-8, "dirk");      /* the case's own rtol: dirk */
  fixed("modes-lateral-free", 1e-11, "bdf");      /* below 1e-10 the rule picks bdf */
  fixed("wg1-out-of-plane", 1e-13, "adams");      /* the case's rtol */
  fixed("wg3-impulse", 1e-10, "adams");           /* the case's rtol */
  fixed("modes-longitudinal-fixed", 1e-8, "adams");
  fixed("libration-in-tss", 1e-10, "bdf");        /* quiet */
}

/* A reference is made with bdf where the case leaves the method to auto
 * (its error estimate rests on BDF's error falling as rtol), though auto
 * picks adams for wg3-massless's impulse; a case that names a method keeps
 * it (the negative control: the file says adams). */
static const char *reference_method(const char *integrator)
{
  static char method[16];
  tb_case *c = load("wg3-massless");
  tb_runner *r = tb_runner_create();
  if (integrator) cr_assert_eq(tb_case_set_run(c, integrator, NAN, NAN, NAN), TB_VERIFY_OK);
  char path[] = "/tmp/tb_reference_XXXXXX";
  const int fd = mkstemp(path);
  cr_assert_geq(fd, 0);
  close(fd);
  cr_assert_gt(tb_runner_reference(r, c, path, NULL, 0), 0, "%s", tb_runner_error(r));
  cr_assert_str_eq(tb_case_get(c)->run.integrator, integrator ? integrator : "auto", "the run section as it was");
  tb_table *t = tb_table_create();
  cr_assert_eq(tb_table_load(t, path), TB_COMPARE_OK, "%s", tb_table_error(t));
  const char *m = tb_table_meta(t, "reference.integrator");
  cr_assert_not_null(m);
  snprintf(method, sizeof method, "%s", m);
  tb_table_free(t);
  unlink(path);
  tb_runner_free(r);
  tb_case_free(c);
  return method;
}

Test(fix_integrator, a_reference_of_an_auto_case_is_made_with_bdf)
{
  char picked[16] = "";
  tb_case *c = load("wg3-massless");
  tb_runner *r = tb_runner_create();
  cr_assert_eq(tb_runner_fix_integrator(r, c, picked, sizeof picked), TB_RUNNER_OK, "%s", tb_runner_error(r));
  cr_assert_str_eq(picked, "adams");
  tb_runner_free(r);
  tb_case_free(c);
  cr_assert_str_eq(reference_method(NULL), "bdf");
  cr_assert_str_eq(reference_method("adams"), "adams");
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
