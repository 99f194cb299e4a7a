/*
 * test_environment.c - the environment's simple models (docs/environment.md):
 * the exponential density, the Sun's low-precision ephemeris against
 * almanac values, the cylindrical shadow, the temperature states' Jacobian,
 * and the findings of elevator-re-400-aero-thermal on the elevator system
 * (docs/elevator-scenarios.md): the thermal strain's sign in the actual
 * length of s2, the longitudinal ringing each terminator crossing starts,
 * and the drag force and the orbit's decay against their closed forms; each
 * with its negative control.
 */
#include "sim_test.h"

/* Vallado, Fundamentals of Astrodynamics and Applications (4th ed.),
 * Table 8-4: the 400-450 km band, and the next band's base. */
#define RHO_400 3.725e-12
#define H_400 58.515e3
#define RHO_450 1.585e-12
#define H_450 60.828e3

#define E_INC (28.5 * M_PI / 180)

Test(environment, exponential_density_at_stated_altitudes)
{
  /* at the band's base the base value, exactly */
  cr_assert_eq(tb_exponential_density(400e3, RHO_400, 400e3, H_400), RHO_400);
  /* at 450 km the band's formula meets the next band's base (the table's
   * continuity, 1.585e-12): within 0.1 % (its 4 digits) */
  const double r450 = tb_exponential_density(450e3, RHO_400, 400e3, H_400);
  cr_log_info("rho(450 km) = %.6e kg/m^3 (table 1.585e-12)", r450);
  cr_assert(fabs(r450 / RHO_450 - 1) < 1e-3, "rho(450 km) %.6e", r450);
  /* one scale height down: e times denser */
  cr_assert(fabs(tb_exponential_density(400e3 - H_400, RHO_400, 400e3, H_400) / (M_E * RHO_400) - 1) < 1e-15);
  /* control: the next band's scale height (60.828 km) is 3.3 % off at 450 km */
  const double wrong = tb_exponential_density(450e3, RHO_400, 400e3, H_450);
  cr_assert(fabs(wrong / RHO_450 - 1) > 1e-2, "control %.6e", wrong);
}

/* RA and Dec (deg) of the Sun at jd. */
static void sun_deg(double jd, double *ra, double *dec)
{
  double u[3], au, rd[2];
  tb_sun_position(jd, u, &au, rd);
  cr_assert(fabs(norm3(u) - 1) < 1e-15);
  *ra = rd[0] * 180 / M_PI, *dec = rd[1] * 180 / M_PI;
}

Test(environment, sun_against_almanac_values)
{
  /* Julian dates: J2000 and Meeus' example 7.a (1957 October 4.81 = 2436116.31) */
  cr_assert_eq(tb_julian_date(2000, 1, 1, 12, 0, 0), TB_JD_J2000);
  cr_assert(fabs(tb_julian_date(1957, 10, 4, 19, 26, 24) - 2436116.31) < 1e-9);
  /* Meeus, Astronomical Algorithms (2nd ed.), example 25.a: 1992 October
   * 13.0 TD, apparent RA 198.38083 deg, Dec -7.78507 deg. The formula's
   * stated accuracy: 0.01 deg (the Astronomical Almanac, section C). */
  double ra, dec;
  const double jd = tb_julian_date(1992, 10, 13, 0, 0, 0);
  cr_assert_eq(jd, 2448908.5);
  sun_deg(jd, &ra, &dec);
  cr_log_info("1992-10-13.0: RA %.5f Dec %.5f deg (Meeus 198.38083, -7.78507)", ra, dec);
  cr_assert(fabs(ra - 198.38083) < 0.01 && fabs(dec + 7.78507) < 0.01, "RA %.5f Dec %.5f", ra, dec);
  /* the March equinox of 2026, 2026-03-20 14:46 UT (USNO), 14:47:09 TT: the
   * Sun on the equator at RA 0 within 0.01 deg */
  const double eq = tb_julian_date(2026, 3, 20, 14, 47, 9.2);
  sun_deg(eq, &ra, &dec);
  if (ra > 180) ra -= 360;
  cr_log_info("2026 equinox: RA %.5f Dec %.5f deg", ra, dec);
  cr_assert(fabs(ra) < 0.01 && fabs(dec) < 0.01, "RA %.5f Dec %.5f", ra, dec);
  /* control: one hour later the declination is 0.0163 deg (0.39 deg/day) */
  sun_deg(eq + 1.0 / 24, &ra, &dec);
  cr_assert(fabs(dec) > 0.01, "control: Dec %.5f", dec);
  /* the distance: 0.98329 AU at the 2026 perihelion (January 3, 17:15 TT), within 1e-4 */
  double u[3], au;
  tb_sun_position(tb_julian_date(2026, 1, 3, 17, 15, 0), u, &au, NULL);
  cr_log_info("perihelion 2026: %.6f AU", au);
  cr_assert(fabs(au - 0.98329) < 1e-4, "%.6f AU", au);
}

