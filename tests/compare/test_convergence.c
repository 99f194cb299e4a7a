/*
 * test_convergence.c - observed order and Richardson extrapolation on
 * synthetic sequences with known asymptotics.
 */
#include "compare_test.h"
#include "tb_compare.h"

#include <stdio.h>
#include <string.h>

static const double NGEO[5] = {8, 16, 32, 64, 128};

/* tb_convergence_fit, whose message must be "" after success (a stale text
 * is put there first). */
static int fit(const double *N, const double *v, int count, double exact, tb_convergence *c)
{
  snprintf(c->message, sizeof c->message, "stale");
  const int status = tb_convergence_fit(N, v, count, exact, c);
  if (status == TB_COMPARE_OK) cr_assert_str_eq(c->message, "", "message after success");
  return status;
}

/* v = 1 + 3 N^-2 + 0.5 N^-3: order 2 with a higher-order contamination */
static void synthetic(double *v)
{
  for (int i = 0; i < 5; i++) v[i] = 1.0 + 3.0 * pow(NGEO[i], -2) + 0.5 * pow(NGEO[i], -3);
}

/* Independent least-squares slope and its standard error (textbook formula),
 * to check the values gsl_fit_linear gives through tb_convergence_fit. */
static void slope_fit(const double *x, const double *y, int n, double *slope, double *se)
{
  double mx = 0, my = 0;
  for (int i = 0; i < n; i++) {
    mx += x[i] / n;
    my += y[i] / n;
  }
  double sxx = 0, sxy = 0;
  for (int i = 0; i < n; i++) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  *slope = sxy / sxx;
  double ss = 0;
  for (int i = 0; i < n; i++) {
    const double r = y[i] - my - *slope * (x[i] - mx);
    ss += r * r;
  }
  *se = sqrt(ss / (n - 2) / sxx);
}

Test(convergence, exact_known)
{
  double v[5];
  synthetic(v);
  tb_convergence c;
  cr_assert_eq(tb_convergence_fit(NGEO, v, 5, 1.0, &c), TB_COMPARE_OK, "%s", c.message);
  cr_assert_str_eq(c.message, "");
  double lx[5], ly[5], slope, se;
  for (int i = 0; i < 5; i++) {
    lx[i] = log(NGEO[i]);
    ly[i] = log(fabs(v[i] - 1.0));
  }
  slope_fit(lx, ly, 5, &slope, &se);
  const double true_err = fabs(v[4] - 1.0);
  cr_log_info("exact known: order %.6f +- %.2e, extrapolated - exact = %.2e (finest error %.2e), extrap_error %.2e",
              c.order, c.order_stderr, c.extrapolated - 1.0, true_err, c.extrap_error);
  /* the N^-3 term biases the slope by ~0.5/(3 N): within 0.05 of 2 (brief) */
  cr_assert(fabs(c.order - 2.0) < 0.05, "order %.6f", c.order);
  /* same slope and standard error as the textbook formulas (round-off only) */
  cr_assert(fabs(c.order + slope) < 1e-12, "order %.15g vs %.15g", c.order, -slope);
  cr_assert(fabs(c.order_stderr - se) < 1e-12 * fmax(1.0, se), "stderr %.15g vs %.15g", c.order_stderr, se);
  /* the fit is not perfect (N^-3 term), so the standard error is positive but small */
  cr_assert(c.order_stderr > 0.0 && c.order_stderr < 0.05, "stderr %g", c.order_stderr);
  /* Richardson with p ~ 2 removes the N^-2 term: what is left is the N^-3
   * term (~0.67 N^-3 = 3e-7) and the order's bias times the step; 1e-5 is
   * 50x below the finest value's own error of 1.8e-4 */
  cr_assert(fabs(c.extrapolated - 1.0) < 1e-5, "extrapolated %.15g", c.extrapolated);
  cr_assert(fabs(c.extrapolated - 1.0) < 0.05 * true_err);
  /* the error estimate is |extrapolated - finest|, ~ the finest value's true error (within 5 %) */
  cr_assert(fabs(c.extrap_error - fabs(c.extrapolated - v[4])) == 0.0);
  cr_assert(fabs(c.extrap_error - true_err) < 0.05 * true_err, "extrap_error %g vs true %g", c.extrap_error,
            true_err);
}

