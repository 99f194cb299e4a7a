/*
 * system.c - the tb_system handle: the builder and its validation, the
 * messages, tb_system_prepare (the relative equilibrium through
 * equilibrium.c, the Jacobian pattern through dynamics.c, the initial state)
 * and the internal entry points of tb_simulator_internal.h.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_sf_legendre.h>

#include "system_impl.h"
#include "tb_simulator_internal.h"

/* ---- messages ---- */

static const char no_memory_message[] = "out of memory (while formatting a message)";

void tb_clear_error(tb_system *sys)
{
  free(sys->error);
  sys->error = NULL;
  sys->error_fixed = NULL;
  sys->error_body = sys->error_segment = -1;
}

int tb_fail(tb_system *sys, int status, int body, int segment, const char *fmt, ...)
{
  /* Formatted into an exact-size buffer: messages hold paths of any length. */
  va_list ap;
  va_start(ap, fmt);
  const int n = vsnprintf(NULL, 0, fmt, ap);
  va_end(ap);
  char *text = n >= 0 ? malloc((size_t)n + 1) : NULL;
  if (text) {
    va_start(ap, fmt);
    vsnprintf(text, (size_t)n + 1, fmt, ap);
    va_end(ap);
  }
  free(sys->error);
  sys->error = text;
  sys->error_fixed = text ? NULL : no_memory_message;
  sys->error_body = body;
  sys->error_segment = segment;
  return status;
}

const char *tb_system_error(const tb_system *sys)
{
  if (!sys) return "no system (NULL tb_system)";
  return sys->error ? sys->error : sys->error_fixed ? sys->error_fixed : "";
}

int tb_system_error_body(const tb_system *sys) { return sys ? sys->error_body : -1; }
int tb_system_error_segment(const tb_system *sys) { return sys ? sys->error_segment : -1; }

int tb_fail_equilibrium(tb_system *sys, int status, const struct tb_equilibrium_result *eq, const char *prefix)
{
  if (status == TB_SIM_ENOMEM) return tb_fail(sys, status, -1, -1, "out of memory");
  const int compressed = eq->compressed;
  if (compressed >= 0 && eq->scale <= 0)
    return tb_fail(sys, status, -1, compressed,
                   "%sequilibrium: at the initial attitude the gravity gradient pushes the line together (a line at "
                   "rest more than 54.7 deg from the vertical, or rates too low to hold it): segment %s would be "
                   "compressed", prefix, sys->segments[compressed].name);
  if (compressed >= 0)
    return tb_fail(sys, status, -1, compressed, "%sequilibrium: segment %s would be compressed on the vertical", prefix,
                   sys->segments[compressed].name);
  if (status == TB_SIM_EEQUILIBRIUM)
    return tb_fail(sys, status, -1, -1, "%sequilibrium: no convergence in 2000 passes (tether too soft?)", prefix);
  return tb_fail(sys, status, -1, -1, "%sequilibrium: the chain is not a valid one", prefix);
}

/* ---- names ---- */

static char *copy_string(const char *s)
{
  size_t n = strlen(s) + 1;
  char *c = malloc(n);
  if (c) memcpy(c, s, n);
  return c;
}

/* Letters, digits, '_', '-', '.', not starting with '.' (ids: also as a file
 * name, never a hidden one or "..", never a path). */
static bool valid_chars(const char *s)
{
  if (!s || !*s || *s == '.') return false;
  for (; *s; s++) {
    char c = *s;
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
          c == '.'))
      return false;
  }
  return true;
}

/* The output's own column prefixes: a body "cm" would write cm.vx twice. */
static bool reserved_name(const char *s) { return !strcmp(s, "t") || !strcmp(s, "cm") || !strcmp(s, "line"); }

/* Checks a body or segment name; what = "body" or "segment", index the one
 * it would have. */
static int check_name(tb_system *sys, const char *what, int index, const char *name)
{
  const bool body = what[0] == 'b';
  const int b = body ? index : -1, k = body ? -1 : index;
  if (!valid_chars(name))
    return tb_fail(sys, TB_SIM_EINVAL, b, k, "%s %d: name must be letters, digits, '_', '-' or '.', not starting with '.'",
                   what, index);
  if (reserved_name(name))
    return tb_fail(sys, TB_SIM_EINVAL, b, k, "%s %d: name '%s' is reserved (the output's columns t, cm.*, line.*)", what,
                   index, name);
  const int count = body ? sys->nbodies : sys->nsegments;
  for (int i = 0; i < count; i++)
    if (!strcmp(body ? sys->bodies[i].name : sys->segments[i].name, name))
      return tb_fail(sys, TB_SIM_EINVAL, b, k, "%s: duplicate %s name (%s %d has it)", name, what, what, i);
  return TB_SIM_OK;
}

/* ---- builder ---- */

tb_system *tb_system_create(void)
{
  tb_system *sys = calloc(1, sizeof *sys);
  if (!sys) return NULL;
  snprintf(sys->id, sizeof sys->id, "unnamed");
  sys->error_body = sys->error_segment = -1;
  sys->gravity = (tb_gravity){.mu = TB_EARTH_MU, .Re = TB_EARTH_RADIUS};
  sys->orbit = (tb_orbit){.radius = TB_EARTH_RADIUS + 300e3};
  sys->feedback.segment = -1;
  return sys;
}

void tb_unprepare(tb_system *sys)
{
  free(sys->model.eq_length);
  free(sys->model.eq_offset);
  tb_pattern_free(&sys->model.pattern);
  free(sys->y0);
  memset(&sys->model, 0, sizeof sys->model);
  sys->y0 = NULL;
  sys->prepared = false;
}

void tb_system_free(tb_system *sys)
{
  if (!sys) return;
  tb_unprepare(sys);
  for (int i = 0; i < sys->nbodies; i++) free(sys->bodies[i].name);
  for (int i = 0; i < sys->nsegments; i++) free(sys->segments[i].name), free(sys->segments[i].span_name);
  free(sys->bodies);
  free(sys->segments);
  free(sys->impulse);
  free(sys->error);
  free(sys);
}

int tb_system_set_id(tb_system *sys, const char *id)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  if (!id) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "id: missing (NULL)");
  if (strlen(id) >= sizeof sys->id)
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "id: longer than %d characters", (int)sizeof sys->id - 1);
  if (!valid_chars(id))
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "id: must be letters, digits, '_', '-' or '.', not starting with '.'");
  snprintf(sys->id, sizeof sys->id, "%s", id);
  return TB_SIM_OK;
}

