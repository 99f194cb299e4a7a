/* CPU seconds per orbit of a built-in case, for each integrator and
 * tolerance. Prints a table; no pass/fail: timings are reported, not tested.
 * usage: bench_orbit [CASE] [ORBITS]   (default libration-in-tss, 2) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "tb_runner.h"

int main(int argc, char **argv)
{
  const char *id = argc > 1 ? argv[1] : "libration-in-tss";
  const double orbits = argc > 2 ? atof(argv[2]) : 2.0;
  static const double rtols[] = {1e-6, 1e-10};
  char path[] = "/tmp/bench_orbit-XXXXXX";
  int fd = mkstemp(path);
  if (fd < 0) return 2;
  close(fd);
  printf("case %s, %g orbits per run, output every 100 s\n", id, orbits);
  printf("%-8s %-8s %12s %10s %10s %14s\n", "integr.", "rtol", "steps/orbit", "rhs/orbit", "jac/orbit",
         "CPU s/orbit");
  tb_case *c = tb_case_create();
  tb_runner *r = tb_runner_create();
  if (!c || !r || tb_case_load(c, id)) {
    fprintf(stderr, "%s\n", c ? tb_case_error(c) : "out of memory");
    return 2;
  }
  const double period = tb_case_get(c)->run.period;
  for (int integ = 0; integ <= TB_INTEGRATOR_DIRK; integ++)
    for (size_t k = 0; k < sizeof rtols / sizeof rtols[0]; k++) {
      const char *name = tb_integrator_name((tb_integrator)integ);
      if (tb_case_set_run(c, name, rtols[k], orbits * period, 100)) {
        fprintf(stderr, "%s\n", tb_case_error(c));
        return 2;
      }
      tb_run_stats st;
      if (tb_runner_simulate(r, c, path, &st)) {
        fprintf(stderr, "%s\n", tb_runner_error(r));
        return 1;
      }
      printf("%-8s %-8.0e %12.0f %10.0f %10.0f %14.4f\n", name, rtols[k], st.steps / orbits, st.rhs_evals / orbits,
             st.jac_evals / orbits, st.cpu_seconds / orbits);
      fflush(stdout);
    }
  tb_runner_free(r);
  tb_case_free(c);
  remove(path);
  return 0;
}
