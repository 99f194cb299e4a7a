/*
 * modes.c - modal frequencies of a massive tether (longitudinal, lateral)
 * and of discrete bead chains.
 *
 * Longitudinal waves between end masses and transverse waves on a string
 * between transversely free end masses obey the same problem: u = cos(beta x
 * + phi1) near end 1, with tan(phi_i) = mu_i beta, mu_i = M_i / tether mass
 * and x = s/L. The frequency equation
 *   tan beta = (mu1 + mu2) beta / (mu1 mu2 beta^2 - 1)
 * is tan(beta) = -tan(phi1 + phi2), i.e. beta + phi1 + phi2 = j pi. With the
 * complementary angles psi_i = pi/2 - phi_i = atan2(1, mu_i beta) it reads
 *   G_j(beta) = beta - psi1(beta) - psi2(beta) - (j - 1) pi = 0,
 * G_j strictly increasing (slope >= 1) and pole-free, with
 * G_j((j-1) pi) <= 0 <= G_j(j pi): exactly one root per interval, bracketed
 * without a scan; beta = 0 (rigid translation) is never a root (both ends
 * fixed is handled apart: G_1's root is the trivial 0). Using psi, not phi,
 * keeps full relative precision when heavy end masses push beta_1 to zero.
 */
#include "tb_analytic.h"

#include <float.h>
#include <math.h>
#include <stddef.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h> /* M_PI, which strict C17 + POSIX headers do not declare */
#include <gsl/gsl_roots.h>

static int positive_finite(double x) {
  return isfinite(x) && x > 0.0;
}

static int valid_end_mass(double M) {
  return !isnan(M) && M >= 0.0; /* INFINITY: a fixed end */
}

typedef struct {
  double mu1, mu2; /* end-mass ratios, either may be INFINITY */
  double offset;   /* (j - 1) pi */
} phase_params;

/* pi/2 minus the end's phase; an infinite mass (fixed end) has psi = 0 even
 * at beta = 0, where INFINITY * 0 would give NaN. */
static double end_psi(double mu, double beta) {
  return isinf(mu) ? 0.0 : atan2(1.0, mu * beta);
}

static double phase_residual(double beta, void *params) {
  const phase_params *p = params;
  return beta - end_psi(p->mu1, beta) - end_psi(p->mu2, beta) - p->offset;
}

/* Brent on G_j over [lo, hi]; tolerance a few ulps of beta: G_j has slope
 * >= 1, so beta is as well conditioned as its own representation. */
static int refine_root(gsl_root_fsolver *solver, phase_params *p, double lo, double hi,
                       double *root) {
  double flo = phase_residual(lo, p), fhi = phase_residual(hi, p);
  if (flo == 0.0) {
    *root = lo;
    return TB_ANALYTIC_OK;
  }
  if (fhi == 0.0) {
    *root = hi;
    return TB_ANALYTIC_OK;
  }
  /* Cannot happen for valid input; GSL would abort on a bad bracket. */
  if (!(flo < 0.0 && fhi > 0.0))
    return TB_ANALYTIC_ENOCONVERGE;
  gsl_function F = {phase_residual, p};
  if (gsl_root_fsolver_set(solver, &F, lo, hi) != GSL_SUCCESS)
    return TB_ANALYTIC_ENOCONVERGE;
  for (int iter = 0; iter < 200; iter++) {
    if (gsl_root_fsolver_iterate(solver) != GSL_SUCCESS)
      return TB_ANALYTIC_ENOCONVERGE;
    double a = gsl_root_fsolver_x_lower(solver), b = gsl_root_fsolver_x_upper(solver);
    if (gsl_root_test_interval(a, b, 0.0, 4.0 * DBL_EPSILON) == GSL_SUCCESS) {
      *root = gsl_root_fsolver_root(solver);
      return TB_ANALYTIC_OK;
    }
  }
  return TB_ANALYTIC_ENOCONVERGE;
}

