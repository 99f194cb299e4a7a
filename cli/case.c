/* Case files: YAML (libfyaml) to tb_case, with "file:line: field: problem"
 * messages, and tb_case to a simulator system. */
#include "case.h"

#include <errno.h>
#include <libfyaml.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tb_analytic.h"

typedef struct {
  const char *source;
  char *err;
  size_t errlen;
  int value_line; /* line of the last value read, for range errors */
} parse_ctx;

static int node_line(struct fy_node *n, int fallback)
{
  if (n && fy_node_get_type(n) == FYNT_SCALAR) {
    const struct fy_mark *m = fy_token_start_mark(fy_node_get_scalar_token(n));
    if (m) return m->line + 1;
  }
  return fallback;
}

__attribute__((format(printf, 4, 5))) static int fail(parse_ctx *p, int line, const char *field,
                                                      const char *fmt, ...)
{
  char msg[384];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  snprintf(p->err, p->errlen, "%s:%d: %s: %s", p->source, line, field, msg);
  return -1;
}

/* A mapping's entries, each with the line of its key, checked against the
 * allowed keys so that typos are reported rather than ignored. */
typedef struct {
  struct fy_node *map;
  int line; /* of the mapping's own key */
} map_ref;

static int check_keys(parse_ctx *p, map_ref m, const char *where, const char *const *allowed)
{
  void *it = NULL;
  struct fy_node_pair *pair;
  while ((pair = fy_node_mapping_iterate(m.map, &it))) {
    struct fy_node *k = fy_node_pair_key(pair);
    size_t len;
    const char *key = fy_node_get_scalar(k, &len);
    bool ok = false;
    for (int i = 0; key && allowed[i]; i++)
      ok |= strlen(allowed[i]) == len && !strncmp(allowed[i], key, len);
    if (!ok) {
      char field[160];
      snprintf(field, sizeof field, "%s%s%.*s", where, *where ? "." : "", key ? (int)len : 1, key ? key : "?");
      return fail(p, node_line(k, m.line), field, "unknown key");
    }
  }
  return 0;
}

static struct fy_node *lookup(map_ref m, const char *key, int *line)
{
  void *it = NULL;
  struct fy_node_pair *pair;
  while ((pair = fy_node_mapping_iterate(m.map, &it))) {
    size_t len;
    const char *k = fy_node_get_scalar(fy_node_pair_key(pair), &len);
    if (k && strlen(key) == len && !strncmp(k, key, len)) {
      *line = node_line(fy_node_pair_key(pair), m.line);
      return fy_node_pair_value(pair);
    }
  }
  *line = m.line;
  return NULL;
}

static void field_name(char *out, size_t n, const char *where, const char *key)
{
  snprintf(out, n, "%s%s%s", where, *where ? "." : "", key);
}

static int get_map(parse_ctx *p, map_ref parent, const char *where, const char *key, bool required,
                   map_ref *out)
{
  int line;
  struct fy_node *n = lookup(parent, key, &line);
  char field[160];
  field_name(field, sizeof field, where, key);
  out->map = NULL;
  out->line = line;
  if (!n) return required ? fail(p, parent.line, field, "missing") : 0;
  if (fy_node_get_type(n) != FYNT_MAPPING) return fail(p, line, field, "must be a mapping of key: value");
  out->map = n;
  return 0;
}

/* 1 when found, 0 when absent (and not required), -1 on error. */
static int get_number(parse_ctx *p, map_ref m, const char *where, const char *key, bool required,
                      double *value)
{
  int line;
  struct fy_node *n = lookup(m, key, &line);
  char field[160];
  field_name(field, sizeof field, where, key);
  if (!n) return required ? fail(p, m.line, field, "missing") : 0;
  p->value_line = node_line(n, line);
  size_t len;
  const char *s = fy_node_get_type(n) == FYNT_SCALAR ? fy_node_get_scalar(n, &len) : NULL;
  if (!s || len == 0 || len > 63) return fail(p, node_line(n, line), field, "must be a number");
  char buf[64];
  memcpy(buf, s, len);
  buf[len] = 0;
  char *end;
  errno = 0;
  /* YAML spells infinity .inf; C's strtod, inf. */
  double v = (!strcmp(buf, ".inf") || !strcmp(buf, ".Inf")) ? (end = buf + len, INFINITY) : strtod(buf, &end);
  if (*end || errno == ERANGE || isnan(v))
    return fail(p, node_line(n, line), field, "not a number: '%s'", buf);
  *value = v;
  return 1;
}