Test(convergence, exact_unknown)
{
  double v[5];
  synthetic(v);
  tb_convergence c;
  cr_assert_eq(tb_convergence_fit(NGEO, v, 5, NAN, &c), TB_COMPARE_OK, "%s", c.message);
  cr_assert_str_eq(c.message, "");
  double lx[4], ly[4], slope, se;
  for (int i = 0; i < 4; i++) {
    lx[i] = log(NGEO[i]);
    ly[i] = log(fabs(v[i + 1] - v[i]));
  }
  slope_fit(lx, ly, 4, &slope, &se);
  const double true_err = fabs(v[4] - 1.0);
  cr_log_info("exact unknown: order %.6f +- %.2e, extrapolated - exact = %.2e, extrap_error %.2e", c.order,
              c.order_stderr, c.extrapolated - 1.0, c.extrap_error);
  /* differences carry the same N^-2 leading term: within 0.05 of 2 (brief) */
  cr_assert(fabs(c.order - 2.0) < 0.05, "order %.6f", c.order);
  /* the fit is the textbook one on the differences (round-off only) */
  cr_assert(fabs(c.order + slope) < 1e-12);
  cr_assert(fabs(c.order_stderr - se) < 1e-12 * fmax(1.0, se));
  /* as with the exact value known: 1e-5 is 50x below the finest error */
  cr_assert(fabs(c.extrapolated - 1.0) < 1e-5, "extrapolated %.15g", c.extrapolated);
  cr_assert(fabs(c.extrap_error - true_err) < 0.05 * true_err); /* estimate within 5 % of the truth */
}

Test(convergence, pure_power_law_is_exact)
{
  /* v = 2 + 5 N^-3 on a geometric sequence: both modes give p = 3 and the
   * limit to round-off (the differences of a geometric sequence are an exact
   * power law) */
  const double N[4] = {10, 20, 40, 80};
  double v[4];
  for (int i = 0; i < 4; i++) v[i] = 2.0 + 5.0 * pow(N[i], -3);
  const double exacts[2] = {2.0, NAN};
  for (int k = 0; k < 2; k++) {
    tb_convergence c;
    cr_assert_eq(fit(N, v, 4, exacts[k], &c), TB_COMPARE_OK);
    cr_log_info("pure N^-3 (%s): order - 3 = %.2e, stderr %.2e, extrapolated - 2 = %.2e", k ? "unknown" : "exact",
                c.order - 3.0, c.order_stderr, c.extrapolated - 2.0);
    /* logs of values ~1e-6 computed from values ~2: ~1e-10 relative round-off in e */
    cr_assert(fabs(c.order - 3.0) < 1e-8, "order %.15g", c.order);
    cr_assert(c.order_stderr < 1e-8, "stderr %g", c.order_stderr);
    /* Richardson is exact for a pure power law: round-off of values ~2 */
    cr_assert(fabs(c.extrapolated - 2.0) < 1e-14, "extrapolated %.17g", c.extrapolated);
    cr_assert(fabs(c.extrap_error - 5.0 * pow(80, -3)) < 1e-14); /* = the finest error */
  }
}

Test(convergence, two_points_and_three_points)
{
  const double N[3] = {10, 20, 40};
  double v[3];
  for (int i = 0; i < 3; i++) v[i] = 7.0 - 2.0 * pow(N[i], -1.5);
  tb_convergence c;
  /* exact known: two points are enough; no residual, so no standard error */
  cr_assert_eq(fit(N, v, 2, 7.0, &c), TB_COMPARE_OK);
  cr_assert(fabs(c.order - 1.5) < 1e-10); /* exact power law: round-off only */
  cr_assert(isnan(c.order_stderr), "stderr %g, expected NAN", c.order_stderr);
  cr_assert(fabs(c.extrapolated - 7.0) < 1e-13); /* exact power law: round-off only */
  /* unknown: three points give two differences, again no residual */
  cr_assert_eq(fit(N, v, 3, NAN, &c), TB_COMPARE_OK);
  cr_assert(fabs(c.order - 1.5) < 1e-10); /* geometric N: exact */
  cr_assert(isnan(c.order_stderr));
  cr_assert(fabs(c.extrapolated - 7.0) < 1e-13);
}

