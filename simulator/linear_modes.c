/*
 * Exact modes of the linearised bead model (docs/analytic/bead-model-modes.md).
 *
 * The relative equilibrium: the chain on the local vertical (the x axis of
 * the computation frame), body i at r_i* = (R + x_i, 0, 0) with x_i its
 * offset from the CM (or from the infinite mass), every body on a circular
 * orbit of rate n about the planet's centre. In the frame turning at n about
 * z through the planet's centre each body obeys
 *   r'' = -2 n z x r' + n^2 (x, y, 0) + g(r) + F(r) / m,
 * and a perturbation q_i of body i
 *   q_i'' = C q_i' + [n^2 diag(1, 1, 0) + G(r_i*)] q_i + (1/m_i) sum_j dF_i/dr_j q_j,
 * C q' = -2 n z x q' = (2 n q'_y, -2 n q'_x, 0), G the exact gravity gradient
 * (zonal terms included), dF/dr the segment stiffness K_r at equilibrium.
 * Infinite masses are held at q = 0 (they stay on their circular orbit):
 * their rows and columns are dropped. Damping is ignored: these are the modes
 * of the undamped model (at equilibrium the segments do not move, so the
 * damper adds no stiffness, only the velocity term that is left out).
 *
 * The spectrum contains the orbital modes of the whole system besides the
 * tether's own: the in-plane epicycle (n for a point mass in a Kepler field;
 * kappa with J2) and the out-of-plane orbit tilt (n; nu with J2). Without an
 * infinite mass the system also has a double zero root (a Jordan block: the
 * along-track shift of the whole chain, and the drift of a slightly higher or
 * lower orbit). A defective zero splits into +-sqrt(round-off) under dgeev,
 * which could pass for a slow mode or a slow instability; the exact null
 * vector (the along-track rotation of the chain about the planet's centre) is
 * therefore deflated first (Brauer: A + V c^T has the spectrum of A with one
 * zero moved to c^T V = -n), which leaves the other zero simple, hence real
 * and at round-off, where it is skipped with the other real roots.
 *
 * The first-order system is built in the time unit 1/n, so that its entries
 * are O(1) for the orbital terms and k/(m n^2) for the tether; dgeev balances
 * it. The cost is that of a dense eigenproblem of size 6 N (N finite bodies):
 * O(N^3) time, O(N^2) memory.
 */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "system_impl.h"

/* Roots are oscillatory when |Re| <= this times Im (undamped: purely
 * imaginary up to round-off). */
#define OSC_RATIO 1e-6
/* Roots, growth rates and frequencies below this fraction of the largest
 * root's modulus (or of n, if that is larger) are round-off. */
#define ROUNDOFF_FLOOR 1e-9

/* Segment stiffness at rest, dynamics.c's K_r without the damping terms:
 * K_r = (EA/l0) u u^T + (T/l)(I - u u^T), row-major. */
static void segment_stiffness(const tb_segment *s, const double u[3], double l, double T, double K[9])
{
  const double kl = s->EA / s->length;
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) K[3 * a + b] = kl * u[a] * u[b] + T / l * ((a == b) - u[a] * u[b]);
}

