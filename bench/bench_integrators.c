/* How good auto's choice is: every built-in case (or those named) run with
 * each integrator at the case's own rtol, run length and output rows, the
 * case's checks run on each record, and the CPU seconds of integration and
 * output (tb_run_stats.cpu_seconds), the smallest of ROUNDS rounds, each
 * round running every method on a case in turn (so that load from other
 * work falls on all of them alike). Prints, per case, each method's CPU
 * (marked * where a check fails), auto's pick, the fastest method whose
 * checks pass, and auto's CPU over that one; then the totals. Timings are
 * reported, never tested (docs/simulator.md, "Choosing the integrator").
 * usage: bench_integrators [--rounds K] [--integrators LIST] [CASE ...] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tb_runner.h"

enum { MAX_METHODS = 8 };

typedef struct {
  const char *id;
  char picked[32];
  double cpu[MAX_METHODS];
  long steps[MAX_METHODS];
  int passed[MAX_METHODS];
} case_row;

/* "dirk7" is dirk with its 7-stage table (tb_runner_set_dirk_stages). */
static int run_one(tb_runner *r, const char *id, const char *method, const char *path, int check, case_row *row,
                   int m)
{
  tb_case *c = tb_case_create();
  int status = c && !tb_case_load(c, id) ? 0 : 2;
  if (status) fprintf(stderr, "%s: %s\n", id, c ? tb_case_error(c) : "out of memory");
  const int seven = !strcmp(method, "dirk7");
  if (!status && (tb_runner_set_dirk_stages(r, seven ? 7 : 8) || tb_case_set_run(c, seven ? "dirk" : method, NAN, NAN, NAN))) {
    fprintf(stderr, "%s: %s: %s\n", id, method, tb_case_error(c));
    status = 2;
  }
  tb_run_stats st = {0};
  if (!status && tb_runner_simulate(r, c, path, &st)) {
    fprintf(stderr, "%s: %s: %s\n", id, method, tb_runner_error(r));
    status = 1;
  }
  if (!status) {
    if (row->cpu[m] < 0 || st.cpu_seconds < row->cpu[m]) row->cpu[m] = st.cpu_seconds;
    row->steps[m] = (long)st.steps;
  }
  if (!status && check) {
    tb_table *t = tb_table_create();
    tb_verification *v = tb_verification_create();
    if (!t || !v || tb_table_load(t, path)) {
      fprintf(stderr, "%s: %s: %s\n", id, method, t ? tb_table_error(t) : "out of memory");
      status = 2;
    } else {
      tb_verification_set_linear_modes(v, tb_runner_provide_modes, r);
      status = tb_verification_run(v, c, t) ? 2 : 0;
      if (status) fprintf(stderr, "%s: %s: %s\n", id, method, tb_verification_error(v));
      row->passed[m] = !status && tb_verification_passed(v);
    }
    tb_verification_free(v);
    tb_table_free(t);
  }
  tb_case_free(c);
  return status;
}

static int auto_pick(tb_runner *r, const char *id, char *picked, size_t length)
{
  tb_case *c = tb_case_create();
  int status = c && !tb_case_load(c, id) && !tb_runner_fix_integrator(r, c, picked, length) ? 0 : 2;
  if (status) fprintf(stderr, "%s: %s\n", id, c ? tb_runner_error(r) : "out of memory");
  tb_case_free(c);
  return status;
}

static int split_methods(char *list, const char **methods)
{
  int n = 0;
  for (char *tok = strtok(list, ","); tok && n < MAX_METHODS; tok = strtok(NULL, ",")) methods[n++] = tok;
  return n;
}