static int get_string(parse_ctx *p, map_ref m, const char *where, const char *key, bool required,
                      char *out, size_t outlen, int *line_out)
{
  int line;
  struct fy_node *n = lookup(m, key, &line);
  char field[160];
  field_name(field, sizeof field, where, key);
  if (line_out) *line_out = line;
  if (!n) return required ? fail(p, m.line, field, "missing") : 0;
  size_t len;
  const char *s = fy_node_get_type(n) == FYNT_SCALAR ? fy_node_get_scalar(n, &len) : NULL;
  if (!s) return fail(p, line, field, "must be text");
  if (len >= outlen) return fail(p, line, field, "longer than %zu characters", outlen - 1);
  memcpy(out, s, len);
  out[len] = 0;
  return 1;
}

static int need_positive(parse_ctx *p, int line, const char *field, double v, bool allow_inf)
{
  if (!(v > 0) || (!allow_inf && isinf(v))) return fail(p, line, field, "must be positive%s", allow_inf ? "" : " and finite");
  return 0;
}

static int parse_orbit(parse_ctx *p, map_ref root, tb_case *c)
{
  map_ref m;
  static const char *const keys[] = {"altitude", "radius", "eccentricity", "inclination_deg", "inclination", NULL};
  if (get_map(p, root, "", "orbit", true, &m) || check_keys(p, m, "orbit", keys)) return -1;
  double alt = NAN, radius = NAN, deg = NAN;
  int ha = get_number(p, m, "orbit", "altitude", false, &alt);
  const int aline = p->value_line;
  int hr = get_number(p, m, "orbit", "radius", false, &radius);
  if (ha < 0 || hr < 0) return -1;
  if (ha) p->value_line = aline;
  if (ha + hr != 1) return fail(p, m.line, "orbit", "give exactly one of altitude and radius");
  c->orbit.radius = ha ? c->gravity.Re + alt : radius;
  if (!(c->orbit.radius > c->gravity.Re) || isinf(c->orbit.radius))
    return fail(p, p->value_line, ha ? "orbit.altitude" : "orbit.radius", "the orbit must lie above the surface");
  c->orbit.eccentricity = 0;
  if (get_number(p, m, "orbit", "eccentricity", false, &c->orbit.eccentricity) < 0) return -1;
  if (!(c->orbit.eccentricity >= 0 && c->orbit.eccentricity < 1))
    return fail(p, p->value_line, "orbit.eccentricity", "must be in [0, 1)");
  int hd = get_number(p, m, "orbit", "inclination_deg", false, &deg);
  int hi = get_number(p, m, "orbit", "inclination", false, &c->orbit.inclination);
  if (hd < 0 || hi < 0) return -1;
  if (hd && hi) return fail(p, m.line, "orbit", "give inclination_deg or inclination, not both");
  if (hd) c->orbit.inclination = deg * M_PI / 180.0;
  return 0;
}

static int parse_gravity(parse_ctx *p, map_ref root, tb_case *c)
{
  c->gravity = (tb_gravity){TB_EARTH_MU, TB_EARTH_RADIUS, 0, 0, 0};
  map_ref m;
  static const char *const keys[] = {"mu", "Re", "zonal", NULL};
  if (get_map(p, root, "", "gravity", false, &m)) return -1;
  if (!m.map) return 0;
  if (check_keys(p, m, "gravity", keys)) return -1;
  if (get_number(p, m, "gravity", "mu", false, &c->gravity.mu) < 0 ||
      get_number(p, m, "gravity", "Re", false, &c->gravity.Re) < 0)
    return -1;
  if (need_positive(p, m.line, "gravity.mu", c->gravity.mu, false) ||
      need_positive(p, m.line, "gravity.Re", c->gravity.Re, false))
    return -1;
  int line;
  struct fy_node *z = lookup(m, "zonal", &line);
  if (!z) return 0;
  if (fy_node_get_type(z) != FYNT_SEQUENCE) return fail(p, line, "gravity.zonal", "must be a list such as [J2, J4]");
  void *it = NULL;
  struct fy_node *item;
  while ((item = fy_node_sequence_iterate(z, &it))) {
    size_t len;
    const char *s = fy_node_get_type(item) == FYNT_SCALAR ? fy_node_get_scalar(item, &len) : NULL;
    if (s && len == 2 && !strncmp(s, "J2", 2)) c->gravity.J2 = TB_EARTH_J2;
    else if (s && len == 2 && !strncmp(s, "J3", 2)) c->gravity.J3 = TB_EARTH_J3;
    else if (s && len == 2 && !strncmp(s, "J4", 2)) c->gravity.J4 = TB_EARTH_J4;
    else return fail(p, node_line(item, line), "gravity.zonal", "entries are J2, J3 or J4 (Earth values)");
  }
  return 0;
}

