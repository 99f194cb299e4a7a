/*
 * test_measures.c - every measure on synthetic records of known answer, each
 * with its negative control: the smallest error the measure exists to catch
 * must make the check fail, and the unperturbed record must pass.
 *
 * Records are built from arrays (tb_table_add_column) for small cases written
 * here, so each test is the whole specification of what it checks.
 *
 * The state measures use an exact solution of the model: two bodies on
 * circular Kepler orbits of radii R -+ 500 m in one plane, joined by a
 * segment far longer than their distance (always slack: no tension, no
 * elastic energy). Energy, angular momentum and the Jacobi integral are
 * constant; the record is generated in long double so that what is measured
 * is the engine's evaluation, not the generator's rounding.
 */
#include <criterion/criterion.h>
#include <criterion/logging.h>

#include "tb_test.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tb_verify.h"
#include "verify_impl.h" /* tb_column_peak */

#define MU 3.986004418e14
#define RE 6378137.0
#define R0 (RE + 300.0e3)

static tb_case *parse(const char *text)
{
  tb_case *c = tb_case_create();
  cr_assert_not_null(c);
  cr_assert_eq(tb_case_parse(c, "m.yaml", text, strlen(text)), TB_VERIFY_OK, "%s", tb_case_error(c));
  return c;
}

/* Runs the case's checks on t; returns the verification (caller frees). */
static tb_verification *run(const tb_case *c, const tb_table *t)
{
  tb_verification *v = tb_verification_create();
  cr_assert_not_null(v);
  const int s = tb_verification_run(v, c, t);
  cr_assert_eq(s, TB_VERIFY_OK, "verification: %s", tb_verification_error(v));
  return v;
}

static const tb_check_result *result(const tb_verification *v, const char *name)
{
  for (int i = 0; i < tb_verification_count(v); i++)
    if (!strcmp(tb_verification_result(v, i)->name, name)) return tb_verification_result(v, i);
  cr_assert_fail("no result %s", name);
  return NULL;
}

/* ---- the two-body Kepler record ---- */

typedef long double ld;

typedef struct {
  double inclination;  /* rad */
  double eps;          /* velocity offsets scaled by 1 + eps t/t_end (the negative control) */
  double plane_offset; /* bodies moved this many metres along the orbit normal, growing with t */
  double t_end, dt;
} kepler_opts;

/* Columns t, cm.*, a.*, b.*, s.length, s.tension, line.theta, line.phi for
 * two 1000 kg bodies on circular orbits of radii R0 -/+ 500 m. */
static tb_table *kepler_record(const kepler_opts *o)
{
  const size_t rows = (size_t)floor(o->t_end / o->dt + 1e-9) + 1;
  const char *names[] = {"t",   "cm.rx", "cm.ry", "cm.rz", "cm.vx", "cm.vy", "cm.vz", "a.x",       "a.y",
                         "a.z", "a.vx",  "a.vy",  "a.vz",  "b.x",   "b.y",   "b.z",   "b.vx",      "b.vy",
                         "b.vz", "s.tension", "s.length", "line.theta", "line.phi"};
  enum { NC = sizeof names / sizeof names[0] };
  double *col[NC];
  for (int j = 0; j < NC; j++) col[j] = calloc(rows, sizeof(double));
  const ld Rk[2] = {(ld)R0 - 500, (ld)R0 + 500};
  const ld ci = cosl(o->inclination), si = sinl(o->inclination);
  for (size_t k = 0; k < rows; k++) {
    const ld t = (ld)k * o->dt;
    ld r[2][3], v[2][3];
    for (int b = 0; b < 2; b++) {
      const ld n = sqrtl((ld)MU / (Rk[b] * Rk[b] * Rk[b])), c = cosl(n * t), s = sinl(n * t);
      /* in the orbit plane, then tilted about x by the inclination */
      const ld p[3] = {Rk[b] * c, Rk[b] * s, 0}, q[3] = {-Rk[b] * n * s, Rk[b] * n * c, 0};
      r[b][0] = p[0], r[b][1] = ci * p[1] - si * p[2], r[b][2] = si * p[1] + ci * p[2];
      v[b][0] = q[0], v[b][1] = ci * q[1] - si * q[2], v[b][2] = si * q[1] + ci * q[2];
    }
    ld R[3], V[3], ex[3], ey[3], ez[3];
    for (int j = 0; j < 3; j++) R[j] = 0.5L * (r[0][j] + r[1][j]), V[j] = 0.5L * (v[0][j] + v[1][j]);
    const ld rn = sqrtl(R[0] * R[0] + R[1] * R[1] + R[2] * R[2]);
    for (int j = 0; j < 3; j++) ex[j] = R[j] / rn;
    ez[0] = R[1] * V[2] - R[2] * V[1], ez[1] = R[2] * V[0] - R[0] * V[2], ez[2] = R[0] * V[1] - R[1] * V[0];
    const ld h = sqrtl(ez[0] * ez[0] + ez[1] * ez[1] + ez[2] * ez[2]);
    for (int j = 0; j < 3; j++) ez[j] /= h;
    ey[0] = ez[1] * ex[2] - ez[2] * ex[1], ey[1] = ez[2] * ex[0] - ez[0] * ex[2], ey[2] = ez[0] * ex[1] - ez[1] * ex[0];
    col[0][k] = (double)t;
    for (int j = 0; j < 3; j++) col[1 + j][k] = (double)R[j], col[4 + j][k] = (double)V[j];
    double off[2][3];
    for (int b = 0; b < 2; b++) {
      ld d[3], w[3];
      for (int j = 0; j < 3; j++) d[j] = r[b][j] - R[j], w[j] = v[b][j] - V[j];
      const ld e[3][3] = {{ex[0], ex[1], ex[2]}, {ey[0], ey[1], ey[2]}, {ez[0], ez[1], ez[2]}};
      for (int a = 0; a < 3; a++) {
        off[b][a] = (double)(d[0] * e[a][0] + d[1] * e[a][1] + d[2] * e[a][2]);
        col[7 + 6 * b + a][k] = off[b][a];
        col[10 + 6 * b + a][k] =
          (double)((w[0] * e[a][0] + w[1] * e[a][1] + w[2] * e[a][2]) * (1 + (ld)o->eps * t / (ld)o->t_end));
      }
      col[7 + 6 * b + 2][k] += o->plane_offset * (double)(t / (ld)o->t_end);
    }
    ld l = 0;
    for (int j = 0; j < 3; j++) l += (r[1][j] - r[0][j]) * (r[1][j] - r[0][j]);
    col[19][k] = 0;
    col[20][k] = (double)sqrtl(l);
    const double line[3] = {off[1][0] - off[0][0], off[1][1] - off[0][1], off[1][2] - off[0][2]};
    col[21][k] = atan2(line[1], line[0]);
    col[22][k] = asin(line[2] / sqrt(line[0] * line[0] + line[1] * line[1] + line[2] * line[2]));
  }
  tb_table *t = tb_table_create();
  cr_assert_not_null(t);
  for (int j = 0; j < NC; j++) {
    cr_assert_eq(tb_table_add_column(t, names[j], col[j], rows), TB_COMPARE_OK, "%s", tb_table_error(t));
    free(col[j]);
  }
  cr_assert_eq(tb_table_set_meta(t, "case", "kepler"), TB_COMPARE_OK);
  return t;
}

/* The case the Kepler record is a run of; `checks` is appended. */
static tb_case *kepler_case(double inclination_deg, double t_end, const char *checks)
{
  char text[4096];
  snprintf(text, sizeof text,
           "id: kepler\n"
           "gravity: {mu: 3.986004418e+14, Re: 6378137.0}\n"
           "orbit: {radius: %.17g, inclination_deg: %.1f}\n"
           "bodies: [{name: a, mass: 1000}, {name: b, mass: 1000}]\n"
           "tether: [{name: s, length: 1.0e+5, EA: 6.0e+4}]\n"
           "run: {t_end: %.1f, dt_out: 20}\n"
           "checks:\n%s",
           R0, inclination_deg, t_end, checks);
  return parse(text);
}

static const char state_checks[] =
  "  - {name: energy, measure: energy-drift, column: state, expected: zero, tolerance: 1.0e-9, reason: r}\n"
  "  - {name: momentum, measure: axial-momentum-drift, column: state, expected: zero, tolerance: 1.0e-9, reason: r}\n"
  "  - {name: jacobi, measure: jacobi-drift, column: state, expected: zero, tolerance: 1.0e-9, reason: r}\n"
  "  - {name: rise, measure: energy-increase, column: state, expected: zero, tolerance: 1.0e-9, reason: r}\n"
  "  - {name: plane, measure: max-out-of-plane, column: state, expected: zero, tolerance: 1.0e-9, reason: r}\n";

#define ORBIT 5431.0 /* a little under one orbit, s */

