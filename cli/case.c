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
  size_t len;
  const char *s = fy_node_get_type(n) == FYNT_SCALAR ? fy_node_get_scalar(n, &len) : NULL;
  if (!s || len == 0 || len > 63) return fail(p, node_line(n, line), field, "must be a number");
  char buf[64];
  memcpy(buf, s, len);
  buf[len] = 0;
  char *end;
  errno = 0;
  double v = strtod(buf, &end);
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
  int hr = get_number(p, m, "orbit", "radius", false, &radius);
  if (ha < 0 || hr < 0) return -1;
  if (ha + hr != 1) return fail(p, m.line, "orbit", "give exactly one of altitude and radius");
  c->orbit.radius = ha ? c->gravity.Re + alt : radius;
  if (!(c->orbit.radius > c->gravity.Re) || isinf(c->orbit.radius))
    return fail(p, m.line, ha ? "orbit.altitude" : "orbit.radius", "the orbit must lie above the surface");
  c->orbit.eccentricity = 0;
  if (get_number(p, m, "orbit", "eccentricity", false, &c->orbit.eccentricity) < 0) return -1;
  if (!(c->orbit.eccentricity >= 0 && c->orbit.eccentricity < 1))
    return fail(p, m.line, "orbit.eccentricity", "must be in [0, 1)");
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
    if (get_number(p, m, where, "mass", true, &b->mass) < 0) return -1;
    if (need_positive(p, nline, where, b->mass, true)) return -1;
    c->nbodies++;
  }
  if (c->nbodies < 2) return fail(p, line, "bodies", "at least two bodies are needed");
  return 0;
}