int tb_system_set_gravity(tb_system *sys, const tb_gravity *g)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  if (!g) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "gravity: missing (NULL)");
  if (!(g->mu > 0) || !isfinite(g->mu)) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "gravity: mu must be positive");
  if (!(g->Re > 0) || !isfinite(g->Re)) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "gravity: Re must be positive");
  if (!isfinite(g->J2) || !isfinite(g->J3) || !isfinite(g->J4))
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "gravity: J2, J3, J4 must be finite");
  tb_unprepare(sys);
  /* The pole is the computation's (tb_system_prepare tilts it). */
  sys->gravity = (tb_gravity){g->mu, g->Re, g->J2, g->J3, g->J4, {0, 0, 1}};
  return TB_SIM_OK;
}

int tb_system_set_orbit(tb_system *sys, const tb_orbit *o)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  if (!o) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "orbit: missing (NULL)");
  if (!(o->radius > sys->gravity.Re) || !isfinite(o->radius))
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "orbit: radius %g m is not above the planet's surface", o->radius);
  if (!(o->eccentricity >= 0 && o->eccentricity < 1))
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "orbit: eccentricity must be in [0, 1)");
  if (!isfinite(o->inclination)) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "orbit: inclination must be finite");
  tb_unprepare(sys);
  sys->orbit = *o;
  return TB_SIM_OK;
}

int tb_system_set_attitude(tb_system *sys, const tb_attitude *a)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  if (!a) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "initial: missing (NULL attitude)");
  if (!isfinite(a->theta) || !isfinite(a->phi) || !isfinite(a->theta_rate) || !isfinite(a->phi_rate) ||
      !isfinite(a->stretch))
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "initial: angles, rates and stretch must be finite");
  if (fabs(a->phi) >= M_PI / 2) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "initial: |phi| must be below 90 deg");
  tb_unprepare(sys);
  sys->attitude = *a;
  return TB_SIM_OK;
}

int tb_system_set_ring(tb_system *sys, tb_ring_direction direction, int count, const double *coeffs)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  if (direction < TB_RING_LONGITUDINAL || direction > TB_RING_OUT_OF_PLANE)
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "ring: unknown direction");
  if (count < 0 || count > TB_RING_MAX_TERMS)
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "ring: 0 to %d Legendre terms", TB_RING_MAX_TERMS);
  if (count > 0 && !coeffs) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "ring: coefficients missing (NULL)");
  for (int k = 0; k < count; k++)
    if (!isfinite(coeffs[k])) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "ring: coefficients must be finite");
  tb_unprepare(sys);
  sys->ring_terms[direction] = count;
  for (int k = 0; k < count; k++) sys->ring[direction][k] = coeffs[k];
  return TB_SIM_OK;
}

int tb_system_set_impulse(tb_system *sys, int body, const double dv[3])
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  if (body < 0 || body >= sys->nbodies) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "impulse: no body %d", body);
  if (!dv || !isfinite(dv[0]) || !isfinite(dv[1]) || !isfinite(dv[2]))
    return tb_fail(sys, TB_SIM_EINVAL, body, -1, "impulse: the velocity increment must be 3 finite numbers");
  if (sys->bodies[body].inv_mass == 0)
    return tb_fail(sys, TB_SIM_EINVAL, body, -1, "impulse: %s has infinite mass", sys->bodies[body].name);
  if (!sys->impulse) {
    sys->impulse = calloc((size_t)sys->cap_bodies * 3, sizeof *sys->impulse);
    if (!sys->impulse) return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory");
  }
  tb_unprepare(sys);
  for (int j = 0; j < 3; j++) sys->impulse[3 * body + j] = dv[j];
  return TB_SIM_OK;
}

int tb_system_add_body(tb_system *sys, const char *name, double mass)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  const int index = sys->nbodies;
  int status = check_name(sys, "body", index, name);
  if (status != TB_SIM_OK) return status;
  if (!(mass > 0)) return tb_fail(sys, TB_SIM_EINVAL, index, -1, "%s: mass must be positive", name);
  if (sys->nbodies == sys->cap_bodies) {
    int cap = sys->cap_bodies ? 2 * sys->cap_bodies : 8;
    tb_body *b = realloc(sys->bodies, (size_t)cap * sizeof *b);
    if (!b) return tb_fail(sys, TB_SIM_ENOMEM, index, -1, "out of memory");
    sys->bodies = b;
    if (sys->impulse) {
      double *imp = realloc(sys->impulse, (size_t)cap * 3 * sizeof *imp);
      if (!imp) return tb_fail(sys, TB_SIM_ENOMEM, index, -1, "out of memory");
      memset(imp + 3 * sys->cap_bodies, 0, (size_t)(cap - sys->cap_bodies) * 3 * sizeof *imp);
      sys->impulse = imp;
    }
    sys->cap_bodies = cap;
  }
  char *copy = copy_string(name);
  if (!copy) return tb_fail(sys, TB_SIM_ENOMEM, index, -1, "out of memory");
  tb_unprepare(sys);
  sys->bodies[sys->nbodies] = (tb_body){copy, mass, isinf(mass) ? 0.0 : 1.0 / mass, 0.0};
  return sys->nbodies++;
}

int tb_system_add_segment(tb_system *sys, const char *name, int lower, double length, double EA,
                          double damping)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  const int index = sys->nsegments;
  int status = check_name(sys, "segment", index, name);
  if (status != TB_SIM_OK) return status;
  if (lower < 0 || lower + 1 >= sys->nbodies)
    return tb_fail(sys, TB_SIM_EINVAL, -1, index, "%s: needs bodies %d and %d to exist", name, lower, lower + 1);
  if (!(length > 0) || !isfinite(length))
    return tb_fail(sys, TB_SIM_EINVAL, -1, index, "%s: length must be positive", name);
  if (!(EA > 0) || !isfinite(EA)) return tb_fail(sys, TB_SIM_EINVAL, -1, index, "%s: EA must be positive and finite", name);
  if (!(damping >= 0) || !isfinite(damping))
    return tb_fail(sys, TB_SIM_EINVAL, -1, index, "%s: damping must be >= 0", name);
  for (int i = 0; i < sys->nsegments; i++)
    if (sys->segments[i].lower == lower)
      return tb_fail(sys, TB_SIM_EINVAL, -1, index, "%s: bodies %s and %s are already joined (by segment %s)", name,
                     sys->bodies[lower].name, sys->bodies[lower + 1].name, sys->segments[i].name);
  if (sys->nsegments == sys->cap_segments) {
    int cap = sys->cap_segments ? 2 * sys->cap_segments : 8;
    tb_segment *s = realloc(sys->segments, (size_t)cap * sizeof *s);
    if (!s) return tb_fail(sys, TB_SIM_ENOMEM, -1, index, "out of memory");
    sys->segments = s;
    sys->cap_segments = cap;
  }
  char *copy = copy_string(name);
  if (!copy) return tb_fail(sys, TB_SIM_ENOMEM, -1, index, "out of memory");
  tb_unprepare(sys);
  sys->segments[sys->nsegments] = (tb_segment){.name = copy, .lower = lower, .upper = lower + 1, .length = length,
                                               .EA = EA, .damping = damping, .damper = -1,
                                               .thermal = -1, .control = -1};
  return sys->nsegments++;
}

