/*
 * dumbbell.c - two end masses joined by a massless linear-elastic tether,
 * CM in a circular (optionally equatorial J2) orbit. Exact linearisation of
 * the model with quadrupole + octupole tidal terms; O((L/R)^2) neglected.
 *
 * Per reduced mass m_r, in polar coordinates (L, theta) of the line
 * lower -> upper in the orbital frame (rate n), with c = cos(theta):
 *   Lag = L'^2/2 + L^2 (theta' + n)^2 / 2 + n^2 L^2 (3c^2 - 1)/2
 *         - n^2 (delta/R) L^3 (5c^3 - 3c)/2 - (k/m_r)(L - l0)^2/2.
 * Equilibrium:  K (Le - l0) = a0 (1 - delta Le/R) Le,  K = k / (m_r n^2).
 * In-plane:     w^2 - (K + 4) w + a (K - a) = 0,  w = (omega/n)^2,
 *               a = a0 (1 - 2 delta Le/R).
 * a0 = 3 (spherical) or (3 + 7.5 eps)/(1 + 1.5 eps) (J2, eps = J2 (Re/R)^2).
 */
#include "tb_analytic.h"

#include <gsl/gsl_poly.h>
#include <math.h>
#include <stddef.h>

static int positive_finite(double x) {
  return isfinite(x) && x > 0.0;
}

static int valid_dumbbell(const tb_dumbbell *d) {
  return positive_finite(d->mu) && positive_finite(d->radius) && isfinite(d->J2) &&
         isfinite(d->Re) && d->Re >= 0.0 && positive_finite(d->m1) && positive_finite(d->m2) &&
         !isnan(d->EA) && d->EA > 0.0 && positive_finite(d->length) &&
         d->length < d->radius; /* the expansion is in L/R */
}

/*
 * Positive root Le of q Le^2 + (K - a0) Le - K l0 = 0 (q = a0 delta/R) that
 * tends to K l0/(K - a0) as q -> 0. Written as 2 K l0 / (s (1 + sqrt(1 + r)))
 * with s = K - a0, r = 4 q K l0 / s^2: no cancellation, and no overflow of
 * s^2 for a stiff tether. Returns 0 where no such equilibrium exists.
 */
static int equilibrium_length(double K, double a0, double q, double l0, double *Le) {
  if (isinf(K)) {
    *Le = l0; /* rigid */
    return 1;
  }
  double s = K - a0;
  if (s <= 0.0)
    return 0; /* tidal stretching beats the spring: no equilibrium near l0 */
  double r = 4.0 * q * (K / s) * (l0 / s);
  if (r < -1.0)
    return 0; /* heavier upper mass pulls the pair apart */
  *Le = 2.0 * (K / s) * l0 / (1.0 + sqrt(1.0 + r));
  return 1;
}

