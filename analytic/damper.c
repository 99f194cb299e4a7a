/*
 * damper.c - the longitudinal damper: a spring kd in series with a dashpot
 * c, the pair in parallel with a segment of stiffness k between masses
 * whose reduced mass is m (docs/analytic/longitudinal-damper.md).
 *
 * The element's force on an elongation x(t) ~ exp(s t) is
 * k x + kd c s/(kd + c s) x, so the mode of the mass on it solves
 *   m c s^3 + m kd s^2 + c (k + kd) s + k kd = 0.
 * With omega0 = sqrt(k/m), kappa = kd/k, beta = c omega0/kd and p = s/omega0:
 *   beta p^3 + p^2 + beta (1 + kappa) p + 1 = 0.
 * Its complex pair's damping ratio is largest where all three roots have
 * the same modulus w: (p + w)(p^2 + 2 zeta w p + w^2) matched term by term
 * gives w^4 = 1 + kappa, beta = w^-3, 1 + 2 zeta = w^2 (the root locus
 * tangency; checked with GSL's minimiser in tests/analytic/test_damper.c).
 * The unit in series with the segment (tb_damper_series_*) is at the end.
 */
#include <math.h>

#include <gsl/gsl_poly.h>

#include "tb_analytic.h"

int tb_damper_tuning(double k, double kd, double m, tb_damper_tuned *out)
{
  if (!out || !(k > 0) || !(kd > 0) || !(m > 0) || !isfinite(k) || !isfinite(kd) || !isfinite(m))
    return TB_ANALYTIC_EDOMAIN;
  const double w0 = sqrt(k / m), kappa = kd / k, w = pow(1.0 + kappa, 0.25);
  out->omega0 = w0;
  out->dashpot = kd / (w * w * w * w0);
  out->zeta = 0.5 * (w * w - 1.0);
  out->omega = w * w0;
  out->decay = out->zeta * out->omega;
  return TB_ANALYTIC_OK;
}

/* The oscillatory pair of a cubic in p = s/omega0 (coefficients lowest
 * power first, GSL's companion-matrix roots): its decay and frequency in
 * 1/s; TB_ANALYTIC_EDOMAIN when all three roots are real (overdamped). */
static int oscillatory_root(const double a[4], double w0, double *decay, double *omega)
{
  double z[6];
  gsl_poly_complex_workspace *ws = gsl_poly_complex_workspace_alloc(4);
  if (!ws) return TB_ANALYTIC_ENOCONVERGE;
  const int status = gsl_poly_complex_solve(a, 4, ws, z);
  gsl_poly_complex_workspace_free(ws);
  if (status) return TB_ANALYTIC_ENOCONVERGE;
  int best = 0;
  for (int i = 1; i < 3; i++)
    if (fabs(z[2 * i + 1]) > fabs(z[2 * best + 1])) best = i;
  if (!(fabs(z[2 * best + 1]) > 0)) return TB_ANALYTIC_EDOMAIN; /* overdamped: no oscillation */
  *decay = -z[2 * best] * w0;
  *omega = fabs(z[2 * best + 1]) * w0;
  return TB_ANALYTIC_OK;
}

int tb_damper_mode(double k, double kd, double c, double m, double *decay, double *omega)
{
  if (!decay || !omega || !(k > 0) || !(kd > 0) || !(m > 0) || !(c > 0) || !isfinite(k) || !isfinite(kd) ||
      !isfinite(m) || !isfinite(c))
    return TB_ANALYTIC_EDOMAIN;
  const double w0 = sqrt(k / m), beta = c * w0 / kd, kappa = kd / k;
  /* beta p^3 + p^2 + beta (1 + kappa) p + 1, lowest power first */
  const double a[4] = {1.0, beta * (1.0 + kappa), 1.0, beta};
  return oscillatory_root(a, w0, decay, omega);
}

int tb_dumbbell_maxwell(const tb_dumbbell *d, double kd, double c, tb_dumbbell_damped_modes *out)
{
  tb_dumbbell_modes m;
  if (!out || !(kd > 0) || !(c > 0) || !isfinite(kd) || !isfinite(c)) return TB_ANALYTIC_EDOMAIN;
  int status = tb_dumbbell_solve(d, &m);
  if (status != TB_ANALYTIC_OK) return status;
  if (isinf(m.K)) return TB_ANALYTIC_EDOMAIN;
  const double mr = d->m1 / (d->m1 + d->m2) * d->m2, n = m.n;
  /* The same tidal coefficient a as the undamped solution (tb_dumbbell_damped). */
  const double aa = (3.0 + 7.5 * m.eps) / (1.0 + 1.5 * m.eps) * (1.0 - 2.0 * m.finite_length);
  /* In x = s/n, the Kelvin-Voigt quartic's K + G x becomes the element's
   * K + Kd C x/(Kd + C x) (Kd = kd/(m_r n^2), C = c/(m_r n)); times
   * (Kd + C x): (Kd + C x)(x^4 + 4 x^2 - a^2) + (K (Kd + C x) + Kd C x)(x^2 + a) = 0. */
  const double K = m.K, Kd = kd / (mr * n * n), C = c / (mr * n);
  const double p[6] = {-aa * aa * Kd + aa * K * Kd,
                       -aa * aa * C + aa * (K * C + Kd * C),
                       4.0 * Kd + K * Kd,
                       4.0 * C + K * C + Kd * C,
                       Kd,
                       C};
  double z[10];
  gsl_poly_complex_workspace *ws = gsl_poly_complex_workspace_alloc(6);
  if (!ws) return TB_ANALYTIC_ENOCONVERGE;
  status = gsl_poly_complex_solve(p, 6, ws, z);
  gsl_poly_complex_workspace_free(ws);
  if (status) return TB_ANALYTIC_ENOCONVERGE;
  /* Two conjugate pairs and a real root: the faster pair is longitudinal. */
  int hi = -1, lo = -1;
  for (int i = 0; i < 5; i++) {
    if (!(z[2 * i + 1] > 0)) continue;
    if (hi < 0 || z[2 * i + 1] > z[2 * hi + 1]) hi = i;
    if (lo < 0 || z[2 * i + 1] < z[2 * lo + 1]) lo = i;
  }
  if (hi < 0 || lo == hi) return TB_ANALYTIC_EDOMAIN;
  out->decay_longitudinal = -z[2 * hi] * n;
  out->omega_longitudinal = z[2 * hi + 1] * n;
  out->decay_libration = -z[2 * lo] * n;
  out->omega_libration = z[2 * lo + 1] * n;
  return TB_ANALYTIC_OK;
}