int tb_system_set_crawl(tb_system *sys, int lengthens, int shortens, const tb_crawl_law *law, double start)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  tb_unprepare(sys);
  sys->feedback.segment = -1;
  for (int k = 0; k < sys->nsegments; k++) {
    sys->segments[k].crawl = 0;
    free(sys->segments[k].span_name);
    sys->segments[k].span_name = NULL;
  }
  if (!law) return TB_SIM_OK;
  const int ns = sys->nsegments;
  if ((lengthens < -1 || lengthens >= ns) || (shortens < -1 || shortens >= ns) || (lengthens < 0 && shortens < 0) ||
      lengthens == shortens)
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "crawl: needs one or two distinct segments (given %d and %d of %d)",
                   lengthens, shortens, ns);
  if (tb_crawl_check(law))
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "crawl: the law's parameters are out of range (tb_crawl_check)");
  if (!(start >= 0) || !isfinite(start)) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "crawl: start must be >= 0 and finite");
  if (lengthens >= 0 && shortens >= 0) {
    const tb_segment *a = &sys->segments[lengthens], *b = &sys->segments[shortens];
    if (a->upper != b->lower && b->upper != a->lower)
      return tb_fail(sys, TB_SIM_EINVAL, -1, shortens, "crawl: %s and %s do not meet at a body", a->name, b->name);
  }
  /* (with a pass gap the crawl may pass beads: the run checks the reach) */
  if (shortens >= 0 && !(sys->pass_gap > 0) && !(sys->segments[shortens].length > law->distance))
    return tb_fail(sys, TB_SIM_EINVAL, -1, shortens, "crawl: %s (%.17g m) must be longer than the distance %.17g m",
                   sys->segments[shortens].name, sys->segments[shortens].length, law->distance);
  for (int k = 0; k < ns; k++) {
    tb_segment *g = &sys->segments[k];
    g->crawl = k == lengthens ? 1 : k == shortens ? -1 : 0;
    g->crawl_factor = g->crawl;
    g->crawl_start = start;
    g->law = *law;
  }
  return TB_SIM_OK;
}

int tb_system_set_damper(tb_system *sys, int segment, double stiffness, double dashpot)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  if (segment < 0 || segment >= sys->nsegments)
    return tb_fail(sys, TB_SIM_EINVAL, -1, segment, "damper: no segment %d (of %d)", segment, sys->nsegments);
  tb_segment *g = &sys->segments[segment];
  if (stiffness == 0) {
    tb_unprepare(sys);
    sys->ndampers -= g->damper_k > 0;
    g->damper_k = g->damper_c = 0;
    return TB_SIM_OK;
  }
  if (!(stiffness > 0) || !isfinite(stiffness) || !(dashpot > 0) || !isfinite(dashpot))
    return tb_fail(sys, TB_SIM_EINVAL, -1, segment, "%s: damper: stiffness and dashpot must be positive and finite",
                   g->name);
  tb_unprepare(sys);
  sys->ndampers += g->damper_k == 0;
  g->damper_k = stiffness;
  g->damper_c = dashpot;
  g->damper_series = false;
  return TB_SIM_OK;
}

int tb_system_set_series_damper(tb_system *sys, int segment, double stiffness, double dashpot)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  if (segment < 0 || segment >= sys->nsegments)
    return tb_fail(sys, TB_SIM_EINVAL, -1, segment, "series damper: no segment %d (of %d)", segment, sys->nsegments);
  tb_segment *g = &sys->segments[segment];
  if (stiffness == 0) return tb_system_set_damper(sys, segment, 0.0, 0.0);
  if (!(stiffness > 0) || !isfinite(stiffness) || !(dashpot > 0) || !isfinite(dashpot))
    return tb_fail(sys, TB_SIM_EINVAL, -1, segment,
                   "%s: series damper: stiffness and dashpot must be positive and finite", g->name);
  /* the tether's strain rate would hold the unit's own rate z': T and z'
   * would be implicit in each other */
  if (g->damping > 0)
    return tb_fail(sys, TB_SIM_EINVAL, -1, segment,
                   "%s: series damper: not modelled with Kelvin-Voigt damping on the segment (give damping 0)", g->name);
  const int status = tb_system_set_damper(sys, segment, stiffness, dashpot);
  if (status == TB_SIM_OK) g->damper_series = true;
  return status;
}

static bool finite_nonneg(double x) { return x >= 0 && isfinite(x); }
static bool finite_pos(double x) { return x > 0 && isfinite(x); }

int tb_system_set_environment(tb_system *sys, const tb_environment *e)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  if (!e) {
    tb_unprepare(sys);
    sys->has_env = false;
    return TB_SIM_OK;
  }
  if (!isfinite(e->epoch_jd) || !isfinite(e->raan))
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "environment: epoch and raan must be finite");
  if (e->drag && e->harris_priester && !(e->hp_exponent >= 2 && e->hp_exponent <= 6))
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "environment: the Harris-Priester exponent must be in [2, 6]");
  if (e->drag && ((!e->harris_priester && (!finite_pos(e->density) || !isfinite(e->altitude) ||
                                           !finite_pos(e->scale_height))) ||
                  !isfinite(e->earth_rate) || !finite_nonneg(e->tether_cd)))
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "environment: drag needs a positive density and scale height, a finite "
                   "base altitude and earth rate, a tether cd >= 0");
  if ((e->drag || e->thermal) && !finite_pos(e->tether_diameter))
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "environment: the tether's diameter must be positive");
  if (e->thermal &&
      (!finite_pos(e->tether_density) || !finite_pos(e->heat_capacity) || !finite_nonneg(e->absorptivity) ||
       !(e->absorptivity <= 1) || !finite_pos(e->emissivity) || !(e->emissivity <= 1) || !isfinite(e->expansion) ||
       !finite_pos(e->temperature0) || !finite_nonneg(e->solar_constant) || !finite_nonneg(e->earth_ir) ||
       !finite_nonneg(e->albedo) || !(e->albedo <= 1) || !finite_nonneg(e->shadow_width)))
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "environment: thermal needs a positive density, heat capacity and "
                   "initial temperature, absorptivity and albedo in [0, 1], emissivity in (0, 1], a finite expansion, "
                   "fluxes and shadow width >= 0");
  tb_unprepare(sys);
  sys->env = *e;
  sys->has_env = true;
  return TB_SIM_OK;
}

