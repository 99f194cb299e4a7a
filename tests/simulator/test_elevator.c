/*
 * test_elevator.c - the elevator (crawler) scenario's simulator pieces: the
 * lower platform's mass that puts the system CM at the station in the
 * stretched equilibrium (solved here with GSL's Brent root finder, the value
 * testcases/elevator-*.yaml write), the crawling segments' unstretched
 * lengths and tensions in the output, the accelerometer columns, and the
 * builder's refusals of a bad crawl.
 */
#include "sim_test.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit.h>
#include <gsl/gsl_roots.h>

/* The station's radial offset from the system CM in the stretched equilibrium, m. */
static double station_offset(double lower_mass, void *unused)
{
  (void)unused;
  tb_system *sys = elevator_system(lower_mass, 0.0);
  double d[3], v[3];
  assert_sim(sys, tb_system_initial_body_state(sys, 1, d, v), TB_SIM_OK);
  tb_system_free(sys);
  return d[0];
}

Test(elevator, lower_platform_mass_puts_the_cm_at_the_station)
{
  /* m1 x1 + m3 x3 + m4 x4 = 0 about the station with the stretched lengths,
   * which depend on the tensions and so on m1: a root in m1 (10 496.64 kg).
   * The rigid estimate (5000 * 1 km + 1e4 * 10 km) / 10 km = 10 500 kg
   * brackets it with 20 %. */
  gsl_function F = {station_offset, NULL};
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  cr_assert_not_null(s);
  cr_assert_eq(gsl_root_fsolver_set(s, &F, 0.8 * 10500.0, 1.2 * 10500.0), GSL_SUCCESS);
  int status = GSL_CONTINUE;
  for (int i = 0; i < 100 && status == GSL_CONTINUE; i++) {
    cr_assert_eq(gsl_root_fsolver_iterate(s), GSL_SUCCESS);
    status = gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 1e-9, 0);
  }
  cr_assert_eq(status, GSL_SUCCESS);
  const double m1 = gsl_root_fsolver_root(s);
  gsl_root_fsolver_free(s);
  cr_log_info("lower platform mass %.6f kg", m1);
  /* the cases write it to 0.1 kg: within half of that */
  cr_assert(fabs(m1 - E_LOWER_MASS) <= 0.05, "solved %.6f kg, the cases write %.1f", m1, E_LOWER_MASS);
  /* with the written mass the station is within 0.05 kg * 10 km / 2.6e5 kg = 2 mm of the CM */
  const double off = station_offset(E_LOWER_MASS, NULL);
  cr_assert(fabs(off) < 2e-3, "station %.3e m from the CM", off);
}

/* Column `name` of a loaded table (asserted present). */
static const double *col(const tb_table *t, const char *name)
{
  const double *c = tb_table_column(t, name);
  cr_assert_not_null(c, "no column %s", name);
  return c;
}

Test(elevator, crawl_columns_and_accelerometers)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "elevator.csv", path, sizeof path);
  tb_system *sys = elevator_system(E_LOWER_MASS, 0.0);
  /* elevator-re-100's law: 10 m, 1/alpha = 100 s, gamma 4, Dt = 500 s, after 1000 s */
  const tb_crawl_law law = {TB_CRAWL_RE, 10.0, 100.0, 4.0, 500.0, NAN, 1e-3};
  assert_sim(sys, tb_system_set_crawl(sys, 1, 2, &law, 1000.0), TB_SIM_OK);
  cr_assert_eq(tb_system_crawler(sys), 2);
  const tb_run_options o = {TB_INTEGRATOR_BDF, 1e-12, 6000.0, 5.0, 0};
  tb_run_stats st;
  assert_sim(sys, tb_system_run(sys, &o, path, NULL, NULL, &st), TB_SIM_OK);
  const double n = tb_system_orbit_rate(sys);
  tb_system_free(sys);
  tb_table *t = tb_table_create();
  cr_assert_eq(tb_table_load(t, path), 0, "%s", tb_table_error(t));
  const size_t rows = tb_table_rows(t);
  cr_assert_eq(rows, 1201);
  const double *tt = col(t, "t"), *l02 = col(t, "s2.l0"), *r02 = col(t, "s2.l0_rate"), *l03 = col(t, "s3.l0"),
               *r03 = col(t, "s3.l0_rate"), *T2 = col(t, "s2.tension"), *L2 = col(t, "s2.length");
  double max_law = 0, max_tension = 0, max_sum = 0, max_station = 0;
  const double *sfx = col(t, "station.fx"), *sfy = col(t, "station.fy"), *sfz = col(t, "station.fz");
  static const char *const bodies[4] = {"lower", "station", "elevator", "upper"};
  static const double mass[4] = {E_LOWER_MASS, 2.4e5, 5000.0, 1.0e4};
  for (size_t i = 0; i < rows; i++) {
    double dl, rate;
    cr_assert_eq(tb_crawl_eval(&law, tt[i] - 1000.0, &dl, &rate, NULL), 0);
    max_law = fmax(max_law, fmax(fabs(l02[i] - (1000.0 + dl)), fabs(l03[i] - (9000.0 - dl))));
    max_law = fmax(max_law, fmax(fabs(r02[i] - rate), fabs(r03[i] + rate)));
    /* undamped: T = EA (l - l0(t))/l0(t) */
    max_tension = fmax(max_tension, fabs(T2[i] - E_EA * (L2[i] - l02[i]) / l02[i]));
    /* the tethers' forces are internal: sum m f = 0 on each axis */
    static const char *const ax[3] = {"fx", "fy", "fz"};
    for (int a = 0; a < 3; a++) {
      double sum = 0;
      for (int b = 0; b < 4; b++) {
        char name[32];
        snprintf(name, sizeof name, "%s.%s", bodies[b], ax[a]);
        sum += mass[b] * col(t, name)[i];
      }
      max_sum = fmax(max_sum, fabs(sum));
    }
    const double d[3] = {sfx[i] - sfx[0], sfy[i] - sfy[0], sfz[i] - sfz[0]};
    max_station = fmax(max_station, norm3(d));
  }
  /* l0 = l0 + dl written with 17 digits: rounding of 1000 m and 9000 m (1e-12 m) */
  cr_assert(max_law < 1e-11, "controlled lengths off the law by %.3e", max_law);
  /* the tension is formed from the stretch without cancellation, the columns from l: rounding of 1 km (1e-13 m) x EA/l0 */
  cr_assert(max_tension < 1e-8, "tension off EA e by %.3e N", max_tension);
  /* ~400 N tensions on 3 axes: rounding of 400 N x 2.4e5 kg / m ... (1e-10 N) */
  cr_assert(max_sum < 1e-9, "tether forces not internal: %.3e N", max_sum);
  /* The requirement: the station's acceleration fluctuates by less than 1e-5 g;
   * measured 4.1e-7 g over this run (10 m crawl, 1/alpha = 100 s, the
   * fastest, and the libration J2 drives at 28.5 deg), 24 times below it */
  cr_assert(max_station < 1e-5 * 9.80665, "station fluctuation %.3e g", max_station / 9.80665);
  cr_assert(max_station > 1e-8 * 9.80665, "the crawl moves the station (%.3e g)", max_station / 9.80665);
  /* At rest before the crawl the elevator's accelerometer reads the tidal
   * pull 3 n^2 d down along its tether (d its height above the CM). Measured
   * 1.96e-3 above 3 n^2 d: J2 (eps = J2 (Re/R)^2 = 9.6e-4 of the gradient,
   * DESIGN.md section 4's a = 3 (1 + eps) n^2) and the curvature of the
   * tidal field over the 20 km system (the mean tidal pull, O(d/R), 5e-4):
   * within 2.5e-3, and more than 5e-4 (the corrections are there). */
  const double *fa = col(t, "elevator.f_along"), *ex = col(t, "elevator.x"), *cx = col(t, "station.x");
  (void)cx;
  const double tidal = 3.0 * n * n * ex[0], rel = -fa[0] / tidal - 1.0;
  cr_assert(rel > 5e-4 && rel < 2.5e-3, "elevator at rest: f_along %.6e, 3 n^2 d %.6e (rel %.3e)", fa[0], tidal, rel);
  /* Until the crawl starts (the law's dl(-1000 s) = 2e-32 m) the reading
   * drifts only as J2 at 28.5 deg makes the vertical's equilibrium inexact
   * (the line librates by 4e-4 rad by 900 s): measured 5.9e-4 of it, within 1e-3. */
  double drift = 0;
  for (size_t i = 0; tt[i] <= 900.0; i++) drift = fmax(drift, fabs(fa[i] - fa[0]) / fabs(fa[0]));
  cr_assert(drift < 1e-3, "f_along drifts by %.3e before the crawl", drift);
  /* The actual length's rate against the length's own derivative (the
   * 5 s rows' central differences err by h^2 L'''/6: the 56 s mode's
   * (2 pi / 56 s)^2 x 25 s^2 / 6 = 5 % of its part; measured 4e-4 of the
   * largest rate), and the interior bodies' deflections: the modulus of the
   * two parts, the largest in plane and out of plane line.bow_in, bow_out. */
  const double *lr = col(t, "s2.length_rate"), *bi = col(t, "line.bow_in"), *bo = col(t, "line.bow_out");
  double worst_rate = 0, largest_rate = 0, worst_dev = 0, worst_bow = 0;
  for (size_t i = 1; i + 1 < rows; i++) {
    const double num = (L2[i + 1] - L2[i - 1]) / (tt[i + 1] - tt[i - 1]);
    worst_rate = fmax(worst_rate, fabs(lr[i] - num));
    largest_rate = fmax(largest_rate, fabs(lr[i]));
  }
  for (size_t i = 0; i < rows; i++) {
    double in = 0, out = 0;
    for (int b = 1; b <= 2; b++) {
      char ni[32], no[32], nm[32];
      snprintf(ni, sizeof ni, "%s.dev_in", bodies[b]);
      snprintf(no, sizeof no, "%s.dev_out", bodies[b]);
      snprintf(nm, sizeof nm, "%s.dev", bodies[b]);
      const double di = col(t, ni)[i], dout = col(t, no)[i];
      worst_dev = fmax(worst_dev, fabs(col(t, nm)[i] - hypot(di, dout)));
      in = fmax(in, fabs(di)), out = fmax(out, fabs(dout));
    }
    worst_bow = fmax(worst_bow, fmax(fabs(in - bi[i]), fabs(out - bo[i])));
  }
  cr_assert(largest_rate > 0.01, "the crawl's largest rate %.3e m/s", largest_rate);
  cr_assert(worst_rate < 1e-3 * largest_rate, "s2.length_rate off the length's derivative by %.3e m/s", worst_rate);
  /* the same numbers: equal to the bit (hypot and the same dot products) */
  cr_assert_eq(worst_dev, 0.0);
  cr_assert_eq(worst_bow, 0.0);
  cr_assert_null(tb_table_column(t, "lower.dev_in"), "the end bodies are on the line");
  tb_table_free(t);
}

