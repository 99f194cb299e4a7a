/*
 * test_linear_modes.c - exact modes of the linearised bead model
 * (tb_system_linear_modes) against the analytic library: the elastic
 * dumbbell (spherical and equatorial J2, with the orbital modes of the whole
 * system), a stiff fixed-free chain against its discrete spring-mass
 * eigenproblem, the lateral modes of a cell-centred free chain; and the
 * function's errors.
 */
#include "sim_test.h"

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_sort_vector.h>

#include "tb_analytic.h"

#define MAXM 64

static tb_system *dumbbell_system(double m1, double m2, double l0, double EA, double damping)
{
  tb_system *sys = tb_system_create();
  cr_assert_not_null(sys);
  const tb_orbit o = {T_R300, 0.0, 0.0};
  assert_sim(sys, tb_system_set_orbit(sys, &o), TB_SIM_OK);
  cr_assert_eq(tb_system_add_body(sys, "lower", m1), 0);
  cr_assert_eq(tb_system_add_body(sys, "upper", m2), 1);
  cr_assert_eq(tb_system_add_segment(sys, "tether", 0, l0, EA, damping), 0);
  return sys;
}

/* The TSS-like pair of the brief: 1e5 kg below, 500 kg above, 1 km, EA 2e4 N. */
static tb_system *tss_1km(void) { return dumbbell_system(1e5, 500.0, 1000.0, 2e4, 0.0); }

static const tb_dumbbell tss_1km_analytic = {T_MU, T_R300, 0.0, T_RE, 1e5, 500.0, 2e4, 1000.0};

Test(linear_modes, elastic_dumbbell)
{
  tb_system *sys = tss_1km();
  double w[MAXM];
  const int count = tb_system_linear_modes(sys, MAXM, w);
  /* 6 coordinates: in-plane epicycle, libration, bobbing; out-of-plane orbit
   * tilt and libration; the in-plane double zero is not a mode. */
  cr_assert_eq(count, 5, "count %d (%s)", count, tb_system_error(sys));
  tb_dumbbell_modes m;
  cr_assert_eq(tb_dumbbell_solve(&tss_1km_analytic, &m), TB_ANALYTIC_OK);
  const double n = tb_system_orbit_rate(sys);
  cr_log_info("dumbbell: epicycle %.3e, tilt %.3e, libration %.3e, out %.3e, bobbing %.3e (relative)",
              w[0] / n - 1, w[1] / n - 1, w[2] / m.omega_libration - 1, w[3] / m.omega_out - 1,
              w[4] / m.omega_longitudinal - 1);
  /* (L/R)^2 = 2.2e-8: the analytic libration, out-of-plane and n drop it, the
   * bead model keeps every order; 1e-7 is a few times that. */
  const double tol = 1e-7;
  /* The whole system's orbital modes: its in-plane epicycle differs from n
   * only through the O((L/R)^2) coupling to the libration; the orbit plane's
   * tilt is a symmetry of the spherical field, exactly n. */
  assert_rel(w[0], n, tol);
  assert_rel(w[1], n, 1e-13); /* exact: round-off of a 12 x 12 eigenproblem */
  assert_rel(w[2], m.omega_libration, tol);
  assert_rel(w[3], m.omega_out, tol);
  assert_rel(w[4], m.omega_longitudinal, tol);
  /* The libration carries the octupole shift -delta L/R = -1.5e-4 (far
   * outside the tolerance above) against the elastic value without it,
   * sqrt(3) n (1 - 2/K): to 1e-3 of the shift, which bounds the (L/R)^2
   * (1.5e-4 of it) and K^-2, delta L/(R K) terms (3e-5 of it). */
  const double shift = w[2] / (sqrt(3.0) * n * (1.0 - 2.0 / m.K)) - 1.0;
  cr_log_info("dumbbell: octupole shift %.6e vs -delta L/R = %.6e", shift, -m.finite_length);
  assert_rel(shift, -m.finite_length, 1e-3);
  tb_system_free(sys);
}

/* Equatorial J2 (eps = 1e-3): the dumbbell's J2 roots and the J2 epicyclic
 * and vertical frequencies of the whole system's orbit. */
