/* Elastic dumbbell: equilibrium stretch, in-plane quadratic, finite length, J2. */
#include "tb_analytic.h"
#include "tb_test_close.h"

#include <float.h>
#include <string.h>

/* TSS-1-like system on the design brief's 300 km orbit. */
static tb_dumbbell tss_like(double EA) {
  tb_dumbbell d = {.mu = TB_EARTH_MU,
                   .radius = TB_EARTH_RADIUS + 300e3,
                   .J2 = 0.0,
                   .Re = TB_EARTH_RADIUS,
                   .m1 = 1e5,
                   .m2 = 500.0,
                   .EA = EA,
                   .length = 20e3};
  return d;
}

/* Stiffness giving a chosen K = EA / (l0 m_r n^2) for d's orbit and masses. */
static double EA_for_K(const tb_dumbbell *d, double K) {
  double n = tb_orbit_rate(d->mu, d->radius), mr = d->m1 * d->m2 / (d->m1 + d->m2);
  return K * d->length * mr * n * n;
}

/* The in-plane quadratic's residual, relative to its largest term. */
static double quadratic_residual(double w, double K, double a) {
  double res = w * w - (K + 4.0) * w + a * (K - a);
  return res / fmax(w * w, fmax((K + 4.0) * w, fabs(a * (K - a))));
}

Test(dumbbell, equal_masses_rigid) {
  tb_dumbbell d = tss_like(INFINITY);
  d.m1 = d.m2 = 1000.0;
  tb_dumbbell_modes m;
  assert_status(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_OK);
  double n = tb_orbit_rate(d.mu, d.radius);
  assert_rel(m.n, n, 2 * DBL_EPSILON); /* same expression, times 1.0 */
  cr_assert_eq(m.eps, 0.0, "J2 = 0");
  cr_assert(isinf(m.K) && m.K > 0, "K infinite for a rigid tether");
  cr_assert_eq(m.stretched_length, d.length, "a rigid tether does not stretch");
  cr_assert_eq(m.finite_length, 0.0, "delta = 0");
  assert_rel(m.omega_libration, sqrt(3.0) * n, 4 * DBL_EPSILON); /* sqrt(3) n: few roundings */
  cr_assert(isinf(m.omega_longitudinal), "no bobbing mode when rigid");
  assert_rel(m.omega_out, 2.0 * n, 4 * DBL_EPSILON); /* sqrt(4) n: few roundings */
}

Test(dumbbell, equal_masses_elastic_quadratic) {
  /* delta = 0: w^2 - (K + 4) w + 3 (K - 3) = 0 (design brief). */
  const double Ks[] = {3.5, 10.0, 100.0, 2.25e4, 1e8};
  for (size_t i = 0; i < sizeof Ks / sizeof Ks[0]; i++) {
    tb_dumbbell d = tss_like(0.0);
    d.m1 = d.m2 = 1000.0;
    d.EA = EA_for_K(&d, Ks[i]);
    tb_dumbbell_modes m;
    assert_status(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_OK);
    assert_rel(m.K, Ks[i], 8 * DBL_EPSILON); /* K rebuilt from EA: a few roundings */
    double wlo = (m.omega_libration / m.n) * (m.omega_libration / m.n);
    double whi = (m.omega_longitudinal / m.n) * (m.omega_longitudinal / m.n);
    /* w from omega: sqrt, division and square add ~3 ulps to each root */
    assert_abs(quadratic_residual(wlo, m.K, 3.0), 0.0, 1e-14);
    assert_abs(quadratic_residual(whi, m.K, 3.0), 0.0, 1e-14);
    cr_assert(wlo < whi, "low root is libration");
    /* sum of the roots, relative to K + 4: ~3 ulps of whi */
    assert_rel(wlo + whi, m.K + 4.0, 1e-14);
    /* equilibrium K (Le - l0) = 3 Le, i.e. Le = l0 K / (K - 3): ~4 roundings */
    assert_rel(m.stretched_length, d.length * m.K / (m.K - 3.0), 8 * DBL_EPSILON);
    assert_rel(m.omega_out, 2.0 * m.n, 4 * DBL_EPSILON); /* stays 2n: few roundings */
  }
}

