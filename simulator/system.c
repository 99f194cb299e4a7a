/* The system builder, the relative equilibrium and the initial state. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_sf_legendre.h>

#include "system_impl.h"

int tb_fail(tb_system *sys, int status, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(sys->error, sizeof sys->error, fmt, ap);
  va_end(ap);
  return status;
}

static char *copy_string(const char *s)
{
  size_t n = strlen(s) + 1;
  char *c = malloc(n);
  if (c) memcpy(c, s, n);
  return c;
}

static bool valid_name(const char *s)
{
  if (!s || !*s) return false;
  for (; *s; s++) {
    char c = *s;
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
          c == '_' || c == '-' || c == '.'))
      return false;
  }
  return true;
}

tb_system *tb_system_create(void)
{
  tb_system *sys = calloc(1, sizeof *sys);
  if (!sys) return NULL;
  snprintf(sys->id, sizeof sys->id, "unnamed");
  sys->gravity = (tb_gravity_model){.mu = 3.986004418e14, .Re = 6378137.0};
  sys->orbit = (tb_orbit){.radius = 6378137.0 + 300e3};
  return sys;
}

static void unprepare(tb_system *sys)
{
  free(sys->eq_length);
  free(sys->y0);
  free(sys->eq_offset);
  sys->eq_offset = NULL;
  free(sys->body_blocks);
  free(sys->segment_blocks);
  tb_pattern_free(&sys->pattern);
  sys->eq_length = sys->y0 = NULL;
  sys->body_blocks = NULL;
  sys->segment_blocks = NULL;
  sys->prepared = false;
}

void tb_system_free(tb_system *sys)
{
  if (!sys) return;
  unprepare(sys);
  for (int i = 0; i < sys->nbodies; i++) free(sys->bodies[i].name);
  for (int i = 0; i < sys->nsegments; i++) free(sys->segments[i].name);
  free(sys->bodies);
  free(sys->segments);
  free(sys);
}

const char *tb_system_error(const tb_system *sys) { return sys ? sys->error : "no system"; }

int tb_system_set_id(tb_system *sys, const char *id)
{
  if (!id || strlen(id) >= sizeof sys->id) return tb_fail(sys, TB_SIM_EINVAL, "id: missing or too long");
  snprintf(sys->id, sizeof sys->id, "%s", id);
  return TB_SIM_OK;
}

int tb_system_set_gravity(tb_system *sys, const tb_gravity *g)
{
  if (!(g->mu > 0) || !isfinite(g->mu)) return tb_fail(sys, TB_SIM_EINVAL, "gravity: mu must be positive");
  if (!(g->Re > 0) || !isfinite(g->Re)) return tb_fail(sys, TB_SIM_EINVAL, "gravity: Re must be positive");
  if (!isfinite(g->J2) || !isfinite(g->J3) || !isfinite(g->J4))
    return tb_fail(sys, TB_SIM_EINVAL, "gravity: J2, J3, J4 must be finite");
  unprepare(sys);
  sys->gravity = (tb_gravity_model){g->mu, g->Re, g->J2, g->J3, g->J4, {0, 0, 1}};
  return TB_SIM_OK;
}

int tb_system_set_orbit(tb_system *sys, const tb_orbit *o)
{
  if (!(o->radius > sys->gravity.Re) || !isfinite(o->radius))
    return tb_fail(sys, TB_SIM_EINVAL, "orbit: radius %g m is not above the planet's surface", o->radius);
  if (!(o->eccentricity >= 0 && o->eccentricity < 1))
    return tb_fail(sys, TB_SIM_EINVAL, "orbit: eccentricity must be in [0, 1)");
  if (!isfinite(o->inclination)) return tb_fail(sys, TB_SIM_EINVAL, "orbit: inclination must be finite");
  unprepare(sys);
  sys->orbit = *o;
  return TB_SIM_OK;
}

int tb_system_set_attitude(tb_system *sys, const tb_attitude *a)
{
  if (!isfinite(a->theta) || !isfinite(a->phi) || !isfinite(a->theta_rate) || !isfinite(a->phi_rate) ||
      !isfinite(a->stretch))
    return tb_fail(sys, TB_SIM_EINVAL, "initial: angles, rates and stretch must be finite");
  if (fabs(a->phi) >= M_PI / 2) return tb_fail(sys, TB_SIM_EINVAL, "initial: |phi| must be below 90 deg");
  unprepare(sys);
  sys->attitude = *a;
  return TB_SIM_OK;
}

int tb_system_set_ring(tb_system *sys, tb_ring_direction direction, int count, const double *coeffs)
{
  if (direction < TB_RING_LONGITUDINAL || direction > TB_RING_OUT_OF_PLANE)
    return tb_fail(sys, TB_SIM_EINVAL, "ring: unknown direction");
  if (count < 0 || count > TB_RING_MAX_TERMS)
    return tb_fail(sys, TB_SIM_EINVAL, "ring: 0 to %d Legendre terms", TB_RING_MAX_TERMS);
  for (int k = 0; k < count; k++)
    if (!isfinite(coeffs[k])) return tb_fail(sys, TB_SIM_EINVAL, "ring: coefficients must be finite");
  unprepare(sys);
  sys->ring_direction = direction;
  sys->ring_terms = count;
  for (int k = 0; k < count; k++) sys->ring[k] = coeffs[k];
  return TB_SIM_OK;
}

int tb_system_add_body(tb_system *sys, const char *name, double mass)
{
  if (!valid_name(name)) return tb_fail(sys, TB_SIM_EINVAL, "body: name must be letters, digits, '_', '-' or '.'");
  if (!(mass > 0)) return tb_fail(sys, TB_SIM_EINVAL, "%s: mass must be positive", name);
  for (int i = 0; i < sys->nbodies; i++)
    if (!strcmp(sys->bodies[i].name, name)) return tb_fail(sys, TB_SIM_EINVAL, "%s: duplicate body name", name);
  if (sys->nbodies == sys->cap_bodies) {
    int cap = sys->cap_bodies ? 2 * sys->cap_bodies : 8;
    tb_body *b = realloc(sys->bodies, (size_t)cap * sizeof *b);
    if (!b) return tb_fail(sys, TB_SIM_ENOMEM, "out of memory");
    sys->bodies = b;
    sys->cap_bodies = cap;
  }
  char *copy = copy_string(name);
  if (!copy) return tb_fail(sys, TB_SIM_ENOMEM, "out of memory");
  unprepare(sys);
  sys->bodies[sys->nbodies] = (tb_body){copy, mass, isinf(mass) ? 0.0 : 1.0 / mass};
  return sys->nbodies++;
}

int tb_system_add_segment(tb_system *sys, const char *name, int lower, double length, double EA,
                          double damping)
{
  if (!valid_name(name)) return tb_fail(sys, TB_SIM_EINVAL, "segment: name must be letters, digits, '_', '-' or '.'");
  if (lower < 0 || lower + 1 >= sys->nbodies)
    return tb_fail(sys, TB_SIM_EINVAL, "%s: needs bodies %d and %d to exist", name, lower, lower + 1);
  if (!(length > 0) || !isfinite(length)) return tb_fail(sys, TB_SIM_EINVAL, "%s: length must be positive", name);
  if (!(EA > 0) || !isfinite(EA)) return tb_fail(sys, TB_SIM_EINVAL, "%s: EA must be positive and finite", name);
  if (!(damping >= 0) || !isfinite(damping)) return tb_fail(sys, TB_SIM_EINVAL, "%s: damping must be >= 0", name);
  for (int i = 0; i < sys->nsegments; i++) {
    if (!strcmp(sys->segments[i].name, name)) return tb_fail(sys, TB_SIM_EINVAL, "%s: duplicate segment name", name);
    if (sys->segments[i].lower == lower)
      return tb_fail(sys, TB_SIM_EINVAL, "%s: bodies %s and %s are already joined", name,
                     sys->bodies[lower].name, sys->bodies[lower + 1].name);
  }
  if (sys->nsegments == sys->cap_segments) {
    int cap = sys->cap_segments ? 2 * sys->cap_segments : 8;
    tb_segment *s = realloc(sys->segments, (size_t)cap * sizeof *s);
    if (!s) return tb_fail(sys, TB_SIM_ENOMEM, "out of memory");
    sys->segments = s;
    sys->cap_segments = cap;
  }
  char *copy = copy_string(name);
  if (!copy) return tb_fail(sys, TB_SIM_ENOMEM, "out of memory");
  unprepare(sys);
  sys->segments[sys->nsegments] = (tb_segment){copy, lower, lower + 1, length, EA, damping};
  return sys->nsegments++;
}

int tb_system_body_count(const tb_system *sys) { return sys->nbodies; }
int tb_system_segment_count(const tb_system *sys) { return sys->nsegments; }
int tb_system_state_size(const tb_system *sys) { return state_size(sys); }
double tb_system_orbit_rate(const tb_system *sys) { return sys->prepared ? sys->orbit_rate : NAN; }

double tb_system_equilibrium_length(const tb_system *sys, int k)
{
  if (!sys->prepared || k < 0 || k >= sys->nsegments) return NAN;
  return sys->eq_length[k];
}

bool tb_segment_tension_rw(const tb_segment *s, const double r[3], const double w[3], double stretch,
                           double u[3], double *l, double *T)
{
  *l = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  for (int i = 0; i < 3; i++) u[i] = r[i] / *l;
  *T = 0.0;
  if (!(stretch > 0)) return false; /* slack: a tether does not push */
  const double strain = stretch / s->length;
  const double rate = (u[0] * w[0] + u[1] * w[1] + u[2] * w[2]) / s->length;
  const double T_ = s->EA * strain + s->damping * rate;
  if (T_ <= 0) return false;
  *T = T_;
  return true;
}