Test(linear_modes, elastic_dumbbell_equatorial_j2)
{
  tb_system *sys = tss_1km();
  const tb_gravity g = {T_MU, T_RE, T_J2, 0.0, 0.0, {0, 0, 0}};
  assert_sim(sys, tb_system_set_gravity(sys, &g), TB_SIM_OK);
  double w[MAXM];
  const int count = tb_system_linear_modes(sys, MAXM, w);
  cr_assert_eq(count, 5, "count %d (%s)", count, tb_system_error(sys));
  tb_dumbbell d = tss_1km_analytic;
  d.J2 = T_J2;
  tb_dumbbell_modes m;
  cr_assert_eq(tb_dumbbell_solve(&d, &m), TB_ANALYTIC_OK);
  const double n = tb_system_orbit_rate(sys), eps = m.eps;
  /* A point mass at R: kappa^2 = mu/R^3 (1 - 1.5 eps), nu^2 = mu/R^3 (1 + 4.5 eps). */
  const double kappa = n * sqrt((1 - 1.5 * eps) / (1 + 1.5 * eps)), nu = n * sqrt((1 + 4.5 * eps) / (1 + 1.5 * eps));
  cr_log_info("dumbbell J2: kappa %.3e, nu %.3e, libration %.3e, out %.3e, bobbing %.3e (relative)",
              w[0] / kappa - 1, w[1] / nu - 1, w[2] / m.omega_libration - 1, w[3] / m.omega_out - 1,
              w[4] / m.omega_longitudinal - 1);
  /* (L/R)^2 = 2.2e-8 as above, plus the cross terms eps delta L/R = 1.5e-7
   * that the analytic solution drops (coefficients of a few): 1e-6. */
  assert_rel(w[0], kappa, 1e-7); /* epicycle: no delta L/R term, (L/R)^2 only */
  assert_rel(w[1], nu, 1e-7);    /* the same */
  assert_rel(w[2], m.omega_libration, 1e-6);
  assert_rel(w[3], m.omega_out, 1e-6);
  assert_rel(w[4], m.omega_longitudinal, 1e-6);
  tb_system_free(sys);
}

/* Longitudinal modes of a stiff chain hanging from an infinite mass: N beads
 * of mass mb and a top mass mt, N + 1 equal springs k = EA/l0, fixed below
 * and free above. The discrete eigenproblem K x = omega^2 M x, solved with
 * GSL as M^-1/2 K M^-1/2. */
static void fixed_free_chain(int nbodies, const double *mass, double k, double *omega2)
{
  gsl_matrix *A = gsl_matrix_calloc((size_t)nbodies, (size_t)nbodies);
  gsl_vector *eval = gsl_vector_alloc((size_t)nbodies);
  gsl_eigen_symm_workspace *ws = gsl_eigen_symm_alloc((size_t)nbodies);
  cr_assert(A && eval && ws);
  for (int i = 0; i < nbodies; i++) {
    /* spring i below body i (the first to the fixed end), spring i + 1 above */
    const double diag = k + (i + 1 < nbodies ? k : 0.0);
    gsl_matrix_set(A, (size_t)i, (size_t)i, diag / mass[i]);
    if (i + 1 < nbodies) {
      const double off = -k / sqrt(mass[i] * mass[i + 1]);
      gsl_matrix_set(A, (size_t)i, (size_t)i + 1, off);
      gsl_matrix_set(A, (size_t)i + 1, (size_t)i, off);
    }
  }
  cr_assert_eq(gsl_eigen_symm(A, eval, ws), 0);
  gsl_sort_vector(eval);
  for (int i = 0; i < nbodies; i++) omega2[i] = gsl_vector_get(eval, (size_t)i);
  gsl_eigen_symm_free(ws);
  gsl_vector_free(eval);
  gsl_matrix_free(A);
}

/* The chain from its fixed end outward: CHAIN_BEADS beads of mb, then the heavy end
 * mass mt; the anchor is body 0 (below the chain) or the top body (the chain
 * hangs from it). Segments are added top first, to exercise the lookup of a
 * body's segment by its index. */
