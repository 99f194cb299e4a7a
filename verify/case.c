/*
 * case.c - case files: YAML (libfyaml) to tb_case_spec, with
 * "file:line: field: problem" messages for every defect.
 *
 * Before libfyaml sees the text it is pre-scanned (size, UTF-8, control
 * bytes, directives): fuzzing found libfyaml 0.7.12 hanging for ever on a
 * directive line followed by a stray byte ("%\xDD"), so what a case file may
 * contain is narrowed to what one needs (docs/cases.md, "File rules").
 */
#include "verify_impl.h"
#include "tb_stream.h"

#include <errno.h>
#include <fcntl.h>
#include <unistd.h>
#include <libfyaml.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* Sanity bounds that keep a case physical and a run finite; each message says which. */
#define MAX_ORBITS 10000.0  /* run length */
#define MAX_ROWS 1.0e7      /* output rows, t_end / dt_out */
#define MIN_RTOL 1e-15      /* below: beyond double precision */
#define MAX_RTOL 1e-2
#define MAX_ZONAL 0.1       /* |J_n|: Earth's J2 is 1.1e-3, Jupiter's 1.5e-2 */

typedef struct {
  const char *source;
  tb_case *c;     /* where messages go; NULL: into error (the data base) */
  int value_line; /* line of the last value read, for range errors */
  char *error;    /* the data base's message buffer (c NULL) */
  size_t error_size;
  const char *prefix; /* prepended to fields: the data base entry being read ("orbits[0].") */
  bool in_database;   /* reading the data base: no references to it */
} parse_ctx;

/* ---- messages ---- */

int tb_case_fail(tb_case *c, int status, const char *fmt, ...)
{
  char raw[sizeof c->error];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(raw, sizeof raw, fmt, ap);
  va_end(ap);
  tb_sanitize(c->error, sizeof c->error, raw);
  return status;
}

__attribute__((format(printf, 4, 5))) static int fail(parse_ctx *p, int line, const char *field, const char *fmt,
                                                      ...)
{
  char msg[600];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  const char *prefix = p->prefix ? p->prefix : "";
  if (p->c) return tb_case_fail(p->c, TB_VERIFY_ECASE, "%s:%d: %s%s: %s", p->source, line, prefix, field, msg);
  char raw[1024];
  snprintf(raw, sizeof raw, "%s:%d: %s%s: %s", p->source, line, prefix, field, msg);
  tb_sanitize(p->error, p->error_size, raw);
  return TB_VERIFY_ECASE;
}

/* ---- the pre-scan ---- */

/* Length of the UTF-8 sequence at s (at most n bytes), 0 when invalid. */
static size_t utf8_length(const unsigned char *s, size_t n)
{
  size_t len;
  unsigned cp;
  if (s[0] < 0x80) return 1;
  if ((s[0] & 0xe0) == 0xc0) len = 2, cp = s[0] & 0x1f;
  else if ((s[0] & 0xf0) == 0xe0) len = 3, cp = s[0] & 0x0f;
  else if ((s[0] & 0xf8) == 0xf0) len = 4, cp = s[0] & 0x07;
  else return 0;
  if (len > n) return 0;
  for (size_t i = 1; i < len; i++) {
    if ((s[i] & 0xc0) != 0x80) return 0;
    cp = (cp << 6) | (s[i] & 0x3f);
  }
  /* overlong forms, surrogates and beyond U+10FFFF */
  if ((len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && (cp < 0x10000 || cp > 0x10ffff)) ||
      (cp >= 0xd800 && cp <= 0xdfff))
    return 0;
  return len;
}

static int prescan(parse_ctx *p, const char *text, size_t len)
{
  if (len > TB_CASE_MAX_BYTES)
    return fail(p, 1, "file", "larger than %d bytes (a case file is a page of YAML)", TB_CASE_MAX_BYTES);
  const unsigned char *s = (const unsigned char *)text;
  int line = 1;
  bool line_start = true;
  /* a byte order mark is not content: a directive may follow it */
  const size_t bom = len >= 3 && s[0] == 0xef && s[1] == 0xbb && s[2] == 0xbf ? 3 : 0;
  for (size_t i = bom; i < len;) {
    const unsigned char b = s[i];
    if (line_start && b == '%')
      return fail(p, line, "yaml", "directives ('%%' lines) are not supported in case files");
    line_start = false;
    /* YAML breaks lines at LF, CR LF and a lone CR: count them as libfyaml
     * does, and a directive after a lone CR is at the start of a line too. */
    if (b == '\n' || (b == '\r' && (i + 1 == len || s[i + 1] != '\n'))) {
      line++;
      line_start = true;
      i++;
      continue;
    }
    if (b == 0) return fail(p, line, "file", "contains a NUL byte (not a text file)");
    /* Two '' escapes in a row inside a single-quoted scalar make libfyaml
     * 0.7 (Debian 12) leak its text iterator (upstream libfyaml issue 233,
     * fixed after 0.9); no case needs them. */
    if (b == '\'' && len - i >= 4 && !memcmp(s + i, "''''", 4))
      return fail(p, line, "yaml", "four single quotes in a row: write a quote inside double quotes (\"it's\")");
    if ((b < 0x20 && b != '\t' && b != '\r') || b == 0x7f)
      return fail(p, line, "file", "contains the control byte 0x%02x", b);
    const size_t n = utf8_length(s + i, len - i);
    if (!n) return fail(p, line, "file", "byte 0x%02x is not UTF-8 text", b);
    i += n;
  }
  return 0;
}

/* ---- YAML helpers ---- */

static int node_line(struct fy_node *n, int fallback)
{
  if (n && fy_node_get_type(n) == FYNT_SCALAR) {
    const struct fy_mark *m = fy_token_start_mark(fy_node_get_scalar_token(n));
    if (m) return m->line + 1;
  }
  return fallback;
}

/* The line a list item starts on: a scalar's own, a mapping's or list's
 * first entry's (libfyaml 0.7 keeps marks on tokens, not on collections). */
static int item_line(struct fy_node *n, int fallback)
{
  if (!n) return fallback;
  if (fy_node_get_type(n) == FYNT_SCALAR) return node_line(n, fallback);
  void *it = NULL;
  if (fy_node_get_type(n) == FYNT_MAPPING) {
    struct fy_node_pair *pair = fy_node_mapping_iterate(n, &it);
    return pair ? item_line(fy_node_pair_key(pair), fallback) : fallback;
  }
  return item_line(fy_node_sequence_iterate(n, &it), fallback);
}

/* A mapping and the line of its own key. */
typedef struct {
  struct fy_node *map;
  int line;
} map_ref;

static void field_name(char *out, size_t n, const char *where, const char *key)
{
  snprintf(out, n, "%s%s%s", where, *where ? "." : "", key);
}