Test(environment, cylindrical_shadow)
{
  const double sun[3] = {1, 0, 0}, R = E_R;
  const double day[3] = {R, 0, 0}, night[3] = {-R, 0, 0}, dusk[3] = {0, R, 0};
  cr_assert_eq(tb_cylindrical_shadow(day, sun, T_RE, 0), 1.0);
  cr_assert_eq(tb_cylindrical_shadow(night, sun, T_RE, 0), 0.0);
  cr_assert_eq(tb_cylindrical_shadow(dusk, sun, T_RE, 0), 1.0); /* the terminator plane: lit */
  /* the edge: 1 mm outside the cylinder lit, 1 mm inside dark (abrupt) */
  const double out[3] = {-1e6, T_RE + 1e-3, 0}, in[3] = {-1e6, T_RE - 1e-3, 0};
  cr_assert_eq(tb_cylindrical_shadow(out, sun, T_RE, 0), 1.0);
  cr_assert_eq(tb_cylindrical_shadow(in, sun, T_RE, 0), 0.0);
  /* a gradual edge: half at the cylinder, smooth across the width */
  const double edge[3] = {-1e6, T_RE, 0};
  cr_assert(fabs(tb_cylindrical_shadow(edge, sun, T_RE, 1e5) - 0.5) < 1e-15);
  cr_assert(fabs(tb_cylindrical_shadow(out, sun, T_RE, 1e5) - 0.5) < 1e-7);
  /* On the 400 km circle with the Sun in its plane, the shadow is entered
   * at the angle pi - asin(Re/R) from the Sun: 109.77 deg */
  const double u_in = M_PI - asin(T_RE / R);
  const double a[3] = {R * cos(u_in - 1e-9), R * sin(u_in - 1e-9), 0}, b[3] = {R * cos(u_in + 1e-9), R * sin(u_in + 1e-9), 0};
  cr_log_info("shadow entered at %.4f deg", u_in * 180 / M_PI);
  cr_assert_eq(tb_cylindrical_shadow(a, sun, T_RE, 0), 1.0);
  cr_assert_eq(tb_cylindrical_shadow(b, sun, T_RE, 0), 0.0);
}

/* The case's environment (testcases/elevator-re-400-aero-thermal.yaml). */
static tb_environment case_environment(int drag, int thermal)
{
  return (tb_environment){.drag = drag,
                          .density = RHO_400,
                          .altitude = 400e3,
                          .scale_height = H_400,
                          .earth_rate = 7.292115e-5,
                          .tether_cd = 2.2,
                          .tether_diameter = 1e-3,
                          .thermal = thermal,
                          .tether_density = 1440,
                          .heat_capacity = 1420,
                          .absorptivity = 0.6,
                          .emissivity = 0.85,
                          .expansion = -2e-6,
                          .temperature0 = 290,
                          .solar_constant = 1361,
                          .earth_ir = 237,
                          .albedo = 0.3,
                          .epoch_jd = tb_julian_date(2026, 3, 20, 12, 0, 0),
                          .raan = 0};
}

/* The four-mass elevator system without a crawl, its environment env (NULL: none). */
static tb_system *env_system(const tb_environment *env)
{
  tb_system *sys = tb_system_create();
  cr_assert_not_null(sys);
  const tb_gravity g = {T_MU, T_RE, T_J2, 0, 0, {0, 0, 0}};
  const tb_orbit o = {E_R, 0.0, E_INC};
  assert_sim(sys, tb_system_set_gravity(sys, &g), TB_SIM_OK);
  assert_sim(sys, tb_system_set_orbit(sys, &o), TB_SIM_OK);
  cr_assert_eq(tb_system_add_body(sys, "lower", E_LOWER_MASS), 0);
  cr_assert_eq(tb_system_add_body(sys, "station", 2.4e5), 1);
  cr_assert_eq(tb_system_add_body(sys, "elevator", 5000.0), 2);
  cr_assert_eq(tb_system_add_body(sys, "upper", 1.0e4), 3);
  cr_assert_eq(tb_system_add_segment(sys, "s1", 0, 10.0e3, E_EA, 0), 0);
  cr_assert_eq(tb_system_add_segment(sys, "s2", 1, 1.0e3, E_EA, 0), 1);
  cr_assert_eq(tb_system_add_segment(sys, "s3", 2, 9.0e3, E_EA, 0), 2);
  if (env) {
    assert_sim(sys, tb_system_set_environment(sys, env), TB_SIM_OK);
    static const double area[4] = {10, 1000, 20, 10};
    for (int i = 0; i < 4; i++) assert_sim(sys, tb_system_set_body_drag(sys, i, 2.2, area[i]), TB_SIM_OK);
  }
  /* a 1e-9 m crawl: the crawl's columns (the accelerometers), nothing else */
  const tb_crawl_law law = {TB_CRAWL_RE, 1e-9, 400.0, 4.0, 1000.0, NAN, 1e-3};
  assert_sim(sys, tb_system_set_crawl(sys, 1, 2, &law, 1000.0), TB_SIM_OK);
  return sys;
}

/* Runs sys (freed) to t_end with rows every dt and loads the record. */
static tb_table *run_table(tb_system *sys, double t_end, double dt, double rtol)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "env.csv", path, sizeof path);
  const tb_run_options o = {TB_INTEGRATOR_BDF, rtol, t_end, dt, 0};
  tb_run_stats st;
  assert_sim(sys, tb_system_run(sys, &o, path, NULL, NULL, &st), TB_SIM_OK);
  tb_system_free(sys);
  tb_table *t = tb_table_create();
  cr_assert_eq(tb_table_load(t, path), 0, "%s", tb_table_error(t));
  unlink(path);
  rmdir(s.dir);
  return t;
}

static const double *col(const tb_table *t, const char *name)
{
  const double *c = tb_table_column(t, name);
  cr_assert_not_null(c, "no column %s", name);
  return c;
}

