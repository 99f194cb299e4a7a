/*
 * vocabulary.c - the check vocabulary, in one place: the analytic solutions
 * (what `tetherbench analytic` evaluates and what a check's `expected` names),
 * how each takes its keys from a case, and the measures with what they read
 * and compare. Case files are validated against these tables, so a check
 * that its measure cannot evaluate never reaches a record.
 */
#include "verify_impl.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tb_analytic.h"

/* ---- keys shared by the orbit solutions ---- */

static const char *const plane_choices[] = {"in", "out", NULL};
static const char *const ends_choices[] = {"fixed-fixed", "free-free", NULL};
static const char *const arrangement_choices[] = {"parallel", "series", NULL};

#define KEY_MU {"mu", TB_EARTH_MU, "gravitational parameter, m^3/s^2", NULL}
#define KEY_RE {"Re", TB_EARTH_RADIUS, "planet radius (altitude origin, zonal reference), m", NULL}
#define KEY_ALT {"altitude", 300e3, "orbit altitude above Re, m", NULL}
#define KEY_RADIUS {"radius", NAN, "orbit radius, m (instead of altitude)", NULL}
#define ORBIT_KEYS KEY_MU, KEY_RE, KEY_ALT, KEY_RADIUS
#define N_ORBIT_KEYS 4

/* ---- keys of the crawl laws (the report's 10 m runs by default) ---- */

#define KEY_DISTANCE(d) {"distance", d, "total controlled change of the tether's length dl_T, m", NULL}
#define KEY_ALPHA_INV {"alpha_inv", 400, "time constant 1/alpha, s", NULL}
#define KEY_TAU {"tau", 1e-3, "duration: until dl is within tau dl_T of the end", NULL}
#define KEY_LAW_T {"t", 0, "time since the start of the crawl, s (for dl, dl_rate, dl_accel)", NULL}
#define KEY_CHI {"chi", 0.2, "share of the distance in the ramps (1 - chi at constant speed)", NULL}
#define KEY_RAMP_GAMMA {"gamma", 4, "steepness of the tanh ramp tanh(gamma alpha t), >= 0.5", NULL}
#define CRAWL_OUTPUTS                                                                                                  \
  8, {{"duration", "s", TB_OUTPUT_OTHER, 1}, {"peak_speed", "m/s", TB_OUTPUT_OTHER, 1},                               \
      {"peak_acceleration", "m/s^2", TB_OUTPUT_OTHER, 1}, {"peak_deceleration", "m/s^2", TB_OUTPUT_OTHER, 1},         \
      {"start_acceleration", "m/s^2", TB_OUTPUT_OTHER, 1}, {"dl", "m", TB_OUTPUT_SERIES, 1},                          \
      {"dl_rate", "m/s", TB_OUTPUT_SERIES, 1}, {"dl_accel", "m/s^2", TB_OUTPUT_SERIES, 1}}

/* Key values by name (the tables below stay readable). */
typedef struct {
  const tb_solution *s;
  const double *v;
  const unsigned char *given;
} keyset;

static int key_index(const tb_solution *s, const char *name)
{
  for (int k = 0; k < s->nkeys; k++)
    if (!strcmp(s->keys[k].name, name)) return k;
  return -1;
}

static double K(const keyset *ks, const char *name)
{
  const int k = key_index(ks->s, name);
  return k < 0 ? NAN : (ks->given[k] ? ks->v[k] : ks->s->keys[k].fallback);
}

static bool given(const keyset *ks, const char *name)
{
  const int k = key_index(ks->s, name);
  return k >= 0 && ks->given[k];
}

static double radius_of(const keyset *ks) { return given(ks, "radius") ? K(ks, "radius") : K(ks, "Re") + K(ks, "altitude"); }

/* ---- results ---- */

static int failed(tb_solution_result *r, const char *msg)
{
  snprintf(r->message, sizeof r->message, "%s", msg);
  return TB_VERIFY_EINVAL;
}

static void put(tb_solution_result *r, const char *name, const char *unit, int n, const double *v)
{
  if (r->count >= TB_SOLUTION_MAX_OUTPUTS) return;
  r->outputs[r->count].name = name;
  r->outputs[r->count].unit = unit;
  r->outputs[r->count].n = n;
  memcpy(r->outputs[r->count].v, v, (size_t)n * sizeof *v);
  r->count++;
}

static void put1(tb_solution_result *r, const char *name, const char *unit, double v) { put(r, name, unit, 1, &v); }

static int modes_of(const keyset *ks, const char *key)
{
  const double m = K(ks, key);
  return (m >= 1 && m <= TB_SOLUTION_MAX_VALUES && m == floor(m)) ? (int)m : -1;
}

/* ---- evaluations ---- */

static int eval_libration(const keyset *ks, tb_solution_result *r)
{
  const double n = tb_orbit_rate(K(ks, "mu"), radius_of(ks));
  const tb_plane plane = K(ks, "plane") == 1 ? TB_PLANE_OUT : TB_PLANE_IN;
  /* a case's angle is passed in radians: a round trip through degrees may change its last bit */
  const double amp = given(ks, "amplitude") ? K(ks, "amplitude") : K(ks, "amplitude_deg") * M_PI / 180.0;
  double T, T0;
  int s = tb_libration_period(n, amp, plane, &T);
  if (!s) s = tb_libration_period(n, 0.0, plane, &T0);
  if (s) return failed(r, tb_analytic_strerror(s));
  put1(r, "n", "rad/s", n);
  put1(r, "omega", "rad/s", plane == TB_PLANE_OUT ? tb_libration_omega_out(n) : tb_libration_omega_in(n));
  put1(r, "period", "s", T);
  put1(r, "ratio", "", T / T0);
  put1(r, "omega_at_amplitude", "rad/s", 2.0 * M_PI / T);
  return 0;
}

static tb_dumbbell dumbbell_of(const keyset *ks)
{
  return (tb_dumbbell){K(ks, "mu"), radius_of(ks), K(ks, "J2"), K(ks, "Re"), K(ks, "m1"), K(ks, "m2"), K(ks, "EA"),
                       K(ks, "length")};
}

/* The J2 solutions are first order in eps = J2 (Re/R)^2: name the key when
 * it is beyond that (the analytic library only says "outside the domain"). */
static int j2_in_range(const keyset *ks, tb_solution_result *r)
{
  const double R = radius_of(ks), q = K(ks, "Re") / R, eps = K(ks, "J2") * q * q;
  if (!(fabs(eps) <= TB_J2_EPS_MAX)) {
    snprintf(r->message, sizeof r->message,
             "J2: eps = J2 (Re/R)^2 = %.3g is beyond the solution's first order (|eps| <= %g; Earth: 1e-3)", eps,
             TB_J2_EPS_MAX);
    return TB_VERIFY_EINVAL;
  }
  return 0;
}

static int eval_dumbbell(const keyset *ks, tb_solution_result *r)
{
  if (j2_in_range(ks, r)) return TB_VERIFY_EINVAL;
  const tb_dumbbell d = dumbbell_of(ks);
  tb_dumbbell_modes m;
  const int s = tb_dumbbell_solve(&d, &m);
  if (s) return failed(r, tb_analytic_strerror(s));
  put1(r, "n", "rad/s", m.n);
  put1(r, "K", "", m.K);
  put1(r, "finite_length", "", m.finite_length);
  put1(r, "stretched_length", "m", m.stretched_length);
  put1(r, "omega_libration", "rad/s", m.omega_libration);
  put1(r, "omega_longitudinal", "rad/s", m.omega_longitudinal);
  put1(r, "omega_out", "rad/s", m.omega_out);
  return 0;
}

static int eval_damped(const keyset *ks, tb_solution_result *r)
{
  if (j2_in_range(ks, r)) return TB_VERIFY_EINVAL;
  const tb_dumbbell d = dumbbell_of(ks);
  tb_dumbbell_damped_modes m;
  const int s = tb_dumbbell_damped(&d, K(ks, "damping"), &m);
  if (s) return failed(r, tb_analytic_strerror(s));
  put1(r, "decay_longitudinal", "1/s", m.decay_longitudinal);
  put1(r, "omega_longitudinal", "rad/s", m.omega_longitudinal);
  put1(r, "decay_libration", "1/s", m.decay_libration);
  put1(r, "omega_libration", "rad/s", m.omega_libration);
  return 0;
}