enum { CHAIN_BEADS = 5, CHAIN_FINITE = CHAIN_BEADS + 1 };

static tb_system *anchored_chain(int hanging, double mb, double mt, double l0, double EA, double *mass)
{
  tb_system *sys = tb_system_create();
  for (int i = 0; i < CHAIN_FINITE; i++) mass[i] = i < CHAIN_BEADS ? mb : mt;
  for (int b = 0; b <= CHAIN_FINITE; b++) {
    /* body b from the bottom; its place from the anchor outward */
    const int from_anchor = hanging ? CHAIN_FINITE - b : b;
    char name[16];
    snprintf(name, sizeof name, "b%d", b);
    cr_assert_eq(tb_system_add_body(sys, name, from_anchor == 0 ? INFINITY : mass[from_anchor - 1]), b);
  }
  for (int k = CHAIN_FINITE - 1; k >= 0; k--) {
    char name[16];
    snprintf(name, sizeof name, "s%d", k);
    cr_assert_eq(tb_system_add_segment(sys, name, k, l0, EA, 0.0), CHAIN_FINITE - 1 - k);
  }
  return sys;
}

Test(linear_modes, stiff_fixed_free_chain)
{
  const double mb = 10.0, mt = 100.0, l0 = 100.0, EA = 2e7, k = EA / l0;
  for (int hanging = 0; hanging < 2; hanging++) {
    double mass[CHAIN_FINITE], w[MAXM], w2[CHAIN_FINITE];
    tb_system *sys = anchored_chain(hanging, mb, mt, l0, EA, mass);
    const int count = tb_system_linear_modes(sys, MAXM, w);
    /* Held by the infinite mass: no orbital modes and no zero root, 3 per body. */
    cr_assert_eq(count, 3 * CHAIN_FINITE, "count %d (%s)", count, tb_system_error(sys));
    fixed_free_chain(CHAIN_FINITE, mass, k, w2);
    const double n = tb_system_orbit_rate(sys);
    /* The orbital terms against the stiffness: n^2 / (k/mb) = 6.7e-11. */
    assert_le("n^2 mb / k", n * n * mb / k, 1e-10);
    /* The lateral modes (tension ~ 3 n^2 mt L = 0.24 N, sqrt(T/(l0 mb)) ~ 0.02
     * rad/s) lie far below the longitudinal ones (> 10 rad/s): the top CHAIN_FINITE
     * modes are longitudinal. */
    assert_le("highest lateral / lowest longitudinal", w[2 * CHAIN_FINITE - 1] / w[2 * CHAIN_FINITE], 1e-2);
    double worst = 0.0, worst_n2 = 0.0;
    for (int i = 0; i < CHAIN_FINITE; i++) {
      const double expected = sqrt(w2[i]), got = w[2 * CHAIN_FINITE + i];
      worst = fmax(worst, fabs(got / expected - 1.0));
      /* The bead model adds the orbital terms, O(n^2 / omega^2) = 5e-9 at the
       * lowest mode (17 rad/s); the axial stiffness is EA/l0 in both, the
       * tension only enters the lateral terms (T/EA = 1e-8). */
      assert_rel(got, expected, 1e-6);
      /* Those terms to first order: the tidal -3 n^2 and the Coriolis coupling
       * to the (much slower) lateral motion, +4 n^2, so omega^2 + n^2 (the
       * dumbbell's sqrt(K + 1) n). Left: n^2/omega^2 times x/R (1e-4), 5e-13,
       * or times (omega_lat/omega)^2, and the round-off eps sqrt(k/(mb n^2))
       * n = 1e-15 omega: 1e-11 bounds them. */
      const double with_n2 = sqrt(w2[i] + n * n);
      worst_n2 = fmax(worst_n2, fabs(got / with_n2 - 1.0));
      assert_rel(got, with_n2, 1e-11);
    }
    cr_log_info("fixed-free chain (%s): worst relative difference %.3e, %.3e with the n^2 term (lowest %.6g rad/s)",
                hanging ? "hanging" : "standing", worst, worst_n2, sqrt(w2[0]));
    tb_system_free(sys);
  }
}

