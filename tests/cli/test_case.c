/*
 * test_case.c - case files: tb_case_parse on small YAML texts (every field,
 * SI values, degrees converted) and the exact "source:line: field: problem"
 * message of each kind of mistake; tb_case_load; tb_case_build; and every
 * built-in case parses and builds.
 */
#include "cli_test.h"

#include <stdlib.h>

#include "checks.h"
#include "tb_analytic.h"

/* ---- a case with every field ---- */

static const char full_case[] =
  "id: unit-full\n"                                             /*  1 */
  "description: every field given\n"                            /*  2 */
  "orbit:\n"                                                    /*  3 */
  "  altitude: 400e3\n"                                         /*  4 */
  "  eccentricity: 0.01\n"                                      /*  5 */
  "  inclination_deg: 30\n"                                     /*  6 */
  "gravity:\n"                                                  /*  7 */
  "  mu: 3.9e14\n"                                              /*  8 */
  "  Re: 6.4e6\n"                                               /*  9 */
  "  zonal: [J2, J3, J4]\n"                                     /* 10 */
  "bodies:\n"                                                   /* 11 */
  "  - {name: lower, mass: 1e4}\n"                              /* 12 */
  "  - name: mid\n"                                             /* 13 */
  "    mass: 50\n"                                              /* 14 */
  "  - {name: upper, mass: inf}\n"                              /* 15 */
  "tether:\n"                                                   /* 16 */
  "  - {name: s1, length: 500, EA: 3e4, damping: 12.5}\n"       /* 17 */
  "  - {name: s2, length: 1500, EA: 4e4}\n"                     /* 18 */
  "initial:\n"                                                  /* 19 */
  "  in_plane_deg: 45\n"                                        /* 20 */
  "  out_of_plane: 0.1\n"                                       /* 21 */
  "  in_plane_rate_n: 0.5\n"                                    /* 22 */
  "  out_of_plane_rate: 2e-4\n"                                 /* 23 */
  "  stretch: 0.25\n"                                           /* 24 */
  "run:\n"                                                      /* 25 */
  "  t_end: 3000\n"                                             /* 26 */
  "  dt_out: 15\n"                                              /* 27 */
  "  integrator: erk\n"                                         /* 28 */
  "  rtol: 1e-9\n"                                              /* 29 */
  "checks:\n"                                                   /* 30 */
  "  - name: freq\n"                                            /* 31 */
  "    measure: frequency\n"                                    /* 32 */
  "    column: line.theta\n"                                    /* 33 */
  "    expected: elastic-dumbbell.omega_libration\n"            /* 34 */
  "    tolerance: 1e-6\n"                                       /* 35 */
  "    reason: \"the first reason\"\n"                          /* 36 */
  "  - {name: dev, measure: max-deviation, column: lower.x, expected: zero, tolerance: 0.5, reason: why}\n" /* 37 */
  "  - {name: amp, measure: amplitude, column: line.phi, expected: zero, tolerance: 2, reason: because}\n"; /* 38 */

