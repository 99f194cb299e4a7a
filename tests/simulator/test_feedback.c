/*
 * test_feedback.c - tether 1's CM feedback (tb_system_set_crawl_feedback,
 * docs/elevator-scenarios.md "Tether 1's CM feedback"): its Jacobian row and
 * column against differences, the hold it reaches against the open loop's,
 * its negative controls (gain 0 holds no better than the open loop, a sign
 * error diverges), and the builder's and prepare's refusals.
 */
#include "sim_test.h"


/* The elevator1 system (testcases/database.yaml), crawling as
 * elevator-balanced-100: s2 lengthens, s3 shortens, s1 balances. */
static tb_system *elevator(void)
{
  tb_system *sys = elevator_system(E_LOWER_MASS, 0.0);
  const tb_crawl_law law = {TB_CRAWL_RE, 10.0, 100.0, 4.0, 500.0, NAN, 1e-3};
  assert_sim(sys, tb_system_set_crawl(sys, 1, 2, &law, 1000.0), TB_SIM_OK);
  assert_sim(sys, tb_system_set_crawl_balance(sys, 0, 5000.0 / E_LOWER_MASS), TB_SIM_OK);
  return sys;
}

/*
 * Every column against central differences, off equilibrium (bodies moved
 * 1e-3 of their height along the vertical and metres sideways, cm/s
 * relative velocities, z = 0.3 m) at t = 1400 s, mid-crawl. Step 1e-6 of
 * the component's scale (1e4 m for lengths and z, n 1e4 m for speeds);
 * tolerance as in test_jacobian.c: 1e-7 |J| (truncation) + 64 eps max|f| / h
 * (rounding) + 8 eps a_J2 / h (the zonal tidal difference).
 */
Test(feedback, jacobian_matches_differences)
{
  tb_system *sys = elevator();
  assert_sim(sys, tb_system_set_crawl_feedback(sys, 0, 1, 2.0, 100.0, 20.0), TB_SIM_OK);
  const int n = tb_system_state_size(sys);
  cr_assert_eq(n, 6 * 4 + 1, "one state after the bodies'");
  double y[25], yp[25], ym[25], fp[25], fm[25], J[625];
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  cr_assert_eq(y[24], 0.0, "the feedback starts at z = 0");
  static const double dp[4][3] = {{0.7, -1.3, 2.1}, {-2.4, 0.9, -0.5}, {1.6, 3.2, -1.1}, {-0.8, 1.7, 0.6}};
  static const double dv[4][3] = {{0.03, -0.02, 0.01}, {-0.015, 0.04, -0.025}, {0.02, 0.01, 0.035}, {-0.01, 0.02, 0.0}};
  double s = 0;
  for (int i = 0; i < 4; i++) {
    if (i > 0) s += tb_system_equilibrium_length(sys, i - 1);
    y[6 * i] += 1e-3 * s;
    for (int j = 0; j < 3; j++) y[6 * i + j] += (j ? dp[i][j] : 0), y[6 * i + 3 + j] += dv[i][j];
  }
  y[24] = 0.3;
  const double t = 1400.0;
  assert_sim(sys, tb_system_jacobian_dense(sys, t, y, J), TB_SIM_OK);
  const double zonal = 3 * fabs(T_J2) * T_MU / (E_R * E_R);
  int row = 0, col = 0;
  for (int j = 0; j < n; j++) {
    const double h = 1e-6 * (j == 24 || j % 6 < 3 ? 1e4 : 1.13e-3 * 1e4);
    memcpy(yp, y, sizeof y);
    memcpy(ym, y, sizeof y);
    yp[j] += h, ym[j] -= h;
    assert_sim(sys, tb_system_rhs(sys, t, yp, fp), TB_SIM_OK);
    assert_sim(sys, tb_system_rhs(sys, t, ym, fm), TB_SIM_OK);
    const double step = yp[j] - ym[j];
    for (int i = 0; i < n; i++) {
      const double fd = (fp[i] - fm[i]) / step, Jij = J[i * n + j];
      const double tol = 1e-7 * fabs(Jij) + (64 * DBL_EPSILON * fmax(fabs(fp[i]), fabs(fm[i])) + 8 * DBL_EPSILON * zonal) / step;
      cr_assert(fabs(fd - Jij) <= tol, "J[%d][%d] = %.15e, differences %.15e (diff %.3e > %.3e)", i, j, Jij, fd,
                fabs(fd - Jij), tol);
      row += i == 24 && Jij != 0;
      col += j == 24 && i != 24 && Jij != 0;
    }
  }
  /* row z: every position and velocity component of the 4 bodies (the CM's
   * local vertical turns with each) and z itself; column z: s1's ends' 3 + 3 */
  cr_assert_eq(row, 4 * 6 + 1, "%d non-zero entries in the feedback's row", row);
  cr_assert_eq(col, 6, "%d non-zero entries in the feedback's column", col);
  tb_system_free(sys);
}