Test(environment, temperature_states_jacobian)
{
  const tb_environment env = case_environment(1, 1);
  tb_system *sys = env_system(&env);
  const int n = tb_system_state_size(sys);
  cr_assert_eq(n, 6 * 4 + 3, "state size %d", n);
  double *y = malloc(n * sizeof *y), *J = malloc((size_t)n * n * sizeof *J), *fp = malloc(n * sizeof *fp),
         *fm = malloc(n * sizeof *fm);
  cr_assert(y && J && fp && fm);
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  for (int k = 0; k < 3; k++) cr_assert_eq(y[24 + k], 290.0);
  /* off the reference temperature, in sunlight (t = 1000 s) */
  y[24] = 250, y[25] = 270, y[26] = 300;
  const double t = 1000.0;
  assert_sim(sys, tb_system_jacobian_dense(sys, t, y, J), TB_SIM_OK);
  double worst = 0, omitted = 0;
  for (int k = 0; k < 3; k++) {
    const int c = 24 + k;
    const double h = 1e-3, y0 = y[c];
    y[c] = y0 + h;
    assert_sim(sys, tb_system_rhs(sys, t, y, fp), TB_SIM_OK);
    y[c] = y0 - h;
    assert_sim(sys, tb_system_rhs(sys, t, y, fm), TB_SIM_OK);
    y[c] = y0;
    for (int r = 0; r < n; r++) {
      const double fd = (fp[r] - fm[r]) / (2 * h), an = J[(size_t)r * n + c];
      /* the column's entries: the tension's pull (~2e-5 m/s^2/K on the
       * elevator) and the cooling (~1e-2 /s): relative to the column's scale */
      const double scale = r >= 24 ? 1e-2 : 1e-5;
      worst = fmax(worst, fabs(fd - an) / scale);
    }
  }
  /* The temperature rows' entries in the bodies' columns are left out of the
   * iteration matrix: their size, by differences, against the diagonal. */
  double diag = 0;
  for (int k = 0; k < 3; k++) diag = fmax(diag, fabs(J[(size_t)(24 + k) * n + 24 + k]));
  for (int c = 0; c < 24; c++) {
    const double h = c % 6 < 3 ? 1e-2 : 1e-5, y0 = y[c];
    y[c] = y0 + h;
    assert_sim(sys, tb_system_rhs(sys, t, y, fp), TB_SIM_OK);
    y[c] = y0 - h;
    assert_sim(sys, tb_system_rhs(sys, t, y, fm), TB_SIM_OK);
    y[c] = y0;
    /* per metre (position) or per m/s (velocity) times the state's scale: 1 km, 1 m/s */
    const double s = c % 6 < 3 ? 1e3 : 1.0;
    for (int k = 0; k < 3; k++) omitted = fmax(omitted, fabs((fp[24 + k] - fm[24 + k]) / (2 * h)) * s);
  }
  cr_log_info("temperature column: worst %.3e of scale; cooling %.3e /s; omitted geometry terms %.3e K/s per km",
              worst, diag, omitted);
  /* central differences with h = 1e-3 K: truncation ~h^2 T''' ~ 1e-9 */
  cr_assert(worst < 1e-6, "temperature column off by %.3e", worst);
  /* the cooling: 4 eps sigma pi d T^3 / (rho A c) at 250 to 300 K: 6e-3 to 1.1e-2 /s */
  cr_assert(diag > 5e-3 && diag < 2e-2, "cooling rate %.3e", diag);
  free(y), free(J), free(fp), free(fm);
  tb_system_free(sys);
}

