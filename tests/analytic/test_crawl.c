/* Elevator crawl control laws: RE against the report's durations and the
 * corrected start acceleration, the peaks against 40-digit values (mpmath,
 * the formulas of docs/analytic/elevator-control-laws.md) and against GSL's
 * minimiser, the derivatives against central differences, and the
 * properties the MHT and MIMCL reconstructions are built to have. */
#include "tb_analytic.h"
#include "tb_test_close.h"

#include <float.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include <string.h>

static tb_crawl_law re_law(double alpha_inv, double delay) {
  return (tb_crawl_law){TB_CRAWL_RE, 10.0, alpha_inv, 4.0, delay, 0.0, 1e-3};
}

static tb_crawl_law ramp_law(tb_crawl_kind kind, double distance) {
  return (tb_crawl_law){kind, distance, 400.0, 4.0, 0.0, 0.2, 1e-3};
}

static tb_crawl_summary summary_of(const tb_crawl_law *law) {
  tb_crawl_summary s;
  assert_status(tb_crawl_summarize(law, &s), TB_ANALYTIC_OK);
  return s;
}

static double dl_at(const tb_crawl_law *law, double t) {
  double d;
  assert_status(tb_crawl_eval(law, t, &d, NULL, NULL), TB_ANALYTIC_OK);
  return d;
}

/* The report's three RE runs: 10 m, gamma 4, tau 1e-3. */
static const struct {
  double alpha_inv, delay;
  double t_c;           /* 40 digits (mpmath), rounded to 17 */
  double t_c_printed;   /* this task's figures, 0.1 s */
  double t_c_report;    /* the report's, 3 significant digits */
  double t_F_report;    /* t_c + the 1000 s settling lag, as the report printed it */
  double peak_speed, peak_acc, peak_dec, start_acc; /* mpmath */
} re_runs[] = {
  {100, 500, 1329.3424366495135018, 1329.3, 1330, 2330, 0.032767999999999998517, 2.0913128749452025625e-4,
   1.3755721342044617615e-4, 3.1622742501837025607e-11},
  {200, 500, 2158.6848732990270037, 2158.7, 2160, 3160, 0.016383999999999999259, 5.2282821873630064063e-5,
   3.4389303355111544038e-5, 1.1080055431072078604e-7},
  {400, 1000, 4317.3697465980540073, 4317.4, 4320, 5320, 0.0081919999999999996293, 1.3070705468407516016e-5,
   8.5973258387778860094e-6, 2.7700138577680196511e-8},
};
#define NRUNS (sizeof re_runs / sizeof re_runs[0])

Test(crawl_re, durations_of_the_report) {
  for (size_t i = 0; i < NRUNS; i++) {
    const tb_crawl_law law = re_law(re_runs[i].alpha_inv, re_runs[i].delay);
    const tb_crawl_summary s = summary_of(&law);
    /* log1p, expm1, log and the product each round once (<= 1 ulp), the
     * log's argument carries two of them: 8 ulp of t_c is a safe bound */
    assert_rel(s.duration, re_runs[i].t_c, 8 * DBL_EPSILON);
    /* the printed figures are t_c to 0.1 s */
    assert_abs(s.duration, re_runs[i].t_c_printed, 0.05);
    /* the report's t_c and t_F = t_c + 1000 s, to its 3 significant digits */
    assert_abs(s.duration, re_runs[i].t_c_report, 5.0);
    assert_abs(s.duration + 1000.0, re_runs[i].t_F_report, 5.0);
    /* and t_F to the second: 2329, 3159, 5317 s */
    const double t_F[] = {2329, 3159, 5317};
    assert_abs(s.duration + 1000.0, t_F[i], 0.5);
    /* the definition: dl(t_c) = (1 - tau) D; pow and the logistic at t_c round
     * a few times, and t_c's 8 ulp move dl by v t_c 8 eps < 1e-14 D */
    assert_rel(dl_at(&law, s.duration), (1.0 - 1e-3) * 10.0, 64 * DBL_EPSILON);
    cr_assert(isinf(s.end), "RE never reaches D exactly");
  }
}

/* The report's eq. (5) as printed, t_c = Dt - (1/alpha) ln[1 - (1 - tau)^(-1/gamma)],
 * takes the log of a negative number: it has no value at all. */
