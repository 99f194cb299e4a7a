/* Massive-tether longitudinal and lateral modes, discrete chains. */
#include "tb_analytic.h"
#include "tb_test_close.h"

#include <float.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_math.h> /* M_PI */
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_sort_vector.h>
#include <gsl/gsl_vector.h>

#define MODES 12

/* The pole-free frequency equation (mu1 mu2 b^2 - 1) sin b - (mu1 + mu2) b cos b
 * and its derivative, for finite mass ratios. */
static double freq_eq(double b, double mu1, double mu2) {
  return (mu1 * mu2 * b * b - 1.0) * sin(b) - (mu1 + mu2) * b * cos(b);
}

static double freq_eq_prime(double b, double mu1, double mu2) {
  return 2.0 * mu1 * mu2 * b * sin(b) + (mu1 * mu2 * b * b - 1.0) * cos(b) -
         (mu1 + mu2) * (cos(b) - b * sin(b));
}

/* Newton step |f/f'| relative to beta: how far the returned root is from the true one. */
static double newton_step(double b, double mu1, double mu2) {
  return fabs(freq_eq(b, mu1, mu2) / freq_eq_prime(b, mu1, mu2)) / b;
}

Test(longitudinal, design_brief_value) {
  double beta[MODES], omega[MODES], mt = 50.0, EA = 3e5, L = 20e3;
  assert_status(tb_longitudinal_modes(5 * mt, 2 * mt, mt, EA, L, MODES, beta, omega),
                TB_ANALYTIC_OK);
  assert_abs(beta[0], 0.8019296, 1e-7); /* the brief prints 7 decimals */
  for (int j = 0; j < MODES; j++) {
    /* full double precision: a Newton step of a few ulps (f has cancellation
     * of terms ~mu1 mu2 beta^2, ~40 ulps at the highest mode) */
    cr_assert(newton_step(beta[j], 5.0, 2.0) < 64 * DBL_EPSILON, "mode %d: Newton step %g", j + 1,
              newton_step(beta[j], 5.0, 2.0));
    /* one root in each ((j-1) pi, j pi) */
    cr_assert(beta[j] > j * M_PI && beta[j] < (j + 1) * M_PI, "beta_%d = %g", j + 1, beta[j]);
    /* omega = beta sqrt(EA/rho)/L, rho = m_t/L: two roundings */
    assert_rel(omega[j], beta[j] * sqrt(EA / (mt / L)) / L, 4 * DBL_EPSILON);
  }
}

Test(longitudinal, one_fixed_end) {
  /* M1 -> infinity: beta tan beta = m_t / M2 = 0.1 */
  double beta[MODES], mt = 10.0;
  assert_status(tb_longitudinal_modes(INFINITY, 10 * mt, mt, 1e5, 1e3, MODES, beta, NULL),
                TB_ANALYTIC_OK);
  assert_abs(beta[0], 0.31105284, 1e-8); /* printed to 8 decimals */
  for (int j = 0; j < MODES; j++) {
    /* beta tan beta = 0.1 in pole-free form g = beta sin beta - 0.1 cos beta:
     * the Newton step g/g' is the root's error; a few ulps of beta */
    double b = beta[j], g = b * sin(b) - 0.1 * cos(b), gp = 1.1 * sin(b) + b * cos(b);
    cr_assert(fabs(g / gp) <= 8 * DBL_EPSILON * b, "mode %d: Newton step %g", j + 1, g / gp);
    cr_assert(beta[j] > j * M_PI && beta[j] <= (j + 0.5) * M_PI, "beta_%d = %g", j + 1, beta[j]);
  }
  /* second method, the series beta tan beta = b^2 (1 + b^2/3 + 2 b^4/15 + ...):
   * b^2 ~ 0.1/(1 + 0.1/3) misses the b^4 term, ~2/15 * 0.01 ~ 1.3e-3 of b^2 */
  double series = sqrt(0.1 / (1.0 + 0.1 / 3.0));
  assert_rel(beta[0], series, 1e-3);
  /* fixed-point iteration of b^2 = 0.1 / (tan b / b), converging geometrically */
  double b = series;
  for (int i = 0; i < 60; i++)
    b = sqrt(0.1 * b / tan(b));
  assert_rel(beta[0], b, 4 * DBL_EPSILON); /* both converged to the same double, +- ulps */
}

