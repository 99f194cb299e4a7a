/*
 * test_run.c - tb_system_run: the uniform CSV it writes and its metadata,
 * the output size, determinism, the atomic output and the paths it refuses,
 * standard output, option checks, progress reports and stopping, the
 * integrators' failures as messages, the three integrators holding the
 * relative equilibrium, and the planar invariance of an equatorial orbit in
 * even zonal gravity.
 */
#include "sim_test.h"

#include <fcntl.h>
#include <float.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>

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

/* Three bodies, two heavily damped segments, J2+J3+J4, inclined, tilted with
 * rates: a run with every ingredient, and one that is stiff for the
 * explicit integrators. */
static tb_system *three_bodies(void)
{
  tb_system *sys = tb_system_create();
  const tb_gravity g = {T_MU, T_RE, T_J2, T_J3, T_J4, {0, 0, 0}};
  const tb_orbit o = {T_R300, 0.0, 0.9};
  const tb_attitude at = {.theta = 0.3, .phi = -0.2, .theta_rate = 2e-4, .phi_rate = -1.5e-4};
  assert_sim(sys, tb_system_set_gravity(sys, &g), TB_SIM_OK);
  assert_sim(sys, tb_system_set_orbit(sys, &o), TB_SIM_OK);
  assert_sim(sys, tb_system_set_attitude(sys, &at), TB_SIM_OK);
  cr_assert_eq(tb_system_add_body(sys, "lower", 80.0), 0);
  cr_assert_eq(tb_system_add_body(sys, "middle", 60.0), 1);
  cr_assert_eq(tb_system_add_body(sys, "upper", 100.0), 2);
  cr_assert_eq(tb_system_add_segment(sys, "seg1", 0, 400.0, 1e5, 2e5), 0);
  cr_assert_eq(tb_system_add_segment(sys, "seg2", 1, 600.0, 2e5, 5e5), 1);
  return sys;
}

static void write_file(const char *path, const char *text)
{
  FILE *f = fopen(path, "w");
  cr_assert_not_null(f, "cannot create %s", path);
  cr_assert_eq(fputs(text, f) >= 0, true);
  cr_assert_eq(fclose(f), 0);
}

/* dir/name into out, which must hold it. */
static void join_path(char *out, size_t n, const char *dir, const char *name)
{
  const int len = snprintf(out, n, "%s/%s", dir, name);
  cr_assert(len > 0 && (size_t)len < n, "path too long");
}

static bool same_file(const char *a, const char *b)
{
  size_t la, lb;
  char *ta = slurp(a, &la), *tb = slurp(b, &lb);
  const bool same = la == lb && !memcmp(ta, tb, la);
  free(ta);
  free(tb);
  return same;
}

/* ---- progress ---- */

typedef struct {
  int calls;
  int inner;            /* calls at a time that is not an output time */
  double last_t, t_end, last_cpu, dt_out;
  long last_steps;
  int stop_after;       /* stop at this call (0: never) */
  bool ordered;         /* t strictly increasing, steps and CPU time not decreasing; steps strictly
                           increasing up to a report from inside an interval (0.2 s of CPU apart) */
} progress_log;

static int progress(const tb_progress *p, void *user)
{
  progress_log *log = user;
  log->calls++;
  const double k = p->t / log->dt_out;
  const bool inner = k != floor(k);
  if (!(p->t > log->last_t) || !(p->steps >= log->last_steps) || !(p->cpu_seconds >= log->last_cpu) ||
      (inner && !(p->steps > log->last_steps)))
    log->ordered = false;
  if (inner) log->inner++;
  log->last_t = p->t;
  log->last_steps = p->steps;
  log->last_cpu = p->cpu_seconds;
  log->t_end = p->t_end;
  return log->stop_after && log->calls >= log->stop_after;
}

static progress_log new_log(double dt_out, int stop_after)
{
  return (progress_log){.last_t = -1, .last_steps = -1, .dt_out = dt_out, .stop_after = stop_after, .ordered = true};
}

/* ---- the CSV ---- */

Test(run, writes_uniform_csv)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "out.csv", path, sizeof path);
  tb_system *sys = dumbbell_1km();
  const tb_run_options o = {TB_INTEGRATOR_BDF, 1e-10, 600.0, 10.0, 0};
  progress_log p = new_log(10.0, 0);
  tb_run_stats st;
  assert_sim(sys, tb_system_run(sys, &o, path, progress, &p, &st), TB_SIM_OK);
  cr_assert_str_eq(tb_system_error(sys), "", "no message after success");
  /* one progress call per output row after the first, in order, ending at
   * t_end (the run takes 10 steps: none within an interval) */
  cr_assert_eq(p.calls, 60);
  cr_assert_eq(p.inner, 0);
  cr_assert(p.ordered);
  cr_assert_eq(p.last_t, 600.0);
  cr_assert_eq(p.t_end, 600.0);
  cr_assert_gt(st.steps, 0);
  cr_assert_eq(p.last_steps, st.steps, "the last report has every step");
  cr_assert_geq(st.rhs_evals, st.steps);
  cr_assert_gt(st.jac_evals, 0, "BDF uses the analytic Jacobian");
  cr_assert_geq(st.cpu_seconds, 0.0);

  size_t len;
  char *text = slurp(path, &len);
  const char *first = "# tetherbench-csv: 1\n# case: unit-dumbbell\n# generator: tetherbench " TB_VERSION_STRING "\n";
  cr_assert(!strncmp(text, first, strlen(first)), "first lines: '%.80s'", text);
  /* 61 data rows (t = 0, 10, ..., 600) after the metadata and header lines */
  int lines = 0, meta = 0;
  for (const char *c = text; *c; c++)
    if (*c == '\n') lines++;
  for (const char *c = text; c && *c == '#'; c = strchr(c, '\n') ? strchr(c, '\n') + 1 : NULL) meta++;
  /* tetherbench-csv, case, generator, mu, Re, J2, J3, J4, orbit_rate, 2 masses */
  cr_assert_eq(meta, 11, "%d metadata lines", meta);
  cr_assert_eq(lines, meta + 1 + 61, "%d lines, %d metadata lines", lines, meta);
  free(text);

  tb_table *t = load_table(path);
  cr_assert_eq(tb_table_rows(t), 61);
  /* t, cm r/v (6), 6 per body, tension+length per segment, line angles and bows */
  cr_assert_eq(tb_table_columns(t), 1 + 6 + 12 + 2 + 4);
  const char *names[] = {"t",          "cm.rx",         "cm.vz",        "orbiter.x",   "orbiter.vz",  "sub.z",
                         "tether.tension", "tether.length", "line.theta", "line.phi", "line.bow_in", "line.bow_out"};
  for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) column(t, names[i]);
  const double *tt = column(t, "t");
  for (int k = 0; k <= 60; k++) cr_assert_eq(tt[k], 10.0 * k, "t[%d] = %.17g", k, tt[k]);
  cr_assert_str_eq(tb_table_meta(t, "case"), "unit-dumbbell");
  cr_assert_str_eq(tb_table_meta(t, "generator"), "tetherbench " TB_VERSION_STRING);
  /* numbers are written with 17 digits: they read back exactly */
  cr_assert_eq(strtod(tb_table_meta(t, "orbit_rate"), NULL), tb_system_orbit_rate(sys));
  cr_assert_eq(strtod(tb_table_meta(t, "body.sub.mass"), NULL), 500.0);
  cr_assert_eq(strtod(tb_table_meta(t, "body.orbiter.mass"), NULL), 1e5);
  cr_assert_eq(strtod(tb_table_meta(t, "mu"), NULL), T_MU);
  cr_assert_eq(strtod(tb_table_meta(t, "Re"), NULL), T_RE);
  cr_assert_eq(strtod(tb_table_meta(t, "J2"), NULL), 0.0, "the default gravity is a point mass");
  cr_assert_eq(strtod(tb_table_meta(t, "J3"), NULL), 0.0);
  cr_assert_eq(strtod(tb_table_meta(t, "J4"), NULL), 0.0);
  /* first row: the equilibrium itself; tension EA (l - l0)/l0 with the
   * length recomputed from the offsets (ulp of 1 km = 1.1e-13 m over the
   * 0.1 m stretch: 1e-12) */
  const double l = tb_system_equilibrium_length(sys, 0);
  assert_rel(column(t, "tether.length")[0], l, 4 * DBL_EPSILON);
  assert_rel(column(t, "tether.tension")[0], 2e4 * (l - 1000.0) / 1000.0, 1e-11);
  /* on the vertical: theta, phi zero to rounding of 1 km-sized offsets */
  cr_assert(fabs(column(t, "line.theta")[0]) <= 1e-15, "theta(0) = %g", column(t, "line.theta")[0]);
  tb_table_free(t);
  tb_system_free(sys);
  unlink(path);
  rmdir(s.dir);
}

Test(run, zonal_metadata)
{
  /* J2, J3, J4 as set, 17 digits; the case id as set */
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "out.csv", path, sizeof path);
  tb_system *sys = three_bodies();
  assert_sim(sys, tb_system_set_id(sys, "zonal.case_2-b"), TB_SIM_OK);
  const tb_run_options o = {TB_INTEGRATOR_BDF, 1e-8, 20.0, 10.0, 0};
  assert_sim(sys, tb_system_run(sys, &o, path, NULL, NULL, NULL), TB_SIM_OK);
  tb_table *t = load_table(path);
  cr_assert_str_eq(tb_table_meta(t, "case"), "zonal.case_2-b");
  cr_assert_eq(strtod(tb_table_meta(t, "J2"), NULL), T_J2);
  cr_assert_eq(strtod(tb_table_meta(t, "J3"), NULL), T_J3);
  cr_assert_eq(strtod(tb_table_meta(t, "J4"), NULL), T_J4);
  cr_assert_eq(strtod(tb_table_meta(t, "body.middle.mass"), NULL), 60.0);
  cr_assert_eq(strtod(tb_table_meta(t, "orbit_rate"), NULL), tb_system_orbit_rate(sys));
  tb_table_free(t);
  tb_system_free(sys);
  unlink(path);
  rmdir(s.dir);
}