int main(int argc, char **argv)
{
  int rounds = 3, first = 1;
  char list[256] = "bdf,adams,erk,dirk";
  for (; first < argc && argv[first][0] == '-'; first += 2) {
    if (!strcmp(argv[first], "--rounds") && first + 1 < argc)
      rounds = atoi(argv[first + 1]);
    else if (!strcmp(argv[first], "--integrators") && first + 1 < argc)
      snprintf(list, sizeof list, "%s", argv[first + 1]);
    else {
      fprintf(stderr, "usage: bench_integrators [--rounds K] [--integrators LIST] [CASE ...]\n"
                      "  every built-in case (or those named) with each integrator of LIST (default\n"
                      "  bdf,adams,erk,dirk; dirk7: dirk's 7-stage table), K rounds (default 3)\n");
      return 2;
    }
  }
  const char *methods[MAX_METHODS];
  const int nm = split_methods(list, methods);
  if (rounds < 1 || nm < 1) {
    fprintf(stderr, "bench_integrators: --rounds must be >= 1 and --integrators must name a method\n");
    return 2;
  }
  const int ncases = first < argc ? argc - first : tb_case_builtin_count();
  case_row *rows = calloc((size_t)ncases, sizeof *rows);
  char path[] = "/tmp/bench_integrators-XXXXXX";
  const int fd = mkstemp(path);
  tb_runner *r = tb_runner_create();
  if (!rows || fd < 0 || !r) return 2;
  close(fd);
  int status = 0;
  for (int i = 0; i < ncases && !status; i++) {
    rows[i].id = first < argc ? argv[first + i] : tb_case_builtin_id(i);
    for (int m = 0; m < nm; m++) rows[i].cpu[m] = -1;
    status = auto_pick(r, rows[i].id, rows[i].picked, sizeof rows[i].picked);
  }
  for (int k = 0; k < rounds && !status; k++) {
    fprintf(stderr, "round %d of %d\n", k + 1, rounds);
    for (int i = 0; i < ncases && !status; i++)
      for (int m = 0; m < nm && !status; m++) status = run_one(r, rows[i].id, methods[m], path, k == 0, &rows[i], m);
  }
  if (!status) {
    printf("%-30s", "case");
    for (int m = 0; m < nm; m++) printf(" %9s", methods[m]);
    printf("  %-6s %-6s %s\n", "auto", "best", "auto/best");
    double total[MAX_METHODS] = {0}, total_auto = 0, total_best = 0, worst = 1;
    for (int i = 0; i < ncases; i++) {
      const case_row *w = &rows[i];
      int best = -1, pick = -1;
      printf("%-30s", w->id);
      for (int m = 0; m < nm; m++) {
        printf(" %8.3f%s", w->cpu[m], w->passed[m] ? " " : "*");
        total[m] += w->cpu[m];
        if (w->passed[m] && (best < 0 || w->cpu[m] < w->cpu[best])) best = m;
        if (!strcmp(methods[m], w->picked)) pick = m;
      }
      const double ratio = best >= 0 && pick >= 0 ? w->cpu[pick] / w->cpu[best] : NAN;
      if (pick >= 0) total_auto += w->cpu[pick];
      if (best >= 0) total_best += w->cpu[best];
      if (ratio > worst) worst = ratio;
      printf("  %-6s %-6s %.2f%s\n", w->picked, best >= 0 ? methods[best] : "-", ratio,
             pick >= 0 && !w->passed[pick] ? " (auto's pick fails a check)" : "");
    }
    printf("%-30s", "total");
    for (int m = 0; m < nm; m++) printf(" %8.3f ", total[m]);
    printf("  auto %.3f, fastest on each case %.3f, auto/fastest at worst %.2f\n", total_auto, total_best, worst);
    printf("\n%-30s", "steps");
    for (int m = 0; m < nm; m++) printf(" %9s", methods[m]);
    printf("\n");
    for (int i = 0; i < ncases; i++) {
      printf("%-30s", rows[i].id);
      for (int m = 0; m < nm; m++) printf(" %9ld", rows[i].steps[m]);
      printf("\n");
    }
  }
  tb_runner_free(r);
  remove(path);
  free(rows);
  return status;
}
