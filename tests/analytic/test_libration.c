/* Rigid-dumbbell libration: small/large amplitude, coupling, eccentric, J2. */
#include "tb_analytic.h"
#include "tb_test_close.h"

#include <float.h>
#include <gsl/gsl_math.h> /* M_PI */
#include <string.h>

/* A 300 km circular orbit, the design brief's default. */
static double test_radius(void) {
  return TB_EARTH_RADIUS + 300e3;
}

Test(orbit, rate_and_small_amplitude_frequencies) {
  double R = test_radius(), n = tb_orbit_rate(TB_EARTH_MU, R);
  /* n^2 R^3 / mu = 1 up to the rounding of a sqrt and a few products */
  assert_rel(n * n * R * R * R / TB_EARTH_MU, 1.0, 8 * DBL_EPSILON);
  /* one multiplication by a rounded sqrt(3) */
  assert_rel(tb_libration_omega_in(n), sqrt(3.0) * n, DBL_EPSILON);
  assert_rel(tb_libration_omega_out(n), 2.0 * n, 0.0); /* exact: scaling by 2 */
  cr_assert(isnan(tb_orbit_rate(-1.0, R)), "negative mu gives NaN");
  cr_assert(isnan(tb_orbit_rate(TB_EARTH_MU, 0.0)), "zero radius gives NaN");
}

Test(libration_period, zero_amplitude_is_small_amplitude_period) {
  double n = 1.1e-3, T;
  assert_status(tb_libration_period(n, 0.0, TB_PLANE_IN, &T), TB_ANALYTIC_OK);
  /* K(0) = pi/2 to GSL's double precision, then two divisions */
  assert_rel(T, 2.0 * M_PI / (sqrt(3.0) * n), 4 * DBL_EPSILON);
  assert_status(tb_libration_period(n, 0.0, TB_PLANE_OUT, &T), TB_ANALYTIC_OK);
  assert_rel(T, 2.0 * M_PI / (2.0 * n), 4 * DBL_EPSILON); /* as above */
}

Test(libration_period, known_elliptic_integrals) {
  static const struct {
    double deg, K;
  } known[] = {{30.0, 1.685750354812596}, {45.0, 1.854074677301372}, {60.0, 2.156515647499643}};
  double n = 1.1e-3;
  for (size_t i = 0; i < sizeof known / sizeof known[0]; i++) {
    double T_in, T_out;
    assert_status(tb_libration_period(n, known[i].deg * M_PI / 180.0, TB_PLANE_IN, &T_in), TB_ANALYTIC_OK);
    assert_status(tb_libration_period(n, known[i].deg * M_PI / 180.0, TB_PLANE_OUT, &T_out), TB_ANALYTIC_OK);
    /* reference K printed to 16 digits; GSL's K and sin(theta0) each add ~1 ulp */
    assert_rel(T_in * sqrt(3.0) * n / 4.0, known[i].K, 1e-14);
    assert_rel(T_out * 2.0 * n / 4.0, known[i].K, 1e-14); /* as above */
  }
}

Test(libration_period, small_amplitude_series) {
  /* K(k) = (pi/2) sum c_j k^(2j), c_j = ((2j-1)!!/(2j)!!)^2, all positive and
   * decreasing: T/T0 - (1 + k^2/4 + 9 k^4/64) lies in [c3 k^6, c3 k^6/(1 - k^2)]. */
  const double c3 = 25.0 / 256.0, n = 1.1e-3, T0 = 2.0 * M_PI / (sqrt(3.0) * n);
  const double amplitudes[] = {0.1, 0.2, 0.4, 0.8};
  for (size_t i = 0; i < sizeof amplitudes / sizeof amplitudes[0]; i++) {
    double k = sin(amplitudes[i]), k2 = k * k, T;
    assert_status(tb_libration_period(n, amplitudes[i], TB_PLANE_IN, &T), TB_ANALYTIC_OK);
    double tail = T / T0 - (1.0 + k2 / 4.0 + 9.0 * k2 * k2 / 64.0);
    double lower = c3 * k2 * k2 * k2, upper = lower / (1.0 - k2);
    /* 1e-15: rounding of T/T0 and of the series, far below c3 k^6 >= 1e-7 */
    cr_assert(tail >= lower - 1e-15 && tail <= upper + 1e-15,
              "theta0 = %g: tail %.6e not in [%.6e, %.6e]", amplitudes[i], tail, lower, upper);
  }
}

