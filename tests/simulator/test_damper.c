/*
 * test_damper.c - the longitudinal damper (a spring in series with a
 * dashpot, in parallel with a segment; docs/analytic/longitudinal-damper.md): its Jacobian
 * entries against differences, the measured decay of a dumbbell's
 * longitudinal mode against the derived one for dashpots about the tuned
 * optimum, and the negative controls (no damper, a locked dashpot).
 */
#include "sim_test.h"

#include "tb_analytic.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit.h>
#include <gsl/gsl_multimin.h>
#include <gsl/gsl_poly.h>

/* Three bodies, dampers on both segments (Kelvin-Voigt on the second too),
 * J2 + J3 + J4, an inclined orbit, tilted with rates. */
static tb_system *damped_chain(void)
{
  tb_system *sys = tb_system_create();
  cr_assert_not_null(sys);
  const tb_gravity g = {T_MU, T_RE, T_J2, T_J3, T_J4, {0, 0, 0}};
  const tb_orbit o = {T_R300, 0.0, 51.6 * M_PI / 180};
  const tb_attitude at = {.theta = 0.3, .phi = -0.2, .theta_rate = 2e-4, .phi_rate = -1.5e-4};
  assert_sim(sys, tb_system_set_gravity(sys, &g), TB_SIM_OK);
  assert_sim(sys, tb_system_set_orbit(sys, &o), TB_SIM_OK);
  assert_sim(sys, tb_system_set_attitude(sys, &at), TB_SIM_OK);
  cr_assert_eq(tb_system_add_body(sys, "lower", 80.0), 0);
  cr_assert_eq(tb_system_add_body(sys, "middle", 60.0), 1);
  cr_assert_eq(tb_system_add_body(sys, "upper", 100.0), 2);
  cr_assert_eq(tb_system_add_segment(sys, "seg1", 0, 400.0, 1e5, 0), 0);
  cr_assert_eq(tb_system_add_segment(sys, "seg2", 1, 600.0, 2e5, 5e5), 1);
  assert_sim(sys, tb_system_set_damper(sys, 0, 250.0, 900.0), TB_SIM_OK);
  assert_sim(sys, tb_system_set_damper(sys, 1, 333.0, 2500.0), TB_SIM_OK);
  return sys;
}

/*
 * Every column of the Jacobian against central differences of the state
 * equations, off equilibrium: bodies moved along the line by 1e-3 of their
 * distance from body 0, sideways by metres, with relative velocities of
 * cm/s, and each dashpot 5 cm off its segment's stretch (the damper's
 * force 12-17 N, below the tension: taut). Step 1e-6 of the component's
 * scale (1000 m for lengths, n 1000 m for speeds); tolerance as in
 * test_jacobian.c: 1e-7 |J| (truncation) + 64 eps max|f| / h (rounding)
 * + 8 eps a_zonal / h (the zonal tidal difference).
 */
Test(damper, jacobian_matches_differences)
{
  tb_system *sys = damped_chain();
  const int n = tb_system_state_size(sys);
  cr_assert_eq(n, 6 * 3 + 2, "one state per damper after the bodies'");
  double y[20], yp[20], ym[20], fp[20], fm[20], J[400];
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  /* the dampers start relaxed: each dashpot at its segment's equilibrium stretch */
  assert_rel(y[18], tb_system_equilibrium_length(sys, 0) - 400.0, 1e-12);
  assert_rel(y[19], tb_system_equilibrium_length(sys, 1) - 600.0, 1e-12);
  const double e[3] = {cos(-0.2) * cos(0.3), cos(-0.2) * sin(0.3), sin(-0.2)};
  static const double dp[3][3] = {{0.7, -1.3, 2.1}, {-2.4, 0.9, -0.5}, {1.6, 3.2, -1.1}};
  static const double dv[3][3] = {{0.03, -0.02, 0.01}, {-0.015, 0.04, -0.025}, {0.02, 0.01, 0.035}};
  double s = 0;
  for (int i = 0; i < 3; i++) {
    if (i > 0) s += tb_system_equilibrium_length(sys, i - 1);
    const double pe = dp[i][0] * e[0] + dp[i][1] * e[1] + dp[i][2] * e[2];
    for (int j = 0; j < 3; j++) {
      y[6 * i + j] += 1e-3 * s * e[j] + (dp[i][j] - pe * e[j]);
      y[6 * i + 3 + j] += dv[i][j];
    }
  }
  y[18] += 0.05, y[19] -= 0.05;
  assert_sim(sys, tb_system_jacobian_dense(sys, 1234.5, y, J), TB_SIM_OK);
  const double zonal = 3 * (fabs(T_J2) + fabs(T_J3) + fabs(T_J4)) * T_MU / (T_R300 * T_R300);
  int damper_entries = 0;
  for (int j = 0; j < n; j++) {
    const double h = 1e-6 * (j >= 18 || j % 6 < 3 ? 1000.0 : 1.2e-3 * 1000.0);
    memcpy(yp, y, sizeof y);
    memcpy(ym, y, sizeof y);
    yp[j] += h, ym[j] -= h;
    assert_sim(sys, tb_system_rhs(sys, 1234.5, yp, fp), TB_SIM_OK);
    assert_sim(sys, tb_system_rhs(sys, 1234.5, ym, fm), TB_SIM_OK);
    const double step = yp[j] - ym[j];
    for (int i = 0; i < n; i++) {
      const double fd = (fp[i] - fm[i]) / step, Jij = J[i * n + j];
      const double tol = 1e-7 * fabs(Jij) + (64 * DBL_EPSILON * fmax(fabs(fp[i]), fabs(fm[i])) + 8 * DBL_EPSILON * zonal) / step;
      cr_assert(fabs(fd - Jij) <= tol, "J[%d][%d] = %.15e, differences %.15e (diff %.3e > %.3e)", i, j, Jij, fd,
                fabs(fd - Jij), tol);
      damper_entries += (i >= 18 || j >= 18) && Jij != 0;
    }
  }
  /* rows z: 3 + 3 positions and z itself, columns z: 3 + 3 velocities and
   * z itself, the diagonal counted once: 13 per damper */
  cr_assert_eq(damper_entries, 26, "%d non-zero entries in the dampers' rows and columns", damper_entries);
  tb_system_free(sys);
}

Test(damper, builder_refusals_and_removal)
{
  tb_system *sys = damped_chain();
  assert_error_at(sys, tb_system_set_damper(sys, 2, 1.0, 1.0), TB_SIM_EINVAL, "damper: no segment 2 (of 2)", -1, 2);
  assert_error_at(sys, tb_system_set_damper(sys, 1, 1.0, -1.0), TB_SIM_EINVAL,
                  "seg2: damper: stiffness and dashpot must be positive and finite", -1, 1);
  assert_error(sys, tb_system_set_damper(sys, 1, NAN, 1.0), TB_SIM_EINVAL,
               "seg2: damper: stiffness and dashpot must be positive and finite");
  cr_assert_eq(tb_system_state_size(sys), 20);
  assert_sim(sys, tb_system_set_damper(sys, 0, 0.0, 0.0), TB_SIM_OK);
  cr_assert_eq(tb_system_state_size(sys), 19, "removed: one state fewer");
  assert_sim(sys, tb_system_set_damper(sys, 0, 0.0, 0.0), TB_SIM_OK);
  cr_assert_eq(tb_system_state_size(sys), 19, "removing twice removes once");
  assert_sim(sys, tb_system_set_damper(sys, 1, 400.0, 100.0), TB_SIM_OK);
  cr_assert_eq(tb_system_state_size(sys), 19, "replacing keeps one state");
  tb_system_free(sys);
}