Test(elevator, bad_crawls_refused)
{
  tb_system *sys = elevator_system(E_LOWER_MASS, 0.0);
  const tb_crawl_law law = {TB_CRAWL_RE, 10.0, 100.0, 4.0, 500.0, NAN, 1e-3};
  assert_error(sys, tb_system_set_crawl(sys, -1, -1, &law, 0), TB_SIM_EINVAL,
               "crawl: needs one or two distinct segments (given -1 and -1 of 3)");
  assert_error(sys, tb_system_set_crawl(sys, 1, 1, &law, 0), TB_SIM_EINVAL,
               "crawl: needs one or two distinct segments (given 1 and 1 of 3)");
  assert_error(sys, tb_system_set_crawl(sys, 1, 3, &law, 0), TB_SIM_EINVAL,
               "crawl: needs one or two distinct segments (given 1 and 3 of 3)");
  assert_error_at(sys, tb_system_set_crawl(sys, 0, 2, &law, 0), TB_SIM_EINVAL, "crawl: s1 and s3 do not meet at a body",
                  -1, 2);
  assert_error(sys, tb_system_set_crawl(sys, 1, 2, &law, -1), TB_SIM_EINVAL, "crawl: start must be >= 0 and finite");
  const tb_crawl_law bad = {TB_CRAWL_RE, 10.0, -100.0, 4.0, 500.0, NAN, 1e-3};
  assert_error(sys, tb_system_set_crawl(sys, 1, 2, &bad, 0), TB_SIM_EINVAL,
               "crawl: the law's parameters are out of range (tb_crawl_check)");
  const tb_crawl_law far = {TB_CRAWL_RE, 1000.0, 100.0, 4.0, 500.0, NAN, 1e-3};
  assert_error_at(sys, tb_system_set_crawl(sys, 2, 1, &far, 0), TB_SIM_EINVAL,
                  "crawl: s2 (1000 m) must be longer than the distance 1000 m", -1, 1);
  /* a refused crawl leaves none; a good one, then NULL, removes it */
  cr_assert_eq(tb_system_crawler(sys), -1);
  assert_sim(sys, tb_system_set_crawl(sys, 1, 2, &law, 0), TB_SIM_OK);
  cr_assert_eq(tb_system_crawler(sys), 2);
  assert_sim(sys, tb_system_set_crawl(sys, 1, 2, NULL, 0), TB_SIM_OK);
  cr_assert_eq(tb_system_crawler(sys), -1);
  /* one segment alone: no crawler */
  assert_sim(sys, tb_system_set_crawl(sys, -1, 2, &law, 0), TB_SIM_OK);
  cr_assert_eq(tb_system_crawler(sys), -1);
  cr_assert_eq(tb_system_set_crawl(NULL, 1, 2, &law, 0), TB_SIM_EINVAL);
  tb_system_free(sys);
}

/* The largest |station.x| (its radial offset from the CM) of a run of the
 * elevator-re-100 crawl to 6000 s, with or without tether 1's balance. */
static double station_drift(bool balanced, double *s1_l0_end)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "balance.csv", path, sizeof path);
  tb_system *sys = elevator_system(E_LOWER_MASS, 0.0);
  const tb_crawl_law law = {TB_CRAWL_RE, 10.0, 100.0, 4.0, 500.0, NAN, 1e-3};
  assert_sim(sys, tb_system_set_crawl(sys, 1, 2, &law, 1000.0), TB_SIM_OK);
  if (balanced) assert_sim(sys, tb_system_set_crawl_balance(sys, 0, 5000.0 / E_LOWER_MASS), TB_SIM_OK);
  const tb_run_options o = {TB_INTEGRATOR_BDF, 1e-12, 6000.0, 5.0, 0};
  assert_sim(sys, tb_system_run(sys, &o, path, NULL, NULL, NULL), TB_SIM_OK);
  tb_system_free(sys);
  tb_table *t = tb_table_create();
  cr_assert_eq(tb_table_load(t, path), 0, "%s", tb_table_error(t));
  const double *x = col(t, "station.x");
  double worst = 0;
  for (size_t i = 0; i < tb_table_rows(t); i++) worst = fmax(worst, fabs(x[i]));
  const double *l01 = tb_table_column(t, "s1.l0");
  cr_assert_eq(l01 != NULL, balanced, "s1.l0 is a column exactly when s1 balances");
  if (l01) *s1_l0_end = l01[tb_table_rows(t) - 1];
  tb_table_free(t);
  return worst;
}

Test(elevator, tether_1_balance_holds_the_station_at_the_cm)
{
  double l01 = NAN;
  const double free_drift = station_drift(false, &l01), held = station_drift(true, &l01);
  /* without the balance the station ends 5000 kg x 10 m / 2.6e5 kg = 0.19 m below the CM */
  cr_assert(free_drift > 0.18 && free_drift < 0.20, "station drifts %.4f m", free_drift);
  /* s1 lengthens by (5000 / 10 496.6) x 10 m = 4.763 m (the law within 1e-3 of its end by 2329 s) */
  cr_assert(fabs(l01 - (10.0e3 + 10.0 * 5000.0 / E_LOWER_MASS)) < 1e-3 * 4.8, "s1.l0 %.6f m at the end", l01);
  /* held: measured 1.19e-2 m, 6.2 % of the free drift (what the feedforward
   * leaves: the tethers' changed stretch and the undamped ringing the
   * balance itself excites, not separated here): within 10 % */
  cr_assert(held < 0.1 * free_drift, "balanced station drifts %.4e m (free %.4f)", held, free_drift);
  tb_system *sys = elevator_system(E_LOWER_MASS, 0.0);
  assert_error(sys, tb_system_set_crawl_balance(sys, 0, 0.5), TB_SIM_EINVAL,
               "crawl balance: set the crawl first (tb_system_set_crawl)");
  const tb_crawl_law law = {TB_CRAWL_RE, 10.0, 100.0, 4.0, 500.0, NAN, 1e-3};
  assert_sim(sys, tb_system_set_crawl(sys, 1, 2, &law, 1000.0), TB_SIM_OK);
  assert_error(sys, tb_system_set_crawl_balance(sys, 1, 0.5), TB_SIM_EINVAL,
               "crawl balance: needs a segment that does not crawl (given 1 of 3)");
  assert_error(sys, tb_system_set_crawl_balance(sys, 0, 0.0), TB_SIM_EINVAL,
               "crawl balance: the factor must be finite and non-zero");
  assert_error(sys, tb_system_set_crawl_balance(sys, 0, -1000.0), TB_SIM_EINVAL,
               "crawl balance: s1 (10000 m) would be used up by -1000 x 10 m");
  tb_system_free(sys);
}

/* The static travel of the elevator for a commanded d: the stretched length
 * of s2 with s2 = 1000 m + d, s3 = 9000 m - d (no crawl), less that at d = 0. */