Test(crawl_re, printed_duration_formula_fails) {
  const double printed = 500.0 - 100.0 * log(1.0 - pow(1.0 - 1e-3, -1.0 / 4.0));
  cr_assert(isnan(printed), "eq. (5) as printed gives %g", printed);
}

Test(crawl_re, start_acceleration_without_delay) {
  const double alpha_inv = 400.0, alpha = 1.0 / alpha_inv, g = 4.0, D = 10.0;
  const tb_crawl_law law = re_law(alpha_inv, 0.0);
  const tb_crawl_summary s = summary_of(&law);
  /* D alpha^2 gamma (gamma - 1) 2^-(gamma + 2) = 10 / 400^2 * 12 / 64 = 1.171875e-5;
   * the law evaluates s = c = 1/2 exactly, then ~6 roundings */
  const double corrected = D * alpha * alpha * g * (g - 1.0) * pow(2.0, -(g + 2.0));
  assert_rel(corrected, 1.171875e-5, 4 * DBL_EPSILON); /* 1/400^2 rounds once, then exact scalings */
  assert_rel(s.start_acceleration, corrected, 8 * DBL_EPSILON);
  /* negative control: eq. (4) as printed, D (gamma - 1) (2 alpha^2 gamma)^-(gamma + 2),
   * is 1.9e27 m/s^2 here: 32 orders of magnitude off, far outside 8 eps */
  const double printed = D * (g - 1.0) * pow(2.0 * alpha * alpha * g, -(g + 2.0));
  assert_ge("printed eq. (4) / corrected", printed / corrected, 1e30);
  /* with gamma = 1 (the plain logistic) the start of a symmetric law has no acceleration */
  tb_crawl_law logistic = law;
  logistic.gamma = 1.0;
  const tb_crawl_summary s1 = summary_of(&logistic);
  assert_abs(s1.start_acceleration, 0.0, 1e-20); /* gamma c - s = 1/2 - 1/2 = 0 exactly */
}

Test(crawl_re, peaks_of_the_report_runs) {
  for (size_t i = 0; i < NRUNS; i++) {
    const tb_crawl_law law = re_law(re_runs[i].alpha_inv, re_runs[i].delay);
    const tb_crawl_summary s = summary_of(&law);
    /* closed form D alpha (gamma/(gamma + 1))^(gamma + 1): 10/alpha_inv * 0.8^5 */
    assert_rel(s.peak_speed, 10.0 / re_runs[i].alpha_inv * 0.32768, 8 * DBL_EPSILON);
    /* at a stationary point an error in its time is second order: what is
     * left is the evaluation, pow and ~8 products and quotients; near the
     * deceleration peak 1 - s ~ 0.08 comes from a logistic of u: 16 ulp */
    assert_rel(s.peak_speed, re_runs[i].peak_speed, 16 * DBL_EPSILON);
    assert_rel(s.peak_acceleration, re_runs[i].peak_acc, 16 * DBL_EPSILON);
    assert_rel(s.peak_deceleration, re_runs[i].peak_dec, 16 * DBL_EPSILON);
    /* dl''(0): a logistic of -alpha Dt (exp rounds, its argument is exact) */
    assert_rel(s.start_acceleration, re_runs[i].start_acc, 16 * DBL_EPSILON);
    /* the report's observation: the peak speed is proportional to alpha */
    assert_rel(s.peak_speed * re_runs[i].alpha_inv, re_runs[0].peak_speed * 100.0, 16 * DBL_EPSILON);
    /* the delay keeps the start acceleration below 1e-2 of the peak */
    assert_le("start / peak acceleration", s.start_acceleration / s.peak_acceleration, 1e-2);
    cr_assert(s.t_peak_acceleration < s.t_peak_speed && s.t_peak_speed < s.t_peak_deceleration &&
                  s.t_peak_deceleration < s.duration,
              "run %zu: the peaks in order", i);
  }
}

/* ---- an independent search of the peaks: GSL's Brent minimiser ---- */

typedef struct {
  const tb_crawl_law *law;
  int which; /* 1: -dl', 2: -dl'', 3: +dl'' */
} peak_fn;

static double peak_objective(double t, void *p) {
  const peak_fn *f = p;
  double v, a;
  tb_crawl_eval(f->law, t, NULL, &v, &a);
  return f->which == 1 ? -v : f->which == 2 ? -a : a;
}

