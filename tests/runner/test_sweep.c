/*
 * test_sweep.c - parameter sweeps (tb_runner.h, "parameter sweeps"): the
 * spec (lists, linear and log ranges, product and zip order, the messages
 * of a bad spec with its line), the runs' cases (run options, values by a
 * dotted path), and a small sweep executed, journaled and resumed.
 */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tb_runner.h"
#include "tb_test.h"

static tb_sweep *parse(const char *text)
{
  tb_sweep *s = tb_sweep_create();
  cr_assert_not_null(s);
  const int status = tb_sweep_parse(s, "spec.yaml", text, strlen(text), ".");
  cr_assert_eq(status, TB_RUNNER_OK, "the spec is good: %s", tb_sweep_error(s));
  return s;
}

/* The message of a spec that must be refused with TB_RUNNER_ECASE. */
static void assert_refused(const char *text, const char *message)
{
  tb_sweep *s = tb_sweep_create();
  cr_assert_eq(tb_sweep_parse(s, "spec.yaml", text, strlen(text), "."), TB_RUNNER_ECASE, "refused: %s", text);
  cr_assert(strstr(tb_sweep_error(s), message), "message [%s] holds [%s]", tb_sweep_error(s), message);
  cr_assert_eq(tb_sweep_count(s), 0, "nothing is left of a refused spec");
  tb_sweep_free(s);
}

static const char product[] = "sweep: wp\n"
                              "case: libration-in-1km\n"
                              "parameters:\n"
                              "  integrator: [bdf, adams, erk, dirk]\n"
                              "  rtol: {log: [1.0e-6, 1.0e-10], count: 5}\n";

Test(sweep_spec, product_order)
{
  tb_sweep *s = parse(product);
  cr_assert_eq(tb_sweep_count(s), 20, "4 integrators times 5 tolerances");
  cr_assert_eq(tb_sweep_parameter_count(s), 2, "two parameters");
  cr_assert_str_eq(tb_sweep_name(s), "wp", "the sweep's name");
  /* the last parameter varies fastest */
  cr_assert_str_eq(tb_sweep_value(s, 0, 0), "bdf", "run 0: the first integrator");
  cr_assert_str_eq(tb_sweep_value(s, 0, 1), "1.0e-06", "run 0: the log range's first end, as a case file writes it");
  cr_assert_str_eq(tb_sweep_value(s, 1, 1), "1.0e-07", "run 1: the next decade");
  cr_assert_str_eq(tb_sweep_value(s, 4, 1), "1.0e-10", "run 4: the range's last end exactly");
  cr_assert_str_eq(tb_sweep_value(s, 5, 0), "adams", "run 5: the second integrator after 5 tolerances");
  cr_assert_str_eq(tb_sweep_value(s, 19, 0), "dirk", "run 19: the last integrator");
  cr_assert_null(tb_sweep_value(s, 20, 0), "no run 20");
  tb_case *c = tb_case_create();
  char m[512];
  cr_assert_eq(tb_sweep_case(s, 7, c, m, sizeof m), TB_RUNNER_OK, "run 7's case: %s", m);
  cr_assert_str_eq(tb_case_get(c)->run.integrator, "adams", "run 7 = adams, third tolerance");
  cr_assert_eq(tb_case_get(c)->run.rtol, 1e-8, "run 7's rtol: 10^-8 exactly (the decades are exact)");
  tb_case_free(c);
  tb_sweep_free(s);
}

Test(sweep_spec, zip_and_linear)
{
  tb_sweep *s = parse("sweep: z\ncase: libration-in-1km\ncombine: zip\nparameters:\n"
                      "  t_end: {linear: [1000.0, 2000.0], count: 3}\n  dt_out: [10, 20, 25]\n");
  cr_assert_eq(tb_sweep_count(s), 3, "zip: as many runs as each list has values");
  cr_assert_str_eq(tb_sweep_value(s, 1, 0), "1500", "the linear range's midpoint");
  cr_assert_str_eq(tb_sweep_value(s, 2, 1), "25", "a list value as written");
  tb_case *c = tb_case_create();
  cr_assert_eq(tb_sweep_case(s, 1, c, NULL, 0), TB_RUNNER_OK, "run 1's case");
  cr_assert_eq(tb_case_get(c)->run.t_end, 1500, "run 1's t_end: the midpoint");
  cr_assert_eq(tb_case_get(c)->run.dt_out, 20, "run 1's dt_out: the second value");
  tb_case_free(c);
  tb_sweep_free(s);
}