int tb_system_set_body_drag(tb_system *sys, int body, double cd, double area)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  if (body < 0 || body >= sys->nbodies) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "drag: no body %d", body);
  if (!finite_nonneg(cd) || !finite_nonneg(area))
    return tb_fail(sys, TB_SIM_EINVAL, body, -1, "%s: drag: cd and area must be >= 0 and finite", sys->bodies[body].name);
  tb_unprepare(sys);
  sys->bodies[body].cd_area = cd * area;
  return TB_SIM_OK;
}

int tb_system_sun_direction(tb_system *sys, double t, double sun[3])
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  if (!sun || !isfinite(t)) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "sun direction: no output or t not finite");
  if (!sys->has_env) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "sun direction: no environment set");
  int status = tb_system_prepare(sys);
  if (status != TB_SIM_OK) return status;
  double flux;
  tb_env_sun(&sys->model, t, sun, &flux);
  return TB_SIM_OK;
}

int tb_system_set_crawl_pass_gap(tb_system *sys, double gap)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  if (!(gap >= 0) || !isfinite(gap))
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "crawl pass gap: must be >= 0 and finite (given %g m)", gap);
  tb_unprepare(sys);
  sys->pass_gap = gap;
  return TB_SIM_OK;
}

int tb_system_set_crawl_balance(tb_system *sys, int segment, double factor)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  int any = -1;
  for (int k = 0; k < sys->nsegments; k++)
    if (sys->segments[k].crawl == 1 || sys->segments[k].crawl == -1) any = k;
  if (any < 0) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "crawl balance: set the crawl first (tb_system_set_crawl)");
  if (segment < 0 || segment >= sys->nsegments || sys->segments[segment].crawl == 1 || sys->segments[segment].crawl == -1)
    return tb_fail(sys, TB_SIM_EINVAL, -1, segment, "crawl balance: needs a segment that does not crawl (given %d of %d)",
                   segment, sys->nsegments);
  const tb_segment *c = &sys->segments[any];
  if (!isfinite(factor) || factor == 0)
    return tb_fail(sys, TB_SIM_EINVAL, -1, segment, "crawl balance: the factor must be finite and non-zero");
  tb_segment *g = &sys->segments[segment];
  if (!(g->length + factor * c->law.distance > 0))
    return tb_fail(sys, TB_SIM_EINVAL, -1, segment, "crawl balance: %s (%.17g m) would be used up by %.17g x %.17g m",
                   g->name, g->length, factor, c->law.distance);
  tb_unprepare(sys);
  sys->feedback.segment = -1;
  g->crawl = 2;
  g->crawl_factor = factor;
  g->crawl_start = c->crawl_start;
  g->law = c->law;
  return TB_SIM_OK;
}

int tb_system_set_crawl_feedback(tb_system *sys, int segment, int body, double gain, double lead, double lag)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  if (segment < 0 || segment >= sys->nsegments || sys->segments[segment].crawl != 2)
    return tb_fail(sys, TB_SIM_EINVAL, -1, segment,
                   "crawl feedback: needs the balancing segment (tb_system_set_crawl_balance; given %d of %d)", segment,
                   sys->nsegments);
  const tb_segment *g = &sys->segments[segment];
  if (body < 0 || body >= sys->nbodies)
    return tb_fail(sys, TB_SIM_EINVAL, -1, segment, "crawl feedback: no body %d (of %d)", body, sys->nbodies);
  if (!isfinite(gain) || !(lead >= 0) || !isfinite(lead) || !(lag > 0) || !isfinite(lag))
    return tb_fail(sys, TB_SIM_EINVAL, -1, segment,
                   "crawl feedback: the gain must be finite, the lead >= 0 and the lag > 0, both finite");
  if (g->damping != 0)
    return tb_fail(sys, TB_SIM_EINVAL, -1, segment,
                   "%s: crawl feedback: the feedback's rate is not in the Kelvin-Voigt strain rate (give damping 0)",
                   g->name);
  tb_unprepare(sys);
  sys->feedback = (tb_cm_feedback){.segment = segment, .body = body, .gain = gain, .lead = lead, .lag = lag};
  return TB_SIM_OK;
}

int tb_system_set_crawl_tether(tb_system *sys, int segment, int first, int last, const char *name)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  const int ns = sys->nsegments;
  if (segment < 0 || segment >= ns || !sys->segments[segment].crawl)
    return tb_fail(sys, TB_SIM_EINVAL, -1, segment, "crawl tether: needs a crawling segment (given %d of %d)", segment, ns);
  if (first < 0 || last >= ns || first > segment || last < segment || first == last)
    return tb_fail(sys, TB_SIM_EINVAL, -1, segment, "crawl tether: %d .. %d must be two or more segments around %d (of %d)",
                   first, last, segment, ns);
  if (!valid_chars(name) || reserved_name(name))
    return tb_fail(sys, TB_SIM_EINVAL, -1, segment, "crawl tether: a name of letters, digits, '_', '-' or '.', "
                   "not t, cm or line");
  for (int k = first; k <= last; k++)
    if (k != segment && sys->segments[k].crawl)
      return tb_fail(sys, TB_SIM_EINVAL, -1, k, "crawl tether: %s crawls too: one crawling piece per tether",
                     sys->segments[k].name);
  for (int k = 0; k < ns; k++)
    if (!strcmp(sys->segments[k].name, name) ||
        (k != segment && sys->segments[k].span_name && !strcmp(sys->segments[k].span_name, name)))
      return tb_fail(sys, TB_SIM_EINVAL, -1, segment, "crawl tether: the name '%s' is taken", name);
  char *copy = copy_string(name);
  if (!copy) return tb_fail(sys, TB_SIM_ENOMEM, -1, segment, "out of memory");
  tb_unprepare(sys);
  tb_segment *g = &sys->segments[segment];
  free(g->span_name);
  g->span_name = copy;
  g->span_first = first;
  g->span_last = last;
  return TB_SIM_OK;
}

int tb_system_crawler(const tb_system *sys)
{
  if (!sys) return -1;
  int up = -1, down = -1;
  for (int k = 0; k < sys->nsegments; k++) {
    if (sys->segments[k].crawl == 1) up = k;
    if (sys->segments[k].crawl == -1) down = k;
  }
  if (up < 0 || down < 0) return -1;
  const tb_segment *a = &sys->segments[up], *b = &sys->segments[down];
  return a->upper == b->lower ? a->upper : a->lower;
}

