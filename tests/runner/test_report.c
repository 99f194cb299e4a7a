/*
 * test_report.c - the runner's reports (tb_report_make): misuse, result
 * sets that cannot be read, and one case's report without gnuplot (its
 * counts, the three files' names, the note). The report's contents are
 * tested through the command (tests/cli/report_test.py).
 */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "tb_runner.h"
#include "tb_test.h"

static char *fresh_dir(void)
{
  const char *t = getenv("TMPDIR");
  char *d = malloc(4096);
  cr_assert_not_null(d);
  snprintf(d, 4096, "%s/test_report-XXXXXX", t && *t ? t : "/tmp");
  cr_assert_not_null(mkdtemp(d));
  return d;
}

static int entries(const char *dir)
{
  DIR *d = opendir(dir);
  cr_assert_not_null(d);
  int n = 0;
  for (struct dirent *e; (e = readdir(d));) n += strcmp(e->d_name, ".") && strcmp(e->d_name, "..");
  closedir(d);
  return n;
}

Test(report, misuse)
{
  cr_assert_eq(tb_report_make(NULL, NULL, "r.html"), TB_RUNNER_EINVAL);
  tb_report *r = tb_report_create();
  cr_assert_not_null(r);
  const tb_report_options o = {0};
  cr_assert_eq(tb_report_make(r, &o, NULL), TB_RUNNER_EINVAL);
  cr_assert_str_eq(tb_report_error(r), "tb_report_make: bad arguments");
  const tb_report_options neg = {.jobs = -1};
  cr_assert_eq(tb_report_make(r, &neg, "r.html"), TB_RUNNER_EINVAL);
  cr_assert_eq(tb_report_simulator_count(r), 0);
  cr_assert_null(tb_report_simulator_name(r, 0));
  cr_assert_eq(tb_report_simulator_counts(r, 0, NULL, NULL, NULL, NULL), TB_RUNNER_EINVAL);
  cr_assert_str_eq(tb_report_notes(r), "");
  tb_report_free(r);
  tb_report_free(NULL);
}

Test(report, unreadable_result_sets)
{
  char *dir = fresh_dir(), html[4200], set[4200], manifest[4300], want[9000];
  snprintf(html, sizeof html, "%s/r.html", dir);
  snprintf(set, sizeof set, "%s/set", dir);
  tb_report *r = tb_report_create();
  const char *cases[] = {"libration-in-1km"}, *sets[] = {set};
  const tb_report_options o = {.cases = cases, .ncases = 1, .result_sets = sets, .nresult_sets = 1};
  cr_assert_eq(tb_report_make(r, &o, html), TB_RUNNER_ECASE);
  snprintf(want, sizeof want, "%s: not a directory (a result set is a directory of CASE-ID.csv and manifest.yaml)", set);
  cr_assert_str_eq(tb_report_error(r), want);
  cr_assert_eq(mkdir(set, 0755), 0);
  snprintf(manifest, sizeof manifest, "%s/manifest.yaml", set);
  FILE *f = fopen(manifest, "w");
  cr_assert_not_null(f);
  fputs("name: tetherbench\n", f);
  fclose(f);
  cr_assert_eq(tb_report_make(r, &o, html), TB_RUNNER_ECASE);
  snprintf(want, sizeof want,
           "%s: name: 'tetherbench' is also the name of the suite's own simulator: the report's columns need distinct names",
           manifest);
  cr_assert_str_eq(tb_report_error(r), want);
  cr_assert_eq(entries(dir), 1, "no report written, nothing left but the set");
  tb_report_free(r);
  remove(manifest);
  rmdir(set);
  rmdir(dir);
  free(dir);
}

Test(report, one_case_without_gnuplot)
{
  char *dir = fresh_dir(), html[4200], p[4300];
  snprintf(html, sizeof html, "%s/one", dir); /* no .html: the siblings are one.json and one.md */
  tb_report *r = tb_report_create();
  const char *cases[] = {"libration-in-1km"};
  const tb_report_options o = {.cases = cases, .ncases = 1, .jobs = 1, .gnuplot = "/nonexistent/gnuplot"};
  cr_assert_eq(tb_report_make(r, &o, html), TB_RUNNER_OK, "%s", tb_report_error(r));
  cr_assert_eq(tb_report_simulator_count(r), 1);
  cr_assert_str_eq(tb_report_simulator_name(r, 0), "tetherbench");
  int passed = -1, failed = -1, errors = -1, not_run = -1;
  cr_assert_eq(tb_report_simulator_counts(r, 0, &passed, &failed, &errors, &not_run), TB_RUNNER_OK);
  cr_assert_eq(passed, 1);
  cr_assert_eq(failed, 0);
  cr_assert_eq(errors, 0);
  cr_assert_eq(not_run, 0);
  cr_assert_eq(tb_report_worst(r), 0);
  cr_assert_str_eq(tb_report_notes(r),
                   "gnuplot was not found on PATH: the report has no plots (install gnuplot-nox, scripts/install-deps)\n");
  cr_assert_str_eq(tb_report_path(r, 0), html);
  snprintf(p, sizeof p, "%s.json", html);
  cr_assert_str_eq(tb_report_path(r, 1), p);
  cr_assert_eq(access(p, R_OK), 0);
  remove(p);
  snprintf(p, sizeof p, "%s.md", html);
  cr_assert_str_eq(tb_report_path(r, 2), p);
  cr_assert_eq(access(p, R_OK), 0);
  remove(p);
  cr_assert_eq(access(html, R_OK), 0);
  remove(html);
  cr_assert_eq(entries(dir), 0, "the records and plots' files are removed");
  tb_report_free(r);
  rmdir(dir);
  free(dir);
}
