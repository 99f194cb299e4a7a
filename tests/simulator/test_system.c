/*
 * test_system.c - the system builder: its errors (messages, the body or
 * segment they are about, NULL arguments, status names), names and ids, the
 * relative equilibrium (stretched lengths and orbit rate) against the exact
 * balance of forces and against the analytic library's first-order
 * solution, and the initial state (bodies outside the planet, the first
 * output row).
 */
#include "sim_test.h"

#include "tb_analytic.h"

/* ---- API errors ---- */

Test(system_api, status_names)
{
  const struct {
    int status;
    const char *text;
  } names[] = {
    {TB_SIM_OK, "success"},
    {TB_SIM_EINVAL, "invalid argument"},
    {TB_SIM_ENOMEM, "out of memory"},
    {TB_SIM_EINTEGRATE, "the integration failed"},
    {TB_SIM_EIO, "the output file could not be written"},
    {TB_SIM_EEQUILIBRIUM, "no relative equilibrium to start from"},
    {TB_SIM_ESTOPPED, "stopped by the progress callback"},
  };
  for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
    cr_assert_str_eq(tb_sim_strerror(names[i].status), names[i].text, "status %d", names[i].status);
  /* the range is -301 .. -306 */
  cr_assert_eq(TB_SIM_EINVAL, -301);
  cr_assert_eq(TB_SIM_ESTOPPED, -306);
  const int others[] = {1, -1, -5, -300, -307, -399, -201, INT_MIN};
  for (size_t i = 0; i < sizeof others / sizeof others[0]; i++)
    cr_assert_str_eq(tb_sim_strerror(others[i]), "not a status of the tetherbench simulator", "status %d", others[i]);
}

Test(system_api, null_arguments)
{
  double y[12], w[4], off[3], vel[3], bytes;
  long rows;
  const tb_gravity g = {T_MU, T_RE, 0, 0, 0, {0, 0, 0}};
  const tb_orbit o = {T_R300, 0, 0};
  const tb_attitude a = {0};
  const tb_run_options opt = {TB_INTEGRATOR_BDF, 1e-8, 10.0, 1.0, 0};
  /* a NULL system: TB_SIM_EINVAL (NAN, -1) everywhere, and a static message */
  cr_assert_str_eq(tb_system_error(NULL), "no system (NULL tb_system)");
  cr_assert_eq(tb_system_error_body(NULL), -1);
  cr_assert_eq(tb_system_error_segment(NULL), -1);
  cr_assert_eq(tb_system_set_id(NULL, "x"), TB_SIM_EINVAL);
  cr_assert_eq(tb_system_set_gravity(NULL, &g), TB_SIM_EINVAL);
  cr_assert_eq(tb_system_set_orbit(NULL, &o), TB_SIM_EINVAL);
  cr_assert_eq(tb_system_set_attitude(NULL, &a), TB_SIM_EINVAL);
  cr_assert_eq(tb_system_add_body(NULL, "a", 1.0), TB_SIM_EINVAL);
  cr_assert_eq(tb_system_add_segment(NULL, "s", 0, 1.0, 1.0, 0.0), TB_SIM_EINVAL);
  cr_assert_eq(tb_system_set_ring(NULL, TB_RING_IN_PLANE, 1, w), TB_SIM_EINVAL);
  cr_assert_eq(tb_system_body_count(NULL), TB_SIM_EINVAL);
  cr_assert_eq(tb_system_segment_count(NULL), TB_SIM_EINVAL);
  cr_assert_eq(tb_system_prepare(NULL), TB_SIM_EINVAL);
  cr_assert(isnan(tb_system_orbit_rate(NULL)));
  cr_assert(isnan(tb_system_equilibrium_length(NULL, 0)));
  cr_assert_eq(tb_system_initial_body_state(NULL, 0, off, vel), TB_SIM_EINVAL);
  cr_assert_eq(tb_system_output_size(NULL, &opt, &rows, &bytes), TB_SIM_EINVAL);
  cr_assert_eq(tb_system_run(NULL, &opt, "x.csv", NULL, NULL, NULL), TB_SIM_EINVAL);
  cr_assert_eq(tb_system_linear_modes(NULL, 4, w), TB_SIM_EINVAL);
  cr_assert_eq(tb_system_state_size(NULL), TB_SIM_EINVAL);
  cr_assert_eq(tb_system_initial_state(NULL, y), TB_SIM_EINVAL);
  cr_assert_eq(tb_system_set_initial_state(NULL, y), TB_SIM_EINVAL);
  cr_assert_eq(tb_system_rhs(NULL, 0.0, y, y), TB_SIM_EINVAL);
  cr_assert_eq(tb_system_jacobian_dense(NULL, 0.0, y, y), TB_SIM_EINVAL);
  tb_system_free(NULL); /* accepted */
  cr_assert_eq(tb_integrator_parse(NULL), -1);

  /* NULL pointer arguments of a real system: TB_SIM_EINVAL with a message */
  tb_system *sys = tb_system_create();
  cr_assert_not_null(sys);
  assert_error(sys, tb_system_set_id(sys, NULL), TB_SIM_EINVAL, "id: missing (NULL)");
  assert_error(sys, tb_system_set_gravity(sys, NULL), TB_SIM_EINVAL, "gravity: missing (NULL)");
  assert_error(sys, tb_system_set_orbit(sys, NULL), TB_SIM_EINVAL, "orbit: missing (NULL)");
  assert_error(sys, tb_system_set_attitude(sys, NULL), TB_SIM_EINVAL, "initial: missing (NULL attitude)");
  assert_error(sys, tb_system_set_ring(sys, TB_RING_IN_PLANE, 2, NULL), TB_SIM_EINVAL, "ring: coefficients missing (NULL)");
  assert_sim(sys, tb_system_set_ring(sys, TB_RING_IN_PLANE, 0, NULL), TB_SIM_OK); /* no terms: no array needed */
  cr_assert_eq(tb_system_add_body(sys, "a", 100.0), 0);
  cr_assert_eq(tb_system_add_body(sys, "b", 100.0), 1);
  cr_assert_eq(tb_system_add_segment(sys, "s", 0, 100.0, 1e5, 0.0), 0);
  assert_error(sys, tb_system_run(sys, NULL, "x.csv", NULL, NULL, NULL), TB_SIM_EINVAL, "run options missing (NULL)");
  assert_error(sys, tb_system_run(sys, &opt, NULL, NULL, NULL, NULL), TB_SIM_EINVAL, "csv_path missing (NULL)");
  assert_error(sys, tb_system_output_size(sys, NULL, &rows, &bytes), TB_SIM_EINVAL, "run options missing (NULL)");
  assert_error(sys, tb_system_initial_body_state(sys, 0, NULL, vel), TB_SIM_EINVAL,
               "initial body state: offset or velocity is NULL");
  assert_error(sys, tb_system_initial_body_state(sys, 0, off, NULL), TB_SIM_EINVAL,
               "initial body state: offset or velocity is NULL");
  assert_error(sys, tb_system_initial_state(sys, NULL), TB_SIM_EINVAL, "initial state: y is NULL");
  assert_error(sys, tb_system_set_initial_state(sys, NULL), TB_SIM_EINVAL, "initial state: y is NULL");
  assert_error(sys, tb_system_rhs(sys, 0.0, NULL, y), TB_SIM_EINVAL, "rhs: y or ydot is NULL");
  assert_error(sys, tb_system_rhs(sys, 0.0, y, NULL), TB_SIM_EINVAL, "rhs: y or ydot is NULL");
  assert_error(sys, tb_system_jacobian_dense(sys, 0.0, NULL, y), TB_SIM_EINVAL, "jacobian: y or J is NULL");
  /* rows and bytes may each be NULL */
  assert_sim(sys, tb_system_output_size(sys, &opt, NULL, NULL), TB_SIM_OK);
  tb_system_free(sys);
}