int tb_system_body_count(const tb_system *sys) { return sys ? sys->nbodies : TB_SIM_EINVAL; }
int tb_system_segment_count(const tb_system *sys) { return sys ? sys->nsegments : TB_SIM_EINVAL; }
int tb_system_state_size(const tb_system *sys) { return sys ? state_size(sys) : TB_SIM_EINVAL; }
double tb_system_orbit_rate(const tb_system *sys) { return sys && sys->prepared ? sys->model.orbit_rate : NAN; }

double tb_system_equilibrium_length(const tb_system *sys, int k)
{
  if (!sys || !sys->prepared || k < 0 || k >= sys->nsegments) return NAN;
  return sys->model.eq_length[k];
}

/* ---- prepare ---- */

/* The chain's structure: enough bodies, one segment per consecutive pair, at
 * most one infinite mass, at an end. */
static int check_chain(tb_system *sys)
{
  const int nb = sys->nbodies, ns = sys->nsegments;
  if (nb < 2) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "the system needs at least two bodies");
  if (ns != nb - 1)
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1,
                   "every pair of consecutive bodies needs one segment (%d bodies, %d segments)", nb, ns);
  int first_inf = -1;
  for (int i = 0; i < nb; i++) {
    if (sys->bodies[i].inv_mass != 0) continue;
    if (first_inf >= 0)
      return tb_fail(sys, TB_SIM_EINVAL, i, -1, "at most one body may have infinite mass (%s and %s have)",
                     sys->bodies[first_inf].name, sys->bodies[i].name);
    first_inf = i;
  }
  if (first_inf > 0 && first_inf < nb - 1)
    return tb_fail(sys, TB_SIM_EINVAL, first_inf, -1, "%s: only an end body may have infinite mass",
                   sys->bodies[first_inf].name);
  return TB_SIM_OK;
}

/* Fails prepare: nothing half-built is kept. */
static int prepare_failed(tb_system *sys, double *x, double *u, int status)
{
  free(x);
  free(u);
  tb_unprepare(sys);
  return status;
}

