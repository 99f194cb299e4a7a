/*
 * test_run.c - tb_system_run: the uniform CSV it writes, determinism, atomic
 * output and its failures, option checks, the three integrators holding the
 * relative equilibrium, and the planar invariance of an equatorial orbit in
 * even zonal gravity.
 */
#include "sim_test.h"

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include "tb_compare.h"

/* 1 km dumbbell of the built-in cases: 1e5 kg and 500 kg, EA 2e4 N
 * (stretch 0.1 m, longitudinal period ~30 s), 300 km, 28.5 deg. */
static tb_system *dumbbell_1km(void)
{
  tb_system *sys = tb_system_create();
  const tb_orbit o = {T_R300, 0, 28.5 * M_PI / 180};
  assert_sim(sys, tb_system_set_id(sys, "unit-dumbbell"), TB_SIM_OK);
  assert_sim(sys, tb_system_set_orbit(sys, &o), TB_SIM_OK);
  cr_assert_eq(tb_system_add_body(sys, "orbiter", 1e5), 0);
  cr_assert_eq(tb_system_add_body(sys, "sub", 500.0), 1);
  cr_assert_eq(tb_system_add_segment(sys, "tether", 0, 1000.0, 2e4, 0.0), 0);
  return sys;
}

static char *slurp(const char *path, size_t *len)
{
  FILE *f = fopen(path, "rb");
  cr_assert_not_null(f, "cannot open %s", path);
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *buf = malloc((size_t)n + 1);
  cr_assert_eq(fread(buf, 1, (size_t)n, f), (size_t)n);
  buf[n] = 0;
  fclose(f);
  *len = (size_t)n;
  return buf;
}

/* Number of entries in dir other than . and .. */
static int dir_entries(const char *dir, char *first, size_t n)
{
  DIR *d = opendir(dir);
  cr_assert_not_null(d, "opendir(%s)", dir);
  int count = 0;
  struct dirent *e;
  while ((e = readdir(d)))
    if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) {
      if (count == 0 && first) snprintf(first, n, "%s", e->d_name);
      count++;
    }
  closedir(d);
  return count;
}

typedef struct {
  int calls;
  double last_t, t_end;
  int stop_after;
  int ordered;
} progress_log;

static int progress(double t, double t_end, void *user)
{
  progress_log *p = user;
  p->calls++;
  if (t <= p->last_t) p->ordered = 0;
  p->last_t = t;
  p->t_end = t_end;
  return p->stop_after && p->calls >= p->stop_after;
}

