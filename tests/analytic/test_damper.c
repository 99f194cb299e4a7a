/* The longitudinal damper's tuning rule: its closed form against GSL's
 * minimiser on the exact roots, and the dumbbell in orbit with it. */
#include "tb_analytic.h"
#include "tb_test_close.h"

#include <float.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include <gsl/gsl_poly.h>

typedef struct {
  double k, kd, m;
} element;

static double zeta_of(double c, void *p)
{
  const element *e = p;
  double decay, omega;
  if (tb_damper_mode(e->k, e->kd, c, e->m, &decay, &omega)) return NAN;
  return decay / hypot(decay, omega);
}

static double minus_zeta(double c, void *p) { return -zeta_of(c, p); }

/* The elevator's s2 (EA/1000 m = 54.98 N/m, 5000 kg on the 2.4e5 kg
 * station) and other spring ratios kappa = kd/k. */
Test(damper, closed_form_optimum_is_the_minimisers)
{
  const double ratios[] = {1.0, 0.25, 4.0};
  for (int i = 0; i < 3; i++) {
    element e = {54.977871437821379, ratios[i] * 54.977871437821379, 5000.0 * 2.4e5 / 2.45e5};
    tb_damper_tuned t;
    assert_status(tb_damper_tuning(e.k, e.kd, e.m, &t), TB_ANALYTIC_OK);
    gsl_function f = {minus_zeta, &e};
    gsl_min_fminimizer *s = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
    cr_assert_not_null(s);
    /* bracket, independent of the rule: the best of 41 dashpots from 0.01
     * to 100 times kd/omega0 (factors of 10^0.1) and its neighbours */
    const double unit = e.kd / t.omega0;
    int best = 1;
    for (int j = 1; j < 40; j++)
      if (zeta_of(unit * pow(10.0, -2.0 + 0.1 * j), &e) > zeta_of(unit * pow(10.0, -2.0 + 0.1 * best), &e)) best = j;
    cr_assert_eq(gsl_min_fminimizer_set(s, &f, unit * pow(10.0, -2.0 + 0.1 * best), unit * pow(10.0, -2.1 + 0.1 * best),
                                        unit * pow(10.0, -1.9 + 0.1 * best)),
                 GSL_SUCCESS);
    int status = GSL_CONTINUE;
    for (int it = 0; it < 200 && status == GSL_CONTINUE; it++) {
      cr_assert_eq(gsl_min_fminimizer_iterate(s), GSL_SUCCESS);
      status = gsl_min_test_interval(gsl_min_fminimizer_x_lower(s), gsl_min_fminimizer_x_upper(s), 0.0, 1e-7);
    }
    cr_assert_eq(status, GSL_SUCCESS, "minimiser did not converge");
    const double c = gsl_min_fminimizer_x_minimum(s), z = -gsl_min_fminimizer_f_minimum(s);
    gsl_min_fminimizer_free(s);
    /* zeta is flat at its maximum (quadratic in dc): roots good to ~1e-15
     * place c to ~sqrt(1e-15) = 3e-8 relative (Brent's interval stalls
     * there: it is asked for 1e-7); 1e-6 keeps a margin */
    assert_rel(c, t.dashpot, 1e-6);
    /* the maximum itself: to the roots' rounding */
    assert_rel(z, t.zeta, 1e-12);
    assert_rel(zeta_of(t.dashpot, &e), t.zeta, 1e-12);
    /* either side is less: half and twice the optimum (the negative control
     * of the rule: a wrong dashpot damps less) */
    cr_assert_lt(zeta_of(0.5 * t.dashpot, &e), t.zeta - 1e-3);
    cr_assert_lt(zeta_of(2.0 * t.dashpot, &e), t.zeta - 1e-3);
    cr_log_info("kappa %g: c = %.10g N s/m (closed form %.10g), zeta %.10f", ratios[i], c, t.dashpot, z);
  }
}

