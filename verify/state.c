/*
 * state.c - the measures that read a record's whole state: distance from the
 * invariant plane, and the drifts of energy, axial angular momentum and the
 * Jacobi integral (docs/analytic/conservation.md).
 *
 * Scale. Drifts are divided by the tether system's own scale, never by the
 * orbit's: S = n^2 I0 for energies (I0 = sum m |rho_i(0)|^2 about the CM, n
 * the CM's initial angular rate: twice the kinetic energy of the system's
 * rotation with the orbital frame) and n I0 for angular momentum. The
 * orbit's energy is ~(R/L)^2 (M/m_r) times larger (4e7 for a TSS-like
 * system), so a relative drift of the total would hide any error of the
 * tether's own dynamics.
 *
 * Precision. A record holds the CM in inertial coordinates (6.7e6 m) and the
 * bodies relative to it, so every quantity is split into a CM part and a
 * relative part, each formed without cancelling large numbers:
 *   - E = M (V^2/2 + U(R)) + E_rel, E_rel the bodies' kinetic energy about
 *     their mass centre, their tidal potential U(R + rho) - U(R) - grad U.rho
 *     and the elastic energy. The CM's energy changes only by the work of the
 *     tidal force on it, dE_cm/dt = V.F_t with F_t = sum m_i [g(R + rho_i) -
 *     g(R)] (tensions cancel), so E_rel(t) + W(t), W = int V.F_t dt, is the
 *     total energy without the orbit's integration error (a standard
 *     simulator at rtol 1e-12 has ~1e-4 S of that: the orbit's energy is
 *     ~4e7 S). The same for Hz with the torque (R x F_t).z. Offsets are taken
 *     from the bodies' own mass centre, so the rounding of the record's CM
 *     (1e-9 m at 6.7e6 m) adds no first-order tidal force.
 *   - J = E - n z.H needs no such split: it is stationary with respect to
 *     the CM's state on a circular orbit, so with u = V - n z x R and
 *     Phi(R) = U(R) - n^2 |z x R|^2 / 2 its CM part M (u^2/2 + Phi(R)) is
 *     evaluated as differences from row 0 that are small by construction.
 *   W is integrated by the local degree-5 polynomial through the six samples
 *   around each interval (GSL polynomial interpolation), sixth order in the
 *   sample interval.
 */
#include "verify_impl.h"
#include "record.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static double dot(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void cross(const double *a, const double *b, double *o)
{
  o[0] = a[1] * b[2] - a[2] * b[1];
  o[1] = a[2] * b[0] - a[0] * b[2];
  o[2] = a[0] * b[1] - a[1] * b[0];
}

const char *tb_record_at(const tb_table *t, size_t line, char *buf, size_t n)
{
  if (line) snprintf(buf, n, "%s:%zu", tb_table_name(t), line);
  else snprintf(buf, n, "%s", tb_table_name(t));
  return buf;
}

static int record_fail(tb_record *r, size_t row, const char *column, const char *what)
{
  char at[600];
  snprintf(r->why, sizeof r->why, "%s: %s: %s", tb_record_at(r->table, tb_table_row_line(r->table, row), at, sizeof at),
           column, what);
  return -1;
}