static double static_travel(double d)
{
  double L[2];
  for (int j = 0; j < 2; j++) {
    tb_system *sys = elevator_system(E_LOWER_MASS, j ? d : 0.0);
    assert_sim(sys, tb_system_prepare(sys), TB_SIM_OK);
    L[j] = tb_system_equilibrium_length(sys, 1);
    tb_system_free(sys);
  }
  return L[1] - L[0];
}

/* The commanded crawl for a travel of 10 m (E_COMMANDED, written to the
 * cases) and its static travel. */
#define E_COMMANDED 9.9232863110544312

Test(elevator, commanded_distance_for_10_m_travelled)
{
  tb_system *sys = elevator_system(E_LOWER_MASS, 0.0);
  const tb_crawl_law law = {TB_CRAWL_RE, 10.0, 400.0, 4.0, 1000.0, NAN, 1e-3};
  assert_sim(sys, tb_system_set_crawl(sys, 1, 2, &law, 1000.0), TB_SIM_OK);
  double d = NAN;
  assert_sim(sys, tb_system_crawl_distance_for(sys, 10.0, &d), TB_SIM_OK);
  cr_log_info("commanded %.17g m for 10 m travelled (static travel of 10 m commanded: %.6f m)", d, static_travel(10.0));
  /* the bound: within 1 cm; the root finder's own: 1e-12 of 10 m
   * (the equilibrium's rounding is ~1e-12 m on the 10 km tethers) */
  const double travel = static_travel(d);
  cr_assert(fabs(travel - 10.0) < 1e-2, "travel %.12f m", travel);
  cr_assert(fabs(travel - 10.0) < 1e-10, "travel %.12f m: not the root finder's", travel);
  /* the value the cases write, to its 17 digits (its rounding: 1e-15 m) */
  cr_assert(fabs(d - E_COMMANDED) < 1e-12, "commanded %.17g, the cases write %.17g", d, E_COMMANDED);
  /* negative control: 10 m commanded travels 10.07 m, beyond 1 cm */
  cr_assert(fabs(static_travel(10.0) - 10.0) > 1e-2, "10 m commanded travels %.6f m", static_travel(10.0));
  assert_error(sys, tb_system_crawl_distance_for(sys, -1.0, &d), TB_SIM_EINVAL,
               "crawl distance: the travelled distance must be positive and finite");
  /* the MIMCL travels: 4 km, 2 m and 9.75 m on the undamped chain
   * (elevator-mimcl-4km-beads writes the first; with the series units the
   * MIMCL cases' commands are test_damper.c's) */
  static const double travels[] = {4000.0, 2.0, 9.75};
  static const double written[] = {3964.1096765163793, 1.984662475723177, 9.675204947525188};
  for (int i = 0; i < 3; i++) {
    double di = NAN;
    assert_sim(sys, tb_system_crawl_distance_for(sys, travels[i], &di), TB_SIM_OK);
    cr_log_info("commanded %.17g m for %g m travelled", di, travels[i]);
    const double ti = static_travel(di);
    cr_assert(fabs(ti - travels[i]) < 1e-12 * travels[i] + 1e-11, "travel %.12f m of %g", ti, travels[i]);
    /* the case files' value, to its rounding (17 digits) */
    cr_assert(fabs(di - written[i]) < 1e-13 * travels[i] + 1e-14, "commanded %.17g, the case writes %.17g", di,
              written[i]);
  }
  tb_system_free(sys);
  sys = elevator_system(E_LOWER_MASS, 0.0);
  assert_error(sys, tb_system_crawl_distance_for(sys, 10.0, &d), TB_SIM_EINVAL,
               "crawl distance: set the crawl first (tb_system_set_crawl)");
  tb_system_free(sys);
}

/* The elevator-station distance's change (s2.length less its value at
 * t = 0) over one orbital period from 500 s after the crawl's end t_F, for
 * the RE law (1/alpha, Dt) commanded over d metres: its mean and its
 * ripple (largest less smallest). */
static void travelled_after(double alpha_inv, double delay, double t_F, double d, double *mean, double *ripple)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "travel.csv", path, sizeof path);
  tb_system *sys = elevator_system(E_LOWER_MASS, 0.0);
  const tb_crawl_law law = {TB_CRAWL_RE, d, alpha_inv, 4.0, delay, NAN, 1e-3};
  assert_sim(sys, tb_system_set_crawl(sys, 1, 2, &law, 1000.0), TB_SIM_OK);
  assert_sim(sys, tb_system_prepare(sys), TB_SIM_OK);
  const double T = 2 * M_PI / tb_system_orbit_rate(sys), from = t_F + 500.0;
  const tb_run_options o = {TB_INTEGRATOR_BDF, 1e-12, ceil((from + T) / 5.0) * 5.0, 5.0, 0};
  assert_sim(sys, tb_system_run(sys, &o, path, NULL, NULL, NULL), TB_SIM_OK);
  tb_system_free(sys);
  tb_table *t = tb_table_create();
  cr_assert_eq(tb_table_load(t, path), 0, "%s", tb_table_error(t));
  const double *tt = col(t, "t"), *L = col(t, "s2.length");
  double sum = 0, lo = INFINITY, hi = -INFINITY;
  int n = 0;
  for (size_t i = 0; i < tb_table_rows(t); i++)
    if (tt[i] >= from && tt[i] < from + T) {
      const double x = L[i] - L[0];
      sum += x, n++, lo = fmin(lo, x), hi = fmax(hi, x);
    }
  tb_table_free(t);
  cr_assert_gt(n, 1000);
  *mean = sum / n;
  *ripple = hi - lo;
}

/*
 * With the pre-solved commanded distance, the elevator's travel averaged
 * over one orbit of the steady state after the crawl is within 1 % of 10 m
 * (the bound) in the three RE runs: the whole period averages the
 * ripple that J2 drives at 28.5 deg (the libration and the stretch it
 * modulates at the orbit's period and its harmonics). Measured: 9.988 to
 * 9.991 m (1 cm below the static equilibrium's 10 m: the vertical is not an
 * exact equilibrium of the inclined J2 field, and the mean tension of the
 * librating system is lower), ripple 5.0 to 5.5 cm; 10 m commanded travels
 * 10.068 m. Negative control: 1.5 % more commanded misses the bound.
 */
Test(elevator, travel_after_the_crawl_averages_to_10_m, .timeout = 120)
{
  static const struct {
    double alpha_inv, delay, t_F;
  } re[3] = {{100, 500, 2329.3}, {200, 500, 3158.7}, {400, 1000, 5317.4}};
  for (int i = 0; i < 3; i++) {
    double mean, ripple;
    travelled_after(re[i].alpha_inv, re[i].delay, re[i].t_F, E_COMMANDED, &mean, &ripple);
    cr_log_info("RE 1/alpha = %g s: travel averaged over an orbit %.4f m, ripple %.4f m", re[i].alpha_inv, mean, ripple);
    cr_assert(fabs(mean - 10.0) <= 0.01 * 10.0, "RE %g: travel %.5f m", re[i].alpha_inv, mean);
    /* the ripple: J2's, 0.05 m peak to peak measured; bounded by 0.1 m */
    cr_assert(ripple > 0 && ripple < 0.1, "RE %g: ripple %.4f m", re[i].alpha_inv, ripple);
  }
  double mean, ripple;
  travelled_after(400, 1000, 5317.4, 10.0, &mean, &ripple);
  cr_log_info("RE 1/alpha = 400 s, 10 m commanded: travel %.4f m", mean);
  cr_assert(mean > 10.05 && mean < 10.1, "10 m commanded: travel %.5f m", mean);
  travelled_after(400, 1000, 5317.4, 1.015 * E_COMMANDED, &mean, &ripple);
  cr_assert(fabs(mean - 10.0) > 0.01 * 10.0, "1.5 %% too much commanded: travel %.5f m", mean);
}

/* ---- RE against MHT, and the RE time constants: the elevator's
 * longitudinal acceleration ---- */

/* elevator.f_along of the elevator system's run to t_end with `law` from
 * 1000 s (rows every 5 s, bdf, rtol 1e-12); *rows. Caller frees. */
static double *f_along_run(const tb_crawl_law *law, double t_end, size_t *rows)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "f_along.csv", path, sizeof path);
  tb_system *sys = elevator_system(E_LOWER_MASS, 0.0);
  assert_sim(sys, tb_system_set_crawl(sys, 1, 2, law, 1000.0), TB_SIM_OK);
  const tb_run_options o = {TB_INTEGRATOR_BDF, 1e-12, t_end, 5.0, 0};
  assert_sim(sys, tb_system_run(sys, &o, path, NULL, NULL, NULL), TB_SIM_OK);
  tb_system_free(sys);
  tb_table *t = tb_table_create();
  cr_assert_eq(tb_table_load(t, path), 0, "%s", tb_table_error(t));
  *rows = tb_table_rows(t);
  double *f = malloc(*rows * sizeof *f);
  cr_assert_not_null(f);
  memcpy(f, col(t, "elevator.f_along"), *rows * sizeof *f);
  tb_table_free(t);
  return f;
}

