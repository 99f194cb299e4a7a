/*
 * test_vocabulary.c - the check vocabulary: the analytic value each check of
 * a case names (tb_solution_keys_of_case + tb_solution_evaluate, and
 * tb_expectation_value) is, bit for bit, the analytic library's function of
 * the case's own numbers, written out here; every shipped case's checks are
 * covered; what tb_solution_evaluate refuses (a message, never a number);
 * the solution table itself (find/at/count, doc pages); and a case's checks
 * run on generated records (tb_verification_run).
 */
#include "verify_test.h"

#include "tb_analytic.h"

/* ---- evaluating a solution for a case, the way the engine does ---- */

static int key_of(const tb_solution *s, const char *name)
{
  for (int k = 0; k < s->nkeys; k++)
    if (!strcmp(s->keys[k].name, name)) return k;
  return -1;
}

/* keys from the case (given where the case sets them), "modes" = modes when
 * the solution has that key and modes > 0, then evaluate: must succeed. */
static void eval_for_case(const tb_case *c, const char *solution, int modes, tb_solution_result *r)
{
  const tb_solution *s = tb_solution_find(solution);
  cr_assert_not_null(s, "%s", solution);
  double keys[TB_SOLUTION_MAX_KEYS];
  unsigned char given[TB_SOLUTION_MAX_KEYS];
  char why[256] = "";
  cr_assert_eq(tb_solution_keys_of_case(s, c, keys, why, sizeof why), TB_VERIFY_OK, "%s: %s", solution, why);
  for (int k = 0; k < s->nkeys; k++) given[k] = !isnan(keys[k]);
  const int mk = key_of(s, "modes");
  if (mk >= 0 && modes > 0) keys[mk] = modes, given[mk] = 1;
  cr_assert_eq(tb_solution_evaluate(s, keys, given, r), TB_VERIFY_OK, "%s: %s", solution, r->message);
  cr_assert_str_eq(r->message, "");
}

/* Entry k (0-based) of output `name` of r. */
static double out(const tb_solution_result *r, const char *name, int k)
{
  for (int i = 0; i < r->count; i++)
    if (!strcmp(r->outputs[i].name, name)) {
      cr_assert_lt(k, r->outputs[i].n, "%s has %d entries", name, r->outputs[i].n);
      return r->outputs[i].v[k];
    }
  cr_assert_fail("no output %s", name);
  return NAN;
}

/* The engine's value of an `expected` for case c at time t (bead-model: its continuum target). */
static double expected_value(const tb_case *c, const char *expected, double t)
{
  tb_expectation x;
  char why[512] = "";
  cr_assert_eq(tb_expectation_parse(expected, &x, why, sizeof why), 0, "%s: %s", expected, why);
  x.bead_model = false;
  double v = NAN;
  cr_assert_eq(tb_expectation_value(&x, c, t, &v, why, sizeof why), 0, "%s: %s", expected, why);
  return v;
}

/* Both ways the engine evaluates `expected` for c at t: through the
 * expectation, and through keys_of_case + evaluate. */
static double engine_value(const tb_case *c, const char *expected, double t)
{
  const double via_expectation = expected_value(c, expected, t);
  tb_expectation x;
  char why[512] = "";
  cr_assert_eq(tb_expectation_parse(expected, &x, why, sizeof why), 0);
  if (x.zero || x.constant) return via_expectation;
  const tb_solution *s = x.solution;
  double keys[TB_SOLUTION_MAX_KEYS];
  unsigned char given[TB_SOLUTION_MAX_KEYS];
  cr_assert_eq(tb_solution_keys_of_case(s, c, keys, why, sizeof why), TB_VERIFY_OK, "%s: %s", expected, why);
  for (int k = 0; k < s->nkeys; k++) given[k] = !isnan(keys[k]);
  const int tk = key_of(s, "t"), mk = key_of(s, "modes");
  /* the crawl laws' t runs from the case's crawl start (docs/cases.md, "Crawl") */
  const bool crawl_law = strstr(s->name, "-law") != NULL;
  if (tk >= 0) keys[tk] = crawl_law ? t - tb_case_get(c)->crawl.start : t, given[tk] = 1;
  if (mk >= 0) keys[mk] = x.index, given[mk] = 1;
  tb_solution_result r;
  cr_assert_eq(tb_solution_evaluate(s, keys, given, &r), TB_VERIFY_OK, "%s: %s", expected, r.message);
  const double via_keys = out(&r, s->outputs[x.output].name, x.index - 1);
  cr_assert(via_keys == via_expectation || (isnan(via_keys) && isnan(via_expectation)),
            "%s: %.17g through the keys, %.17g through the expectation", expected, via_keys, via_expectation);
  return via_keys;
}

static tb_case *load(const char *id)
{
  tb_case *c = tb_case_create();
  cr_assert_eq(tb_case_load(c, id), TB_VERIFY_OK, "%s: %s", id, tb_case_error(c));
  return c;
}

/* ---- the shipped cases: every check's expected value, written out ---- */

/* The numbers every shipped case shares (the files of testcases/). */
#define MU 3.986004418e+14
#define RE 6378137.0
#define R300 (6378137.0 + 300.0e+3)

/* The analytic library's value of `expected` for shipped case `id`, with the
 * case's numbers written out; NAN when this table does not know the pair. */