static int parse_bodies(parse_ctx *p, map_ref root, tb_case *c)
{
  int line;
  struct fy_node *seq = lookup(root, "bodies", &line);
  if (!seq) return fail(p, 1, "bodies", "missing");
  if (fy_node_get_type(seq) != FYNT_SEQUENCE) return fail(p, line, "bodies", "must be a list, lower end first");
  static const char *const keys[] = {"name", "mass", NULL};
  void *it = NULL;
  struct fy_node *item;
  c->nbodies = 0;
  while ((item = fy_node_sequence_iterate(seq, &it))) {
    if (c->nbodies == TB_CASE_MAX_BODIES) return fail(p, line, "bodies", "more than %d bodies", TB_CASE_MAX_BODIES);
    char where[32];
    snprintf(where, sizeof where, "bodies[%d]", c->nbodies);
    if (fy_node_get_type(item) != FYNT_MAPPING) return fail(p, line, where, "must be a mapping {name, mass}");
    map_ref m = {item, line};
    tb_case_body *b = &c->bodies[c->nbodies];
    int nline;
    if (check_keys(p, m, where, keys) ||
        get_string(p, m, where, "name", true, b->name, sizeof b->name, &nline) < 0)
      return -1;
    m.line = nline;
    char f[48];
    snprintf(f, sizeof f, "%s.mass", where);
    if (get_number(p, m, where, "mass", true, &b->mass) < 0) return -1;
    if (need_positive(p, p->value_line, f, b->mass, true)) return -1;
    c->nbodies++;
  }
  if (c->nbodies == 1) return fail(p, line, "bodies", "give none (a free tether) or at least two");
  return 0;
}

static int parse_tether(parse_ctx *p, map_ref root, tb_case *c)
{
  int line;
  struct fy_node *seq = lookup(root, "tether", &line);
  if (!seq) return fail(p, 1, "tether", "missing");
  if (fy_node_get_type(seq) != FYNT_SEQUENCE)
    return fail(p, line, "tether", "must be a list of segments, one per pair of consecutive bodies");
  static const char *const keys[] = {"name", "length", "EA", "damping", "mass", "beads", "discretisation", NULL};
  const int wanted = c->nbodies ? c->nbodies - 1 : 1;
  void *it = NULL;
  struct fy_node *item;
  c->nsegments = 0;
  while ((item = fy_node_sequence_iterate(seq, &it))) {
    char where[32];
    snprintf(where, sizeof where, "tether[%d]", c->nsegments);
    if (fy_node_get_type(item) != FYNT_MAPPING) return fail(p, line, where, "must be a mapping {name, length, EA}");
    map_ref m = {item, line};
    tb_case_segment *s = &c->segments[c->nsegments];
    int nline;
    if (check_keys(p, m, where, keys) || get_string(p, m, where, "name", true, s->name, sizeof s->name, &nline) < 0)
      return -1;
    if (c->nsegments == wanted) return fail(p, nline, where, "one segment more than pairs of bodies");
    m.line = nline;
    s->damping = 0;
    s->mass = 0;
    double beads = 0;
    char f[64], disc[16] = "node";
    snprintf(f, sizeof f, "%s.length", where);
    if (get_number(p, m, where, "length", true, &s->length) < 0 ||
        need_positive(p, p->value_line, f, s->length, false))
      return -1;
    snprintf(f, sizeof f, "%s.EA", where);
    if (get_number(p, m, where, "EA", true, &s->EA) < 0 || need_positive(p, p->value_line, f, s->EA, false))
      return -1;
    if (get_number(p, m, where, "damping", false, &s->damping) < 0 ||
        get_number(p, m, where, "mass", false, &s->mass) < 0 ||
        get_number(p, m, where, "beads", false, &beads) < 0 ||
        get_string(p, m, where, "discretisation", false, disc, sizeof disc, NULL) < 0)
      return -1;
    if (!(s->damping >= 0) || isinf(s->damping))
      return fail(p, nline, where, "damping must be >= 0 and finite");
    if (!(s->mass >= 0) || isinf(s->mass)) return fail(p, nline, where, "mass must be >= 0 and finite");
    if (s->mass > 0 && !(beads >= 1 && beads <= TB_CASE_MAX_BEADS && beads == floor(beads)))
      return fail(p, nline, where, "a tether with mass needs beads: an integer from 1 to %d", TB_CASE_MAX_BEADS);
    if (s->mass == 0 && beads != 0) return fail(p, nline, where, "beads need a tether mass");
    s->beads = (int)beads;
    if (!strcmp(disc, "node")) s->discretisation = TB_DISCRETISATION_NODE;
    else if (!strcmp(disc, "cell")) s->discretisation = TB_DISCRETISATION_CELL;
    else return fail(p, nline, where, "discretisation '%s' is not node or cell", disc);
    c->nsegments++;
  }
  if (c->nsegments != wanted)
    return fail(p, line, "tether", "%d segments for %d bodies: give one per pair of consecutive bodies",
                c->nsegments, c->nbodies);
  if (c->nbodies == 0 && !(c->segments[0].mass > 0 && c->segments[0].beads >= 2))
    return fail(p, line, "tether", "a free tether (no bodies) needs a mass and at least 2 beads");
  return 0;
}