bool tb_segment_tension(const tb_segment *s, const double *da, const double *va, const double *db,
                        const double *vb, double u[3], double *l, double *T)
{
  const double r[3] = {db[0] - da[0], db[1] - da[1], db[2] - da[2]};
  const double w[3] = {vb[0] - va[0], vb[1] - va[1], vb[2] - va[2]};
  return tb_segment_tension_rw(s, r, w, sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) - s->length, u, l, T);
}

/* Index of the segment joining upper_body to the body below it; prepare has
 * checked that each consecutive pair has exactly one. */
static int segment_below(const tb_system *sys, int upper_body)
{
  for (int k = 0; k < sys->nsegments; k++)
    if (sys->segments[k].upper == upper_body) return k;
  return 0;
}

/*
 * Relative equilibrium: the chain stretched along the local vertical, every
 * body on a circular orbit of the same rate n. With x_i the radial offsets
 * from the CM, the net outward specific force besides tension is
 * f_i = t_i + n^2 x_i - <t>, t_i the radial tidal acceleration at x_i and <t>
 * its mass average (this is n^2 R - g(R) exactly, formed without cancelling
 * two 9 m/s^2 terms). Tensions follow from the free end, lengths from the
 * tensions; the fixed point converges at a rate ~ 3 n^2 m / k per pass.
 * The stretch is that of the tilted attitude (see kappa below); the chain
 * is then laid along the tilted line by tb_system_prepare.
 */