static int cmp_double(const void *a, const void *b)
{
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Whether the equilibrium that tb_system_prepare solves is a true relative
 * equilibrium of the model; 0 if so, else the failure status. */
static int check_equilibrium_exists(tb_system *sys)
{
  const tb_gravity_model *g = &sys->gravity;
  if (sys->orbit.eccentricity != 0)
    return tb_fail(sys, TB_SIM_EEQUILIBRIUM,
                   "linear modes: the orbit is eccentric (e = %g): no relative equilibrium to linearise about",
                   sys->orbit.eccentricity);
  if (g->J3 != 0)
    return tb_fail(sys, TB_SIM_EEQUILIBRIUM,
                   "linear modes: J3 pushes the orbit out of its plane: no relative equilibrium to linearise about");
  if ((g->J2 != 0 || g->J4 != 0) && fabs(sin(sys->orbit.inclination)) > 1e-12)
    return tb_fail(sys, TB_SIM_EEQUILIBRIUM,
                   "linear modes: zonal gravity in an inclined orbit (%g rad): no relative equilibrium to linearise about",
                   sys->orbit.inclination);
  return TB_SIM_OK;
}

/* The modes of a prepared system whose eq_length is that of the vertical at
 * rest. Returns the count written or a negative status. */
static int modes_prepared(tb_system *sys, int max_modes, double *omega)
{
  const int nb = sys->nbodies;
  const double n = sys->orbit_rate, n2 = n * n, R = sys->orbit.radius;

  int status = TB_SIM_ENOMEM;
  double *x = malloc((size_t)nb * sizeof *x), *f = malloc((size_t)nb * sizeof *f);
  double *tension = malloc((size_t)nb * sizeof *tension); /* per segment */
  int *fi = malloc((size_t)nb * sizeof *fi);    /* finite index, -1 for an infinite mass */
  int *below = malloc((size_t)nb * sizeof *below); /* segment below body i (i >= 1) */
  double *A = NULL, *wr = NULL, *wi = NULL, *V = NULL;
  if (!x || !f || !tension || !fi || !below) goto nomem;

  /* Equilibrium positions along the vertical, as tb_system_prepare has them
   * before tilting: body 0 at 0, the CM (or the infinite mass) shifted to 0. */
  x[0] = 0.0;
  for (int i = 1; i < nb; i++) {
    int k = 0;
    while (sys->segments[k].upper != i) k++; /* prepare checked there is one */
    below[i] = k;
    x[i] = x[i - 1] + sys->eq_length[k];
  }
  int nf = 0, inf_body = -1;
  for (int i = 0; i < nb; i++) {
    if (sys->bodies[i].inv_mass == 0) {
      inf_body = i;
      fi[i] = -1;
    } else
      fi[i] = nf++;
  }
  double c = 0.0, W = 0.0;
  for (int i = 0; i < nb; i++) {
    const double w = inf_body >= 0 ? (i == inf_body) : sys->bodies[i].mass;
    c += w * x[i];
    W += w;
  }
  c /= W;
  for (int i = 0; i < nb; i++) x[i] -= c;

  /* Tensions from the balance of forces, summed from the end without an
   * infinite mass, as tb_system_prepare solves them: T = EA (l - l0)/l0 from
   * the stored length loses eps l/(l - l0) (5e-6 at a strain of 4e-11, which
   * a stiff, short segment reaches), and the lateral modes scale with T. The
   * net outward specific force on body i besides tension is
   * t_i + n^2 x_i - <t>, t_i the radial tidal acceleration at x_i and <t>
   * its mass average (n^2 R - g(R) without cancellation). */
  {
    const double Rv[3] = {R, 0.0, 0.0};
    double tmean = 0.0;
    for (int i = 0; i < nb; i++) {
      const double d[3] = {x[i], 0.0, 0.0};
      double a[3];
      tb_gravity_tidal(&sys->gravity, Rv, d, a);
      f[i] = a[0];
      tmean += (inf_body >= 0 ? (i == inf_body) : sys->bodies[i].mass) * a[0] / W;
    }
    for (int i = 0; i < nb; i++) f[i] += n2 * x[i] - tmean;
    const bool from_top = inf_body != nb - 1;
    double sum = 0.0;
    for (int step = 0; step < nb - 1; step++) {
      const int i = from_top ? nb - 1 - step : step; /* body whose force is added */
      sum += sys->bodies[i].mass * f[i];
      tension[below[from_top ? i : i + 1]] = from_top ? sum : -sum;
    }
  }

  /* A z = z', z = (q, dq/dtau), tau = n t; column-major, N x N. */
  const int nq = 3 * nf, N = 2 * nq;
  A = calloc((size_t)N * (size_t)N, sizeof *A);
  wr = malloc((size_t)N * sizeof *wr);
  wi = malloc((size_t)N * sizeof *wi);
  if (!A || !wr || !wi) goto nomem;
#define AT(r, col) A[(size_t)(col) * (size_t)N + (size_t)(r)]
  for (int r = 0; r < nq; r++) AT(r, nq + r) = 1.0;
  for (int i = 0; i < nb; i++) {
    if (fi[i] < 0) continue;
    const int o = 3 * fi[i];
    const double r[3] = {R + x[i], 0.0, 0.0};
    double G[9];
    tb_gravity_gradient(&sys->gravity, r, G);
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) AT(nq + o + a, o + b) = G[3 * a + b] / n2 + (a == b && a < 2);
    /* Coriolis, -2 z x q' in units of n. */
    AT(nq + o + 0, nq + o + 1) = 2.0;
    AT(nq + o + 1, nq + o + 0) = -2.0;
  }
  for (int k = 0; k < sys->nsegments; k++) {
    const tb_segment *s = &sys->segments[k];
    const double da[3] = {x[s->lower], 0, 0}, db[3] = {x[s->upper], 0, 0}, zero[3] = {0, 0, 0};
    double u[3], l, T, K[9];
    if (!tb_segment_tension(s, da, zero, db, zero, u, &l, &T)) {
      status = tb_fail(sys, TB_SIM_EEQUILIBRIUM, "linear modes: segment %s is slack at equilibrium", s->name);
      goto done;
    }
    segment_stiffness(s, u, l, tension[k], K);
    const int ends[2] = {s->lower, s->upper};
    for (int e = 0; e < 2; e++) {
      const int i = ends[e], j = ends[1 - e];
      if (fi[i] < 0) continue;
      const double f = sys->bodies[i].inv_mass / n2;
      const int oi = 3 * fi[i], oj = fi[j] >= 0 ? 3 * fi[j] : -1;
      for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) {
          AT(nq + oi + a, oi + b) -= f * K[3 * a + b];
          if (oj >= 0) AT(nq + oi + a, oj + b) += f * K[3 * a + b];
        }
    }
  }
  if (inf_body < 0) {
    /* Deflate the along-track rotation V = ((R + x_i) y, 0): A + V c^T,
     * c = -V / |V|^2. */
    V = calloc((size_t)N, sizeof *V);
    if (!V) goto nomem;
    double vv = 0.0;
    for (int i = 0; i < nb; i++) {
      V[3 * fi[i] + 1] = R + x[i];
      vv += (R + x[i]) * (R + x[i]);
    }
    for (int col = 0; col < nq; col++)
      for (int r = 0; r < nq; r++) AT(r, col) -= V[r] * V[col] / vv;
  }