Test(system_api, message_cleared_by_success)
{
  tb_system *sys = tb_system_create();
  cr_assert_str_eq(tb_system_error(sys), "", "a new system has no message");
  cr_assert_eq(tb_system_error_body(sys), -1);
  cr_assert_eq(tb_system_error_segment(sys), -1);
  assert_error_at(sys, tb_system_add_body(sys, "x", -1.0), TB_SIM_EINVAL, "x: mass must be positive", 0, -1);
  cr_assert_eq(tb_system_add_body(sys, "x", 1.0), 0);
  cr_assert_str_eq(tb_system_error(sys), "", "success clears the message");
  cr_assert_eq(tb_system_error_body(sys), -1, "and the body");
  cr_assert_eq(tb_system_error_segment(sys), -1);
  /* messages are per handle */
  tb_system *other = tb_system_create();
  assert_error(other, tb_system_prepare(other), TB_SIM_EINVAL, "the system needs at least two bodies");
  cr_assert_str_eq(tb_system_error(sys), "", "another system's failure is not this one's");
  tb_system_free(other);
  tb_system_free(sys);
}

Test(system_api, duplicate_names)
{
  tb_system *sys = tb_system_create();
  cr_assert_eq(tb_system_add_body(sys, "a", 10.0), 0);
  /* the index is the one the rejected body would have had */
  assert_error_at(sys, tb_system_add_body(sys, "a", 20.0), TB_SIM_EINVAL, "a: duplicate body name (body 0 has it)", 1,
                  -1);
  cr_assert_eq(tb_system_body_count(sys), 1, "a rejected body must not be added");
  cr_assert_eq(tb_system_add_body(sys, "b", 20.0), 1);
  cr_assert_eq(tb_system_add_body(sys, "c", 20.0), 2);
  cr_assert_eq(tb_system_add_segment(sys, "s", 0, 100.0, 1e4, 0.0), 0);
  assert_error_at(sys, tb_system_add_segment(sys, "s", 1, 100.0, 1e4, 0.0), TB_SIM_EINVAL,
                  "s: duplicate segment name (segment 0 has it)", -1, 1);
  cr_assert_eq(tb_system_segment_count(sys), 1);
  /* a segment may share a body's name: their columns differ (a.x, a.tension) */
  cr_assert_eq(tb_system_add_segment(sys, "a", 1, 100.0, 1e4, 0.0), 1);
  tb_system_free(sys);
}

Test(system_api, bad_masses)
{
  tb_system *sys = tb_system_create();
  assert_error_at(sys, tb_system_add_body(sys, "zero", 0.0), TB_SIM_EINVAL, "zero: mass must be positive", 0, -1);
  assert_error_at(sys, tb_system_add_body(sys, "neg", -5.0), TB_SIM_EINVAL, "neg: mass must be positive", 0, -1);
  assert_error_at(sys, tb_system_add_body(sys, "nan", NAN), TB_SIM_EINVAL, "nan: mass must be positive", 0, -1);
  assert_error_at(sys, tb_system_add_body(sys, "-inf", -INFINITY), TB_SIM_EINVAL, "-inf: mass must be positive", 0, -1);
  cr_assert_eq(tb_system_body_count(sys), 0);
  cr_assert_eq(tb_system_add_body(sys, "inf", INFINITY), 0, "an infinite mass is allowed");
  assert_error_at(sys, tb_system_add_body(sys, "neg", -5.0), TB_SIM_EINVAL, "neg: mass must be positive", 1, -1);
  tb_system_free(sys);
}

Test(system_api, bad_names)
{
  tb_system *sys = tb_system_create();
  const char *msg = "body 0: name must be letters, digits, '_', '-' or '.', not starting with '.'";
  /* empty, spaces, a comma (would break the CSV header), a newline (would
   * inject a line), a slash, a leading dot, non-ASCII, NULL */
  const char *bad[] = {"", "two words", "a,b", "a\nb", "a/b", ".hidden", ".", "..", "\xc3\xa9", "tab\t", NULL};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
    assert_error_at(sys, tb_system_add_body(sys, bad[i], 1.0), TB_SIM_EINVAL, msg, 0, -1);
  /* the output's own column prefixes: a body "cm" wrote cm.vx twice */
  assert_error_at(sys, tb_system_add_body(sys, "t", 1.0), TB_SIM_EINVAL,
                  "body 0: name 't' is reserved (the output's columns t, cm.*, line.*)", 0, -1);
  assert_error_at(sys, tb_system_add_body(sys, "cm", 1.0), TB_SIM_EINVAL,
                  "body 0: name 'cm' is reserved (the output's columns t, cm.*, line.*)", 0, -1);
  assert_error_at(sys, tb_system_add_body(sys, "line", 1.0), TB_SIM_EINVAL,
                  "body 0: name 'line' is reserved (the output's columns t, cm.*, line.*)", 0, -1);
  cr_assert_eq(tb_system_body_count(sys), 0);
  /* case matters, and only the whole name is reserved */
  const char *good[] = {"Ok_1-2.x", "T", "CM", "cm2", "lines", "tether.b1", "a.", "0"};
  for (size_t i = 0; i < sizeof good / sizeof good[0]; i++)
    cr_assert_eq(tb_system_add_body(sys, good[i], 1.0), (int)i, "%s: %s", good[i], tb_system_error(sys));
  const char *smsg = "segment 0: name must be letters, digits, '_', '-' or '.', not starting with '.'";
  assert_error_at(sys, tb_system_add_segment(sys, "t t", 0, 1.0, 1.0, 0.0), TB_SIM_EINVAL, smsg, -1, 0);
  assert_error_at(sys, tb_system_add_segment(sys, ".s", 0, 1.0, 1.0, 0.0), TB_SIM_EINVAL, smsg, -1, 0);
  assert_error_at(sys, tb_system_add_segment(sys, NULL, 0, 1.0, 1.0, 0.0), TB_SIM_EINVAL, smsg, -1, 0);
  assert_error_at(sys, tb_system_add_segment(sys, "line", 0, 1.0, 1.0, 0.0), TB_SIM_EINVAL,
                  "segment 0: name 'line' is reserved (the output's columns t, cm.*, line.*)", -1, 0);
  assert_error_at(sys, tb_system_add_segment(sys, "cm", 0, 1.0, 1.0, 0.0), TB_SIM_EINVAL,
                  "segment 0: name 'cm' is reserved (the output's columns t, cm.*, line.*)", -1, 0);
  assert_error_at(sys, tb_system_add_segment(sys, "t", 0, 1.0, 1.0, 0.0), TB_SIM_EINVAL,
                  "segment 0: name 't' is reserved (the output's columns t, cm.*, line.*)", -1, 0);
  cr_assert_eq(tb_system_add_segment(sys, "s.1", 0, 1.0, 1.0, 0.0), 0);
  assert_error_at(sys, tb_system_add_segment(sys, "cm", 1, 1.0, 1.0, 0.0), TB_SIM_EINVAL,
                  "segment 1: name 'cm' is reserved (the output's columns t, cm.*, line.*)", -1, 1);
  tb_system_free(sys);
}