Test(libration_period, near_the_separatrix) {
  /* K(k) = ln(4/k') + (k'^2/4)(ln(4/k') - 1) + O(k'^4 ln k'), k' = cos(theta0):
   * the O(k'^4) remainder is far below the tolerances below. */
  double n = 1.1e-3, T0 = 2.0 * M_PI / (sqrt(3.0) * n);
  const double gaps[] = {1e-6, 1e-4, 1e-3};
  for (size_t i = 0; i < sizeof gaps / sizeof gaps[0]; i++) {
    double T, kc = cos(M_PI / 2.0 - gaps[i]), L = log(4.0 / kc);
    assert_status(tb_libration_period(n, M_PI / 2.0 - gaps[i], TB_PLANE_IN, &T), TB_ANALYTIC_OK);
    /* remainder (9/64) k'^4 ln(4/k') / K <= 2e-13 at k' = 1e-3, plus roundings */
    assert_rel(T / T0 * (M_PI / 2.0), L + kc * kc / 4.0 * (L - 1.0), 1e-12);
  }
}

Test(libration_period, continuous_where_the_evaluation_switches) {
  /* The library evaluates K differently on either side of cos(theta0) = 1e-2. */
  double n = 1.1e-3, edge = acos(1e-2), below, above;
  assert_status(tb_libration_period(n, edge - 1e-13, TB_PLANE_IN, &below), TB_ANALYTIC_OK);
  assert_status(tb_libration_period(n, edge + 1e-13, TB_PLANE_IN, &above), TB_ANALYTIC_OK);
  /* dK/dtheta0 ~ 1/k' = 100 over 2e-13, relative to K ~ 5.3, plus the
   * cancellation in 1 - k^2 (~eps/k'^2 ~ 2e-12 of k'^2, ~2e-13 of K) */
  assert_rel(above, below, 1e-11);
  cr_assert(above > below, "the period grows with the amplitude");
}

Test(libration_period, rejects_invalid_arguments) {
  double T = 0.0;
  assert_status(tb_libration_period(1e-3, M_PI / 2.0, TB_PLANE_IN, &T), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_libration_period(1e-3, -0.1, TB_PLANE_IN, &T), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_libration_period(1e-3, NAN, TB_PLANE_IN, &T), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_libration_period(0.0, 0.1, TB_PLANE_IN, &T), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_libration_period(NAN, 0.1, TB_PLANE_OUT, &T), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_libration_period(1e-3, 0.1, TB_PLANE_IN, NULL), TB_ANALYTIC_EDOMAIN);
  cr_assert_eq(T, 0.0, "output untouched on error");
}

Test(libration_coupling, starts_at_rest) {
  double n = 1.1e-3, phi0 = 0.1, h = 1e-3 / n;
  cr_assert_eq(tb_libration_coupling_theta(n, phi0, 0.0), 0.0, "theta(0) = 0 exactly");
  double rate =
      (tb_libration_coupling_theta(n, phi0, h) - tb_libration_coupling_theta(n, phi0, -h)) /
      (2.0 * h);
  /* central difference: O(h^2) = 64e-6/6 of the theta' scale 2 phi0^2 n, plus rounding */
  assert_abs(rate / (2.0 * phi0 * phi0 * n), 0.0, 1e-5);
}

Test(libration_coupling, satisfies_the_driven_equation) {
  /* theta'' + 3 n^2 theta = -2 n^2 phi0^2 sin(4 n t), the second-order in-plane
   * equation driven by phi = phi0 cos(2 n t). */
  double n = 1.1e-3, phi0 = 0.2, h = 1e-4 / n;
  for (int i = 0; i < 20; i++) {
    double t = 0.37 * i / n;
    double th = tb_libration_coupling_theta(n, phi0, t);
    double thpp = (tb_libration_coupling_theta(n, phi0, t + h) - 2.0 * th +
                   tb_libration_coupling_theta(n, phi0, t - h)) /
                  (h * h);
    double residual = thpp + 3.0 * n * n * th + 2.0 * n * n * phi0 * phi0 * sin(4.0 * n * t);
    /* second difference: truncation (nh)^2 256/12 ~ 2e-7, rounding eps/(nh)^2 ~ 2e-8,
     * relative to the forcing 2 n^2 phi0^2 */
    assert_abs(residual / (2.0 * n * n * phi0 * phi0), 0.0, 1e-6);
  }
}