Test(state_measures, an_exact_solution_conserves_everything)
{
  /* inclined: the invariants are about the orbit normal, the checker's axes
   * must not matter; equatorial: the same about the pole */
  const double inclinations[] = {51.6, 0.0};
  for (int q = 0; q < 2; q++) {
    tb_case *c = kepler_case(inclinations[q], ORBIT, state_checks);
    const kepler_opts o = {inclinations[q] * M_PI / 180, 0, 0, ORBIT, 20};
    tb_table *t = kepler_record(&o);
    tb_verification *v = run(c, t);
    const char *names[] = {"energy", "momentum", "jacobi", "rise", "plane"};
    for (int i = 0; i < 5; i++) {
      const tb_check_result *r = result(v, names[i]);
      cr_log_info("inclination %.1f deg, %s: %.3e", inclinations[q], names[i], r->measured);
      /* Floors, each from what the record holds: the energy and momentum
       * balances integrate the tidal work on the CM (power ~0.1 W, 6th-order
       * local quadrature at 20 s: (h w)^6 ~ 1e-11 of it) and read 17-digit
       * offsets (1e-16 relative); the Jacobi integral needs no quadrature
       * and its CM part is stationary (1e-14); the plane offset is the
       * 6.7e6 m coordinates' rounding, 1e-9 m, over L0 = 1 km (1e-12). */
      const double floor_ = i == 2 ? 1e-13 : i == 4 ? 1e-11 : 5e-11;
      assert_le(names[i], r->measured, floor_);
      cr_assert(r->passed, "%s passes", names[i]);
    }
    cr_assert(tb_verification_passed(v));
    tb_verification_free(v);
    tb_table_free(t);
    tb_case_free(c);
  }
}

/* The relative dynamics wrong by 1e-6: every body's velocity offset from the
 * CM grows to (1 + 1e-6) over the record. */
Test(state_measures, a_1e6_error_of_the_relative_velocities_fails)
{
  tb_case *c = kepler_case(51.6, ORBIT, state_checks);
  const kepler_opts o = {51.6 * M_PI / 180, 1e-6, 0, ORBIT, 20};
  tb_table *t = kepler_record(&o);
  tb_verification *v = run(c, t);
  /* Energy and the Jacobi integral see it at first order: e m nu.w over
   * n^2 I0, with nu ~ 0.58 m/s (rotation with the frame) and the bodies'
   * drift w ~ 0.9 m/s in the rotating frame: ~1e-6. The increase check
   * measures from the lowest energy so far, so it sees the whole rise, not
   * one row's share of it (e/270 rows, which a row-to-row rise would give). */
  const char *first_order[] = {"energy", "jacobi"};
  for (int i = 0; i < 2; i++) {
    const tb_check_result *r = result(v, first_order[i]);
    cr_log_info("eps 1e-6, %s: %.3e", first_order[i], r->measured);
    assert_ge(first_order[i], r->measured, 1e-7);
    cr_assert(!r->passed, "%s fails", first_order[i]);
  }
  /* A uniform scaling of the offsets is a torque-free change? No: nu x rho
   * grows by e, so Hz of the pair grows by e n I0 / (n I0) = e. */
  const tb_check_result *m = result(v, "momentum");
  cr_log_info("eps 1e-6, momentum: %.3e", m->measured);
  assert_ge("momentum", m->measured, 5e-7);
  cr_assert(!m->passed);
  const tb_check_result *rise = result(v, "rise");
  cr_log_info("eps 1e-6, rise: %.3e", rise->measured);
  assert_ge("rise", rise->measured, 1e-5); /* the whole energy error, 8.9e-5, to an order */
  cr_assert(!rise->passed);
  /* and the plane is untouched: the control is specific */
  cr_assert(result(v, "plane")->passed);
  tb_verification_free(v);
  tb_table_free(t);
  tb_case_free(c);
}

Test(state_measures, a_drift_out_of_the_plane_fails)
{
  tb_case *c = kepler_case(51.6, ORBIT, state_checks);
  /* 1e-5 m over L0 = 1000 m is 1e-8 L0: ten times the tolerance */
  const kepler_opts o = {51.6 * M_PI / 180, 0, 1e-5, ORBIT, 20};
  tb_table *t = kepler_record(&o);
  tb_verification *v = run(c, t);
  const tb_check_result *r = result(v, "plane");
  cr_log_info("plane offset 1e-5 m: %.3e L0", r->measured);
  cr_assert(fabs(r->measured - 1e-8) <= 1e-10, "measured %.6e, the offset is 1e-8 L0 (to the 1e-10 floor)", r->measured);
  cr_assert(!r->passed);
  tb_verification_free(v);
  tb_table_free(t);
  tb_case_free(c);
}

/* A case whose mu is 1e-6 larger than the record's: the energy evaluated
 * with the case's potential drifts as the bodies separate (the tidal
 * potential and the tidal work scale with mu). The Jacobi integral does not
 * see it here: each body keeps its own radius on a circular orbit, so the
 * potential the case adds, -1e-6 mu/r_i, is constant. */
Test(state_measures, a_record_made_with_another_mu_fails_the_energy_check)
{
  tb_case *c = kepler_case(51.6, ORBIT, state_checks);
  tb_gravity g = tb_case_get(c)->gravity;
  g.mu *= 1 + 1e-6;
  cr_assert_eq(tb_case_set_gravity(c, &g), TB_VERIFY_OK);
  const kepler_opts o = {51.6 * M_PI / 180, 0, 0, ORBIT, 20};
  tb_table *t = kepler_record(&o);
  tb_verification *v = run(c, t);
  const tb_check_result *r = result(v, "energy");
  cr_log_info("mu 1e-6 off: energy %.3e, jacobi %.3e", r->measured, result(v, "jacobi")->measured);
  assert_ge("energy drift", r->measured, 1e-6);
  cr_assert(!r->passed);
  tb_verification_free(v);
  tb_table_free(t);
  tb_case_free(c);
}

/* NaN never passes: a record whose CM velocity is zero has no orbital frame
 * (it used to give NaN axes and a measured 0). */
Test(state_measures, a_record_without_an_orbital_frame_is_refused)
{
  tb_case *c = kepler_case(0.0, ORBIT, state_checks);
  const kepler_opts o = {0, 0, 0, ORBIT, 20};
  tb_table *good = kepler_record(&o);
  tb_table *t = tb_table_create();
  const size_t rows = tb_table_rows(good);
  double *zero = calloc(rows, sizeof *zero);
  for (size_t j = 0; j < tb_table_columns(good); j++) {
    const char *name = tb_table_column_name(good, j);
    const bool v = !strcmp(name, "cm.vx") || !strcmp(name, "cm.vy") || !strcmp(name, "cm.vz");
    tb_table_add_column(t, name, v ? zero : tb_table_column(good, name), rows);
  }
  tb_table_set_meta(t, "case", "kepler");
  tb_verification *ver = tb_verification_create();
  cr_assert_eq(tb_verification_run(ver, c, t), TB_VERIFY_ERECORD);
  cr_assert_str_eq(tb_verification_error(ver),
                   "(arrays): cm.vx: the CM's velocity is zero or along its position: the orbital frame is undefined");
  free(zero);
  tb_verification_free(ver);
  tb_table_free(t);
  tb_table_free(good);
  tb_case_free(c);
}

/* ---- spectral measures on synthetic lines ---- */

/* A case with one check on a 1 km dumbbell of two 1000 kg masses (or, for
 * the damped line, the soft damped tether of dissipation-monotone). */
static tb_case *line_case_on(const char *check, double t_end, double dt, const char *bodies, const char *tether)
{
  char text[2048];
  snprintf(text, sizeof text,
           "id: lines\n"
           "gravity: {mu: 3.986004418e+14, Re: 6378137.0}\n"
           "orbit: {radius: %.17g}\n"
           "bodies: %s\n"
           "tether: %s\n"
           "run: {t_end: %.1f, dt_out: %.1f}\n"
           "checks:\n  - %s\n",
           R0, bodies, tether, t_end, dt, check);
  return parse(text);
}

static tb_case *line_case(const char *check, double t_end, double dt)
{
  return line_case_on(check, t_end, dt, "[{name: lower, mass: 1000}, {name: upper, mass: 1000}]",
                      "[{name: tether, length: 1000, EA: 6.69e+6}]");
}

static tb_table *line_record(double t_end, double dt, double (*x)(double t, const void *p), const void *p,
                             const char *column)
{
  const size_t rows = (size_t)floor(t_end / dt + 1e-9) + 1;
  double *t = malloc(rows * sizeof *t), *y = malloc(rows * sizeof *y);
  for (size_t k = 0; k < rows; k++) t[k] = (double)k * dt, y[k] = x(t[k], p);
  tb_table *tab = tb_table_create();
  cr_assert_eq(tb_table_add_column(tab, "t", t, rows), TB_COMPARE_OK);
  cr_assert_eq(tb_table_add_column(tab, column, y, rows), TB_COMPARE_OK, "%s", tb_table_error(tab));
  tb_table_set_meta(tab, "case", "lines");
  free(t);
  free(y);
  return tab;
}

typedef struct {
  double A, w, phase, decay, mean;
} tone;

static double tone_at(double t, const void *p)
{
  const tone *q = p;
  return q->mean + q->A * exp(-q->decay * t) * cos(q->w * t + q->phase);
}

/* The engine's own expected value of a check (what the unperturbed record reproduces). */
static double expected_of(const tb_case *c, const char *column, double t_end, double dt)
{
  /* any line: the expected value does not depend on the record */
  const tone probe = {1e-4, 2e-3, 0, 0, 0};
  tb_table *t = line_record(t_end, dt, tone_at, &probe, column);
  tb_verification *v = tb_verification_create();
  tb_verification_run(v, c, t);
  const double e = tb_verification_count(v) ? tb_verification_result(v, 0)->expected : NAN;
  tb_verification_free(v);
  tb_table_free(t);
  return e;
}