Test(longitudinal, fixed_and_free_limits) {
  double beta[MODES], omega[MODES];
  /* fixed-fixed: beta_j = j pi */
  assert_status(tb_longitudinal_modes(INFINITY, INFINITY, 1.0, 1.0, 1.0, MODES, beta, omega),
                TB_ANALYTIC_OK);
  for (int j = 0; j < MODES; j++) {
    assert_rel(beta[j], (j + 1) * M_PI, DBL_EPSILON);      /* one rounding of j pi */
    assert_rel(omega[j], (j + 1) * M_PI, 2 * DBL_EPSILON); /* times sqrt(1) */
  }
  /* free-free (no end masses): sin beta = 0, beta_j = j pi, the zero mode excluded */
  assert_status(tb_longitudinal_modes(0.0, 0.0, 1.0, 1.0, 1.0, MODES, beta, NULL), TB_ANALYTIC_OK);
  for (int j = 0; j < MODES; j++)
    assert_rel(beta[j], (j + 1) * M_PI, 4 * DBL_EPSILON); /* Brent tolerance */
  /* fixed-free: beta_j = (j - 1/2) pi */
  assert_status(tb_longitudinal_modes(INFINITY, 0.0, 1.0, 1.0, 1.0, MODES, beta, NULL),
                TB_ANALYTIC_OK);
  for (int j = 0; j < MODES; j++)
    assert_rel(beta[j], (j + 0.5) * M_PI, 4 * DBL_EPSILON); /* Brent tolerance */
}

Test(longitudinal, heavy_end_masses_approach_the_massless_spring) {
  /* omega_1^2 -> (EA/L)/m_r; from the phase form, to first order in m_t/M:
   * omega_1/omega_0 = 1 - (mu1^-3 + mu2^-3) / (6 (1/mu1 + 1/mu2)^2)
   * (equal masses: 1 - m_t/(12 M)), remainder O((m_t/M)^2). */
  const double ratios[][2] = {{1e3, 1e3}, {1e4, 3e3}, {1e5, 1e2}, {1e6, 1e6}};
  double mt = 20.0, EA = 3e5, L = 20e3;
  for (size_t i = 0; i < sizeof ratios / sizeof ratios[0]; i++) {
    double mu1 = ratios[i][0], mu2 = ratios[i][1], M1 = mu1 * mt, M2 = mu2 * mt, omega;
    assert_status(tb_longitudinal_modes(M1, M2, mt, EA, L, 1, NULL, &omega), TB_ANALYTIC_OK);
    double mr = M1 * M2 / (M1 + M2), omega0 = sqrt(EA / L / mr);
    double s = 1.0 / mu1 + 1.0 / mu2;
    double first = (pow(mu1, -3) + pow(mu2, -3)) / (6.0 * s * s);
    double mumin = fmin(mu1, mu2);
    /* second order: bounded by (m_t / M_min)^2, plus the roundings of the ratio */
    assert_abs(omega / omega0 - 1.0, -first, 1.0 / (mumin * mumin) + 8 * DBL_EPSILON);
    cr_assert(omega < omega0, "tether inertia lowers the frequency");
    /* the root keeps full relative precision though beta_1 ~ sqrt(1/mu) is small:
     * a Newton step of a few ulps (the cancellation in f costs ~1 ulp here) */
    double b;
    assert_status(tb_longitudinal_modes(M1, M2, mt, EA, L, 1, &b, NULL), TB_ANALYTIC_OK);
    cr_assert(newton_step(b, mu1, mu2) < 16 * DBL_EPSILON, "Newton step %g of beta = %g",
              newton_step(b, mu1, mu2), b);
  }
}

Test(longitudinal, rejects_invalid_arguments) {
  double beta[2], omega[2];
  assert_status(tb_longitudinal_modes(1.0, 1.0, 1.0, 1.0, 1.0, 0, beta, omega),
                TB_ANALYTIC_EDOMAIN);
  assert_status(tb_longitudinal_modes(NAN, 1.0, 1.0, 1.0, 1.0, 2, beta, omega),
                TB_ANALYTIC_EDOMAIN);
  assert_status(tb_longitudinal_modes(1.0, -1.0, 1.0, 1.0, 1.0, 2, beta, omega),
                TB_ANALYTIC_EDOMAIN);
  assert_status(tb_longitudinal_modes(1.0, 1.0, 0.0, 1.0, 1.0, 2, beta, omega),
                TB_ANALYTIC_EDOMAIN);
  assert_status(tb_longitudinal_modes(1.0, 1.0, 1.0, -1.0, 1.0, 2, beta, omega),
                TB_ANALYTIC_EDOMAIN);
  assert_status(tb_longitudinal_modes(1.0, 1.0, 1.0, 1.0, INFINITY, 2, beta, omega),
                TB_ANALYTIC_EDOMAIN);
  assert_status(tb_longitudinal_modes(1.0, 1.0, 1.0, 1.0, 1.0, 2, NULL, NULL), TB_ANALYTIC_EDOMAIN);
}