Test(system_api, ids)
{
  tb_system *sys = tb_system_create();
  const char *msg = "id: must be letters, digits, '_', '-' or '.', not starting with '.'";
  /* "../x" wrote outside the directory of a runner that names files by id;
   * a newline injected a metadata line */
  const char *bad[] = {"../x", "a/b", "a\nb", "a\n# mu: 1", ".x", "..", "", "a b", "x;y", "a:b"};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
    assert_error_at(sys, tb_system_set_id(sys, bad[i]), TB_SIM_EINVAL, msg, -1, -1);
  char id[200];
  memset(id, 'x', sizeof id - 1);
  id[sizeof id - 1] = 0;
  assert_error(sys, tb_system_set_id(sys, id), TB_SIM_EINVAL, "id: longer than 127 characters");
  id[128] = 0;
  assert_error(sys, tb_system_set_id(sys, id), TB_SIM_EINVAL, "id: longer than 127 characters");
  id[127] = 0;
  assert_sim(sys, tb_system_set_id(sys, id), TB_SIM_OK); /* 127 characters: the limit */
  assert_sim(sys, tb_system_set_id(sys, "libration-in-1km.v2_b"), TB_SIM_OK);
  assert_sim(sys, tb_system_set_id(sys, "a."), TB_SIM_OK);
  tb_system_free(sys);
}

Test(system_api, segment_needs_consecutive_existing_bodies)
{
  tb_system *sys = tb_system_create();
  tb_system_add_body(sys, "a", 1.0);
  tb_system_add_body(sys, "b", 1.0);
  tb_system_add_body(sys, "c", 1.0);
  /* a segment joins `lower` and `lower + 1`: lower = 2 would need body 3 */
  assert_error_at(sys, tb_system_add_segment(sys, "s", 2, 100.0, 1e4, 0.0), TB_SIM_EINVAL,
                  "s: needs bodies 2 and 3 to exist", -1, 0);
  assert_error_at(sys, tb_system_add_segment(sys, "s", -1, 100.0, 1e4, 0.0), TB_SIM_EINVAL,
                  "s: needs bodies -1 and 0 to exist", -1, 0);
  cr_assert_eq(tb_system_add_segment(sys, "s1", 0, 100.0, 1e4, 0.0), 0);
  /* two segments on the same pair */
  assert_error_at(sys, tb_system_add_segment(sys, "s2", 0, 100.0, 1e4, 0.0), TB_SIM_EINVAL,
                  "s2: bodies a and b are already joined (by segment s1)", -1, 1);
  /* a pair without a segment: prepare refuses the chain */
  assert_error_at(sys, tb_system_prepare(sys), TB_SIM_EINVAL,
                  "every pair of consecutive bodies needs one segment (3 bodies, 1 segments)", -1, -1);
  cr_assert(isnan(tb_system_orbit_rate(sys)), "no orbit rate before a successful prepare");
  cr_assert_eq(tb_system_add_segment(sys, "s2", 1, 100.0, 1e4, 0.0), 1);
  assert_sim(sys, tb_system_prepare(sys), TB_SIM_OK);
  tb_system_free(sys);
}

Test(system_api, bad_segment_parameters)
{
  tb_system *sys = tb_system_create();
  tb_system_add_body(sys, "a", 1.0);
  tb_system_add_body(sys, "b", 1.0);
  assert_error_at(sys, tb_system_add_segment(sys, "s", 0, 0.0, 1e4, 0.0), TB_SIM_EINVAL, "s: length must be positive", -1, 0);
  assert_error_at(sys, tb_system_add_segment(sys, "s", 0, INFINITY, 1e4, 0.0), TB_SIM_EINVAL, "s: length must be positive",
                  -1, 0);
  assert_error_at(sys, tb_system_add_segment(sys, "s", 0, 10.0, -1.0, 0.0), TB_SIM_EINVAL,
                  "s: EA must be positive and finite", -1, 0);
  assert_error_at(sys, tb_system_add_segment(sys, "s", 0, 10.0, INFINITY, 0.0), TB_SIM_EINVAL,
                  "s: EA must be positive and finite", -1, 0);
  assert_error_at(sys, tb_system_add_segment(sys, "s", 0, 10.0, 1e4, -1.0), TB_SIM_EINVAL, "s: damping must be >= 0", -1, 0);
  assert_error_at(sys, tb_system_add_segment(sys, "s", 0, 10.0, 1e4, NAN), TB_SIM_EINVAL, "s: damping must be >= 0", -1, 0);
  cr_assert_eq(tb_system_segment_count(sys), 0);
  tb_system_free(sys);
}

Test(system_api, infinite_masses)
{
  tb_system *sys = tb_system_create();
  tb_system_add_body(sys, "a", INFINITY);
  tb_system_add_body(sys, "b", INFINITY);
  tb_system_add_segment(sys, "s", 0, 100.0, 1e4, 0.0);
  /* about the second one */
  assert_error_at(sys, tb_system_prepare(sys), TB_SIM_EINVAL, "at most one body may have infinite mass (a and b have)", 1,
                  -1);
  tb_system_free(sys);

  sys = tb_system_create();
  tb_system_add_body(sys, "a", 10.0);
  tb_system_add_body(sys, "mid", INFINITY);
  tb_system_add_body(sys, "c", 10.0);
  tb_system_add_segment(sys, "s", 0, 100.0, 1e4, 0.0);
  tb_system_add_segment(sys, "t2", 1, 100.0, 1e4, 0.0);
  assert_error_at(sys, tb_system_prepare(sys), TB_SIM_EINVAL, "mid: only an end body may have infinite mass", 1, -1);
  /* the failed prepare leaves nothing half-built */
  cr_assert(isnan(tb_system_orbit_rate(sys)));
  cr_assert(isnan(tb_system_equilibrium_length(sys, 0)));
  double y[24];
  assert_error_at(sys, tb_system_initial_state(sys, y), TB_SIM_EINVAL, "mid: only an end body may have infinite mass", 1,
                  -1);
  tb_system_free(sys);
}

Test(system_api, too_few_bodies)
{
  tb_system *sys = tb_system_create();
  assert_error_at(sys, tb_system_prepare(sys), TB_SIM_EINVAL, "the system needs at least two bodies", -1, -1);
  tb_system_add_body(sys, "a", 1.0);
  assert_error_at(sys, tb_system_prepare(sys), TB_SIM_EINVAL, "the system needs at least two bodies", -1, -1);
  tb_system_free(sys);
}

