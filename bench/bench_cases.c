/* CPU seconds of built-in cases run as their files specify (integrator,
 * rtol, run length, output rows), the smallest of REPEATS runs, with the
 * steps; by default every elevator scenario. Prints a table; timings are
 * reported, never tested.
 * usage: bench_cases [--repeats K] [CASE ...] */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tb_runner.h"

static int bench(tb_runner *r, const char *id, int repeats, const char *path)
{
  tb_case *c = tb_case_create();
  if (!c || tb_case_load(c, id)) {
    fprintf(stderr, "%s\n", c ? tb_case_error(c) : "out of memory");
    tb_case_free(c);
    return 2;
  }
  const tb_case_spec *s = tb_case_get(c);
  double best = -1;
  tb_run_stats st = {0};
  for (int k = 0; k < repeats; k++) {
    if (tb_runner_simulate(r, c, path, &st)) {
      fprintf(stderr, "%s: %s\n", id, tb_runner_error(r));
      tb_case_free(c);
      return 1;
    }
    if (best < 0 || st.cpu_seconds < best) best = st.cpu_seconds;
  }
  printf("%-28s %-6s %-8.0e %9.0f %10ld %10.3f\n", id, s->run.integrator, s->run.rtol, s->run.t_end, (long)st.steps, best);
  fflush(stdout);
  tb_case_free(c);
  return 0;
}

int main(int argc, char **argv)
{
  int repeats = 3, first = 1;
  if (argc > 2 && !strcmp(argv[1], "--repeats")) {
    repeats = atoi(argv[2]);
    first = 3;
  }
  if (repeats < 1 || (argc > 1 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")))) {
    fprintf(stderr, "usage: bench_cases [--repeats K] [CASE ...]   (default: every elevator-* case, K = 3)\n");
    return 2;
  }
  char path[] = "/tmp/bench_cases-XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) return 2;
  close(fd);
  tb_runner *r = tb_runner_create();
  if (!r) return 2;
  printf("%-28s %-6s %-8s %9s %10s %10s\n", "case", "integr.", "rtol", "t_end s", "steps", "CPU s");
  int status = 0;
  if (first < argc) {
    for (int i = first; i < argc && !status; i++) status = bench(r, argv[i], repeats, path);
  } else {
    for (int i = 0; i < tb_case_builtin_count() && !status; i++)
      if (!strncmp(tb_case_builtin_id(i), "elevator-", 9)) status = bench(r, tb_case_builtin_id(i), repeats, path);
  }
  tb_runner_free(r);
  remove(path);
  return status;
}