/* The ring-down dumbbell: 2 x 5000 kg on 10 km, EA = 2.5e5 N (k = 25 N/m,
 * omega0 = sqrt(k/m_r) = 0.1 rad/s), point-mass gravity, 300 km equatorial
 * circular orbit; the damper's spring kd = k (the segment's stiffness at
 * the start). */
#define D_EA 2.5e5
#define D_L0 1.0e4
#define D_M 5000.0
#define D_K (D_EA / D_L0)

typedef struct {
  double decay, omega, zeta; /* measured: 1/s, rad/s */
  double real_decay;         /* the damper's non-oscillating root, 1/s */
  double rms;                /* the fit's residual, m */
} ringdown;

/* Variable projection: for given (decay, omega, real root), the linear
 * least squares of x(t) = e^(-decay t) (a cos omega t + b sin omega t)
 * + c e^(-real t) + d0 + d1 cos w_lib t + d2 sin w_lib t (the libration,
 * its frequency known); returns its residual sum of squares. */
enum { NBASIS = 6 };
typedef struct {
  const double *t, *x;
  size_t n;
  double w_lib;
} fit_data;

static double fit_residual(const gsl_vector *v, void *p)
{
  fit_data *f = p;
  const double s = gsl_vector_get(v, 0), w = gsl_vector_get(v, 1), lam = gsl_vector_get(v, 2);
  if (!(s > 0) || !(w > 0) || !(lam > 0)) return 1e300;
  gsl_matrix *X = gsl_matrix_alloc(f->n, NBASIS), *cov = gsl_matrix_alloc(NBASIS, NBASIS);
  gsl_vector *y = gsl_vector_alloc(f->n), *c = gsl_vector_alloc(NBASIS);
  gsl_multifit_linear_workspace *ws = gsl_multifit_linear_alloc(f->n, NBASIS);
  cr_assert(X && cov && y && c && ws);
  const double t0 = f->t[0];
  for (size_t i = 0; i < f->n; i++) {
    const double tau = f->t[i] - t0, e = exp(-s * tau);
    gsl_matrix_set(X, i, 0, e * cos(w * tau));
    gsl_matrix_set(X, i, 1, e * sin(w * tau));
    gsl_matrix_set(X, i, 2, exp(-lam * tau));
    gsl_matrix_set(X, i, 3, 1.0);
    gsl_matrix_set(X, i, 4, cos(f->w_lib * tau));
    gsl_matrix_set(X, i, 5, sin(f->w_lib * tau));
    gsl_vector_set(y, i, f->x[i]);
  }
  double chisq = 1e300;
  if (gsl_multifit_linear(X, y, c, cov, &chisq, ws)) chisq = 1e300;
  gsl_multifit_linear_free(ws);
  gsl_matrix_free(X), gsl_matrix_free(cov);
  gsl_vector_free(y), gsl_vector_free(c);
  return chisq;
}

/* The undamped dumbbell of the ring-down tests: two D_M bodies on a D_L0
 * segment in a circular equatorial orbit (point-mass gravity), started
 * radial at `stretch` times its static stretch. */
static tb_system *ringing_dumbbell(double stretch)
{
  tb_system *sys = tb_system_create();
  cr_assert_not_null(sys);
  const tb_gravity g = {T_MU, T_RE, 0, 0, 0, {0, 0, 0}};
  const tb_orbit o = {T_R300, 0.0, 0.0};
  const tb_attitude at = {.stretch = stretch};
  assert_sim(sys, tb_system_set_gravity(sys, &g), TB_SIM_OK);
  assert_sim(sys, tb_system_set_orbit(sys, &o), TB_SIM_OK);
  assert_sim(sys, tb_system_set_attitude(sys, &at), TB_SIM_OK);
  cr_assert_eq(tb_system_add_body(sys, "lower", D_M), 0);
  cr_assert_eq(tb_system_add_body(sys, "upper", D_M), 1);
  cr_assert_eq(tb_system_add_segment(sys, "tether", 0, D_L0, D_EA, 0), 0);
  return sys;
}

/*
 * Runs the dumbbell stretched by 1 m at t = 0 (the tether's static stretch
 * is 4.0 m: it stays taut), dashpot c (0: no damper), rows every 0.5 s, and
 * measures its longitudinal mode by fitting l(t) over [from, to] periods
 * (of 2 pi/omega0) with the damped pair, the damper's real root (it
 * decays slower than the pair for dashpots above the optimum) and the
 * libration at w_lib (the ringing start excites it, and its rate
 * modulates the static stretch: 2e-4 m over its 3100 s period). The fit
 * (GSL's simplex over decay, omega and the real root, linear least squares
 * for the rest) starts from `guess` (decay, omega, real root).
 */
static ringdown ring_down_with(bool series, double c, double from, double to, const double guess[3], double w_lib);
static ringdown ring_down(double c, double from, double to, const double guess[3], double w_lib)
{
  return ring_down_with(false, c, from, to, guess, w_lib);
}

/* The same with the damper in parallel (series false) or a unit kd = k in
 * series with the tether (tb_system_set_series_damper). */
static ringdown ring_down_with(bool series, double c, double from, double to, const double guess[3], double w_lib)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "ringdown.csv", path, sizeof path);
  tb_system *sys = ringing_dumbbell(1.0);
  if (c > 0)
    assert_sim(sys, series ? tb_system_set_series_damper(sys, 0, D_K, c) : tb_system_set_damper(sys, 0, D_K, c),
               TB_SIM_OK);
  const double T = 2 * M_PI / 0.1;
  const tb_run_options opt = {TB_INTEGRATOR_BDF, 1e-12, ceil(to * T), 0.5, 0};
  assert_sim(sys, tb_system_run(sys, &opt, path, NULL, NULL, NULL), TB_SIM_OK);
  const double leq = tb_system_equilibrium_length(sys, 0);
  tb_system_free(sys);
  tb_table *t = tb_table_create();
  cr_assert_eq(tb_table_load(t, path), 0, "%s", tb_table_error(t));
  const double *tt = tb_table_column(t, "t"), *L = tb_table_column(t, "tether.length");
  cr_assert(tt && L);
  cr_assert_eq(tb_table_column(t, "tether.damper_force") != NULL, c > 0, "tether.damper_force with the damper only");
  const size_t rows = tb_table_rows(t);
  double *ts = malloc(rows * sizeof *ts), *xs = malloc(rows * sizeof *xs);
  cr_assert(ts && xs);
  size_t n = 0;
  for (size_t i = 0; i < rows; i++)
    if (tt[i] >= from * T) ts[n] = tt[i], xs[n] = L[i] - leq, n++;
  tb_table_free(t);
  fit_data f = {ts, xs, n, w_lib};
  gsl_multimin_function fn = {fit_residual, 3, &f};
  gsl_vector *x = gsl_vector_alloc(3), *step = gsl_vector_alloc(3);
  gsl_multimin_fminimizer *m = gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, 3);
  cr_assert(x && step && m);
  for (int j = 0; j < 3; j++) gsl_vector_set(x, j, guess[j]), gsl_vector_set(step, j, 0.05 * guess[j]);
  gsl_multimin_fminimizer_set(m, &fn, x, step);
  int status = GSL_CONTINUE;
  for (int it = 0; it < 2000 && status == GSL_CONTINUE; it++) {
    if (gsl_multimin_fminimizer_iterate(m)) break;
    status = gsl_multimin_test_size(gsl_multimin_fminimizer_size(m), 1e-12);
  }
  cr_assert_eq(status, GSL_SUCCESS, "the fit did not converge");
  ringdown r = {.decay = gsl_vector_get(m->x, 0), .omega = gsl_vector_get(m->x, 1),
                .real_decay = gsl_vector_get(m->x, 2)};
  r.rms = sqrt(fit_residual(m->x, &f) / (double)n);
  r.zeta = r.decay / hypot(r.decay, r.omega);
  gsl_multimin_fminimizer_free(m);
  gsl_vector_free(x), gsl_vector_free(step);
  free(ts), free(xs);
  return r;
}