Test(system_api, bad_orbit_gravity_attitude_ring)
{
  tb_system *sys = tb_system_create();
  tb_orbit o = {T_RE - 1.0, 0, 0};
  assert_error(sys, tb_system_set_orbit(sys, &o), TB_SIM_EINVAL,
               "orbit: radius 6.37814e+06 m is not above the planet's surface");
  o = (tb_orbit){T_R300, 1.0, 0};
  assert_error(sys, tb_system_set_orbit(sys, &o), TB_SIM_EINVAL, "orbit: eccentricity must be in [0, 1)");
  o = (tb_orbit){T_R300, -0.1, 0};
  assert_error(sys, tb_system_set_orbit(sys, &o), TB_SIM_EINVAL, "orbit: eccentricity must be in [0, 1)");
  o = (tb_orbit){T_R300, 0, NAN};
  assert_error(sys, tb_system_set_orbit(sys, &o), TB_SIM_EINVAL, "orbit: inclination must be finite");
  tb_gravity g = {0, T_RE, 0, 0, 0, {0, 0, 0}};
  assert_error(sys, tb_system_set_gravity(sys, &g), TB_SIM_EINVAL, "gravity: mu must be positive");
  g = (tb_gravity){T_MU, -1, 0, 0, 0, {0, 0, 0}};
  assert_error(sys, tb_system_set_gravity(sys, &g), TB_SIM_EINVAL, "gravity: Re must be positive");
  g = (tb_gravity){T_MU, T_RE, NAN, 0, 0, {0, 0, 0}};
  assert_error(sys, tb_system_set_gravity(sys, &g), TB_SIM_EINVAL, "gravity: J2, J3, J4 must be finite");
  tb_attitude a = {.phi = M_PI / 2};
  assert_error(sys, tb_system_set_attitude(sys, &a), TB_SIM_EINVAL, "initial: |phi| must be below 90 deg");
  a = (tb_attitude){.theta = INFINITY};
  assert_error(sys, tb_system_set_attitude(sys, &a), TB_SIM_EINVAL, "initial: angles, rates and stretch must be finite");
  a = (tb_attitude){.stretch = NAN};
  assert_error(sys, tb_system_set_attitude(sys, &a), TB_SIM_EINVAL, "initial: angles, rates and stretch must be finite");
  const double c[2] = {1.0, NAN};
  assert_error(sys, tb_system_set_ring(sys, (tb_ring_direction)3, 1, c), TB_SIM_EINVAL, "ring: unknown direction");
  assert_error(sys, tb_system_set_ring(sys, TB_RING_IN_PLANE, TB_RING_MAX_TERMS + 1, c), TB_SIM_EINVAL,
               "ring: 0 to 16 Legendre terms");
  assert_error(sys, tb_system_set_ring(sys, TB_RING_IN_PLANE, -1, c), TB_SIM_EINVAL, "ring: 0 to 16 Legendre terms");
  assert_error(sys, tb_system_set_ring(sys, TB_RING_IN_PLANE, 2, c), TB_SIM_EINVAL, "ring: coefficients must be finite");
  assert_sim(sys, tb_system_set_ring(sys, TB_RING_IN_PLANE, 1, c), TB_SIM_OK);
  tb_system_free(sys);
}

/* A soft or spun-backwards tether: no equilibrium, and the message and
 * tb_system_error_segment name the segment that would be compressed. */
Test(system_api, no_equilibrium)
{
  /* A tether far too soft for the tidal pull: K = EA/(l0 m_r n^2) = 0.75 < 3. */
  tb_system *sys = tb_system_create();
  tb_system_add_body(sys, "a", 1000.0);
  tb_system_add_body(sys, "b", 1000.0);
  tb_system_add_segment(sys, "soft", 0, 1000.0, 1000.0 * 500.0 * 1.34e-6 * 0.75, 0.0);
  const int s = tb_system_prepare(sys);
  cr_assert_eq(s, TB_SIM_EEQUILIBRIUM, "prepare returned %d (%s)", s, tb_system_error(sys));
  cr_assert_gt(strlen(tb_system_error(sys)), 0);
  cr_assert(!strncmp(tb_system_error(sys), "equilibrium: ", 13), "message '%s'", tb_system_error(sys));
  cr_assert(isnan(tb_system_orbit_rate(sys)), "nothing half-built");
  tb_system_free(sys);

  /* Spun backwards at -n while tilted 60 deg: the along-line force is
   * n^2 (3 cos^2 60 - 1) = -0.25 n^2 per unit length, compression. */
  sys = tb_system_create();
  tb_system_add_body(sys, "a", 1000.0);
  tb_system_add_body(sys, "b", 1000.0);
  tb_system_add_segment(sys, "tt", 0, 1000.0, 1e6, 0.0);
  const tb_attitude back = {.theta = M_PI / 3, .theta_rate = -tb_orbit_rate(T_MU, T_R300)};
  assert_sim(sys, tb_system_set_attitude(sys, &back), TB_SIM_OK);
  assert_error_at(sys, tb_system_prepare(sys), TB_SIM_EEQUILIBRIUM,
                  "equilibrium: at the initial attitude the gravity gradient pushes the line together (a line at "
                  "rest more than 54.7 deg from the vertical, or rates too low to hold it): segment tt would be "
                  "compressed", -1, 0);
  tb_system_free(sys);

  /* The same with three bodies: the tensions are summed from the top, so
   * the segment below the top body, here segment 1, is the one named. */
  sys = tb_system_create();
  tb_system_add_body(sys, "a", 1000.0);
  tb_system_add_body(sys, "b", 1000.0);
  tb_system_add_body(sys, "c", 1000.0);
  cr_assert_eq(tb_system_add_segment(sys, "low", 0, 1000.0, 1e6, 0.0), 0);
  cr_assert_eq(tb_system_add_segment(sys, "high", 1, 1000.0, 1e6, 0.0), 1);
  const tb_attitude at = {.theta = M_PI / 3, .theta_rate = -tb_orbit_rate(T_MU, T_R300)};
  assert_sim(sys, tb_system_set_attitude(sys, &at), TB_SIM_OK);
  assert_error_at(sys, tb_system_prepare(sys), TB_SIM_EEQUILIBRIUM,
                  "equilibrium: at the initial attitude the gravity gradient pushes the line together (a line at "
                  "rest more than 54.7 deg from the vertical, or rates too low to hold it): segment high would be "
                  "compressed", -1, 1);
  tb_system_free(sys);
}

/* Every body must start outside the planet (|r| > Re): at 1 m altitude the
 * lower half of a 1 km tether is underground. */
Test(system_api, body_inside_the_planet)
{
  tb_system *sys = tb_system_create();
  const tb_orbit o = {T_RE + 1.0, 0, 0};
  assert_sim(sys, tb_system_set_orbit(sys, &o), TB_SIM_OK); /* the CM itself is above the surface */
  tb_system_add_body(sys, "lower", 1000.0);
  tb_system_add_body(sys, "upper", 1000.0);
  tb_system_add_segment(sys, "tether", 0, 1000.0, 1e6, 0.0);
  cr_assert_eq(tb_system_prepare(sys), TB_SIM_EEQUILIBRIUM, "%s", tb_system_error(sys));
  cr_assert_eq(tb_system_error_body(sys), 0, "about body %d", tb_system_error_body(sys));
  cr_assert_eq(tb_system_error_segment(sys), -1);
  /* "lower: starts inside the planet: radius R m, Re 6378137 m (D m below
   * the surface)", R = Re + 1 - l/2 for equal masses */
  const char *msg = tb_system_error(sys), *prefix = "lower: starts inside the planet: radius ";
  cr_assert(!strncmp(msg, prefix, strlen(prefix)), "message '%s'", msg);
  char *end;
  const double radius = strtod(msg + strlen(prefix), &end);
  cr_assert(!strncmp(end, " m, Re 6378137 m (", 18), "message '%s'", msg);
  const double below = strtod(end + 18, &end);
  cr_assert_str_eq(end, " m below the surface)", "message '%s'", msg);
  /* l/2 = 500 m plus half the stretch T l0 / EA, T = 3 n^2 m x = 2.3 N at
   * x = 500 m: 1.2 mm; the message rounds the radius to 10 digits and the
   * depth to 6, 1e-3 m each: 3e-3 m bounds the sum */
  cr_assert(fabs(radius - (T_RE + 1.0 - 500.0)) <= 3e-3, "radius %.10g", radius);
  cr_assert(fabs(below - 499.0) <= 3e-3, "depth %.6g", below);
  cr_assert(isnan(tb_system_orbit_rate(sys)), "nothing half-built");
  /* the run refuses it the same way, before creating anything */
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "out.csv", path, sizeof path);
  const tb_run_options opt = {TB_INTEGRATOR_BDF, 1e-8, 10.0, 1.0, 0};
  cr_assert_eq(tb_system_run(sys, &opt, path, NULL, NULL, NULL), TB_SIM_EEQUILIBRIUM);
  cr_assert_eq(tb_system_error_body(sys), 0);
  cr_assert_eq(dir_entries(s.dir, NULL, 0), 0, "no file for a refused system");
  rmdir(s.dir);
  tb_system_free(sys);

  /* Upside down (theta = pi) at 100 m: the last body is the low one, and
   * the index says so; the middle one, at 100 m, is fine. */
  sys = tb_system_create();
  const tb_orbit o100 = {T_RE + 100.0, 0, 0};
  const tb_attitude flip = {.theta = M_PI};
  tb_system_set_orbit(sys, &o100);
  tb_system_set_attitude(sys, &flip);
  tb_system_add_body(sys, "a", 100.0);
  tb_system_add_body(sys, "b", 100.0);
  tb_system_add_body(sys, "c", 100.0);
  tb_system_add_segment(sys, "s1", 0, 500.0, 1e6, 0.0);
  tb_system_add_segment(sys, "s2", 1, 500.0, 1e6, 0.0);
  cr_assert_eq(tb_system_prepare(sys), TB_SIM_EEQUILIBRIUM, "%s", tb_system_error(sys));
  cr_assert_eq(tb_system_error_body(sys), 2, "about body %d (%s)", tb_system_error_body(sys), tb_system_error(sys));
  cr_assert(!strncmp(tb_system_error(sys), "c: starts inside the planet: radius ", 36), "%s", tb_system_error(sys));
  /* at 600 m the same chain clears the surface by ~100 m */
  const tb_orbit o600 = {T_RE + 600.0, 0, 0};
  assert_sim(sys, tb_system_set_orbit(sys, &o600), TB_SIM_OK);
  assert_sim(sys, tb_system_prepare(sys), TB_SIM_OK);
  tb_system_free(sys);
}