Test(run, writes_uniform_csv)
{
  scratch_dir s;
  scratch_make(&s);
  char path[600];
  scratch_path(&s, "out.csv", path, sizeof path);
  tb_system *sys = dumbbell_1km();
  const tb_run_options o = {TB_INTEGRATOR_BDF, 1e-10, 600.0, 10.0};
  progress_log p = {0, -1, 0, 0, 1};
  tb_run_stats st;
  assert_sim(sys, tb_system_run(sys, &o, path, progress, &p, &st), TB_SIM_OK);
  /* one progress call per output row after the first, in order, ending at t_end */
  cr_assert_eq(p.calls, 60);
  cr_assert(p.ordered);
  cr_assert_eq(p.last_t, 600.0);
  cr_assert_eq(p.t_end, 600.0);
  cr_assert_gt(st.steps, 0);
  cr_assert_geq(st.rhs_evals, st.steps);
  cr_assert_gt(st.jac_evals, 0, "BDF uses the analytic Jacobian");
  cr_assert_geq(st.cpu_seconds, 0.0);

  size_t len;
  char *text = slurp(path, &len);
  const char *first = "# tetherbench-csv: 1\n";
  cr_assert(!strncmp(text, first, strlen(first)), "first line: '%.40s'", text);
  /* 61 data rows (t = 0, 10, ..., 600) after the metadata and header lines */
  int lines = 0, meta = 0;
  for (const char *c = text; *c; c++)
    if (*c == '\n') lines++;
  for (const char *c = text; c && *c == '#'; c = strchr(c, '\n') ? strchr(c, '\n') + 1 : NULL) meta++;
  cr_assert_eq(lines, meta + 1 + 61, "%d lines, %d metadata lines", lines, meta);
  free(text);

  char err[512];
  tb_table *t = tb_table_read(path, err, sizeof err);
  cr_assert_not_null(t, "%s", err);
  cr_assert_eq(tb_table_rows(t), 61);
  /* t, cm r/v (6), 6 per body, tension+length per segment, line angles */
  cr_assert_eq(tb_table_columns(t), 1 + 6 + 12 + 2 + 2);
  const char *names[] = {"t", "cm.rx", "cm.vz", "orbiter.x", "orbiter.vz", "sub.z", "tether.tension", "tether.length",
                         "line.theta", "line.phi"};
  for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
    cr_assert_not_null(tb_table_column(t, names[i]), "column %s", names[i]);
  const double *tt = tb_table_column(t, "t");
  for (int k = 0; k <= 60; k++) cr_assert_eq(tt[k], 10.0 * k, "t[%d] = %.17g", k, tt[k]);
  cr_assert_str_eq(tb_table_meta(t, "case"), "unit-dumbbell");
  /* the orbit rate is written with 17 digits: it reads back exactly */
  cr_assert_eq(strtod(tb_table_meta(t, "orbit_rate"), NULL), tb_system_orbit_rate(sys));
  cr_assert_eq(strtod(tb_table_meta(t, "body.sub.mass"), NULL), 500.0);
  cr_assert_eq(strtod(tb_table_meta(t, "mu"), NULL), T_MU);
  /* first row: the equilibrium itself; tension EA (l - l0)/l0 with the
   * length recomputed from the offsets (ulp of 1 km = 1.1e-13 m over the
   * 0.1 m stretch: 1e-12) */
  const double l = tb_system_equilibrium_length(sys, 0);
  assert_rel(tb_table_column(t, "tether.length")[0], l, 4 * DBL_EPSILON);
  assert_rel(tb_table_column(t, "tether.tension")[0], 2e4 * (l - 1000.0) / 1000.0, 1e-11);
  /* on the vertical: theta, phi zero to rounding of 1 km-sized offsets */
  cr_assert(fabs(tb_table_column(t, "line.theta")[0]) <= 1e-15, "theta(0) = %g", tb_table_column(t, "line.theta")[0]);
  tb_table_free(t);
  tb_system_free(sys);
  unlink(path);
  rmdir(s.dir);
}

Test(run, deterministic_bytes)
{
  scratch_dir s;
  scratch_make(&s);
  char a[600], b[600];
  scratch_path(&s, "a.csv", a, sizeof a);
  scratch_path(&s, "b.csv", b, sizeof b);
  const tb_run_options o = {TB_INTEGRATOR_BDF, 1e-10, 600.0, 10.0};
  tb_system *s1 = dumbbell_1km();
  assert_sim(s1, tb_system_run(s1, &o, a, NULL, NULL, NULL), TB_SIM_OK);
  /* the same system run again, and a freshly built one */
  assert_sim(s1, tb_system_run(s1, &o, b, NULL, NULL, NULL), TB_SIM_OK);
  size_t la, lb;
  char *ta = slurp(a, &la), *tb = slurp(b, &lb);
  cr_assert_eq(la, lb);
  cr_assert(!memcmp(ta, tb, la), "second run of the same system differs");
  free(tb);
  tb_system *s2 = dumbbell_1km();
  assert_sim(s2, tb_system_run(s2, &o, b, NULL, NULL, NULL), TB_SIM_OK);
  tb = slurp(b, &lb);
  cr_assert_eq(la, lb);
  cr_assert(!memcmp(ta, tb, la), "a second system differs");
  free(ta), free(tb);
  tb_system_free(s1);
  tb_system_free(s2);
  cr_assert_eq(dir_entries(s.dir, NULL, 0), 2, "only a.csv and b.csv");
  unlink(a), unlink(b), rmdir(s.dir);
}