/* The largest amplitude of x's components at periods P0 to P1 over rows
 * [a, b) (5 s apart), Hann-windowed: the window's leakage from components
 * outside the band falls as the cube of the frequency gap. The bands used:
 * 50 to 62 s about the longitudinal mode's 56.2 s (tb_system_linear_modes,
 * equatorial; J2 and the crawl shift it), 600 to 700 s about the
 * elevator's in-plane swing (653 s). */
static double band_amplitude(const double *x, size_t a, size_t b, double P0, double P1)
{
  double best = 0;
  for (double P = P0; P <= P1 + 1e-9; P += 0.001 * P0) {
    double W = 0, m = 0, c = 0, s = 0;
    const double n = (double)(b - a - 1);
    for (size_t i = a; i < b; i++) {
      const double w = 0.5 - 0.5 * cos(2 * M_PI * (double)(i - a) / n);
      W += w, m += w * x[i];
    }
    m /= W;
    for (size_t i = a; i < b; i++) {
      const double w = 0.5 - 0.5 * cos(2 * M_PI * (double)(i - a) / n), ph = 2 * M_PI * 5.0 * (double)i / P;
      c += w * (x[i] - m) * cos(ph), s += w * (x[i] - m) * sin(ph);
    }
    best = fmax(best, 2 * hypot(c, s) / W);
  }
  return best;
}

typedef struct {
  double law_peak;     /* the law's largest |dl''|, m/s^2 */
  double overshoot;    /* the largest departure from the quasi-static response over the manoeuvre / law_peak */
  double ring_after;   /* the longitudinal mode's amplitude (50 to 62 s) after the manoeuvre, m/s^2 */
  double swing_after;  /* the elevator's in-plane swing's (600 to 700 s) after it, m/s^2 */
} accel_figures;

/* A perturbation of the record (the negative controls): amplitude A at
 * period P added to f_along from time t_on on. */
typedef struct {
  double A, P, t_on;
} accel_control;

/*
 * The elevator's longitudinal acceleration caused by the crawl, a(t) =
 * f_along(t) less the same system's f_along without it (f0: a 1e-9 m
 * crawl, so the J2-driven libration and its ripple cancel), against the
 * quasi-static response g1 dl''(t) + g2 dl(t) + g3 dl'(t) + g0 (least
 * squares over the manoeuvre [1000 s, t_F]: g1 ~ 1, the station's recoil
 * and the tilt in it; g2 ~ -3 n^2, the tidal pull's change with height;
 * g3 the Coriolis tilt). The overshoot is the residual's largest value over
 * the manoeuvre relative to the law's peak; the ringing and the swing, the
 * residual's amplitude after the manoeuvre in the band of the longitudinal
 * mode (56.2 s) and of the elevator's in-plane swing between its two arms
 * (653 s: (T/l2 + T/l3)/m = (406/1000 + 386/9000)/5000 gives 663 s).
 */
static accel_figures accel_figures_of(const tb_crawl_law *law, double t_F, double t_end, const double *f0,
                                      accel_control ctl)
{
  size_t rows;
  double *f = f_along_run(law, t_end, &rows);
  const size_t i0 = 200, iF = (size_t)ceil(t_F / 5.0); /* rows at 1000 s and just after t_F */
  cr_assert_lt(iF, rows);
  accel_figures r = {0};
  gsl_matrix *X = gsl_matrix_alloc(iF - i0, 4), *cov = gsl_matrix_alloc(4, 4);
  gsl_vector *y = gsl_vector_alloc(iF - i0), *g = gsl_vector_alloc(4);
  gsl_multifit_linear_workspace *ws = gsl_multifit_linear_alloc(iF - i0, 4);
  cr_assert(X && cov && y && g && ws);
  double *res = calloc(rows, sizeof *res), *dl = calloc(rows, sizeof *dl), *acc = calloc(rows, sizeof *acc),
         *vel = calloc(rows, sizeof *vel);
  cr_assert(res && dl && acc && vel);
  for (size_t i = i0; i < rows; i++) {
    const double t = 5.0 * (double)i;
    cr_assert_eq(tb_crawl_eval(law, t - 1000.0, &dl[i], &vel[i], &acc[i]), TB_ANALYTIC_OK);
    r.law_peak = fmax(r.law_peak, fabs(acc[i]));
    res[i] = f[i] - f0[i] + (t >= ctl.t_on && ctl.A != 0 ? ctl.A * sin(2 * M_PI * (t - ctl.t_on) / ctl.P) : 0.0);
  }
  for (size_t i = i0; i < iF; i++) {
    gsl_matrix_set(X, i - i0, 0, acc[i]);
    gsl_matrix_set(X, i - i0, 1, dl[i]);
    gsl_matrix_set(X, i - i0, 2, 1.0);
    gsl_matrix_set(X, i - i0, 3, vel[i]);
    gsl_vector_set(y, i - i0, res[i]);
  }
  double chisq;
  cr_assert_eq(gsl_multifit_linear(X, y, g, cov, &chisq, ws), 0);
  const double g1 = gsl_vector_get(g, 0), g2 = gsl_vector_get(g, 1), g0 = gsl_vector_get(g, 2), g3 = gsl_vector_get(g, 3);
  for (size_t i = i0; i < rows; i++) res[i] -= g1 * acc[i] + g2 * dl[i] + g0 + g3 * vel[i];
  for (size_t i = i0; i < iF; i++) r.overshoot = fmax(r.overshoot, fabs(res[i]));
  r.overshoot /= r.law_peak;
  r.ring_after = band_amplitude(res, iF, rows, 50.0, 62.0);
  r.swing_after = band_amplitude(res, iF, rows, 600.0, 700.0);
  gsl_multifit_linear_free(ws);
  gsl_matrix_free(X), gsl_matrix_free(cov);
  gsl_vector_free(y), gsl_vector_free(g);
  free(res), free(dl), free(acc), free(vel), free(f);
  return r;
}

/*
 * The report's findings on the elevator's longitudinal acceleration
 * (f_along), measured on the elevator cases' system and laws (rtol 1e-12,
 * rows every 5 s; docs/elevator-scenarios.md):
 *   RE against MHT at 1/alpha = 400 s: the overshoot (RE 1.4e-2 of its
 *   law's peak, MHT 1.06: MHT's acceleration steps ring the undamped mode
 *   by about the step) and the ringing after the manoeuvre (RE 5.1e-12
 *   m/s^2, MHT 2.9e-5), RE lower in each;
 *   1/alpha = 100 and 200 s excite the elevator's in-plane swing (653 s)
 *   that 400 s does not: after the crawl 2.5e-5 and 5.4e-6 m/s^2 against
 *   1.0e-7 (the ringing after every RE law, 5e-12 to 5e-11 m/s^2, is below
 *   MHT's by 5e5 or more).
 * Each check has its negative control: the record perturbed by the
 * smallest error the check exists for must fail it.
 */