static tb_dumbbell_damped_modes expected_modes(double c)
{
  const tb_dumbbell d = {.mu = T_MU, .radius = T_R300, .Re = T_RE, .m1 = D_M, .m2 = D_M, .EA = D_EA, .length = D_L0};
  tb_dumbbell_damped_modes m;
  cr_assert_eq(tb_dumbbell_maxwell(&d, D_K, c, &m), TB_ANALYTIC_OK);
  return m;
}

/* The element's real root (the dashpot's creep), from its cubic
 * m c s^3 + m kd s^2 + c (k + kd) s + k kd (m = m_r): 1/s. */
static double real_root(double c)
{
  const double m = D_M / 2, a[4] = {D_K * D_K, c * 2 * D_K, m * D_K, m * c};
  double z[6];
  gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc(4);
  cr_assert_not_null(w);
  cr_assert_eq(gsl_poly_complex_solve(a, 4, w, z), GSL_SUCCESS);
  gsl_poly_complex_workspace_free(w);
  for (int i = 0; i < 3; i++)
    if (z[2 * i + 1] == 0) return -z[2 * i];
  cr_assert_fail("no real root");
  return NAN;
}

/*
 * The measured decay and frequency against the derived ones (the in-orbit
 * quintic, tb_dumbbell_maxwell) for c/c_opt = 1/4, 1/2, 1, 2, 4: the table
 * of docs/analytic/longitudinal-damper.md. The fit starts 20 % off in decay, 3 % in omega and
 * 30 % in the real root: it must move to the measurement. Tolerance 1e-6
 * of omega on decay and omega: measured within 7.7e-8 (the quintic's
 * neglected O((L/R)^2) and the fit's residual, ~1e-9 m of a 0.1 m
 * signal); at c/c_opt = 1/4 a dashpot 2e-5 off already fails it. The real
 * root, a weaker fit parameter (it is not oscillating), to 1 % of its
 * element value (the orbit's 1/K = 1.3e-4 and the fit) where it has not
 * died out before the fit's window. The optimum's
 * measured damping ratio is the largest.
 */
Test(damper, measured_decay_matches_the_derivation_and_the_optimum_is_best, .timeout = 120)
{
  tb_damper_tuned tuned;
  cr_assert_eq(tb_damper_tuning(D_K, D_K, D_M / 2, &tuned), TB_ANALYTIC_OK);
  static const double factor[5] = {0.25, 0.5, 1.0, 2.0, 4.0};
  double zeta[5];
  for (int i = 0; i < 5; i++) {
    const double c = factor[i] * tuned.dashpot, lam = real_root(c);
    const tb_dumbbell_damped_modes m = expected_modes(c);
    const double guess[3] = {1.2 * m.decay_longitudinal, 0.97 * m.omega_longitudinal, 0.7 * lam};
    const ringdown r = ring_down(c, 1.0, 8.0, guess, m.omega_libration);
    const double zx = m.decay_longitudinal / hypot(m.decay_longitudinal, m.omega_longitudinal);
    cr_log_info("c/c_opt %.2f (c = %.4f N s/m): zeta measured %.6f, derived %.6f; decay %.6e 1/s (derived %.6e), "
                "omega %.6f rad/s (%.6f), real root %.5f 1/s (%.5f), fit rms %.1e m; differences / omega: decay %.1e, "
                "omega %.1e",
                factor[i], c, r.zeta, zx, r.decay, m.decay_longitudinal, r.omega, m.omega_longitudinal, r.real_decay,
                lam, r.rms, fabs(r.decay - m.decay_longitudinal) / m.omega_longitudinal,
                fabs(r.omega - m.omega_longitudinal) / m.omega_longitudinal);
    cr_assert(fabs(r.decay - m.decay_longitudinal) <= 1e-6 * m.omega_longitudinal,
              "c/c_opt %g: decay %.8e measured, %.8e derived", factor[i], r.decay, m.decay_longitudinal);
    cr_assert(fabs(r.omega - m.omega_longitudinal) <= 1e-6 * m.omega_longitudinal,
              "c/c_opt %g: omega %.8e measured, %.8e derived", factor[i], r.omega, m.omega_longitudinal);
    /* the real root is measurable where it is still there at the fit's
     * start (one period, 2 pi/omega0): e^(-lambda t) above e^-8 */
    if (lam * 2 * M_PI / 0.1 < 8)
      cr_assert(fabs(r.real_decay - lam) <= 1e-2 * lam, "c/c_opt %g: real root %.6e measured, %.6e", factor[i],
                r.real_decay, lam);
    zeta[i] = r.zeta;
  }
  /* the tuned dashpot damps best, by more than the tolerance */
  for (int i = 0; i < 5; i++)
    if (i != 2)
      cr_assert_lt(zeta[i], zeta[2] - 1e-3, "c/c_opt %g: zeta %.6f >= the optimum's %.6f", factor[i], zeta[i], zeta[2]);
  /* and the optimum is the closed form's (the element alone), to the
   * orbit's 1/K = 1.3e-4 and the tolerance above */
  cr_assert(fabs(zeta[2] - tuned.zeta) <= 1e-3 * tuned.zeta, "zeta %.6f, closed form %.6f", zeta[2], tuned.zeta);
}

/* Negative controls: without the damper, and with the dashpot locked (1e6
 * times the optimum: a parallel spring), the mode does not decay, and the
 * check above (1e-6 omega) fails by far; so does a dashpot 2e-5 off at c_opt/4. */
Test(damper, negative_controls_no_damper_or_locked_dashpot_do_not_decay, .timeout = 120)
{
  tb_damper_tuned tuned;
  cr_assert_eq(tb_damper_tuning(D_K, D_K, D_M / 2, &tuned), TB_ANALYTIC_OK);
  const tb_dumbbell_damped_modes m = expected_modes(tuned.dashpot);
  const double guess[3] = {m.decay_longitudinal, 0.1, 0.1};
  const ringdown off = ring_down(0.0, 1.0, 8.0, guess, m.omega_libration);
  const double guess2[3] = {m.decay_longitudinal, 0.14, 0.1};
  const ringdown locked = ring_down(1e6 * tuned.dashpot, 1.0, 8.0, guess2, m.omega_libration);
  cr_log_info("no damper: decay %.3e 1/s, omega %.6f; locked: decay %.3e, omega %.6f (tuned: %.6e)", off.decay,
              off.omega, locked.decay, locked.omega, m.decay_longitudinal);
  /* no decay: measured 1.4e-11 1/s without the damper, 4.2e-8 locked (its
   * damping ratio ~3e-7 at 1e6 c_opt); the tuned one's is 0.21 omega */
  cr_assert(fabs(off.decay) < 1e-5 * off.omega, "no damper: decay %.3e", off.decay);
  cr_assert(fabs(locked.decay) < 1e-5 * locked.omega, "locked: decay %.3e", locked.decay);
  cr_assert_gt(fabs(off.decay - m.decay_longitudinal), 1e4 * 1e-6 * m.omega_longitudinal);
  /* the locked dashpot is a spring kd in parallel: omega0 sqrt(2) (both
   * carry the same O(1/K) orbit terms: 1e-4) */
  assert_rel(locked.omega, sqrt(2.0) * off.omega, 1e-4);
  /* the smallest error the check exists for: the dashpot 2e-5 off at c_opt/4 (decay ~ c there: 1.5e-6 omega) */
  const double c = 0.25 * tuned.dashpot;
  const tb_dumbbell_damped_modes right = expected_modes(c), wrong = expected_modes(c * (1 + 2e-5));
  const double guess3[3] = {1.2 * wrong.decay_longitudinal, 0.97 * wrong.omega_longitudinal, 0.7 * real_root(c)};
  const ringdown r = ring_down(c * (1 + 2e-5), 1.0, 8.0, guess3, m.omega_libration);
  cr_assert_gt(fabs(r.decay - right.decay_longitudinal), 1e-6 * right.omega_longitudinal,
               "a dashpot 2e-5 off: decay %.10e, the right one's %.10e", r.decay, right.decay_longitudinal);
}