int tb_record_state_columns(tb_record *r, bool lengths)
{
  static const char *cmq[6] = {"rx", "ry", "rz", "vx", "vy", "vz"};
  static const char *bq[6] = {"x", "y", "z", "vx", "vy", "vz"};
  const tb_case_spec *c = r->spec;
  char name[3 * TB_NAME_MAX];
  for (int j = 0; j < 6; j++) {
    snprintf(name, sizeof name, "cm.%s", cmq[j]);
    if (!(r->cm[j] = tb_table_column(r->table, name))) goto missing;
  }
  for (int i = 0; i < c->nbodies; i++)
    for (int j = 0; j < 6; j++) {
      snprintf(name, sizeof name, "%s.%s", c->bodies[i].name, bq[j]);
      if (!(r->b[i][j] = tb_table_column(r->table, name))) goto missing;
    }
  for (int k = 0; lengths && k < c->nsegments; k++) {
    snprintf(name, sizeof name, "%s.length", c->segments[k].name);
    if (!(r->len[k] = tb_table_column(r->table, name))) goto missing;
    r->damper[k] = NULL;
    if (c->segments[k].damper_stiffness > 0) {
      snprintf(name, sizeof name, "%s.damper_force", c->segments[k].name);
      if (!(r->damper[k] = tb_table_column(r->table, name))) goto missing;
    }
  }
  /* Every row must define an orbital frame: the CM's position and velocity
   * not parallel (a zero velocity used to give NaN axes that a maximum
   * silently dropped). */
  for (size_t k = 0; k < r->rows; k++) {
    const double R[3] = {r->cm[0][k], r->cm[1][k], r->cm[2][k]}, V[3] = {r->cm[3][k], r->cm[4][k], r->cm[5][k]};
    double h[3];
    cross(R, V, h);
    const double hn = sqrt(dot(h, h)), scale = sqrt(dot(R, R) * dot(V, V));
    if (!(hn > 1e-9 * scale) || !(scale > 0))
      return record_fail(r, k, "cm.vx",
                         "the CM's velocity is zero or along its position: the orbital frame is undefined");
  }
  return 0;
missing: {
  char at[600];
  snprintf(r->why, sizeof r->why, "%s: %s: column missing from the header (the case's state checks need cm.*, every "
           "body's x..vz, each segment's length and each damper's force)", tb_record_at(r->table, tb_table_header_line(r->table), at, sizeof at),
           name);
  return -1;
}
}

/* The CM's state and every body's offset and velocity offset on inertial
 * axes, row k. */
static void row_state(const tb_record *r, size_t k, double R[3], double V[3], double rho[][3], double nu[][3])
{
  double ex[3], ey[3], ez[3];
  for (int j = 0; j < 3; j++) {
    R[j] = r->cm[j][k];
    V[j] = r->cm[3 + j][k];
  }
  const double rn = sqrt(dot(R, R));
  for (int j = 0; j < 3; j++) ex[j] = R[j] / rn;
  cross(R, V, ez);
  const double h = sqrt(dot(ez, ez));
  for (int j = 0; j < 3; j++) ez[j] /= h;
  cross(ez, ex, ey);
  for (int i = 0; i < r->spec->nbodies; i++)
    for (int j = 0; j < 3; j++) {
      rho[i][j] = r->b[i][0][k] * ex[j] + r->b[i][1][k] * ey[j] + r->b[i][2][k] * ez[j];
      nu[i][j] = r->b[i][3][k] * ex[j] + r->b[i][4][k] * ey[j] + r->b[i][5][k] * ez[j];
    }
}

/* The invariant plane's normal: the planet's axis when the field is zonal
 * (equatorial orbits only reach the measures), else the CM's initial orbit
 * normal. */
static void invariant_axis(const tb_record *r, double z[3])
{
  const tb_gravity *g = &r->spec->gravity;
  if (g->J2 != 0 || g->J3 != 0 || g->J4 != 0) {
    z[0] = z[1] = 0;
    z[2] = 1;
    return;
  }
  const double R[3] = {r->cm[0][0], r->cm[1][0], r->cm[2][0]}, V[3] = {r->cm[3][0], r->cm[4][0], r->cm[5][0]};
  cross(R, V, z);
  const double h = sqrt(dot(z, z));
  for (int j = 0; j < 3; j++) z[j] /= h;
}

double tb_record_max_out_of_plane(const tb_record *r, double *L0_out)
{
  const int nb = r->spec->nbodies, last = nb - 1;
  double z[3];
  invariant_axis(r, z);
  double R[3], V[3], rho[TB_CASE_MAX_BODIES][3], nu[TB_CASE_MAX_BODIES][3];
  row_state(r, 0, R, V, rho, nu);
  double d0[3] = {rho[last][0] - rho[0][0], rho[last][1] - rho[0][1], rho[last][2] - rho[0][2]};
  const double L0 = sqrt(dot(d0, d0));
  if (L0_out) *L0_out = L0;
  double worst = 0;
  for (size_t k = 0; k < r->rows; k++) {
    row_state(r, k, R, V, rho, nu);
    const double hcm = dot(R, z);
    for (int i = 0; i < nb; i++) {
      const double d = fabs(hcm + dot(rho[i], z)) / L0;
      /* NaN must not vanish in the maximum */
      worst = isnan(d) || isnan(worst) ? NAN : fmax(worst, d);
    }
  }
  return worst;
}