Test(elevator, re_against_mht_and_the_re_time_constants, .timeout = 180)
{
  /* the crawl-free run (a 1e-9 m crawl), to 12000 s */
  const tb_crawl_law none = {TB_CRAWL_RE, 1e-9, 400.0, 4.0, 1000.0, NAN, 1e-3};
  size_t rows0;
  double *f0 = f_along_run(&none, 12000.0, &rows0);
  static const struct {
    const char *name;
    tb_crawl_law law;
    double t_F, t_end;
  } runs[4] = {
    {"RE 100", {TB_CRAWL_RE, E_COMMANDED, 100.0, 4.0, 500.0, NAN, 1e-3}, 2329.3, 10000.0},
    {"RE 200", {TB_CRAWL_RE, E_COMMANDED, 200.0, 4.0, 500.0, NAN, 1e-3}, 3158.7, 10000.0},
    {"RE 400", {TB_CRAWL_RE, E_COMMANDED, 400.0, 4.0, 1000.0, NAN, 1e-3}, 5317.4, 12000.0},
    {"MHT 400", {TB_CRAWL_MHT, E_COMMANDED, 400.0, 4.0, NAN, 0.2, 1e-3}, 6135.1, 12000.0},
  };
  accel_figures a[4];
  const accel_control none_ctl = {0, 1, 0};
  for (int i = 0; i < 4; i++) {
    a[i] = accel_figures_of(&runs[i].law, runs[i].t_F, runs[i].t_end, f0, none_ctl);
    cr_log_info("%s: law peak %.4e m/s^2, overshoot %.3e of it; after the manoeuvre: ringing %.3e m/s^2, swing %.3e m/s^2",
                runs[i].name, a[i].law_peak, a[i].overshoot, a[i].ring_after, a[i].swing_after);
  }
  const accel_figures *re = &a[2], *mht = &a[3];
  /* RE lower than MHT in overshoot by 10 times or more (measured 77): a
   * continuous commanded acceleration leaves only the quasi-static fit's
   * residual, a step rings the undamped mode by about its size. Control: a
   * ringing of 12 % of the RE law's peak added over the manoeuvre (what a
   * start step of that size leaves), the smallest that crosses MHT/10. */
  cr_assert_lt(re->overshoot, 0.1 * mht->overshoot, "overshoot: RE %.3e, MHT %.3e", re->overshoot, mht->overshoot);
  accel_figures c = accel_figures_of(&runs[2].law, runs[2].t_F, runs[2].t_end, f0,
                                     (accel_control){0.12 * re->law_peak, 56.2, 1000.0});
  cr_assert_geq(c.overshoot, 0.1 * mht->overshoot, "control: overshoot %.3e", c.overshoot);
  /* RE lower than MHT in the ringing after the manoeuvre by 1000 times or
   * more (measured 5.7e6: RE's tail is as smooth as its start). Control: a
   * ringing of 1e-7 m/s^2 (0.8 % of the RE law's peak) left after t_F. */
  for (int i = 0; i < 3; i++)
    cr_assert_lt(a[i].ring_after, 1e-3 * mht->ring_after, "ringing: %s %.3e, MHT %.3e", runs[i].name, a[i].ring_after,
                 mht->ring_after);
  c = accel_figures_of(&runs[2].law, runs[2].t_F, runs[2].t_end, f0, (accel_control){1e-7, 56.2, runs[2].t_F});
  cr_assert_geq(c.ring_after, 1e-3 * mht->ring_after, "control: ringing %.3e", c.ring_after);
  /* The swing after the crawl: above 1e-6 m/s^2 for 1/alpha = 100 and 200 s,
   * below it for 400 s (1e-6: 10 times the 400 s figure, 5 times below the
   * 200 s one; the law's time scale near the swing's 653 s period, or
   * faster, drives it through the Coriolis force of the climb). Controls:
   * 400 s with a swing of 1.2e-6 m/s^2 added fails; a 200 s law run with
   * 1/alpha = 400 s is the 400 s figure itself, below. */
  cr_assert_gt(a[0].swing_after, 1e-6, "RE 100: swing %.3e", a[0].swing_after);
  cr_assert_gt(a[1].swing_after, 1e-6, "RE 200: swing %.3e", a[1].swing_after);
  cr_assert_lt(a[2].swing_after, 1e-6, "RE 400: swing %.3e", a[2].swing_after);
  /* MHT's steps, quicker than the swing, drive it too: 1.6e-6 */
  cr_assert_gt(mht->swing_after, 1e-6, "MHT 400: swing %.3e", mht->swing_after);
  /* the swing during the manoeuvre is the faster laws' overshoot: 0.14 and
   * 0.11 of their peaks against 400 s's 0.014 (5 times: half the measured) */
  cr_assert_gt(a[0].overshoot, 5 * re->overshoot, "RE 100: overshoot %.3e", a[0].overshoot);
  cr_assert_gt(a[1].overshoot, 5 * re->overshoot, "RE 200: overshoot %.3e", a[1].overshoot);
  c = accel_figures_of(&runs[2].law, runs[2].t_F, runs[2].t_end, f0, (accel_control){1.2e-6, 653.0, runs[2].t_F});
  cr_assert_geq(c.swing_after, 1e-6, "control: swing %.3e", c.swing_after);
  free(f0);
}

/* The elevator system with beads in s2 and s3 (nb each, node-based: nb + 1
 * equal pieces, Kevlar's 1.131e-3 kg/m), the pieces next to the elevator
 * crawling (docs/elevator-scenarios.md, "Massive tethers"). Bodies: lower,
 * station, s2.b1 .. nb, elevator, s3.b1 .. nb, upper. d: those two pieces
 * changed by +-d before the start (the beads' masses stay). */
static tb_system *beaded_elevator(int nb, double d, int *elevator)
{
  tb_system *sys = tb_system_create();
  cr_assert_not_null(sys);
  const tb_gravity g = {T_MU, T_RE, T_J2, 0, 0, {0, 0, 0}};
  const tb_orbit o = {E_R, 0.0, 28.5 * M_PI / 180};
  assert_sim(sys, tb_system_set_gravity(sys, &g), TB_SIM_OK);
  assert_sim(sys, tb_system_set_orbit(sys, &o), TB_SIM_OK);
  const double lambda = 1440.0 * M_PI * 1e-6 / 4.0, L[2] = {1000.0, 9000.0};
  const char *const tn[2] = {"s2", "s3"};
  cr_assert_eq(tb_system_add_body(sys, "lower", E_LOWER_MASS), 0);
  cr_assert_eq(tb_system_add_body(sys, "station", 2.4e5), 1);
  cr_assert_eq(tb_system_add_segment(sys, "s1", 0, 10.0e3, E_EA, 0), 0);
  int prev = 1;
  for (int k = 0; k < 2; k++) {
    const double piece = L[k] / (nb + 1), m = lambda * piece;
    for (int b = 1; b <= nb + 1; b++) {
      char name[32];
      int idx;
      if (b <= nb) {
        snprintf(name, sizeof name, "%s.b%d", tn[k], b);
        idx = tb_system_add_body(sys, name, m);
      } else if (k == 0) {
        idx = tb_system_add_body(sys, "elevator", 5000.0);
        *elevator = idx;
      } else {
        idx = tb_system_add_body(sys, "upper", 1.0e4);
      }
      cr_assert_geq(idx, 0);
      snprintf(name, sizeof name, "%s.s%d", tn[k], b);
      const double shift = k == 0 && b == nb + 1 ? d : k == 1 && b == 1 ? -d : 0.0;
      cr_assert_geq(tb_system_add_segment(sys, name, prev, piece + shift, E_EA, 0), 0);
      prev = idx;
    }
  }
  return sys;
}

