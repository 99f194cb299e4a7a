/*
 * database.c - the data base of standard orbits and systems
 * (testcases/database.yaml, compiled in; docs/cases.md, "The data base"):
 * the handle, look-ups by name, and the derived quantities of a system on
 * an orbit, from tetherbench::analytic where it has them. case.c parses the
 * file (the case files' reader and rules) and resolves cases' references.
 */
#include "verify_impl.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tb_analytic.h"

tb_database *tb_database_create(void) { return calloc(1, sizeof(tb_database)); }

void tb_database_free(tb_database *db) { free(db); }

const char *tb_database_error(const tb_database *db) { return db ? db->error : "no data base (NULL)"; }

const char *tb_database_builtin_text(void) { return tb_builtin_database; }

int tb_database_load(tb_database *db)
{
  if (!db) return TB_VERIFY_EINVAL;
  return tb_database_parse(db, "testcases/database.yaml", tb_builtin_database, strlen(tb_builtin_database));
}

int tb_database_orbit_count(const tb_database *db) { return db && db->loaded ? db->norbits : 0; }

const tb_database_orbit *tb_database_orbit_at(const tb_database *db, int index)
{
  return db && db->loaded && index >= 0 && index < db->norbits ? &db->orbits[index] : NULL;
}

/* Also used while the file is being read (loaded still false). */
const tb_database_orbit *tb_database_find_orbit(const tb_database *db, const char *name)
{
  if (!db || !name) return NULL;
  for (int i = 0; i < db->norbits; i++)
    if (!strcmp(db->orbits[i].name, name)) return &db->orbits[i];
  return NULL;
}

int tb_database_system_count(const tb_database *db) { return db && db->loaded ? db->nsystems : 0; }

const tb_database_system *tb_database_system_at(const tb_database *db, int index)
{
  return db && db->loaded && index >= 0 && index < db->nsystems ? &db->systems[index] : NULL;
}

const tb_database_system *tb_database_find_system(const tb_database *db, const char *name)
{
  if (!db || !name) return NULL;
  for (int i = 0; i < db->nsystems; i++)
    if (!strcmp(db->systems[i].name, name)) return &db->systems[i];
  return NULL;
}

void tb_database_names(const tb_database *db, char *out, size_t length)
{
  if (!out || !length) return;
  *out = 0;
  if (!db) return;
  for (int i = 0; i < db->norbits + db->nsystems; i++) {
    const char *name = i < db->norbits ? db->orbits[i].name : db->systems[i - db->norbits].name;
    strncat(out, i ? ", " : "", length - strlen(out) - 1);
    strncat(out, name, length - strlen(out) - 1);
  }
}

__attribute__((format(printf, 2, 3))) static int db_fail(tb_database *db, const char *fmt, ...)
{
  char raw[sizeof db->error];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(raw, sizeof raw, fmt, ap);
  va_end(ap);
  tb_sanitize(db->error, sizeof db->error, raw);
  return TB_VERIFY_EINVAL;
}

/*
 * The tether on the local vertical with its mass, tidal load 3 n^2 x per
 * unit mass at x above the CM (the first-order gravity gradient, lengths
 * unstretched): the lower body m1 at -x1, the upper m2 at x2 = L - x1, the
 * line density lambda = m_t / L. The CM fixes
 * x1 = L (m2 + m_t/2) / (m1 + m2 + m_t); the tension at x in (0, x2) is
 * T(x) = 3 n^2 [m2 x2 + lambda (x2^2 - x^2)/2], the largest at the CM, and
 * below it the same with m1, x1; the stretch is the integral of T/EA.
 * With m_t = 0 these are 3 n^2 L m_r and 3 n^2 L^2 m_r / EA.
 */
static void massive_vertical(double n, double m1, double m2, double mt, double L, double EA,
                             tb_database_derived *d)
{
  const double lambda = mt / L, x1 = L * (m2 + 0.5 * mt) / (m1 + m2 + mt), x2 = L - x1, g = 3 * n * n;
  d->tension_upper = g * m2 * x2;
  d->tension_lower = g * m1 * x1;
  d->tension_massive = g * (m2 * x2 + 0.5 * lambda * x2 * x2);
  d->stretch_massive = g * (m2 * x2 * x2 + lambda * x2 * x2 * x2 / 3 + m1 * x1 * x1 + lambda * x1 * x1 * x1 / 3) / EA;
}

/*
 * A chain of massless segments on the local vertical, rigid at its
 * unstretched lengths (bodies at x_0 = 0, x_k = x_{k-1} + l_k): the tension
 * of segment k holds the bodies above it against the tidal pull 3 n^2 (x -
 * x_cm), T_k = 3 n^2 sum_{j > k} m_j (x_j - x_cm), the strain T_k / EA_k.
 * The stretch moves the bodies by about the strain (7e-3 for the elevator
 * system): these estimate the simulator's relative equilibrium to that.
 */