Test(system_api, integrator_names)
{
  cr_assert_eq(tb_integrator_parse("bdf"), TB_INTEGRATOR_BDF);
  cr_assert_eq(tb_integrator_parse("adams"), TB_INTEGRATOR_ADAMS);
  cr_assert_eq(tb_integrator_parse("erk"), TB_INTEGRATOR_ERK);
  cr_assert_eq(tb_integrator_parse("BDF"), -1);
  cr_assert_eq(tb_integrator_parse("rk4"), -1);
  cr_assert_eq(tb_integrator_parse(""), -1);
  cr_assert_str_eq(tb_integrator_name(TB_INTEGRATOR_BDF), "bdf");
  cr_assert_str_eq(tb_integrator_name(TB_INTEGRATOR_ADAMS), "adams");
  cr_assert_str_eq(tb_integrator_name(TB_INTEGRATOR_ERK), "erk");
  cr_assert_str_eq(tb_integrator_name((tb_integrator)7), "unknown");
}

Test(system_api, counts_and_state_size)
{
  tb_system *sys = tb_system_create();
  cr_assert_eq(tb_system_body_count(sys), 0);
  for (int i = 0; i < 5; i++) {
    char name[8];
    snprintf(name, sizeof name, "b%d", i);
    cr_assert_eq(tb_system_add_body(sys, name, 10.0 + i), i);
  }
  for (int k = 0; k < 4; k++) {
    char name[8];
    snprintf(name, sizeof name, "s%d", k);
    cr_assert_eq(tb_system_add_segment(sys, name, k, 50.0, 1e4, 1.0), k);
  }
  cr_assert_eq(tb_system_body_count(sys), 5);
  cr_assert_eq(tb_system_segment_count(sys), 4);
  /* 6 numbers per body, plus 6 for a reference particle if the
   * formulation has one */
  const int n = tb_system_state_size(sys);
  cr_assert(n == 30 || n == 36, "state size %d for 5 bodies", n);
  assert_sim(sys, tb_system_prepare(sys), TB_SIM_OK);
  cr_assert(isnan(tb_system_equilibrium_length(sys, 4)), "segment 4 does not exist");
  cr_assert(isnan(tb_system_equilibrium_length(sys, -1)));
  for (int k = 0; k < 4; k++) cr_assert_gt(tb_system_equilibrium_length(sys, k), 50.0, "segment %d stretched", k);
  tb_system_free(sys);
}

/* ---- relative equilibrium ---- */

typedef struct {
  double m1, m2, l0, EA;
} dumbbell_case;

static tb_system *dumbbell(const dumbbell_case *d, double inclination)
{
  tb_system *sys = tb_system_create();
  const tb_orbit o = {T_R300, 0, inclination};
  assert_sim(sys, tb_system_set_orbit(sys, &o), TB_SIM_OK);
  cr_assert_eq(tb_system_add_body(sys, "lower", d->m1), 0);
  cr_assert_eq(tb_system_add_body(sys, "upper", d->m2), 1);
  cr_assert_eq(tb_system_add_segment(sys, "tether", 0, d->l0, d->EA, 0.0), 0);
  assert_sim(sys, tb_system_prepare(sys), TB_SIM_OK);
  return sys;
}

/* The 1 km and 20 km systems of the built-in cases, and an equal-mass 20 km one. */
static const dumbbell_case cases[] = {
  {1e5, 500.0, 1000.0, 2e4},
  {1e5, 500.0, 20e3, 6e4},
  {1000.0, 1000.0, 20e3, 6e4},
};

/* Tension of the upper and lower body's balance on circular orbits of rate n
 * at R + x_i, x_1 = -m2 l / M, x_2 = m1 l / M (CM at R), in long double:
 *   T = m2 [n^2 (R + x2) - mu/(R + x2)^2] = m1 [mu/(R + x1)^2 - n^2 (R + x1)]. */
static void balance_tensions(const dumbbell_case *d, double R, double n, double l, long double *Tu,
                             long double *Tl)
{
  typedef long double ld;
  const ld M = (ld)d->m1 + d->m2, x1 = -(ld)d->m2 * l / M, x2 = (ld)d->m1 * l / M, n2 = (ld)n * n;
  const ld r1 = R + x1, r2 = R + x2;
  *Tu = d->m2 * (n2 * r2 - T_MU / (r2 * r2));
  *Tl = d->m1 * (T_MU / (r1 * r1) - n2 * r1);
}

Test(equilibrium, tension_balances_gravity_and_stretch)
{
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
    const dumbbell_case *d = &cases[c];
    tb_system *sys = dumbbell(d, 28.5 * M_PI / 180);
    const double l = tb_system_equilibrium_length(sys, 0), n = tb_system_orbit_rate(sys);
    long double Tu, Tl;
    balance_tensions(d, T_R300, n, l, &Tu, &Tl);
    const double T_el = d->EA * (l - d->l0) / d->l0;
    /* n and l are doubles good to a few ulp: n^2 R (~9 m/s^2) against the
     * tidal T/m (1e-1 to 4e-4 m/s^2) amplifies their rounding by n^2 R m / T,
     * up to 2e4 for the heavy body. 64 eps of n^2 R relative to T/m of the
     * heavier body; plus the stretch's own rounding, ulp(l) / (l - l0). */
    const double amp = n * n * T_R300 * fmax(d->m1, d->m2) / (double)Tu;
    const double tol = 64 * DBL_EPSILON * amp + 8 * DBL_EPSILON * l / (l - d->l0);
    cr_log_info("case %zu: l = %.12f m, T = %.12g N, tol %.2e", c, l, T_el, tol);
    cr_assert(fabsl(Tu - Tl) <= tol * fabsl(Tu), "case %zu: upper body needs T = %.15Lg N, lower %.15Lg N (rel %.3Lg > %.3g)",
              c, Tu, Tl, fabsl(Tu - Tl) / Tu, tol);
    cr_assert(fabsl(T_el - Tu) <= tol * fabsl(Tu), "case %zu: EA strain = %.15g N, balance %.15Lg N (rel %.3Lg > %.3g)", c,
              T_el, Tu, fabsl(T_el - Tu) / Tu, tol);
    tb_system_free(sys);
  }
}