/* The dumbbell with a longitudinal damper (docs/analytic/longitudinal-damper.md): its modes in
 * orbit and the tuning rule for the element alone on the reduced mass. */
static int eval_damper(const keyset *ks, tb_solution_result *r)
{
  if (j2_in_range(ks, r)) return TB_VERIFY_EINVAL;
  const tb_dumbbell d = dumbbell_of(ks);
  const double kd = K(ks, "damper_stiffness"), c = K(ks, "dashpot");
  const bool series = K(ks, "arrangement") == 1;
  tb_dumbbell_damped_modes m;
  int s = series ? tb_dumbbell_series_damper(&d, kd, c, &m) : tb_dumbbell_maxwell(&d, kd, c, &m);
  tb_damper_tuned t;
  const double k = d.EA / d.length, mr = d.m1 / (d.m1 + d.m2) * d.m2;
  if (!s) s = series ? tb_damper_series_tuning(k, kd, mr, &t) : tb_damper_tuning(k, kd, mr, &t);
  if (s) return failed(r, tb_analytic_strerror(s));
  put1(r, "decay_longitudinal", "1/s", m.decay_longitudinal);
  put1(r, "omega_longitudinal", "rad/s", m.omega_longitudinal);
  put1(r, "zeta_longitudinal", "", m.decay_longitudinal / hypot(m.decay_longitudinal, m.omega_longitudinal));
  put1(r, "decay_libration", "1/s", m.decay_libration);
  put1(r, "omega_libration", "rad/s", m.omega_libration);
  put1(r, "dashpot_tuned", "N s/m", t.dashpot);
  put1(r, "zeta_tuned", "", t.zeta);
  return 0;
}

static int eval_j2(const keyset *ks, tb_solution_result *r)
{
  if (j2_in_range(ks, r)) return TB_VERIFY_EINVAL;
  const double R = radius_of(ks), Re = K(ks, "Re"), J2 = K(ks, "J2");
  double n, wi, wo;
  const int s = tb_j2_libration(K(ks, "mu"), R, J2, Re, &n, &wi, &wo);
  if (s) return failed(r, tb_analytic_strerror(s));
  put1(r, "n", "rad/s", n);
  put1(r, "eps", "", J2 * (Re / R) * (Re / R));
  put1(r, "omega_in", "rad/s", wi);
  put1(r, "omega_out", "rad/s", wo);
  return 0;
}

static int eval_coupling(const keyset *ks, tb_solution_result *r)
{
  const double n = tb_orbit_rate(K(ks, "mu"), radius_of(ks)), phi0 = K(ks, "phi0"), t = K(ks, "t");
  if (!isfinite(n) || !isfinite(phi0) || !isfinite(t)) return failed(r, "mu, the radius, phi0 and t must be finite");
  if (!(fabs(phi0) <= 0.2)) return failed(r, "phi0: the second-order solution needs a small angle (|phi0| <= 0.2 rad)");
  put1(r, "theta", "rad", tb_libration_coupling_theta(n, phi0, t));
  return 0;
}

static int eval_eccentric(const keyset *ks, tb_solution_result *r)
{
  const double e = K(ks, "e"), rp = radius_of(ks);
  if (!(e >= 0 && e <= 0.05)) return failed(r, "e: the first-order forced solution needs 0 <= e <= 0.05");
  const double a = rp / (1.0 - e);
  const double n = tb_orbit_rate(K(ks, "mu"), a);
  if (!isfinite(n)) return failed(r, "mu and the radius must be positive");
  put1(r, "amplitude", "rad", e); /* theta = e sin(nu) */
  put1(r, "omega", "rad/s", n);   /* at the orbit's mean motion */
  return 0;
}

static int eval_j3_offset(const keyset *ks, tb_solution_result *r)
{
  /* First order: J3 pulls a circular equatorial orbit along the axis with
   * a_z = 1.5 J3 mu Re^3 / R^5; z'' + n^2 z = a_z from z = 0 peaks at
   * 2 a_z / n^2 = 3 |J3| R (Re/R)^3. */
  const double R = radius_of(ks), q = K(ks, "Re") / R, J3 = K(ks, "J3");
  if (!(R > K(ks, "Re")) || !isfinite(J3) || !(fabs(J3) <= 0.1)) return failed(r, "needs R > Re and |J3| <= 0.1");
  put1(r, "max", "m", fabs(3.0 * J3 * R * q * q * q));
  return 0;
}

static int eval_longitudinal(const keyset *ks, tb_solution_result *r)
{
  const int m = modes_of(ks, "modes");
  if (m < 0) return failed(r, "modes must be an integer from 1 to 64");
  double beta[TB_SOLUTION_MAX_VALUES], omega[TB_SOLUTION_MAX_VALUES];
  const int s = tb_longitudinal_modes(K(ks, "M1"), K(ks, "M2"), K(ks, "tether_mass"), K(ks, "EA"), K(ks, "length"), m,
                                      beta, omega);
  if (s) return failed(r, tb_analytic_strerror(s));
  put(r, "beta", "", m, beta);
  put(r, "omega", "rad/s", m, omega);
  return 0;
}

static int eval_lateral(const keyset *ks, tb_solution_result *r)
{
  const int m = modes_of(ks, "modes");
  if (m < 0) return failed(r, "modes must be an integer from 1 to 64");
  double w1[TB_SOLUTION_MAX_VALUES], w2[TB_SOLUTION_MAX_VALUES];
  if (given(ks, "M1") || given(ks, "M2")) {
    if (!given(ks, "tension")) return failed(r, "with M1 and M2, give the uniform tension (tension=N)");
    const int s = tb_lateral_modes_string(K(ks, "M1"), K(ks, "M2"), K(ks, "tether_mass"), K(ks, "length"),
                                          K(ks, "tension"), m, w1);
    if (s) return failed(r, tb_analytic_strerror(s));
    put(r, "omega", "rad/s", m, w1);
    return 0;
  }
  const int s = tb_lateral_modes_free(tb_orbit_rate(K(ks, "mu"), radius_of(ks)), m, w1, w2);
  if (s) return failed(r, tb_analytic_strerror(s));
  put(r, "omega_in", "rad/s", m, w1);
  put(r, "omega_out", "rad/s", m, w2);
  return 0;
}

static int eval_chain(const keyset *ks, tb_solution_result *r)
{
  const int b = modes_of(ks, "beads");
  if (b < 0) return failed(r, "beads must be an integer from 1 to 64");
  double w[TB_SOLUTION_MAX_VALUES];
  const int s = tb_chain_modes(b, K(ks, "k"), K(ks, "m"), K(ks, "ends") == 1 ? TB_ENDS_FREE_FREE : TB_ENDS_FIXED_FIXED, w);
  if (s) return failed(r, tb_analytic_strerror(s));
  put(r, "omega", "rad/s", b, w);
  return 0;
}

/* The crawl laws: the summary, and dl, dl', dl'' at the key t (a series,
 * which `tetherbench analytic --history` samples). */
static int eval_crawl(const keyset *ks, tb_solution_result *r, tb_crawl_kind kind)
{
  /* keys a law does not take are NAN, and the analytic library ignores them */
  const tb_crawl_law law = {kind, K(ks, "distance"), K(ks, "alpha_inv"), K(ks, "gamma"), K(ks, "delay"), K(ks, "chi"),
                            K(ks, "tau")};
  tb_crawl_summary sum;
  double dl, rate, accel;
  int s = tb_crawl_summarize(&law, &sum);
  if (!s) s = tb_crawl_eval(&law, K(ks, "t"), &dl, &rate, &accel);
  if (s) {
    snprintf(r->message, sizeof r->message, "%s (distance > 0, alpha_inv > 0, %s)", tb_analytic_strerror(s),
             kind == TB_CRAWL_RE ? "gamma > 0, delay >= 0, 0 < tau < 1"
                                 : "gamma >= 0.5, 0 < chi <= 1, 0 <= tau < 1");
    return TB_VERIFY_EINVAL;
  }
  put1(r, "duration", "s", sum.duration);
  put1(r, "peak_speed", "m/s", sum.peak_speed);
  put1(r, "peak_acceleration", "m/s^2", sum.peak_acceleration);
  put1(r, "peak_deceleration", "m/s^2", sum.peak_deceleration);
  put1(r, "start_acceleration", "m/s^2", sum.start_acceleration);
  put1(r, "dl", "m", dl);
  put1(r, "dl_rate", "m/s", rate);
  put1(r, "dl_accel", "m/s^2", accel);
  return 0;
}

