/*
 * test_database.c - the data base of standard orbits and systems
 * (testcases/database.yaml, docs/cases.md "The data base"): the built-in
 * entries' values, their derived quantities against the analytic library
 * and the closed forms, cases that refer to an entry (`system:`,
 * `orbit: NAME`) and override single values, and the exact
 * "file:line: field: problem" message of each mistake; the data base
 * file's own rules (tb_database_parse).
 */
#include "verify_test.h"

#include "tb_analytic.h"

/* The values issue 9 specifies for the built-in entries (SI). */
#define TSS_ALTITUDE 300.0e+3
#define TSS_INCLINATION_DEG 28.5
#define TSS_J2 1.08262668e-3
#define TSS_M1 1.0e+5
#define TSS_M2 500.0
#define TSS_LENGTH 20.0e+3
#define TSS_DIAMETER 2.54e-3
#define TSS_EA 6.0e+4
#define TSS_TETHER_MASS 146.0

static tb_database *load_builtin(void)
{
  tb_database *db = tb_database_create();
  cr_assert_not_null(db);
  cr_assert_eq(tb_database_load(db), TB_VERIFY_OK, "%s", tb_database_error(db));
  cr_assert_str_eq(tb_database_error(db), "");
  return db;
}

Test(database, builtin_values)
{
  tb_database *db = load_builtin();
  cr_assert_eq(tb_database_orbit_count(db), 2);
  cr_assert_eq(tb_database_system_count(db), 2); /* tss1, elevator1 */
  const tb_database_orbit *o = tb_database_find_orbit(db, "tss1-orbit");
  cr_assert_not_null(o);
  cr_assert_eq(o, tb_database_orbit_at(db, 0));
  cr_assert_eq(o->gravity.mu, TB_EARTH_MU);
  cr_assert_eq(o->gravity.Re, TB_EARTH_RADIUS);
  cr_assert_eq(o->gravity.J2, TSS_J2);
  cr_assert_eq(o->gravity.J2, TB_EARTH_J2, "the physics library's Earth");
  cr_assert_eq(o->gravity.J3, 0.0);
  cr_assert_eq(o->gravity.J4, 0.0);
  cr_assert_eq(o->altitude, TSS_ALTITUDE);
  cr_assert_eq(o->radius, TB_EARTH_RADIUS + TSS_ALTITUDE, "altitude above Re, one rounding as in a case");
  cr_assert_eq(o->eccentricity, 0.0);
  cr_assert_eq(o->inclination, TSS_INCLINATION_DEG * M_PI / 180.0);
  cr_assert_gt(strlen(o->source), 0, "every entry says where its values come from");
  cr_assert_gt(o->line, 0);

  /* The elevator scenarios' orbit (docs/elevator-scenarios.md). */
  const tb_database_orbit *e = tb_database_find_orbit(db, "elevator-orbit");
  cr_assert_not_null(e);
  cr_assert_eq(e, tb_database_orbit_at(db, 1));
  cr_assert_eq(e->gravity.mu, TB_EARTH_MU);
  cr_assert_eq(e->gravity.J2, TB_EARTH_J2);
  cr_assert_eq(e->gravity.J3, 0.0);
  cr_assert_eq(e->altitude, 400.0e3);
  cr_assert_eq(e->radius, TB_EARTH_RADIUS + 400.0e3);
  cr_assert_eq(e->eccentricity, 0.0);
  cr_assert_eq(e->inclination, 28.5 * M_PI / 180.0);
  cr_assert_gt(strlen(e->source), 0);

  const tb_database_system *s = tb_database_find_system(db, "tss1");
  cr_assert_not_null(s);
  cr_assert_eq(s, tb_database_system_at(db, 0));
  cr_assert_str_eq(s->orbit, "tss1-orbit");
  cr_assert_eq(s->nbodies, 2);
  cr_assert_str_eq(s->bodies[0].name, "orbiter");
  cr_assert_eq(s->bodies[0].mass, TSS_M1, "the orbiter is the lower end");
  cr_assert_str_eq(s->bodies[1].name, "subsatellite");
  cr_assert_eq(s->bodies[1].mass, TSS_M2);
  cr_assert_str_eq(s->tether.name, "tether");
  cr_assert_eq(s->tether.length, TSS_LENGTH);
  cr_assert_eq(s->tether.EA, TSS_EA);
  cr_assert_eq(s->tether.mass, TSS_TETHER_MASS);
  cr_assert_eq(s->tether.damping, 0.0, "undamped: the data base's choice");
  cr_assert_eq(s->diameter, TSS_DIAMETER);
  cr_assert_gt(strlen(s->source), 0);
  cr_assert_gt(s->line, o->line, "systems follow orbits in the file");

  char names[256];
  tb_database_names(db, names, sizeof names);
  cr_assert_str_eq(names, "tss1-orbit, elevator-orbit, tss1, elevator1");
  cr_assert_null(tb_database_find_orbit(db, "tss1"), "a system is not an orbit");
  cr_assert_null(tb_database_find_system(db, "tss1-orbit"));
  cr_assert_null(tb_database_orbit_at(db, 2));
  cr_assert_null(tb_database_system_at(db, -1));
  cr_assert_not_null(strstr(tb_database_builtin_text(), "name: tss1\n"));
  tb_database_free(db);
}