int tb_system_prepare(tb_system *sys)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  if (sys->prepared) return TB_SIM_OK;
  int status = check_chain(sys);
  if (status != TB_SIM_OK) return status;
  const int nb = sys->nbodies, ns = sys->nsegments;
  tb_model *m = &sys->model;
  m->nbodies = nb;
  m->nsegments = ns;
  m->bodies = sys->bodies;
  m->segments = sys->segments;
  m->radius = sys->orbit.radius;
  m->inclination = sys->orbit.inclination;
  m->eq_length = calloc((size_t)ns, sizeof *m->eq_length);
  m->eq_offset = calloc((size_t)nb, sizeof *m->eq_offset);
  sys->y0 = calloc((size_t)state_size(sys), sizeof *sys->y0);
  double *x = calloc((size_t)nb, sizeof *x);
  if (!m->eq_length || !m->eq_offset || !sys->y0 || !x)
    return prepare_failed(sys, x, NULL, tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory"));
  /* The computation's frame is that of the initial orbit (below): the
   * planet's pole is tilted by the inclination about x. */
  const double inc = sys->orbit.inclination;
  m->gravity = sys->gravity;
  m->gravity.pole[0] = 0;
  m->gravity.pole[1] = sin(inc);
  m->gravity.pole[2] = cos(inc);
  tb_equilibrium eq;
  /* Crawling segments at their unstretched lengths at t = 0. */
  tb_segment *at0 = malloc((size_t)ns * sizeof *at0);
  if (!at0) return prepare_failed(sys, x, NULL, tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory"));
  for (int k = 0; k < ns; k++) {
    at0[k] = sys->segments[k];
    at0[k].length = tb_segment_l0(&sys->segments[k], 0.0, NULL);
    at0[k].crawl = 0;
  }
  status = tb_equilibrium_solve(nb, sys->bodies, ns, at0, &m->gravity, &sys->orbit, &sys->attitude, m->eq_length,
                                m->eq_offset, &eq);
  free(at0);
  if (status != TB_SIM_OK) return prepare_failed(sys, x, NULL, tb_fail_equilibrium(sys, status, &eq, ""));
  m->orbit_rate = sqrt(eq.n2);
  m->n2_excess = eq.n2_excess;
  /* The dampers' states follow the bodies', in segment order, then the
   * temperatures. */
  for (int k = 0, j = 0; k < ns; k++) sys->segments[k].damper = sys->segments[k].damper_k > 0 ? 6 * nb + j++ : -1;
  const bool thermal = sys->has_env && sys->env.thermal;
  for (int k = 0; k < ns; k++) sys->segments[k].thermal = thermal ? 6 * nb + sys->ndampers + k : -1;
  if (thermal)
    for (int k = 0; k < ns; k++)
      if (sys->segments[k].damper_series)
        return prepare_failed(sys, x, NULL,
                              tb_fail(sys, TB_SIM_EINVAL, -1, k, "%s: the thermal strain with a series damper is "
                                      "not modelled (give a parallel damper or no thermal model)",
                                      sys->segments[k].name));
  if (thermal)
    for (int k = 0; k < ns; k++)
      if (sys->segments[k].damping > 0)
        return prepare_failed(sys, x, NULL,
                              tb_fail(sys, TB_SIM_EINVAL, -1, k, "%s: the thermal strain's rate with Kelvin-Voigt "
                                      "damping is not modelled (give damping 0 or no thermal model)",
                                      sys->segments[k].name));
  /* The CM feedback's state comes last. */
  tb_cm_feedback *fb = &sys->feedback;
  for (int k = 0; k < ns; k++) sys->segments[k].control = -1;
  m->feedback = NULL;
  m->control = -1;
  if (fb->segment >= 0) {
    tb_segment *g = &sys->segments[fb->segment];
    const char *why = g->damper_k > 0 ? "a damper on the segment (its state would follow the feedback's length)"
                      : thermal       ? "the thermal model (the thermal strain of the feedback's length)"
                      : sys->pass_gap > 0 ? "a pass gap (passes rewire the balancing tether)"
                                          : NULL;
    double W = 0, below = 0;
    for (int i = 0; i < nb; i++) {
      W += sys->bodies[i].mass;
      if (i <= g->lower) below += sys->bodies[i].mass;
    }
    if (!why && !isfinite(W)) why = "an infinite mass (the CM is that body)";
    if (why)
      return prepare_failed(sys, x, NULL,
                            tb_fail(sys, TB_SIM_EINVAL, -1, fb->segment, "%s: crawl feedback: not modelled with %s",
                                    g->name, why));
    /* quasi-static de/dz: lengthening the segment moves the bodies above it
     * up by z (m_below / M) relative to the CM, those below down by
     * z (m_above / M) */
    fb->plant = fb->body > g->lower ? below / W : -(W - below) / W;
    fb->e0 = 0;
    m->control = g->control = state_size(sys) - 1;
    m->feedback = fb;
  }
  m->env = sys->has_env ? &sys->env : NULL;
  if (m->env) {
    /* equatorial -> computation: Rx(-inclination) Rz(-raan) (x to the node,
     * z along the orbit normal) */
    const double co = cos(sys->env.raan), so = sin(sys->env.raan), ci = cos(inc), si = sin(inc);
    const double M[9] = {co, so, 0, -ci * so, ci * co, si, si * so, -si * co, ci};
    memcpy(m->eq_to_comp, M, sizeof M);
  }
  if (tb_pattern_build(&m->pattern, nb, ns, sys->segments) != TB_SIM_OK)
    return prepare_failed(sys, x, NULL, tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory"));
  memcpy(x, m->eq_offset, (size_t)nb * sizeof *x);
  sys->length_scale = x[nb - 1] - x[0];
  {
    const double Rv[3] = {sys->orbit.radius, 0, 0};
    double a[3];
    tb_gravity_acceleration(&m->gravity, Rv, a);
    m->node_zonal = a[0] + m->gravity.mu / (sys->orbit.radius * sys->orbit.radius);
  }
  /* A ringing start: the chain stretched about its CM, each segment in
   * proportion to its length. */
  const double ring = 1.0 + sys->attitude.stretch / sys->length_scale;
  if (!(ring > 0))
    return prepare_failed(sys, x, NULL, tb_fail(sys, TB_SIM_EINVAL, -1, -1, "initial: stretch would fold the tether"));
  for (int i = 0; i < nb; i++) x[i] *= ring;
  /* The Legendre ring's displacement of every body. A lateral one keeps
   * every segment's length: the along-line positions close up by
   * l - sqrt(l^2 - du^2), so that the tensions, and the longitudinal modes,
   * are not disturbed at second order. */
  double *u = calloc((size_t)nb * 3, sizeof *u); /* u[3 i + direction] */
  if (!u) return prepare_failed(sys, x, NULL, tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory"));
  for (int i = 0; i < nb; i++) {
    const double sh = fmin(1.0, fmax(-1.0, 2.0 * (x[i] - x[0]) / (x[nb - 1] - x[0]) - 1.0));
    for (int dir = 0; dir < 3; dir++)
      for (int k = 0; k < sys->ring_terms[dir]; k++) u[3 * i + dir] += sys->ring[dir][k] * gsl_sf_legendre_Pl(k, sh);
  }
  if (sys->ring_terms[TB_RING_IN_PLANE] > 0 || sys->ring_terms[TB_RING_OUT_OF_PLANE] > 0) {
    double shift = 0, W = 0, prev = x[0];
    for (int i = 1; i < nb; i++) {
      const double dx = x[i] - prev, da = u[3 * i + 1] - u[3 * i - 2], db = u[3 * i + 2] - u[3 * i - 1];
      prev = x[i];
      x[i] = x[i - 1] + sqrt(dx * dx - da * da - db * db);
    }
    for (int i = 0; i < nb; i++) {
      const double w = sys->bodies[i].inv_mass == 0 ? 1e300 : sys->bodies[i].mass;
      shift += w * (x[i] - m->eq_offset[i] * ring);
      W += w;
    }
    for (int i = 0; i < nb; i++) x[i] -= shift / W; /* the CM stays put */
  }

  /* The computation's frame is that of the initial orbit: x to the
   * ascending node (where the CM starts), z along the orbit normal. Motion in
   * the orbit plane then has z = 0 exactly, not to the round-off of
   * 6.7e6 m coordinates; the planet's pole is tilted by the inclination. */
  const double R = sys->orbit.radius, n = m->orbit_rate;
  const double ex[3] = {1, 0, 0}, ey[3] = {0, 1, 0}, ez[3] = {0, 0, 1};
  /* At perigee the speed is sqrt(1 + e) times the circular one. */
  const double V = n * R * sqrt(1.0 + sys->orbit.eccentricity);
  m->frame_rate = V / R;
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
  double dmax = 0, zmax = 0;
  for (int i = 0; i < nb; i++) {
    double *q = sys->y0 + body_offset(i);
    double d[3], v[3];
    for (int j = 0; j < 3; j++) d[j] = x[i] * e[j];
    {
      /* Directions: along the line, across it in the plane, normal to both. */
      const double across[3] = {-st, ct, 0};
      const double normal[3] = {e[1] * across[2] - e[2] * across[1], e[2] * across[0] - e[0] * across[2],
                                e[0] * across[1] - e[1] * across[0]};
      for (int j = 0; j < 3; j++) d[j] += u[3 * i] * e[j] + u[3 * i + 1] * across[j] + u[3 * i + 2] * normal[j];
    }
    const double w = m->frame_rate;
    const double wxd[3] = {-w * d[1], w * d[0], 0};
    for (int j = 0; j < 3; j++) v[j] = (V - n * R) * ey[j] + x[i] * edot[j] + wxd[j];
    const double c = m->eq_offset[i];
    q[0] = d[0] - c, q[1] = d[1], q[2] = d[2];
    q[3] = v[0], q[4] = v[1] - n * c, q[5] = v[2];
    /* an impulse: the orbital frame's axes at t = 0 are the computation's */
    if (sys->impulse)
      for (int j = 0; j < 3; j++) q[3 + j] += sys->impulse[3 * i + j];
    dmax = fmax(dmax, fmax(fabs(q[0]), fmax(fabs(q[1]), fabs(q[2]))));
    zmax = fmax(zmax, fabs(q[2]));
  }
  /* Each damper starts relaxed in the equilibrium (zero force there): its
   * dashpot has the equilibrium's stretch, so that a ringing start (a
   * displacement quicker than the dashpot) meets the damper's spring. */
  /* A series unit starts at its static deformation, z = T/kd: the stretch
   * l - l0 = T (l0/EA + 1/kd) of the equilibrium (equilibrium.c) shared in
   * proportion to the compliances, so that z' = (T - kd z)/c = 0. */
  for (int k = 0; k < ns; k++) {
    const tb_segment *g = &sys->segments[k];
    if (g->damper < 0) continue;
    const double l0 = tb_segment_l0(g, 0.0, NULL), stretch = m->eq_length[k] - l0;
    sys->y0[g->damper] = g->damper_series ? stretch / (1.0 + g->damper_k * l0 / g->EA) : stretch;
  }
  /* the tethers start at the thermal strain's reference temperature */
  for (int k = 0; k < ns; k++)
    if (sys->segments[k].thermal >= 0) sys->y0[sys->segments[k].thermal] = sys->env.temperature0;
  /* the feedback starts at z = 0, its error measured from the start's */
  if (m->feedback) {
    const tb_turn q0 = tb_turn_at(m, 0.0);
    tb_feedback_geometry g0;
    tb_feedback_geometry_at(m, &q0, sys->y0, &g0);
    fb->e0 = g0.e;
  }
  /* Offsets are integrated to rtol of the initial departure, or of 1e-6 of
   * the tether's length when the start is the equilibrium itself. */
  sys->atol_length = fmax(dmax, 1e-6 * sys->length_scale);
  /* The out-of-plane offsets on their own scale where the start has them;
   * 0: none, and they take the in-plane one (fill_atol in run.c). */
  sys->atol_normal = zmax > 0 ? fmax(zmax, 1e-6 * sys->length_scale) : 0;

  /* Every body starts outside the planet: |r| > Re. (A chain reaching into
   * the planet has no meaning, and its start would be a hidden error.) */
  for (int i = 0; i < nb; i++) {
    const double *q = sys->y0 + body_offset(i);
    const double r[3] = {R + m->eq_offset[i] + q[0], q[1], q[2]};
    const double rn = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    if (!(rn > sys->gravity.Re))
      return prepare_failed(sys, x, u,
                            tb_fail(sys, TB_SIM_EEQUILIBRIUM, i, -1,
                                    "%s: starts inside the planet: radius %.10g m, Re %.10g m (%.6g m below the surface)",
                                    sys->bodies[i].name, rn, sys->gravity.Re, sys->gravity.Re - rn));
  }
  free(u);
  free(x);
  sys->prepared = true;
  return TB_SIM_OK;
}

/* ---- the crawl's commanded distance for a travelled one ---- */

typedef struct {
  tb_system *sys;
  tb_segment *seg; /* scratch copy of the segments */
  tb_gravity gravity;
  double *lengths, *offsets;
  int measured;    /* the segment whose stretched length is the travel ... */
  int first, last; /* ... summed over its tether's pieces (tb_system_set_crawl_tether) */
  double sign;     /* +1: it lengthens, -1: it shortens */
  double base;     /* its stretched length with nothing commanded */
  double target;   /* the travel wanted, m */
  int status;      /* the first failed equilibrium's */
} travel_ctx;

/* The measured tether's stretched length (its pieces' summed) in the
 * relative equilibrium with the crawl's segments at their t = 0 lengths plus
 * factor * d. */
static double equilibrium_length_at(travel_ctx *c, double d)
{
  tb_system *sys = c->sys;
  for (int k = 0; k < sys->nsegments; k++) {
    const tb_segment *g = &sys->segments[k];
    c->seg[k] = *g;
    c->seg[k].crawl = 0;
    c->seg[k].length = tb_segment_l0(g, 0.0, NULL) + (g->crawl ? g->crawl_factor * d : 0.0);
  }
  tb_equilibrium eq;
  const int st = tb_equilibrium_solve(sys->nbodies, sys->bodies, sys->nsegments, c->seg, &c->gravity, &sys->orbit,
                                      &sys->attitude, c->lengths, c->offsets, &eq);
  if (st != TB_SIM_OK && c->status == TB_SIM_OK) c->status = st;
  if (st != TB_SIM_OK) return NAN;
  double sum = 0;
  for (int k = c->first; k <= c->last; k++) sum += c->lengths[k];
  return sum;
}

/* travel(d) - target: the change of the measured segment's stretched length */
static double travel_residual(double d, void *p)
{
  travel_ctx *c = p;
  return c->sign * (equilibrium_length_at(c, d) - c->base) - c->target;
}

int tb_system_crawl_distance_for(tb_system *sys, double travelled, double *commanded)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  if (!commanded) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "crawl distance: commanded is NULL");
  int lengthens = -1, shortens = -1;
  for (int k = 0; k < sys->nsegments; k++) {
    if (sys->segments[k].crawl == 1) lengthens = k;
    if (sys->segments[k].crawl == -1) shortens = k;
  }
  if (lengthens < 0 && shortens < 0)
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "crawl distance: set the crawl first (tb_system_set_crawl)");
  if (!(travelled > 0) || !isfinite(travelled))
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "crawl distance: the travelled distance must be positive and finite");
  int status = check_chain(sys);
  if (status != TB_SIM_OK) return status;
  travel_ctx c = {.sys = sys, .measured = lengthens >= 0 ? lengthens : shortens, .sign = lengthens >= 0 ? 1.0 : -1.0,
                  .target = travelled};
  const tb_segment *mg = &sys->segments[c.measured];
  c.first = mg->span_name ? mg->span_first : c.measured;
  c.last = mg->span_name ? mg->span_last : c.measured;
  c.seg = malloc((size_t)sys->nsegments * sizeof *c.seg);
  c.lengths = malloc((size_t)sys->nsegments * sizeof *c.lengths);
  c.offsets = malloc((size_t)sys->nbodies * sizeof *c.offsets);
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!c.seg || !c.lengths || !c.offsets || !s) {
    status = tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory");
    goto done;
  }
  /* the equilibrium's gravity as prepare has it: the pole tilted by the inclination */
  c.gravity = sys->gravity;
  c.gravity.pole[0] = 0;
  c.gravity.pole[1] = sin(sys->orbit.inclination);
  c.gravity.pole[2] = cos(sys->orbit.inclination);
  c.base = equilibrium_length_at(&c, 0.0);
  /* The travel is the commanded length times (1 + strain) plus the change
   * of the strain itself: it lies within half and twice the travel for any
   * strain below 1 (Kevlar here: 7e-3). */
  const double lo = 0.5 * travelled, hi = 2.0 * travelled;
  const double flo = travel_residual(lo, &c), fhi = travel_residual(hi, &c);
  if (c.status != TB_SIM_OK) {
    status = tb_fail(sys, c.status, -1, -1, "crawl distance: no relative equilibrium with the crawl's segments changed "
                     "by %.17g to %.17g m", lo, hi);
    goto done;
  }
  if (!(flo < 0 && fhi > 0)) {
    status = tb_fail(sys, TB_SIM_EEQUILIBRIUM, -1, c.measured,
                     "crawl distance: no commanded distance between %.17g and %.17g m travels %.17g m", lo, hi, travelled);
    goto done;
  }
  gsl_function F = {travel_residual, &c};
  gsl_root_fsolver_set(s, &F, lo, hi);
  int it = GSL_CONTINUE;
  /* to 1e-12 of the travel: far below the 1 cm asked of 10 m, and above the
   * equilibrium's own rounding (1e-15 of 10 km) */
  for (int i = 0; i < 100 && it == GSL_CONTINUE; i++) {
    if (gsl_root_fsolver_iterate(s)) break;
    it = gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 1e-12 * travelled, 0);
  }
  if (it != GSL_SUCCESS || c.status != TB_SIM_OK) {
    status = tb_fail(sys, TB_SIM_EEQUILIBRIUM, -1, c.measured, "crawl distance: the root finder did not converge");
    goto done;
  }
  *commanded = gsl_root_fsolver_root(s);
