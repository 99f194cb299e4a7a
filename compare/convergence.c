/*
 * convergence.c - observed order of convergence and Richardson extrapolation.
 *
 * With the exact value known the errors e_i = |v_i - exact| are fitted as
 * log e = log C - p log N (gsl_fit_linear, all points given: the caller passes
 * only the asymptotic range). Without it the successive differences
 * d_i = |v_{i+1} - v_i|, attributed to N_i, are fitted the same way: for
 * v = v* + C N^-p and a geometric N sequence d_i = C (1 - r^-p) N_i^-p, so the
 * slope is exactly -p. The value is extrapolated from the two finest points
 * with the fitted order. A history (a quantity with no single value) gives
 * its differences directly, as a norm of v_{i+1} - v_i; the same fit then
 * gives the order, and Richardson the finest resolution's error.
 */
#include "tb_compare.h"

#include <gsl/gsl_fit.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#if defined(__GNUC__)
#define PRINTF_LIKE(f, a) __attribute__((format(printf, f, a)))
#else
#define PRINTF_LIKE(f, a)
#endif

/* Records why the fit failed in out->message; the results are NAN. */
PRINTF_LIKE(3, 4)
static int fail(tb_convergence *out, int status, const char *fmt, ...)
{
  out->order = out->order_stderr = out->extrapolated = out->extrap_error = NAN;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(out->message, sizeof out->message, fmt, ap);
  va_end(ap);
  return status;
}

/* Checks N (increasing, finite, > 0). */
static int check_resolutions(const double *N, int count, tb_convergence *out)
{
  for (int i = 0; i < count; i++) {
    if (!(isfinite(N[i]) && N[i] > 0.0))
      return fail(out, TB_COMPARE_EINVAL, "convergence: N[%d] = %g, must be finite and > 0", i, N[i]);
    if (i > 0 && !(N[i] > N[i - 1]))
      return fail(out, TB_COMPARE_EINVAL, "convergence: N not increasing (%g after %g)", N[i], N[i - 1]);
  }
  return TB_COMPARE_OK;
}

/* Fits log e[i] = log C - p log N[i] over m points. Sets order and
 * order_stderr; *all_zero when every e is zero (converged beyond
 * measurement: order INFINITY). known: e are errors, else differences (for
 * the message). */
static int fit_errors(const double *N, const double *e, int m, int known, tb_convergence *out, int *all_zero)
{
  *all_zero = 0;
  double *lx = malloc((size_t)m * sizeof *lx), *ly = malloc((size_t)m * sizeof *ly);
  if (!lx || !ly) {
    free(lx);
    free(ly);
    return fail(out, TB_COMPARE_ENOMEM, "convergence: out of memory");
  }
  int zeros = 0, zero_at = -1;
  for (int i = 0; i < m; i++) {
    if (e[i] == 0.0) {
      zeros++;
      if (zero_at < 0) zero_at = i;
    }
    lx[i] = log(N[i]);
    ly[i] = e[i] > 0.0 ? log(e[i]) : 0.0;
  }
  int status = TB_COMPARE_OK;
  if (zeros == m) {
    *all_zero = 1;
    out->order = INFINITY;
    out->order_stderr = 0.0;
  } else if (zeros > 0) {
    status = fail(out, TB_COMPARE_EINVAL,
                  known ? "convergence: error is zero at N = %g but not everywhere: cannot fit an order"
                        : "convergence: difference is zero at N = %g but not everywhere: cannot fit an order",
                  N[zero_at]);
  } else {
    double c0, c1, cov00, cov01, cov11, sumsq;
    gsl_fit_linear(lx, 1, ly, 1, (size_t)m, &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
    out->order = -c1;
    /* two points define the line exactly: no residual to estimate the error */
    out->order_stderr = m > 2 ? sqrt(cov11) : NAN;
  }
  free(lx);
  free(ly);
  return status;
}

int tb_convergence_fit(const double *N, const double *values, int count, double exact, tb_convergence *out)
{
  if (!out) return TB_COMPARE_EINVAL;
  out->message[0] = '\0';
  if (!N || !values) return fail(out, TB_COMPARE_EINVAL, "convergence: NULL argument");
  const int known = isfinite(exact);
  if (!known && !isnan(exact))
    return fail(out, TB_COMPARE_EINVAL, "convergence: exact value is infinite (use NAN for unknown)");
  const int need = known ? 2 : 3;
  if (count < need)
    return fail(out, TB_COMPARE_EINVAL, "convergence: %d points, need at least %d%s", count, need,
                known ? "" : " when the exact value is unknown");
  for (int i = 0; i < count; i++)
    if (!isfinite(values[i]))
      return fail(out, TB_COMPARE_EINVAL, "convergence: value at N = %g is not finite", N[i]);
  if (check_resolutions(N, count, out)) return TB_COMPARE_EINVAL;

  const int m = known ? count : count - 1; /* points in the fit */
  double *e = malloc((size_t)m * sizeof *e);
  if (!e) return fail(out, TB_COMPARE_ENOMEM, "convergence: out of memory");
  for (int i = 0; i < m; i++) e[i] = known ? fabs(values[i] - exact) : fabs(values[i + 1] - values[i]);
  int all_zero;
  const int status = fit_errors(N, e, m, known, out, &all_zero);
  free(e);
  if (status) return status;
  const double vn = values[count - 1], vp = values[count - 2];
  if (all_zero) {
    /* exact at every resolution (or a constant sequence) */
    out->extrapolated = vn;
    out->extrap_error = 0.0;
  } else if (out->order > 0.0) {
    const double factor = pow(N[count - 1] / N[count - 2], out->order) - 1.0;
    out->extrapolated = vn + (vn - vp) / factor;
    out->extrap_error = fabs(out->extrapolated - vn);
  } else {
    /* not converging: there is nothing to extrapolate to */
    out->extrapolated = NAN;
    out->extrap_error = INFINITY;
  }
  return TB_COMPARE_OK;
}

int tb_convergence_fit_differences(const double *N, const double *d, int count, tb_convergence *out)
{
  if (!out) return TB_COMPARE_EINVAL;
  out->message[0] = '\0';
  if (!N || !d) return fail(out, TB_COMPARE_EINVAL, "convergence: NULL argument");
  if (count < 3) return fail(out, TB_COMPARE_EINVAL, "convergence: %d resolutions, need at least 3", count);
  for (int i = 0; i < count - 1; i++)
    if (!(isfinite(d[i]) && d[i] >= 0.0))
      return fail(out, TB_COMPARE_EINVAL, "convergence: difference at N = %g is %g, must be finite and >= 0", N[i],
                  d[i]);
  if (check_resolutions(N, count, out)) return TB_COMPARE_EINVAL;
  int all_zero;
  const int status = fit_errors(N, d, count - 1, 0, out, &all_zero);
  if (status) return status;
  out->extrapolated = NAN; /* a history has no single value */
  if (all_zero)
    out->extrap_error = 0.0;
  else if (out->order > 0.0)
    out->extrap_error = d[count - 2] / (pow(N[count - 1] / N[count - 2], out->order) - 1.0);
  else
    out->extrap_error = INFINITY;
  return TB_COMPARE_OK;
}