Test(libration_eccentric, satisfies_the_pitch_equation) {
  /* (1 + e cos nu) theta'' - 2 e sin nu (theta' + 1) + 3 sin theta cos theta = 0.
   * Exactly for theta = e sin nu the residual is -1.5 e^2 sin 2nu - 2 e^3 sin^3 nu
   * + O(e^5); the linearised equation theta'' + 3 theta = 2 e sin nu holds exactly. */
  const double h = 1e-3, es[] = {1e-2, 1e-3};
  for (size_t k = 0; k < 2; k++) {
    double e = es[k];
    for (int i = 0; i < 16; i++) {
      double nu = 0.4 * i;
      double th = tb_libration_eccentric_pitch(e, nu);
      double thp =
          (tb_libration_eccentric_pitch(e, nu + h) - tb_libration_eccentric_pitch(e, nu - h)) /
          (2.0 * h);
      double thpp = (tb_libration_eccentric_pitch(e, nu + h) - 2.0 * th +
                     tb_libration_eccentric_pitch(e, nu - h)) /
                    (h * h);
      double linear = thpp + 3.0 * th - 2.0 * e * sin(nu);
      /* second difference: truncation h^2/12 e, rounding 4 eps e / h^2 */
      assert_abs(linear / e, 0.0, 1e-7);
      double full =
          (1.0 + e * cos(nu)) * thpp - 2.0 * e * sin(nu) * (thp + 1.0) + 3.0 * sin(th) * cos(th);
      /* O(e^2) with the stated coefficient: the e^3 term is at most 2 e, the
       * finite differences add 1e-7 / e */
      assert_abs(full / (e * e), -1.5 * sin(2.0 * nu), 2.0 * e + 1e-7 / e);
    }
  }
}

Test(j2_libration, zero_j2_is_spherical) {
  double R = test_radius(), n, win, wout, n0 = tb_orbit_rate(TB_EARTH_MU, R);
  assert_status(tb_j2_libration(TB_EARTH_MU, R, 0.0, TB_EARTH_RADIUS, &n, &win, &wout),
                TB_ANALYTIC_OK);
  assert_rel(n, n0, 2 * DBL_EPSILON);               /* same formula, times 1 */
  assert_rel(win, sqrt(3.0) * n0, 4 * DBL_EPSILON); /* sqrt(3/1) vs sqrt(3): a few roundings */
  assert_rel(wout, 2.0 * n0, 4 * DBL_EPSILON);      /* as above */
}

Test(j2_libration, first_order_expansions) {
  double R = test_radius(), n, win, wout;
  double eps = TB_EARTH_J2 * (TB_EARTH_RADIUS / R) * (TB_EARTH_RADIUS / R);
  assert_status(tb_j2_libration(TB_EARTH_MU, R, TB_EARTH_J2, TB_EARTH_RADIUS, &n, &win, &wout),
                TB_ANALYTIC_OK);
  /* n^2 = mu/R^3 (1 + 1.5 eps): a few roundings */
  assert_rel(n * n * R * R * R / TB_EARTH_MU, 1.0 + 1.5 * eps, 8 * DBL_EPSILON);
  /* (w_in/n)^2 = 3 + 3 eps - 4.5 eps^2/(1 + 1.5 eps): the second-order term is
   * checked to 1e-6 of itself (squares of rounded ratios ~ 1e-16 / eps^2 ~ 1e-10) */
  double in2 = (win / n) * (win / n), out2 = (wout / n) * (wout / n);
  assert_rel((in2 - 3.0 - 3.0 * eps) / (eps * eps), -4.5 / (1.0 + 1.5 * eps), 1e-6);
  /* (w_out/n)^2 = 4 + 6 eps - 9 eps^2/(1 + 1.5 eps), same tolerance reasoning */
  assert_rel((out2 - 4.0 - 6.0 * eps) / (eps * eps), -9.0 / (1.0 + 1.5 * eps), 1e-6);
  /* first order alone is good to O(eps^2) ~ 1e-6 */
  assert_abs(in2, 3.0 + 3.0 * eps, 5.0 * eps * eps);
  assert_abs(out2, 4.0 + 6.0 * eps, 10.0 * eps * eps);
  cr_assert(eps > 9e-4 && eps < 1e-3, "eps = %g is J2's size at 300 km", eps);
}