Test(spectral_measures, frequency_of_a_tone_and_its_control)
{
  const double T = 10 * ORBIT, dt = 20;
  tb_case *c = line_case("{name: f, measure: frequency, column: line.theta, expected: elastic-dumbbell.omega_libration, "
                         "tolerance: 1.0e-8, reason: r}",
                         T, dt);
  tb_table *probe = line_record(T, dt, tone_at, &(tone){1e-4, 2e-3, 0.3, 0, 0}, "line.theta");
  tb_verification *v = run(c, probe);
  const double w = tb_verification_result(v, 0)->expected;
  tb_verification_free(v);
  tb_table_free(probe);
  /* exactly the predicted frequency: passes, measured to ~1e-13 (10 cycles of noise-free data) */
  tone q = {1e-4, w, 0.3, 0, 0};
  tb_table *t = line_record(T, dt, tone_at, &q, "line.theta");
  v = run(c, t);
  const tb_check_result *r = result(v, "f");
  cr_log_info("frequency: rel. error %.3e", r->rel_error);
  assert_le("rel. error", r->rel_error, 1e-11);
  cr_assert(r->passed);
  tb_verification_free(v);
  tb_table_free(t);
  /* 2e-8 off, twice the tolerance: fails, and the error is what it was made */
  q.w = w * (1 + 2e-8);
  t = line_record(T, dt, tone_at, &q, "line.theta");
  v = run(c, t);
  r = result(v, "f");
  cr_assert(fabs(r->rel_error - 2e-8) <= 1e-11, "rel. error %.6e, made 2e-8", r->rel_error);
  cr_assert(!r->passed);
  cr_assert(strstr(r->hint, "restoring forces") != NULL, "the failure says what to look at: %s", r->hint);
  tb_verification_free(v);
  tb_table_free(t);
  tb_case_free(c);
}

Test(spectral_measures, amplitude_and_its_control)
{
  const double T = 10 * ORBIT, dt = 20;
  /* eccentric-pitch: amplitude e at the mean motion */
  char text[2048];
  snprintf(text, sizeof text,
           "id: lines\n"
           "gravity: {mu: 3.986004418e+14, Re: 6378137.0}\n"
           "orbit: {radius: %.17g, eccentricity: 0.001}\n"
           "bodies: [{name: lower, mass: 1000}, {name: upper, mass: 1000}]\n"
           "tether: [{name: tether, length: 1000, EA: 6.69e+6}]\n"
           "run: {t_end: %.1f, dt_out: %.1f}\n"
           "checks:\n  - {name: a, measure: amplitude, column: line.theta, expected: eccentric-pitch.amplitude, "
           "tolerance: 1.0e-6, reason: r}\n",
           R0, T, dt);
  tb_case *c = parse(text);
  const double n = sqrt(MU / pow(R0 / 0.999, 3));
  tone q = {0.001, n, 0.0, 0, 0};
  tb_table *t = line_record(T, dt, tone_at, &q, "line.theta");
  tb_verification *v = run(c, t);
  const tb_check_result *r = result(v, "a");
  cr_assert_eq(r->expected, 0.001);
  assert_le("rel. error", r->rel_error, 1e-11);
  cr_assert(r->passed);
  tb_verification_free(v);
  tb_table_free(t);
  q.A = 0.001 * (1 + 3e-6);
  t = line_record(T, dt, tone_at, &q, "line.theta");
  v = run(c, t);
  r = result(v, "a");
  cr_assert(fabs(r->rel_error - 3e-6) <= 1e-11, "rel. error %.6e, made 3e-6", r->rel_error);
  cr_assert(!r->passed);
  tb_verification_free(v);
  tb_table_free(t);
  tb_case_free(c);
}

Test(spectral_measures, decay_rate_and_its_control)
{
  const double T = 4 * ORBIT, dt = 10;
  tb_case *c = line_case_on("{name: d, measure: decay-rate, column: tether.length, expected: "
                            "damped-dumbbell.decay_longitudinal, tolerance: 1.0e-6, reason: r}",
                            T, dt, "[{name: lower, mass: 500}, {name: upper, mass: 500}]",
                            "[{name: tether, length: 20.0e+3, EA: 669, damping: 2000}]");
  /* the expected rate and frequency, from the engine's own evaluation */
  tb_table *probe = line_record(T, dt, tone_at, &(tone){1, 0.01, 0, 1e-4, 1000}, "tether.length");
  tb_verification *v = tb_verification_create();
  cr_assert_eq(tb_verification_run(v, c, probe), TB_VERIFY_OK, "%s", tb_verification_error(v));
  const double s = tb_verification_result(v, 0)->expected;
  tb_verification_free(v);
  tb_table_free(probe);
  double keys[TB_SOLUTION_MAX_KEYS];
  unsigned char given[TB_SOLUTION_MAX_KEYS];
  const tb_solution *sol = tb_solution_find("damped-dumbbell");
  cr_assert_eq(tb_solution_keys_of_case(sol, c, keys, NULL, 0), TB_VERIFY_OK);
  for (int k = 0; k < sol->nkeys; k++) given[k] = !isnan(keys[k]);
  tb_solution_result sr;
  cr_assert_eq(tb_solution_evaluate(sol, keys, given, &sr), TB_VERIFY_OK);
  cr_assert_eq(sr.outputs[0].v[0], s, "the check's expected value is the solution's");
  const double w = sr.outputs[1].v[0];
  /* a clean decaying line: the two halves give exactly s */
  tone q = {100, w, 0.2, s, 20600};
  tb_table *t = line_record(T, dt, tone_at, &q, "tether.length");
  v = run(c, t);
  const tb_check_result *r = result(v, "d");
  cr_log_info("decay: rel. error %.3e", r->rel_error);
  /* a constant-amplitude line fitted to a decaying one, in each half: the
   * biases cancel in the ratio to ~1e-9 (mean 2e4, 54 samples a cycle) */
  assert_le("rel. error", r->rel_error, 1e-8);
  cr_assert(r->passed);
  tb_verification_free(v);
  tb_table_free(t);
  /* decaying 5e-6 faster: fails */
  q.decay = s * (1 + 5e-6);
  t = line_record(T, dt, tone_at, &q, "tether.length");
  v = run(c, t);
  r = result(v, "d");
  cr_assert(fabs(r->rel_error - 5e-6) <= 1e-8, "rel. error %.6e, made 5e-6", r->rel_error);
  cr_assert(!r->passed);
  tb_verification_free(v);
  tb_table_free(t);
  tb_case_free(c);
}

/* max-deviation against the libration-coupling series */
static double coupling_at(double t, const void *p)
{
  const double *scale = p;
  const double n = sqrt(MU / (R0 * R0 * R0)), phi0 = 0.01;
  return *scale * (2 * phi0 * phi0 / 13) * (sin(4 * n * t) - 4 / sqrt(3.0) * sin(sqrt(3.0) * n * t));
}

/* A 1 km dumbbell librating out of plane (0.01 rad), checked by one
 * max-deviation check `dev` against the libration-coupling series. */
static tb_case *coupling_case(double T, double dt, const char *tolerance)
{
  char text[2048];
  snprintf(text, sizeof text,
           "id: lines\n"
           "gravity: {mu: 3.986004418e+14, Re: 6378137.0}\n"
           "orbit: {radius: %.17g}\n"
           "bodies: [{name: lower, mass: 1000}, {name: upper, mass: 1000}]\n"
           "tether: [{name: tether, length: 1000, EA: 6.69e+6}]\n"
           "initial: {out_of_plane: 0.01}\n"
           "run: {t_end: %.1f, dt_out: %.1f}\n"
           "checks:\n  - {name: dev, measure: max-deviation, column: line.theta, expected: libration-coupling.theta, "
           "tolerance: %s, reason: r}\n",
           R0, T, dt, tolerance);
  return parse(text);
}

Test(series_measures, max_deviation_and_its_control)
{
  const double T = 5 * ORBIT, dt = 10;
  tb_case *c = coupling_case(T, dt, "1.0e-6");
  double scale = 1;
  tb_table *t = line_record(T, dt, coupling_at, &scale, "line.theta");
  tb_verification *v = run(c, t);
  const tb_check_result *r = result(v, "dev");
  /* the same formula: rounding only */
  assert_le("deviation", r->measured, 1e-14);
  cr_assert(r->passed);
  tb_verification_free(v);
  tb_table_free(t);
  scale = 1 + 2e-6;
  t = line_record(T, dt, coupling_at, &scale, "line.theta");
  v = run(c, t);
  r = result(v, "dev");
  cr_assert(fabs(r->measured - 2e-6) <= 1e-12, "deviation %.6e, made 2e-6", r->measured);
  cr_assert(!r->passed);
  tb_verification_free(v);
  tb_table_free(t);
  tb_case_free(c);
}

/* ---- what validate requires of a record ---- */

static tb_table *short_copy(const tb_table *src, size_t rows, const char *case_id, double t_shift)
{
  tb_table *t = tb_table_create();
  double *buf = malloc(rows * sizeof *buf);
  for (size_t j = 0; j < tb_table_columns(src); j++) {
    const char *name = tb_table_column_name(src, j);
    memcpy(buf, tb_table_column(src, name), rows * sizeof *buf);
    if (j == 0)
      for (size_t k = 0; k < rows; k++) buf[k] += t_shift;
    tb_table_add_column(t, name, buf, rows);
  }
  free(buf);
  if (case_id) tb_table_set_meta(t, "case", case_id);
  return t;
}

