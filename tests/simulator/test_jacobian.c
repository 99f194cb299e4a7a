/*
 * test_jacobian.c - the analytic Jacobian (tb_system_jacobian_dense) against
 * central differences of the right-hand side (tb_system_rhs), column by
 * column, away from equilibrium: stretched and bent segments, relative
 * velocities (damping terms), zonal gravity, an inclined orbit.
 */
#include "sim_test.h"

/* Three bodies, two damped segments, J2+J3+J4, inclined orbit, tilted with rates. */
static tb_system *three_body_system(double m0)
{
  tb_system *sys = tb_system_create();
  cr_assert_not_null(sys);
  const tb_gravity g = {T_MU, T_RE, T_J2, T_J3, T_J4};
  const tb_orbit o = {T_R300, 0.0, 51.6 * M_PI / 180};
  const tb_attitude at = {0.3, -0.2, 2e-4, -1.5e-4};
  assert_sim(sys, tb_system_set_gravity(sys, &g), TB_SIM_OK);
  assert_sim(sys, tb_system_set_orbit(sys, &o), TB_SIM_OK);
  assert_sim(sys, tb_system_set_attitude(sys, &at), TB_SIM_OK);
  cr_assert_eq(tb_system_add_body(sys, "lower", m0), 0);
  cr_assert_eq(tb_system_add_body(sys, "middle", 60.0), 1);
  cr_assert_eq(tb_system_add_body(sys, "upper", 100.0), 2);
  cr_assert_eq(tb_system_add_segment(sys, "seg1", 0, 400.0, 1e5, 2e5), 0);
  cr_assert_eq(tb_system_add_segment(sys, "seg2", 1, 600.0, 2e5, 5e5), 1);
  return sys;
}

/* Moves the state off equilibrium: every offset scaled by (1 + 1e-3) (each
 * segment stretched by 1e-3 of its length, tension ~ EA 1e-3 = 100-200 N,
 * far from slack), bodies displaced sideways by metres (segments bent), and
 * relative velocities of a few cm/s (strain rates ~1e-4/s: damping terms of
 * ~20-50 N, well below the elastic ones, so no segment goes slack). */
static void perturb(double *y, int nbodies)
{
  static const double dp[3][3] = {{0.7, -1.3, 2.1}, {-2.4, 0.9, -0.5}, {1.6, 3.2, -1.1}};
  static const double dv[3][3] = {{0.03, -0.02, 0.01}, {-0.015, 0.04, -0.025}, {0.02, 0.01, 0.035}};
  for (int i = 0; i < nbodies; i++) {
    double *d = y + 6 + 6 * i;
    for (int j = 0; j < 3; j++) {
      d[j] = d[j] * (1 + 1e-3) + dp[i % 3][j];
      d[3 + j] += dv[i % 3][j];
    }
  }
}

/* Typical size of each state component, per 3-vector block: R, V, then per
 * body offset (tether scale) and velocity offset (frame rate x tether scale). */
static double component_scale(const double *y, int j, double L)
{
  if (j < 3) return norm3(y);
  if (j < 6) return norm3(y + 3);
  const int k = (j - 6) % 6;
  return k < 3 ? L : 1.2e-3 * L; /* n L: the orbital frame's sweep of the tether */
}

/*
 * Column j of df/dy against (f(y + h e_j) - f(y - h e_j)) / (2h), h = 1e-6 of
 * the component's scale. Per entry the allowed difference is
 *   1e-7 |J_ij|                       truncation: h^2/6 f''' with the state
 *                                     varying on scales >= 1e6 h (1e-12), and
 *                                     the damping/geometry terms' curvature;
 *                                     1e-7 keeps 5 orders of margin,
 *   + 64 eps max|f_i(y +- h e_j)| / h rounding of the two evaluations (each
 *                                     a sum of tension, tidal and, for the
 *                                     zonal part, plainly differenced terms
 *                                     good to a few ulp of |f_i|).
 * An absent coupling gives exactly zero in both.
 */
static void compare_columns(tb_system *sys, const double *y, double L, const char *label)
{
  const int n = tb_system_state_size(sys);
  double *J = malloc(sizeof(double) * (size_t)n * (size_t)n), *fp = malloc(sizeof(double) * (size_t)n),
         *fm = malloc(sizeof(double) * (size_t)n), *yp = malloc(sizeof(double) * (size_t)n),
         *ym = malloc(sizeof(double) * (size_t)n), *f0 = malloc(sizeof(double) * (size_t)n);
  cr_assert(J && fp && fm && yp && ym && f0);
  assert_sim(sys, tb_system_jacobian_dense(sys, 0.0, y, J), TB_SIM_OK);
  assert_sim(sys, tb_system_rhs(sys, 0.0, y, f0), TB_SIM_OK);
  int nonzero = 0;
  double worst = 0;
  for (int j = 0; j < n; j++) {
    const double h = 1e-6 * component_scale(y, j, L);
    memcpy(yp, y, sizeof(double) * (size_t)n);
    memcpy(ym, y, sizeof(double) * (size_t)n);
    yp[j] += h;
    ym[j] -= h;
    assert_sim(sys, tb_system_rhs(sys, 0.0, yp, fp), TB_SIM_OK);
    assert_sim(sys, tb_system_rhs(sys, 0.0, ym, fm), TB_SIM_OK);
    const double step = yp[j] - ym[j];
    for (int i = 0; i < n; i++) {
      const double fd = (fp[i] - fm[i]) / step, Jij = J[(size_t)i * n + j];
      const double tol = 1e-7 * fabs(Jij) + 64 * DBL_EPSILON * fmax(fabs(fp[i]), fabs(fm[i])) / step;
      cr_assert(fabs(fd - Jij) <= tol, "%s: J[%d][%d] = %.15e, differences give %.15e (diff %.3e > tol %.3e)", label,
                i, j, Jij, fd, fabs(fd - Jij), tol);
      if (Jij != 0) {
        nonzero++;
        worst = fmax(worst, fabs(fd - Jij) / fabs(Jij));
      }
    }
  }
  /* the comparison must have exercised something */
  cr_assert_gt(nonzero, n, "%s: only %d non-zero Jacobian entries", label, nonzero);
  cr_log_info("%s: %d non-zero entries, worst relative difference %.2e", label, nonzero, worst);
  free(J), free(fp), free(fm), free(yp), free(ym), free(f0);
}