static int eval_re(const keyset *ks, tb_solution_result *r) { return eval_crawl(ks, r, TB_CRAWL_RE); }
static int eval_mht(const keyset *ks, tb_solution_result *r) { return eval_crawl(ks, r, TB_CRAWL_MHT); }
static int eval_mimcl(const keyset *ks, tb_solution_result *r) { return eval_crawl(ks, r, TB_CRAWL_MIMCL); }

/* ---- keys from a case ---- */

typedef struct {
  const tb_case_spec *c;
  const tb_solution *s;
  double *keys;
  char *why;
  size_t whylen;
} case_keys;

static void set(case_keys *ck, const char *name, double v)
{
  const int k = key_index(ck->s, name);
  if (k >= 0) ck->keys[k] = v;
}

static int refuse(case_keys *ck, const char *why)
{
  snprintf(ck->why, ck->whylen, "%s", why);
  return -1;
}

static bool has_zonal(const tb_case_spec *c) { return c->gravity.J2 != 0 || c->gravity.J3 != 0 || c->gravity.J4 != 0; }

static bool massless(const tb_case_spec *c)
{
  for (int k = 0; k < c->nsegments; k++)
    if (c->segments[k].mass > 0) return false;
  return true;
}

/* Orbit keys; every orbit solution is for a circular orbit unless it says. */
static int orbit_keys(case_keys *ck, bool circular)
{
  if (circular && ck->c->eccentricity != 0) return refuse(ck, "needs a circular orbit");
  set(ck, "mu", ck->c->gravity.mu);
  set(ck, "Re", ck->c->gravity.Re);
  set(ck, "radius", ck->c->radius);
  return 0;
}

static int dumbbell_keys(case_keys *ck, bool allow_j2)
{
  const tb_case_spec *c = ck->c;
  if (c->nbodies != 2 || !massless(c)) return refuse(ck, "needs two end bodies and one massless segment");
  if (isinf(c->bodies[0].mass) || isinf(c->bodies[1].mass)) return refuse(ck, "needs finite masses");
  if (c->gravity.J3 != 0 || c->gravity.J4 != 0 || (c->gravity.J2 != 0 && (!allow_j2 || c->inclination != 0)))
    return refuse(ck, "applies to spherical gravity, or J2 alone in an equatorial orbit");
  if (orbit_keys(ck, true)) return -1;
  set(ck, "m1", c->bodies[0].mass);
  set(ck, "m2", c->bodies[1].mass);
  set(ck, "EA", c->segments[0].EA);
  set(ck, "length", c->segments[0].length);
  set(ck, "J2", c->gravity.J2);
  set(ck, "damping", c->segments[0].damping);
  return 0;
}

static int case_libration(case_keys *ck)
{
  const tb_case_spec *c = ck->c;
  if (c->nbodies != 2) return refuse(ck, "needs two end bodies");
  if (has_zonal(c)) return refuse(ck, "is for spherical gravity");
  if (c->initial.phi != 0 || c->initial.phi_rate != 0 || c->initial.theta_rate != 0 || c->initial.nrings ||
      c->initial.impulse_body >= 0)
    return refuse(ck, "needs planar libration from rest: in_plane angle only");
  if (orbit_keys(ck, true)) return -1;
  set(ck, "amplitude", fabs(c->initial.theta));
  set(ck, "plane", 0);
  return 0;
}

static int case_dumbbell(case_keys *ck) { return dumbbell_keys(ck, true); }
static int case_damped(case_keys *ck)
{
  if (ck->c->nsegments == 1 && ck->c->segments[0].damper_stiffness > 0)
    return refuse(ck, "has a damper: compare with damper-dumbbell");
  return dumbbell_keys(ck, true);
}

static int case_damper(case_keys *ck)
{
  if (dumbbell_keys(ck, true)) return -1;
  const tb_case_segment *g = &ck->c->segments[0];
  if (!(g->damper_stiffness > 0) || g->damping != 0)
    return refuse(ck, "needs a damper: {stiffness, dashpot} on the tether, without Kelvin-Voigt damping");
  set(ck, "damper_stiffness", g->damper_stiffness);
  set(ck, "dashpot", g->damper_dashpot);
  set(ck, "arrangement", g->damper_series);
  return 0;
}

static int case_j2(case_keys *ck)
{
  const tb_case_spec *c = ck->c;
  if (c->nbodies != 2) return refuse(ck, "needs two end bodies");
  if (c->inclination != 0 || c->gravity.J3 != 0 || c->gravity.J4 != 0)
    return refuse(ck, "needs an equatorial circular orbit with J2 alone");
  if (orbit_keys(ck, true)) return -1;
  set(ck, "J2", c->gravity.J2);
  return 0;
}

static int case_coupling(case_keys *ck)
{
  const tb_case_spec *c = ck->c;
  if (c->nbodies != 2 || has_zonal(c)) return refuse(ck, "needs two end bodies in spherical gravity");
  if (c->initial.theta != 0 || c->initial.theta_rate != 0 || c->initial.phi_rate != 0)
    return refuse(ck, "needs theta(0) = theta'(0) = phi'(0) = 0");
  if (orbit_keys(ck, true)) return -1;
  set(ck, "phi0", c->initial.phi);
  return 0;
}

static int case_eccentric(case_keys *ck)
{
  const tb_case_spec *c = ck->c;
  if (c->nbodies != 2 || has_zonal(c)) return refuse(ck, "needs two end bodies in spherical gravity");
  if (orbit_keys(ck, false)) return -1;
  set(ck, "e", c->eccentricity);
  return 0;
}

static int case_j3(case_keys *ck)
{
  const tb_case_spec *c = ck->c;
  if (c->inclination != 0 || c->gravity.J3 == 0) return refuse(ck, "needs an equatorial circular orbit with J3");
  if (orbit_keys(ck, true)) return -1;
  set(ck, "J3", c->gravity.J3);
  return 0;
}

static const tb_case_segment *the_massive_segment(const tb_case_spec *c)
{
  const tb_case_segment *found = NULL;
  for (int k = 0; k < c->nsegments; k++)
    if (c->segments[k].mass > 0) {
      if (found) return NULL;
      found = &c->segments[k];
    }
  return found;
}

static int case_longitudinal(case_keys *ck)
{
  const tb_case_spec *c = ck->c;
  const tb_case_segment *s = the_massive_segment(c);
  if (!s || c->nbodies != 2) return refuse(ck, "needs two end bodies and one segment with mass");
  set(ck, "M1", c->bodies[0].mass);
  set(ck, "M2", c->bodies[1].mass);
  set(ck, "tether_mass", s->mass);
  set(ck, "EA", s->EA);
  set(ck, "length", s->length);
  return 0;
}

static int case_lateral(case_keys *ck)
{
  const tb_case_spec *c = ck->c;
  const tb_case_segment *s = the_massive_segment(c);
  if (!s || c->nbodies != 0) return refuse(ck, "is the free tether's (no end bodies, one segment with mass)");
  if (orbit_keys(ck, true)) return -1;
  set(ck, "tether_mass", s->mass);
  set(ck, "length", s->length);
  return 0;
}

/* The crawl laws from a case's crawl (docs/cases.md, "Crawl"); their t is
 * the record's time less the crawl's start (tb_expectation_value). */
static int case_crawl(case_keys *ck, tb_crawl_kind kind)
{
  const tb_case_spec *c = ck->c;
  static const char *const names[] = {"re", "mht", "mimcl"};
  if (!c->crawl.active || c->crawl.law.kind != kind) {
    snprintf(ck->why, ck->whylen, "needs a case with crawl: {law: %s, ...}", names[kind]);
    return -1;
  }
  const tb_crawl_law *L = &c->crawl.law;
  set(ck, "distance", L->distance);
  set(ck, "alpha_inv", L->alpha_inv);
  set(ck, "gamma", L->gamma);
  set(ck, "tau", L->tau);
  if (kind == TB_CRAWL_RE) set(ck, "delay", L->delay);
  else set(ck, "chi", L->chi);
  return 0;
}
static int case_re(case_keys *ck) { return case_crawl(ck, TB_CRAWL_RE); }
static int case_mht(case_keys *ck) { return case_crawl(ck, TB_CRAWL_MHT); }
static int case_mimcl(case_keys *ck) { return case_crawl(ck, TB_CRAWL_MIMCL); }

