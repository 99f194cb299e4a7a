#include "checks.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tb_analytic.h"

static int expect_fail(char *err, size_t errlen, const tb_case *c, const char *name, const char *why)
{
  snprintf(err, errlen, "%s: expected: '%s' %s", c->source, name, why);
  return -1;
}

static int dumbbell_of(const tb_case *c, tb_dumbbell_modes *m, char *err, size_t errlen, const char *name)
{
  if (c->nbodies != 2) return expect_fail(err, errlen, c, name, "needs exactly two bodies");
  if ((c->gravity.J2 != 0 && c->orbit.inclination != 0) || c->gravity.J3 != 0 || c->gravity.J4 != 0)
    return expect_fail(err, errlen, c, name, "applies to spherical gravity, or J2 in an equatorial orbit");
  if (c->orbit.eccentricity != 0) return expect_fail(err, errlen, c, name, "needs a circular orbit");
  tb_dumbbell d = {c->gravity.mu, c->orbit.radius, c->gravity.J2, c->gravity.Re, c->bodies[0].mass,
                   c->bodies[1].mass, c->segments[0].EA, c->segments[0].length};
  int s = tb_dumbbell_solve(&d, m);
  if (s) return expect_fail(err, errlen, c, name, tb_analytic_strerror(s));
  return 0;
}

int tb_checks_expected(const tb_case *c, const char *name, double t, double *value, double *omega_hint,
                       char *err, size_t errlen)
{
  const double n = tb_case_nominal_rate(c);
  *omega_hint = NAN;
  if (!strncmp(name, "elastic-dumbbell.", 17)) {
    tb_dumbbell_modes m;
    if (dumbbell_of(c, &m, err, errlen, name)) return -1;
    const char *r = name + 17;
    if (!strcmp(r, "omega_libration")) *value = m.omega_libration;
    else if (!strcmp(r, "omega_longitudinal")) *value = m.omega_longitudinal;
    else if (!strcmp(r, "omega_out")) *value = m.omega_out;
    else return expect_fail(err, errlen, c, name, "is not a result of elastic-dumbbell");
    *omega_hint = *value;
    return 0;
  }
  if (!strncmp(name, "j2-libration.", 13)) {
    if (c->orbit.inclination != 0 || c->orbit.eccentricity != 0 || c->gravity.J3 != 0 || c->gravity.J4 != 0)
      return expect_fail(err, errlen, c, name, "needs an equatorial circular orbit with J2 alone");
    double nj, wi, wo;
    int s = tb_j2_libration(c->gravity.mu, c->orbit.radius, c->gravity.J2, c->gravity.Re, &nj, &wi, &wo);
    if (s) return expect_fail(err, errlen, c, name, tb_analytic_strerror(s));
    if (!strcmp(name + 13, "omega_in")) *value = wi;
    else if (!strcmp(name + 13, "omega_out")) *value = wo;
    else return expect_fail(err, errlen, c, name, "is not a result of j2-libration");
    *omega_hint = *value;
    return 0;
  }
  if (!strcmp(name, "libration.omega_in_at_amplitude")) {
    double T;
    int s = tb_libration_period(n, fabs(c->attitude.theta), 0, &T);
    if (s) return expect_fail(err, errlen, c, name, tb_analytic_strerror(s));
    *value = *omega_hint = 2.0 * M_PI / T;
    return 0;
  }
  if (!strcmp(name, "libration-coupling.theta")) {
    if (c->attitude.theta != 0 || c->attitude.theta_rate != 0 || c->theta_rate_n != 0)
      return expect_fail(err, errlen, c, name, "needs theta(0) = theta'(0) = 0");
    *value = tb_libration_coupling_theta(n, c->attitude.phi, t);
    return 0;
  }
  if (!strcmp(name, "eccentric-pitch.amplitude")) {
    const double e = c->orbit.eccentricity, a = c->orbit.radius / (1.0 - e);
    *value = e; /* first-order amplitude of theta = e sin(nu) */
    *omega_hint = tb_orbit_rate(c->gravity.mu, a);
    return 0;
  }
  return expect_fail(err, errlen, c, name, "is not a known analytic result");
}

/* The record must be uniformly sampled for the spectral measures. */
static int uniform_dt(const double *t, size_t rows, double *dt, const char *table_name, char *err, size_t errlen)
{
  if (rows < 16) {
    snprintf(err, errlen, "%s: t: %zu rows are too few for a spectrum (at least 16)", table_name, rows);
    return -1;
  }
  *dt = (t[rows - 1] - t[0]) / (double)(rows - 1);
  for (size_t i = 0; i < rows; i++)
    if (fabs(t[i] - t[0] - (double)i * *dt) > 1e-6 * *dt) {
      snprintf(err, errlen, "%s: t: not uniformly sampled near t = %.9g (the spectral checks need a fixed interval)",
               table_name, t[i]);
      return -1;
    }
  return 0;
}

static int evaluate_one(const tb_case *c, const tb_check_spec *k, const tb_table *table, const char *table_name,
                        tb_check_result *r, char *err, size_t errlen)
{
  const size_t rows = tb_table_rows(table);
  const double *t = tb_table_column(table, "t");
  const double *x = tb_table_column(table, k->column);
  if (!x) {
    snprintf(err, errlen, "%s: %s: column missing (needed by check '%s')", table_name, k->column, k->name);
    return -1;
  }
  snprintf(r->name, sizeof r->name, "%s", k->name);
  r->tolerance = k->tolerance;
  r->reason = k->reason;
  double expected, hint;
  if (k->measure == TB_MEASURE_MAX_DEVIATION) {
    double dev = 0, amp = 0;
    for (size_t i = 0; i < rows; i++) {
      if (tb_checks_expected(c, k->expected, t[i], &expected, &hint, err, errlen)) return -1;
      dev = fmax(dev, fabs(x[i] - expected));
      amp = fmax(amp, fabs(expected));
    }
    r->measured = amp > 0 ? dev / amp : dev;
    r->expected = 0;
    r->rel_error = r->measured;
  } else {
    if (tb_checks_expected(c, k->expected, 0, &expected, &hint, err, errlen)) return -1;
    double dt;
    if (uniform_dt(t, rows, &dt, table_name, err, errlen)) return -1;
    enum { MAX_PEAKS = 8 };
    tb_peak peaks[MAX_PEAKS];
    int np = tb_spectrum_peaks(x, rows, dt, t[0], MAX_PEAKS, peaks, err, errlen);
    if (np < 0) return -1;
    if (np == 0) {
      snprintf(err, errlen, "%s: %s: no spectral line found", table_name, k->column);
      return -1;
    }
    /* The line nearest the predicted frequency among the significant ones:
     * each measured line is matched to the mode it is meant to be. */
    int best = 0;
    for (int i = 1; i < np; i++)
      if (peaks[i].amplitude >= 1e-3 * peaks[0].amplitude &&
          fabs(peaks[i].omega - hint) < fabs(peaks[best].omega - hint))
        best = i;
    r->measured = k->measure == TB_MEASURE_FREQUENCY ? peaks[best].omega : peaks[best].amplitude;
    r->expected = expected;
    r->rel_error = fabs(r->measured - expected) / fabs(expected);
  }
  r->passed = r->rel_error <= r->tolerance;
  return 0;
}

int tb_checks_evaluate(const tb_case *c, const tb_table *table, const char *table_name,
                       tb_check_result *results, char *err, size_t errlen)
{
  for (int i = 0; i < c->nchecks; i++)
    if (evaluate_one(c, &c->checks[i], table, table_name, &results[i], err, errlen)) return -1;
  return 0;
}