Test(damper, equal_springs_give_the_documented_numbers)
{
  /* kd = k: zeta = (sqrt 2 - 1)/2, c = 2^(-3/4) kd/omega0, |root| = 2^(1/4) omega0 */
  tb_damper_tuned t;
  assert_status(tb_damper_tuning(50.0, 50.0, 2000.0, &t), TB_ANALYTIC_OK);
  assert_rel(t.omega0, sqrt(50.0 / 2000.0), 4 * DBL_EPSILON);
  assert_rel(t.zeta, (sqrt(2.0) - 1.0) / 2.0, 8 * DBL_EPSILON);
  assert_rel(t.dashpot, pow(2.0, -0.75) * 50.0 / t.omega0, 8 * DBL_EPSILON);
  assert_rel(t.omega, pow(2.0, 0.25) * t.omega0, 8 * DBL_EPSILON);
  /* the roots at the optimum all have modulus w omega0: the pair's */
  double decay, omega;
  assert_status(tb_damper_mode(50.0, 50.0, t.dashpot, 2000.0, &decay, &omega), TB_ANALYTIC_OK);
  assert_rel(hypot(decay, omega), t.omega, 1e-12);
  assert_rel(decay, t.decay, 1e-12);
  assert_status(tb_damper_tuning(0.0, 50.0, 2000.0, &t), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_damper_mode(50.0, 50.0, -1.0, 2000.0, &decay, &omega), TB_ANALYTIC_EDOMAIN);
}

/* 2 x 5000 kg on 10 km, k = 25 N/m: K = k/(m_r n^2) = 7.5e3 at 300 km. */
static tb_dumbbell dumbbell(void)
{
  return (tb_dumbbell){.mu = TB_EARTH_MU, .radius = TB_EARTH_RADIUS + 300e3, .Re = TB_EARTH_RADIUS,
                       .m1 = 5000.0, .m2 = 5000.0, .EA = 2.5e5, .length = 1.0e4};
}

Test(damper, dumbbell_in_orbit_tends_to_the_element)
{
  const tb_dumbbell d = dumbbell();
  const double k = d.EA / d.length, mr = 2500.0;
  tb_damper_tuned t;
  assert_status(tb_damper_tuning(k, k, mr, &t), TB_ANALYTIC_OK);
  tb_dumbbell_damped_modes m;
  assert_status(tb_dumbbell_maxwell(&d, k, t.dashpot, &m), TB_ANALYTIC_OK);
  double decay, omega;
  assert_status(tb_damper_mode(k, k, t.dashpot, mr, &decay, &omega), TB_ANALYTIC_OK);
  /* the orbit adds O(n^2/omega0^2) = 1/K = 1.3e-4 (tidal and Coriolis
   * terms): within 1e-3, and not equal (the orbit is in it) */
  assert_rel(m.decay_longitudinal, decay, 1e-3);
  assert_rel(m.omega_longitudinal, omega, 1e-3);
  cr_assert_gt(fabs(m.omega_longitudinal / omega - 1), 1e-6);
  /* the libration is hardly damped: the dashpot sees its slow strain */
  cr_assert(m.decay_libration >= 0 && m.decay_libration < 1e-3 * m.omega_libration, "libration decay %g",
            m.decay_libration);
  /* limits: a locked dashpot is a parallel spring (EA + kd l0), a free one
   * no damper at all; at 1e6 and 1e-6 times the optimum the damping ratio
   * is ~1e-6, which moves the frequencies at its square (1e-12; the roots'
   * rounding with coefficients 1e6 apart is larger: 1e-9) */
  tb_dumbbell stiff = d;
  stiff.EA = d.EA + k * d.length;
  tb_dumbbell_modes s0, s1;
  assert_status(tb_dumbbell_solve(&d, &s0), TB_ANALYTIC_OK);
  assert_status(tb_dumbbell_solve(&stiff, &s1), TB_ANALYTIC_OK);
  assert_status(tb_dumbbell_maxwell(&d, k, 1e6 * t.dashpot, &m), TB_ANALYTIC_OK);
  assert_rel(m.omega_longitudinal, s1.omega_longitudinal, 1e-9);
  assert_status(tb_dumbbell_maxwell(&d, k, 1e-6 * t.dashpot, &m), TB_ANALYTIC_OK);
  assert_rel(m.omega_longitudinal, s0.omega_longitudinal, 1e-9);
  assert_rel(m.omega_libration, s0.omega_libration, 1e-9);
}

/* ---- the damper in series: a unit (spring kd beside a dashpot c) in line
 * with the segment's stiffness k ---- */