Test(elevator, crawl_on_beaded_tethers)
{
  /* Two beads in s2 and s3: s2's pieces 1..3 are segments 1..3, s3's 4..6.
   * The crawl moves s2.s3 (next to the elevator) and s3.s1. */
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "beads.csv", path, sizeof path);
  int elevator = -1;
  tb_system *sys = beaded_elevator(2, 0.0, &elevator);
  cr_assert_eq(elevator, 4);
  const tb_crawl_law law = {TB_CRAWL_RE, 10.0, 100.0, 4.0, 500.0, NAN, 1e-3};
  assert_sim(sys, tb_system_set_crawl(sys, 3, 4, &law, 1000.0), TB_SIM_OK);
  cr_assert_eq(tb_system_crawler(sys), elevator);
  assert_error(sys, tb_system_set_crawl_tether(sys, 2, 1, 3, "s2"), TB_SIM_EINVAL,
               "crawl tether: needs a crawling segment (given 2 of 7)");
  assert_error(sys, tb_system_set_crawl_tether(sys, 3, 3, 3, "s2"), TB_SIM_EINVAL,
               "crawl tether: 3 .. 3 must be two or more segments around 3 (of 7)");
  assert_error(sys, tb_system_set_crawl_tether(sys, 3, 1, 4, "s2"), TB_SIM_EINVAL,
               "crawl tether: s3.s1 crawls too: one crawling piece per tether");
  assert_error(sys, tb_system_set_crawl_tether(sys, 3, 1, 3, "s1"), TB_SIM_EINVAL,
               "crawl tether: the name 's1' is taken");
  assert_sim(sys, tb_system_set_crawl_tether(sys, 3, 1, 3, "s2"), TB_SIM_OK);
  assert_error(sys, tb_system_set_crawl_tether(sys, 4, 4, 6, "s2"), TB_SIM_EINVAL,
               "crawl tether: the name 's2' is taken");
  assert_sim(sys, tb_system_set_crawl_tether(sys, 4, 4, 6, "s3"), TB_SIM_OK);
  const tb_run_options o = {TB_INTEGRATOR_BDF, 1e-10, 3000.0, 5.0, 0};
  tb_run_stats st;
  assert_sim(sys, tb_system_run(sys, &o, path, NULL, NULL, &st), TB_SIM_OK);
  tb_system_free(sys);
  tb_table *t = tb_table_create();
  cr_assert_eq(tb_table_load(t, path), 0, "%s", tb_table_error(t));
  const size_t rows = tb_table_rows(t);
  cr_assert_eq(rows, 601);
  const double *tt = col(t, "t"), *l02 = col(t, "s2.l0"), *r02 = col(t, "s2.l0_rate"), *l03 = col(t, "s3.l0"),
               *r03 = col(t, "s3.l0_rate"), *T2 = col(t, "s2.tension"), *L2 = col(t, "s2.length"),
               *T3 = col(t, "s3.tension"), *L3 = col(t, "s3.length");
  const double *p2[3] = {col(t, "s2.s1.length"), col(t, "s2.s2.length"), col(t, "s2.s3.length")};
  const double *q2[3] = {col(t, "s2.s1.tension"), col(t, "s2.s2.tension"), col(t, "s2.s3.tension")};
  const double *p3[3] = {col(t, "s3.s1.length"), col(t, "s3.s2.length"), col(t, "s3.s3.length")};
  const double *q3 = col(t, "s3.s1.tension"), *lr2 = col(t, "s2.length_rate");
  const double a2 = 1000.0 / 3, a3 = 9000.0 / 3;
  double max_law = 0, max_sum = 0, max_piece = 0, max_fixed = 0, wrong = 0, worst_rate = 0, largest_rate = 0;
  for (size_t i = 0; i < rows; i++) {
    double dl, rate;
    cr_assert_eq(tb_crawl_eval(&law, tt[i] - 1000.0, &dl, &rate, NULL), 0);
    /* the whole tethers' controlled lengths: the pieces' summed */
    max_law = fmax(max_law, fmax(fabs(l02[i] - (1000.0 + dl)), fabs(l03[i] - (9000.0 - dl))));
    max_law = fmax(max_law, fmax(fabs(r02[i] - rate), fabs(r03[i] + rate)));
    max_sum = fmax(max_sum, fmax(fabs(L2[i] - (p2[0][i] + p2[1][i] + p2[2][i])),
                                 fabs(L3[i] - (p3[0][i] + p3[1][i] + p3[2][i]))));
    /* the tether's tension is its piece's beside the elevator, the same number */
    cr_assert_eq(T2[i], q2[2][i]);
    cr_assert_eq(T3[i], q3[i]);
    /* that piece carries the crawl: EA (l - l0(t))/l0(t), l0 = L/3 +- dl ... */
    max_piece = fmax(max_piece, fmax(fabs(q2[2][i] - E_EA * (p2[2][i] - (a2 + dl)) / (a2 + dl)),
                                     fabs(q3[i] - E_EA * (p3[0][i] - (a3 - dl)) / (a3 - dl))));
    /* ... and the others keep L/3 (the beads stay at their material coordinates) */
    for (int j = 0; j < 2; j++) max_fixed = fmax(max_fixed, fabs(q2[j][i] - E_EA * (p2[j][i] - a2) / a2));
    /* negative control: s2's piece next to the station with the crawl's l0 */
    wrong = fmax(wrong, fabs(q2[0][i] - E_EA * (p2[0][i] - (a2 + dl)) / (a2 + dl)));
  }
  for (size_t i = 1; i + 1 < rows; i++) {
    worst_rate = fmax(worst_rate, fabs(lr2[i] - (L2[i + 1] - L2[i - 1]) / (tt[i + 1] - tt[i - 1])));
    largest_rate = fmax(largest_rate, fabs(lr2[i]));
  }
  cr_log_info("beaded crawl: law %.2e m, sums %.2e m, crawling piece %.2e N, fixed %.2e N, wrong piece %.3g N, "
              "length rate %.2e of %.3e m/s (%ld steps)", max_law, max_sum, max_piece, max_fixed, wrong, worst_rate,
              largest_rate, st.steps);
  /* l0 = L/3 summed thrice + dl, 17 digits: rounding of 1 km and 9 km (1e-12 m) */
  cr_assert(max_law < 1e-11, "controlled lengths off the law by %.3e", max_law);
  /* three lengths of 1e3 m summed after their 17-digit round trip: a few ulp of 9 km (2e-12 m each) */
  cr_assert(max_sum < 1e-11, "the tether's length is not its pieces' sum: %.3e m", max_sum);
  /* as for the massless crawl: rounding of l (1e-13 m) x EA/l0 (170 N/m) */
  cr_assert(max_piece < 1e-8 && max_fixed < 1e-8, "piece tensions off EA e by %.3e, %.3e N", max_piece, max_fixed);
  /* EA dl/l0 = 5.5e4 x 10 / 333 = 1650 N at the crawl's end */
  cr_assert(wrong > 1e3, "the crawl's l0 on the piece next to the station fits too (%.3e N)", wrong);
  /* the length's rate: the pieces' rates summed, against the sum's central
   * differences (5 s rows: h^2 L'''/6 of the 56 s mode, as for the massless
   * crawl; measured 3.6e-4 of the largest rate) */
  cr_assert(largest_rate > 0.01, "the crawl's largest rate %.3e m/s", largest_rate);
  cr_assert(worst_rate < 1e-3 * largest_rate, "s2.length_rate off the length's derivative by %.3e m/s", worst_rate);
  tb_table_free(t);
  unlink(path);
  rmdir(s.dir);
}

/* s2's stretched length (its three pieces summed) with its piece next to
 * the elevator d longer and s3's d shorter, less that with d = 0. */
static double beaded_static_travel(double d)
{
  double L[2];
  for (int j = 0; j < 2; j++) {
    int e;
    tb_system *sys = beaded_elevator(2, j ? d : 0.0, &e);
    assert_sim(sys, tb_system_prepare(sys), TB_SIM_OK);
    L[j] = 0;
    for (int k = 1; k <= 3; k++) L[j] += tb_system_equilibrium_length(sys, k);
    tb_system_free(sys);
  }
  return L[1] - L[0];
}

Test(elevator, commanded_distance_on_beaded_tethers)
{
  /* With beads the travel is the whole tether's: s2's pieces summed (the
   * other pieces' stretch changes with the tension too). */
  int e;
  tb_system *sys = beaded_elevator(2, 0.0, &e);
  const tb_crawl_law law = {TB_CRAWL_RE, 10.0, 400.0, 4.0, 1000.0, NAN, 1e-3};
  assert_sim(sys, tb_system_set_crawl(sys, 3, 4, &law, 1000.0), TB_SIM_OK);
  double piece = NAN, whole = NAN;
  assert_sim(sys, tb_system_crawl_distance_for(sys, 10.0, &piece), TB_SIM_OK);
  assert_sim(sys, tb_system_set_crawl_tether(sys, 3, 1, 3, "s2"), TB_SIM_OK);
  assert_sim(sys, tb_system_set_crawl_tether(sys, 4, 4, 6, "s3"), TB_SIM_OK);
  assert_sim(sys, tb_system_crawl_distance_for(sys, 10.0, &whole), TB_SIM_OK);
  tb_system_free(sys);
  const double t_whole = beaded_static_travel(whole), t_piece = beaded_static_travel(piece);
  cr_log_info("beaded: commanded %.17g m (the piece alone: %.17g m), static travel %.12f m (%.12f m); massless %.17g m",
              whole, piece, t_whole, t_piece, E_COMMANDED);
  /* the root finder's 1e-12 of the travel, as for the massless chain */
  cr_assert(fabs(t_whole - 10.0) < 1e-10, "travel %.12f m", t_whole);
  /* Negative control: measured on the crawling piece alone the command
   * travels 10.0022 m: the other two pieces' stretch changes with the
   * tension (667 m x 0.18 N / EA), beyond 1 mm. */
  cr_assert(fabs(t_piece - 10.0) > 1e-3, "the piece's command travels %.12f m", t_piece);
  /* the tethers' 22.6 kg change the tensions by 0.2 N (5e-4 of them) and
   * the command from the massless chain's by 2.4e-5 m: within 1e-4 m */
  cr_assert(fabs(whole - E_COMMANDED) < 1e-4, "commanded %.17g m, massless %.17g m", whole, E_COMMANDED);
}

/* ---- passing beads (docs/elevator-scenarios.md, "Passing beads") ---- */

/* beaded_elevator(nb, d) crawling: s2's piece next to the elevator
 * lengthens, s3's shortens, each tether's pieces named as one. */
static void crawl_beaded(tb_system *sys, int nb, double gap, const tb_crawl_law *law, double start)
{
  assert_sim(sys, tb_system_set_crawl_pass_gap(sys, gap), TB_SIM_OK);
  assert_sim(sys, tb_system_set_crawl(sys, nb + 1, nb + 2, law, start), TB_SIM_OK);
  assert_sim(sys, tb_system_set_crawl_tether(sys, nb + 1, 1, nb + 1, "s2"), TB_SIM_OK);
  assert_sim(sys, tb_system_set_crawl_tether(sys, nb + 2, nb + 2, 2 * nb + 2, "s3"), TB_SIM_OK);
}