Test(convergence, all_errors_zero)
{
  /* converged beyond measurement: order INFINITY, extrapolated = finest */
  const double N[3] = {4, 8, 16}, v[3] = {0.25, 0.25, 0.25};
  const double exacts[2] = {0.25, NAN};
  for (int k = 0; k < 2; k++) {
    tb_convergence c;
    cr_assert_eq(fit(N, v, 3, exacts[k], &c), TB_COMPARE_OK);
    cr_assert(isinf(c.order) && c.order > 0);
    cr_assert_eq(c.order_stderr, 0.0);
    cr_assert_eq(c.extrapolated, 0.25);
    cr_assert_eq(c.extrap_error, 0.0);
  }
}

Test(convergence, not_converging)
{
  const double N[4] = {4, 8, 16, 32}, v[4] = {1, 2, 4, 8}; /* grows like N */
  tb_convergence c;
  cr_assert_eq(fit(N, v, 4, 0.0, &c), TB_COMPARE_OK);
  cr_assert(fabs(c.order + 1.0) < 1e-12, "order %g", c.order); /* e = N/4 exactly: slope +1 */
  cr_assert(isnan(c.extrapolated));
  cr_assert(isinf(c.extrap_error));
}

static void expect_einval(const double *N, const double *v, int count, double exact, const char *needle)
{
  tb_convergence c;
  const int s = tb_convergence_fit(N, v, count, exact, &c);
  cr_assert_eq(s, TB_COMPARE_EINVAL, "status %d (%s)", s, c.message);
  cr_assert(strstr(c.message, needle), "message '%s' lacks '%s'", c.message, needle);
  /* no result to misuse */
  cr_assert(isnan(c.order) && isnan(c.order_stderr) && isnan(c.extrapolated) && isnan(c.extrap_error));
}

Test(convergence, bad_input)
{
  const double N[4] = {4, 8, 16, 32}, v[4] = {1.1, 1.01, 1.001, 1.0001};
  expect_einval(N, v, 1, 1.0, "1 points, need at least 2");
  expect_einval(N, v, 2, NAN, "2 points, need at least 3 when the exact value is unknown");
  const double Nbad[4] = {4, 8, 8, 32};
  expect_einval(Nbad, v, 4, 1.0, "N not increasing (8 after 8)");
  const double Ndown[3] = {8, 4, 2};
  expect_einval(Ndown, v, 3, 1.0, "N not increasing (4 after 8)");
  const double Nzero[3] = {0, 4, 8};
  expect_einval(Nzero, v, 3, 1.0, "N[0] = 0, must be finite and > 0");
  const double vnan[3] = {1.1, NAN, 1.0};
  expect_einval(N, vnan, 3, 1.0, "value at N = 8 is not finite");
  expect_einval(N, v, 4, INFINITY, "exact value is infinite");
  expect_einval(NULL, v, 4, 1.0, "convergence: NULL argument");
  expect_einval(N, NULL, 4, 1.0, "convergence: NULL argument");
  /* one error exactly zero among non-zero ones: log 0 */
  const double vz[3] = {1.1, 1.0, 1.01};
  expect_einval(N, vz, 3, 1.0, "error is zero at N = 8 but not everywhere");
  const double vd[4] = {1.1, 1.0, 1.0, 1.01};
  expect_einval(N, vd, 4, NAN, "difference is zero at N = 8 but not everywhere");
}

Test(convergence, null_out)
{
  const double N[3] = {4, 8, 16}, v[3] = {1.1, 1.01, 1.001};
  cr_assert_eq(tb_convergence_fit(N, v, 3, 1.0, NULL), TB_COMPARE_EINVAL);
}

Test(convergence, exact_messages)
{
  /* the whole text of some messages (bad_input checks parts of all) */
  const double N[3] = {4, 8, 16}, v[3] = {1.1, 1.01, 1.001};
  tb_convergence c;
  cr_assert_eq(tb_convergence_fit(N, v, 2, NAN, &c), TB_COMPARE_EINVAL);
  cr_assert_str_eq(c.message, "convergence: 2 points, need at least 3 when the exact value is unknown");
  cr_assert_eq(tb_convergence_fit(N, v, 1, 1.0, &c), TB_COMPARE_EINVAL);
  cr_assert_str_eq(c.message, "convergence: 1 points, need at least 2");
  const double vz[3] = {1.1, 1.0, 1.01};
  cr_assert_eq(tb_convergence_fit(N, vz, 3, 1.0, &c), TB_COMPARE_EINVAL);
  cr_assert_str_eq(c.message, "convergence: error is zero at N = 8 but not everywhere: cannot fit an order");
  cr_assert_eq(tb_convergence_fit(N, v, 3, 1.0, &c), TB_COMPARE_OK);
  cr_assert_str_eq(c.message, "", "cleared by the next success");
}