/* The minimum of the objective from a bracket lo < guess < hi. */
static double minimise(const tb_crawl_law *law, int which, double lo, double guess, double hi) {
  peak_fn f = {law, which};
  gsl_function F = {peak_objective, &f};
  gsl_min_fminimizer *m = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
  cr_assert_not_null(m);
  cr_assert_eq(gsl_min_fminimizer_set(m, &F, guess, lo, hi), GSL_SUCCESS);
  for (int i = 0; i < 200; i++) {
    gsl_min_fminimizer_iterate(m);
    /* 1e-9 relative in t: the value, flat there, is then good to ~1e-18 relative */
    if (gsl_min_test_interval(gsl_min_fminimizer_x_lower(m), gsl_min_fminimizer_x_upper(m), 0.0, 1e-9) == GSL_SUCCESS)
      break;
  }
  const double fmin = gsl_min_fminimizer_f_minimum(m);
  gsl_min_fminimizer_free(m);
  return fabs(fmin);
}

Test(crawl_re, peaks_agree_with_a_minimiser) {
  for (size_t i = 0; i < NRUNS; i++) {
    const tb_crawl_law law = re_law(re_runs[i].alpha_inv, re_runs[i].delay);
    const tb_crawl_summary s = summary_of(&law);
    const double a = re_runs[i].alpha_inv, d = re_runs[i].delay;
    /* brackets from the law's scale: u = alpha (t - Dt) in (-1, 2) holds the speed
     * peak (ln 4) and the acceleration one (0.32), (1.5, 4) the deceleration (2.46) */
    const double v = minimise(&law, 1, d - a, d + 1.0 * a, d + 2 * a);
    const double acc = minimise(&law, 2, d - a, d + 0.3 * a, d + 1.0 * a);
    const double dec = minimise(&law, 3, d + 1.5 * a, d + 2.5 * a, d + 4 * a);
    /* the minimiser's 1e-9 in t costs (1e-9 t)^2 |f''| / 2 ~ 1e-17 relative;
     * its values round like the closed form's: 16 ulp */
    assert_rel(v, s.peak_speed, 16 * DBL_EPSILON);
    assert_rel(acc, s.peak_acceleration, 16 * DBL_EPSILON);
    assert_rel(dec, s.peak_deceleration, 16 * DBL_EPSILON);
  }
}

/* ---- derivatives against central differences ---- */

/* Bound on |d^k/du^k s^gamma| for the logistic s(u): the derivative is
 * s^gamma P_k(s) with P_0 = 1, P_{k+1} = (1 - s)(gamma P_k + s P_k'), and on
 * 0 <= s <= 1 |s^gamma P_k| <= the sum of |coefficients| of P_k. */
static double logistic_power_bound(double gamma, int k) {
  double c[8] = {1.0}, n[8];
  for (int step = 0; step < k; step++) {
    memset(n, 0, sizeof n);
    for (int i = 0; i <= step; i++) {
      n[i] += (gamma + i) * c[i];       /* gamma P + s P' times 1 */
      n[i + 1] -= (gamma + i) * c[i];   /* times -s */
    }
    memcpy(c, n, sizeof c);
  }
  double sum = 0.0;
  for (int i = 0; i <= k; i++) sum += fabs(c[i]);
  return sum;
}

/* Largest |tanh''| (4/(3 sqrt 3), at tanh^2 = 1/3) and |tanh'''| (2, at 0). */
#define TANH2_MAX (4.0 / (3.0 * sqrt(3.0)))
#define TANH3_MAX 2.0

typedef struct {
  double h;          /* the step, s */
  double m1, m2;     /* |dl'|, |dl''| over the law */
  double m3, m4;     /* bounds on |dl'''|, |dl''''| */
  double scale;      /* |dl| over the law */
} fd_bounds;

/* Central-difference tolerance for f' from f: truncation h^2/6 max|f'''|,
 * the evaluations' rounding (16 eps |f| over 2h each side) and the rounding
 * of t +- h (eps t, times |f'|, over h). */
static double fd_tol(double h, double f_scale, double f1, double f3, double t) {
  return h * h / 6.0 * f3 + 16.0 * DBL_EPSILON * f_scale / h + 2.0 * DBL_EPSILON * fabs(t) * f1 / h;
}