Test(database, derived_quantities)
{
  tb_database *db = load_builtin();
  tb_database_derived d;
  cr_assert_eq(tb_database_derive(db, "tss1", NULL, &d), TB_VERIFY_OK, "%s", tb_database_error(db));
  const double R = TB_EARTH_RADIUS + TSS_ALTITUDE, mr = TSS_M1 * TSS_M2 / (TSS_M1 + TSS_M2);
  /* the analytic library's own functions: the same operations, bit for bit */
  cr_assert_eq(d.n, tb_orbit_rate(TB_EARTH_MU, R));
  cr_assert_eq(d.omega_in, tb_libration_omega_in(d.n));
  cr_assert_eq(d.omega_out, tb_libration_omega_out(d.n));
  tb_dumbbell_modes dm;
  const tb_dumbbell dd = {TB_EARTH_MU, R, 0, TB_EARTH_RADIUS, TSS_M1, TSS_M2, TSS_EA, TSS_LENGTH};
  cr_assert_eq(tb_dumbbell_solve(&dd, &dm), TB_ANALYTIC_OK);
  cr_assert_eq(d.K, dm.K);
  cr_assert_eq(d.stretched_length, dm.stretched_length);
  cr_assert_eq(d.omega_libration, dm.omega_libration);
  cr_assert_eq(d.omega_out_finite, dm.omega_out);
  cr_assert_eq(d.omega_longitudinal, dm.omega_longitudinal);
  double w1;
  cr_assert_eq(tb_longitudinal_modes(TSS_M1, TSS_M2, TSS_TETHER_MASS, TSS_EA, TSS_LENGTH, 1, NULL, &w1), TB_ANALYTIC_OK);
  cr_assert_eq(d.omega_longitudinal_massive, w1);
  /* the closed forms, written here independently (tolerance: a few roundings
   * of the same quantities combined in another order) */
  const double ulps = 8 * DBL_EPSILON;
  assert_rel(d.n, sqrt(TB_EARTH_MU / (R * R * R)), ulps);
  assert_rel(d.period, 2 * M_PI / d.n, ulps); /* circular: the Kepler period is 2 pi / n */
  assert_rel(d.reduced_mass, mr, ulps);
  assert_rel(d.linear_density, 7.3e-3, ulps);
  const double area = M_PI * TSS_DIAMETER * TSS_DIAMETER / 4;
  assert_rel(d.area, area, ulps);
  assert_rel(d.material_density, TSS_TETHER_MASS / (TSS_LENGTH * area), ulps);
  assert_rel(d.modulus, TSS_EA / area, ulps);
  assert_rel(d.tension, 3 * d.n * d.n * TSS_LENGTH * mr, ulps);
  assert_rel(d.strain, d.tension / TSS_EA, ulps);
  assert_rel(d.stretch, d.tension * TSS_LENGTH / TSS_EA, ulps);
  assert_rel(d.K, 3 * TSS_EA / d.tension, ulps); /* K = EA / (L m_r n^2) */
  assert_rel(d.omega_bobbing, d.n * sqrt(d.K), ulps);
  assert_rel(d.bobbing_period, 2 * M_PI / d.omega_bobbing, ulps);
  /* the figures the cases' comments and docs quote: 81 s bobbing, 1.2e+10 Pa,
   * Kevlar's 1440 kg/m^3, K = 4505.53 (docs/analytic/elastic-dumbbell.md);
   * tolerance: the quoted figures' own rounding */
  assert_rel(d.bobbing_period, 80.9, 1e-3);
  assert_rel(d.modulus, 1.2e10, 2e-2);
  assert_rel(d.material_density, 1440.7, 1e-4);
  assert_rel(d.K, 4505.53, 1e-6);
  assert_rel(d.stretched_length, 20013.286, 1e-7);
  /* with the tether's mass: more tension (the tether's own tidal load), and
   * the upper end's tension is the subsatellite's alone (3 n^2 m2 x2) */
  cr_assert_gt(d.tension_massive, d.tension);
  cr_assert_gt(d.stretch_massive, d.stretch);
  const double x1 = TSS_LENGTH * (TSS_M2 + TSS_TETHER_MASS / 2) / (TSS_M1 + TSS_M2 + TSS_TETHER_MASS);
  const double x2 = TSS_LENGTH - x1;
  assert_rel(d.tension_upper, 3 * d.n * d.n * TSS_M2 * x2, ulps);
  assert_rel(d.tension_lower, 3 * d.n * d.n * TSS_M1 * x1, ulps);
  /* the tension's jump from an end to the CM is the tidal load of the tether
   * between them, 3 n^2 lambda x^2 / 2 (tolerance: T_cm - T_end cancels a
   * factor 10 of T_cm's rounding) */
  const double lambda = TSS_TETHER_MASS / TSS_LENGTH;
  assert_rel(d.tension_massive - d.tension_upper, 1.5 * d.n * d.n * lambda * x2 * x2, 1e-13);
  assert_rel(d.tension_massive - d.tension_lower, 1.5 * d.n * d.n * lambda * x1 * x1, 1e-9); /* cancels 1e5 of it */
  /* the massive tether's first longitudinal mode is below the massless spring's */
  cr_assert_lt(d.omega_longitudinal_massive, d.omega_bobbing);

  /* an unknown name lists the known ones */
  cr_assert_eq(tb_database_derive(db, "tss2", NULL, &d), TB_VERIFY_EINVAL);
  cr_assert_str_eq(tb_database_error(db), "'tss2' is not a system of the data base (known: tss1-orbit, elevator-orbit, tss1, elevator1)");
  cr_assert_eq(tb_database_derive(db, "tss1", "leo", &d), TB_VERIFY_EINVAL);
  cr_assert_str_eq(tb_database_error(db), "'leo' is not an orbit of the data base (known: tss1-orbit, elevator-orbit, tss1, elevator1)");
  tb_database_free(db);
}