Test(dumbbell, stiff_limits) {
  /* K -> infinity: w_lo = 3 (K - 3)/(K + 4 - w_lo) = 3 - 12/K + O(K^-2) and
   * w_hi = K + 4 - w_lo = K + 1 + 12/K + O(K^-2), i.e. omega_lib -> sqrt(3) n,
   * omega_long -> sqrt(K + 1) n. */
  const double Ks[] = {1e4, 1e6, 1e8};
  for (size_t i = 0; i < sizeof Ks / sizeof Ks[0]; i++) {
    tb_dumbbell d = tss_like(0.0);
    d.m1 = d.m2 = 1000.0;
    d.EA = EA_for_K(&d, Ks[i]);
    tb_dumbbell_modes m;
    assert_status(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_OK);
    double K = m.K;
    /* omega_lib / (sqrt 3 n) = 1 - 2/K - 6/K^2 + ...: second order bounded by 7/K^2 */
    assert_abs(m.omega_libration / (sqrt(3.0) * m.n), 1.0 - 2.0 / K,
               7.0 / (K * K) + 8 * DBL_EPSILON);
    /* omega_long / (sqrt(K + 1) n) = 1 + 6/K^2 + ...: bounded by 7/K^2 plus roundings */
    assert_abs(m.omega_longitudinal / (sqrt(K + 1.0) * m.n), 1.0, 7.0 / (K * K) + 8 * DBL_EPSILON);
  }
}

Test(dumbbell, huge_finite_stiffness_does_not_overflow) {
  tb_dumbbell d = tss_like(1e300);
  tb_dumbbell_modes m;
  assert_status(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_OK);
  tb_dumbbell rigid = tss_like(INFINITY);
  tb_dumbbell_modes r;
  assert_status(tb_dumbbell_solve(&rigid, &r), TB_ANALYTIC_OK);
  cr_assert(isfinite(m.K) && isfinite(m.omega_longitudinal), "K = %g stays finite", m.K);
  /* the elastic correction ~1/K ~ 1e-300 is below one ulp */
  assert_rel(m.omega_libration, r.omega_libration, 2 * DBL_EPSILON);
  assert_rel(m.stretched_length, r.stretched_length, 2 * DBL_EPSILON);
}

Test(dumbbell, finite_length_correction_tss_like) {
  /* Design brief: for a 20 km tether the correction is ~3e-3. */
  tb_dumbbell d = tss_like(INFINITY);
  tb_dumbbell_modes m;
  assert_status(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_OK);
  double delta = (d.m1 - d.m2) / (d.m1 + d.m2), x = delta * d.length / d.radius;
  assert_rel(m.finite_length, x, 2 * DBL_EPSILON); /* Le = l0 exactly; two roundings */
  double corr = 1.0 - m.omega_libration / (sqrt(3.0) * m.n);
  cr_assert(corr > 2.9e-3 && corr < 3.1e-3, "libration correction %g ~ 3e-3", corr);
  /* sqrt(1 - 2x) = 1 - x - x^2/2 - ...: the first-order formula holds to x^2 */
  assert_abs(corr, x, x * x);
  /* rigid: w = a = 3 (1 - 2x) exactly, up to the sqrt and square roundings */
  assert_rel((m.omega_libration / m.n) * (m.omega_libration / m.n), 3.0 * (1.0 - 2.0 * x),
             8 * DBL_EPSILON);
  /* out-of-plane: 2n (1 - 0.75 x); 1 - ratio cancels, so 1e-12 of x ~ 1e-16 absolute */
  assert_rel(1.0 - m.omega_out / (2.0 * m.n), 0.75 * x, 1e-12);
}