Test(sweep_spec, dotted_paths)
{
  tb_sweep *s = parse("sweep: p\ncase: libration-in-1km\ncombine: zip\nparameters:\n"
                      "  bodies.subsatellite.mass: [250, 2000]\n"
                      "  tether.tether.EA: [3.0e+4, 4.0e+4]\n"
                      "  bodies.0.mass: [2.0e+5, 3.0e+5]\n");
  tb_case *c = tb_case_create();
  char m[512];
  cr_assert_eq(tb_sweep_case(s, 1, c, m, sizeof m), TB_RUNNER_OK, "run 1's case: %s", m);
  const tb_case_spec *k = tb_case_get(c);
  cr_assert_eq(k->bodies[1].mass, 2000, "a list entry by its name: the subsatellite's mass");
  cr_assert_eq(k->bodies[0].mass, 3e5, "a list entry by its index: the orbiter's mass");
  cr_assert_eq(k->segments[0].EA, 4e4, "the tether segment's EA");
  cr_assert_eq(k->run.rtol, 1e-12, "what no parameter sets stays the case's own");
  tb_case_free(c);
  tb_sweep_free(s);
}

/* The last key of a path may be one the file leaves out: it is added. */
Test(sweep_spec, added_key)
{
  tb_sweep *s = parse("sweep: a\ncase: conservation-energy\nparameters:\n  initial.in_plane_rate: [1.0e-4]\n");
  tb_case *c = tb_case_create();
  char m[512];
  cr_assert_eq(tb_sweep_case(s, 0, c, m, sizeof m), TB_RUNNER_OK, "run 0's case: %s", m);
  assert_rel(tb_case_get(c)->initial.theta_rate, 1e-4, 1e-15); /* the added rate, rad/s as given */
  assert_rel(tb_case_get(c)->initial.theta, 10 * M_PI / 180, 1e-15); /* the file's own 10 deg kept */
  tb_case_free(c);
  tb_sweep_free(s);
}

Test(sweep_spec, beads)
{
  tb_sweep *s = parse("sweep: b\ncase: modes-lateral-free\nparameters:\n  beads: [8, 16]\n");
  tb_case *c = tb_case_create();
  cr_assert_eq(tb_sweep_case(s, 1, c, NULL, 0), TB_RUNNER_OK, "run 1's case");
  cr_assert_eq(tb_case_get(c)->segments[0].beads, 16, "run 1: 16 beads");
  tb_case_free(c);
  tb_sweep_free(s);
}

Test(sweep_spec, refused)
{
  assert_refused("sweep: x\ncase: libration-in-1km\nparametres:\n  rtol: [1.0e-8]\n", "spec.yaml:3: parametres: unknown key");
  assert_refused("sweep: x\ncase: libration-in-1km\n", "spec.yaml:1: parameters: missing");
  assert_refused("sweep: x\ncase: no-such-case\nparameters:\n  rtol: [1.0e-8]\n",
                 "spec.yaml:2: case: 'no-such-case': no built-in case of that id");
  assert_refused("sweep: x\ncase: libration-in-1km\nparameters:\n  rtol: [1.0e-8]\n  integrator: [bdf, rk4]\n",
                 "spec.yaml:5: parameters.integrator[1]: 'rk4' is not one of");
  assert_refused("sweep: x\ncase: libration-in-1km\nparameters:\n  mass: [1, 2]\n",
                 "spec.yaml:4: parameters.mass: not a run option");
  assert_refused("sweep: x\ncase: libration-in-1km\nparameters:\n  rtol: {log: [1.0e-6, 0], count: 3}\n",
                 "spec.yaml:4: parameters.rtol.log: a log range needs positive ends");
  assert_refused("sweep: x\ncase: libration-in-1km\nparameters:\n  rtol: {linear: [1.0e-6, 1.0e-7]}\n",
                 "spec.yaml:4: parameters.rtol.count: missing");
  assert_refused("sweep: x\ncase: libration-in-1km\ncombine: zip\nparameters:\n  rtol: [1.0e-8, 1.0e-9]\n"
                 "  t_end: [100]\n",
                 "spec.yaml:6: parameters.t_end: 1 values, rtol has 2");
  assert_refused("sweep: x\ncase: libration-in-1km\nparameters:\n  bodies.nobody.mass: [1.0]\n",
                 "spec.yaml:3: parameters: run 0: parameters.bodies.nobody.mass: bodies.nobody: the case has no such entry");
  /* a value the case refuses: the case's own message, for the run that has it */
  assert_refused("sweep: x\ncase: libration-in-1km\nparameters:\n  bodies.subsatellite.mass: [500, -1]\n",
                 "spec.yaml:3: parameters: run 1: testcases/libration-in-1km.yaml:");
  assert_refused("sweep: x\ncase: libration-in-1km\nparameters:\n  rtol: [1.0]\n", "spec.yaml:3: parameters: run 0: rtol");
  assert_refused("sweep: x\ncase: libration-in-1km\nparameters:\n  rtol: [1.0e-8]\nrecord:\n  checks: [nope]\n",
                 "spec.yaml:6: record.checks: 'nope' is not a check of libration-in-1km");
  assert_refused("sweep: x\ncase: libration-in-1km\nparameters: [rtol\n", "spec.yaml:");
}