#undef AT

  const lapack_int info = LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', N, A, N, wr, wi, NULL, 1, NULL, 1);
  if (info != 0) {
    status = tb_fail(sys, TB_SIM_EEQUILIBRIUM, "linear modes: dgeev failed (info %d)", (int)info);
    goto done;
  }
  double scale = 1.0;
  for (int r = 0; r < N; r++) scale = fmax(scale, hypot(wr[r], wi[r]));
  const double floor_ = ROUNDOFF_FLOOR * scale;
  int count = 0;
  for (int r = 0; r < N; r++) {
    if (wr[r] > floor_ && wr[r] > OSC_RATIO * fabs(wi[r])) {
      status = tb_fail(sys, TB_SIM_EEQUILIBRIUM,
                       "linear modes: the equilibrium is unstable (growth rate %.6g 1/s, frequency %.6g rad/s)",
                       wr[r] * n, fabs(wi[r]) * n);
      goto done;
    }
    if (wi[r] > floor_ && fabs(wr[r]) <= OSC_RATIO * wi[r]) wr[count++] = wi[r] * n;
  }
  qsort(wr, (size_t)count, sizeof *wr, cmp_double);
  if (count > max_modes) count = max_modes;
  memcpy(omega, wr, (size_t)count * sizeof *omega);
  status = count;
  goto done;

nomem:
  status = tb_fail(sys, TB_SIM_ENOMEM, "out of memory");
done:
  free(x);
  free(f);
  free(tension);
  free(fi);
  free(below);
  free(A);
  free(wr);
  free(wi);
  free(V);
  return status;
}

int tb_system_linear_modes(tb_system *sys, int max_modes, double *omega)
{
  if (!sys) return TB_SIM_EINVAL;
  if (max_modes < 0) return tb_fail(sys, TB_SIM_EINVAL, "linear modes: max_modes must be >= 0");
  if (max_modes > 0 && !omega) return tb_fail(sys, TB_SIM_EINVAL, "linear modes: omega is NULL");
  int status = tb_system_prepare(sys);
  if (status != TB_SIM_OK) return status;
  status = check_equilibrium_exists(sys);
  if (status != TB_SIM_OK) return status;
  if (max_modes == 0) return 0;

  /* The stretch that prepare solved is that of the tilted start; the modes
   * need the vertical at rest. Solve that one, then put the system back as it
   * was (prepared with its own attitude, which succeeded above). */
  const tb_attitude saved = sys->attitude;
  const bool tilted = saved.theta != 0 || saved.phi != 0 || saved.theta_rate != 0 || saved.phi_rate != 0;
  if (tilted) {
    const tb_attitude rest = {0};
    status = tb_system_set_attitude(sys, &rest);
    if (status == TB_SIM_OK) status = tb_system_prepare(sys);
  }
  if (status == TB_SIM_OK) status = modes_prepared(sys, max_modes, omega);
  if (tilted) {
    char error[sizeof sys->error];
    memcpy(error, sys->error, sizeof error);
    const int restored = tb_system_set_attitude(sys, &saved) == TB_SIM_OK ? tb_system_prepare(sys) : TB_SIM_EINVAL;
    if (restored != TB_SIM_OK && status >= 0) return restored;
    memcpy(sys->error, error, sizeof error);
  }
  return status;
}