/* A cell-centred chain of N equal beads (a free massive tether, CM in the
 * middle, no end masses) reproduces the continuum's lateral modes exactly for
 * m < N: in-plane n sqrt(1.5 m (m+1)), out-of-plane n sqrt(1.5 m (m+1) + 1).
 * Its longitudinal modes are those of the free-free spring-mass chain. */
Test(linear_modes, cell_centred_chain)
{
  enum { BEADS = 8 };
  const double mb = 100.0, L = 100.0, a = L / BEADS, EA = 1e8;
  tb_system *sys = tb_system_create();
  for (int i = 0; i < BEADS; i++) {
    char name[16];
    snprintf(name, sizeof name, "b%d", i);
    cr_assert_eq(tb_system_add_body(sys, name, mb), i);
    if (i > 0) {
      snprintf(name, sizeof name, "s%d", i - 1);
      cr_assert_eq(tb_system_add_segment(sys, name, i - 1, a, EA, 0.0), i - 1);
    }
  }
  double w[MAXM];
  const int count = tb_system_linear_modes(sys, MAXM, w);
  /* 3 N coordinates; the in-plane m = 0 (an along-track shift) is the zero
   * root: 3 N - 1 modes. */
  cr_assert_eq(count, 3 * BEADS - 1, "count %d (%s)", count, tb_system_error(sys));
  const double n = tb_system_orbit_rate(sys);
  double lat_in[BEADS], lat_out[BEADS], chain[BEADS];
  cr_assert_eq(tb_lateral_modes_free(n, BEADS - 1, lat_in, lat_out), TB_ANALYTIC_OK);
  cr_assert_eq(tb_chain_modes(BEADS, EA / a, mb, TB_ENDS_FREE_FREE, chain), TB_ANALYTIC_OK);
  /* Expected low spectrum, merged: out-of-plane m = 0 (n, the orbit tilt), the
   * in-plane epicycle (n, where the free-free chain has its rigid mode), then
   * the lateral pairs; above them the N - 1 elastic longitudinal modes. */
  double expected[2 * BEADS];
  int ne = 0;
  expected[ne++] = n;
  expected[ne++] = n;
  for (int m = 0; m < BEADS - 1; m++) {
    expected[ne++] = lat_in[m];
    expected[ne++] = lat_out[m];
  }
  gsl_sort(expected, 1, (size_t)ne);
  double worst = 0.0;
  for (int j = 0; j < ne; j++) {
    worst = fmax(worst, fabs(w[j] / expected[j] - 1.0));
    /* Corrections: (L/R)^2 = 2.2e-10 (a symmetric chain has no first-order
     * term), the strain T/EA <= 4e-10 that makes the spacing uneven, the
     * round-off of dgeev eps sqrt(k/(mb n^2)) = 5e-11: 1e-9 bounds their sum. */
    assert_rel(w[j], expected[j], 1e-9);
  }
  double worst_long = 0.0;
  for (int j = 1; j < BEADS; j++) {
    worst_long = fmax(worst_long, fabs(w[ne + j - 1] / chain[j] - 1.0));
    /* The tidal 3 n^2 and the Coriolis coupling add O(n^2/omega^2) = 1.1e-10
     * at the lowest (omega = 9.5e4 n); the axial stiffness is EA/l0 in both. */
    assert_rel(w[ne + j - 1], chain[j], 1e-9);
  }
  cr_log_info("cell-centred chain: worst relative difference %.3e (lateral, %d modes), %.3e (longitudinal)",
              worst, ne, worst_long);
  tb_system_free(sys);
}

/* The modes are those of the vertical at rest, whatever the start: a tilted,
 * spinning, stretched attitude gives the same spectrum bit for bit, and the
 * system is left prepared with its own attitude (its tilted stretch): the
 * vertical at rest is solved into the function's own arrays. */