/* Every key of m must be one of allowed: a typo is reported, never ignored. */
static int check_keys(parse_ctx *p, map_ref m, const char *where, const char *const *allowed)
{
  void *it = NULL;
  struct fy_node_pair *pair;
  while ((pair = fy_node_mapping_iterate(m.map, &it))) {
    struct fy_node *k = fy_node_pair_key(pair);
    size_t len = 0;
    const char *key = fy_node_get_type(k) == FYNT_SCALAR ? fy_node_get_scalar(k, &len) : NULL;
    bool ok = false;
    for (int i = 0; key && allowed[i]; i++) ok |= strlen(allowed[i]) == len && !strncmp(allowed[i], key, len);
    if (!ok) {
      char field[200];
      snprintf(field, sizeof field, "%s%s%.*s", where, *where ? "." : "", key ? (int)(len > 60 ? 60 : len) : 1,
               key ? key : "?");
      return fail(p, node_line(k, m.line), field, "unknown key");
    }
    /* A key given twice is ambiguous (YAML says so; some readers keep the last). */
    void *it2 = NULL;
    struct fy_node_pair *other;
    while ((other = fy_node_mapping_iterate(m.map, &it2)) && other != pair) {
      size_t l2;
      const char *k2 = fy_node_get_scalar(fy_node_pair_key(other), &l2);
      if (k2 && l2 == len && !strncmp(k2, key, len)) {
        char field[200];
        snprintf(field, sizeof field, "%s%s%.*s", where, *where ? "." : "", (int)(len > 60 ? 60 : len), key);
        return fail(p, node_line(k, m.line), field, "given twice");
      }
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

static int get_map(parse_ctx *p, map_ref parent, const char *where, const char *key, bool required, map_ref *out)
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

/*
 * A number as YAML 1.1 and 1.2 readers both read it: an integer without
 * leading zeros (1.1 reads 010 as octal), or a decimal with a point and, if
 * an exponent is given, a signed one (1.1 reads 1e5 and 6.0e4 as text), or
 * .inf. Returns 0 when s is such a number; else -1, with the portable
 * spelling of the same value in suggest when there is one.
 */
static int portable_number(const char *s, char *suggest, size_t n)
{
  *suggest = 0;
  const char *q = s, *sign = "";
  if (*q == '+' || *q == '-') sign = *q == '-' ? "-" : "+", q++;
  if (!strcmp(q, ".inf") || !strcmp(q, ".Inf") || !strcmp(q, ".INF")) return 0;
  if (!strcasecmp(q, "inf") || !strcasecmp(q, "infinity")) {
    snprintf(suggest, n, "as %s.inf (YAML's infinity)", sign);
    return -1;
  }
  const char *ip = q;
  while (*q >= '0' && *q <= '9') q++;
  const int ni = (int)(q - ip);
  const char *fp = q;
  int nf = 0;
  const bool point = *q == '.';
  if (point) {
    fp = ++q;
    while (*q >= '0' && *q <= '9') q++;
    nf = (int)(q - fp);
  }
  if (!ni && !nf) return -1;
  const char *es = "", *ep = q;
  int ne = 0;
  const bool exponent = *q == 'e' || *q == 'E';
  if (exponent) {
    q++;
    if (*q == '+' || *q == '-') es = *q == '-' ? "-" : "+", q++;
    ep = q;
    while (*q >= '0' && *q <= '9') q++;
    ne = (int)(q - ep);
    if (!ne) return -1;
  }
  if (*q) return -1;
  if (*sign && !ni) {
    /* YAML 1.1 reads a signed number with no digit before its point (-.5) as text */
    snprintf(suggest, n, "as %s0.%.*s%s%s%.*s (YAML 1.1 readers such as PyYAML read '%s' as text)", sign, nf, fp,
             exponent ? "e" : "", exponent ? (*es ? es : "+") : "", ne, ep, s);
    return -1;
  }
  if (!point && !exponent) {
    if (ni == 1 || ip[0] != '0') return 0;
    snprintf(suggest, n, "without leading zeros (YAML 1.1 reads them as octal)");
    return -1;
  }
  if (!exponent || (point && *es)) return 0;
  snprintf(suggest, n, "as %s%.*s.%.*se%s%.*s (YAML 1.1 readers such as PyYAML read '%s' as text)", sign,
           ni ? ni : 1, ni ? ip : "0", nf ? nf : 1, nf ? fp : "0", *es ? es : "+", ne, ep, s);
  return -1;
}

/* The number a scalar node holds, written portably (above): 0, or -1 with the message. */
static int scalar_number(parse_ctx *p, struct fy_node *n, int line, const char *field, double *value)
{
  size_t len;
  const char *s = n && fy_node_get_type(n) == FYNT_SCALAR ? fy_node_get_scalar(n, &len) : NULL;
  if (!s || len == 0) return fail(p, line, field, "must be a number");
  if (len > 63) return fail(p, line, field, "must be a number (of at most 63 characters)");
  char buf[64];
  memcpy(buf, s, len);
  buf[len] = 0;
  if (fy_node_get_style(n) == FYNS_ALIAS) return fail(p, line, field, "aliases (*%s) are not supported in case files", buf);
  char *end, suggest[160] = "";
  errno = 0;
  const char *inf = buf[0] == '+' || buf[0] == '-' ? buf + 1 : buf;
  double v = (!strcmp(inf, ".inf") || !strcmp(inf, ".Inf") || !strcmp(inf, ".INF"))
               ? (end = buf + len, buf[0] == '-' ? -INFINITY : INFINITY)
               : strtod(buf, &end);
  if (*end || errno == ERANGE || isnan(v) || memchr(buf, 0, len))
    return fail(p, line, field, "not a number: '%.*s'", (int)len, buf);
  /* YAML reads a quoted or tagged scalar as whatever its quotes or tag say */
  if (fy_node_get_style(n) != FYNS_PLAIN)
    return fail(p, line, field, "'%s' is quoted: write the number without quotes (YAML reads quoted numbers as text)",
                buf);
  size_t tlen;
  if (fy_node_get_tag(n, &tlen)) return fail(p, line, field, "'%s' has a tag: write the number without one", buf);
  if (portable_number(buf, suggest, sizeof suggest))
    return fail(p, line, field, "'%s': write it %s", buf, *suggest ? suggest : "as a plain decimal number");
  *value = v;
  return 0;
}

/* 1 when found, 0 when absent (and not required), -1 on error. */
static int get_number(parse_ctx *p, map_ref m, const char *where, const char *key, bool required, double *value)
{
  int line;
  struct fy_node *n = lookup(m, key, &line);
  char field[160];
  field_name(field, sizeof field, where, key);
  if (!n) return required ? fail(p, m.line, field, "missing") : 0;
  line = node_line(n, line);
  p->value_line = line;
  return scalar_number(p, n, line, field, value) ? -1 : 1;
}

static int get_string(parse_ctx *p, map_ref m, const char *where, const char *key, bool required, char *out,
                      size_t outlen, int *line_out)
{
  int line;
  struct fy_node *n = lookup(m, key, &line);
  char field[160];
  field_name(field, sizeof field, where, key);
  if (!n) {
    if (line_out) *line_out = line;
    return required ? fail(p, m.line, field, "missing") : 0;
  }
  line = node_line(n, line);
  if (line_out) *line_out = line;
  size_t len;
  const char *s = fy_node_get_type(n) == FYNT_SCALAR ? fy_node_get_scalar(n, &len) : NULL;
  if (!s) return fail(p, line, field, "must be text");
  if (fy_node_get_style(n) == FYNS_ALIAS)
    return fail(p, line, field, "aliases (*%.*s) are not supported in case files", (int)(len > 60 ? 60 : len), s);
  if (len >= outlen) return fail(p, line, field, "longer than %zu characters", outlen - 1);
  if (memchr(s, '\0', len)) return fail(p, line, field, "contains a NUL character");
  memcpy(out, s, len);
  out[len] = 0;
  return 1;
}

static int need_positive(parse_ctx *p, int line, const char *field, double v, bool allow_inf)
{
  if (!(v > 0) || (!allow_inf && isinf(v)))
    return fail(p, line, field, "must be positive%s", allow_inf ? "" : " and finite");
  return 0;
}

/* Names: letters, digits, '_', '-', '.', not starting with '.'. */
static bool valid_name(const char *s)
{
  if (!*s || *s == '.') return false;
  for (; *s; s++) {
    const char ch = *s;
    if (!((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_' ||
          ch == '-' || ch == '.'))
      return false;
  }
  return true;
}

/* Body and segment names become column prefixes: these are the record's own. */
static bool reserved_name(const char *s) { return !strcmp(s, "t") || !strcmp(s, "cm") || !strcmp(s, "line"); }

static int check_name(parse_ctx *p, int line, const char *field, const char *name)
{
  if (!valid_name(name))
    return fail(p, line, field, "'%s': use letters, digits, '_', '-' and '.' (not first)", name);
  if (reserved_name(name)) return fail(p, line, field, "'%s' is reserved for the record's own columns", name);
  return 0;
}

/* ---- sections ---- */

/* The data base's part (below): `orbit: NAME` and `system: NAME`. */
static bool orbit_is_reference(parse_ctx *p, map_ref root);
static int parse_crawl(parse_ctx *p, map_ref root, tb_case_spec *c);
static int parse_orbit_reference(parse_ctx *p, map_ref root, tb_case_spec *c);
static int parse_system_reference(parse_ctx *p, map_ref root, tb_case_spec *c);
static int refuse_overrides(parse_ctx *p, map_ref root, const char *key, const char *needs);

static int parse_gravity(parse_ctx *p, map_ref root, tb_case_spec *c)
{
  map_ref m;
  static const char *const keys[] = {"mu", "Re", "J2", "J3", "J4", NULL};
  memset(&c->gravity, 0, sizeof c->gravity);
  int oline;
  struct fy_node *on = lookup(root, "orbit", &oline);
  /* the data base's orbit gives it (or orbit: is neither a name nor a mapping: that is said first) */
  if (orbit_is_reference(p, root) || (on && fy_node_get_type(on) == FYNT_SEQUENCE)) return 0;
  if (get_map(p, root, "", "gravity", true, &m) || check_keys(p, m, "gravity", keys)) return -1;
  c->gravity_line = m.line;
  if (get_number(p, m, "gravity", "mu", true, &c->gravity.mu) < 0 ||
      need_positive(p, p->value_line, "gravity.mu", c->gravity.mu, false) ||
      get_number(p, m, "gravity", "Re", true, &c->gravity.Re) < 0 ||
      need_positive(p, p->value_line, "gravity.Re", c->gravity.Re, false))
    return -1;
  static const char *const zonal[3] = {"J2", "J3", "J4"};
  double *J[3] = {&c->gravity.J2, &c->gravity.J3, &c->gravity.J4};
  for (int k = 0; k < 3; k++) {
    const int h = get_number(p, m, "gravity", zonal[k], false, J[k]);
    if (h < 0) return -1;
    if (h && !(fabs(*J[k]) <= MAX_ZONAL)) {
      char f[32];
      snprintf(f, sizeof f, "gravity.%s", zonal[k]);
      return fail(p, p->value_line, f, "%g is not a planet's zonal coefficient (|J| <= %g)", *J[k], MAX_ZONAL);
    }
  }
  return 0;
}

static int parse_orbit(parse_ctx *p, map_ref root, tb_case_spec *c)
{
  map_ref m;
  static const char *const keys[] = {"altitude", "radius", "eccentricity", "inclination_deg", "inclination", NULL};
  if (orbit_is_reference(p, root)) return parse_orbit_reference(p, root, c);
  if (refuse_overrides(p, root, "orbit_overrides", "orbit: NAME (an orbit of the data base)")) return -1;
  int oline;
  struct fy_node *on = lookup(root, "orbit", &oline);
  if (on && fy_node_get_type(on) == FYNT_SEQUENCE)
    return fail(p, oline, "orbit", "must be a mapping of key: value or the name of an orbit of the data base");
  if (get_map(p, root, "", "orbit", true, &m) || check_keys(p, m, "orbit", keys)) return -1;
  c->orbit_line = m.line;
  double alt = NAN, radius = NAN, deg = NAN;
  const int ha = get_number(p, m, "orbit", "altitude", false, &alt);
  const int aline = p->value_line;
  const int hr = get_number(p, m, "orbit", "radius", false, &radius);
  if (ha < 0 || hr < 0) return -1;
  if (ha) p->value_line = aline;
  if (ha + hr != 1) return fail(p, m.line, "orbit", "give exactly one of altitude and radius");
  c->radius = ha ? c->gravity.Re + alt : radius;
  if (!(c->radius > c->gravity.Re) || isinf(c->radius))
    return fail(p, p->value_line, ha ? "orbit.altitude" : "orbit.radius", "the orbit must lie above the surface (Re)");
  const int rline = p->value_line;
  c->eccentricity = 0;
  if (get_number(p, m, "orbit", "eccentricity", false, &c->eccentricity) < 0) return -1;
  if (!(c->eccentricity >= 0 && c->eccentricity < 1))
    return fail(p, p->value_line, "orbit.eccentricity", "must be in [0, 1)");
  const int hd = get_number(p, m, "orbit", "inclination_deg", false, &deg);
  const int hi = get_number(p, m, "orbit", "inclination", false, &c->inclination);
  if (hd < 0 || hi < 0) return -1;
  if (hd && hi) return fail(p, m.line, "orbit", "give inclination_deg or inclination, not both");
  if (hd) c->inclination = deg * M_PI / 180.0;
  if (!(fabs(c->inclination) <= M_PI)) return fail(p, p->value_line, "orbit.inclination", "must be within +-180 deg");
  p->value_line = rline;
  return 0;
}

static int parse_bodies(parse_ctx *p, map_ref root, tb_case_spec *c)
{
  int line;
  if (!p->in_database && lookup(root, "system", &line)) return parse_system_reference(p, root, c);
  if (!p->in_database && refuse_overrides(p, root, "tether_overrides", "system: NAME (a system of the data base)"))
    return -1;
  struct fy_node *seq = lookup(root, "bodies", &line);
  c->bodies_line = line;
  if (!seq) return fail(p, root.line, "bodies", "missing");
  if (fy_node_get_type(seq) != FYNT_SEQUENCE) return fail(p, line, "bodies", "must be a list, lower end first");
  static const char *const keys[] = {"name", "mass", "drag", NULL};
  void *it = NULL;
  struct fy_node *item;
  c->nbodies = 0;
  int infinite = -1;
  int mass_line[TB_CASE_MAX_BODIES];
  while ((item = fy_node_sequence_iterate(seq, &it))) {
    const int iline = item_line(item, line);
    if (c->nbodies == TB_CASE_MAX_BODIES) return fail(p, iline, "bodies", "more than %d bodies", TB_CASE_MAX_BODIES);
    char where[32];
    snprintf(where, sizeof where, "bodies[%d]", c->nbodies);
    if (fy_node_get_type(item) != FYNT_MAPPING) return fail(p, iline, where, "must be a mapping {name, mass}");
    map_ref m = {item, iline};
    tb_case_body *b = &c->bodies[c->nbodies];
    int nline;
    char f[48];
    if (check_keys(p, m, where, keys) || get_string(p, m, where, "name", true, b->name, sizeof b->name, &nline) < 0)
      return -1;
    snprintf(f, sizeof f, "%s.name", where);
    if (check_name(p, nline, f, b->name)) return -1;
    for (int i = 0; i < c->nbodies; i++)
      if (!strcmp(c->bodies[i].name, b->name)) return fail(p, nline, f, "'%s' is the name of bodies[%d] too", b->name, i);
    m.line = b->line = nline;
    snprintf(f, sizeof f, "%s.mass", where);
    if (get_number(p, m, where, "mass", true, &b->mass) < 0 || need_positive(p, p->value_line, f, b->mass, true))
      return -1;
    mass_line[c->nbodies] = p->value_line;
    {
      /* its ballistic data, for the environment's drag (both numbers) */
      static const char *const dkeys[] = {"cd", "area", NULL};
      char dw[40], df[64];
      snprintf(dw, sizeof dw, "%s.drag", where);
      map_ref dm;
      b->cd = b->area = 0;
      if (get_map(p, m, where, "drag", false, &dm)) return -1;
      if (dm.map) {
        if (check_keys(p, dm, dw, dkeys)) return -1;
        snprintf(df, sizeof df, "%s.cd", dw);
        if (get_number(p, dm, dw, "cd", true, &b->cd) < 0 || need_positive(p, p->value_line, df, b->cd, false)) return -1;
        snprintf(df, sizeof df, "%s.area", dw);
        if (get_number(p, dm, dw, "area", true, &b->area) < 0 || need_positive(p, p->value_line, df, b->area, false))
          return -1;
        if (isinf(b->mass)) return fail(p, dm.line, dw, "an infinite mass feels no drag");
      }
    }
    if (isinf(b->mass)) {
      if (infinite >= 0)
        return fail(p, p->value_line, f, "bodies[%d] is infinite already: at most one infinite mass", infinite);
      infinite = c->nbodies;
    }
    c->nbodies++;
  }
  if (c->nbodies == 1) return fail(p, line, "bodies", "give none (a free tether) or at least two");
  if (infinite > 0 && infinite < c->nbodies - 1) {
    char f[48];
    snprintf(f, sizeof f, "bodies[%d].mass", infinite);
    return fail(p, mass_line[infinite], f, "only an end body may have infinite mass");
  }
  return 0;
}

static int parse_tether(parse_ctx *p, map_ref root, tb_case_spec *c)
{
  int line;
  if (c->system[0]) return 0; /* the data base's system gave it */
  struct fy_node *seq = lookup(root, "tether", &line);
  c->tether_line = line;
  if (!seq) return fail(p, root.line, "tether", "missing");
  if (fy_node_get_type(seq) != FYNT_SEQUENCE)
    return fail(p, line, "tether", "must be a list of segments, one per pair of consecutive bodies");
  static const char *const keys[] = {"name", "length", "EA", "damping", "damper", "mass", "beads", "discretisation", NULL};
  const int wanted = c->nbodies ? c->nbodies - 1 : 1;
  void *it = NULL;
  struct fy_node *item;
  c->nsegments = 0;
  while ((item = fy_node_sequence_iterate(seq, &it))) {
    char where[32], f[64];
    const int iline = item_line(item, line);
    snprintf(where, sizeof where, "tether[%d]", c->nsegments);
    if (c->nsegments == wanted)
      return fail(p, iline, where, c->nbodies ? "one segment more than pairs of bodies"
                                              : "a free tether (no bodies) is one segment");
    if (fy_node_get_type(item) != FYNT_MAPPING) return fail(p, iline, where, "must be a mapping {name, length, EA}");
    map_ref m = {item, iline};
    tb_case_segment *s = &c->segments[c->nsegments];
    int nline, dline;
    if (check_keys(p, m, where, keys) || get_string(p, m, where, "name", true, s->name, sizeof s->name, &nline) < 0)
      return -1;
    snprintf(f, sizeof f, "%s.name", where);
    if (check_name(p, nline, f, s->name)) return -1;
    for (int k = 0; k < c->nsegments; k++)
      if (!strcmp(c->segments[k].name, s->name))
        return fail(p, nline, f, "'%s' is the name of tether[%d] too", s->name, k);
    m.line = s->line = nline;
    s->damping = 0;
    s->mass = 0;
    double beads = 0;
    char disc[16] = "node";
    snprintf(f, sizeof f, "%s.length", where);
    if (get_number(p, m, where, "length", true, &s->length) < 0 || need_positive(p, p->value_line, f, s->length, false))
      return -1;
    snprintf(f, sizeof f, "%s.EA", where);
    if (get_number(p, m, where, "EA", true, &s->EA) < 0 || need_positive(p, p->value_line, f, s->EA, false)) return -1;
    snprintf(f, sizeof f, "%s.damping", where);
    if (get_number(p, m, where, "damping", false, &s->damping) < 0) return -1;
    if (!(s->damping >= 0) || isinf(s->damping)) return fail(p, p->value_line, f, "must be >= 0 and finite");
    snprintf(f, sizeof f, "%s.mass", where);
    if (get_number(p, m, where, "mass", false, &s->mass) < 0) return -1;
    if (!(s->mass >= 0) || isinf(s->mass)) return fail(p, p->value_line, f, "must be >= 0 and finite");
    snprintf(f, sizeof f, "%s.beads", where);
    const int hb = get_number(p, m, where, "beads", false, &beads);
    if (hb < 0) return -1;
    if (s->mass > 0 && !(beads >= 1 && beads <= TB_CASE_MAX_BEADS && beads == floor(beads)))
      return fail(p, hb ? p->value_line : nline, f, "a tether with mass needs beads: an integer from 1 to %d",
                  TB_CASE_MAX_BEADS);
    if (s->mass == 0 && hb) return fail(p, p->value_line, f, "beads need a tether mass");
    s->beads = (int)beads;
    {
      /* the longitudinal damper: both numbers, on a massless segment */
      static const char *const dkeys[] = {"stiffness", "dashpot", "arrangement", NULL};
      char dw[48];
      snprintf(dw, sizeof dw, "%s.damper", where);
      map_ref dm;
      s->damper_stiffness = s->damper_dashpot = 0;
      s->damper_series = 0;
      if (get_map(p, m, where, "damper", false, &dm)) return -1;
      if (dm.map) {
        if (check_keys(p, dm, dw, dkeys)) return -1;
        if (s->mass > 0) return fail(p, dm.line, dw, "a damper needs a massless segment");
        snprintf(f, sizeof f, "%s.stiffness", dw);
        if (get_number(p, dm, dw, "stiffness", true, &s->damper_stiffness) < 0 ||
            need_positive(p, p->value_line, f, s->damper_stiffness, false))
          return -1;
        snprintf(f, sizeof f, "%s.dashpot", dw);
        if (get_number(p, dm, dw, "dashpot", true, &s->damper_dashpot) < 0 ||
            need_positive(p, p->value_line, f, s->damper_dashpot, false))
          return -1;
        /* parallel (a Maxwell element beside the segment) or series (a
         * Kelvin-Voigt unit in line with it: the seed report's) */
        char arr[16] = "parallel";
        int aline;
        if (get_string(p, dm, dw, "arrangement", false, arr, sizeof arr, &aline) < 0) return -1;
        snprintf(f, sizeof f, "%s.arrangement", dw);
        if (!strcmp(arr, "series")) s->damper_series = 1;
        else if (strcmp(arr, "parallel")) return fail(p, aline, f, "'%s' is not parallel or series", arr);
        if (s->damper_series && s->damping > 0)
          return fail(p, aline, f, "series: not modelled with the segment's Kelvin-Voigt damping (give damping 0)");
      }
    }
    if (get_string(p, m, where, "discretisation", false, disc, sizeof disc, &dline) < 0) return -1;
    snprintf(f, sizeof f, "%s.discretisation", where);
    if (!strcmp(disc, "node")) s->discretisation = TB_DISCRETISATION_NODE;
    else if (!strcmp(disc, "cell")) s->discretisation = TB_DISCRETISATION_CELL;
    else return fail(p, dline, f, "'%s' is not node or cell", disc);
    c->nsegments++;
  }
  if (c->nsegments != wanted)
    return fail(p, line, "tether", "%d segments for %d bodies: give one per pair of consecutive bodies", c->nsegments,
                c->nbodies);
  if (c->nbodies == 0 && !(c->segments[0].mass > 0 && c->segments[0].beads >= 2))
    return fail(p, line, "tether", "a free tether (no bodies) needs a mass and at least 2 beads");
  return 0;
}

/* One shape of initial.ring (where: "initial.ring" or "initial.ring[k]"). */
static int parse_one_ring(parse_ctx *p, map_ref m, const char *where, tb_case_spec *c)
{
  static const char *const keys[] = {"direction", "legendre", NULL};
  char dir[32], f[64];
  int dline, line;
  if (check_keys(p, m, where, keys) || get_string(p, m, where, "direction", true, dir, sizeof dir, &dline) < 0)
    return -1;
  tb_ring d;
  snprintf(f, sizeof f, "%s.direction", where);
  if (!strcmp(dir, "longitudinal")) d = TB_RING_ALONG;
  else if (!strcmp(dir, "in-plane")) d = TB_RING_ACROSS;
  else if (!strcmp(dir, "out-of-plane")) d = TB_RING_NORMAL;
  else return fail(p, dline, f, "'%s' is not longitudinal, in-plane or out-of-plane", dir);
  for (int k = 0; k < c->initial.nrings; k++)
    if (c->initial.rings[k].direction == d) return fail(p, dline, f, "a second %s shape: give one per direction", dir);
  const int r = c->initial.nrings++;
  c->initial.rings[r].direction = d;
  c->initial.rings[r].terms = 0;
  snprintf(f, sizeof f, "%s.legendre", where);
  struct fy_node *seq = lookup(m, "legendre", &line);
  if (!seq || fy_node_get_type(seq) != FYNT_SEQUENCE) return fail(p, line, f, "give the Legendre coefficients (m) as a list");
  void *it = NULL;
  struct fy_node *item;
  while ((item = fy_node_sequence_iterate(seq, &it))) {
    const int il = item_line(item, line);
    int *n = &c->initial.rings[r].terms;
    if (*n == TB_CASE_MAX_RING) return fail(p, il, f, "more than %d terms", TB_CASE_MAX_RING);
    char fk[80];
    snprintf(fk, sizeof fk, "%s[%d]", f, *n);
    double v;
    if (scalar_number(p, item, il, fk, &v)) return -1;
    if (!isfinite(v)) return fail(p, il, fk, "must be finite (m)");
    c->initial.rings[r].coeffs[(*n)++] = v;
  }
  return 0;
}

/* initial.ring: one shape {direction, legendre}, or a list of them (one per
 * direction: a tether bowed in and out of plane at once). */
static int parse_ring(parse_ctx *p, map_ref initial, tb_case_spec *c)
{
  c->initial.nrings = 0;
  int line;
  struct fy_node *n = lookup(initial, "ring", &line);
  if (!n) return 0;
  if (fy_node_get_type(n) == FYNT_MAPPING) return parse_one_ring(p, (map_ref){n, line}, "initial.ring", c);
  if (fy_node_get_type(n) != FYNT_SEQUENCE)
    return fail(p, line, "initial.ring", "must be {direction, legendre} or a list of them");
  void *it = NULL;
  struct fy_node *item;
  for (int k = 0; (item = fy_node_sequence_iterate(n, &it)); k++) {
    char where[32];
    snprintf(where, sizeof where, "initial.ring[%d]", k);
    const int il = item_line(item, line);
    if (fy_node_get_type(item) != FYNT_MAPPING) return fail(p, il, where, "must be a mapping {direction, legendre}");
    if (parse_one_ring(p, (map_ref){item, il}, where, c)) return -1;
  }
  return 0;
}

/* initial.impulse: {body: NAME, dv: [radial, along-track, normal]} (m/s). */
static int parse_impulse(parse_ctx *p, map_ref initial, tb_case_spec *c)
{
  static const char *const keys[] = {"body", "dv", NULL};
  c->initial.impulse_body = -1;
  map_ref m;
  if (get_map(p, initial, "initial", "impulse", false, &m)) return -1;
  if (!m.map) return 0;
  char body[TB_NAME_MAX];
  int bline, line;
  if (check_keys(p, m, "initial.impulse", keys) ||
      get_string(p, m, "initial.impulse", "body", true, body, sizeof body, &bline) < 0)
    return -1;
  for (int i = 0; i < c->nbodies; i++)
    if (!strcmp(c->bodies[i].name, body)) c->initial.impulse_body = i;
  if (c->initial.impulse_body < 0) return fail(p, bline, "initial.impulse.body", "'%s' is not a body of the case", body);
  if (isinf(c->bodies[c->initial.impulse_body].mass))
    return fail(p, bline, "initial.impulse.body", "'%s' has infinite mass: no impulse moves it", body);
  struct fy_node *seq = lookup(m, "dv", &line);
  if (!seq || fy_node_get_type(seq) != FYNT_SEQUENCE || fy_node_sequence_item_count(seq) != 3)
    return fail(p, line, "initial.impulse.dv", "give 3 numbers (m/s): radial, along-track, orbit normal");
  void *it = NULL;
  struct fy_node *item;
  for (int k = 0; (item = fy_node_sequence_iterate(seq, &it)); k++) {
    char f[40];
    snprintf(f, sizeof f, "initial.impulse.dv[%d]", k);
    const int il = item_line(item, line);
    if (scalar_number(p, item, il, f, &c->initial.impulse[k])) return -1;
    if (!isfinite(c->initial.impulse[k])) return fail(p, il, f, "must be finite (m/s)");
  }
  return 0;
}

/* An angle given in degrees (key_deg) or radians (key), default 0. */
static int get_angle(parse_ctx *p, map_ref m, const char *where, const char *key, double *rad)
{
  char kdeg[48];
  snprintf(kdeg, sizeof kdeg, "%s_deg", key);
  double deg;
  const int hd = get_number(p, m, where, kdeg, false, &deg);
  const int hr = get_number(p, m, where, key, false, rad);
  if (hd < 0 || hr < 0) return -1;
  if (hd && hr) return fail(p, m.line, where, "give %s or %s, not both", kdeg, key);
  if (hd) *rad = deg * M_PI / 180.0;
  if (!isfinite(*rad)) return fail(p, p->value_line, where, "%s must be finite", key);
  return 0;
}

/* A rate in rad/s (key) or in units of n0 = sqrt(mu/R^3) (key_n). */
static int get_rate(parse_ctx *p, map_ref m, const char *where, const char *key, double n0, double *rate)
{
  char kn[48];
  snprintf(kn, sizeof kn, "%s_n", key);
  double rn;
  const int hn = get_number(p, m, where, kn, false, &rn);
  const int hr = get_number(p, m, where, key, false, rate);
  if (hn < 0 || hr < 0) return -1;
  if (hn && hr) return fail(p, m.line, where, "give %s or %s, not both", kn, key);
  if (hn) *rate = rn * n0;
  if (!isfinite(*rate)) return fail(p, p->value_line, where, "%s must be finite", key);
  return 0;
}

static int parse_initial(parse_ctx *p, map_ref root, tb_case_spec *c)
{
  map_ref m;
  static const char *const keys[] = {"in_plane_deg", "in_plane", "out_of_plane_deg", "out_of_plane",
                                     "in_plane_rate", "in_plane_rate_n", "out_of_plane_rate",
                                     "out_of_plane_rate_n", "stretch", "ring", "unstretched", "impulse", NULL};
  memset(&c->initial, 0, sizeof c->initial);
  c->initial.impulse_body = -1;
  if (get_map(p, root, "", "initial", false, &m)) return -1;
  c->initial_line = m.line;
  if (!m.map) return 0;
  const double n0 = sqrt(c->gravity.mu / (c->radius * c->radius * c->radius));
  if (check_keys(p, m, "initial", keys) || get_angle(p, m, "initial", "in_plane", &c->initial.theta) ||
      get_angle(p, m, "initial", "out_of_plane", &c->initial.phi) ||
      get_rate(p, m, "initial", "in_plane_rate", n0, &c->initial.theta_rate) ||
      get_rate(p, m, "initial", "out_of_plane_rate", n0, &c->initial.phi_rate) ||
      get_number(p, m, "initial", "stretch", false, &c->initial.stretch) < 0 || parse_ring(p, m, c) ||
      parse_impulse(p, m, c))
    return -1;
  char flag[8] = "false";
  int fline = m.line;
  if (get_string(p, m, "initial", "unstretched", false, flag, sizeof flag, &fline) < 0) return -1;
  if (strcmp(flag, "true") && strcmp(flag, "false")) return fail(p, fline, "initial.unstretched", "must be true or false");
  c->initial.unstretched = !strcmp(flag, "true");
  if (c->initial.unstretched && c->initial.stretch != 0)
    return fail(p, fline, "initial.unstretched", "give either unstretched or stretch, not both");
  if (fabs(c->initial.phi) >= M_PI / 2) {
    int l1, l2;
    struct fy_node *a = lookup(m, "out_of_plane_deg", &l1), *b = lookup(m, "out_of_plane", &l2);
    return fail(p, node_line(a ? a : b, a ? l1 : l2), "initial.out_of_plane", "must be below 90 deg");
  }
  return 0;
}

/* Kepler period of the CM's orbit: the unit of `orbits`. */
/* A crawling segment by name: massless, one of the case's. */
static int crawl_segment(parse_ctx *p, map_ref m, const char *key, const tb_case_spec *c, int *index, int *at)
{
  char name[TB_NAME_MAX], field[32];
  int line = m.line;
  *index = -1;
  snprintf(field, sizeof field, "crawl.%s", key);
  const int h = get_string(p, m, "crawl", key, false, name, sizeof name, &line);
  *at = line;
  if (h <= 0) return h;
  for (int k = 0; k < c->nsegments; k++)
    if (!strcmp(c->segments[k].name, name)) *index = k;
  if (*index < 0) return fail(p, line, field, "'%s' is not a segment of the tether", name);
  return 1;
}

/* Unstretched length of segment k's piece next to body k (lower) or k + 1
 * (upper end): the whole segment when massless (runner.c builds the pieces). */
static double end_piece(const tb_case_segment *s)
{
  /* both end pieces are the same length in either discretisation */
  if (!(s->mass > 0)) return s->length;
  return s->discretisation == TB_DISCRETISATION_NODE ? s->length / (s->beads + 1) : 0.5 * s->length / s->beads;
}

/* Mass of segment k that rides on body k + 1 (node-based: the half piece lumped into it). */
static double lumped_above(const tb_case_segment *s)
{
  return s->mass > 0 && s->discretisation == TB_DISCRETISATION_NODE ? 0.5 * s->mass / (s->beads + 1) : 0.0;
}

/* What a crawl needs of the segments at their bead counts (parse time and
 * tb_case_set_beads): the shortening segment's piece next to the crawler
 * longer than the distance, or, on a massive tether, a pass gap (the crawl
 * passes its beads, the lengthening tether massive too, and stops short of
 * its far end by more than the gap: pass j is at dl = j p - gap, p the
 * pieces' length, the end at length - gap), and tether 1's balance factor
 * m_crawler / m_below, each the mass that moves: the crawler with the half
 * pieces lumped into it, and everything below the balancing piece (the
 * bodies, every bead, the half pieces lumped into those bodies). Returns 0
 * or a message in why. */
static int crawl_fit(tb_case_spec *c, char *why, size_t n, const char **field)
{
  const int a = c->crawl.lengthens, b = c->crawl.shortens, k = c->crawl.balances;
  const tb_crawl_law *L = &c->crawl.law;
  if (b >= 0) {
    const tb_case_segment *s = &c->segments[b];
    const double piece = end_piece(s), gap = c->crawl.pass_gap;
    if (gap > 0 && s->mass > 0 && piece - gap <= L->distance) {
      *field = "pass_gap";
      if (!(gap < piece)) {
        snprintf(why, n, "%.17g m is not shorter than the pieces of '%s' (%.17g m at %d beads)", gap, s->name, piece,
                 s->beads);
        return -1;
      }
      if (a < 0 || !(c->segments[a].mass > 0)) {
        snprintf(why, n, "a crawl passes beads only between two massive tethers ('%s' is massless)",
                 a < 0 ? "lengthens" : c->segments[a].name);
        return -1;
      }
      if (!(L->distance < s->length - gap)) {
        *field = "distance";
        snprintf(why, n, "%.17g m would bring the crawler within the pass gap (%.17g m) of the end of '%s' (%.17g m)",
                 L->distance, gap, s->name, s->length);
        return -1;
      }
    } else if (!(piece > L->distance)) {
      *field = "distance";
      double t;
      if (s->mass > 0 && tb_crawl_time_at(L, piece, &t) == TB_ANALYTIC_OK)
        snprintf(why, n, "%.17g m would pass a bead of '%s' at t = %.1f s (its piece next to the crawler is %.17g m at "
                 "%d beads): give crawl.pass_gap to pass beads", L->distance, s->name, c->crawl.start + t, piece, s->beads);
      else if (s->mass > 0)
        snprintf(why, n, "%.17g m would pass a bead of '%s' (its piece next to the crawler is %.17g m at %d beads): "
                 "give crawl.pass_gap to pass beads", L->distance, s->name, piece, s->beads);
      else snprintf(why, n, "%.17g m would use up '%s' (%.17g m unstretched)", L->distance, s->name, s->length);
      return -1;
    }
  }
  if (k >= 0) {
    const int low = a < b ? a : b; /* the crawler is body low + 1 */
    double crawler = c->bodies[low + 1].mass + lumped_above(&c->segments[low]);
    if (low + 1 < c->nsegments && c->segments[low + 1].mass > 0 &&
        c->segments[low + 1].discretisation == TB_DISCRETISATION_NODE)
      crawler += 0.5 * c->segments[low + 1].mass / (c->segments[low + 1].beads + 1);
    double below = 0;
    for (int i = 0; i <= k; i++) below += c->bodies[i].mass;
    for (int j = 0; j <= k; j++) below += c->segments[j].mass;
    below -= lumped_above(&c->segments[k]); /* rides on body k + 1, above the balancing piece */
    if (isinf(crawler) || isinf(below)) {
      *field = "balances";
      snprintf(why, n, "a balance needs finite masses");
      return -1;
    }
    c->crawl.balance_factor = crawler / below;
  }
  return 0;
}

/* crawl.feedback: {holds: BODY, gain: K, lead: T_d, lag: T_l}, the balance
 * closed on BODY's offset from the CM (docs/elevator-scenarios.md, "Tether
 * 1's CM feedback"). */
static int parse_feedback(parse_ctx *p, map_ref crawl, tb_case_spec *c)
{
  static const char *const keys[] = {"holds", "gain", "lead", "lag", NULL};
  map_ref m;
  if (get_map(p, crawl, "crawl", "feedback", false, &m)) return -1;
  if (!m.map) return 0;
  if (check_keys(p, m, "crawl.feedback", keys)) return -1;
  if (c->crawl.balances < 0) return fail(p, m.line, "crawl.feedback", "a feedback closes the balance: give crawl.balances");
  for (int k = 0; k < c->nsegments; k++)
    if (c->segments[k].mass > 0)
      return fail(p, m.line, "crawl.feedback", "'%s' is massive: the feedback is modelled on massless tethers only",
                  c->segments[k].name);
  char name[TB_NAME_MAX];
  int line;
  if (get_string(p, m, "crawl.feedback", "holds", true, name, sizeof name, &line) < 0) return -1;
  for (int i = 0; i < c->nbodies; i++)
    if (!strcmp(c->bodies[i].name, name)) c->crawl.feedback_body = i;
  if (c->crawl.feedback_body < 0) return fail(p, line, "crawl.feedback.holds", "'%s' is not a body", name);
  if (c->crawl.feedback_body <= c->crawl.balances)
    return fail(p, line, "crawl.feedback.holds", "'%s' must be above the balancing segment '%s'", name,
                c->segments[c->crawl.balances].name);
  double *K = &c->crawl.feedback_gain, *lead = &c->crawl.feedback_lead, *lag = &c->crawl.feedback_lag;
  if (get_number(p, m, "crawl.feedback", "gain", true, K) < 0) return -1;
  if (!(*K >= 0) || isinf(*K)) return fail(p, p->value_line, "crawl.feedback.gain", "must be >= 0 and finite");
  if (get_number(p, m, "crawl.feedback", "lag", true, lag) < 0 ||
      need_positive(p, p->value_line, "crawl.feedback.lag", *lag, false) ||
      get_number(p, m, "crawl.feedback", "lead", true, lead) < 0 ||
      need_positive(p, p->value_line, "crawl.feedback.lead", *lead, false))
    return -1;
  if (!(*lead > *lag))
    return fail(p, p->value_line, "crawl.feedback.lead",
                "%.17g s must exceed the lag %.17g s (the loop is stable on an undamped longitudinal mode only "
                "with a lead)", *lead, *lag);
  return 0;
}

static int parse_crawl(parse_ctx *p, map_ref root, tb_case_spec *c)
{
  static const char *const keys[] = {"law", "distance", "alpha_inv", "gamma", "delay", "chi", "tau",
                                     "start", "lengthens", "shortens", "balances", "pass_gap", "feedback", NULL};
  c->crawl.lengthens = c->crawl.shortens = c->crawl.balances = c->crawl.feedback_body = -1;
  map_ref m;
  if (get_map(p, root, "", "crawl", false, &m)) return -1;
  if (!m.map) return 0;
  if (check_keys(p, m, "crawl", keys)) return -1;
  c->crawl.line = m.line;
  char law[16];
  int line;
  if (get_string(p, m, "crawl", "law", true, law, sizeof law, &line) < 0) return -1;
  tb_crawl_law *L = &c->crawl.law;
  if (!strcmp(law, "re")) L->kind = TB_CRAWL_RE;
  else if (!strcmp(law, "mht")) L->kind = TB_CRAWL_MHT;
  else if (!strcmp(law, "mimcl")) L->kind = TB_CRAWL_MIMCL;
  else return fail(p, line, "crawl.law", "'%s' is not re, mht or mimcl", law);
  const bool re = L->kind == TB_CRAWL_RE;
  /* The keys each law uses: RE delay (its Dt), the others chi; a key the
   * law does not use is refused rather than ignored. */
  if (lookup(m, re ? "chi" : "delay", &line))
    return fail(p, line, re ? "crawl.chi" : "crawl.delay", "the %s law has no %s (%s)", law, re ? "chi" : "delay",
                re ? "chi is MHT's and MIMCL's share of the distance in the ramps" : "delay is RE's Dt");
  if (get_number(p, m, "crawl", "distance", true, &L->distance) < 0 ||
      need_positive(p, p->value_line, "crawl.distance", L->distance, false) ||
      get_number(p, m, "crawl", "alpha_inv", true, &L->alpha_inv) < 0 ||
      need_positive(p, p->value_line, "crawl.alpha_inv", L->alpha_inv, false) ||
      get_number(p, m, "crawl", "gamma", true, &L->gamma) < 0 ||
      need_positive(p, p->value_line, "crawl.gamma", L->gamma, false))
    return -1;
  if (!re && L->gamma < TB_CRAWL_RAMP_GAMMA_MIN)
    return fail(p, p->value_line, "crawl.gamma", "the %s ramp's gamma must be >= %g", law, TB_CRAWL_RAMP_GAMMA_MIN);
  if (re) {
    if (get_number(p, m, "crawl", "delay", true, &L->delay) < 0) return -1;
    if (!(L->delay >= 0) || isinf(L->delay)) return fail(p, p->value_line, "crawl.delay", "must be >= 0 and finite");
  } else {
    if (get_number(p, m, "crawl", "chi", true, &L->chi) < 0) return -1;
    if (!(L->chi > 0 && L->chi <= 1)) return fail(p, p->value_line, "crawl.chi", "must be in (0, 1]");
  }
  L->tau = 1e-3;
  const int ht = get_number(p, m, "crawl", "tau", false, &L->tau);
  if (ht < 0) return -1;
  if (re ? !(L->tau > 0 && L->tau < 1) : !(L->tau >= 0 && L->tau < 1))
    return fail(p, ht ? p->value_line : m.line, "crawl.tau", "must be in %s", re ? "(0, 1)" : "[0, 1)");
  c->crawl.start = 0;
  if (get_number(p, m, "crawl", "start", false, &c->crawl.start) < 0) return -1;
  if (!(c->crawl.start >= 0) || isinf(c->crawl.start))
    return fail(p, p->value_line, "crawl.start", "must be >= 0 and finite");
  if (tb_crawl_check(L)) return fail(p, m.line, "crawl", "the law's parameters are out of range");
  c->crawl.pass_gap = 0;
  const int hg = get_number(p, m, "crawl", "pass_gap", false, &c->crawl.pass_gap);
  if (hg < 0 || (hg && need_positive(p, p->value_line, "crawl.pass_gap", c->crawl.pass_gap, false))) return -1;
  int sline = m.line;
  if (crawl_segment(p, m, "lengthens", c, &c->crawl.lengthens, &sline) < 0 ||
      crawl_segment(p, m, "shortens", c, &c->crawl.shortens, &sline) < 0)
    return -1;
  const int a = c->crawl.lengthens, b = c->crawl.shortens;
  if (a < 0 && b < 0) return fail(p, m.line, "crawl", "name the segment that lengthens, shortens, or both");
  if (a == b) return fail(p, sline, "crawl.shortens", "'%s' cannot both lengthen and shorten", c->segments[a].name);
  if (a >= 0 && b >= 0 && abs(a - b) != 1)
    return fail(p, sline, "crawl.shortens", "'%s' and '%s' must meet at a body (the crawler)",
                c->segments[a].name, c->segments[b].name);
  if ((a < 0 || b < 0) && c->segments[a >= 0 ? a : b].mass > 0)
    return fail(p, sline, a >= 0 ? "crawl.lengthens" : "crawl.shortens",
                "'%s' is massive: it crawls only beside a crawler (give lengthens and shortens), whose side fixes the "
                "piece that changes", c->segments[a >= 0 ? a : b].name);
  /* Tether 1's balance: a segment k below the crawler lengthens by
   * m_crawler / (m_0 + .. m_k) dl, so that the CM stays where it was among
   * the bodies between (docs/cases.md, "Crawl"). */
  int bline = m.line;
  const int hb = crawl_segment(p, m, "balances", c, &c->crawl.balances, &bline);
  if (hb < 0) return -1;
  if (hb) {
    const int k = c->crawl.balances;
    if (a < 0 || b < 0)
      return fail(p, bline, "crawl.balances", "a balance needs the crawler: give lengthens and shortens");
    if (k == a || k == b)
      return fail(p, bline, "crawl.balances", "'%s' already crawls", c->segments[k].name);
    if (k > (a < b ? a : b))
      return fail(p, bline, "crawl.balances", "'%s' must be below the crawler", c->segments[k].name);
  }
  if (parse_feedback(p, m, c)) return -1;
  char why[300];
  const char *field = "";
  if (crawl_fit(c, why, sizeof why, &field)) {
    char f[32];
    snprintf(f, sizeof f, "crawl.%s", field);
    return fail(p, field[0] == 'b' ? bline : m.line, f, "%s", why);
  }
  c->crawl.active = 1;
  return 0;
}

/* reference: {model: continuum, beads: [N1, N2, N3]}: the case's reference
 * output is the continuum's, from three bead counts (reference/README.md). */
static int parse_reference(parse_ctx *p, map_ref root, tb_case_spec *c)
{
  static const char *const keys[] = {"model", "beads", NULL};
  memset(&c->reference, 0, sizeof c->reference);
  map_ref m;
  if (get_map(p, root, "", "reference", false, &m)) return -1;
  if (!m.map) return 0;
  if (check_keys(p, m, "reference", keys)) return -1;
  c->reference.line = m.line;
  char model[32];
  int line;
  if (get_string(p, m, "reference", "model", true, model, sizeof model, &line) < 0) return -1;
  if (strcmp(model, "continuum") && strcmp(model, "bead-model"))
    return fail(p, line, "reference.model", "'%s' is not continuum or bead-model", model);
  bool massive = false;
  for (int k = 0; k < c->nsegments; k++) massive |= c->segments[k].mass > 0;
  struct fy_node *seq = lookup(m, "beads", &line);
  if (!strcmp(model, "bead-model")) {
    if (seq) return fail(p, line, "reference.beads", "only a continuum reference is made from bead counts");
    return 0;
  }
  if (!massive) return fail(p, m.line, "reference.model", "a continuum reference needs a segment with mass (beads)");
  if (!seq || fy_node_get_type(seq) != FYNT_SEQUENCE || fy_node_sequence_item_count(seq) < 3 ||
      fy_node_sequence_item_count(seq) > 4)
    return fail(p, seq ? line : m.line, "reference.beads",
                "give 3 or 4 bead counts, increasing (the finest is the reference; 4 give the order's error bar)");
  void *it = NULL;
  struct fy_node *item;
  for (int k = 0; (item = fy_node_sequence_iterate(seq, &it)); k++) {
    char f[40];
    snprintf(f, sizeof f, "reference.beads[%d]", k);
    const int il = item_line(item, line);
    double v;
    if (scalar_number(p, item, il, f, &v)) return -1;
    if (!(v >= 1 && v <= TB_CASE_MAX_BEADS) || v != floor(v))
      return fail(p, il, f, "must be a whole number from 1 to %d", TB_CASE_MAX_BEADS);
    if (k > 0 && !(v > c->reference.beads[k - 1])) return fail(p, il, f, "the counts must increase");
    c->reference.beads[k] = (int)v;
    c->reference.nbeads = k + 1;
  }
  c->reference.continuum = 1;
  return 0;
}

/* A positive finite number of map m (required). */
static int env_positive(parse_ctx *p, map_ref m, const char *where, const char *key, double *v)
{
  char f[96];
  snprintf(f, sizeof f, "%s.%s", where, key);
  return get_number(p, m, where, key, true, v) < 0 || need_positive(p, p->value_line, f, *v, false) ? -1 : 0;
}

/* A number in [lo, hi] of map m (required). */
static int env_range(parse_ctx *p, map_ref m, const char *where, const char *key, double lo, double hi, double *v)
{
  char f[96];
  snprintf(f, sizeof f, "%s.%s", where, key);
  if (get_number(p, m, where, key, true, v) < 0) return -1;
  if (!(*v >= lo && *v <= hi)) return fail(p, p->value_line, f, "must be in [%g, %g]", lo, hi);
  return 0;
}

/* environment: the Sun's epoch, the orbit's node, drag, the thermal model
 * (docs/cases.md, "Environment"). */
static int parse_environment(parse_ctx *p, map_ref root, tb_case_spec *c)
{
  static const char *const keys[] = {"epoch", "raan_deg", "raan", "earth_rate", "atmosphere", "tether", "thermal", NULL};
  static const char *const akeys[] = {"model", "density", "altitude", "scale_height", "exponent", NULL};
  static const char *const tkeys[] = {"diameter", "cd", "density", NULL};
  static const char *const hkeys[] = {"absorptivity", "emissivity", "heat_capacity", "expansion", "temperature",
                                      "solar_constant", "earth_ir", "albedo", NULL};
  memset(&c->environment, 0, sizeof c->environment);
  map_ref m;
  if (get_map(p, root, "", "environment", false, &m)) return -1;
  if (!m.map) return 0;
  if (check_keys(p, m, "environment", keys)) return -1;
  c->environment.line = m.line;
  char epoch[40];
  int eline;
  if (get_string(p, m, "environment", "epoch", true, epoch, sizeof epoch, &eline) < 0) return -1;
  int Y, Mo, D, h, mi, n = 0;
  double sec;
  if (sscanf(epoch, "%4d-%2d-%2dT%2d:%2d:%lf%n", &Y, &Mo, &D, &h, &mi, &sec, &n) != 6 || epoch[n] != 0 ||
      Mo < 1 || Mo > 12 || D < 1 || D > 31 || h < 0 || h > 23 || mi < 0 || mi > 59 || !(sec >= 0 && sec < 60))
    return fail(p, eline, "environment.epoch", "'%s' is not a date and time YYYY-MM-DDThh:mm:ss (TT)", epoch);
  if (Y < 1950 || Y > 2050)
    return fail(p, eline, "environment.epoch", "year %d: the Sun's low-precision formula holds from 1950 to 2050", Y);
  c->environment.epoch_jd = tb_julian_date(Y, Mo, D, h, mi, sec);
  c->environment.raan = 0;
  if (get_angle(p, m, "environment", "raan", &c->environment.raan)) return -1;
  c->environment.earth_rate = TB_EARTH_ROTATION;
  if (get_number(p, m, "environment", "earth_rate", false, &c->environment.earth_rate) < 0) return -1;
  if (!isfinite(c->environment.earth_rate)) return fail(p, p->value_line, "environment.earth_rate", "must be finite");
  map_ref a, t, th;
  if (get_map(p, m, "environment", "atmosphere", false, &a) || get_map(p, m, "environment", "tether", false, &t) ||
      get_map(p, m, "environment", "thermal", false, &th))
    return -1;
  if (!a.map && !th.map) return fail(p, m.line, "environment", "give atmosphere:, thermal: or both");
  if (!t.map) return fail(p, m.line, "environment.tether", "missing (the tether's diameter, cd and density)");
  if (check_keys(p, t, "environment.tether", tkeys) ||
      env_positive(p, t, "environment.tether", "diameter", &c->environment.tether_diameter) ||
      env_positive(p, t, "environment.tether", "density", &c->environment.tether_density))
    return -1;
  if (get_number(p, t, "environment.tether", "cd", a.map != NULL, &c->environment.tether_cd) < 0) return -1;
  if (!(c->environment.tether_cd >= 0) || isinf(c->environment.tether_cd))
    return fail(p, p->value_line, "environment.tether.cd", "must be >= 0 and finite");
  if (a.map) {
    char model[24];
    int mline;
    if (check_keys(p, a, "environment.atmosphere", akeys) ||
        get_string(p, a, "environment.atmosphere", "model", true, model, sizeof model, &mline) < 0)
      return -1;
    const char *wa = "environment.atmosphere";
    if (!strcmp(model, "harris-priester")) {
      /* the table is the model's own: no exponential keys; its exponent n */
      static const char *const own[] = {"density", "altitude", "scale_height", NULL};
      for (int q = 0; own[q]; q++) {
        int kl;
        if (lookup(a, own[q], &kl)) {
          char f[64];
          snprintf(f, sizeof f, "%s.%s", wa, own[q]);
          return fail(p, kl, f, "the Harris-Priester model takes its densities from its table (give exponent only)");
        }
      }
      if (env_range(p, a, wa, "exponent", 2, 6, &c->environment.hp_exponent)) return -1;
      c->environment.harris_priester = 1;
      c->environment.drag = 1;
    } else if (strcmp(model, "exponential")) {
      return fail(p, mline, "environment.atmosphere.model", "'%s' is not exponential or harris-priester", model);
    } else if (lookup(a, "exponent", &mline)) {
      return fail(p, mline, "environment.atmosphere.exponent", "the exponential model has no exponent (Harris-Priester's)");
    }
  }
  if (a.map && !c->environment.harris_priester) {
    if (env_positive(p, a, "environment.atmosphere", "density", &c->environment.density) ||
        get_number(p, a, "environment.atmosphere", "altitude", true, &c->environment.altitude) < 0)
      return -1;
    if (!isfinite(c->environment.altitude))
      return fail(p, p->value_line, "environment.atmosphere.altitude", "must be finite");
    if (env_positive(p, a, "environment.atmosphere", "scale_height", &c->environment.scale_height)) return -1;
    c->environment.drag = 1;
  } else if (!a.map) {
    for (int i = 0; i < c->nbodies; i++)
      if (c->bodies[i].cd > 0) {
        char f[48];
        snprintf(f, sizeof f, "bodies[%d].drag", i);
        return fail(p, c->bodies[i].line, f, "drag needs environment.atmosphere");
      }
  }
  if (th.map) {
    const char *w = "environment.thermal";
    if (check_keys(p, th, w, hkeys) || env_range(p, th, w, "absorptivity", 0, 1, &c->environment.absorptivity) ||
        env_range(p, th, w, "emissivity", 1e-6, 1, &c->environment.emissivity) ||
        env_positive(p, th, w, "heat_capacity", &c->environment.heat_capacity) ||
        get_number(p, th, w, "expansion", true, &c->environment.expansion) < 0)
      return -1;
    if (!(fabs(c->environment.expansion) < 1e-3))
      return fail(p, p->value_line, "environment.thermal.expansion", "must be finite and below 1e-3 /K in size");
    if (env_positive(p, th, w, "temperature", &c->environment.temperature0) ||
        env_range(p, th, w, "solar_constant", 0, 1e5, &c->environment.solar_constant) ||
        env_range(p, th, w, "earth_ir", 0, 1e4, &c->environment.earth_ir) ||
        env_range(p, th, w, "albedo", 0, 1, &c->environment.albedo))
      return -1;
    for (int k = 0; k < c->nsegments; k++) {
      char f[48];
      snprintf(f, sizeof f, "tether[%d]", k);
      if (c->segments[k].mass > 0) return fail(p, c->segments[k].line, f, "the thermal model needs massless segments");
      if (c->segments[k].damping > 0)
        return fail(p, c->segments[k].line, f, "the thermal model does not take Kelvin-Voigt damping");
    }
    c->environment.thermal = 1;
  }
  for (int k = 0; c->environment.drag && k < c->nsegments; k++)
    if (c->segments[k].mass > 0) {
      char f[48];
      snprintf(f, sizeof f, "tether[%d]", k);
      return fail(p, c->segments[k].line, f, "drag needs massless segments (beads are not done)");
    }
  c->environment.active = 1;
  return 0;
}

static double orbit_period(const tb_case_spec *c)
{
  const double a = c->radius / (1.0 - c->eccentricity);
  return 2.0 * M_PI * sqrt(a * a * a / c->gravity.mu);
}

/* The run section's values against each other and the bounds; `who` names
 * them in messages (the file's fields, or the command's options). */
static int check_run(tb_case *cs, const char *where_rtol, const char *where_t_end, const char *where_dt_out)
{
  tb_case_spec *c = &cs->spec;
  if (!(c->run.rtol >= MIN_RTOL && c->run.rtol <= MAX_RTOL))
    return tb_case_fail(cs, TB_VERIFY_ECASE, "%s: %g is outside [%g, %g] (below: beyond double precision)", where_rtol,
                        c->run.rtol, MIN_RTOL, MAX_RTOL);
  if (!(c->run.t_end > 0) || !isfinite(c->run.t_end))
    return tb_case_fail(cs, TB_VERIFY_ECASE, "%s: must be positive and finite", where_t_end);
  if (c->run.t_end > MAX_ORBITS * c->run.period)
    return tb_case_fail(cs, TB_VERIFY_ECASE, "%s: %g s is %.6g orbits of %.6g s: at most %g", where_t_end,
                        c->run.t_end, c->run.t_end / c->run.period, c->run.period, MAX_ORBITS);
  if (!(c->run.dt_out > 0) || !isfinite(c->run.dt_out))
    return tb_case_fail(cs, TB_VERIFY_ECASE, "%s: must be positive and finite", where_dt_out);
  if (c->run.dt_out > c->run.t_end)
    return tb_case_fail(cs, TB_VERIFY_ECASE, "%s: %g s is longer than the run (t_end %g s)", where_dt_out,
                        c->run.dt_out, c->run.t_end);
  if (c->run.t_end / c->run.dt_out > MAX_ROWS)
    return tb_case_fail(cs, TB_VERIFY_ECASE, "%s: %g s gives %.3g output rows over %g s: at most %g", where_dt_out,
                        c->run.dt_out, c->run.t_end / c->run.dt_out, c->run.t_end, MAX_ROWS);
  return 0;
}

static int parse_run(parse_ctx *p, map_ref root, tb_case_spec *c)
{
  map_ref m;
  static const char *const keys[] = {"orbits", "t_end", "dt_out", "integrator", "rtol", NULL};
  if (get_map(p, root, "", "run", true, &m) || check_keys(p, m, "run", keys)) return -1;
  c->run_line = m.line;
  c->run.rtol = 1e-10;
  c->run.orbits = c->run.t_end = NAN;
  c->run.period = orbit_period(c);
  snprintf(c->run.integrator, sizeof c->run.integrator, "auto");
  const int ho = get_number(p, m, "run", "orbits", false, &c->run.orbits);
  if (ho > 0 && need_positive(p, p->value_line, "run.orbits", c->run.orbits, false)) return -1;
  const int oline = p->value_line;
  const int ht = get_number(p, m, "run", "t_end", false, &c->run.t_end);
  if (ho < 0 || ht < 0) return -1;
  if (ho + ht != 1) return fail(p, m.line, "run", "give exactly one of orbits and t_end");
  const int tline = ho ? oline : p->value_line;
  if (ho) c->run.t_end = c->run.orbits * c->run.period;
  if (get_number(p, m, "run", "dt_out", true, &c->run.dt_out) < 0) return -1;
  const int dline = p->value_line;
  const int hr = get_number(p, m, "run", "rtol", false, &c->run.rtol);
  if (hr < 0) return -1;
  c->rtol_line = hr ? p->value_line : m.line;
  if (get_string(p, m, "run", "integrator", false, c->run.integrator, sizeof c->run.integrator, &c->integrator_line) <
      0)
    return -1;
  /* the simulator's own name for it, but a name (it reaches messages and command lines) */
  if (!valid_name(c->run.integrator))
    return fail(p, c->integrator_line, "run.integrator", "'%s' is not an integrator's name", c->run.integrator);
  char wr[300], wt[300], wd[300];
  snprintf(wr, sizeof wr, "%s:%d: run.rtol", p->source, c->rtol_line);
  snprintf(wt, sizeof wt, "%s:%d: run.%s", p->source, tline, ho ? "orbits" : "t_end");
  snprintf(wd, sizeof wd, "%s:%d: run.dt_out", p->source, dline);
  return check_run(p->c, wr, wt, wd) ? -1 : 0;
}

/* ---- the data base (docs/cases.md, "The data base") ----
 *
 * testcases/database.yaml holds named orbits and systems; a case refers to
 * them with `orbit: NAME` (gravity and orbit) and `system: NAME` (bodies
 * and tether), and changes single values with `orbit_overrides:` and
 * `tether_overrides:`. The file is read by the same code as cases (the same
 * rules, the same messages), its entries' sections by the case's own
 * section parsers. */

static int first_error(parse_ctx *p, struct fy_diag *diag);
static int document_marker_line(const char *text, size_t len);

static bool orbit_is_reference(parse_ctx *p, map_ref root)
{
  int line;
  struct fy_node *n = lookup(root, "orbit", &line);
  return !p->in_database && n && fy_node_get_type(n) == FYNT_SCALAR;
}

/* key: overrides of a data base entry the case does not refer to. */
static int refuse_overrides(parse_ctx *p, map_ref root, const char *key, const char *needs)
{
  int line;
  if (lookup(root, key, &line)) return fail(p, line, key, "only with %s", needs);
  return 0;
}

/* The built-in data base, or NULL after a message on field. */
static tb_database *open_database(parse_ctx *p, int line, const char *field)
{
  tb_database *db = tb_database_create();
  if (!db) {
    fail(p, line, field, "out of memory for the data base");
    return NULL;
  }
  if (tb_database_load(db)) {
    fail(p, line, field, "the data base cannot be read: %s", tb_database_error(db));
    tb_database_free(db);
    return NULL;
  }
  return db;
}

/* The names of one kind of entry, ", "-separated. */
static void entry_names(const tb_database *db, bool systems, char *out, size_t n)
{
  *out = 0;
  const int count = systems ? db->nsystems : db->norbits;
  for (int i = 0; i < count; i++) {
    strncat(out, i ? ", " : "", n - strlen(out) - 1);
    strncat(out, systems ? db->systems[i].name : db->orbits[i].name, n - strlen(out) - 1);
  }
  if (!count) snprintf(out, n, "none");
}

static int parse_orbit_reference(parse_ctx *p, map_ref root, tb_case_spec *c)
{
  char name[TB_NAME_MAX];
  int nline, gline;
  if (get_string(p, root, "", "orbit", true, name, sizeof name, &nline) < 0) return -1;
  c->orbit_line = c->gravity_line = nline;
  if (lookup(root, "gravity", &gline))
    return fail(p, gline, "gravity", "the data base's orbit '%s' gives the gravity: change single values with "
                "orbit_overrides: (mu, Re, J2, J3, J4)", name);
  tb_database *db = open_database(p, nline, "orbit");
  if (!db) return -1;
  const tb_database_orbit *o = tb_database_find_orbit(db, name);
  if (!o) {
    char known[512];
    entry_names(db, false, known, sizeof known);
    tb_database_free(db);
    return fail(p, nline, "orbit", "'%s' is not an orbit of the data base (known: %s; see 'tetherbench database')",
                name, known);
  }
  snprintf(c->orbit_name, sizeof c->orbit_name, "%s", o->name);
  c->gravity = o->gravity;
  c->radius = o->radius;
  c->eccentricity = o->eccentricity;
  c->inclination = o->inclination;
  double altitude = o->altitude;
  tb_database_free(db);
  c->from_database |= TB_FROM_DATABASE_MU | TB_FROM_DATABASE_RE | TB_FROM_DATABASE_J2 | TB_FROM_DATABASE_J3 |
                      TB_FROM_DATABASE_J4 | TB_FROM_DATABASE_RADIUS | TB_FROM_DATABASE_ECCENTRICITY |
                      TB_FROM_DATABASE_INCLINATION;

  /* single values the case changes, checked as in gravity: and orbit: */
  static const char *const keys[] = {"mu",     "Re",           "J2",              "J3",          "J4", "altitude",
                                     "radius", "eccentricity", "inclination_deg", "inclination", NULL};
  static const char *const W = "orbit_overrides";
  map_ref m;
  if (get_map(p, root, "", W, false, &m)) return -1;
  if (!m.map) return 0;
  if (check_keys(p, m, W, keys)) return -1;
  int h;
  if ((h = get_number(p, m, W, "mu", false, &c->gravity.mu)) < 0) return -1;
  if (h && need_positive(p, p->value_line, "orbit_overrides.mu", c->gravity.mu, false)) return -1;
  if (h) c->from_database &= ~(unsigned)TB_FROM_DATABASE_MU;
  if ((h = get_number(p, m, W, "Re", false, &c->gravity.Re)) < 0) return -1;
  if (h && need_positive(p, p->value_line, "orbit_overrides.Re", c->gravity.Re, false)) return -1;
  const bool re_given = h;
  const int reline = p->value_line;
  if (h) c->from_database &= ~(unsigned)TB_FROM_DATABASE_RE;
  static const char *const zonal[3] = {"J2", "J3", "J4"};
  static const unsigned zbit[3] = {TB_FROM_DATABASE_J2, TB_FROM_DATABASE_J3, TB_FROM_DATABASE_J4};
  double *J[3] = {&c->gravity.J2, &c->gravity.J3, &c->gravity.J4};
  for (int k = 0; k < 3; k++) {
    if ((h = get_number(p, m, W, zonal[k], false, J[k])) < 0) return -1;
    if (!h) continue;
    c->from_database &= ~zbit[k];
    if (!(fabs(*J[k]) <= MAX_ZONAL)) {
      char f[48];
      snprintf(f, sizeof f, "orbit_overrides.%s", zonal[k]);
      return fail(p, p->value_line, f, "%g is not a planet's zonal coefficient (|J| <= %g)", *J[k], MAX_ZONAL);
    }
  }
  double alt = NAN, radius = NAN;
  const int ha = get_number(p, m, W, "altitude", false, &alt);
  const int aline = p->value_line;
  const int hr = get_number(p, m, W, "radius", false, &radius);
  const int rline = p->value_line;
  if (ha < 0 || hr < 0) return -1;
  if (ha && hr) return fail(p, m.line, W, "give altitude or radius, not both");
  const char *rfield = ha ? "orbit_overrides.altitude" : hr ? "orbit_overrides.radius" : "orbit_overrides.Re";
  if (hr) c->radius = radius;
  else if (ha) c->radius = c->gravity.Re + alt;
  else if (re_given && !isnan(altitude)) c->radius = c->gravity.Re + altitude; /* the altitude is above Re */
  if (ha || hr) c->from_database &= ~(unsigned)TB_FROM_DATABASE_RADIUS;
  if (!(c->radius > c->gravity.Re) || isinf(c->radius))
    return fail(p, ha ? aline : hr ? rline : reline, rfield, "the orbit must lie above the surface (Re)");
  if ((h = get_number(p, m, W, "eccentricity", false, &c->eccentricity)) < 0) return -1;
  if (h) c->from_database &= ~(unsigned)TB_FROM_DATABASE_ECCENTRICITY;
  if (!(c->eccentricity >= 0 && c->eccentricity < 1))
    return fail(p, p->value_line, "orbit_overrides.eccentricity", "must be in [0, 1)");
  double deg = NAN, rad = NAN;
  const int hd = get_number(p, m, W, "inclination_deg", false, &deg);
  const int hi = get_number(p, m, W, "inclination", false, &rad);
  if (hd < 0 || hi < 0) return -1;
  if (hd && hi) return fail(p, m.line, W, "give inclination_deg or inclination, not both");
  if (hd || hi) {
    c->inclination = hd ? deg * M_PI / 180.0 : rad;
    c->from_database &= ~(unsigned)TB_FROM_DATABASE_INCLINATION;
    if (!(fabs(c->inclination) <= M_PI))
      return fail(p, p->value_line, "orbit_overrides.inclination", "must be within +-180 deg");
  }
  return 0;
}

static int parse_system_reference(parse_ctx *p, map_ref root, tb_case_spec *c)
{
  int sline, line;
  struct fy_node *n = lookup(root, "system", &sline);
  sline = node_line(n, sline);
  tb_database *db = open_database(p, sline, "system");
  if (!db) return -1;
  char known[512], name[TB_NAME_MAX];
  entry_names(db, true, known, sizeof known);
  if (!n || fy_node_get_type(n) != FYNT_SCALAR) {
    tb_database_free(db);
    return fail(p, item_line(n, sline), "system", "must be the name of a system of the data base (known: %s)", known);
  }
  if (get_string(p, root, "", "system", true, name, sizeof name, &sline) < 0) {
    tb_database_free(db);
    return -1;
  }
  const tb_database_system *sys = tb_database_find_system(db, name);
  if (!sys) {
    tb_database_free(db);
    return fail(p, sline, "system", "'%s' is not a system of the data base (known: %s; see 'tetherbench database')",
                name, known);
  }
  c->system_line = c->bodies_line = c->tether_line = sline;
  if (lookup(root, "bodies", &line)) {
    tb_database_free(db);
    return fail(p, line, "bodies", "the data base's system '%s' gives the bodies: give system: or bodies:, not both",
                name);
  }
  if (lookup(root, "tether", &line)) {
    tb_database_free(db);
    return fail(p, line, "tether", "the data base's system '%s' gives the tether: change its mass, beads, "
                "discretisation or damping with tether_overrides:", name);
  }
  snprintf(c->system, sizeof c->system, "%s", sys->name);
  c->nbodies = sys->nbodies;
  for (int i = 0; i < sys->nbodies; i++) {
    c->bodies[i] = sys->bodies[i];
    c->bodies[i].line = sline;
  }
  c->nsegments = sys->nsegments;
  for (int k = 0; k < sys->nsegments; k++) {
    c->segments[k] = sys->segments[k];
    c->segments[k].mass = 0; /* massless, unless the case gives beads (or a mass) */
    c->segments[k].beads = 0;
    c->segments[k].discretisation = TB_DISCRETISATION_NODE;
    c->segments[k].line = sline;
  }
  tb_case_segment *s = &c->segments[0];
  const double db_mass = sys->tether.mass;
  const int chain = sys->nsegments > 1;
  tb_database_free(db);
  c->from_database |= TB_FROM_DATABASE_BODIES | TB_FROM_DATABASE_LENGTH | TB_FROM_DATABASE_EA |
                      TB_FROM_DATABASE_DAMPING;
  if (chain && lookup(root, "tether_overrides", &line))
    return fail(p, line, "tether_overrides", "'%s' is a chain of massless segments: write bodies: and tether: in the "
                "case to change them", name);

  static const char *const keys[] = {"mass", "beads", "discretisation", "damping", NULL};
  static const char *const W = "tether_overrides";
  map_ref m;
  if (get_map(p, root, "", W, false, &m)) return -1;
  if (!m.map) return 0;
  if (check_keys(p, m, W, keys)) return -1;
  int h;
  if ((h = get_number(p, m, W, "damping", false, &s->damping)) < 0) return -1;
  if (h) c->from_database &= ~(unsigned)TB_FROM_DATABASE_DAMPING;
  if (!(s->damping >= 0) || isinf(s->damping))
    return fail(p, p->value_line, "tether_overrides.damping", "must be >= 0 and finite");
  const int hm = get_number(p, m, W, "mass", false, &s->mass);
  if (hm < 0) return -1;
  if (!(s->mass >= 0) || isinf(s->mass)) return fail(p, p->value_line, "tether_overrides.mass", "must be >= 0 and finite");
  double beads = 0;
  const int hb = get_number(p, m, W, "beads", false, &beads);
  if (hb < 0) return -1;
  const int bline = hb ? p->value_line : m.line;
  if (hb && !hm) {
    s->mass = db_mass; /* beads split the data base's tether mass */
    c->from_database |= TB_FROM_DATABASE_MASS;
  }
  if (s->mass > 0 && !(beads >= 1 && beads <= TB_CASE_MAX_BEADS && beads == floor(beads)))
    return fail(p, bline, "tether_overrides.beads", "a tether with mass needs beads: an integer from 1 to %d",
                TB_CASE_MAX_BEADS);
  if (s->mass == 0 && hb) return fail(p, bline, "tether_overrides.beads", "beads need a tether mass");
  s->beads = (int)beads;
  char disc[16] = "node";
  int dline;
  if (get_string(p, m, W, "discretisation", false, disc, sizeof disc, &dline) < 0) return -1;
  if (!strcmp(disc, "node")) s->discretisation = TB_DISCRETISATION_NODE;
  else if (!strcmp(disc, "cell")) s->discretisation = TB_DISCRETISATION_CELL;
  else return fail(p, dline, "tether_overrides.discretisation", "'%s' is not node or cell", disc);
  if (s->mass == 0 && lookup(m, "discretisation", &dline))
    return fail(p, dline, "tether_overrides.discretisation", "a discretisation needs a tether mass (and beads)");
  return 0;
}

/* ---- the data base file ---- */

static int db_name(parse_ctx *p, map_ref m, tb_database *db, char *name, int *line)
{
  if (get_string(p, m, "", "name", true, name, TB_NAME_MAX, line) < 0) return -1;
  if (!valid_name(name)) return fail(p, *line, "name", "'%s': use letters, digits, '_', '-' and '.' (not first)", name);
  for (int i = 0; i < db->norbits; i++)
    if (!strcmp(db->orbits[i].name, name)) return fail(p, *line, "name", "'%s' is the name of orbits[%d] too", name, i);
  for (int i = 0; i < db->nsystems; i++)
    if (!strcmp(db->systems[i].name, name))
      return fail(p, *line, "name", "'%s' is the name of systems[%d] too", name, i);
  return 0;
}

/* The common part of an entry: its name, description and (required) source. */
static int db_entry(parse_ctx *p, map_ref m, tb_database *db, const char *const *keys, char *name, int *line,
                    char *description, size_t dlen, char *source, size_t slen)
{
  if (check_keys(p, m, "", keys) || db_name(p, m, db, name, line) < 0 ||
      get_string(p, m, "", "description", false, description, dlen, NULL) < 0 ||
      get_string(p, m, "", "source", true, source, slen, NULL) < 0)
    return -1;
  return 0;
}

static struct fy_node *db_list(parse_ctx *p, map_ref root, const char *key, int *line)
{
  struct fy_node *seq = lookup(root, key, line);
  if (!seq) {
    fail(p, root.line, key, "missing");
    return NULL;
  }
  if (fy_node_get_type(seq) != FYNT_SEQUENCE) {
    fail(p, *line, key, "must be a list of entries {name: ..., source: ..., ...}");
    return NULL;
  }
  return seq;
}

static int db_orbits(parse_ctx *p, map_ref root, tb_database *db, tb_case_spec *scratch)
{
  static const char *const keys[] = {"name", "description", "source", "gravity", "orbit", NULL};
  int line;
  struct fy_node *seq = db_list(p, root, "orbits", &line), *item;
  if (!seq) return -1;
  void *it = NULL;
  char prefix[48];
  while ((item = fy_node_sequence_iterate(seq, &it))) {
    const int iline = item_line(item, line);
    snprintf(prefix, sizeof prefix, "orbits[%d].", db->norbits);
    if (db->norbits == TB_DATABASE_MAX_ENTRIES)
      return fail(p, iline, "orbits", "more than %d entries", TB_DATABASE_MAX_ENTRIES);
    if (fy_node_get_type(item) != FYNT_MAPPING) {
      prefix[strlen(prefix) - 1] = 0;
      return fail(p, iline, prefix, "must be a mapping {name, source, gravity, orbit}");
    }
    p->prefix = prefix;
    map_ref m = {item, iline};
    tb_database_orbit *o = &db->orbits[db->norbits];
    memset(o, 0, sizeof *o);
    if (db_entry(p, m, db, keys, o->name, &o->line, o->description, sizeof o->description, o->source,
                 sizeof o->source))
      return -1;
    m.line = o->line;
    memset(scratch, 0, sizeof *scratch);
    if (parse_gravity(p, m, scratch) || parse_orbit(p, m, scratch)) return -1;
    o->gravity = scratch->gravity;
    o->radius = scratch->radius;
    o->eccentricity = scratch->eccentricity;
    o->inclination = scratch->inclination;
    map_ref om;
    o->altitude = NAN;
    if (get_map(p, m, "", "orbit", true, &om) || get_number(p, om, "orbit", "altitude", false, &o->altitude) < 0)
      return -1;
    db->norbits++;
  }
  p->prefix = NULL;
  return 0;
}

/* One segment of a data base system: {name, length, diameter, EA, mass,
 * damping} (w names it in messages: tether, tether[k]). */
static int db_segment(parse_ctx *p, map_ref m, const char *w, const tb_database_system *s, int k, tb_case_segment *t,
                      double *diameter)
{
  static const char *const keys[] = {"name", "length", "diameter", "EA", "mass", "damping", NULL};
  char f[64];
  int nline;
  memset(t, 0, sizeof *t);
  snprintf(f, sizeof f, "%s.name", w);
  if (check_keys(p, m, w, keys) || get_string(p, m, w, "name", true, t->name, sizeof t->name, &nline) < 0 ||
      check_name(p, nline, f, t->name))
    return -1;
  t->line = nline;
  for (int i = 0; i < s->nbodies; i++)
    if (!strcmp(s->bodies[i].name, t->name))
      return fail(p, nline, f, "'%s' is the name of bodies[%d] too", t->name, i);
  for (int i = 0; i < k; i++)
    if (!strcmp(s->segments[i].name, t->name)) return fail(p, nline, f, "'%s' is the name of tether[%d] too", t->name, i);
  char fl[64], fd[64], fe[64], fm[64], fdp[64];
  snprintf(fl, sizeof fl, "%s.length", w);
  snprintf(fd, sizeof fd, "%s.diameter", w);
  snprintf(fe, sizeof fe, "%s.EA", w);
  snprintf(fm, sizeof fm, "%s.mass", w);
  snprintf(fdp, sizeof fdp, "%s.damping", w);
  if (get_number(p, m, w, "length", true, &t->length) < 0 || need_positive(p, p->value_line, fl, t->length, false) ||
      get_number(p, m, w, "diameter", true, diameter) < 0 || need_positive(p, p->value_line, fd, *diameter, false) ||
      get_number(p, m, w, "EA", true, &t->EA) < 0 || need_positive(p, p->value_line, fe, t->EA, false))
    return -1;
  if (get_number(p, m, w, "mass", false, &t->mass) < 0) return -1;
  if (!(t->mass >= 0) || isinf(t->mass)) return fail(p, p->value_line, fm, "must be >= 0 and finite");
  if (get_number(p, m, w, "damping", false, &t->damping) < 0) return -1;
  if (!(t->damping >= 0) || isinf(t->damping)) return fail(p, p->value_line, fdp, "must be >= 0 and finite");
  return 0;
}

/* A dumbbell's tether (a mapping), or a chain's segments (a list, one
 * between each two consecutive bodies). */
static int db_tether(parse_ctx *p, map_ref entry, tb_database_system *s)
{
  int line;
  struct fy_node *n = lookup(entry, "tether", &line);
  if (n && fy_node_get_type(n) == FYNT_SEQUENCE) {
    void *it = NULL;
    struct fy_node *item;
    s->nsegments = 0;
    while ((item = fy_node_sequence_iterate(n, &it))) {
      char w[32];
      snprintf(w, sizeof w, "tether[%d]", s->nsegments);
      const int iline = item_line(item, line);
      if (s->nsegments == s->nbodies - 1)
        return fail(p, iline, "tether", "a chain of %d bodies has %d segments", s->nbodies, s->nbodies - 1);
      if (fy_node_get_type(item) != FYNT_MAPPING) return fail(p, iline, w, "must be a mapping");
      map_ref m = {item, iline};
      if (db_segment(p, m, w, s, s->nsegments, &s->segments[s->nsegments], &s->diameters[s->nsegments])) return -1;
      s->nsegments++;
    }
    if (s->nsegments != s->nbodies - 1)
      return fail(p, line, "tether", "a chain of %d bodies has %d segments, not %d", s->nbodies, s->nbodies - 1,
                  s->nsegments);
    for (int k = 0; k < s->nsegments; k++)
      if (s->segments[k].mass > 0)
        return fail(p, s->segments[k].line, "tether", "a chain's segments are massless (the elevator system's)");
  } else {
    map_ref m;
    if (get_map(p, entry, "", "tether", true, &m)) return -1;
    if (s->nbodies != 2) return fail(p, m.line, "tether", "%d bodies: a chain's tether is a list of %d segments",
                                     s->nbodies, s->nbodies - 1);
    s->nsegments = 1;
    if (db_segment(p, m, "tether", s, 0, &s->segments[0], &s->diameters[0])) return -1;
  }
  s->tether = s->segments[0];
  s->diameter = s->diameters[0];
  return 0;
}

static int db_systems(parse_ctx *p, map_ref root, tb_database *db, tb_case_spec *scratch)
{
  static const char *const keys[] = {"name", "description", "source", "orbit", "bodies", "tether", NULL};
  int line;
  struct fy_node *seq = db_list(p, root, "systems", &line), *item;
  if (!seq) return -1;
  void *it = NULL;
  char prefix[48];
  while ((item = fy_node_sequence_iterate(seq, &it))) {
    const int iline = item_line(item, line);
    snprintf(prefix, sizeof prefix, "systems[%d].", db->nsystems);
    if (db->nsystems == TB_DATABASE_MAX_ENTRIES)
      return fail(p, iline, "systems", "more than %d entries", TB_DATABASE_MAX_ENTRIES);
    if (fy_node_get_type(item) != FYNT_MAPPING) {
      prefix[strlen(prefix) - 1] = 0;
      return fail(p, iline, prefix, "must be a mapping {name, source, orbit, bodies, tether}");
    }
    p->prefix = prefix;
    map_ref m = {item, iline};
    tb_database_system *s = &db->systems[db->nsystems];
    memset(s, 0, sizeof *s);
    int oline;
    if (db_entry(p, m, db, keys, s->name, &s->line, s->description, sizeof s->description, s->source,
                 sizeof s->source) ||
        get_string(p, m, "", "orbit", true, s->orbit, sizeof s->orbit, &oline) < 0)
      return -1;
    m.line = s->line;
    if (!tb_database_find_orbit(db, s->orbit)) {
      char known[512];
      entry_names(db, false, known, sizeof known);
      return fail(p, oline, "orbit", "'%s' is not an orbit of the data base (known: %s)", s->orbit, known);
    }
    memset(scratch, 0, sizeof *scratch);
    if (parse_bodies(p, m, scratch)) return -1;
    if (scratch->nbodies < 2)
      return fail(p, scratch->bodies_line, "bodies", "a system is two bodies and a tether, or a chain of bodies");
    for (int i = 0; i < scratch->nbodies; i++)
      if (isinf(scratch->bodies[i].mass))
        return fail(p, scratch->bodies[i].line, "bodies", "a system's masses are finite");
    s->nbodies = scratch->nbodies;
    memcpy(s->bodies, scratch->bodies, sizeof s->bodies);
    if (db_tether(p, m, s)) return -1;
    db->nsystems++;
  }
  p->prefix = NULL;
  return 0;
}

static int db_document(parse_ctx *p, struct fy_document *doc, void *user)
{
  tb_database *db = user;
  struct fy_node *root = fy_document_root(doc);
  map_ref r = {root, 1};
  static const char *const keys[] = {"orbits", "systems", NULL};
  if (!root || fy_node_get_type(root) != FYNT_MAPPING)
    return fail(p, 1, "database", "the document must be a mapping (orbits:, systems:)");
  tb_case_spec *scratch = calloc(1, sizeof *scratch);
  if (!scratch) return fail(p, 1, "database", "out of memory");
  const int st = check_keys(p, r, "", keys) || db_orbits(p, r, db, scratch) || db_systems(p, r, db, scratch) ? -1 : 0;
  free(scratch);
  return st;
}

/* Reads one YAML document of text (after the pre-scan) and hands it to body:
 * TB_VERIFY_OK, or an error status with the message given through p. */
static int parse_yaml(parse_ctx *p, const char *text, size_t len, int (*body)(parse_ctx *, struct fy_document *, void *),
                      void *user)
{
  if (prescan(p, text ? text : "", len)) return TB_VERIFY_ECASE;
  struct fy_diag_cfg dcfg;
  fy_diag_cfg_default(&dcfg);
  dcfg.fp = NULL;
  dcfg.output_fn = NULL;
  struct fy_diag *diag = fy_diag_create(&dcfg);
  if (!diag) return fail(p, 1, "yaml", "cannot create the YAML parser"), TB_VERIFY_ENOMEM;
  fy_diag_set_collect_errors(diag, true);
  struct fy_parse_cfg cfg = {.flags = FYPCF_QUIET | FYPCF_COLLECT_DIAG | FYPCF_ALLOW_DUPLICATE_KEYS, .diag = diag};
  struct fy_parser *fyp = fy_parser_create(&cfg);
  int status = TB_VERIFY_ECASE;
  if (!fyp) {
    fy_diag_destroy(diag);
    return fail(p, 1, "yaml", "cannot create the YAML parser"), TB_VERIFY_ENOMEM;
  }
  if (fy_parser_set_string(fyp, len ? text : "", len)) {
    first_error(p, diag);
  } else {
    struct fy_document *doc = fy_parse_load_document(fyp);
    if (!doc) {
      first_error(p, diag);
    } else {
      struct fy_document *second = fy_parse_load_document(fyp);
      if (second) {
        fail(p, document_marker_line(text, len), "yaml", "a second YAML document: the file holds one");
        fy_parse_document_destroy(fyp, second);
      } else if (fy_diag_got_error(diag)) {
        first_error(p, diag);
      } else if (!body(p, doc, user)) {
        status = TB_VERIFY_OK;
      }
      fy_parse_document_destroy(fyp, doc);
    }
  }
  fy_parser_destroy(fyp);
  fy_diag_destroy(diag);
  return status;
}

int tb_database_parse(tb_database *db, const char *source, const char *text, size_t length)
{
  if (!db) return TB_VERIFY_EINVAL;
  db->loaded = false;
  db->norbits = db->nsystems = 0;
  if (!source || (!text && length)) {
    snprintf(db->error, sizeof db->error, "tb_database_parse: NULL argument");
    return TB_VERIFY_EINVAL;
  }
  char src[256];
  snprintf(src, sizeof src, "%s", source);
  parse_ctx p = {.source = src, .c = NULL, .value_line = 1, .error = db->error, .error_size = sizeof db->error,
                 .in_database = true};
  const int status = parse_yaml(&p, text, length, db_document, db);
  if (status == TB_VERIFY_OK) {
    db->loaded = true;
    db->error[0] = 0;
  } else {
    db->norbits = db->nsystems = 0;
  }
  return status;
}

/* A check's negative control: {kind: K, size: X}, the kind one the
 * measure can see. */
static int parse_control(parse_ctx *p, map_ref check, const char *where, tb_check_spec *k)
{
  map_ref m;
  char w[48], f[64];
  snprintf(w, sizeof w, "%s.control", where);
  k->control_kind[0] = 0;
  k->control_size = 0;
  if (get_map(p, check, where, "control", false, &m)) return -1;
  if (!m.map) return 0;
  static const char *const keys[] = {"kind", "size", NULL};
  int kline;
  if (check_keys(p, m, w, keys) ||
      get_string(p, m, w, "kind", true, k->control_kind, sizeof k->control_kind, &kline) < 0 ||
      get_number(p, m, w, "size", true, &k->control_size) < 0)
    return -1;
  snprintf(f, sizeof f, "%s.size", w);
  /* an amplitude may also be too small (a lower bound's control): a scale
   * 1 + size above 0 */
  if (!strcmp(k->control_kind, "amplitude") && k->control_size < 0) {
    if (!(k->control_size > -1)) return fail(p, p->value_line, f, "an amplitude control scales by 1 + size: above -1");
  } else if (need_positive(p, p->value_line, f, k->control_size, false)) {
    return -1;
  }
  snprintf(f, sizeof f, "%s.kind", w);
  const char *why = tb_control_applies(k->control_kind, k->measure);
  if (!why) return 0;
  bool known = false; /* a kind some measure sees */
  for (int i = 0; i < TB_MEASURE_COUNT; i++) known |= !tb_control_applies(k->control_kind, (tb_measure)i);
  if (known)
    return fail(p, kline, f, "'%s': %s cannot see this kind of error", k->control_kind, tb_measure_name(k->measure));
  return fail(p, kline, f, "'%s': %s", k->control_kind, why);
}

/* An interval {from: A, to: B}, A < B, both finite; absent: NAN, NAN. */
static int get_interval(parse_ctx *p, map_ref m, const char *where, const char *key, bool positive, double out[2])
{
  map_ref im;
  char w[64];
  snprintf(w, sizeof w, "%s.%s", where, key);
  out[0] = out[1] = NAN;
  if (get_map(p, m, where, key, false, &im)) return -1;
  if (!im.map) return 0;
  static const char *const keys[] = {"from", "to", NULL};
  if (check_keys(p, im, w, keys) || get_number(p, im, w, "from", true, &out[0]) < 0) return -1;
  const int fline = p->value_line;
  if (!isfinite(out[0]) || (positive ? !(out[0] > 0) : !(out[0] >= 0)))
    return fail(p, fline, w, "from must be %s and finite", positive ? "positive" : ">= 0");
  if (get_number(p, im, w, "to", true, &out[1]) < 0) return -1;
  if (!isfinite(out[1]) || !(out[1] > out[0])) return fail(p, p->value_line, w, "to must be finite and above from");
  return 0;
}

/* The windowed measures' keys: window, band, level, bound, each where its
 * measure reads it and nowhere else. */
static int parse_window_keys(parse_ctx *p, map_ref m, const char *where, tb_check_spec *k, int mline)
{
  char f[64];
  int line = m.line;
  const tb_measure ms = k->measure;
  const bool windowed = ms == TB_MEASURE_MEAN || ms == TB_MEASURE_SLOPE || ms == TB_MEASURE_MEAN_CHANGE ||
                        ms == TB_MEASURE_MAX_CHANGE || ms == TB_MEASURE_BAND_AMPLITUDE || ms == TB_MEASURE_BAND_JUMP ||
                        ms == TB_MEASURE_CROSSING_TIME;
  const bool banded = ms == TB_MEASURE_BAND_AMPLITUDE || ms == TB_MEASURE_BAND_JUMP;
  if (get_interval(p, m, where, "window", false, k->window) || get_interval(p, m, where, "band", true, k->band))
    return -1;
  k->level = NAN;
  const int hl = get_number(p, m, where, "level", false, &k->level);
  if (hl < 0) return -1;
  const int level_line = p->value_line;
  char bound[16] = "upper";
  if (get_string(p, m, where, "bound", false, bound, sizeof bound, &line) < 0) return -1;
  snprintf(f, sizeof f, "%s.bound", where);
  if (strcmp(bound, "upper") && strcmp(bound, "lower")) return fail(p, line, f, "'%s' is not upper or lower", bound);
  k->lower_bound = !strcmp(bound, "lower");
  const char *name = tb_measure_name(ms);
  if (!windowed && (!isnan(k->window[0]) || !isnan(k->band[0]) || hl || k->lower_bound)) {
    snprintf(f, sizeof f, "%s.%s", where, !isnan(k->window[0]) ? "window" : !isnan(k->band[0]) ? "band" : hl ? "level" : "bound");
    return fail(p, mline, f, "%s reads the whole record: window, band, level and bound are for mean, slope, "
                "mean-change, max-change, band-amplitude, band-jump and crossing-time", name);
  }
  snprintf(f, sizeof f, "%s.window", where);
  if (ms == TB_MEASURE_MEAN_CHANGE && isnan(k->window[0])) return fail(p, mline, f, "mean-change needs a window: {from: T0, to: T1}");
  if (ms == TB_MEASURE_MEAN && isnan(k->window[0])) return fail(p, mline, f, "mean needs a window: {from: T0, to: T1}");
  k->against[0] = 0;
  int against_line = mline;
  const int ha = get_string(p, m, where, "against", false, k->against, sizeof k->against, &against_line);
  if (ha < 0) return -1;
  snprintf(f, sizeof f, "%s.against", where);
  if (ms == TB_MEASURE_SLOPE && !ha) return fail(p, mline, f, "slope needs the column it is regressed on: against: COLUMN");
  if (ms != TB_MEASURE_SLOPE && ha) return fail(p, against_line, f, "only slope reads against");
  snprintf(f, sizeof f, "%s.window", where);
  if (banded && isnan(k->window[0])) return fail(p, mline, f, "%s needs a window: {from: T0, to: T1}", name);
  snprintf(f, sizeof f, "%s.band", where);
  if (banded && isnan(k->band[0])) return fail(p, mline, f, "%s needs a band of periods: {from: P0, to: P1} s", name);
  if (!banded && !isnan(k->band[0])) return fail(p, mline, f, "only band-amplitude and band-jump read a band");
  snprintf(f, sizeof f, "%s.level", where);
  if (ms == TB_MEASURE_CROSSING_TIME && !hl) return fail(p, mline, f, "crossing-time needs a level (the column's change)");
  if (ms != TB_MEASURE_CROSSING_TIME && hl) return fail(p, level_line, f, "only crossing-time reads a level");
  if (hl && (!isfinite(k->level) || k->level == 0)) return fail(p, level_line, f, "must be finite and not 0");
  snprintf(f, sizeof f, "%s.bound", where);
  if (k->lower_bound && strcmp(k->expected, "zero"))
    return fail(p, line, f, "a lower bound is the tolerance of a check with expected: zero");
  return 0;
}

static int parse_checks(parse_ctx *p, map_ref root, tb_case_spec *c)
{
  int line;
  c->nchecks = 0;
  struct fy_node *seq = lookup(root, "checks", &line);
  c->checks_line = line;
  if (!seq) return 0;
  if (fy_node_get_type(seq) != FYNT_SEQUENCE) return fail(p, line, "checks", "must be a list");
  static const char *const keys[] = {"name",    "measure", "column",  "expected",
                                     "tolerance", "reason", "every_n", "control",
                                     "amplitude_correction", "window", "band", "level",
                                     "bound",   "against", NULL};
  void *it = NULL;
  struct fy_node *item;
  while ((item = fy_node_sequence_iterate(seq, &it))) {
    char where[32], f[64];
    const int iline = item_line(item, line);
    snprintf(where, sizeof where, "checks[%d]", c->nchecks);
    if (c->nchecks == TB_CASE_MAX_CHECKS) return fail(p, iline, "checks", "more than %d checks", TB_CASE_MAX_CHECKS);
    if (fy_node_get_type(item) != FYNT_MAPPING) return fail(p, iline, where, "must be a mapping");
    map_ref m = {item, iline};
    tb_check_spec *k = &c->checks[c->nchecks];
    char measure[32];
    int nline, mline, cline, xline, eline;
    if (check_keys(p, m, where, keys) || get_string(p, m, where, "name", true, k->name, sizeof k->name, &nline) < 0)
      return -1;
    snprintf(f, sizeof f, "%s.name", where);
    if (!valid_name(k->name))
      return fail(p, nline, f, "'%s': use letters, digits, '_', '-' and '.' (not first)", k->name);
    for (int i = 0; i < c->nchecks; i++)
      if (!strcmp(c->checks[i].name, k->name)) return fail(p, nline, f, "'%s' is the name of checks[%d] too", k->name, i);
    m.line = k->line = nline;
    if (get_string(p, m, where, "measure", true, measure, sizeof measure, &mline) < 0 ||
        get_string(p, m, where, "column", true, k->column, sizeof k->column, &cline) < 0 ||
        get_string(p, m, where, "expected", true, k->expected, sizeof k->expected, &xline) < 0 ||
        get_number(p, m, where, "tolerance", true, &k->tolerance) < 0)
      return -1;
    snprintf(f, sizeof f, "%s.tolerance", where);
    if (!(k->tolerance > 0) || isinf(k->tolerance)) return fail(p, p->value_line, f, "must be positive and finite");
    if (get_string(p, m, where, "reason", true, k->reason, sizeof k->reason, NULL) < 0) return -1;
    char every[8] = "false";
    if (get_string(p, m, where, "every_n", false, every, sizeof every, &eline) < 0) return -1;
    snprintf(f, sizeof f, "%s.every_n", where);
    if (strcmp(every, "true") && strcmp(every, "false")) return fail(p, eline, f, "must be true or false");
    k->every_n = !strcmp(every, "true");
    char corr[16] = "none";
    int aline = m.line;
    if (get_string(p, m, where, "amplitude_correction", false, corr, sizeof corr, &aline) < 0) return -1;
    snprintf(f, sizeof f, "%s.amplitude_correction", where);
    if (strcmp(corr, "none") && strcmp(corr, "pendulum") && strcmp(corr, "out-of-plane"))
      return fail(p, aline, f, "'%s' is not none, pendulum or out-of-plane", corr);
    k->pendulum_correction = !strcmp(corr, "pendulum")       ? TB_CORRECTION_PENDULUM
                             : !strcmp(corr, "out-of-plane") ? TB_CORRECTION_OUT_OF_PLANE
                                                             : TB_CORRECTION_NONE;
    const bool other_motion = c->initial.phi_rate != 0 || c->initial.theta_rate != 0 || c->initial.nrings ||
                              c->initial.impulse_body >= 0;
    if (k->pendulum_correction == TB_CORRECTION_PENDULUM && (other_motion || c->initial.phi != 0 || c->initial.theta == 0))
      return fail(p, aline, f, "pendulum needs planar libration from rest: an in_plane angle and nothing else");
    if (k->pendulum_correction == TB_CORRECTION_OUT_OF_PLANE &&
        (other_motion || c->initial.theta != 0 || c->initial.phi == 0))
      return fail(p, aline, f, "out-of-plane needs libration from rest out of the plane: an out_of_plane angle and "
                  "nothing else");
    snprintf(f, sizeof f, "%s.measure", where);
    int mi = tb_measure_parse(measure);
    if (mi < 0) {
      char list[256] = "";
      for (int i = 0; i < TB_MEASURE_COUNT; i++) {
        strncat(list, i ? ", " : "", sizeof list - strlen(list) - 1);
        strncat(list, tb_measure_name((tb_measure)i), sizeof list - strlen(list) - 1);
      }
      return fail(p, mline, f, "'%s' is not one of %s", measure, list);
    }
    k->measure = (tb_measure)mi;
    if (k->pendulum_correction && k->measure != TB_MEASURE_FREQUENCY) {
      snprintf(f, sizeof f, "%s.amplitude_correction", where);
      return fail(p, aline, f, "%s corrects a frequency: the measure is %s", corr, measure);
    }
    if (parse_window_keys(p, m, where, k, mline)) return -1;
    if (parse_control(p, m, where, k)) return -1;
    /* The vocabulary decides what this measure can read and compare. */
    char why[300];
    int wline = 0;
    const char *wfield = NULL;
    if (tb_check_validate(c, k, why, sizeof why, &wfield)) {
      wline = !strcmp(wfield, "column") ? cline : !strcmp(wfield, "expected") ? xline : mline;
      snprintf(f, sizeof f, "%s.%s", where, wfield);
      return fail(p, wline, f, "%s", why);
    }
    c->nchecks++;
  }
  return 0;
}

/* How far below the CM the lower end of the (vertical) chain starts, at
 * unstretched lengths. */
static double lower_end_depth(const tb_case_spec *c)
{
  double s[TB_CASE_MAX_BODIES + 1], W = 0, cm = 0;
  if (c->nbodies == 0) {
    cm = 0.5 * c->segments[0].length;
  } else {
    s[0] = 0;
    for (int i = 1; i < c->nbodies; i++) s[i] = s[i - 1] + c->segments[i - 1].length;
    bool inf = false;
    for (int i = 0; i < c->nbodies; i++) inf |= isinf(c->bodies[i].mass);
    for (int i = 0; i < c->nbodies; i++) {
      double w = inf ? (isinf(c->bodies[i].mass) ? 1.0 : 0.0) : c->bodies[i].mass;
      for (int k = i - 1; !inf && k <= i; k++)
        if (k >= 0 && k < c->nsegments) w += 0.5 * c->segments[k].mass;
      cm += w * s[i];
      W += w;
    }
    cm /= W;
  }
  return cm;
}

/* Whether the lowest body of the chain is above the surface: the tether
 * must not start inside the planet. */
static int check_above_surface(parse_ctx *p, const tb_case_spec *c)
{
  const double cm = lower_end_depth(c);
  if (!(c->radius - cm > c->gravity.Re))
    return fail(p, c->orbit_line, "orbit", "the tether's lower end would start %.6g m below the surface (the CM at "
                "%.6g m above it, the lower end %.6g m below the CM)",
                c->gravity.Re - (c->radius - cm), c->radius - c->gravity.Re, cm);
  return 0;
}

/* Whether name could be that of a bead (SEG.bK) or piece (SEG.sK) of segment seg. */
static bool generated_name(const char *name, const char *seg)
{
  const size_t n = strlen(seg);
  return !strncmp(name, seg, n) && name[n] == '.' && (name[n + 1] == 'b' || name[n + 1] == 's');
}

/* Bead and piece names of massive segments must not collide with the names
 * of bodies or of other segments (their columns would be ambiguous). */
static int check_generated_names(parse_ctx *p, const tb_case_spec *c)
{
  for (int k = 0; k < c->nsegments; k++) {
    const tb_case_segment *s = &c->segments[k];
    if (!(s->mass > 0)) continue;
    char f[48];
    for (int i = 0; i < c->nbodies; i++)
      if (generated_name(c->bodies[i].name, s->name)) {
        snprintf(f, sizeof f, "bodies[%d].name", i);
        return fail(p, c->bodies[i].line, f, "'%s' could be the name of a bead or piece of tether '%s'",
                    c->bodies[i].name, s->name);
      }
    for (int j = 0; j < c->nsegments; j++)
      if (j != k && generated_name(c->segments[j].name, s->name)) {
        snprintf(f, sizeof f, "tether[%d].name", j);
        return fail(p, c->segments[j].line, f, "'%s' could be the name of a piece of tether '%s'",
                    c->segments[j].name, s->name);
      }
  }
  return 0;
}

static int check_id(parse_ctx *p, int line, const char *id)
{
  if (!valid_name(id) || strlen(id) > 127)
    return fail(p, line, "id", "'%s': use letters, digits, '_', '-' and '.' (not first), at most 127", id);
  return 0;
}

static int first_error(parse_ctx *p, struct fy_diag *diag)
{
  void *it = NULL;
  struct fy_diag_error *e = fy_diag_errors_iterate(diag, &it);
  if (e) return fail(p, e->line > 0 ? e->line : 1, "yaml", "%s", e->msg); /* libfyaml's lines are 1-based here */
  return fail(p, 1, "yaml", "not a valid YAML document");
}

/* Line of the document marker ("---" or "...", then a blank or the line's
 * end) that ends the first document: the first one after some content.
 * Lines end at LF, CR LF or CR, as in the pre-scan. */
static int document_marker_line(const char *text, size_t len)
{
  int line = 1;
  bool content = false;
  for (size_t i = 0; i < len;) {
    const size_t rest = len - i;
    const bool marker = rest >= 3 && (!strncmp(text + i, "---", 3) || !strncmp(text + i, "...", 3)) &&
                        (rest == 3 || strchr(" \t\r\n", text[i + 3]));
    if (marker && content) return line;
    if (!marker && text[i] != '#' && text[i] != '\n' && text[i] != ' ' && text[i] != '\r') content = true;
    while (i < len && text[i] != '\n' && text[i] != '\r') i++;
    if (i < len && text[i] == '\r' && i + 1 < len && text[i + 1] == '\n') i++;
    i++;
    line++;
  }
  return 1;
}

static int parse_document(parse_ctx *p, struct fy_document *doc, tb_case_spec *c)
{
  struct fy_node *root = fy_document_root(doc);
  map_ref r = {root, 1};
  static const char *const keys[] = {"id",      "description", "gravity", "orbit",           "orbit_overrides",
                                     "system",  "bodies",      "tether",  "tether_overrides", "initial",
                                     "run",     "checks",      "crawl",   "environment",      "reference", NULL};
  int idline;
  if (!root || fy_node_get_type(root) != FYNT_MAPPING)
    return fail(p, 1, "case", "the document must be a mapping (id:, gravity:, orbit:, bodies:, ...)");
  if (check_keys(p, r, "", keys) || get_string(p, r, "", "id", true, c->id, sizeof c->id, &idline) < 0 ||
      check_id(p, idline, c->id) ||
      get_string(p, r, "", "description", false, c->description, sizeof c->description, NULL) < 0 ||
      parse_gravity(p, r, c) || parse_orbit(p, r, c) || parse_bodies(p, r, c) || parse_tether(p, r, c) ||
      parse_initial(p, r, c) || parse_crawl(p, r, c) || parse_environment(p, r, c) || parse_run(p, r, c) ||
      parse_reference(p, r, c) || check_generated_names(p, c) ||
      check_above_surface(p, c) || parse_checks(p, r, c))
    return -1;
  return 0;
}

int tb_case_parse(tb_case *cs, const char *source, const char *text, size_t len)
{
  if (!cs) return TB_VERIFY_EINVAL;
  cs->loaded = false;
  if (!source || (!text && len)) return tb_case_fail(cs, TB_VERIFY_EINVAL, "tb_case_parse: NULL argument");
  tb_case_spec *c = &cs->spec;
  memset(c, 0, sizeof *c);
  snprintf(c->source, sizeof c->source, "%s", source);
  parse_ctx p = {.source = c->source, .c = cs, .value_line = 1};
  if (prescan(&p, text ? text : "", len)) return TB_VERIFY_ECASE;
  struct fy_diag_cfg dcfg;
  fy_diag_cfg_default(&dcfg);
  dcfg.fp = NULL;
  dcfg.output_fn = NULL;
  struct fy_diag *diag = fy_diag_create(&dcfg);
  if (!diag) return tb_case_fail(cs, TB_VERIFY_ENOMEM, "%s: cannot create the YAML parser", c->source);
  fy_diag_set_collect_errors(diag, true);
  /* Duplicate keys are let through to check_keys, whose message names the field. */
  struct fy_parse_cfg cfg = {.flags = FYPCF_QUIET | FYPCF_COLLECT_DIAG | FYPCF_ALLOW_DUPLICATE_KEYS, .diag = diag};
  struct fy_parser *fyp = fy_parser_create(&cfg);
  int status = TB_VERIFY_ECASE;
  if (!fyp) {
    fy_diag_destroy(diag);
    return tb_case_fail(cs, TB_VERIFY_ENOMEM, "%s: cannot create the YAML parser", c->source);
  }
  if (fy_parser_set_string(fyp, len ? text : "", len)) {
    first_error(&p, diag);
  } else {
    struct fy_document *doc = fy_parse_load_document(fyp);
    if (!doc) {
      first_error(&p, diag);
    } else {
      struct fy_document *second = fy_parse_load_document(fyp);
      if (second) {
        fail(&p, document_marker_line(text, len), "yaml", "a second YAML document: a case file holds one");
        fy_parse_document_destroy(fyp, second);
      } else if (fy_diag_got_error(diag)) {
        first_error(&p, diag);
      } else if (!parse_document(&p, doc, c)) {
        status = TB_VERIFY_OK;
      }
      fy_parse_document_destroy(fyp, doc);
    }
  }
  fy_parser_destroy(fyp);
  fy_diag_destroy(diag);
  if (status == TB_VERIFY_OK) {
    cs->loaded = true;
    cs->error[0] = 0;
  }
  return status;
}

/* Reads a file of at most TB_CASE_MAX_BYTES (a device such as /dev/zero is
 * stopped there, not read without end). */
static int read_file(tb_case *cs, FILE *f, const char *path, char **text, size_t *len)
{
  char *buf = malloc(TB_CASE_MAX_BYTES + 1);
  if (!buf) {
    fclose(f);
    return tb_case_fail(cs, TB_VERIFY_ENOMEM, "%s: out of memory", path);
  }
  size_t n = fread(buf, 1, TB_CASE_MAX_BYTES + 1, f);
  const bool bad = ferror(f);
  const int err = errno;
  fclose(f);
  if (bad) {
    free(buf);
    return tb_case_fail(cs, TB_VERIFY_EIO, "%s:1: file: cannot be read: %s", path, strerror(err));
  }
  if (n > TB_CASE_MAX_BYTES) {
    free(buf);
    return tb_case_fail(cs, TB_VERIFY_ECASE, "%s:1: file: larger than %d bytes (a case file is a page of YAML)", path,
                        TB_CASE_MAX_BYTES);
  }
  *text = buf;
  *len = n;
  return 0;
}

int tb_case_load(tb_case *cs, const char *id_or_path)
{
  if (!cs) return TB_VERIFY_EINVAL;
  cs->loaded = false; /* whatever it held is replaced, or nothing is held */
  if (!id_or_path) return tb_case_fail(cs, TB_VERIFY_EINVAL, "tb_case_load: NULL argument");
  for (int i = 0; i < tb_case_builtin_count(); i++)
    if (!strcmp(tb_case_builtin_id(i), id_or_path)) {
      char source[160];
      snprintf(source, sizeof source, "testcases/%s.yaml", id_or_path);
      const char *text = tb_case_builtin_text(i);
      return tb_case_parse(cs, source, text, strlen(text));
    }
  FILE *f = tb_stream_open(id_or_path); /* never hangs on a FIFO without a writer */
  if (!f) {
    const int e = errno;
    if (e == ENOENT)
      return tb_case_fail(cs, TB_VERIFY_EIO, "%s: no built-in case of that id and no such file (see 'tetherbench list')",
                          id_or_path);
    return tb_case_fail(cs, TB_VERIFY_EIO, "%s: cannot open: %s", id_or_path, strerror(e));
  }
  char *text = NULL;
  size_t len = 0;
  int status = read_file(cs, f, id_or_path, &text, &len);
  if (status) return status;
  status = tb_case_parse(cs, id_or_path, text, len);
  free(text);
  return status;
}

tb_case *tb_case_create(void) { return calloc(1, sizeof(tb_case)); }

void tb_case_free(tb_case *c) { free(c); }

const char *tb_case_error(const tb_case *c) { return c ? c->error : "no case (NULL)"; }

const tb_case_spec *tb_case_get(const tb_case *c) { return c && c->loaded ? &c->spec : NULL; }

int tb_case_copy(tb_case *dst, const tb_case *src)
{
  if (!dst) return TB_VERIFY_EINVAL;
  if (!src) return tb_case_fail(dst, TB_VERIFY_EINVAL, "tb_case_copy: NULL argument");
  *dst = *src;
  return TB_VERIFY_OK;
}

int tb_case_set_beads(tb_case *c, int beads)
{
  if (!c) return TB_VERIFY_EINVAL;
  if (!c->loaded) return tb_case_fail(c, TB_VERIFY_EINVAL, "no case loaded");
  if (beads < 1 || beads > TB_CASE_MAX_BEADS)
    return tb_case_fail(c, TB_VERIFY_EINVAL, "beads: %d is not from 1 to %d", beads, TB_CASE_MAX_BEADS);
  bool any = false;
  for (int k = 0; k < c->spec.nsegments; k++) any |= c->spec.segments[k].mass > 0;
  if (!any) return tb_case_fail(c, TB_VERIFY_EINVAL, "beads: %s has no segment with mass", c->spec.id);
  if (c->spec.nbodies == 0 && beads < 2) return tb_case_fail(c, TB_VERIFY_EINVAL, "beads: a free tether needs at least 2");
  tb_case_spec saved = c->spec;
  for (int k = 0; k < c->spec.nsegments; k++)
    if (c->spec.segments[k].mass > 0) c->spec.segments[k].beads = beads;
  /* the crawl must still fit its pieces, and its balance moves other masses */
  if (c->spec.crawl.active) {
    char why[300];
    const char *field = "";
    if (crawl_fit(&c->spec, why, sizeof why, &field)) {
      c->spec = saved;
      return tb_case_fail(c, TB_VERIFY_EINVAL, "beads: with %d, crawl.%s: %s", beads, field, why);
    }
  }
  /* the checks must still apply: a bead or piece column may be gone */
  for (int i = 0; i < c->spec.nchecks; i++) {
    char why[300];
    const char *field = NULL;
    if (tb_check_validate(&c->spec, &c->spec.checks[i], why, sizeof why, &field)) {
      c->spec = saved;
      return tb_case_fail(c, TB_VERIFY_EINVAL, "beads: with %d, checks[%d].%s: %s", beads, i, field, why);
    }
  }
  return TB_VERIFY_OK;
}

int tb_case_set_run(tb_case *c, const char *integrator, double rtol, double t_end, double dt_out)
{
  if (!c) return TB_VERIFY_EINVAL;
  if (!c->loaded) return tb_case_fail(c, TB_VERIFY_EINVAL, "no case loaded");
  tb_case_spec saved = c->spec;
  if (integrator) {
    if (strlen(integrator) >= sizeof c->spec.run.integrator || !valid_name(integrator))
      return tb_case_fail(c, TB_VERIFY_EINVAL, "integrator: '%s' is not an integrator's name", integrator);
    snprintf(c->spec.run.integrator, sizeof c->spec.run.integrator, "%s", integrator);
    c->spec.integrator_line = 0;
  }
  if (!isnan(rtol)) c->spec.run.rtol = rtol;
  if (!isnan(t_end)) {
    c->spec.run.t_end = t_end;
    c->spec.run.orbits = NAN;
  }
  if (!isnan(dt_out)) c->spec.run.dt_out = dt_out;
  if (check_run(c, "rtol", "t_end", "dt_out")) {
    c->spec = saved;
    return TB_VERIFY_EINVAL;
  }
  return TB_VERIFY_OK;
}

int tb_case_set_gravity(tb_case *c, const tb_gravity *g)
{
  if (!c) return TB_VERIFY_EINVAL;
  if (!g) return tb_case_fail(c, TB_VERIFY_EINVAL, "tb_case_set_gravity: NULL argument");
  if (!c->loaded) return tb_case_fail(c, TB_VERIFY_EINVAL, "no case loaded");
  if (!(g->mu > 0) || !isfinite(g->mu) || !(g->Re > 0) || !isfinite(g->Re) || !(fabs(g->J2) <= MAX_ZONAL) ||
      !(fabs(g->J3) <= MAX_ZONAL) || !(fabs(g->J4) <= MAX_ZONAL))
    return tb_case_fail(c, TB_VERIFY_EINVAL, "gravity: mu and Re must be positive and finite, |J_n| <= %g", MAX_ZONAL);
  /* the orbit and the chain stay above the surface, as the file's must */
  const double depth = lower_end_depth(&c->spec);
  if (!(c->spec.radius - depth > g->Re))
    return tb_case_fail(c, TB_VERIFY_EINVAL, "gravity: with Re = %.9g m the tether's lower end would start %.6g m below "
                        "the surface", g->Re, g->Re - (c->spec.radius - depth));
  c->spec.gravity = *g;
  memset(c->spec.gravity.pole, 0, sizeof c->spec.gravity.pole);
  c->spec.run.period = orbit_period(&c->spec);
  return TB_VERIFY_OK;
}

/* ---- simulator manifests (docs/reports.md) ---- */

/* The questionnaire's attributes, in the matrix's order: group, the item
 * written in the manifest, its abbreviation, what it means. Environment
 * items are graded (none, simple, complex); the others are present or not. */
static const tb_manifest_attribute manifest_attributes[] = {
  {"end_masses", "fixed", "EF", "end masses: fixed (an end held at a point)", 0},
  {"end_masses", "point", "EP", "end masses: point masses", 0},
  {"end_masses", "attitude", "EA", "end masses: rigid bodies with attitude dynamics", 0},
  {"end_masses", "drag", "ED", "end masses: atmospheric drag", 0},
  {"end_masses", "aerodynamics", "EAe", "end masses: aerodynamic forces and moments", 0},
  {"tether.structure", "rigid", "SR", "tether structure: rigid rod", 0},
  {"tether.structure", "lumped-mass", "SL", "tether structure: lumped masses (beads)", 0},
  {"tether.structure", "finite-element", "SFE", "tether structure: finite elements", 0},
  {"tether.structure", "finite-difference", "SFD", "tether structure: finite differences", 0},
  {"tether.structure", "modal", "SM", "tether structure: modal expansion", 0},
  {"tether.properties", "elastic", "PE", "tether properties: elastic", 0},
  {"tether.properties", "damped", "PD", "tether properties: damped", 0},
  {"tether.properties", "bending", "PB", "tether properties: bending stiffness", 0},
  {"tether.properties", "torsion", "PT", "tether properties: torsion", 0},
  {"tether.properties", "thermal", "PTh", "tether properties: thermal", 0},
  {"tether.properties", "electrodynamic", "PEd", "tether properties: electrodynamic", 0},
  {"tether.properties", "drag", "PDr", "tether properties: drag", 0},
  {"control", "reel", "CR", "control: reel (deployment, retrieval)", 0},
  {"control", "current", "CI", "control: tether current", 0},
  {"control", "thrusters", "CT", "control: thrusters", 0},
  {"environment", "atmosphere", "NA", "environment: atmosphere", 1},
  {"environment", "plasma", "NP", "environment: plasma", 1},
  {"environment", "magnetic-field", "NM", "environment: magnetic field", 1},
  {"environment", "gravity", "NG", "environment: gravity", 1},
  {"environment", "lunar-solar-gravity", "NL", "environment: lunar and solar gravity", 1},
  {"environment", "radiation", "NR", "environment: radiation", 1},
  {"restrictions", "short-tether", "RS", "restriction: short tether", 0},
  {"restrictions", "small-angles", "RA", "restriction: small angles", 0},
  {"restrictions", "nearly-straight", "RN", "restriction: nearly straight tether", 0},
};
#define MANIFEST_NATTR ((int)(sizeof manifest_attributes / sizeof manifest_attributes[0]))
_Static_assert(MANIFEST_NATTR <= TB_MANIFEST_MAX_ATTRIBUTES, "attributes fit tb_manifest");

int tb_manifest_attribute_count(void) { return MANIFEST_NATTR; }

const tb_manifest_attribute *tb_manifest_attribute_at(int index)
{
  return index >= 0 && index < MANIFEST_NATTR ? &manifest_attributes[index] : NULL;
}

/* The items of group (", "-separated) for messages. */
static void group_items(const char *group, char *out, size_t n)
{
  *out = 0;
  for (int i = 0; i < MANIFEST_NATTR; i++)
    if (!strcmp(manifest_attributes[i].group, group)) {
      strncat(out, *out ? ", " : "", n - strlen(out) - 1);
      strncat(out, manifest_attributes[i].item, n - strlen(out) - 1);
    }
}

/* A list of items of group: key: [a, b] (or [] / absent: none). */
static int manifest_list(parse_ctx *p, map_ref m, const char *where, const char *key, const char *group,
                         tb_manifest *out)
{
  int line;
  struct fy_node *n = lookup(m, key, &line);
  char field[160];
  field_name(field, sizeof field, where, key);
  if (!n) return 0;
  char items[400];
  group_items(group, items, sizeof items);
  if (fy_node_get_type(n) != FYNT_SEQUENCE) return fail(p, node_line(n, line), field, "must be a list of: %s", items);
  void *it = NULL;
  struct fy_node *e;
  int k = 0;
  while ((e = fy_node_sequence_iterate(n, &it))) {
    char f[180];
    snprintf(f, sizeof f, "%s[%d]", field, k++);
    const int el = node_line(e, line);
    size_t len;
    const char *s = fy_node_get_type(e) == FYNT_SCALAR ? fy_node_get_scalar(e, &len) : NULL;
    if (!s) return fail(p, el, f, "must be one of: %s", items);
    int found = -1;
    for (int i = 0; i < MANIFEST_NATTR; i++)
      if (!strcmp(manifest_attributes[i].group, group) && strlen(manifest_attributes[i].item) == len &&
          !strncmp(manifest_attributes[i].item, s, len))
        found = i;
    if (found < 0) return fail(p, el, f, "'%.*s' is not one of: %s", (int)(len > 60 ? 60 : len), s, items);
    if (out->attributes[found]) return fail(p, el, f, "'%.*s' given twice", (int)len, s);
    out->attributes[found] = 1;
  }
  return 0;
}

typedef struct {
  tb_manifest *m;
  int allow_measured;
} manifest_job;

static int manifest_document(parse_ctx *p, struct fy_document *doc, void *user)
{
  manifest_job *job = user;
  tb_manifest *m = job->m;
  struct fy_node *root = fy_document_root(doc);
  map_ref r = {root, 1};
  static const char *const keys[] = {"name",        "institute",    "features",     "derived_from", "stage",
                                     "end_masses",  "tether",       "control",      "environment",  "restrictions",
                                     "language",    "availability", "outputs",      "interactive",  "documentation",
                                     "cpu_per_orbit_10_masses",     "category",     NULL};
  static const char *const tether_keys[] = {"structure", "properties", NULL};
  if (!root || fy_node_get_type(root) != FYNT_MAPPING)
    return fail(p, 1, "manifest", "the document must be a mapping (name:, institute:, ...)");
  if (check_keys(p, r, "", keys)) return -1;
  int line;
  struct {
    const char *key;
    char *out;
    size_t size;
    bool required;
  } texts[] = {
    {"name", m->name, sizeof m->name, true},
    {"institute", m->institute, sizeof m->institute, false},
    {"features", m->features, sizeof m->features, false},
    {"derived_from", m->derived_from, sizeof m->derived_from, false},
    {"stage", m->stage, sizeof m->stage, false},
    {"language", m->language, sizeof m->language, false},
    {"availability", m->availability, sizeof m->availability, false},
    {"outputs", m->outputs, sizeof m->outputs, false},
    {"documentation", m->documentation, sizeof m->documentation, false},
    {"category", m->category, sizeof m->category, false},
  };
  for (size_t i = 0; i < sizeof texts / sizeof texts[0]; i++)
    if (get_string(p, r, "", texts[i].key, texts[i].required, texts[i].out, texts[i].size, &line) < 0) return -1;
  if (!m->name[0]) return fail(p, line, "name", "must not be empty");
  static const char *const stages[] = {"planned", "development", "operational", "retired", NULL};
  if (m->stage[0]) {
    bool ok = false;
    for (int i = 0; stages[i]; i++) ok |= !strcmp(stages[i], m->stage);
    lookup(r, "stage", &line);
    if (!ok) return fail(p, line, "stage", "'%s' is not one of: planned, development, operational, retired", m->stage);
  }
  map_ref t;
  if (manifest_list(p, r, "", "end_masses", "end_masses", m) || get_map(p, r, "", "tether", false, &t)) return -1;
  if (t.map && (check_keys(p, t, "tether", tether_keys) ||
                manifest_list(p, t, "tether", "structure", "tether.structure", m) ||
                manifest_list(p, t, "tether", "properties", "tether.properties", m)))
    return -1;
  if (manifest_list(p, r, "", "control", "control", m) || manifest_list(p, r, "", "restrictions", "restrictions", m))
    return -1;
  map_ref env;
  if (get_map(p, r, "", "environment", false, &env)) return -1;
  if (env.map) {
    const char *env_keys[MANIFEST_NATTR + 1];
    int ne = 0;
    for (int i = 0; i < MANIFEST_NATTR; i++)
      if (manifest_attributes[i].graded) env_keys[ne++] = manifest_attributes[i].item;
    env_keys[ne] = NULL;
    if (check_keys(p, env, "environment", env_keys)) return -1;
    for (int i = 0; i < MANIFEST_NATTR; i++) {
      if (!manifest_attributes[i].graded) continue;
      char v[16], field[80];
      const int got = get_string(p, env, "environment", manifest_attributes[i].item, false, v, sizeof v, &line);
      if (got < 0) return -1;
      if (!got) continue;
      snprintf(field, sizeof field, "environment.%s", manifest_attributes[i].item);
      if (!strcmp(v, "none")) m->attributes[i] = 0;
      else if (!strcmp(v, "simple")) m->attributes[i] = 1;
      else if (!strcmp(v, "complex")) m->attributes[i] = 2;
      else return fail(p, line, field, "'%s' is not one of: none, simple, complex", v);
    }
  }
  char b[16];
  const int gi = get_string(p, r, "", "interactive", false, b, sizeof b, &line);
  if (gi < 0) return -1;
  m->interactive = -1;
  if (gi) {
    if (!strcmp(b, "true")) m->interactive = 1;
    else if (!strcmp(b, "false")) m->interactive = 0;
    else return fail(p, line, "interactive", "'%s' is not true or false", b);
  }
  m->cpu_per_orbit = NAN;
  m->cpu_measured = 0;
  struct fy_node *cpu = lookup(r, "cpu_per_orbit_10_masses", &line);
  if (cpu) {
    size_t len;
    const char *s = fy_node_get_type(cpu) == FYNT_SCALAR ? fy_node_get_scalar(cpu, &len) : NULL;
    line = node_line(cpu, line);
    if (s && len == 8 && !strncmp(s, "measured", 8)) {
      if (!job->allow_measured)
        return fail(p, line, "cpu_per_orbit_10_masses",
                    "'measured' is for the suite's own simulator (the report times it): give CPU seconds");
      m->cpu_measured = 1;
    } else {
      double v;
      if (scalar_number(p, cpu, line, "cpu_per_orbit_10_masses", &v)) return -1;
      if (!(v > 0) || isinf(v))
        return fail(p, line, "cpu_per_orbit_10_masses", "must be a positive number of CPU seconds");
      m->cpu_per_orbit = v;
    }
  }
  return 0;
}

int tb_manifest_parse(tb_manifest *m, const char *source, const char *text, size_t length, int allow_measured,
                      char *error, size_t error_size)
{
  char dummy[8];
  if (!error || !error_size) error = dummy, error_size = sizeof dummy;
  *error = 0;
  if (!m || !source || (!text && length)) {
    snprintf(error, error_size, "tb_manifest_parse: NULL argument");
    return TB_VERIFY_EINVAL;
  }
  memset(m, 0, sizeof *m);
  snprintf(m->source, sizeof m->source, "%s", source);
  parse_ctx p = {.source = m->source, .c = NULL, .value_line = 1, .error = error, .error_size = error_size};
  manifest_job job = {m, allow_measured};
  const int status = parse_yaml(&p, text, length, manifest_document, &job);
  if (status) {
    char source_copy[sizeof m->source];
    memcpy(source_copy, m->source, sizeof source_copy);
    memset(m, 0, sizeof *m);
    memcpy(m->source, source_copy, sizeof source_copy);
  }
  return status;
}

int tb_manifest_load(tb_manifest *m, const char *path, int allow_measured, char *error, size_t error_size)
{
  char dummy[8];
  if (!error || !error_size) error = dummy, error_size = sizeof dummy;
  if (!m || !path) {
    snprintf(error, error_size, "tb_manifest_load: NULL argument");
    return TB_VERIFY_EINVAL;
  }
  FILE *f = tb_stream_open(path);
  if (!f) {
    snprintf(error, error_size, "%s: cannot open: %s", path, strerror(errno));
    return TB_VERIFY_EIO;
  }
  char *buf = malloc(TB_CASE_MAX_BYTES + 1);
  if (!buf) {
    fclose(f);
    snprintf(error, error_size, "%s: out of memory", path);
    return TB_VERIFY_ENOMEM;
  }
  const size_t n = fread(buf, 1, TB_CASE_MAX_BYTES + 1, f);
  const bool bad = ferror(f);
  fclose(f);
  int status;
  if (bad) {
    snprintf(error, error_size, "%s:1: file: cannot be read", path);
    status = TB_VERIFY_EIO;
  } else {
    status = tb_manifest_parse(m, path, buf, n, allow_measured, error, error_size);
  }
  free(buf);
  return status;
}