static int derive_chain(tb_database *db, const tb_database_system *s, const tb_database_orbit *o,
                        tb_database_derived *out)
{
  const double mu = o->gravity.mu, R = o->radius, a = R / (1 - o->eccentricity);
  out->n = tb_orbit_rate(mu, R);
  out->period = 2 * M_PI * sqrt(a * a * a / mu);
  /* the dumbbell's quantities do not apply */
  out->reduced_mass = out->area = out->linear_density = out->material_density = out->modulus = NAN;
  out->tension = out->stretch = out->strain = out->tension_massive = out->tension_upper = out->tension_lower = NAN;
  out->stretch_massive = out->K = out->stretched_length = out->omega_in = out->omega_out = NAN;
  out->omega_libration = out->omega_out_finite = out->omega_bobbing = out->bobbing_period = NAN;
  out->omega_longitudinal = out->omega_longitudinal_massive = NAN;
  double x[TB_CASE_MAX_BODIES], M = 0, cm = 0;
  x[0] = 0;
  for (int k = 0; k < s->nsegments; k++) x[k + 1] = x[k] + s->segments[k].length;
  for (int i = 0; i < s->nbodies; i++) M += s->bodies[i].mass, cm += s->bodies[i].mass * x[i];
  cm /= M;
  const double g = 3 * out->n * out->n;
  out->nsegments = s->nsegments;
  for (int k = 0; k < s->nsegments; k++) {
    double T = 0;
    for (int j = k + 1; j < s->nbodies; j++) T += g * s->bodies[j].mass * (x[j] - cm);
    const double area = M_PI * s->diameters[k] * s->diameters[k] / 4;
    out->segments[k].area = area;
    out->segments[k].linear_density = s->segments[k].mass / s->segments[k].length;
    out->segments[k].modulus = s->segments[k].EA / area;
    out->segments[k].tension = T;
    out->segments[k].strain = T / s->segments[k].EA;
  }
  db->error[0] = 0;
  return TB_VERIFY_OK;
}

int tb_database_derive(tb_database *db, const char *system, const char *orbit, tb_database_derived *out)
{
  if (!db) return TB_VERIFY_EINVAL;
  if (!system || !out) return db_fail(db, "tb_database_derive: NULL argument");
  if (!db->loaded) return db_fail(db, "no data base loaded");
  const tb_database_system *s = tb_database_find_system(db, system);
  char known[512];
  if (!s) {
    tb_database_names(db, known, sizeof known);
    return db_fail(db, "'%s' is not a system of the data base (known: %s)", system, known);
  }
  const tb_database_orbit *o = tb_database_find_orbit(db, orbit ? orbit : s->orbit);
  if (!o) {
    tb_database_names(db, known, sizeof known);
    return db_fail(db, "'%s' is not an orbit of the data base (known: %s)", orbit ? orbit : s->orbit, known);
  }
  memset(out, 0, sizeof *out);
  if (s->nsegments > 1) return derive_chain(db, s, o, out);
  out->nsegments = 1;
  const double m1 = s->bodies[0].mass, m2 = s->bodies[1].mass, L = s->tether.length, EA = s->tether.EA;
  const double mt = s->tether.mass, mu = o->gravity.mu, R = o->radius;
  const double a = R / (1 - o->eccentricity);
  out->n = tb_orbit_rate(mu, R);
  out->period = 2 * M_PI * sqrt(a * a * a / mu);
  out->reduced_mass = m1 * m2 / (m1 + m2);
  out->area = M_PI * s->diameter * s->diameter / 4;
  out->linear_density = mt / L;
  out->material_density = mt / (L * out->area);
  out->modulus = EA / out->area;
  const double n = out->n;
  out->tension = 3 * n * n * L * out->reduced_mass;
  out->strain = out->tension / EA;
  out->stretch = out->strain * L;
  massive_vertical(n, m1, m2, mt, L, EA, out);
  out->omega_in = tb_libration_omega_in(n);
  out->omega_out = tb_libration_omega_out(n);
  out->omega_bobbing = sqrt(EA / (L * out->reduced_mass));
  out->bobbing_period = 2 * M_PI / out->omega_bobbing;
  /* the elastic dumbbell: spherical gravity (its J2 is an equatorial orbit's) */
  const tb_dumbbell d = {.mu = mu, .radius = R, .J2 = 0, .Re = o->gravity.Re, .m1 = m1, .m2 = m2, .EA = EA, .length = L};
  tb_dumbbell_modes dm;
  int st = tb_dumbbell_solve(&d, &dm);
  if (st) return db_fail(db, "%s on %s: elastic-dumbbell: %s", s->name, o->name, tb_analytic_strerror(st));
  out->K = dm.K;
  out->stretched_length = dm.stretched_length;
  out->omega_libration = dm.omega_libration;
  out->omega_out_finite = dm.omega_out;
  out->omega_longitudinal = dm.omega_longitudinal;
  out->omega_longitudinal_massive = NAN;
  if (mt > 0) {
    st = tb_longitudinal_modes(m1, m2, mt, EA, L, 1, NULL, &out->omega_longitudinal_massive);
    if (st) return db_fail(db, "%s: longitudinal-modes: %s", s->name, tb_analytic_strerror(st));
  }
  db->error[0] = 0;
  return TB_VERIFY_OK;
}