Test(case_parse, every_field)
{
  tb_case c;
  parse_ok(full_case, &c);
  cr_assert_str_eq(c.source, "t.yaml");
  cr_assert_str_eq(c.id, "unit-full");
  cr_assert_str_eq(c.description, "every field given");
  /* gravity as given; zonal terms the Earth values */
  cr_assert_eq(c.gravity.mu, 3.9e14);
  cr_assert_eq(c.gravity.Re, 6.4e6);
  cr_assert_eq(c.gravity.J2, TB_EARTH_J2);
  cr_assert_eq(c.gravity.J3, TB_EARTH_J3);
  cr_assert_eq(c.gravity.J4, TB_EARTH_J4);
  /* altitude above the case's own Re; degrees to radians (one rounding) */
  cr_assert_eq(c.orbit.radius, 6.4e6 + 400e3);
  cr_assert_eq(c.orbit.eccentricity, 0.01);
  assert_rel(c.orbit.inclination, M_PI / 6, 2 * DBL_EPSILON);
  cr_assert_eq(c.nbodies, 3);
  cr_assert_str_eq(c.bodies[0].name, "lower");
  cr_assert_eq(c.bodies[0].mass, 1e4);
  cr_assert_str_eq(c.bodies[1].name, "mid");
  cr_assert_eq(c.bodies[1].mass, 50.0);
  cr_assert_str_eq(c.bodies[2].name, "upper");
  cr_assert(isinf(c.bodies[2].mass) && c.bodies[2].mass > 0, "inf is an infinite mass");
  cr_assert_eq(c.nsegments, 2);
  cr_assert_str_eq(c.segments[0].name, "s1");
  cr_assert_eq(c.segments[0].length, 500.0);
  cr_assert_eq(c.segments[0].EA, 3e4);
  cr_assert_eq(c.segments[0].damping, 12.5);
  cr_assert_str_eq(c.segments[1].name, "s2");
  cr_assert_eq(c.segments[1].length, 1500.0);
  cr_assert_eq(c.segments[1].EA, 4e4);
  cr_assert_eq(c.segments[1].damping, 0.0, "damping defaults to 0");
  assert_rel(c.attitude.theta, M_PI / 4, 2 * DBL_EPSILON);
  cr_assert_eq(c.attitude.phi, 0.1);
  cr_assert_eq(c.theta_rate_n, 0.5);
  cr_assert_eq(c.attitude.theta_rate, 0.0, "a rate in units of n is resolved by tb_case_build");
  cr_assert_eq(c.attitude.phi_rate, 2e-4);
  cr_assert_eq(c.phi_rate_n, 0.0);
  cr_assert_eq(c.attitude.stretch, 0.25);
  cr_assert_eq(c.run.integrator, TB_INTEGRATOR_ERK);
  cr_assert_eq(c.run.t_end, 3000.0);
  cr_assert_eq(c.run.dt_out, 15.0);
  cr_assert_eq(c.run.rtol, 1e-9);
  cr_assert(isnan(c.orbits), "orbits unset when t_end is given");
  cr_assert_eq(c.nchecks, 3);
  const tb_check_spec *k = &c.checks[0];
  cr_assert_str_eq(k->name, "freq");
  cr_assert_eq(k->measure, TB_MEASURE_FREQUENCY);
  cr_assert_str_eq(k->column, "line.theta");
  cr_assert_str_eq(k->expected, "elastic-dumbbell.omega_libration");
  cr_assert_eq(k->tolerance, 1e-6);
  cr_assert_str_eq(k->reason, "the first reason");
  cr_assert_eq(k->line, 31, "a check's line is that of its name");
  cr_assert_eq(c.checks[1].measure, TB_MEASURE_MAX_DEVIATION);
  cr_assert_str_eq(c.checks[1].column, "lower.x");
  cr_assert_eq(c.checks[1].tolerance, 0.5);
  cr_assert_str_eq(c.checks[1].reason, "why");
  cr_assert_eq(c.checks[1].line, 37);
  cr_assert_eq(c.checks[2].measure, TB_MEASURE_AMPLITUDE);
  cr_assert_eq(c.checks[2].line, 38);
}

/* The smallest valid case; the error tests below each change one thing. */
static const char minimal[] =
  "id: t\n"                                  /*  1 */
  "orbit:\n"                                 /*  2 */
  "  altitude: 300e3\n"                      /*  3 */
  "bodies:\n"                                /*  4 */
  "  - {name: a, mass: 1000}\n"              /*  5 */
  "  - {name: b, mass: 500}\n"               /*  6 */
  "tether:\n"                                /*  7 */
  "  - {name: s, length: 1000, EA: 2e4}\n"   /*  8 */
  "run:\n"                                   /*  9 */
  "  orbits: 2\n"                            /* 10 */
  "  dt_out: 10\n";                          /* 11 */

Test(case_parse, defaults)
{
  tb_case c;
  parse_ok(minimal, &c);
  cr_assert_str_eq(c.id, "t");
  cr_assert_str_eq(c.description, "");
  cr_assert_eq(c.gravity.mu, TB_EARTH_MU);
  cr_assert_eq(c.gravity.Re, TB_EARTH_RADIUS);
  cr_assert(c.gravity.J2 == 0 && c.gravity.J3 == 0 && c.gravity.J4 == 0, "spherical unless zonal terms are named");
  cr_assert_eq(c.orbit.radius, TB_EARTH_RADIUS + 300e3);
  cr_assert_eq(c.orbit.eccentricity, 0.0);
  cr_assert_eq(c.orbit.inclination, 0.0);
  cr_assert(c.attitude.theta == 0 && c.attitude.phi == 0 && c.attitude.theta_rate == 0 && c.attitude.phi_rate == 0 &&
            c.attitude.stretch == 0);
  cr_assert_eq(c.run.integrator, TB_INTEGRATOR_BDF, "bdf by default");
  cr_assert_eq(c.run.rtol, 1e-10, "rtol 1e-10 by default");
  cr_assert_eq(c.orbits, 2.0);
  cr_assert(isnan(c.run.t_end), "t_end is resolved by tb_case_build");
  cr_assert_eq(c.nchecks, 0);
}

