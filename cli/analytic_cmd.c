/* Evaluates closed-form solutions from key=value arguments. */
#include "analytic_cmd.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "json.h"
#include "tb_analytic.h"

#define MAX_KEYS 10
#define MAX_MODES 64

typedef struct {
  const char *key;
  double value;       /* default; NAN: no default */
  const char *help;
  bool given;
} param;

typedef struct {
  const char *name;
  int count;          /* 1: scalar */
  double v[MAX_MODES];
  const char *unit;
} result;

typedef struct {
  const char *name;
  const char *summary;
  param params[MAX_KEYS];
  /* Fills results; returns 0 or a message. */
  const char *(*eval)(param *p, result *r, int *nresults);
} solution;

static double P(const param *p, const char *key)
{
  for (; p->key; p++)
    if (!strcmp(p->key, key)) return p->value;
  return NAN;
}

static bool given(const param *p, const char *key)
{
  for (; p->key; p++)
    if (!strcmp(p->key, key)) return p->given;
  return false;
}

static double radius_of(const param *p)
{
  return given(p, "radius") ? P(p, "radius") : TB_EARTH_RADIUS + P(p, "altitude");
}

static void scalar(result *r, int *n, const char *name, double v, const char *unit)
{
  r[*n] = (result){.name = name, .count = 1, .unit = unit};
  r[*n].v[0] = v;
  (*n)++;
}

static const char *eval_libration(param *p, result *r, int *nr)
{
  const double n = tb_orbit_rate(TB_EARTH_MU, radius_of(p));
  const int out = (int)P(p, "plane");
  const double amp = P(p, "amplitude_deg") * M_PI / 180.0;
  double T, T0;
  int s = tb_libration_period(n, amp, out, &T);
  if (!s) s = tb_libration_period(n, 0.0, out, &T0);
  if (s) return tb_analytic_strerror(s);
  scalar(r, nr, "n", n, "rad/s");
  scalar(r, nr, "omega", out ? tb_libration_omega_out(n) : tb_libration_omega_in(n), "rad/s");
  scalar(r, nr, "period", T, "s");
  scalar(r, nr, "ratio", T / T0, "");
  return NULL;
}

static const char *eval_dumbbell(param *p, result *r, int *nr)
{
  tb_dumbbell d = {TB_EARTH_MU, radius_of(p), P(p, "J2"), TB_EARTH_RADIUS, P(p, "m1"), P(p, "m2"),
                   P(p, "EA"), P(p, "length")};
  tb_dumbbell_modes m;
  int s = tb_dumbbell_solve(&d, &m);
  if (s) return tb_analytic_strerror(s);
  scalar(r, nr, "n", m.n, "rad/s");
  scalar(r, nr, "K", m.K, "");
  scalar(r, nr, "finite_length", m.finite_length, "");
  scalar(r, nr, "stretched_length", m.stretched_length, "m");
  scalar(r, nr, "omega_libration", m.omega_libration, "rad/s");
  scalar(r, nr, "omega_longitudinal", m.omega_longitudinal, "rad/s");
  scalar(r, nr, "omega_out", m.omega_out, "rad/s");
  return NULL;
}

static const char *eval_j2(param *p, result *r, int *nr)
{
  const double R = radius_of(p);
  double n, wi, wo;
  int s = tb_j2_libration(TB_EARTH_MU, R, P(p, "J2"), TB_EARTH_RADIUS, &n, &wi, &wo);
  if (s) return tb_analytic_strerror(s);
  scalar(r, nr, "n", n, "rad/s");
  scalar(r, nr, "eps", P(p, "J2") * (TB_EARTH_RADIUS / R) * (TB_EARTH_RADIUS / R), "");
  scalar(r, nr, "omega_in", wi, "rad/s");
  scalar(r, nr, "omega_out", wo, "rad/s");
  return NULL;
}

static int modes_of(const param *p)
{
  double m = P(p, "modes");
  return (m >= 1 && m <= MAX_MODES && m == floor(m)) ? (int)m : -1;
}

static const char *eval_longitudinal(param *p, result *r, int *nr)
{
  const int m = modes_of(p);
  if (m < 0) return "modes must be an integer from 1 to 64";
  r[0] = (result){.name = "beta", .count = m, .unit = ""};
  r[1] = (result){.name = "omega", .count = m, .unit = "rad/s"};
  int s = tb_longitudinal_modes(P(p, "M1"), P(p, "M2"), P(p, "tether_mass"), P(p, "EA"), P(p, "length"), m,
                                r[0].v, r[1].v);
  if (s) return tb_analytic_strerror(s);
  *nr = 2;
  return NULL;
}