/* Tension-only with the damper: a ringing start of 10 m, beyond the 4.0 m
 * static stretch, makes the segment go slack (contracted below its
 * unstretched length) while the damper's dashpot still carries its own
 * elongation; the run locates the transitions, the tension is never
 * negative, and a slack segment pulls with nothing: T = 0 wherever l <= l0. */
Test(damper, slack_segment_carries_no_damper_force, .timeout = 60)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "slack.csv", path, sizeof path);
  tb_system *sys = ringing_dumbbell(10.0);
  tb_damper_tuned tuned;
  cr_assert_eq(tb_damper_tuning(D_K, D_K, D_M / 2, &tuned), TB_ANALYTIC_OK);
  assert_sim(sys, tb_system_set_damper(sys, 0, D_K, tuned.dashpot), TB_SIM_OK);
  const tb_run_options opt = {TB_INTEGRATOR_BDF, 1e-10, 400.0, 0.5, 0};
  tb_run_stats st;
  assert_sim(sys, tb_system_run(sys, &opt, path, NULL, NULL, &st), TB_SIM_OK);
  tb_system_free(sys);
  tb_table *t = tb_table_create();
  cr_assert_eq(tb_table_load(t, path), 0, "%s", tb_table_error(t));
  const double *T = tb_table_column(t, "tether.tension"), *L = tb_table_column(t, "tether.length"),
               *F = tb_table_column(t, "tether.damper_force");
  cr_assert(T && L && F);
  int slack_rows = 0;
  double most_pushing = 0;
  for (size_t i = 0; i < tb_table_rows(t); i++) {
    cr_assert_geq(T[i], 0.0, "row %zu: tension %g", i, T[i]);
    if (L[i] <= D_L0) {
      slack_rows++;
      cr_assert_eq(T[i], 0.0, "row %zu: slack (l - l0 = %g m) but pulling %g N", i, L[i] - D_L0, T[i]);
      most_pushing = fmin(most_pushing, F[i]);
    }
  }
  tb_table_free(t);
  cr_log_info("%ld slack/taut transitions, %d slack rows, damper force down to %.3f N while slack", st.slack_transitions,
              slack_rows, most_pushing);
  /* the 10 m ring swings the length 6 m below the static stretch: slack for a while in the first periods */
  cr_assert_geq(st.slack_transitions, 2);
  cr_assert_gt(slack_rows, 0);
  /* while slack the damper's spring is compressed (it would push: -116 N
   * measured): what the tension-only rule withholds */
  cr_assert_lt(most_pushing, -1.0, "damper force while slack %g N", most_pushing);
}

/* ==== the damper in series (tb_system_set_series_damper): a unit, spring kd
 * in parallel with dashpot c, in line with the segment's elastic tether
 * (the seed report's arrangement; docs/analytic/longitudinal-damper.md) ==== */

/* damped_chain's three bodies with a series unit on both segments (no
 * Kelvin-Voigt damping: refused with a series unit). */
static tb_system *series_chain(void)
{
  tb_system *sys = tb_system_create();
  cr_assert_not_null(sys);
  const tb_gravity g = {T_MU, T_RE, T_J2, T_J3, T_J4, {0, 0, 0}};
  const tb_orbit o = {T_R300, 0.0, 51.6 * M_PI / 180};
  const tb_attitude at = {.theta = 0.3, .phi = -0.2, .theta_rate = 2e-4, .phi_rate = -1.5e-4};
  assert_sim(sys, tb_system_set_gravity(sys, &g), TB_SIM_OK);
  assert_sim(sys, tb_system_set_orbit(sys, &o), TB_SIM_OK);
  assert_sim(sys, tb_system_set_attitude(sys, &at), TB_SIM_OK);
  cr_assert_eq(tb_system_add_body(sys, "lower", 80.0), 0);
  cr_assert_eq(tb_system_add_body(sys, "middle", 60.0), 1);
  cr_assert_eq(tb_system_add_body(sys, "upper", 100.0), 2);
  cr_assert_eq(tb_system_add_segment(sys, "seg1", 0, 400.0, 1e5, 0), 0);
  cr_assert_eq(tb_system_add_segment(sys, "seg2", 1, 600.0, 2e5, 0), 1);
  assert_sim(sys, tb_system_set_series_damper(sys, 0, 250.0, 900.0), TB_SIM_OK);
  assert_sim(sys, tb_system_set_series_damper(sys, 1, 333.0, 2500.0), TB_SIM_OK);
  return sys;
}

enum { SN = 20 };

/* Entries of J (dense, row-major) that differ from central differences of
 * the state equations at (t, y) beyond the tolerance of
 * jacobian_matches_differences (same steps and reasons); the worst
 * relative difference of the dampers' non-zero entries, and their count. */
static int series_mismatches(tb_system *sys, double t, const double *y, const double *J, double *worst, int *entries)
{
  double yp[SN], ym[SN], fp[SN], fm[SN];
  const double zonal = 3 * (fabs(T_J2) + fabs(T_J3) + fabs(T_J4)) * T_MU / (T_R300 * T_R300);
  int bad = 0;
  *worst = 0, *entries = 0;
  for (int j = 0; j < SN; j++) {
    const double h = 1e-6 * (j >= 18 || j % 6 < 3 ? 1000.0 : 1.2e-3 * 1000.0);
    memcpy(yp, y, sizeof yp);
    memcpy(ym, y, sizeof ym);
    yp[j] += h, ym[j] -= h;
    assert_sim(sys, tb_system_rhs(sys, t, yp, fp), TB_SIM_OK);
    assert_sim(sys, tb_system_rhs(sys, t, ym, fm), TB_SIM_OK);
    const double step = yp[j] - ym[j];
    for (int i = 0; i < SN; i++) {
      const double fd = (fp[i] - fm[i]) / step, Jij = J[i * SN + j];
      const double tol =
        1e-7 * fabs(Jij) + (64 * DBL_EPSILON * fmax(fabs(fp[i]), fabs(fm[i])) + 8 * DBL_EPSILON * zonal) / step;
      if (!(fabs(fd - Jij) <= tol) && bad++ < 4)
        cr_log_info("J[%d][%d] = %.15e, differences %.15e (diff %.3e > %.3e)", i, j, Jij, fd, fabs(fd - Jij), tol);
      if ((i >= 18 || j >= 18) && (Jij != 0 || fd != 0)) {
        if (Jij != 0) (*entries)++;
        *worst = fmax(*worst, fabs(fd - Jij) / fmax(fabs(Jij), fabs(fd)));
      }
    }
  }
  return bad;
}

/* The series chain's state off equilibrium as jacobian_matches_differences
 * moves it (along the line by 1e-3 of the distance from body 0: 0.4 and
 * 0.6 m of stretch, far above the units' deformation), each unit z1, z2. */