Test(j2_libration, optional_outputs_and_invalid_arguments) {
  double R = test_radius(), win;
  assert_status(tb_j2_libration(TB_EARTH_MU, R, TB_EARTH_J2, TB_EARTH_RADIUS, NULL, &win, NULL),
                TB_ANALYTIC_OK);
  cr_assert(win > sqrt(3.0) * tb_orbit_rate(TB_EARTH_MU, R), "J2 raises omega_in: %g", win);
  assert_status(tb_j2_libration(-1.0, R, TB_EARTH_J2, TB_EARTH_RADIUS, NULL, NULL, NULL),
                TB_ANALYTIC_EDOMAIN);
  assert_status(tb_j2_libration(TB_EARTH_MU, NAN, TB_EARTH_J2, TB_EARTH_RADIUS, NULL, NULL, NULL),
                TB_ANALYTIC_EDOMAIN);
  assert_status(tb_j2_libration(TB_EARTH_MU, R, NAN, TB_EARTH_RADIUS, NULL, NULL, NULL),
                TB_ANALYTIC_EDOMAIN);
  assert_status(tb_j2_libration(TB_EARTH_MU, R, TB_EARTH_J2, -1.0, NULL, NULL, NULL),
                TB_ANALYTIC_EDOMAIN);
  /* J2 so negative that 1 + 1.5 eps < 0: no circular orbit (and R = Re: on the surface) */
  assert_status(tb_j2_libration(TB_EARTH_MU, R, -10.0, R, NULL, NULL, NULL), TB_ANALYTIC_EDOMAIN);
  /* An orbit inside the planet. */
  assert_status(tb_j2_libration(TB_EARTH_MU, 0.9 * TB_EARTH_RADIUS, TB_EARTH_J2, TB_EARTH_RADIUS, NULL, NULL, NULL),
                TB_ANALYTIC_EDOMAIN);
}

/* The expansion is first order in eps = J2 (Re/R)^2: refused beyond
 * TB_J2_EPS_MAX (0.02), where the dropped eps^2 terms exceed 4e-4. The
 * edge is sharp: eps just inside is accepted, just outside refused, and a
 * J2 of 1e10 (a typo, or an exponent lost) never yields a number. */
Test(j2_libration, refuses_eps_beyond_first_order) {
  const double R = test_radius(), q = (TB_EARTH_RADIUS / R) * (TB_EARTH_RADIUS / R);
  double win;
  assert_status(tb_j2_libration(TB_EARTH_MU, R, 0.999 * TB_J2_EPS_MAX / q, TB_EARTH_RADIUS, NULL, &win, NULL),
                TB_ANALYTIC_OK);
  assert_status(tb_j2_libration(TB_EARTH_MU, R, -0.999 * TB_J2_EPS_MAX / q, TB_EARTH_RADIUS, NULL, &win, NULL),
                TB_ANALYTIC_OK);
  assert_status(tb_j2_libration(TB_EARTH_MU, R, 1.001 * TB_J2_EPS_MAX / q, TB_EARTH_RADIUS, NULL, &win, NULL),
                TB_ANALYTIC_EDOMAIN);
  assert_status(tb_j2_libration(TB_EARTH_MU, R, 1e10, TB_EARTH_RADIUS, NULL, &win, NULL), TB_ANALYTIC_EDOMAIN);
  tb_dumbbell d = {TB_EARTH_MU, R, 1e10, TB_EARTH_RADIUS, 1000, 1000, 6.69e6, 1000};
  tb_dumbbell_modes m;
  assert_status(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_EDOMAIN);
  d.J2 = TB_EARTH_J2;
  assert_status(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_OK);
}

Test(status, messages) {
  const char *ok = tb_analytic_strerror(TB_ANALYTIC_OK);
  const char *dom = tb_analytic_strerror(TB_ANALYTIC_EDOMAIN);
  const char *conv = tb_analytic_strerror(TB_ANALYTIC_ENOCONVERGE);
  const char *unknown = tb_analytic_strerror(-99);
  cr_assert(ok && dom && conv && unknown, "every status has a message");
  cr_assert(strcmp(ok, dom) && strcmp(dom, conv) && strcmp(conv, unknown) && strcmp(ok, unknown),
            "messages are distinct");
}