/* ---- energies ---- */

typedef struct {
  double E_rel;   /* relative-motion energy, cross terms and elastic energy included */
  double H_rel;   /* its angular momentum about the planet's axis (inertial z) */
  double P_tidal; /* V.F_t: power of the tidal force on the CM */
  double T_tidal; /* (R x F_t).z: its torque about the axis */
} row_energy;

/* A series damper's unit deformation z = F/kd at row k (its spring force F
 * the record's S.damper_force), 0 otherwise: the tether's own length is
 * l - z. */
static double series_deformation(const tb_record *r, int s, size_t k)
{
  const tb_case_segment *g = &r->spec->segments[s];
  return r->damper[s] && g->damper_series ? r->damper[s][k] / g->damper_stiffness : 0.0;
}

static void energy_of_row(const tb_record *r, size_t k, row_energy *out)
{
  const tb_case_spec *c = r->spec;
  const tb_gravity *g = &c->gravity;
  double R[3], V[3], rho[TB_CASE_MAX_BODIES][3], nu[TB_CASE_MAX_BODIES][3];
  row_state(r, k, R, V, rho, nu);
  /* Offsets from the bodies' own mass centre: the record's CM carries the
   * rounding of 6.7e6 m coordinates (1e-9 m), and taken as the centre it
   * would put a first-order term G P into the tidal force, whose power with
   * V = 7.7 km/s is noise (4e-8 of the tether scale for a standard
   * simulator). About the mass centre the tidal force is second order. */
  double M = 0, P[3] = {0, 0, 0}, Q[3] = {0, 0, 0};
  for (int i = 0; i < c->nbodies; i++) {
    const double m = c->bodies[i].mass;
    M += m;
    for (int j = 0; j < 3; j++) P[j] += m * rho[i][j], Q[j] += m * nu[i][j];
  }
  for (int i = 0; i < c->nbodies; i++)
    for (int j = 0; j < 3; j++) rho[i][j] -= P[j] / M, nu[i][j] -= Q[j] / M;
  double F[3] = {0, 0, 0}, L[3] = {0, 0, 0}, E = 0;
  for (int i = 0; i < c->nbodies; i++) {
    const double m = c->bodies[i].mass;
    double a[3], h[3];
    tb_gravity_tidal(g, R, rho[i], a);
    cross(rho[i], nu[i], h);
    E += m * (0.5 * dot(nu[i], nu[i]) + tb_gravity_tidal_potential(g, R, rho[i]));
    for (int j = 0; j < 3; j++) {
      F[j] += m * a[j];
      L[j] += m * h[j];
    }
  }
  for (int s = 0; s < c->nsegments; s++) {
    const double l0 = c->segments[s].length, l = r->len[s][k] - series_deformation(r, s, k);
    if (l > l0) E += 0.5 * c->segments[s].EA / l0 * (l - l0) * (l - l0);
    /* the damper's spring: F^2 / (2 kd) (its dashpot only dissipates) */
    if (r->damper[s]) E += 0.5 * r->damper[s][k] * r->damper[s][k] / c->segments[s].damper_stiffness;
  }
  double RF[3];
  cross(R, F, RF);
  out->E_rel = E;
  out->H_rel = L[2];
  out->P_tidal = dot(V, F);
  out->T_tidal = RF[2];
}

/* Cumulative integral W[k] = int_{t0}^{t_k} f dt of samples f at t: on each
 * interval, the degree-5 polynomial through the six samples around it. */