static void series_state(tb_system *sys, double *y, double dz1, double dz2)
{
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  const double e[3] = {cos(-0.2) * cos(0.3), cos(-0.2) * sin(0.3), sin(-0.2)};
  static const double dp[3][3] = {{0.7, -1.3, 2.1}, {-2.4, 0.9, -0.5}, {1.6, 3.2, -1.1}};
  static const double dv[3][3] = {{0.03, -0.02, 0.01}, {-0.015, 0.04, -0.025}, {0.02, 0.01, 0.035}};
  double s = 0;
  for (int i = 0; i < 3; i++) {
    if (i > 0) s += tb_system_equilibrium_length(sys, i - 1);
    const double pe = dp[i][0] * e[0] + dp[i][1] * e[1] + dp[i][2] * e[2];
    for (int j = 0; j < 3; j++) {
      y[6 * i + j] += 1e-3 * s * e[j] + (dp[i][j] - pe * e[j]);
      y[6 * i + 3 + j] += dv[i][j];
    }
  }
  y[18] += dz1, y[19] += dz2;
}

/*
 * Every entry against central differences, taut (each unit 5 cm off its
 * static deformation) and with seg1 slack (its unit deformed 5 cm beyond
 * the segment's whole stretch: the tether itself is slack, T = 0, and the
 * unit relaxes, z' = -kd z/c). Taut: per unit the row of z in both ends'
 * positions (3 + 3) and z itself, the column of z in both ends' velocity
 * rows (3 + 3): 13 each; slack seg1 keeps its diagonal alone. Negative
 * controls: the smallest damper entry dropped, and the unit's diagonal
 * with kd alone (the tether's EA/l0 left out, as if slack), are found.
 */
Test(series_damper, jacobian_matches_differences)
{
  tb_system *sys = series_chain();
  cr_assert_eq(tb_system_state_size(sys), SN, "one state per unit after the bodies'");
  double y[SN], J[SN * SN], worst;
  int entries;
  series_state(sys, y, 0.05, -0.05);
  assert_sim(sys, tb_system_jacobian_dense(sys, 1234.5, y, J), TB_SIM_OK);
  cr_assert_eq(series_mismatches(sys, 1234.5, y, J, &worst, &entries), 0, "taut: entries differ");
  cr_log_info("series units, taut: %d non-zero entries in their rows and columns, worst relative difference %.2e",
              entries, worst);
  cr_assert_eq(entries, 26);
  /* the smallest of them dropped: found */
  int smallest = -1;
  for (int q = 0; q < SN * SN; q++)
    if ((q / SN >= 18 || q % SN >= 18) && J[q] != 0 && (smallest < 0 || fabs(J[q]) < fabs(J[smallest]))) smallest = q;
  double Jbad[SN * SN];
  memcpy(Jbad, J, sizeof J);
  Jbad[smallest] = 0;
  cr_assert_gt(series_mismatches(sys, 1234.5, y, Jbad, &worst, &entries), 0, "entry [%d][%d] = %g dropped: not found",
               smallest / SN, smallest % SN, J[smallest]);
  memcpy(Jbad, J, sizeof J);
  Jbad[18 * SN + 18] = -250.0 / 900.0;
  cr_assert_gt(series_mismatches(sys, 1234.5, y, Jbad, &worst, &entries), 0, "diagonal without EA/l0: not found");

  /* seg1 slack: its tension from z' = (T - kd z)/c at this state, the
   * tether's stretch T l0/EA, and the unit deformed 5 cm beyond it */
  series_state(sys, y, 0.0, -0.05);
  double f[SN];
  assert_sim(sys, tb_system_rhs(sys, 1234.5, y, f), TB_SIM_OK);
  const double T1 = 900.0 * f[18] + 250.0 * y[18];
  cr_assert_gt(T1, 0.0);
  y[18] += T1 * 400.0 / 1e5 + 0.05;
  assert_sim(sys, tb_system_jacobian_dense(sys, 1234.5, y, J), TB_SIM_OK);
  cr_assert_eq(series_mismatches(sys, 1234.5, y, J, &worst, &entries), 0, "seg1 slack: entries differ");
  cr_log_info("seg1 slack: %d non-zero entries, worst relative difference %.2e", entries, worst);
  cr_assert_eq(entries, 14, "slack: seg1's unit relaxes alone (its diagonal), seg2's 13");
  assert_rel(J[18 * SN + 18], -250.0 / 900.0, 1e-15);
  tb_system_free(sys);
}

Test(series_damper, builder_refusals_and_replacement)
{
  tb_system *sys = series_chain();
  assert_error_at(sys, tb_system_set_series_damper(sys, 2, 1.0, 1.0), TB_SIM_EINVAL, "series damper: no segment 2 (of 2)",
                  -1, 2);
  assert_error_at(sys, tb_system_set_series_damper(sys, 1, 1.0, 0.0), TB_SIM_EINVAL,
                  "seg2: series damper: stiffness and dashpot must be positive and finite", -1, 1);
  assert_error(sys, tb_system_set_series_damper(sys, 1, INFINITY, 1.0), TB_SIM_EINVAL,
               "seg2: series damper: stiffness and dashpot must be positive and finite");
  cr_assert_eq(tb_system_state_size(sys), 20);
  /* a parallel damper replaces the unit (one state), stiffness 0 removes it */
  assert_sim(sys, tb_system_set_damper(sys, 0, 250.0, 900.0), TB_SIM_OK);
  cr_assert_eq(tb_system_state_size(sys), 20);
  assert_sim(sys, tb_system_set_series_damper(sys, 0, 0.0, 0.0), TB_SIM_OK);
  cr_assert_eq(tb_system_state_size(sys), 19);
  tb_system_free(sys);
  /* Kelvin-Voigt damping on the segment: the tether's strain rate would hold z' */
  sys = damped_chain();
  assert_error_at(sys, tb_system_set_series_damper(sys, 1, 333.0, 2500.0), TB_SIM_EINVAL,
                  "seg2: series damper: not modelled with Kelvin-Voigt damping on the segment (give damping 0)", -1, 1);
  tb_system_free(sys);
  /* the linear modes refuse it (the unit's stiffness depends on the frequency) */
  sys = series_chain();
  double omega[4];
  assert_error_at(sys, tb_system_linear_modes(sys, 4, omega), TB_SIM_EINVAL,
                  "linear modes: seg1: a series damper is not modelled", -1, 0);
  tb_system_free(sys);
}

/* The ring-down dumbbell with a series unit kd, dashpot c. */
static tb_system *series_dumbbell(double kd, double c, double stretch)
{
  tb_system *sys = ringing_dumbbell(stretch);
  assert_sim(sys, tb_system_set_series_damper(sys, 0, kd, c), TB_SIM_OK);
  return sys;
}

/* Largest body acceleration (m/s^2) and |z'| (m/s) of the state equations at (0, y). */
static void rates_at(tb_system *sys, const double *y, double *accel, double *zrate)
{
  double f[13];
  assert_sim(sys, tb_system_rhs(sys, 0.0, y, f), TB_SIM_OK);
  *accel = 0;
  for (int i = 0; i < 2; i++) *accel = fmax(*accel, norm3(f + 6 * i + 3));
  *zrate = fabs(f[12]);
}

/*
 * The seed report's statement: with kd = EA/l0 the unit deforms as much as
 * the tether stretches at the start (z = T/kd, the tether's l - l0 - z =
 * T l0/EA), and the start is a static equilibrium: no body accelerates, the
 * unit does not creep. The tension is the undamped dumbbell's to the
 * relative change of the length (the tidal pull grows with it: 4e-4 here).
 * Measured scale: T/m_r = 0.04 m/s^2 (T = 100 N on 2500 kg). Negative
 * controls: the unit's deformation left out of the start (z = 0, the
 * bodies where they are: the tether carries all of the stretch) and left
 * out of the equilibrium (the bodies at the undamped length, z = T/kd: the
 * tether carries almost none) both accelerate at ~T/m.
 */