static double direct_value(const char *id, const char *expected, double t)
{
  if (!strcmp(expected, "zero")) return 0.0;
  /* a number: the case's own stated value (a distance travelled, a time) */
  char *end;
  const double number = strtod(expected, &end);
  if (end != expected && !*end) return number;
  /* the elevator cases' crawl laws, as their files give them, from 1000 s */
  if (!strncmp(id, "elevator-", 9) && strstr(expected, "-law.dl_rate")) {
    tb_crawl_law law;
    /* the RE cases command the crawl that travels 10 m (test_elevator.c) */
    const double d = 9.9232863110544312;
    if (!strcmp(id, "elevator-balanced-100")) law = (tb_crawl_law){TB_CRAWL_RE, 10, 100, 4, 500, NAN, 1e-3};
    else if (!strcmp(id, "elevator-re-400") || !strcmp(id, "elevator-damped-400") ||
             !strcmp(id, "elevator-re-400-aero-thermal") || !strcmp(id, "elevator-re-400-beads"))
      law = (tb_crawl_law){TB_CRAWL_RE, d, 400, 4, 1000, NAN, 1e-3};
    /* with the units in series the command is re-solved (test_damper.c, E_SERIES_COMMANDED) */
    else if (!strcmp(id, "elevator-re-400-series-dampers"))
      law = (tb_crawl_law){TB_CRAWL_RE, 9.9194807616132774, 400, 4, 1000, NAN, 1e-3};
    else if (!strcmp(id, "elevator-re-100")) law = (tb_crawl_law){TB_CRAWL_RE, 9.9194807616132774, 100, 4, 500, NAN, 1e-3};
    else if (!strcmp(id, "elevator-re-200")) law = (tb_crawl_law){TB_CRAWL_RE, 9.9194807616132774, 200, 4, 500, NAN, 1e-3};
    else if (!strcmp(id, "elevator-re-vs-mht"))
      law = (tb_crawl_law){TB_CRAWL_MHT, 9.9194807616132774, 400, 4, NAN, 0.2, 1e-3};
    /* the MIMCL cases command the crawls that travel 4 km, 2 m and 9.75 m (test_elevator.c undamped) */
    else if (!strcmp(id, "elevator-mimcl-4km-beads"))
      law = (tb_crawl_law){TB_CRAWL_MIMCL, 3964.1096765163793, 400, 4, NAN, 0.2, 1e-3};
    /* with the units in series (test_damper.c, crawl_presolve_includes_the_units) */
    else if (!strcmp(id, "elevator-mimcl-4km"))
      law = (tb_crawl_law){TB_CRAWL_MIMCL, 3962.5843952627629, 400, 4, NAN, 0.2, 1e-3};
    else if (!strcmp(id, "elevator-mimcl-2m"))
      law = (tb_crawl_law){TB_CRAWL_MIMCL, 1.9839013688328051, 400, 4, NAN, 0.2, 1e-3};
    else if (!strcmp(id, "elevator-mimcl-9.75m"))
      law = (tb_crawl_law){TB_CRAWL_MIMCL, 9.6714945372770327, 400, 4, NAN, 0.2, 1e-3};
    else return NAN;
    double rate;
    cr_assert_eq(tb_crawl_eval(&law, t - 1000.0, NULL, &rate, NULL), TB_ANALYTIC_OK);
    return rate;
  }
  /* bead-model: its continuum target, as the engine's value is */
  if (!strncmp(expected, "bead-model:elastic-dumbbell.", 28)) expected += 11;
  if (!strcmp(expected, "elastic-dumbbell.omega_libration") || !strcmp(expected, "elastic-dumbbell.omega_out")) {
    tb_dumbbell d;
    if (!strcmp(id, "libration-in-1km") || !strcmp(id, "libration-out-1km"))
      d = (tb_dumbbell){MU, R300, 0.0, RE, 1.0e+5, 500, 2.0e+4, 1000};
    else if (!strcmp(id, "libration-in-tss") || !strcmp(id, "libration-out-tss"))
      d = (tb_dumbbell){MU, R300, 0.0, RE, 1.0e+5, 500, 6.0e+4, 20.0e+3};
    else if (!strcmp(id, "libration-out-small"))
      d = (tb_dumbbell){MU, R300, 0.0, RE, 1.0e+5, 1.0e+4, 2.0e+4, 3000};
    else
      return NAN;
    tb_dumbbell_modes m;
    cr_assert_eq(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_OK);
    return strstr(expected, "omega_out") ? m.omega_out : m.omega_libration;
  }
  if (!strcmp(id, "libration-in-60deg") && !strcmp(expected, "libration.omega_at_amplitude")) {
    double T;
    cr_assert_eq(tb_libration_period(tb_orbit_rate(MU, R300), 60 * M_PI / 180.0, TB_PLANE_IN, &T), TB_ANALYTIC_OK);
    return 2.0 * M_PI / T;
  }
  if (!strcmp(id, "libration-j2-equatorial") && !strncmp(expected, "j2-libration.", 13)) {
    double n, wi, wo;
    cr_assert_eq(tb_j2_libration(MU, R300, 1.08262668e-3, RE, &n, &wi, &wo), TB_ANALYTIC_OK);
    return !strcmp(expected + 13, "omega_in") ? wi : !strcmp(expected + 13, "omega_out") ? wo : NAN;
  }
  if (!strcmp(id, "libration-coupling") && !strcmp(expected, "libration-coupling.theta"))
    return tb_libration_coupling_theta(tb_orbit_rate(MU, R300), 0.01, t);
  if (!strcmp(id, "libration-eccentric") && !strcmp(expected, "eccentric-pitch.amplitude"))
    return 0.001; /* theta = e sin(nu): the amplitude is e */
  if (!strcmp(id, "dissipation-monotone") && !strcmp(expected, "damped-dumbbell.decay_longitudinal")) {
    const tb_dumbbell d = {MU, R300, 0.0, RE, 500, 500, 669, 20.0e+3};
    tb_dumbbell_damped_modes m;
    cr_assert_eq(tb_dumbbell_damped(&d, 2000, &m), TB_ANALYTIC_OK);
    return m.decay_longitudinal;
  }
  if (!strcmp(id, "damper-ringdown") && !strcmp(expected, "damper-dumbbell.decay_longitudinal")) {
    const tb_dumbbell d = {MU, R300, 0.0, RE, 5000, 5000, 2.5e+5, 1.0e+4};
    tb_dumbbell_damped_modes m;
    cr_assert_eq(tb_dumbbell_maxwell(&d, 25, 148.65088937534014, &m), TB_ANALYTIC_OK);
    return m.decay_longitudinal;
  }
  if (!strcmp(id, "damper-series-ringdown") && !strcmp(expected, "damper-dumbbell.decay_longitudinal")) {
    const tb_dumbbell d = {MU, R300, 0.0, RE, 5000, 5000, 2.5e+5, 1.0e+4};
    tb_dumbbell_damped_modes m;
    cr_assert_eq(tb_dumbbell_series_damper(&d, 25, 420.44820762685737, &m), TB_ANALYTIC_OK);
    return m.decay_longitudinal;
  }
  if (!strcmp(id, "planar-equatorial-j3") && !strcmp(expected, "j3-plane-offset.max")) {
    /* docs/analytic/planar-invariance.md: 2 a_z / n^2 = 3 |J3| R (Re/R)^3 */
    const double R = R300, q = RE / R, J3 = -2.53265649e-6;
    return fabs(3.0 * J3 * R * q * q * q);
  }
  const char *lm = !strncmp(expected, "bead-model:", 11) ? expected + 11 : expected;
  if (!strncmp(lm, "longitudinal-modes.omega[", 25)) {
    const int k = atoi(lm + 25);
    double w[TB_SOLUTION_MAX_VALUES];
    if (!strcmp(id, "modes-longitudinal-fixed"))
      cr_assert_eq(tb_longitudinal_modes(INFINITY, 100, 10, 2.6e+6, 1000, k, NULL, w), TB_ANALYTIC_OK);
    else if (!strcmp(id, "modes-longitudinal-two-masses"))
      cr_assert_eq(tb_longitudinal_modes(50, 20, 10, 3.888e+5, 1000, k, NULL, w), TB_ANALYTIC_OK);
    else
      return NAN;
    return w[k - 1];
  }
  if (!strcmp(id, "modes-lateral-free") && !strncmp(expected, "lateral-modes.omega_in[", 23)) {
    const int k = atoi(expected + 23);
    double w[TB_SOLUTION_MAX_VALUES];
    cr_assert_eq(tb_lateral_modes_free(tb_orbit_rate(MU, R300), k, w, NULL), TB_ANALYTIC_OK);
    return w[k - 1];
  }
  return NAN;
}

Test(vocabulary_cases, every_shipped_expectation_is_the_analytic_value)
{
  int checked = 0;
  for (int i = 0; i < tb_case_builtin_count(); i++) {
    const char *id = tb_case_builtin_id(i);
    tb_case *c = load(id);
    const tb_case_spec *s = tb_case_get(c);
    for (int k = 0; k < s->nchecks; k++) {
      const char *x = s->checks[k].expected;
      /* a reference output is data, not a solution: series_measures::
       * reference_history_and_its_control checks the engine against it */
      if (!strcmp(x, "reference")) continue;
      /* series at a few times, including the run's end */
      const double times[] = {0.0, 123.25, 0.37 * s->run.t_end, s->run.t_end};
      for (int j = 0; j < 4; j++) {
        const double want = direct_value(id, x, times[j]);
        cr_assert(!isnan(want), "%s: %s: not covered by this test: add its analytic value", id, x);
        const double got = engine_value(c, x, times[j]);
        cr_expect(got == want, "%s: %s at t = %g: engine %.17g, analytic library %.17g", id, x, times[j], got, want);
      }
      checked++;
    }
    tb_case_free(c);
  }
  cr_assert_geq(checked, 20, "the shipped cases have %d checks", checked);
}

