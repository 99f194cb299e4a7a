/*
 * test_case.c - case files: tb_case_parse on small YAML texts (every field,
 * SI values, degrees converted, the run length resolved from orbits) and the
 * exact "source:line: field: problem" message of each kind of mistake,
 * including every rule of docs/cases.md's file format; what the pre-scan
 * refuses before libfyaml sees it; the check vocabulary's validation of each
 * check against its case; tb_case_load, the overrides (beads, run, gravity),
 * tb_case_copy, NULL arguments; and every built-in case loads.
 */
#include "verify_test.h"

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "tb_analytic.h"

/* The Kepler period of a case's orbit, as docs/cases.md defines it. */
static double kepler_period(double mu, double perigee, double e)
{
  const double a = perigee / (1.0 - e);
  return 2.0 * M_PI * sqrt(a * a * a / mu);
}

/* ---- a case with every field ---- */

static const char full_case[] =
  "id: unit-full\n"                                             /*  1 */
  "description: every field given\n"                            /*  2 */
  "orbit:\n"                                                    /*  3 */
  "  altitude: 400.0e+3\n"                                      /*  4 */
  "  eccentricity: 0.01\n"                                      /*  5 */
  "  inclination_deg: 30\n"                                     /*  6 */
  "gravity:\n"                                                  /*  7 */
  "  mu: 3.9e+14\n"                                             /*  8 */
  "  Re: 6.4e+6\n"                                              /*  9 */
  "  J2: 1.08262668e-3\n"                                       /* 10 */
  "  J3: -2.53265649e-6\n"                                      /* 11 */
  "  J4: -1.61962159e-6\n"                                      /* 12 */
  "bodies:\n"                                                   /* 13 */
  "  - {name: lower, mass: 1.0e+4}\n"                           /* 14 */
  "  - name: mid\n"                                             /* 15 */
  "    mass: 50\n"                                              /* 16 */
  "  - {name: upper, mass: .inf}\n"                             /* 17 */
  "tether:\n"                                                   /* 18 */
  "  - {name: s1, length: 500, EA: 3.0e+4, damping: 12.5}\n"    /* 19 */
  "  - {name: s2, length: 1500, EA: 4.0e+4}\n"                  /* 20 */
  "initial:\n"                                                  /* 21 */
  "  in_plane_deg: 45\n"                                        /* 22 */
  "  out_of_plane: 0.1\n"                                       /* 23 */
  "  in_plane_rate_n: 0.5\n"                                    /* 24 */
  "  out_of_plane_rate: 2.0e-4\n"                               /* 25 */
  "  stretch: 0.25\n"                                           /* 26 */
  "run:\n"                                                      /* 27 */
  "  t_end: 3000\n"                                             /* 28 */
  "  dt_out: 15\n"                                              /* 29 */
  "  integrator: erk\n"                                         /* 30 */
  "  rtol: 1.0e-9\n";                                           /* 31 */

Test(case_parse, every_field)
{
  tb_case *cs = parse_ok(full_case);
  const tb_case_spec *c = tb_case_get(cs);
  cr_assert_str_eq(c->source, "t.yaml");
  cr_assert_str_eq(c->id, "unit-full");
  cr_assert_str_eq(c->description, "every field given");
  /* gravity as given, the pole +z */
  cr_assert_eq(c->gravity.mu, 3.9e14);
  cr_assert_eq(c->gravity.Re, 6.4e6);
  cr_assert_eq(c->gravity.J2, TB_EARTH_J2);
  cr_assert_eq(c->gravity.J3, TB_EARTH_J3);
  cr_assert_eq(c->gravity.J4, TB_EARTH_J4);
  cr_assert(c->gravity.pole[0] == 0 && c->gravity.pole[1] == 0 && c->gravity.pole[2] == 0);
  /* altitude above the case's own Re; degrees to radians (one rounding) */
  cr_assert_eq(c->radius, 6.4e6 + 400e3);
  cr_assert_eq(c->eccentricity, 0.01);
  assert_rel(c->inclination, M_PI / 6, 2 * DBL_EPSILON);
  cr_assert_eq(c->nbodies, 3);
  cr_assert_str_eq(c->bodies[0].name, "lower");
  cr_assert_eq(c->bodies[0].mass, 1e4);
  cr_assert_eq(c->bodies[0].line, 14);
  cr_assert_str_eq(c->bodies[1].name, "mid");
  cr_assert_eq(c->bodies[1].mass, 50.0);
  cr_assert_eq(c->bodies[1].line, 15);
  cr_assert_str_eq(c->bodies[2].name, "upper");
  cr_assert(isinf(c->bodies[2].mass) && c->bodies[2].mass > 0, ".inf is an infinite mass");
  cr_assert_eq(c->nsegments, 2);
  cr_assert_str_eq(c->segments[0].name, "s1");
  cr_assert_eq(c->segments[0].length, 500.0);
  cr_assert_eq(c->segments[0].EA, 3e4);
  cr_assert_eq(c->segments[0].damping, 12.5);
  cr_assert_eq(c->segments[0].mass, 0.0, "massless by default");
  cr_assert_eq(c->segments[0].line, 19);
  cr_assert_str_eq(c->segments[1].name, "s2");
  cr_assert_eq(c->segments[1].length, 1500.0);
  cr_assert_eq(c->segments[1].EA, 4e4);
  cr_assert_eq(c->segments[1].damping, 0.0, "damping defaults to 0");
  assert_rel(c->initial.theta, M_PI / 4, 2 * DBL_EPSILON);
  cr_assert_eq(c->initial.theta, 45 * M_PI / 180.0, "degrees converted as deg * pi / 180");
  cr_assert_eq(c->initial.phi, 0.1);
  /* a rate in units of n0 = sqrt(mu/R^3) at the initial radius, resolved */
  const double R = 6.4e6 + 400e3, n0 = sqrt(3.9e14 / (R * R * R));
  cr_assert_eq(c->initial.theta_rate, 0.5 * n0);
  assert_rel(n0, tb_orbit_rate(3.9e14, R), 2 * DBL_EPSILON);
  cr_assert_eq(c->initial.phi_rate, 2e-4);
  cr_assert_eq(c->initial.stretch, 0.25);
  cr_assert_eq(c->initial.nrings, 0);
  cr_assert_eq(c->initial.impulse_body, -1);
  cr_assert_str_eq(c->run.integrator, "erk");
  cr_assert_eq(c->run.t_end, 3000.0);
  cr_assert_eq(c->run.dt_out, 15.0);
  cr_assert_eq(c->run.rtol, 1e-9);
  cr_assert(isnan(c->run.orbits), "orbits unset when t_end is given");
  /* the Kepler period of the eccentric orbit: a = R / (1 - e) */
  cr_assert_eq(c->run.period, kepler_period(3.9e14, R, 0.01));
  cr_assert_eq(c->nchecks, 0);
  cr_assert_eq(c->gravity_line, 7);
  cr_assert_eq(c->orbit_line, 3);
  cr_assert_eq(c->bodies_line, 13);
  cr_assert_eq(c->tether_line, 18);
  cr_assert_eq(c->initial_line, 21);
  cr_assert_eq(c->run_line, 27);
  cr_assert_eq(c->integrator_line, 30);
  cr_assert_eq(c->rtol_line, 31);
  tb_case_free(cs);
}

/* Every field of a check, on a case its checks apply to (a check is validated
 * against its case: the full case above has none that could apply). */
static const char checks_case[] =
  "id: unit-checks\n"                                           /*  1 */
  EARTH                                                         /*  2 */
  "orbit: {altitude: 350.0e+3}\n"                               /*  3 */
  "bodies: [{name: lower, mass: 2.0e+4}, {name: upper, mass: 300}]\n" /*  4 */
  "tether: [{name: tether, length: 5000, EA: 4.0e+4}]\n"        /*  5 */
  "initial: {out_of_plane: 0.1}\n"                              /*  6 */
  "run: {orbits: 3, dt_out: 10}\n"                              /*  7 */
  "checks:\n"                                                   /*  8 */
  "  - name: freq\n"                                            /*  9 */
  "    measure: frequency\n"                                    /* 10 */
  "    column: line.theta\n"                                    /* 11 */
  "    expected: elastic-dumbbell.omega_libration\n"            /* 12 */
  "    tolerance: 1.0e-6\n"                                     /* 13 */
  "    reason: \"the first reason\"\n"                          /* 14 */
  "    every_n: true\n"                                         /* 15 */
  "    control: {kind: frequency, size: 1.0e-5}\n"              /* 16 */
  "  - {name: dev, measure: max-deviation, column: line.theta, expected: libration-coupling.theta, tolerance: 0.5, reason: why}\n" /* 17 */
  "  - {name: amp, measure: amplitude, column: line.phi, expected: eccentric-pitch.amplitude, tolerance: 2, reason: because,\n" /* 18 */
  "     every_n: false, control: {kind: mu, size: 1.0e-3}}\n";  /* 19 */

Test(case_parse, every_check_field)
{
  tb_case *cs = parse_ok(checks_case);
  const tb_case_spec *c = tb_case_get(cs);
  cr_assert_eq(c->nchecks, 3);
  cr_assert_eq(c->checks_line, 8);
  const tb_check_spec *k = &c->checks[0];
  cr_assert_str_eq(k->name, "freq");
  cr_assert_eq(k->measure, TB_MEASURE_FREQUENCY);
  cr_assert_str_eq(k->column, "line.theta");
  cr_assert_str_eq(k->expected, "elastic-dumbbell.omega_libration");
  cr_assert_eq(k->tolerance, 1e-6);
  cr_assert_str_eq(k->reason, "the first reason");
  cr_assert_eq(k->every_n, 1);
  cr_assert_str_eq(k->control_kind, "frequency");
  cr_assert_eq(k->control_size, 1e-5);
  cr_assert_eq(k->line, 9, "a check's line is that of its name");
  k = &c->checks[1];
  cr_assert_str_eq(k->name, "dev");
  cr_assert_eq(k->measure, TB_MEASURE_MAX_DEVIATION);
  cr_assert_str_eq(k->column, "line.theta");
  cr_assert_str_eq(k->expected, "libration-coupling.theta");
  cr_assert_eq(k->tolerance, 0.5);
  cr_assert_str_eq(k->reason, "why");
  cr_assert_eq(k->every_n, 0, "every_n is false by default");
  cr_assert_str_eq(k->control_kind, "", "no control given");
  cr_assert_eq(k->control_size, 0.0);
  cr_assert_eq(k->line, 17);
  k = &c->checks[2];
  cr_assert_eq(k->measure, TB_MEASURE_AMPLITUDE);
  cr_assert_str_eq(k->column, "line.phi");
  cr_assert_eq(k->every_n, 0);
  cr_assert_str_eq(k->control_kind, "mu");
  cr_assert_eq(k->control_size, 1e-3);
  cr_assert_eq(k->line, 18);
  /* every measure's name in case files */
  static const char *const names[TB_MEASURE_COUNT] = {"frequency", "amplitude", "max-deviation", "max-out-of-plane",
                                                      "energy-drift", "axial-momentum-drift", "jacobi-drift",
                                                      "energy-increase", "decay-rate", "peak", "peak-time",
                                                      "mean-change", "max-change", "band-amplitude", "crossing-time",
                                                      "mean", "slope", "band-jump", "slack-intervals"};
  for (int i = 0; i < TB_MEASURE_COUNT; i++) {
    cr_assert_str_eq(tb_measure_name((tb_measure)i), names[i]);
    cr_assert_eq(tb_measure_parse(names[i]), i);
  }
  cr_assert_str_eq(tb_measure_name((tb_measure)TB_MEASURE_COUNT), "unknown");
  cr_assert_str_eq(tb_measure_name((tb_measure)-1), "unknown");
  cr_assert_eq(tb_measure_parse("Frequency"), -1);
  tb_case_free(cs);
}

Test(case_parse, defaults)
{
  tb_case *cs = parse_ok(minimal);
  const tb_case_spec *c = tb_case_get(cs);
  cr_assert_str_eq(c->id, "t");
  cr_assert_str_eq(c->description, "");
  cr_assert_eq(c->gravity.mu, TB_EARTH_MU);
  cr_assert_eq(c->gravity.Re, TB_EARTH_RADIUS);
  cr_assert(c->gravity.J2 == 0 && c->gravity.J3 == 0 && c->gravity.J4 == 0, "spherical unless zonal terms are given");
  cr_assert_eq(c->radius, TB_EARTH_RADIUS + 300e3);
  cr_assert_eq(c->eccentricity, 0.0);
  cr_assert_eq(c->inclination, 0.0);
  cr_assert(c->initial.theta == 0 && c->initial.phi == 0 && c->initial.theta_rate == 0 && c->initial.phi_rate == 0 &&
            c->initial.stretch == 0 && c->initial.nrings == 0 && c->initial.impulse_body == -1);
  cr_assert_eq(c->segments[0].damping, 0.0);
  cr_assert_eq(c->segments[0].mass, 0.0);
  cr_assert_eq(c->segments[0].discretisation, TB_DISCRETISATION_NODE);
  cr_assert_str_eq(c->run.integrator, "auto", "auto by default");
  cr_assert_eq(c->run.rtol, 1e-10, "rtol 1e-10 by default");
  cr_assert_eq(c->run.orbits, 2.0);
  /* t_end = orbits x the Kepler period 2 pi sqrt(a^3/mu), bit for bit */
  const double P = kepler_period(TB_EARTH_MU, TB_EARTH_RADIUS + 300e3, 0.0);
  cr_assert_eq(c->run.period, P);
  cr_assert_eq(c->run.t_end, 2.0 * P);
  assert_rel(c->run.period, 2 * M_PI / tb_orbit_rate(TB_EARTH_MU, TB_EARTH_RADIUS + 300e3), 2 * DBL_EPSILON);
  cr_assert_eq(c->run.dt_out, 10.0);
  cr_assert_eq(c->nchecks, 0);
  cr_assert_eq(c->integrator_line, 10, "not given: the run section's line");
  cr_assert_eq(c->rtol_line, 10);
  tb_case_free(cs);
}

Test(case_parse, radius_and_radians)
{
  tb_case *cs = parse_ok("id: r\n"
                         EARTH
                         "orbit: {radius: 7.0e+6, inclination: 0.5}\n"
                         "bodies: [{name: a, mass: 1}, {name: b, mass: 2}]\n"
                         "tether: [{name: s, length: 10, EA: 1.0e+3}]\n"
                         "initial: {in_plane: 0.25, out_of_plane_deg: -30, in_plane_rate: 1.0e-4, out_of_plane_rate_n: -2}\n"
                         "run: {t_end: 100, dt_out: 1, integrator: adams}\n");
  const tb_case_spec *c = tb_case_get(cs);
  cr_assert_eq(c->radius, 7.0e6);
  cr_assert_eq(c->inclination, 0.5);
  cr_assert_eq(c->initial.theta, 0.25);
  assert_rel(c->initial.phi, -M_PI / 6, 2 * DBL_EPSILON);
  cr_assert_eq(c->initial.theta_rate, 1e-4);
  cr_assert_eq(c->initial.phi_rate, -2.0 * sqrt(EARTH_MU / (7.0e6 * 7.0e6 * 7.0e6)));
  cr_assert_str_eq(c->run.integrator, "adams");
  tb_case_free(cs);
}

Test(case_parse, eccentric_orbit_period)
{
  /* orbits count Kepler periods of the CM's orbit: a = R / (1 - e) */
  tb_case *cs = parse_ok("id: e\n"
                         EARTH
                         "orbit: {altitude: 300.0e+3, eccentricity: 0.001}\n"
                         "bodies: [{name: a, mass: 1}, {name: b, mass: 2}]\n"
                         "tether: [{name: s, length: 10, EA: 1.0e+3}]\n"
                         "run: {orbits: 10, dt_out: 20}\n");
  const tb_case_spec *c = tb_case_get(cs);
  const double P = kepler_period(EARTH_MU, EARTH_RE + 300.0e3, 0.001);
  cr_assert_eq(c->run.period, P);
  cr_assert_eq(c->run.t_end, 10 * P);
  cr_assert_gt(P, kepler_period(EARTH_MU, EARTH_RE + 300.0e3, 0.0));
  tb_case_free(cs);
}

Test(case_parse, massive_segments_and_ring)
{
  tb_case *cs = parse_ok("id: m\n"
                         EARTH
                         "orbit: {altitude: 300.0e+3}\n"
                         "bodies: [{name: lower, mass: .inf}, {name: upper, mass: 100}]\n"
                         "tether: [{name: tether, length: 1000, EA: 2.6e+6, mass: 10, beads: 16, discretisation: cell}]\n"
                         "initial:\n"
                         "  ring: {direction: longitudinal, legendre: [2.5e-5, -2.5e-5, 0, .5]}\n"
                         "run: {t_end: 20, dt_out: 0.01}\n");
  const tb_case_spec *c = tb_case_get(cs);
  cr_assert_eq(c->segments[0].mass, 10.0);
  cr_assert_eq(c->segments[0].beads, 16);
  cr_assert_eq(c->segments[0].discretisation, TB_DISCRETISATION_CELL);
  cr_assert_eq(c->initial.nrings, 1);
  cr_assert_eq(c->initial.rings[0].direction, TB_RING_ALONG);
  cr_assert_eq(c->initial.rings[0].terms, 4);
  cr_assert_eq(c->initial.rings[0].coeffs[0], 2.5e-5);
  cr_assert_eq(c->initial.rings[0].coeffs[1], -2.5e-5);
  cr_assert_eq(c->initial.rings[0].coeffs[2], 0.0);
  cr_assert_eq(c->initial.rings[0].coeffs[3], 0.5);
  tb_case_free(cs);
  static const char *const dirs[] = {"in-plane", "out-of-plane"};
  for (int i = 0; i < 2; i++) {
    char text[1024];
    snprintf(text, sizeof text,
             "id: f\n" EARTH "orbit: {altitude: 300.0e+3}\nbodies: []\n"
             "tether: [{name: tether, length: 1000, EA: 1.0e+6, mass: 100, beads: 8}]\n"
             "initial: {ring: {direction: %s, legendre: [0, 1.0e-3]}}\nrun: {orbits: 1, dt_out: 20}\n",
             dirs[i]);
    cs = parse_ok(text);
    cr_assert_eq(tb_case_get(cs)->initial.rings[0].direction, i ? TB_RING_NORMAL : TB_RING_ACROSS);
    cr_assert_eq(tb_case_get(cs)->nbodies, 0, "a free tether");
    tb_case_free(cs);
  }
}

/* ---- errors: exact messages with the line of the mistake ---- */

Test(case_errors, unknown_key)
{
  assert_parse_error("id: t\n"
                     EARTH
                     "orbit:\n"
                     "  altitudee: 300.0e+3\n"
                     "bodies: []\n",
                     "t.yaml:4: orbit.altitudee: unknown key");
  /* at the top level */
  assert_parse_error("id: t\n"
                     "orbits: 3\n",
                     "t.yaml:2: orbits: unknown key");
  /* in a list item */
  assert_parse_error("id: t\n"
                     EARTH
                     "orbit: {altitude: 300.0e+3}\n"
                     "bodies:\n"
                     "  - {name: a, mass: 1}\n"
                     "  - {name: b, mas: 1}\n",
                     "t.yaml:6: bodies[1].mas: unknown key");
}

Test(case_errors, missing_orbit)
{
  assert_parse_error("id: t\n"
                     EARTH
                     "bodies:\n"
                     "  - {name: a, mass: 1000}\n"
                     "  - {name: b, mass: 500}\n"
                     "tether:\n"
                     "  - {name: s, length: 1000, EA: 2.0e+4}\n"
                     "run: {orbits: 1, dt_out: 10}\n",
                     "t.yaml:1: orbit: missing");
}

Test(case_errors, altitude_and_radius)
{
  assert_parse_error("id: t\n"
                     "description: both\n"
                     EARTH
                     "orbit:\n"
                     "  altitude: 300.0e+3\n"
                     "  radius: 6.7e+6\n",
                     "t.yaml:4: orbit: give exactly one of altitude and radius");
  assert_parse_error("id: t\n"
                     EARTH
                     "orbit:\n"
                     "  inclination: 0.1\n",
                     "t.yaml:3: orbit: give exactly one of altitude and radius");
}

Test(case_errors, mass_not_a_number)
{
  assert_parse_error("id: t\n"
                     EARTH
                     "orbit:\n"
                     "  altitude: 300.0e+3\n"
                     "bodies:\n"
                     "  - {name: a, mass: 1000}\n"
                     "  - {name: b, mass: heavy}\n",
                     "t.yaml:7: bodies[1].mass: not a number: 'heavy'");
  /* block style: the line of the value */
  assert_parse_error("id: t\n"
                     EARTH
                     "orbit:\n"
                     "  altitude: 300.0e+3\n"
                     "bodies:\n"
                     "  - name: a\n"
                     "    mass: 1000\n"
                     "  - name: b\n"
                     "\n"
                     "    mass: heavy\n",
                     "t.yaml:10: bodies[1].mass: not a number: 'heavy'");
}

Test(case_errors, negative_ea)
{
  char text[512];
  snprintf(text, sizeof text, "%.*s", (int)(strstr(minimal, "tether:") - minimal), minimal);
  strcat(text, "tether:\n"
               "  - {name: s, length: 1000, EA: -2.0e+4}\n"
               "run: {orbits: 1, dt_out: 10}\n");
  assert_parse_error(text, "t.yaml:9: tether[0].EA: must be positive and finite");
}