Test(lateral_free, legendre_modes) {
  double n = 1.1e-3, in[3], out[3];
  assert_status(tb_lateral_modes_free(n, 3, in, out), TB_ANALYTIC_OK);
  /* 1.5 m (m + 1) = 3, 9, 18; out-of-plane adds 1: 4, 10, 19. One sqrt and product each. */
  const double in2[] = {3.0, 9.0, 18.0}, out2[] = {4.0, 10.0, 19.0};
  for (int m = 0; m < 3; m++) {
    assert_rel(in[m], n * sqrt(in2[m]), 2 * DBL_EPSILON);
    assert_rel(out[m], n * sqrt(out2[m]), 2 * DBL_EPSILON);
  }
  /* m = 1 is the rigid pendulum: the small-amplitude libration frequencies */
  assert_rel(in[0], tb_libration_omega_in(n), 2 * DBL_EPSILON);
  assert_rel(out[0], tb_libration_omega_out(n), 2 * DBL_EPSILON);
  assert_status(tb_lateral_modes_free(n, 2, NULL, out), TB_ANALYTIC_OK);
  assert_rel(out[1], n * sqrt(10.0), 2 * DBL_EPSILON); /* as above */
  assert_status(tb_lateral_modes_free(n, 0, in, out), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_lateral_modes_free(-n, 2, in, out), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_lateral_modes_free(n, 2, NULL, NULL), TB_ANALYTIC_EDOMAIN);
}

Test(lateral_string, fixed_ends) {
  double omega[MODES], mt = 40.0, L = 10e3, T = 50.0, c = sqrt(T / (mt / L));
  assert_status(tb_lateral_modes_string(INFINITY, INFINITY, mt, L, T, MODES, omega),
                TB_ANALYTIC_OK);
  for (int j = 0; j < MODES; j++)
    assert_rel(omega[j], (j + 1) * M_PI * c / L, 4 * DBL_EPSILON); /* a few roundings */
}

/* Residual of the end-2 condition M2 u_tt = -T u_s at s = L, for the shape that
 * satisfies the end-1 condition M1 u_tt = T u_s at s = 0, at kL = beta:
 * u = A cos ks + B sin ks with -M1 w^2 A = T k B (a fixed end: A = 0). Built
 * from the boundary conditions alone, not from the frequency equation. */
static double string_end_residual(double beta, double M1, double M2, double mt, double L,
                                  double T) {
  double c = sqrt(T / (mt / L)), k = beta / L, w2 = (c * k) * (c * k);
  double A = 1.0, B = -M1 * w2 / (T * k);
  if (isinf(M1)) {
    A = 0.0;
    B = 1.0;
  }
  double uL = A * cos(beta) + B * sin(beta), upL = k * (-A * sin(beta) + B * cos(beta));
  return -M2 * w2 * uL + T * upL;
}

Test(lateral_string, end_masses_satisfy_the_boundary_conditions) {
  const double masses[][2] = {{5.0, 2.0}, {1.0, 1.0}, {0.0, 3.0}, {INFINITY, 0.5}, {0.0, 0.0}};
  double mt = 40.0, L = 10e3, T = 50.0, c = sqrt(T / (mt / L));
  for (size_t i = 0; i < sizeof masses / sizeof masses[0]; i++) {
    double M1 = masses[i][0] * mt, M2 = masses[i][1] * mt, omega[MODES];
    assert_status(tb_lateral_modes_string(M1, M2, mt, L, T, MODES, omega), TB_ANALYTIC_OK);
    for (int j = 0; j < MODES; j++) {
      cr_assert(omega[j] > 0.0, "rigid translation is not reported");
      if (j > 0)
        cr_assert(omega[j] > omega[j - 1], "modes ascend");
      double b = omega[j] * L / c, h = 1e-6;
      double r = string_end_residual(b, M1, M2, mt, L, T);
      double rp = (string_end_residual(b * (1 + h), M1, M2, mt, L, T) -
                   string_end_residual(b * (1 - h), M1, M2, mt, L, T)) /
                  (2.0 * b * h);
      /* Newton step = the root's error in beta: the returned root's few ulps
       * plus the rounding of omega L / c and of cos/sin at beta */
      cr_assert(fabs(r / rp) <= 32 * DBL_EPSILON * b, "masses %g, %g, mode %d: Newton step %g",
                masses[i][0], masses[i][1], j + 1, r / rp);
    }
  }
}