/* Checks dl' and dl'' at t against central differences of dl and dl';
 * `factor` scales the analytic derivatives (1: the law; else a negative
 * control). Returns whether both agree within their tolerances. */
static bool derivatives_agree(const tb_crawl_law *law, double t, const fd_bounds *b, double factor) {
  double dp, dm, vp, vm, v, a;
  tb_crawl_eval(law, t + b->h, &dp, &vp, NULL);
  tb_crawl_eval(law, t - b->h, &dm, &vm, NULL);
  tb_crawl_eval(law, t, NULL, &v, &a);
  const double fd_v = (dp - dm) / (2.0 * b->h), fd_a = (vp - vm) / (2.0 * b->h);
  const bool ok_v = fabs(factor * v - fd_v) <= fd_tol(b->h, b->scale, b->m1, b->m3, t);
  const bool ok_a = fabs(factor * a - fd_a) <= fd_tol(b->h, b->m1, b->m2, b->m4, t);
  return ok_v && ok_a;
}

Test(crawl_derivatives, re_central_differences) {
  for (size_t i = 0; i < NRUNS; i++) {
    const tb_crawl_law law = re_law(re_runs[i].alpha_inv, re_runs[i].delay);
    const tb_crawl_summary s = summary_of(&law);
    const double alpha = 1.0 / law.alpha_inv, D = law.distance;
    /* dl^(k) = D alpha^k (d/du)^k s^gamma; h = 1e-3/alpha balances the
     * truncation (~1e-7 of the peaks) against rounding (~1e-10) */
    const fd_bounds b = {1e-3 * law.alpha_inv, s.peak_speed, fmax(s.peak_acceleration, s.peak_deceleration),
                         D * pow(alpha, 3) * logistic_power_bound(law.gamma, 3),
                         D * pow(alpha, 4) * logistic_power_bound(law.gamma, 4), D};
    for (double f = 0.05; f < 1.5; f += 0.05) {
      const double t = f * s.duration;
      cr_assert(derivatives_agree(&law, t, &b, 1.0), "run %zu, t = %g: dl' or dl'' off its difference", i, t);
    }
    /* negative control: a derivative 0.1 % off fails where the law moves */
    cr_assert(!derivatives_agree(&law, s.t_peak_speed, &b, 1.001), "run %zu: a 0.1 %% error must be seen", i);
    cr_assert(!derivatives_agree(&law, s.t_peak_acceleration, &b, 1.001), "run %zu: in dl'' too", i);
  }
}

/* The tolerances of the MHT and MIMCL ramps: dl''' = V h''/T^2 and
 * dl'''' = V h'''/T^3 with h^(k) = kappa^k tanh^(k)(kappa x)/N, largest on
 * the shorter ramp (T = 1/alpha). */
static fd_bounds ramp_bounds(const tb_crawl_law *law, const tb_crawl_summary *s) {
  const double k = law->gamma, T = law->alpha_inv, N = tanh(k) - k / (cosh(k) * cosh(k));
  const double V = s->peak_speed;
  return (fd_bounds){1e-3 * T, V, s->peak_acceleration, V * k * k * TANH2_MAX / (N * T * T),
                     V * k * k * k * TANH3_MAX / (N * T * T * T), law->distance};
}

Test(crawl_derivatives, ramp_central_differences) {
  const tb_crawl_law laws[] = {ramp_law(TB_CRAWL_MHT, 10.0), ramp_law(TB_CRAWL_MIMCL, 4000.0)};
  for (size_t i = 0; i < 2; i++) {
    const tb_crawl_summary s = summary_of(&laws[i]);
    const fd_bounds b = ramp_bounds(&laws[i], &s);
    /* inside each phase, at least 10 % of it from a join, where dl''' jumps */
    const double edges[] = {0.0, s.cruise_start, s.cruise_end, s.end};
    for (int p = 0; p < 3; p++)
      for (double f = 0.1; f < 0.95; f += 0.1) {
        const double t = edges[p] + f * (edges[p + 1] - edges[p]);
        cr_assert(derivatives_agree(&laws[i], t, &b, 1.0), "law %zu, t = %g: dl' or dl'' off its difference", i, t);
      }
    /* negative control, on the acceleration ramp */
    cr_assert(!derivatives_agree(&laws[i], 0.3 * s.cruise_start, &b, 1.001), "law %zu: a 0.1 %% error", i);
  }
}

