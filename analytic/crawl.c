/*
 * crawl.c - the elevator's crawl control laws: the controlled change dl(t)
 * of the unstretched length of the tether the elevator crawls along, with
 * its rate and acceleration in closed form (docs/analytic/elevator-control-laws.md).
 *
 * RE (retarded exponential): dl = D s^gamma, s = 1/(1 + exp(alpha (Dt - t))),
 * the logistic function of u = alpha (t - Dt). With c = 1 - s (computed as
 * 1/(1 + exp(u)), never as a difference) and s' = alpha s c:
 *   dl' = D alpha gamma s^gamma c,   dl'' = D alpha^2 gamma s^gamma c (gamma c - s),
 *   dl''' = D alpha^3 gamma s^gamma c q(s), q = (g+1)(g+2) s^2 - (2g+1)(g+1) s + g^2.
 * The peak speed is where gamma c = s; the peak acceleration and deceleration
 * are the two roots of q, all in closed form.
 *
 * MHT and MIMCL (reconstructed: the seed describes them, it does not write
 * them out) share one ramp, a hyperbolic tangent in velocity, tanh(gamma alpha t),
 * modified so that it reaches the cruise speed V exactly, with zero
 * acceleration, at the end of one time constant T = 1/alpha (kappa = gamma):
 *   h(x) = [tanh(kappa x) - kappa x sech^2(kappa)] / N,  N = tanh kappa - kappa sech^2 kappa,
 * x = t/T in [0, 1]; h(0) = 0, h(1) = 1, h'(1) = 0, h' largest at x = 0 (the
 * fast start of a tanh). Acceleration ramp, cruise at V, and the time mirror
 * of the ramp as the deceleration, T_dec = ratio * T: MHT ratio 2 (its peak
 * deceleration half its peak acceleration), MIMCL ratio 1 (the deceleration
 * is the time mirror of the acceleration: dl(T_end - t) = D - dl(t)).
 */
#include "tb_analytic.h"

#include <float.h>
#include <math.h>
#include <stddef.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h> /* M_LN2, which strict C17 + POSIX headers do not declare */
#include <gsl/gsl_poly.h>
#include <gsl/gsl_roots.h>

/* MHT's deceleration ramp over its acceleration ramp (the reconstruction's choice). */
#define MHT_DECEL_RATIO 2.0

static int finite_positive(double x) {
  return isfinite(x) && x > 0.0;
}

int tb_crawl_check(const tb_crawl_law *law) {
  if (!law || !finite_positive(law->distance) || !finite_positive(law->alpha_inv))
    return TB_ANALYTIC_EDOMAIN;
  switch (law->kind) {
  case TB_CRAWL_RE:
    /* tau = 0 never reaches the end (an infinite duration) */
    if (!finite_positive(law->gamma) || !(isfinite(law->delay) && law->delay >= 0.0) ||
        !(law->tau > 0.0 && law->tau < 1.0))
      return TB_ANALYTIC_EDOMAIN;
    return TB_ANALYTIC_OK;
  case TB_CRAWL_MHT:
  case TB_CRAWL_MIMCL:
    /* below kappa = 0.5 the ramp's N = tanh k - k sech^2 k ~ 2k^3/3 cancels */
    if (!(isfinite(law->gamma) && law->gamma >= TB_CRAWL_RAMP_GAMMA_MIN) || !(law->chi > 0.0 && law->chi <= 1.0) ||
        !(law->tau >= 0.0 && law->tau < 1.0))
      return TB_ANALYTIC_EDOMAIN;
    return TB_ANALYTIC_OK;
  }
  return TB_ANALYTIC_EDOMAIN;
}

/* ---- RE ---- */

static void re_eval(const tb_crawl_law *law, double t, double *dl, double *rate, double *accel) {
  const double alpha = 1.0 / law->alpha_inv, g = law->gamma, D = law->distance;
  const double u = (t - law->delay) * alpha;
  const double s = 1.0 / (1.0 + exp(-u)), c = 1.0 / (1.0 + exp(u)); /* exp overflow gives 0 or 1: right */
  const double sg = pow(s, g);
  if (dl) *dl = D * sg;
  if (rate) *rate = D * alpha * g * sg * c;
  if (accel) *accel = D * alpha * alpha * g * sg * c * (g * c - s);
}

/* Time at which the logistic s takes the value s (0 < s < 1). */
static double re_time_of(const tb_crawl_law *law, double s) {
  return law->delay + law->alpha_inv * log(s / (1.0 - s));
}