Test(lateral_string, same_equation_as_longitudinal) {
  double mt = 40.0, L = 10e3, T = 50.0, omega[MODES], beta[MODES];
  assert_status(tb_lateral_modes_string(5 * mt, 2 * mt, mt, L, T, MODES, omega), TB_ANALYTIC_OK);
  assert_status(tb_longitudinal_modes(5 * mt, 2 * mt, mt, T, L, MODES, beta, NULL), TB_ANALYTIC_OK);
  for (int j = 0; j < MODES; j++)
    assert_rel(omega[j] * L / sqrt(T / (mt / L)), beta[j], 4 * DBL_EPSILON); /* a few roundings */
  assert_abs(omega[0] * L / sqrt(T / (mt / L)), 0.8019296, 1e-7);            /* the brief's value */
  assert_status(tb_lateral_modes_string(1.0, 1.0, 1.0, 1.0, 0.0, 2, omega), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_lateral_modes_string(1.0, 1.0, 1.0, 1.0, 1.0, 0, omega), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_lateral_modes_string(1.0, 1.0, 1.0, 1.0, 1.0, 2, NULL), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_lateral_modes_string(1.0, NAN, 1.0, 1.0, 1.0, 2, omega), TB_ANALYTIC_EDOMAIN);
}

/* Eigenvalues k_ij / m of the chain's tridiagonal stiffness matrix, ascending (GSL). */
static void chain_eigenvalues(int N, double k, double m, int ends, double *lambda) {
  gsl_matrix *S = gsl_matrix_calloc(N, N);
  gsl_vector *eval = gsl_vector_alloc(N);
  gsl_eigen_symm_workspace *w = gsl_eigen_symm_alloc(N);
  cr_assert(S && eval && w, "allocation");
  for (int i = 0; i < N; i++) {
    /* fixed ends: every bead has two springs; free ends: the end beads one */
    double springs = 2.0;
    if (ends == TB_ENDS_FREE_FREE)
      springs = (double)((i > 0) + (i < N - 1));
    gsl_matrix_set(S, i, i, springs * k / m);
    if (i + 1 < N) {
      gsl_matrix_set(S, i, i + 1, -k / m);
      gsl_matrix_set(S, i + 1, i, -k / m);
    }
  }
  cr_assert_eq(gsl_eigen_symm(S, eval, w), GSL_SUCCESS, "eigen solve");
  gsl_sort_vector(eval);
  for (int i = 0; i < N; i++)
    lambda[i] = gsl_vector_get(eval, i);
  gsl_eigen_symm_free(w);
  gsl_vector_free(eval);
  gsl_matrix_free(S);
}

Test(chain, closed_forms_match_the_stiffness_matrix) {
  const int sizes[] = {1, 2, 3, 7, 20, 50};
  const tb_chain_ends ends[] = {TB_ENDS_FIXED_FIXED, TB_ENDS_FREE_FREE};
  double k = 37.0, m = 2.5, omega[50], lambda[50];
  for (size_t e = 0; e < 2; e++) {
    for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
      int N = sizes[s];
      assert_status(tb_chain_modes(N, k, m, ends[e], omega), TB_ANALYTIC_OK);
      chain_eigenvalues(N, k, m, ends[e], lambda);
      for (int j = 0; j < N; j++) {
        if (ends[e] == TB_ENDS_FREE_FREE && j == 0) {
          cr_assert_eq(omega[0], 0.0, "free-free starts with the zero mode");
          /* the eigensolver's zero is eps * ||S|| ~ 4 eps k/m */
          assert_abs(lambda[0], 0.0, 64 * DBL_EPSILON * 4.0 * k / m);
          continue;
        }
        /* QR eigenvalue error ~ eps ||S|| <= 4 eps k/m, relative to the smallest
         * lambda ~ (pi/(N+1))^2 k/m: < 1e-12 up to N = 50 */
        assert_rel(omega[j] * omega[j], lambda[j], 1e-12);
      }
    }
  }
}

Test(chain, rejects_invalid_arguments) {
  double omega[2];
  assert_status(tb_chain_modes(0, 1.0, 1.0, TB_ENDS_FIXED_FIXED, omega), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_chain_modes(2, 0.0, 1.0, TB_ENDS_FIXED_FIXED, omega), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_chain_modes(2, 1.0, NAN, TB_ENDS_FREE_FREE, omega), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_chain_modes(2, 1.0, 1.0, (tb_chain_ends)7, omega), TB_ANALYTIC_EDOMAIN);
  assert_status(tb_chain_modes(2, 1.0, 1.0, TB_ENDS_FREE_FREE, NULL), TB_ANALYTIC_EDOMAIN);
}