Test(run, output_size)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "out.csv", path, sizeof path);
  tb_system *sys = three_bodies();
  /* rows at k dt_out up to t_end: 0, 7, ..., 98 (t_end / dt_out = 14.28) */
  const tb_run_options o = {TB_INTEGRATOR_BDF, 1e-8, 100.0, 7.0, 0};
  long rows = 0;
  double bytes = 0;
  assert_sim(sys, tb_system_output_size(sys, &o, &rows, &bytes), TB_SIM_OK);
  cr_assert_eq(rows, 15);
  assert_sim(sys, tb_system_run(sys, &o, path, NULL, NULL, NULL), TB_SIM_OK);
  tb_table *t = load_table(path);
  cr_assert_eq((long)tb_table_rows(t), rows);
  cr_assert_eq(column(t, "t")[14], 98.0);
  tb_table_free(t);
  size_t len;
  free(slurp(path, &len));
  /* the estimate is an upper bound (25 bytes a value: the longest %.17g
   * number and its separator), within 25% of the file for this system (no
   * column of zeros: most values take 19 to 23 characters) */
  cr_log_info("output size: %zu bytes, estimate %.0f", len, bytes);
  assert_le("file size", (double)len, bytes);
  assert_ge("file size / estimate", (double)len / bytes, 0.75);
  /* t_end a multiple of dt_out that rounding puts just below: 0.3 / 0.1 =
   * 2.9999999999999996, still 4 rows (0, 0.1, 0.2, 0.3) */
  const tb_run_options tenth = {TB_INTEGRATOR_BDF, 1e-8, 0.3, 0.1, 0};
  assert_sim(sys, tb_system_output_size(sys, &tenth, &rows, NULL), TB_SIM_OK);
  cr_assert_eq(rows, 4);
  assert_sim(sys, tb_system_run(sys, &tenth, path, NULL, NULL, NULL), TB_SIM_OK);
  t = load_table(path);
  cr_assert_eq(tb_table_rows(t), 4);
  tb_table_free(t);
  /* and its option checks are the run's */
  const tb_run_options bad = {TB_INTEGRATOR_BDF, 1e-8, 10.0, 20.0, 0};
  assert_error(sys, tb_system_output_size(sys, &bad, &rows, &bytes), TB_SIM_EINVAL,
               "dt_out must be positive and at most t_end");
  tb_system_free(sys);
  unlink(path);
  rmdir(s.dir);
}

Test(run, deterministic_bytes)
{
  scratch_dir s;
  scratch_make(&s);
  char a[PATH_MAX], b[PATH_MAX];
  scratch_path(&s, "a.csv", a, sizeof a);
  scratch_path(&s, "b.csv", b, sizeof b);
  const tb_run_options o = {TB_INTEGRATOR_BDF, 1e-10, 600.0, 10.0, 0};
  tb_system *s1 = dumbbell_1km();
  assert_sim(s1, tb_system_run(s1, &o, a, NULL, NULL, NULL), TB_SIM_OK);
  /* the same system run again, and a freshly built one */
  assert_sim(s1, tb_system_run(s1, &o, b, NULL, NULL, NULL), TB_SIM_OK);
  cr_assert(same_file(a, b), "second run of the same system differs");
  tb_system *s2 = dumbbell_1km();
  assert_sim(s2, tb_system_run(s2, &o, b, NULL, NULL, NULL), TB_SIM_OK);
  cr_assert(same_file(a, b), "a second system differs");
  tb_system_free(s1);
  tb_system_free(s2);
  cr_assert_eq(dir_entries(s.dir, NULL, 0), 2, "only a.csv and b.csv");
  unlink(a), unlink(b), rmdir(s.dir);
}

/* tb_system_linear_modes leaves the system as it was: a tilted, prepared
 * system's run after its modes is the run of a fresh system, bit for bit. */
Test(run, linear_modes_leave_the_run_unchanged)
{
  scratch_dir s;
  scratch_make(&s);
  char a[PATH_MAX], b[PATH_MAX];
  scratch_path(&s, "fresh.csv", a, sizeof a);
  scratch_path(&s, "after-modes.csv", b, sizeof b);
  const tb_attitude at = {0.2, -0.1, 1e-4, 2e-4, 0.05, 0};
  const tb_run_options o = {TB_INTEGRATOR_BDF, 1e-10, 300.0, 5.0, 0};
  tb_system *fresh = dumbbell_1km(), *used = dumbbell_1km();
  const tb_orbit equatorial = {T_R300, 0, 0};
  assert_sim(fresh, tb_system_set_orbit(fresh, &equatorial), TB_SIM_OK);
  assert_sim(used, tb_system_set_orbit(used, &equatorial), TB_SIM_OK);
  assert_sim(fresh, tb_system_set_attitude(fresh, &at), TB_SIM_OK);
  assert_sim(used, tb_system_set_attitude(used, &at), TB_SIM_OK);
  assert_sim(used, tb_system_prepare(used), TB_SIM_OK);
  const double l = tb_system_equilibrium_length(used, 0), n = tb_system_orbit_rate(used);
  double w[16];
  const int count = tb_system_linear_modes(used, 16, w);
  cr_assert_eq(count, 5, "count %d (%s)", count, tb_system_error(used));
  /* still prepared with its own (tilted) stretch and rate, bit for bit */
  cr_assert_eq(tb_system_equilibrium_length(used, 0), l);
  cr_assert_eq(tb_system_orbit_rate(used), n);
  assert_sim(fresh, tb_system_run(fresh, &o, a, NULL, NULL, NULL), TB_SIM_OK);
  assert_sim(used, tb_system_run(used, &o, b, NULL, NULL, NULL), TB_SIM_OK);
  cr_assert(same_file(a, b), "the run after tb_system_linear_modes differs from a fresh system's");
  tb_system_free(fresh);
  tb_system_free(used);
  unlink(a), unlink(b), rmdir(s.dir);
}

/* ---- the output file ---- */

Test(run, missing_directory_fails_with_eio)
{
  scratch_dir s;
  scratch_make(&s);
  char dir[PATH_MAX], path[PATH_MAX];
  scratch_path(&s, "no-such-dir", dir, sizeof dir);
  scratch_path(&s, "no-such-dir/out.csv", path, sizeof path);
  tb_system *sys = dumbbell_1km();
  const tb_run_options o = {TB_INTEGRATOR_BDF, 1e-10, 600.0, 10.0, 0};
  char expected[3 * PATH_MAX];
  snprintf(expected, sizeof expected, "%s: cannot create the output file in %s: No such file or directory", path, dir);
  assert_error_at(sys, tb_system_run(sys, &o, path, NULL, NULL, NULL), TB_SIM_EIO, expected, -1, -1);
  cr_assert_eq(dir_entries(s.dir, NULL, 0), 0, "nothing may be left behind");
  /* a file where a directory should be */
  char file[PATH_MAX], below[PATH_MAX];
  scratch_path(&s, "plain", file, sizeof file);
  scratch_path(&s, "plain/out.csv", below, sizeof below);
  write_file(file, "x\n");
  snprintf(expected, sizeof expected, "%s: cannot check the output path: Not a directory", below);
  assert_error(sys, tb_system_run(sys, &o, below, NULL, NULL, NULL), TB_SIM_EIO, expected);
  tb_system_free(sys);
  unlink(file);
  rmdir(s.dir);
}

/* An existing path that is not a regular file is refused before running and
 * left as it was: a directory, /dev/null (as root, rename() replaced it by a
 * regular file), a FIFO (opening it would block), a symbolic link (to a
 * regular file, or dangling). */
Test(run, refuses_targets_that_are_not_regular_files)
{
  scratch_dir s;
  scratch_make(&s);
  char dir[PATH_MAX], fifo[PATH_MAX], target[PATH_MAX], link_[PATH_MAX], dangling[PATH_MAX];
  scratch_path(&s, "dir", dir, sizeof dir);
  scratch_path(&s, "fifo", fifo, sizeof fifo);
  scratch_path(&s, "target.csv", target, sizeof target);
  scratch_path(&s, "link.csv", link_, sizeof link_);
  scratch_path(&s, "dangling.csv", dangling, sizeof dangling);
  cr_assert_eq(mkdir(dir, 0700), 0);
  cr_assert_eq(mkfifo(fifo, 0600), 0);
  write_file(target, "old contents\n");
  cr_assert_eq(symlink(target, link_), 0);
  cr_assert_eq(symlink("nowhere.csv", dangling), 0);
  struct {
    const char *path, *kind;
    mode_t type;
  } cases[] = {
    {dir, "a directory", S_IFDIR},
    {"/dev/null", "a character device", S_IFCHR},
    {fifo, "a FIFO", S_IFIFO},
    {link_, "a symbolic link", S_IFLNK},
    {dangling, "a symbolic link", S_IFLNK},
  };
  tb_system *sys = dumbbell_1km();
  const tb_run_options o = {TB_INTEGRATOR_ERK, 1e-8, 100.0, 10.0, 0};
  progress_log p = new_log(10.0, 0);
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    char expected[2 * PATH_MAX];
    snprintf(expected, sizeof expected, "%s: exists and is %s, not a regular file: refusing to replace it",
             cases[i].path, cases[i].kind);
    assert_error(sys, tb_system_run(sys, &o, cases[i].path, progress, &p, NULL), TB_SIM_EIO, expected);
    struct stat st;
    cr_assert_eq(lstat(cases[i].path, &st), 0, "%s is gone", cases[i].path);
    cr_assert_eq(st.st_mode & S_IFMT, cases[i].type, "%s changed its type", cases[i].path);
  }
  cr_assert_eq(p.calls, 0, "refused before running");
  /* left as they were: the link's target, the empty directory, nothing else */
  char buf[64];
  ssize_t n = readlink(link_, buf, sizeof buf - 1);
  cr_assert_eq(n, (ssize_t)strlen(target));
  buf[n] = 0;
  cr_assert_str_eq(buf, target);
  size_t len;
  char *text = slurp(target, &len);
  cr_assert_str_eq(text, "old contents\n");
  free(text);
  cr_assert_eq(dir_entries(dir, NULL, 0), 0);
  cr_assert_eq(dir_entries(s.dir, NULL, 0), 5, "no temporary file beside them");
  tb_system_free(sys);
  unlink(dangling), unlink(link_), unlink(target), unlink(fifo), rmdir(dir), rmdir(s.dir);
}

/* A failed run (stopped, or the integrator giving up) leaves an existing
 * output file byte for byte as it was, and no temporary file; through the
 * unnamed O_TMPFILE file, and through the named fallback. */
static void failed_runs_leave_the_existing_file(bool named)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "out.csv", path, sizeof path);
  const char *old = "# tetherbench-csv: 1\nt,x\n0,1\n";
  write_file(path, old);
  tb_system *sys = dumbbell_1km();
  assert_sim(sys, tb_system_set_named_temporary(sys, named), TB_SIM_OK);
  const tb_run_options o = {TB_INTEGRATOR_ADAMS, 1e-9, 600.0, 10.0, 0};
  progress_log p = new_log(10.0, 3);
  assert_error(sys, tb_system_run(sys, &o, path, progress, &p, NULL), TB_SIM_ESTOPPED,
               "run stopped by the progress callback at t = 30 s");
  size_t len;
  char *text = slurp(path, &len);
  cr_assert_str_eq(text, old, "the stopped run changed the file");
  free(text);
  char first[256] = "";
  cr_assert_eq(dir_entries(s.dir, first, sizeof first), 1, "a temporary file was left (%s...)", first);
  /* the integrator fails: a non-finite start */
  double y[12];
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  y[7] = NAN;
  assert_sim(sys, tb_system_set_initial_state(sys, y), TB_SIM_OK);
  cr_assert_eq(tb_system_run(sys, &o, path, NULL, NULL, NULL), TB_SIM_EINTEGRATE, "%s", tb_system_error(sys));
  text = slurp(path, &len);
  cr_assert_str_eq(text, old, "the failed run changed the file");
  free(text);
  cr_assert_eq(dir_entries(s.dir, first, sizeof first), 1, "a temporary file was left (%s...)", first);
  /* and a successful run replaces it, keeping no temporary file either; its
   * mode is that of a new file (0666 less the umask), or mkstemp's 0600 */
  tb_system_free(sys);
  sys = dumbbell_1km();
  assert_sim(sys, tb_system_set_named_temporary(sys, named), TB_SIM_OK);
  assert_sim(sys, tb_system_run(sys, &o, path, NULL, NULL, NULL), TB_SIM_OK);
  tb_table *t = load_table(path);
  cr_assert_eq(tb_table_rows(t), 61);
  tb_table_free(t);
  cr_assert_eq(dir_entries(s.dir, first, sizeof first), 1, "a temporary file was left (%s...)", first);
  const mode_t mask = umask(0);
  umask(mask);
  struct stat st;
  cr_assert_eq(stat(path, &st), 0);
  cr_assert_eq(st.st_mode & 0777, named ? 0600 : 0666 & ~mask, "mode %o", (unsigned)(st.st_mode & 0777));
  tb_system_free(sys);
  unlink(path);
  rmdir(s.dir);
}

