/*
 * test_jacobian.c - the analytic Jacobian (tb_system_jacobian_dense) against
 * central differences of the right-hand side (tb_system_rhs), column by
 * column, away from equilibrium: stretched and bent segments, relative
 * velocities (damping terms), zonal gravity, an inclined orbit.
 */
#include "sim_test.h"

/* An empty system with J2+J3+J4, an inclined orbit, tilted with rates. */
static tb_system *tilted_system(void)
{
  tb_system *sys = tb_system_create();
  cr_assert_not_null(sys);
  const tb_gravity g = {T_MU, T_RE, T_J2, T_J3, T_J4, {0, 0, 0}};
  const tb_orbit o = {T_R300, 0.0, 51.6 * M_PI / 180};
  const tb_attitude at = {.theta = 0.3, .phi = -0.2, .theta_rate = 2e-4, .phi_rate = -1.5e-4};
  assert_sim(sys, tb_system_set_gravity(sys, &g), TB_SIM_OK);
  assert_sim(sys, tb_system_set_orbit(sys, &o), TB_SIM_OK);
  assert_sim(sys, tb_system_set_attitude(sys, &at), TB_SIM_OK);
  return sys;
}

/* Three bodies, two damped segments, J2+J3+J4, inclined orbit, tilted with rates. */
static tb_system *three_body_system(double m0)
{
  tb_system *sys = tilted_system();
  cr_assert_eq(tb_system_add_body(sys, "lower", m0), 0);
  cr_assert_eq(tb_system_add_body(sys, "middle", 60.0), 1);
  cr_assert_eq(tb_system_add_body(sys, "upper", 100.0), 2);
  cr_assert_eq(tb_system_add_segment(sys, "seg1", 0, 400.0, 1e5, 2e5), 0);
  cr_assert_eq(tb_system_add_segment(sys, "seg2", 1, 600.0, 2e5, 5e5), 1);
  return sys;
}

/*
 * The state's layout, as far as these tests rely on it: it ends with 6
 * numbers per body, in chain order, its position (3) then velocity (3) on the
 * axes of the initial orbital frame (x radial, y along-track, z normal),
 * whether they are offsets from a reference particle or departures from a
 * reference configuration; anything before them (a reference particle) is
 * position then velocity too.
 */
static int body_base(const tb_system *sys, int i)
{
  return tb_system_state_size(sys) - 6 * (tb_system_body_count(sys) - i);
}

/* The chain's line at the start, from the attitude (theta, phi). */
static void line_direction(double theta, double phi, double e[3])
{
  e[0] = cos(phi) * cos(theta);
  e[1] = cos(phi) * sin(theta);
  e[2] = sin(phi);
}

/* Moves the state off equilibrium: every body moved along the line by 1e-3
 * of its distance from body 0 (each segment stretched by 1e-3 of its length,
 * tension ~ EA 1e-3 = 100-200 N, far from slack), displaced sideways by
 * metres (segments bent; that only lengthens them), and given relative
 * velocities of a few cm/s (strain rates ~1e-4/s: damping terms of ~20-50 N,
 * below the elastic ones, so no segment goes slack). */
static void perturb(tb_system *sys, double *y, const double e[3])
{
  static const double dp[3][3] = {{0.7, -1.3, 2.1}, {-2.4, 0.9, -0.5}, {1.6, 3.2, -1.1}};
  static const double dv[3][3] = {{0.03, -0.02, 0.01}, {-0.015, 0.04, -0.025}, {0.02, 0.01, 0.035}};
  double s = 0;
  for (int i = 0; i < tb_system_body_count(sys); i++) {
    if (i > 0) s += tb_system_equilibrium_length(sys, i - 1);
    double *q = y + body_base(sys, i);
    const double *p = dp[i % 3], pe = p[0] * e[0] + p[1] * e[1] + p[2] * e[2];
    for (int j = 0; j < 3; j++) {
      q[j] += 1e-3 * s * e[j] + (p[j] - pe * e[j]); /* sideways: across the line */
      q[3 + j] += dv[i % 3][j];
    }
  }
}