/* A data base of one orbit and one system, with the tether's mass and the
 * orbit's altitude as given: the massless limit of the massive formulas. */
static const char small_db[] =
  "orbits:\n"                                                        /*  1 */
  "  - name: o\n"                                                    /*  2 */
  "    source: a test\n"                                             /*  3 */
  "    gravity: {mu: 3.986004418e+14, Re: 6378137.0}\n"              /*  4 */
  "    orbit: {altitude: 300.0e+3}\n"                                /*  5 */
  "systems:\n"                                                       /*  6 */
  "  - name: s\n"                                                    /*  7 */
  "    source: a test\n"                                             /*  8 */
  "    orbit: o\n"                                                   /*  9 */
  "    bodies: [{name: a, mass: 1000}, {name: b, mass: 500}]\n"      /* 10 */
  "    tether: {name: cable, length: 1000, diameter: 1.0e-3, EA: 2.0e+4, mass: 0}\n"; /* 11 */

Test(database, massless_limit)
{
  tb_database *db = tb_database_create();
  cr_assert_eq(tb_database_parse(db, "db.yaml", small_db, strlen(small_db)), TB_VERIFY_OK, "%s",
               tb_database_error(db));
  tb_database_derived d;
  cr_assert_eq(tb_database_derive(db, "s", "o", &d), TB_VERIFY_OK, "%s", tb_database_error(db));
  /* m_t = 0: the massive formulas are the dumbbell's (tolerance: roundings) */
  assert_rel(d.tension_massive, d.tension, 8 * DBL_EPSILON);
  assert_rel(d.tension_upper, d.tension, 8 * DBL_EPSILON);
  assert_rel(d.tension_lower, d.tension, 8 * DBL_EPSILON);
  assert_rel(d.stretch_massive, d.stretch, 8 * DBL_EPSILON);
  cr_assert_eq(d.linear_density, 0.0);
  cr_assert(isnan(d.omega_longitudinal_massive), "no massive mode without a mass");
  tb_database_free(db);
}