/* The largest |station.x - station.x(0)| of the crawl run to t_end and the
 * largest |z|; gain NAN: open loop. */
static double hold(double gain, double t_end, double *zmax)
{
  scratch_dir sd;
  scratch_make(&sd);
  char path[PATH_MAX];
  scratch_path(&sd, "feedback.csv", path, sizeof path);
  tb_system *sys = elevator();
  if (!isnan(gain)) assert_sim(sys, tb_system_set_crawl_feedback(sys, 0, 1, gain, 100.0, 20.0), TB_SIM_OK);
  const tb_run_options o = {TB_INTEGRATOR_BDF, 1e-12, t_end, 5.0, 0};
  const int st = tb_system_run(sys, &o, path, NULL, NULL, NULL);
  tb_system_free(sys);
  if (st != TB_SIM_OK) return INFINITY; /* a diverging loop may stop the run (a slack tether, a failed step) */
  tb_table *t = tb_table_create();
  cr_assert_eq(tb_table_load(t, path), 0, "%s", tb_table_error(t));
  const double *x = column(t, "station.x");
  const double *z = isnan(gain) ? NULL : column(t, "s1.l0_feedback");
  double worst = 0;
  *zmax = 0;
  for (size_t i = 0; i < tb_table_rows(t); i++) {
    worst = fmax(worst, fabs(x[i] - x[0]));
    if (z) *zmax = fmax(*zmax, fabs(z[i]));
  }
  tb_table_free(t);
  return worst;
}

Test(feedback, holds_the_station_closer_than_the_open_loop, .timeout = 120)
{
  double z, zopen;
  const double open = hold(NAN, 1e4, &zopen), closed = hold(2.0, 1e4, &z), none = hold(0.0, 1e4, &zopen);
  /* open loop: 1.21e-2 m (elevator-balanced-100); closed: 1.94e-3 m measured;
   * the case's bound 2.5e-3 m holds, and the open loop is 4.8 times above it */
  cr_assert(open > 1.1e-2 && open < 1.3e-2, "open loop %.4e m", open);
  cr_assert(closed < 2.5e-3, "closed loop %.4e m", closed);
  cr_assert(z > 0.1 && z < 0.2, "the feedback's largest z %.4f m", z);
  /* negative control: the gain 0 leaves the feedforward alone (z decays from 0: stays 0) */
  cr_assert(fabs(none - open) < 1e-6 * open, "gain 0: %.6e m, open loop %.6e m", none, open);
  cr_assert(none > 2.5e-3, "gain 0 passes the hold: %.4e m", none);
}

/* The largest |s1.cm_error| of a run to 150 s (before the crawl) from the
 * start with z = 1 mm: the loop's own response to a step of its length. */
static double step_response(double gain)
{
  scratch_dir sd;
  scratch_make(&sd);
  char path[PATH_MAX];
  scratch_path(&sd, "step.csv", path, sizeof path);
  tb_system *sys = elevator();
  assert_sim(sys, tb_system_set_crawl_feedback(sys, 0, 1, gain, 100.0, 20.0), TB_SIM_OK);
  double y[25];
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  y[24] = 1e-3;
  assert_sim(sys, tb_system_set_initial_state(sys, y), TB_SIM_OK);
  const tb_run_options o = {TB_INTEGRATOR_BDF, 1e-12, 150.0, 1.0, 0};
  assert_sim(sys, tb_system_run(sys, &o, path, NULL, NULL, NULL), TB_SIM_OK);
  tb_system_free(sys);
  tb_table *t = tb_table_create();
  cr_assert_eq(tb_table_load(t, path), 0, "%s", tb_table_error(t));
  const double *e = column(t, "s1.cm_error");
  double worst = 0;
  for (size_t i = 0; i < tb_table_rows(t); i++) worst = fmax(worst, fabs(e[i]));
  tb_table_free(t);
  return worst;
}