Test(equilibrium, stretch_and_rate_match_analytic_dumbbell)
{
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
    const dumbbell_case *d = &cases[c];
    tb_system *sys = dumbbell(d, 28.5 * M_PI / 180);
    const double l = tb_system_equilibrium_length(sys, 0), n = tb_system_orbit_rate(sys);
    const tb_dumbbell db = {T_MU, T_R300, 0.0, T_RE, d->m1, d->m2, d->EA, d->l0};
    tb_dumbbell_modes m;
    cr_assert_eq(tb_dumbbell_solve(&db, &m), TB_ANALYTIC_OK);
    const double LR = d->l0 / T_R300;
    /* The analytic solution keeps the first-order finite-length term
     * (1 - delta L/R); the next terms of the exact balance, relative to the
     * leading 3 x2 n0^2, are c3 = [4 xi2^3 - 4 <xi^3> + 3 <xi^2> xi2] / (3 xi2),
     * xi = x/R (with n^2 = n0^2 (1 + 3<xi^2> - 4<xi^3>)): O((L/R)^2), at most
     * 4/3 (L/R)^2. Bound 2 (L/R)^2 (4.5e-8 for 1 km, 1.8e-5 for 20 km), and
     * the difference must be c3 itself to 1e-2 of it: what remains is
     * O(L/R) of c3 (<= 3e-3) and, at 1 km, the stretch's rounding (1e-12). */
    const double s_sim = l - d->l0, s_an = m.stretched_length - d->l0;
    const double M = d->m1 + d->m2, x1 = -d->m2 * l / M / T_R300, x2 = d->m1 * l / M / T_R300;
    const double m2x = (d->m1 * x1 * x1 + d->m2 * x2 * x2) / M, m3x = (d->m1 * x1 * x1 * x1 + d->m2 * x2 * x2 * x2) / M;
    const double c3 = (4 * x2 * x2 * x2 - 4 * m3x + 3 * m2x * x2) / (3 * x2);
    cr_log_info("case %zu: stretch %.12g m vs analytic %.12g m: rel %.6e, predicted %.6e, (L/R)^2 = %.3e", c, s_sim,
                s_an, (s_sim - s_an) / s_an, c3, LR * LR);
    assert_rel(s_sim, s_an, 2 * LR * LR);
    assert_rel((s_sim - s_an) / s_an, c3, 1e-2);
    /* and the first-order term is really there: for unequal masses the
     * difference from the zeroth-order stretch (no delta L/R) is resolved */
    const double delta = (d->m1 - d->m2) / (d->m1 + d->m2);
    if (delta != 0)
      cr_assert(fabs(s_sim - s_an) < 0.1 * fabs(delta * LR * s_an), "case %zu: the delta L/R term is not resolved", c);

    /* Rate: n^2 = n0^2 (1 + 3<xi^2> - 4<xi^3> + O(xi^4)), xi = x/R, so
     * n/n0 - 1 = 1.5<xi^2> - 2<xi^3> + O(xi^4): O((L/R)^2), given exactly
     * here to third order; the rest is ~ 3 (L/R)^4 < 1e-18 plus the
     * rounding of n (4 eps). */
    const double n0 = tb_orbit_rate(T_MU, T_R300);
    assert_le("|n/n0 - 1| / (L/R)^2", fabs(n / n0 - 1) / (LR * LR), 2.0);
    const double pred = 1.5 * m2x - 2 * m3x;
    cr_assert(fabs((n / n0 - 1) - pred) <= 3 * LR * LR * LR * LR + 4 * DBL_EPSILON,
              "case %zu: n/n0 - 1 = %.6e, predicted %.6e", c, n / n0 - 1, pred);
    tb_system_free(sys);
  }
}

Test(equilibrium, infinite_lower_mass)
{
  /* The infinite mass is the CM and moves on its own circular orbit: the
   * rate is exactly sqrt(mu/R^3) (a few ulp), and the upper body's balance
   * gives the tension. */
  tb_system *sys = tb_system_create();
  tb_system_add_body(sys, "station", INFINITY);
  tb_system_add_body(sys, "tip", 500.0);
  tb_system_add_segment(sys, "tether", 0, 5000.0, 3e4, 0.0);
  assert_sim(sys, tb_system_prepare(sys), TB_SIM_OK);
  const double n = tb_system_orbit_rate(sys), n0 = tb_orbit_rate(T_MU, T_R300);
  /* g0/R and sqrt: 4 ulp */
  assert_rel(n, n0, 4 * DBL_EPSILON);
  const double l = tb_system_equilibrium_length(sys, 0);
  const long double r = (long double)T_R300 + l;
  const long double T = 500.0L * ((long double)n * n * r - T_MU / (r * r));
  /* as above: n^2 R / (T/m) amplification of n's rounding, plus ulp(l)/stretch */
  const double tol = 64 * DBL_EPSILON * n * n * T_R300 / ((double)T / 500.0) + 8 * DBL_EPSILON * l / (l - 5000.0);
  assert_rel(3e4 * (l - 5000.0) / 5000.0, (double)T, tol);
  tb_system_free(sys);
}

/* The first output row (t = 0) of a run: the initial state as the uniform
 * CSV describes it, whatever the state's internal layout. */
static tb_table *first_rows(tb_system *sys)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "start.csv", path, sizeof path);
  const tb_run_options o = {TB_INTEGRATOR_BDF, 1e-10, 1.0, 1.0, 0};
  assert_sim(sys, tb_system_run(sys, &o, path, NULL, NULL, NULL), TB_SIM_OK);
  tb_table *t = load_table(path);
  cr_assert_eq(tb_table_rows(t), 2);
  unlink(path);
  rmdir(s.dir);
  return t;
}

static double col0(const tb_table *t, const char *name) { return column(t, name)[0]; }

Test(equilibrium, tilted_start_scales_stretch)
{
  /* Tilted 60 deg in plane, at rest in the orbital frame: the along-line
   * force per unit length of the rigid line is 3 n^2 cos^2(theta), a quarter
   * of the vertical's, so the quasi-static stretch is a quarter (times the
   * ratio of the stretched lengths, since the force grows with length).
   * What remains is second order: strain x L/R ~ 1e-8; bound 1e-7. */
  const dumbbell_case *d = &cases[0];
  tb_system *v = dumbbell(d, 0.3);
  tb_system *t = tb_system_create();
  const tb_orbit o = {T_R300, 0, 0.3};
  const tb_attitude at = {.theta = M_PI / 3};
  tb_system_set_orbit(t, &o);
  tb_system_set_attitude(t, &at);
  tb_system_add_body(t, "lower", d->m1);
  tb_system_add_body(t, "upper", d->m2);
  tb_system_add_segment(t, "tether", 0, d->l0, d->EA, 0.0);
  assert_sim(t, tb_system_prepare(t), TB_SIM_OK);
  const double lv = tb_system_equilibrium_length(v, 0), lt = tb_system_equilibrium_length(t, 0);
  assert_rel((lt - d->l0) / (lv - d->l0), 0.25 * lt / lv, 1e-7);
  /* the start lays the line at 60 deg in the orbital frame, at its stretched
   * length, CM at the origin */
  tb_table *tab = first_rows(t);
  /* angles and lengths from km-sized coordinates: a few ulp */
  assert_rel(col0(tab, "line.theta"), M_PI / 3, 8 * DBL_EPSILON);
  cr_assert(fabs(col0(tab, "line.phi")) <= 8 * DBL_EPSILON, "phi = %g", col0(tab, "line.phi"));
  assert_rel(col0(tab, "tether.length"), lt, 8 * DBL_EPSILON);
  const double x2 = d->m1 * lt / (d->m1 + d->m2);
  assert_rel(col0(tab, "upper.x"), x2 * cos(M_PI / 3), 16 * DBL_EPSILON);
  assert_rel(col0(tab, "upper.y"), x2 * sin(M_PI / 3), 16 * DBL_EPSILON);
  cr_assert(fabs(col0(tab, "upper.z")) <= 8 * DBL_EPSILON * lt);
  /* the tension is the quasi-static one of the tilted line */
  assert_rel(col0(tab, "tether.tension"), d->EA * (lt - d->l0) / d->l0, 1e-11);
  tb_table_free(tab);
  tb_system_free(v);
  tb_system_free(t);
}