/* ---- the solution table ---- */

typedef struct {
  tb_solution info;
  int (*eval)(const keyset *ks, tb_solution_result *r);
  int (*from_case)(case_keys *ck); /* NULL: not used by checks */
} solution_entry;

static const solution_entry solutions[] = {
  {{"libration", "rigid dumbbell libration, circular orbit: small-amplitude frequency, exact period",
    "docs/analytic/libration-large-amplitude.md", N_ORBIT_KEYS + 3,
    {ORBIT_KEYS, {"amplitude_deg", 0, "libration amplitude, deg (< 90)", NULL},
     {"amplitude", NAN, "libration amplitude, rad (instead of amplitude_deg)", NULL},
     {"plane", 0, "in | out", plane_choices}},
    5,
    {{"n", "rad/s", TB_OUTPUT_FREQUENCY, 1}, {"omega", "rad/s", TB_OUTPUT_FREQUENCY, 1}, {"period", "s", TB_OUTPUT_OTHER, 1},
     {"ratio", "", TB_OUTPUT_OTHER, 1}, {"omega_at_amplitude", "rad/s", TB_OUTPUT_FREQUENCY, 1}}},
   eval_libration, case_libration},
  {{"elastic-dumbbell", "two masses on a massless elastic tether: exact linear modes, finite-length correction",
    "docs/analytic/elastic-dumbbell.md", N_ORBIT_KEYS + 5,
    {ORBIT_KEYS, {"m1", 1e5, "lower mass, kg", NULL}, {"m2", 500, "upper mass, kg", NULL},
     {"EA", 6.0e4, "axial stiffness, N", NULL}, {"length", 20e3, "unstretched length, m", NULL},
     {"J2", 0, "J2 (equatorial orbit); 0: spherical", NULL}},
    7,
    {{"n", "rad/s", TB_OUTPUT_FREQUENCY, 1}, {"K", "", TB_OUTPUT_OTHER, 1}, {"finite_length", "", TB_OUTPUT_OTHER, 1},
     {"stretched_length", "m", TB_OUTPUT_OTHER, 1}, {"omega_libration", "rad/s", TB_OUTPUT_FREQUENCY, 1},
     {"omega_longitudinal", "rad/s", TB_OUTPUT_FREQUENCY, 1}, {"omega_out", "rad/s", TB_OUTPUT_FREQUENCY, 1}}},
   eval_dumbbell, case_dumbbell},
  {{"damped-dumbbell", "the elastic dumbbell with Kelvin-Voigt damping: decay rates and frequencies of its modes",
    "docs/analytic/dissipation.md", N_ORBIT_KEYS + 6,
    {ORBIT_KEYS, {"m1", 500, "lower mass, kg", NULL}, {"m2", 500, "upper mass, kg", NULL},
     {"EA", 669, "axial stiffness, N", NULL}, {"length", 20e3, "unstretched length, m", NULL},
     {"J2", 0, "J2 (equatorial orbit); 0: spherical", NULL}, {"damping", 2000, "Kelvin-Voigt coefficient, N s", NULL}},
    4,
    {{"decay_longitudinal", "1/s", TB_OUTPUT_RATE, 1}, {"omega_longitudinal", "rad/s", TB_OUTPUT_FREQUENCY, 1},
     {"decay_libration", "1/s", TB_OUTPUT_RATE, 1}, {"omega_libration", "rad/s", TB_OUTPUT_FREQUENCY, 1}}},
   eval_damped, case_damped},
  {{"damper-dumbbell",
    "the elastic dumbbell with a longitudinal damper (parallel: spring in series with a dashpot; series: spring and "
    "dashpot side by side, in line with the tether): its modes, the tuned dashpot",
    "docs/analytic/longitudinal-damper.md", N_ORBIT_KEYS + 8,
    {ORBIT_KEYS, {"m1", 5000, "lower mass, kg", NULL}, {"m2", 5000, "upper mass, kg", NULL},
     {"EA", 2.5e5, "axial stiffness, N", NULL}, {"length", 1.0e4, "unstretched length, m", NULL},
     {"J2", 0, "J2 (equatorial orbit); 0: spherical", NULL},
     {"damper_stiffness", 25, "the damper's spring, N/m", NULL}, {"dashpot", 148.65, "the dashpot, N s/m", NULL},
     {"arrangement", 0, "parallel | series", arrangement_choices}},
    7,
    {{"decay_longitudinal", "1/s", TB_OUTPUT_RATE, 1}, {"omega_longitudinal", "rad/s", TB_OUTPUT_FREQUENCY, 1},
     {"zeta_longitudinal", "", TB_OUTPUT_OTHER, 1}, {"decay_libration", "1/s", TB_OUTPUT_RATE, 1},
     {"omega_libration", "rad/s", TB_OUTPUT_FREQUENCY, 1}, {"dashpot_tuned", "N s/m", TB_OUTPUT_OTHER, 1},
     {"zeta_tuned", "", TB_OUTPUT_OTHER, 1}}},
   eval_damper, case_damper},
  {{"j2-libration", "rigid dumbbell libration in an equatorial circular orbit with J2", "docs/analytic/libration-j2.md",
    N_ORBIT_KEYS + 1, {ORBIT_KEYS, {"J2", TB_EARTH_J2, "J2", NULL}}, 4,
    {{"n", "rad/s", TB_OUTPUT_FREQUENCY, 1}, {"eps", "", TB_OUTPUT_OTHER, 1}, {"omega_in", "rad/s", TB_OUTPUT_FREQUENCY, 1},
     {"omega_out", "rad/s", TB_OUTPUT_FREQUENCY, 1}}},
   eval_j2, case_j2},
  {{"libration-coupling", "in-plane libration driven by an out-of-plane start, second order in phi0",
    "docs/analytic/libration-coupling.md", N_ORBIT_KEYS + 2,
    {ORBIT_KEYS, {"phi0", 0.01, "initial out-of-plane angle, rad", NULL}, {"t", 0, "time, s", NULL}}, 1,
    {{"theta", "rad", TB_OUTPUT_SERIES, 1}}},
   eval_coupling, case_coupling},
  {{"eccentric-pitch", "forced pitch libration in an orbit of small eccentricity, first order in e",
    "docs/analytic/libration-eccentric.md", N_ORBIT_KEYS + 1,
    {ORBIT_KEYS, {"e", 0.001, "eccentricity (altitude/radius: perigee)", NULL}}, 2,
    {{"amplitude", "rad", TB_OUTPUT_ANGLE, 1}, {"omega", "rad/s", TB_OUTPUT_FREQUENCY, 1}}},
   eval_eccentric, case_eccentric},
  {{"j3-plane-offset", "largest excursion of an equatorial circular orbit from the equator under J3, first order",
    "docs/analytic/planar-invariance.md", N_ORBIT_KEYS + 1, {ORBIT_KEYS, {"J3", TB_EARTH_J3, "J3", NULL}}, 1,
    {{"max", "m", TB_OUTPUT_LENGTH, 1}}},
   eval_j3_offset, case_j3},
  {{"longitudinal-modes", "longitudinal modes of a massive tether between end masses",
    "docs/analytic/longitudinal-modes.md", 6,
    {{"M1", INFINITY, "lower end mass, kg (inf: fixed)", NULL}, {"M2", 10, "upper end mass, kg", NULL},
     {"tether_mass", 1, "tether mass, kg", NULL}, {"EA", 6.0e4, "axial stiffness, N", NULL},
     {"length", 20e3, "length, m", NULL}, {"modes", 3, "number of modes", NULL}},
    2, {{"beta", "", TB_OUTPUT_OTHER, 0}, {"omega", "rad/s", TB_OUTPUT_FREQUENCY, 0}}},
   eval_longitudinal, case_longitudinal},
  {{"lateral-modes", "lateral modes of a free massive tether (Legendre), or of a string between end masses",
    "docs/analytic/lateral-modes.md", N_ORBIT_KEYS + 6,
    {ORBIT_KEYS, {"tether_mass", 100, "tether mass, kg", NULL}, {"length", 20e3, "length, m", NULL},
     {"modes", 3, "number of modes", NULL}, {"M1", INFINITY, "lower end mass, kg (string case)", NULL},
     {"M2", INFINITY, "upper end mass, kg (string case)", NULL},
     {"tension", NAN, "uniform tension, N (string case)", NULL}},
    3,
    {{"omega_in", "rad/s", TB_OUTPUT_FREQUENCY, 0}, {"omega_out", "rad/s", TB_OUTPUT_FREQUENCY, 0},
     {"omega", "rad/s", TB_OUTPUT_FREQUENCY, 0}}},
   eval_lateral, case_lateral},
  {{"chain-modes", "discrete chain of equal beads and springs (transverse: k = T/a)", "docs/analytic/chain-modes.md", 4,
    {{"beads", 10, "number of beads", NULL}, {"k", 1, "spring stiffness, N/m", NULL}, {"m", 1, "bead mass, kg", NULL},
     {"ends", 0, "fixed-fixed | free-free", ends_choices}},
    1, {{"omega", "rad/s", TB_OUTPUT_FREQUENCY, 0}}},
   eval_chain, NULL},
  {{"re-law", "elevator crawl, retarded exponential law: duration, peaks, dl(t)",
    "docs/analytic/elevator-control-laws.md", 6,
    {KEY_DISTANCE(10), KEY_ALPHA_INV, {"gamma", 4, "shape exponent gamma", NULL}, {"delay", 1000, "delay Dt, s", NULL},
     KEY_TAU, KEY_LAW_T},
    CRAWL_OUTPUTS},
   eval_re, case_re},
  {{"mht-law", "elevator crawl, modified hyperbolic tangent law (reconstructed): duration, peaks, dl(t)",
    "docs/analytic/elevator-control-laws.md", 6, {KEY_DISTANCE(10), KEY_ALPHA_INV, KEY_RAMP_GAMMA, KEY_CHI, KEY_TAU, KEY_LAW_T},
    CRAWL_OUTPUTS},
   eval_mht, case_mht},
  {{"mimcl-law", "elevator crawl, mirror image motion control law (reconstructed): duration, peaks, dl(t)",
    "docs/analytic/elevator-control-laws.md", 6,
    {KEY_DISTANCE(4000), KEY_ALPHA_INV, KEY_RAMP_GAMMA, KEY_CHI, KEY_TAU, KEY_LAW_T}, CRAWL_OUTPUTS},
   eval_mimcl, case_mimcl},
};
#define NSOLUTIONS ((int)(sizeof solutions / sizeof solutions[0]))