/* The values are physical, not only consistent: spot checks on the shipped cases. */
Test(vocabulary_cases, shipped_values_are_physical)
{
  const double n = tb_orbit_rate(MU, R300);
  tb_case *c = load("libration-in-1km");
  /* libration near sqrt(3) n, lowered by the finite-length term and the stretch */
  assert_rel(expected_value(c, "elastic-dumbbell.omega_libration", 0), sqrt(3.0) * n, 2e-3);
  tb_case_free(c);
  c = load("libration-in-60deg");
  /* the 60 deg pendulum is slower: K(sin 60 deg) / (pi/2) = 1.3728... */
  assert_rel(expected_value(c, "libration.omega_at_amplitude", 0), sqrt(3.0) * n / 1.3728639, 2e-4);
  tb_case_free(c);
  c = load("libration-eccentric");
  /* the forced pitch's line is at the orbit's mean motion */
  tb_solution_result r;
  eval_for_case(c, "eccentric-pitch", 0, &r);
  cr_assert_eq(out(&r, "omega", 0), tb_orbit_rate(MU, R300 / (1 - 0.001)));
  cr_assert_eq(out(&r, "amplitude", 0), 0.001);
  tb_case_free(c);
  c = load("modes-lateral-free");
  /* omega_in,m = n sqrt(1.5 m (m + 1)) */
  for (int m = 1; m <= 3; m++) {
    char x[64];
    snprintf(x, sizeof x, "lateral-modes.omega_in[%d]", m);
    assert_rel(expected_value(c, x, 0), n * sqrt(1.5 * m * (m + 1)), 4 * DBL_EPSILON);
  }
  tb_case_free(c);
  c = load("dissipation-monotone");
  /* small damping: decay gamma / 2 (1 - O(1/K)), gamma = c / (m_r l0) = 2000 / (250 x 20 km) = 4e-4 */
  assert_rel(expected_value(c, "damped-dumbbell.decay_longitudinal", 0), 2.0e-4, 0.05);
  tb_case_free(c);
}

/* ---- every solution with a from-case rule, every output ---- */

static const char dumbbell_yaml[] =
  "id: d\n"
  EARTH
  "orbit: {altitude: 350.0e+3, inclination_deg: 51.6}\n"
  "bodies: [{name: lower, mass: 2.0e+4}, {name: upper, mass: 300}]\n"
  "tether: [{name: tether, length: 5000, EA: 4.0e+4}]\n"
  "run: {orbits: 1, dt_out: 10}\n";

Test(vocabulary_solutions, elastic_dumbbell_is_the_analytic_solution)
{
  tb_case *c = parse_ok(dumbbell_yaml);
  /* the case's parameters, written out here, into the analytic library */
  const tb_dumbbell d = {TB_EARTH_MU, TB_EARTH_RADIUS + 350e3, 0.0, TB_EARTH_RADIUS, 2e4, 300.0, 4e4, 5000.0};
  tb_dumbbell_modes m;
  cr_assert_eq(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_OK);
  /* the same function of the same numbers: bit for bit */
  tb_solution_result r;
  eval_for_case(c, "elastic-dumbbell", 0, &r);
  cr_assert_eq(r.count, 7);
  cr_assert_eq(out(&r, "n", 0), m.n);
  cr_assert_eq(out(&r, "K", 0), m.K);
  cr_assert_eq(out(&r, "finite_length", 0), m.finite_length);
  cr_assert_eq(out(&r, "stretched_length", 0), m.stretched_length);
  cr_assert_eq(out(&r, "omega_libration", 0), m.omega_libration);
  cr_assert_eq(out(&r, "omega_longitudinal", 0), m.omega_longitudinal);
  cr_assert_eq(out(&r, "omega_out", 0), m.omega_out);
  /* the values checks use (and look for their spectral line at) */
  cr_assert_eq(engine_value(c, "elastic-dumbbell.omega_libration", 0), m.omega_libration);
  cr_assert_eq(engine_value(c, "elastic-dumbbell.omega_longitudinal", 0), m.omega_longitudinal);
  cr_assert_eq(engine_value(c, "elastic-dumbbell.omega_out", 0), m.omega_out);
  /* and they are the physical values: libration near sqrt(3) n, lowered by
   * the finite-length term delta L/R = 7.4e-4 and by the elastic stretch
   * 3/K (K = 2.4e3); out-of-plane near 2 n (1 - 0.75 delta L/R) */
  const double n = tb_orbit_rate(TB_EARTH_MU, TB_EARTH_RADIUS + 350e3);
  assert_rel(m.omega_libration, sqrt(3.0) * n, 5e-3);
  assert_rel(m.omega_out, 2 * n * (1 - 0.75 * m.finite_length), 1e-12);
  tb_case_free(c);
}

Test(vocabulary_solutions, elastic_dumbbell_with_equatorial_j2)
{
  tb_case *c = parse_ok("id: d\n"
                        "gravity: {mu: 3.986004418e+14, Re: 6378137.0, J2: 1.08262668e-3}\n"
                        "orbit: {altitude: 300.0e+3, inclination_deg: 0}\n"
                        "bodies: [{name: a, mass: 1000}, {name: b, mass: 1000}]\n"
                        "tether: [{name: t1, length: 1000, EA: 6.69e+6}]\n"
                        "run: {orbits: 1, dt_out: 10}\n");
  const tb_dumbbell d = {TB_EARTH_MU, TB_EARTH_RADIUS + 300e3, TB_EARTH_J2, TB_EARTH_RADIUS, 1000, 1000, 6.69e6, 1000};
  tb_dumbbell_modes m;
  cr_assert_eq(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_OK);
  cr_assert_eq(engine_value(c, "elastic-dumbbell.omega_libration", 0), m.omega_libration);
  cr_assert_eq(engine_value(c, "elastic-dumbbell.omega_out", 0), m.omega_out);
  tb_solution_result r;
  eval_for_case(c, "elastic-dumbbell", 0, &r);
  cr_assert_eq(out(&r, "n", 0), m.n);
  tb_case_free(c);
}

Test(vocabulary_solutions, j2_libration_is_the_analytic_solution)
{
  tb_case *c = parse_ok("id: j\n"
                        "gravity: {mu: 3.986004418e+14, Re: 6378137.0, J2: 1.08262668e-3}\n"
                        "orbit: {altitude: 500.0e+3, inclination: 0}\n"
                        "bodies: [{name: a, mass: 1000}, {name: b, mass: 1000}]\n"
                        "tether: [{name: t1, length: 1000, EA: 6.69e+6}]\n"
                        "run: {orbits: 1, dt_out: 10}\n");
  double nj, wi, wo;
  cr_assert_eq(tb_j2_libration(TB_EARTH_MU, TB_EARTH_RADIUS + 500e3, TB_EARTH_J2, TB_EARTH_RADIUS, &nj, &wi, &wo),
               TB_ANALYTIC_OK);
  cr_assert_eq(engine_value(c, "j2-libration.omega_in", 0), wi);
  cr_assert_eq(engine_value(c, "j2-libration.omega_out", 0), wo);
  tb_solution_result r;
  eval_for_case(c, "j2-libration", 0, &r);
  cr_assert_eq(out(&r, "n", 0), nj);
  const double R = TB_EARTH_RADIUS + 500e3, eps = TB_EARTH_J2 * (TB_EARTH_RADIUS / R) * (TB_EARTH_RADIUS / R);
  cr_assert_eq(out(&r, "eps", 0), eps);
  /* the J2 shift is really in them: (omega_in / n)^2 = (3 + 7.5 eps)/(1 + 1.5 eps) */
  assert_rel(wi / nj, sqrt((3 + 7.5 * eps) / (1 + 1.5 * eps)), 8 * DBL_EPSILON);
  assert_rel(wo / nj, sqrt((4 + 12 * eps) / (1 + 1.5 * eps)), 8 * DBL_EPSILON);
  tb_case_free(c);
}