Test(record_rules, case_id_run_length_and_start)
{
  const double T = 54320, dt = 20; /* a multiple of 40 s, for the coarse record below */
  tb_case *c = line_case("{name: f, measure: frequency, column: line.theta, expected: elastic-dumbbell.omega_libration, "
                         "tolerance: 1.0e-6, reason: r}",
                         T, dt);
  const double w = expected_of(c, "line.theta", T, dt);
  const tone q = {1e-4, w, 0.3, 0, 0};
  tb_table *full = line_record(T, dt, tone_at, &q, "line.theta");
  tb_verification *v = tb_verification_create();
  /* the whole record passes */
  cr_assert_eq(tb_verification_run(v, c, full), TB_VERIFY_OK, "%s", tb_verification_error(v));
  cr_assert(tb_verification_passed(v));
  /* a record for another case */
  tb_table *other = short_copy(full, tb_table_rows(full), "libration-in-tss", 0);
  cr_assert_eq(tb_verification_run(v, c, other), TB_VERIFY_ERECORD);
  cr_assert_str_eq(tb_verification_error(v), "(arrays): case: the file is for case 'libration-in-tss', not 'lines'");
  /* no case at all */
  tb_table *anon = short_copy(full, tb_table_rows(full), NULL, 0);
  cr_assert_eq(tb_verification_run(v, c, anon), TB_VERIFY_ERECORD);
  cr_assert_str_eq(tb_verification_error(v),
                   "(arrays): case: the metadata line '# case: lines' is missing (docs/output-format.md)");
  /* 2000 s of a 54310 s case: refused, saying how long it must be */
  tb_table *brief = short_copy(full, 101, "lines", 0);
  cr_assert_eq(tb_verification_run(v, c, brief), TB_VERIFY_ERECORD);
  cr_assert_str_eq(tb_verification_error(v),
                   "(arrays): t: the record ends at 2000 s; the case runs to 54320 s: its last sample must be at or "
                   "after t_end - dt_out = 54300 s");
  /* starting at 5 s */
  tb_table *late = short_copy(full, tb_table_rows(full), "lines", 5);
  cr_assert_eq(tb_verification_run(v, c, late), TB_VERIFY_ERECORD);
  cr_assert_str_eq(tb_verification_error(v), "(arrays): t: the record starts at 5 s; the case starts at t = 0");
  /* longer than the run: the rows after t_end are not used (same verdict, same number) */
  tb_table *longer = line_record(2 * T, dt, tone_at, &q, "line.theta");
  cr_assert_eq(tb_verification_run(v, c, longer), TB_VERIFY_OK);
  tb_verification *v2 = tb_verification_create();
  cr_assert_eq(tb_verification_run(v2, c, full), TB_VERIFY_OK);
  cr_assert_eq(tb_verification_result(v, 0)->measured, tb_verification_result(v2, 0)->measured);
  /* sampled coarser than the case asks */
  tb_table *coarse = line_record(T, 2 * dt, tone_at, &q, "line.theta");
  cr_assert_eq(tb_verification_run(v, c, coarse), TB_VERIFY_ERECORD);
  cr_assert_str_eq(tb_verification_error(v), "(arrays): t: sampled every 40 s; the case's checks need 20 s or finer");
  tb_verification_free(v);
  tb_verification_free(v2);
  tb_table_free(full);
  tb_table_free(other);
  tb_table_free(anon);
  tb_table_free(brief);
  tb_table_free(late);
  tb_table_free(longer);
  tb_table_free(coarse);
  tb_case_free(c);
}

Test(record_rules, metadata_that_contradicts_the_case_fails)
{
  const double T = 10 * ORBIT, dt = 20;
  tb_case *c = line_case("{name: f, measure: frequency, column: line.theta, expected: elastic-dumbbell.omega_libration, "
                         "tolerance: 1.0e-6, reason: r}",
                         T, dt);
  const tone q = {1e-4, expected_of(c, "line.theta", T, dt), 0.3, 0, 0};
  tb_table *t = line_record(T, dt, tone_at, &q, "line.theta");
  /* agreeing metadata, written as the suite's simulator writes it */
  tb_table_set_meta(t, "mu", "398600441800000");
  tb_table_set_meta(t, "J2", "0");
  tb_table_set_meta(t, "body.lower.mass", "1000");
  tb_verification *v = run(c, t);
  cr_assert(tb_verification_passed(v));
  cr_assert_eq(tb_verification_count(v), 1, "no metadata check when it agrees");
  tb_verification_free(v);
  tb_table_free(t);
  /* J2 rounded to 6 digits in a spherical case, and a wrong mass */
  t = line_record(T, dt, tone_at, &q, "line.theta");
  tb_table_set_meta(t, "J2", "0.00108263");
  tb_table_set_meta(t, "body.upper.mass", "1000.5");
  v = run(c, t);
  cr_assert(!tb_verification_passed(v), "the file simulated another situation");
  const tb_check_result *m = result(v, "metadata");
  cr_assert(!m->passed);
  cr_assert_str_eq(m->hint, "J2 is 0.00108263 in the file, 0 in the case; body.upper.mass is 1000.5 in the file, 1000 in "
                            "the case");
  cr_assert(result(v, "f")->passed, "the other checks still run");
  tb_verification_free(v);
  tb_table_free(t);
  tb_case_free(c);
}

/* A runaway simulation (huge values) fails; it is never passed by a
 * maximum that overflows or a ratio that becomes NaN. */
Test(record_rules, a_runaway_record_fails)
{
  const double T = 10 * ORBIT, dt = 20;
  tb_case *c = coupling_case(T, dt, "1.0e+3");
  double scale = 1e300;
  tb_table *t = line_record(T, dt, coupling_at, &scale, "line.theta");
  tb_verification *v = run(c, t);
  const tb_check_result *r = result(v, "dev");
  cr_assert(!r->passed, "measured %g against a tolerance of 1e3", r->measured);
  tb_verification_free(v);
  tb_table_free(t);
  tb_case_free(c);
}

/* ---- reference outputs ---- */

/* The built-in wg1-out-of-plane reference as a record: the case's history
 * checks (a copy of its two, same id) measure 0 on it, and fail it scaled
 * by 1 + 1e-7 (their control); a record sampled between the reference's
 * rows is compared through the spline; one running past the reference is
 * refused. */
/* wg1-out-of-plane as written out, with one check: line.theta against its
 * reference to 1.7e-8 (the reference's rows: t_end, dt). */
static tb_case *wg1_theta_case(double t_end, double dt)
{
  char yaml[2048];
  snprintf(yaml, sizeof yaml,
           "id: wg1-out-of-plane\n"
           "gravity: {mu: 3.986004418e+14, Re: 6378137.0, J2: 1.08262668e-3}\n"
           "orbit: {altitude: 300.0e+3, inclination_deg: 28.5}\n"
           "bodies: [{name: orbiter, mass: 1.0e+5}, {name: subsatellite, mass: 500}]\n"
           "tether: [{name: tether, length: 20.0e+3, EA: 6.0e+4}]\n"
           "initial: {out_of_plane_deg: 30, unstretched: true}\n"
           "run: {t_end: %.17g, dt_out: %.17g}\n"
           "checks:\n  - {name: theta_history, measure: max-deviation, column: line.theta, expected: reference, "
           "tolerance: 1.7e-8, reason: r}\n",
           t_end, dt);
  tb_case *c = parse(yaml);
  return c;
}

Test(series_measures, reference_history_and_its_control)
{
  const char *text = tb_case_reference("wg1-out-of-plane");
  cr_assert_not_null(text, "wg1-out-of-plane has no compiled-in reference");
  cr_assert_null(tb_case_reference("libration-in-1km"));
  tb_table *ref = tb_table_create();
  cr_assert_eq(tb_table_parse(ref, "ref.csv", text, strlen(text)), TB_COMPARE_OK, "%s", tb_table_error(ref));
  const size_t rows = tb_table_rows(ref);
  const double *t = tb_table_column(ref, "t"), *theta = tb_table_column(ref, "line.theta");
  cr_assert(t && theta && rows > 1000);
  const double t_end = t[rows - 1], dt = t[1] - t[0];
  tb_case *c = wg1_theta_case(t_end, dt);
  tb_table *rec = tb_table_create();
  tb_table_add_column(rec, "t", t, rows);
  tb_table_add_column(rec, "line.theta", theta, rows);
  tb_table_set_meta(rec, "case", "wg1-out-of-plane");
  tb_verification *v = run(c, rec);
  const tb_check_result *r = result(v, "theta_history");
  /* the reference itself, row by row: the spline is exact at its knots */
  assert_le("deviation of the reference from itself", r->measured, 1e-15);
  cr_assert(r->passed);
  tb_verification_free(v);
  tb_table_free(rec);
  /* the control: amplitude 1 + 1e-7 */
  double *scaled = malloc(rows * sizeof *scaled);
  for (size_t i = 0; i < rows; i++) scaled[i] = theta[i] * (1 + 1e-7);
  rec = tb_table_create();
  tb_table_add_column(rec, "t", t, rows);
  tb_table_add_column(rec, "line.theta", scaled, rows);
  tb_table_set_meta(rec, "case", "wg1-out-of-plane");
  v = run(c, rec);
  r = result(v, "theta_history");
  cr_assert(fabs(r->measured - 1e-7) <= 1e-12, "deviation %.6e, made 1e-7", r->measured);
  cr_assert(!r->passed);
  tb_verification_free(v);
  tb_table_free(rec);
  free(scaled);
  tb_table_free(ref);
  tb_case_free(c);
}