Test(run, missing_directory_fails_with_eio)
{
  scratch_dir s;
  scratch_make(&s);
  char path[700];
  snprintf(path, sizeof path, "%s/no-such-dir/out.csv", s.dir);
  tb_system *sys = dumbbell_1km();
  const tb_run_options o = {TB_INTEGRATOR_BDF, 1e-10, 600.0, 10.0};
  assert_sim(sys, tb_system_run(sys, &o, path, NULL, NULL, NULL), TB_SIM_EIO);
  char expected[800];
  snprintf(expected, sizeof expected, "%s: cannot create the output file", path);
  cr_assert_str_eq(tb_system_error(sys), expected);
  cr_assert_eq(dir_entries(s.dir, NULL, 0), 0, "nothing may be left behind");
  tb_system_free(sys);
  rmdir(s.dir);
}

Test(run, unrenamable_target_fails_with_eio_and_no_temporary)
{
  /* The output path is an existing directory: the temporary file is
   * written, the rename fails, and the temporary must be removed. */
  scratch_dir s;
  scratch_make(&s);
  char path[600];
  scratch_path(&s, "target", path, sizeof path);
  cr_assert_eq(mkdir(path, 0700), 0);
  tb_system *sys = dumbbell_1km();
  const tb_run_options o = {TB_INTEGRATOR_ERK, 1e-8, 100.0, 10.0};
  assert_sim(sys, tb_system_run(sys, &o, path, NULL, NULL, NULL), TB_SIM_EIO);
  char expected[700], first[256] = "";
  snprintf(expected, sizeof expected, "%s: cannot write the output file", path);
  cr_assert_str_eq(tb_system_error(sys), expected);
  cr_assert_eq(dir_entries(s.dir, first, sizeof first), 1, "only the directory may remain (found %s...)", first);
  cr_assert_str_eq(first, "target");
  tb_system_free(sys);
  rmdir(path);
  rmdir(s.dir);
}

Test(run, stopped_run_leaves_nothing)
{
  scratch_dir s;
  scratch_make(&s);
  char path[600];
  scratch_path(&s, "out.csv", path, sizeof path);
  tb_system *sys = dumbbell_1km();
  const tb_run_options o = {TB_INTEGRATOR_ADAMS, 1e-9, 600.0, 10.0};
  progress_log p = {0, -1, 0, 3, 1};
  assert_sim(sys, tb_system_run(sys, &o, path, progress, &p, NULL), TB_SIM_EINTEGRATE);
  cr_assert_str_eq(tb_system_error(sys), "stopped at t = 30 s");
  cr_assert_eq(p.calls, 3);
  cr_assert_eq(dir_entries(s.dir, NULL, 0), 0, "no output and no temporary file");
  tb_system_free(sys);
  rmdir(s.dir);
}