/* A history x_N(t) = x*(t) + C N^-2 f(t) gives the differences
 * max_t |x_{N'} - x_N| = C |N'^-2 - N^-2| max |f|: the fit from them must
 * give the order and the finest resolution's true error. */
Test(convergence, differences_of_a_history)
{
  const double N[4] = {8, 16, 32, 64};
  double d[3];
  for (int i = 0; i < 3; i++) d[i] = 0.7 * (pow(N[i], -2) - pow(N[i + 1], -2));
  tb_convergence c;
  snprintf(c.message, sizeof c.message, "stale");
  cr_assert_eq(tb_convergence_fit_differences(N, d, 4, &c), TB_COMPARE_OK, "%s", c.message);
  cr_assert_str_eq(c.message, "");
  const double true_err = 0.7 * pow(64, -2);
  cr_log_info("history differences: order - 2 = %.2e, stderr %.2e, estimate/true - 1 = %.2e", c.order - 2.0,
              c.order_stderr, c.extrap_error / true_err - 1.0);
  /* an exact power law on a geometric sequence: round-off of logs of ~1e-3 */
  cr_assert(fabs(c.order - 2.0) < 1e-12, "order %.15g", c.order);
  cr_assert(c.order_stderr < 1e-12, "stderr %g", c.order_stderr);
  /* Richardson is exact for it: round-off relative to the error */
  cr_assert(fabs(c.extrap_error - true_err) < 1e-12 * true_err, "estimate %.17g true %.17g", c.extrap_error, true_err);
  cr_assert(isnan(c.extrapolated), "a history has no extrapolated value");

  /* negative control: first-order differences are not read as second order */
  for (int i = 0; i < 3; i++) d[i] = 0.7 * (1.0 / N[i] - 1.0 / N[i + 1]);
  cr_assert_eq(tb_convergence_fit_differences(N, d, 4, &c), TB_COMPARE_OK);
  cr_assert(fabs(c.order - 1.0) < 1e-12, "order %.15g", c.order);
  /* and its estimate is the first-order error, twice what p = 2 would claim */
  cr_assert(fabs(c.extrap_error - 0.7 / 64) < 1e-12 * 0.7 / 64);

  /* differences that grow: not converging, no estimate */
  const double grow[3] = {1e-3, 2e-3, 4e-3};
  cr_assert_eq(tb_convergence_fit_differences(N, grow, 4, &c), TB_COMPARE_OK);
  cr_assert(c.order < 0 && isinf(c.extrap_error), "order %g estimate %g", c.order, c.extrap_error);

  /* all zero: converged beyond measurement */
  const double zero[3] = {0, 0, 0};
  cr_assert_eq(tb_convergence_fit_differences(N, zero, 4, &c), TB_COMPARE_OK);
  cr_assert(isinf(c.order) && c.order_stderr == 0.0 && c.extrap_error == 0.0);
}

Test(convergence, differences_bad_input)
{
  const double N[3] = {8, 16, 32}, d[2] = {1e-3, 2.5e-4};
  tb_convergence c;
  cr_assert_eq(tb_convergence_fit_differences(N, d, 2, &c), TB_COMPARE_EINVAL);
  cr_assert(strstr(c.message, "need at least 3"), "%s", c.message);
  const double neg[2] = {1e-3, -1e-4};
  cr_assert_eq(tb_convergence_fit_differences(N, neg, 3, &c), TB_COMPARE_EINVAL);
  cr_assert(strstr(c.message, "must be finite and >= 0"), "%s", c.message);
  const double down[3] = {8, 4, 32};
  cr_assert_eq(tb_convergence_fit_differences(down, d, 3, &c), TB_COMPARE_EINVAL);
  cr_assert(strstr(c.message, "not increasing"), "%s", c.message);
  const double some_zero[2] = {1e-3, 0};
  cr_assert_eq(tb_convergence_fit_differences(N, some_zero, 3, &c), TB_COMPARE_EINVAL);
  cr_assert(strstr(c.message, "difference is zero"), "%s", c.message);
  cr_assert_eq(tb_convergence_fit_differences(N, d, 3, NULL), TB_COMPARE_EINVAL);
  cr_assert_eq(tb_convergence_fit_differences(NULL, d, 3, &c), TB_COMPARE_EINVAL);
}