Test(elevator, bead_pass_conserves_mass_momentum_and_centre)
{
  /* Two beads per tether; s3's piece next to the elevator (4, elevator to
   * s3.b1) already down to the gap, 0.01 m: the pass at t = 0. Bodies:
   * lower 0, station 1, s2.b1 2, s2.b2 3, elevator 4, s3.b1 5, s3.b2 6,
   * upper 7; the bead closing in at 1 m/s along the line. */
  const int nb = 2;
  int elevator = -1;
  const double gap = 0.01, d = 3000.0 - gap;
  tb_system *sys = beaded_elevator(nb, d, &elevator);
  const tb_crawl_law law = {TB_CRAWL_RE, 2000.0, 100.0, 4.0, 500.0, NAN, 1e-3};
  crawl_beaded(sys, nb, gap, &law, 1000.0);
  const int n = tb_system_state_size(sys), nbody = tb_system_body_count(sys), nseg = tb_system_segment_count(sys);
  double *y = malloc(sizeof(double) * (size_t)n);
  cr_assert_not_null(y);
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  y[6 * 5 + 3] -= 1.0; /* s3.b1 towards the elevator (the line is along x at t = 0) */
  double d0[8][3], v0[8][3], d1[8][3], v1[8][3], mass[8], l0[2][7], st[2][7];
  int lo[2][7], up[2][7];
  for (int i = 0; i < nbody; i++) {
    assert_sim(sys, tb_system_body_offset(sys, 0.0, y, i, d0[i], v0[i]), TB_SIM_OK);
    mass[i] = 0;
  }
  mass[4] = 5000.0, mass[5] = 1440.0 * M_PI * 1e-6 / 4.0 * 3000.0; /* beaded_elevator's */
  for (int k = 0; k < nseg; k++)
    assert_sim(sys, tb_system_segment_state(sys, 0.0, y, k, &l0[0][k], &st[0][k], &lo[0][k], &up[0][k]), TB_SIM_OK);
  assert_sim(sys, tb_system_crawl_pass(sys, 0.0, y), TB_SIM_OK);
  for (int i = 0; i < nbody; i++) assert_sim(sys, tb_system_body_offset(sys, 0.0, y, i, d1[i], v1[i]), TB_SIM_OK);
  for (int k = 0; k < nseg; k++)
    assert_sim(sys, tb_system_segment_state(sys, 0.0, y, k, &l0[1][k], &st[1][k], &lo[1][k], &up[1][k]), TB_SIM_OK);
  /* the rewiring: s2.s3 now ends at s3.b1, s3.s1 runs s3.b1 -> elevator, s3.s2 elevator -> s3.b2 */
  cr_assert(lo[1][3] == 3 && up[1][3] == 5 && lo[1][4] == 5 && up[1][4] == 4 && lo[1][5] == 4 && up[1][5] == 6,
            "pieces 3..5: %d-%d %d-%d %d-%d", lo[1][3], up[1][3], lo[1][4], up[1][4], lo[1][5], up[1][5]);
  cr_assert_eq(tb_system_crawler(sys), elevator);
  /* only the pair moves, to the digit */
  for (int i = 0; i < nbody; i++)
    if (i != 4 && i != 5)
      for (int j = 0; j < 3; j++) cr_assert(d1[i][j] == d0[i][j] && v1[i][j] == v0[i][j], "body %d moved", i);
  const double M = mass[4] + mass[5];
  double dX = 0, dP = 0, P = 0, r0 = 0, r1 = 0, dot = 0;
  for (int j = 0; j < 3; j++) {
    dX = fmax(dX, fabs((mass[4] * (d1[4][j] - d0[4][j]) + mass[5] * (d1[5][j] - d0[5][j])) / M));
    dP = fmax(dP, fabs(mass[4] * (v1[4][j] - v0[4][j]) + mass[5] * (v1[5][j] - v0[5][j])));
    P = fmax(P, fabs(mass[4] * v0[4][j] + mass[5] * v0[5][j]));
    const double a = d0[5][j] - d0[4][j], b = d1[5][j] - d1[4][j];
    r0 += a * a, r1 += b * b, dot += a * b;
  }
  r0 = sqrt(r0), r1 = sqrt(r1);
  cr_log_info("bead pass: centre of mass moved %.3e m, momentum changed %.3e kg m/s (of %.3e); separation %.9f -> %.9f m",
              dX, dP, P, r0, r1);
  /* The pair's centre of mass and momentum are kept to rounding: offsets of
   * 1e3 m round at 1e-13 m, 1e-10 m is a thousand of those; the momentum,
   * 5e4 kg m/s, at 1e-11, 1e-8 likewise. Controls: the exchange done by
   * mirroring the bead through the crawler alone moves the centre by
   * 2 m_b |r| / M (1.4e-5 m here); the bead stuck to the crawler's velocity
   * changes the momentum by m_b |v_b - v_c| (3.4 kg m/s here). */
  cr_assert_lt(dX, 1e-10, "centre of mass moved %.3e m", dX);
  cr_assert_lt(dP, 1e-8, "momentum changed %.3e kg m/s", dP);
  double du = 0;
  for (int j = 0; j < 3; j++) du += (v0[5][j] - v0[4][j]) * (v0[5][j] - v0[4][j]);
  cr_assert_gt(2.0 * mass[5] * r0 / M, 1e4 * 1e-10, "control: the naive exchange's shift");
  cr_assert_gt(mass[5] * sqrt(du), 1e4 * 1e-8, "control: the stuck bead's momentum change");
  /* the bead on the other side, as far but for S's stretch taking L's
   * strain: gap (e_L - e_S), 1.4e-5 m here (the elevator 3 km up, s2's
   * tension 77 N above s3's); to 1e-11 m, S's stretch being formed from
   * 1e3 m offsets (1e-13 m) */
  cr_assert_lt(dot, -0.999999 * r0 * r1, "the bead is not across the crawler");
  const double expected = gap * (st[0][3] / l0[0][3] - st[0][4] / l0[0][4]);
  cr_assert_lt(fabs((r1 - r0) - expected), 1e-11, "separation %.12f -> %.12f m, expected a change of %.6e m", r0, r1,
               expected);
  /* each tether's material kept (the l0 sums, to rounding of 1e3 m); S at the
   * gap, with L's strain: its stretch gap e_L to 1e-11 m (formed from body
   * offsets of up to 1e4 m from the reference point, which round at 2e-12 m) */
  double s2a = 0, s2b = 0, s3a = 0, s3b = 0;
  for (int k = 1; k <= 3; k++) s2a += l0[0][k];
  for (int k = 4; k <= 6; k++) s3a += l0[0][k];
  for (int k = 1; k <= 4; k++) s2b += l0[1][k];
  for (int k = 5; k <= 6; k++) s3b += l0[1][k];
  cr_assert_lt(fabs(s2b - s2a), 1e-9, "s2's material %.12f -> %.12f m", s2a, s2b);
  cr_assert_lt(fabs(s3b - s3a), 1e-9, "s3's material %.12f -> %.12f m", s3a, s3b);
  cr_assert_lt(fabs(l0[1][4] - gap), 1e-12, "S's l0 %.15f", l0[1][4]);
  const double strain_L = st[0][3] / l0[0][3], strain_S = st[1][4] / l0[1][4];
  cr_assert_lt(fabs(st[1][4] - strain_L * gap), 1e-11, "S's strain %.10e, L's %.10e", strain_S, strain_L);
  free(y);
  tb_system_free(sys);
}

/* The elevator's position and the station's specific force along the run
 * (columns elevator.x and station.fx). */
static void passing_run(double gap, double rtol, const char *path, tb_run_stats *st, tb_crawl_law *law)
{
  const int nb = 8;
  int elevator = -1;
  tb_system *sys = beaded_elevator(nb, 0.0, &elevator);
  *law = (tb_crawl_law){TB_CRAWL_RE, 2500.0, 100.0, 4.0, 500.0, NAN, 1e-3};
  crawl_beaded(sys, nb, gap, law, 100.0);
  const tb_run_options o = {TB_INTEGRATOR_BDF, rtol, 1500.0, 5.0, 0};
  assert_sim(sys, tb_system_run(sys, &o, path, NULL, NULL, st), TB_SIM_OK);
  tb_system_free(sys);
}

Test(elevator, crawl_passes_several_beads)
{
  /* Eight beads per tether: s3's pieces are 1000 m, so the 2500 m crawl
   * (RE, 1/alpha = 100 s, from t = 100 s) passes s3.b1 and s3.b2. */
  scratch_dir s;
  scratch_make(&s);
  char path[3][PATH_MAX];
  static const double gaps[3] = {0.04, 0.02, 0.01};
  tb_run_stats st;
  tb_crawl_law law;
  tb_table *t[3];
  for (int g = 0; g < 3; g++) {
    char name[32];
    snprintf(name, sizeof name, "pass%d.csv", g);
    scratch_path(&s, name, path[g], sizeof path[g]);
    passing_run(gaps[g], 1e-9, path[g], &st, &law);
    cr_assert_eq(st.bead_passes, 2, "gap %g: %ld beads passed", gaps[g], st.bead_passes);
    t[g] = load_table(path[g]);
  }
  const size_t rows = tb_table_rows(t[2]);
  cr_assert_eq(rows, 301);
  const double *tt = col(t[2], "t"), *l2 = col(t[2], "s2.l0"), *l3 = col(t[2], "s3.l0");
  /* Through the passes each tether's unstretched length is the law's, to
   * rounding of 1e4 m (1e-9 m is 1e3 of those); a pass that lost its gap of
   * material would be 0.01 m off. */
  double worst = 0;
  for (size_t i = 0; i < rows; i++) {
    double dl, rate;
    cr_assert_eq(tb_crawl_eval(&law, tt[i] - 100.0, &dl, &rate, NULL), 0);
    worst = fmax(worst, fmax(fabs(l2[i] - (1000.0 + dl)), fabs(l3[i] - (9000.0 - dl))));
  }
  cr_assert_lt(worst, 1e-9, "l0 off the law by %.3e m", worst);
  /* First order in the gap: the runs' differences in the elevator's
   * position halve with the gap (for 0.04 and 0.02 against 0.01 a ratio of
   * 3 is first order, 5 second; measured 3.26, order 1.18). The integration's error is far below the
   * gap's 1e-5 m: at rtol 1e-10 the differences and the order (1.177) are
   * those of 1e-9 (1.179) to three digits. Control: the order is 1 within 0.25,
   * where a scheme with a fixed error (none in the gap) gives 0 and a
   * second-order one 2. */
  double d[2] = {0, 0};
  for (int g = 0; g < 2; g++) {
    const double *a = col(t[g], "elevator.x"), *b = col(t[2], "elevator.x");
    for (size_t i = 0; i < rows; i++) d[g] = fmax(d[g], fabs(a[i] - b[i]));
  }
  /* d[0] = C (0.04 - 0.01), d[1] = C (0.02 - 0.01) for first order: ratio 3 */
  const double order = log2(d[0] / d[1] - 1.0);
  cr_log_info("passing beads: elevator.x differences %.3e (0.04) and %.3e (0.02) from gap 0.01: order %.3f", d[0], d[1],
              order);
  cr_assert_lt(fabs(order - 1.0), 0.25, "order in the gap %.3f (differences %.3e, %.3e)", order, d[0], d[1]);
  cr_assert_lt(d[1], 1e-2 * 0.01, "the pass's error %.3e m exceeds 1e-2 of the gap", d[1]);
  for (int g = 0; g < 3; g++) tb_table_free(t[g]);
}