static int solve_equilibrium(tb_system *sys, double *x)
{
  const int nb = sys->nbodies, ns = sys->nsegments;
  const double R = sys->orbit.radius;
  const double Rv[3] = {R, 0, 0};
  double g0v[3];
  tb_gravity_accel(&sys->gravity, Rv, g0v);
  const double g0 = -g0v[0];
  int ninf = 0, inf_body = -1;
  for (int i = 0; i < nb; i++)
    if (sys->bodies[i].inv_mass == 0) {
      ninf++;
      inf_body = i;
    }
  if (ninf > 1) return tb_fail(sys, TB_SIM_EINVAL, "at most one body may have infinite mass");
  if (ninf && inf_body != 0 && inf_body != nb - 1)
    return tb_fail(sys, TB_SIM_EINVAL, "%s: only an end body may have infinite mass", sys->bodies[inf_body].name);
  double *t = malloc((size_t)nb * sizeof *t), *s = malloc((size_t)nb * sizeof *s);
  if (!t || !s) {
    free(t);
    free(s);
    return tb_fail(sys, TB_SIM_ENOMEM, "out of memory");
  }
  for (int k = 0; k < ns; k++) sys->eq_length[k] = sys->segments[k].length;
  int status = tb_fail(sys, TB_SIM_EEQUILIBRIUM, "equilibrium: no convergence in 2000 passes (tether too soft?)");
  double n2 = g0 / R;
  for (int pass = 0; pass < 2000; pass++) {
    /* Positions along the vertical, CM (or the infinite mass) at 0. */
    s[0] = 0.0;
    for (int i = 1; i < nb; i++) {
      const int k = segment_below(sys, i);
      s[i] = s[i - 1] + sys->eq_length[k];
    }
    double c = 0.0, W = 0.0;
    for (int i = 0; i < nb; i++) {
      double w = ninf ? (i == inf_body) : sys->bodies[i].mass;
      c += w * s[i];
      W += w;
    }
    c /= W;
    double tmean = 0.0, rmean = 0.0;
    for (int i = 0; i < nb; i++) {
      x[i] = s[i] - c;
      double dv[3] = {x[i], 0, 0}, a[3];
      tb_gravity_tidal(&sys->gravity, Rv, dv, a);
      t[i] = a[0];
      double w = ninf ? (i == inf_body) : sys->bodies[i].mass;
      tmean += w * t[i] / W;
      rmean += w * x[i] / W;
    }
    n2 = (g0 - tmean) / (R + rmean);
    sys->n2_excess = -(tmean * R + g0 * rmean) / (R * (R + rmean)); /* n2 - g0/R, no cancellation */
    /* Tilted start: the along-line specific force per unit length of a
     * rigid line at (theta, phi) with the given rates, kappa, over its value
     * on the vertical at rest, scales the tensions so that the longitudinal
     * mode starts at rest (quasi-static stretch). */
    const tb_attitude *at = &sys->attitude;
    const double w = sqrt(n2 * (1.0 + sys->orbit.eccentricity)), cp = cos(at->phi), ct = cos(at->theta);
    const double kappa = at->phi_rate * at->phi_rate + cp * cp * (at->theta_rate + w) * (at->theta_rate + w) +
                         n2 * (3.0 * cp * cp * ct * ct - 1.0);
    const double scale = kappa / (w * w + 2.0 * n2);
    double change = 0.0;
    /* Tensions summed from the end that has no infinite mass. */
    bool from_top = !(ninf && inf_body == nb - 1);
    double sum = 0.0;
    for (int step = 0; step < nb - 1; step++) {
      int i = from_top ? nb - 1 - step : step;      /* body whose force is added */
      double f = scale * (t[i] + n2 * x[i] - tmean);
      sum += sys->bodies[i].mass * f;
      const int k = segment_below(sys, from_top ? i : i + 1);
      double T = from_top ? sum : -sum;
      if (!(T > 0))
        return free(t), free(s),
               tb_fail(sys, TB_SIM_EEQUILIBRIUM, "equilibrium: segment %s would be compressed on the vertical",
                       sys->segments[k].name);
      double l = sys->segments[k].length * (1.0 + T / sys->segments[k].EA);
      change = fmax(change, fabs(l - sys->eq_length[k]) / l);
      sys->eq_length[k] = l;
    }
    if (change <= 4e-16) {
      status = TB_SIM_OK;
      break;
    }
  }
  sys->orbit_rate = sqrt(n2);
  free(t);
  free(s);
  return status;
}