Test(run, failed_runs_leave_the_existing_file) { failed_runs_leave_the_existing_file(false); }
Test(run, failed_runs_leave_the_existing_file_named_temporary) { failed_runs_leave_the_existing_file(true); }

/* Killed in the middle of a run (SIGKILL from its own progress callback, in
 * a child process): the unnamed temporary file vanishes with the process,
 * the existing output stays as it was. */
static int kill_self(const tb_progress *p, void *user)
{
  (void)p, (void)user;
  raise(SIGKILL);
  return 0;
}

Test(run, killed_run_leaves_nothing)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "out.csv", path, sizeof path);
  const char *old = "# tetherbench-csv: 1\nt,x\n0,1\n";
  write_file(path, old);
  fflush(NULL);
  const pid_t child = fork();
  cr_assert_geq(child, 0);
  if (child == 0) {
    tb_system *sys = dumbbell_1km();
    const tb_run_options o = {TB_INTEGRATOR_BDF, 1e-10, 600.0, 10.0, 0};
    tb_system_run(sys, &o, path, kill_self, NULL, NULL);
    _exit(0); /* not reached: the first row's report kills the process */
  }
  int wstatus;
  cr_assert_eq(waitpid(child, &wstatus, 0), child);
  cr_assert(WIFSIGNALED(wstatus) && WTERMSIG(wstatus) == SIGKILL, "the child was not killed (status %d)", wstatus);
  size_t len;
  char *text = slurp(path, &len);
  cr_assert_str_eq(text, old, "the killed run changed the file");
  free(text);
  char first[256] = "";
  cr_assert_eq(dir_entries(s.dir, first, sizeof first), 1, "a temporary file was left (%s...)", first);
  unlink(path);
  rmdir(s.dir);
}

Test(run, stopped_run_leaves_nothing)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "out.csv", path, sizeof path);
  tb_system *sys = dumbbell_1km();
  const tb_run_options o = {TB_INTEGRATOR_ADAMS, 1e-9, 600.0, 10.0, 0};
  progress_log p = new_log(10.0, 3);
  tb_run_stats st;
  assert_error_at(sys, tb_system_run(sys, &o, path, progress, &p, &st), TB_SIM_ESTOPPED,
                  "run stopped by the progress callback at t = 30 s", -1, -1);
  cr_assert_eq(p.calls, 3);
  cr_assert_gt(st.steps, 0, "the statistics of the part that ran");
  cr_assert_eq(dir_entries(s.dir, NULL, 0), 0, "no output and no temporary file");
  tb_system_free(sys);
  rmdir(s.dir);
}

/* No fixed path buffers: a 400-character path (a caller's 300-byte buffer
 * once cut a 361-character one) is written, and named in full in messages. */
Test(run, long_path)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX], dirs[3][PATH_MAX];
  /* three nested directories of 100-character names, then the file name
   * that brings the total to 400 characters */
  char name[101];
  memset(name, 'd', 100);
  name[100] = 0;
  join_path(dirs[0], sizeof dirs[0], s.dir, name);
  join_path(dirs[1], sizeof dirs[1], dirs[0], name);
  join_path(dirs[2], sizeof dirs[2], dirs[1], name);
  for (int i = 0; i < 3; i++) cr_assert_eq(mkdir(dirs[i], 0700), 0, "mkdir %s", dirs[i]);
  const size_t base = strlen(dirs[2]) + 1;
  cr_assert_lt(base + 8, 400, "scratch directory too long for the test");
  char file[PATH_MAX];
  memset(file, 'f', 400 - base - 4);
  strcpy(file + 400 - base - 4, ".csv");
  join_path(path, sizeof path, dirs[2], file);
  cr_assert_eq(strlen(path), 400);
  tb_system *sys = dumbbell_1km();
  const tb_run_options o = {TB_INTEGRATOR_BDF, 1e-10, 100.0, 10.0, 0};
  assert_sim(sys, tb_system_run(sys, &o, path, NULL, NULL, NULL), TB_SIM_OK);
  tb_table *t = load_table(path);
  cr_assert_eq(tb_table_rows(t), 11);
  tb_table_free(t);
  cr_assert_eq(dir_entries(dirs[2], NULL, 0), 1, "only the output");
  /* a refusal names the whole path */
  cr_assert_eq(unlink(path), 0);
  cr_assert_eq(mkdir(path, 0700), 0);
  char expected[2 * PATH_MAX];
  snprintf(expected, sizeof expected, "%s: exists and is a directory, not a regular file: refusing to replace it", path);
  assert_error(sys, tb_system_run(sys, &o, path, NULL, NULL, NULL), TB_SIM_EIO, expected);
  tb_system_free(sys);
  rmdir(path);
  for (int i = 2; i >= 0; i--) rmdir(dirs[i]);
  rmdir(s.dir);
}

/* csv_path "-": the same bytes on standard output. */
Test(run, standard_output)
{
  scratch_dir s;
  scratch_make(&s);
  char file[PATH_MAX], captured[PATH_MAX];
  scratch_path(&s, "file.csv", file, sizeof file);
  scratch_path(&s, "stdout.csv", captured, sizeof captured);
  const tb_run_options o = {TB_INTEGRATOR_BDF, 1e-10, 100.0, 10.0, 0};
  tb_system *sys = dumbbell_1km();
  assert_sim(sys, tb_system_run(sys, &o, file, NULL, NULL, NULL), TB_SIM_OK);
  /* standard output redirected to a file for the run (this test's own
   * process: Criterion runs each test in one) */
  fflush(stdout);
  const int saved = dup(STDOUT_FILENO);
  cr_assert_geq(saved, 0);
  const int fd = open(captured, O_WRONLY | O_CREAT | O_TRUNC, 0600);
  cr_assert_geq(fd, 0);
  cr_assert_eq(dup2(fd, STDOUT_FILENO), STDOUT_FILENO);
  close(fd);
  const int status = tb_system_run(sys, &o, "-", NULL, NULL, NULL);
  fflush(stdout);
  cr_assert_eq(dup2(saved, STDOUT_FILENO), STDOUT_FILENO);
  close(saved);
  cr_assert_eq(status, TB_SIM_OK, "%s", tb_system_error(sys));
  cr_assert(same_file(file, captured), "standard output differs from the file");
  cr_assert_eq(dir_entries(s.dir, NULL, 0), 2, "no file named '-'");
  tb_system_free(sys);
  unlink(file), unlink(captured), rmdir(s.dir);
}

Test(run, bad_options)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "out.csv", path, sizeof path);
  tb_system *sys = dumbbell_1km();
  struct {
    tb_run_options o;
    const char *message;
  } bad[] = {
    {{TB_INTEGRATOR_BDF, 0.0, 600.0, 10.0, 0}, "rtol must be in (0, 1)"},
    {{TB_INTEGRATOR_BDF, 1.0, 600.0, 10.0, 0}, "rtol must be in (0, 1)"},
    {{TB_INTEGRATOR_BDF, NAN, 600.0, 10.0, 0}, "rtol must be in (0, 1)"},
    {{TB_INTEGRATOR_BDF, 1e-8, 0.0, 10.0, 0}, "t_end must be positive"},
    {{TB_INTEGRATOR_BDF, 1e-8, INFINITY, 10.0, 0}, "t_end must be positive"},
    {{TB_INTEGRATOR_BDF, 1e-8, 600.0, 601.0, 0}, "dt_out must be positive and at most t_end"},
    {{TB_INTEGRATOR_BDF, 1e-8, 600.0, 0.0, 0}, "dt_out must be positive and at most t_end"},
    {{TB_INTEGRATOR_BDF, 1e-8, 600.0, -10.0, 0}, "dt_out must be positive and at most t_end"},
    {{(tb_integrator)5, 1e-8, 600.0, 10.0, 0}, "unknown integrator"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    const int st = tb_system_run(sys, &bad[i].o, path, NULL, NULL, NULL);
    cr_assert_eq(st, TB_SIM_EINVAL, "case %zu: status %d", i, st);
    cr_assert_str_eq(tb_system_error(sys), bad[i].message, "case %zu", i);
  }
  assert_error(sys, tb_system_run(sys, &bad[0].o, "", NULL, NULL, NULL), TB_SIM_EINVAL, "rtol must be in (0, 1)");
  const tb_run_options good = {TB_INTEGRATOR_BDF, 1e-8, 600.0, 10.0, 0};
  assert_error(sys, tb_system_run(sys, &good, "", NULL, NULL, NULL), TB_SIM_EINVAL, "csv_path is empty");
  cr_assert_eq(dir_entries(s.dir, NULL, 0), 0, "bad options must not create files");
  tb_system_free(sys);
  rmdir(s.dir);
}

/* ---- progress during long output intervals ---- */

/* One output interval, the whole run, long enough for >0.5 s of CPU:
 * reports come from inside the integration, about every 0.2 s, with the
 * integrator's time and steps increasing. */
Test(run, progress_inside_one_long_interval)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "out.csv", path, sizeof path);
  tb_system *sys = three_bodies();
  /* about 1.2 s of CPU here: twice the premise's 0.5 s on a machine twice as fast */
  const double t_end = 24000.0;
  const tb_run_options o = {TB_INTEGRATOR_ADAMS, 1e-11, t_end, t_end, 0};
  progress_log p = new_log(t_end, 0);
  tb_run_stats st;
  assert_sim(sys, tb_system_run(sys, &o, path, progress, &p, &st), TB_SIM_OK);
  cr_log_info("long interval: %.2f s of CPU, %d reports (%d inside), %ld steps", st.cpu_seconds, p.calls, p.inner,
              st.steps);
  /* the premise: a long run */
  assert_ge("CPU seconds", st.cpu_seconds, 0.5);
  /* at least one report per 0.2 s of CPU but the last partial one, after
   * the first 64 evaluations; and the final row's */
  cr_assert_geq(p.inner, 2, "%d reports inside the interval in %.2f s", p.inner, st.cpu_seconds);
  cr_assert_geq(p.inner, (int)(st.cpu_seconds / 0.2) - 1, "%d reports inside the interval in %.2f s", p.inner,
                st.cpu_seconds);
  cr_assert_eq(p.calls, p.inner + 1);
  cr_assert(p.ordered, "t and steps must increase");
  cr_assert_eq(p.last_t, t_end);
  cr_assert_eq(p.t_end, t_end);
  cr_assert_eq(p.last_steps, st.steps);
  tb_table *t = load_table(path);
  cr_assert_eq(tb_table_rows(t), 2);
  tb_table_free(t);
  tb_system_free(sys);
  unlink(path);
  rmdir(s.dir);
}