Test(series_damper, static_deformation_equals_the_elastic_stretch)
{
  tb_damper_tuned tuned;
  cr_assert_eq(tb_damper_series_tuning(D_K, D_K, D_M / 2, &tuned), TB_ANALYTIC_OK);
  tb_system *plain = ringing_dumbbell(0.0);
  assert_sim(plain, tb_system_prepare(plain), TB_SIM_OK);
  const double lp = tb_system_equilibrium_length(plain, 0), Tp = D_EA * (lp - D_L0) / D_L0;
  tb_system_free(plain);
  static const double ratios[2] = {1.0, 0.5}; /* kd / (EA/l0) */
  for (int q = 0; q < 2; q++) {
    const double kd = ratios[q] * D_K;
    tb_system *sys = series_dumbbell(kd, tuned.dashpot, 0.0);
    double y[13];
    assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
    const double l = tb_system_equilibrium_length(sys, 0), z = y[12], elastic = l - D_L0 - z, T = kd * z;
    cr_log_info("kd = %g EA/l0: unit %.12f m, tether %.12f m (ratio %.15f), T = %.9f N (undamped %.9f N)", ratios[q], z,
                elastic, z / elastic, T, Tp);
    /* z/(l - l0 - z) = EA/(kd l0): to the rounding of the 8 m stretch */
    assert_rel(z / elastic, 1.0 / ratios[q], 1e-12);
    /* the tension is the tether's own: kd z = EA (l - l0 - z)/l0 */
    assert_rel(T, D_EA * elastic / D_L0, 1e-12);
    /* and the undamped one's, to the tidal pull's growth with the length */
    cr_assert(fabs(T / Tp - 1) <= 2 * (l - lp) / lp, "T %.9f N, undamped %.9f N", T, Tp);
    double a, zr;
    rates_at(sys, y, &a, &zr);
    cr_log_info("  at the start: acceleration %.2e m/s^2, z' %.2e m/s", a, zr);
    /* equilibrium: 1e-12 of T/m_r (measured ~1e-16 m/s^2), and z' to 1e-12 of T/c */
    cr_assert_lt(a, 1e-12 * T / (D_M / 2), "accelerates %.3e m/s^2", a);
    cr_assert_lt(zr, 1e-12 * T / tuned.dashpot, "z' = %.3e m/s", zr);
    /* negative controls */
    double yb[13];
    memcpy(yb, y, sizeof yb);
    yb[12] = 0;
    rates_at(sys, yb, &a, &zr);
    cr_log_info("  z(0) = 0: acceleration %.3e m/s^2, z' %.3e m/s", a, zr);
    cr_assert_gt(a, 0.1 * T / (D_M / 2));
    memcpy(yb, y, sizeof yb);
    /* the bodies moved together by z (each z/2 along the vertical: the
     * equilibrium lies along x), the undamped length */
    yb[0] += 0.5 * z, yb[6] -= 0.5 * z;
    rates_at(sys, yb, &a, &zr);
    cr_log_info("  bodies at the length without the unit: acceleration %.3e m/s^2, z' %.3e m/s", a, zr);
    cr_assert_gt(a, 0.1 * T / (D_M / 2));
    tb_system_free(sys);
  }
}

/* Largest |l - l_eq| (m) of a 200 s run from y (rows every 0.5 s). */
static double length_excursion(tb_system *sys, const double *y)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "start.csv", path, sizeof path);
  if (y) assert_sim(sys, tb_system_set_initial_state(sys, y), TB_SIM_OK);
  const tb_run_options opt = {TB_INTEGRATOR_BDF, 1e-11, 200.0, 0.5, 0};
  assert_sim(sys, tb_system_run(sys, &opt, path, NULL, NULL, NULL), TB_SIM_OK);
  const double leq = tb_system_equilibrium_length(sys, 0);
  tb_table *t = load_table(path);
  const double *L = column(t, "tether.length");
  double worst = 0;
  for (size_t i = 0; i < tb_table_rows(t); i++) worst = fmax(worst, fabs(L[i] - leq));
  tb_table_free(t);
  return worst;
}

/* The equilibrium start does not ring: over three periods the length stays
 * at its equilibrium value to 1e-6 m (the run's rtol 1e-11 of the 10 km
 * scale is 1e-7 m; the libration's slow modulation of the stretch ~1e-9 m);
 * with z(0) = 0 (the unit's deformation left out) it rings by metres. */
Test(series_damper, equilibrium_start_does_not_ring, .timeout = 60)
{
  tb_damper_tuned tuned;
  cr_assert_eq(tb_damper_series_tuning(D_K, D_K, D_M / 2, &tuned), TB_ANALYTIC_OK);
  tb_system *sys = series_dumbbell(D_K, tuned.dashpot, 0.0);
  const double still = length_excursion(sys, NULL);
  double y[13];
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  const double z0 = y[12];
  y[12] = 0;
  const double rings = length_excursion(sys, y);
  cr_log_info("from the equilibrium: |l - l_eq| <= %.3e m; with z(0) = 0 (the unit's %.6f m left out): %.4f m", still,
              z0, rings);
  cr_assert_lt(still, 1e-6);
  cr_assert_gt(rings, 0.1 * z0);
  tb_system_free(sys);
}

/* The elevator (sim_test.h) moved d up the tether, a series unit on every
 * segment, its spring the segment's EA/l0 at d = 0 (the dashpot does not
 * enter the statics). */
static tb_system *series_elevator(double d)
{
  tb_system *sys = elevator_system(E_LOWER_MASS, d);
  static const double l0[3] = {10.0e3, 1.0e3, 9.0e3};
  for (int k = 0; k < 3; k++) assert_sim(sys, tb_system_set_series_damper(sys, k, E_EA / l0[k], 1.0e3), TB_SIM_OK);
  return sys;
}

/* s2's stretched length (m) and its unit's deformation z2 (m) in the
 * equilibrium at d. */
static void series_elevator_s2(double d, double *length, double *z2)
{
  tb_system *sys = series_elevator(d);
  double y[27];
  cr_assert_eq(tb_system_state_size(sys), 27);
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  *length = tb_system_equilibrium_length(sys, 1);
  *z2 = y[25];
  tb_system_free(sys);
}

/* The commanded crawl for 10 m travelled with series units kd = EA/l0 on
 * every segment (E_SERIES_COMMANDED: elevator-re-400-series-dampers,
 * elevator-re-100, elevator-re-200 and elevator-re-vs-mht write it). */
#define E_SERIES_COMMANDED 9.9194807616132774

/* Largest body acceleration (m/s^2) and |z'| (m/s) at the series
 * elevator's start at d; zero_units: its units' deformation left out (z = 0). */
static void series_elevator_rates(double d, bool zero_units, double *accel, double *zrate)
{
  tb_system *e = series_elevator(d);
  double y[27], f[27];
  assert_sim(e, tb_system_initial_state(e, y), TB_SIM_OK);
  if (zero_units) y[24] = y[25] = y[26] = 0;
  assert_sim(e, tb_system_rhs(e, 0.0, y, f), TB_SIM_OK);
  *accel = *zrate = 0;
  for (int i = 0; i < 4; i++) *accel = fmax(*accel, norm3(f + 6 * i + 3));
  for (int k = 24; k < 27; k++) *zrate = fmax(*zrate, fabs(f[k]));
  tb_system_free(e);
}

/*
 * The pre-solve with the units (the report: "Because of the tethers'
 * elasticity and the longitudinal dampers the controlled tether length is
 * shorter than the traveled distance"): the commanded d moves s2's
 * stretched length, the units' deformation included, by 10 m between the
 * equilibria at 0 and d, and both are equilibria of the state equations
 * (no body accelerates, no unit creeps, to 1e-12 of T/m = 0.08 m/s^2 at the
 * elevator: measured below 1e-15). The units make the command shorter than
 * the undamped one (9.92329 m): their deformation T/kd follows the
 * tensions' change, while a tether's stretch also grows with its length.
 * The same pre-solve gives the MIMCL cases' commands for 4 km, 2 m and
 * 9.75 m travelled (3962.58, 1.98390, 9.67149 m with the units).
 * Negative controls: the undamped command travels 10.0038 m with the units
 * (the pre-solve without them: 3.8 mm, far beyond the root finder's
 * 1e-10 m), the undamped MIMCL commands 4001.54, 2.00077 and 9.75374 m,
 * and the start with z = 0 accelerates at 0.04 m/s^2.
 */