Test(dumbbell, finite_length_elastic_equilibrium_and_quadratic) {
  /* A 2.54 mm Kevlar-like line, EA ~ 3e5 N (K ~ 2e4), and a soft one. */
  const double EAs[] = {3e5, 300.0};
  for (size_t i = 0; i < 2; i++) {
    tb_dumbbell d = tss_like(EAs[i]);
    tb_dumbbell_modes m;
    assert_status(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_OK);
    double delta = (d.m1 - d.m2) / (d.m1 + d.m2), Le = m.stretched_length;
    assert_rel(m.finite_length, delta * Le / d.radius, 2 * DBL_EPSILON); /* two roundings */
    /* K (Le - l0) = 3 (1 - delta Le/R) Le; Le is right to a few ulps, which
     * K (Le - l0) turns into ~K ulps of Le: tolerance 8 eps K Le */
    double res = m.K * (Le - d.length) - 3.0 * (1.0 - delta * Le / d.radius) * Le;
    assert_abs(res, 0.0, 8 * DBL_EPSILON * m.K * Le);
    cr_assert(Le > d.length, "the tether is stretched");
    double a = 3.0 * (1.0 - 2.0 * m.finite_length);
    double wlo = (m.omega_libration / m.n) * (m.omega_libration / m.n);
    double whi = (m.omega_longitudinal / m.n) * (m.omega_longitudinal / m.n);
    /* w from omega: ~3 ulps per root */
    assert_abs(quadratic_residual(wlo, m.K, a), 0.0, 1e-14);
    assert_abs(quadratic_residual(whi, m.K, a), 0.0, 1e-14);
    /* out-of-plane: 2n (1 - 0.75 delta Le/R), few roundings */
    assert_rel(m.omega_out, 2.0 * m.n * (1.0 - 0.75 * m.finite_length), 4 * DBL_EPSILON);
  }
}

Test(dumbbell, heavier_upper_mass_reverses_the_correction) {
  tb_dumbbell d = tss_like(INFINITY);
  d.m1 = 500.0;
  d.m2 = 1e5;
  tb_dumbbell_modes m;
  assert_status(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_OK);
  double x = (d.m1 - d.m2) / (d.m1 + d.m2) * d.length / d.radius;
  cr_assert(x < 0.0, "delta < 0");
  /* rigid: w = 3 (1 - 2x), sqrt/square roundings */
  assert_rel((m.omega_libration / m.n) * (m.omega_libration / m.n), 3.0 * (1.0 - 2.0 * x),
             8 * DBL_EPSILON);
  cr_assert(m.omega_libration > sqrt(3.0) * m.n, "upper-heavy librates faster");
}

Test(dumbbell, zero_j2_is_spherical) {
  tb_dumbbell d = tss_like(3e5);
  tb_dumbbell_modes s, z;
  assert_status(tb_dumbbell_solve(&d, &s), TB_ANALYTIC_OK);
  d.Re = 0.0;
  d.J2 = TB_EARTH_J2; /* eps = J2 (0/R)^2 = 0 */
  assert_status(tb_dumbbell_solve(&d, &z), TB_ANALYTIC_OK);
  cr_assert_eq(z.eps, 0.0, "eps = 0");
  /* eps = 0 takes the same arithmetic as J2 = 0: identical to the last bit */
  cr_assert(memcmp(&s, &z, sizeof s) == 0, "J2 with eps = 0 equals the spherical solution");
  /* spherical: K = k/(m_r n^2) with n = sqrt(mu/R^3), few roundings */
  double n = tb_orbit_rate(d.mu, d.radius), mr = d.m1 * d.m2 / (d.m1 + d.m2);
  assert_rel(s.K, d.EA / d.length / (mr * n * n), 8 * DBL_EPSILON);
}