/* Every segment taut in the perturbed state (else the test would skip the
 * tension terms): length above the unstretched one. */
static void assert_taut(const double *y, const double *l0, int nseg)
{
  for (int k = 0; k < nseg; k++) {
    const double *a = y + 6 + 6 * k, *b = y + 6 + 6 * (k + 1);
    const double l = diff3(a, b);
    cr_assert_gt(l, l0[k] * (1 + 5e-4), "segment %d: length %.9g not well above %.9g", k, l, l0[k]);
  }
}

Test(jacobian, three_bodies_zonal_damped_matches_differences)
{
  tb_system *sys = three_body_system(80.0);
  const int n = tb_system_state_size(sys);
  cr_assert_eq(n, 6 + 6 * 3);
  double y[24];
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  perturb(y, 3);
  const double l0[2] = {400.0, 600.0};
  assert_taut(y, l0, 2);
  compare_columns(sys, y, 1000.0, "3 bodies, J2+J3+J4, damped");
  tb_system_free(sys);
}

Test(jacobian, at_initial_state_matches_differences)
{
  /* At the (tilted, rotating) start itself, where the segments carry the
   * quasi-static tension and the velocities are the frame's rotation. */
  tb_system *sys = three_body_system(80.0);
  double y[24];
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  compare_columns(sys, y, 1000.0, "3 bodies at the start");
  tb_system_free(sys);
}

Test(jacobian, infinite_mass_end_matches_differences)
{
  tb_system *sys = three_body_system(INFINITY);
  double y[24], J[24 * 24];
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  perturb(y, 3);
  const double l0[2] = {400.0, 600.0};
  assert_taut(y, l0, 2);
  compare_columns(sys, y, 1000.0, "infinite lower mass");
  /* The infinite mass feels no tension: its velocity row depends on its own
   * offset and on R only through gravity (rows 9..11: v' of body 0), not on
   * the neighbour's offset or velocity (columns 12..17). */
  assert_sim(sys, tb_system_jacobian_dense(sys, 0.0, y, J), TB_SIM_OK);
  for (int i = 9; i < 12; i++)
    for (int j = 12; j < 18; j++) cr_assert(J[i * 24 + j] == 0, "J[%d][%d] = %g for an infinite mass", i, j, J[i * 24 + j]);
  tb_system_free(sys);
}

Test(jacobian, slack_segment_has_no_tension_terms)
{
  /* Bodies 1 and 2 pushed together: segment 2 slack, its blocks vanish and
   * the differences agree (zero) too. */
  tb_system *sys = three_body_system(80.0);
  double y[24], J[24 * 24];
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  perturb(y, 3);
  for (int j = 0; j < 3; j++) y[18 + j] = y[12 + j] + 0.5 * (y[18 + j] - y[12 + j]); /* 300 m < 600 m */
  compare_columns(sys, y, 1000.0, "slack segment");
  assert_sim(sys, tb_system_jacobian_dense(sys, 0.0, y, J), TB_SIM_OK);
  /* rows of body 2's acceleration (21..23) against body 1's offset/velocity (12..17) */
  for (int i = 21; i < 24; i++)
    for (int j = 12; j < 18; j++) cr_assert(J[i * 24 + j] == 0, "J[%d][%d] = %g across a slack segment", i, j, J[i * 24 + j]);
  tb_system_free(sys);
}

Test(jacobian, two_bodies_point_mass_equatorial)
{
  /* The simplest system, spherical gravity: also a check of the
   * reference-particle blocks (R' = V, V' = g(R)). */
  tb_system *sys = tb_system_create();
  cr_assert_eq(tb_system_add_body(sys, "a", 1000.0), 0);
  cr_assert_eq(tb_system_add_body(sys, "b", 250.0), 1);
  cr_assert_eq(tb_system_add_segment(sys, "t", 0, 2000.0, 3e5, 1e4), 0);
  double y[18], J[18 * 18];
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  perturb(y, 2);
  compare_columns(sys, y, 2000.0, "2 bodies, point mass");
  assert_sim(sys, tb_system_jacobian_dense(sys, 0.0, y, J), TB_SIM_OK);
  /* dR'/dV = I exactly, dR'/dR = 0 */
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 6; j++) cr_assert(J[i * 18 + j] == (j == i + 3 ? 1.0 : 0.0));
  /* dd'/dv = I exactly for each body */
  for (int b = 0; b < 2; b++)
    for (int i = 0; i < 3; i++) cr_assert(J[(6 + 6 * b + i) * 18 + 6 + 6 * b + 3 + i] == 1.0);
  tb_system_free(sys);
}