Test(series_damper, crawl_presolve_includes_the_units)
{
  tb_system *sys = series_elevator(0.0);
  const tb_crawl_law law = {TB_CRAWL_RE, 10.0, 400.0, 4.0, 1000.0, NAN, 1e-3};
  assert_sim(sys, tb_system_set_crawl(sys, 1, 2, &law, 1000.0), TB_SIM_OK);
  double ds = NAN;
  assert_sim(sys, tb_system_crawl_distance_for(sys, 10.0, &ds), TB_SIM_OK);
  tb_system_free(sys);
  sys = elevator_system(E_LOWER_MASS, 0.0);
  assert_sim(sys, tb_system_set_crawl(sys, 1, 2, &law, 1000.0), TB_SIM_OK);
  double dp = NAN;
  assert_sim(sys, tb_system_crawl_distance_for(sys, 10.0, &dp), TB_SIM_OK);
  tb_system_free(sys);
  double L0, z0, L1, z1, Lp, zp;
  series_elevator_s2(0.0, &L0, &z0);
  series_elevator_s2(ds, &L1, &z1);
  series_elevator_s2(dp, &Lp, &zp);
  cr_log_info("commanded %.17g m with the units (without %.17g m); s2's unit %.9f -> %.9f m; travel %.15f m; the "
              "undamped command travels %.15f m", ds, dp, z0, z1, L1 - L0, Lp - L0);
  /* the root finder's 1e-12 of the travel, with the equilibrium's rounding (1e-12 m) */
  cr_assert(fabs(L1 - L0 - 10.0) < 1e-10, "travel %.12f m", L1 - L0);
  cr_assert(fabs(Lp - L0 - 10.0) > 1e-3, "the undamped command travels %.12f m", Lp - L0);
  cr_assert_lt(ds, dp, "the units shorten the command");
  /* the value the case writes, to its 17 digits */
  cr_assert(fabs(ds - E_SERIES_COMMANDED) < 1e-12, "commanded %.17g, the case writes %.17g", ds, E_SERIES_COMMANDED);
  /* the pre-solve is of the static equilibria alone: the other RE cases'
   * laws (1/alpha = 100 s and 200 s, Dt = 500 s) and elevator-re-vs-mht's
   * MHT law command the same crawl */
  static const tb_crawl_law others[] = {{TB_CRAWL_RE, 10.0, 100.0, 4.0, 500.0, NAN, 1e-3},
                                        {TB_CRAWL_RE, 10.0, 200.0, 4.0, 500.0, NAN, 1e-3},
                                        {TB_CRAWL_MHT, 10.0, 400.0, 4.0, NAN, 0.2, 1e-3}};
  for (int i = 0; i < 3; i++) {
    const tb_crawl_law li = others[i];
    sys = series_elevator(0.0);
    assert_sim(sys, tb_system_set_crawl(sys, 1, 2, &li, 1000.0), TB_SIM_OK);
    double di = NAN;
    assert_sim(sys, tb_system_crawl_distance_for(sys, 10.0, &di), TB_SIM_OK);
    tb_system_free(sys);
    cr_assert(fabs(di - E_SERIES_COMMANDED) < 1e-12, "law %d: commanded %.17g, the cases write %.17g", i, di,
              E_SERIES_COMMANDED);
  }
  /* the MIMCL cases' travels with the units: 4 km, 2 m and 9.75 m (the
   * commanded distances they write), each to the root finder's 1e-12 */
  static const double travels[] = {4000.0, 2.0, 9.75};
  static const double written[] = {3962.5843952627629, 1.9839013688328051, 9.6714945372770327};
  /* negative control: the undamped commands (test_elevator.c) miss by over 1e-4 of the travel here */
  static const double undamped[] = {3964.1096765163793, 1.984662475723177, 9.675204947525188};
  const tb_crawl_law mimcl = {TB_CRAWL_MIMCL, 10.0, 400.0, 4.0, NAN, 0.2, 1e-3};
  for (int i = 0; i < 3; i++) {
    sys = series_elevator(0.0);
    assert_sim(sys, tb_system_set_crawl(sys, 1, 2, &mimcl, 1000.0), TB_SIM_OK);
    double di = NAN;
    assert_sim(sys, tb_system_crawl_distance_for(sys, travels[i], &di), TB_SIM_OK);
    tb_system_free(sys);
    double Li, zi;
    series_elevator_s2(di, &Li, &zi);
    cr_log_info("MIMCL: commanded %.17g m for %g m travelled with the units (travel %.15f m)", di, travels[i], Li - L0);
    cr_assert(fabs(Li - L0 - travels[i]) < 1e-12 * travels[i] + 1e-10, "travel %.12f m of %g", Li - L0, travels[i]);
    cr_assert(fabs(di - written[i]) < 1e-13 * travels[i] + 1e-14, "commanded %.17g, the case writes %.17g", di,
              written[i]);
    series_elevator_s2(undamped[i], &Li, &zi);
    cr_log_info("MIMCL: the undamped command travels %.9f m of %g", Li - L0, travels[i]);
    cr_assert(fabs(Li - L0 - travels[i]) > 1e-4 * travels[i], "the undamped command travels %.12f m", Li - L0);
  }
  const double scale = 1e-12 * 409.0 / 5000.0; /* T/m at the elevator: s2's 409 N on 5000 kg */
  for (int q = 0; q < 2; q++) {
    double a, zr;
    series_elevator_rates(q ? ds : 0.0, false, &a, &zr);
    cr_log_info("start at d = %g m: acceleration %.2e m/s^2, z' %.2e m/s", q ? ds : 0.0, a, zr);
    cr_assert_lt(a, scale);
    cr_assert_lt(zr, scale * 5000.0 / 1.0e3); /* T/c to 1e-12 */
  }
  double a, zr;
  series_elevator_rates(ds, true, &a, &zr);
  cr_log_info("z = 0 at the start: acceleration %.3e m/s^2, z' %.3e m/s", a, zr);
  cr_assert_gt(a, 1e-3);
}

/* The series unit's real root (its creep), from the cubic
 * m c s^3 + m (k + kd) s^2 + k c s + k kd (m = m_r, kd = k): 1/s. */
static double series_real_root(double c)
{
  const double m = D_M / 2, a[4] = {D_K * D_K, D_K * c, m * 2 * D_K, m * c};
  double z[6];
  gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc(4);
  cr_assert_not_null(w);
  cr_assert_eq(gsl_poly_complex_solve(a, 4, w, z), GSL_SUCCESS);
  gsl_poly_complex_workspace_free(w);
  for (int i = 0; i < 3; i++)
    if (z[2 * i + 1] == 0) return -z[2 * i];
  cr_assert_fail("no real root");
  return NAN;
}

/*
 * The ring-down with the unit in series (kd = k) against the in-orbit
 * quintic (tb_dumbbell_series_damper) for c/c_opt = 1/4, 1, 4, fitted as
 * the parallel damper's (same fit, window and tolerance 1e-6 omega: the
 * quintic's neglected O((L/R)^2) and the fit's 1e-9 m residual); the
 * optimum damps best and its ratio is the closed form's to the orbit's 1/K.
 * A wrong sign in the unit's equation (c z' = kd z - T) makes the unit
 * unstable and the mode grow: the check fails by 100 %; the smallest error
 * it is there for: a dashpot 2e-5 off at c_opt/4 (decay ~ 1/c there: 1.5e-6 omega).
 */