Test(linear_modes, independent_of_the_initial_attitude)
{
  tb_system *rest = tss_1km(), *tilted = tss_1km();
  const tb_attitude at = {0.2, -0.1, 1e-4, 2e-4, 3.0, 0};
  assert_sim(tilted, tb_system_set_attitude(tilted, &at), TB_SIM_OK);
  assert_sim(tilted, tb_system_prepare(tilted), TB_SIM_OK);
  const double l_tilted = tb_system_equilibrium_length(tilted, 0);
  double w0[MAXM], w1[MAXM];
  const int c0 = tb_system_linear_modes(rest, MAXM, w0), c1 = tb_system_linear_modes(tilted, MAXM, w1);
  cr_assert_eq(c0, 5);
  cr_assert_eq(c1, 5, "count %d (%s)", c1, tb_system_error(tilted));
  for (int j = 0; j < 5; j++) cr_assert_eq(w0[j], w1[j], "mode %d: %.17g vs %.17g", j, w0[j], w1[j]);
  /* the same fixed point, so the same bits */
  cr_assert_eq(tb_system_equilibrium_length(tilted, 0), l_tilted, "the tilted stretch is kept");
  cr_assert_neq(l_tilted, tb_system_equilibrium_length(rest, 0), "the tilt changes the stretch");
  tb_system_free(rest);
  tb_system_free(tilted);
}

/* Damping is ignored: the modes of the undamped model. */
Test(linear_modes, damping_ignored)
{
  tb_system *plain = tss_1km(), *damped = dumbbell_system(1e5, 500.0, 1000.0, 2e4, 500.0);
  double w0[MAXM], w1[MAXM];
  cr_assert_eq(tb_system_linear_modes(plain, MAXM, w0), 5);
  cr_assert_eq(tb_system_linear_modes(damped, MAXM, w1), 5, "%s", tb_system_error(damped));
  for (int j = 0; j < 5; j++) cr_assert_eq(w0[j], w1[j], "mode %d: %.17g vs %.17g", j, w0[j], w1[j]);
  tb_system_free(plain);
  tb_system_free(damped);
}

/* Fewer slots than modes: the lowest ones, and their count. */
Test(linear_modes, max_modes_truncates)
{
  tb_system *sys = tss_1km();
  double all[MAXM], some[3] = {0, 0, 0}, sentinel[1] = {-1.0};
  cr_assert_eq(tb_system_linear_modes(sys, MAXM, all), 5);
  cr_assert_eq(tb_system_linear_modes(sys, 3, some), 3);
  for (int j = 0; j < 3; j++) cr_assert_eq(some[j], all[j], "mode %d", j);
  cr_assert_eq(tb_system_linear_modes(sys, 0, sentinel), 0, "max_modes = 0 returns 0");
  cr_assert_eq(sentinel[0], -1.0, "max_modes = 0 writes nothing");
  cr_assert_eq(tb_system_linear_modes(sys, 0, NULL), 0, "omega may be NULL when max_modes = 0");
  tb_system_free(sys);
}