/* ---- MHT and MIMCL: the properties of the reconstruction ---- */

/* dl non-decreasing and dl' >= 0 on a fine grid; dl' continuous (no jump
 * larger than the acceleration allows between grid points). */
static void assert_monotone(const tb_crawl_law *law, const tb_crawl_summary *s) {
  double prev = 0.0, prev_v = 0.0;
  const int n = 20000;
  for (int i = 0; i <= n; i++) {
    const double t = s->end * i / n;
    double d, v;
    tb_crawl_eval(law, t, &d, &v, NULL);
    cr_assert(d >= prev && v >= 0.0, "t = %g: dl %.17g after %.17g, dl' %g", t, d, prev, v);
    /* |dv| <= max|dl''| dt, plus rounding */
    assert_le("speed step", fabs(v - prev_v), s->peak_acceleration * s->end / n * (1 + 1e-12) + 1e-15 * s->peak_speed);
    prev = d, prev_v = v;
  }
}

Test(crawl_ramps, mht_properties) {
  const tb_crawl_law law = ramp_law(TB_CRAWL_MHT, 10.0);
  const tb_crawl_summary s = summary_of(&law);
  double d, v, a;
  assert_status(tb_crawl_eval(&law, 0.0, &d, &v, &a), TB_ANALYTIC_OK);
  cr_assert(d == 0.0 && v == 0.0, "at rest at the start");
  assert_status(tb_crawl_eval(&law, s.end, &d, &v, &a), TB_ANALYTIC_OK);
  /* the deceleration ramp at x = 0: D - 0 */
  cr_assert(d == 10.0 && v == 0.0, "dl(end) = %.17g, dl'(end) = %g", d, v);
  /* just inside the ends: ramp formulas (not the at-rest branches) tend to 0 */
  assert_status(tb_crawl_eval(&law, 1e-9, &d, &v, &a), TB_ANALYTIC_OK);
  assert_le("dl'(1e-9 s)", v, 1e-9 * s.peak_acceleration * (1 + 1e-9));
  assert_status(tb_crawl_eval(&law, s.end - 1e-9, &d, &v, &a), TB_ANALYTIC_OK);
  assert_le("dl'(end - 1e-9 s)", v, 2e-9 * s.peak_deceleration); /* 1e-9 s plus the rounding of end - 1e-9 */
  assert_monotone(&law, &s);
  /* the cruise covers 1 - chi = 80 % of the distance at a constant speed;
   * dl there is d1 + V (t - T1): a few roundings of 10 m */
  assert_rel(dl_at(&law, s.cruise_end) - dl_at(&law, s.cruise_start), 0.8 * 10.0, 16 * DBL_EPSILON);
  for (double f = 0.0; f <= 1.0; f += 0.125) {
    assert_status(tb_crawl_eval(&law, s.cruise_start + f * (s.cruise_end - s.cruise_start), &d, &v, &a),
                  TB_ANALYTIC_OK);
    cr_assert(v == s.peak_speed && a == 0.0, "cruise: dl' = %.17g, dl'' = %g", v, a);
  }
  /* the ramps join the cruise without a jump in acceleration: h'(1) = 0 up to
   * the rounding of sech^2(kappa) - sech^2(kappa x) at x = 1 - ulp */
  assert_status(tb_crawl_eval(&law, s.cruise_start * (1 - DBL_EPSILON), &d, &v, &a), TB_ANALYTIC_OK);
  assert_le("dl'' where the cruise begins", fabs(a), 1e-12 * s.peak_acceleration);
  /* peak acceleration larger than peak deceleration: by 2, the ramps' ratio
   * (the same h'(0), divided by T and 2T) */
  assert_rel(s.peak_acceleration / s.peak_deceleration, 2.0, 4 * DBL_EPSILON);
  cr_assert(s.t_peak_acceleration == 0.0 && s.t_peak_deceleration == s.end, "peaks at the ends");
  assert_rel(s.start_acceleration, s.peak_acceleration, 0.0);
  /* the peaks are the largest values: a scan of a fine grid finds nothing larger */
  for (int i = 0; i <= 20000; i++) {
    tb_crawl_eval(&law, s.end * i / 20000.0, NULL, &v, &a);
    assert_le("dl' on the grid", v, s.peak_speed * (1 + 4 * DBL_EPSILON));
    assert_le("dl'' on the grid", a, s.peak_acceleration * (1 + 4 * DBL_EPSILON));
    assert_le("-dl'' on the grid", -a, s.peak_deceleration * (1 + 4 * DBL_EPSILON));
  }
  /* the report's comparison with RE at the same 1/alpha and gamma: RE is faster
   * at its peak (0.0082 vs 0.0020 m/s), MHT has the faster acceleration phase */
  const tb_crawl_summary re = summary_of(&(tb_crawl_law){TB_CRAWL_RE, 10.0, 400.0, 4.0, 1000.0, 0.0, 1e-3});
  cr_assert(re.peak_speed > s.peak_speed && s.peak_acceleration > re.peak_acceleration,
            "RE %g m/s, %g m/s^2; MHT %g m/s, %g m/s^2", re.peak_speed, re.peak_acceleration, s.peak_speed,
            s.peak_acceleration);
}