Test(equilibrium, initial_state_is_circular_orbit)
{
  /* The start as written to the CSV: CM at the ascending node on the
   * inertial x axis, moving at n R along (0, cos i, sin i); the bodies on the
   * local vertical at x1 = -m2 l / M and x2 = m1 l / M, with the inertial
   * velocity offsets of the frame's rotation, n x along-track. */
  const dumbbell_case *d = &cases[1];
  const double inc = 28.5 * M_PI / 180;
  tb_system *sys = dumbbell(d, inc);
  const double n = tb_system_orbit_rate(sys), V = n * T_R300, l = tb_system_equilibrium_length(sys, 0);
  tb_table *t = first_rows(sys);
  cr_assert_eq(column(t, "t")[0], 0.0);
  /* CM from the mass-weighted offsets: rounding of 20 km offsets, 4 ulp of l */
  cr_assert(fabs(col0(t, "cm.rx") - T_R300) <= 4 * DBL_EPSILON * l, "cm.rx = %.17g", col0(t, "cm.rx"));
  cr_assert(fabs(col0(t, "cm.ry")) <= 4 * DBL_EPSILON * l && fabs(col0(t, "cm.rz")) <= 4 * DBL_EPSILON * l);
  /* velocities: products and rotations of correctly rounded values, 8 ulp */
  cr_assert(fabs(col0(t, "cm.vx")) <= 8 * DBL_EPSILON * V, "cm.vx = %g", col0(t, "cm.vx"));
  assert_rel(col0(t, "cm.vy"), V * cos(inc), 8 * DBL_EPSILON);
  assert_rel(col0(t, "cm.vz"), V * sin(inc), 8 * DBL_EPSILON);
  const double M = d->m1 + d->m2, x1 = -d->m2 * l / M, x2 = d->m1 * l / M;
  /* offsets from the CM: a few roundings of l */
  cr_assert(fabs(col0(t, "lower.x") - x1) <= 8 * DBL_EPSILON * l, "lower.x = %.17g, expected %.17g", col0(t, "lower.x"), x1);
  cr_assert(fabs(col0(t, "upper.x") - x2) <= 8 * DBL_EPSILON * l, "upper.x = %.17g, expected %.17g", col0(t, "upper.x"), x2);
  const char *zero[] = {"lower.y", "lower.z", "upper.y", "upper.z"};
  for (int i = 0; i < 4; i++) cr_assert(fabs(col0(t, zero[i])) <= 8 * DBL_EPSILON * l, "%s = %g", zero[i], col0(t, zero[i]));
  cr_assert(fabs(col0(t, "upper.vy") - n * x2) <= 8 * DBL_EPSILON * n * l, "upper.vy = %.17g, expected %.17g",
            col0(t, "upper.vy"), n * x2);
  cr_assert(fabs(col0(t, "lower.vy") - n * x1) <= 8 * DBL_EPSILON * n * l);
  const char *still[] = {"lower.vx", "lower.vz", "upper.vx", "upper.vz"};
  for (int i = 0; i < 4; i++)
    cr_assert(fabs(col0(t, still[i])) <= 8 * DBL_EPSILON * n * l, "%s = %g", still[i], col0(t, still[i]));
  assert_rel(col0(t, "tether.length"), l, 8 * DBL_EPSILON);
  tb_table_free(t);
  tb_system_free(sys);
}

Test(equilibrium, ringing_stretch_start)
{
  /* initial.stretch adds that much end-to-end length, shared by the
   * segments in proportion to their length, about the CM. */
  tb_system *sys = tb_system_create();
  const tb_attitude at = {.stretch = 0.5};
  assert_sim(sys, tb_system_set_attitude(sys, &at), TB_SIM_OK);
  tb_system_add_body(sys, "a", 300.0);
  tb_system_add_body(sys, "b", 100.0);
  tb_system_add_body(sys, "c", 200.0);
  tb_system_add_segment(sys, "s1", 0, 400.0, 1e5, 0.0);
  tb_system_add_segment(sys, "s2", 1, 600.0, 1e5, 0.0);
  assert_sim(sys, tb_system_prepare(sys), TB_SIM_OK);
  const double l1 = tb_system_equilibrium_length(sys, 0), l2 = tb_system_equilibrium_length(sys, 1);
  const double L = l1 + l2, ring = 1 + 0.5 / L;
  tb_table *t = first_rows(sys);
  /* a few roundings of km-sized offsets: 8 eps of L */
  cr_assert(fabs((col0(t, "c.x") - col0(t, "a.x")) - (L + 0.5)) <= 8 * DBL_EPSILON * L, "end to end %.15g, expected %.15g",
            col0(t, "c.x") - col0(t, "a.x"), L + 0.5);
  cr_assert(fabs(col0(t, "s1.length") - l1 * ring) <= 8 * DBL_EPSILON * L, "s1: %.15g vs %.15g", col0(t, "s1.length"), l1 * ring);
  cr_assert(fabs(col0(t, "s2.length") - l2 * ring) <= 8 * DBL_EPSILON * L, "s2: %.15g vs %.15g", col0(t, "s2.length"), l2 * ring);
  /* the tensions follow from the stretched lengths: 1e5 (l - l0)/l0 */
  assert_rel(col0(t, "s1.tension"), 1e5 * (l1 * ring - 400.0) / 400.0, 1e-10);
  tb_table_free(t);
  tb_system_free(sys);

  /* a negative stretch longer than the chain would fold it */
  sys = tb_system_create();
  const tb_attitude fold = {.stretch = -2000.0};
  assert_sim(sys, tb_system_set_attitude(sys, &fold), TB_SIM_OK);
  tb_system_add_body(sys, "a", 300.0);
  tb_system_add_body(sys, "b", 100.0);
  tb_system_add_segment(sys, "s1", 0, 1000.0, 1e5, 0.0);
  assert_error(sys, tb_system_prepare(sys), TB_SIM_EINVAL, "initial: stretch would fold the tether");
  tb_system_free(sys);
}

/* tb_system_initial_body_state is the first output row's B.x .. B.vz, bit
 * for bit (the CSV's 17 digits read back exactly), for a start with every
 * ingredient: inclined orbit, zonal gravity, tilt and rates, stretch, ring. */