static int parse_ring(parse_ctx *p, map_ref initial, tb_case *c)
{
  map_ref m;
  static const char *const keys[] = {"direction", "legendre", NULL};
  c->ring_terms = 0;
  if (get_map(p, initial, "initial", "ring", false, &m)) return -1;
  if (!m.map) return 0;
  char dir[32];
  int dline, line;
  if (check_keys(p, m, "initial.ring", keys) ||
      get_string(p, m, "initial.ring", "direction", true, dir, sizeof dir, &dline) < 0)
    return -1;
  if (!strcmp(dir, "longitudinal")) c->ring_direction = TB_RING_LONGITUDINAL;
  else if (!strcmp(dir, "in-plane")) c->ring_direction = TB_RING_IN_PLANE;
  else if (!strcmp(dir, "out-of-plane")) c->ring_direction = TB_RING_OUT_OF_PLANE;
  else return fail(p, dline, "initial.ring.direction", "'%s' is not longitudinal, in-plane or out-of-plane", dir);
  struct fy_node *seq = lookup(m, "legendre", &line);
  if (!seq || fy_node_get_type(seq) != FYNT_SEQUENCE)
    return fail(p, line, "initial.ring.legendre", "give the Legendre coefficients (m) as a list");
  void *it = NULL;
  struct fy_node *item;
  while ((item = fy_node_sequence_iterate(seq, &it))) {
    size_t len;
    const char *t = fy_node_get_type(item) == FYNT_SCALAR ? fy_node_get_scalar(item, &len) : NULL;
    char buf[64], *end;
    if (c->ring_terms == TB_RING_MAX_TERMS) return fail(p, line, "initial.ring.legendre", "at most %d terms", TB_RING_MAX_TERMS);
    if (!t || len == 0 || len >= sizeof buf) return fail(p, node_line(item, line), "initial.ring.legendre", "must be numbers");
    memcpy(buf, t, len);
    buf[len] = 0;
    double v = strtod(buf, &end);
    if (*end || !isfinite(v)) return fail(p, node_line(item, line), "initial.ring.legendre", "not a number: '%s'", buf);
    c->ring[c->ring_terms++] = v;
  }
  return 0;
}

/* An angle given in degrees (key_deg) or radians (key), default 0. */
static int get_angle(parse_ctx *p, map_ref m, const char *where, const char *key, double *rad)
{
  char kdeg[48];
  snprintf(kdeg, sizeof kdeg, "%s_deg", key);
  double deg;
  int hd = get_number(p, m, where, kdeg, false, &deg);
  int hr = get_number(p, m, where, key, false, rad);
  if (hd < 0 || hr < 0) return -1;
  if (hd && hr) return fail(p, m.line, where, "give %s or %s, not both", kdeg, key);
  if (hd) *rad = deg * M_PI / 180.0;
  return 0;
}