Test(crawl_ramps, mht_duration_is_the_root) {
  const tb_crawl_law law = ramp_law(TB_CRAWL_MHT, 10.0);
  const tb_crawl_summary s = summary_of(&law);
  /* Brent to 4 ulp of t: dl(t_c) is then (1 - tau) D to rounding (dl' t_c 4 eps << eps D) */
  assert_rel(dl_at(&law, s.duration), (1.0 - 1e-3) * 10.0, 8 * DBL_EPSILON);
  cr_assert(s.duration > s.cruise_end && s.duration < s.end, "on the deceleration ramp");
  tb_crawl_law exact = law;
  exact.tau = 0.0;
  cr_assert(summary_of(&exact).duration == s.end, "tau = 0: the end");
  /* a large tau puts the root on the cruise or the acceleration ramp: the
   * same bracket [0, end] finds it (dl' > 0 inside, 4 ulp of t as above) */
  const double taus[] = {0.5, 0.95, 0.999};
  for (size_t i = 0; i < 3; i++) {
    tb_crawl_law coarse = law;
    coarse.tau = taus[i];
    const tb_crawl_summary c = summary_of(&coarse);
    assert_rel(dl_at(&coarse, c.duration), (1.0 - taus[i]) * 10.0, 8 * DBL_EPSILON / (1.0 - taus[i]));
  }
  /* chi = 1: no cruise, the two ramps meet at the peak speed */
  tb_crawl_law ramps = law;
  ramps.chi = 1.0;
  const tb_crawl_summary r = summary_of(&ramps);
  cr_assert(r.cruise_start == r.cruise_end && r.cruise_start == 400.0, "no cruise: [%g, %g]", r.cruise_start,
            r.cruise_end);
  assert_rel(r.end, 3.0 * 400.0, 4 * DBL_EPSILON); /* T1 + 0 + 2 T1 */
  assert_rel(dl_at(&ramps, r.end), 10.0, 0.0);
}

/* RE's stationary points before t = 0 leave the peaks at the start: gamma = 1
 * with no delay starts at its peak speed and only decelerates. */
Test(crawl_re, peaks_before_the_start) {
  const tb_crawl_law law = {TB_CRAWL_RE, 10.0, 400.0, 1.0, 0.0, 0.0, 1e-3};
  const tb_crawl_summary s = summary_of(&law);
  cr_assert(s.t_peak_speed == 0.0 && s.t_peak_acceleration == 0.0, "clamped to t = 0");
  /* dl'(0) = D alpha / 4 (s = c = 1/2), exact scalings of one rounded 1/400 */
  assert_rel(s.peak_speed, 10.0 / 400.0 / 4.0, 2 * DBL_EPSILON);
  cr_assert(s.peak_acceleration == 0.0, "no acceleration at all: %g", s.peak_acceleration);
  /* the deceleration peak lies after the start, at the larger root of
   * 6 s^2 - 6 s + 1 (the quadratic for gamma = 1), s+ = (3 + sqrt 3)/6, where
   * -dl'' = D alpha^2 s c (s - c); the law reaches s+ through exp and a log:
   * 16 ulp as for the other peaks */
  assert_ge("t of the deceleration peak", s.t_peak_deceleration, 1.0);
  const double sp = (3.0 + sqrt(3.0)) / 6.0, cp = 1.0 - sp;
  assert_rel(s.peak_deceleration, 10.0 / (400.0 * 400.0) * sp * cp * (sp - cp), 16 * DBL_EPSILON);
}