static tb_table *two_column_reference(const double *x, size_t rows, const char *estimate)
{
  double *t = malloc(rows * sizeof *t);
  for (size_t i = 0; i < rows; i++) t[i] = 5.0 * (double)i;
  tb_table *a = tb_table_create();
  tb_table_add_column(a, "t", t, rows);
  tb_table_add_column(a, "x", x, rows);
  if (estimate) tb_table_set_meta(a, "error_estimate.x", estimate);
  free(t);
  return a;
}

/* Two outputs agree when they differ by no more than the sum of their error
 * estimates; a difference just above it disagrees; a missing estimate or
 * other rows are refused. */
Test(reference, agreement_within_the_error_estimates)
{
  enum { N = 50 };
  double x[N], y[N], z[N];
  for (int i = 0; i < N; i++) {
    x[i] = sin(0.1 * i);
    y[i] = x[i] + (i == 20 ? 1.9e-6 : 0.0); /* max |x| is sin(1.6) = 0.9996 */
    z[i] = x[i] + (i == 20 ? 2.1e-6 : 0.0);
  }
  tb_table *a = two_column_reference(x, N, "1.0e-6"), *b = two_column_reference(y, N, "1.0e-6"),
           *c = two_column_reference(z, N, "1.0e-6"), *bare = two_column_reference(y, N, NULL),
           *shorter = two_column_reference(y, N - 1, "1.0e-6");
  char report[512];
  cr_assert_eq(tb_reference_agree(a, b, report, sizeof report), 1, "%s", report);
  cr_assert_eq(tb_reference_agree(a, c, report, sizeof report), 0, "%s", report);
  cr_assert(strstr(report, "x: differ by 2.1e-06, error estimates 1e-06 + 1e-06: DISAGREE"), "%s", report);
  cr_assert_eq(tb_reference_agree(a, bare, report, sizeof report), TB_VERIFY_ERECORD);
  cr_assert_str_eq(report, "x: no error_estimate metadata");
  cr_assert_eq(tb_reference_agree(a, shorter, report, sizeof report), TB_VERIFY_ERECORD);
  tb_table_free(a);
  tb_table_free(b);
  tb_table_free(c);
  tb_table_free(bare);
  tb_table_free(shorter);
}

/* ---- the peak measures' refinement (tb_column_peak) ---- */

/* A carrier of period 81 s (the bobbing of the Working Group's tether)
 * under a slow envelope whose top is at 812.5 s, a carrier peak halfway
 * between two 5 s rows: its rows are 1.9 % low there, while other
 * carrier peaks fall nearly on a row. */
static double enveloped(double t)
{
  const double w = 2 * M_PI / 81.0, W = 2 * M_PI / 2000.0;
  return 50.0 * (1.0 + 1e-3 * cos(W * (t - 812.5))) * cos(w * (t - 2.5));
}

Test(peak_measures, the_highest_peak_between_rows_is_found)
{
  enum { N = 1087 }; /* 5430 s every 5 s */
  double t[N], x[N];
  size_t top = 0;
  for (size_t i = 0; i < N; i++) {
    t[i] = 5.0 * (double)i;
    x[i] = enveloped(t[i]);
    if (x[i] > x[top]) top = i;
  }
  double value, when;
  cr_assert_eq(tb_column_peak(t, x, N, &value, &when), TB_VERIFY_OK);
  const double exact = 50.0 * 1.001; /* at 812.5 s, where the envelope and the carrier peak together */
  cr_log_info("peak: value - exact = %.3e (relative %.2e), time - 812.5 = %.3e s; highest row at %g s",
              value - exact, (value - exact) / exact, when - 812.5, t[top]);
  /* negative control: the highest row is next to another carrier peak, so
   * refining only around it would miss the peak */
  cr_assert(fabs(t[top] - 812.5) > 40.0, "highest row at %g s", t[top]);
  /* degree-7 interpolation halfway between rows: (omega h)^8 (105/16)^2 /
   * 8! = 1.07e-3 (omega h)^8 = 5.4e-7 of the amplitude at omega h = 0.39
   * (measured 5.3e-7); 1e-6 */
  cr_assert(fabs(value - exact) < 1e-6 * exact, "value %.15g exact %.15g", value, exact);
  /* the time: the slope's interpolation error over the curvature, about
   * that relative error over omega = 7e-6 s (measured 5.9e-7 s: the rows
   * are symmetric about this peak) */
  cr_assert(fabs(when - 812.5) < 7e-6, "time %.12g", when);

  /* a peak on a row, or at an end, is that row */
  double ramp[N];
  for (size_t i = 0; i < N; i++) ramp[i] = (double)i;
  cr_assert_eq(tb_column_peak(t, ramp, N, &value, &when), TB_VERIFY_OK);
  cr_assert(value == N - 1 && when == t[N - 1]);
  /* a value that is not finite: no peak */
  x[500] = NAN;
  cr_assert_eq(tb_column_peak(t, x, N, &value, &when), TB_VERIFY_OK);
  cr_assert(isnan(value) && isnan(when));
  cr_assert_eq(tb_column_peak(t, x, 7, &value, &when), TB_VERIFY_EINVAL);
}


/* ---- the slack-intervals rule (tb_column_slack_intervals) ---- */

/* A tension-only tether's tension max(0, A (cos w t - c)): zero where
 * cos w t < c, the crossings at +-acos(c)/w + 2 pi k/w. */
static double tension_only(double t, double w, double c) { return fmax(0.0, 40.0 * (cos(w * t) - c)); }

Test(slack_measure, the_crossings_of_a_clipped_cosine)
{
  /* the 97 s cycle of wg3-impulse-slack, the tension zero 44 % of it */
  const double w = 2 * M_PI / 97.0, c = cos(0.56 * M_PI);
  enum { N = 2000 };
  double t[N], x[N];
  for (int h = 0; h < 2; h++) {
    const double dt = h ? 1.0 : 0.5;
    for (size_t i = 0; i < N; i++) t[i] = 0.3 + dt * (double)i, x[i] = tension_only(t[i], w, c);
    double s[64], e[64];
    size_t n;
    cr_assert_eq(tb_column_slack_intervals(t, x, N, s, e, 64, &n), TB_VERIFY_OK);
    /* periods wholly inside t[0] .. t[N-1]: every slack phase */
    const double a = acos(c) / w, P = 2 * M_PI / w;
    size_t expected = 0;
    for (int k = 0; a + k * P < t[N - 1]; k++) expected++;
    cr_assert_eq(n, expected, "dt %g: %zu intervals, %zu expected", dt, n, expected);
    double worst = 0;
    for (size_t k = 0; k < n; k++) {
      const double s0 = a + (double)k * P, e0 = P - a + (double)k * P;
      cr_assert(s[k] < e[k]);
      if (e0 > t[N - 1]) { /* open at the record's end: its last row's time */
        cr_assert(k == n - 1 && e[k] == t[N - 1]);
        worst = fmax(worst, fabs(s[k] - s0));
        continue;
      }
      worst = fmax(worst, fmax(fabs(s[k] - s0), fabs(e[k] - e0)));
    }
    /* the straight line through the two taut rows next to a crossing errs
     * by (x''/2x') d (d + h) to leading order, d the crossing's distance
     * from the nearer row: at most h^2 w |cot w t0| at d = h, w t0 = 0.56
     * pi (0.0031 s at 0.5 s, 0.012 s at 1 s; measured 2.3e-3 and 6.7e-3 s
     * over these 22 and 42 crossings); a rule taking the first slack row's time would err by
     * up to h */
    const double bound = dt * dt * w * fabs(cos(0.56 * M_PI) / sin(0.56 * M_PI));
    cr_log_info("dt %g: %zu intervals, largest error %.3e s (leading-order bound %.3e s)", dt, n, worst, bound);
    cr_assert_leq(worst, 1.0 * bound, "dt %g: %.3e s", dt, worst);
    cr_assert_geq(worst, 0.25 * bound, "dt %g: the rule's error is of the size its bound says (%.3e s)", dt, worst);
  }
  /* count only, with max 0 */
  size_t n;
  cr_assert_eq(tb_column_slack_intervals(t, x, N, NULL, NULL, 0, &n), TB_VERIFY_OK);
  cr_assert_gt(n, 0);
  cr_assert_eq(tb_column_slack_intervals(t, x, 1, NULL, NULL, 0, &n), TB_VERIFY_EINVAL);
}