static const char *eval_lateral(param *p, result *r, int *nr)
{
  const int m = modes_of(p);
  if (m < 0) return "modes must be an integer from 1 to 64";
  const double n = tb_orbit_rate(TB_EARTH_MU, radius_of(p));
  if (given(p, "M1") || given(p, "M2")) {
    if (!given(p, "tension")) return "with M1 and M2, give the uniform tension (tension=N)";
    r[0] = (result){.name = "omega", .count = m, .unit = "rad/s"};
    int s = tb_lateral_modes_string(P(p, "M1"), P(p, "M2"), P(p, "tether_mass"), P(p, "length"),
                                    P(p, "tension"), m, r[0].v);
    if (s) return tb_analytic_strerror(s);
    *nr = 1;
    return NULL;
  }
  r[0] = (result){.name = "omega_in", .count = m, .unit = "rad/s"};
  r[1] = (result){.name = "omega_out", .count = m, .unit = "rad/s"};
  int s = tb_lateral_modes_free(n, m, r[0].v, r[1].v);
  if (s) return tb_analytic_strerror(s);
  *nr = 2;
  return NULL;
}

static const char *eval_chain(param *p, result *r, int *nr)
{
  const double b = P(p, "beads");
  if (!(b >= 1 && b <= MAX_MODES && b == floor(b))) return "beads must be an integer from 1 to 64";
  r[0] = (result){.name = "omega", .count = (int)b, .unit = "rad/s"};
  int s = tb_chain_modes((int)b, P(p, "k"), P(p, "m"), (int)P(p, "ends"), r[0].v);
  if (s) return tb_analytic_strerror(s);
  *nr = 1;
  return NULL;
}

#define ORBIT_KEYS                                                              \
  {"altitude", 300e3, "orbit altitude above Re, m", false},                     \
  {"radius", NAN, "orbit radius, m (instead of altitude)", false}

static const solution solutions[] = {
  {"libration", "rigid dumbbell libration, circular orbit: small-amplitude frequency, exact period",
   {ORBIT_KEYS, {"amplitude_deg", 0, "libration amplitude, deg (< 90)", false},
    {"plane", 0, "in | out", false}, {NULL, 0, NULL, false}}, eval_libration},
  {"elastic-dumbbell", "two masses on a massless elastic tether: exact linear modes, finite-length correction",
   {ORBIT_KEYS, {"m1", 1e5, "lower mass, kg", false}, {"m2", 500, "upper mass, kg", false},
    {"EA", 6.0e4, "axial stiffness, N", false}, {"length", 20e3, "unstretched length, m", false},
    {"J2", 0, "J2 (equatorial orbit); 0: spherical", false}, {NULL, 0, NULL, false}}, eval_dumbbell},
  {"j2-libration", "rigid dumbbell libration in an equatorial circular orbit with J2",
   {ORBIT_KEYS, {"J2", TB_EARTH_J2, "J2", false}, {NULL, 0, NULL, false}}, eval_j2},
  {"longitudinal-modes", "longitudinal modes of a massive tether between end masses",
   {{"M1", INFINITY, "lower end mass, kg (inf: fixed)", false}, {"M2", 10, "upper end mass, kg", false},
    {"tether_mass", 1, "tether mass, kg", false}, {"EA", 6.0e4, "axial stiffness, N", false},
    {"length", 20e3, "length, m", false}, {"modes", 3, "number of modes", false}, {NULL, 0, NULL, false}},
   eval_longitudinal},
  {"lateral-modes", "lateral modes of a free massive tether (Legendre), or of a string between end masses",
   {ORBIT_KEYS, {"tether_mass", 100, "tether mass, kg", false}, {"length", 20e3, "length, m", false},
    {"modes", 3, "number of modes", false}, {"M1", INFINITY, "lower end mass, kg (string case)", false},
    {"M2", INFINITY, "upper end mass, kg (string case)", false},
    {"tension", NAN, "uniform tension, N (string case)", false}, {NULL, 0, NULL, false}}, eval_lateral},
  {"chain-modes", "discrete chain of equal beads and springs (transverse: k = T/a)",
   {{"beads", 10, "number of beads", false}, {"k", 1, "spring stiffness, N/m", false},
    {"m", 1, "bead mass, kg", false}, {"ends", 0, "fixed-fixed | free-free", false}, {NULL, 0, NULL, false}},
   eval_chain},
};
static const int nsolutions = sizeof solutions / sizeof solutions[0];

static int parse_value(const char *key, const char *text, double *v)
{
  if (!strcmp(key, "plane")) {
    if (!strcmp(text, "in")) return *v = 0, 0;
    if (!strcmp(text, "out")) return *v = 1, 0;
    return -1;
  }
  if (!strcmp(key, "ends")) {
    if (!strcmp(text, "fixed-fixed")) return *v = TB_ENDS_FIXED_FIXED, 0;
    if (!strcmp(text, "free-free")) return *v = TB_ENDS_FREE_FREE, 0;
    return -1;
  }
  char *end;
  errno = 0;
  *v = strtod(text, &end);
  return (*text && !*end && errno != ERANGE && !isnan(*v)) ? 0 : -1;
}