Test(run, bad_options)
{
  scratch_dir s;
  scratch_make(&s);
  char path[600];
  scratch_path(&s, "out.csv", path, sizeof path);
  tb_system *sys = dumbbell_1km();
  struct {
    tb_run_options o;
    const char *message;
  } bad[] = {
    {{TB_INTEGRATOR_BDF, 0.0, 600.0, 10.0}, "rtol must be in (0, 1)"},
    {{TB_INTEGRATOR_BDF, 1.0, 600.0, 10.0}, "rtol must be in (0, 1)"},
    {{TB_INTEGRATOR_BDF, NAN, 600.0, 10.0}, "rtol must be in (0, 1)"},
    {{TB_INTEGRATOR_BDF, 1e-8, 0.0, 10.0}, "t_end must be positive"},
    {{TB_INTEGRATOR_BDF, 1e-8, INFINITY, 10.0}, "t_end must be positive"},
    {{TB_INTEGRATOR_BDF, 1e-8, 600.0, 601.0}, "dt_out must be positive and at most t_end"},
    {{TB_INTEGRATOR_BDF, 1e-8, 600.0, 0.0}, "dt_out must be positive and at most t_end"},
    {{TB_INTEGRATOR_BDF, 1e-8, 600.0, -10.0}, "dt_out must be positive and at most t_end"},
    {{(tb_integrator)5, 1e-8, 600.0, 10.0}, "unknown integrator"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    const int st = tb_system_run(sys, &bad[i].o, path, NULL, NULL, NULL);
    cr_assert_eq(st, TB_SIM_EINVAL, "case %zu: status %d", i, st);
    cr_assert_str_eq(tb_system_error(sys), bad[i].message, "case %zu", i);
  }
  cr_assert_eq(dir_entries(s.dir, NULL, 0), 0, "bad options must not create files");
  tb_system_free(sys);
  rmdir(s.dir);
}

/* Every integrator holds the relative equilibrium: started exactly there,
 * the tension stays at its quasi-static value, disturbed only by the
 * integration error. */
static void hold_equilibrium(tb_integrator integ)
{
  scratch_dir s;
  scratch_make(&s);
  char path[600];
  scratch_path(&s, "out.csv", path, sizeof path);
  tb_system *sys = dumbbell_1km();
  const tb_run_options o = {integ, 1e-12, 1000.0, 10.0};
  assert_sim(sys, tb_system_run(sys, &o, path, NULL, NULL, NULL), TB_SIM_OK);
  char err[512];
  tb_table *t = tb_table_read(path, err, sizeof err);
  cr_assert_not_null(t, "%s", err);
  cr_assert_eq(tb_table_rows(t), 101);
  const double l = tb_system_equilibrium_length(sys, 0), T0 = 2e4 * (l - 1000.0) / 1000.0;
  const double *T = tb_table_column(t, "tether.tension"), *theta = tb_table_column(t, "line.theta");
  double worst = 0, wtheta = 0;
  for (size_t k = 0; k < tb_table_rows(t); k++) {
    worst = fmax(worst, fabs(T[k] - T0) / T0);
    wtheta = fmax(wtheta, fabs(theta[k]));
  }
  cr_log_info("%s: max |T - T0|/T0 = %.3e, max |theta| = %.3e", tb_integrator_name(integ), worst, wtheta);
  /* rtol 1e-12, absolute tolerances on the tether's scale (tb_simulator.h),
   * at most rtol L = 1e-9 m: each step errs by ~1e-8 of the 0.1 m stretch;
   * the longitudinal mode (period ~30 s) is undamped but does not grow, so
   * over 1000 s the tension stays within 1e-6 of T0 (measured 1e-12 to
   * 1e-10). An initial velocity off by 1e-8 of n x (the orbit rate and the
   * equilibrium not matching) would ring the mode at 5e-7; a missed frame
   * rotation or tidal term by O(1). */
  assert_le("relative tension variation", worst, 1e-6);
  /* the line stays on the local vertical: the same error budget, 1e-9 m
   * across 1 km, makes 1e-12 rad per step; bound 1e-9 */
  assert_le("|theta|", wtheta, 1e-9);
  tb_table_free(t);
  tb_system_free(sys);
  unlink(path);
  rmdir(s.dir);
}

Test(run, bdf_holds_equilibrium) { hold_equilibrium(TB_INTEGRATOR_BDF); }
Test(run, adams_holds_equilibrium) { hold_equilibrium(TB_INTEGRATOR_ADAMS); }
Test(run, erk_holds_equilibrium) { hold_equilibrium(TB_INTEGRATOR_ERK); }

/* Equatorial orbit, in-plane tilt and rate only: with even zonal terms the
 * motion stays in the equatorial plane. */
static double max_out_of_plane(const tb_gravity *g, double *L_out)
{
  scratch_dir s;
  scratch_make(&s);
  char path[600];
  scratch_path(&s, "out.csv", path, sizeof path);
  tb_system *sys = tb_system_create();
  const tb_orbit o = {T_R300, 0, 0};
  const tb_attitude at = {.theta = 0.2, .theta_rate = 3e-4};
  assert_sim(sys, tb_system_set_gravity(sys, g), TB_SIM_OK);
  assert_sim(sys, tb_system_set_orbit(sys, &o), TB_SIM_OK);
  assert_sim(sys, tb_system_set_attitude(sys, &at), TB_SIM_OK);
  tb_system_add_body(sys, "lower", 2000.0);
  tb_system_add_body(sys, "mid", 300.0);
  tb_system_add_body(sys, "upper", 800.0);
  tb_system_add_segment(sys, "s1", 0, 500.0, 1e5, 50.0);
  tb_system_add_segment(sys, "s2", 1, 500.0, 1e5, 50.0);
  const tb_run_options opt = {TB_INTEGRATOR_BDF, 1e-10, 2000.0, 20.0};
  assert_sim(sys, tb_system_run(sys, &opt, path, NULL, NULL, NULL), TB_SIM_OK);
  char err[512];
  tb_table *t = tb_table_read(path, err, sizeof err);
  cr_assert_not_null(t, "%s", err);
  cr_assert_eq(tb_table_rows(t), 101);
  const char *cols[] = {"lower.z", "mid.z", "upper.z", "lower.vz", "mid.vz", "upper.vz"};
  double worst = 0;
  *L_out = tb_system_equilibrium_length(sys, 0) + tb_system_equilibrium_length(sys, 1);
  for (size_t c = 0; c < 3; c++) {
    const double *z = tb_table_column(t, cols[c]), *vz = tb_table_column(t, cols[c + 3]);
    cr_assert_not_null(z);
    cr_assert_not_null(vz);
    for (size_t k = 0; k < tb_table_rows(t); k++) worst = fmax(worst, fmax(fabs(z[k]), fabs(vz[k]) / 1e-3));
  }
  /* the in-plane motion is really there (theta moved) */
  const double *theta = tb_table_column(t, "line.theta");
  cr_assert_gt(fabs(theta[tb_table_rows(t) - 1] - theta[0]), 1e-3, "the line must librate");
  tb_table_free(t);
  tb_system_free(sys);
  unlink(path);
  rmdir(s.dir);
  return worst;
}

Test(run, equatorial_even_zonal_stays_planar)
{
  const tb_gravity g = {T_MU, T_RE, T_J2, 0, T_J4};
  double L;
  const double z = max_out_of_plane(&g, &L);
  cr_log_info("J2+J4: max |z| (and |vz| / 1e-3 s^-1) = %.3e m", z);
  /* Exactly zero in exact arithmetic; the state's z components start at 0
   * and even zonal terms give exactly zero z-acceleration at z = 0, so
   * round-off cannot create them either: 1e-12 of the tether length. */
  assert_le("max |z| / L", z / L, 1e-12);
}

Test(run, equatorial_j3_breaks_planarity)
{
  /* The same with J3: its field has a z-component at the equator whose
   * difference across the tether drives out-of-plane libration. A planarity
   * check must see that: ~1e-8 m/s^2 differential pull over 2000 s gives
   * millimetres; bound well below that, 1e-9 L = 1 um. */
  const tb_gravity g = {T_MU, T_RE, T_J2, T_J3, T_J4};
  double L;
  const double z = max_out_of_plane(&g, &L);
  cr_log_info("J2+J3+J4: max |z| (and |vz| / 1e-3 s^-1) = %.3e m", z);
  assert_ge("max |z| / L with J3", z / L, 1e-9);
}