Test(case_parse, radius_and_radians)
{
  tb_case c;
  parse_ok("id: r\n"
           "orbit: {radius: 7.0e6, inclination: 0.5}\n"
           "bodies: [{name: a, mass: 1}, {name: b, mass: 2}]\n"
           "tether: [{name: s, length: 10, EA: 1e3}]\n"
           "initial: {in_plane: 0.25, out_of_plane_deg: -30, in_plane_rate: 1e-4, out_of_plane_rate_n: -2}\n"
           "run: {t_end: 100, dt_out: 1, integrator: adams}\n",
           &c);
  cr_assert_eq(c.orbit.radius, 7.0e6);
  cr_assert_eq(c.orbit.inclination, 0.5);
  cr_assert_eq(c.attitude.theta, 0.25);
  assert_rel(c.attitude.phi, -M_PI / 6, 2 * DBL_EPSILON);
  cr_assert_eq(c.attitude.theta_rate, 1e-4);
  cr_assert_eq(c.phi_rate_n, -2.0);
  cr_assert_eq(c.run.integrator, TB_INTEGRATOR_ADAMS);
}

/* ---- errors: exact messages with the line of the mistake ---- */

Test(case_errors, unknown_key)
{
  assert_parse_error("id: t\n"
                     "orbit:\n"
                     "  altitudee: 300e3\n"
                     "bodies: []\n",
                     "t.yaml:3: orbit.altitudee: unknown key");
  /* at the top level */
  assert_parse_error("id: t\n"
                     "orbits: 3\n",
                     "t.yaml:2: orbits: unknown key");
  /* in a list item */
  assert_parse_error("id: t\n"
                     "orbit: {altitude: 300e3}\n"
                     "bodies:\n"
                     "  - {name: a, mass: 1}\n"
                     "  - {name: b, mas: 1}\n",
                     "t.yaml:5: bodies[1].mas: unknown key");
}

Test(case_errors, missing_orbit)
{
  assert_parse_error("id: t\n"
                     "bodies:\n"
                     "  - {name: a, mass: 1000}\n"
                     "  - {name: b, mass: 500}\n"
                     "tether:\n"
                     "  - {name: s, length: 1000, EA: 2e4}\n"
                     "run: {orbits: 1, dt_out: 10}\n",
                     "t.yaml:1: orbit: missing");
}

Test(case_errors, altitude_and_radius)
{
  assert_parse_error("id: t\n"
                     "description: both\n"
                     "orbit:\n"
                     "  altitude: 300e3\n"
                     "  radius: 6.7e6\n",
                     "t.yaml:3: orbit: give exactly one of altitude and radius");
  assert_parse_error("id: t\n"
                     "orbit:\n"
                     "  inclination: 0.1\n",
                     "t.yaml:2: orbit: give exactly one of altitude and radius");
}

Test(case_errors, mass_not_a_number)
{
  assert_parse_error("id: t\n"
                     "orbit:\n"
                     "  altitude: 300e3\n"
                     "bodies:\n"
                     "  - {name: a, mass: 1000}\n"
                     "  - {name: b, mass: heavy}\n",
                     "t.yaml:6: bodies[1].mass: not a number: 'heavy'");
  /* block style: the line of the value */
  assert_parse_error("id: t\n"
                     "orbit:\n"
                     "  altitude: 300e3\n"
                     "bodies:\n"
                     "  - name: a\n"
                     "    mass: 1000\n"
                     "  - name: b\n"
                     "\n"
                     "    mass: heavy\n",
                     "t.yaml:9: bodies[1].mass: not a number: 'heavy'");
}

Test(case_errors, negative_ea)
{
  char text[512];
  snprintf(text, sizeof text, "%.*s", (int)(strstr(minimal, "tether:") - minimal), minimal);
  strcat(text, "tether:\n"
               "  - {name: s, length: 1000, EA: -2e4}\n"
               "run: {orbits: 1, dt_out: 10}\n");
  assert_parse_error(text, "t.yaml:8: tether[0].EA: must be positive and finite");
}

