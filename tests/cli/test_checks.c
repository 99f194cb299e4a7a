/*
 * test_checks.c - the analytic values a case's checks name
 * (tb_checks_expected) against the analytic library for the case's own
 * parameters, their errors, and tb_checks_evaluate on generated records.
 */
#include "cli_test.h"

#include <stdlib.h>
#include <unistd.h>

#include "checks.h"
#include "tb_analytic.h"

static const char dumbbell_yaml[] =
  "id: d\n"
  "orbit: {altitude: 350e3, inclination_deg: 51.6}\n"
  "bodies: [{name: lower, mass: 2e4}, {name: upper, mass: 300}]\n"
  "tether: [{name: tether, length: 5000, EA: 4e4}]\n"
  "run: {orbits: 1, dt_out: 10}\n";

static double expected_value(const tb_case *c, const char *name, double *hint)
{
  double v = NAN, h = NAN;
  char err[512] = "";
  cr_assert_eq(tb_checks_expected(c, name, 0.0, &v, &h, err, sizeof err), 0, "%s: %s", name, err);
  if (hint) *hint = h;
  return v;
}

static void expect_error(const tb_case *c, const char *name, const char *message)
{
  double v, h;
  char err[512] = "";
  cr_assert_eq(tb_checks_expected(c, name, 0.0, &v, &h, err, sizeof err), -1, "%s must be refused", name);
  cr_assert_str_eq(err, message);
}

Test(checks_expected, elastic_dumbbell_is_the_analytic_solution)
{
  tb_case c;
  parse_ok(dumbbell_yaml, &c);
  /* the case's parameters, written out here, into the analytic library */
  const tb_dumbbell d = {TB_EARTH_MU, TB_EARTH_RADIUS + 350e3, 0.0, TB_EARTH_RADIUS, 2e4, 300.0, 4e4, 5000.0};
  tb_dumbbell_modes m;
  cr_assert_eq(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_OK);
  double hint;
  /* the same function of the same numbers: bit for bit */
  cr_assert_eq(expected_value(&c, "elastic-dumbbell.omega_libration", &hint), m.omega_libration);
  cr_assert_eq(hint, m.omega_libration, "the spectral line is looked for at the predicted frequency");
  cr_assert_eq(expected_value(&c, "elastic-dumbbell.omega_longitudinal", &hint), m.omega_longitudinal);
  cr_assert_eq(hint, m.omega_longitudinal);
  cr_assert_eq(expected_value(&c, "elastic-dumbbell.omega_out", NULL), m.omega_out);
  /* and they are the physical values: libration near sqrt(3) n, lowered by
   * the finite-length term delta L/R = 7.4e-4 and by the elastic stretch
   * 3/K (K = 2.4e3); out-of-plane near 2 n (1 - 0.75 delta L/R) */
  const double n = tb_orbit_rate(TB_EARTH_MU, TB_EARTH_RADIUS + 350e3);
  assert_rel(m.omega_libration, sqrt(3.0) * n, 5e-3);
  assert_rel(m.omega_out, 2 * n * (1 - 0.75 * m.finite_length), 1e-12);
}

Test(checks_expected, elastic_dumbbell_with_equatorial_j2)
{
  tb_case c;
  parse_ok("id: d\n"
           "orbit: {altitude: 300e3, inclination_deg: 0}\n"
           "gravity: {zonal: [J2]}\n"
           "bodies: [{name: a, mass: 1000}, {name: b, mass: 1000}]\n"
           "tether: [{name: t, length: 1000, EA: 6.69e6}]\n"
           "run: {orbits: 1, dt_out: 10}\n",
           &c);
  const tb_dumbbell d = {TB_EARTH_MU, TB_EARTH_RADIUS + 300e3, TB_EARTH_J2, TB_EARTH_RADIUS, 1000, 1000, 6.69e6, 1000};
  tb_dumbbell_modes m;
  cr_assert_eq(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_OK);
  cr_assert_eq(expected_value(&c, "elastic-dumbbell.omega_libration", NULL), m.omega_libration);
  cr_assert_eq(expected_value(&c, "elastic-dumbbell.omega_out", NULL), m.omega_out);
}

