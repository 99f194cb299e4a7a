#include "checks.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tb_simulator.h"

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
  if (!strncmp(name, "longitudinal-modes.omega", 24) || !strncmp(name, "lateral-modes.omega_in", 22) ||
      !strncmp(name, "lateral-modes.omega_out", 23)) {
    const bool longitudinal = name[1] == 'o';
    const char *digits = name + (longitudinal ? 24 : (name[20] == 'i' ? 22 : 23));
    char *end;
    long k = strtol(digits, &end, 10);
    if (*end || k < 1 || k > 32) return expect_fail(err, errlen, c, name, "needs a mode number 1..32 at its end");
    const tb_case_segment *s = tb_case_massive_segment(c);
    if (!s) return expect_fail(err, errlen, c, name, "needs exactly one tether segment with mass");
    double w[32], w2[32];
    int st;
    if (longitudinal) {
      if (c->nbodies != 2) return expect_fail(err, errlen, c, name, "needs two end bodies");
      st = tb_longitudinal_modes(c->bodies[0].mass, c->bodies[1].mass, s->mass, s->EA, s->length, (int)k, w2, w);
    } else {
      if (c->nbodies != 0) return expect_fail(err, errlen, c, name, "is the free tether's (no end bodies)");
      st = tb_lateral_modes_free(n, (int)k, w, w2);
      if (!strncmp(name, "lateral-modes.omega_out", 23)) memcpy(w, w2, sizeof w);
    }
    if (st) return expect_fail(err, errlen, c, name, tb_analytic_strerror(st));
    *value = *omega_hint = w[k - 1];
    return 0;
  }
  if (!strncmp(name, "bead-model:", 11)) {
    /* The linearised bead model's own mode nearest the continuum one: the
     * "precise numerical" reference for this N. */
    double target, hint;
    if (tb_checks_expected(c, name + 11, t, &target, &hint, err, errlen)) return -1;
    tb_case copy = *c;
    tb_system *sys = tb_case_build(&copy, err, errlen);
    if (!sys) return -1;
    enum { MAX = 4096 };
    double *w = malloc(MAX * sizeof *w);
    int nm = w ? tb_system_linear_modes(sys, MAX, w) : -1;
    if (nm <= 0) {
      snprintf(err, errlen, "%s: expected: '%s': %s", c->source, name, w ? tb_system_error(sys) : "out of memory");
      free(w);
      tb_system_free(sys);
      return -1;
    }
    int best = 0;
    for (int i = 1; i < nm; i++)
      if (fabs(w[i] - target) < fabs(w[best] - target)) best = i;
    *value = *omega_hint = w[best];
    free(w);
    tb_system_free(sys);
    return 0;
  }
  if (!strcmp(name, "zero")) {
    *value = 0; /* invariants: the measure itself is the relative error */
    return 0;
  }
  if (!strcmp(name, "j3-plane-offset.max")) {
    /* First order: J3 pulls a circular equatorial orbit along the axis with
     * a_z = 1.5 J3 mu Re^3 / R^5; z'' + n^2 z = a_z from z = 0 peaks at 2 a_z / n^2. */
    if (c->orbit.inclination != 0 || c->orbit.eccentricity != 0)
      return expect_fail(err, errlen, c, name, "needs an equatorial circular orbit");
    const double R = c->orbit.radius, q = c->gravity.Re / R;
    *value = fabs(3.0 * c->gravity.J3 * R * q * q * q); /* metres; the measure divides by L0 */
    return 0;
  }
  if (!strcmp(name, "damped-dumbbell.decay_longitudinal")) {
    if (c->nbodies != 2) return expect_fail(err, errlen, c, name, "needs exactly two bodies");
    tb_dumbbell_modes m;
    if (dumbbell_of(c, &m, err, errlen, name)) return -1;
    tb_dumbbell d = {c->gravity.mu, c->orbit.radius, c->gravity.J2, c->gravity.Re, c->bodies[0].mass,
                     c->bodies[1].mass, c->segments[0].EA, c->segments[0].length};
    tb_dumbbell_damped_modes dm;
    int s = tb_dumbbell_damped(&d, c->segments[0].damping, &dm);
    if (s) return expect_fail(err, errlen, c, name, tb_analytic_strerror(s));
    *value = dm.decay_longitudinal;
    *omega_hint = dm.omega_longitudinal;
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

/* ---- state from the uniform columns ---- */

typedef struct {
  const double *cm[6];              /* cm.rx .. cm.vz */
  const double *b[TB_CASE_MAX_BODIES][6]; /* B.x .. B.vz */
  const double *len[TB_CASE_MAX_BODIES];  /* S.length */
} state_columns;

static int find_columns(const tb_case *c, const tb_table *table, const char *table_name, bool need_lengths,
                        state_columns *sc, char *err, size_t errlen)
{
  static const char *cmq[6] = {"rx", "ry", "rz", "vx", "vy", "vz"};
  static const char *bq[6] = {"x", "y", "z", "vx", "vy", "vz"};
  char name[2 * TB_NAME_MAX];
  for (int j = 0; j < 6; j++) {
    snprintf(name, sizeof name, "cm.%s", cmq[j]);
    if (!(sc->cm[j] = tb_table_column(table, name))) goto missing;
  }
  for (int i = 0; i < c->nbodies; i++)
    for (int j = 0; j < 6; j++) {
      snprintf(name, sizeof name, "%s.%s", c->bodies[i].name, bq[j]);
      if (!(sc->b[i][j] = tb_table_column(table, name))) goto missing;
    }
  for (int k = 0; need_lengths && k < c->nsegments; k++) {
    snprintf(name, sizeof name, "%s.length", c->segments[k].name);
    if (!(sc->len[k] = tb_table_column(table, name))) goto missing;
  }
  return 0;
missing:
  snprintf(err, errlen, "%s: %s: column missing (the case's conservation and invariance checks need it)",
           table_name, name);
  return -1;
}

static void cross(const double *a, const double *b, double *o)
{
  o[0] = a[1] * b[2] - a[2] * b[1];
  o[1] = a[2] * b[0] - a[0] * b[2];
  o[2] = a[0] * b[1] - a[1] * b[0];
}

static double dot(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/* The orbital-frame axes of row k and the CM state. */
static void frame(const state_columns *sc, size_t k, double R[3], double V[3], double ex[3], double ey[3],
                  double ez[3])
{
  for (int j = 0; j < 3; j++) {
    R[j] = sc->cm[j][k];
    V[j] = sc->cm[3 + j][k];
  }
  const double r = sqrt(dot(R, R));
  for (int j = 0; j < 3; j++) ex[j] = R[j] / r;
  cross(R, V, ez);
  const double h = sqrt(dot(ez, ez));
  for (int j = 0; j < 3; j++) ez[j] /= h;
  cross(ez, ex, ey);
}

/* Body i's offset from the CM (rho) and inertial velocity offset (nu) on
 * inertial axes, row k. */
static void body_offset_inertial(const state_columns *sc, int i, size_t k, const double *ex, const double *ey,
                                 const double *ez, double rho[3], double nu[3])
{
  for (int j = 0; j < 3; j++) {
    rho[j] = sc->b[i][0][k] * ex[j] + sc->b[i][1][k] * ey[j] + sc->b[i][2][k] * ez[j];
    nu[j] = sc->b[i][3][k] * ex[j] + sc->b[i][4][k] * ey[j] + sc->b[i][5][k] * ez[j];
  }
}

/* Total energy and angular momentum of row k: kinetic + gravity (the case's
 * model) + elastic energy of the segments (EA, l0 from the case). */
static void energy_momentum(const tb_case *c, const state_columns *sc, size_t k, double *E, double H[3])
{
  double R[3], V[3], ex[3], ey[3], ez[3];
  frame(sc, k, R, V, ex, ey, ez);
  *E = 0;
  H[0] = H[1] = H[2] = 0;
  for (int i = 0; i < c->nbodies; i++) {
    double rho[3], nu[3], r[3], v[3], h[3];
    body_offset_inertial(sc, i, k, ex, ey, ez, rho, nu);
    for (int j = 0; j < 3; j++) {
      r[j] = R[j] + rho[j];
      v[j] = V[j] + nu[j];
    }
    const double m = c->bodies[i].mass;
    *E += m * (0.5 * dot(v, v) + tb_gravity_potential_at(&c->gravity, r));
    cross(r, v, h);
    for (int j = 0; j < 3; j++) H[j] += m * h[j];
  }
  for (int s = 0; s < c->nsegments; s++) {
    const double l = sc->len[s][k], l0 = c->segments[s].length;
    if (l > l0) *E += 0.5 * c->segments[s].EA / l0 * (l - l0) * (l - l0);
  }
}

static int finite_masses(const tb_case *c, const char *check, char *err, size_t errlen)
{
  bool massive = false;
  for (int k = 0; k < c->nsegments; k++) massive |= c->segments[k].mass > 0;
  if (massive) {
    snprintf(err, errlen, "%s: check '%s': energy checks take massless segments (the beads' masses are not in the case)",
             c->source, check);
    return -1;
  }
  for (int i = 0; i < c->nbodies; i++)
    if (isinf(c->bodies[i].mass)) {
      snprintf(err, errlen, "%s: %s: check '%s' needs finite masses", c->source, c->bodies[i].name, check);
      return -1;
    }
  return 0;
}

static int measure_invariant(const tb_case *c, const tb_check_spec *k, const tb_table *table,
                             const char *table_name, double *measured, char *err, size_t errlen)
{
  const size_t rows = tb_table_rows(table);
  state_columns sc;
  const bool energy = k->measure != TB_MEASURE_MAX_OUT_OF_PLANE;
  if (find_columns(c, table, table_name, energy, &sc, err, errlen)) return -1;
  if (energy && finite_masses(c, k->name, err, errlen)) return -1;
  double R0[3], V0[3], ex0[3], ey0[3], ez0[3];
  frame(&sc, 0, R0, V0, ex0, ey0, ez0);
  *measured = 0;
  if (k->measure == TB_MEASURE_MAX_OUT_OF_PLANE) {
    /* Distance of every body from the initial orbit plane (through the
     * planet's centre, normal to the CM's initial angular momentum), over
     * the initial end-to-end distance L0. */
    const int last = c->nbodies - 1;
    const double L0 = hypot(hypot(sc.b[last][0][0] - sc.b[0][0][0], sc.b[last][1][0] - sc.b[0][1][0]),
                            sc.b[last][2][0] - sc.b[0][2][0]);
    for (size_t r = 0; r < rows; r++) {
      double R[3], V[3], ex[3], ey[3], ez[3];
      frame(&sc, r, R, V, ex, ey, ez);
      const double hcm = dot(R, ez0);
      for (int i = 0; i < c->nbodies; i++) {
        double rho[3], nu[3];
        body_offset_inertial(&sc, i, r, ex, ey, ez, rho, nu);
        *measured = fmax(*measured, fabs(hcm + dot(rho, ez0)) / L0);
      }
    }
    return 0;
  }
  double E0, H0[3];
  energy_momentum(c, &sc, 0, &E0, H0);
  /* The Jacobi integral of the frame turning at the CM's initial rate n
   * about the initial orbit normal: J = E - n z0.H. */
  double h0[3];
  cross(R0, V0, h0);
  const double n = sqrt(dot(h0, h0)) / dot(R0, R0);
  const double J0 = E0 - n * dot(ez0, H0);
  double Eprev = E0;
  for (size_t r = 1; r < rows; r++) {
    double E, H[3];
    energy_momentum(c, &sc, r, &E, H);
    switch (k->measure) {
    case TB_MEASURE_ENERGY_DRIFT: *measured = fmax(*measured, fabs(E - E0) / fabs(E0)); break;
    case TB_MEASURE_AXIAL_MOMENTUM_DRIFT: *measured = fmax(*measured, fabs(H[2] - H0[2]) / fabs(H0[2])); break;
    case TB_MEASURE_JACOBI_DRIFT: *measured = fmax(*measured, fabs(E - n * dot(ez0, H) - J0) / fabs(J0)); break;
    case TB_MEASURE_ENERGY_INCREASE: *measured = fmax(*measured, (E - Eprev) / fabs(E0)); break;
    default: break;
    }
    Eprev = E;
  }
  return 0;
}

/* The line of x nearest omega_hint among those at least 1e-3 of the strongest. */
static int nearest_line(const double *x, size_t rows, double dt, double t0, double omega_hint, tb_peak *line,
                        const char *table_name, const char *column, char *err, size_t errlen)
{
  enum { MAX_PEAKS = 8 };
  tb_peak peaks[MAX_PEAKS];
  int np = tb_spectrum_peaks(x, rows, dt, t0, MAX_PEAKS, peaks, err, errlen);
  if (np < 0) return -1;
  if (np == 0) {
    snprintf(err, errlen, "%s: %s: no spectral line found", table_name, column);
    return -1;
  }
  int best = 0;
  for (int i = 1; i < np; i++)
    if (peaks[i].amplitude >= 1e-6 * peaks[0].amplitude && fabs(peaks[i].omega - omega_hint) < fabs(peaks[best].omega - omega_hint))
      best = i;
  *line = peaks[best];
  return 0;
}

static int evaluate_one(const tb_case *c, const tb_check_spec *k, const tb_table *table, const char *table_name,
                        tb_check_result *r, char *err, size_t errlen)
{
  const size_t rows = tb_table_rows(table);
  const double *t = tb_table_column(table, "t");
  snprintf(r->name, sizeof r->name, "%s", k->name);
  r->tolerance = k->tolerance;
  r->reason = k->reason;
  double expected, hint;
  if (tb_checks_expected(c, k->expected, t[0], &expected, &hint, err, errlen)) return -1;
  const double *x = NULL;
  if (strcmp(k->column, "state") != 0 && !(x = tb_table_column(table, k->column))) {
    snprintf(err, errlen, "%s: %s: column missing (needed by check '%s')", table_name, k->column, k->name);
    return -1;
  }
  switch (k->measure) {
  case TB_MEASURE_MAX_DEVIATION: {
    double dev = 0, amp = 0;
    for (size_t i = 0; i < rows; i++) {
      if (tb_checks_expected(c, k->expected, t[i], &expected, &hint, err, errlen)) return -1;
      dev = fmax(dev, fabs(x[i] - expected));
      amp = fmax(amp, fabs(expected));
    }
    r->measured = amp > 0 ? dev / amp : dev;
    r->expected = 0;
    break;
  }
  case TB_MEASURE_FREQUENCY:
  case TB_MEASURE_AMPLITUDE: {
    double dt;
    tb_peak line;
    if (uniform_dt(t, rows, &dt, table_name, err, errlen) ||
        nearest_line(x, rows, dt, t[0], hint, &line, table_name, k->column, err, errlen))
      return -1;
    r->measured = k->measure == TB_MEASURE_FREQUENCY ? line.omega : line.amplitude;
    r->expected = expected;
    break;
  }
  case TB_MEASURE_DECAY_RATE: {
    /* The same window on each half sees A(t) = A0 exp(-s t) scaled by the
     * same factor, so the ratio of the two amplitudes is exp(-s T/2) exactly. */
    double dt;
    tb_peak a, b;
    const size_t half = rows / 2;
    if (uniform_dt(t, rows, &dt, table_name, err, errlen) ||
        nearest_line(x, half, dt, t[0], hint, &a, table_name, k->column, err, errlen) ||
        nearest_line(x + half, half, dt, t[half], hint, &b, table_name, k->column, err, errlen))
      return -1;
    r->measured = log(a.amplitude / b.amplitude) / (t[half] - t[0]);
    r->expected = expected;
    break;
  }
  default:
    if (measure_invariant(c, k, table, table_name, &r->measured, err, errlen)) return -1;
    r->expected = expected;
    if (k->measure == TB_MEASURE_MAX_OUT_OF_PLANE && expected != 0) {
      /* j3-plane-offset is in metres: on the same L0 scale as the measure. */
      const int last = c->nbodies - 1;
      char n0[2 * TB_NAME_MAX], n1[2 * TB_NAME_MAX];
      double L0 = 0;
      for (int j = 0; j < 3; j++) {
        static const char *q[3] = {"x", "y", "z"};
        snprintf(n0, sizeof n0, "%s.%s", c->bodies[0].name, q[j]);
        snprintf(n1, sizeof n1, "%s.%s", c->bodies[last].name, q[j]);
        const double d = tb_table_column(table, n1)[0] - tb_table_column(table, n0)[0];
        L0 += d * d;
      }
      r->expected = expected / sqrt(L0);
    }
    break;
  }
  /* Invariants expect zero: the measure is already relative to its scale. */
  r->rel_error = r->expected != 0 ? fabs(r->measured - r->expected) / fabs(r->expected) : fabs(r->measured);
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
