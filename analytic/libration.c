/*
 * libration.c - rigid-dumbbell libration in a circular orbit: small and large
 * amplitude, out-of-plane to in-plane coupling, eccentric-orbit forcing and
 * the equatorial J2 correction.
 */
#include "tb_analytic.h"

#include <math.h>
#include <stddef.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h> /* M_PI, which strict C17 + POSIX headers do not declare */
#include <gsl/gsl_mode.h>
#include <gsl/gsl_sf_ellint.h>

static int positive_finite(double x) {
  return isfinite(x) && x > 0.0;
}

double tb_orbit_rate(double mu, double radius) {
  if (!positive_finite(mu) || !positive_finite(radius))
    return NAN; /* no status channel: NaN propagates into any use */
  return sqrt(mu / (radius * radius * radius));
}

double tb_libration_omega_in(double n) {
  return sqrt(3.0) * n;
}

double tb_libration_omega_out(double n) {
  return 2.0 * n;
}

int tb_libration_period(double n, double amplitude, tb_plane plane, double *period) {
  if (period == NULL || !positive_finite(n) || !isfinite(amplitude) || amplitude < 0.0 ||
      amplitude >= M_PI / 2.0)
    return TB_ANALYTIC_EDOMAIN;
  /* theta'' + w0^2 sin(theta) cos(theta) = 0 is a pendulum in 2 theta, whose
   * modulus is sin(amplitude); at pi/2 it reaches the separatrix (K infinite). */
  double omega0 = plane == TB_PLANE_OUT ? tb_libration_omega_out(n) : tb_libration_omega_in(n);
  gsl_sf_result K;
  double kc = cos(amplitude); /* complementary modulus */
  int status;
  if (kc >= 1e-2) {
    status = gsl_sf_ellint_Kcomp_e(sin(amplitude), GSL_PREC_DOUBLE, &K);
  } else {
    /* Kcomp rebuilds k'^2 = 1 - k^2 from k, which loses ~eps/k'^2 of it (a
     * 3e-6 error in K at k' = 1e-6), and near k = 1 falls back on a short
     * polynomial fit. K(k) = RF(0, k'^2, 1) with k' from cos() keeps full
     * precision up to the separatrix. */
    status = gsl_sf_ellint_RF_e(0.0, kc * kc, 1.0, GSL_PREC_DOUBLE, &K);
  }
  if (status != GSL_SUCCESS)
    return TB_ANALYTIC_ENOCONVERGE;
  *period = 4.0 * K.val / omega0;
  return TB_ANALYTIC_OK;
}

double tb_libration_coupling_theta(double n, double phi0, double t) {
  /* Particular solution of theta'' + 3 n^2 theta = -2 n^2 phi0^2 sin(4 n t),
   * plus the homogeneous term that makes theta'(0) = 0. */
  double A = 2.0 * phi0 * phi0 / 13.0;
  return A * (sin(4.0 * n * t) - (4.0 / sqrt(3.0)) * sin(sqrt(3.0) * n * t));
}

double tb_libration_eccentric_pitch(double e, double nu) {
  return e * sin(nu);
}

int tb_j2_libration(double mu, double radius, double J2, double Re, double *n, double *omega_in,
                    double *omega_out) {
  if (!positive_finite(mu) || !positive_finite(radius) || !isfinite(J2) || !isfinite(Re) ||
      Re < 0.0 || radius <= Re)
    return TB_ANALYTIC_EDOMAIN;
  double eps = J2 * (Re / radius) * (Re / radius);
  if (!(fabs(eps) <= TB_J2_EPS_MAX))
    return TB_ANALYTIC_EDOMAIN; /* the first-order expansion in eps no longer holds */
  double orbit = 1.0 + 1.5 * eps, in = 3.0 + 7.5 * eps, out = 4.0 + 12.0 * eps;
  double rate = sqrt(mu / (radius * radius * radius) * orbit);
  if (n != NULL)
    *n = rate;
  if (omega_in != NULL)
    *omega_in = rate * sqrt(in / orbit);
  if (omega_out != NULL)
    *omega_out = rate * sqrt(out / orbit);
  return TB_ANALYTIC_OK;
}