static int get_rate(parse_ctx *p, map_ref m, const char *where, const char *key, double *rate, double *rate_n)
{
  char kn[48];
  snprintf(kn, sizeof kn, "%s_n", key);
  int hn = get_number(p, m, where, kn, false, rate_n);
  int hr = get_number(p, m, where, key, false, rate);
  if (hn < 0 || hr < 0) return -1;
  if (hn && hr) return fail(p, m.line, where, "give %s or %s, not both", kn, key);
  return 0;
}

static int parse_initial(parse_ctx *p, map_ref root, tb_case *c)
{
  map_ref m;
  static const char *const keys[] = {"in_plane_deg", "in_plane", "out_of_plane_deg", "out_of_plane",
                                     "in_plane_rate", "in_plane_rate_n", "out_of_plane_rate",
                                     "out_of_plane_rate_n", "stretch", "ring", NULL};
  memset(&c->attitude, 0, sizeof c->attitude);
  c->theta_rate_n = c->phi_rate_n = 0;
  if (get_map(p, root, "", "initial", false, &m)) return -1;
  if (!m.map) return 0;
  if (check_keys(p, m, "initial", keys) || get_angle(p, m, "initial", "in_plane", &c->attitude.theta) ||
      get_angle(p, m, "initial", "out_of_plane", &c->attitude.phi) ||
      get_rate(p, m, "initial", "in_plane_rate", &c->attitude.theta_rate, &c->theta_rate_n) ||
      get_rate(p, m, "initial", "out_of_plane_rate", &c->attitude.phi_rate, &c->phi_rate_n) ||
      get_number(p, m, "initial", "stretch", false, &c->attitude.stretch) < 0 || parse_ring(p, m, c))
    return -1;
  if (fabs(c->attitude.phi) >= M_PI / 2) {
    int l1, l2;
    struct fy_node *a = lookup(m, "out_of_plane_deg", &l1), *b = lookup(m, "out_of_plane", &l2);
    return fail(p, node_line(a ? a : b, a ? l1 : l2), "initial.out_of_plane", "must be below 90 deg");
  }
  return 0;
}

static int parse_run(parse_ctx *p, map_ref root, tb_case *c)
{
  map_ref m;
  static const char *const keys[] = {"orbits", "t_end", "dt_out", "integrator", "rtol", NULL};
  if (get_map(p, root, "", "run", true, &m) || check_keys(p, m, "run", keys)) return -1;
  c->run = (tb_run_options){TB_INTEGRATOR_BDF, 1e-10, NAN, NAN};
  c->orbits = NAN;
  int ho = get_number(p, m, "run", "orbits", false, &c->orbits);
  if (ho > 0 && need_positive(p, p->value_line, "run.orbits", c->orbits, false)) return -1;
  int ht = get_number(p, m, "run", "t_end", false, &c->run.t_end);
  if (ht > 0 && need_positive(p, p->value_line, "run.t_end", c->run.t_end, false)) return -1;
  if (ho < 0 || ht < 0) return -1;
  if (ho + ht != 1) return fail(p, m.line, "run", "give exactly one of orbits and t_end");
  if (get_number(p, m, "run", "dt_out", true, &c->run.dt_out) < 0 ||
      need_positive(p, p->value_line, "run.dt_out", c->run.dt_out, false))
    return -1;
  int hrt = get_number(p, m, "run", "rtol", false, &c->run.rtol);
  if (hrt < 0) return -1;
  if (!(c->run.rtol > 0 && c->run.rtol < 1))
    return fail(p, hrt ? p->value_line : m.line, "run.rtol", "must be in (0, 1)");
  char name[16] = "bdf";
  int line;
  if (get_string(p, m, "run", "integrator", false, name, sizeof name, &line) < 0) return -1;
  int integ = tb_integrator_parse(name);
  if (integ < 0) return fail(p, line, "run.integrator", "'%s' is not one of bdf, adams, erk", name);
  c->run.integrator = (tb_integrator)integ;
  return 0;
}