/* The series element's damping ratio from its cubic, written here from the
 * physics (m x'' = -T, T = k (x - z), c z' + kd z = T), not from the
 * library: m c s^3 + m (k + kd) s^2 + k c s + k kd = 0, the oscillating
 * pair's -Re s/|s|. */
static double series_zeta(double c, void *p)
{
  const element *e = p;
  const double a[4] = {e->k * e->kd, e->k * c, e->m * (e->k + e->kd), e->m * c};
  double z[6];
  gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc(4);
  cr_assert_not_null(w);
  cr_assert_eq(gsl_poly_complex_solve(a, 4, w, z), GSL_SUCCESS);
  gsl_poly_complex_workspace_free(w);
  int best = 0;
  for (int i = 1; i < 3; i++)
    if (fabs(z[2 * i + 1]) > fabs(z[2 * best + 1])) best = i;
  if (!(fabs(z[2 * best + 1]) > 0)) return 0; /* overdamped */
  return -z[2 * best] / hypot(z[2 * best], z[2 * best + 1]);
}

static double minus_series_zeta(double c, void *p) { return -series_zeta(c, p); }

/* The closed form's optimum (tb_damper_series_tuning) against GSL's Brent
 * minimiser on the cubic's roots, bracketed as the parallel rule's, for
 * kappa = kd/k = 1, 1/4 and 4 on the elevator's s2. */
Test(damper, series_closed_form_optimum_is_the_minimisers)
{
  const double ratios[] = {1.0, 0.25, 4.0};
  for (int i = 0; i < 3; i++) {
    element e = {54.977871437821379, ratios[i] * 54.977871437821379, 5000.0 * 2.4e5 / 2.45e5};
    tb_damper_tuned t;
    assert_status(tb_damper_series_tuning(e.k, e.kd, e.m, &t), TB_ANALYTIC_OK);
    const double unit = e.kd / t.omega0;
    int best = 1;
    for (int j = 1; j < 40; j++)
      if (series_zeta(unit * pow(10.0, -2.0 + 0.1 * j), &e) > series_zeta(unit * pow(10.0, -2.0 + 0.1 * best), &e))
        best = j;
    gsl_function f = {minus_series_zeta, &e};
    gsl_min_fminimizer *s = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
    cr_assert_not_null(s);
    cr_assert_eq(gsl_min_fminimizer_set(s, &f, unit * pow(10.0, -2.0 + 0.1 * best), unit * pow(10.0, -2.1 + 0.1 * best),
                                        unit * pow(10.0, -1.9 + 0.1 * best)),
                 GSL_SUCCESS);
    int status = GSL_CONTINUE;
    for (int it = 0; it < 200 && status == GSL_CONTINUE; it++) {
      cr_assert_eq(gsl_min_fminimizer_iterate(s), GSL_SUCCESS);
      status = gsl_min_test_interval(gsl_min_fminimizer_x_lower(s), gsl_min_fminimizer_x_upper(s), 0.0, 1e-7);
    }
    cr_assert_eq(status, GSL_SUCCESS, "minimiser did not converge");
    const double c = gsl_min_fminimizer_x_minimum(s), z = -gsl_min_fminimizer_f_minimum(s);
    gsl_min_fminimizer_free(s);
    cr_log_info("series, kappa %g: c = %.10g N s/m = %.10f kd/omega0 (closed form %.10g), zeta %.12f (closed form %.12f)",
                ratios[i], c, c / unit, t.dashpot, z, t.zeta);
    /* as the parallel rule's: zeta is flat at its maximum, c to 1e-6, the
     * maximum to the roots' rounding */
    assert_rel(c, t.dashpot, 1e-6);
    assert_rel(z, t.zeta, 1e-12);
    assert_rel(series_zeta(t.dashpot, &e), t.zeta, 1e-12);
    /* the library's roots are the cubic's */
    double decay, omega;
    assert_status(tb_damper_series_mode(e.k, e.kd, t.dashpot, e.m, &decay, &omega), TB_ANALYTIC_OK);
    assert_rel(decay / hypot(decay, omega), t.zeta, 1e-12);
    assert_rel(hypot(decay, omega), t.omega, 1e-12);
    /* negative control: half and twice the optimum damp less */
    cr_assert_lt(series_zeta(0.5 * t.dashpot, &e), t.zeta - 1e-3);
    cr_assert_lt(series_zeta(2.0 * t.dashpot, &e), t.zeta - 1e-3);
    /* the parallel rule's dashpot (the other arrangement's) is not this one's optimum */
    tb_damper_tuned par;
    assert_status(tb_damper_tuning(e.k, e.kd, e.m, &par), TB_ANALYTIC_OK);
    cr_assert_lt(series_zeta(par.dashpot, &e), t.zeta - 1e-3);
  }
}