Test(slack_measure, edges_and_what_is_not_slack)
{
  const double t[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  double s[4], e[4];
  size_t n;
  /* slack from the first row, and open at the last: the rows' own times */
  const double open[] = {0, 0, 2, 4, 6, 4, 2, 0, 0, 0};
  cr_assert_eq(tb_column_slack_intervals(t, open, 10, s, e, 4, &n), TB_VERIFY_OK);
  cr_assert_eq(n, 2);
  /* the first ends on the line through rows 2 and 3 (zero at 1.0); the
   * second starts on the line through rows 5 and 6 (zero at 7.0) */
  cr_assert(s[0] == 0 && e[0] == 1.0 && s[1] == 7.0 && e[1] == 9, "%g %g %g %g", s[0], e[0], s[1], e[1]);
  /* the line through rows 1 (3 N) and 2 (1 N) falls to zero at 2.5, inside
   * 2 .. 3; rows 5 (0.1 N) and 6 (10 N) rise from zero at 5 - 0.1/9.9 */
  const double lines[] = {5, 3, 1, 0, 0, 0.1, 10, 20, 30, 40};
  cr_assert_eq(tb_column_slack_intervals(t, lines, 10, s, e, 4, &n), TB_VERIFY_OK);
  cr_assert_eq(n, 1);
  cr_assert_float_eq(s[0], 2.5, 1e-15);
  cr_assert_float_eq(e[0], 5.0 - 0.1 / 9.9, 1e-15);
  /* a line that crosses beyond the span is held to it: rows 1 and 2 (9.9,
   * 9.8 N) reach zero at 100 s, held to the first slack row (3); rows 5
   * and 6 (1, 1.0001 N) at -9995 s, held to the last slack row (4) */
  const double held[] = {10, 9.9, 9.8, 0, 0, 1, 1.0001, 20, 30, 40};
  cr_assert_eq(tb_column_slack_intervals(t, held, 10, s, e, 4, &n), TB_VERIFY_OK);
  cr_assert_eq(n, 1);
  cr_assert(s[0] == 3.0 && e[0] == 4.0, "%g %g", s[0], e[0]);
  /* one taut row only (row 2), or a line rising towards the slack rows
   * (rows 7, 8: 2 N, 3 N before row 9): the middle of the span */
  const double lone[] = {0, 0, 3, 0, 0, 1, 2, 2, 3, 0};
  cr_assert_eq(tb_column_slack_intervals(t, lone, 10, s, e, 4, &n), TB_VERIFY_OK);
  cr_assert_eq(n, 3);
  cr_assert(e[0] == 1.5 && s[1] == 2.5 && e[1] == 4.0 && s[2] == 8.5 && e[2] == 9.0, "%g %g %g %g %g", e[0], s[1],
            e[1], s[2], e[2]);
  /* negative tension is a push, not slack: no interval */
  const double push[] = {5, 3, 1, -1, -3, -1, 1, 3, 5, 7};
  cr_assert_eq(tb_column_slack_intervals(t, push, 10, s, e, 4, &n), TB_VERIFY_OK);
  cr_assert_eq(n, 0);
  /* more intervals than room: all counted, the first max written */
  const double many[] = {0, 1, 0, 1, 0, 1, 0, 1, 0, 1};
  cr_assert_eq(tb_column_slack_intervals(t, many, 10, s, e, 2, &n), TB_VERIFY_OK);
  cr_assert_eq(n, 5);
}

/* ---- the windowed measures: mean, slope, mean-change, max-change, band-amplitude, band-jump, crossing-time ---- */

typedef struct {
  double step, step_time;   /* a change of `step` m from step_time on */
  double A, P;              /* a ripple A cos(2 pi t / P) from the start */
  double B, Q;              /* and another, B cos(2 pi t / Q) */
  double ramp, ramp_end;    /* a ramp of `ramp` m over [0, ramp_end] */
} changes;

static double changes_at(double t, const void *p)
{
  const changes *q = p;
  double x = 1000.0 + (t >= q->step_time ? q->step : 0);
  if (q->P > 0) x += q->A * (cos(2 * M_PI * t / q->P) - 1);
  if (q->Q > 0) x += q->B * (cos(2 * M_PI * t / q->Q) - 1);
  if (q->ramp_end > 0) x += q->ramp * fmin(t, q->ramp_end) / q->ramp_end;
  return x;
}

static const tb_check_result *windowed(const char *check, const changes *q, tb_verification **v, tb_case **c)
{
  *c = line_case(check, 6000, 5);
  tb_table *t = line_record(6000, 5, changes_at, q, "tether.length");
  *v = run(*c, t);
  tb_table_free(t);
  return tb_verification_result(*v, 0);
}

Test(windowed_measures, mean_change_of_a_step_with_a_ripple_and_its_control)
{
  const char *check = "{name: travel, measure: mean-change, column: tether.length, window: {from: 2000, to: 2600}, "
                      "expected: 10, tolerance: 1.0e-2, reason: r}";
  /* 10 m from t = 1000 s, a 5 cm ripple of 600 s: one whole period in the window averages to its offset -A */
  changes q = {.step = 10, .step_time = 1000, .A = 0.05, .P = 600};
  tb_verification *v;
  tb_case *c;
  const tb_check_result *r = windowed(check, &q, &v, &c);
  /* trapezoids over whole periods of uniform samples: exact to rounding */
  cr_assert(fabs(r->measured - (10 - 0.05)) < 1e-10, "mean %.15g", r->measured);
  cr_assert_float_eq(r->expected, 10.0, 0);
  cr_assert(r->passed, "rel %.3g", r->rel_error);
  tb_verification_free(v);
  tb_case_free(c);
  /* control: the step 1.5 % long */
  q.step = 10.15 + 0.05;
  r = windowed(check, &q, &v, &c);
  cr_assert(!r->passed, "a travel 1.5 %% long passes: rel %.3g", r->rel_error);
  tb_verification_free(v);
  tb_case_free(c);
}

Test(windowed_measures, mean_of_a_column_with_a_ripple_and_its_control)
{
  /* the column itself (1000 m + 10 m from 1000 s), not its change: mean subtracts nothing */
  const char *check = "{name: level, measure: mean, column: tether.length, window: {from: 2000, to: 2600}, "
                      "expected: 1010, tolerance: 1.0e-4, reason: r}";
  changes q = {.step = 10, .step_time = 1000, .A = 0.05, .P = 600};
  tb_verification *v;
  tb_case *c;
  const tb_check_result *r = windowed(check, &q, &v, &c);
  /* whole periods of uniform samples: the ripple averages to its offset -A, exactly to rounding */
  cr_assert(fabs(r->measured - (1010 - 0.05)) < 1e-10, "mean %.15g", r->measured);
  cr_assert_float_eq(r->expected, 1010.0, 0);
  cr_assert(r->passed, "rel %.3g", r->rel_error);
  tb_verification_free(v);
  tb_case_free(c);
  /* control: the level 0.2 m (2e-4) higher: 1.5e-4 off with the ripple's offset -0.05 m */
  q.step = 10.2;
  r = windowed(check, &q, &v, &c);
  cr_assert(!r->passed, "a level 0.2 m high passes: rel %.3g", r->rel_error);
  tb_verification_free(v);
  tb_case_free(c);
  /* a window from t = 0 reads the same as mean-change plus column(0) */
  const char *whole = "{name: level, measure: mean, column: tether.length, window: {from: 0, to: 6000}, "
                      "expected: 1000, tolerance: 1.0, reason: r}";
  const char *change = "{name: level, measure: mean-change, column: tether.length, window: {from: 0, to: 6000}, "
                       "expected: 1, tolerance: 1.0e+3, reason: r}";
  q.step = 10;
  r = windowed(whole, &q, &v, &c);
  const double m = r->measured;
  tb_verification_free(v);
  tb_case_free(c);
  r = windowed(change, &q, &v, &c);
  cr_assert(fabs(m - 1000 - r->measured) < 1e-9, "mean %.15g, mean-change %.15g", m, r->measured);
  tb_verification_free(v);
  tb_case_free(c);
}

Test(windowed_measures, max_change_against_a_bound_and_its_control)
{
  const char *check = "{name: calm, measure: max-change, column: tether.length, expected: zero, tolerance: 1.0e-3, "
                      "reason: r}";
  /* A (cos - 1) swings from 0 to -2A: its largest change 2A, reached on a row (P a multiple of 2 dt) */
  changes q = {.A = 4.0e-4, .P = 500};
  tb_verification *v;
  tb_case *c;
  const tb_check_result *r = windowed(check, &q, &v, &c);
  cr_assert(fabs(r->measured - 8.0e-4) < 1e-12, "max change %.15g", r->measured);
  cr_assert(r->passed);
  tb_verification_free(v);
  tb_case_free(c);
  q.A = 5.5e-4; /* 1.1e-3: over the bound */
  r = windowed(check, &q, &v, &c);
  cr_assert(!r->passed, "max change %.3g passes a bound of 1e-3", r->measured);
  tb_verification_free(v);
  tb_case_free(c);
}

Test(windowed_measures, band_amplitude_upper_and_lower_bounds_and_their_controls)
{
  /* a 56 s line of 1e-6 beside a 650 s line of 1e-4: the band 50 to 62 s sees
   * the first only (Hann: the 650 s line's leakage there is ~1e-9 of it) */
  const char *upper = "{name: ring, measure: band-amplitude, column: tether.length, window: {from: 1000, to: 6000}, "
                      "band: {from: 50, to: 62}, expected: zero, tolerance: 1.2e-6, reason: r}";
  const char *lower = "{name: ring, measure: band-amplitude, column: tether.length, window: {from: 1000, to: 6000}, "
                      "band: {from: 50, to: 62}, expected: zero, tolerance: 0.8e-6, bound: lower, reason: r}";
  changes q = {.A = 1.0e-6, .P = 56, .B = 1.0e-4, .Q = 650};
  tb_verification *v;
  tb_case *c;
  const tb_check_result *r = windowed(upper, &q, &v, &c);
  /* zero-padded 16 times: a line between bins is read within 1 % */
  cr_assert(fabs(r->measured - 1.0e-6) < 1e-8, "amplitude %.6g of a 1e-6 line", r->measured);
  cr_assert(r->passed);
  tb_verification_free(v);
  tb_case_free(c);
  r = windowed(lower, &q, &v, &c);
  cr_assert(r->passed, "a 1e-6 line fails a lower bound of 8e-7: %.3g", r->measured);
  tb_verification_free(v);
  tb_case_free(c);
  /* controls: the line 1.3 times larger fails the upper bound, 0.7 times the lower */
  q.A = 1.3e-6;
  r = windowed(upper, &q, &v, &c);
  cr_assert(!r->passed, "amplitude %.3g passes 1.2e-6", r->measured);
  tb_verification_free(v);
  tb_case_free(c);
  q.A = 0.7e-6;
  r = windowed(lower, &q, &v, &c);
  cr_assert(!r->passed, "amplitude %.3g passes the lower bound 8e-7", r->measured);
  cr_assert(strstr(r->hint, "below its lower bound"), "%s", r->hint);
  tb_verification_free(v);
  tb_case_free(c);
}

Test(windowed_measures, crossing_time_of_a_ramp_and_its_control)
{
  const char *check = "{name: end, measure: crossing-time, column: tether.length, level: 9.99, expected: 3997, "
                      "tolerance: 2.5e-3, reason: r}";
  /* 10 m over 4000 s: 9.99 m at 3996 s (between rows: the straight line is exact) */
  changes q = {.ramp = 10, .ramp_end = 4000};
  tb_verification *v;
  tb_case *c;
  const tb_check_result *r = windowed(check, &q, &v, &c);
  cr_assert(fabs(r->measured - 3996.0) < 1e-9, "crossing at %.12g s", r->measured);
  cr_assert(r->passed);
  tb_verification_free(v);
  tb_case_free(c);
  /* control: a law 0.5 % slow crosses 19 s late, beyond the 10 s allowed */
  q.ramp_end = 4020;
  r = windowed(check, &q, &v, &c);
  cr_assert(!r->passed, "crossing at %.6g s passes", r->measured);
  tb_verification_free(v);
  tb_case_free(c);
  /* a level never reached: not finite, never passes */
  q.ramp = 5;
  r = windowed(check, &q, &v, &c);
  cr_assert(isnan(r->measured) && !r->passed);
  tb_verification_free(v);
  tb_case_free(c);
}

/* slope: tether.length regressed on tether.tension, a record of both */
typedef struct {
  double k;       /* m per N: the length's dependence on the tension */
  double ripple;  /* m: a ripple of 600 s uncorrelated with the tension's 3000 s swing */
  double swing;   /* N: the tension's swing (0: constant) */
} coupled;

static tb_table *coupled_record(const coupled *q)
{
  const size_t rows = 1201; /* 6000 s every 5 s */
  double t[1201], T[1201], L[1201];
  for (size_t i = 0; i < rows; i++) {
    t[i] = 5.0 * (double)i;
    T[i] = 100 + q->swing * sin(2 * M_PI * t[i] / 3000);
    L[i] = 1000 + q->k * T[i] + q->ripple * cos(2 * M_PI * t[i] / 600);
  }
  tb_table *tab = tb_table_create();
  cr_assert_eq(tb_table_add_column(tab, "t", t, rows), TB_COMPARE_OK);
  cr_assert_eq(tb_table_add_column(tab, "tether.length", L, rows), TB_COMPARE_OK);
  cr_assert_eq(tb_table_add_column(tab, "tether.tension", T, rows), TB_COMPARE_OK);
  tb_table_set_meta(tab, "case", "lines");
  return tab;
}

static const tb_check_result *slope_of(const char *check, const coupled *q, tb_verification **v, tb_case **c)
{
  *c = line_case(check, 6000, 5);
  tb_table *t = coupled_record(q);
  *v = run(*c, t);
  tb_table_free(t);
  return tb_verification_result(*v, 0);
}

Test(windowed_measures, slope_against_another_column_its_sign_and_its_control)
{
  const char *check = "{name: follows, measure: slope, column: tether.length, against: tether.tension, "
                      "window: {from: 0, to: 5995}, expected: -2.0e-3, tolerance: 0.1, reason: r}";
  coupled q = {.k = -2.0e-3, .ripple = 0.01, .swing = 50};
  tb_verification *v;
  tb_case *c;
  const tb_check_result *r = slope_of(check, &q, &v, &c);
  /* 1200 rows, whole periods of both: the ripple is orthogonal to the swing, the slope exact to rounding */
  cr_assert(fabs(r->measured + 2.0e-3) < 1e-12, "slope %.15g", r->measured);
  cr_assert(r->passed, "rel %.3g", r->rel_error);
  tb_verification_free(v);
  tb_case_free(c);
  /* the opposite sign is 2 off; the control: a dependence 0.8 as strong (0.2 off) */
  q.k = 2.0e-3;
  r = slope_of(check, &q, &v, &c);
  cr_assert(!r->passed && fabs(r->rel_error - 2) < 1e-9, "the opposite sign: rel %.3g", r->rel_error);
  tb_verification_free(v);
  tb_case_free(c);
  q.k = -1.6e-3;
  r = slope_of(check, &q, &v, &c);
  cr_assert(!r->passed, "0.8 of the slope passes: rel %.3g", r->rel_error);
  tb_verification_free(v);
  tb_case_free(c);
  /* a constant `against` defines no slope: never passes */
  q.k = -2.0e-3, q.swing = 0;
  r = slope_of(check, &q, &v, &c);
  cr_assert(isnan(r->measured) && !r->passed);
  tb_verification_free(v);
  tb_case_free(c);
}

/* band-jump: a 56 s line whose phase steps at 3000 s, beside a 650 s line as strong and a trend */
typedef struct {
  double A, shift; /* the 56 s line's amplitude; its phase step at 3000 s, rad */
} kicked;

static double kicked_at(double t, const void *p)
{
  const kicked *q = p;
  const double ph = 2 * M_PI * t / 56.2 + (t >= 3000 ? q->shift : 0);
  return 1.0e-3 + 1.0e-9 * t + 1.0e-6 * cos(2 * M_PI * t / 650) + q->A * cos(ph);
}

static const tb_check_result *jump_of(const char *check, const kicked *q, tb_verification **v, tb_case **c)
{
  *c = line_case(check, 6000, 1);
  tb_table *t = line_record(6000, 1, kicked_at, q, "tether.length");
  *v = run(*c, t);
  tb_table_free(t);
  return tb_verification_result(*v, 0);
}

Test(windowed_measures, band_jump_sees_a_kick_that_band_amplitude_does_not)
{
  const char *at = "{name: kick, measure: band-jump, column: tether.length, window: {from: 2600, to: 3400}, "
                   "band: {from: 50, to: 62}, expected: zero, tolerance: 1.0e-6, bound: lower, reason: r}";
  const char *quiet = "{name: calm, measure: band-jump, column: tether.length, window: {from: 1000, to: 1800}, "
                      "band: {from: 50, to: 62}, expected: zero, tolerance: 1.0e-6, reason: r}";
  const char *amp_before = "{name: a, measure: band-amplitude, column: tether.length, window: {from: 2600, to: 3000}, "
                           "band: {from: 50, to: 62}, expected: zero, tolerance: 1, reason: r}";
  const char *amp_after = "{name: a, measure: band-amplitude, column: tether.length, window: {from: 3000, to: 3400}, "
                          "band: {from: 50, to: 62}, expected: zero, tolerance: 1, reason: r}";
  /* a quarter turn: the phasor moves by sqrt(2) A, the amplitude not at all */
  kicked q = {.A = 1.0e-6, .shift = M_PI / 2};
  tb_verification *v;
  tb_case *c;
  const tb_check_result *r = jump_of(at, &q, &v, &c);
  /* the 650 s line leaks into each 400 s half: within 1 % */
  cr_assert(fabs(r->measured - sqrt(2) * 1.0e-6) < 0.014e-6, "jump %.6g of sqrt(2) 1e-6", r->measured);
  cr_assert(r->passed);
  tb_verification_free(v);
  tb_case_free(c);
  r = jump_of(amp_before, &q, &v, &c);
  const double before = r->measured;
  tb_verification_free(v);
  tb_case_free(c);
  r = jump_of(amp_after, &q, &v, &c);
  cr_assert(fabs(r->measured - before) < 0.02e-6, "amplitudes %.4g and %.4g", before, r->measured);
  tb_verification_free(v);
  tb_case_free(c);
  /* no kick in the middle of the window: the phasor holds (the trend and the 650 s line removed) */
  r = jump_of(quiet, &q, &v, &c);
  cr_assert(r->measured < 1e-8 && r->passed, "quiet window: %.3g", r->measured);
  tb_verification_free(v);
  tb_case_free(c);
  /* control: a step of pi/8 moves the phasor by 2 sin(pi/16) A = 0.39 A: below the bound */
  q.shift = M_PI / 8;
  r = jump_of(at, &q, &v, &c);
  cr_assert(!r->passed, "a pi/8 step passes: %.3g", r->measured);
  cr_assert(strstr(r->hint, "below its lower bound"), "%s", r->hint);
  tb_verification_free(v);
  tb_case_free(c);
}

static void refused(const char *check, const char *message)
{
  char text[2048];
  snprintf(text, sizeof text,
           "id: lines\ngravity: {mu: 3.986004418e+14, Re: 6378137.0}\norbit: {radius: 6678137}\n"
           "bodies: [{name: lower, mass: 1000}, {name: upper, mass: 1000}]\n"
           "tether: [{name: tether, length: 1000, EA: 6.69e+6}]\nrun: {t_end: 6000, dt_out: 5}\n"
           "checks:\n  - %s\n", check);
  tb_case *c = tb_case_create();
  cr_assert_eq(tb_case_parse(c, "w.yaml", text, strlen(text)), TB_VERIFY_ECASE, "accepted: %s", check);
  cr_assert_str_eq(tb_case_error(c), message);
  tb_case_free(c);
}

Test(windowed_measures, bad_windows_bands_levels_and_bounds_are_refused)
{
  refused("{name: a, measure: mean-change, column: tether.length, expected: 10, tolerance: 0.01, reason: r}",
          "w.yaml:8: checks[0].window: mean-change needs a window: {from: T0, to: T1}");
  refused("{name: a, measure: mean, column: tether.length, expected: 10, tolerance: 0.01, reason: r}",
          "w.yaml:8: checks[0].window: mean needs a window: {from: T0, to: T1}");
  refused("{name: a, measure: mean, column: tether.length, window: {from: 0, to: 10}, expected: zero, "
          "tolerance: 0.01, reason: r}",
          "w.yaml:8: checks[0].expected: mean cannot compare with 'zero'");
  refused("{name: a, measure: mean, column: tether.length, window: {from: 0, to: 10}, expected: 0, "
          "tolerance: 0.01, reason: r}",
          "w.yaml:8: checks[0].expected: mean against the number 0: its relative error is undefined");
  refused("{name: a, measure: slope, column: tether.length, window: {from: 0, to: 10}, expected: 1, "
          "tolerance: 0.01, reason: r}",
          "w.yaml:8: checks[0].against: slope needs the column it is regressed on: against: COLUMN");
  refused("{name: a, measure: mean, column: tether.length, against: tether.tension, window: {from: 0, to: 10}, "
          "expected: 1, tolerance: 0.01, reason: r}",
          "w.yaml:8: checks[0].against: only slope reads against");
  refused("{name: a, measure: slope, column: tether.length, against: tether.temperature, window: {from: 0, to: 10}, "
          "expected: 1, tolerance: 0.01, reason: r}",
          "w.yaml:8: checks[0].against: 'tether.temperature' is not a column of this case's record");
  refused("{name: a, measure: band-jump, column: tether.length, window: {from: 0, to: 6000}, expected: zero, "
          "tolerance: 0.01, reason: r}",
          "w.yaml:8: checks[0].band: band-jump needs a band of periods: {from: P0, to: P1} s");
  refused("{name: a, measure: mean-change, column: tether.length, window: {from: 10, to: 5}, expected: 10, "
          "tolerance: 0.01, reason: r}",
          "w.yaml:8: checks[0].window: to must be finite and above from");
  refused("{name: a, measure: mean-change, column: tether.length, window: {from: 10, to: 7000}, expected: 10, "
          "tolerance: 0.01, reason: r}",
          "w.yaml:8: checks[0].window: the window ends at 7000 s, after the run's end (6000 s)");
  refused("{name: a, measure: band-amplitude, column: tether.length, window: {from: 0, to: 6000}, expected: zero, "
          "tolerance: 0.01, reason: r}",
          "w.yaml:8: checks[0].band: band-amplitude needs a band of periods: {from: P0, to: P1} s");
  refused("{name: a, measure: max-change, column: tether.length, band: {from: 50, to: 60}, expected: zero, "
          "tolerance: 0.01, reason: r}",
          "w.yaml:8: checks[0].band: only band-amplitude and band-jump read a band");
  refused("{name: a, measure: crossing-time, column: tether.length, expected: 100, tolerance: 0.01, reason: r}",
          "w.yaml:8: checks[0].level: crossing-time needs a level (the column's change)");
  refused("{name: a, measure: max-deviation, column: line.theta, window: {from: 0, to: 10}, "
          "expected: elastic-dumbbell.omega_in, tolerance: 0.01, reason: r}",
          "w.yaml:8: checks[0].window: max-deviation reads the whole record: window, band, level and bound are for "
          "mean, slope, mean-change, max-change, band-amplitude, band-jump and crossing-time");
  refused("{name: a, measure: max-change, column: tether.length, expected: 5, tolerance: 0.01, bound: lower, reason: r}",
          "w.yaml:8: checks[0].bound: a lower bound is the tolerance of a check with expected: zero");
  refused("{name: a, measure: max-change, column: tether.length, expected: zero, tolerance: 0.01, bound: sideways, "
          "reason: r}",
          "w.yaml:8: checks[0].bound: 'sideways' is not upper or lower");
  refused("{name: a, measure: mean-change, column: tether.length, window: {from: 0, to: 10}, expected: 0, "
          "tolerance: 0.01, reason: r}",
          "w.yaml:8: checks[0].expected: mean-change against the number 0: write expected: zero (and the bound as the "
          "tolerance)");
  refused("{name: a, measure: max-change, column: tether.length, expected: 3, tolerance: 0.01, reason: r}",
          "w.yaml:8: checks[0].expected: max-change cannot compare with '3' (it expects zero)");
  refused("{name: a, measure: max-change, column: tether.length, expected: zero, tolerance: 0.01, reason: r, "
          "control: {kind: amplitude, size: -1}}",
          "w.yaml:8: checks[0].control.size: an amplitude control scales by 1 + size: above -1");
}

/* A record that holds every reference row is compared at those rows only;
 * one that lacks a row is compared everywhere through the reference's
 * polynomial (verification.c, holds_reference_rows). */
Test(series_measures, a_finer_record_is_compared_at_the_reference_rows)
{
  const char *text = tb_case_reference("wg1-out-of-plane");
  cr_assert_not_null(text);
  tb_table *ref = tb_table_create();
  cr_assert_eq(tb_table_parse(ref, "ref.csv", text, strlen(text)), TB_COMPARE_OK, "%s", tb_table_error(ref));
  const size_t n = tb_table_rows(ref);
  const double *t = tb_table_column(ref, "t"), *theta = tb_table_column(ref, "line.theta");
  const double t_end = t[n - 1], dt = t[1] - t[0];
  double amp = 0;
  for (size_t i = 0; i < n; i++) amp = fmax(amp, fabs(theta[i]));
  tb_case *c = wg1_theta_case(t_end, dt);
  /* every 2.5 s: the reference's rows, and between them the mean of the
   * neighbours put 1e-3 of the largest value off */
  cr_assert_gt(n, 8);
  const size_t rows = n > 8 ? 2 * n - 1 : 1;
  double *tt = malloc(rows * sizeof *tt), *x = malloc(rows * sizeof *x), *diff = malloc(rows * sizeof *diff);
  for (size_t i = 0; i < n; i++) {
    tt[2 * i] = t[i], x[2 * i] = theta[i];
    if (i + 1 < n) tt[2 * i + 1] = 0.5 * (t[i] + t[i + 1]), x[2 * i + 1] = 0.5 * (theta[i] + theta[i + 1]) + 1e-3 * amp;
  }
  for (int drop = 0; drop < 2; drop++) {
    /* drop = 1: the row at t[100] left out, so the record no longer holds every reference row */
    size_t m = 0;
    double *t2 = malloc(rows * sizeof *t2), *x2 = malloc(rows * sizeof *x2);
    for (size_t i = 0; i < rows; i++)
      if (!(drop && i == 200)) t2[m] = tt[i], x2[m++] = x[i];
    tb_table *rec = tb_table_create();
    tb_table_add_column(rec, "t", t2, m);
    tb_table_add_column(rec, "line.theta", x2, m);
    tb_table_set_meta(rec, "case", "wg1-out-of-plane");
    tb_verification *v = run(c, rec);
    const tb_check_result *r = result(v, "theta_history");
    cr_assert_eq(tb_reference_difference("wg1-out-of-plane", "line.theta", t2, x2, m, diff), TB_VERIFY_OK);
    double dmax = 0;
    size_t compared = 0;
    for (size_t i = 0; i < m; i++)
      if (!isnan(diff[i])) dmax = fmax(dmax, fabs(diff[i])), compared++;
    /* the plot's departures are the check's */
    cr_assert_eq(dmax, r->measured);
    if (!drop) {
      /* the rows between are not compared: the reference's own values remain */
      assert_le("deviation at the reference rows", r->measured, 1e-15);
      cr_assert(r->passed);
      cr_assert_eq(compared, n);
    } else {
      /* every row compared: the midpoints' 1e-3 (less the polynomial's own curvature, ~1e-4 at most) */
      cr_assert(r->measured > 0.8e-3 && r->measured < 1.2e-3, "deviation %.3g", r->measured);
      cr_assert(!r->passed);
      cr_assert_eq(compared, m);
    }
    tb_verification_free(v);
    tb_table_free(rec);
    free(t2);
    free(x2);
  }
  /* the negative control: 1e-7 off at one reference row is still seen */
  x[400] += 1e-7 * amp;
  tb_table *rec = tb_table_create();
  tb_table_add_column(rec, "t", tt, rows);
  tb_table_add_column(rec, "line.theta", x, rows);
  tb_table_set_meta(rec, "case", "wg1-out-of-plane");
  tb_verification *v = run(c, rec);
  const tb_check_result *r = result(v, "theta_history");
  cr_assert(fabs(r->measured - 1e-7) < 1e-12 && !r->passed, "deviation %.6e", r->measured);
  tb_verification_free(v);
  tb_table_free(rec);
  free(tt);
  free(x);
  free(diff);
  tb_table_free(ref);
  tb_case_free(c);
}
