/* gravity.c - point-mass and zonal gravity, and its tidal differences. */
#include "tb_physics.h"

#include <complex.h>
#include <math.h>

/*
 * Zonal terms are written once, in complex arithmetic: with a zero imaginary
 * part they give the acceleration, and a complex step x + i h gives its exact
 * derivative Im(a(x + ih))/h with no subtraction, which the Jacobian needs.
 */
typedef double complex cplx;

/* Inline for the tidal acceleration, called once per body and evaluation
 * (the exported function is called through the PLT, even from here). */
static inline int has_zonal(const tb_gravity *g) { return g->J2 != 0.0 || g->J3 != 0.0 || g->J4 != 0.0; }

int tb_gravity_has_zonal(const tb_gravity *g) { return has_zonal(g); }

static const double *pole_of(const tb_gravity *g)
{
  static const double z_axis[3] = {0, 0, 1};
  return (g->pole[0] == 0 && g->pole[1] == 0 && g->pole[2] == 0) ? z_axis : g->pole;
}

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/* The zonal terms in vector form, a = A(s) r + B(s) p with p the pole and
 * z = r.p, s = z/r: the textbook component formulas rotated to any axis.
 * Written once for two types: real (the acceleration, on every right-hand
 * side: complex arithmetic there costs a third of the simulation, mostly in
 * libgcc's careful complex division) and complex (the complex step). */
#define ZONAL_ACCEL(NAME, T, SQRT)                                                    \
  static void NAME(const tb_gravity *g, const T r[3], T a[3])                         \
  {                                                                                   \
    const double *p = pole_of(g);                                                     \
    const T r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];                             \
    const T rn = SQRT(r2);                                                            \
    const T z = r[0] * p[0] + r[1] * p[1] + r[2] * p[2];                              \
    const T s2 = z * z / r2; /* sin^2 of latitude */                                  \
    const double mu = g->mu, Re = g->Re;                                              \
    T A = 0.0, B = 0.0;                                                               \
    if (g->J2 != 0.0) {                                                               \
      const T f = -1.5 * g->J2 * mu * Re * Re / (r2 * r2 * rn);                       \
      A += f * (1.0 - 5.0 * s2);                                                      \
      B += f * 2.0 * z;                                                               \
    }                                                                                 \
    if (g->J3 != 0.0) {                                                               \
      const T f = -2.5 * g->J3 * mu * Re * Re * Re / (r2 * r2 * r2 * rn);             \
      A += f * (3.0 * z - 7.0 * z * s2);                                              \
      B += f * (3.0 * z * z - 0.6 * r2);                                              \
    }                                                                                 \
    if (g->J4 != 0.0) {                                                               \
      const T f = 1.875 * g->J4 * mu * Re * Re * Re * Re / (r2 * r2 * r2 * rn);       \
      A += f * (1.0 - 14.0 * s2 + 21.0 * s2 * s2);                                    \
      B += f * z * (4.0 - 28.0 / 3.0 * s2);                                           \
    }                                                                                 \
    for (int i = 0; i < 3; i++) a[i] = A * r[i] + B * p[i];                           \
  }
ZONAL_ACCEL(zonal_accel_real, double, sqrt)
ZONAL_ACCEL(zonal_accel, cplx, csqrt)
#undef ZONAL_ACCEL

/* The zonal part of U alone: mu/r sum_n J_n (Re/r)^n P_n(s). */
static double zonal_potential(const tb_gravity *g, const double r[3])
{
  const double *p = pole_of(g);
  const double rn = sqrt(dot3(r, r));
  const double s = dot3(r, p) / rn, q = g->Re / rn;
  const double P2 = 0.5 * (3.0 * s * s - 1.0);
  const double P3 = 0.5 * (5.0 * s * s * s - 3.0 * s);
  const double P4 = 0.125 * (35.0 * s * s * s * s - 30.0 * s * s + 3.0);
  return g->mu / rn * (g->J2 * q * q * P2 + g->J3 * q * q * q * P3 + g->J4 * q * q * q * q * P4);
}

double tb_gravity_potential(const tb_gravity *g, const double r[3])
{
  return -g->mu / sqrt(dot3(r, r)) + (tb_gravity_has_zonal(g) ? zonal_potential(g, r) : 0.0);
}

void tb_gravity_acceleration(const tb_gravity *g, const double r[3], double a[3])
{
  const double r2 = dot3(r, r);
  const double f = -g->mu / (r2 * sqrt(r2));
  for (int i = 0; i < 3; i++) a[i] = f * r[i];
  if (tb_gravity_has_zonal(g)) {
    double az[3];
    zonal_accel_real(g, r, az);
    for (int i = 0; i < 3; i++) a[i] += az[i];
  }
}