Test(feedback, a_sign_error_diverges)
{
  /* z = 1 mm would move the station g z = 39.5 um from the CM
   * quasi-statically; the loop (K = 2) takes it back within its lag, before
   * s1's 270 s mode moves the station: measured 4.29e-6 m, bound 1e-5 m.
   * The sign error (K = -2: a root at +1/19 s in the single-mode model)
   * grows it instead: measured 8.98e-3 m by 150 s, over 100 times the
   * loop's and above 1 mm. (Run no further: the divergence slackens s1,
   * and the run then grinds through the slack/taut events.) */
  const double good = step_response(2.0), bad = step_response(-2.0);
  cr_assert(good > 0 && good < 1e-5, "K = 2: %.3e m", good);
  cr_assert(bad > 1e-3 && bad > 100 * good, "K = -2: %.3e m, K = 2: %.3e m", bad, good);
}

Test(feedback, refusals)
{
  tb_system *sys = elevator();
  assert_error(sys, tb_system_set_crawl_feedback(sys, 1, 1, 2.0, 100.0, 20.0), TB_SIM_EINVAL,
               "crawl feedback: needs the balancing segment (tb_system_set_crawl_balance; given 1 of 3)");
  assert_error(sys, tb_system_set_crawl_feedback(sys, 0, 7, 2.0, 100.0, 20.0), TB_SIM_EINVAL,
               "crawl feedback: no body 7 (of 4)");
  assert_error(sys, tb_system_set_crawl_feedback(sys, 0, 1, 2.0, 100.0, 0.0), TB_SIM_EINVAL,
               "crawl feedback: the gain must be finite, the lead >= 0 and the lag > 0, both finite");
  assert_error(sys, tb_system_set_crawl_feedback(sys, 0, 1, NAN, 100.0, 20.0), TB_SIM_EINVAL,
               "crawl feedback: the gain must be finite, the lead >= 0 and the lag > 0, both finite");
  /* a damper on the balancing segment: refused at prepare */
  assert_sim(sys, tb_system_set_crawl_feedback(sys, 0, 1, 2.0, 100.0, 20.0), TB_SIM_OK);
  assert_sim(sys, tb_system_set_damper(sys, 0, 5.0, 1000.0), TB_SIM_OK);
  assert_error(sys, tb_system_prepare(sys), TB_SIM_EINVAL,
               "s1: crawl feedback: not modelled with a damper on the segment (its state would follow the feedback's "
               "length)");
  assert_sim(sys, tb_system_set_damper(sys, 0, 0.0, 0.0), TB_SIM_OK);
  assert_sim(sys, tb_system_prepare(sys), TB_SIM_OK);
  /* a new crawl removes it */
  const tb_crawl_law law = {TB_CRAWL_RE, 10.0, 100.0, 4.0, 500.0, NAN, 1e-3};
  assert_sim(sys, tb_system_set_crawl(sys, 1, 2, &law, 1000.0), TB_SIM_OK);
  cr_assert_eq(tb_system_state_size(sys), 24);
  tb_system_free(sys);
  /* Kelvin-Voigt damping on the segment */
  sys = tb_system_create();
  cr_assert_eq(tb_system_add_body(sys, "a", 10.0), 0);
  cr_assert_eq(tb_system_add_body(sys, "b", 10.0), 1);
  cr_assert_eq(tb_system_add_body(sys, "c", 10.0), 2);
  cr_assert_eq(tb_system_add_body(sys, "d", 10.0), 3);
  cr_assert_eq(tb_system_add_segment(sys, "s1", 0, 100.0, 1e4, 5.0), 0);
  cr_assert_eq(tb_system_add_segment(sys, "s2", 1, 100.0, 1e4, 0), 1);
  cr_assert_eq(tb_system_add_segment(sys, "s3", 2, 100.0, 1e4, 0), 2);
  assert_sim(sys, tb_system_set_crawl(sys, 1, 2, &law, 0.0), TB_SIM_OK);
  assert_sim(sys, tb_system_set_crawl_balance(sys, 0, 0.5), TB_SIM_OK);
  assert_error(sys, tb_system_set_crawl_feedback(sys, 0, 1, 2.0, 100.0, 20.0), TB_SIM_EINVAL,
               "s1: crawl feedback: the feedback's rate is not in the Kelvin-Voigt strain rate (give damping 0)");
  tb_system_free(sys);
}