Test(elevator, auto_hears_the_crawl_law)
{
  /* A law that steps its acceleration at its start (MIMCL, MHT) rings the
   * elevator's longitudinal mode at a0 m_e / k (k: the two crawling
   * segments' stiffness, EA/l0 each); `auto` runs adams above 100 times the
   * offsets' absolute tolerance, as for a ringing start (docs/simulator.md,
   * "Choosing the integrator"). At rest on the vertical the offsets' scale
   * is 1e-6 of the line and, at rtol 1e-13, the 64-ulp floor of the longest
   * segment binds. The ring is linear in the distance, so the threshold is
   * a distance: 1.1 times it adams, 0.9 bdf. */
  const double rtol = 1e-13;
  tb_system *sys = elevator_system(E_LOWER_MASS, 0.0);
  assert_sim(sys, tb_system_prepare(sys), TB_SIM_OK);
  const double threshold = 100 * 64 * DBL_EPSILON * tb_system_equilibrium_length(sys, 0);
  cr_assert_gt(threshold, 100 * rtol * 1e-6 * 21.0e3, "the floor binds");
  tb_crawl_law law = {TB_CRAWL_MIMCL, 3964.1096765163793, 400, 4, NAN, 0.2, 1e-3};
  tb_crawl_summary sum;
  cr_assert_eq(tb_crawl_summarize(&law, &sum), TB_ANALYTIC_OK);
  const double ring_per_m = sum.start_acceleration / law.distance * 5000.0 / (E_EA / 1000.0 + E_EA / 9000.0);
  const double at_threshold = threshold / ring_per_m;
  cr_log_info("the 4 km MIMCL crawl rings %.3e m; adams from a distance of %.3e m", ring_per_m * law.distance,
              at_threshold);
  assert_sim(sys, tb_system_set_crawl(sys, 1, 2, &law, 1000.0), TB_SIM_OK);
  cr_assert_eq(tb_system_choose_integrator(sys, rtol, 11000.0, 5.0), TB_INTEGRATOR_ADAMS);
  law.distance = 1.1 * at_threshold;
  assert_sim(sys, tb_system_set_crawl(sys, 1, 2, &law, 1000.0), TB_SIM_OK);
  cr_assert_eq(tb_system_choose_integrator(sys, rtol, 11000.0, 5.0), TB_INTEGRATOR_ADAMS);
  law.distance = 0.9 * at_threshold;
  assert_sim(sys, tb_system_set_crawl(sys, 1, 2, &law, 1000.0), TB_SIM_OK);
  cr_assert_eq(tb_system_choose_integrator(sys, rtol, 11000.0, 5.0), TB_INTEGRATOR_BDF);
  /* RE is smooth through its start: bdf, at any distance */
  const tb_crawl_law re = {TB_CRAWL_RE, 3964.1096765163793, 400, 4, 1000, NAN, 1e-3};
  assert_sim(sys, tb_system_set_crawl(sys, 1, 2, &re, 1000.0), TB_SIM_OK);
  cr_assert_eq(tb_system_choose_integrator(sys, rtol, 11000.0, 5.0), TB_INTEGRATOR_BDF);
  /* the MIMCL crawl with a damper on s2 (spring k = EA/l0): adams while the
   * dashpot's relaxation k/c is below twice the fastest mode's estimate
   * (s2's, sqrt(2 k (1/m_station + 1/m_elevator))), bdf above it */
  law.distance = 3964.1096765163793;
  assert_sim(sys, tb_system_set_crawl(sys, 1, 2, &law, 1000.0), TB_SIM_OK);
  const double k = E_EA / 1000.0, c_bound = k / (2 * sqrt(2 * k * (1 / 2.4e5 + 1 / 5000.0)));
  assert_sim(sys, tb_system_set_damper(sys, 1, k, 1e5), TB_SIM_OK);
  cr_assert_eq(tb_system_choose_integrator(sys, rtol, 11000.0, 5.0), TB_INTEGRATOR_ADAMS);
  assert_sim(sys, tb_system_set_damper(sys, 1, k, 1.1 * c_bound), TB_SIM_OK);
  cr_assert_eq(tb_system_choose_integrator(sys, rtol, 11000.0, 5.0), TB_INTEGRATOR_ADAMS);
  assert_sim(sys, tb_system_set_damper(sys, 1, k, 0.9 * c_bound), TB_SIM_OK);
  cr_assert_eq(tb_system_choose_integrator(sys, rtol, 11000.0, 5.0), TB_INTEGRATOR_BDF);
  tb_system_free(sys);
}

/* The report's series units on all three segments (the tuned values of
 * testcases/elevator-re-400-series-dampers.yaml) drain the 4 km MIMCL
 * crawl's ring: it stays loud for log(ring / threshold) over the slowest of
 * the three segments' decay rates (tb_damper_series_mode), and auto runs
 * adams only where that lasts half the run or more (docs/simulator.md,
 * "Choosing the integrator"): bdf over the case's 11 000 s, adams over
 * 0.9 of twice that time, bdf over 1.1 of it. */
Test(elevator, auto_weighs_how_long_a_damped_ring_lasts)
{
  const double rtol = 1e-13;
  tb_system *sys = elevator_system(E_LOWER_MASS, 0.0);
  const double kd[3] = {5.4977871437821379, 54.977871437821379, 6.1086523819801532};
  const double c[3] = {395.45355523833092, 872.71821059999843, 239.98526408120756};
  const double l0[3] = {10.0e3, 1.0e3, 9.0e3}, m[4] = {E_LOWER_MASS, 2.4e5, 5000.0, 1.0e4};
  double slowest = INFINITY;
  for (int k = 0; k < 3; k++) {
    assert_sim(sys, tb_system_set_series_damper(sys, k, kd[k], c[k]), TB_SIM_OK);
    double decay, omega;
    cr_assert_eq(tb_damper_series_mode(E_EA / l0[k], kd[k], c[k], 1 / (1 / m[k] + 1 / m[k + 1]), &decay, &omega),
                 TB_ANALYTIC_OK);
    slowest = fmin(slowest, decay);
  }
  tb_crawl_law law = {TB_CRAWL_MIMCL, 3964.1096765163793, 400, 4, NAN, 0.2, 1e-3};
  tb_crawl_summary sum;
  cr_assert_eq(tb_crawl_summarize(&law, &sum), TB_ANALYTIC_OK);
  assert_sim(sys, tb_system_set_crawl(sys, 1, 2, &law, 1000.0), TB_SIM_OK);
  assert_sim(sys, tb_system_prepare(sys), TB_SIM_OK);
  const double ring = sum.start_acceleration * 5000.0 / (E_EA / 1000.0 + E_EA / 9000.0);
  const double threshold = 100 * 64 * DBL_EPSILON * tb_system_equilibrium_length(sys, 0);
  const double lasts = log(ring / threshold) / slowest;
  cr_log_info("the damped ring of %.3e m stays loud for %.0f s (slowest decay %.4e /s)", ring, lasts, slowest);
  cr_assert_lt(2 * lasts, 11000.0, "the case's run is the longer");
  cr_assert_eq(tb_system_choose_integrator(sys, rtol, 11000.0, 5.0), TB_INTEGRATOR_BDF);
  cr_assert_eq(tb_system_choose_integrator(sys, rtol, 0.9 * 2 * lasts, 5.0), TB_INTEGRATOR_ADAMS);
  cr_assert_eq(tb_system_choose_integrator(sys, rtol, 1.1 * 2 * lasts, 5.0), TB_INTEGRATOR_BDF);
  tb_system_free(sys);
}