Test(case_errors, wrong_number_of_segments)
{
  assert_parse_error("id: t\n"
                     EARTH
                     "orbit: {altitude: 300.0e+3}\n"
                     "bodies:\n"
                     "  - {name: a, mass: 1}\n"
                     "  - {name: b, mass: 1}\n"
                     "  - {name: c, mass: 1}\n"
                     "tether:\n"
                     "  - {name: s, length: 1000, EA: 2.0e+4}\n"
                     "run: {orbits: 1, dt_out: 10}\n",
                     "t.yaml:8: tether: 1 segments for 3 bodies: give one per pair of consecutive bodies");
}

/* The integrator is the suite's simulator's business (any name it knows),
 * but it must be a name. */
Test(case_errors, integrator_names)
{
  char text[512];
  snprintf(text, sizeof text, "%s  integrator: rk4\n", minimal);
  tb_case *cs = parse_ok(text);
  cr_assert_str_eq(tb_case_get(cs)->run.integrator, "rk4");
  cr_assert_eq(tb_case_get(cs)->integrator_line, 13);
  tb_case_free(cs);
  snprintf(text, sizeof text, "%s  integrator: rk 4\n", minimal);
  expect_parse_error(text, "t.yaml:13: run.integrator: 'rk 4' is not an integrator's name");
  snprintf(text, sizeof text, "%s  integrator: \"\\e[1m\"\n", minimal);
  expect_parse_error(text, "t.yaml:13: run.integrator: '\\x1b[1m' is not an integrator's name");
  snprintf(text, sizeof text, "%s  integrator: a-very-long-integrator\n", minimal);
  expect_parse_error(text, "t.yaml:13: run.integrator: longer than 15 characters");
}

static void with_check(char *text, size_t n, const char *check)
{
  snprintf(text, n, "%schecks:\n%s", minimal, check);
}

Test(case_errors, bad_measure)
{
  char text[1024];
  with_check(text, sizeof text,
             "  - name: c1\n"                /* 14 */
             "    measure: freq\n"           /* 15 */
             "    column: line.theta\n"
             "    expected: zero\n"
             "    tolerance: 1.0e-3\n"
             "    reason: r\n");
  /* The field carries its item, as every other message does. */
  assert_parse_error(text, "t.yaml:15: checks[0].measure: 'freq' is not one of frequency, amplitude, max-deviation, "
                           "max-out-of-plane, energy-drift, axial-momentum-drift, jacobi-drift, energy-increase, "
                           "decay-rate, peak, peak-time, mean-change, max-change, band-amplitude, crossing-time, mean, slope, band-jump, "
                           "slack-intervals");
}

Test(case_errors, check_without_reason)
{
  char text[1024];
  with_check(text, sizeof text,
             "  - {name: ok, measure: frequency, column: line.theta, expected: elastic-dumbbell.omega_libration, tolerance: 1, reason: r}\n" /* 14 */
             "  - name: c2\n"                /* 15 */
             "    measure: frequency\n"
             "    column: line.theta\n"
             "    expected: elastic-dumbbell.omega_libration\n"
             "    tolerance: 1.0e-3\n");
  assert_parse_error(text, "t.yaml:15: checks[1].reason: missing");
}

/*
 * libfyaml 0.7.12 reports struct fy_diag_error.line 1-based (a YAML error on
 * line 6 comes back as line 6): the message must name that line.
 */
Test(case_errors, yaml_syntax_error)
{
  /* an unclosed flow mapping on line 5: libfyaml stops at the '{' of line 6 */
  expect_parse_error("id: t\n"
                     "orbit:\n"
                     "  altitude: 300.0e+3\n"
                     "bodies:\n"
                     "  - {name: a, mass: 1000\n"
                     "  - {name: b, mass: 500}\n",
                     "t.yaml:6: yaml: missing comma in flow mapping");
  /* a mapping key at the wrong indentation, line 4 */
  expect_parse_error("id: t\n"
                     "orbit:\n"
                     "    altitude: 300.0e+3\n"
                     "  radius: 7.0e+6\n",
                     "t.yaml:4: yaml: invalid indentation in mapping");
  /* a duplicate key, line 2: the field is named */
  expect_parse_error("id: t\n"
                     "id: u\n",
                     "t.yaml:2: id: given twice");
}

Test(case_errors, more_mistakes)
{
  assert_parse_error("- id: t\n",
                     "t.yaml:1: case: the document must be a mapping (id:, gravity:, orbit:, bodies:, ...)");
  assert_parse_error("orbit: {altitude: 300.0e+3}\n", "t.yaml:1: id: missing");
  char text[1024];
  snprintf(text, sizeof text, "%.*s", (int)(strstr(minimal, "run:") - minimal), minimal);
  assert_parse_error(text, "t.yaml:1: run: missing");
  snprintf(text, sizeof text, "%s  t_end: 100\n", minimal);
  assert_parse_error(text, "t.yaml:10: run: give exactly one of orbits and t_end");
  /* the old zonal list is gone: J2, J3, J4 are numbers of gravity */
  assert_parse_error("id: t\n"
                     "gravity:\n"
                     "  zonal: [J2, J5]\n",
                     "t.yaml:3: gravity.zonal: unknown key");
  assert_parse_error("id: t\n"
                     "gravity: {mu: 3.986004418e+14, Re: 6378137.0, J5: 1.0e-7}\n",
                     "t.yaml:2: gravity.J5: unknown key");
  assert_parse_error("id: t\n"
                     EARTH
                     "orbit:\n"
                     "  altitude: 300.0e+3\n"
                     "  inclination: 0.1\n"
                     "  inclination_deg: 5\n",
                     "t.yaml:3: orbit: give inclination_deg or inclination, not both");
  snprintf(text, sizeof text, "%sinitial:\n  in_plane: 1\n  in_plane_deg: 1\n", minimal);
  assert_parse_error(text, "t.yaml:13: initial: give in_plane_deg or in_plane, not both");
  assert_parse_error("id: t\n"
                     EARTH
                     "orbit: {altitude: 300.0e+3}\n"
                     "bodies:\n"
                     "  - {name: a, mass: 1}\n",
                     "t.yaml:4: bodies: give none (a free tether) or at least two");
}

/*
 * A value that parses but is out of range, and an item too many, are
 * reported at the line of the value (or of the item) itself, not at the line
 * of the enclosing key.
 */
Test(case_errors, range_errors_point_at_the_value)
{
  char text[1024];
  snprintf(text, sizeof text, "%s  rtol: 2\n", minimal);
  expect_parse_error(text, "t.yaml:13: run.rtol: 2 is outside [1e-15, 0.01] (below: beyond double precision)");
  snprintf(text, sizeof text, "%.*s", (int)(strstr(minimal, "run:") - minimal), minimal);
  strcat(text, "run:\n  orbits: 1\n  dt_out: -10\n");
  expect_parse_error(text, "t.yaml:12: run.dt_out: must be positive and finite");
  expect_parse_error("id: t\n"
                     EARTH
                     "orbit:\n"
                     "  altitude: -7.0e+6\n",
                     "t.yaml:4: orbit.altitude: the orbit must lie above the surface (Re)");
  expect_parse_error("id: t\n"
                     EARTH
                     "orbit:\n"
                     "  altitude: 300.0e+3\n"
                     "  eccentricity: 1\n",
                     "t.yaml:5: orbit.eccentricity: must be in [0, 1)");
  snprintf(text, sizeof text, "%sinitial:\n  out_of_plane_deg: 90\n", minimal);
  expect_parse_error(text, "t.yaml:14: initial.out_of_plane: must be below 90 deg");
  expect_parse_error("id: t\n"
                     EARTH
                     "orbit: {altitude: 300.0e+3}\n"
                     "bodies:\n"
                     "  - {name: a, mass: 1}\n"
                     "  - {name: b, mass: 1}\n"
                     "tether:\n"
                     "  - {name: s, length: 1000, EA: 2.0e+4}\n"
                     "  - {name: u, length: 1000, EA: 2.0e+4}\n"
                     "run: {orbits: 1, dt_out: 10}\n",
                     "t.yaml:9: tether[1]: one segment more than pairs of bodies");
  expect_parse_error("id: t\n"
                     EARTH
                     "orbit: {altitude: 300.0e+3}\n"
                     "bodies: [{name: a, mass: 1}, {name: b, mass: 1}]\n"
                     "tether:\n"
                     "  - name: s\n"
                     "    length: 1000\n"
                     "    EA: -2.0e+4\n",
                     "t.yaml:8: tether[0].EA: must be positive and finite");
}

/*
 * Every message names the field with its item: "bodies[1].mass",
 * "checks[0].measure", "checks[0].tolerance", like "tether[0].EA".
 */
Test(case_errors, item_value_field_names)
{
  expect_parse_error("id: t\n"
                     EARTH
                     "orbit: {altitude: 300.0e+3}\n"
                     "bodies:\n"
                     "  - {name: a, mass: 1}\n"
                     "  - {name: b, mass: -1}\n",
                     "t.yaml:6: bodies[1].mass: must be positive");
  char text[1024];
  with_check(text, sizeof text,
             "  - {name: c, measure: frequency, column: line.theta, expected: zero, tolerance: -1, reason: r}\n");
  expect_parse_error(text, "t.yaml:14: checks[0].tolerance: must be positive and finite");
  /* an item's own fields, missing, at the item's line (block and flow) */
  expect_parse_error("id: t\n"
                     EARTH
                     "orbit: {altitude: 300.0e+3}\n"
                     "bodies:\n"
                     "  - {name: a, mass: 1}\n"
                     "  - mass: 1\n",
                     "t.yaml:6: bodies[1].name: missing");
  expect_parse_error("id: t\n"
                     EARTH
                     "orbit: {altitude: 300.0e+3}\n"
                     "bodies: [{name: a, mass: 1}, {name: b, mass: 1}]\n"
                     "tether:\n"
                     "  - {name: s, length: 1000}\n",
                     "t.yaml:6: tether[0].EA: missing");
  expect_parse_error("id: t\n"
                     EARTH
                     "orbit: {altitude: 300.0e+3}\n"
                     "bodies:\n"
                     "  - {name: a, mass: 1}\n"
                     "  - 5\n",
                     "t.yaml:6: bodies[1]: must be a mapping {name, mass}");
}

/* ---- the rules of the file format (docs/cases.md) ---- */

Test(case_rules, gravity_is_required)
{
  expect_parse_error("id: t\n"
                     "orbit: {altitude: 300.0e+3}\n",
                     "t.yaml:1: gravity: missing");
  expect_parse_error("id: t\n"
                     "gravity: 5\n",
                     "t.yaml:2: gravity: must be a mapping of key: value");
  expect_parse_error("id: t\n"
                     "gravity: {Re: 6378137.0}\n",
                     "t.yaml:2: gravity.mu: missing");
  expect_parse_error("id: t\n"
                     "gravity:\n"
                     "  mu: 3.986004418e+14\n",
                     "t.yaml:2: gravity.Re: missing");
  expect_parse_error("id: t\n"
                     "gravity:\n"
                     "  mu: -3.986004418e+14\n"
                     "  Re: 6378137.0\n",
                     "t.yaml:3: gravity.mu: must be positive and finite");
  expect_parse_error("id: t\n"
                     "gravity: {mu: 3.986004418e+14, Re: .inf}\n",
                     "t.yaml:2: gravity.Re: must be positive and finite");
  /* J2, J3, J4 optional numbers, |J| <= 0.1 */
  expect_parse_error("id: t\n"
                     "gravity:\n"
                     "  mu: 3.986004418e+14\n"
                     "  Re: 6378137.0\n"
                     "  J3: 0.2\n",
                     "t.yaml:5: gravity.J3: 0.2 is not a planet's zonal coefficient (|J| <= 0.1)");
  expect_parse_error("id: t\n"
                     "gravity: {mu: 3.986004418e+14, Re: 6378137.0, J2: [1.0e-3]}\n",
                     "t.yaml:2: gravity.J2: must be a number");
  char text[1024];
  snprintf(text, sizeof text, "id: t\ngravity: {mu: 3.986004418e+14, Re: 6378137.0, J2: 0.1, J3: -0.1, J4: 0.0}\n%s",
           strstr(minimal, "orbit:"));
  tb_case *cs = parse_ok(text);
  cr_assert_eq(tb_case_get(cs)->gravity.J2, 0.1, "|J| = 0.1 is allowed");
  cr_assert_eq(tb_case_get(cs)->gravity.J3, -0.1);
  tb_case_free(cs);
}

/* Numbers are written so that YAML 1.1 readers (PyYAML) read them as numbers
 * too; every other spelling is refused with the portable one. */
Test(case_rules, portable_numbers)
{
  static const struct {
    const char *value, *message;
  } refused[] = {
    {"1e5", "'1e5': write it as 1.0e+5 (YAML 1.1 readers such as PyYAML read '1e5' as text)"},
    {"6.0e4", "'6.0e4': write it as 6.0e+4 (YAML 1.1 readers such as PyYAML read '6.0e4' as text)"},
    {"-2.5E3", "'-2.5E3': write it as -2.5e+3 (YAML 1.1 readers such as PyYAML read '-2.5E3' as text)"},
    {"1.e5", "'1.e5': write it as 1.0e+5 (YAML 1.1 readers such as PyYAML read '1.e5' as text)"},
    {"3e-7", "'3e-7': write it as 3.0e-7 (YAML 1.1 readers such as PyYAML read '3e-7' as text)"},
    {"010", "'010': write it without leading zeros (YAML 1.1 reads them as octal)"},
    {"-.5", "'-.5': write it as -0.5 (YAML 1.1 readers such as PyYAML read '-.5' as text)"},
    {"+.5e-3", "'+.5e-3': write it as +0.5e-3 (YAML 1.1 readers such as PyYAML read '+.5e-3' as text)"},
    {"\"5000\"", "'5000' is quoted: write the number without quotes (YAML reads quoted numbers as text)"},
    {"'1.0e+5'", "'1.0e+5' is quoted: write the number without quotes (YAML reads quoted numbers as text)"},
    {"!!float 5000", "'5000' has a tag: write the number without one"},
    {"inf", "'inf': write it as .inf (YAML's infinity)"},
    {"-Infinity", "'-Infinity': write it as -.inf (YAML's infinity)"},
    {"0x10", "'0x10': write it as a plain decimal number"},
    {"1_000", "not a number: '1_000'"},
    {".nan", "not a number: '.nan'"},
    {"nan", "not a number: 'nan'"},
    {"1.0e+400", "not a number: '1.0e+400'"},
    {"\"heavy\"", "not a number: 'heavy'"},
    {"[1, 2]", "must be a number"},
  };
  for (size_t i = 0; i < sizeof refused / sizeof refused[0]; i++) {
    char text[1024];
    snprintf(text, sizeof text, "%sinitial:\n  stretch: %s\n", minimal, refused[i].value);
    expect_parse_errorf(text, "t.yaml:14: initial.stretch: %s", refused[i].message);
  }
  static const struct {
    const char *value;
    double v;
  } accepted[] = {
    {"1.0e+5", 1e5}, {"300.0e+3", 3e5}, {"1.0e-12", 1e-12}, {"5000", 5000}, {"-2", -2}, {"+7", 7}, {"0", 0},
    {"0.5", 0.5},    {".5", 0.5},       {"1.", 1},          {"1.e+5", 1e5}, {".5e+3", 500}, {"2.5E-3", 2.5e-3},
    {"-0.25", -0.25},
  };
  for (size_t i = 0; i < sizeof accepted / sizeof accepted[0]; i++) {
    char text[1024];
    snprintf(text, sizeof text, "%sinitial:\n  stretch: %s\n", minimal, accepted[i].value);
    tb_case *cs = parse_ok(text);
    cr_expect_eq(tb_case_get(cs)->initial.stretch, accepted[i].v, "%s", accepted[i].value);
    tb_case_free(cs);
  }
  /* .inf where a mass may be infinite, in each of YAML's spellings */
  static const char *const infinities[] = {".inf", ".Inf", ".INF", "+.inf"};
  for (int i = 0; i < 4; i++) {
    char text[1024];
    snprintf(text, sizeof text, "id: t\n" EARTH "orbit: {altitude: 300.0e+3}\n"
             "bodies: [{name: a, mass: %s}, {name: b, mass: 1}]\n"
             "tether: [{name: s, length: 10, EA: 1.0e+3}]\nrun: {orbits: 1, dt_out: 10}\n", infinities[i]);
    tb_case *cs = parse_ok(text);
    cr_expect(isinf(tb_case_get(cs)->bodies[0].mass) && tb_case_get(cs)->bodies[0].mass > 0, "%s", infinities[i]);
    tb_case_free(cs);
  }
  /* the Legendre list's entries are numbers of the same kind */
  char text[1024];
  snprintf(text, sizeof text, "%sinitial:\n  ring: {direction: in-plane, legendre: [1.0e-3, 1e-3]}\n", minimal);
  expect_parse_error(text, "t.yaml:14: initial.ring.legendre[1]: '1e-3': write it as 1.0e-3 (YAML 1.1 readers "
                           "such as PyYAML read '1e-3' as text)");
  snprintf(text, sizeof text, "%sinitial:\n  ring: {direction: in-plane, legendre: [.inf]}\n", minimal);
  expect_parse_error(text, "t.yaml:14: initial.ring.legendre[0]: must be finite (m)");
  snprintf(text, sizeof text, "%sinitial:\n  ring: {direction: in-plane, legendre: [\"0\"]}\n", minimal);
  expect_parse_error(text, "t.yaml:14: initial.ring.legendre[0]: '0' is quoted: write the number without quotes "
                           "(YAML reads quoted numbers as text)");
  /* an alias is not a number */
  snprintf(text, sizeof text, "%sinitial:\n  stretch: &x 1.0\n  in_plane: *x\n", minimal);
  expect_parse_error(text, "t.yaml:15: initial.in_plane: aliases (*x) are not supported in case files");
}

Test(case_rules, keys_given_twice)
{
  expect_parse_error("id: t\n"
                     EARTH
                     "id: u\n",
                     "t.yaml:3: id: given twice");
  expect_parse_error("id: t\n"
                     EARTH
                     "orbit: {altitude: 300.0e+3, altitude: 400.0e+3}\n",
                     "t.yaml:3: orbit.altitude: given twice");
  expect_parse_error("id: t\n"
                     EARTH
                     "orbit: {altitude: 300.0e+3}\n"
                     "bodies:\n"
                     "  - name: a\n"
                     "    mass: 1\n"
                     "    mass: 2\n",
                     "t.yaml:7: bodies[0].mass: given twice");
  /* the same key quoted is the same key */
  expect_parse_error("id: t\n"
                     "\"id\": u\n",
                     "t.yaml:2: id: given twice");
  char text[1024];
  with_check(text, sizeof text,
             "  - {name: c, measure: frequency, column: line.theta, expected: elastic-dumbbell.omega_out,\n" /* 14 */
             "     tolerance: 1.0e-3, reason: r, control: {kind: mu, size: 1.0, size: 2.0}}\n");      /* 15 */
  expect_parse_error(text, "t.yaml:15: checks[0].control.size: given twice");
}

Test(case_rules, one_document)
{
  char text[1024];
  snprintf(text, sizeof text, "%s---\nid: u\n", minimal);
  expect_parse_error(text, "t.yaml:13: yaml: a second YAML document: a case file holds one");
  snprintf(text, sizeof text, "%s...\n---\nid: u\n", minimal);
  expect_parse_error(text, "t.yaml:13: yaml: a second YAML document: a case file holds one");
  snprintf(text, sizeof text, "%s--- # another\nid: u\n", minimal);
  expect_parse_error(text, "t.yaml:13: yaml: a second YAML document: a case file holds one");
  /* an explicit start, or an end marker, of the one document is fine */
  snprintf(text, sizeof text, "---\n%s", minimal);
  tb_case *cs = parse_ok(text);
  tb_case_free(cs);
  snprintf(text, sizeof text, "%s...\n", minimal);
  cs = parse_ok(text);
  tb_case_free(cs);
  /* an empty text is no document */
  expect_parse_error("", "t.yaml:1: yaml: not a valid YAML document");
  expect_parse_error("# only a comment\n", "t.yaml:1: yaml: not a valid YAML document");
}

Test(case_rules, no_directives)
{
  char text[1024];
  snprintf(text, sizeof text, "%%YAML 1.2\n---\n%s", minimal);
  expect_parse_error(text, "t.yaml:1: yaml: directives ('%' lines) are not supported in case files");
  snprintf(text, sizeof text, "%s%%TAG ! tag:x\n", minimal);
  expect_parse_error(text, "t.yaml:13: yaml: directives ('%' lines) are not supported in case files");
  /* after a byte order mark, a directive still starts the line */
  expect_parse_error("\xef\xbb\xbf%YAML 1.2\n---\nid: t\n",
                     "t.yaml:1: yaml: directives ('%' lines) are not supported in case files");
  snprintf(text, sizeof text, "\xef\xbb\xbf%s", minimal);
  tb_case *bom = parse_ok(text);
  tb_case_free(bom);
  /* a lone CR ends a line for YAML: the directive after it starts a line */
  expect_parse_error("id: t\r%YAML 1.2\r", "t.yaml:2: yaml: directives ('%' lines) are not supported in case files");
  /* CR LF line ends are fine, and lines are counted once */
  expect_parse_error("id: t\r\n" EARTH "orbit:\r\n  altitudee: 1\r\n", "t.yaml:4: orbit.altitudee: unknown key");
  /* a '%' inside a line is text */
  snprintf(text, sizeof text, "%sdescription: 100%% text\n", minimal);
  tb_case *cs = parse_ok(text);
  cr_assert_str_eq(tb_case_get(cs)->description, "100% text");
  tb_case_free(cs);
}

/* libfyaml 0.7.12 never returns on "%\xDD": the pre-scan must refuse it
 * first. A child process runs it under alarm(5), so a hang fails the test
 * instead of hanging ctest. */