/* Stopping from a report inside an interval: ADAMS (whose fixed-point
 * solver takes a failed evaluation for a convergence failure and retries)
 * and ERK both stop at once, leaving no file. */
static void stop_inside(tb_integrator integ, double rtol)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "out.csv", path, sizeof path);
  tb_system *sys = three_bodies();
  /* Reports from inside an interval come 0.2 s of CPU apart: one interval
   * so long (a thousand times what 0.4 s simulates on any machine) that the
   * second report, which stops the run, always comes before its end. */
  const double t_end = 8.0e6;
  const tb_run_options o = {integ, rtol, t_end, t_end, 0};
  progress_log p = new_log(t_end, 2);
  const int status = tb_system_run(sys, &o, path, progress, &p, NULL);
  cr_assert_eq(status, TB_SIM_ESTOPPED, "status %d (%s)", status, tb_system_error(sys));
  cr_assert_eq(p.calls, 2, "%d calls: the run went on after the callback asked to stop", p.calls);
  cr_assert_eq(p.inner, 2, "both reports from inside the interval");
  cr_assert(p.ordered);
  char expected[128];
  snprintf(expected, sizeof expected, "run stopped by the progress callback at t = %.6g s", p.last_t);
  cr_assert_str_eq(tb_system_error(sys), expected);
  cr_assert_lt(p.last_t, t_end);
  cr_assert_eq(dir_entries(s.dir, NULL, 0), 0, "no output and no temporary file");
  tb_system_free(sys);
  rmdir(s.dir);
}

Test(run, progress_stops_adams_inside_an_interval) { stop_inside(TB_INTEGRATOR_ADAMS, 1e-11); }
/* (rtol 1e-9: at 1e-11 ERK fails on this stiff system, see error_test_failures) */
Test(run, progress_stops_erk_inside_an_interval) { stop_inside(TB_INTEGRATOR_ERK, 1e-9); }

Test(run, no_progress_callback)
{
  /* The same long interval without a callback (a NULL one is never called:
   * the run would crash), and the reports change nothing: the file is the
   * one written with them, byte for byte. */
  scratch_dir s;
  scratch_make(&s);
  char a[PATH_MAX], b[PATH_MAX];
  scratch_path(&s, "quiet.csv", a, sizeof a);
  scratch_path(&s, "reported.csv", b, sizeof b);
  tb_system *sys = three_bodies();
  const tb_run_options o = {TB_INTEGRATOR_ADAMS, 1e-11, 8000.0, 8000.0, 0};
  assert_sim(sys, tb_system_run(sys, &o, a, NULL, (void *)sys, NULL), TB_SIM_OK);
  tb_table *t = load_table(a);
  cr_assert_eq(tb_table_rows(t), 2);
  tb_table_free(t);
  progress_log p = new_log(8000.0, 0);
  assert_sim(sys, tb_system_run(sys, &o, b, progress, &p, NULL), TB_SIM_OK);
  cr_assert_geq(p.inner, 1, "the second run must report from inside the interval");
  cr_assert(same_file(a, b), "progress reports changed the output");
  tb_system_free(sys);
  unlink(a), unlink(b), rmdir(s.dir);
}

/* ---- integrator failures ---- */

/* A run with standard error redirected to a file: its status, and whether
 * anything was written there (SUNDIALS' own handler would print). */
static int run_quietly(tb_system *sys, const tb_run_options *o, const char *path, const char *err_path, bool *quiet)
{
  fflush(stderr);
  const int saved = dup(STDERR_FILENO);
  cr_assert_geq(saved, 0);
  const int fd = open(err_path, O_WRONLY | O_CREAT | O_TRUNC, 0600);
  cr_assert_geq(fd, 0);
  cr_assert_eq(dup2(fd, STDERR_FILENO), STDERR_FILENO);
  close(fd);
  const int status = tb_system_run(sys, o, path, NULL, NULL, NULL);
  fflush(stderr);
  cr_assert_eq(dup2(saved, STDERR_FILENO), STDERR_FILENO);
  close(saved);
  size_t len;
  char *text = slurp(err_path, &len);
  if (len) cr_log_error("standard error: %s", text);
  free(text);
  unlink(err_path);
  *quiet = len == 0;
  return status;
}

/* rtol 1e-17 with the 190 m/s velocity departure of an e = 0.1 orbit: below
 * what double precision resolves, for every integrator. */
Test(run, too_much_accuracy)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "out.csv", path, sizeof path);
  const char *expected[3] = {
    "bdf failed at t = 0 s: more accuracy was requested than double precision can give (CV_TOO_MUCH_ACC): rtol 1e-17 "
    "is below the round-off of the state; use a larger rtol (1e-14 or above)",
    "adams failed at t = 0 s: more accuracy was requested than double precision can give (CV_TOO_MUCH_ACC): rtol "
    "1e-17 is below the round-off of the state; use a larger rtol (1e-14 or above)",
    "erk failed at t = 0 s: more accuracy was requested than double precision can give (ARK_TOO_MUCH_ACC): rtol 1e-17 "
    "is below the round-off of the state; use a larger rtol (1e-14 or above)"};
  for (int integ = 0; integ < 3; integ++) {
    tb_system *sys = tb_system_create();
    const tb_orbit o = {T_RE + 500e3, 0.1, 0.3};
    assert_sim(sys, tb_system_set_orbit(sys, &o), TB_SIM_OK);
    tb_system_add_body(sys, "a", 100.0);
    tb_system_add_body(sys, "b", 100.0);
    tb_system_add_segment(sys, "s", 0, 1000.0, 1e5, 0.0);
    const tb_run_options ro = {(tb_integrator)integ, 1e-17, 100.0, 10.0, 0};
    char err_path[PATH_MAX];
    scratch_path(&s, "stderr.txt", err_path, sizeof err_path);
    bool quiet;
    assert_error_at(sys, run_quietly(sys, &ro, path, err_path, &quiet), TB_SIM_EINTEGRATE, expected[integ], -1, -1);
    cr_assert(quiet, "SUNDIALS wrote to standard error");
    cr_assert_eq(dir_entries(s.dir, NULL, 0), 0, "no output");
    tb_system_free(sys);
  }
  rmdir(s.dir);
}

/* A non-finite start (through the test-only tb_system_set_initial_state):
 * the RHS refuses it as a recoverable error and the message says so; a huge
 * velocity overflows the state after the first trial steps. SUNDIALS itself
 * prints nothing (its error handler is the simulator's). */
Test(run, non_finite_state)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "out.csv", path, sizeof path);
  const char *nan_start[3] = {
    "bdf failed at t = 0 s: the initial state or its derivative is not finite (NaN or infinity) "
    "(CV_FIRST_RHSFUNC_ERR): check the initial conditions",
    "adams failed at t = 0 s: the initial state or its derivative is not finite (NaN or infinity) "
    "(CV_FIRST_RHSFUNC_ERR): check the initial conditions",
    "erk failed at t = 0 s: the initial state or its derivative is not finite (NaN or infinity) "
    "(ARK_RHSFUNC_FAIL): check the initial conditions"};
  const char *diverging = "the state became non-finite (NaN or infinity) near t = ";
  for (int integ = 0; integ < 3; integ++) {
    tb_system *sys = three_bodies();
    const tb_run_options o = {(tb_integrator)integ, 1e-8, 100.0, 10.0, 0};
    double y[18];
    assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
    y[4] = NAN;
    assert_sim(sys, tb_system_set_initial_state(sys, y), TB_SIM_OK);
    char err_path[PATH_MAX];
    scratch_path(&s, "stderr.txt", err_path, sizeof err_path);
    bool quiet;
    assert_error_at(sys, run_quietly(sys, &o, path, err_path, &quiet), TB_SIM_EINTEGRATE, nan_start[integ], -1, -1);
    cr_assert(quiet, "SUNDIALS wrote to standard error");
    y[4] = 1e200;
    assert_sim(sys, tb_system_set_initial_state(sys, y), TB_SIM_OK);
    cr_assert_eq(run_quietly(sys, &o, path, err_path, &quiet), TB_SIM_EINTEGRATE, "%s", tb_system_error(sys));
    cr_assert(quiet, "SUNDIALS wrote to standard error");
    const char *msg = tb_system_error(sys);
    cr_log_info("%s", msg);
    cr_assert(!strncmp(msg, tb_integrator_name((tb_integrator)integ), strlen(tb_integrator_name((tb_integrator)integ))),
              "%s", msg);
    cr_assert_not_null(strstr(msg, diverging), "%s", msg);
    cr_assert_not_null(strstr(msg, "smaller steps did not help ("), "%s", msg);
    cr_assert_not_null(strstr(msg, "): the motion diverged; check the initial conditions, masses and stiffness, or try "
                                   "a tighter rtol"),
                       "%s", msg);
    cr_assert_eq(dir_entries(s.dir, NULL, 0), 0, "no output");
    tb_system_free(sys);
  }
  rmdir(s.dir);
}

/* The error test failing at the minimum step: an absurd stiffness (EA 1e250 N
 * on 1 kg) defeats BDF's step-size control. (erk, whose Verner table is
 * sound since the first-same-as-last workaround, shrinks its steps to the
 * stability limit instead of failing: no such failure is known for it.) */
Test(run, error_test_failures)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "out.csv", path, sizeof path);
  tb_system *sys = tb_system_create();
  tb_system_add_body(sys, "a", 1.0);
  tb_system_add_body(sys, "b", 1.0);
  tb_system_add_segment(sys, "s", 0, 1.0, 1e250, 0.0);
  const tb_attitude at = {.stretch = 1e-3};
  assert_sim(sys, tb_system_set_attitude(sys, &at), TB_SIM_OK);
  const tb_run_options b = {TB_INTEGRATOR_BDF, 1e-8, 1.0, 1.0, 0};
  assert_error(sys, tb_system_run(sys, &b, path, NULL, NULL, NULL), TB_SIM_EINTEGRATE,
               "bdf failed at t = 0 s: the error test failed repeatedly with the step at its minimum (CV_ERR_FAILURE): "
               "the solution changes faster than rtol 1e-08 allows; try a looser rtol or another integrator");
  cr_assert_eq(dir_entries(s.dir, NULL, 0), 0, "no output");
  tb_system_free(sys);
  rmdir(s.dir);
}

/* ---- the integrators ---- */

/* Every integrator holds the relative equilibrium: started exactly there,
 * the tension stays at its quasi-static value, disturbed only by the
 * integration error. */
static void hold_equilibrium(tb_integrator integ)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "out.csv", path, sizeof path);
  tb_system *sys = dumbbell_1km();
  const tb_run_options o = {integ, 1e-12, 1000.0, 10.0, 0};
  assert_sim(sys, tb_system_run(sys, &o, path, NULL, NULL, NULL), TB_SIM_OK);
  tb_table *t = load_table(path);
  cr_assert_eq(tb_table_rows(t), 101);
  const double l = tb_system_equilibrium_length(sys, 0), T0 = 2e4 * (l - 1000.0) / 1000.0;
  const double *T = column(t, "tether.tension"), *theta = column(t, "line.theta");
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
Test(run, dirk_holds_equilibrium) { hold_equilibrium(TB_INTEGRATOR_DIRK); }