int tb_system_prepare(tb_system *sys)
{
  if (sys->prepared) return TB_SIM_OK;
  const int nb = sys->nbodies, ns = sys->nsegments;
  if (nb < 2) return tb_fail(sys, TB_SIM_EINVAL, "the system needs at least two bodies");
  if (ns != nb - 1) return tb_fail(sys, TB_SIM_EINVAL, "every pair of consecutive bodies needs one segment (%d bodies, %d segments)", nb, ns);
  sys->eq_length = calloc((size_t)ns, sizeof *sys->eq_length);
  sys->y0 = calloc((size_t)state_size(sys), sizeof *sys->y0);
  double *x = calloc((size_t)nb, sizeof *x);
  if (!sys->eq_length || !sys->y0 || !x) {
    free(x);
    unprepare(sys);
    return tb_fail(sys, TB_SIM_ENOMEM, "out of memory");
  }
  const double inc = sys->orbit.inclination;
  sys->gravity.pole[0] = 0;
  sys->gravity.pole[1] = sin(inc);
  sys->gravity.pole[2] = cos(inc);
  int status = solve_equilibrium(sys, x);
  if (status == TB_SIM_OK) status = tb_pattern_build(sys);
  if (status != TB_SIM_OK) {
    free(x);
    unprepare(sys);
    return status;
  }
  sys->length_scale = x[nb - 1] - x[0];
  sys->eq_offset = malloc((size_t)nb * sizeof *sys->eq_offset);
  if (!sys->eq_offset) {
    free(x);
    unprepare(sys);
    return tb_fail(sys, TB_SIM_ENOMEM, "out of memory");
  }
  memcpy(sys->eq_offset, x, (size_t)nb * sizeof *x);
  {
    const double Rv[3] = {sys->orbit.radius, 0, 0};
    double a[3];
    tb_gravity_accel(&sys->gravity, Rv, a);
    sys->node_zonal = a[0] + sys->gravity.mu / (sys->orbit.radius * sys->orbit.radius);
  }
  /* A ringing start: the chain stretched about its CM, each segment in
   * proportion to its length. */
  const double ring = 1.0 + sys->attitude.stretch / sys->length_scale;
  if (!(ring > 0)) {
    free(x);
    unprepare(sys);
    return tb_fail(sys, TB_SIM_EINVAL, "initial: stretch would fold the tether");
  }
  for (int i = 0; i < nb; i++) x[i] *= ring;
  /* The Legendre ring's displacement of every body. A lateral one keeps
   * every segment's length: the along-line positions close up by
   * l - sqrt(l^2 - du^2), so that the tensions, and the longitudinal modes,
   * are not disturbed at second order. */
  double *u = calloc((size_t)nb, sizeof *u);
  if (!u) {
    free(x);
    unprepare(sys);
    return tb_fail(sys, TB_SIM_ENOMEM, "out of memory");
  }
  for (int i = 0; sys->ring_terms > 0 && i < nb; i++) {
    const double sh = fmin(1.0, fmax(-1.0, 2.0 * (x[i] - x[0]) / (x[nb - 1] - x[0]) - 1.0));
    for (int k = 0; k < sys->ring_terms; k++) u[i] += sys->ring[k] * gsl_sf_legendre_Pl(k, sh);
  }
  if (sys->ring_terms > 0 && sys->ring_direction != TB_RING_LONGITUDINAL) {
    double shift = 0, W = 0, prev = x[0];
    for (int i = 1; i < nb; i++) {
      const double dx = x[i] - prev, du = u[i] - u[i - 1];
      prev = x[i];
      x[i] = x[i - 1] + sqrt(dx * dx - du * du);
    }
    for (int i = 0; i < nb; i++) {
      const double w = sys->bodies[i].inv_mass == 0 ? 1e300 : sys->bodies[i].mass;
      shift += w * (x[i] - sys->eq_offset[i] * ring);
      W += w;
    }
    for (int i = 0; i < nb; i++) x[i] -= shift / W; /* the CM stays put */
  }

  /* The computation's frame is that of the initial orbit: x to the
   * ascending node (where the CM starts), z along the orbit normal. Motion in
   * the orbit plane then has z = 0 exactly, not to the round-off of
   * 6.7e6 m coordinates; the planet's pole is tilted by the inclination. */
  const double R = sys->orbit.radius, n = sys->orbit_rate;
  const double ex[3] = {1, 0, 0}, ey[3] = {0, 1, 0}, ez[3] = {0, 0, 1};
  /* At perigee the speed is sqrt(1 + e) times the circular one. */
  const double V = n * R * sqrt(1.0 + sys->orbit.eccentricity);
  sys->frame_rate = V / R;
  const tb_attitude *a = &sys->attitude;
  const double ct = cos(a->theta), st = sin(a->theta), cp = cos(a->phi), sp = sin(a->phi);
  double e[3], edot[3];
  for (int j = 0; j < 3; j++) {
    e[j] = cp * ct * ex[j] + cp * st * ey[j] + sp * ez[j];
    edot[j] = a->theta_rate * cp * (-st * ex[j] + ct * ey[j]) +
              a->phi_rate * (-sp * ct * ex[j] - sp * st * ey[j] + cp * ez[j]);
  }
  /* Each body's offset from the reference point and its velocity (the CM's
   * departure from the reference circle's speed, the attitude rates, the
   * frame's rotation), less the reference configuration at t = 0. */
  double dmax = 0;
  for (int i = 0; i < nb; i++) {
    double *q = sys->y0 + body_offset(i);
    double d[3], v[3];
    for (int j = 0; j < 3; j++) d[j] = x[i] * e[j];
    if (sys->ring_terms > 0) {
      /* Directions: along the line, across it in the plane, normal to both. */
      const double across[3] = {-st, ct, 0};
      const double normal[3] = {e[1] * across[2] - e[2] * across[1], e[2] * across[0] - e[0] * across[2],
                                e[0] * across[1] - e[1] * across[0]};
      const double *dir = sys->ring_direction == TB_RING_LONGITUDINAL ? e
                          : sys->ring_direction == TB_RING_IN_PLANE   ? across
                                                                      : normal;
      for (int j = 0; j < 3; j++) d[j] += u[i] * dir[j];
    }
    const double w = sys->frame_rate;
    const double wxd[3] = {-w * d[1], w * d[0], 0};
    for (int j = 0; j < 3; j++) v[j] = (V - n * R) * ey[j] + x[i] * edot[j] + wxd[j];
    const double c = sys->eq_offset[i];
    q[0] = d[0] - c, q[1] = d[1], q[2] = d[2];
    q[3] = v[0], q[4] = v[1] - n * c, q[5] = v[2];
    dmax = fmax(dmax, fmax(fabs(q[0]), fmax(fabs(q[1]), fabs(q[2]))));
  }
  /* Offsets are integrated to rtol of the initial departure, or of 1e-6 of
   * the tether's length when the start is the equilibrium itself. */
  sys->atol_length = fmax(dmax, 1e-6 * sys->length_scale);
  free(u);
  free(x);
  sys->prepared = true;
  return TB_SIM_OK;
}