int tb_solution_count(void) { return NSOLUTIONS; }

const tb_solution *tb_solution_at(int index)
{
  return index >= 0 && index < NSOLUTIONS ? &solutions[index].info : NULL;
}

const tb_solution *tb_solution_find(const char *name)
{
  for (int i = 0; name && i < NSOLUTIONS; i++)
    if (!strcmp(solutions[i].info.name, name)) return &solutions[i].info;
  return NULL;
}

static const solution_entry *entry_of(const tb_solution *s)
{
  for (int i = 0; i < NSOLUTIONS; i++)
    if (&solutions[i].info == s) return &solutions[i];
  return NULL;
}

int tb_solution_evaluate(const tb_solution *s, const double *keys, const unsigned char *given_, tb_solution_result *out)
{
  if (!out) return TB_VERIFY_EINVAL;
  memset(out, 0, sizeof *out);
  const solution_entry *e = entry_of(s);
  if (!e || !keys || !given_) return failed(out, "not a solution of the vocabulary, or NULL keys");
  for (int k = 0; k < s->nkeys; k++)
    if (given_[k] && isnan(keys[k])) {
      snprintf(out->message, sizeof out->message, "%s: not a number", s->keys[k].name);
      return TB_VERIFY_EINVAL;
    }
  const keyset ks = {s, keys, given_};
  if (given(&ks, "altitude") && given(&ks, "radius")) return failed(out, "give altitude or radius, not both");
  if (given(&ks, "amplitude_deg") && given(&ks, "amplitude"))
    return failed(out, "give amplitude_deg or amplitude, not both");
  for (int k = 0; k < s->nkeys; k++) {
    const tb_solution_key *key = &s->keys[k];
    if (!key->choices || !given_[k]) continue;
    int nchoices = 0;
    while (key->choices[nchoices]) nchoices++;
    if (!(keys[k] >= 0 && keys[k] < nchoices && keys[k] == floor(keys[k]))) {
      snprintf(out->message, sizeof out->message, "%s: the index of one of its choices, 0 to %d", key->name,
               nchoices - 1);
      return TB_VERIFY_EINVAL;
    }
  }
  if (key_index(s, "mu") >= 0) {
    /* an orbit: about a planet, above its surface */
    const double mu = K(&ks, "mu"), Re = K(&ks, "Re"), R = radius_of(&ks);
    if (!(mu > 0 && isfinite(mu) && Re > 0 && isfinite(Re)))
      return failed(out, "mu and Re must be positive and finite");
    if (!(R > Re && isfinite(R))) return failed(out, "the orbit radius must be finite and above Re");
  }
  if (e->eval(&ks, out)) return TB_VERIFY_EINVAL;
  for (int i = 0; i < out->count; i++)
    for (int j = 0; j < out->outputs[i].n; j++)
      if (isnan(out->outputs[i].v[j])) {
        char msg[sizeof out->message];
        snprintf(msg, sizeof msg, "%s: no value for these keys (NaN)", out->outputs[i].name);
        out->count = 0;
        return failed(out, msg);
      }
  return TB_VERIFY_OK;
}

int tb_solution_keys_of_case(const tb_solution *s, const tb_case *c, double *keys, char *message, size_t length)
{
  const solution_entry *e = entry_of(s);
  const tb_case_spec *spec = tb_case_get(c);
  if (!e || !spec || !keys) {
    if (message && length) snprintf(message, length, "bad arguments");
    return TB_VERIFY_EINVAL;
  }
  for (int k = 0; k < s->nkeys; k++) keys[k] = NAN;
  char dummy[8];
  case_keys ck = {spec, s, keys, message && length ? message : dummy, message && length ? length : sizeof dummy};
  if (!e->from_case) return refuse(&ck, "is not evaluated from cases"), TB_VERIFY_ECASE;
  return e->from_case(&ck) ? TB_VERIFY_ECASE : TB_VERIFY_OK;
}

/* ---- expectations: "SOLUTION.OUTPUT[k]", "bead-model:...", "zero" ---- */

int tb_expectation_parse(const char *text, tb_expectation *x, char *why, size_t whylen)
{
  memset(x, 0, sizeof *x);
  if (!strcmp(text, "zero")) {
    x->zero = true;
    return 0;
  }
  if (!strcmp(text, "reference")) {
    x->reference = true;
    x->kind = TB_OUTPUT_SERIES;
    return 0;
  }
  /* a number: the case's own stated value (a distance to travel, a time) */
  char *num_end;
  const double num = strtod(text, &num_end);
  if (num_end != text && !*num_end && isfinite(num) && (isdigit((unsigned char)text[0]) || text[0] == '-' || text[0] == '+')) {
    x->constant = true;
    x->value = num;
    x->kind = TB_OUTPUT_OTHER;
    return 0;
  }
  const char *t = text;
  if (!strncmp(t, "bead-model:", 11)) {
    x->bead_model = true;
    t += 11;
  }
  const char *dot = strchr(t, '.');
  char name[64];
  if (!dot || (size_t)(dot - t) >= sizeof name) {
    snprintf(why, whylen, "'%s' is not SOLUTION.OUTPUT, SOLUTION.OUTPUT[k], bead-model:SOLUTION.OUTPUT[k], reference, "
             "zero or a number", text);
    return -1;
  }
  memcpy(name, t, (size_t)(dot - t));
  name[dot - t] = 0;
  x->solution = tb_solution_find(name);
  if (!x->solution) {
    snprintf(why, whylen, "'%s' is not an analytic solution (see 'tetherbench list')", name);
    return -1;
  }
  const char *out = dot + 1, *br = strchr(out, '[');
  char oname[64];
  const size_t on = br ? (size_t)(br - out) : strlen(out);
  if (on == 0 || on >= sizeof oname) {
    snprintf(why, whylen, "'%s': name an output of %s", text, name);
    return -1;
  }
  memcpy(oname, out, on);
  oname[on] = 0;
  x->output = -1;
  for (int i = 0; i < x->solution->noutputs; i++)
    if (!strcmp(x->solution->outputs[i].name, oname)) x->output = i;
  if (x->output < 0) {
    char list[256] = "";
    for (int i = 0; i < x->solution->noutputs; i++) {
      strncat(list, i ? ", " : "", sizeof list - strlen(list) - 1);
      strncat(list, x->solution->outputs[i].name, sizeof list - strlen(list) - 1);
    }
    snprintf(why, whylen, "'%s' is not an output of %s (%s)", oname, name, list);
    return -1;
  }
  const tb_solution_output *o = &x->solution->outputs[x->output];
  x->index = 1;
  if (br) {
    char *end;
    const bool digit = br[1] >= '0' && br[1] <= '9'; /* no blank or sign */
    const long k = digit ? strtol(br + 1, &end, 10) : 0;
    if (!digit) end = (char *)br + 1;
    if (o->count != 0 || end == br + 1 || *end != ']' || end[1] || k < 1 || k > TB_SOLUTION_MAX_VALUES) {
      snprintf(why, whylen, "'%s': %s", text,
               o->count ? "this output is a single value (no [k])" : "the index k is an integer from 1 to 64");
      return -1;
    }
    x->index = (int)k;
  } else if (o->count == 0) {
    snprintf(why, whylen, "'%s' is a list: name one entry as %s.%s[k], k from 1", text, name, oname);
    return -1;
  }
  x->kind = o->kind;
  if (x->bead_model && x->kind != TB_OUTPUT_FREQUENCY) {
    snprintf(why, whylen, "'%s': bead-model: takes a frequency", text);
    return -1;
  }
  return 0;
}