static int re_summarize(const tb_crawl_law *law, tb_crawl_summary *out) {
  const double g = law->gamma;
  /* dl = (1 - tau) D: s^gamma = 1 - tau, exp(alpha (Dt - t)) = (1 - tau)^(-1/gamma) - 1,
   * written with expm1/log1p so that a small tau keeps its digits */
  const double t_c = law->delay - law->alpha_inv * log(expm1(-log1p(-law->tau) / g));
  out->duration = fmax(t_c, 0.0); /* dl(0) may already be that close to the end */
  out->end = INFINITY;
  out->cruise_start = out->cruise_end = NAN;
  /* The peaks over t >= 0, the law's domain: a stationary point before the
   * start leaves the largest value at t = 0 (speed and acceleration are
   * unimodal in u, the acceleration has one maximum then one minimum). */
  out->t_peak_speed = fmax(law->delay + law->alpha_inv * log(g), 0.0); /* s = g/(g + 1) */
  double s_lo, s_hi;
  if (gsl_poly_solve_quadratic((g + 1.0) * (g + 2.0), -(2.0 * g + 1.0) * (g + 1.0), g * g, &s_lo, &s_hi) != 2)
    return TB_ANALYTIC_ENOCONVERGE; /* the discriminant is (g + 1)(5 g + 1) > 0: cannot happen */
  out->t_peak_acceleration = fmax(re_time_of(law, s_lo), 0.0);
  out->t_peak_deceleration = fmax(re_time_of(law, s_hi), 0.0);
  double a;
  re_eval(law, out->t_peak_speed, NULL, &out->peak_speed, NULL);
  re_eval(law, out->t_peak_acceleration, NULL, NULL, &a);
  out->peak_acceleration = fmax(a, 0.0);
  re_eval(law, out->t_peak_deceleration, NULL, NULL, &a);
  out->peak_deceleration = fmax(-a, 0.0);
  re_eval(law, 0.0, NULL, NULL, &out->start_acceleration);
  return TB_ANALYTIC_OK;
}

/* ---- MHT and MIMCL: modified-tanh ramps around a cruise ---- */

typedef struct {
  double kappa, N;    /* ramp shape */
  double H;           /* integral of h over [0, 1] */
  double T1, T2, T3;  /* acceleration, cruise and deceleration durations, s */
  double V;           /* cruise speed, m/s */
  double D;
} ramp_law;

static double sech2(double x) {
  const double c = cosh(x); /* overflows to inf beyond |x| ~ 710: sech^2 = 0, right */
  return 1.0 / (c * c);
}

/* ln cosh x for x >= 0 without overflow */
static double log_cosh(double x) {
  return x + log1p(exp(-2.0 * x)) - M_LN2;
}

static ramp_law ramp_of(const tb_crawl_law *law) {
  ramp_law r;
  const double k = law->gamma, sk = sech2(k);
  r.kappa = k;
  r.N = tanh(k) - k * sk;
  r.H = (log_cosh(k) / k - 0.5 * k * sk) / r.N;
  r.T1 = law->alpha_inv;
  r.T3 = (law->kind == TB_CRAWL_MHT ? MHT_DECEL_RATIO : 1.0) * r.T1;
  r.D = law->distance;
  /* the two ramps cover chi D, the cruise the rest */
  r.V = law->chi * r.D / ((r.T1 + r.T3) * r.H);
  r.T2 = (1.0 - law->chi) * r.D / r.V;
  return r;
}

/* The ramp over x in [0, 1], scaled to a duration T: distance from its start,
 * speed and acceleration. */
static void ramp_eval(const ramp_law *r, double T, double x, double *d, double *v, double *a) {
  const double k = r->kappa, sk = sech2(k);
  *d = r->V * T * (log_cosh(k * x) / k - 0.5 * k * sk * x * x) / r->N;
  *v = r->V * (tanh(k * x) - k * x * sk) / r->N;
  *a = r->V * k * (sech2(k * x) - sk) / (r->N * T);
}

static void ramp_law_eval(const ramp_law *r, double t, double *dl, double *rate, double *accel) {
  const double t_dec = r->T1 + r->T2, t_end = t_dec + r->T3;
  double d = 0.0, v = 0.0, a = 0.0;
  if (t <= 0.0) {
    /* at rest before the start */
  } else if (t < r->T1) {
    ramp_eval(r, r->T1, t / r->T1, &d, &v, &a);
  } else if (t <= t_dec) {
    d = r->V * r->T1 * r->H + r->V * (t - r->T1);
    v = r->V;
  } else if (t < t_end) {
    /* the acceleration ramp mirrored in time, counted back from the end */
    ramp_eval(r, r->T3, (t_end - t) / r->T3, &d, &v, &a);
    d = r->D - d;
    a = -a;
  } else {
    d = r->D;
  }
  if (dl) *dl = d;
  if (rate) *rate = v;
  if (accel) *accel = a;
}