int tb_system_initial_state(tb_system *sys, double *y)
{
  int status = tb_system_prepare(sys);
  if (status != TB_SIM_OK) return status;
  memcpy(y, sys->y0, (size_t)state_size(sys) * sizeof *y);
  return TB_SIM_OK;
}

double tb_gravity_potential_at(const tb_gravity *g, const double r[3])
{
  const tb_gravity_model m = {g->mu, g->Re, g->J2, g->J3, g->J4, {0, 0, 1}};
  return tb_gravity_potential(&m, r);
}

void tb_gravity_acceleration_at(const tb_gravity *g, const double r[3], double a[3])
{
  const tb_gravity_model m = {g->mu, g->Re, g->J2, g->J3, g->J4, {0, 0, 1}};
  tb_gravity_accel(&m, r, a);
}

const char *tb_integrator_name(tb_integrator integrator)
{
  switch (integrator) {
  case TB_INTEGRATOR_BDF: return "bdf";
  case TB_INTEGRATOR_ADAMS: return "adams";
  case TB_INTEGRATOR_ERK: return "erk";
  }
  return "unknown";
}

int tb_integrator_parse(const char *name)
{
  for (int i = 0; i <= TB_INTEGRATOR_ERK; i++)
    if (!strcmp(name, tb_integrator_name((tb_integrator)i))) return i;
  return -1;
}
