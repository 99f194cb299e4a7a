/* CPU seconds per orbit of a built-in case, for each integrator and
 * tolerance. Prints a table; no pass/fail: timings are reported, not tested.
 * usage: bench_orbit [CASE] [ORBITS]   (default libration-in-tss, 2) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "case.h"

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
  for (int integ = 0; integ <= TB_INTEGRATOR_ERK; integ++)
    for (size_t k = 0; k < sizeof rtols / sizeof rtols[0]; k++) {
      tb_case c;
      char err[768];
      if (tb_case_load(id, &c, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        return 2;
      }
      c.orbits = orbits;
      c.run.integrator = (tb_integrator)integ;
      c.run.rtol = rtols[k];
      c.run.dt_out = 100;
      tb_system *sys = tb_case_build(&c, err, sizeof err);
      if (!sys) {
        fprintf(stderr, "%s\n", err);
        return 2;
      }
      tb_run_stats st;
      int s = tb_system_run(sys, &c.run, path, NULL, NULL, &st);
      if (s) {
        fprintf(stderr, "%s\n", tb_system_error(sys));
        tb_system_free(sys);
        return 1;
      }
      printf("%-8s %-8.0e %12.0f %10.0f %10.0f %14.4f\n", tb_integrator_name(c.run.integrator), c.run.rtol,
             st.steps / orbits, st.rhs_evals / orbits, st.jac_evals / orbits, st.cpu_seconds / orbits);
      fflush(stdout);
      tb_system_free(sys);
    }
  remove(path);
  return 0;
}