Test(case_rules, directive_and_stray_byte_returns_promptly)
{
  fflush(NULL);
  const pid_t pid = fork();
  cr_assert_geq(pid, 0, "fork");
  if (pid == 0) {
    alarm(5);
    tb_case *c = tb_case_create();
    if (!c) _exit(3);
    const int s = tb_case_parse(c, "t.yaml", "%\xDD", 2);
    const int ok = s == TB_VERIFY_ECASE &&
                   !strcmp(tb_case_error(c), "t.yaml:1: yaml: directives ('%' lines) are not supported in case files");
    tb_case_free(c);
    _exit(ok ? 0 : 1);
  }
  int status = 0;
  cr_assert_eq(waitpid(pid, &status, 0), pid);
  cr_assert(!WIFSIGNALED(status) || WTERMSIG(status) != SIGALRM, "tb_case_parse(\"%%\\xDD\") did not return in 5 s");
  cr_assert(WIFEXITED(status), "the child died of signal %d", WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  cr_assert_eq(WEXITSTATUS(status), 0, "wrong status or message for \"%%\\xDD\"");
  /* and the same in this process, for the exact message */
  assert_parse_error_n("%\xDD", 2, "t.yaml:1: yaml: directives ('%' lines) are not supported in case files");
  /* the stray byte alone is not UTF-8 */
  assert_parse_error_n("\xDD", 1, "t.yaml:1: file: byte 0xdd is not UTF-8 text");
}

Test(case_rules, text_only)
{
  char text[1024];
  size_t n = (size_t)snprintf(text, sizeof text, "%s", minimal);
  /* a NUL on line 5 */
  text[strstr(text, "bodies:") - text + 2] = 0;
  assert_parse_error_n(text, n, "t.yaml:5: file: contains a NUL byte (not a text file)");
  static const struct {
    const char *bytes, *message;
  } bad[] = {
    {"\x01", "t.yaml:3: file: contains the control byte 0x01"},
    {"\x1b[2J", "t.yaml:3: file: contains the control byte 0x1b"},
    {"\x7f", "t.yaml:3: file: contains the control byte 0x7f"},
    {"\x0b", "t.yaml:3: file: contains the control byte 0x0b"},
    {"\xff", "t.yaml:3: file: byte 0xff is not UTF-8 text"},
    {"\xc3", "t.yaml:3: file: byte 0xc3 is not UTF-8 text"},           /* truncated sequence */
    {"\xc0\xaf", "t.yaml:3: file: byte 0xc0 is not UTF-8 text"},       /* overlong '/' */
    {"\xed\xa0\x80", "t.yaml:3: file: byte 0xed is not UTF-8 text"},   /* a surrogate */
    {"\xf4\x90\x80\x80", "t.yaml:3: file: byte 0xf4 is not UTF-8 text"}, /* beyond U+10FFFF */
    {"\x80", "t.yaml:3: file: byte 0x80 is not UTF-8 text"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    n = (size_t)snprintf(text, sizeof text, "id: t\n" EARTH "description: x%s\n%s", bad[i].bytes,
                         strstr(minimal, "orbit:"));
    assert_parse_error_n(text, n, bad[i].message);
  }
  /* UTF-8 text, tabs and CR LF are fine */
  snprintf(text, sizeof text, "id: t\r\n" EARTH "description: \"caf\xc3\xa9\t\xe2\x82\xac \xf0\x9f\x9b\xb0\"\n%s",
           strstr(minimal, "orbit:"));
  tb_case *cs = parse_ok(text);
  cr_assert_str_eq(tb_case_get(cs)->description, "caf\xc3\xa9\t\xe2\x82\xac \xf0\x9f\x9b\xb0");
  tb_case_free(cs);
}

/* libfyaml 0.7 leaks on two '' escapes in a row (upstream issue 233, found
 * by fuzz_case): they are refused before libfyaml reads them; one escape
 * still parses. */
Test(case_rules, no_run_of_quote_escapes)
{
  static const char message[] =
      "t.yaml:3: yaml: four single quotes in a row: write a quote inside double quotes (\"it's\")";
  char text[1024];
  size_t n = (size_t)snprintf(text, sizeof text, "id: t\n" EARTH "description: 'it''''s'\n%s", strstr(minimal, "orbit:"));
  assert_parse_error_n(text, n, message);
  n = (size_t)snprintf(text, sizeof text, "id: t\n" EARTH "'''''''''''': 1\n%s", strstr(minimal, "orbit:"));
  assert_parse_error_n(text, n, message);
  snprintf(text, sizeof text, "id: t\n" EARTH "description: 'it''s'\n%s", strstr(minimal, "orbit:"));
  tb_case *cs = parse_ok(text);
  cr_assert_str_eq(tb_case_get(cs)->description, "it's");
  tb_case_free(cs);
}

Test(case_rules, at_most_one_mebibyte)
{
  /* the minimal case padded with comments to exactly 1 MiB parses; a byte
   * more is refused before anything is parsed */
  const size_t max = TB_CASE_MAX_BYTES;
  char *text = malloc(max + 2);
  cr_assert_not_null(text);
  const size_t head = strlen(minimal);
  memcpy(text, minimal, head);
  for (size_t i = head; i < max; i++) text[i] = (i - head) % 64 == 0 ? '#' : (i - head) % 64 == 63 ? '\n' : 'x';
  text[max - 1] = '\n';
  tb_case *c = tb_case_create();
  cr_assert_eq(tb_case_parse(c, "t.yaml", text, max), TB_VERIFY_OK, "%s", tb_case_error(c));
  text[max] = '\n';
  cr_assert_eq(tb_case_parse(c, "t.yaml", text, max + 1), TB_VERIFY_ECASE);
  cr_assert_str_eq(tb_case_error(c), "t.yaml:1: file: larger than 1048576 bytes (a case file is a page of YAML)");
  cr_assert_null(tb_case_get(c));
  tb_case_free(c);
  free(text);
}

Test(case_rules, names)
{
  static const struct {
    const char *name, *why;
  } bad[] = {
    {"a b", "'a b': use letters, digits, '_', '-' and '.' (not first)"},
    {".a", "'.a': use letters, digits, '_', '-' and '.' (not first)"},
    {"a/b", "'a/b': use letters, digits, '_', '-' and '.' (not first)"},
    {"\"a,b\"", "'a,b': use letters, digits, '_', '-' and '.' (not first)"},
    {"\"caf\xc3\xa9\"", "'caf\\xc3\\xa9': use letters, digits, '_', '-' and '.' (not first)"},
    {"\"a\\tb\"", "'a\\x09b': use letters, digits, '_', '-' and '.' (not first)"},
    {"\"\"", "'': use letters, digits, '_', '-' and '.' (not first)"},
    {"t", "'t' is reserved for the record's own columns"},
    {"cm", "'cm' is reserved for the record's own columns"},
    {"line", "'line' is reserved for the record's own columns"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    char text[1024];
    /* a body's name (line 6) */
    snprintf(text, sizeof text, "id: t\n" EARTH "orbit: {altitude: 300.0e+3}\nbodies:\n  - {name: x, mass: 1}\n"
             "  - {name: %s, mass: 1}\ntether: [{name: s, length: 10, EA: 1.0e+3}]\nrun: {orbits: 1, dt_out: 10}\n",
             bad[i].name);
    expect_parse_errorf(text, "t.yaml:6: bodies[1].name: %s", bad[i].why);
    /* a segment's (line 6) */
    snprintf(text, sizeof text, "id: t\n" EARTH "orbit: {altitude: 300.0e+3}\nbodies: [{name: x, mass: 1}, {name: y, mass: 1}]\n"
             "tether:\n  - {name: %s, length: 10, EA: 1.0e+3}\nrun: {orbits: 1, dt_out: 10}\n", bad[i].name);
    expect_parse_errorf(text, "t.yaml:6: tether[0].name: %s", bad[i].why);
  }
  /* every allowed character; '.' inside; 63 characters at most */
  char text[1024], name[80];
  memset(name, 'n', 63);
  name[63] = 0;
  snprintf(text, sizeof text, "id: t\n" EARTH "orbit: {altitude: 300.0e+3}\n"
           "bodies: [{name: Az_09-x.y, mass: 1}, {name: %s, mass: 1}]\n"
           "tether: [{name: t2, length: 10, EA: 1.0e+3}]\nrun: {orbits: 1, dt_out: 10}\n", name);
  tb_case *cs = parse_ok(text);
  cr_assert_str_eq(tb_case_get(cs)->bodies[0].name, "Az_09-x.y");
  cr_assert_str_eq(tb_case_get(cs)->bodies[1].name, name);
  tb_case_free(cs);
  strcat(name, "n");
  snprintf(text, sizeof text, "id: t\n" EARTH "orbit: {altitude: 300.0e+3}\n"
           "bodies: [{name: a, mass: 1}, {name: %s, mass: 1}]\n", name);
  expect_parse_error(text, "t.yaml:4: bodies[1].name: longer than 63 characters");
  /* names are unique */
  expect_parse_error("id: t\n" EARTH "orbit: {altitude: 300.0e+3}\n"
                     "bodies:\n  - {name: a, mass: 1}\n  - {name: a, mass: 1}\n",
                     "t.yaml:6: bodies[1].name: 'a' is the name of bodies[0] too");
  expect_parse_error("id: t\n" EARTH "orbit: {altitude: 300.0e+3}\n"
                     "bodies: [{name: a, mass: 1}, {name: b, mass: 1}, {name: c, mass: 1}]\n"
                     "tether:\n  - {name: s, length: 10, EA: 1.0e+3}\n  - {name: s, length: 10, EA: 1.0e+3}\n",
                     "t.yaml:7: tether[1].name: 's' is the name of tether[0] too");
  /* a check's name */
  with_check(text, sizeof text,
             "  - {name: \"a b\", measure: frequency, column: line.theta, expected: elastic-dumbbell.omega_out,\n"
             "     tolerance: 1.0e-3, reason: r}\n");
  expect_parse_error(text, "t.yaml:14: checks[0].name: 'a b': use letters, digits, '_', '-' and '.' (not first)");
  with_check(text, sizeof text,
             "  - {name: c, measure: frequency, column: line.theta, expected: elastic-dumbbell.omega_out, tolerance: 1, reason: r}\n"
             "  - {name: c, measure: frequency, column: line.phi, expected: elastic-dumbbell.omega_out, tolerance: 1, reason: r}\n");
  expect_parse_error(text, "t.yaml:15: checks[1].name: 'c' is the name of checks[0] too");
}

/* Bead (SEG.bK) and piece (SEG.sK) names of a massive segment are the
 * record's: no body or other segment may be named like them. */
Test(case_rules, names_of_beads_are_taken)
{
  static const char head[] = "id: t\n" EARTH "orbit: {altitude: 300.0e+3}\n";
  char text[1024];
  snprintf(text, sizeof text, "%sbodies:\n  - {name: lower, mass: 50}\n  - {name: tether.b1, mass: 20}\n"
           "tether: [{name: tether, length: 1000, EA: 3.888e+5, mass: 10, beads: 16}]\nrun: {t_end: 20, dt_out: 0.01}\n",
           head);
  expect_parse_error(text, "t.yaml:6: bodies[1].name: 'tether.b1' could be the name of a bead or piece of tether 'tether'");
  snprintf(text, sizeof text, "%sbodies:\n  - {name: tether.s3, mass: 50}\n  - {name: upper, mass: 20}\n"
           "tether: [{name: tether, length: 1000, EA: 3.888e+5, mass: 10, beads: 16}]\nrun: {t_end: 20, dt_out: 0.01}\n",
           head);
  expect_parse_error(text, "t.yaml:5: bodies[0].name: 'tether.s3' could be the name of a bead or piece of tether 'tether'");
  snprintf(text, sizeof text, "%sbodies: [{name: a, mass: 50}, {name: b, mass: 20}, {name: c, mass: 1}]\n"
           "tether:\n  - {name: tether, length: 1000, EA: 3.888e+5, mass: 10, beads: 16}\n"
           "  - {name: tether.s1, length: 1000, EA: 3.888e+5}\nrun: {t_end: 20, dt_out: 0.01}\n", head);
  expect_parse_error(text, "t.yaml:7: tether[1].name: 'tether.s1' could be the name of a piece of tether 'tether'");
  /* a massless segment has no beads: the name is free */
  snprintf(text, sizeof text, "%sbodies:\n  - {name: lower, mass: 50}\n  - {name: tether.b1, mass: 20}\n"
           "tether: [{name: tether, length: 1000, EA: 3.888e+5}]\nrun: {t_end: 20, dt_out: 0.01}\n", head);
  tb_case *cs = parse_ok(text);
  tb_case_free(cs);
}

Test(case_rules, ids)
{
  char text[1024];
  static const struct {
    const char *id, *shown;
  } bad[] = {
    {"../x", "../x"}, {"\"a\\nb\"", "a\\x0ab"}, {"a/b", "a/b"}, {"\"\\e[31mred\"", "\\x1b[31mred"}, {".hidden", ".hidden"},
    {"\"\"", ""},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    snprintf(text, sizeof text, "id: %s\n%s", bad[i].id, strchr(minimal, '\n') + 1);
    expect_parse_errorf(text, "t.yaml:1: id: '%s': use letters, digits, '_', '-' and '.' (not first), at most 127",
                        bad[i].shown);
  }
  char id[200];
  memset(id, 'i', 127);
  id[127] = 0;
  snprintf(text, sizeof text, "id: %s\n%s", id, strchr(minimal, '\n') + 1);
  tb_case *cs = parse_ok(text);
  cr_assert_str_eq(tb_case_get(cs)->id, id, "127 characters");
  tb_case_free(cs);
  strcat(id, "i");
  snprintf(text, sizeof text, "id: %s\n%s", id, strchr(minimal, '\n') + 1);
  expect_parse_error(text, "t.yaml:1: id: longer than 127 characters");
}

/* A file's bytes reach messages escaped: a key with an escape sequence must
 * not reach a terminal as one. */
Test(case_rules, messages_escape_bytes)
{
  expect_parse_error("id: t\n\"\\e[2J\\e[H\": 1\n", "t.yaml:2: \\x1b[2J\\x1b[H: unknown key");
  expect_parse_error("id: t\n" EARTH "orbit: {\"alt\\ritude\": 1}\n", "t.yaml:3: orbit.alt\\x0ditude: unknown key");
  expect_parse_error("id: t\n" EARTH "orbit: {altitude: \"\\e]0;pwned\\a\"}\n",
                     "t.yaml:3: orbit.altitude: not a number: '\\x1b]0;pwned\\x07'");
  char text[1024];
  with_check(text, sizeof text,
             "  - {name: c, measure: \"\\x9b2J\", column: line.theta, expected: zero, tolerance: 1, reason: r}\n");
  expect_parse_error(text, "t.yaml:14: checks[0].measure: '\\xc2\\x9b2J' is not one of frequency, amplitude, "
                           "max-deviation, max-out-of-plane, energy-drift, axial-momentum-drift, jacobi-drift, "
                           "energy-increase, decay-rate, peak, peak-time, mean-change, max-change, band-amplitude, "
                   "crossing-time, mean, slope, band-jump, slack-intervals");
}

Test(case_rules, infinite_masses)
{
  static const char head[] = "id: t\n" EARTH "orbit: {altitude: 300.0e+3}\n";
  static const char rest[] = "tether:\n  - {name: s1, length: 10, EA: 1.0e+3}\n  - {name: s2, length: 10, EA: 1.0e+3}\n"
                             "run: {orbits: 1, dt_out: 10}\n";
  char text[1024];
  snprintf(text, sizeof text, "%sbodies:\n  - {name: a, mass: .inf}\n  - {name: b, mass: 1}\n  - {name: c, mass: .inf}\n%s",
           head, rest);
  expect_parse_error(text, "t.yaml:7: bodies[2].mass: bodies[0] is infinite already: at most one infinite mass");
  snprintf(text, sizeof text, "%sbodies:\n  - {name: a, mass: 1}\n  - name: b\n    mass: .inf\n  - {name: c, mass: 1}\n%s",
           head, rest);
  expect_parse_error(text, "t.yaml:7: bodies[1].mass: only an end body may have infinite mass");
  /* at either end */
  snprintf(text, sizeof text, "%sbodies:\n  - {name: a, mass: 1}\n  - {name: b, mass: 1}\n  - {name: c, mass: .inf}\n%s",
           head, rest);
  tb_case *cs = parse_ok(text);
  tb_case_free(cs);
  /* the old two-infinite-masses case (once a simulator error) is a parse error now */
  expect_parse_error("id: t\n" EARTH "orbit: {altitude: 300.0e+3}\n"
                     "bodies: [{name: a, mass: .inf}, {name: b, mass: .inf}]\n"
                     "tether: [{name: s, length: 10, EA: 1.0e+3}]\nrun: {orbits: 1, dt_out: 10}\n",
                     "t.yaml:4: bodies[1].mass: bodies[0] is infinite already: at most one infinite mass");
  expect_parse_error("id: t\n" EARTH "orbit: {altitude: 300.0e+3}\n"
                     "bodies: [{name: a, mass: -.inf}, {name: b, mass: 1}]\n",
                     "t.yaml:4: bodies[0].mass: must be positive");
}

/* The chain hangs below its CM: its lower end must start above the surface. */
Test(case_rules, not_inside_the_planet)
{
  /* two equal masses 5 km apart: the lower end 2500 m below the CM */
  expect_parse_error("id: t\n" EARTH "orbit: {altitude: 1000.0}\n"
                     "bodies: [{name: a, mass: 1000}, {name: b, mass: 1000}]\n"
                     "tether: [{name: s, length: 5000, EA: 1.0e+3}]\nrun: {orbits: 1, dt_out: 10}\n",
                     "t.yaml:3: orbit: the tether's lower end would start 1500 m below the surface (the CM at 1000 m "
                     "above it, the lower end 2500 m below the CM)");
  tb_case *cs = parse_ok("id: t\n" EARTH "orbit: {altitude: 2501.0}\n"
                         "bodies: [{name: a, mass: 1000}, {name: b, mass: 1000}]\n"
                         "tether: [{name: s, length: 5000, EA: 1.0e+3}]\nrun: {orbits: 1, dt_out: 10}\n");
  tb_case_free(cs);
  /* an infinite lower mass is the CM: nothing hangs below it */
  cs = parse_ok("id: t\n" EARTH "orbit: {altitude: 1000.0}\n"
                "bodies: [{name: a, mass: .inf}, {name: b, mass: 1000}]\n"
                "tether: [{name: s, length: 5000, EA: 1.0e+3}]\nrun: {orbits: 1, dt_out: 10}\n");
  tb_case_free(cs);
  /* a free tether's CM is its middle */
  expect_parse_error("id: t\n" EARTH "orbit: {altitude: 1000.0}\nbodies: []\n"
                     "tether: [{name: s, length: 4000, EA: 1.0e+3, mass: 10, beads: 4}]\nrun: {orbits: 1, dt_out: 10}\n",
                     "t.yaml:3: orbit: the tether's lower end would start 1000 m below the surface (the CM at 1000 m "
                     "above it, the lower end 2000 m below the CM)");
}

Test(case_rules, run_bounds)
{
  char text[1024];
  const char *run = strstr(minimal, "run:");
  const int head = (int)(run - minimal);
  /* rtol in [1e-15, 1e-2] */
  snprintf(text, sizeof text, "%s  rtol: 1.0e-16\n", minimal);
  expect_parse_error(text, "t.yaml:13: run.rtol: 1e-16 is outside [1e-15, 0.01] (below: beyond double precision)");
  snprintf(text, sizeof text, "%s  rtol: 0.02\n", minimal);
  expect_parse_error(text, "t.yaml:13: run.rtol: 0.02 is outside [1e-15, 0.01] (below: beyond double precision)");
  snprintf(text, sizeof text, "%s  rtol: 1.0e-15\n", minimal);
  tb_case *cs = parse_ok(text);
  tb_case_free(cs);
  snprintf(text, sizeof text, "%s  rtol: 1.0e-2\n", minimal);
  cs = parse_ok(text);
  tb_case_free(cs);
  /* dt_out <= t_end */
  snprintf(text, sizeof text, "%.*srun:\n  t_end: 100\n  dt_out: 200\n", head, minimal);
  expect_parse_error(text, "t.yaml:12: run.dt_out: 200 s is longer than the run (t_end 100 s)");
  snprintf(text, sizeof text, "%.*srun:\n  t_end: 100\n  dt_out: 100\n", head, minimal);
  cs = parse_ok(text);
  tb_case_free(cs);
  /* at most 1e7 rows */
  snprintf(text, sizeof text, "%.*srun:\n  t_end: 1.0e+7\n  dt_out: 0.5\n", head, minimal);
  expect_parse_error(text, "t.yaml:12: run.dt_out: 0.5 s gives 2e+07 output rows over 1e+07 s: at most 1e+07");
  snprintf(text, sizeof text, "%.*srun:\n  t_end: 1.0e+7\n  dt_out: 1\n", head, minimal);
  cs = parse_ok(text);
  tb_case_free(cs);
  /* at most 10000 orbits, given as orbits or as t_end */
  const double P = kepler_period(EARTH_MU, EARTH_RE + 300.0e3, 0.0);
  snprintf(text, sizeof text, "%.*srun:\n  orbits: 10001\n  dt_out: 100\n", head, minimal);
  expect_parse_errorf(text, "t.yaml:11: run.orbits: %g s is 10001 orbits of %.6g s: at most 10000", 10001 * P, P);
  snprintf(text, sizeof text, "%.*srun:\n  orbits: 10000\n  dt_out: 100\n", head, minimal);
  cs = parse_ok(text);
  tb_case_free(cs);
  snprintf(text, sizeof text, "%.*srun:\n  t_end: 6.0e+7\n  dt_out: 100\n", head, minimal);
  expect_parse_errorf(text, "t.yaml:11: run.t_end: 6e+07 s is %.6g orbits of %.6g s: at most 10000", 6.0e7 / P, P);
  /* positive, finite */
  snprintf(text, sizeof text, "%.*srun:\n  orbits: 0\n  dt_out: 100\n", head, minimal);
  expect_parse_error(text, "t.yaml:11: run.orbits: must be positive and finite");
  snprintf(text, sizeof text, "%.*srun:\n  t_end: .inf\n  dt_out: 100\n", head, minimal);
  expect_parse_error(text, "t.yaml:11: run.t_end: must be positive and finite");
  snprintf(text, sizeof text, "%.*srun:\n  t_end: 100\n", head, minimal);
  expect_parse_error(text, "t.yaml:10: run.dt_out: missing");
}

/* ---- checks: what the vocabulary can evaluate for this case ---- */

/* The cases the check tests use (each changes one thing of the minimal one). */
static const char massive_head[] =
  "id: t\n" EARTH "orbit: {altitude: 300.0e+3}\n"
  "bodies: [{name: lower, mass: 50}, {name: upper, mass: 20}]\n"
  "tether: [{name: tether, length: 1000, EA: 3.888e+5, mass: 10, beads: 16}]\n"
  "run: {t_end: 20, dt_out: 0.01}\n";
static const char free_head[] =
  "id: t\n" EARTH "orbit: {altitude: 300.0e+3}\nbodies: []\n"
  "tether: [{name: tether, length: 1000, EA: 1.0e+6, mass: 100, beads: 8, discretisation: cell}]\n"
  "run: {orbits: 1, dt_out: 20}\n";
static const char infinite_head[] =
  "id: t\n" EARTH "orbit: {altitude: 300.0e+3}\n"
  "bodies: [{name: a, mass: .inf}, {name: b, mass: 100}]\n"
  "tether: [{name: s, length: 1000, EA: 2.0e+4}]\nrun: {orbits: 1, dt_out: 10}\n";
static const char damped_head[] =
  "id: t\n" EARTH "orbit: {altitude: 300.0e+3}\n"
  "bodies: [{name: a, mass: 500}, {name: b, mass: 500}]\n"
  "tether: [{name: s, length: 20.0e+3, EA: 669, damping: 2000}]\nrun: {orbits: 1, dt_out: 10}\n";
static const char j2_inclined_head[] =
  "id: t\ngravity: {mu: 3.986004418e+14, Re: 6378137.0, J2: 1.08262668e-3}\n"
  "orbit: {altitude: 300.0e+3, inclination_deg: 51.6}\n"
  "bodies: [{name: a, mass: 1000}, {name: b, mass: 500}, {name: c, mass: 50}]\n"
  "tether: [{name: s1, length: 1000, EA: 2.0e+4}, {name: s2, length: 1000, EA: 2.0e+4}]\nrun: {orbits: 1, dt_out: 10}\n";
static const char j2_equatorial_head[] =
  "id: t\ngravity: {mu: 3.986004418e+14, Re: 6378137.0, J2: 1.08262668e-3}\n"
  "orbit: {altitude: 300.0e+3, inclination_deg: 0}\n"
  "bodies: [{name: a, mass: 1000}, {name: b, mass: 500}]\n"
  "tether: [{name: s, length: 1000, EA: 2.0e+4}]\nrun: {orbits: 1, dt_out: 10}\n";
static const char spherical_inclined_head[] =
  "id: t\n" EARTH "orbit: {altitude: 300.0e+3, inclination_deg: 51.6}\n"
  "bodies: [{name: a, mass: 1000}, {name: b, mass: 500}]\n"
  "tether: [{name: s, length: 1000, EA: 2.0e+4}]\nrun: {orbits: 1, dt_out: 10}\n";

/* `measure: max-deviation` with `column: state` once crashed the command:
 * each measure with the kind of column it cannot read is refused at the
 * column's line. */
Test(case_checks, measures_and_columns)
{
  static const struct {
    const char *measure, *expected;
  } signal[] = {
    {"frequency", "elastic-dumbbell.omega_libration"},
    {"amplitude", "eccentric-pitch.amplitude"},
    {"max-deviation", "libration-coupling.theta"},
    {"decay-rate", "damped-dumbbell.decay_longitudinal"},
  };
  for (int i = 0; i < 4; i++) {
    char why[256];
    snprintf(why, sizeof why, "%s reads one column of the record (e.g. line.theta), not the state", signal[i].measure);
    expect_check_error(minimal, signal[i].measure, "state", signal[i].expected, NULL, "column", AT_COLUMN, why);
    expect_check_ok(minimal, signal[i].measure, "line.theta", signal[i].expected, NULL);
  }
  static const char *const state[] = {"max-out-of-plane", "energy-drift", "axial-momentum-drift", "jacobi-drift",
                                      "energy-increase"};
  for (int i = 0; i < 5; i++) {
    char why[256];
    snprintf(why, sizeof why, "%s reads the whole state: write column: state", state[i]);
    expect_check_error(minimal, state[i], "line.theta", "zero", NULL, "column", AT_COLUMN, why);
    expect_check_error(minimal, state[i], "a.x", "zero", NULL, "column", AT_COLUMN, why);
    expect_check_ok(minimal, state[i], "state", "zero", NULL);
  }
}

/* Each measure compares with outputs of its own kind. */
Test(case_checks, measures_and_expectations)
{
  static const struct {
    const char *measure, *column, *expected, *why;
  } bad[] = {
    {"frequency", "line.theta", "zero", "frequency cannot compare with 'zero'"},
    {"frequency", "line.theta", "eccentric-pitch.amplitude", "frequency cannot compare with 'eccentric-pitch.amplitude'"},
    {"frequency", "line.theta", "elastic-dumbbell.K", "frequency cannot compare with 'elastic-dumbbell.K'"},
    {"amplitude", "line.theta", "elastic-dumbbell.omega_out", "amplitude cannot compare with 'elastic-dumbbell.omega_out'"},
    {"amplitude", "line.theta", "zero", "amplitude cannot compare with 'zero'"},
    {"max-deviation", "line.theta", "zero", "max-deviation cannot compare with 'zero'"},
    {"max-deviation", "line.theta", "eccentric-pitch.amplitude",
     "max-deviation cannot compare with 'eccentric-pitch.amplitude'"},
    {"decay-rate", "s.length", "elastic-dumbbell.omega_longitudinal",
     "decay-rate cannot compare with 'elastic-dumbbell.omega_longitudinal'"},
    {"max-out-of-plane", "state", "elastic-dumbbell.omega_out",
     "max-out-of-plane cannot compare with 'elastic-dumbbell.omega_out'"},
    {"energy-drift", "state", "elastic-dumbbell.omega_out",
     "energy-drift cannot compare with 'elastic-dumbbell.omega_out' (it expects zero)"},
    {"axial-momentum-drift", "state", "eccentric-pitch.amplitude",
     "axial-momentum-drift cannot compare with 'eccentric-pitch.amplitude' (it expects zero)"},
    {"jacobi-drift", "state", "libration-coupling.theta",
     "jacobi-drift cannot compare with 'libration-coupling.theta' (it expects zero)"},
    {"energy-increase", "state", "damped-dumbbell.decay_longitudinal",
     "energy-increase cannot compare with 'damped-dumbbell.decay_longitudinal' (it expects zero)"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
    expect_check_error(minimal, bad[i].measure, bad[i].column, bad[i].expected, NULL, "expected", AT_EXPECTED, bad[i].why);
  /* the J3 offset is a length, for max-out-of-plane */
  static const char j3[] = "id: t\ngravity: {mu: 3.986004418e+14, Re: 6378137.0, J3: -2.53265649e-6}\n"
                           "orbit: {altitude: 300.0e+3}\nbodies: [{name: a, mass: 1000}, {name: b, mass: 500}]\n"
                           "tether: [{name: s, length: 1000, EA: 2.0e+4}]\nrun: {orbits: 1, dt_out: 10}\n";
  expect_check_ok(j3, "max-out-of-plane", "state", "j3-plane-offset.max", NULL);
  expect_check_error(j3, "frequency", "line.theta", "j3-plane-offset.max", NULL, "expected", AT_EXPECTED,
                     "frequency cannot compare with 'j3-plane-offset.max'");
  expect_check_ok(minimal, "frequency", "line.theta", "bead-model:elastic-dumbbell.omega_libration", NULL);
  expect_check_ok(damped_head, "decay-rate", "s.length", "damped-dumbbell.decay_longitudinal", NULL);
}

/* Columns must be ones the case's record has (docs/output-format.md). */
Test(case_checks, columns)
{
  static const char *const good[] = {"line.theta", "line.phi", "cm.rx", "cm.ry", "cm.rz", "cm.vx", "cm.vy", "cm.vz",
                                     "a.x", "a.y", "a.z", "a.vx", "a.vy", "b.vz", "s.length", "s.tension"};
  for (size_t i = 0; i < sizeof good / sizeof good[0]; i++)
    expect_check_ok(minimal, "frequency", good[i], "elastic-dumbbell.omega_libration", NULL);
  static const char *const bad[] = {"line.psi", "cm.x", "cm.length", "a.length", "a.tension", "s.x", "c.x", "theta",
                                    "t", "a", "s.b1.x", "line.theta.x", "A.x", "a.X", "a.x.", ".x"};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    char why[512];
    snprintf(why, sizeof why, "'%s' is not a column of this case's record (line.theta, line.phi, cm.rx.., BODY.x.., "
             "SEGMENT.length, SEGMENT.tension)", bad[i]);
    expect_check_error(minimal, "frequency", bad[i], "elastic-dumbbell.omega_libration", NULL, "column", AT_COLUMN, why);
  }
  /* a massive segment's beads SEG.b1..bN and its pieces SEG.s1..s(N+1) between end bodies */
  static const char *const beads[] = {"tether.b1.x", "tether.b16.vz", "tether.s1.tension", "tether.s17.length",
                                      "lower.x", "upper.vy"};
  for (size_t i = 0; i < sizeof beads / sizeof beads[0]; i++)
    expect_check_ok(massive_head, "frequency", beads[i], "longitudinal-modes.omega[1]", NULL);
  static const char *const not_beads[] = {"tether.b0.x", "tether.b17.x", "tether.s18.length", "tether.b01.x",
                                          "tether.b+1.x", "tether.b 1.x", "tether.b1.length", "tether.s1.x",
                                          "tether.length", "tether.tension", "tether.x", "tether.c1.x",
                                          "tether.b.x", "tether.b1x.x"};
  for (size_t i = 0; i < sizeof not_beads / sizeof not_beads[0]; i++) {
    char why[512];
    snprintf(why, sizeof why, "'%s' is not a column of this case's record (line.theta, line.phi, cm.rx.., BODY.x.., "
             "SEGMENT.length, SEGMENT.tension)", not_beads[i]);
    expect_check_error(massive_head, "frequency", not_beads[i], "longitudinal-modes.omega[1]", NULL, "column",
                       AT_COLUMN, why);
  }
  /* a free tether: N beads, N - 1 pieces */
  expect_check_ok(free_head, "frequency", "tether.b8.y", "lateral-modes.omega_in[1]", NULL);
  expect_check_ok(free_head, "frequency", "tether.s7.length", "lateral-modes.omega_in[1]", NULL);
  expect_check_error(free_head, "frequency", "tether.s8.length", "lateral-modes.omega_in[1]", NULL, "column", AT_COLUMN,
                     "'tether.s8.length' is not a column of this case's record (line.theta, line.phi, cm.rx.., "
                     "BODY.x.., SEGMENT.length, SEGMENT.tension)");
}

/* Every way an expected name can be wrong, at the expected line. */
Test(case_checks, expected_names)
{
  static const struct {
    const char *head, *measure, *expected, *why;
  } bad[] = {
    {minimal, "frequency", "no-such.thing", "'no-such' is not an analytic solution (see 'tetherbench list')"},
    {minimal, "frequency", "omega", "'omega' is not SOLUTION.OUTPUT, SOLUTION.OUTPUT[k], bead-model:SOLUTION.OUTPUT[k], "
                                    "reference, zero or a number"},
    {minimal, "frequency", "\"\"", "'' is not SOLUTION.OUTPUT, SOLUTION.OUTPUT[k], bead-model:SOLUTION.OUTPUT[k], "
                                "reference, zero or a number"},
    /* a reference history takes max-deviation only */
    {minimal, "frequency", "reference", "frequency cannot compare with 'reference'"},
    {minimal, "frequency", "elastic-dumbbell.omega_bogus",
     "'omega_bogus' is not an output of elastic-dumbbell (n, K, finite_length, stretched_length, omega_libration, "
     "omega_longitudinal, omega_out)"},
    {minimal, "frequency", "elastic-dumbbell.", "'elastic-dumbbell.': name an output of elastic-dumbbell"},
    {minimal, "frequency", "bead-model:no-such.omega", "'no-such' is not an analytic solution (see 'tetherbench list')"},
    /* a list output needs [k] */
    {massive_head, "frequency", "longitudinal-modes.omega",
     "'longitudinal-modes.omega' is a list: name one entry as longitudinal-modes.omega[k], k from 1"},
    /* [k] on a single value */
    {minimal, "frequency", "elastic-dumbbell.omega_out[1]", "'elastic-dumbbell.omega_out[1]': this output is a single "
                                                           "value (no [k])"},
    /* k from 1 to 64, digits only */
    {massive_head, "frequency", "longitudinal-modes.omega[0]",
     "'longitudinal-modes.omega[0]': the index k is an integer from 1 to 64"},
    {massive_head, "frequency", "longitudinal-modes.omega[65]",
     "'longitudinal-modes.omega[65]': the index k is an integer from 1 to 64"},
    {massive_head, "frequency", "longitudinal-modes.omega[-1]",
     "'longitudinal-modes.omega[-1]': the index k is an integer from 1 to 64"},
    {massive_head, "frequency", "\"longitudinal-modes.omega[ 1]\"",
     "'longitudinal-modes.omega[ 1]': the index k is an integer from 1 to 64"},
    {massive_head, "frequency", "longitudinal-modes.omega[+1]",
     "'longitudinal-modes.omega[+1]': the index k is an integer from 1 to 64"},
    {massive_head, "frequency", "longitudinal-modes.omega[1",
     "'longitudinal-modes.omega[1': the index k is an integer from 1 to 64"},
    {massive_head, "frequency", "longitudinal-modes.omega[1]x",
     "'longitudinal-modes.omega[1]x': the index k is an integer from 1 to 64"},
    {massive_head, "frequency", "longitudinal-modes.omega[]",
     "'longitudinal-modes.omega[]': the index k is an integer from 1 to 64"},
    /* bead-model: takes a frequency */
    {massive_head, "frequency", "bead-model:longitudinal-modes.beta[1]",
     "'bead-model:longitudinal-modes.beta[1]': bead-model: takes a frequency"},
    {minimal, "amplitude", "bead-model:eccentric-pitch.amplitude",
     "'bead-model:eccentric-pitch.amplitude': bead-model: takes a frequency"},
    /* the solution must apply to the case */
    {spherical_inclined_head, "frequency", "j2-libration.omega_in",
     "j2-libration needs an equatorial circular orbit with J2 alone"},
    {massive_head, "frequency", "lateral-modes.omega_in[1]",
     "lateral-modes is the free tether's (no end bodies, one segment with mass)"},
    {minimal, "frequency", "longitudinal-modes.omega[1]",
     "longitudinal-modes needs two end bodies and one segment with mass"},
    {minimal, "frequency", "chain-modes.omega[1]", "chain-modes is not evaluated from cases"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
    expect_check_error(bad[i].head, bad[i].measure, "line.theta", bad[i].expected, NULL, "expected", AT_EXPECTED,
                       bad[i].why);
  expect_check_ok(massive_head, "frequency", "upper.x", "longitudinal-modes.omega[64]", NULL);
  expect_check_ok(massive_head, "frequency", "upper.x", "bead-model:longitudinal-modes.omega[2]", NULL);
}

/* The old tb_checks_expected errors, now the parser's (at the expected line). */
Test(case_checks, expectations_that_do_not_apply)
{
  static const char dumbbell_head[] = "id: d\n" EARTH "orbit: {altitude: 350.0e+3, inclination_deg: 51.6}\n"
                                      "bodies: [{name: lower, mass: 2.0e+4}, {name: upper, mass: 300}]\n"
                                      "tether: [{name: tether, length: 5000, EA: 4.0e+4}]\nrun: {orbits: 1, dt_out: 10}\n";
  /* j2-libration needs an equatorial orbit: this one is inclined */
  expect_check_error(dumbbell_head, "frequency", "line.theta", "j2-libration.omega_in", NULL, "expected", AT_EXPECTED,
                     "j2-libration needs an equatorial circular orbit with J2 alone");
  expect_check_error(j2_equatorial_head, "frequency", "line.theta", "j2-libration.omega_up", NULL, "expected",
                     AT_EXPECTED, "'omega_up' is not an output of j2-libration (n, eps, omega_in, omega_out)");
  /* the elastic dumbbell needs two bodies, and spherical gravity or equatorial J2 */
  static const char three[] = "id: three\n" EARTH "orbit: {altitude: 300.0e+3}\n"
                              "bodies: [{name: a, mass: 1}, {name: b, mass: 1}, {name: c, mass: 1}]\n"
                              "tether: [{name: s, length: 10, EA: 1.0e+3}, {name: u, length: 10, EA: 1.0e+3}]\n"
                              "run: {orbits: 1, dt_out: 10}\n";
  expect_check_error(three, "frequency", "line.theta", "elastic-dumbbell.omega_libration", NULL, "expected", AT_EXPECTED,
                     "elastic-dumbbell needs two end bodies and one massless segment");
  static const char j3[] = "id: j3\ngravity: {mu: 3.986004418e+14, Re: 6378137.0, J3: -2.53265649e-6}\n"
                           "orbit: {altitude: 300.0e+3}\nbodies: [{name: a, mass: 1}, {name: b, mass: 1}]\n"
                           "tether: [{name: s, length: 10, EA: 1.0e+3}]\nrun: {orbits: 1, dt_out: 10}\n";
  expect_check_error(j3, "frequency", "line.phi", "elastic-dumbbell.omega_out", NULL, "expected", AT_EXPECTED,
                     "elastic-dumbbell applies to spherical gravity, or J2 alone in an equatorial orbit");
  expect_check_error(j3, "frequency", "line.theta", "j2-libration.omega_in", NULL, "expected", AT_EXPECTED,
                     "j2-libration needs an equatorial circular orbit with J2 alone");
  expect_check_error(j2_inclined_head, "frequency", "line.theta", "elastic-dumbbell.omega_libration", NULL, "expected",
                     AT_EXPECTED, "elastic-dumbbell needs two end bodies and one massless segment");
  expect_check_error(infinite_head, "frequency", "line.theta", "elastic-dumbbell.omega_libration", NULL, "expected",
                     AT_EXPECTED, "elastic-dumbbell needs finite masses");
  static const char eccentric[] = "id: e\n" EARTH "orbit: {altitude: 300.0e+3, eccentricity: 0.001}\n"
                                  "bodies: [{name: a, mass: 1}, {name: b, mass: 1}]\n"
                                  "tether: [{name: s, length: 10, EA: 1.0e+3}]\nrun: {orbits: 1, dt_out: 10}\n";
  expect_check_error(eccentric, "frequency", "line.theta", "elastic-dumbbell.omega_libration", NULL, "expected",
                     AT_EXPECTED, "elastic-dumbbell needs a circular orbit");
  expect_check_ok(eccentric, "amplitude", "line.theta", "eccentric-pitch.amplitude", NULL);
  /* equatorial J2: the dumbbell has it */
  expect_check_ok(j2_equatorial_head, "frequency", "line.theta", "elastic-dumbbell.omega_libration", NULL);
  expect_check_error(j2_equatorial_head, "frequency", "line.theta", "libration.omega", NULL, "expected", AT_EXPECTED,
                     "libration is for spherical gravity");
  static const char rates[] = "id: r\n" EARTH "orbit: {altitude: 300.0e+3}\n"
                              "bodies: [{name: a, mass: 1}, {name: b, mass: 1}]\n"
                              "tether: [{name: s, length: 10, EA: 1.0e+3}]\n"
                              "initial: {in_plane_deg: 5, out_of_plane: 0.01}\nrun: {orbits: 1, dt_out: 10}\n";
  expect_check_error(rates, "frequency", "line.theta", "libration.omega_at_amplitude", NULL, "expected", AT_EXPECTED,
                     "libration needs planar libration from rest: in_plane angle only");
  expect_check_error(rates, "max-deviation", "line.theta", "libration-coupling.theta", NULL, "expected", AT_EXPECTED,
                     "libration-coupling needs theta(0) = theta'(0) = phi'(0) = 0");
}

/* What the state measures need of the case, at the measure's line. */
Test(case_checks, state_measure_requirements)
{
  static const char *const energy[] = {"energy-drift", "axial-momentum-drift", "jacobi-drift", "energy-increase"};
  for (int i = 0; i < 4; i++) {
    char why[256];
    snprintf(why, sizeof why, "%s needs massless segments between bodies (a bead model's masses are not in the case)",
             energy[i]);
    expect_check_error(massive_head, energy[i], "state", "zero", NULL, "measure", AT_MEASURE, why);
    expect_check_error(free_head, energy[i], "state", "zero", NULL, "measure", AT_MEASURE, why);
    snprintf(why, sizeof why, "%s needs finite masses", energy[i]);
    expect_check_error(infinite_head, energy[i], "state", "zero", NULL, "measure", AT_MEASURE, why);
  }
  /* undamped for energy and Jacobi; damping is what energy-increase sees */
  expect_check_error(damped_head, "energy-drift", "state", "zero", NULL, "measure", AT_MEASURE,
                     "energy-drift: the case is damped, so energy is not conserved (use energy-increase)");
  expect_check_error(damped_head, "jacobi-drift", "state", "zero", NULL, "measure", AT_MEASURE,
                     "jacobi-drift: the case is damped, so energy is not conserved (use energy-increase)");
  expect_check_ok(damped_head, "energy-increase", "state", "zero", NULL);
  expect_check_ok(damped_head, "axial-momentum-drift", "state", "zero", NULL);
  /* jacobi-drift and max-out-of-plane: spherical gravity or an equatorial orbit */
  expect_check_error(j2_inclined_head, "jacobi-drift", "state", "zero", NULL, "measure", AT_MEASURE,
                     "jacobi-drift needs spherical gravity or an equatorial orbit (a zonal field turns an inclined "
                     "orbit's plane)");
  expect_check_error(j2_inclined_head, "max-out-of-plane", "state", "zero", NULL, "measure", AT_MEASURE,
                     "max-out-of-plane needs spherical gravity or an equatorial orbit (a zonal field turns an "
                     "inclined orbit's plane)");
  expect_check_ok(j2_inclined_head, "energy-drift", "state", "zero", NULL);
  expect_check_ok(j2_inclined_head, "axial-momentum-drift", "state", "zero", NULL);
  expect_check_ok(j2_equatorial_head, "jacobi-drift", "state", "zero", NULL);
  expect_check_ok(j2_equatorial_head, "max-out-of-plane", "state", "zero", NULL);
  expect_check_ok(spherical_inclined_head, "jacobi-drift", "state", "zero", NULL);
  expect_check_ok(spherical_inclined_head, "max-out-of-plane", "state", "zero", NULL);
  /* max-out-of-plane reads positions only: masses and beads are no obstacle */
  expect_check_ok(massive_head, "max-out-of-plane", "state", "zero", NULL);
  expect_check_ok(infinite_head, "max-out-of-plane", "state", "zero", NULL);
}

/* A check's negative control: {kind, size}, of a kind its measure can see. */
Test(case_checks, controls)
{
  static const struct {
    const char *head, *measure, *column, *expected, *kind;
  } seen[] = {
    {minimal, "frequency", "line.theta", "elastic-dumbbell.omega_libration", "frequency"},
    {minimal, "amplitude", "line.theta", "eccentric-pitch.amplitude", "amplitude"},
    {minimal, "max-deviation", "line.theta", "libration-coupling.theta", "amplitude"},
    {minimal, "max-out-of-plane", "state", "zero", "plane-offset"},
    {minimal, "energy-drift", "state", "zero", "velocity-drift"},
    {minimal, "axial-momentum-drift", "state", "zero", "velocity-drift"},
    {minimal, "jacobi-drift", "state", "zero", "velocity-drift"},
    {damped_head, "energy-increase", "state", "zero", "velocity-drift"},
    {damped_head, "decay-rate", "s.length", "damped-dumbbell.decay_longitudinal", "decay"},
    {minimal, "frequency", "line.theta", "elastic-dumbbell.omega_libration", "mu"},
    {minimal, "energy-drift", "state", "zero", "mu"},
    {damped_head, "decay-rate", "s.length", "damped-dumbbell.decay_longitudinal", "mu"},
  };
  for (size_t i = 0; i < sizeof seen / sizeof seen[0]; i++) {
    char extra[128], text[4096];
    snprintf(extra, sizeof extra, "    control: {kind: %s, size: 1.0e-6}\n", seen[i].kind);
    one_check(text, sizeof text, seen[i].head, seen[i].measure, seen[i].column, seen[i].expected, extra);
    tb_case *cs = parse_ok(text);
    cr_expect_str_eq(tb_case_get(cs)->checks[0].control_kind, seen[i].kind);
    cr_expect_eq(tb_case_get(cs)->checks[0].control_size, 1e-6);
    tb_case_free(cs);
  }
  /* a kind the measure cannot see */
  static const struct {
    const char *head, *measure, *column, *expected, *kind;
  } unseen[] = {
    {minimal, "frequency", "line.theta", "elastic-dumbbell.omega_libration", "decay"},
    {minimal, "frequency", "line.theta", "elastic-dumbbell.omega_libration", "amplitude"},
    {minimal, "amplitude", "line.theta", "eccentric-pitch.amplitude", "frequency"},
    {minimal, "max-out-of-plane", "state", "zero", "velocity-drift"},
    {minimal, "energy-drift", "state", "zero", "plane-offset"},
    {damped_head, "decay-rate", "s.length", "damped-dumbbell.decay_longitudinal", "amplitude"},
    {damped_head, "energy-increase", "state", "zero", "decay"},
  };
  for (size_t i = 0; i < sizeof unseen / sizeof unseen[0]; i++) {
    char extra[128], why[256];
    snprintf(extra, sizeof extra, "    control: {kind: %s, size: 1.0e-6}\n", unseen[i].kind);
    snprintf(why, sizeof why, "'%s': %s cannot see this kind of error", unseen[i].kind, unseen[i].measure);
    expect_check_error(unseen[i].head, unseen[i].measure, unseen[i].column, unseen[i].expected, extra, "control.kind",
                       AT_EXTRA, why);
  }
  /* not a kind; sizes must be positive and finite; both are needed */
  static const char *const f = "elastic-dumbbell.omega_libration";
  expect_check_error(minimal, "frequency", "line.theta", f, "    control: {kind: bogus, size: 1.0e-6}\n", "control.kind",
                     AT_EXTRA, "'bogus': not one of frequency, amplitude, velocity-drift, plane-offset, decay, mu");
  expect_check_error(minimal, "frequency", "line.theta", f, "    control: {kind: frequency, size: 0}\n", "control.size",
                     AT_EXTRA, "must be positive and finite");
  expect_check_error(minimal, "frequency", "line.theta", f, "    control: {kind: frequency, size: -1.0e-6}\n",
                     "control.size", AT_EXTRA, "must be positive and finite");
  expect_check_error(minimal, "frequency", "line.theta", f, "    control: {kind: frequency, size: .inf}\n",
                     "control.size", AT_EXTRA, "must be positive and finite");
  expect_check_error(minimal, "frequency", "line.theta", f, "    control:\n      kind: frequency\n      size: 1e-6\n",
                     "control.size", AT_EXTRA + 2, "'1e-6': write it as 1.0e-6 (YAML 1.1 readers such as PyYAML "
                                                   "read '1e-6' as text)");
  expect_check_error(minimal, "frequency", "line.theta", f, "    control: {kind: frequency}\n", "control.size", AT_EXTRA,
                     "missing");
  expect_check_error(minimal, "frequency", "line.theta", f, "    control: {size: 1.0}\n", "control.kind", AT_EXTRA,
                     "missing");
  expect_check_error(minimal, "frequency", "line.theta", f, "    control: {kind: mu, size: 1.0, sign: 1}\n",
                     "control.sign", AT_EXTRA, "unknown key");
  expect_check_error(minimal, "frequency", "line.theta", f, "    control: mu\n", "control", AT_EXTRA,
                     "must be a mapping of key: value");
}

Test(case_checks, check_fields)
{
  static const char *const f = "elastic-dumbbell.omega_libration";
  expect_check_error(minimal, "frequency", "line.theta", f, "    every_n: yes\n", "every_n", AT_EXTRA,
                     "must be true or false");
  expect_check_error(minimal, "frequency", "line.theta", f, "    weight: 2\n", "weight", AT_EXTRA, "unknown key");
  char text[2048];
  with_check(text, sizeof text, "  - 5\n");
  expect_parse_error(text, "t.yaml:14: checks[0]: must be a mapping");
  snprintf(text, sizeof text, "%schecks: {name: c}\n", minimal);
  expect_parse_error(text, "t.yaml:13: checks: must be a list");
  /* at most 16 checks: the seventeenth is refused at its line */
  char many[4096];
  snprintf(many, sizeof many, "%schecks:\n", minimal);
  for (int i = 0; i < 17; i++) {
    char line[200];
    snprintf(line, sizeof line, "  - {name: c%d, measure: frequency, column: line.theta, expected: %s, tolerance: 1, "
             "reason: r}\n", i, f);
    strcat(many, line);
  }
  expect_parse_error(many, "t.yaml:30: checks: more than 16 checks");
}

/* ---- loading ---- */

static const char valid_dumbbell[] =
  "id: unit-dumbbell\n"
  "description: a file on disk\n"
  EARTH
  "orbit:\n"
  "  altitude: 300.0e+3\n"
  "bodies: [{name: a, mass: 1000}, {name: b, mass: 500}]\n"
  "tether: [{name: s, length: 1000, EA: 2.0e+4}]\n"
  "run: {orbits: 3, dt_out: 10}\n";

Test(case_load, builtin_file_and_missing)
{
  tb_case *c = tb_case_create();
  cr_assert_eq(tb_case_load(c, "libration-in-1km"), TB_VERIFY_OK, "%s", tb_case_error(c));
  cr_assert_str_eq(tb_case_get(c)->source, "testcases/libration-in-1km.yaml");
  cr_assert_str_eq(tb_case_get(c)->id, "libration-in-1km");
  char *path = write_temp(valid_dumbbell, strlen(valid_dumbbell));
  cr_assert_eq(tb_case_load(c, path), TB_VERIFY_OK, "%s", tb_case_error(c));
  cr_assert_str_eq(tb_case_get(c)->source, path);
  cr_assert_str_eq(tb_case_get(c)->id, "unit-dumbbell");
  cr_assert_eq(tb_case_get(c)->run.orbits, 3.0);
  unlink(path);
  free(path);
  /* a file's errors name the file as given */
  static const char typo[] = "id: bad-typo\n" EARTH "orbit:\n  altitudee: 300.0e+3\n";
  path = write_temp(typo, strlen(typo));
  cr_assert_eq(tb_case_load(c, path), TB_VERIFY_ECASE);
  cr_assert_null(tb_case_get(c));
  char expected[1024];
  snprintf(expected, sizeof expected, "%s:4: orbit.altitudee: unknown key", path);
  cr_assert_str_eq(tb_case_error(c), expected);
  unlink(path);
  free(path);
  /* a missing file, after a success: the case is gone too */
  cr_assert_eq(tb_case_load(c, "libration-in-1km"), TB_VERIFY_OK);
  cr_assert_eq(tb_case_load(c, "no-such-case"), TB_VERIFY_EIO);
  cr_assert_str_eq(tb_case_error(c), "no-such-case: no built-in case of that id and no such file (see 'tetherbench list')");
  cr_assert_null(tb_case_get(c), "a failed load holds no case");
  cr_assert_eq(tb_case_load(c, "/no/such/dir/case.yaml"), TB_VERIFY_EIO);
  cr_assert_str_eq(tb_case_error(c), "/no/such/dir/case.yaml: no built-in case of that id and no such file (see "
                                     "'tetherbench list')");
  tb_case_free(c);
}

Test(case_load, what_is_not_a_case_file)
{
  tb_case *c = tb_case_create();
  char expected[1024];
  /* a directory */
  const char *dir = TB_SOURCE_DIR "/testcases";
  cr_assert_eq(tb_case_load(c, dir), TB_VERIFY_EIO);
  snprintf(expected, sizeof expected, "%s:1: file: cannot be read: Is a directory", dir);
  cr_assert_str_eq(tb_case_error(c), expected);
  cr_assert_null(tb_case_get(c));
  /* an unreadable file */
  if (geteuid() != 0) {
    char *path = write_temp(minimal, strlen(minimal));
    cr_assert_eq(chmod(path, 0), 0);
    cr_assert_eq(tb_case_load(c, path), TB_VERIFY_EIO);
    snprintf(expected, sizeof expected, "%s: cannot open: Permission denied", path);
    cr_assert_str_eq(tb_case_error(c), expected);
    unlink(path);
    free(path);
  }
  /* a file with a NUL */
  char text[512];
  const size_t n = (size_t)snprintf(text, sizeof text, "%s", minimal);
  text[3] = 0;
  char *path = write_temp(text, n);
  cr_assert_eq(tb_case_load(c, path), TB_VERIFY_ECASE);
  snprintf(expected, sizeof expected, "%s:1: file: contains a NUL byte (not a text file)", path);
  cr_assert_str_eq(tb_case_error(c), expected);
  unlink(path);
  free(path);
  /* a file of 1 MiB + 1 byte */
  char *big = malloc(TB_CASE_MAX_BYTES + 1);
  cr_assert_not_null(big);
  memset(big, '\n', TB_CASE_MAX_BYTES + 1);
  path = write_temp(big, TB_CASE_MAX_BYTES + 1);
  free(big);
  cr_assert_eq(tb_case_load(c, path), TB_VERIFY_ECASE);
  snprintf(expected, sizeof expected, "%s:1: file: larger than 1048576 bytes (a case file is a page of YAML)", path);
  cr_assert_str_eq(tb_case_error(c), expected);
  unlink(path);
  free(path);
  tb_case_free(c);
}

/* /dev/zero has no end: the load stops at the limit (or at the first NUL),
 * promptly, with a message; a child under alarm(5) proves "promptly". */
Test(case_load, dev_zero)
{
  if (access("/dev/zero", R_OK)) cr_skip_test("no /dev/zero");
  fflush(NULL);
  const pid_t pid = fork();
  cr_assert_geq(pid, 0);
  if (pid == 0) {
    alarm(5);
    tb_case *c = tb_case_create();
    const int s = c ? tb_case_load(c, "/dev/zero") : 0;
    const int ok = c && s == TB_VERIFY_ECASE && !tb_case_get(c) &&
                   (!strcmp(tb_case_error(c), "/dev/zero:1: file: larger than 1048576 bytes (a case file is a page of "
                                              "YAML)") ||
                    !strcmp(tb_case_error(c), "/dev/zero:1: file: contains a NUL byte (not a text file)"));
    tb_case_free(c);
    _exit(ok ? 0 : 1);
  }
  int status = 0;
  cr_assert_eq(waitpid(pid, &status, 0), pid);
  cr_assert(!WIFSIGNALED(status) || WTERMSIG(status) != SIGALRM, "tb_case_load(\"/dev/zero\") did not return in 5 s");
  cr_assert(WIFEXITED(status) && WEXITSTATUS(status) == 0, "wrong status or message for /dev/zero");
}

/* ---- overrides ---- */

Test(case_overrides, beads)
{
  tb_case *c = tb_case_create();
  cr_assert_eq(tb_case_set_beads(c, 8), TB_VERIFY_EINVAL);
  cr_assert_str_eq(tb_case_error(c), "no case loaded");
  cr_assert_eq(tb_case_load(c, "modes-longitudinal-fixed"), TB_VERIFY_OK, "%s", tb_case_error(c));
  cr_assert_eq(tb_case_get(c)->segments[0].beads, 16);
  cr_assert_eq(tb_case_set_beads(c, 32), TB_VERIFY_OK, "%s", tb_case_error(c));
  cr_assert_eq(tb_case_get(c)->segments[0].beads, 32);
  cr_assert_eq(tb_case_set_beads(c, 1), TB_VERIFY_OK, "between end bodies one bead will do");
  cr_assert_eq(tb_case_set_beads(c, TB_CASE_MAX_BEADS), TB_VERIFY_OK);
  cr_assert_eq(tb_case_set_beads(c, 0), TB_VERIFY_EINVAL);
  cr_assert_str_eq(tb_case_error(c), "beads: 0 is not from 1 to 1024");
  cr_assert_eq(tb_case_set_beads(c, TB_CASE_MAX_BEADS + 1), TB_VERIFY_EINVAL);
  cr_assert_str_eq(tb_case_error(c), "beads: 1025 is not from 1 to 1024");
  cr_assert_eq(tb_case_get(c)->segments[0].beads, TB_CASE_MAX_BEADS, "a refusal changes nothing");
  /* a free tether needs two */
  cr_assert_eq(tb_case_load(c, "modes-lateral-free"), TB_VERIFY_OK);
  cr_assert_eq(tb_case_set_beads(c, 1), TB_VERIFY_EINVAL);
  cr_assert_str_eq(tb_case_error(c), "beads: a free tether needs at least 2");
  cr_assert_eq(tb_case_get(c)->segments[0].beads, 8);
  cr_assert_eq(tb_case_set_beads(c, 2), TB_VERIFY_OK);
  /* no segment with mass */
  cr_assert_eq(tb_case_load(c, "libration-in-1km"), TB_VERIFY_OK);
  cr_assert_eq(tb_case_set_beads(c, 8), TB_VERIFY_EINVAL);
  cr_assert_str_eq(tb_case_error(c), "beads: libration-in-1km has no segment with mass");
  /* the checks must still apply: a bead's column may disappear */
  char text[2048];
  one_check(text, sizeof text, massive_head, "frequency", "tether.b16.x", "longitudinal-modes.omega[1]", NULL);
  cr_assert_eq(tb_case_parse(c, "t.yaml", text, strlen(text)), TB_VERIFY_OK, "%s", tb_case_error(c));
  cr_assert_eq(tb_case_set_beads(c, 8), TB_VERIFY_EINVAL);
  cr_assert_str_eq(tb_case_error(c), "beads: with 8, checks[0].column: 'tether.b16.x' is not a column of this case's "
                                     "record (line.theta, line.phi, cm.rx.., BODY.x.., SEGMENT.length, SEGMENT.tension)");
  cr_assert_eq(tb_case_get(c)->segments[0].beads, 16, "a refusal changes nothing");
  cr_assert_eq(tb_case_set_beads(c, 16), TB_VERIFY_OK);
  cr_assert_eq(tb_case_set_beads(c, 64), TB_VERIFY_OK);
  tb_case_free(c);
}

Test(case_overrides, run)
{
  tb_case *c = tb_case_create();
  cr_assert_eq(tb_case_set_run(c, "bdf", NAN, NAN, NAN), TB_VERIFY_EINVAL);
  cr_assert_str_eq(tb_case_error(c), "no case loaded");
  cr_assert_eq(tb_case_load(c, "libration-in-1km"), TB_VERIFY_OK);
  const tb_case_spec before = *tb_case_get(c);
  /* NULL and NAN keep */
  cr_assert_eq(tb_case_set_run(c, NULL, NAN, NAN, NAN), TB_VERIFY_OK);
  cr_assert_eq(memcmp(tb_case_get(c), &before, sizeof before), 0, "nothing changed");
  cr_assert_eq(tb_case_set_run(c, "adams", 1e-8, 2000, 5), TB_VERIFY_OK, "%s", tb_case_error(c));
  const tb_case_spec *s = tb_case_get(c);
  cr_assert_str_eq(s->run.integrator, "adams");
  cr_assert_eq(s->run.rtol, 1e-8);
  cr_assert_eq(s->run.t_end, 2000.0);
  cr_assert(isnan(s->run.orbits), "t_end given: no orbits");
  cr_assert_eq(s->run.dt_out, 5.0);
  cr_assert_eq(s->run.period, before.run.period);
  cr_assert_eq(s->integrator_line, 0, "no longer the file's");
  /* each refusal, named by the option; nothing changes */
  const tb_case_spec mid = *s;
  static const struct {
    const char *integrator;
    double rtol, t_end, dt_out;
    const char *message;
  } bad[] = {
    {"a b", NAN, NAN, NAN, "integrator: 'a b' is not an integrator's name"},
    {"", NAN, NAN, NAN, "integrator: '' is not an integrator's name"},
    {"sixteen-chars-xx", NAN, NAN, NAN, "integrator: 'sixteen-chars-xx' is not an integrator's name"},
    {"\x1b[2J", NAN, NAN, NAN, "integrator: '\\x1b[2J' is not an integrator's name"},
    {NULL, 1e-16, NAN, NAN, "rtol: 1e-16 is outside [1e-15, 0.01] (below: beyond double precision)"},
    {NULL, 0.1, NAN, NAN, "rtol: 0.1 is outside [1e-15, 0.01] (below: beyond double precision)"},
    {NULL, INFINITY, NAN, NAN, "rtol: inf is outside [1e-15, 0.01] (below: beyond double precision)"},
    {NULL, NAN, -1, NAN, "t_end: must be positive and finite"},
    {NULL, NAN, INFINITY, NAN, "t_end: must be positive and finite"},
    {NULL, NAN, NAN, 0, "dt_out: must be positive and finite"},
    {NULL, NAN, NAN, 3000, "dt_out: 3000 s is longer than the run (t_end 2000 s)"},
    {NULL, NAN, 1e7, 0.5, "dt_out: 0.5 s gives 2e+07 output rows over 1e+07 s: at most 1e+07"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    cr_expect_eq(tb_case_set_run(c, bad[i].integrator, bad[i].rtol, bad[i].t_end, bad[i].dt_out), TB_VERIFY_EINVAL,
                 "%s", bad[i].message);
    cr_expect_str_eq(tb_case_error(c), bad[i].message);
    cr_expect_eq(memcmp(tb_case_get(c), &mid, sizeof mid), 0, "a refusal changes nothing (%s)", bad[i].message);
  }
  char msg[256];
  const double t_end = 10001 * s->run.period;
  cr_assert_eq(tb_case_set_run(c, NULL, NAN, t_end, 100), TB_VERIFY_EINVAL);
  snprintf(msg, sizeof msg, "t_end: %g s is %.6g orbits of %.6g s: at most 10000", t_end, t_end / s->run.period,
           s->run.period);
  cr_assert_str_eq(tb_case_error(c), msg);
  tb_case_free(c);
}

Test(case_overrides, gravity)
{
  tb_case *c = tb_case_create();
  tb_gravity g = {TB_EARTH_MU, TB_EARTH_RADIUS, 0, 0, 0, {0, 0, 0}};
  cr_assert_eq(tb_case_set_gravity(c, &g), TB_VERIFY_EINVAL);
  cr_assert_str_eq(tb_case_error(c), "no case loaded");
  cr_assert_eq(tb_case_load(c, "libration-in-1km"), TB_VERIFY_OK);
  /* a what-if: mu 1e-3 higher; the Kepler period follows, t_end does not */
  const tb_case_spec before = *tb_case_get(c);
  g.mu = TB_EARTH_MU * (1 + 1e-3);
  g.J2 = TB_EARTH_J2;
  g.pole[2] = 1; /* the pole is always +z */
  cr_assert_eq(tb_case_set_gravity(c, &g), TB_VERIFY_OK, "%s", tb_case_error(c));
  const tb_case_spec *s = tb_case_get(c);
  cr_assert_eq(s->gravity.mu, g.mu);
  cr_assert_eq(s->gravity.J2, TB_EARTH_J2);
  cr_assert(s->gravity.pole[0] == 0 && s->gravity.pole[1] == 0 && s->gravity.pole[2] == 0);
  cr_assert_eq(s->run.period, kepler_period(g.mu, before.radius, 0.0));
  cr_assert_eq(s->run.t_end, before.run.t_end);
  const tb_case_spec mid = *s;
  static const struct {
    double mu, Re, J2, J3, J4;
  } bad[] = {
    {0, TB_EARTH_RADIUS, 0, 0, 0},   {-1, TB_EARTH_RADIUS, 0, 0, 0},  {INFINITY, TB_EARTH_RADIUS, 0, 0, 0},
    {NAN, TB_EARTH_RADIUS, 0, 0, 0}, {TB_EARTH_MU, 0, 0, 0, 0},       {TB_EARTH_MU, INFINITY, 0, 0, 0},
    {TB_EARTH_MU, TB_EARTH_RADIUS, 0.2, 0, 0}, {TB_EARTH_MU, TB_EARTH_RADIUS, 0, -0.2, 0},
    {TB_EARTH_MU, TB_EARTH_RADIUS, 0, 0, NAN},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    tb_gravity b = {bad[i].mu, bad[i].Re, bad[i].J2, bad[i].J3, bad[i].J4, {0, 0, 0}};
    cr_expect_eq(tb_case_set_gravity(c, &b), TB_VERIFY_EINVAL, "bad[%zu]", i);
    cr_expect_str_eq(tb_case_error(c), "gravity: mu and Re must be positive and finite, |J_n| <= 0.1");
    cr_expect_eq(memcmp(tb_case_get(c), &mid, sizeof mid), 0, "a refusal changes nothing");
  }
  /* a planet that would swallow the orbit (1 km tether, CM 5 m above its lower end) */
  tb_gravity big = {TB_EARTH_MU, TB_EARTH_RADIUS + 300e3, 0, 0, 0, {0, 0, 0}};
  cr_assert_eq(tb_case_set_gravity(c, &big), TB_VERIFY_EINVAL);
  char msg[256];
  const double depth = 1000.0 * 500 / (1.0e5 + 500);
  snprintf(msg, sizeof msg, "gravity: with Re = %.9g m the tether's lower end would start %.6g m below the surface",
           big.Re, depth);
  cr_assert_str_eq(tb_case_error(c), msg);
  cr_assert_eq(memcmp(tb_case_get(c), &mid, sizeof mid), 0);
  cr_assert_eq(tb_case_set_gravity(c, NULL), TB_VERIFY_EINVAL);
  cr_assert_str_eq(tb_case_error(c), "tb_case_set_gravity: NULL argument");
  tb_case_free(c);
}

Test(case_overrides, copy)
{
  tb_case *a = tb_case_create(), *b = tb_case_create();
  cr_assert_eq(tb_case_load(a, "modes-longitudinal-fixed"), TB_VERIFY_OK);
  cr_assert_eq(tb_case_copy(b, a), TB_VERIFY_OK);
  cr_assert_eq(memcmp(tb_case_get(b), tb_case_get(a), sizeof(tb_case_spec)), 0);
  cr_assert_neq(tb_case_get(b), tb_case_get(a), "a copy, not the same case");
  cr_assert_eq(tb_case_set_beads(b, 4), TB_VERIFY_OK);
  cr_assert_eq(tb_case_get(a)->segments[0].beads, 16, "the original is untouched");
  /* copying an empty case empties the copy */
  tb_case *empty = tb_case_create();
  cr_assert_eq(tb_case_copy(b, empty), TB_VERIFY_OK);
  cr_assert_null(tb_case_get(b));
  /* a failed case's message travels with it */
  cr_assert_eq(tb_case_load(empty, "no-such-case"), TB_VERIFY_EIO);
  cr_assert_eq(tb_case_copy(b, empty), TB_VERIFY_OK);
  cr_assert_str_eq(tb_case_error(b), tb_case_error(empty));
  cr_assert_eq(tb_case_copy(b, NULL), TB_VERIFY_EINVAL);
  cr_assert_str_eq(tb_case_error(b), "tb_case_copy: NULL argument");
  cr_assert_eq(tb_case_copy(NULL, a), TB_VERIFY_EINVAL);
  tb_case_free(a);
  tb_case_free(b);
  tb_case_free(empty);
}

/* Every entry point checks its pointers. */
Test(case_api, null_arguments)
{
  tb_case *c = tb_case_create();
  cr_assert_not_null(c);
  cr_assert_str_eq(tb_case_error(c), "", "a new case has no message");
  cr_assert_null(tb_case_get(c), "a new case holds none");
  tb_case_free(NULL);
  cr_assert_str_eq(tb_case_error(NULL), "no case (NULL)");
  cr_assert_null(tb_case_get(NULL));
  cr_assert_eq(tb_case_load(NULL, "libration-in-1km"), TB_VERIFY_EINVAL);
  cr_assert_eq(tb_case_load(c, NULL), TB_VERIFY_EINVAL);
  cr_assert_str_eq(tb_case_error(c), "tb_case_load: NULL argument");
  cr_assert_eq(tb_case_parse(NULL, "t.yaml", minimal, strlen(minimal)), TB_VERIFY_EINVAL);
  cr_assert_eq(tb_case_parse(c, NULL, minimal, strlen(minimal)), TB_VERIFY_EINVAL);
  cr_assert_str_eq(tb_case_error(c), "tb_case_parse: NULL argument");
  cr_assert_eq(tb_case_parse(c, "t.yaml", NULL, 5), TB_VERIFY_EINVAL);
  cr_assert_str_eq(tb_case_error(c), "tb_case_parse: NULL argument");
  cr_assert_eq(tb_case_parse(c, "t.yaml", NULL, 0), TB_VERIFY_ECASE, "no text: an empty file");
  cr_assert_str_eq(tb_case_error(c), "t.yaml:1: yaml: not a valid YAML document");
  cr_assert_eq(tb_case_copy(NULL, NULL), TB_VERIFY_EINVAL);
  cr_assert_eq(tb_case_set_beads(NULL, 8), TB_VERIFY_EINVAL);
  cr_assert_eq(tb_case_set_run(NULL, NULL, NAN, NAN, NAN), TB_VERIFY_EINVAL);
  tb_gravity g = {TB_EARTH_MU, TB_EARTH_RADIUS, 0, 0, 0, {0, 0, 0}};
  cr_assert_eq(tb_case_set_gravity(NULL, &g), TB_VERIFY_EINVAL);
  cr_assert_eq(tb_case_set_gravity(NULL, NULL), TB_VERIFY_EINVAL);
  cr_assert_null(tb_case_builtin_id(-1));
  cr_assert_null(tb_case_builtin_id(tb_case_builtin_count()));
  cr_assert_null(tb_case_builtin_text(-1));
  cr_assert_null(tb_case_builtin_text(tb_case_builtin_count()));
  /* a source name longer than the spec holds is cut, not overrun */
  char source[600];
  memset(source, 's', sizeof source - 1);
  source[sizeof source - 1] = 0;
  cr_assert_eq(tb_case_parse(c, source, minimal, strlen(minimal)), TB_VERIFY_OK);
  cr_assert_eq(strlen(tb_case_get(c)->source), sizeof tb_case_get(c)->source - 1);
  /* status messages */
  static const int codes[] = {TB_VERIFY_OK,     TB_VERIFY_EINVAL,    TB_VERIFY_ECASE, TB_VERIFY_ERECORD,
                              TB_VERIFY_ENOMEM, TB_VERIFY_EPROVIDER, TB_VERIFY_EIO};
  for (int i = 0; i < 7; i++) {
    cr_assert_not_null(tb_verify_strerror(codes[i]));
    for (int j = 0; j < i; j++) cr_assert_str_neq(tb_verify_strerror(codes[i]), tb_verify_strerror(codes[j]));
  }
  cr_assert_str_eq(tb_verify_strerror(-1), "not a status of the tetherbench verification engine");
  tb_case_free(c);
}

/* ---- the built-in cases ---- */

Test(case_builtin, every_case_loads)
{
  const int n = tb_case_builtin_count();
  cr_assert_geq(n, 1);
  cr_assert_eq(n, tb_builtin_case_count);
  for (int i = 0; i < n; i++) {
    const char *id = tb_case_builtin_id(i);
    cr_assert_not_null(id);
    if (i > 0) cr_assert_lt(strcmp(tb_case_builtin_id(i - 1), id), 0, "ids sorted and unique at %s", id);
    tb_case *c = tb_case_create();
    cr_assert_eq(tb_case_load(c, id), TB_VERIFY_OK, "%s", tb_case_error(c));
    const tb_case_spec *s = tb_case_get(c);
    char source[300];
    snprintf(source, sizeof source, "testcases/%s.yaml", id);
    cr_assert_str_eq(s->source, source);
    cr_assert_str_eq(s->id, id, "the id inside %s", source);
    cr_assert_gt(strlen(s->description), 0, "%s: a description", id);
    cr_assert_geq(s->nchecks, 1, "%s: a built-in case has checks", id);
    cr_assert(isfinite(s->run.t_end) && s->run.t_end > 0, "%s: t_end %g", id, s->run.t_end);
    cr_assert(s->run.dt_out > 0 && s->run.dt_out <= s->run.t_end, "%s: dt_out %g", id, s->run.dt_out);
    cr_assert(isfinite(s->run.period) && s->run.period > 0, "%s: period", id);
    /* the compiled-in text is the file's, byte for byte */
    char path[600];
    snprintf(path, sizeof path, "%s/testcases/%s.yaml", TB_SOURCE_DIR, id);
    char *file = read_whole(path);
    cr_assert_not_null(file, "%s", path);
    cr_assert_str_eq(tb_case_builtin_text(i), file, "%s is compiled in as it is", path);
    free(file);
    /* and loads from the file to the same case */
    tb_case *f = tb_case_create();
    cr_assert_eq(tb_case_load(f, path), TB_VERIFY_OK, "%s", tb_case_error(f));
    tb_case_spec a = *tb_case_get(f), b = *s;
    memset(a.source, 0, sizeof a.source);
    memset(b.source, 0, sizeof b.source);
    cr_assert_eq(memcmp(&a, &b, sizeof a), 0, "%s: the file and the built-in case differ", id);
    tb_case_free(f);
    /* every check names an analytic value that applies to the case */
    for (int k = 0; k < s->nchecks; k++) {
      const tb_check_spec *ck = &s->checks[k];
      char why[512] = "";
      const char *field = NULL;
      cr_assert_eq(tb_check_validate(s, ck, why, sizeof why, &field), 0, "%s: %s: %s", id, ck->name, why);
      tb_expectation x;
      cr_assert_eq(tb_expectation_parse(ck->expected, &x, why, sizeof why), 0, "%s: %s", id, why);
      if (x.reference) {
        /* no analytic value: the compiled-in reference output has the column */
        const char *ref = tb_case_reference(id);
        cr_assert_not_null(ref, "%s: %s: no reference output", id, ck->name);
        char header[2 * TB_NAME_MAX + 4];
        snprintf(header, sizeof header, ",%s", ck->column);
        cr_assert_not_null(strstr(ref, header), "%s: the reference has no column %s", id, ck->column);
        cr_assert_gt(strlen(ck->reason), 0, "%s: check %s needs a reason", id, ck->name);
        continue;
      }
      x.bead_model = false; /* its continuum target */
      double v = NAN;
      cr_assert_eq(tb_expectation_value(&x, c, 0.0, &v, why, sizeof why), 0, "%s: %s: %s", id, ck->expected, why);
      cr_assert(isfinite(v), "%s: %s = %g", id, ck->expected, v);
      cr_assert_gt(strlen(ck->reason), 0, "%s: check %s needs a reason", id, ck->name);
      cr_assert_gt(ck->line, 0);
    }
    tb_case_free(c);
  }
}

/* initial.unstretched: a boolean, and not together with a stretch (both set
 * the segments' initial lengths). */
Test(case_rules, unstretched)
{
  char text[1024];
  snprintf(text, sizeof text, "%sinitial:\n  unstretched: true\n", minimal);
  tb_case *cs = parse_ok(text);
  cr_assert_eq(tb_case_get(cs)->initial.unstretched, 1);
  tb_case_free(cs);
  cs = parse_ok(minimal);
  cr_assert_eq(tb_case_get(cs)->initial.unstretched, 0);
  tb_case_free(cs);
  snprintf(text, sizeof text, "%sinitial:\n  unstretched: yes\n", minimal);
  expect_parse_errorf(text, "t.yaml:14: initial.unstretched: must be true or false");
  snprintf(text, sizeof text, "%sinitial:\n  stretch: 0.1\n  unstretched: true\n", minimal);
  expect_parse_errorf(text, "t.yaml:15: initial.unstretched: give either unstretched or stretch, not both");
}

/* initial.ring as a list: one shape per direction (a tether bowed in and out
 * of plane at once); a direction twice is refused. */
Test(case_rules, rings_in_several_directions)
{
  char text[1024];
  snprintf(text, sizeof text,
           "%sinitial:\n  ring: [{direction: in-plane, legendre: [0, 1.0e-3]}, "
           "{direction: out-of-plane, legendre: [0, 0, -2.0e-3]}]\n",
           minimal);
  tb_case *cs = parse_ok(text);
  const tb_case_spec *c = tb_case_get(cs);
  cr_assert_eq(c->initial.nrings, 2);
  cr_assert_eq(c->initial.rings[0].direction, TB_RING_ACROSS);
  cr_assert_eq(c->initial.rings[0].terms, 2);
  cr_assert_eq(c->initial.rings[0].coeffs[1], 1e-3);
  cr_assert_eq(c->initial.rings[1].direction, TB_RING_NORMAL);
  cr_assert_eq(c->initial.rings[1].terms, 3);
  cr_assert_eq(c->initial.rings[1].coeffs[2], -2e-3);
  tb_case_free(cs);
  snprintf(text, sizeof text,
           "%sinitial:\n  ring: [{direction: in-plane, legendre: [0]}, {direction: in-plane, legendre: [1.0e-3]}]\n",
           minimal);
  expect_parse_errorf(text, "t.yaml:14: initial.ring[1].direction: a second in-plane shape: give one per direction");
  snprintf(text, sizeof text, "%sinitial:\n  ring: [1.0e-3]\n", minimal);
  expect_parse_errorf(text, "t.yaml:14: initial.ring[0]: must be a mapping {direction, legendre}");
  snprintf(text, sizeof text, "%sinitial:\n  ring: in-plane\n", minimal);
  expect_parse_errorf(text, "t.yaml:14: initial.ring: must be {direction, legendre} or a list of them");
}

/* initial.impulse: a body of the case and three numbers. */
Test(case_rules, impulse)
{
  char text[1024];
  snprintf(text, sizeof text, "%sinitial:\n  impulse: {body: b, dv: [0, 1.0e-1, -2.5e-2]}\n", minimal);
  tb_case *cs = parse_ok(text);
  const tb_case_spec *c = tb_case_get(cs);
  cr_assert_eq(c->initial.impulse_body, 1);
  cr_assert_eq(c->initial.impulse[0], 0.0);
  cr_assert_eq(c->initial.impulse[1], 0.1);
  cr_assert_eq(c->initial.impulse[2], -0.025);
  tb_case_free(cs);
  snprintf(text, sizeof text, "%sinitial:\n  impulse: {body: c, dv: [0, 1.0e-1, 0]}\n", minimal);
  expect_parse_errorf(text, "t.yaml:14: initial.impulse.body: 'c' is not a body of the case");
  snprintf(text, sizeof text, "%sinitial:\n  impulse: {body: b, dv: [0, 1.0e-1]}\n", minimal);
  expect_parse_errorf(text, "t.yaml:14: initial.impulse.dv: give 3 numbers (m/s): radial, along-track, orbit normal");
  snprintf(text, sizeof text, "%sinitial:\n  impulse: {body: b, dv: [0, .inf, 0]}\n", minimal);
  expect_parse_errorf(text, "t.yaml:14: initial.impulse.dv[1]: must be finite (m/s)");
}

/* amplitude_correction: pendulum, for a frequency of planar libration from
 * rest only. */
Test(case_rules, pendulum_amplitude_correction)
{
  static const char head[] = "%sinitial:\n  in_plane_deg: 0.5\n%s"
                             "checks:\n  - {name: w, measure: %s, column: line.theta, expected: "
                             "elastic-dumbbell.omega_libration, amplitude_correction: %s, tolerance: 1.0e-8, reason: r}\n";
  char text[2048];
  snprintf(text, sizeof text, head, minimal, "", "frequency", "pendulum");
  tb_case *cs = parse_ok(text);
  cr_assert_eq(tb_case_get(cs)->checks[0].pendulum_correction, 1);
  tb_case_free(cs);
  snprintf(text, sizeof text, head, minimal, "", "frequency", "none");
  cs = parse_ok(text);
  cr_assert_eq(tb_case_get(cs)->checks[0].pendulum_correction, 0);
  tb_case_free(cs);
  snprintf(text, sizeof text, head, minimal, "", "frequency", "quartic");
  expect_parse_errorf(text, "t.yaml:16: checks[0].amplitude_correction: 'quartic' is not none, pendulum or out-of-plane");
  snprintf(text, sizeof text, head, minimal, "", "amplitude", "pendulum");
  expect_parse_errorf(text, "t.yaml:16: checks[0].amplitude_correction: pendulum corrects a frequency: the measure is amplitude");
  snprintf(text, sizeof text, head, minimal, "  out_of_plane_deg: 0.1\n", "frequency", "pendulum");
  expect_parse_errorf(text, "t.yaml:17: checks[0].amplitude_correction: pendulum needs planar libration from rest: an "
                            "in_plane angle and nothing else");
  /* out-of-plane: libration from rest out of the plane only */
  static const char roll[] = "%sinitial:\n  out_of_plane_deg: 0.5\n%s"
                             "checks:\n  - {name: w, measure: %s, column: line.phi, expected: "
                             "elastic-dumbbell.omega_out, amplitude_correction: %s, tolerance: 1.0e-8, reason: r}\n";
  snprintf(text, sizeof text, roll, minimal, "", "frequency", "out-of-plane");
  cs = parse_ok(text);
  cr_assert_eq(tb_case_get(cs)->checks[0].pendulum_correction, TB_CORRECTION_OUT_OF_PLANE);
  tb_case_free(cs);
  snprintf(text, sizeof text, roll, minimal, "  in_plane_deg: 0.1\n", "frequency", "out-of-plane");
  expect_parse_errorf(text, "t.yaml:17: checks[0].amplitude_correction: out-of-plane needs libration from rest out of "
                            "the plane: an out_of_plane angle and nothing else");
  snprintf(text, sizeof text, roll, minimal, "", "amplitude", "out-of-plane");
  expect_parse_errorf(text, "t.yaml:16: checks[0].amplitude_correction: out-of-plane corrects a frequency: the measure "
                            "is amplitude");
}

Test(case_rules, peak_measures_need_the_reference)
{
  static const char base[] =
    "id: p\n" EARTH "orbit: {altitude: 300000.0}\n"
    "bodies: [{name: a, mass: 1000}, {name: b, mass: 100}]\n"
    "tether: [{name: s, length: 1000, EA: 1.0e+4}]\n"
    "run: {orbits: 1, dt_out: 5}\n"
    "checks:\n"
    "  - {name: p, measure: peak, column: s.tension, expected: zero, tolerance: 1.0e-6, reason: r}\n";
  tb_case *c = tb_case_create();
  cr_assert_eq(tb_case_parse(c, "t.yaml", base, strlen(base)), TB_VERIFY_ECASE);
  cr_assert(strstr(tb_case_error(c), "peak cannot compare with 'zero'"), "%s", tb_case_error(c));
  static const char analytic[] =
    "id: p\n" EARTH "orbit: {altitude: 300000.0}\n"
    "bodies: [{name: a, mass: 1000}, {name: b, mass: 100}]\n"
    "tether: [{name: s, length: 1000, EA: 1.0e+4}]\n"
    "initial: {out_of_plane: 0.01}\n"
    "run: {orbits: 1, dt_out: 5}\n"
    "checks:\n"
    "  - {name: p, measure: peak-time, column: line.theta, expected: libration-coupling.theta, tolerance: 1.0e-6, "
    "reason: r}\n";
  cr_assert_eq(tb_case_parse(c, "t.yaml", analytic, strlen(analytic)), TB_VERIFY_ECASE);
  cr_assert(strstr(tb_case_error(c), "peak-time compares with the case's reference output: write expected: reference"),
            "%s", tb_case_error(c));
  tb_case_free(c);
}

/* slack-intervals reads a tension and compares with the reference only; a
 * control of the kind that moves times (frequency) applies, one that
 * scales the column (amplitude: zero stays zero) does not. */
Test(case_rules, slack_intervals_needs_a_tension_and_the_reference)
{
  static const char head[] =
    "id: p\n" EARTH "orbit: {altitude: 300000.0}\n"
    "bodies: [{name: a, mass: 1000}, {name: b, mass: 100}]\n"
    "tether: [{name: s, length: 1000, EA: 1.0e+4}]\n"
    "run: {orbits: 1, dt_out: 5}\n"
    "checks:\n";
  static const struct {
    const char *check, *error;
  } bad[] = {
    {"  - {name: k, measure: slack-intervals, column: s.length, expected: reference, tolerance: 0.1, reason: r}\n",
     "t.yaml:8: checks[0].column: slack-intervals reads a segment's tension (SEGMENT.tension), not 's.length'"},
    {"  - {name: k, measure: slack-intervals, column: s.tension, expected: zero, tolerance: 0.1, reason: r}\n",
     "t.yaml:8: checks[0].expected: slack-intervals cannot compare with 'zero'"},
    {"  - {name: k, measure: slack-intervals, column: s.tension, expected: reference, tolerance: 0.1, reason: r, "
     "control: {kind: amplitude, size: 1.0e-3}}\n",
     "t.yaml:8: checks[0].control.kind: 'amplitude': slack-intervals cannot see this kind of error"},
  };
  char text[2048];
  tb_case *c = tb_case_create();
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    snprintf(text, sizeof text, "%s%s", head, bad[i].check);
    cr_assert_eq(tb_case_parse(c, "t.yaml", text, strlen(text)), TB_VERIFY_ECASE, "%s", bad[i].check);
    cr_assert(strstr(tb_case_error(c), bad[i].error), "%s\nexpected: %s", tb_case_error(c), bad[i].error);
  }
  /* the control: a tension, the reference, a clock error */
  snprintf(text, sizeof text, "%s%s", head,
           "  - {name: k, measure: slack-intervals, column: s.tension, expected: reference, tolerance: 0.1, "
           "reason: r, control: {kind: frequency, size: 1.0e-5}}\n");
  cr_assert_eq(tb_case_parse(c, "t.yaml", text, strlen(text)), TB_VERIFY_OK, "%s", tb_case_error(c));
  tb_case_free(c);
}

/* ---- crawl: the elevator's controlled segments (docs/cases.md, "Crawl") ---- */

/* Three bodies (station, elevator, upper) on two massless segments; lines 1-13. */
static const char crawl_head[] =
  "id: t\n"                                    /*  1 */
  EARTH                                        /*  2 */
  "orbit:\n"                                   /*  3 */
  "  altitude: 400.0e+3\n"                     /*  4 */
  "bodies:\n"                                  /*  5 */
  "  - {name: a, mass: 1000}\n"                /*  6 */
  "  - {name: e, mass: 500}\n"                 /*  7 */
  "  - {name: b, mass: 800}\n"                 /*  8 */
  "tether:\n"                                  /*  9 */
  "  - {name: s2, length: 1000, EA: 2.0e+4}\n" /* 10 */
  "  - {name: s3, length: 9000, EA: 2.0e+4}\n" /* 11 */
  "run: {t_end: 100, dt_out: 10}\n"            /* 12 */
  "# the crawl follows\n";                     /* 13 */

static void crawl_text(char *out, size_t n, const char *crawl)
{
  snprintf(out, n, "%scrawl:\n%s", crawl_head, crawl);
}

Test(case_crawl, parsed)
{
  char text[2048];
  crawl_text(text, sizeof text,
             "  law: re\n  distance: 10\n  alpha_inv: 400\n  gamma: 4\n  delay: 1000\n  tau: 1.0e-3\n"
             "  start: 1000\n  lengthens: s2\n  shortens: s3\n");
  tb_case *c = parse_ok(text);
  const tb_case_spec *s = tb_case_get(c);
  cr_assert_eq(s->crawl.active, 1);
  cr_assert_eq(s->crawl.law.kind, TB_CRAWL_RE);
  cr_assert_eq(s->crawl.law.distance, 10.0);
  cr_assert_eq(s->crawl.law.alpha_inv, 400.0);
  cr_assert_eq(s->crawl.law.gamma, 4.0);
  cr_assert_eq(s->crawl.law.delay, 1000.0);
  cr_assert_eq(s->crawl.law.tau, 1e-3);
  cr_assert_eq(s->crawl.start, 1000.0);
  cr_assert_eq(s->crawl.lengthens, 0);
  cr_assert_eq(s->crawl.shortens, 1);
  cr_assert_eq(s->crawl.line, 14);
  tb_case_free(c);
  /* MHT: chi instead of delay; tau defaults to 1e-3, start to 0; one segment alone */
  crawl_text(text, sizeof text, "  law: mht\n  distance: 10\n  alpha_inv: 400\n  gamma: 4\n  chi: 0.2\n  shortens: s3\n");
  c = parse_ok(text);
  s = tb_case_get(c);
  cr_assert_eq(s->crawl.law.kind, TB_CRAWL_MHT);
  cr_assert_eq(s->crawl.law.chi, 0.2);
  cr_assert_eq(s->crawl.law.tau, 1e-3);
  cr_assert_eq(s->crawl.start, 0.0);
  cr_assert_eq(s->crawl.lengthens, -1);
  cr_assert_eq(s->crawl.shortens, 1);
  tb_case_free(c);
  /* no crawl: inactive, no segments */
  c = parse_ok(minimal);
  cr_assert_eq(tb_case_get(c)->crawl.active, 0);
  cr_assert_eq(tb_case_get(c)->crawl.lengthens, -1);
  tb_case_free(c);
}

Test(case_crawl, refused_with_file_line_field)
{
  char text[2048];
#define RE_KEYS "  law: re\n  distance: 10\n  alpha_inv: 400\n  gamma: 4\n  delay: 1000\n" /* lines 15-19 */
  crawl_text(text, sizeof text, "  law: linear\n  distance: 10\n");
  expect_parse_error(text, "t.yaml:15: crawl.law: 'linear' is not re, mht or mimcl");
  crawl_text(text, sizeof text, RE_KEYS "  speed: 1\n  lengthens: s2\n");
  expect_parse_error(text, "t.yaml:20: crawl.speed: unknown key");
  crawl_text(text, sizeof text, RE_KEYS "  chi: 0.2\n  lengthens: s2\n");
  expect_parse_error(text, "t.yaml:20: crawl.chi: the re law has no chi (chi is MHT's and MIMCL's share of the distance "
                           "in the ramps)");
  crawl_text(text, sizeof text, "  law: mimcl\n  distance: 10\n  alpha_inv: 400\n  gamma: 4\n  delay: 5\n");
  expect_parse_error(text, "t.yaml:19: crawl.delay: the mimcl law has no delay (delay is RE's Dt)");
  crawl_text(text, sizeof text, "  law: re\n  distance: -10\n");
  expect_parse_error(text, "t.yaml:16: crawl.distance: must be positive and finite");
  crawl_text(text, sizeof text, "  law: mht\n  distance: 10\n  alpha_inv: 400\n  gamma: 0.25\n");
  expect_parse_error(text, "t.yaml:18: crawl.gamma: the mht ramp's gamma must be >= 0.5");
  crawl_text(text, sizeof text, "  law: mht\n  distance: 10\n  alpha_inv: 400\n  gamma: 4\n  chi: 1.5\n");
  expect_parse_error(text, "t.yaml:19: crawl.chi: must be in (0, 1]");
  crawl_text(text, sizeof text, RE_KEYS "  tau: 1\n  lengthens: s2\n");
  expect_parse_error(text, "t.yaml:20: crawl.tau: must be in (0, 1)");
  crawl_text(text, sizeof text, RE_KEYS "  start: -1\n  lengthens: s2\n");
  expect_parse_error(text, "t.yaml:20: crawl.start: must be >= 0 and finite");
  crawl_text(text, sizeof text, RE_KEYS "  lengthens: s9\n");
  expect_parse_error(text, "t.yaml:20: crawl.lengthens: 's9' is not a segment of the tether");
  crawl_text(text, sizeof text, RE_KEYS);
  expect_parse_error(text, "t.yaml:14: crawl: name the segment that lengthens, shortens, or both");
  crawl_text(text, sizeof text, RE_KEYS "  lengthens: s2\n  shortens: s2\n");
  expect_parse_error(text, "t.yaml:21: crawl.shortens: 's2' cannot both lengthen and shorten");
  crawl_text(text, sizeof text, "  law: re\n  distance: 9000\n  alpha_inv: 400\n  gamma: 4\n  delay: 1000\n"
                                "  shortens: s3\n");
  expect_parse_error(text, "t.yaml:14: crawl.distance: 9000 m would use up 's3' (9000 m unstretched)");
  crawl_text(text, sizeof text, "  - law: re\n");
  expect_parse_error(text, "t.yaml:14: crawl: must be a mapping of key: value");
#undef RE_KEYS
}

Test(case_crawl, energy_measures_refused)
{
  /* the control does work: energy, Jacobi and energy-increase checks are refused */
  char head[2048], text[4096];
  crawl_text(head, sizeof head, "  law: re\n  distance: 10\n  alpha_inv: 400\n  gamma: 4\n  delay: 1000\n  lengthens: s2\n");
  const int at = text_lines(head) + AT_MEASURE;
  static const char *const m[] = {"energy-drift", "jacobi-drift", "energy-increase"};
  for (int i = 0; i < 3; i++) {
    one_check(text, sizeof text, head, m[i], "state", "zero", NULL);
    expect_parse_errorf(text, "t.yaml:%d: checks[0].measure: %s needs fixed unstretched lengths: the case's crawl does "
                              "work on the system", at, m[i]);
  }
  /* the axial angular momentum is still conserved (zonal gravity, internal forces) */
  one_check(text, sizeof text, head, "axial-momentum-drift", "state", "zero", NULL);
  tb_case_free(parse_ok(text));
}

Test(case_crawl, massive_segments)
{
  char text[2048];
  /* alone, a massive segment has no crawler to say which piece changes */
  snprintf(text, sizeof text,
           "id: t\n" EARTH "orbit: {altitude: 400.0e+3}\n"
           "bodies:\n  - {name: a, mass: 1000}\n  - {name: b, mass: 500}\n"
           "tether:\n  - {name: s, length: 1000, EA: 2.0e+4, mass: 5, beads: 2}\n"
           "run: {t_end: 100}\n"
           "crawl: {law: re, distance: 1, alpha_inv: 10, gamma: 4, delay: 0, lengthens: s}\n");
  expect_parse_error(text, "t.yaml:10: crawl.lengthens: 's' is massive: it crawls only beside a crawler (give lengthens "
                           "and shortens), whose side fixes the piece that changes");
  /* Beside the crawler: s3's piece next to it is 9000/(N + 1) m (node) or
   * half a cell (cell), which the distance must not use up: passing a bead
   * is refused without a pass gap, at parse time and when converge sets
   * the bead count. */
  static const char head[] = "id: t\n" EARTH "orbit: {altitude: 400.0e+3}\n"                 /* 1-3 */
                             "bodies:\n  - {name: p, mass: 2000}\n  - {name: a, mass: 1000}\n" /* 4-6 */
                             "  - {name: e, mass: 500}\n  - {name: b, mass: 800}\n"           /* 7-8 */
                             "tether:\n  - {name: s1, length: 1000, EA: 2.0e+4, mass: 3, beads: 2}\n" /* 9-10 */
                             "  - {name: s2, length: 1000, EA: 2.0e+4, mass: 1, beads: 1}\n"  /* 11 */
                             "  - {name: s3, length: 9000, EA: 2.0e+4, mass: 9, beads: 2%s}\n" /* 12 */
                             "run: {t_end: 100, dt_out: 10}\n"                                /* 13 */
                             "crawl: {law: re, distance: %s, alpha_inv: 400, gamma: 4, delay: 1000, "
                             "lengthens: s2, shortens: s3%s}\n";                             /* 14 */
  snprintf(text, sizeof text, head, "", "2999", ", balances: s1");
  tb_case *c = parse_ok(text);
  const tb_case_spec *sp = tb_case_get(c);
  cr_assert_eq(sp->crawl.lengthens, 1);
  cr_assert_eq(sp->crawl.shortens, 2);
  /* The balance moves everything below s1's piece next to the station: p
   * and s1's beads, 2000 + 3 - 3/6 kg (the half piece lumped into a stays);
   * the crawler carries the half pieces of s2 and s3 lumped into it: 500 +
   * 1/4 + 9/6 kg. Negative control: the bodies' masses alone give 0.25. */
  const double f = (500.0 + 0.25 + 1.5) / (2000.0 + 3.0 - 0.5);
  cr_assert(fabs(sp->crawl.balance_factor - f) <= 1e-15 * f, "balance factor %.17g, expected %.17g",
            sp->crawl.balance_factor, f);
  cr_assert(fabs(sp->crawl.balance_factor - 0.25) > 1e-4);
  /* 4 beads: s3's piece next to the crawler is 1800 m, too short for 2999 m */
  cr_assert_eq(tb_case_set_beads(c, 4), TB_VERIFY_EINVAL);
  /* the RE law (2999 m, 1/alpha = 400 s, gamma 4, Dt = 1000 s) reaches 1800 m at 1797.7 s (tb_crawl_time_at) */
  cr_assert_str_eq(tb_case_error(c), "beads: with 4, crawl.distance: 2999 m would pass a bead of 's3' at t = 1797.7 s "
                                     "(its piece next to the crawler is 1800 m at 4 beads): give crawl.pass_gap to pass beads");
  cr_assert_eq(tb_case_get(c)->segments[2].beads, 2, "a refused bead count leaves the case as it was");
  cr_assert_eq(tb_case_set_beads(c, 1), TB_VERIFY_OK, "%s", tb_case_error(c));
  cr_assert(fabs(tb_case_get(c)->crawl.balance_factor - (500.0 + 0.25 + 2.25) / (2000.0 + 3.0 - 0.75)) <= 1e-15,
            "the balance factor follows the bead count: %.17g", tb_case_get(c)->crawl.balance_factor);
  tb_case_free(c);
  snprintf(text, sizeof text, head, "", "3000", "");
  expect_parse_error(text, "t.yaml:14: crawl.distance: 3000 m would pass a bead of 's3' (its piece next to the crawler "
                           "is 3000 m at 2 beads): give crawl.pass_gap to pass beads");
  /* cell-centred: the end pieces are half a cell, 9000/4 m */
  snprintf(text, sizeof text, head, ", discretisation: cell", "2250", "");
  expect_parse_error(text, "t.yaml:14: crawl.distance: 2250 m would pass a bead of 's3' (its piece next to the crawler "
                           "is 2250 m at 2 beads): give crawl.pass_gap to pass beads");
  /* with a pass gap the crawl passes beads (docs/elevator-scenarios.md,
   * "Passing beads"): 3000 m passes s3.b1 at 3000 - 0.01 m */
  snprintf(text, sizeof text, head, "", "3000", ", pass_gap: 0.01");
  c = parse_ok(text);
  cr_assert_eq(tb_case_get(c)->crawl.pass_gap, 0.01);
  /* ... and keeps clear of the far end: the end at 9000 - 0.01 m, whatever the bead count */
  cr_assert_eq(tb_case_set_beads(c, 8), TB_VERIFY_OK, "%s", tb_case_error(c));
  tb_case_free(c);
  snprintf(text, sizeof text, head, "", "8999.99", ", pass_gap: 0.01");
  expect_parse_error(text, "t.yaml:14: crawl.distance: 8999.9899999999998 m would bring the crawler within the pass gap "
                           "(0.01 m) of the end of 's3' (9000 m)");
  snprintf(text, sizeof text, head, "", "3000", ", pass_gap: 3000");
  expect_parse_error(text, "t.yaml:14: crawl.pass_gap: 3000 m is not shorter than the pieces of 's3' (3000 m at 2 beads)");
  snprintf(text, sizeof text, head, "", "3000", ", pass_gap: -1");
  expect_parse_error(text, "t.yaml:14: crawl.pass_gap: must be positive and finite");
}

Test(case_crawl, balance)
{
  /* four bodies: the balance of s1 lengthens it by m_e / m_p dl = 500 / 2000 dl */
  static const char head[] = "id: t\n" EARTH "orbit: {altitude: 400.0e+3}\n"              /* 1-3 */
                             "bodies:\n  - {name: p, mass: 2000}\n  - {name: a, mass: 1000}\n" /* 4-6 */
                             "  - {name: e, mass: 500}\n  - {name: b, mass: 800}\n"           /* 7-8 */
                             "tether:\n  - {name: s1, length: 1000, EA: 2.0e+4}\n"            /* 9-10 */
                             "  - {name: s2, length: 1000, EA: 2.0e+4}\n  - {name: s3, length: 9000, EA: 2.0e+4}\n"
                             "run: {t_end: 100, dt_out: 10}\n"                                /* 13 */
                             "crawl:\n  law: re\n  distance: 10\n  alpha_inv: 400\n  gamma: 4\n  delay: 1000\n"
                             "  lengthens: s2\n";                                             /* 14-20 */
  char text[2048];
  snprintf(text, sizeof text, "%s  shortens: s3\n  balances: s1\n", head);
  tb_case *c = parse_ok(text);
  cr_assert_eq(tb_case_get(c)->crawl.balances, 0);
  cr_assert_eq(tb_case_get(c)->crawl.balance_factor, 0.25);
  tb_case_free(c);
  snprintf(text, sizeof text, "%s  balances: s1\n", head);
  expect_parse_error(text, "t.yaml:21: crawl.balances: a balance needs the crawler: give lengthens and shortens");
  snprintf(text, sizeof text, "%s  shortens: s3\n  balances: s3\n", head);
  expect_parse_error(text, "t.yaml:22: crawl.balances: 's3' already crawls");
  snprintf(text, sizeof text, "%s  shortens: s3\n  balances: s9\n", head);
  expect_parse_error(text, "t.yaml:22: crawl.balances: 's9' is not a segment of the tether");
  /* the balance's CM feedback (docs/elevator-scenarios.md, "Tether 1's CM feedback") */
  snprintf(text, sizeof text, "%s  shortens: s3\n  balances: s1\n  feedback: {holds: a, gain: 2, lead: 100, lag: 20}\n", head);
  c = parse_ok(text);
  cr_assert_eq(tb_case_get(c)->crawl.feedback_body, 1);
  cr_assert_eq(tb_case_get(c)->crawl.feedback_gain, 2.0);
  cr_assert_eq(tb_case_get(c)->crawl.feedback_lead, 100.0);
  cr_assert_eq(tb_case_get(c)->crawl.feedback_lag, 20.0);
  tb_case_free(c);
  snprintf(text, sizeof text, "%s  shortens: s3\n  feedback: {holds: a, gain: 2, lead: 100, lag: 20}\n", head);
  expect_parse_error(text, "t.yaml:22: crawl.feedback: a feedback closes the balance: give crawl.balances");
  snprintf(text, sizeof text, "%s  shortens: s3\n  balances: s1\n  feedback: {holds: a, gain: -2, lead: 100, lag: 20}\n", head);
  expect_parse_error(text, "t.yaml:23: crawl.feedback.gain: must be >= 0 and finite");
  snprintf(text, sizeof text, "%s  shortens: s3\n  balances: s1\n  feedback: {holds: a, gain: 2, lead: 100, lag: 0}\n", head);
  expect_parse_error(text, "t.yaml:23: crawl.feedback.lag: must be positive and finite");
  snprintf(text, sizeof text, "%s  shortens: s3\n  balances: s1\n  feedback: {holds: a, gain: 2, lead: 20, lag: 100}\n", head);
  expect_parse_error(text, "t.yaml:23: crawl.feedback.lead: 20 s must exceed the lag 100 s (the loop is stable on an undamped longitudinal mode only with a lead)");
  snprintf(text, sizeof text, "%s  shortens: s3\n  balances: s1\n  feedback: {holds: p, gain: 2, lead: 100, lag: 20}\n", head);
  expect_parse_error(text, "t.yaml:23: crawl.feedback.holds: 'p' must be above the balancing segment 's1'");
  snprintf(text, sizeof text, "%s  shortens: s3\n  balances: s1\n  feedback: {holds: q, gain: 2, lead: 100, lag: 20}\n", head);
  expect_parse_error(text, "t.yaml:23: crawl.feedback.holds: 'q' is not a body");
  snprintf(text, sizeof text, "%s  shortens: s3\n  balances: s1\n  feedback: {holds: a, gain: 2, lead: 100, lag: 20, kp: 1}\n", head);
  expect_parse_error(text, "t.yaml:23: crawl.feedback.kp: unknown key");
  snprintf(text, sizeof text, "%s  shortens: s3\n  balances: s1\n  feedback: {holds: a, lead: 100, lag: 20}\n", head);
  expect_parse_error(text, "t.yaml:23: crawl.feedback.gain: missing");
}

/* ---- tether[k].damper (docs/analytic/longitudinal-damper.md) ---- */

/* minimal with its tether line (line 9) replaced. */
static void damper_text(char *text, size_t n, const char *tether_line)
{
  const char *at = strstr(minimal, "  - {name: s, length: 1000, EA: 2.0e+4}\n");
  cr_assert_not_null(at);
  const int head = (int)(at - minimal);
  snprintf(text, n, "%.*s%s%s", head, minimal, tether_line, at + strlen("  - {name: s, length: 1000, EA: 2.0e+4}\n"));
}

Test(case_damper, parsed_and_refused)
{
  char text[2048];
  damper_text(text, sizeof text, "  - {name: s, length: 1000, EA: 2.0e+4, damper: {stiffness: 20, dashpot: 148.5}}\n");
  tb_case *c = parse_ok(text);
  cr_assert_eq(tb_case_get(c)->segments[0].damper_stiffness, 20.0);
  cr_assert_eq(tb_case_get(c)->segments[0].damper_dashpot, 148.5);
  tb_case_free(c);
  c = parse_ok(minimal);
  cr_assert_eq(tb_case_get(c)->segments[0].damper_stiffness, 0.0, "no damper: 0");
  tb_case_free(c);
  damper_text(text, sizeof text, "  - {name: s, length: 1000, EA: 2.0e+4, damper: {stiffness: 20}}\n");
  expect_parse_error(text, "t.yaml:9: tether[0].damper.dashpot: missing");
  damper_text(text, sizeof text, "  - {name: s, length: 1000, EA: 2.0e+4, damper: {stiffness: -20, dashpot: 1}}\n");
  expect_parse_error(text, "t.yaml:9: tether[0].damper.stiffness: must be positive and finite");
  damper_text(text, sizeof text, "  - {name: s, length: 1000, EA: 2.0e+4, damper: {stiffness: 20, dashpot: 1, mass: 2}}\n");
  expect_parse_error(text, "t.yaml:9: tether[0].damper.mass: unknown key");
  damper_text(text, sizeof text, "  - {name: s, length: 1000, EA: 2.0e+4, damper: 20}\n");
  expect_parse_error(text, "t.yaml:9: tether[0].damper: must be a mapping of key: value");
  damper_text(text, sizeof text,
              "  - {name: s, length: 1000, EA: 2.0e+4, mass: 1, beads: 2, damper: {stiffness: 20, dashpot: 1}}\n");
  expect_parse_error(text, "t.yaml:9: tether[0].damper: a damper needs a massless segment");
}

/* arrangement: parallel (the default) or series (the seed report's unit in
 * line with the tether); a series unit beside Kelvin-Voigt damping is refused. */
Test(case_damper, arrangement_parsed_and_refused)
{
  char text[2048];
  damper_text(text, sizeof text,
              "  - {name: s, length: 1000, EA: 2.0e+4, damper: {stiffness: 20, dashpot: 148.5, arrangement: series}}\n");
  tb_case *c = parse_ok(text);
  cr_assert_eq(tb_case_get(c)->segments[0].damper_series, 1);
  cr_assert_eq(tb_case_get(c)->segments[0].damper_stiffness, 20.0);
  tb_case_free(c);
  damper_text(text, sizeof text,
              "  - {name: s, length: 1000, EA: 2.0e+4, damper: {stiffness: 20, dashpot: 148.5, arrangement: parallel}}\n");
  c = parse_ok(text);
  cr_assert_eq(tb_case_get(c)->segments[0].damper_series, 0);
  tb_case_free(c);
  damper_text(text, sizeof text, "  - {name: s, length: 1000, EA: 2.0e+4, damper: {stiffness: 20, dashpot: 148.5}}\n");
  c = parse_ok(text);
  cr_assert_eq(tb_case_get(c)->segments[0].damper_series, 0, "parallel by default");
  tb_case_free(c);
  damper_text(text, sizeof text,
              "  - {name: s, length: 1000, EA: 2.0e+4, damper: {stiffness: 20, dashpot: 1, arrangement: serial}}\n");
  expect_parse_error(text, "t.yaml:9: tether[0].damper.arrangement: 'serial' is not parallel or series");
  damper_text(text, sizeof text,
              "  - {name: s, length: 1000, EA: 2.0e+4, damper: {stiffness: 20, dashpot: 1, arrangement: [series]}}\n");
  expect_parse_error(text, "t.yaml:9: tether[0].damper.arrangement: must be text");
  damper_text(text, sizeof text,
              "  - {name: s, length: 1000, EA: 2.0e+4, damping: 30, damper: {stiffness: 20, dashpot: 1, arrangement: series}}\n");
  expect_parse_error(text, "t.yaml:9: tether[0].damper.arrangement: series: not modelled with the segment's "
                           "Kelvin-Voigt damping (give damping 0)");
  /* Kelvin-Voigt damping beside the parallel damper stays allowed */
  damper_text(text, sizeof text,
              "  - {name: s, length: 1000, EA: 2.0e+4, damping: 30, damper: {stiffness: 20, dashpot: 1, arrangement: parallel}}\n");
  tb_case_free(parse_ok(text));
}

static const char damper_head[] =
  "id: t\n" EARTH "orbit: {altitude: 300.0e+3}\n"
  "bodies: [{name: a, mass: 5000}, {name: b, mass: 5000}]\n"
  "tether: [{name: s, length: 1.0e+4, EA: 2.5e+5, damper: {stiffness: 25, dashpot: 148.65}}]\nrun: {orbits: 1, dt_out: 10}\n";

static const char series_head[] =
  "id: t\n" EARTH "orbit: {altitude: 300.0e+3}\n"
  "bodies: [{name: a, mass: 5000}, {name: b, mass: 5000}]\n"
  "tether: [{name: s, length: 1.0e+4, EA: 2.5e+5, damper: {stiffness: 25, dashpot: 420.45, arrangement: series}}]\n"
  "run: {orbits: 1, dt_out: 10}\n";

Test(case_damper, checks_that_fit_a_series_damped_case)
{
  expect_check_ok(series_head, "decay-rate", "s.length", "damper-dumbbell.decay_longitudinal", NULL);
  expect_check_ok(series_head, "energy-increase", "state", "zero", NULL);
  expect_check_ok(series_head, "frequency", "s.damper_force", "damper-dumbbell.omega_longitudinal", NULL);
  expect_check_error(series_head, "decay-rate", "s.length", "damped-dumbbell.decay_longitudinal", NULL, "expected",
                     AT_EXPECTED, "damped-dumbbell has a damper: compare with damper-dumbbell");
}

Test(case_damper, checks_that_fit_a_damped_case)
{
  expect_check_ok(damper_head, "decay-rate", "s.length", "damper-dumbbell.decay_longitudinal", NULL);
  expect_check_ok(damper_head, "energy-increase", "state", "zero", NULL);
  /* the damper's force is a column of the record */
  expect_check_ok(damper_head, "frequency", "s.damper_force", "damper-dumbbell.omega_longitudinal", NULL);
  expect_check_error(damper_head, "decay-rate", "s.length", "damped-dumbbell.decay_longitudinal", NULL, "expected",
                     AT_EXPECTED, "damped-dumbbell has a damper: compare with damper-dumbbell");
  expect_check_error(damper_head, "energy-drift", "state", "zero", NULL, "measure", AT_MEASURE,
                     "energy-drift: the case is damped, so energy is not conserved (use energy-increase)");
  /* the damper solution needs a damper */
  expect_check_error(damped_head, "decay-rate", "s.length", "damper-dumbbell.decay_longitudinal", NULL, "expected",
                     AT_EXPECTED, "damper-dumbbell needs a damper: {stiffness, dashpot} on the tether, without "
                                  "Kelvin-Voigt damping");
}

/* ---- environment: and bodies[i].drag (docs/cases.md, "Environment") ---- */

/* minimal, its body a (line 6) replaced by body_a if given, and then env
 * (its first line is line 13). */
static void env_text(char *text, size_t n, const char *body_a, const char *env)
{
  const char *a = "  - {name: a, mass: 1000}\n", *at = strstr(minimal, a);
  cr_assert_not_null(at);
  snprintf(text, n, "%.*s%s%s%s", (int)(at - minimal), minimal, body_a ? body_a : a, at + strlen(a), env);
}

#define ENV_HEAD "environment:\n  epoch: 2026-03-20T12:00:00\n" /* 13, 14 */
#define ENV_TETHER "  tether: {diameter: 1.0e-3, cd: 2.2, density: 1440}\n"
#define ENV_ATM "  atmosphere: {model: exponential, density: 3.725e-12, altitude: 400.0e+3, scale_height: 58.515e+3}\n"
#define ENV_THERMAL                                                                                                    \
  "  thermal: {absorptivity: 0.6, emissivity: 0.85, heat_capacity: 1420, expansion: -2.0e-6, temperature: 290, "     \
  "solar_constant: 1361, earth_ir: 237, albedo: 0.3}\n"

Test(case_environment, parsed)
{
  char text[4096];
  env_text(text, sizeof text, "  - {name: a, mass: 1000, drag: {cd: 2.2, area: 20}}\n",
           ENV_HEAD "  raan_deg: 30\n" ENV_ATM ENV_TETHER ENV_THERMAL);
  tb_case *c = parse_ok(text);
  const tb_case_spec *s = tb_case_get(c);
  cr_assert_eq(s->environment.active, 1);
  cr_assert_eq(s->environment.drag, 1);
  cr_assert_eq(s->environment.thermal, 1);
  /* 2026-03-20 12:00 is JD 2461120.0 */
  cr_assert_eq(s->environment.epoch_jd, 2461120.0);
  cr_assert(fabs(s->environment.raan - M_PI / 6) < 1e-15);
  cr_assert_eq(s->environment.earth_rate, TB_EARTH_ROTATION, "the default rotation");
  cr_assert_eq(s->environment.density, 3.725e-12);
  cr_assert_eq(s->environment.altitude, 400e3);
  cr_assert_eq(s->environment.scale_height, 58.515e3);
  cr_assert_eq(s->environment.tether_diameter, 1e-3);
  cr_assert_eq(s->environment.tether_cd, 2.2);
  cr_assert_eq(s->environment.tether_density, 1440);
  cr_assert_eq(s->environment.absorptivity, 0.6);
  cr_assert_eq(s->environment.emissivity, 0.85);
  cr_assert_eq(s->environment.heat_capacity, 1420);
  cr_assert_eq(s->environment.expansion, -2e-6);
  cr_assert_eq(s->environment.temperature0, 290);
  cr_assert_eq(s->environment.solar_constant, 1361);
  cr_assert_eq(s->environment.earth_ir, 237);
  cr_assert_eq(s->environment.albedo, 0.3);
  cr_assert_eq(s->bodies[0].cd, 2.2);
  cr_assert_eq(s->bodies[0].area, 20);
  cr_assert_eq(s->bodies[1].cd, 0, "no drag: 0");
  tb_case_free(c);
  /* thermal alone needs no cd */
  env_text(text, sizeof text, NULL, ENV_HEAD "  tether: {diameter: 1.0e-3, density: 1440}\n" ENV_THERMAL);
  c = parse_ok(text);
  cr_assert_eq(tb_case_get(c)->environment.drag, 0);
  cr_assert_eq(tb_case_get(c)->environment.thermal, 1);
  tb_case_free(c);
  /* Harris-Priester: its exponent, the bodies' drag */
  env_text(text, sizeof text, "  - {name: a, mass: 1000, drag: {cd: 2.2, area: 20}}\n",
           ENV_HEAD "  atmosphere: {model: harris-priester, exponent: 2}\n" ENV_TETHER);
  c = parse_ok(text);
  cr_assert_eq(tb_case_get(c)->environment.drag, 1);
  cr_assert_eq(tb_case_get(c)->environment.harris_priester, 1);
  cr_assert_eq(tb_case_get(c)->environment.hp_exponent, 2);
  cr_assert_eq(tb_case_get(c)->bodies[0].area, 20);
  tb_case_free(c);
  c = parse_ok(minimal);
  cr_assert_eq(tb_case_get(c)->environment.active, 0, "no environment");
  tb_case_free(c);
}

Test(case_environment, refused)
{
  char text[4096];
  env_text(text, sizeof text, NULL, "environment:\n" ENV_ATM ENV_TETHER);
  expect_parse_error(text, "t.yaml:13: environment.epoch: missing");
  env_text(text, sizeof text, NULL, "environment:\n  epoch: 2026-03-20 12:00\n" ENV_ATM ENV_TETHER);
  expect_parse_error(text, "t.yaml:14: environment.epoch: '2026-03-20 12:00' is not a date and time "
                           "YYYY-MM-DDThh:mm:ss (TT)");
  env_text(text, sizeof text, NULL, "environment:\n  epoch: 2026-13-20T12:00:00\n" ENV_ATM ENV_TETHER);
  expect_parse_error(text, "t.yaml:14: environment.epoch: '2026-13-20T12:00:00' is not a date and time "
                           "YYYY-MM-DDThh:mm:ss (TT)");
  env_text(text, sizeof text, NULL, "environment:\n  epoch: 2080-03-20T12:00:00\n" ENV_ATM ENV_TETHER);
  expect_parse_error(text, "t.yaml:14: environment.epoch: year 2080: the Sun's low-precision formula holds from "
                           "1950 to 2050");
  env_text(text, sizeof text, NULL, ENV_HEAD ENV_TETHER);
  expect_parse_error(text, "t.yaml:13: environment: give atmosphere:, thermal: or both");
  env_text(text, sizeof text, NULL, ENV_HEAD ENV_ATM);
  expect_parse_error(text, "t.yaml:13: environment.tether: missing (the tether's diameter, cd and density)");
  env_text(text, sizeof text, NULL, ENV_HEAD "  wind: 3\n" ENV_ATM ENV_TETHER);
  expect_parse_error(text, "t.yaml:15: environment.wind: unknown key");
  env_text(text, sizeof text, NULL,
           ENV_HEAD "  atmosphere: {model: jacchia, density: 1.0e-12, altitude: 0, scale_height: 1}\n" ENV_TETHER);
  expect_parse_error(text, "t.yaml:15: environment.atmosphere.model: 'jacchia' is not exponential or harris-priester");
  env_text(text, sizeof text, NULL,
           ENV_HEAD "  atmosphere: {model: harris-priester, density: 1.0e-12, exponent: 2}\n" ENV_TETHER);
  expect_parse_error(text, "t.yaml:15: environment.atmosphere.density: the Harris-Priester model takes its densities "
                           "from its table (give exponent only)");
  env_text(text, sizeof text, NULL, ENV_HEAD "  atmosphere: {model: harris-priester, exponent: 8}\n" ENV_TETHER);
  expect_parse_error(text, "t.yaml:15: environment.atmosphere.exponent: must be in [2, 6]");
  env_text(text, sizeof text, NULL,
           ENV_HEAD "  atmosphere: {model: exponential, density: 3.7e-12, altitude: 4.0e+5, scale_height: 5.8e+4, "
                    "exponent: 2}\n" ENV_TETHER);
  expect_parse_error(text, "t.yaml:15: environment.atmosphere.exponent: the exponential model has no exponent "
                           "(Harris-Priester's)");
  env_text(text, sizeof text, NULL,
           ENV_HEAD "  atmosphere: {model: exponential, density: 3.7e-12, altitude: 4.0e+5, scale_height: -1}\n" ENV_TETHER);
  expect_parse_error(text, "t.yaml:15: environment.atmosphere.scale_height: must be positive and finite");
  env_text(text, sizeof text, NULL, ENV_HEAD ENV_ATM "  tether: {diameter: 1.0e-3, density: 1440}\n");
  expect_parse_error(text, "t.yaml:16: environment.tether.cd: missing");
  env_text(text, sizeof text, NULL, ENV_HEAD ENV_ATM "  tether: {diameter: 0, cd: 2.2, density: 1440}\n");
  expect_parse_error(text, "t.yaml:16: environment.tether.diameter: must be positive and finite");
  env_text(text, sizeof text, NULL,
           ENV_HEAD ENV_TETHER "  thermal: {absorptivity: 1.5, emissivity: 0.85, heat_capacity: 1420, expansion: "
                               "-2.0e-6, temperature: 290, solar_constant: 1361, earth_ir: 237, albedo: 0.3}\n");
  expect_parse_error(text, "t.yaml:16: environment.thermal.absorptivity: must be in [0, 1]");
  env_text(text, sizeof text, NULL,
           ENV_HEAD ENV_TETHER "  thermal: {absorptivity: 0.6, emissivity: 0.85, heat_capacity: 1420, expansion: "
                               "-2.0e-6, solar_constant: 1361, earth_ir: 237, albedo: 0.3}\n");
  expect_parse_error(text, "t.yaml:16: environment.thermal.temperature: missing");
  env_text(text, sizeof text, NULL,
           ENV_HEAD ENV_TETHER "  thermal: {absorptivity: 0.6, emissivity: 0.85, heat_capacity: 1420, expansion: "
                               "-2.0e-2, temperature: 290, solar_constant: 1361, earth_ir: 237, albedo: 0.3}\n");
  expect_parse_error(text, "t.yaml:16: environment.thermal.expansion: must be finite and below 1e-3 /K in size");
  /* a body's drag: both numbers, and an atmosphere to feel */
  env_text(text, sizeof text, "  - {name: a, mass: 1000, drag: {cd: 2.2}}\n", "");
  expect_parse_error(text, "t.yaml:6: bodies[0].drag.area: missing");
  env_text(text, sizeof text, "  - {name: a, mass: 1000, drag: {cd: 2.2, area: -1}}\n", "");
  expect_parse_error(text, "t.yaml:6: bodies[0].drag.area: must be positive and finite");
  env_text(text, sizeof text, "  - {name: a, mass: 1000, drag: {cd: 2.2, area: 1, shape: box}}\n", "");
  expect_parse_error(text, "t.yaml:6: bodies[0].drag.shape: unknown key");
  env_text(text, sizeof text, "  - {name: a, mass: 1000, drag: {cd: 2.2, area: 1}}\n", ENV_HEAD ENV_TETHER ENV_THERMAL);
  expect_parse_error(text, "t.yaml:6: bodies[0].drag: drag needs environment.atmosphere");
}

static const char env_head[] =
  "id: t\n" EARTH "orbit: {altitude: 400.0e+3}\n"
  "bodies: [{name: a, mass: 5000, drag: {cd: 2.2, area: 20}}, {name: b, mass: 5000}]\n"
  "tether: [{name: s, length: 1.0e+4, EA: 2.5e+5}]\nrun: {orbits: 1, dt_out: 10}\n" ENV_HEAD ENV_ATM ENV_TETHER
  ENV_THERMAL;

Test(case_environment, its_columns)
{
  expect_check_ok(env_head, "max-deviation", "s.temperature", "reference", NULL);
  expect_check_ok(env_head, "max-deviation", "a.drag", "reference", NULL);
  expect_check_ok(env_head, "max-deviation", "s.drag", "reference", NULL);
  /* drag and the thermal strain do work: no conservation measures */
  expect_check_error(env_head, "energy-drift", "state", "zero", NULL, "measure", AT_MEASURE,
                     "energy-drift needs a conservative system: the case's environment (drag, thermal strain) does "
                     "work on it");
  expect_check_error(env_head, "axial-momentum-drift", "state", "zero", NULL, "measure", AT_MEASURE,
                     "axial-momentum-drift needs a conservative system: the case's environment (drag, thermal strain) "
                     "does work on it");
  /* without the environment they are not columns */
  expect_check_error(damper_head, "max-deviation", "s.temperature", "reference", NULL, "column", AT_COLUMN,
                     "'s.temperature' is not a column of this case's record (line.theta, line.phi, cm.rx.., BODY.x.., "
                     "SEGMENT.length, SEGMENT.tension)");
}

Test(case_parse, continuum_reference)
{
  /* reference: {model: continuum, beads: [...]}: the case's reference is
   * the continuous tether's (reference/README.md, "Continuum references") */
  static const char head[] = "id: t\n" EARTH "orbit: {altitude: 400.0e+3}\n"               /* 1-3 */
                             "bodies:\n  - {name: a, mass: 1000}\n  - {name: b, mass: 500}\n" /* 4-6 */
                             "tether:\n  - {name: s, length: 1000, EA: 2.0e+4%s}\n"         /* 7-8 */
                             "run: {t_end: 100, dt_out: 10}\n"                              /* 9 */
                             "reference: %s\n";                                              /* 10 */
  char text[1024];
  snprintf(text, sizeof text, head, ", mass: 5, beads: 8", "{model: continuum, beads: [8, 16, 32, 64]}");
  tb_case *c = parse_ok(text);
  const tb_case_spec *sp = tb_case_get(c);
  cr_assert_eq(sp->reference.continuum, 1);
  cr_assert_eq(sp->reference.nbeads, 4);
  cr_assert(sp->reference.beads[0] == 8 && sp->reference.beads[3] == 64);
  tb_case_free(c);
  snprintf(text, sizeof text, head, ", mass: 5, beads: 8", "{model: bead-model}");
  c = parse_ok(text);
  cr_assert_eq(tb_case_get(c)->reference.continuum, 0);
  tb_case_free(c);
  snprintf(text, sizeof text, head, ", mass: 5, beads: 8", "{model: exact}");
  expect_parse_error(text, "t.yaml:10: reference.model: 'exact' is not continuum or bead-model");
  snprintf(text, sizeof text, head, "", "{model: continuum, beads: [8, 16, 32]}");
  expect_parse_error(text, "t.yaml:10: reference.model: a continuum reference needs a segment with mass (beads)");
  snprintf(text, sizeof text, head, ", mass: 5, beads: 8", "{model: continuum, beads: [8, 16]}");
  expect_parse_error(text, "t.yaml:10: reference.beads: give 3 or 4 bead counts, increasing (the finest is the "
                           "reference; 4 give the order's error bar)");
  snprintf(text, sizeof text, head, ", mass: 5, beads: 8", "{model: continuum, beads: [8, 32, 16]}");
  expect_parse_error(text, "t.yaml:10: reference.beads[2]: the counts must increase");
  snprintf(text, sizeof text, head, ", mass: 5, beads: 8", "{model: continuum, beads: [8, 16.5, 32]}");
  expect_parse_error(text, "t.yaml:10: reference.beads[1]: must be a whole number from 1 to 1024");
  snprintf(text, sizeof text, head, ", mass: 5, beads: 8", "{model: bead-model, beads: [8, 16, 32]}");
  expect_parse_error(text, "t.yaml:10: reference.beads: only a continuum reference is made from bead counts");
}