/* Evaluates a closed-form expectation for case c at time t (for series). */
int tb_expectation_value(const tb_expectation *x, const tb_case *c, double t, double *value, char *why, size_t whylen)
{
  if (x->zero || x->constant) {
    *value = x->zero ? 0 : x->value;
    return 0;
  }
  const tb_solution *s = x->solution;
  double keys[TB_SOLUTION_MAX_KEYS];
  unsigned char given_[TB_SOLUTION_MAX_KEYS];
  if (tb_solution_keys_of_case(s, c, keys, why, whylen)) return -1;
  for (int k = 0; k < s->nkeys; k++) given_[k] = !isnan(keys[k]);
  const int tk = key_index(s, "t");
  /* the crawl laws' t runs from the crawl's start */
  const solution_entry *e = entry_of(s);
  const bool crawl = e && (e->from_case == case_re || e->from_case == case_mht || e->from_case == case_mimcl);
  if (tk >= 0) keys[tk] = crawl ? t - tb_case_get(c)->crawl.start : t, given_[tk] = 1;
  const int mk = key_index(s, "modes");
  if (mk >= 0) keys[mk] = x->index, given_[mk] = 1;
  tb_solution_result r;
  if (tb_solution_evaluate(s, keys, given_, &r)) {
    snprintf(why, whylen, "%s", r.message);
    return -1;
  }
  const char *oname = s->outputs[x->output].name;
  for (int i = 0; i < r.count; i++)
    if (!strcmp(r.outputs[i].name, oname)) {
      if (x->index > r.outputs[i].n) break;
      *value = r.outputs[i].v[x->index - 1];
      return 0;
    }
  snprintf(why, whylen, "%s gives no %s for this case", s->name, oname);
  return -1;
}

/* ---- measures ---- */

enum { NEEDS_SIGNAL, NEEDS_STATE };

typedef struct {
  const char *name;
  int column;          /* NEEDS_SIGNAL: a record column; NEEDS_STATE: column "state" */
  unsigned kinds;      /* accepted output kinds (bit per tb_output_kind) */
  bool zero;           /* accepts "zero" */
  bool constant;       /* accepts a number (and nothing else but zero) */
  const char *hint;    /* what usually makes it fail */
} measure_entry;

#define KIND(k) (1u << (k))

static const measure_entry measures[TB_MEASURE_COUNT] = {
  [TB_MEASURE_FREQUENCY] = {"frequency", NEEDS_SIGNAL, KIND(TB_OUTPUT_FREQUENCY), false, false,
                            "the simulated restoring forces differ from the case's physics (compare mu, the orbit radius, "
                            "masses and EA with 'tetherbench show CASE'), or the record is too short or too coarse to "
                            "resolve the line"},
  [TB_MEASURE_AMPLITUDE] = {"amplitude", NEEDS_SIGNAL, KIND(TB_OUTPUT_ANGLE), false, false,
                            "the forcing or the initial state differs from the case's (initial angles and rates, the "
                            "CM's starting velocity: docs/cases.md, 'Initial state')"},
  [TB_MEASURE_MAX_DEVIATION] = {"max-deviation", NEEDS_SIGNAL, KIND(TB_OUTPUT_SERIES), false, false,
                                "the history departs from the analytic one: a different initial state (docs/cases.md, "
                                "'Initial state') or coupling terms missing from the dynamics"},
  [TB_MEASURE_MAX_OUT_OF_PLANE] = {"max-out-of-plane", NEEDS_STATE, KIND(TB_OUTPUT_LENGTH), true, false,
                                   "a force across the invariant plane: a zonal term with the wrong symmetry, a pole or "
                                   "frame tilted by rounding, or out-of-plane velocity in the initial state"},
  [TB_MEASURE_ENERGY_DRIFT] = {"energy-drift", NEEDS_STATE, 0, true, false,
                               "energy is not conserved beyond integration error: forces not derived from the case's "
                               "potential (mu, J2 as written in the case), dissipation, or too loose a tolerance"},
  [TB_MEASURE_AXIAL_MOMENTUM_DRIFT] = {"axial-momentum-drift", NEEDS_STATE, 0, true, false,
                                       "a torque about the planet's axis: a non-axisymmetric force, tether forces that "
                                       "are not equal, opposite and along the line, or too loose a tolerance"},
  [TB_MEASURE_JACOBI_DRIFT] = {"jacobi-drift", NEEDS_STATE, 0, true, false,
                               "the tether's own dynamics do not conserve the Jacobi integral: a wrong gravity-gradient, "
                               "centrifugal or Coriolis term, or relative velocities integrated inaccurately"},
  [TB_MEASURE_ENERGY_INCREASE] = {"energy-increase", NEEDS_STATE, 0, true, false,
                                  "energy rose between rows of a dissipative run: negative damping, or integration error "
                                  "above the dissipation per row"},
  [TB_MEASURE_DECAY_RATE] = {"decay-rate", NEEDS_SIGNAL, KIND(TB_OUTPUT_RATE), false, false,
                             "the damping differs from the case's Kelvin-Voigt law T = EA e + c e' (c in N s), or the "
                             "record's two halves do not show the same line"},
  [TB_MEASURE_PEAK] = {"peak", NEEDS_SIGNAL, KIND(TB_OUTPUT_SERIES), false, false,
                       "the largest value differs from the reference's: the energy exchanged between the modes (a "
                       "tension peak: EA, the masses, the initial stretch) differs from the case's"},
  [TB_MEASURE_PEAK_TIME] = {"peak-time", NEEDS_SIGNAL, KIND(TB_OUTPUT_SERIES), false, false,
                            "the largest value comes at another time than the reference's: the phases of the modes "
                            "drift (frequencies: mu, EA, the masses), or another peak of nearly the same height won"},
  [TB_MEASURE_MEAN_CHANGE] = {"mean-change", NEEDS_SIGNAL, 0, false, true,
                              "the column's settled change differs from the case's stated value: the command, the "
                              "elastic stretch (EA, the masses) or the mean motion over the window differ"},
  [TB_MEASURE_MAX_CHANGE] = {"max-change", NEEDS_SIGNAL, 0, true, false,
                             "the column changed by more than the bound: the disturbance (the crawl's reaction, the "
                             "masses, EA) is larger than the case's physics gives"},
  [TB_MEASURE_BAND_AMPLITUDE] = {"band-amplitude", NEEDS_SIGNAL, 0, true, false,
                                 "the oscillation in the band is not of the size the case's physics gives: a mode "
                                 "excited (or not) by the control law, its frequency (EA, the masses) or its coupling "
                                 "(Coriolis, the crawl's reaction) differs"},
  [TB_MEASURE_CROSSING_TIME] = {"crossing-time", NEEDS_SIGNAL, 0, false, true,
                                "the column reaches its level at another time: the control law's timing (its delay, "
                                "time constant or start) differs from the case's"},
  [TB_MEASURE_MEAN] = {"mean", NEEDS_SIGNAL, 0, false, true,
                       "the column's time mean over the window differs from the case's stated value: the forces "
                       "that set it (the gravity gradient with J2, the equilibrium's stretch, the masses) differ"},
  [TB_MEASURE_SLOPE] = {"slope", NEEDS_SIGNAL, 0, false, true,
                        "the column does not follow the other as the case's physics says: the coefficient that "
                        "couples them (e.g. the thermal expansion, its sign) differs"},
  [TB_MEASURE_BAND_JUMP] = {"band-jump", NEEDS_SIGNAL, 0, true, false,
                            "the oscillation in the band is not kicked as the case's physics says at the window's "
                            "middle: an abrupt change of the forcing there (a terminator crossing) missing, smoothed, "
                            "or one where there is none"},
  [TB_MEASURE_SLACK_INTERVALS] = {"slack-intervals", NEEDS_SIGNAL, KIND(TB_OUTPUT_SERIES), false, false,
                                  "the tether goes slack and taut at other times than the reference's: the bobbing's "
                                  "frequency (EA, the masses), the impulse, or the tension-only law (a tether that "
                                  "pushes never goes slack)"},
};