/* The lines of a file, without the timing value (cpu_seconds, the field
 * before steps): what must be identical between two executions. */
static char *untimed_csv(const char *path)
{
  FILE *f = fopen(path, "r");
  cr_assert_not_null(f, "%s exists", path);
  static char out[1 << 16];
  size_t o = 0;
  char line[8192];
  int cpu = -1;
  bool header = false; /* seen */
  while (fgets(line, sizeof line, f)) {
    const bool row = header;
    header |= line[0] != '#';
    char *save = NULL;
    int k = 0;
    for (char *field = strtok_r(line, ",\n", &save); field; field = strtok_r(NULL, ",\n", &save), k++) {
      if (!strcmp(field, "cpu_seconds")) cpu = k;
      o += (size_t)snprintf(out + o, sizeof out - o, "%s%s", k ? "," : "", row && k == cpu ? "CPU" : field);
    }
    o += (size_t)snprintf(out + o, sizeof out - o, "\n");
  }
  fclose(f);
  return strdup(out);
}

static int count_lines(const char *path)
{
  FILE *f = fopen(path, "r");
  int n = 0, ch;
  while (f && (ch = fgetc(f)) != EOF) n += ch == '\n';
  if (f) fclose(f);
  return n;
}

Test(sweep_run, journal_and_resume)
{
  char dir[] = "/tmp/tb-sweep-test-XXXXXX";
  cr_assert_not_null(mkdtemp(dir));
  char prefix[256], csv[300], journal[300];
  snprintf(prefix, sizeof prefix, "%s/out", dir);
  snprintf(csv, sizeof csv, "%s.csv", prefix);
  snprintf(journal, sizeof journal, "%s.journal", prefix);
  /* short runs (one libration period is 2700 s), no checks: column statistics only */
  const char *spec = "sweep: small\ncase: libration-in-1km\ncombine: zip\nparameters:\n"
                     "  t_end: [600, 800, 1000]\nrecord:\n  checks: []\n  columns: [tether.length]\n";
  tb_sweep *s = parse(spec);
  tb_sweep_options o = {.threads = 2, .output = prefix};
  cr_assert_eq(tb_sweep_execute(s, NULL, &o), TB_RUNNER_OK, "the sweep runs: %s", tb_sweep_error(s));
  cr_assert_eq(tb_sweep_failed(s), 0, "no run fails");
  cr_assert_eq(count_lines(journal), 4, "the journal: its header and a line per run");
  char *first = untimed_csv(csv);
  cr_assert(strstr(first, "index,t_end,status,cpu_seconds,steps,tether.length.max,tether.length.min,"
                          "tether.length.mean,tether.length.final\n"),
            "the header: the parameter, the status, timing, the column's statistics:\n%s", first);
  cr_assert(strstr(first, "\n2,1000,ok,CPU,"), "run 2 in its place, its t_end as written:\n%s", first);
  /* an interrupted sweep: the journal without its last run, and a cut line */
  FILE *j = fopen(journal, "r");
  char lines[4][4096];
  for (int i = 0; i < 4; i++) cr_assert_not_null(fgets(lines[i], sizeof lines[i], j), "journal line %d", i + 1);
  fclose(j);
  j = fopen(journal, "w");
  fputs(lines[0], j);
  fputs(lines[1], j);
  fputs(lines[3], j);
  fputs("run\t1\tt_end=8", j); /* killed while writing */
  fclose(j);
  o.resume = 1;
  o.threads = 1;
  cr_assert_eq(tb_sweep_execute(s, NULL, &o), TB_RUNNER_OK, "the sweep resumes: %s", tb_sweep_error(s));
  cr_assert_eq(tb_sweep_resumed(s), 2, "two runs came from the journal, the cut line did not count");
  char *second = untimed_csv(csv);
  cr_assert_str_eq(first, second, "resumed on 1 thread: the same output as on 2, timing aside");
  cr_assert_eq(count_lines(journal), 4, "the journal holds every run again, the cut line cut off");
  o.resume = 1;
  cr_assert_eq(tb_sweep_execute(s, NULL, &o), TB_RUNNER_OK, "a finished sweep resumed: nothing to run");
  cr_assert_eq(tb_sweep_resumed(s), 3, "every run from the journal");
  /* another spec's journal is not used */
  tb_sweep *other = parse("sweep: small\ncase: libration-in-1km\ncombine: zip\nparameters:\n  t_end: [600, 800]\n");
  cr_assert_eq(tb_sweep_execute(other, NULL, &o), TB_RUNNER_EIO, "a journal of another spec is refused");
  cr_assert(strstr(tb_sweep_error(other), "journal: written for another spec"), "%s", tb_sweep_error(other));
  tb_sweep_free(other);
  free(first);
  free(second);
  tb_sweep_free(s);
  char cmd[400];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  cr_assert_eq(system(cmd), 0);
}