/*
 * The seed report's arrangement: a unit (spring kd in parallel with a
 * dashpot c) in series with the segment's stiffness k. With T the tension,
 * x the elongation and z the unit's deformation: T = k (x - z),
 * c z' + kd z = T, m x'' = -T, so for x ~ exp(s t)
 *   m c s^3 + m (k + kd) s^2 + k c s + k kd = 0,
 * in p = s/omega0 and beta = c omega0/kd:
 *   beta p^3 + (1 + kappa)/kappa p^2 + beta p + 1 = 0.
 * Equal moduli, (p + w)(p^2 + 2 zeta w p + w^2) matched with the cubic over
 * beta: w^3 = 1/beta, (1 + 2 zeta) w^2 = 1, (1 + 2 zeta) w = (1 + kappa)/(kappa beta),
 * so w^4 = kappa/(1 + kappa), beta = w^-3, 1 + 2 zeta = w^-2 (checked with
 * GSL's minimiser on the cubic's roots in tests/analytic/test_damper.c).
 */
int tb_damper_series_tuning(double k, double kd, double m, tb_damper_tuned *out)
{
  if (!out || !(k > 0) || !(kd > 0) || !(m > 0) || !isfinite(k) || !isfinite(kd) || !isfinite(m))
    return TB_ANALYTIC_EDOMAIN;
  const double w0 = sqrt(k / m), kappa = kd / k, w = pow(kappa / (1.0 + kappa), 0.25);
  out->omega0 = w0;
  out->dashpot = kd / (w * w * w * w0);
  out->zeta = 0.5 * (1.0 / (w * w) - 1.0);
  out->omega = w * w0;
  out->decay = out->zeta * out->omega;
  return TB_ANALYTIC_OK;
}

int tb_damper_series_mode(double k, double kd, double c, double m, double *decay, double *omega)
{
  if (!decay || !omega || !(k > 0) || !(kd > 0) || !(m > 0) || !(c > 0) || !isfinite(k) || !isfinite(kd) ||
      !isfinite(m) || !isfinite(c))
    return TB_ANALYTIC_EDOMAIN;
  const double w0 = sqrt(k / m), beta = c * w0 / kd, kappa = kd / k;
  /* beta p^3 + (1 + kappa)/kappa p^2 + beta p + 1, lowest power first */
  const double a[4] = {1.0, beta, (1.0 + kappa) / kappa, beta};
  return oscillatory_root(a, w0, decay, omega);
}

int tb_dumbbell_series_damper(const tb_dumbbell *d, double kd, double c, tb_dumbbell_damped_modes *out)
{
  tb_dumbbell_modes m;
  if (!out || !(kd > 0) || !(c > 0) || !isfinite(kd) || !isfinite(c)) return TB_ANALYTIC_EDOMAIN;
  int status = tb_dumbbell_solve(d, &m);
  if (status != TB_ANALYTIC_OK) return status;
  if (isinf(m.K)) return TB_ANALYTIC_EDOMAIN;
  const double mr = d->m1 / (d->m1 + d->m2) * d->m2, n = m.n;
  const double aa = (3.0 + 7.5 * m.eps) / (1.0 + 1.5 * m.eps) * (1.0 - 2.0 * m.finite_length);
  /* The undamped quartic's K becomes the series element's
   * K (Kd + C x)/(K + Kd + C x); times (K + Kd + C x):
   * (K + Kd + C x)(x^4 + 4 x^2 - a^2) + K (Kd + C x)(x^2 + a) = 0. */
  const double K = m.K, Kd = kd / (mr * n * n), C = c / (mr * n), A = K + Kd;
  const double p[6] = {-aa * aa * A + aa * K * Kd, -aa * aa * C + aa * K * C, 4.0 * A + K * Kd, 4.0 * C + K * C, A, C};
  double z[10];
  gsl_poly_complex_workspace *ws = gsl_poly_complex_workspace_alloc(6);
  if (!ws) return TB_ANALYTIC_ENOCONVERGE;
  status = gsl_poly_complex_solve(p, 6, ws, z);
  gsl_poly_complex_workspace_free(ws);
  if (status) return TB_ANALYTIC_ENOCONVERGE;
  int hi = -1, lo = -1;
  for (int i = 0; i < 5; i++) {
    if (!(z[2 * i + 1] > 0)) continue;
    if (hi < 0 || z[2 * i + 1] > z[2 * hi + 1]) hi = i;
    if (lo < 0 || z[2 * i + 1] < z[2 * lo + 1]) lo = i;
  }
  if (hi < 0 || lo == hi) return TB_ANALYTIC_EDOMAIN;
  out->decay_longitudinal = -z[2 * hi] * n;
  out->omega_longitudinal = z[2 * hi + 1] * n;
  out->decay_libration = -z[2 * lo] * n;
  out->omega_libration = z[2 * lo + 1] * n;
  return TB_ANALYTIC_OK;
}