const char *tb_measure_name(tb_measure m)
{
  return (unsigned)m < TB_MEASURE_COUNT ? measures[m].name : "unknown";
}

int tb_measure_parse(const char *name)
{
  for (int i = 0; i < TB_MEASURE_COUNT; i++)
    if (!strcmp(measures[i].name, name)) return i;
  return -1;
}

const char *tb_measure_hint(tb_measure m) { return (unsigned)m < TB_MEASURE_COUNT ? measures[m].hint : ""; }

bool tb_measure_reads_state(tb_measure m) { return measures[m].column == NEEDS_STATE; }

/* Whether `column` is one the case's record has. */
static bool known_column(const tb_case_spec *c, const char *col)
{
  static const char *const cmq[] = {"rx", "ry", "rz", "vx", "vy", "vz", NULL};
  static const char *const bq[] = {"x", "y", "z", "vx", "vy", "vz", NULL};
  static const char *const sq[] = {"tension", "length", NULL};
  if (!strcmp(col, "line.theta") || !strcmp(col, "line.phi") || !strcmp(col, "line.bow_in") ||
      !strcmp(col, "line.bow_out"))
    return true;
  const char *dot = strrchr(col, '.');
  if (!dot) return false;
  char owner[2 * TB_NAME_MAX];
  const size_t n = (size_t)(dot - col);
  if (n >= sizeof owner) return false;
  memcpy(owner, col, n);
  owner[n] = 0;
  const char *q = dot + 1;
  bool body = false, segment = false;
  if (!strcmp(owner, "cm")) {
    for (int i = 0; cmq[i]; i++)
      if (!strcmp(q, cmq[i])) return true;
    return false;
  }
  for (int i = 0; i < c->nbodies; i++) body |= !strcmp(owner, c->bodies[i].name);
  for (int k = 0; k < c->nsegments; k++) {
    const tb_case_segment *s = &c->segments[k];
    if (!(s->mass > 0)) {
      segment |= !strcmp(owner, s->name);
      continue;
    }
    /* SEG.bK (beads) and SEG.sK (pieces) */
    const size_t ln = strlen(s->name);
    if (strncmp(owner, s->name, ln) || owner[ln] != '.' || (owner[ln + 1] != 'b' && owner[ln + 1] != 's')) continue;
    /* K as the record writes it: digits, no sign, blank or leading zero */
    const char *digits = owner + ln + 2;
    if (*digits < '1' || *digits > '9' || strspn(digits, "0123456789") != strlen(digits) || strlen(digits) > 6) continue;
    const long idx = strtol(digits, NULL, 10);
    const int pieces = c->nbodies == 0 ? s->beads - 1 : s->beads + 1;
    if (owner[ln + 1] == 'b' && idx <= s->beads) body = true;
    if (owner[ln + 1] == 's' && idx <= pieces) segment = true;
  }
  for (int i = 0; body && bq[i]; i++)
    if (!strcmp(q, bq[i])) return true;
  for (int i = 0; segment && sq[i]; i++)
    if (!strcmp(q, sq[i])) return true;
  /* a damped segment's damper force (massless: its own name) */
  for (int k = 0; k < c->nsegments; k++)
    if (c->segments[k].damper_stiffness > 0 && !strcmp(owner, c->segments[k].name) && !strcmp(q, "damper_force"))
      return true;
  /* A crawl's columns (docs/output-format.md, "Crawl columns"): every body's
   * specific tether force, the crawler's along its tether, the crawling
   * segments' controlled l0 and its rate. */
  if (c->crawl.active) {
    static const char *const fq[] = {"fx", "fy", "fz", NULL};
    static const char *const cq[] = {"f_along", "f_across", "f_normal", NULL};
    for (int i = 0; body && fq[i]; i++)
      if (!strcmp(q, fq[i])) return true;
    const int a = c->crawl.lengthens, b = c->crawl.shortens;
    if (a >= 0 && b >= 0) {
      const int crawler = a < b ? a + 1 : b + 1; /* body k + 1 is above segment k */
      for (int i = 0; cq[i]; i++)
        if (!strcmp(q, cq[i]) && !strcmp(owner, c->bodies[crawler].name)) return true;
    }
    for (int k = 0; k < c->nsegments; k++)
      if ((k == a || k == b || k == c->crawl.balances) && !strcmp(owner, c->segments[k].name) &&
          (!strcmp(q, "l0") || !strcmp(q, "l0_rate") || !strcmp(q, "length_rate") ||
           /* a massive one's whole length and its tension at the crawler (its pieces have their own) */
           (c->segments[k].mass > 0 && (!strcmp(q, "length") || !strcmp(q, "tension")))))
        return true;
    /* the CM feedback's length and error (crawl.feedback) */
    if (c->crawl.feedback_body >= 0 && !strcmp(owner, c->segments[c->crawl.balances].name) &&
        (!strcmp(q, "l0_feedback") || !strcmp(q, "cm_error")))
      return true;
    /* the interior bodies' deflections from the line through the end bodies */
    static const char *const dq[] = {"dev_in", "dev_out", "dev", NULL};
    for (int i = 1; i + 1 < c->nbodies; i++)
      for (int j = 0; dq[j]; j++)
        if (!strcmp(owner, c->bodies[i].name) && !strcmp(q, dq[j])) return true;
  }
  /* The environment's columns: B.drag, S.drag with drag, S.temperature
   * with the thermal model (massless segments: their own names). */
  if (c->environment.active) {
    for (int i = 0; c->environment.drag && i < c->nbodies; i++)
      if (!strcmp(owner, c->bodies[i].name) && !strcmp(q, "drag")) return true;
    for (int k = 0; k < c->nsegments; k++)
      if (!strcmp(owner, c->segments[k].name) &&
          ((c->environment.drag && !strcmp(q, "drag")) || (c->environment.thermal && !strcmp(q, "temperature"))))
        return true;
  }
  return false;
}

const char *tb_case_reference(const char *id) { return id ? tb_reference_text(id) : NULL; }

const char *tb_reference_text(const char *id)
{
  for (int i = 0; i < tb_builtin_reference_count; i++)
    if (!strcmp(tb_builtin_references[i].id, id)) return tb_builtin_references[i].text;
  return NULL;
}