Test(crawl_ramps, mimcl_is_its_own_mirror) {
  const double distances[] = {4000.0, 2.0, 9.75};
  for (size_t i = 0; i < 3; i++) {
    const tb_crawl_law law = ramp_law(TB_CRAWL_MIMCL, distances[i]);
    const tb_crawl_summary s = summary_of(&law);
    const double T = s.end, V = s.peak_speed, A = s.peak_acceleration, D = distances[i];
    /* equal peaks: the same ramp, the same duration */
    cr_assert(s.peak_acceleration == s.peak_deceleration, "%g m: acc %.17g dec %.17g", D, s.peak_acceleration,
              s.peak_deceleration);
    assert_rel(s.cruise_start, T - s.cruise_end, 4 * DBL_EPSILON); /* end = T1 + T2 + T1 rounds twice */
    assert_monotone(&law, &s);
    for (int k = 0; k <= 1000; k++) {
      const double t = T * k / 1000.0;
      double d1, v1, a1, d2, v2, a2;
      tb_crawl_eval(&law, t, &d1, &v1, &a1);
      tb_crawl_eval(&law, T - t, &d2, &v2, &a2);
      /* round-off: each side rounds ~8 times (8 eps of its scale), and T - t
       * is off by up to 2 ulp of T, which moves each value by that times its
       * derivative (the jerk bound of ramp_bounds for dl'') */
      const fd_bounds b = ramp_bounds(&law, &s);
      const double dt = 2 * DBL_EPSILON * T;
      assert_abs(d1 + d2, D, 8 * DBL_EPSILON * D + dt * V);
      assert_abs(v1 - v2, 0.0, 8 * DBL_EPSILON * V + dt * A);
      assert_abs(a1 + a2, 0.0, 8 * DBL_EPSILON * A + dt * b.m3);
    }
  }
}

Test(crawl_ramps, scenario_values) {
  /* 40-digit values of V = chi D / ((T1 + T3) H), the peaks V h'(0)/T and the
   * end T1 + T2 + T3 (docs/analytic/elevator-control-laws.md) */
  static const struct {
    tb_crawl_kind kind;
    double distance, speed, acc, dec, end;
  } runs[] = {
    {TB_CRAWL_MHT, 10.0, 0.0020101670882426794, 2.0196591927563057e-05, 1.0098295963781529e-05, 5179.7686703714417},
    {TB_CRAWL_MIMCL, 4000.0, 1.2061002529456075, 0.012117955156537834, 0.012117955156537834, 3453.1791135809608},
    {TB_CRAWL_MIMCL, 2.0, 0.00060305012647280385, 6.0589775782689174e-06, 6.0589775782689174e-06, 3453.1791135809608},
    {TB_CRAWL_MIMCL, 9.75, 0.0029398693665549187, 2.9537515694060973e-05, 2.9537515694060973e-05, 3453.1791135809608},
  };
  for (size_t i = 0; i < sizeof runs / sizeof runs[0]; i++) {
    const tb_crawl_law law = ramp_law(runs[i].kind, runs[i].distance);
    const tb_crawl_summary s = summary_of(&law);
    /* tanh, cosh and log1p of kappa = 4 (1 ulp each), then ~10 products and
     * quotients: 16 ulp */
    assert_rel(s.peak_speed, runs[i].speed, 16 * DBL_EPSILON);
    assert_rel(s.peak_acceleration, runs[i].acc, 16 * DBL_EPSILON);
    assert_rel(s.peak_deceleration, runs[i].dec, 16 * DBL_EPSILON);
    assert_rel(s.end, runs[i].end, 16 * DBL_EPSILON);
  }
}