/* The data base file's own rules: the case files' reader, messages with the entry. */
Test(database, file_errors)
{
  tb_database *db = tb_database_create();
  char text[2048];
  struct {
    const char *from, *to, *message;
  } cases[] = {
    {"mu: 3.986004418e+14", "mu: 4e14",
     "db.yaml:4: orbits[0].gravity.mu: '4e14': write it as 4.0e+14 (YAML 1.1 readers such as PyYAML read '4e14' as text)"},
    {"    source: a test\n    orbit: o\n", "    orbit: o\n", "db.yaml:7: systems[0].source: missing"},
    {"    orbit: o\n", "    orbit: p\n", "db.yaml:9: systems[0].orbit: 'p' is not an orbit of the data base (known: o)"},
    {"  - name: s\n", "  - name: o\n", "db.yaml:7: systems[0].name: 'o' is the name of orbits[0] too"},
    {"diameter: 1.0e-3, ", "", "db.yaml:11: systems[0].tether.diameter: missing"},
    {"mass: 0}", "mass: -1}", "db.yaml:11: systems[0].tether.mass: must be >= 0 and finite"},
    {"{name: b, mass: 500}", "{name: b, mass: .inf}", "db.yaml:10: systems[0].bodies: a system's masses are finite"},
    {"    orbit: {altitude: 300.0e+3}\n", "    orbit: {altitude: 300.0e+3}\n    colour: red\n",
     "db.yaml:6: orbits[0].colour: unknown key"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    const char *at = strstr(small_db, cases[i].from);
    cr_assert_not_null(at, "%s", cases[i].from);
    snprintf(text, sizeof text, "%.*s%s%s", (int)(at - small_db), small_db, cases[i].to, at + strlen(cases[i].from));
    cr_expect_eq(tb_database_parse(db, "db.yaml", text, strlen(text)), TB_VERIFY_ECASE, "%s", cases[i].message);
    cr_expect_str_eq(tb_database_error(db), cases[i].message);
    cr_expect_eq(tb_database_orbit_count(db), 0, "a failed parse holds nothing");
  }
  static const char not_mapping[] = "orbits:\n  - 5\nsystems: []\n";
  cr_assert_eq(tb_database_parse(db, "db.yaml", not_mapping, strlen(not_mapping)), TB_VERIFY_ECASE);
  cr_assert_str_eq(tb_database_error(db), "db.yaml:2: orbits[0]: must be a mapping {name, source, gravity, orbit}");
  /* the case files' pre-scan applies too */
  cr_assert_eq(tb_database_parse(db, "db.yaml", "%YAML 1.2\n", 10), TB_VERIFY_ECASE);
  cr_assert_str_eq(tb_database_error(db), "db.yaml:1: yaml: directives ('%' lines) are not supported in case files");
  cr_assert_eq(tb_database_parse(db, NULL, "", 0), TB_VERIFY_EINVAL);
  cr_assert_eq(tb_database_parse(NULL, "x", "", 0), TB_VERIFY_EINVAL);
  cr_assert_eq(tb_database_load(NULL), TB_VERIFY_EINVAL);
  cr_assert_eq(tb_database_derive(NULL, "tss1", NULL, NULL), TB_VERIFY_EINVAL);
  cr_assert_str_eq(tb_database_error(NULL), "no data base (NULL)");
  tb_database_free(db);
  tb_database_free(NULL);
}

/* ---- cases that refer to the data base ---- */

static const char ref_case[] =
  "id: t\n"                            /*  1 */
  "system: tss1\n"                     /*  2 */
  "orbit: tss1-orbit\n"                /*  3 */
  "run:\n"                             /*  4 */
  "  orbits: 1\n"                      /*  5 */
  "  dt_out: 10\n";                    /*  6 */

Test(database_case, resolves_a_reference)
{
  tb_case *cs = parse_ok(ref_case);
  const tb_case_spec *c = tb_case_get(cs);
  cr_assert_str_eq(c->system, "tss1");
  cr_assert_str_eq(c->orbit_name, "tss1-orbit");
  cr_assert_eq(c->gravity.mu, TB_EARTH_MU);
  cr_assert_eq(c->gravity.Re, TB_EARTH_RADIUS);
  cr_assert_eq(c->gravity.J2, TSS_J2);
  cr_assert_eq(c->gravity.J3, 0.0);
  cr_assert_eq(c->radius, TB_EARTH_RADIUS + TSS_ALTITUDE);
  cr_assert_eq(c->eccentricity, 0.0);
  cr_assert_eq(c->inclination, TSS_INCLINATION_DEG * M_PI / 180.0);
  cr_assert_eq(c->nbodies, 2);
  cr_assert_str_eq(c->bodies[0].name, "orbiter");
  cr_assert_eq(c->bodies[0].mass, TSS_M1);
  cr_assert_eq(c->bodies[1].mass, TSS_M2);
  cr_assert_eq(c->nsegments, 1);
  cr_assert_str_eq(c->segments[0].name, "tether");
  cr_assert_eq(c->segments[0].length, TSS_LENGTH);
  cr_assert_eq(c->segments[0].EA, TSS_EA);
  cr_assert_eq(c->segments[0].damping, 0.0);
  cr_assert_eq(c->segments[0].mass, 0.0, "the dumbbell unless the case gives beads");
  cr_assert_eq(c->segments[0].beads, 0);
  /* the lines are the references' own */
  cr_assert_eq(c->system_line, 2);
  cr_assert_eq(c->bodies_line, 2);
  cr_assert_eq(c->tether_line, 2);
  cr_assert_eq(c->bodies[1].line, 2);
  cr_assert_eq(c->segments[0].line, 2);
  cr_assert_eq(c->orbit_line, 3);
  cr_assert_eq(c->gravity_line, 3);
  cr_assert_eq(c->from_database,
               (unsigned)(TB_FROM_DATABASE_MU | TB_FROM_DATABASE_RE | TB_FROM_DATABASE_J2 | TB_FROM_DATABASE_J3 |
                          TB_FROM_DATABASE_J4 | TB_FROM_DATABASE_RADIUS | TB_FROM_DATABASE_ECCENTRICITY |
                          TB_FROM_DATABASE_INCLINATION | TB_FROM_DATABASE_BODIES | TB_FROM_DATABASE_LENGTH |
                          TB_FROM_DATABASE_EA | TB_FROM_DATABASE_DAMPING));
  cr_assert_eq(c->run.period, 2 * M_PI * sqrt(c->radius * c->radius * c->radius / TB_EARTH_MU));
  tb_case_free(cs);

  /* one reference alone: the other part is the case's own */
  cs = parse_ok("id: t\nsystem: tss1\n" EARTH "orbit: {altitude: 400.0e+3}\nrun: {orbits: 1, dt_out: 10}\n");
  c = tb_case_get(cs);
  cr_assert_eq(c->from_database, (unsigned)(TB_FROM_DATABASE_BODIES | TB_FROM_DATABASE_LENGTH | TB_FROM_DATABASE_EA |
                                            TB_FROM_DATABASE_DAMPING));
  cr_assert_str_eq(c->orbit_name, "");
  cr_assert_eq(c->radius, EARTH_RE + 400e3);
  tb_case_free(cs);
}

/* wg1-out-of-plane refers to the data base: it resolves to the numbers it
 * wrote out before (and so simulates to the same measured values). */
Test(database_case, wg1_as_written_out)
{
  static const char explicit_form[] =
    "id: wg1-out-of-plane\n"
    "gravity:\n  mu: 3.986004418e+14\n  Re: 6378137.0\n  J2: 1.08262668e-3\n"
    "orbit:\n  altitude: 300.0e+3\n  inclination_deg: 28.5\n"
    "bodies:\n  - {name: orbiter, mass: 1.0e+5}\n  - {name: subsatellite, mass: 500}\n"
    "tether:\n  - {name: tether, length: 20.0e+3, EA: 6.0e+4}\n"
    "initial:\n  out_of_plane_deg: 30\n  unstretched: true\n"
    "run:\n  orbits: 10\n  dt_out: 5\n  integrator: auto\n  rtol: 1.0e-13\n";
  tb_case *a = parse_ok(explicit_form), *b = tb_case_create();
  cr_assert_eq(tb_case_load(b, "wg1-out-of-plane"), TB_VERIFY_OK, "%s", tb_case_error(b));
  const tb_case_spec *x = tb_case_get(a), *y = tb_case_get(b);
  cr_assert_str_eq(y->system, "tss1");
  cr_assert_str_eq(y->orbit_name, "tss1-orbit");
  cr_assert_eq(memcmp(&x->gravity, &y->gravity, sizeof x->gravity), 0);
  cr_assert_eq(x->radius, y->radius);
  cr_assert_eq(x->eccentricity, y->eccentricity);
  cr_assert_eq(x->inclination, y->inclination);
  cr_assert_eq(x->nbodies, y->nbodies);
  for (int i = 0; i < x->nbodies; i++) {
    cr_assert_str_eq(x->bodies[i].name, y->bodies[i].name);
    cr_assert_eq(x->bodies[i].mass, y->bodies[i].mass);
  }
  cr_assert_eq(x->nsegments, y->nsegments);
  cr_assert_str_eq(x->segments[0].name, y->segments[0].name);
  cr_assert_eq(x->segments[0].length, y->segments[0].length);
  cr_assert_eq(x->segments[0].EA, y->segments[0].EA);
  cr_assert_eq(x->segments[0].damping, y->segments[0].damping);
  cr_assert_eq(x->segments[0].mass, y->segments[0].mass);
  cr_assert_eq(memcmp(&x->initial, &y->initial, sizeof x->initial), 0);
  cr_assert_eq(memcmp(&x->run, &y->run, sizeof x->run), 0);
  tb_case_free(a);
  tb_case_free(b);
}

Test(database_case, overrides)
{
  char text[1024];
  /* beads split the data base's tether mass */
  snprintf(text, sizeof text, "%stether_overrides: {beads: 8}\n", ref_case);
  tb_case *cs = parse_ok(text);
  const tb_case_spec *c = tb_case_get(cs);
  cr_assert_eq(c->segments[0].mass, TSS_TETHER_MASS);
  cr_assert_eq(c->segments[0].beads, 8);
  cr_assert_eq(c->segments[0].discretisation, TB_DISCRETISATION_NODE);
  cr_assert(c->from_database & TB_FROM_DATABASE_MASS);
  tb_case_free(cs);
  /* every tether override: the case's own values */
  snprintf(text, sizeof text, "%stether_overrides: {mass: 100, beads: 4, discretisation: cell, damping: 5.5}\n",
           ref_case);
  cs = parse_ok(text);
  c = tb_case_get(cs);
  cr_assert_eq(c->segments[0].mass, 100.0);
  cr_assert_eq(c->segments[0].beads, 4);
  cr_assert_eq(c->segments[0].discretisation, TB_DISCRETISATION_CELL);
  cr_assert_eq(c->segments[0].damping, 5.5);
  cr_assert_eq(c->segments[0].length, TSS_LENGTH, "not overridden");
  cr_assert_eq(c->from_database & (TB_FROM_DATABASE_MASS | TB_FROM_DATABASE_DAMPING), 0u);
  cr_assert(c->from_database & TB_FROM_DATABASE_EA);
  tb_case_free(cs);
  /* orbit overrides: single values, the rest from the data base */
  snprintf(text, sizeof text, "%sorbit_overrides: {J2: 0, inclination_deg: 0, altitude: 400.0e+3}\n", ref_case);
  cs = parse_ok(text);
  c = tb_case_get(cs);
  cr_assert_eq(c->gravity.J2, 0.0);
  cr_assert_eq(c->inclination, 0.0);
  cr_assert_eq(c->radius, TB_EARTH_RADIUS + 400e3);
  cr_assert_eq(c->gravity.mu, TB_EARTH_MU);
  cr_assert_eq(c->from_database & (TB_FROM_DATABASE_J2 | TB_FROM_DATABASE_INCLINATION | TB_FROM_DATABASE_RADIUS), 0u);
  cr_assert(c->from_database & TB_FROM_DATABASE_MU);
  tb_case_free(cs);
  /* the data base's altitude is above the case's Re */
  snprintf(text, sizeof text, "%sorbit_overrides: {Re: 6.4e+6, radius: 7.0e+6}\n", ref_case);
  cs = parse_ok(text);
  cr_assert_eq(tb_case_get(cs)->radius, 7.0e6);
  tb_case_free(cs);
  snprintf(text, sizeof text, "%sorbit_overrides: {Re: 6.4e+6}\n", ref_case);
  cs = parse_ok(text);
  cr_assert_eq(tb_case_get(cs)->radius, 6.4e6 + TSS_ALTITUDE);
  cr_assert(tb_case_get(cs)->from_database & TB_FROM_DATABASE_RADIUS, "the altitude is still the data base's");
  tb_case_free(cs);
}

Test(database_case, errors)
{
  char text[1024];
  /* unknown names list the known ones */
  expect_parse_error("id: t\nsystem: tss2\norbit: tss1-orbit\nrun: {orbits: 1, dt_out: 10}\n",
                     "t.yaml:2: system: 'tss2' is not a system of the data base (known: tss1, elevator1; see 'tetherbench "
                     "database')");
  expect_parse_error("id: t\nsystem: tss1\norbit: leo\nrun: {orbits: 1, dt_out: 10}\n",
                     "t.yaml:3: orbit: 'leo' is not an orbit of the data base (known: tss1-orbit, elevator-orbit; see 'tetherbench "
                     "database')");
  /* wrong types */
  expect_parse_error("id: t\nsystem: [tss1]\norbit: tss1-orbit\nrun: {orbits: 1, dt_out: 10}\n",
                     "t.yaml:2: system: must be the name of a system of the data base (known: tss1, elevator1)");
  expect_parse_error("id: t\nsystem:\n  name: tss1\norbit: tss1-orbit\nrun: {orbits: 1, dt_out: 10}\n",
                     "t.yaml:3: system: must be the name of a system of the data base (known: tss1, elevator1)");
  expect_parse_error("id: t\nsystem: tss1\norbit: [tss1-orbit]\nrun: {orbits: 1, dt_out: 10}\n",
                     "t.yaml:3: orbit: must be a mapping of key: value or the name of an orbit of the data base");
  snprintf(text, sizeof text, "%stether_overrides: 8\n", ref_case);
  expect_parse_error(text, "t.yaml:7: tether_overrides: must be a mapping of key: value");
  snprintf(text, sizeof text, "%stether_overrides:\n  beads: 2.5\n", ref_case);
  expect_parse_error(text, "t.yaml:8: tether_overrides.beads: a tether with mass needs beads: an integer from 1 to 1024");
  snprintf(text, sizeof text, "%stether_overrides:\n  mass: 146\n", ref_case);
  expect_parse_error(text, "t.yaml:7: tether_overrides.beads: a tether with mass needs beads: an integer from 1 to 1024");
  snprintf(text, sizeof text, "%stether_overrides:\n  mass: 0\n  beads: 4\n", ref_case);
  expect_parse_error(text, "t.yaml:9: tether_overrides.beads: beads need a tether mass");
  snprintf(text, sizeof text, "%stether_overrides:\n  length: 10\n", ref_case);
  expect_parse_error(text, "t.yaml:8: tether_overrides.length: unknown key");
  snprintf(text, sizeof text, "%stether_overrides:\n  damping: -1\n", ref_case);
  expect_parse_error(text, "t.yaml:8: tether_overrides.damping: must be >= 0 and finite");
  snprintf(text, sizeof text, "%stether_overrides:\n  beads: 4\n  discretisation: edge\n", ref_case);
  expect_parse_error(text, "t.yaml:9: tether_overrides.discretisation: 'edge' is not node or cell");
  snprintf(text, sizeof text, "%sorbit_overrides:\n  J2: 0.5\n", ref_case);
  expect_parse_error(text, "t.yaml:8: orbit_overrides.J2: 0.5 is not a planet's zonal coefficient (|J| <= 0.1)");
  snprintf(text, sizeof text, "%sorbit_overrides:\n  altitude: -7.0e+6\n", ref_case);
  expect_parse_error(text, "t.yaml:8: orbit_overrides.altitude: the orbit must lie above the surface (Re)");
  snprintf(text, sizeof text, "%sorbit_overrides:\n  altitude: 1\n  radius: 7.0e+6\n", ref_case);
  expect_parse_error(text, "t.yaml:7: orbit_overrides: give altitude or radius, not both");
  snprintf(text, sizeof text, "%sorbit_overrides:\n  eccentricity: 1\n", ref_case);
  expect_parse_error(text, "t.yaml:8: orbit_overrides.eccentricity: must be in [0, 1)");
  snprintf(text, sizeof text, "%sorbit_overrides:\n  mu: 4e14\n", ref_case);
  expect_parse_error(text, "t.yaml:8: orbit_overrides.mu: '4e14': write it as 4.0e+14 (YAML 1.1 readers such as "
                           "PyYAML read '4e14' as text)");
  /* a reference and the values it gives, both */
  expect_parse_error("id: t\nsystem: tss1\nbodies: []\norbit: tss1-orbit\nrun: {orbits: 1, dt_out: 10}\n",
                     "t.yaml:3: bodies: the data base's system 'tss1' gives the bodies: give system: or bodies:, not "
                     "both");
  expect_parse_error("id: t\nsystem: tss1\norbit: tss1-orbit\ntether: []\nrun: {orbits: 1, dt_out: 10}\n",
                     "t.yaml:4: tether: the data base's system 'tss1' gives the tether: change its mass, beads, "
                     "discretisation or damping with tether_overrides:");
  expect_parse_error("id: t\nsystem: tss1\n" EARTH "orbit: tss1-orbit\nrun: {orbits: 1, dt_out: 10}\n",
                     "t.yaml:3: gravity: the data base's orbit 'tss1-orbit' gives the gravity: change single values "
                     "with orbit_overrides: (mu, Re, J2, J3, J4)");
  /* overrides without the reference */
  snprintf(text, sizeof text, "%stether_overrides: {beads: 4}\n", minimal);
  expect_parse_error(text, "t.yaml:13: tether_overrides: only with system: NAME (a system of the data base)");
  snprintf(text, sizeof text, "%sorbit_overrides: {J2: 0}\n", minimal);
  expect_parse_error(text, "t.yaml:13: orbit_overrides: only with orbit: NAME (an orbit of the data base)");
  /* a case still needs its orbit */
  expect_parse_error("id: t\nsystem: tss1\nrun: {orbits: 1, dt_out: 10}\n", "t.yaml:1: gravity: missing");
}

/* ---- a chain system: the elevator scenarios' four masses ---- */

#define E_EA 54977.871437821379 /* Kevlar 29, 1 mm, E = 70 GPa: E pi d^2/4 */

Test(database, the_elevator_chain)
{
  tb_database *db = load_builtin();
  const tb_database_system *s = tb_database_find_system(db, "elevator1");
  cr_assert_not_null(s);
  cr_assert_str_eq(s->orbit, "elevator-orbit");
  cr_assert_eq(s->nbodies, 4);
  cr_assert_eq(s->nsegments, 3);
  static const char *const bodies[] = {"lower", "station", "elevator", "upper"};
  static const double masses[] = {10496.6, 2.4e5, 5000, 1.0e4};
  static const char *const segs[] = {"s1", "s2", "s3"};
  static const double lengths[] = {10.0e3, 1000, 9000};
  for (int i = 0; i < 4; i++) {
    cr_assert_str_eq(s->bodies[i].name, bodies[i]);
    cr_assert_eq(s->bodies[i].mass, masses[i]);
  }
  for (int k = 0; k < 3; k++) {
    cr_assert_str_eq(s->segments[k].name, segs[k]);
    cr_assert_eq(s->segments[k].length, lengths[k]);
    cr_assert_eq(s->segments[k].EA, E_EA);
    cr_assert_eq(s->segments[k].mass, 0.0);
    cr_assert_eq(s->diameters[k], 1.0e-3);
  }
  /* EA is E pi d^2 / 4 with E = 70 GPa, to its 17 digits */
  assert_rel(E_EA, 70.0e9 * M_PI * 1.0e-6 / 4, 2 * DBL_EPSILON);
  /* the first segment stands for the dumbbell's tether */
  cr_assert_str_eq(s->tether.name, "s1");
  tb_database_derived d;
  cr_assert_eq(tb_database_derive(db, "elevator1", NULL, &d), TB_VERIFY_OK, "%s", tb_database_error(db));
  cr_assert_eq(d.nsegments, 3);
  const double R = 6378137.0 + 400.0e3, n = sqrt(3.986004418e14 / (R * R * R));
  assert_rel(d.n, n, 4 * DBL_EPSILON);
  /* the rigid chain, written out: bodies at 0, 10, 11, 20 km; the tension of
   * a segment holds the bodies above it against 3 n^2 (x - x_cm) */
  const double x[4] = {0, 10.0e3, 11.0e3, 20.0e3};
  double M = 0, cm = 0;
  for (int i = 0; i < 4; i++) M += masses[i], cm += masses[i] * x[i];
  cm /= M;
  for (int k = 0; k < 3; k++) {
    double T = 0;
    for (int j = k + 1; j < 4; j++) T += 3 * n * n * masses[j] * (x[j] - cm);
    assert_rel(d.segments[k].tension, T, 1e-13);
    assert_rel(d.segments[k].strain, T / E_EA, 1e-13);
    assert_rel(d.segments[k].modulus, 70.0e9, 1e-15);
  }
  /* near the simulator's stretched equilibrium (406, 406, 386 N: the
   * stretch moves the bodies by the strain, 7e-3) */
  cr_assert(fabs(d.segments[0].tension - 406) < 0.01 * 406 && fabs(d.segments[2].tension - 386) < 0.01 * 386);
  /* the dumbbell's quantities do not apply to a chain */
  cr_assert(isnan(d.K) && isnan(d.tension) && isnan(d.omega_libration) && isnan(d.reduced_mass));
  tb_database_free(db);
}

Test(database, chain_errors)
{
  static const char head[] = "orbits:\n"
                             "  - name: o\n"
                             "    source: a test\n"
                             "    gravity: {mu: 3.986004418e+14, Re: 6378137.0}\n"
                             "    orbit: {altitude: 300.0e+3}\n"
                             "systems:\n"
                             "  - name: s\n"
                             "    source: a test\n"
                             "    orbit: o\n"
                             "    bodies: [{name: a, mass: 1000}, {name: b, mass: 500}, {name: c, mass: 200}]\n";
  static const struct {
    const char *tether, *message;
  } bad[] = {
    {"    tether: [{name: t1, length: 10, diameter: 1.0e-3, EA: 100}]\n",
     "db.yaml:11: systems[0].tether: a chain of 3 bodies has 2 segments, not 1"},
    {"    tether: [{name: t1, length: 10, diameter: 1.0e-3, EA: 100}, {name: t1, length: 10, diameter: 1.0e-3, EA: 100}]\n",
     "db.yaml:11: systems[0].tether[1].name: 't1' is the name of tether[0] too"},
    {"    tether: [{name: t1, length: 10, diameter: 1.0e-3, EA: 100}, {name: t2, length: 10, diameter: 1.0e-3, EA: 100, "
     "mass: 1}]\n",
     "db.yaml:11: systems[0].tether: a chain's segments are massless (the elevator system's)"},
    {"    tether: [{name: t1, length: 10, diameter: 1.0e-3, EA: 100}, {name: t2, length: -10, diameter: 1.0e-3, EA: 100}]\n",
     "db.yaml:11: systems[0].tether[1].length: must be positive and finite"},
    {"    tether: {name: t1, length: 10, diameter: 1.0e-3, EA: 100}\n",
     "db.yaml:11: systems[0].tether: 3 bodies: a chain's tether is a list of 2 segments"},
  };
  tb_database *db = tb_database_create();
  char text[2048];
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    snprintf(text, sizeof text, "%s%s", head, bad[i].tether);
    cr_expect_eq(tb_database_parse(db, "db.yaml", text, strlen(text)), TB_VERIFY_ECASE, "%s", bad[i].message);
    cr_expect_str_eq(tb_database_error(db), bad[i].message);
  }
  /* a good chain */
  snprintf(text, sizeof text, "%s%s", head,
           "    tether: [{name: t1, length: 10, diameter: 1.0e-3, EA: 100}, {name: t2, length: 20, diameter: 2.0e-3, "
           "EA: 300}]\n");
  cr_assert_eq(tb_database_parse(db, "db.yaml", text, strlen(text)), TB_VERIFY_OK, "%s", tb_database_error(db));
  const tb_database_system *s = tb_database_find_system(db, "s");
  cr_assert_eq(s->nsegments, 2);
  cr_assert_eq(s->segments[1].EA, 300.0);
  cr_assert_eq(s->diameters[1], 2.0e-3);
  tb_database_free(db);
}