/* Typical size of each state component: a reference particle's on its own
 * values; a body's position on the tether length, its velocity on n L, the
 * orbital frame's sweep of the tether. */
static double component_scale(const tb_system *sys, const double *y, int j, double L)
{
  const int ref = body_base(sys, 0);
  if (j < ref) return norm3(y + 3 * (j / 3));
  return (j - ref) % 6 < 3 ? L : 1.2e-3 * L;
}

/*
 * Column j of df/dy against (f(y + h e_j) - f(y - h e_j)) / (2h), h = 1e-6 of
 * the component's scale. Per entry the allowed difference is
 *   1e-7 |J_ij|                       truncation: h^2/6 f''' with the state
 *                                     varying on scales >= 1e6 h (1e-12), and
 *                                     the damping/geometry terms' curvature;
 *                                     1e-7 keeps 5 orders of margin,
 *   + 64 eps max|f_i(y +- h e_j)| / h rounding of the two evaluations (each
 *                                     a sum of tension and tidal terms good
 *                                     to a few ulp of |f_i|),
 *   + 8 eps a_zonal / h               the tidal difference of the zonal terms
 *                                     is formed plainly (gravity.c), good to
 *                                     ~2 ulp of the zonal acceleration
 *                                     a_zonal <= 3 (|J2|+|J3|+|J4|) mu/R^2
 *                                     (0.03 m/s^2) in each evaluation.
 * An absent coupling gives exactly zero in both.
 */