Test(checks_expected, j2_libration_is_the_analytic_solution)
{
  tb_case c;
  parse_ok("id: j\n"
           "orbit: {altitude: 500e3, inclination: 0}\n"
           "gravity: {zonal: [J2]}\n"
           "bodies: [{name: a, mass: 1000}, {name: b, mass: 1000}]\n"
           "tether: [{name: t, length: 1000, EA: 6.69e6}]\n"
           "run: {orbits: 1, dt_out: 10}\n",
           &c);
  double nj, wi, wo, hint;
  cr_assert_eq(tb_j2_libration(TB_EARTH_MU, TB_EARTH_RADIUS + 500e3, TB_EARTH_J2, TB_EARTH_RADIUS, &nj, &wi, &wo),
               TB_ANALYTIC_OK);
  cr_assert_eq(expected_value(&c, "j2-libration.omega_in", &hint), wi);
  cr_assert_eq(hint, wi);
  cr_assert_eq(expected_value(&c, "j2-libration.omega_out", &hint), wo);
  cr_assert_eq(hint, wo);
  /* the J2 shift is really in them: (omega_in / n)^2 = (3 + 7.5 eps)/(1 + 1.5 eps) */
  const double eps = TB_EARTH_J2 * pow(TB_EARTH_RADIUS / (TB_EARTH_RADIUS + 500e3), 2);
  /* a few roundings in each: 8 eps */
  assert_rel(wi / nj, sqrt((3 + 7.5 * eps) / (1 + 1.5 * eps)), 8 * DBL_EPSILON);
  assert_rel(wo / nj, sqrt((4 + 12 * eps) / (1 + 1.5 * eps)), 8 * DBL_EPSILON);
}

Test(checks_expected, errors)
{
  tb_case c;
  parse_ok(dumbbell_yaml, &c);
  expect_error(&c, "elastic-dumbbell.omega_bogus", "t.yaml: expected: 'elastic-dumbbell.omega_bogus' is not a result of elastic-dumbbell");
  expect_error(&c, "no-such.thing", "t.yaml: expected: 'no-such.thing' is not a known analytic result");
  expect_error(&c, "", "t.yaml: expected: '' is not a known analytic result");
  /* j2-libration needs an equatorial orbit: this one is inclined */
  expect_error(&c, "j2-libration.omega_in", "t.yaml: expected: 'j2-libration.omega_in' needs an equatorial circular orbit with J2 alone");
  tb_case e;
  parse_ok("id: j\n"
           "orbit: {altitude: 500e3}\n"
           "gravity: {zonal: [J2]}\n"
           "bodies: [{name: a, mass: 1000}, {name: b, mass: 1000}]\n"
           "tether: [{name: t, length: 1000, EA: 6.69e6}]\n"
           "run: {orbits: 1, dt_out: 10}\n",
           &e);
  expect_error(&e, "j2-libration.omega_up", "t.yaml: expected: 'j2-libration.omega_up' is not a result of j2-libration");
  /* the elastic dumbbell needs two bodies, and spherical gravity or equatorial J2 */
  tb_case three;
  parse_ok("id: three\n"
           "orbit: {altitude: 300e3}\n"
           "bodies: [{name: a, mass: 1}, {name: b, mass: 1}, {name: c, mass: 1}]\n"
           "tether: [{name: s, length: 10, EA: 1e3}, {name: t, length: 10, EA: 1e3}]\n"
           "run: {orbits: 1, dt_out: 10}\n",
           &three);
  expect_error(&three, "elastic-dumbbell.omega_libration",
               "t.yaml: expected: 'elastic-dumbbell.omega_libration' needs exactly two bodies");
  tb_case j3;
  parse_ok("id: j3\n"
           "orbit: {altitude: 300e3}\n"
           "gravity: {zonal: [J3]}\n"
           "bodies: [{name: a, mass: 1}, {name: b, mass: 1}]\n"
           "tether: [{name: s, length: 10, EA: 1e3}]\n"
           "run: {orbits: 1, dt_out: 10}\n",
           &j3);
  expect_error(&j3, "elastic-dumbbell.omega_out",
               "t.yaml: expected: 'elastic-dumbbell.omega_out' applies to spherical gravity, or J2 in an equatorial orbit");
  expect_error(&j3, "j2-libration.omega_in", "t.yaml: expected: 'j2-libration.omega_in' needs an equatorial circular orbit with J2 alone");
}

/* ---- tb_checks_evaluate on generated records ---- */