/* Equatorial orbit, in-plane tilt and rate only: with even zonal terms the
 * motion stays in the equatorial plane. */
static double max_out_of_plane(const tb_gravity *g, double *L_out)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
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
  const tb_run_options opt = {TB_INTEGRATOR_BDF, 1e-10, 2000.0, 20.0, 0};
  assert_sim(sys, tb_system_run(sys, &opt, path, NULL, NULL, NULL), TB_SIM_OK);
  tb_table *t = load_table(path);
  cr_assert_eq(tb_table_rows(t), 101);
  const char *cols[] = {"lower.z", "mid.z", "upper.z", "lower.vz", "mid.vz", "upper.vz"};
  double worst = 0;
  *L_out = tb_system_equilibrium_length(sys, 0) + tb_system_equilibrium_length(sys, 1);
  for (size_t c = 0; c < 3; c++) {
    const double *z = column(t, cols[c]), *vz = column(t, cols[c + 3]);
    for (size_t k = 0; k < tb_table_rows(t); k++) worst = fmax(worst, fmax(fabs(z[k]), fabs(vz[k]) / 1e-3));
  }
  /* the in-plane motion is really there (theta moved) */
  const double *theta = column(t, "line.theta");
  cr_assert_gt(fabs(theta[tb_table_rows(t) - 1] - theta[0]), 1e-3, "the line must librate");
  tb_table_free(t);
  tb_system_free(sys);
  unlink(path);
  rmdir(s.dir);
  return worst;
}

Test(run, equatorial_even_zonal_stays_planar)
{
  const tb_gravity g = {T_MU, T_RE, T_J2, 0, T_J4, {0, 0, 0}};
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
  const tb_gravity g = {T_MU, T_RE, T_J2, T_J3, T_J4, {0, 0, 0}};
  double L;
  const double z = max_out_of_plane(&g, &L);
  cr_log_info("J2+J3+J4: max |z| (and |vz| / 1e-3 s^-1) = %.3e m", z);
  assert_ge("max |z| / L with J3", z / L, 1e-9);
}

/* ---- erk's accuracy on a ringing chain ---- */

/* The TSS-like chain of bench/bench_beads.c with 8 node beads, one orbit: 1e5 kg and
 * 500 kg at the ends of a 20 km, 146 kg tether, EA 6e4 N, tilted 5 deg in
 * the plane and ringing longitudinally (0.5 m), so every mode is excited. */
enum { RING_BEADS = 8 };

/* The TSS-like chain of bench/work_precision.py: `beads` segments of a 20 km,
 * 146 kg tether between 1e5 kg and 500 kg, tilted 5 deg, its longitudinal
 * modes rung. */
static tb_system *tss_chain(int beads, double EA, double damping)
{
  const double L = 20e3, mt = 146.0;
  tb_system *sys = tb_system_create();
  const tb_orbit o = {T_R300, 0, 28.5 * M_PI / 180};
  const tb_attitude at = {.theta = 5 * M_PI / 180};
  const double ring[] = {0.0, 0.5};
  assert_sim(sys, tb_system_set_orbit(sys, &o), TB_SIM_OK);
  assert_sim(sys, tb_system_set_attitude(sys, &at), TB_SIM_OK);
  assert_sim(sys, tb_system_set_ring(sys, TB_RING_LONGITUDINAL, 2, ring), TB_SIM_OK);
  for (int i = 0; i <= beads; i++) {
    char name[16];
    snprintf(name, sizeof name, "b%d", i);
    const double m = (i == 0 ? 1e5 : i == beads ? 500.0 : 0.0) + mt / beads * (i == 0 || i == beads ? 0.5 : 1.0);
    cr_assert_eq(tb_system_add_body(sys, name, m), i);
  }
  for (int k = 0; k < beads; k++) {
    char name[16];
    snprintf(name, sizeof name, "s%d", k);
    cr_assert_eq(tb_system_add_segment(sys, name, k, L / beads, EA, damping), k);
  }
  return sys;
}

static tb_system *ringing_chain_damped(double damping) { return tss_chain(RING_BEADS, 6e4, damping); }

static tb_system *ringing_chain(void) { return ringing_chain_damped(0.0); }

/* The largest distance of body `name` between two loaded records, over all
 * rows, / L. */
static double body_difference(const tb_table *ta, const tb_table *tb, const char *name, double L)
{
  cr_assert_eq(tb_table_rows(ta), tb_table_rows(tb));
  const double *p[3], *q[3];
  for (int j = 0; j < 3; j++) {
    char col[64];
    snprintf(col, sizeof col, "%s.%c", name, "xyz"[j]);
    p[j] = tb_table_column(ta, col), q[j] = tb_table_column(tb, col);
    cr_assert(p[j] && q[j], "column %s", col);
  }
  double worst = 0;
  for (size_t r = 0; r < tb_table_rows(ta); r++) {
    const double u[3] = {p[0][r], p[1][r], p[2][r]}, v[3] = {q[0][r], q[1][r], q[2][r]};
    worst = fmax(worst, diff3(u, v) / L);
  }
  return worst;
}

/* The largest distance between the ringing chain's bodies in two records. */
static double largest_body_difference(const char *a, const char *b, double L)
{
  tb_table *ta = load_table(a), *tb = load_table(b);
  double worst = 0;
  for (int i = 0; i <= RING_BEADS; i++) {
    char name[16];
    snprintf(name, sizeof name, "b%d", i);
    worst = fmax(worst, body_difference(ta, tb, name, L));
  }
  tb_table_free(ta);
  tb_table_free(tb);
  return worst;
}

/* Every integrator's global error stays within 10 rtol of a tight BDF
 * reference on the ringing chain (positions over the tether length; the
 * absolute tolerances are rtol on that scale). Where the installed SUNDIALS
 * misdetects the Verner pair as first-same-as-last (< 6.7), erk with the
 * table as shipped must miss it: the workaround is what makes erk sound. */
Test(run, every_integrator_meets_its_tolerance_on_a_ringing_chain)
{
  scratch_dir s;
  scratch_make(&s);
  char ref[PATH_MAX], run_path[PATH_MAX];
  scratch_path(&s, "ref.csv", ref, sizeof ref);
  scratch_path(&s, "run.csv", run_path, sizeof run_path);
  tb_system *sys = ringing_chain();
  const double t_end = 5400.0, dt = 20.0;
  const tb_run_options tight = {TB_INTEGRATOR_BDF, 1e-12, t_end, dt, 0};
  assert_sim(sys, tb_system_run(sys, &tight, ref, NULL, NULL, NULL), TB_SIM_OK);
  const struct {
    tb_integrator integrator;
    int max_order, dirk_stages;
  } methods[] = {{TB_INTEGRATOR_BDF, 0, 0}, {TB_INTEGRATOR_ERK, 0, 0}, {TB_INTEGRATOR_DIRK, 0, 7}, {TB_INTEGRATOR_DIRK, 0, 8}};
  const double rtols[] = {1e-6, 1e-8};
  for (size_t m = 0; m < sizeof methods / sizeof *methods; m++)
    for (int q = 0; q < 2; q++) {
      const tb_run_options o = {methods[m].integrator, rtols[q], t_end, dt, methods[m].max_order};
      tb_run_stats st;
      assert_sim(sys, tb_system_set_dirk_stages(sys, methods[m].dirk_stages), TB_SIM_OK);
      assert_sim(sys, tb_system_run(sys, &o, run_path, NULL, NULL, &st), TB_SIM_OK);
      assert_sim(sys, tb_system_set_dirk_stages(sys, 0), TB_SIM_OK);
      const double e = largest_body_difference(ref, run_path, 20e3);
      cr_log_info("%s %s (max order %d) rtol %.0e: error %.3e of L, %ld steps, last order %d",
                  tb_integrator_name(o.integrator), st.method, o.max_order, rtols[q], e, st.steps, st.last_order);
      assert_le("error / L", e, 10 * rtols[q]);
      if (o.integrator == TB_INTEGRATOR_ERK && tb_system_erk_workaround_compiled()) {
        assert_sim(sys, tb_system_set_erk_table_as_shipped(sys, 1), TB_SIM_OK);
        assert_sim(sys, tb_system_run(sys, &o, run_path, NULL, NULL, NULL), TB_SIM_OK);
        const double bad = largest_body_difference(ref, run_path, 20e3);
        cr_log_info("erk rtol %.0e, table as shipped: error %.3e of L", rtols[q], bad);
        assert_ge("shipped table's error / L", bad, 10 * rtols[q]);
        assert_sim(sys, tb_system_set_erk_table_as_shipped(sys, 0), TB_SIM_OK);
      }
    }
  tb_system_free(sys);
  unlink(ref);
  unlink(run_path);
  rmdir(s.dir);
}

/* Where the time went is measured only when asked (tb_system_set_time_split:
 * a clock read around every evaluation and solve); the output's share and
 * the method's name always. Each figure is a sum of clock differences over
 * the run, so asked for it is positive and within the run's own time. */
Test(run, time_split_only_when_asked)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "out.csv", path, sizeof path);
  tb_system *sys = tss_chain(RING_BEADS, 6e4, 0.0);
  const tb_integrator methods[] = {TB_INTEGRATOR_BDF, TB_INTEGRATOR_ADAMS, TB_INTEGRATOR_ERK, TB_INTEGRATOR_DIRK};
  const char *names[] = {"BDF", "Adams-Moulton", "Verner 6(5)", "ARK5(4)8L[2]SA"};
  for (int m = 0; m < 4; m++)
    for (int on = 0; on < 2; on++) {
      const tb_run_options o = {methods[m], 1e-6, 600.0, 10.0, 0};
      tb_run_stats st;
      assert_sim(sys, tb_system_set_time_split(sys, on), TB_SIM_OK);
      assert_sim(sys, tb_system_run(sys, &o, path, NULL, NULL, &st), TB_SIM_OK);
      cr_log_info("%s, split %s: cpu %.4f s, rhs %.4f, jacobian %.4f, factor %.4f, solve %.4f, output %.4f", st.method,
                  on ? "on" : "off", st.cpu_seconds, st.rhs_seconds, st.jacobian_seconds, st.factor_seconds,
                  st.solve_seconds, st.output_seconds);
      cr_assert_str_eq(st.method, names[m]);
      cr_assert(st.output_seconds > 0, "output seconds: %g", st.output_seconds);
      assert_le("output seconds", st.output_seconds, st.cpu_seconds);
      if (!on) {
        cr_assert(st.rhs_seconds == 0 && st.jacobian_seconds == 0 && st.factor_seconds == 0 && st.solve_seconds == 0,
                  "%s: the split measured without being asked", names[m]);
        continue;
      }
      cr_assert(st.rhs_seconds > 0, "rhs seconds: %g", st.rhs_seconds);
      /* wall clock against CPU: a margin for a thread descheduled inside an evaluation */
      assert_le("split seconds", st.rhs_seconds + st.jacobian_seconds + st.factor_seconds + st.solve_seconds,
                1.5 * st.cpu_seconds + 0.01);
      if (methods[m] == TB_INTEGRATOR_BDF || methods[m] == TB_INTEGRATOR_DIRK) cr_assert(st.solve_seconds > 0, "solve seconds: %g", st.solve_seconds);
    }
  tb_system_free(sys);
  unlink(path);
  rmdir(s.dir);
}