/* First `modes` positive roots beta_j of the end-mass frequency equation. */
static int end_mass_roots(double mu1, double mu2, int modes, double *beta) {
  if (isinf(mu1) && isinf(mu2)) {
    /* fixed-fixed: G_j = beta - (j - 1) pi, whose j = 1 root is the trivial 0 */
    for (int j = 1; j <= modes; j++)
      beta[j - 1] = j * M_PI;
    return TB_ANALYTIC_OK;
  }
  gsl_root_fsolver *solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (solver == NULL)
    return TB_ANALYTIC_ENOCONVERGE;
  int status = TB_ANALYTIC_OK;
  for (int j = 1; j <= modes && status == TB_ANALYTIC_OK; j++) {
    phase_params p = {mu1, mu2, (j - 1) * M_PI};
    /* The root lies in [(j-1) pi, j pi] and G_j is monotone on beta >= 0, so a
     * bracket widened by 0.5 stays valid and is immune to rounding where the
     * root sits on an endpoint (free-free ends: beta_j = j pi exactly). */
    double lo = j == 1 ? 0.0 : (j - 1) * M_PI - 0.5;
    status = refine_root(solver, &p, lo, j * M_PI + 0.5, &beta[j - 1]);
  }
  gsl_root_fsolver_free(solver);
  return status;
}

/* Roots for end masses M1, M2 on a tether of mass m, then omega = beta * scale
 * (scale = wave speed / length). Either output may be NULL, not both; without
 * beta the roots are computed in omega's storage and scaled in place. */
static int end_mass_modes(double M1, double M2, double m, double scale, int modes, double *beta,
                          double *omega) {
  double *b = beta != NULL ? beta : omega;
  int status = end_mass_roots(M1 / m, M2 / m, modes, b);
  if (status != TB_ANALYTIC_OK)
    return status;
  if (omega != NULL)
    for (int j = 0; j < modes; j++)
      omega[j] = b[j] * scale;
  return TB_ANALYTIC_OK;
}

int tb_longitudinal_modes(double M1, double M2, double tether_mass, double EA, double length,
                          int modes, double *beta, double *omega) {
  if (!valid_end_mass(M1) || !valid_end_mass(M2) || !positive_finite(tether_mass) ||
      !positive_finite(EA) || !positive_finite(length) || modes < 1 ||
      (beta == NULL && omega == NULL))
    return TB_ANALYTIC_EDOMAIN;
  /* omega = beta sqrt(EA/rho) / L with rho = m_t / L */
  return end_mass_modes(M1, M2, tether_mass, sqrt(EA / (tether_mass * length)), modes, beta, omega);
}

int tb_lateral_modes_free(double n, int modes, double *omega_in, double *omega_out) {
  if (!positive_finite(n) || modes < 1 || (omega_in == NULL && omega_out == NULL))
    return TB_ANALYTIC_EDOMAIN;
  for (int m = 1; m <= modes; m++) {
    double s = 1.5 * m * (m + 1.0); /* Legendre eigenvalue m(m+1) times the tension scale */
    if (omega_in != NULL)
      omega_in[m - 1] = n * sqrt(s);
    if (omega_out != NULL)
      omega_out[m - 1] = n * sqrt(s + 1.0); /* + the out-of-plane tidal stiffness n^2 */
  }
  return TB_ANALYTIC_OK;
}

int tb_lateral_modes_string(double M1, double M2, double tether_mass, double length, double tension,
                            int modes, double *omega) {
  if (!valid_end_mass(M1) || !valid_end_mass(M2) || !positive_finite(tether_mass) ||
      !positive_finite(length) || !positive_finite(tension) || modes < 1 || omega == NULL)
    return TB_ANALYTIC_EDOMAIN;
  /* Same problem as the longitudinal one with EA -> T: omega = beta c / L,
   * c = sqrt(T / rho). The rigid translation (beta = 0) is never reported. */
  return end_mass_modes(M1, M2, tether_mass, sqrt(tension / (tether_mass * length)), modes, NULL,
                        omega);
}

int tb_chain_modes(int beads, double k, double m, tb_chain_ends ends, double *omega) {
  if (beads < 1 || !positive_finite(k) || !positive_finite(m) || omega == NULL ||
      (ends != TB_ENDS_FIXED_FIXED && ends != TB_ENDS_FREE_FREE))
    return TB_ANALYTIC_EDOMAIN;
  double scale = 2.0 * sqrt(k / m);
  for (int i = 0; i < beads; i++) {
    /* fixed-fixed: j = 1..N over 2(N+1); free-free: j = 0..N-1 over 2N */
    double arg = ends == TB_ENDS_FIXED_FIXED ? (i + 1) * M_PI / (2.0 * (beads + 1))
                                             : i * M_PI / (2.0 * beads);
    omega[i] = scale * sin(arg);
  }
  return TB_ANALYTIC_OK;
}