Test(linear_modes, errors)
{
  double w[MAXM];
  cr_assert_eq(tb_system_linear_modes(NULL, MAXM, w), TB_SIM_EINVAL);

  tb_system *sys = tb_system_create();
  assert_error(sys, tb_system_linear_modes(sys, MAXM, w), TB_SIM_EINVAL, "the system needs at least two bodies");
  tb_system_add_body(sys, "a", 10.0);
  tb_system_add_body(sys, "b", 10.0);
  assert_error(sys, tb_system_linear_modes(sys, MAXM, w), TB_SIM_EINVAL,
               "every pair of consecutive bodies needs one segment (2 bodies, 0 segments)");
  /* an invalid system is reported even when no mode is asked for */
  assert_error(sys, tb_system_linear_modes(sys, 0, NULL), TB_SIM_EINVAL,
               "every pair of consecutive bodies needs one segment (2 bodies, 0 segments)");
  /* too soft: K = k / (m_r n^2) = 2 < 3 (m_r = 5 kg, n^2 = 1.34e-6 s^-2), the
   * tidal stretching wins: prepare's error comes through */
  cr_assert_eq(tb_system_add_segment(sys, "s", 0, 100.0, 2.0 * 5.0 * 1.34e-6 * 100.0, 0.0), 0);
  assert_error_at(sys, tb_system_linear_modes(sys, MAXM, w), TB_SIM_EEQUILIBRIUM,
                  "equilibrium: segment s would be compressed on the vertical", -1, 0);
  /* Tilted 60 deg the along-line pull is a quarter of the vertical's
   * (3 n^2 cos^2 theta): K = 2 / 0.25 = 8 > 3 holds the tilted start, but the
   * vertical at rest, which the modes linearise, has no equilibrium. The
   * system stays prepared with its own start. */
  const tb_attitude tilt = {.theta = M_PI / 3};
  assert_sim(sys, tb_system_set_attitude(sys, &tilt), TB_SIM_OK);
  assert_sim(sys, tb_system_prepare(sys), TB_SIM_OK);
  const double n = tb_system_orbit_rate(sys), l = tb_system_equilibrium_length(sys, 0);
  assert_error_at(sys, tb_system_linear_modes(sys, MAXM, w), TB_SIM_EEQUILIBRIUM,
                  "linear modes: at rest: equilibrium: segment s would be compressed on the vertical", -1, 0);
  cr_assert_eq(tb_system_orbit_rate(sys), n, "the system is left as it was");
  cr_assert_eq(tb_system_equilibrium_length(sys, 0), l);
  tb_system_free(sys);

  sys = tss_1km();
  assert_error(sys, tb_system_linear_modes(sys, -1, w), TB_SIM_EINVAL, "linear modes: max_modes must be >= 0");
  assert_error(sys, tb_system_linear_modes(sys, 2, NULL), TB_SIM_EINVAL, "linear modes: omega is NULL");

  /* No relative equilibrium: eccentric orbits, J3, zonal terms off the equator. */
  const tb_orbit ecc = {T_R300, 0.01, 0.0};
  assert_sim(sys, tb_system_set_orbit(sys, &ecc), TB_SIM_OK);
  assert_error(sys, tb_system_linear_modes(sys, MAXM, w), TB_SIM_EEQUILIBRIUM,
               "linear modes: the orbit is eccentric (e = 0.01): no relative equilibrium to linearise about");
  const tb_orbit inclined = {T_R300, 0.0, 0.5};
  assert_sim(sys, tb_system_set_orbit(sys, &inclined), TB_SIM_OK);
  /* spherical gravity: any inclination is the same problem */
  cr_assert_eq(tb_system_linear_modes(sys, MAXM, w), 5, "%s", tb_system_error(sys));
  const tb_gravity j2 = {T_MU, T_RE, T_J2, 0.0, 0.0, {0, 0, 0}};
  assert_sim(sys, tb_system_set_gravity(sys, &j2), TB_SIM_OK);
  assert_error(sys, tb_system_linear_modes(sys, MAXM, w), TB_SIM_EEQUILIBRIUM,
               "linear modes: zonal gravity in an inclined orbit (0.5 rad): no relative equilibrium to linearise about");
  const tb_gravity j3 = {T_MU, T_RE, 0.0, T_J3, 0.0, {0, 0, 0}};
  const tb_orbit equatorial = {T_R300, 0.0, 0.0};
  assert_sim(sys, tb_system_set_orbit(sys, &equatorial), TB_SIM_OK);
  assert_sim(sys, tb_system_set_gravity(sys, &j3), TB_SIM_OK);
  assert_error(sys, tb_system_linear_modes(sys, MAXM, w), TB_SIM_EEQUILIBRIUM,
               "linear modes: J3 pushes the orbit out of its plane: no relative equilibrium to linearise about");
  /* a retrograde equatorial orbit keeps its equilibrium (sin(pi) = 1.2e-16 passes) */
  const tb_orbit retro = {T_R300, 0.0, M_PI};
  assert_sim(sys, tb_system_set_orbit(sys, &retro), TB_SIM_OK);
  assert_sim(sys, tb_system_set_gravity(sys, &j2), TB_SIM_OK);
  cr_assert_eq(tb_system_linear_modes(sys, MAXM, w), 5, "%s", tb_system_error(sys));
  tb_system_free(sys);
}