static int parse_tether(parse_ctx *p, map_ref root, tb_case *c)
{
  int line;
  struct fy_node *seq = lookup(root, "tether", &line);
  if (!seq) return fail(p, 1, "tether", "missing");
  if (fy_node_get_type(seq) != FYNT_SEQUENCE)
    return fail(p, line, "tether", "must be a list of segments, one per pair of consecutive bodies");
  static const char *const keys[] = {"name", "length", "EA", "damping", NULL};
  void *it = NULL;
  struct fy_node *item;
  c->nsegments = 0;
  while ((item = fy_node_sequence_iterate(seq, &it))) {
    char where[32];
    snprintf(where, sizeof where, "tether[%d]", c->nsegments);
    if (c->nsegments == c->nbodies - 1) return fail(p, line, where, "one segment more than pairs of bodies");
    if (fy_node_get_type(item) != FYNT_MAPPING) return fail(p, line, where, "must be a mapping {name, length, EA}");
    map_ref m = {item, line};
    tb_case_segment *s = &c->segments[c->nsegments];
    int nline;
    if (check_keys(p, m, where, keys) || get_string(p, m, where, "name", true, s->name, sizeof s->name, &nline) < 0)
      return -1;
    m.line = nline;
    s->damping = 0;
    char f[64];
    if (get_number(p, m, where, "length", true, &s->length) < 0 ||
        get_number(p, m, where, "EA", true, &s->EA) < 0 ||
        get_number(p, m, where, "damping", false, &s->damping) < 0)
      return -1;
    snprintf(f, sizeof f, "%s.length", where);
    if (need_positive(p, nline, f, s->length, false)) return -1;
    snprintf(f, sizeof f, "%s.EA", where);
    if (need_positive(p, nline, f, s->EA, false)) return -1;
    if (!(s->damping >= 0) || isinf(s->damping))
      return fail(p, nline, where, "damping must be >= 0 and finite");
    c->nsegments++;
  }
  if (c->nsegments != c->nbodies - 1)
    return fail(p, line, "tether", "%d segments for %d bodies: give one per pair of consecutive bodies",
                c->nsegments, c->nbodies);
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
                                     "out_of_plane_rate_n", "stretch", NULL};
  memset(&c->attitude, 0, sizeof c->attitude);
  c->theta_rate_n = c->phi_rate_n = 0;
  if (get_map(p, root, "", "initial", false, &m)) return -1;
  if (!m.map) return 0;
  if (check_keys(p, m, "initial", keys) || get_angle(p, m, "initial", "in_plane", &c->attitude.theta) ||
      get_angle(p, m, "initial", "out_of_plane", &c->attitude.phi) ||
      get_rate(p, m, "initial", "in_plane_rate", &c->attitude.theta_rate, &c->theta_rate_n) ||
      get_rate(p, m, "initial", "out_of_plane_rate", &c->attitude.phi_rate, &c->phi_rate_n) ||
      get_number(p, m, "initial", "stretch", false, &c->attitude.stretch) < 0)
    return -1;
  if (fabs(c->attitude.phi) >= M_PI / 2) return fail(p, m.line, "initial.out_of_plane", "must be below 90 deg");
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
  int ht = get_number(p, m, "run", "t_end", false, &c->run.t_end);
  if (ho < 0 || ht < 0) return -1;
  if (ho + ht != 1) return fail(p, m.line, "run", "give exactly one of orbits and t_end");
  if (ho && need_positive(p, m.line, "run.orbits", c->orbits, false)) return -1;
  if (ht && need_positive(p, m.line, "run.t_end", c->run.t_end, false)) return -1;
  if (get_number(p, m, "run", "dt_out", true, &c->run.dt_out) < 0 ||
      need_positive(p, m.line, "run.dt_out", c->run.dt_out, false) ||
      get_number(p, m, "run", "rtol", false, &c->run.rtol) < 0)
    return -1;
  if (!(c->run.rtol > 0 && c->run.rtol < 1)) return fail(p, m.line, "run.rtol", "must be in (0, 1)");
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
  static const char *const keys[] = {"name", "measure", "column", "expected", "tolerance", "reason", NULL};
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
    if (!strcmp(measure, "frequency")) k->measure = TB_MEASURE_FREQUENCY;
    else if (!strcmp(measure, "amplitude")) k->measure = TB_MEASURE_AMPLITUDE;
    else if (!strcmp(measure, "max-deviation")) k->measure = TB_MEASURE_MAX_DEVIATION;
    else if (!strcmp(measure, "max-out-of-plane")) k->measure = TB_MEASURE_MAX_OUT_OF_PLANE;
    else if (!strcmp(measure, "energy-drift")) k->measure = TB_MEASURE_ENERGY_DRIFT;
    else if (!strcmp(measure, "axial-momentum-drift")) k->measure = TB_MEASURE_AXIAL_MOMENTUM_DRIFT;
    else if (!strcmp(measure, "jacobi-drift")) k->measure = TB_MEASURE_JACOBI_DRIFT;
    else if (!strcmp(measure, "energy-increase")) k->measure = TB_MEASURE_ENERGY_INCREASE;
    else if (!strcmp(measure, "decay-rate")) k->measure = TB_MEASURE_DECAY_RATE;
    else
      return fail(p, mline, "measure",
                  "'%s' is not one of frequency, amplitude, max-deviation, max-out-of-plane, energy-drift, "
                  "axial-momentum-drift, jacobi-drift, energy-increase, decay-rate",
                  measure);
    if (!(k->tolerance > 0) || isinf(k->tolerance)) return fail(p, nline, "tolerance", "must be positive");
    c->nchecks++;
  }
  return 0;
}

static int first_error(parse_ctx *p, struct fy_diag *diag)
{
  void *it = NULL;
  struct fy_diag_error *e = fy_diag_errors_iterate(diag, &it);
  if (e) return fail(p, e->line + 1, "yaml", "%s", e->msg);
  return fail(p, 1, "yaml", "not a valid YAML document");
}

int tb_case_parse(const char *source, const char *text, size_t len, tb_case *c, char *err, size_t errlen)
{
  parse_ctx p = {source, err, errlen};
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
    fy_diag_unref(diag);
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
  fy_diag_unref(diag);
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
  for (int i = 0; !status && i < c->nbodies; i++)
    status = tb_system_add_body(sys, c->bodies[i].name, c->bodies[i].mass) < 0 ? -1 : 0;
  for (int k = 0; !status && k < c->nsegments; k++)
    status = tb_system_add_segment(sys, c->segments[k].name, k, c->segments[k].length, c->segments[k].EA,
                                   c->segments[k].damping) < 0 ? -1 : 0;
  if (!status) status = tb_system_prepare(sys);
  if (status) {
    snprintf(err, errlen, "%s: %s", c->source, tb_system_error(sys));
    tb_system_free(sys);
    return NULL;
  }
  if (isnan(c->run.t_end)) c->run.t_end = c->orbits * 2.0 * M_PI / tb_system_orbit_rate(sys);
  return sys;
}