Test(case_errors, wrong_number_of_segments)
{
  assert_parse_error("id: t\n"
                     "orbit: {altitude: 300e3}\n"
                     "bodies:\n"
                     "  - {name: a, mass: 1}\n"
                     "  - {name: b, mass: 1}\n"
                     "  - {name: c, mass: 1}\n"
                     "tether:\n"
                     "  - {name: s, length: 1000, EA: 2e4}\n"
                     "run: {orbits: 1, dt_out: 10}\n",
                     "t.yaml:7: tether: 1 segments for 3 bodies: give one per pair of consecutive bodies");
}

Test(case_errors, unknown_integrator)
{
  char text[512];
  snprintf(text, sizeof text, "%s  integrator: rk4\n", minimal);
  assert_parse_error(text, "t.yaml:12: run.integrator: 'rk4' is not one of bdf, adams, erk");
}

static void with_check(char *text, size_t n, const char *check)
{
  snprintf(text, n, "%schecks:\n%s", minimal, check);
}

Test(case_errors, bad_measure)
{
  char text[1024];
  with_check(text, sizeof text,
             "  - name: c1\n"                /* 13 */
             "    measure: freq\n"           /* 14 */
             "    column: line.theta\n"
             "    expected: zero\n"
             "    tolerance: 1e-3\n"
             "    reason: r\n");
  /* The field carries its item, as every other message does. */
  assert_parse_error(text, "t.yaml:14: checks[0].measure: 'freq' is not one of frequency, amplitude, max-deviation, "
                           "max-out-of-plane, energy-drift, axial-momentum-drift, jacobi-drift, energy-increase, "
                           "decay-rate");
}

Test(case_errors, check_without_reason)
{
  char text[1024];
  with_check(text, sizeof text,
             "  - {name: ok, measure: frequency, column: line.theta, expected: zero, tolerance: 1, reason: r}\n" /* 13 */
             "  - name: c2\n"                /* 14 */
             "    measure: frequency\n"
             "    column: line.theta\n"
             "    expected: zero\n"
             "    tolerance: 1e-3\n");
  assert_parse_error(text, "t.yaml:14: checks[1].reason: missing");
}

/*
 * libfyaml 0.7.12 reports struct fy_diag_error.line 1-based (a duplicate key
 * on line 2 comes back as line 2): the message must name that line.
 */
Test(case_errors, yaml_syntax_error)
{
  /* an unclosed flow mapping on line 5: libfyaml stops at the '{' of line 6 */
  expect_parse_error("id: t\n"
                     "orbit:\n"
                     "  altitude: 300e3\n"
                     "bodies:\n"
                     "  - {name: a, mass: 1000\n"
                     "  - {name: b, mass: 500}\n",
                     "t.yaml:6: yaml: missing comma in flow mapping");
  /* a mapping key at the wrong indentation, line 4 */
  expect_parse_error("id: t\n"
                     "orbit:\n"
                     "    altitude: 300e3\n"
                     "  radius: 7e6\n",
                     "t.yaml:4: yaml: invalid indentation in mapping");
  /* a duplicate key, line 2 */
  expect_parse_error("id: t\n"
                     "id: u\n",
                     "t.yaml:2: yaml: duplicate key");
}