Test(database_case, a_chain_system)
{
  tb_case *c = tb_case_create();
  static const char text[] = "id: t\nsystem: elevator1\norbit: elevator-orbit\nrun: {t_end: 100, dt_out: 10}\n";
  cr_assert_eq(tb_case_parse(c, "t.yaml", text, strlen(text)), TB_VERIFY_OK, "%s", tb_case_error(c));
  const tb_case_spec *s = tb_case_get(c);
  cr_assert_eq(s->nbodies, 4);
  cr_assert_eq(s->nsegments, 3);
  cr_assert_str_eq(s->segments[2].name, "s3");
  cr_assert_eq(s->segments[2].length, 9000.0);
  cr_assert_eq(s->segments[1].EA, E_EA);
  cr_assert(s->from_database & TB_FROM_DATABASE_BODIES);
  tb_case_free(c);
  /* a shipped case refers to it, and resolves to the values the damped case writes out */
  tb_case *re = tb_case_create(), *damped = tb_case_create();
  cr_assert_eq(tb_case_load(re, "elevator-re-400"), TB_VERIFY_OK, "%s", tb_case_error(re));
  cr_assert_eq(tb_case_load(damped, "elevator-damped-400"), TB_VERIFY_OK, "%s", tb_case_error(damped));
  const tb_case_spec *a = tb_case_get(re), *b = tb_case_get(damped);
  cr_assert_str_eq(a->system, "elevator1");
  cr_assert_eq(a->nbodies, b->nbodies);
  for (int i = 0; i < a->nbodies; i++) cr_assert_eq(a->bodies[i].mass, b->bodies[i].mass);
  for (int k = 0; k < a->nsegments; k++)
    cr_assert(a->segments[k].length == b->segments[k].length && a->segments[k].EA == b->segments[k].EA);
  tb_case_free(re);
  tb_case_free(damped);
  expect_parse_error("id: t\nsystem: elevator1\norbit: elevator-orbit\ntether_overrides: {mass: 1, beads: 2}\n"
                     "run: {t_end: 100, dt_out: 10}\n",
                     "t.yaml:4: tether_overrides: 'elevator1' is a chain of massless segments: write bodies: and "
                     "tether: in the case to change them");
}