static int cumulative_integral(const double *t, const double *f, size_t n, double *W)
{
  enum { P = 6 };
  W[0] = 0;
  if (n < P) {
    for (size_t k = 1; k < n; k++) W[k] = W[k - 1] + 0.5 * (f[k] + f[k - 1]) * (t[k] - t[k - 1]);
    return 0;
  }
  gsl_interp *in = gsl_interp_alloc(gsl_interp_polynomial, P);
  gsl_interp_accel *acc = gsl_interp_accel_alloc();
  if (!in || !acc) {
    gsl_interp_free(in);
    gsl_interp_accel_free(acc);
    return -1;
  }
  for (size_t k = 0; k + 1 < n; k++) {
    size_t lo = k >= P / 2 - 1 ? k - (P / 2 - 1) : 0;
    if (lo + P > n) lo = n - P;
    /* abscissae local to the interval: GSL integrates the interpolating
     * polynomial through its power form, which about t = 0 would cancel
     * terms of size t^5 (1e23 at t = 5e4 s) */
    double x[P];
    for (int j = 0; j < P; j++) x[j] = t[lo + j] - t[k];
    gsl_interp_init(in, x, f + lo, P);
    double part = 0;
    gsl_interp_accel_reset(acc);
    if (gsl_interp_eval_integ_e(in, x, f + lo, 0.0, t[k + 1] - t[k], acc, &part)) part = NAN;
    W[k + 1] = W[k] + part;
  }
  gsl_interp_free(in);
  gsl_interp_accel_free(acc);
  return 0;
}

double tb_record_scale(const tb_record *r, double *rate)
{
  double R[3], V[3], rho[TB_CASE_MAX_BODIES][3], nu[TB_CASE_MAX_BODIES][3], h[3];
  row_state(r, 0, R, V, rho, nu);
  cross(R, V, h);
  const double n = sqrt(dot(h, h)) / dot(R, R);
  double I0 = 0;
  for (int i = 0; i < r->spec->nbodies; i++) I0 += r->spec->bodies[i].mass * dot(rho[i], rho[i]);
  if (rate) *rate = n;
  return n * n * I0;
}

/* Jacobi integral of row k less that of row 0, formed from small
 * differences (see the file's comment). z the axis, n the rate about it. */
static double jacobi_change(const tb_record *r, size_t k, const double z[3], double n, double *J0_rel)
{
  const tb_case_spec *c = r->spec;
  const tb_gravity *g = &c->gravity;
  double R[3], V[3], rho[TB_CASE_MAX_BODIES][3], nu[TB_CASE_MAX_BODIES][3];
  double R0[3], V0[3], rho0[TB_CASE_MAX_BODIES][3], nu0[TB_CASE_MAX_BODIES][3];
  row_state(r, k, R, V, rho, nu);
  row_state(r, 0, R0, V0, rho0, nu0);
  double M = 0;
  for (int i = 0; i < c->nbodies; i++) M += c->bodies[i].mass;
  /* relative part of row k (row 0's is computed once by the caller) */
  double zR[3], u[3], gR[3], P[3] = {0, 0, 0}, Q[3] = {0, 0, 0}, Jr = 0;
  cross(z, R, zR);
  for (int j = 0; j < 3; j++) u[j] = V[j] - n * zR[j];
  tb_gravity_acceleration(g, R, gR);
  for (int i = 0; i < c->nbodies; i++) {
    const double m = c->bodies[i].mass;
    double zr[3], w[3];
    cross(z, rho[i], zr);
    for (int j = 0; j < 3; j++) w[j] = nu[i][j] - n * zr[j];
    Jr += m * (0.5 * dot(w, w) - 0.5 * n * n * dot(zr, zr) + tb_gravity_tidal_potential(g, R, rho[i]));
    for (int j = 0; j < 3; j++) {
      P[j] += m * rho[i][j];
      Q[j] += m * nu[i][j];
    }
  }
  for (int s = 0; s < c->nsegments; s++) {
    const double l0 = c->segments[s].length, l = r->len[s][k] - series_deformation(r, s, k);
    if (l > l0) Jr += 0.5 * c->segments[s].EA / l0 * (l - l0) * (l - l0);
    if (r->damper[s]) Jr += 0.5 * r->damper[s][k] * r->damper[s][k] / c->segments[s].damper_stiffness;
  }
  double zP[3], q[3];
  cross(z, P, zP);
  for (int j = 0; j < 3; j++) q[j] = Q[j] - n * zP[j];
  Jr += dot(u, q) - n * n * dot(zR, zP) - dot(gR, P);
  if (k == 0) {
    *J0_rel = Jr;
    return 0;
  }
  /* CM part: M [(u^2 - u0^2)/2 + Phi(R) - Phi(R0)] */
  double zR0[3], u0[3];
  cross(z, R0, zR0);
  for (int j = 0; j < 3; j++) u0[j] = V0[j] - n * zR0[j];
  const double rr = sqrt(dot(R, R)), r0 = sqrt(dot(R0, R0)), zz = dot(z, R), zz0 = dot(z, R0);
  /* point mass: U = -mu/r, |z x R|^2 = r^2 - (z.R)^2 */
  double dPhi = (rr - r0) * (g->mu / (rr * r0) - 0.5 * n * n * (rr + r0)) + 0.5 * n * n * (zz - zz0) * (zz + zz0);
  if (g->J2 != 0 || g->J3 != 0 || g->J4 != 0) {
    const tb_gravity pm = {g->mu, g->Re, 0, 0, 0, {0, 0, 0}};
    dPhi += (tb_gravity_potential(g, R) - tb_gravity_potential(&pm, R)) -
            (tb_gravity_potential(g, R0) - tb_gravity_potential(&pm, R0));
  }
  return M * (0.5 * (dot(u, u) - dot(u0, u0)) + dPhi) + (Jr - *J0_rel);
}