/* dirk's table: ARK5(4)8L[2]SA unless 7 stages are asked for
 * (docs/simulator.md, "The two dirk tables"); the run names it. */
Test(run, dirk_stages_choose_the_table)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "run.csv", path, sizeof path);
  tb_system *sys = tss_chain(RING_BEADS, 6e4, 0.0);
  const struct {
    int stages;
    const char *method;
  } cases[] = {{-1, "ARK5(4)8L[2]SA"}, {7, "ESDIRK5(4)7L[2]SA"}, {8, "ARK5(4)8L[2]SA"}, {0, "ARK5(4)8L[2]SA"}};
  for (size_t k = 0; k < sizeof cases / sizeof *cases; k++) {
    if (cases[k].stages >= 0) assert_sim(sys, tb_system_set_dirk_stages(sys, cases[k].stages), TB_SIM_OK);
    const tb_run_options o = {TB_INTEGRATOR_DIRK, 1e-6, 100.0, 100.0, 0};
    tb_run_stats st;
    assert_sim(sys, tb_system_run(sys, &o, path, NULL, NULL, &st), TB_SIM_OK);
    cr_assert_str_eq(st.method, cases[k].method, "stages %d", cases[k].stages);
  }
  assert_error(sys, tb_system_set_dirk_stages(sys, 6), TB_SIM_EINVAL, "dirk stages: 6 is not 7 or 8");
  tb_system_free(sys);
  unlink(path);
  rmdir(s.dir);
}

/* The largest entry of (I - gamma J) x - b over the largest of b, J dense. */
static double newton_residual(int n, const double *J, double gamma, const double *x, const double *b)
{
  double worst = 0, scale = 0;
  for (int i = 0; i < n; i++) {
    double r = x[i] - b[i];
    for (int k = 0; k < n; k++) r -= gamma * J[(size_t)i * n + k] * x[k];
    worst = fmax(worst, fabs(r));
    scale = fmax(scale, fabs(b[i]));
  }
  return worst / scale;
}

/* One Newton system (I - gamma J) x = b solved through the velocity system
 * (run.c) solves the full one to rounding, on the damped ringing chain (K
 * and D both non-zero) at gamma = 5 s, where gamma^2 K outweighs I by about
 * 30 (h omega_max ~ 10 to 15 of dirk's steps on a chain). Bound 1e-12: the
 * velocity matrix's condition (~30) times 2^-52 with room for the sums of a
 * row. Negative control: the sign of the gamma^2 K term wrong. */
Test(run, velocity_system_solves_the_newton_system)
{
  tb_system *sys = ringing_chain_damped(2e4);
  const int n = tb_system_state_size(sys);
  cr_assert_gt(n, 0);
  double *y = malloc((size_t)n * sizeof *y), *b = malloc((size_t)n * sizeof *b), *x = malloc((size_t)n * sizeof *x);
  double *J = malloc((size_t)n * (size_t)n * sizeof *J);
  cr_assert(y && b && x && J);
  assert_sim(sys, tb_system_initial_state(sys, y), TB_SIM_OK);
  for (int i = 0; i < n; i++) {
    y[i] += (i % 6 < 3 ? 1.0 : 1e-3) * cos(0.7 * i); /* off the start: every segment's K differs */
    b[i] = (i % 6 < 3 ? 1.0 : 1e-2) * sin(1.3 * i + 0.4);
  }
  const double t = 1234.5, gamma = 5.0;
  assert_sim(sys, tb_system_jacobian_dense(sys, t, y, J), TB_SIM_OK);
  assert_sim(sys, tb_system_velocity_solve(sys, t, y, gamma, b, x), TB_SIM_OK);
  const double r = newton_residual(n, J, gamma, x, b);
  assert_sim(sys, tb_system_set_newton_matrix(sys, -1), TB_SIM_OK);
  assert_sim(sys, tb_system_velocity_solve(sys, t, y, gamma, b, x), TB_SIM_OK);
  const double bad = newton_residual(n, J, gamma, x, b);
  cr_log_info("residual / |b|: %.3e; with the wrong sign %.3e", r, bad);
  assert_le("residual / |b|", r, 1e-12);
  assert_ge("wrong sign's residual / |b|", bad, 1e-12);
  free(y), free(b), free(x), free(J);
  tb_system_free(sys);
}

/* bdf and dirk solve their Newton systems through the velocity system of
 * half the size (the state is second order: run.c); the same runs with the
 * full I - gamma J give the same records, on the ringing chain undamped and
 * with Kelvin-Voigt damping (its velocity coupling D enters the reduced
 * matrix). The paths differ by rounding in the linear solves
 * (velocity_system_solves_the_newton_system), which the step control turns
 * into a slightly different sequence of steps: bounds 2 rtol on the records'
 * difference (each run's global error is of order rtol; measured 1e-4 to
 * 1.7 rtol) and 25 % on the step counts (measured 0 to 7.5 %: bdf's order
 * selection on the damped chain). Negative control: the sign of the
 * gamma^2 K term wrong must fail the run or break a bound (dirk takes 5 to
 * 7.5 times the steps, bdf on the damped chain 2.6 times); not on the undamped
 * chain with bdf, whose steps (h omega_max ~ 0.6) keep gamma^2 K small
 * beside I, so the wrong matrix still converges (12 % fewer steps, 1.3 rtol):
 * the sign is checked there by velocity_system_solves_the_newton_system. */
Test(run, velocity_system_gives_the_full_newton_systems_records)
{
  scratch_dir s;
  scratch_make(&s);
  char full[PATH_MAX], half[PATH_MAX];
  scratch_path(&s, "full.csv", full, sizeof full);
  scratch_path(&s, "half.csv", half, sizeof half);
  const double rtol = 1e-8, bound = 2 * rtol, steps_bound = 0.25, t_end = 2400.0, dt = 20.0;
  const double dampings[] = {0.0, 2e4};
  const tb_integrator integrators[] = {TB_INTEGRATOR_DIRK, TB_INTEGRATOR_BDF};
  for (int d = 0; d < 2; d++) {
    tb_system *sys = ringing_chain_damped(dampings[d]);
    for (int m = 0; m < 2; m++) {
      const tb_run_options o = {integrators[m], rtol, t_end, dt, 0};
      tb_run_stats sf, sh;
      assert_sim(sys, tb_system_set_newton_matrix(sys, 1), TB_SIM_OK);
      assert_sim(sys, tb_system_run(sys, &o, full, NULL, NULL, &sf), TB_SIM_OK);
      assert_sim(sys, tb_system_set_newton_matrix(sys, 0), TB_SIM_OK);
      assert_sim(sys, tb_system_run(sys, &o, half, NULL, NULL, &sh), TB_SIM_OK);
      const double e = largest_body_difference(full, half, 20e3);
      cr_log_info("%s, damping %g N s: full %ld steps %ld rhs, velocity system %ld steps %ld rhs, difference %.3e of L",
                  tb_integrator_name(o.integrator), dampings[d], sf.steps, sf.rhs_evals, sh.steps, sh.rhs_evals, e);
      assert_le("difference / L", e, bound);
      const double steps = fabs((double)sh.steps - (double)sf.steps) / (double)sf.steps;
      assert_le("relative step-count difference", steps, steps_bound);
      assert_sim(sys, tb_system_set_newton_matrix(sys, -1), TB_SIM_OK);
      tb_run_stats sw;
      const int status = tb_system_run(sys, &o, half, NULL, NULL, &sw);
      assert_sim(sys, tb_system_set_newton_matrix(sys, 0), TB_SIM_OK);
      const double bad = status == TB_SIM_OK ? largest_body_difference(full, half, 20e3) : INFINITY;
      const double bad_steps = fabs((double)sw.steps - (double)sf.steps) / (double)sf.steps;
      cr_log_info("%s, damping %g N s, wrong sign: status %d, %ld steps %ld rhs, difference %.3e of L",
                  tb_integrator_name(o.integrator), dampings[d], status, sw.steps, sw.rhs_evals, bad);
      if (o.integrator == TB_INTEGRATOR_BDF && dampings[d] == 0) continue;
      cr_assert(bad > bound || bad_steps > steps_bound, "the wrong sign passes: difference %.3e of L, steps %+.1f %%", bad,
                100 * bad_steps);
    }
    tb_system_free(sys);
  }
  unlink(full);
  unlink(half);
  rmdir(s.dir);
}

/* max_order reaches CVODE: BDF limited to order 2 ends the run at order <= 2
 * (it is A-stable, so it takes far fewer steps on the chain's undamped
 * modes, at a global error of about 24 rtol here: docs/simulator.md). */
Test(run, max_order_limits_the_bdf_order)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "run.csv", path, sizeof path);
  tb_system *sys = ringing_chain();
  tb_run_stats full, two;
  const tb_run_options o5 = {TB_INTEGRATOR_BDF, 1e-6, 1200.0, 20.0, 0}, o2 = {TB_INTEGRATOR_BDF, 1e-6, 1200.0, 20.0, 2};
  assert_sim(sys, tb_system_run(sys, &o5, path, NULL, NULL, &full), TB_SIM_OK);
  assert_sim(sys, tb_system_run(sys, &o2, path, NULL, NULL, &two), TB_SIM_OK);
  cr_log_info("bdf: %ld steps, last order %d; max order 2: %ld steps, last order %d", full.steps, full.last_order,
              two.steps, two.last_order);
  cr_assert_geq(full.last_order, 3, "unlimited BDF runs at order %d on this smooth problem", full.last_order);
  cr_assert_leq(two.last_order, 2);
  cr_assert_lt(two.steps, full.steps, "order 2 is A-stable: fewer steps on the undamped chain");
  tb_system_free(sys);
  unlink(path);
  rmdir(s.dir);
}