static void compare_columns(tb_system *sys, double t, const double *y, double L, double hpos, bool zonal,
                            const char *label)
{
  const int n = tb_system_state_size(sys);
  double *J = malloc(sizeof(double) * (size_t)n * (size_t)n), *fp = malloc(sizeof(double) * (size_t)n),
         *fm = malloc(sizeof(double) * (size_t)n), *yp = malloc(sizeof(double) * (size_t)n),
         *ym = malloc(sizeof(double) * (size_t)n), *f0 = malloc(sizeof(double) * (size_t)n);
  cr_assert(J && fp && fm && yp && ym && f0);
  assert_sim(sys, tb_system_jacobian_dense(sys, t, y, J), TB_SIM_OK);
  assert_sim(sys, tb_system_rhs(sys, t, y, f0), TB_SIM_OK);
  int nonzero = 0;
  double worst = 0;
  /* every system here uses Earth's J2, J3, J4 or none */
  const double zonal_accel = zonal ? 3 * (fabs(T_J2) + fabs(T_J3) + fabs(T_J4)) * T_MU / (T_R300 * T_R300) : 0;
  for (int j = 0; j < n; j++) {
    double h = 1e-6 * component_scale(sys, y, j, L);
    if (hpos > 0 && j >= body_base(sys, 0) && (j - body_base(sys, 0)) % 6 < 3) h = hpos;
    memcpy(yp, y, sizeof(double) * (size_t)n);
    memcpy(ym, y, sizeof(double) * (size_t)n);
    yp[j] += h;
    ym[j] -= h;
    assert_sim(sys, tb_system_rhs(sys, t, yp, fp), TB_SIM_OK);
    assert_sim(sys, tb_system_rhs(sys, t, ym, fm), TB_SIM_OK);
    const double step = yp[j] - ym[j];
    for (int i = 0; i < n; i++) {
      const double fd = (fp[i] - fm[i]) / step, Jij = J[(size_t)i * n + j];
      const double tol =
        1e-7 * fabs(Jij) + (64 * DBL_EPSILON * fmax(fabs(fp[i]), fabs(fm[i])) + 8 * DBL_EPSILON * zonal_accel) / step;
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

/* Each segment carries tension in the state: the coupling of one end's
 * acceleration to the other end's position along the line is EA/(l0 m). */
static void assert_taut(tb_system *sys, const double *y, const double e[3])
{
  const int n = tb_system_state_size(sys);
  double *J = malloc(sizeof(double) * (size_t)n * (size_t)n);
  assert_sim(sys, tb_system_jacobian_dense(sys, 0.0, y, J), TB_SIM_OK);
  for (int k = 0; k < tb_system_segment_count(sys); k++) {
    const int a = body_base(sys, k), b = body_base(sys, k + 1);
    /* e . d(accel_a)/d(pos_b) e + e . d(accel_b)/d(pos_a) e: each EA/(l0 m)
     * (zero for an infinite mass's own acceleration) */
    double along = 0;
    for (int r = 0; r < 3; r++)
      for (int c = 0; c < 3; c++)
        along += e[r] * (J[(size_t)(a + 3 + r) * n + (b + c)] + J[(size_t)(b + 3 + r) * n + (a + c)]) * e[c];
    cr_assert_gt(along, 0, "segment %d: no tension coupling (slack?)", k);
  }
  free(J);
}

/* 3-body system of three_body_system(), its attitude's line. */
static const double attitude_theta = 0.3, attitude_phi = -0.2;

Test(jacobian, three_bodies_zonal_damped_matches_differences)
{
  tb_system *sys = three_body_system(80.0);
  const int n = tb_system_state_size(sys);
  cr_assert(n == 6 * 3 || n == 6 + 6 * 3, "state size %d for 3 bodies", n);
  double y[24], e[3];
  line_direction(attitude_theta, attitude_phi, e);
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  perturb(sys, y, e);
  assert_taut(sys, y, e);
  compare_columns(sys, 0.0, y, 1000.0, 0, true, "3 bodies, J2+J3+J4, damped");
  /* the equations may depend on time (a rotating reference): the same at
   * a later time */
  compare_columns(sys, 1234.5, y, 1000.0, 0, true, "3 bodies, t = 1234.5 s");
  tb_system_free(sys);
}

Test(jacobian, at_initial_state_matches_differences)
{
  /* At the (tilted, rotating) start itself, where the segments carry the
   * quasi-static tension and the velocities are the frame's rotation. */
  tb_system *sys = three_body_system(80.0);
  double y[24];
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  /* Here the segments carry only the quasi-static stretch, 2.6e-4 and
   * 5.8e-4 m: the position steps must stay well inside it (the tension has
   * a kink at slack), 1e-2 of the smaller; the rounding term of the
   * tolerance grows accordingly. */
  const double s1 = tb_system_equilibrium_length(sys, 0) - 400.0, s2 = tb_system_equilibrium_length(sys, 1) - 600.0;
  cr_assert(s1 > 0 && s2 > 0, "stretches %g %g", s1, s2);
  compare_columns(sys, 0.0, y, 1000.0, 1e-2 * fmin(s1, s2), true, "3 bodies at the start");
  tb_system_free(sys);
}

Test(jacobian, infinite_mass_end_matches_differences)
{
  tb_system *sys = three_body_system(INFINITY);
  const int n = tb_system_state_size(sys);
  double y[24], J[24 * 24], e[3];
  line_direction(attitude_theta, attitude_phi, e);
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  perturb(sys, y, e);
  assert_taut(sys, y, e);
  compare_columns(sys, 0.0, y, 1000.0, 0, true, "infinite lower mass");
  /* The infinite mass feels no tension: its acceleration does not depend
   * on the neighbour's position or velocity. */
  assert_sim(sys, tb_system_jacobian_dense(sys, 0.0, y, J), TB_SIM_OK);
  const int a = body_base(sys, 0), b = body_base(sys, 1);
  for (int i = a + 3; i < a + 6; i++)
    for (int j = b; j < b + 6; j++) cr_assert(J[i * n + j] == 0, "J[%d][%d] = %g for an infinite mass", i, j, J[i * n + j]);
  tb_system_free(sys);
}

Test(jacobian, slack_segment_has_no_tension_terms)
{
  /* Body 2 moved back along the line by half of segment 2's length: that
   * segment is slack, its blocks vanish, and the differences agree (zero). */
  tb_system *sys = three_body_system(80.0);
  const int n = tb_system_state_size(sys);
  double y[24], J[24 * 24], e[3];
  line_direction(attitude_theta, attitude_phi, e);
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  perturb(sys, y, e);
  const double half = 0.5 * tb_system_equilibrium_length(sys, 1);
  for (int j = 0; j < 3; j++) y[body_base(sys, 2) + j] -= half * e[j]; /* ~300 m < 600 m */
  compare_columns(sys, 0.0, y, 1000.0, 0, true, "slack segment");
  assert_sim(sys, tb_system_jacobian_dense(sys, 0.0, y, J), TB_SIM_OK);
  /* body 2's acceleration against body 1's position and velocity */
  const int a = body_base(sys, 2), b = body_base(sys, 1);
  for (int i = a + 3; i < a + 6; i++)
    for (int j = b; j < b + 6; j++) cr_assert(J[i * n + j] == 0, "J[%d][%d] = %g across a slack segment", i, j, J[i * n + j]);
  tb_system_free(sys);
}

Test(jacobian, two_bodies_point_mass_equatorial)
{
  /* The simplest system, spherical gravity, no tilt. */
  tb_system *sys = tb_system_create();
  cr_assert_eq(tb_system_add_body(sys, "a", 1000.0), 0);
  cr_assert_eq(tb_system_add_body(sys, "b", 250.0), 1);
  cr_assert_eq(tb_system_add_segment(sys, "tether", 0, 2000.0, 3e5, 1e4), 0);
  const int n = tb_system_state_size(sys);
  double y[18], J[18 * 18];
  const double e[3] = {1, 0, 0};
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  perturb(sys, y, e);
  assert_taut(sys, y, e);
  compare_columns(sys, 0.0, y, 2000.0, 0, false, "2 bodies, point mass");
  assert_sim(sys, tb_system_jacobian_dense(sys, 0.0, y, J), TB_SIM_OK);
  /* position' = velocity: an exact identity block per body, nothing else in
   * those rows */
  for (int b = 0; b < 2; b++)
    for (int i = 0; i < 3; i++) {
      const int row = body_base(sys, b) + i;
      for (int j = 0; j < n; j++)
        cr_assert(J[row * n + j] == (j == row + 3 ? 1.0 : 0.0), "J[%d][%d] = %g", row, j, J[row * n + j]);
    }
  tb_system_free(sys);
}

Test(jacobian, crawling_segments_match_differences)
{
  /* The elevator's crawl: seg1 lengthens and seg2 shortens by the RE law's
   * dl(t - 100 s) (10 m, 1/alpha = 100 s, gamma 4, Dt = 500 s), damped: at
   * t = 650 s the law is mid-ramp (l0' ~ 2e-2 m/s), where the strain rate's
   * -l l0'/l0^2 term changes dT/dr by c l0'/l0^2 ~ 1e-4 of EA/l0, three
   * orders above the comparison's 1e-7. */
  tb_system *sys = three_body_system(80.0);
  const tb_crawl_law law = {TB_CRAWL_RE, 10.0, 100.0, 4.0, 500.0, 0.0, 1e-3};
  assert_sim(sys, tb_system_set_crawl(sys, 0, 1, &law, 100.0), TB_SIM_OK);
  cr_assert_eq(tb_system_crawler(sys), 1);
  double y[24], e[3], rate;
  line_direction(attitude_theta, attitude_phi, e);
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  perturb(sys, y, e);
  cr_assert_eq(tb_crawl_eval(&law, 550.0, NULL, &rate, NULL), 0);
  cr_assert(rate > 1e-2, "the law's rate at 550 s: %g m/s", rate); /* the peak is 2.6e-2 m/s at 555 s */
  compare_columns(sys, 650.0, y, 1000.0, 0, true, "crawling segments, mid-crawl");
  compare_columns(sys, 3000.0, y, 1000.0, 0, true, "crawling segments, after the crawl");
  /* The crawl is in the equations: the same state at 650 s with and without it
   * differs (10 m of dl on 400 m changes the tensions by EA 2.5e-2 / l0). */
  const int n = tb_system_state_size(sys);
  double f1[24], f0[24];
  assert_sim(sys, tb_system_rhs(sys, 650.0, y, f1), TB_SIM_OK);
  assert_sim(sys, tb_system_set_crawl(sys, 0, 1, NULL, 0.0), TB_SIM_OK);
  assert_sim(sys, tb_system_rhs(sys, 650.0, y, f0), TB_SIM_OK);
  double diff = 0;
  for (int i = 0; i < n; i++) diff = fmax(diff, fabs(f1[i] - f0[i]));
  cr_assert_gt(diff, 1e-3, "the crawl changes no acceleration (max change %g m/s^2)", diff);
  tb_system_free(sys);
}

/* Two tethers of two damped pieces each, one bead in each (bodies lower,
 * seg1.b1, middle, seg2.b1, upper), the crawler (middle) between them, in
 * the tilted frame: the pieces next to it crawl from 100 s (RE, 1/alpha =
 * 100 s, Dt = 500 s) over `distance`, passing beads at `gap` (0: none). */
static const char *const two_tether_bodies[5] = {"lower", "seg1.b1", "middle", "seg2.b1", "upper"};

static tb_system *two_tether_crawl(double distance, double gap)
{
  tb_system *sys = tilted_system();
  static const double mass[5] = {80.0, 2.0, 60.0, 3.0, 100.0};
  for (int i = 0; i < 5; i++) cr_assert_eq(tb_system_add_body(sys, two_tether_bodies[i], mass[i]), i);
  cr_assert_eq(tb_system_add_segment(sys, "seg1.s1", 0, 200.0, 1e5, 2e5), 0);
  cr_assert_eq(tb_system_add_segment(sys, "seg1.s2", 1, 200.0, 1e5, 2e5), 1);
  cr_assert_eq(tb_system_add_segment(sys, "seg2.s1", 2, 300.0, 2e5, 5e5), 2);
  cr_assert_eq(tb_system_add_segment(sys, "seg2.s2", 3, 300.0, 2e5, 5e5), 3);
  const tb_crawl_law law = {TB_CRAWL_RE, distance, 100.0, 4.0, 500.0, 0.0, 1e-3};
  assert_sim(sys, tb_system_set_crawl_pass_gap(sys, gap), TB_SIM_OK);
  assert_sim(sys, tb_system_set_crawl(sys, 1, 2, &law, 100.0), TB_SIM_OK);
  assert_sim(sys, tb_system_set_crawl_tether(sys, 1, 0, 1, "seg1"), TB_SIM_OK);
  assert_sim(sys, tb_system_set_crawl_tether(sys, 2, 2, 3, "seg2"), TB_SIM_OK);
  return sys;
}

/* d(acceleration of body i)/d(position of body j), largest entry of the block. */
static double coupling(tb_system *sys, const double *J, int i, int j)
{
  const int n = tb_system_state_size(sys), r0 = body_base(sys, i) + 3, c0 = body_base(sys, j);
  double m = 0;
  for (int r = 0; r < 3; r++)
    for (int c = 0; c < 3; c++) m = fmax(m, fabs(J[(size_t)(r0 + r) * (size_t)n + c0 + c]));
  return m;
}

Test(jacobian, after_a_bead_pass_matches_differences)
{
  /* The crawler passing a bead (docs/elevator-scenarios.md, "Passing
   * beads") rewires three pieces: lower -seg1.b1- middle -seg2.b1- upper
   * becomes seg1.b1 - seg2.b1 - middle - upper, so the Jacobian's pattern
   * changes. After the pass, mid-crawl, the analytic Jacobian matches
   * central differences of the rewired equations. */
  tb_system *sys = two_tether_crawl(400.0, 1.0);
  double y[36], e[3];
  line_direction(attitude_theta, attitude_phi, e);
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  perturb(sys, y, e);
  assert_sim(sys, tb_system_crawl_pass(sys, 650.0, y), TB_SIM_OK);
  cr_assert_eq(tb_system_crawler(sys), 2);
  compare_columns(sys, 650.0, y, 1000.0, 0, true, "after a bead pass, mid-crawl");
  /* Negative control: the pattern is the rewired one. seg1.b1 now pulls on
   * seg2.b1 and no longer on the crawler (a stale pattern, or stale
   * neighbours in the equations, keeps the old coupling). */
  const int n = tb_system_state_size(sys);
  double *J = malloc(sizeof(double) * (size_t)n * (size_t)n);
  cr_assert_not_null(J);
  assert_sim(sys, tb_system_jacobian_dense(sys, 650.0, y, J), TB_SIM_OK);
  cr_assert_eq(coupling(sys, J, 1, 2), 0.0, "seg1.b1 still coupled to the crawler");
  cr_assert_gt(coupling(sys, J, 1, 3), 1.0, "seg1.b1 not coupled to the bead passed");
  cr_assert_gt(coupling(sys, J, 2, 4), 1.0, "the crawler not coupled to the upper body");
  cr_assert_eq(coupling(sys, J, 3, 4), 0.0, "the bead passed still coupled to the upper body");
  free(J);
  tb_system_free(sys);
}

Test(jacobian, crawling_pieces_of_beaded_tethers_match_differences)
{
  /* A massive tether's crawl (docs/elevator-scenarios.md, "Massive
   * tethers"): two tethers of two damped pieces each, one bead in each, the
   * crawler between them; only the pieces next to the crawler crawl (pieces
   * 1 and 2), so their l0(t) and l0'(t) enter the Jacobian's blocks of the
   * crawler and the two beads, and the other pieces' stay fixed. Mid-crawl
   * as for the massless crawl (650 s, l0' ~ 2e-2 m/s). */
  tb_system *sys = two_tether_crawl(10.0, 0.0);
  cr_assert_eq(tb_system_crawler(sys), 2);
  double y[36], e[3];
  line_direction(attitude_theta, attitude_phi, e);
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  perturb(sys, y, e);
  assert_taut(sys, y, e);
  compare_columns(sys, 650.0, y, 1000.0, 0, true, "crawling pieces, mid-crawl");
  compare_columns(sys, 3000.0, y, 1000.0, 0, true, "crawling pieces, after the crawl");
  /* Negative control: the crawl is in the equations of the crawler and of
   * the beads beside it, and of no other body (the end bodies' pieces keep
   * their lengths). */
  double f1[36], f0[36];
  assert_sim(sys, tb_system_rhs(sys, 650.0, y, f1), TB_SIM_OK);
  assert_sim(sys, tb_system_set_crawl(sys, 1, 2, NULL, 0.0), TB_SIM_OK);
  assert_sim(sys, tb_system_rhs(sys, 650.0, y, f0), TB_SIM_OK);
  for (int i = 0; i < 5; i++) {
    double diff = 0;
    for (int j = 3; j < 6; j++) diff = fmax(diff, fabs(f1[body_base(sys, i) + j] - f0[body_base(sys, i) + j]));
    if (i >= 1 && i <= 3)
      cr_assert_gt(diff, 1e-4, "%s: the crawl changes no acceleration (%g m/s^2)", two_tether_bodies[i], diff);
    else
      cr_assert_eq(diff, 0.0, "%s: the crawl reaches past the pieces beside the crawler (%g m/s^2)",
                   two_tether_bodies[i], diff);
  }
  tb_system_free(sys);
}