typedef struct {
  const ramp_law *r;
  double target;
} ramp_target;

static double ramp_residual(double t, void *p) {
  const ramp_target *q = p;
  double d;
  ramp_law_eval(q->r, t, &d, NULL, NULL);
  return d - q->target;
}

/* Time at which dl reaches level (0 < level <= D), which has no closed-form
 * inverse on the ramps: Brent over the whole law, where dl increases
 * strictly from -level below the target to D - level above it. */
static int ramp_time_at(const ramp_law *r, double level, double *t_c) {
  const double t_end = r->T1 + r->T2 + r->T3;
  if (level == r->D) {
    *t_c = t_end;
    return TB_ANALYTIC_OK;
  }
  ramp_target q = {r, level};
  gsl_root_fsolver *solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!solver) return TB_ANALYTIC_ENOCONVERGE;
  gsl_function F = {ramp_residual, &q};
  int status = TB_ANALYTIC_ENOCONVERGE;
  if (gsl_root_fsolver_set(solver, &F, 0.0, t_end) == GSL_SUCCESS)
    for (int iter = 0; iter < 200; iter++) {
      if (gsl_root_fsolver_iterate(solver) != GSL_SUCCESS) break;
      const double a = gsl_root_fsolver_x_lower(solver), b = gsl_root_fsolver_x_upper(solver);
      /* a few ulps of t: dl' > 0 there, so the root is as well conditioned as t */
      if (gsl_root_test_interval(a, b, 0.0, 4.0 * DBL_EPSILON) == GSL_SUCCESS) {
        *t_c = gsl_root_fsolver_root(solver);
        status = TB_ANALYTIC_OK;
        break;
      }
    }
  gsl_root_fsolver_free(solver);
  return status;
}

static int ramp_summarize(const tb_crawl_law *law, tb_crawl_summary *out) {
  const ramp_law r = ramp_of(law);
  const double t_dec = r.T1 + r.T2;
  out->end = t_dec + r.T3;
  out->cruise_start = r.T1;
  out->cruise_end = t_dec;
  /* h' decreases from x = 0 (h'' = -2 k^2 sech^2 tanh / N < 0): the ramps'
   * extremes are at the start and at the end of the law */
  out->peak_speed = r.V;
  out->t_peak_speed = r.T1;
  out->t_peak_acceleration = 0.0;
  out->t_peak_deceleration = out->end;
  const double h0 = r.kappa * (1.0 - sech2(r.kappa)) / r.N; /* h'(0) */
  out->peak_acceleration = out->start_acceleration = r.V * h0 / r.T1;
  out->peak_deceleration = r.V * h0 / r.T3;
  return ramp_time_at(&r, (1.0 - law->tau) * r.D, &out->duration);
}

/* ---- the API ---- */

int tb_crawl_eval(const tb_crawl_law *law, double t, double *dl, double *rate, double *accel) {
  const int s = tb_crawl_check(law);
  if (s) return s;
  if (isnan(t)) return TB_ANALYTIC_EDOMAIN;
  if (law->kind == TB_CRAWL_RE) {
    re_eval(law, t, dl, rate, accel);
  } else {
    const ramp_law r = ramp_of(law);
    ramp_law_eval(&r, t, dl, rate, accel);
  }
  return TB_ANALYTIC_OK;
}

int tb_crawl_summarize(const tb_crawl_law *law, tb_crawl_summary *out) {
  const int s = tb_crawl_check(law);
  if (s) return s;
  if (!out) return TB_ANALYTIC_EDOMAIN;
  return law->kind == TB_CRAWL_RE ? re_summarize(law, out) : ramp_summarize(law, out);
}

int tb_crawl_time_at(const tb_crawl_law *law, double level, double *t) {
  const int s = tb_crawl_check(law);
  if (s) return s;
  const double D = law->distance;
  if (!t || !(level > 0) || !(law->kind == TB_CRAWL_RE ? level < D : level <= D)) return TB_ANALYTIC_EDOMAIN;
  if (law->kind == TB_CRAWL_RE) {
    /* dl = D s^gamma: the logistic at (level/D)^(1/gamma) */
    *t = re_time_of(law, pow(level / D, 1.0 / law->gamma));
    return TB_ANALYTIC_OK;
  }
  const ramp_law r = ramp_of(law);
  return ramp_time_at(&r, level, t);
}