int tb_dumbbell_solve(const tb_dumbbell *d, tb_dumbbell_modes *out) {
  if (d == NULL || out == NULL || !valid_dumbbell(d))
    return TB_ANALYTIC_EDOMAIN;

  double eps = d->J2 * (d->Re / d->radius) * (d->Re / d->radius);
  if (!(fabs(eps) <= TB_J2_EPS_MAX) || (d->J2 != 0.0 && !(d->radius > d->Re)))
    return TB_ANALYTIC_EDOMAIN; /* first order in eps only; and the orbit above the surface */
  double orbit = 1.0 + 1.5 * eps;
  double n = sqrt(d->mu / (d->radius * d->radius * d->radius) * orbit);
  double a0 = (3.0 + 7.5 * eps) / orbit;    /* radial tidal + centrifugal, / n^2 */
  double out0 = (4.0 + 12.0 * eps) / orbit; /* out-of-plane stiffness, / n^2 */

  double mtot = d->m1 + d->m2;
  double mr = d->m1 / mtot * d->m2; /* reduced mass without overflowing m1 m2 */
  double delta = (d->m1 - d->m2) / mtot;
  double K = d->EA / d->length / (mr * n * n); /* INFINITY for a rigid tether */

  /* Octupole cross terms eps * delta L/R are second order and dropped. */
  double Le;
  if (!equilibrium_length(K, a0, a0 * delta / d->radius, d->length, &Le))
    return TB_ANALYTIC_EDOMAIN;
  double fl = delta * Le / d->radius;
  double a = a0 * (1.0 - 2.0 * fl);
  if (!(a > 0.0) || !(K > a))
    return TB_ANALYTIC_EDOMAIN; /* libration unstable: outside the solution */

  double w_lo, w_hi;
  if (isinf(K)) {
    w_lo = a; /* the quadratic's low root as K -> infinity */
    w_hi = INFINITY;
  } else {
    /* Discriminant (K + 4)^2 - 4 a (K - a) = (K + 4 - 2a)^2 + 16 a > 0; the
     * large root has no cancellation and the small one follows from the
     * product of the roots. */
    w_hi = 0.5 * ((K + 4.0) + hypot(K + 4.0 - 2.0 * a, 4.0 * sqrt(a)));
    w_lo = a * (K - a) / w_hi;
  }

  out->n = n;
  out->eps = eps;
  out->K = K;
  out->stretched_length = Le;
  out->finite_length = fl;
  out->omega_libration = n * sqrt(w_lo);
  out->omega_longitudinal = n * sqrt(w_hi);
  /* First-order form of n sqrt(out0 (1 - 1.5 delta L/R)), as in the design brief. */
  out->omega_out = n * sqrt(out0) * (1.0 - 0.75 * fl);
  return TB_ANALYTIC_OK;
}

int tb_dumbbell_damped(const tb_dumbbell *d, double damping, tb_dumbbell_damped_modes *out) {
  tb_dumbbell_modes m;
  if (out == NULL || !(damping >= 0.0) || isinf(damping)) return TB_ANALYTIC_EDOMAIN;
  int status = tb_dumbbell_solve(d, &m);
  if (status != TB_ANALYTIC_OK) return status;
  if (isinf(m.K)) return TB_ANALYTIC_EDOMAIN; /* a rigid tether has no damped mode */
  const double mr = d->m1 / (d->m1 + d->m2) * d->m2;
  const double G = damping / (mr * d->length) / m.n; /* gamma / n */
  /* The same tidal coefficient a as the undamped solution. */
  const double K = m.K, aa = (3.0 + 7.5 * m.eps) / (1.0 + 1.5 * m.eps) * (1.0 - 2.0 * m.finite_length);
  /* s/n: x^4 + G x^3 + (K+4) x^2 + G aa x + aa (K - aa), lowest power first for GSL. */
  const double c[5] = {aa * (K - aa), G * aa, K + 4.0, G, 1.0};
  double z[8];
  gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc(5);
  if (w == NULL) return TB_ANALYTIC_ENOCONVERGE;
  status = gsl_poly_complex_solve(c, 5, w, z);
  gsl_poly_complex_workspace_free(w);
  if (status != 0) return TB_ANALYTIC_ENOCONVERGE;
  /* Two conjugate pairs: the faster one is the longitudinal mode. */
  int hi = 0, lo = 0;
  for (int i = 1; i < 4; i++) {
    if (fabs(z[2 * i + 1]) > fabs(z[2 * hi + 1])) hi = i;
    if (fabs(z[2 * i + 1]) < fabs(z[2 * lo + 1])) lo = i;
  }
  out->decay_longitudinal = -z[2 * hi] * m.n;
  out->omega_longitudinal = fabs(z[2 * hi + 1]) * m.n;
  out->decay_libration = -z[2 * lo] * m.n;
  out->omega_libration = fabs(z[2 * lo + 1]) * m.n;
  return TB_ANALYTIC_OK;
}