/* What max_order each integrator takes, and what auto resolves to. */
Test(run, max_order_and_auto)
{
  tb_system *sys = dumbbell_1km();
  const struct {
    tb_run_options o;
    const char *message;
  } bad[] = {
    {{TB_INTEGRATOR_BDF, 1e-8, 100.0, 10.0, 6}, "max_order: 6: bdf takes 1 to 5 (0: 5)"},
    {{TB_INTEGRATOR_ADAMS, 1e-8, 100.0, 10.0, 13}, "max_order: 13: adams takes 1 to 12 (0: 12)"},
    {{TB_INTEGRATOR_BDF, 1e-8, 100.0, 10.0, -1}, "max_order: -1: bdf takes 1 to 5 (0: 5)"},
    {{TB_INTEGRATOR_ERK, 1e-8, 100.0, 10.0, 2}, "max_order: erk has a fixed order (only bdf and adams take one)"},
    {{TB_INTEGRATOR_DIRK, 1e-8, 100.0, 10.0, 2}, "max_order: dirk has a fixed order (only bdf and adams take one)"},
    {{TB_INTEGRATOR_AUTO, 1e-8, 100.0, 10.0, 2},
     "max_order: auto chooses the method and its order (give bdf or adams with a max order)"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof *bad; i++)
    assert_error(sys, tb_system_run(sys, &bad[i].o, "/nonexistent/x.csv", NULL, NULL, NULL), TB_SIM_EINVAL,
                 bad[i].message);
  /* two bodies, massless segment, quiet start: bdf; an undamped bead chain
   * with rows far apart on its fastest mode (about 2.5 rad/s here): dirk,
   * even from a start that rings it (1 m end to end, 5e-5 of L); below rtol
   * 1e-10 or with rows that resolve the fast modes that loud start gives
   * adams, and the same chain from its quasi-static stretch bdf */
  cr_assert_eq(tb_system_choose_integrator(sys, 1e-8, 5400.0, 100.0), TB_INTEGRATOR_BDF);
  tb_system *chain = ringing_chain();
  cr_assert_eq(tb_system_choose_integrator(chain, 1e-8, 5400.0, 100.0), TB_INTEGRATOR_DIRK);
  cr_assert_eq(tb_system_choose_integrator(chain, 1e-11, 5400.0, 100.0), TB_INTEGRATOR_ADAMS);
  cr_assert_eq(tb_system_choose_integrator(chain, 1e-8, 5400.0, 1.0), TB_INTEGRATOR_ADAMS);
  tb_system *quiet = ringing_chain();
  assert_sim(quiet, tb_system_set_ring(quiet, TB_RING_LONGITUDINAL, 0, NULL), TB_SIM_OK);
  cr_assert_eq(tb_system_choose_integrator(quiet, 1e-8, 5400.0, 100.0), TB_INTEGRATOR_DIRK);
  cr_assert_eq(tb_system_choose_integrator(quiet, 1e-11, 5400.0, 100.0), TB_INTEGRATOR_BDF);
  cr_assert_eq(tb_system_choose_integrator(quiet, 1e-8, 5400.0, 1.0), TB_INTEGRATOR_BDF);
  tb_system_free(quiet);
  /* and a run with auto says which one ran */
  char path[] = "/tmp/tb_auto_XXXXXX";
  const int fd = mkstemp(path);
  cr_assert_geq(fd, 0);
  close(fd);
  const tb_run_options a = {TB_INTEGRATOR_AUTO, 1e-6, 200.0, 100.0, 0};
  tb_run_stats st;
  assert_sim(chain, tb_system_run(chain, &a, path, NULL, NULL, &st), TB_SIM_OK);
  cr_assert_eq(st.integrator, TB_INTEGRATOR_DIRK);
  unlink(path);
  cr_assert_eq(tb_integrator_parse("auto"), TB_INTEGRATOR_AUTO);
  cr_assert_eq(tb_integrator_parse("dirk"), TB_INTEGRATOR_DIRK);
  cr_assert_str_eq(tb_integrator_name(TB_INTEGRATOR_DIRK), "dirk");
  tb_system_free(chain);
  tb_system_free(sys);
}

/* auto on a start that rings the longitudinal mode (docs/simulator.md,
 * "Choosing the integrator"): the 1 km dumbbell (static stretch 0.1 m,
 * bobbing at 0.2 rad/s, rows every 10 s), rtol 1e-8. Loud is a ring above
 * 100 times the offsets' absolute tolerance, max(rtol A, 64 DBL_EPSILON
 * l): A the largest offset component at t = 0 (at least 1e-6 l), l the
 * stretched length. Each loud start has a quiet one of the same system
 * beside it as its negative control, the threshold's at 0.9 and 1.1 of it. */
static tb_system *auto_dumbbell(const tb_attitude *at, int impulse_body, const double dv[3], double damping)
{
  tb_system *sys = tb_system_create();
  const tb_orbit o = {T_R300, 0, 28.5 * M_PI / 180};
  assert_sim(sys, tb_system_set_orbit(sys, &o), TB_SIM_OK);
  assert_sim(sys, tb_system_set_attitude(sys, at), TB_SIM_OK);
  cr_assert_eq(tb_system_add_body(sys, "orbiter", 1e5), 0);
  cr_assert_eq(tb_system_add_body(sys, "sub", 500.0), 1);
  cr_assert_eq(tb_system_add_segment(sys, "tether", 0, 1000.0, 2e4, damping), 0);
  if (dv) assert_sim(sys, tb_system_set_impulse(sys, impulse_body, dv), TB_SIM_OK);
  return sys;
}

/* over one orbit, or t_end seconds */
static tb_integrator auto_pick_over(const tb_attitude *at, int impulse_body, const double dv[3], double damping,
                                    double t_end)
{
  tb_system *sys = auto_dumbbell(at, impulse_body, dv, damping);
  const tb_integrator i = tb_system_choose_integrator(sys, 1e-8, t_end, 10.0);
  tb_system_free(sys);
  return i;
}

static tb_integrator auto_pick(const tb_attitude *at, int impulse_body, const double dv[3], double damping)
{
  tb_system *sys = auto_dumbbell(at, impulse_body, dv, damping);
  const tb_integrator i = tb_system_choose_integrator(sys, 1e-8, 5430.0, 10.0);
  tb_system_free(sys);
  return i;
}

/* The quiet start's stretched length and the subsatellite's distance from
 * the CM. */
static void dumbbell_lengths(const tb_attitude *at, double *l, double *x_sub)
{
  tb_system *sys = auto_dumbbell(at, 0, NULL, 0);
  double p0[3], p1[3], v[3];
  assert_sim(sys, tb_system_initial_body_state(sys, 0, p0, v), TB_SIM_OK);
  assert_sim(sys, tb_system_initial_body_state(sys, 1, p1, v), TB_SIM_OK);
  *l = diff3(p0, p1);
  *x_sub = sqrt(p1[0] * p1[0] + p1[1] * p1[1] + p1[2] * p1[2]);
  tb_system_free(sys);
}

Test(run, auto_picks_adams_where_the_start_rings)
{
  const double d = 10 * M_PI / 180, rtol = 1e-8;
  const tb_attitude tilted = {.theta = d};
  /* quiet: tilted 10 deg, and tilted and turning at twice the orbit rate (a
   * rigid turn has no closing speed; the quasi-static stretch is the
   * tilted, turning line's) */
  cr_assert_eq(auto_pick(&tilted, 0, NULL, 0), TB_INTEGRATOR_BDF);
  cr_assert_eq(auto_pick(&(tb_attitude){.theta = d, .phi = d, .theta_rate = 2.3e-3, .phi_rate = 1e-3}, 0, NULL, 0),
               TB_INTEGRATOR_BDF);
  /* released at zero tension (0.1 m short of the static stretch): adams */
  cr_assert_eq(auto_pick(&(tb_attitude){.theta = d, .unstretched = 1}, 0, NULL, 0), TB_INTEGRATOR_ADAMS);
  /* the same release with damped segments: light damping (10 N s, decay
   * 1e-5 /s) leaves the ring loud for far longer than the orbit, adams;
   * damping whose rate, damping / l0 (1/m_a + 1/m_b), is above twice the
   * fastest mode's estimate sqrt(2 EA/l0 (1/m_a + 1/m_b)) would bind the
   * fixed-point iteration, bdf (1.1 times the bound; its negative control at
   * 0.9, over 20 s, well within the time its ring stays loud) */
  const double inv = 1 / 1e5 + 1 / 500.0, heavy = 2 * sqrt(2 * 2e4 / 1000.0 * inv) * 1000.0 / inv;
  const tb_attitude released = {.theta = d, .unstretched = 1};
  cr_assert_eq(auto_pick(&released, 0, NULL, 10.0), TB_INTEGRATOR_ADAMS);
  cr_assert_eq(auto_pick_over(&released, 0, NULL, 0.9 * heavy, 20.0), TB_INTEGRATOR_ADAMS);
  cr_assert_eq(auto_pick_over(&released, 0, NULL, 1.1 * heavy, 20.0), TB_INTEGRATOR_BDF);
  /* and over a whole orbit the heavily damped ring is drained within 1 %
   * of it: bdf */
  cr_assert_eq(auto_pick(&released, 0, NULL, 0.9 * heavy), TB_INTEGRATOR_BDF);
  /* tilted, A is the subsatellite's across-line offset x_sub sin(10 deg)
   * (172.8 m; its stretch adds 2e-7 of it): a stretch on either side of
   * 100 rtol A, lengthening and shortening */
  double l, x_sub;
  dumbbell_lengths(&tilted, &l, &x_sub);
  const double tilted_threshold = 100 * rtol * x_sub * sin(d);
  cr_assert(tilted_threshold > 100 * 64 * DBL_EPSILON * l, "rtol A is above the 64-ulp floor");
  cr_assert_eq(auto_pick(&(tb_attitude){.theta = d, .stretch = 1.1 * tilted_threshold}, 0, NULL, 0),
               TB_INTEGRATOR_ADAMS);
  cr_assert_eq(auto_pick(&(tb_attitude){.theta = d, .stretch = 0.9 * tilted_threshold}, 0, NULL, 0), TB_INTEGRATOR_BDF);
  cr_assert_eq(auto_pick(&(tb_attitude){.theta = d, .stretch = -1.1 * tilted_threshold}, 0, NULL, 0),
               TB_INTEGRATOR_ADAMS);
  /* on the vertical, an impulse leaves the offsets at 0: A = 1e-6 l, and
   * the 64-ulp floor binds (1.4e-14 l against 1e-14 l); the ring is the
   * closing speed over the mode's 0.2005 rad/s, sqrt(EA/l0 (1/m1 + 1/m2)),
   * on either body */
  dumbbell_lengths(&(tb_attitude){0}, &l, &x_sub);
  const double threshold = 100 * fmax(rtol * 1e-6 * l, 64 * DBL_EPSILON * l);
  cr_assert_float_eq(threshold, 100 * 64 * DBL_EPSILON * l, 1e-30);
  const double w = sqrt(2e4 / 1000.0 * (1 / 1e5 + 1 / 500.0));
  cr_assert_eq(auto_pick(&(tb_attitude){0}, 1, (double[3]){1.1 * threshold * w, 0, 0}, 0), TB_INTEGRATOR_ADAMS);
  cr_assert_eq(auto_pick(&(tb_attitude){0}, 1, (double[3]){0.9 * threshold * w, 0, 0}, 0), TB_INTEGRATOR_BDF);
  cr_assert_eq(auto_pick(&(tb_attitude){0}, 0, (double[3]){-1.1 * threshold * w, 0, 0}, 0), TB_INTEGRATOR_ADAMS);
  /* across the line it starts a swing; the ring it adds through the swing
   * rate's change of the quasi-static stretch the estimate leaves out: bdf */
  cr_assert_eq(auto_pick(&(tb_attitude){0}, 1, (double[3]){0, 10 * threshold * w, 10 * threshold * w}, 0),
               TB_INTEGRATOR_BDF);
}

/* ---- slack phases ---- */

/* 1000 kg and 100 kg on 1 km, EA 1e4 N (static stretch 3.65 cm, bobbing
 * period 19 s), 5 deg in plane, started 3.65 cm slack (stretch -7.3 cm from
 * the static length): every bobbing cycle has a slack phase, ~180 slack/taut
 * transitions in 2000 s. */
static tb_system *slack_dumbbell(void)
{
  tb_system *sys = tb_system_create();
  const tb_orbit o = {T_R300, 0, 28.5 * M_PI / 180};
  const tb_attitude at = {.theta = 5 * M_PI / 180, .stretch = -0.073};
  assert_sim(sys, tb_system_set_orbit(sys, &o), TB_SIM_OK);
  assert_sim(sys, tb_system_set_attitude(sys, &at), TB_SIM_OK);
  cr_assert_eq(tb_system_add_body(sys, "a", 1000.0), 0);
  cr_assert_eq(tb_system_add_body(sys, "b", 100.0), 1);
  cr_assert_eq(tb_system_add_segment(sys, "tether", 0, 1000.0, 1e4, 0.0), 0);
  return sys;
}

/* The largest distance of the lighter body between two records, / L. */
static double body_b_difference(const char *pa, const char *pb, double L)
{
  tb_table *ta = load_table(pa), *tb = load_table(pb);
  const double worst = body_difference(ta, tb, "b", L);
  tb_table_free(ta);
  tb_table_free(tb);
  return worst;
}

/* Through repeated slack phases the BDF run converges in rtol with no
 * stall: the error falls at order >= 0.5 per factor 100 of rtol (measured
 * 0.55 and 0.72: each kink costs BDF its order locally), and the same
 * transitions are reported from rtol 1e-9 on. Reporting them (CVODE's root
 * finding) leaves the record unchanged to the bit. */
Test(run, slack_phases_converge_in_rtol)
{
  scratch_dir s;
  scratch_make(&s);
  char ref[PATH_MAX], run_path[PATH_MAX], off_path[PATH_MAX];
  scratch_path(&s, "ref.csv", ref, sizeof ref);
  scratch_path(&s, "run.csv", run_path, sizeof run_path);
  scratch_path(&s, "off.csv", off_path, sizeof off_path);
  tb_system *sys = slack_dumbbell();
  const double t_end = 2000.0, dt = 1.0;
  const tb_run_options tight = {TB_INTEGRATOR_BDF, 1e-13, t_end, dt, 0};
  tb_run_stats st;
  assert_sim(sys, tb_system_run(sys, &tight, ref, NULL, NULL, &st), TB_SIM_OK);
  const long transitions = st.slack_transitions;
  cr_log_info("reference rtol 1e-13: %ld steps, %ld transitions", st.steps, transitions);
  /* 2000 s of a 19 s cycle with a slack phase in each: two transitions a cycle */
  assert_ge("transitions", (double)transitions, 150);
  const double rtols[] = {1e-7, 1e-9, 1e-11};
  double err[3];
  for (int q = 0; q < 3; q++) {
    const tb_run_options o = {TB_INTEGRATOR_BDF, rtols[q], t_end, dt, 0};
    assert_sim(sys, tb_system_run(sys, &o, run_path, NULL, NULL, &st), TB_SIM_OK);
    err[q] = body_b_difference(ref, run_path, 1000.0);
    cr_log_info("rtol %.0e: error %.3e of L, %ld steps, %ld transitions", rtols[q], err[q], st.steps,
                st.slack_transitions);
    if (q > 0) cr_assert_eq(st.slack_transitions, transitions, "rtol %g: %ld transitions", rtols[q], st.slack_transitions);
    assert_sim(sys, tb_system_set_slack_roots_off(sys, 1), TB_SIM_OK);
    assert_sim(sys, tb_system_run(sys, &o, off_path, NULL, NULL, &st), TB_SIM_OK);
    assert_sim(sys, tb_system_set_slack_roots_off(sys, 0), TB_SIM_OK);
    cr_assert_eq(st.slack_transitions, 0);
    cr_assert(same_file(run_path, off_path), "rtol %g: reporting the transitions changed the record", rtols[q]);
  }
  for (int q = 0; q + 1 < 3; q++) assert_ge("error ratio per 100x rtol", err[q] / err[q + 1], 10.0);
  tb_system_free(sys);
  unlink(ref);
  unlink(run_path);
  unlink(off_path);
  rmdir(s.dir);
}

/* An unstretched start keeps every segment at its unstretched length: the
 * record's first tension is 0 to rounding, and the gravity gradient then pulls
 * the tether taut (its length rises above l0). The quasi-static start of the
 * same system is stretched (the control: the flag must matter). */
Test(run, unstretched_start_has_zero_tension)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "u.csv", path, sizeof path);
  tb_system *sys = dumbbell_1km();
  const tb_attitude stretched = {.phi = 30 * M_PI / 180}, unstretched = {.phi = 30 * M_PI / 180, .unstretched = 1};
  assert_sim(sys, tb_system_set_attitude(sys, &stretched), TB_SIM_OK);
  assert_sim(sys, tb_system_prepare(sys), TB_SIM_OK);
  /* 3 n^2 L m_red (4 cos^2 phi - 1)/3 / EA l0: ~0.02 m at 30 deg */
  assert_ge("quasi-static stretch, m", tb_system_equilibrium_length(sys, 0) - 1000.0, 0.01);
  assert_sim(sys, tb_system_set_attitude(sys, &unstretched), TB_SIM_OK);
  assert_sim(sys, tb_system_prepare(sys), TB_SIM_OK);
  cr_assert_eq(tb_system_equilibrium_length(sys, 0), 1000.0);
  const tb_run_options o = {TB_INTEGRATOR_BDF, 1e-10, 60.0, 1.0, 0};
  assert_sim(sys, tb_system_run(sys, &o, path, NULL, NULL, NULL), TB_SIM_OK);
  tb_table *t = load_table(path);
  const double *T = tb_table_column(t, "tether.tension"), *l = tb_table_column(t, "tether.length");
  cr_assert(T && l);
  /* the record forms the length from the bodies' offsets: one ulp of 1 km
   * (1.1e-13 m) is 2.3e-12 N of tension here */
  assert_le("initial tension, N", T[0], 1e-11);
  assert_le("initial length - l0, m", fabs(l[0] - 1000.0), 1e-12);
  double lmax = 0;
  for (size_t r = 0; r < tb_table_rows(t); r++) lmax = fmax(lmax, l[r]);
  /* the bobbing from zero tension reaches about twice the static stretch */
  assert_ge("largest stretch, m", lmax - 1000.0, 0.02);
  tb_table_free(t);
  tb_system_free(sys);
  unlink(path);
  rmdir(s.dir);
}