static int parse_checks(parse_ctx *p, map_ref root, tb_case *c)
{
  int line;
  c->nchecks = 0;
  struct fy_node *seq = lookup(root, "checks", &line);
  if (!seq) return 0;
  if (fy_node_get_type(seq) != FYNT_SEQUENCE) return fail(p, line, "checks", "must be a list");
  static const char *const keys[] = {"name", "measure", "column", "expected", "tolerance", "reason", "every_n", NULL};
  void *it = NULL;
  struct fy_node *item;
  while ((item = fy_node_sequence_iterate(seq, &it))) {
    char where[32];
    snprintf(where, sizeof where, "checks[%d]", c->nchecks);
    if (c->nchecks == TB_CASE_MAX_CHECKS) return fail(p, line, "checks", "more than %d checks", TB_CASE_MAX_CHECKS);
    if (fy_node_get_type(item) != FYNT_MAPPING) return fail(p, line, where, "must be a mapping");
    map_ref m = {item, line};
    tb_check_spec *k = &c->checks[c->nchecks];
    char measure[32];
    int nline, mline;
    if (check_keys(p, m, where, keys) || get_string(p, m, where, "name", true, k->name, sizeof k->name, &nline) < 0)
      return -1;
    m.line = nline;
    k->line = nline;
    if (get_string(p, m, where, "measure", true, measure, sizeof measure, &mline) < 0 ||
        get_string(p, m, where, "column", true, k->column, sizeof k->column, NULL) < 0 ||
        get_string(p, m, where, "expected", true, k->expected, sizeof k->expected, NULL) < 0 ||
        get_number(p, m, where, "tolerance", true, &k->tolerance) < 0 ||
        get_string(p, m, where, "reason", true, k->reason, sizeof k->reason, NULL) < 0)
      return -1;
    char every[8] = "false";
    int eline;
    if (get_string(p, m, where, "every_n", false, every, sizeof every, &eline) < 0) return -1;
    if (strcmp(every, "true") && strcmp(every, "false")) return fail(p, eline, "every_n", "must be true or false");
    k->every_n = !strcmp(every, "true");
    if (!strcmp(measure, "frequency")) k->measure = TB_MEASURE_FREQUENCY;
    else if (!strcmp(measure, "amplitude")) k->measure = TB_MEASURE_AMPLITUDE;
    else if (!strcmp(measure, "max-deviation")) k->measure = TB_MEASURE_MAX_DEVIATION;
    else if (!strcmp(measure, "max-out-of-plane")) k->measure = TB_MEASURE_MAX_OUT_OF_PLANE;
    else if (!strcmp(measure, "energy-drift")) k->measure = TB_MEASURE_ENERGY_DRIFT;
    else if (!strcmp(measure, "axial-momentum-drift")) k->measure = TB_MEASURE_AXIAL_MOMENTUM_DRIFT;
    else if (!strcmp(measure, "jacobi-drift")) k->measure = TB_MEASURE_JACOBI_DRIFT;
    else if (!strcmp(measure, "energy-increase")) k->measure = TB_MEASURE_ENERGY_INCREASE;
    else if (!strcmp(measure, "decay-rate")) k->measure = TB_MEASURE_DECAY_RATE;
    else {
      char f[48];
      snprintf(f, sizeof f, "%s.measure", where);
      return fail(p, mline, f,
                  "'%s' is not one of frequency, amplitude, max-deviation, max-out-of-plane, energy-drift, "
                  "axial-momentum-drift, jacobi-drift, energy-increase, decay-rate",
                  measure);
    }
    if (!(k->tolerance > 0) || isinf(k->tolerance)) {
      char f[48];
      snprintf(f, sizeof f, "%s.tolerance", where);
      return fail(p, nline, f, "must be positive");
    }
    c->nchecks++;
  }
  return 0;
}

static int first_error(parse_ctx *p, struct fy_diag *diag)
{
  void *it = NULL;
  struct fy_diag_error *e = fy_diag_errors_iterate(diag, &it);
  if (e) return fail(p, e->line, "yaml", "%s", e->msg); /* libfyaml's lines are 1-based here */
  return fail(p, 1, "yaml", "not a valid YAML document");
}