Test(dumbbell, j2_rigid_equal_masses_matches_j2_libration) {
  tb_dumbbell d = tss_like(INFINITY);
  d.J2 = TB_EARTH_J2;
  d.m1 = d.m2 = 800.0;
  tb_dumbbell_modes m;
  assert_status(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_OK);
  double n, win, wout;
  assert_status(tb_j2_libration(d.mu, d.radius, d.J2, d.Re, &n, &win, &wout), TB_ANALYTIC_OK);
  /* same formulas, different association of the roundings */
  assert_rel(m.n, n, 4 * DBL_EPSILON);
  assert_rel(m.omega_libration, win, 8 * DBL_EPSILON);
  assert_rel(m.omega_out, wout, 8 * DBL_EPSILON);
  /* the same three products */
  assert_rel(m.eps, TB_EARTH_J2 * (d.Re / d.radius) * (d.Re / d.radius), 2 * DBL_EPSILON);
}

Test(dumbbell, j2_elastic_finite_length) {
  tb_dumbbell d = tss_like(3e5);
  d.J2 = TB_EARTH_J2;
  tb_dumbbell_modes m;
  assert_status(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_OK);
  double eps = m.eps, aJ2 = (3.0 + 7.5 * eps) / (1.0 + 1.5 * eps);
  double delta = (d.m1 - d.m2) / (d.m1 + d.m2), Le = m.stretched_length;
  /* n^2 = mu/R^3 (1 + 1.5 eps): few roundings */
  assert_rel(m.n * m.n * d.radius * d.radius * d.radius / d.mu, 1.0 + 1.5 * eps, 8 * DBL_EPSILON);
  /* K (Le - l0) = a_J2 (1 - delta Le/R) Le, conditioning as in the spherical test */
  double res = m.K * (Le - d.length) - aJ2 * (1.0 - delta * Le / d.radius) * Le;
  assert_abs(res, 0.0, 8 * DBL_EPSILON * m.K * Le);
  double a = aJ2 * (1.0 - 2.0 * m.finite_length);
  double wlo = (m.omega_libration / m.n) * (m.omega_libration / m.n);
  double whi = (m.omega_longitudinal / m.n) * (m.omega_longitudinal / m.n);
  assert_abs(quadratic_residual(wlo, m.K, a), 0.0, 1e-14); /* ~3 ulps per root */
  assert_abs(quadratic_residual(whi, m.K, a), 0.0, 1e-14); /* as above */
  /* n sqrt((4 + 12 eps)/(1 + 1.5 eps)) (1 - 0.75 delta Le/R): few roundings */
  assert_rel(m.omega_out,
             m.n * sqrt((4.0 + 12.0 * eps) / (1.0 + 1.5 * eps)) * (1.0 - 0.75 * m.finite_length),
             8 * DBL_EPSILON);
}

Test(dumbbell, rejects_invalid_arguments) {
  tb_dumbbell_modes m;
  tb_dumbbell good = tss_like(3e5), d;
  assert_status(tb_dumbbell_solve(NULL, &m), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_dumbbell_solve(&good, NULL), TB_ANALYTIC_EDOMAIN);
  d = good;
  d.m1 = NAN;
  assert_status(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_EDOMAIN);
  d = good;
  d.m2 = -1.0;
  assert_status(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_EDOMAIN);
  d = good;
  d.m1 = 0.0;
  assert_status(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_EDOMAIN);
  d = good;
  d.EA = 0.0;
  assert_status(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_EDOMAIN);
  d = good;
  d.EA = NAN;
  assert_status(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_EDOMAIN);
  d = good;
  d.length = -20e3;
  assert_status(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_EDOMAIN);
  d = good;
  d.length = 2.0 * d.radius; /* not L << R */
  assert_status(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_EDOMAIN);
  d = good;
  d.mu = 0.0;
  assert_status(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_EDOMAIN);
  d = good;
  d.Re = NAN;
  assert_status(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_EDOMAIN);
  /* K = 2.9 < 3: tidal stretching exceeds the spring, no equilibrium */
  d = good;
  d.m1 = d.m2 = 1000.0;
  d.EA = EA_for_K(&d, 2.9);
  assert_status(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_EDOMAIN);
}