Test(case_errors, more_mistakes)
{
  assert_parse_error("- id: t\n", "t.yaml:1: case: the document must be a mapping (id:, orbit:, bodies:, ...)");
  assert_parse_error("orbit: {altitude: 300e3}\n", "t.yaml:1: id: missing");
  char text[1024];
  snprintf(text, sizeof text, "%.*s", (int)(strstr(minimal, "run:") - minimal), minimal);
  assert_parse_error(text, "t.yaml:1: run: missing");
  snprintf(text, sizeof text, "%s  t_end: 100\n", minimal);
  assert_parse_error(text, "t.yaml:9: run: give exactly one of orbits and t_end");
  assert_parse_error("id: t\n"
                     "gravity:\n"
                     "  zonal: [J2, J5]\n",
                     "t.yaml:3: gravity.zonal: entries are J2, J3 or J4 (Earth values)");
  assert_parse_error("id: t\n"
                     "orbit:\n"
                     "  altitude: 300e3\n"
                     "  inclination: 0.1\n"
                     "  inclination_deg: 5\n",
                     "t.yaml:2: orbit: give inclination_deg or inclination, not both");
  snprintf(text, sizeof text, "%sinitial:\n  in_plane: 1\n  in_plane_deg: 1\n", minimal);
  assert_parse_error(text, "t.yaml:12: initial: give in_plane_deg or in_plane, not both");
  assert_parse_error("id: t\n"
                     "orbit: {altitude: 300e3}\n"
                     "bodies:\n"
                     "  - {name: a, mass: 1}\n",
                     "t.yaml:3: bodies: give none (a free tether) or at least two");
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
  expect_parse_error(text, "t.yaml:12: run.rtol: must be in (0, 1)");
  snprintf(text, sizeof text, "%.*s", (int)(strstr(minimal, "run:") - minimal), minimal);
  strcat(text, "run:\n  orbits: 1\n  dt_out: -10\n");
  expect_parse_error(text, "t.yaml:11: run.dt_out: must be positive and finite");
  expect_parse_error("id: t\n"
                     "orbit:\n"
                     "  altitude: -7e6\n",
                     "t.yaml:3: orbit.altitude: the orbit must lie above the surface");
  expect_parse_error("id: t\n"
                     "orbit:\n"
                     "  altitude: 300e3\n"
                     "  eccentricity: 1\n",
                     "t.yaml:4: orbit.eccentricity: must be in [0, 1)");
  snprintf(text, sizeof text, "%sinitial:\n  out_of_plane_deg: 90\n", minimal);
  expect_parse_error(text, "t.yaml:13: initial.out_of_plane: must be below 90 deg");
  expect_parse_error("id: t\n"
                     "orbit: {altitude: 300e3}\n"
                     "bodies:\n"
                     "  - {name: a, mass: 1}\n"
                     "  - {name: b, mass: 1}\n"
                     "tether:\n"
                     "  - {name: s, length: 1000, EA: 2e4}\n"
                     "  - {name: t, length: 1000, EA: 2e4}\n"
                     "run: {orbits: 1, dt_out: 10}\n",
                     "t.yaml:8: tether[1]: one segment more than pairs of bodies");
  expect_parse_error("id: t\n"
                     "orbit: {altitude: 300e3}\n"
                     "bodies: [{name: a, mass: 1}, {name: b, mass: 1}]\n"
                     "tether:\n"
                     "  - name: s\n"
                     "    length: 1000\n"
                     "    EA: -2e4\n",
                     "t.yaml:7: tether[0].EA: must be positive and finite");
}

/*
 * Every message names the field with its item: "bodies[1].mass",
 * "checks[0].measure", "checks[0].tolerance", like "tether[0].EA".
 */
Test(case_errors, item_value_field_names)
{
  expect_parse_error("id: t\n"
                     "orbit: {altitude: 300e3}\n"
                     "bodies:\n"
                     "  - {name: a, mass: 1}\n"
                     "  - {name: b, mass: -1}\n",
                     "t.yaml:5: bodies[1].mass: must be positive");
  char text[1024];
  with_check(text, sizeof text,
             "  - {name: c, measure: frequency, column: line.theta, expected: zero, tolerance: -1, reason: r}\n");
  expect_parse_error(text, "t.yaml:13: checks[0].tolerance: must be positive");
}

/* ---- loading ---- */

#ifndef TB_CLI_DATA_DIR
#error "TB_CLI_DATA_DIR must name tests/cli/data"
#endif

Test(case_load, builtin_file_and_missing)
{
  tb_case c;
  char err[1024] = "";
  cr_assert_eq(tb_case_load("libration-in-1km", &c, err, sizeof err), 0, "%s", err);
  cr_assert_str_eq(c.source, "testcases/libration-in-1km.yaml");
  cr_assert_str_eq(c.id, "libration-in-1km");
  const char *path = TB_CLI_DATA_DIR "/valid-dumbbell.yaml";
  cr_assert_eq(tb_case_load(path, &c, err, sizeof err), 0, "%s", err);
  cr_assert_str_eq(c.source, path);
  cr_assert_str_eq(c.id, "unit-dumbbell");
  /* a file's errors name the file as given */
  const char *bad = TB_CLI_DATA_DIR "/bad-typo.yaml";
  cr_assert_eq(tb_case_load(bad, &c, err, sizeof err), -1);
  char expected[1024];
  snprintf(expected, sizeof expected, "%s:4: orbit.altitudee: unknown key", bad);
  cr_assert_str_eq(err, expected);
  cr_assert_eq(tb_case_load("no-such-case", &c, err, sizeof err), -1);
  cr_assert_str_eq(err, "no-such-case: no built-in case of that id and no such file (see 'tetherbench list')");
}

