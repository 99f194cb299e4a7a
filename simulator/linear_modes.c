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
 * it. A free chain is written in CM and segment-stretch coordinates (an exact
 * change of basis) so that its rigid radial motion does not rest on the
 * cancellation of k/(m n^2) terms, and the equilibrium tensions come from the
 * balance of forces rather than from EA (l - l0)/l0 (see modes_prepared).
 * What is left is dgeev's round-off, about eps sqrt(k/(m n^2)) n. The cost is
 * that of a dense eigenproblem of size 6 N (N finite bodies): O(N^3) time,
 * O(N^2) memory.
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

/* Whether the equilibrium that tb_equilibrium_solve finds is a true relative
 * equilibrium of the model; 0 if so, else the failure status. */
static int check_equilibrium_exists(tb_system *sys)
{
  const tb_gravity *g = &sys->gravity;
  if (sys->orbit.eccentricity != 0)
    return tb_fail(sys, TB_SIM_EEQUILIBRIUM, -1, -1,
                   "linear modes: the orbit is eccentric (e = %g): no relative equilibrium to linearise about",
                   sys->orbit.eccentricity);
  if (g->J3 != 0)
    return tb_fail(sys, TB_SIM_EEQUILIBRIUM, -1, -1,
                   "linear modes: J3 pushes the orbit out of its plane: no relative equilibrium to linearise about");
  if ((g->J2 != 0 || g->J4 != 0) && fabs(sin(sys->orbit.inclination)) > 1e-12)
    return tb_fail(sys, TB_SIM_EEQUILIBRIUM, -1, -1,
                   "linear modes: zonal gravity in an inclined orbit (%g rad): no relative equilibrium to linearise about",
                   sys->orbit.inclination);
  return TB_SIM_OK;
}

/* Adds scale * B (3x3, row-major) to block (rb, cb) of the stiffness part of
 * A: rows nq + 3 rb.., columns 3 cb.. of the column-major N x N matrix. */
static void add_block(double *A, int N, int nq, int rb, int cb, const double B[9], double scale)
{
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++)
      A[(size_t)(3 * cb + b) * (size_t)N + (size_t)(nq + 3 * rb + a)] += scale * B[3 * a + b];
}

/* The modes of a prepared system about the vertical at rest, whose rate is n
 * and whose stretched segment lengths are eq_length. Returns the count
 * written or a negative status. */