int tb_record_drift(tb_record *r, tb_measure measure, double *value)
{
  const size_t n = r->rows;
  double rate;
  const double S = tb_record_scale(r, &rate);
  if (!(S > 0) || !isfinite(S)) {
    snprintf(r->why, sizeof r->why, "%s: the bodies' initial offsets from the CM are zero: no tether scale to measure "
             "drifts by", tb_table_name(r->table));
    return -1;
  }
  if (measure == TB_MEASURE_JACOBI_DRIFT) {
    double z[3], R0[3] = {r->cm[0][0], r->cm[1][0], r->cm[2][0]}, V0[3] = {r->cm[3][0], r->cm[4][0], r->cm[5][0]};
    double h[3], zR[3];
    invariant_axis(r, z);
    cross(R0, V0, h);
    cross(z, R0, zR);
    /* the CM's initial rate about the axis */
    const double nz = dot(h, z) / dot(zR, zR);
    double J0 = 0, worst = 0;
    jacobi_change(r, 0, z, nz, &J0);
    for (size_t k = 1; k < n; k++) {
      const double d = fabs(jacobi_change(r, k, z, nz, &J0)) / S;
      worst = isnan(d) || isnan(worst) ? NAN : fmax(worst, d);
    }
    *value = worst;
    return 0;
  }
  row_energy *e = malloc(n * sizeof *e);
  double *f = malloc(n * sizeof *f), *W = malloc(n * sizeof *W);
  const double *t = tb_table_column(r->table, "t");
  if (!e || !f || !W) {
    free(e), free(f), free(W);
    snprintf(r->why, sizeof r->why, "out of memory");
    return -1;
  }
  for (size_t k = 0; k < n; k++) energy_of_row(r, k, &e[k]);
  const bool momentum = measure == TB_MEASURE_AXIAL_MOMENTUM_DRIFT;
  for (size_t k = 0; k < n; k++) f[k] = momentum ? e[k].T_tidal : e[k].P_tidal;
  int status = cumulative_integral(t, f, n, W);
  double worst = 0;
  const double scale = momentum ? S / rate : S;
  const double start = momentum ? e[0].H_rel : e[0].E_rel;
  /* The rise is measured from the lowest energy so far, not the previous row:
     a slow energy source then shows once it outruns the dissipation over any
     stretch of the run, not only within one output interval. */
  double lowest = start;
  for (size_t k = 1; status == 0 && k < n; k++) {
    const double now = (momentum ? e[k].H_rel : e[k].E_rel) + W[k];
    double d;
    if (measure == TB_MEASURE_ENERGY_INCREASE) {
      d = fmax(0.0, (now - lowest) / scale);
      lowest = fmin(lowest, now);
    } else d = fabs(now - start) / scale;
    worst = isnan(d) || isnan(worst) ? NAN : fmax(worst, d);
  }
  free(e), free(f), free(W);
  if (status) {
    snprintf(r->why, sizeof r->why, "out of memory");
    return -1;
  }
  *value = worst;
  return 0;
}