done:
  gsl_root_fsolver_free(s);
  free(c.seg);
  free(c.lengths);
  free(c.offsets);
  return status;
}

/* ---- run options (shared by run.c and output.c) ---- */

int tb_check_run_options(tb_system *sys, const tb_run_options *o)
{
  if (!o) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "run options missing (NULL)");
  if (!(o->rtol > 0 && o->rtol < 1)) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "rtol must be in (0, 1)");
  if (!(o->t_end > 0) || !isfinite(o->t_end)) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "t_end must be positive");
  if (!(o->dt_out > 0) || !(o->dt_out <= o->t_end))
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "dt_out must be positive and at most t_end");
  if (tb_integrator_name(o->integrator)[0] == 'u') return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "unknown integrator");
  const int top = tb_integrator_max_order(o->integrator);
  if (o->max_order != 0 && !(o->max_order >= 1 && o->max_order <= top)) {
    if (o->integrator == TB_INTEGRATOR_AUTO)
      return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "max_order: auto chooses the method and its order (give bdf or "
                     "adams with a max order)");
    if (!top)
      return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "max_order: %s has a fixed order (only bdf and adams take one)",
                     tb_integrator_name(o->integrator));
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "max_order: %d: %s takes 1 to %d (0: %d)", o->max_order,
                   tb_integrator_name(o->integrator), top, top);
  }
  return TB_SIM_OK;
}