int tb_case_parse(const char *source, const char *text, size_t len, tb_case *c, char *err, size_t errlen)
{
  parse_ctx p = {source, err, errlen, 1};
  memset(c, 0, sizeof *c);
  snprintf(c->source, sizeof c->source, "%s", source);
  struct fy_diag_cfg dcfg;
  fy_diag_cfg_default(&dcfg);
  dcfg.fp = NULL;
  dcfg.output_fn = NULL;
  struct fy_diag *diag = fy_diag_create(&dcfg);
  if (!diag) return fail(&p, 1, "yaml", "cannot create the YAML parser");
  fy_diag_set_collect_errors(diag, true);
  struct fy_parse_cfg cfg = {.flags = FYPCF_QUIET | FYPCF_COLLECT_DIAG, .diag = diag};
  struct fy_document *doc = fy_document_build_from_string(&cfg, text, len);
  int status = -1;
  if (!doc) {
    first_error(&p, diag);
    fy_diag_destroy(diag); /* unref leaves the collected errors behind */
    return -1;
  }
  struct fy_node *root = fy_document_root(doc);
  map_ref r = {root, 1};
  static const char *const keys[] = {"id", "description", "orbit", "gravity", "bodies", "tether",
                                     "initial", "run", "checks", NULL};
  if (!root || fy_node_get_type(root) != FYNT_MAPPING) {
    fail(&p, 1, "case", "the document must be a mapping (id:, orbit:, bodies:, ...)");
  } else if (!check_keys(&p, r, "", keys) &&
             get_string(&p, r, "", "id", true, c->id, sizeof c->id, NULL) > 0 &&
             get_string(&p, r, "", "description", false, c->description, sizeof c->description, NULL) >= 0 &&
             !parse_gravity(&p, r, c) && !parse_orbit(&p, r, c) && !parse_bodies(&p, r, c) &&
             !parse_tether(&p, r, c) && !parse_initial(&p, r, c) && !parse_run(&p, r, c) &&
             !parse_checks(&p, r, c)) {
    status = 0;
  }
  fy_document_destroy(doc);
  fy_diag_destroy(diag);
  return status;
}

int tb_case_load(const char *id_or_path, tb_case *c, char *err, size_t errlen)
{
  for (int i = 0; i < tb_builtin_case_count; i++)
    if (!strcmp(tb_builtin_cases[i].id, id_or_path)) {
      char source[160];
      snprintf(source, sizeof source, "testcases/%s.yaml", id_or_path);
      return tb_case_parse(source, tb_builtin_cases[i].text, strlen(tb_builtin_cases[i].text), c, err, errlen);
    }
  FILE *f = fopen(id_or_path, "rb");
  if (!f) {
    snprintf(err, errlen, "%s: no built-in case of that id and no such file (see 'tetherbench list')", id_or_path);
    return -1;
  }
  char *text = NULL;
  size_t len = 0, cap = 0;
  for (;;) {
    if (len + 4096 > cap) {
      cap = cap ? 2 * cap : 8192;
      char *t = realloc(text, cap);
      if (!t) break;
      text = t;
    }
    size_t got = fread(text + len, 1, cap - len, f);
    len += got;
    if (got == 0) break;
  }
  bool bad = ferror(f) || !text;
  fclose(f);
  if (bad) {
    free(text);
    snprintf(err, errlen, "%s:1: file: cannot be read", id_or_path);
    return -1;
  }
  int status = tb_case_parse(id_or_path, text, len, c, err, errlen);
  free(text);
  return status;
}

double tb_case_nominal_rate(const tb_case *c) { return tb_orbit_rate(c->gravity.mu, c->orbit.radius); }

void tb_case_set_beads(tb_case *c, int beads)
{
  for (int k = 0; k < c->nsegments; k++)
    if (c->segments[k].mass > 0) c->segments[k].beads = beads;
}

const tb_case_segment *tb_case_massive_segment(const tb_case *c)
{
  const tb_case_segment *found = NULL;
  for (int k = 0; k < c->nsegments; k++)
    if (c->segments[k].mass > 0) {
      if (found) return NULL;
      found = &c->segments[k];
    }
  return found;
}

/* Lumped mass of case body i: node-based segments put half a piece's mass
 * into each end body. */
static double lumped_mass(const tb_case *c, int i)
{
  double m = c->bodies[i].mass;
  for (int k = i - 1; k <= i; k++)
    if (k >= 0 && k < c->nsegments && c->segments[k].mass > 0 &&
        c->segments[k].discretisation == TB_DISCRETISATION_NODE)
      m += 0.5 * c->segments[k].mass / (c->segments[k].beads + 1);
  return m;
}