/* An amplitude whose round trip through degrees is not exact (69 deg): the
 * case's own angle reaches the library. */
Test(vocabulary_solutions, libration_is_the_analytic_solution)
{
  for (int plane_deg = 0; plane_deg < 2; plane_deg++) {
    const double deg = plane_deg ? 75 : 69;
    char text[1024];
    snprintf(text, sizeof text,
             "id: l\n" EARTH "orbit: {altitude: 300.0e+3}\n"
             "bodies: [{name: a, mass: 1000}, {name: b, mass: 1000}]\n"
             "tether: [{name: t1, length: 1000, EA: 6.69e+6}]\n"
             "initial: {in_plane_deg: %g}\nrun: {orbits: 1, dt_out: 10}\n",
             deg);
    tb_case *c = parse_ok(text);
    const double n = tb_orbit_rate(TB_EARTH_MU, TB_EARTH_RADIUS + 300e3);
    double T, T0;
    cr_assert_eq(tb_libration_period(n, deg * M_PI / 180.0, TB_PLANE_IN, &T), TB_ANALYTIC_OK);
    cr_assert_eq(tb_libration_period(n, 0.0, TB_PLANE_IN, &T0), TB_ANALYTIC_OK);
    tb_solution_result r;
    eval_for_case(c, "libration", 0, &r);
    cr_assert_eq(r.count, 5);
    cr_assert_eq(out(&r, "n", 0), n);
    cr_assert_eq(out(&r, "omega", 0), tb_libration_omega_in(n));
    cr_assert_eq(out(&r, "period", 0), T, "%g deg: %.17g, the library %.17g", deg, out(&r, "period", 0), T);
    cr_assert_eq(out(&r, "ratio", 0), T / T0);
    cr_assert_eq(out(&r, "omega_at_amplitude", 0), 2.0 * M_PI / T);
    cr_assert_eq(engine_value(c, "libration.omega_at_amplitude", 0), 2.0 * M_PI / T);
    tb_case_free(c);
  }
  /* the amplitude in degrees, from the command line's keys, is the same value */
  const tb_solution *s = tb_solution_find("libration");
  double keys[TB_SOLUTION_MAX_KEYS] = {0};
  unsigned char given[TB_SOLUTION_MAX_KEYS] = {0};
  keys[key_of(s, "amplitude_deg")] = 60, given[key_of(s, "amplitude_deg")] = 1;
  tb_solution_result r;
  cr_assert_eq(tb_solution_evaluate(s, keys, given, &r), TB_VERIFY_OK, "%s", r.message);
  double T;
  cr_assert_eq(tb_libration_period(tb_orbit_rate(TB_EARTH_MU, TB_EARTH_RADIUS + 300e3), 60 * M_PI / 180.0,
                                   TB_PLANE_IN, &T), TB_ANALYTIC_OK);
  cr_assert_eq(out(&r, "period", 0), T);
  /* out of plane: 2 n */
  keys[key_of(s, "plane")] = 1, given[key_of(s, "plane")] = 1;
  cr_assert_eq(tb_solution_evaluate(s, keys, given, &r), TB_VERIFY_OK, "%s", r.message);
  cr_assert_eq(out(&r, "omega", 0), tb_libration_omega_out(tb_orbit_rate(TB_EARTH_MU, TB_EARTH_RADIUS + 300e3)));
}

Test(vocabulary_solutions, damped_dumbbell_is_the_analytic_solution)
{
  tb_case *c = parse_ok("id: dd\n" EARTH "orbit: {altitude: 300.0e+3, inclination_deg: 28.5}\n"
                        "bodies: [{name: lower, mass: 500}, {name: upper, mass: 700}]\n"
                        "tether: [{name: tether, length: 20.0e+3, EA: 669, damping: 1500}]\n"
                        "run: {orbits: 1, dt_out: 10}\n");
  const tb_dumbbell d = {TB_EARTH_MU, TB_EARTH_RADIUS + 300e3, 0.0, TB_EARTH_RADIUS, 500, 700, 669, 20e3};
  tb_dumbbell_damped_modes m;
  cr_assert_eq(tb_dumbbell_damped(&d, 1500, &m), TB_ANALYTIC_OK);
  tb_solution_result r;
  eval_for_case(c, "damped-dumbbell", 0, &r);
  cr_assert_eq(r.count, 4);
  cr_assert_eq(out(&r, "decay_longitudinal", 0), m.decay_longitudinal);
  cr_assert_eq(out(&r, "omega_longitudinal", 0), m.omega_longitudinal);
  cr_assert_eq(out(&r, "decay_libration", 0), m.decay_libration);
  cr_assert_eq(out(&r, "omega_libration", 0), m.omega_libration);
  cr_assert_eq(engine_value(c, "damped-dumbbell.decay_libration", 0), m.decay_libration);
  tb_case_free(c);
}

Test(vocabulary_solutions, coupling_eccentric_and_j3)
{
  tb_case *c = parse_ok("id: co\n" EARTH "orbit: {radius: 7.0e+6, inclination_deg: 28.5}\n"
                        "bodies: [{name: lower, mass: 1000}, {name: upper, mass: 1000}]\n"
                        "tether: [{name: tether, length: 1000, EA: 6.69e+6}]\n"
                        "initial: {out_of_plane_deg: 0.5}\nrun: {orbits: 1, dt_out: 10}\n");
  const double n = tb_orbit_rate(TB_EARTH_MU, 7.0e6), phi0 = 0.5 * M_PI / 180.0;
  for (double t = 0; t < 6000; t += 777.7) {
    cr_assert_eq(engine_value(c, "libration-coupling.theta", t), tb_libration_coupling_theta(n, phi0, t), "t = %g", t);
  }
  cr_assert_neq(engine_value(c, "libration-coupling.theta", 777.7), 0.0);
  tb_case_free(c);
  c = parse_ok("id: ec\n" EARTH "orbit: {altitude: 400.0e+3, eccentricity: 0.02}\n"
               "bodies: [{name: lower, mass: 1000}, {name: upper, mass: 1000}]\n"
               "tether: [{name: tether, length: 1000, EA: 6.69e+6}]\nrun: {orbits: 1, dt_out: 10}\n");
  tb_solution_result r;
  eval_for_case(c, "eccentric-pitch", 0, &r);
  cr_assert_eq(out(&r, "amplitude", 0), 0.02);
  cr_assert_eq(out(&r, "omega", 0), tb_orbit_rate(TB_EARTH_MU, (TB_EARTH_RADIUS + 400e3) / (1.0 - 0.02)));
  tb_case_free(c);
  c = parse_ok("id: j3\ngravity: {mu: 3.986004418e+14, Re: 6378137.0, J2: 1.08262668e-3, J3: -2.53265649e-6}\n"
               "orbit: {altitude: 600.0e+3}\n"
               "bodies: [{name: a, mass: 1000}, {name: b, mass: 20}, {name: c, mass: 500}]\n"
               "tether: [{name: s1, length: 2500, EA: 6.0e+4}, {name: s2, length: 2500, EA: 6.0e+4}]\n"
               "run: {orbits: 1, dt_out: 20}\n");
  eval_for_case(c, "j3-plane-offset", 0, &r);
  const double R = TB_EARTH_RADIUS + 600e3, q = TB_EARTH_RADIUS / R;
  cr_assert_eq(out(&r, "max", 0), fabs(3.0 * TB_EARTH_J3 * R * q * q * q));
  assert_rel(out(&r, "max", 0), 3 * 2.53265649e-6 * R * pow(TB_EARTH_RADIUS / R, 3), 4 * DBL_EPSILON);
  tb_case_free(c);
}