/* ---- building ---- */

Test(case_build, resolves_rates_and_run_length)
{
  tb_case c;
  char err[1024] = "";
  cr_assert_eq(tb_case_load(TB_CLI_DATA_DIR "/valid-dumbbell.yaml", &c, err, sizeof err), 0, "%s", err);
  cr_assert_eq(c.orbits, 3.0);
  tb_system *sys = tb_case_build(&c, err, sizeof err);
  cr_assert_not_null(sys, "%s", err);
  cr_assert_eq(tb_system_body_count(sys), 2);
  cr_assert_eq(tb_system_segment_count(sys), 1);
  /* t_end = orbits x the equilibrium's period 2 pi / n */
  const double n = tb_system_orbit_rate(sys);
  assert_rel(c.run.t_end, 3.0 * 2 * M_PI / n, 2 * DBL_EPSILON);
  /* the equilibrium rate is the nominal sqrt(mu/R^3) to O((L/R)^2) = 2e-8 */
  assert_rel(n, tb_case_nominal_rate(&c), 2.3e-8);
  assert_rel(tb_case_nominal_rate(&c), tb_orbit_rate(TB_EARTH_MU, TB_EARTH_RADIUS + 300e3), DBL_EPSILON);
  tb_system_free(sys);
}

Test(case_build, reports_simulator_errors)
{
  /* The simulator rejects a second infinite mass: the message names the source. */
  tb_case c;
  parse_ok("id: t\n"
           "orbit: {altitude: 300e3}\n"
           "bodies: [{name: a, mass: inf}, {name: b, mass: inf}]\n"
           "tether: [{name: s, length: 10, EA: 1e3}]\n"
           "run: {orbits: 1, dt_out: 10}\n",
           &c);
  char err[1024] = "";
  cr_assert_null(tb_case_build(&c, err, sizeof err));
  cr_assert_str_eq(err, "t.yaml: at most one body may have infinite mass");
}

Test(case_builtin, every_case_parses_and_builds)
{
  cr_assert_geq(tb_builtin_case_count, 1);
  for (int i = 0; i < tb_builtin_case_count; i++) {
    const tb_builtin_case *b = &tb_builtin_cases[i];
    if (i > 0) cr_assert_lt(strcmp(tb_builtin_cases[i - 1].id, b->id), 0, "ids sorted and unique at %s", b->id);
    tb_case c;
    char err[1024] = "", source[300];
    snprintf(source, sizeof source, "testcases/%s.yaml", b->id);
    cr_assert_eq(tb_case_parse(source, b->text, strlen(b->text), &c, err, sizeof err), 0, "%s", err);
    cr_assert_str_eq(c.id, b->id, "the id inside %s", source);
    cr_assert_gt(strlen(c.description), 0, "%s: a description", b->id);
    cr_assert_geq(c.nchecks, 1, "%s: a built-in case has checks", b->id);
    tb_system *sys = tb_case_build(&c, err, sizeof err);
    cr_assert_not_null(sys, "%s", err);
    cr_assert(isfinite(c.run.t_end) && c.run.t_end > 0, "%s: t_end %g", b->id, c.run.t_end);
    cr_assert(c.run.dt_out > 0 && c.run.dt_out <= c.run.t_end, "%s: dt_out %g", b->id, c.run.dt_out);
    cr_assert(tb_system_orbit_rate(sys) > 0, "%s: orbit rate", b->id);
    /* every check names an analytic value that applies to the case */
    for (int k = 0; k < c.nchecks; k++) {
      double v, hint;
      cr_assert_eq(tb_checks_expected(&c, c.checks[k].expected, 0.0, &v, &hint, err, sizeof err), 0, "%s: %s", b->id,
                   err);
      cr_assert(isfinite(v), "%s: %s = %g", b->id, c.checks[k].expected, v);
      cr_assert_gt(strlen(c.checks[k].reason), 0, "%s: check %s needs a reason", b->id, c.checks[k].name);
    }
    tb_system_free(sys);
  }
}