/*
 * A massive segment of N beads. Between end bodies: node-based, N beads at
 * the interior nodes of N + 1 equal pieces (end half-masses lumped into the
 * bodies); cell-centred, N equal beads at the centres of N cells, half cells
 * to the bodies. Free ends (no bodies): node-based, N beads at the nodes of
 * N - 1 pieces with half-mass end beads; cell-centred, N equal beads, N - 1
 * pieces. Adds the beads and the pieces between them after body `prev`
 * (-1: none); returns the last bead, or a negative status.
 */
static int add_beads(tb_system *sys, const tb_case_segment *s, int prev, bool free_ends, int *piece)
{
  const int N = s->beads;
  const bool node = s->discretisation == TB_DISCRETISATION_NODE;
  char name[2 * TB_NAME_MAX];
  for (int b = 1; b <= N; b++) {
    double m, len;
    if (free_ends) {
      m = node ? s->mass / (N - 1) * ((b == 1 || b == N) ? 0.5 : 1.0) : s->mass / N;
      len = node ? s->length / (N - 1) : s->length / N;
    } else {
      m = node ? s->mass / (N + 1) : s->mass / N;
      len = node ? s->length / (N + 1) : (b == 1 ? 0.5 : 1.0) * s->length / N;
    }
    snprintf(name, sizeof name, "%s.b%d", s->name, b);
    int idx = tb_system_add_body(sys, name, m);
    if (idx < 0) return idx;
    if (prev >= 0) {
      snprintf(name, sizeof name, "%s.s%d", s->name, ++*piece);
      int st = tb_system_add_segment(sys, name, prev, len, s->EA, s->damping);
      if (st < 0) return st;
    }
    prev = idx;
  }
  return prev;
}

tb_system *tb_case_build(tb_case *c, char *err, size_t errlen)
{
  tb_system *sys = tb_system_create();
  if (!sys) {
    snprintf(err, errlen, "%s: out of memory", c->source);
    return NULL;
  }
  const double n = tb_case_nominal_rate(c);
  tb_attitude a = c->attitude;
  if (c->theta_rate_n != 0) a.theta_rate = c->theta_rate_n * n;
  if (c->phi_rate_n != 0) a.phi_rate = c->phi_rate_n * n;
  int status = tb_system_set_id(sys, c->id);
  if (!status) status = tb_system_set_gravity(sys, &c->gravity);
  if (!status) status = tb_system_set_orbit(sys, &c->orbit);
  if (!status) status = tb_system_set_attitude(sys, &a);
  if (!status && c->ring_terms) status = tb_system_set_ring(sys, c->ring_direction, c->ring_terms, c->ring);
  int piece = 0;
  if (!status && c->nbodies == 0) {
    int last = add_beads(sys, &c->segments[0], -1, true, &piece);
    if (last < 0) status = last;
  }
  /* The chain in order: body, the beads of the segment above it, body, ... */
  int prev = -1;
  for (int i = 0; !status && i < c->nbodies; i++) {
    const tb_case_segment *below = i > 0 ? &c->segments[i - 1] : NULL;
    piece = 0;
    if (below && below->mass > 0) {
      prev = add_beads(sys, below, prev, false, &piece);
      if (prev < 0) {
        status = prev;
        break;
      }
    }
    int idx = tb_system_add_body(sys, c->bodies[i].name, lumped_mass(c, i));
    if (idx < 0) {
      status = idx;
      break;
    }
    if (below) {
      char name[2 * TB_NAME_MAX];
      double len = below->length;
      if (below->mass > 0) {
        const bool node = below->discretisation == TB_DISCRETISATION_NODE;
        len = node ? below->length / (below->beads + 1) : 0.5 * below->length / below->beads;
        snprintf(name, sizeof name, "%s.s%d", below->name, piece + 1);
      } else {
        snprintf(name, sizeof name, "%s", below->name);
      }
      int st = tb_system_add_segment(sys, name, prev, len, below->EA, below->damping);
      if (st < 0) status = st;
    }
    prev = idx;
  }
  if (!status) status = tb_system_prepare(sys);
  if (status) {
    snprintf(err, errlen, "%s: %s", c->source, tb_system_error(sys));
    tb_system_free(sys);
    return NULL;
  }
  if (isnan(c->run.t_end)) c->run.t_end = c->orbits * 2.0 * M_PI / tb_system_orbit_rate(sys);
  return sys;
}