Test(damper, series_equal_springs_give_the_documented_numbers)
{
  /* kd = k: w = 2^(-1/4), c = 2^(3/4) kd/omega0, zeta = (sqrt 2 - 1)/2 */
  tb_damper_tuned t;
  assert_status(tb_damper_series_tuning(50.0, 50.0, 2000.0, &t), TB_ANALYTIC_OK);
  assert_rel(t.zeta, (sqrt(2.0) - 1.0) / 2.0, 8 * DBL_EPSILON);
  assert_rel(t.dashpot, pow(2.0, 0.75) * 50.0 / t.omega0, 8 * DBL_EPSILON);
  assert_rel(t.omega, pow(2.0, -0.25) * t.omega0, 8 * DBL_EPSILON);
  double decay, omega;
  assert_status(tb_damper_series_mode(50.0, 50.0, t.dashpot, 2000.0, &decay, &omega), TB_ANALYTIC_OK);
  assert_rel(decay, t.decay, 1e-12);
  assert_status(tb_damper_series_tuning(50.0, 0.0, 2000.0, &t), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_damper_series_mode(50.0, 50.0, 0.0, 2000.0, &decay, &omega), TB_ANALYTIC_EDOMAIN);
}

/* The dumbbell in orbit with the unit: its longitudinal pair tends to the
 * element's (the orbit's 1/K), a locked unit (c large) is the plain
 * dumbbell, a free one (c small) the dumbbell whose tether has the spring
 * kd in series: EA' = 1/(1/EA + 1/(kd l0)). */
Test(damper, series_dumbbell_in_orbit_tends_to_the_element)
{
  const tb_dumbbell d = dumbbell();
  const double k = d.EA / d.length, mr = 2500.0;
  tb_damper_tuned t;
  assert_status(tb_damper_series_tuning(k, k, mr, &t), TB_ANALYTIC_OK);
  tb_dumbbell_damped_modes m;
  assert_status(tb_dumbbell_series_damper(&d, k, t.dashpot, &m), TB_ANALYTIC_OK);
  double decay, omega;
  assert_status(tb_damper_series_mode(k, k, t.dashpot, mr, &decay, &omega), TB_ANALYTIC_OK);
  assert_rel(m.decay_longitudinal, decay, 1e-3);
  assert_rel(m.omega_longitudinal, omega, 1e-3);
  cr_assert_gt(fabs(m.omega_longitudinal / omega - 1), 1e-6);
  tb_dumbbell soft = d;
  soft.EA = 1.0 / (1.0 / d.EA + 1.0 / (k * d.length));
  tb_dumbbell_modes s0, s1;
  assert_status(tb_dumbbell_solve(&d, &s0), TB_ANALYTIC_OK);
  assert_status(tb_dumbbell_solve(&soft, &s1), TB_ANALYTIC_OK);
  /* 1e6 and 1e-6 times the optimum: damping ratio ~1e-6, the frequencies
   * moved at its square; the roots' rounding with coefficients 1e6 apart: 1e-9 */
  assert_status(tb_dumbbell_series_damper(&d, k, 1e6 * t.dashpot, &m), TB_ANALYTIC_OK);
  assert_rel(m.omega_longitudinal, s0.omega_longitudinal, 1e-9);
  assert_rel(m.omega_libration, s0.omega_libration, 1e-9);
  assert_status(tb_dumbbell_series_damper(&d, k, 1e-6 * t.dashpot, &m), TB_ANALYTIC_OK);
  assert_rel(m.omega_longitudinal, s1.omega_longitudinal, 1e-9);
  /* negative control: the locked and free limits are told apart (sqrt 2) */
  cr_assert_gt(fabs(s0.omega_longitudinal / s1.omega_longitudinal - 1), 0.1);
}