void tb_gravity_tidal_prepare(const tb_gravity *g, const double R[3], tb_tidal_point *p)
{
  for (int i = 0; i < 3; i++) p->R[i] = R[i];
  p->R2 = dot3(R, R);
  p->Rn = sqrt(p->R2);
  p->inv_R3 = 1.0 / (p->R2 * p->Rn);
  p->zonal[0] = p->zonal[1] = p->zonal[2] = 0.0;
  if (has_zonal(g)) zonal_accel_real(g, R, p->zonal);
}

/* The zonal terms' part of tb_gravity_tidal_at, apart: the point mass's
 * path then needs no stack frame. Zonal terms are ~1e-3 of the central
 * term, so plain differencing keeps about 13 digits of their tidal part. */
static __attribute__((noinline)) void add_zonal_tidal(const tb_gravity *g, const tb_tidal_point *p, const double rr[3],
                                                      double a[3])
{
  double z[3];
  zonal_accel_real(g, rr, z);
  for (int i = 0; i < 3; i++) a[i] += z[i] - p->zonal[i];
}

void tb_gravity_tidal_at(const tb_gravity *g, const tb_tidal_point *p, const double d[3], double a[3])
{
  /*
   * Point mass, Encke's way: (R+d)/r^3 - R/R^3 = d/r^3 + R (R^3 - r^3)/(R^3 r^3),
   * with R^2 - r^2 = -(2 R.d + d.d) formed from d alone and
   * R^3 - r^3 = (R^2 - r^2)(R^2 + R r + r^2)/(R + r): no large terms cancel.
   * Formed in locals: a may alias p or g for all the compiler knows.
   */
  const double R0 = p->R[0], R1 = p->R[1], R2 = p->R[2], d0 = d[0], d1 = d[1], d2 = d[2];
  const double rr[3] = {R0 + d0, R1 + d1, R2 + d2};
  const double r2 = rr[0] * rr[0] + rr[1] * rr[1] + rr[2] * rr[2], rn = sqrt(r2);
  const double dR2 = -(2.0 * (R0 * d0 + R1 * d1 + R2 * d2) + (d0 * d0 + d1 * d1 + d2 * d2)); /* R^2 - r^2 */
  const double dR3 = dR2 * (p->R2 + p->Rn * rn + r2) / (p->Rn + rn);
  const double inv_r3 = 1.0 / (r2 * rn), k = dR3 * p->inv_R3, f = -g->mu * inv_r3;
  a[0] = f * (d0 + R0 * k), a[1] = f * (d1 + R1 * k), a[2] = f * (d2 + R2 * k);
  if (has_zonal(g)) add_zonal_tidal(g, p, rr, a);
}

void tb_gravity_tidal(const tb_gravity *g, const double R[3], const double d[3], double a[3])
{
  tb_tidal_point p;
  tb_gravity_tidal_prepare(g, R, &p);
  tb_gravity_tidal_at(g, &p, d, a);
}

double tb_gravity_tidal_potential(const tb_gravity *g, const double R[3], const double d[3])
{
  /*
   * Point mass: -mu (1/r - 1/R) - mu R.d / R^3 with r = |R + d|. With
   * R - r = -(2 R.d + d.d)/(R + r) the first-order parts cancel symbolically:
   *   mu [ d.d / (r R (R + r)) - (R.d) (2 R.d + d.d) (2R + r) / (r R^3 (R + r)^2) ],
   * every term second order in d.
   */
  double rr[3];
  for (int i = 0; i < 3; i++) rr[i] = R[i] + d[i];
  const double Rn = sqrt(dot3(R, R)), rn = sqrt(dot3(rr, rr));
  const double Rd = dot3(R, d), dd = dot3(d, d), s = Rn + rn;
  double u = g->mu * (dd / (rn * Rn * s) - Rd * (2.0 * Rd + dd) * (2.0 * Rn + rn) / (rn * Rn * Rn * Rn * s * s));
  if (tb_gravity_has_zonal(g)) {
    /* Direct differences, as for the acceleration (~1e-3 of the central term). */
    double a0[3];
    zonal_accel_real(g, R, a0);
    u += zonal_potential(g, rr) - zonal_potential(g, R) + dot3(a0, d);
  }
  return u;
}

void tb_gravity_gradient(const tb_gravity *g, const double r[3], double G[9])
{
  const double r2 = dot3(r, r);
  const double rn = sqrt(r2);
  const double f = g->mu / (r2 * rn);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) G[3 * i + j] = f * (3.0 * r[i] * r[j] / r2 - (i == j ? 1.0 : 0.0));
  if (tb_gravity_has_zonal(g)) {
    const double h = 1e-20 * rn; /* complex step: any tiny h is exact */
    for (int j = 0; j < 3; j++) {
      cplx rc[3] = {r[0], r[1], r[2]}, ac[3];
      rc[j] += I * h;
      zonal_accel(g, rc, ac);
      for (int i = 0; i < 3; i++) G[3 * i + j] += cimag(ac[i]) / h;
    }
  }
}