Test(equilibrium, initial_body_state_is_first_row)
{
  tb_system *sys = tb_system_create();
  const tb_gravity g = {T_MU, T_RE, T_J2, T_J3, T_J4, {0, 0, 0}};
  const tb_orbit o = {T_R300, 0.01, 0.7};
  const tb_attitude at = {.theta = 0.3, .phi = -0.1, .theta_rate = 1e-4, .phi_rate = -2e-4, .stretch = 0.2};
  const double ring[3] = {0.0, 0.4, -0.1};
  assert_sim(sys, tb_system_set_gravity(sys, &g), TB_SIM_OK);
  assert_sim(sys, tb_system_set_orbit(sys, &o), TB_SIM_OK);
  assert_sim(sys, tb_system_set_attitude(sys, &at), TB_SIM_OK);
  assert_sim(sys, tb_system_set_ring(sys, TB_RING_IN_PLANE, 3, ring), TB_SIM_OK);
  const char *names[] = {"bottom", "b1", "b2", "top"};
  for (int i = 0; i < 4; i++) cr_assert_eq(tb_system_add_body(sys, names[i], 50.0 + 30 * i), i);
  for (int k = 0; k < 3; k++) {
    char name[8];
    snprintf(name, sizeof name, "s%d", k);
    cr_assert_eq(tb_system_add_segment(sys, name, k, 300.0, 5e5, 10.0), k);
  }
  double offset[4][3], velocity[4][3];
  for (int i = 0; i < 4; i++) assert_sim(sys, tb_system_initial_body_state(sys, i, offset[i], velocity[i]), TB_SIM_OK);
  tb_table *t = first_rows(sys);
  static const char *q[6] = {"x", "y", "z", "vx", "vy", "vz"};
  for (int i = 0; i < 4; i++)
    for (int j = 0; j < 6; j++) {
      char col[32];
      snprintf(col, sizeof col, "%s.%s", names[i], q[j]);
      const double expected = j < 3 ? offset[i][j] : velocity[i][j - 3];
      cr_assert_eq(col0(t, col), expected, "%s: CSV %.17g, initial body state %.17g", col, col0(t, col), expected);
    }
  /* the state is really moving and tilted: not a trivial comparison */
  cr_assert_gt(fabs(offset[3][1]), 10.0);
  cr_assert_gt(fabs(velocity[3][2]), 1e-3);
  tb_table_free(t);
  /* a body that does not exist */
  assert_error_at(sys, tb_system_initial_body_state(sys, 4, offset[0], velocity[0]), TB_SIM_EINVAL,
                  "initial body state: no body 4 (4 bodies)", 4, -1);
  assert_error_at(sys, tb_system_initial_body_state(sys, -1, offset[0], velocity[0]), TB_SIM_EINVAL,
                  "initial body state: no body -1 (4 bodies)", -1, -1);
  tb_system_free(sys);
}

/* A chain on the vertical at rest, bowed in plane (P2) and out of plane (P1)
 * at once: each body is displaced across by the in-plane shape and normal
 * by the out-of-plane one (ORF y and z on the vertical), every segment keeps
 * its length, the CM stays put; an impulse adds exactly its dv to one body's
 * initial velocity and no other. */
Test(equilibrium, two_ring_directions_and_an_impulse)
{
  const double in[3] = {0.0, 0.0, 2.0}, out[2] = {0.0, 1.5}, dv[3] = {0.01, -0.2, 0.05};
  double base_y[30], y[30], d[5][3], v[3];
  for (int pass = 0; pass < 2; pass++) {
    tb_system *sys = tb_system_create();
    const tb_orbit o = {T_R300, 0, 0.5};
    assert_sim(sys, tb_system_set_orbit(sys, &o), TB_SIM_OK);
    for (int i = 0; i < 5; i++) {
      char name[8];
      snprintf(name, sizeof name, "b%d", i);
      cr_assert_eq(tb_system_add_body(sys, name, i == 0 ? 1000.0 : 20.0), i);
    }
    for (int k = 0; k < 4; k++) {
      char name[8];
      snprintf(name, sizeof name, "s%d", k);
      cr_assert_eq(tb_system_add_segment(sys, name, k, 250.0, 1e5, 0.0), k);
    }
    assert_sim(sys, tb_system_set_ring(sys, TB_RING_IN_PLANE, 3, in), TB_SIM_OK);
    assert_sim(sys, tb_system_set_ring(sys, TB_RING_OUT_OF_PLANE, 2, out), TB_SIM_OK);
    if (pass) assert_sim(sys, tb_system_set_impulse(sys, 4, dv), TB_SIM_OK);
    for (int i = 0; i < 5; i++) assert_sim(sys, tb_system_initial_body_state(sys, i, d[i], v), TB_SIM_OK);
    cr_assert_eq(tb_system_state_size(sys), 30);
    assert_sim(sys, tb_system_initial_state(sys, pass ? y : base_y), TB_SIM_OK);
    /* the shapes' argument: arc position on the equilibrium line */
    double arc[5] = {0}, u_in[5], u_out[5], mean_in = 0, mean_out = 0, M = 0;
    for (int k = 0; k < 4; k++) arc[k + 1] = arc[k] + tb_system_equilibrium_length(sys, k);
    for (int i = 0; i < 5; i++) {
      const double x = 2.0 * arc[i] / arc[4] - 1.0, m = i == 0 ? 1000.0 : 20.0;
      u_in[i] = 2.0 * 0.5 * (3 * x * x - 1), u_out[i] = 1.5 * x;
      mean_in += m * u_in[i], mean_out += m * u_out[i], M += m;
    }
    for (int i = 0; i < 5 && !pass; i++) { /* (the impulse turns the ORF by the CM's speed change) */
      /* offsets from the CM: the shapes less their mass-weighted mean; the
       * ORF turns with the CM's lateral offset (<u>/R = 2.8e-7 rad: 2.8e-4 m
       * at 1 km from it), a missing or misdirected shape is off by ~1 m */
      assert_le("in-plane shape (ORF y), m", fabs(d[i][1] - (u_in[i] - mean_in / M)), 1e-3);
      assert_le("out-of-plane shape (ORF z), m", fabs(d[i][2] - (u_out[i] - mean_out / M)), 1e-3);
    }
    for (int k = 0; k < 4; k++) {
      const double l = sqrt((d[k + 1][0] - d[k][0]) * (d[k + 1][0] - d[k][0]) +
                            (d[k + 1][1] - d[k][1]) * (d[k + 1][1] - d[k][1]) +
                            (d[k + 1][2] - d[k][2]) * (d[k + 1][2] - d[k][2]));
      assert_le("segment length - equilibrium length, m", fabs(l - tb_system_equilibrium_length(sys, k)), 1e-9);
    }
    tb_system_free(sys);
  }
  /* the state's velocities (inertial, on the initial orbit's axes, which
   * are the ORF's at t = 0): dv on body 4 exactly, nothing else moved */
  for (int i = 0; i < 5; i++)
    for (int j = 0; j < 6; j++)
      cr_assert_eq(y[6 * i + j], base_y[6 * i + j] + (i == 4 && j >= 3 ? dv[j - 3] : 0.0), "body %d, entry %d", i, j);
  /* bad impulses */
  tb_system *sys = tb_system_create();
  cr_assert_eq(tb_system_add_body(sys, "a", 10.0), 0);
  assert_error(sys, tb_system_set_impulse(sys, 1, dv), TB_SIM_EINVAL, "impulse: no body 1");
  const double bad[3] = {0, NAN, 0};
  assert_error(sys, tb_system_set_impulse(sys, 0, bad), TB_SIM_EINVAL,
               "impulse: the velocity increment must be 3 finite numbers");
  tb_system_free(sys);
}