Test(vocabulary_solutions, modes_are_the_analytic_solution)
{
  tb_case *c = parse_ok("id: lm\n" EARTH "orbit: {altitude: 300.0e+3}\n"
                        "bodies: [{name: lower, mass: 80}, {name: upper, mass: .inf}]\n"
                        "tether: [{name: tether, length: 2000, EA: 1.0e+6, mass: 25, beads: 20}]\n"
                        "run: {t_end: 20, dt_out: 0.01}\n");
  double beta[3], omega[3];
  cr_assert_eq(tb_longitudinal_modes(80, INFINITY, 25, 1.0e6, 2000, 3, beta, omega), TB_ANALYTIC_OK);
  tb_solution_result r;
  eval_for_case(c, "longitudinal-modes", 0, &r); /* modes: its fallback, 3 */
  for (int k = 0; k < 3; k++) {
    cr_assert_eq(out(&r, "beta", k), beta[k]);
    cr_assert_eq(out(&r, "omega", k), omega[k]);
  }
  for (int k = 1; k <= 5; k++) {
    char x[64];
    double w[5];
    snprintf(x, sizeof x, "longitudinal-modes.omega[%d]", k);
    cr_assert_eq(tb_longitudinal_modes(80, INFINITY, 25, 1.0e6, 2000, k, NULL, w), TB_ANALYTIC_OK);
    cr_assert_eq(engine_value(c, x, 0), w[k - 1], "%s", x);
  }
  tb_case_free(c);
  c = parse_ok("id: lf\n" EARTH "orbit: {altitude: 500.0e+3}\nbodies: []\n"
               "tether: [{name: tether, length: 1000, EA: 1.0e+6, mass: 100, beads: 8}]\n"
               "run: {orbits: 1, dt_out: 20}\n");
  double wi[3], wo[3];
  cr_assert_eq(tb_lateral_modes_free(tb_orbit_rate(TB_EARTH_MU, TB_EARTH_RADIUS + 500e3), 3, wi, wo), TB_ANALYTIC_OK);
  eval_for_case(c, "lateral-modes", 0, &r);
  for (int k = 0; k < 3; k++) {
    cr_assert_eq(out(&r, "omega_in", k), wi[k]);
    cr_assert_eq(out(&r, "omega_out", k), wo[k]);
  }
  cr_assert_eq(engine_value(c, "lateral-modes.omega_out[2]", 0), wo[1]);
  tb_case_free(c);
}

/* Every solution but the chain's takes its keys from a case (the crawl laws
 * from its crawl: refused here, the minimal case has none); the chain's says so. */
Test(vocabulary_solutions, which_solutions_come_from_cases)
{
  static const char *const from_case[] = {"libration", "elastic-dumbbell", "damped-dumbbell", "damper-dumbbell", "j2-libration",
                                          "libration-coupling", "eccentric-pitch", "j3-plane-offset",
                                          "longitudinal-modes", "lateral-modes", "re-law", "mht-law", "mimcl-law"};
  tb_case *c = parse_ok(minimal);
  for (int i = 0; i < tb_solution_count(); i++) {
    const tb_solution *s = tb_solution_at(i);
    bool listed = false;
    for (int j = 0; j < 13; j++) listed |= !strcmp(s->name, from_case[j]);
    double keys[TB_SOLUTION_MAX_KEYS];
    char why[256] = "";
    const int st = tb_solution_keys_of_case(s, c, keys, why, sizeof why);
    if (!listed) {
      cr_expect_eq(st, TB_VERIFY_ECASE, "%s", s->name);
      cr_expect_str_eq(why, "is not evaluated from cases", "%s", s->name);
    } else if (st) {
      cr_expect_eq(st, TB_VERIFY_ECASE, "%s", s->name);
      cr_expect_gt(strlen(why), 0, "%s refuses with a reason", s->name);
    }
  }
  cr_assert_eq(tb_solution_count(), 14); /* the 11 orbit and tether solutions, the 3 crawl laws */
  tb_case_free(c);
}

/* tb_solution_keys_of_case: NAN for keys the case does not set; refusals. */
Test(vocabulary_solutions, keys_of_case)
{
  tb_case *c = parse_ok(minimal);
  const tb_solution *s = tb_solution_find("elastic-dumbbell");
  double keys[TB_SOLUTION_MAX_KEYS];
  char why[256] = "x";
  cr_assert_eq(tb_solution_keys_of_case(s, c, keys, why, sizeof why), TB_VERIFY_OK, "%s", why);
  cr_assert_eq(keys[key_of(s, "mu")], TB_EARTH_MU);
  cr_assert_eq(keys[key_of(s, "Re")], TB_EARTH_RADIUS);
  cr_assert_eq(keys[key_of(s, "radius")], TB_EARTH_RADIUS + 300e3);
  cr_assert(isnan(keys[key_of(s, "altitude")]), "the radius is given, not the altitude");
  cr_assert_eq(keys[key_of(s, "m1")], 1000.0);
  cr_assert_eq(keys[key_of(s, "m2")], 500.0);
  cr_assert_eq(keys[key_of(s, "EA")], 2.0e4);
  cr_assert_eq(keys[key_of(s, "length")], 1000.0);
  cr_assert_eq(keys[key_of(s, "J2")], 0.0);
  /* refusals: ECASE with the reason (the caller names the solution) */
  cr_assert_eq(tb_solution_keys_of_case(tb_solution_find("j3-plane-offset"), c, keys, why, sizeof why), TB_VERIFY_ECASE);
  cr_assert_str_eq(why, "needs an equatorial circular orbit with J3");
  cr_assert_eq(tb_solution_keys_of_case(tb_solution_find("longitudinal-modes"), c, keys, NULL, 0), TB_VERIFY_ECASE,
               "no message buffer is fine");
  /* bad arguments */
  cr_assert_eq(tb_solution_keys_of_case(NULL, c, keys, why, sizeof why), TB_VERIFY_EINVAL);
  cr_assert_str_eq(why, "bad arguments");
  cr_assert_eq(tb_solution_keys_of_case(s, NULL, keys, why, sizeof why), TB_VERIFY_EINVAL);
  cr_assert_eq(tb_solution_keys_of_case(s, c, NULL, why, sizeof why), TB_VERIFY_EINVAL);
  tb_solution fake = *s;
  cr_assert_eq(tb_solution_keys_of_case(&fake, c, keys, why, sizeof why), TB_VERIFY_EINVAL, "not the table's");
  tb_case *empty = tb_case_create();
  cr_assert_eq(tb_solution_keys_of_case(s, empty, keys, why, sizeof why), TB_VERIFY_EINVAL, "no case loaded");
  tb_case_free(empty);
  tb_case_free(c);
}