long tb_output_last_row(const tb_run_options *o)
{
  /* Output times k dt_out; rounding of t_end / dt_out tolerated to 1e-9. */
  return (long)floor(o->t_end / o->dt_out * (1 + 1e-12) + 1e-9);
}

/* ---- internal entry points (tb_simulator_internal.h) ---- */

int tb_system_initial_state(tb_system *sys, double *y)
{
  if (!sys) return TB_SIM_EINVAL;
  int status = tb_system_prepare(sys);
  if (status != TB_SIM_OK) return status;
  if (!y) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "initial state: y is NULL");
  memcpy(y, sys->y0, (size_t)state_size(sys) * sizeof *y);
  return TB_SIM_OK;
}

int tb_system_set_initial_state(tb_system *sys, const double *y)
{
  if (!sys) return TB_SIM_EINVAL;
  int status = tb_system_prepare(sys);
  if (status != TB_SIM_OK) return status;
  if (!y) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "initial state: y is NULL");
  memcpy(sys->y0, y, (size_t)state_size(sys) * sizeof *y);
  return TB_SIM_OK;
}

int tb_system_set_named_temporary(tb_system *sys, int on)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  sys->named_temporary = on != 0;
  return TB_SIM_OK;
}

int tb_system_set_time_split(tb_system *sys, int on)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  sys->time_split = on != 0;
  return TB_SIM_OK;
}

int tb_system_set_dirk_stages(tb_system *sys, int stages)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  if (stages != 0 && stages != 7 && stages != 8)
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "dirk stages: %d is not 7 or 8", stages);
  sys->dirk_stages = stages;
  return TB_SIM_OK;
}

int tb_system_set_erk_table_as_shipped(tb_system *sys, int on)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  sys->erk_table_as_shipped = on != 0;
  return TB_SIM_OK;
}

int tb_system_erk_workaround_compiled(void) { return TB_SUNDIALS_ERK_FSAL_BUG; }

int tb_system_set_slack_roots_off(tb_system *sys, int on)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  sys->no_slack_roots = on != 0;
  return TB_SIM_OK;
}

int tb_system_set_tension_only_off(tb_system *sys, int on)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  for (int k = 0; k < sys->nsegments; k++) sys->segments[k].pushes = on != 0;
  return TB_SIM_OK;
}

int tb_system_set_series_sign_error(tb_system *sys, int on)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  for (int k = 0; k < sys->nsegments; k++) sys->segments[k].series_flipped = on != 0;
  return TB_SIM_OK;
}

int tb_system_set_normal_atol_floored(tb_system *sys, int on)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  sys->normal_atol_floored = on != 0;
  return TB_SIM_OK;
}

int tb_system_set_newton_matrix(tb_system *sys, int how)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  if (how < -1 || how > 1) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "newton matrix %d: not -1, 0 or 1", how);
  sys->newton_matrix = how;
  return TB_SIM_OK;
}

int tb_system_rhs(tb_system *sys, double t, const double *y, double *ydot)
{
  if (!sys) return TB_SIM_EINVAL;
  int status = tb_system_prepare(sys);
  if (status != TB_SIM_OK) return status;
  if (!y || !ydot) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "rhs: y or ydot is NULL");
  tb_rhs_eval(&sys->model, t, y, ydot);
  return TB_SIM_OK;
}

int tb_system_jacobian_dense(tb_system *sys, double t, const double *y, double *J)
{
  if (!sys) return TB_SIM_EINVAL;
  int status = tb_system_prepare(sys);
  if (status != TB_SIM_OK) return status;
  if (!y || !J) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "jacobian: y or J is NULL");
  const tb_pattern *p = &sys->model.pattern;
  const int n = state_size(sys);
  double *values = malloc((size_t)p->nnz * sizeof *values);
  if (!values) return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory");
  tb_jacobian_fill(&sys->model, t, y, values);
  memset(J, 0, (size_t)n * (size_t)n * sizeof *J);
  for (int c = 0; c < n; c++)
    for (int q = p->colptr[c]; q < p->colptr[c + 1]; q++) J[(size_t)p->rowind[q] * n + c] += values[q];
  free(values);
  return TB_SIM_OK;
}

/* ---- integrator names ---- */

const char *tb_integrator_name(tb_integrator integrator)
{
  switch (integrator) {
  case TB_INTEGRATOR_BDF: return "bdf";
  case TB_INTEGRATOR_ADAMS: return "adams";
  case TB_INTEGRATOR_ERK: return "erk";
  case TB_INTEGRATOR_DIRK: return "dirk";
  case TB_INTEGRATOR_AUTO: return "auto";
  }
  return "unknown";
}

int tb_integrator_max_order(tb_integrator integrator)
{
  return integrator == TB_INTEGRATOR_BDF ? 5 : integrator == TB_INTEGRATOR_ADAMS ? 12 : 0;
}

int tb_integrator_parse(const char *name)
{
  if (!name) return -1;
  for (int i = 0; i <= TB_INTEGRATOR_AUTO; i++)
    if (!strcmp(name, tb_integrator_name((tb_integrator)i))) return i;
  return -1;
}