/* Least-squares slope of y on x over rows [a, b). */
static double slope(const double *x, const double *y, size_t a, size_t b)
{
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = (double)(b - a);
  for (size_t i = a; i < b; i++) sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

/* (a) The thermal strain in the actual length of s2: the run with the
 * thermal model less the same run without it, against what the negative
 * coefficient predicts quasi-statically, l0 alpha (T - T0) (1 + e): the
 * tensions are the tidal pull's and hardly change, so the stretched length
 * follows the unstretched one. */
static double thermal_length_slope(double expansion, double *cold_minus_warm)
{
  tb_environment env = case_environment(0, 1);
  env.expansion = expansion;
  tb_table *a = run_table(env_system(&env), 6000.0, 5.0, 1e-11), *b = run_table(env_system(NULL), 6000.0, 5.0, 1e-11);
  const size_t rows = tb_table_rows(a);
  cr_assert_eq(rows, tb_table_rows(b));
  const double *L = col(a, "s2.length"), *L0 = col(b, "s2.length"), *T = col(a, "s2.temperature");
  double *dL = malloc(rows * sizeof *dL), *pred = malloc(rows * sizeof *pred);
  cr_assert(dL && pred);
  /* the prediction of the case's coefficient, -2e-6 /K: strain 7.4e-3 */
  for (size_t i = 0; i < rows; i++) dL[i] = L[i] - L0[i], pred[i] = 1000.0 * -2e-6 * (T[i] - 290.0) * 1.0074;
  /* from 500 s on (the first transient of the start at 290 K is a quarter of the way down) */
  const double s = slope(pred, dL, 100, rows);
  /* the coldest row (shadow's end, about 3857 s) against the warmest after it (about 4500 s) */
  size_t cold = 100, warm;
  for (size_t i = 100; i < rows; i++)
    if (T[i] < T[cold]) cold = i;
  warm = cold;
  for (size_t i = cold; i < rows; i++)
    if (T[i] > T[warm]) warm = i;
  *cold_minus_warm = dL[cold] - dL[warm];
  cr_log_info("expansion %g: slope %.5f; T %.2f K at %.0f s, %.2f K at %.0f s; dL %.4f m, %.4f m", expansion, s, T[cold],
              col(a, "t")[cold], T[warm], col(a, "t")[warm], dL[cold], dL[warm]);
  free(dL), free(pred);
  tb_table_free(a), tb_table_free(b);
  return s;
}

Test(environment, thermal_strain_changes_the_length_with_the_coefficients_sign)
{
  double cw;
  const double s = thermal_length_slope(-2e-6, &cw);
  /* the measured length change follows the prediction: slope 1 within 5 %
   * (the 56 s ringing the terminators start and the tension's small change) */
  cr_assert(fabs(s - 1) < 0.05, "slope %.5f", s);
  /* cold (shadow) longer than warm (sunlit) by l0 |alpha| dT ~ 0.2 m: more than 0.1 m */
  cr_assert(cw > 0.1, "cold minus warm %.4f m", cw);
  /* control: the coefficient with the wrong sign: slope -1, warm longer */
  double cw_wrong;
  const double s_wrong = thermal_length_slope(+2e-6, &cw_wrong);
  cr_assert(!(fabs(s_wrong - 1) < 0.05) && !(cw_wrong > 0.1), "control: slope %.5f, %.4f m", s_wrong, cw_wrong);
}

/* The phasor (A cos, A sin of 2 pi t / P) of x at period P over rows [a, b)
 * (dt apart, t = i dt), a quadratic trend removed and Hann-windowed: an
 * undamped oscillation at P keeps its phasor; a kick changes it. */
static void phasor(const double *x, size_t a, size_t b, double dt, double P, double out[2])
{
  /* the trend: least squares on 1, s, s^2 (s centred), normal equations by Cramer's rule */
  const size_t n = b - a;
  double S[5] = {0}, R[3] = {0};
  for (size_t i = a; i < b; i++) {
    const double s = ((double)(i - a) - 0.5 * (double)(n - 1)) / (double)n, p[3] = {1, s, s * s};
    for (int k = 0; k < 5; k++) S[k] += pow(s, k);
    for (int k = 0; k < 3; k++) R[k] += p[k] * x[i];
  }
  const double M[9] = {S[0], S[1], S[2], S[1], S[2], S[3], S[2], S[3], S[4]};
#define DET3(A) (A[0] * (A[4] * A[8] - A[5] * A[7]) - A[1] * (A[3] * A[8] - A[5] * A[6]) + A[2] * (A[3] * A[7] - A[4] * A[6]))
  const double det = DET3(M);
  double c[3];
  for (int k = 0; k < 3; k++) {
    double Mk[9];
    memcpy(Mk, M, sizeof Mk);
    for (int r = 0; r < 3; r++) Mk[3 * r + k] = R[r];
    c[k] = DET3(Mk) / det;
  }
#undef DET3
  double W = 0, cs = 0, sn = 0;
  for (size_t i = a; i < b; i++) {
    const double s = ((double)(i - a) - 0.5 * (double)(n - 1)) / (double)n;
    const double w = 0.5 - 0.5 * cos(2 * M_PI * (double)(i - a) / (double)(n - 1)), ph = 2 * M_PI * dt * (double)i / P;
    const double r = x[i] - (c[0] + c[1] * s + c[2] * s * s);
    W += w, cs += w * r * cos(ph), sn += w * r * sin(ph);
  }
  out[0] = 2 * cs / W, out[1] = 2 * sn / W;
}

/* The period of the largest phasor in P0 to P1 over rows [a, b), and its amplitude. */
static double band_peak(const double *x, size_t a, size_t b, double dt, double P0, double P1, double *at)
{
  double best = 0;
  for (double P = P0; P <= P1 + 1e-9; P += 0.001 * P0) {
    double z[2];
    phasor(x, a, b, dt, P, z);
    if (hypot(z[0], z[1]) > best) best = hypot(z[0], z[1]), *at = P;
  }
  return best;
}

/* Terminator crossings of the CM (the cylindrical shadow on its position)
 * in the record: row indices where the sunlit state changes. */
static int crossings(tb_system *sys, const tb_table *t, size_t *at, int max)
{
  const size_t rows = tb_table_rows(t);
  const double *tt = col(t, "t"), *x = col(t, "cm.rx"), *y = col(t, "cm.ry"), *z = col(t, "cm.rz");
  const double ci = cos(E_INC), si = sin(E_INC);
  int n = 0, prev = -1;
  for (size_t i = 0; i < rows; i++) {
    double sun[3];
    assert_sim(sys, tb_system_sun_direction(sys, tt[i], sun), TB_SIM_OK);
    /* the planet's axes (raan 0) to the computation's: back by the inclination about x */
    const double r[3] = {x[i], ci * y[i] + si * z[i], -si * y[i] + ci * z[i]};
    const int lit = tb_cylindrical_shadow(r, sun, T_RE, 0) > 0.5;
    if (prev >= 0 && lit != prev && n < max) at[n++] = i;
    prev = lit;
  }
  return n;
}

/* (b) The ringing each terminator crossing starts in elevator.f_along: the
 * change of the longitudinal mode's phasor (its period found after the
 * crossing, 50 to 62 s) from the 400 s before each crossing to the 400 s
 * after, against the same change between two windows 1000 s later, with no
 * crossing between (the undamped mode keeps ringing: its phasor, not its
 * amplitude, shows a kick). Writes the smallest jump of the four crossings,
 * the largest quiet change, and the period. */
static void terminator_ringing(const tb_environment *env, double *min_jump, double *max_quiet, double *period)
{
  tb_system *sys = env_system(env), *probe = env_system(NULL);
  tb_table *t = run_table(sys, 11000.0, 1.0, 1e-12);
  cr_assert_eq(tb_table_rows(t), 11001);
  const double *f = col(t, "elevator.f_along");
  size_t at[8];
  const tb_environment e = case_environment(0, 1);
  assert_sim(probe, tb_system_set_environment(probe, &e), TB_SIM_OK);
  const int n = crossings(probe, t, at, 8);
  tb_system_free(probe);
  cr_assert_eq(n, 4, "%d crossings", n);
  *min_jump = INFINITY, *max_quiet = 0;
  for (int k = 0; k < n; k++) {
    double P = 56.2, zb[2], za[2], qb[2], qa[2];
    const double amp = band_peak(f, at[k], at[k] + 400, 1.0, 50, 62, &P);
    phasor(f, at[k] - 400, at[k], 1.0, P, zb);
    phasor(f, at[k], at[k] + 400, 1.0, P, za);
    phasor(f, at[k] + 600, at[k] + 1000, 1.0, P, qb);
    phasor(f, at[k] + 1000, at[k] + 1400, 1.0, P, qa);
    const double jump = hypot(za[0] - zb[0], za[1] - zb[1]), quiet = hypot(qa[0] - qb[0], qa[1] - qb[1]);
    cr_log_info("crossing at %.0f s: ringing %.3e m/s^2 at %.2f s after; jump %.3e, quiet change %.3e", col(t, "t")[at[k]],
                amp, P, jump, quiet);
    *min_jump = fmin(*min_jump, jump);
    *max_quiet = fmax(*max_quiet, quiet);
    if (k == 0) *period = P;
  }
  tb_table_free(t);
}

Test(environment, each_terminator_crossing_starts_longitudinal_ringing)
{
  const tb_environment env = case_environment(0, 1);
  double jump, quiet, period = 0;
  terminator_ringing(&env, &jump, &quiet, &period);
  cr_log_info("abrupt shadow: smallest jump %.3e m/s^2, largest quiet change %.3e, period %.2f s", jump, quiet, period);
  cr_assert(jump > 3e-6, "smallest jump %.3e", jump);
  cr_assert(jump > 10 * quiet, "jump %.3e, quiet %.3e", jump, quiet);
  /* at the longitudinal mode's period, 56.2 s (tb_system_linear_modes) within 2 s */
  cr_assert(fabs(period - 56.2) < 2, "period %.2f s", period);
  /* control: a gradual shadow (a 1000 km smooth edge, 130 s and more to cross) */
  tb_environment g = env;
  g.shadow_width = 1000e3;
  double gj, gq, gp;
  terminator_ringing(&g, &gj, &gq, &gp);
  cr_log_info("gradual shadow: smallest jump %.3e, quiet %.3e", gj, gq);
  cr_assert(!(gj > 3e-6), "control (gradual): jump %.3e", gj);
  /* control: thermal off */
  double nj, nq, np;
  terminator_ringing(NULL, &nj, &nq, &np);
  cr_log_info("thermal off: smallest jump %.3e, quiet %.3e", nj, nq);
  cr_assert(!(nj > 3e-6), "control (off): jump %.3e", nj);
}

/* (c) Drag against its closed forms. The force on a body at t = 0: 1/2 rho
 * cd A |v - w p x r|^2, rho at its altitude (the lower platform, 10 km
 * below the reference altitude: the scale height matters there), from the
 * initial state. */
static double lower_drag_closed_form(double H, double *record)
{
  const tb_environment env = case_environment(1, 0);
  tb_system *sys = env_system(&env);
  double d[3], v[3];
  assert_sim(sys, tb_system_initial_body_state(sys, 0, d, v), TB_SIM_OK);
  const double n = tb_system_orbit_rate(sys);
  /* the CM at (R, 0, 0) moving at n R along y (computation axes = ORF at t = 0) */
  const double r[3] = {E_R + d[0], d[1], d[2]}, vi[3] = {v[0], n * E_R + v[1], v[2]};
  const double p[3] = {0, sin(E_INC), cos(E_INC)}, w = 7.292115e-5;
  const double air[3] = {w * (p[1] * r[2] - p[2] * r[1]), w * (p[2] * r[0] - p[0] * r[2]), w * (p[0] * r[1] - p[1] * r[0])};
  const double vr[3] = {vi[0] - air[0], vi[1] - air[1], vi[2] - air[2]};
  const double rho = tb_exponential_density(norm3(r) - T_RE, RHO_400, 400e3, H);
  const double F = 0.5 * rho * 2.2 * 10.0 * (vr[0] * vr[0] + vr[1] * vr[1] + vr[2] * vr[2]);
  tb_table *t = run_table(sys, 10.0, 5.0, 1e-10);
  *record = col(t, "lower.drag")[0];
  cr_log_info("lower platform at %.1f m: |v_rel| %.3f m/s, rho %.6e, closed form %.9e N, record %.9e N", norm3(r) - T_RE,
              norm3(vr), rho, F, *record);
  tb_table_free(t);
  return F;
}

/* auto and the Sun (docs/simulator.md, "Choosing the integrator"): each
 * terminator crossing steps a segment's heating by up to absorptivity S d
 * per metre, its unstretched length's rate by l0 |expansion| times that over
 * the heat capacity, and that rings its spring-mass mode at the rate over
 * the mode's frequency; summed over the segments, a ring above 100 times
 * the offsets' absolute tolerance (at rtol 1e-14 the 64-ulp floor of the
 * longest segment) runs adams. The case's expansion coefficient (-2e-6 /K)
 * rings 0.1 m: adams; drag alone is quiet, and an expansion at 0.9 of the
 * threshold's is too (its negative control at 1.1). */
Test(environment, auto_hears_the_terminator)
{
  const double rtol = 1e-14;
  tb_environment env = case_environment(1, 1);
  const double heating = env.absorptivity * env.solar_constant * env.tether_diameter /
                         (env.heat_capacity * env.tether_density * 0.25 * M_PI * env.tether_diameter * env.tether_diameter);
  const double l0[3] = {10.0e3, 1.0e3, 9.0e3}, m[4] = {E_LOWER_MASS, 2.4e5, 5000.0, 1.0e4};
  double ring_per_alpha = 0;
  for (int k = 0; k < 3; k++) ring_per_alpha += l0[k] * heating / sqrt(E_EA / l0[k] * (1 / m[k] + 1 / m[k + 1]));
  cr_log_info("the case's thermal model rings %.3e m", ring_per_alpha * fabs(env.expansion));
  tb_system *sys = env_system(&env);
  assert_sim(sys, tb_system_prepare(sys), TB_SIM_OK);
  const double threshold = 100 * 64 * DBL_EPSILON * tb_system_equilibrium_length(sys, 0);
  cr_assert_eq(tb_system_choose_integrator(sys, rtol, 11000.0, 5.0), TB_INTEGRATOR_ADAMS);
  tb_system_free(sys);
  const tb_environment drag_only = case_environment(1, 0);
  sys = env_system(&drag_only);
  cr_assert_eq(tb_system_choose_integrator(sys, rtol, 11000.0, 5.0), TB_INTEGRATOR_BDF);
  tb_system_free(sys);
  const double at_threshold = threshold / ring_per_alpha;
  env.expansion = -1.1 * at_threshold;
  sys = env_system(&env);
  cr_assert_eq(tb_system_choose_integrator(sys, rtol, 11000.0, 5.0), TB_INTEGRATOR_ADAMS);
  tb_system_free(sys);
  env.expansion = -0.9 * at_threshold;
  sys = env_system(&env);
  cr_assert_eq(tb_system_choose_integrator(sys, rtol, 11000.0, 5.0), TB_INTEGRATOR_BDF);
  tb_system_free(sys);
}

Test(environment, drag_force_against_the_closed_form)
{
  double rec;
  const double F = lower_drag_closed_form(H_400, &rec);
  /* the same formula on the same state: rounding (1e-15) of the 7.7 km/s speeds, squared */
  cr_assert(fabs(rec / F - 1) < 1e-12, "record %.12e, closed form %.12e", rec, F);
  /* control: the next band's scale height (60.828 km) is 0.65 % off at 390 km */
  const double Fw = lower_drag_closed_form(H_450, &rec);
  cr_assert(!(fabs(rec / Fw - 1) < 1e-12), "control: %.12e against %.12e", rec, Fw);
}

/* The CM's radius, m, row by row. */
static double *cm_radius(const tb_table *t)
{
  const size_t rows = tb_table_rows(t);
  const double *x = col(t, "cm.rx"), *y = col(t, "cm.ry"), *z = col(t, "cm.rz");
  double *r = malloc(rows * sizeof *r);
  cr_assert_not_null(r);
  for (size_t i = 0; i < rows; i++) r[i] = sqrt(x[i] * x[i] + y[i] * y[i] + z[i] * z[i]);
  return r;
}

Test(environment, orbit_decay_against_the_closed_form)
{
  /* With drag the CM's orbit decays at da/dt = -2 f / n (a circular orbit,
   * f the drag's specific force along the track): the radius with drag less
   * the radius without, over 12 000 s, against the integral of -2 f(t)/n
   * with f(t) = (sum of the bodies' and segments' drag) / M from the
   * record. The radius difference also carries the orbit's response at n
   * (the drag's start at t = 0): fitted away, d(t) = a + b t + c sin nt +
   * e cos nt, b compared with the record's mean of -2 f/n. */
  const tb_environment env = case_environment(1, 0);
  tb_system *sys = env_system(&env);
  const double n = (tb_system_prepare(sys), tb_system_orbit_rate(sys));
  tb_table *a = run_table(sys, 12000.0, 5.0, 1e-11), *b = run_table(env_system(NULL), 12000.0, 5.0, 1e-11);
  const size_t rows = tb_table_rows(a);
  double *ra = cm_radius(a), *rb = cm_radius(b);
  static const char *const cols[] = {"lower.drag", "station.drag", "elevator.drag", "upper.drag", "s1.drag", "s2.drag",
                                     "s3.drag"};
  const double M = E_LOWER_MASS + 2.4e5 + 5000 + 1e4;
  const double *tt = col(a, "t");
  double mean_rate = 0;
  for (size_t i = 0; i < rows; i++) {
    double F = 0;
    for (int k = 0; k < 7; k++) F += col(a, cols[k])[i];
    mean_rate += -2 * F / M / n / (double)rows;
  }
  /* least squares on 1, t, sin nt, cos nt (normal equations, Gauss-Jordan) */
  double A[4][5] = {{0}};
  for (size_t i = 0; i < rows; i++) {
    const double f[4] = {1, tt[i] / 1e4, sin(n * tt[i]), cos(n * tt[i])}, d = ra[i] - rb[i];
    for (int r = 0; r < 4; r++) {
      for (int c = 0; c < 4; c++) A[r][c] += f[r] * f[c];
      A[r][4] += f[r] * d;
    }
  }
  for (int p = 0; p < 4; p++)
    for (int r = 0; r < 4; r++)
      if (r != p) {
        const double q = A[r][p] / A[p][p];
        for (int c = 0; c < 5; c++) A[r][c] -= q * A[p][c];
      }
  const double rate = A[1][4] / A[1][1] / 1e4;
  cr_log_info("decay: fitted %.5e m/s, -2 f/n %.5e m/s (ratio %.4f); radius change at the end %.3f m", rate, mean_rate,
              rate / mean_rate, ra[rows - 1] - rb[rows - 1]);
  /* within 5 %: the drag's cross-track part (the co-rotating air: 3 %
   * of the speed, 0.05 % of the force along the track) and the J2-driven
   * change of the density along the orbit (its 5 % swing) */
  cr_assert(fabs(rate / mean_rate - 1) < 0.05, "rate %.5e, closed form %.5e", rate, mean_rate);
  /* control: half the drag, which a density 2 times too small gives */
  cr_assert(!(fabs(rate / (0.5 * mean_rate) - 1) < 0.05), "control");
  free(ra), free(rb);
  tb_table_free(a), tb_table_free(b);
}

Test(environment, builder_refusals)
{
  tb_environment env = case_environment(1, 1);
  tb_system *sys = env_system(NULL);
  cr_assert_eq(tb_system_state_size(sys), 24, "no environment: no temperatures");
  double sun[3];
  assert_error(sys, tb_system_sun_direction(sys, 0, sun), TB_SIM_EINVAL, "sun direction: no environment set");
  env.scale_height = 0;
  assert_error(sys, tb_system_set_environment(sys, &env), TB_SIM_EINVAL,
               "environment: drag needs a positive density and scale height, a finite base altitude and earth rate, a "
               "tether cd >= 0");
  env = case_environment(0, 1);
  env.emissivity = 0;
  assert_error(sys, tb_system_set_environment(sys, &env), TB_SIM_EINVAL,
               "environment: thermal needs a positive density, heat capacity and initial temperature, absorptivity and "
               "albedo in [0, 1], emissivity in (0, 1], a finite expansion, fluxes and shadow width >= 0");
  env = case_environment(1, 0);
  env.tether_diameter = -1;
  assert_error(sys, tb_system_set_environment(sys, &env), TB_SIM_EINVAL,
               "environment: the tether's diameter must be positive");
  assert_error_at(sys, tb_system_set_body_drag(sys, 1, -2.2, 1), TB_SIM_EINVAL,
                  "station: drag: cd and area must be >= 0 and finite", 1, -1);
  assert_error(sys, tb_system_set_body_drag(sys, 7, 2.2, 1), TB_SIM_EINVAL, "drag: no body 7");
  /* with thermal: one temperature per segment; the Sun on the computation's axes */
  env = case_environment(1, 1);
  assert_sim(sys, tb_system_set_environment(sys, &env), TB_SIM_OK);
  cr_assert_eq(tb_system_state_size(sys), 27);
  assert_sim(sys, tb_system_sun_direction(sys, 0, sun), TB_SIM_OK);
  /* the Sun at RA 359.90 deg, Dec -0.043 deg; raan 0: the computation's
   * x is the equinox, its y the equator's y turned by 28.5 deg */
  double u[3], au;
  tb_sun_position(env.epoch_jd, u, &au, NULL);
  const double ci = cos(E_INC), si = sin(E_INC), want[3] = {u[0], ci * u[1] + si * u[2], -si * u[1] + ci * u[2]};
  cr_assert(diff3(sun, want) < 1e-15, "sun (%g %g %g)", sun[0], sun[1], sun[2]);
  /* removed: the state loses them */
  assert_sim(sys, tb_system_set_environment(sys, NULL), TB_SIM_OK);
  cr_assert_eq(tb_system_state_size(sys), 24);
  tb_system_free(sys);
  /* Kelvin-Voigt damping with the thermal strain: refused by prepare */
  sys = tb_system_create();
  cr_assert_eq(tb_system_add_body(sys, "a", 1000), 0);
  cr_assert_eq(tb_system_add_body(sys, "b", 500), 1);
  cr_assert_eq(tb_system_add_segment(sys, "s", 0, 1000, 2e4, 10), 0);
  assert_sim(sys, tb_system_set_environment(sys, &env), TB_SIM_OK);
  assert_error_at(sys, tb_system_prepare(sys), TB_SIM_EINVAL,
                  "s: the thermal strain's rate with Kelvin-Voigt damping is not modelled (give damping 0 or no thermal "
                  "model)", -1, 0);
  tb_system_free(sys);
  /* a series damper with the thermal strain: refused by prepare (a parallel one is modelled) */
  sys = tb_system_create();
  cr_assert_eq(tb_system_add_body(sys, "a", 1000), 0);
  cr_assert_eq(tb_system_add_body(sys, "b", 500), 1);
  cr_assert_eq(tb_system_add_segment(sys, "s", 0, 1000, 2e4, 0), 0);
  assert_sim(sys, tb_system_set_series_damper(sys, 0, 20.0, 100.0), TB_SIM_OK);
  assert_sim(sys, tb_system_set_environment(sys, &env), TB_SIM_OK);
  assert_error_at(sys, tb_system_prepare(sys), TB_SIM_EINVAL,
                  "s: the thermal strain with a series damper is not modelled (give a parallel damper or no thermal "
                  "model)", -1, 0);
  assert_sim(sys, tb_system_set_damper(sys, 0, 20.0, 100.0), TB_SIM_OK);
  assert_sim(sys, tb_system_prepare(sys), TB_SIM_OK);
  tb_system_free(sys);
}

Test(environment, no_environment_changes_nothing)
{
  /* The same system with an environment of neither drag nor heat (a
   * thermal model with alpha_T = 0 and no drag keeps the mechanics): the
   * accelerations of the state equations are bit-identical to none. */
  tb_environment env = case_environment(0, 1);
  env.expansion = 0;
  tb_system *a = env_system(NULL), *b = env_system(&env);
  double ya[27], yb[27], fa[27], fb[27];
  assert_sim(a, tb_system_initial_state(a, ya), TB_SIM_OK);
  assert_sim(b, tb_system_initial_state(b, yb), TB_SIM_OK);
  for (int j = 0; j < 24; j++) cr_assert_eq(ya[j], yb[j]);
  for (int j = 0; j < 24; j++) ya[j] += 1e-3 * (j % 5), yb[j] = ya[j];
  assert_sim(a, tb_system_rhs(a, 1234.5, ya, fa), TB_SIM_OK);
  assert_sim(b, tb_system_rhs(b, 1234.5, yb, fb), TB_SIM_OK);
  for (int j = 0; j < 24; j++) cr_assert_eq(fa[j], fb[j], "component %d: %.17g against %.17g", j, fb[j], fa[j]);
  /* control: the case's alpha_T moves them (the temperature 290 K is the
   * reference, so a colder one) */
  env.expansion = -2e-6;
  tb_system *c = env_system(&env);
  yb[25] = 200;
  assert_sim(c, tb_system_rhs(c, 1234.5, yb, fb), TB_SIM_OK);
  bool differs = false;
  for (int j = 0; j < 24; j++) differs |= fa[j] != fb[j];
  cr_assert(differs);
  tb_system_free(a), tb_system_free(b), tb_system_free(c);
}

Test(environment, harris_priester_density)
{
  /* Montenbruck and Gill, table 3.8 at 400 km: 2.249 and 7.492 g/km^3 */
  const double ra = 0.3, dec = 0.2, lag = 30 * M_PI / 180;
  const double apex[3] = {cos(dec) * cos(ra + lag), cos(dec) * sin(ra + lag), sin(dec)};
  const double anti[3] = {-apex[0], -apex[1], -apex[2]};
  const double side[3] = {-sin(ra + lag), cos(ra + lag), 0}; /* 90 deg from the apex */
  cr_assert(fabs(tb_harris_priester_density(400e3, anti, ra, dec, 2) / 2.249e-12 - 1) < 1e-14);
  cr_assert(fabs(tb_harris_priester_density(400e3, apex, ra, dec, 2) / 7.492e-12 - 1) < 1e-14);
  /* 90 deg from the apex: cos^n(45 deg) of the difference */
  cr_assert(fabs(tb_harris_priester_density(400e3, side, ra, dec, 2) / (2.249e-12 + 0.5 * 5.243e-12) - 1) < 1e-14);
  cr_assert(fabs(tb_harris_priester_density(400e3, side, ra, dec, 6) / (2.249e-12 + 0.125 * 5.243e-12) - 1) < 1e-14);
  /* between the table's heights: exponential, the geometric mean halfway */
  const double mid = tb_harris_priester_density(410e3, anti, ra, dec, 2), geo = sqrt(2.249 * 1.558) * 1e-12;
  cr_log_info("Harris-Priester at 410 km, night: %.6e (geometric mean %.6e)", mid, geo);
  cr_assert(fabs(mid / geo - 1) < 1e-14, "%.9e", mid);
  /* control: a linear interpolation is 1.7 % higher */
  cr_assert(fabs(0.5 * (2.249 + 1.558) * 1e-12 / geo - 1) > 1e-2);
  /* outside 100 to 1000 km: none */
  cr_assert_eq(tb_harris_priester_density(1001e3, anti, ra, dec, 2), 0.0);
  cr_assert_eq(tb_harris_priester_density(99e3, anti, ra, dec, 2), 0.0);
}

/* The station's largest over smallest drag over the first orbit. */
static double station_drag_swing(int harris_priester)
{
  tb_environment env = case_environment(1, 0);
  env.harris_priester = harris_priester;
  env.hp_exponent = 2;
  tb_table *t = run_table(env_system(&env), 5550.0, 5.0, 1e-10);
  const double *F = col(t, "station.drag");
  double lo = INFINITY, hi = 0;
  for (size_t i = 0; i < tb_table_rows(t); i++) lo = fmin(lo, F[i]), hi = fmax(hi, F[i]);
  tb_table_free(t);
  cr_log_info("%s: station drag %.4f to %.4f N", harris_priester ? "Harris-Priester" : "exponential", lo, hi);
  return hi / lo;
}

Test(environment, harris_priester_bulge_in_a_run)
{
  /* The Sun nearly in the orbit plane: the orbit passes near the bulge's
   * apex and its antipode; the table's maximum over its minimum is 3.33 at
   * 400 km (measured: 0.1278 to 0.4278 N, 3.35 with the altitude's change
   * along the orbit); asserted above 2 */
  const double hp = station_drag_swing(1);
  cr_assert(hp > 2.0, "swing %.3f", hp);
  /* control: the exponential model (altitude alone: J2's few km) */
  const double ex = station_drag_swing(0);
  cr_assert(ex < 1.1, "control: swing %.3f", ex);
}