Test(crawl, domain) {
  tb_crawl_summary s;
  double d;
  const tb_crawl_law good = re_law(400, 1000);
  tb_crawl_law bad = good;
  bad.distance = 0.0;
  assert_status(tb_crawl_summarize(&bad, &s), TB_ANALYTIC_EDOMAIN);
  bad = good, bad.alpha_inv = -1.0;
  assert_status(tb_crawl_eval(&bad, 0.0, &d, NULL, NULL), TB_ANALYTIC_EDOMAIN);
  bad = good, bad.tau = 0.0; /* RE never gets there */
  assert_status(tb_crawl_summarize(&bad, &s), TB_ANALYTIC_EDOMAIN);
  bad = good, bad.delay = NAN;
  assert_status(tb_crawl_check(&bad), TB_ANALYTIC_EDOMAIN);
  bad = ramp_law(TB_CRAWL_MHT, 10.0), bad.chi = 0.0;
  assert_status(tb_crawl_check(&bad), TB_ANALYTIC_EDOMAIN);
  bad = ramp_law(TB_CRAWL_MIMCL, 10.0), bad.gamma = 0.25;
  assert_status(tb_crawl_check(&bad), TB_ANALYTIC_EDOMAIN);
  bad = good, bad.kind = (tb_crawl_kind)7;
  assert_status(tb_crawl_check(&bad), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_crawl_eval(&good, NAN, &d, NULL, NULL), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_crawl_summarize(&good, NULL), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_crawl_check(NULL), TB_ANALYTIC_EDOMAIN);
  cr_assert_str_eq(tb_analytic_strerror(TB_ANALYTIC_EDOMAIN),
                   "argument outside the analytic solution's domain of validity");
}

/* Where a crawl meets a bead: the time dl first reaches a level (the bead's
 * material distance from the crawler's start), RE in closed form, the
 * ramps by Brent. dl there is the level within 1e-12 of D (RE: the closed
 * form's rounding, pow and log of O(1) numbers; the ramps: Brent's few ulp
 * of t times dl' <= 1.3 D / 1000 s); a time 1 ms later is off by
 * dl' x 1e-3 s, above 1e-9 D at these levels (measured 2.5e-8 D or more:
 * the negative control). */
Test(crawl, time_at_a_level) {
  const tb_crawl_law laws[3] = {re_law(400, 1000), ramp_law(TB_CRAWL_MHT, 10.0), ramp_law(TB_CRAWL_MIMCL, 4000.0)};
  static const double frac[] = {0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99};
  double worst_late = INFINITY;
  for (int k = 0; k < 3; k++) {
    const double D = laws[k].distance;
    for (size_t i = 0; i < sizeof frac / sizeof *frac; i++) {
      double t;
      assert_status(tb_crawl_time_at(&laws[k], frac[i] * D, &t), TB_ANALYTIC_OK);
      const double off = fabs(dl_at(&laws[k], t) - frac[i] * D);
      cr_assert(off <= 1e-12 * D, "law %d, level %g D: dl(%.17g s) off by %.3e", k, frac[i], t, off);
      /* the first time: dl a second earlier is below the level */
      cr_assert(dl_at(&laws[k], t - 1.0) < frac[i] * D, "law %d, level %g D: not the first time", k, frac[i]);
      const double late = fabs(dl_at(&laws[k], t + 1e-3) - frac[i] * D);
      cr_assert(late > 1e-9 * D, "law %d, level %g D: 1 ms late is off by only %.3e", k, frac[i], late);
      worst_late = fmin(worst_late, late / D);
    }
  }
  cr_log_info("1 ms late: at least %.3e D off", worst_late);
  /* RE's closed form against its duration: the level (1 - tau) D is t_c */
  double t;
  assert_status(tb_crawl_time_at(&laws[0], (1 - 1e-3) * 10.0, &t), TB_ANALYTIC_OK);
  cr_assert(fabs(t - summary_of(&laws[0]).duration) <= 1e-12 * t, "RE: %.17g against t_c %.17g", t,
            summary_of(&laws[0]).duration);
  /* the ramps reach D at their end */
  assert_status(tb_crawl_time_at(&laws[2], 4000.0, &t), TB_ANALYTIC_OK);
  cr_assert_eq(t, summary_of(&laws[2]).end);
  /* outside: not positive, beyond D, RE's D (never reached), no output */
  assert_status(tb_crawl_time_at(&laws[1], 0.0, &t), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_crawl_time_at(&laws[1], 10.5, &t), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_crawl_time_at(&laws[0], 10.0, &t), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_crawl_time_at(&laws[0], NAN, &t), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_crawl_time_at(&laws[0], 5.0, NULL), TB_ANALYTIC_EDOMAIN);
}