static int modes_prepared(tb_system *sys, double n, const double *eq_length, int max_modes, double *omega)
{
  const int nb = sys->nbodies;
  const double n2 = n * n, R = sys->orbit.radius;
  const tb_gravity *gravity = &sys->model.gravity; /* the computation frame's pole */

  int status = TB_SIM_ENOMEM;
  double *x = malloc((size_t)nb * sizeof *x), *fnet = malloc((size_t)nb * sizeof *fnet);
  double *tension = malloc((size_t)nb * sizeof *tension);   /* per segment */
  double *Gb = malloc((size_t)nb * 9 * sizeof *Gb);         /* G(r_i*) / n^2 per body */
  double *Kb = calloc((size_t)nb * 9, sizeof *Kb);          /* K_r / n^2 of the segment below body i */
  double *beta = malloc((size_t)nb * sizeof *beta), *mu = malloc((size_t)nb * sizeof *mu);
  int *fi = malloc((size_t)nb * sizeof *fi);                /* finite index, -1 for an infinite mass */
  int *below = malloc((size_t)nb * sizeof *below);          /* segment below body i (i >= 1) */
  double *A = NULL, *wr = NULL, *wi = NULL, *V = NULL;
  if (!x || !fnet || !tension || !Gb || !Kb || !beta || !mu || !fi || !below) goto nomem;

  /* Equilibrium positions along the vertical, as tb_equilibrium_solve lays
   * them out: body 0 at 0, the CM (or the infinite mass) shifted to 0. */
  x[0] = 0.0;
  below[0] = -1;
  for (int i = 1; i < nb; i++) {
    int k = 0;
    while (sys->segments[k].upper != i) k++; /* prepare checked there is one */
    below[i] = k;
    x[i] = x[i - 1] + eq_length[k];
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
   * infinite mass, as tb_equilibrium_solve sums them: T = EA (l - l0)/l0 from
   * the stored length loses eps l/(l - l0) (5e-6 at a strain of 4e-11, which
   * a stiff, short segment reaches), and the lateral modes scale with T. The
   * net outward specific force on body i besides tension is
   * t_i + n^2 x_i - <t>, t_i the radial tidal acceleration at x_i and <t>
   * its mass average (n^2 R - g(R) without cancellation). */
  const double Rv[3] = {R, 0.0, 0.0};
  double tmean = 0.0;
  for (int i = 0; i < nb; i++) {
    const double d[3] = {x[i], 0.0, 0.0};
    double a[3];
    tb_gravity_tidal(gravity, Rv, d, a);
    fnet[i] = a[0];
    tmean += (inf_body >= 0 ? (i == inf_body) : sys->bodies[i].mass) * a[0] / W;
  }
  for (int i = 0; i < nb; i++) fnet[i] += n2 * x[i] - tmean;
  const bool from_top = inf_body != nb - 1;
  double sum = 0.0;
  for (int step = 0; step < nb - 1; step++) {
    const int i = from_top ? nb - 1 - step : step; /* body whose force is added */
    sum += sys->bodies[i].mass * fnet[i];
    tension[below[from_top ? i : i + 1]] = from_top ? sum : -sum;
  }

  /* Per-body gravity gradients and per-segment stiffness, in units of n^2. */
  for (int i = 0; i < nb; i++) {
    const double r[3] = {R + x[i], 0.0, 0.0};
    tb_gravity_gradient(gravity, r, Gb + 9 * i);
    for (int q = 0; q < 9; q++) Gb[9 * i + q] /= n2;
  }
  for (int i = 1; i < nb; i++) {
    const tb_segment *s = &sys->segments[below[i]];
    const double da[3] = {x[i - 1], 0, 0}, db[3] = {x[i], 0, 0}, zero[3] = {0, 0, 0};
    double u[3], l, T;
    if (!tb_segment_tension(s, da, zero, db, zero, u, &l, &T)) {
      status = tb_fail(sys, TB_SIM_EEQUILIBRIUM, -1, below[i], "linear modes: segment %s is slack at equilibrium", s->name);
      goto done;
    }
    segment_stiffness(s, u, l, tension[below[i]], Kb + 9 * i);
    for (int q = 0; q < 9; q++) Kb[9 * i + q] /= n2;
  }

  /* A z = z', z = (p, dp/dtau), tau = n t; column-major, N x N. */
  const int nq = 3 * nf, N = 2 * nq;
  A = calloc((size_t)N * (size_t)N, sizeof *A);
  wr = malloc((size_t)N * sizeof *wr);
  wi = malloc((size_t)N * sizeof *wi);
  if (!A || !wr || !wi) goto nomem;
#define AT(r, col) A[(size_t)(col) * (size_t)N + (size_t)(r)]
  for (int r = 0; r < nq; r++) AT(r, nq + r) = 1.0;
  for (int b = 0; b < nf; b++) {
    /* Coriolis, -2 z x p' in units of n (the same in both coordinate sets). */
    AT(nq + 3 * b + 0, nq + 3 * b + 1) = 2.0;
    AT(nq + 3 * b + 1, nq + 3 * b + 0) = -2.0;
  }
  static const double centrifugal[9] = {1, 0, 0, 0, 1, 0, 0, 0, 0};
  if (inf_body >= 0) {
    /* Held by the infinite mass: the bodies' own displacements, p = q. */
    for (int i = 0; i < nb; i++) {
      if (fi[i] < 0) continue;
      add_block(A, N, nq, fi[i], fi[i], Gb + 9 * i, 1.0);
      add_block(A, N, nq, fi[i], fi[i], centrifugal, 1.0);
    }
    for (int i = 1; i < nb; i++) {
      const int ends[2] = {i - 1, i};
      for (int e = 0; e < 2; e++) {
        const int a = ends[e], b = ends[1 - e];
        if (fi[a] < 0) continue;
        const double im = sys->bodies[a].inv_mass;
        add_block(A, N, nq, fi[a], fi[a], Kb + 9 * i, -im);
        if (fi[b] >= 0) add_block(A, N, nq, fi[a], fi[b], Kb + 9 * i, im);
      }
    }
  } else {
    /*
     * A free chain: p = (Q, e_1 .. e_{nb-1}), Q the CM's displacement and
     * e_k = q_k - q_{k-1} the stretch of the segment below body k, so that
     * q_i = Q + sum_k c_ik e_k with c_ik = beta_k (k <= i) or -mu_k (k > i),
     * beta_k and mu_k the mass fractions below and above segment k. In the
     * bodies' own coordinates the chain's rigid radial motion (the orbital
     * epicycle) is the near-null vector of the tether's stiffness, formed
     * as sums of k/m ~ K n^2 terms that cancel only to eps K: 5e-6 of n
     * with K = 6e10. Here the tether acts on the e_k alone and Q sees none
     * of it, exactly. Stiffness part, with S_i = n^2 diag(1,1,0) + G_i:
     *   Q row:   sum_i (m_i/M) S_i (Q + sum_l c_il e_l)
     *   e_k row: D_k Q + sum_l c_kl D_k e_l + S_{k-1} e_k, D_k = G_k - G_{k-1},
     *            - (1/m_k + 1/m_{k-1}) K_k e_k + K_{k+1} e_{k+1}/m_k + K_{k-1} e_{k-1}/m_{k-1}.
     */
    const double M = W;
    double acc = 0.0;
    for (int k = 0; k < nb; k++) {
      beta[k] = acc / M;
      acc += sys->bodies[k].mass;
    }
    acc = 0.0;
    for (int k = nb - 1; k >= 0; k--) {
      acc += sys->bodies[k].mass;
      mu[k] = acc / M;
    }
#define CIK(i, k) ((k) <= (i) ? beta[k] : -mu[k])
    for (int i = 0; i < nb; i++) {
      const double w = sys->bodies[i].mass / M;
      add_block(A, N, nq, 0, 0, Gb + 9 * i, w);
      add_block(A, N, nq, 0, 0, centrifugal, w);
      for (int l = 1; l < nb; l++) {
        add_block(A, N, nq, 0, l, Gb + 9 * i, w * CIK(i, l));
        add_block(A, N, nq, 0, l, centrifugal, w * CIK(i, l));
      }
    }
    for (int k = 1; k < nb; k++) {
      double D[9];
      for (int q = 0; q < 9; q++) D[q] = Gb[9 * k + q] - Gb[9 * (k - 1) + q];
      add_block(A, N, nq, k, 0, D, 1.0);
      for (int l = 1; l < nb; l++) add_block(A, N, nq, k, l, D, CIK(k, l));
      add_block(A, N, nq, k, k, Gb + 9 * (k - 1), 1.0);
      add_block(A, N, nq, k, k, centrifugal, 1.0);
      const double ik = sys->bodies[k].inv_mass, ik1 = sys->bodies[k - 1].inv_mass;
      add_block(A, N, nq, k, k, Kb + 9 * k, -(ik + ik1));
      if (k + 1 < nb) add_block(A, N, nq, k, k + 1, Kb + 9 * (k + 1), ik);
      if (k - 1 >= 1) add_block(A, N, nq, k, k - 1, Kb + 9 * (k - 1), ik1);
    }
#undef CIK
    /* Deflate the along-track rotation of the chain about the planet's
     * centre, q_i = (R + x_i) y: Q = (R + <x>) y, e_k = (x_k - x_{k-1}) y,
     * zero rates. A + V c^T with c = -V / |V|^2. */
    V = calloc((size_t)N, sizeof *V);
    if (!V) goto nomem;
    double xm = 0.0;
    for (int i = 0; i < nb; i++) xm += sys->bodies[i].mass / M * x[i];
    V[1] = R + xm;
    for (int k = 1; k < nb; k++) V[3 * k + 1] = x[k] - x[k - 1];
    double vv = 0.0;
    for (int r = 0; r < nq; r++) vv += V[r] * V[r];
    for (int col = 0; col < nq; col++)
      for (int r = 0; r < nq; r++) AT(r, col) -= V[r] * V[col] / vv;
  }
#undef AT

  const lapack_int info = LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', N, A, N, wr, wi, NULL, 1, NULL, 1);
  if (info != 0) {
    status = tb_fail(sys, TB_SIM_EEQUILIBRIUM, -1, -1, "linear modes: dgeev failed (info %d)", (int)info);
    goto done;
  }
  double scale = 1.0;
  for (int r = 0; r < N; r++) scale = fmax(scale, hypot(wr[r], wi[r]));
  const double floor_ = ROUNDOFF_FLOOR * scale;
  int count = 0;
  for (int r = 0; r < N; r++) {
    if (wr[r] > floor_ && wr[r] > OSC_RATIO * fabs(wi[r])) {
      status = tb_fail(sys, TB_SIM_EEQUILIBRIUM, -1, -1,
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
  status = tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory");
done:
  free(x);
  free(fnet);
  free(tension);
  free(Gb);
  free(Kb);
  free(beta);
  free(mu);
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
  tb_clear_error(sys);
  if (max_modes < 0) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "linear modes: max_modes must be >= 0");
  if (max_modes > 0 && !omega) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "linear modes: omega is NULL");
  int status = tb_system_prepare(sys);
  if (status != TB_SIM_OK) return status;
  /* the unit's spring and dashpot make the segment's stiffness depend on
   * the frequency: not an undamped mode */
  for (int k = 0; k < sys->nsegments; k++)
    if (sys->segments[k].damper_series)
      return tb_fail(sys, TB_SIM_EINVAL, -1, k, "linear modes: %s: a series damper is not modelled",
                     sys->segments[k].name);
  status = check_equilibrium_exists(sys);
  if (status != TB_SIM_OK) return status;
  if (max_modes == 0) return 0;

  /* The stretch that prepare solved is that of the system's own (tilted)
   * start; the modes need the vertical at rest. It is solved here into
   * local arrays: the system itself is left as it is. */
  const int nb = sys->nbodies, ns = sys->nsegments;
  double *lengths = malloc((size_t)ns * sizeof *lengths), *offsets = malloc((size_t)nb * sizeof *offsets);
  if (!lengths || !offsets) {
    free(lengths);
    free(offsets);
    return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory");
  }
  const tb_attitude rest = {0};
  tb_equilibrium eq;
  status = tb_equilibrium_solve(nb, sys->bodies, ns, sys->segments, &sys->model.gravity, &sys->orbit, &rest, lengths,
                                offsets, &eq);
  if (status != TB_SIM_OK) status = tb_fail_equilibrium(sys, status, &eq, "linear modes: at rest: ");
  else status = modes_prepared(sys, sqrt(eq.n2), lengths, max_modes, omega);
  free(lengths);
  free(offsets);
  return status;
}