void tb_analytic_list(FILE *f, bool as_json, void *json)
{
  for (int i = 0; i < nsolutions; i++) {
    const solution *s = &solutions[i];
    if (as_json) {
      tb_json *j = json;
      tb_json_object(j, NULL);
      tb_json_string(j, "name", s->name);
      tb_json_string(j, "summary", s->summary);
      tb_json_array(j, "keys");
      for (const param *p = s->params; p->key; p++) tb_json_string(j, NULL, p->key);
      tb_json_close_array(j);
      tb_json_close_object(j);
      continue;
    }
    fprintf(f, "  %-20s %s\n", s->name, s->summary);
    for (const param *p = s->params; p->key; p++) {
      if (!strcmp(p->key, "plane")) fprintf(f, "      %-16s %s (default in)\n", p->key, p->help);
      else if (!strcmp(p->key, "ends")) fprintf(f, "      %-16s %s (default fixed-fixed)\n", p->key, p->help);
      else if (isnan(p->value)) fprintf(f, "      %-16s %s\n", p->key, p->help);
      else fprintf(f, "      %-16s %s (default %g)\n", p->key, p->help, p->value);
    }
  }
}

int tb_analytic_command(int argc, char **argv, bool json)
{
  if (argc < 1) {
    fprintf(stderr, "tetherbench analytic: give a solution name (see 'tetherbench list')\n");
    return 2;
  }
  const solution *s = NULL;
  for (int i = 0; i < nsolutions; i++)
    if (!strcmp(argv[0], solutions[i].name)) s = &solutions[i];
  if (!s) {
    fprintf(stderr, "tetherbench analytic: unknown solution '%s' (see 'tetherbench list')\n", argv[0]);
    return 2;
  }
  param params[MAX_KEYS];
  memcpy(params, s->params, sizeof params);
  for (int a = 1; a < argc; a++) {
    const char *eq = strchr(argv[a], '=');
    param *p = NULL;
    for (param *q = params; eq && q->key; q++)
      if (strlen(q->key) == (size_t)(eq - argv[a]) && !strncmp(q->key, argv[a], (size_t)(eq - argv[a]))) p = q;
    if (!p) {
      fprintf(stderr, "tetherbench analytic %s: '%s' is not key=value with a key of this solution:\n", s->name,
              argv[a]);
      for (const param *q = params; q->key; q++) fprintf(stderr, "  %-16s %s\n", q->key, q->help);
      return 2;
    }
    if (parse_value(p->key, eq + 1, &p->value)) {
      fprintf(stderr, "tetherbench analytic %s: %s: bad value '%s' (%s)\n", s->name, p->key, eq + 1, p->help);
      return 2;
    }
    p->given = true;
  }
  if (given(params, "altitude") && given(params, "radius")) {
    fprintf(stderr, "tetherbench analytic %s: give altitude or radius, not both\n", s->name);
    return 2;
  }
  result r[8];
  int nr = 0;
  const char *msg = s->eval(params, r, &nr);
  if (msg) {
    fprintf(stderr, "tetherbench analytic %s: %s\n", s->name, msg);
    return 2;
  }
  if (json) {
    tb_json j;
    tb_json_begin(&j, stdout);
    tb_json_object(&j, NULL);
    tb_json_string(&j, "name", s->name);
    tb_json_object(&j, "params");
    for (const param *p = params; p->key; p++) {
      if (!strcmp(p->key, "radius") && !p->given) continue;
      if (!strcmp(p->key, "altitude") && given(params, "radius")) continue;
      if (!strcmp(p->key, "plane")) tb_json_string(&j, p->key, p->value ? "out" : "in");
      else if (!strcmp(p->key, "ends")) tb_json_string(&j, p->key, p->value ? "free-free" : "fixed-fixed");
      else tb_json_number(&j, p->key, p->value);
    }
    tb_json_close_object(&j);
    tb_json_object(&j, "results");
    for (int i = 0; i < nr; i++) {
      if (r[i].count == 1) {
        tb_json_number(&j, r[i].name, r[i].v[0]);
        continue;
      }
      tb_json_array(&j, r[i].name);
      for (int k = 0; k < r[i].count; k++) tb_json_number(&j, NULL, r[i].v[k]);
      tb_json_close_array(&j);
    }
    tb_json_close_object(&j);
    tb_json_close_object(&j);
    tb_json_end(&j);
    return 0;
  }
  printf("%s\n", s->name);
  for (int i = 0; i < nr; i++)
    for (int k = 0; k < r[i].count; k++) {
      char label[64];
      if (r[i].count == 1) snprintf(label, sizeof label, "%s", r[i].name);
      else snprintf(label, sizeof label, "%s[%d]", r[i].name, k + 1);
      printf("  %-20s %.15g %s\n", label, r[i].v[k], r[i].unit);
    }
  return 0;
}