/* ---- tb_solution_evaluate: a message, never a number ---- */

typedef struct {
  const char *solution, *keys; /* "name=value name=value" */
  const char *message;         /* NULL: the analytic library's domain error */
} refusal;

static void expect_refused(const refusal *f)
{
  const tb_solution *s = tb_solution_find(f->solution);
  cr_assert_not_null(s, "%s", f->solution);
  double keys[TB_SOLUTION_MAX_KEYS];
  unsigned char given[TB_SOLUTION_MAX_KEYS] = {0};
  for (int k = 0; k < TB_SOLUTION_MAX_KEYS; k++) keys[k] = -12345; /* never read unless given */
  char buf[256];
  snprintf(buf, sizeof buf, "%s", f->keys);
  char *save = NULL;
  for (char *tok = strtok_r(buf, " ", &save); tok; tok = strtok_r(NULL, " ", &save)) {
    char *eq = strchr(tok, '=');
    cr_assert_not_null(eq);
    *eq = 0;
    const int k = key_of(s, tok);
    cr_assert_geq(k, 0, "%s has no key %s", f->solution, tok);
    keys[k] = !strcmp(eq + 1, "nan") ? NAN : !strcmp(eq + 1, "inf") ? INFINITY : strtod(eq + 1, NULL);
    given[k] = 1;
  }
  tb_solution_result r;
  memset(&r, 0x5a, sizeof r);
  const int st = tb_solution_evaluate(s, keys, given, &r);
  const char *want = f->message ? f->message : tb_analytic_strerror(TB_ANALYTIC_EDOMAIN);
  cr_expect_eq(st, TB_VERIFY_EINVAL, "%s %s must be refused", f->solution, f->keys);
  cr_expect_str_eq(r.message, want, "%s %s", f->solution, f->keys);
  cr_expect_eq(r.count, 0, "%s %s: no value comes with a refusal", f->solution, f->keys);
}

Test(vocabulary_evaluate, refusals)
{
  static const refusal refused[] = {
    {"libration", "altitude=400e3 radius=7e6", "give altitude or radius, not both"},
    {"libration", "mu=nan", "mu: not a number"},
    {"elastic-dumbbell", "EA=nan", "EA: not a number"},
    {"libration", "amplitude_deg=10 amplitude=0.1", "give amplitude_deg or amplitude, not both"},
    {"libration", "amplitude_deg=95", NULL},
    {"libration", "amplitude=-0.1", NULL},
    {"libration", "plane=2", "plane: the index of one of its choices, 0 to 1"},
    {"libration", "plane=0.5", "plane: the index of one of its choices, 0 to 1"},
    {"chain-modes", "ends=-1", "ends: the index of one of its choices, 0 to 1"},
    /* an orbit about a planet, above it */
    {"libration", "mu=-1", "mu and Re must be positive and finite"},
    {"libration", "mu=inf", "mu and Re must be positive and finite"},
    {"elastic-dumbbell", "Re=0", "mu and Re must be positive and finite"},
    {"libration", "radius=1", "the orbit radius must be finite and above Re"},
    {"eccentric-pitch", "radius=inf", "the orbit radius must be finite and above Re"},
    {"j3-plane-offset", "altitude=inf", "the orbit radius must be finite and above Re"},
    {"j3-plane-offset", "mu=-1", "mu and Re must be positive and finite"},
    {"elastic-dumbbell", "altitude=-1000", "the orbit radius must be finite and above Re"},
    /* each solution's own domain */
    {"j2-libration", "J2=1e10", "J2: eps = J2 (Re/R)^2 = 9.12e+09 is beyond the solution's first order (|eps| <= 0.02; Earth: 1e-3)"},
    {"j2-libration", "J2=inf", "J2: eps = J2 (Re/R)^2 = inf is beyond the solution's first order (|eps| <= 0.02; Earth: 1e-3)"},
    {"elastic-dumbbell", "m1=0", NULL},
    {"elastic-dumbbell", "EA=1e-9", NULL},
    {"elastic-dumbbell", "length=1e9", NULL},
    {"elastic-dumbbell", "radius=1e300", "omega_longitudinal: no value for these keys (NaN)"},
    {"damped-dumbbell", "damping=-5", NULL},
    {"libration-coupling", "phi0=0.3", "phi0: the second-order solution needs a small angle (|phi0| <= 0.2 rad)"},
    {"libration-coupling", "t=inf", "mu, the radius, phi0 and t must be finite"},
    {"eccentric-pitch", "e=0.5", "e: the first-order forced solution needs 0 <= e <= 0.05"},
    {"j3-plane-offset", "J3=1", "needs R > Re and |J3| <= 0.1"},
    {"longitudinal-modes", "modes=0", "modes must be an integer from 1 to 64"},
    {"longitudinal-modes", "modes=65", "modes must be an integer from 1 to 64"},
    {"longitudinal-modes", "modes=2.5", "modes must be an integer from 1 to 64"},
    {"longitudinal-modes", "EA=-1", NULL},
    {"longitudinal-modes", "M2=-1", NULL},
    {"lateral-modes", "M1=1", "with M1 and M2, give the uniform tension (tension=N)"},
    {"lateral-modes", "M1=1 tension=-1", NULL},
    {"lateral-modes", "modes=100", "modes must be an integer from 1 to 64"},
    {"chain-modes", "beads=0", "beads must be an integer from 1 to 64"},
    {"chain-modes", "k=-1", NULL},
  };
  for (size_t i = 0; i < sizeof refused / sizeof refused[0]; i++) expect_refused(&refused[i]);
  /* NULL and foreign arguments */
  const tb_solution *s = tb_solution_find("libration");
  double keys[TB_SOLUTION_MAX_KEYS] = {0};
  unsigned char given[TB_SOLUTION_MAX_KEYS] = {0};
  tb_solution_result r;
  cr_assert_eq(tb_solution_evaluate(s, keys, given, NULL), TB_VERIFY_EINVAL);
  cr_assert_eq(tb_solution_evaluate(NULL, keys, given, &r), TB_VERIFY_EINVAL);
  cr_assert_str_eq(r.message, "not a solution of the vocabulary, or NULL keys");
  cr_assert_eq(tb_solution_evaluate(s, NULL, given, &r), TB_VERIFY_EINVAL);
  cr_assert_str_eq(r.message, "not a solution of the vocabulary, or NULL keys");
  cr_assert_eq(tb_solution_evaluate(s, keys, NULL, &r), TB_VERIFY_EINVAL);
  tb_solution fake = *s;
  cr_assert_eq(tb_solution_evaluate(&fake, keys, given, &r), TB_VERIFY_EINVAL);
  cr_assert_eq(r.count, 0);
}