int tb_check_validate(const tb_case_spec *c, const tb_check_spec *k, char *why, size_t whylen, const char **field)
{
  const measure_entry *m = &measures[k->measure];
  *field = "column";
  if (m->column == NEEDS_STATE && strcmp(k->column, "state") != 0) {
    snprintf(why, whylen, "%s reads the whole state: write column: state", m->name);
    return -1;
  }
  /* The crawl's control does work on the system, and the energy measures
   * take l0 from the case as a constant. */
  if (c->crawl.active && (k->measure == TB_MEASURE_ENERGY_DRIFT || k->measure == TB_MEASURE_JACOBI_DRIFT ||
                          k->measure == TB_MEASURE_ENERGY_INCREASE)) {
    *field = "measure";
    snprintf(why, whylen, "%s needs fixed unstretched lengths: the case's crawl does work on the system", m->name);
    return -1;
  }
  /* Drag and the thermal strain do work on the system too. */
  if (c->environment.active && (k->measure == TB_MEASURE_ENERGY_DRIFT || k->measure == TB_MEASURE_JACOBI_DRIFT ||
                                k->measure == TB_MEASURE_ENERGY_INCREASE ||
                                k->measure == TB_MEASURE_AXIAL_MOMENTUM_DRIFT)) {
    *field = "measure";
    snprintf(why, whylen, "%s needs a conservative system: the case's environment (drag, thermal strain) does work on "
             "it", m->name);
    return -1;
  }
  if (m->column == NEEDS_SIGNAL) {
    if (!strcmp(k->column, "state")) {
      snprintf(why, whylen, "%s reads one column of the record (e.g. line.theta), not the state", m->name);
      return -1;
    }
    if (k->measure == TB_MEASURE_SLOPE && !known_column(c, k->against)) {
      *field = "against";
      snprintf(why, whylen, "'%s' is not a column of this case's record", k->against);
      return -1;
    }
    if (!known_column(c, k->column)) {
      snprintf(why, whylen, "'%s' is not a column of this case's record (line.theta, line.phi, cm.rx.., BODY.x.., "
               "SEGMENT.length, SEGMENT.tension%s)", k->column,
               c->crawl.active ? "; with its crawl BODY.fx.., the crawler's BODY.f_along.., the crawling SEGMENT.l0, "
                                 "SEGMENT.l0_rate, SEGMENT.length_rate, an interior BODY.dev_in.." : "");
      return -1;
    }
  }
  *field = "expected";
  tb_expectation x;
  if (tb_expectation_parse(k->expected, &x, why, whylen)) return -1;
  if (x.zero ? !m->zero : x.constant ? !m->constant : !(m->kinds & KIND(x.kind))) {
    snprintf(why, whylen, "%s cannot compare with '%s'%s", m->name, k->expected,
             m->zero && !m->kinds ? " (it expects zero)" : "");
    return -1;
  }
  if (k->measure == TB_MEASURE_SLACK_INTERVALS) {
    const char *dot = strrchr(k->column, '.');
    if (!dot || strcmp(dot, ".tension")) {
      *field = "column";
      snprintf(why, whylen, "%s reads a segment's tension (SEGMENT.tension), not '%s'", m->name, k->column);
      return -1;
    }
  }
  if ((k->measure == TB_MEASURE_PEAK || k->measure == TB_MEASURE_PEAK_TIME ||
       k->measure == TB_MEASURE_SLACK_INTERVALS) && !x.reference) {
    snprintf(why, whylen, "%s compares with the case's reference output: write expected: reference", m->name);
    return -1;
  }
  if (x.constant && x.value == 0) {
    if (k->measure == TB_MEASURE_MEAN) snprintf(why, whylen, "%s against the number 0: its relative error is undefined", m->name);
    else snprintf(why, whylen, "%s against the number 0: write expected: zero (and the bound as the tolerance)", m->name);
    return -1;
  }
  if (x.reference || x.constant) {
    /* The reference itself is looked up when the check runs: `tetherbench
     * reference` must load the case to make it. */
  } else if (!x.zero) {
    /* The solution must apply to the case (checked once here, with the case's own keys). */
    tb_case tmp;
    memset(&tmp, 0, sizeof tmp);
    tmp.spec = *c;
    tmp.loaded = true;
    double keys[TB_SOLUTION_MAX_KEYS];
    char reason[200];
    if (tb_solution_keys_of_case(x.solution, &tmp, keys, reason, sizeof reason)) {
      snprintf(why, whylen, "%s %s", x.solution->name, reason);
      return -1;
    }
    if (x.bead_model && !the_massive_segment(c) && c->nbodies < 2) {
      snprintf(why, whylen, "bead-model: needs a system to linearise");
      return -1;
    }
  }
  /* A window within the run (the record need not go on past t_end). */
  if (!isnan(k->window[1]) && k->window[1] > c->run.t_end * (1 + 1e-12)) {
    *field = "window";
    snprintf(why, whylen, "the window ends at %g s, after the run's end (%g s)", k->window[1], c->run.t_end);
    return -1;
  }
  /* What the state measures need of the case. */
  *field = "measure";
  const bool energy = k->measure == TB_MEASURE_ENERGY_DRIFT || k->measure == TB_MEASURE_AXIAL_MOMENTUM_DRIFT ||
                      k->measure == TB_MEASURE_JACOBI_DRIFT || k->measure == TB_MEASURE_ENERGY_INCREASE;
  if (energy) {
    if (!massless(c) || c->nbodies < 2) {
      snprintf(why, whylen, "%s needs massless segments between bodies (a bead model's masses are not in the case)",
               m->name);
      return -1;
    }
    for (int i = 0; i < c->nbodies; i++)
      if (isinf(c->bodies[i].mass)) {
        snprintf(why, whylen, "%s needs finite masses", m->name);
        return -1;
      }
  }
  bool damped = false;
  for (int s = 0; s < c->nsegments; s++) damped |= c->segments[s].damping > 0 || c->segments[s].damper_stiffness > 0;
  if ((k->measure == TB_MEASURE_ENERGY_DRIFT || k->measure == TB_MEASURE_JACOBI_DRIFT) && damped) {
    snprintf(why, whylen, "%s: the case is damped, so energy is not conserved (use energy-increase)", m->name);
    return -1;
  }
  if (k->measure == TB_MEASURE_JACOBI_DRIFT && has_zonal(c) && c->inclination != 0) {
    snprintf(why, whylen, "jacobi-drift needs spherical gravity or an equatorial orbit (a zonal field turns an "
             "inclined orbit's plane)");
    return -1;
  }
  if (k->measure == TB_MEASURE_MAX_OUT_OF_PLANE && x.zero && c->gravity.J3 != 0) {
    snprintf(why, whylen, "max-out-of-plane against zero: J3 pulls the orbit off the equator (compare with "
             "j3-plane-offset.max)");
    return -1;
  }
  if (k->measure == TB_MEASURE_MAX_OUT_OF_PLANE && has_zonal(c) && c->inclination != 0) {
    snprintf(why, whylen, "max-out-of-plane needs spherical gravity or an equatorial orbit (a zonal field turns an "
             "inclined orbit's plane)");
    return -1;
  }
  return 0;
}

/* ---- negative controls ---- */

const char *tb_control_applies(const char *kind, tb_measure m)
{
  static const struct {
    const char *kind;
    unsigned measures;
  } controls[] = {
    {"frequency", 1u << TB_MEASURE_FREQUENCY | 1u << TB_MEASURE_PEAK_TIME | 1u << TB_MEASURE_CROSSING_TIME |
                      1u << TB_MEASURE_SLACK_INTERVALS},
    {"amplitude", 1u << TB_MEASURE_AMPLITUDE | 1u << TB_MEASURE_MAX_DEVIATION | 1u << TB_MEASURE_PEAK |
                      1u << TB_MEASURE_MEAN_CHANGE | 1u << TB_MEASURE_MAX_CHANGE | 1u << TB_MEASURE_BAND_AMPLITUDE |
                      1u << TB_MEASURE_MEAN | 1u << TB_MEASURE_SLOPE | 1u << TB_MEASURE_BAND_JUMP},
    {"velocity-drift", 1u << TB_MEASURE_ENERGY_DRIFT | 1u << TB_MEASURE_AXIAL_MOMENTUM_DRIFT |
                         1u << TB_MEASURE_JACOBI_DRIFT | 1u << TB_MEASURE_ENERGY_INCREASE},
    {"plane-offset", 1u << TB_MEASURE_MAX_OUT_OF_PLANE},
    {"decay", 1u << TB_MEASURE_DECAY_RATE},
    {"mu", ~0u},
  };
  for (size_t i = 0; i < sizeof controls / sizeof controls[0]; i++)
    if (!strcmp(kind, controls[i].kind))
      return controls[i].measures & (1u << m) ? NULL : "this kind of error is not what the measure sees";
  return "not one of frequency, amplitude, velocity-drift, plane-offset, decay, mu";
}