Test(sweep_run, failed_run_recorded)
{
  char dir[] = "/tmp/tb-sweep-test-XXXXXX";
  cr_assert_not_null(mkdtemp(dir));
  char prefix[256], csv[300];
  snprintf(prefix, sizeof prefix, "%s/out", dir);
  snprintf(csv, sizeof csv, "%s.csv", prefix);
  tb_sweep *s = parse("sweep: f\ncase: libration-in-1km\nparameters:\n  t_end: [600, 700]\n"
                      "record:\n  checks: []\n  columns: [nope.column]\n");
  tb_sweep_options o = {.threads = 1, .output = prefix};
  cr_assert_eq(tb_sweep_execute(s, NULL, &o), TB_RUNNER_OK, "the sweep goes on past failed runs");
  cr_assert_eq(tb_sweep_failed(s), 2, "each run fails: the record has no such column");
  char *text = untimed_csv(csv);
  cr_assert(strstr(text, "# run.1.error: record.columns: 'nope.column' is not a column of the record\n"),
            "a failed run's message in the metadata:\n%s", text);
  cr_assert(strstr(text, "\n1,700,failed,CPU,"), "a failed run's row: the simulation's CPU time and steps:\n%s", text);
  cr_assert(strstr(text, ",nan,nan,nan,nan\n"), "and nan for what it could not measure:\n%s", text);
  free(text);
  tb_sweep_free(s);
  char cmd[400];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  cr_assert_eq(system(cmd), 0);
}

/* The start order of the pools: the most expensive first, ties in index
 * order; and the estimate it sorts by (simulated time x point masses). */
Test(jobs, longest_first)
{
  const double cost[5] = {1, 5, 5, 0, 3};
  int *order = tb_runner_longest_first(cost, 5);
  cr_assert_not_null(order);
  const int want[5] = {1, 2, 4, 0, 3};
  for (int k = 0; k < 5; k++) cr_assert_eq(order[k], want[k], "position %d: job %d, expected %d", k, order[k], want[k]);
  free(order);
  cr_assert_null(tb_runner_longest_first(cost, 1), "one job: index order");
  cr_assert_null(tb_runner_longest_first(NULL, 5));
  tb_case *c = tb_case_create();
  cr_assert_eq(tb_case_load(c, "libration-in-1km"), TB_VERIFY_OK);
  const tb_case_spec *s = tb_case_get(c);
  cr_assert_eq(s->nbodies, 2);
  cr_assert_eq(tb_runner_cost_estimate(c), 2 * s->run.t_end, "two bodies, no beads");
  cr_assert_eq(tb_case_load(c, "wg2-bowed-tether"), TB_VERIFY_OK);
  s = tb_case_get(c);
  cr_assert_eq(tb_runner_cost_estimate(c), (2 + 16) * s->run.t_end, "two bodies and 16 beads");
  cr_assert_eq(tb_runner_cost_estimate(NULL), 0);
  tb_case_free(c);
}