/* With no key given every solution evaluates at its fallbacks: finite values. */
Test(vocabulary_evaluate, fallbacks)
{
  for (int i = 0; i < tb_solution_count(); i++) {
    const tb_solution *s = tb_solution_at(i);
    double keys[TB_SOLUTION_MAX_KEYS] = {0};
    unsigned char given[TB_SOLUTION_MAX_KEYS] = {0};
    tb_solution_result r;
    cr_assert_eq(tb_solution_evaluate(s, keys, given, &r), TB_VERIFY_OK, "%s: %s", s->name, r.message);
    /* every output, in table order (the lateral modes: the free tether's two, or the string's one) */
    if (strcmp(s->name, "lateral-modes")) cr_assert_eq(r.count, s->noutputs, "%s: every output", s->name);
    else cr_assert_eq(r.count, 2, "lateral-modes: the free tether's omega_in and omega_out");
    for (int o = 0, t = 0; o < r.count; o++, t++) {
      while (t < s->noutputs && strcmp(r.outputs[o].name, s->outputs[t].name)) t++;
      cr_assert_lt(t, s->noutputs, "%s: %s is an output of the table, in its order", s->name, r.outputs[o].name);
      cr_assert_str_eq(r.outputs[o].unit, s->outputs[t].unit);
      /* a list has as many entries as its modes (or beads) key's fallback */
      const int lk = key_of(s, "modes") >= 0 ? key_of(s, "modes") : key_of(s, "beads");
      cr_assert_eq(r.outputs[o].n, s->outputs[t].count ? s->outputs[t].count : (int)s->keys[lk].fallback, "%s.%s",
                   s->name, s->outputs[t].name);
      for (int j = 0; j < r.outputs[o].n; j++)
        cr_assert(isfinite(r.outputs[o].v[j]) || (isinf(r.outputs[o].v[j]) && r.outputs[o].v[j] > 0), "%s.%s[%d] = %g",
                  s->name, r.outputs[o].name, j, r.outputs[o].v[j]);
    }
  }
}

/* ---- the table ---- */

Test(vocabulary_table, find_at_count)
{
  const int n = tb_solution_count();
  cr_assert_eq(n, 14);
  for (int i = 0; i < n; i++) {
    const tb_solution *s = tb_solution_at(i);
    cr_assert_not_null(s);
    cr_assert_eq(tb_solution_find(s->name), s, "%s", s->name);
    for (int j = 0; j < i; j++) cr_assert_str_neq(tb_solution_at(j)->name, s->name, "names are unique");
    cr_assert_gt(strlen(s->summary), 0);
    cr_assert(s->nkeys >= 1 && s->nkeys <= TB_SOLUTION_MAX_KEYS, "%s: %d keys", s->name, s->nkeys);
    cr_assert(s->noutputs >= 1 && s->noutputs <= TB_SOLUTION_MAX_OUTPUTS, "%s: %d outputs", s->name, s->noutputs);
    for (int k = 0; k < s->nkeys; k++) {
      cr_assert_not_null(s->keys[k].name);
      cr_assert_gt(strlen(s->keys[k].help), 0, "%s.%s: help", s->name, s->keys[k].name);
      for (int j = 0; j < k; j++) cr_assert_str_neq(s->keys[j].name, s->keys[k].name, "%s: keys unique", s->name);
    }
    for (int o = 0; o < s->noutputs; o++) {
      cr_assert(s->outputs[o].count == 0 || s->outputs[o].count == 1);
      cr_assert(s->outputs[o].kind >= TB_OUTPUT_FREQUENCY && s->outputs[o].kind <= TB_OUTPUT_OTHER);
      if (s->outputs[o].count == 0)
        cr_assert(key_of(s, "modes") >= 0 || key_of(s, "beads") >= 0, "%s.%s: a list needs modes or beads", s->name,
                  s->outputs[o].name);
    }
  }
  cr_assert_null(tb_solution_at(-1));
  cr_assert_null(tb_solution_at(n));
  cr_assert_null(tb_solution_find(NULL));
  cr_assert_null(tb_solution_find(""));
  cr_assert_null(tb_solution_find("libration "));
  cr_assert_null(tb_solution_find("Libration"));
  cr_assert_not_null(tb_solution_find("chain-modes"));
}

/* Every solution's documentation page (s->doc) is in the repository. */
Test(vocabulary_table, doc_pages_exist)
{
  for (int i = 0; i < tb_solution_count(); i++) {
    const tb_solution *s = tb_solution_at(i);
    cr_assert_not_null(s->doc, "%s: a page", s->name);
    cr_assert(!strncmp(s->doc, "docs/analytic/", 14), "%s: %s is under docs/analytic/", s->name, s->doc);
    char path[512];
    snprintf(path, sizeof path, "%s/%s", TB_SOURCE_DIR, s->doc);
    cr_expect_eq(access(path, R_OK), 0, "%s: %s is missing", s->name, path);
  }
}

/* ---- checks on generated records (tb_verification_run) ---- */

/* A uniform record of case `id` with t and line.theta = A cos(omega t + 0.3),
 * rows samples dt apart, parsed as "rec.csv". */
static tb_table *make_record(const char *id, double omega, double amplitude, int rows, double dt)
{
  size_t cap = (size_t)rows * 64 + 256, n = 0;
  char *text = malloc(cap);
  cr_assert_not_null(text);
  n += (size_t)snprintf(text + n, cap - n, "# tetherbench-csv: 1\n# case: %s\nt,line.theta\n", id);
  for (int i = 0; i < rows; i++)
    n += (size_t)snprintf(text + n, cap - n, "%.17g,%.17g\n", i * dt, amplitude * cos(omega * i * dt + 0.3));
  cr_assert_lt(n, cap);
  tb_table *t = tb_table_create();
  cr_assert_eq(tb_table_parse(t, "rec.csv", text, n), 0, "%s", tb_table_error(t));
  free(text);
  return t;
}

/* Eleven libration periods, about 63 samples each: the check's run length and sampling. */
static const char check_yaml[] =
  "id: d\n"
  EARTH
  "orbit: {altitude: 350.0e+3}\n"
  "bodies: [{name: lower, mass: 2.0e+4}, {name: upper, mass: 300}]\n"
  "tether: [{name: tether, length: 5000, EA: 4.0e+4}]\n"
  "run: {t_end: 35000, dt_out: 50}\n"
  "checks:\n"
  "  - {name: lib, measure: frequency, column: line.theta, expected: elastic-dumbbell.omega_libration,\n"
  "     tolerance: 1.0e-6, reason: test}\n";

Test(vocabulary_verification, frequency_pass_and_fail)
{
  tb_case *c = parse_ok(check_yaml);
  const double w = expected_value(c, "elastic-dumbbell.omega_libration", 0);
  const int rows = 701;
  const double dt = 50;
  tb_verification *v = tb_verification_create();
  cr_assert_not_null(v);
  for (int pass = 0; pass < 2; pass++) {
    /* pass 0: the predicted line; pass 1: 1e-4 off, 100 times the tolerance */
    const double omega = pass == 0 ? w : w * (1 + 1e-4);
    tb_table *t = make_record("d", omega, 1e-3, rows, dt);
    cr_assert_eq(tb_verification_run(v, c, t), TB_VERIFY_OK, "%s", tb_verification_error(v));
    cr_assert_eq(tb_verification_count(v), 1);
    const tb_check_result *r = tb_verification_result(v, 0);
    cr_assert_str_eq(r->name, "lib");
    cr_assert_eq(r->measure, TB_MEASURE_FREQUENCY);
    cr_assert_eq(r->expected, w);
    cr_assert_eq(r->tolerance, 1e-6);
    cr_assert_str_eq(r->reason, "test");
    /* a clean synthetic line: the comparator recovers it to 1e-9
     * (docs/comparator.md: ~1e-10 for ten periods without noise) */
    assert_rel(r->measured, omega, 1e-9);
    if (pass == 0) {
      cr_assert(r->rel_error <= 1e-9, "rel_error %g", r->rel_error);
      cr_assert(r->passed);
      cr_assert(tb_verification_passed(v));
      cr_assert_str_eq(r->hint, "");
    } else {
      /* 1e-4 measured to 1e-9: 1e-5 of itself, bound 2e-5 */
      assert_rel(r->rel_error, 1e-4, 2e-5);
      cr_assert(!r->passed, "a line 1e-4 off must fail a 1e-6 check");
      cr_assert(!tb_verification_passed(v));
      cr_assert_gt(strlen(r->hint), 0, "a failure says what usually causes it");
    }
    tb_table_free(t);
  }
  tb_verification_free(v);
  tb_case_free(c);
}

