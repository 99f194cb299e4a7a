/* CPU seconds per orbit of a TSS-like system whose 20 km tether (146 kg:
 * 2.54 mm Kevlar) is split into N node-based beads, librating 5 deg in plane:
 * the Working Group's 10-bead figure at rtol 1e-6 and 1e-9, then the scaling
 * with N and its fitted exponent. Prints figures; no pass/fail.
 * usage: bench_beads [ORBITS] [NMAX] [NMAX_TILTED]  (default 1 orbit, N up
 * to 1000 from equilibrium and up to 100 from the tilted start) */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_fit.h>

#include "case.h"

static const char *yaml =
  "id: bench-beads\n"
  "orbit: {altitude: 300e3, inclination_deg: 28.5}\n"
  "bodies:\n  - {name: orbiter, mass: 1e5}\n  - {name: subsatellite, mass: 500}\n"
  "tether:\n  - {name: tether, length: 20e3, EA: 6.0e4, mass: 146, beads: 10, discretisation: node}\n"
  "initial: {in_plane_deg: TILT}\n"
  "run: {orbits: 1, dt_out: 100, integrator: bdf, rtol: 1e-9}\n";

static int run(int beads, double rtol, double orbits, bool tilted, const char *path, tb_run_stats *st)
{
  tb_case c;
  char err[768], text[1024];
  /* Tilted: a straight 5 deg start rings the chain's lateral modes, whose
   * top frequency grows with N; untilted: the relative equilibrium, where
   * only the solver's own cost shows. */
  const char *at = strstr(yaml, "TILT");
  snprintf(text, sizeof text, "%.*s%s%s", (int)(at - yaml), yaml, tilted ? "5" : "0", at + 4);
  if (tb_case_parse("bench-beads", text, strlen(text), &c, err, sizeof err)) {
    fprintf(stderr, "%s\n", err);
    return -1;
  }
  tb_case_set_beads(&c, beads);
  c.orbits = orbits;
  c.run.rtol = rtol;
  tb_system *sys = tb_case_build(&c, err, sizeof err);
  if (!sys) {
    fprintf(stderr, "%s\n", err);
    return -1;
  }
  int s = tb_system_run(sys, &c.run, path, NULL, NULL, st);
  if (s) fprintf(stderr, "%s\n", tb_system_error(sys));
  tb_system_free(sys);
  return s;
}

int main(int argc, char **argv)
{
  const double orbits = argc > 1 ? atof(argv[1]) : 1.0;
  const int nmax = argc > 2 ? atoi(argv[2]) : 1000;
  const int nmax_tilted = argc > 3 ? atoi(argv[3]) : 100;
  char path[] = "/tmp/bench_beads-XXXXXX";
  int fd = mkstemp(path);
  if (fd < 0) return 2;
  close(fd);
  tb_run_stats st;
  printf("TSS-like, 20 km, 146 kg tether, node-based beads, BDF + KLU, %g orbit(s) a run\n\n", orbits);
  printf("10 beads, 5 deg start:\n%-8s %12s %14s\n", "rtol", "steps/orbit", "CPU s/orbit");
  const double rtols[] = {1e-6, 1e-9};
  for (int k = 0; k < 2; k++) {
    if (run(10, rtols[k], orbits, true, path, &st)) return 1;
    printf("%-8.0e %12.0f %14.4f\n", rtols[k], st.steps / orbits, st.cpu_seconds / orbits);
  }
  const int Ns[] = {10, 30, 100, 300, 1000};
  for (int tilted = 1; tilted >= 0; tilted--) {
    printf("\nscaling at rtol 1e-6, %s:\n%-6s %12s %14s %16s\n",
           tilted ? "5 deg start" : "start at the relative equilibrium", "beads", "steps/orbit", "CPU s/orbit",
           "CPU ms/step");
    double x[5], ys[5], yo[5];
    int n = 0;
    for (int k = 0; k < 5 && Ns[k] <= (tilted ? nmax_tilted : nmax); k++) {
      if (run(Ns[k], 1e-6, orbits, tilted, path, &st)) return 1;
      printf("%-6d %12.0f %14.4f %16.4f\n", Ns[k], st.steps / orbits, st.cpu_seconds / orbits,
             1e3 * st.cpu_seconds / st.steps);
      fflush(stdout);
      x[n] = log(Ns[k]);
      ys[n] = log(st.cpu_seconds / st.steps);
      yo[n] = log(st.cpu_seconds / orbits);
      n++;
    }
    double c0, c1, cov00, cov01, cov11, sumsq;
    if (n >= 2 && !gsl_fit_linear(x, 1, ys, 1, (size_t)n, &c0, &c1, &cov00, &cov01, &cov11, &sumsq))
      printf("fitted exponent versus N: CPU per step %.3f", c1);
    if (n >= 2 && !gsl_fit_linear(x, 1, yo, 1, (size_t)n, &c0, &c1, &cov00, &cov01, &cov11, &sumsq))
      printf(", CPU per orbit %.3f\n", c1);
  }
  remove(path);
  return 0;
}