/* ---- the out-of-plane tolerance ---- */

/* The line.phi frequency of an out-of-plane run of sys (t = 0 .. t_end,
 * 20 s rows): the spectral line nearest hint, as the frequency checks pick
 * it (verify/verification.c: up to 8 lines). */
static double phi_frequency(tb_system *sys, tb_integrator integ, double rtol, double t_end, double hint,
                            long *steps)
{
  scratch_dir s;
  scratch_make(&s);
  char path[PATH_MAX];
  scratch_path(&s, "run.csv", path, sizeof path);
  const tb_run_options o = {integ, rtol, t_end, 20.0, 0};
  tb_run_stats st;
  assert_sim(sys, tb_system_run(sys, &o, path, NULL, NULL, &st), TB_SIM_OK);
  *steps = st.steps;
  tb_table *t = load_table(path);
  const double *phi = column(t, "line.phi");
  tb_spectrum *sp = tb_spectrum_create();
  cr_assert_not_null(sp);
  tb_peak peaks[8];
  const int np = tb_spectrum_analyse(sp, phi, tb_table_rows(t), 20.0, 0.0, 8, peaks);
  cr_assert_gt(np, 0, "%s", tb_spectrum_error(sp));
  int best = 0;
  for (int i = 1; i < np; i++)
    if (peaks[i].amplitude >= 1e-6 * peaks[0].amplitude && fabs(peaks[i].omega - hint) < fabs(peaks[best].omega - hint))
      best = i;
  tb_spectrum_free(sp);
  tb_table_free(t);
  unlink(path);
  rmdir(s.dir);
  return peaks[best].omega;
}

/* libration-out-3km-small (testcases/): 1e5 kg and 1e4 kg, 3 km, EA 2e4 N,
 * 0.001 deg out of plane, 10 orbits. Its out-of-plane offsets (5 cm and
 * 5 mm) are far below 64 ulps of the 3 km segment over rtol: with that
 * floor (the rule before the out-of-plane scale) bdf's steps are fixed by
 * the output rows, not by rtol, and the frequency is 1.5e-9 off the
 * linearised model with the 9 A^2/52 correction; on the offsets' own scale
 * it is within 1e-12 of it, as in plane. */
Test(run, small_out_of_plane_motion_on_its_own_tolerance_scale)
{
  tb_system *sys = tb_system_create();
  const tb_orbit o = {T_R300, 0, 28.5 * M_PI / 180};
  const double phi0 = 1e-3 * M_PI / 180;
  const tb_attitude at = {.phi = phi0};
  assert_sim(sys, tb_system_set_orbit(sys, &o), TB_SIM_OK);
  assert_sim(sys, tb_system_set_attitude(sys, &at), TB_SIM_OK);
  cr_assert_eq(tb_system_add_body(sys, "orbiter", 1e5), 0);
  cr_assert_eq(tb_system_add_body(sys, "subsatellite", 1e4), 1);
  cr_assert_eq(tb_system_add_segment(sys, "tether", 0, 3000.0, 2e4, 0.0), 0);
  double w[16];
  const int count = tb_system_linear_modes(sys, 16, w);
  cr_assert_eq(count, 5, "count %d (%s)", count, tb_system_error(sys));
  const double n = tb_system_orbit_rate(sys), t_end = 10 * 2 * M_PI / n;
  /* the out-of-plane libration: the mode nearest 2n */
  int k = 0;
  for (int i = 1; i < count; i++)
    if (fabs(w[i] - 2 * n) < fabs(w[k] - 2 * n)) k = i;
  const double expected = w[k] * (1.0 - 9.0 / 52.0 * phi0 * phi0);
  long steps_new, steps_old, steps_old_tight;
  const double e_new = fabs(phi_frequency(sys, TB_INTEGRATOR_BDF, 1e-12, t_end, expected, &steps_new) / expected - 1);
  assert_sim(sys, tb_system_set_normal_atol_floored(sys, 1), TB_SIM_OK);
  const double e_old = fabs(phi_frequency(sys, TB_INTEGRATOR_BDF, 1e-12, t_end, expected, &steps_old) / expected - 1);
  const double e_old_tight =
    fabs(phi_frequency(sys, TB_INTEGRATOR_BDF, 1e-14, t_end, expected, &steps_old_tight) / expected - 1);
  cr_log_info("bdf rtol 1e-12: %.3e (%ld steps); floored as in plane: %.3e (%ld steps), at rtol 1e-14 %.3e (%ld steps)",
              e_new, steps_new, e_old, steps_old, e_old_tight, steps_old_tight);
  /* the case's check: 1e-10 */
  assert_le("error, own scale", e_new, 1e-11);
  /* the old rule misses the check by more than 10 times its tolerance, and
   * a tighter rtol buys nothing: the floor, not rtol, sets the steps */
  assert_ge("error, floored", e_old, 1e-9);
  assert_ge("error, floored, rtol 1e-14", e_old_tight, 1e-9);
  cr_assert_lt(labs(steps_old_tight - steps_old), steps_old / 100, "floored: %ld and %ld steps", steps_old,
               steps_old_tight);
  cr_assert_gt(steps_new, 2 * steps_old, "own scale: %ld steps, floored %ld", steps_new, steps_old);
  tb_system_free(sys);
}