Test(vocabulary_verification, missing_column)
{
  tb_case *c = parse_ok("id: d\n"
                        EARTH
                        "orbit: {altitude: 350.0e+3}\n"
                        "bodies: [{name: lower, mass: 2.0e+4}, {name: upper, mass: 300}]\n"
                        "tether: [{name: tether, length: 5000, EA: 4.0e+4}]\n"
                        "run: {t_end: 990, dt_out: 10}\n"
                        "checks:\n"
                        "  - {name: phi, measure: frequency, column: line.phi, expected: elastic-dumbbell.omega_out,\n"
                        "     tolerance: 1.0e-6, reason: test}\n");
  tb_table *t = make_record("d", 1e-3, 1.0, 100, 10.0);
  tb_verification *v = tb_verification_create();
  cr_assert_eq(tb_verification_run(v, c, t), TB_VERIFY_ERECORD);
  cr_assert_str_eq(tb_verification_error(v), "rec.csv:3: line.phi: column missing from the header (needed by check 'phi')");
  cr_assert(!tb_verification_passed(v));
  tb_verification_free(v);
  tb_table_free(t);
  tb_case_free(c);
}

/* ---- the crawl laws: the vocabulary passes its keys to the analytic library ---- */

/* Evaluates solution `name` with its defaults and key = value (NULL: none). */
static int eval_law(const char *name, const char *key, double value, tb_solution_result *r)
{
  const tb_solution *s = tb_solution_find(name);
  cr_assert_not_null(s, "%s", name);
  double keys[TB_SOLUTION_MAX_KEYS];
  unsigned char given[TB_SOLUTION_MAX_KEYS] = {0};
  for (int k = 0; k < s->nkeys; k++) keys[k] = s->keys[k].fallback;
  if (key) {
    const int k = key_of(s, key);
    cr_assert_geq(k, 0, "%s has key %s", name, key);
    keys[k] = value, given[k] = 1;
  }
  return tb_solution_evaluate(s, keys, given, r);
}

Test(vocabulary_crawl, laws_are_the_library_values)
{
  static const struct {
    const char *name;
    tb_crawl_law law; /* the vocabulary's defaults, t = 2000 s */
  } laws[] = {
    {"re-law", {TB_CRAWL_RE, 10, 400, 4, 1000, NAN, 1e-3}},
    {"mht-law", {TB_CRAWL_MHT, 10, 400, 4, NAN, 0.2, 1e-3}},
    {"mimcl-law", {TB_CRAWL_MIMCL, 4000, 400, 4, NAN, 0.2, 1e-3}},
  };
  for (size_t i = 0; i < 3; i++) {
    tb_solution_result r;
    cr_assert_eq(eval_law(laws[i].name, "t", 2000, &r), TB_VERIFY_OK, "%s: %s", laws[i].name, r.message);
    tb_crawl_summary s;
    double dl, v, a;
    cr_assert_eq(tb_crawl_summarize(&laws[i].law, &s), TB_ANALYTIC_OK);
    cr_assert_eq(tb_crawl_eval(&laws[i].law, 2000, &dl, &v, &a), TB_ANALYTIC_OK);
    /* the same calls with the same arguments: the same bits */
    cr_assert(out(&r, "duration", 0) == s.duration && out(&r, "peak_speed", 0) == s.peak_speed &&
                  out(&r, "peak_acceleration", 0) == s.peak_acceleration &&
                  out(&r, "peak_deceleration", 0) == s.peak_deceleration &&
                  out(&r, "start_acceleration", 0) == s.start_acceleration,
              "%s: the summary", laws[i].name);
    cr_assert(out(&r, "dl", 0) == dl && out(&r, "dl_rate", 0) == v && out(&r, "dl_accel", 0) == a, "%s: at t",
              laws[i].name);
  }
}

Test(vocabulary_crawl, out_of_domain_names_the_ranges)
{
  tb_solution_result r;
  cr_assert_eq(eval_law("re-law", "tau", 0, &r), TB_VERIFY_EINVAL);
  cr_assert_str_eq(r.message, "argument outside the analytic solution's domain of validity (distance > 0, alpha_inv > 0, "
                              "gamma > 0, delay >= 0, 0 < tau < 1)");
  cr_assert_eq(eval_law("mht-law", "chi", 1.5, &r), TB_VERIFY_EINVAL);
  cr_assert_str_eq(r.message, "argument outside the analytic solution's domain of validity (distance > 0, alpha_inv > 0, "
                              "gamma >= 0.5, 0 < chi <= 1, 0 <= tau < 1)");
  cr_assert_eq(eval_law("mimcl-law", "distance", -1, &r), TB_VERIFY_EINVAL);
  /* a law is not evaluated from a case (nothing in a case says how it crawls) */
  cr_assert_null(tb_solution_find("re-law")->keys[0].choices);
}

/* The crawl laws from a case's crawl: its parameters, and t from the crawl's
 * start (the record's time less crawl.start). */
Test(vocabulary_solutions, crawl_law_from_case)
{
  static const char text[] = "id: t\n" EARTH "orbit: {altitude: 400.0e+3}\n"
                             "bodies:\n  - {name: a, mass: 1000}\n  - {name: e, mass: 500}\n  - {name: b, mass: 800}\n"
                             "tether:\n  - {name: s2, length: 1000, EA: 2.0e+4}\n  - {name: s3, length: 9000, EA: 2.0e+4}\n"
                             "run: {t_end: 100, dt_out: 10}\n"
                             "crawl: {law: re, distance: 10, alpha_inv: 100, gamma: 4, delay: 500, tau: 1.0e-3, "
                             "start: 1000, lengthens: s2, shortens: s3}\n";
  tb_case *c = parse_ok(text);
  const tb_crawl_law law = {TB_CRAWL_RE, 10, 100, 4, 500, NAN, 1e-3};
  double dl, rate;
  for (int i = 0; i < 3; i++) {
    const double t = 1000.0 + 400.0 * i; /* the law's 0, 400 and 800 s */
    cr_assert_eq(tb_crawl_eval(&law, t - 1000.0, &dl, &rate, NULL), 0);
    /* the same closed form, the same arguments: equal */
    cr_assert_eq(expected_value(c, "re-law.dl", t), dl, "t = %g", t);
    cr_assert_eq(expected_value(c, "re-law.dl_rate", t), rate, "t = %g", t);
  }
  /* the duration: t_c = 1329.3 s for 1/alpha = 100 s, Dt = 500 s (DESIGN.md section 6) */
  cr_assert(fabs(expected_value(c, "re-law.duration", 0) - 1329.3424) < 1e-4);
  /* another law than the case's is refused with a reason */
  const tb_solution *m = tb_solution_find("mht-law");
  double keys[TB_SOLUTION_MAX_KEYS];
  char why[256] = "";
  cr_assert_eq(tb_solution_keys_of_case(m, c, keys, why, sizeof why), TB_VERIFY_ECASE);
  cr_assert_str_eq(why, "needs a case with crawl: {law: mht, ...}");
  tb_case_free(c);
}