Test(series_damper, measured_decay_matches_the_derivation_and_the_optimum_is_best, .timeout = 120)
{
  tb_damper_tuned tuned;
  cr_assert_eq(tb_damper_series_tuning(D_K, D_K, D_M / 2, &tuned), TB_ANALYTIC_OK);
  const tb_dumbbell d = {.mu = T_MU, .radius = T_R300, .Re = T_RE, .m1 = D_M, .m2 = D_M, .EA = D_EA, .length = D_L0};
  static const double factor[3] = {0.25, 1.0, 4.0};
  double zeta[3];
  for (int i = 0; i < 3; i++) {
    const double c = factor[i] * tuned.dashpot, lam = series_real_root(c);
    tb_dumbbell_damped_modes m;
    cr_assert_eq(tb_dumbbell_series_damper(&d, D_K, c, &m), TB_ANALYTIC_OK);
    const double guess[3] = {1.2 * m.decay_longitudinal, 0.97 * m.omega_longitudinal, 0.7 * lam};
    const ringdown r = ring_down_with(true, c, 1.0, 8.0, guess, m.omega_libration);
    const double zx = m.decay_longitudinal / hypot(m.decay_longitudinal, m.omega_longitudinal);
    cr_log_info("series c/c_opt %.2f (c = %.4f N s/m): zeta measured %.6f, derived %.6f; decay %.6e 1/s (derived "
                "%.6e), omega %.6f rad/s (%.6f), real root %.5f (%.5f), fit rms %.1e m; differences / omega: decay "
                "%.1e, omega %.1e",
                factor[i], c, r.zeta, zx, r.decay, m.decay_longitudinal, r.omega, m.omega_longitudinal, r.real_decay,
                lam, r.rms, fabs(r.decay - m.decay_longitudinal) / m.omega_longitudinal,
                fabs(r.omega - m.omega_longitudinal) / m.omega_longitudinal);
    cr_assert(fabs(r.decay - m.decay_longitudinal) <= 1e-6 * m.omega_longitudinal,
              "c/c_opt %g: decay %.8e measured, %.8e derived", factor[i], r.decay, m.decay_longitudinal);
    cr_assert(fabs(r.omega - m.omega_longitudinal) <= 1e-6 * m.omega_longitudinal,
              "c/c_opt %g: omega %.8e measured, %.8e derived", factor[i], r.omega, m.omega_longitudinal);
    zeta[i] = r.zeta;
    if (i == 0) {
      /* negative control: the derivation for a dashpot 2e-5 off is told apart */
      tb_dumbbell_damped_modes w;
      cr_assert_eq(tb_dumbbell_series_damper(&d, D_K, c * (1 + 2e-5), &w), TB_ANALYTIC_OK);
      cr_log_info("  a dashpot 2e-5 off: decay differs by %.1e omega",
                  fabs(r.decay - w.decay_longitudinal) / w.omega_longitudinal);
      cr_assert_gt(fabs(r.decay - w.decay_longitudinal), 1e-6 * w.omega_longitudinal);
    }
  }
  cr_assert_lt(zeta[0], zeta[1] - 1e-3);
  cr_assert_lt(zeta[2], zeta[1] - 1e-3);
  cr_assert(fabs(zeta[1] - tuned.zeta) <= 1e-3 * tuned.zeta, "zeta %.6f, closed form %.6f", zeta[1], tuned.zeta);
}

/* The ring's amplitude (m) of the ring-down dumbbell with the tuned series
 * unit over its periods [1, 2) and [2, 3) (of the derived 2 pi/omega),
 * the unit's equation flipped or not (tb_system_set_series_sign_error). */
static void series_ring_amplitudes(bool flipped, double period, double a[2])
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "flip.csv", path, sizeof path);
  tb_damper_tuned tuned;
  cr_assert_eq(tb_damper_series_tuning(D_K, D_K, D_M / 2, &tuned), TB_ANALYTIC_OK);
  tb_system *sys = series_dumbbell(D_K, tuned.dashpot, 1.0);
  assert_sim(sys, tb_system_set_series_sign_error(sys, flipped), TB_SIM_OK);
  const tb_run_options opt = {TB_INTEGRATOR_BDF, 1e-10, ceil(3 * period), 0.25, 0};
  assert_sim(sys, tb_system_run(sys, &opt, path, NULL, NULL, NULL), TB_SIM_OK);
  const double leq = tb_system_equilibrium_length(sys, 0);
  tb_system_free(sys);
  tb_table *t = load_table(path);
  const double *tt = column(t, "t"), *L = column(t, "tether.length");
  /* half the peak-to-peak excursion: a slow drift of the mean (the
   * libration the ring excites modulates the static stretch) cancels to
   * first order, where the largest |l - l_eq| would carry it */
  double hi[2] = {-INFINITY, -INFINITY}, lo[2] = {INFINITY, INFINITY};
  for (size_t i = 0; i < tb_table_rows(t); i++) {
    const int p = (int)floor(tt[i] / period) - 1;
    if (p == 0 || p == 1) hi[p] = fmax(hi[p], L[i] - leq), lo[p] = fmin(lo[p], L[i] - leq);
  }
  for (int p = 0; p < 2; p++) a[p] = 0.5 * (hi[p] - lo[p]);
  tb_table_free(t);
}

/*
 * The ring-down's period-to-period ratio against the derived decay
 * (tb_dumbbell_series_damper): exp(-decay 2 pi/omega) = 0.265 at the
 * optimum; measured 0.26513 (2.3e-3 off; 4.4e-3 and 5.2e-3 over the next
 * periods): the tolerance 1e-2 leaves twice that for the libration's drift
 * of the mean across half a period (its 2e-4 m over 3100 s: 3e-3 of the
 * 5 mm ring by the fourth period), the unit's real root having died out
 * after the first (e^-6.4) and the 0.25 s rows catching the peaks to 5e-5. The
 * negative control is the sign error the unit's equation can carry,
 * c z' = kd z - T: the unit is unstable, the ring grows and the ratio
 * (0.121 measured) is far from the derived one.
 */
Test(series_damper, sign_error_in_the_unit_makes_the_ring_grow, .timeout = 60)
{
  tb_damper_tuned tuned;
  cr_assert_eq(tb_damper_series_tuning(D_K, D_K, D_M / 2, &tuned), TB_ANALYTIC_OK);
  const tb_dumbbell d = {.mu = T_MU, .radius = T_R300, .Re = T_RE, .m1 = D_M, .m2 = D_M, .EA = D_EA, .length = D_L0};
  tb_dumbbell_damped_modes m;
  cr_assert_eq(tb_dumbbell_series_damper(&d, D_K, tuned.dashpot, &m), TB_ANALYTIC_OK);
  const double period = 2 * M_PI / m.omega_longitudinal, want = exp(-m.decay_longitudinal * period);
  double right[2], flipped[2];
  series_ring_amplitudes(false, period, right);
  series_ring_amplitudes(true, period, flipped);
  cr_log_info("period-to-period ratio %.5f (derived %.5f); with c z' = kd z - T: %.3g (amplitudes %.3g, %.3g m)",
              right[1] / right[0], want, flipped[1] / flipped[0], flipped[0], flipped[1]);
  assert_rel(right[1] / right[0], want, 1e-2);
  cr_assert(!(fabs(flipped[1] / flipped[0] / want - 1) <= 1e-2), "the flipped unit rings as the right one");
  /* the unit runs away (z' = kd z/c once the tether is slack): the ring
   * outgrows the 1 m start (4.9 km measured in the second period) */
  cr_assert_gt(flipped[0], 1.0, "the flipped unit's ring does not grow");
}