/* Writes a uniform CSV with columns t and line.theta = A cos(omega t + 0.3),
 * rows samples dt apart, to a fresh temporary file; returns its path. */
static char *write_record(double omega, double amplitude, int rows, double dt)
{
  const char *base = getenv("TMPDIR");
  char *path = malloc(512);
  snprintf(path, 512, "%s/tb_clitest_XXXXXX", base && *base ? base : "/tmp");
  int fd = mkstemp(path);
  cr_assert_geq(fd, 0);
  FILE *f = fdopen(fd, "w");
  fprintf(f, "# tetherbench-csv: 1\n# case: generated\nt,line.theta\n");
  for (int i = 0; i < rows; i++) fprintf(f, "%.17g,%.17g\n", i * dt, amplitude * cos(omega * i * dt + 0.3));
  cr_assert_eq(fclose(f), 0);
  return path;
}

static const char check_yaml[] =
  "id: d\n"
  "orbit: {altitude: 350e3}\n"
  "bodies: [{name: lower, mass: 2e4}, {name: upper, mass: 300}]\n"
  "tether: [{name: tether, length: 5000, EA: 4e4}]\n"
  "run: {orbits: 1, dt_out: 10}\n"
  "checks:\n"
  "  - {name: lib, measure: frequency, column: line.theta, expected: elastic-dumbbell.omega_libration,\n"
  "     tolerance: 1e-6, reason: test}\n";

Test(checks_evaluate, frequency_pass_and_fail)
{
  tb_case c;
  parse_ok(check_yaml, &c);
  double w = expected_value(&c, "elastic-dumbbell.omega_libration", NULL);
  char err[512] = "";
  /* ten periods, 50 samples each: the spectrum finds the line to ~1e-10 */
  const int rows = 500;
  const double dt = 2 * M_PI / w / 50;
  for (int pass = 0; pass < 2; pass++) {
    /* pass 0: the predicted line; pass 1: 1e-4 off, 100 times the tolerance */
    const double omega = pass == 0 ? w : w * (1 + 1e-4);
    char *path = write_record(omega, 1e-3, rows, dt);
    tb_table *t = tb_table_read(path, err, sizeof err);
    cr_assert_not_null(t, "%s", err);
    tb_check_result r;
    cr_assert_eq(tb_checks_evaluate(&c, t, "rec.csv", &r, err, sizeof err), 0, "%s", err);
    cr_assert_str_eq(r.name, "lib");
    cr_assert_eq(r.expected, w);
    cr_assert_eq(r.tolerance, 1e-6);
    cr_assert_str_eq(r.reason, "test");
    /* a clean synthetic line: the NAFF refinement recovers it to 1e-9
     * (docs/comparator.md: ~1e-10 for ten periods without noise) */
    assert_rel(r.measured, omega, 1e-9);
    if (pass == 0) {
      cr_assert(r.rel_error <= 1e-9, "rel_error %g", r.rel_error);
      cr_assert(r.passed);
    } else {
      /* 1e-4 measured to 1e-9: 1e-5 of itself, bound 2e-5 */
      assert_rel(r.rel_error, 1e-4, 2e-5);
      cr_assert(!r.passed, "a line 1e-4 off must fail a 1e-6 check");
    }
    tb_table_free(t);
    unlink(path);
    free(path);
  }
}

Test(checks_evaluate, missing_column)
{
  tb_case c;
  parse_ok("id: d\n"
           "orbit: {altitude: 350e3}\n"
           "bodies: [{name: lower, mass: 2e4}, {name: upper, mass: 300}]\n"
           "tether: [{name: tether, length: 5000, EA: 4e4}]\n"
           "run: {orbits: 1, dt_out: 10}\n"
           "checks:\n"
           "  - {name: phi, measure: frequency, column: line.phi, expected: elastic-dumbbell.omega_out,\n"
           "     tolerance: 1e-6, reason: test}\n",
           &c);
  char *path = write_record(1e-3, 1.0, 100, 10.0);
  char err[512] = "";
  tb_table *t = tb_table_read(path, err, sizeof err);
  cr_assert_not_null(t, "%s", err);
  tb_check_result r;
  cr_assert_eq(tb_checks_evaluate(&c, t, "rec.csv", &r, err, sizeof err), -1);
  cr_assert_str_eq(err, "rec.csv: line.phi: column missing (needed by check 'phi')");
  tb_table_free(t);
  unlink(path);
  free(path);
}
