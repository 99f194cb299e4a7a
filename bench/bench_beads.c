/* CPU seconds per orbit of a TSS-like system whose 20 km tether (146 kg:
 * 2.54 mm Kevlar) is split into N node-based beads, librating 5 deg in plane:
 * the Working Group's 10-bead figure at two rtols, then the scaling with N
 * and its fitted exponent, with where the time goes (state equations,
 * Jacobian, KLU factorisations and solves, the integrator's own work).
 * Prints figures; no pass/fail.
 * usage: bench_beads [--integrator NAME] [--max-order K] [--rtol X]
 *                    [--orbits X] [--nmax N] [--nmax-tilted N]
 *   defaults: bdf, rtol 1e-6 for the scaling, 1 orbit, N up to 1000 from the
 *   relative equilibrium and up to 100 from the tilted start */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_fit.h>

#include "tb_runner.h"

static const char *yaml =
  "id: bench-beads\n"
  "gravity: {mu: 3.986004418e+14, Re: 6378137.0}\n"
  "orbit: {altitude: 300.0e+3, inclination_deg: 28.5}\n"
  "bodies:\n  - {name: orbiter, mass: 1.0e+5}\n  - {name: subsatellite, mass: 500}\n"
  "tether:\n  - {name: tether, length: 20.0e+3, EA: 6.0e+4, mass: 146, beads: 10, discretisation: node}\n"
  "initial: {in_plane_deg: TILT}\n"
  "run: {orbits: 1, dt_out: 100, integrator: bdf, rtol: 1.0e-9}\n";

typedef struct {
  const char *integrator;
  int max_order;
  double rtol, orbits;
  int nmax, nmax_tilted;
} options;

static int run(const options *o, int beads, double rtol, bool tilted, const char *path, tb_run_stats *st)
{
  const double orbits = o->orbits;
  char text[1024];
  /* Tilted: a straight 5 deg start rings the chain's lateral modes, whose
   * top frequency grows with N; untilted: the relative equilibrium, where
   * only the solver's own cost shows. */
  const char *at = strstr(yaml, "TILT");
  snprintf(text, sizeof text, "%.*s%s%s", (int)(at - yaml), yaml, tilted ? "5" : "0", at + 4);
  tb_case *c = tb_case_create();
  tb_runner *r = tb_runner_create();
  int s = -1;
  if (!c || !r) fprintf(stderr, "out of memory\n");
  else if (tb_case_parse(c, "bench-beads", text, strlen(text)) || tb_case_set_beads(c, beads) ||
           tb_case_set_run(c, o->integrator, rtol, orbits * tb_case_get(c)->run.period, NAN))
    fprintf(stderr, "%s\n", tb_case_error(c));
  else if (tb_runner_set_max_order(r, o->max_order) || tb_runner_set_time_split(r, 1) ||
           (s = tb_runner_simulate(r, c, path, st)))
    fprintf(stderr, "%s\n", tb_runner_error(r));
  tb_runner_free(r);
  tb_case_free(c);
  return s;
}

/* Percentages of the run's CPU time: state equations, Jacobian, KLU
 * factorisations, KLU solves, the rest (the integrator's own work). */
static void print_split(const tb_run_stats *st)
{
  const double T = st->cpu_seconds > 0 ? st->cpu_seconds : 1;
  const double rest = T - st->rhs_seconds - st->jacobian_seconds - st->factor_seconds - st->solve_seconds;
  printf(" %6.1f %6.1f %6.1f %6.1f %6.1f", 100 * st->rhs_seconds / T, 100 * st->jacobian_seconds / T,
         100 * st->factor_seconds / T, 100 * st->solve_seconds / T, 100 * rest / T);
}

static int usage(void)
{
  fprintf(stderr, "usage: bench_beads [--integrator bdf|adams|erk|dirk|auto] [--max-order K] [--rtol X]\n"
                  "                   [--orbits X] [--nmax N] [--nmax-tilted N]\n");
  return 2;
}

int main(int argc, char **argv)
{
  options o = {"bdf", 0, 1e-6, 1.0, 1000, 100};
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
    if (!strcmp(a, "--help") || !strcmp(a, "-h")) return usage(), 0;
    if (!v) return usage();
    if (!strcmp(a, "--integrator")) o.integrator = v;
    else if (!strcmp(a, "--max-order")) o.max_order = atoi(v);
    else if (!strcmp(a, "--rtol")) o.rtol = atof(v);
    else if (!strcmp(a, "--orbits")) o.orbits = atof(v);
    else if (!strcmp(a, "--nmax")) o.nmax = atoi(v);
    else if (!strcmp(a, "--nmax-tilted")) o.nmax_tilted = atoi(v);
    else return usage();
    i++;
  }
  if (!(o.orbits > 0) || !(o.rtol > 0)) return usage();
  char path[] = "/tmp/bench_beads-XXXXXX";
  int fd = mkstemp(path);
  if (fd < 0) return 2;
  close(fd);
  tb_run_stats st;
  const char *split = "   rhs%   jac% factor%  solve%  rest%";
  printf("TSS-like, 20 km, 146 kg tether, node-based beads, %s%s%.0d, %g orbit(s) a run\n\n", o.integrator,
         o.max_order ? " max order " : "", o.max_order, o.orbits);
  printf("10 beads, 5 deg start:\n%-8s %12s %14s%s\n", "rtol", "steps/orbit", "CPU s/orbit", split);
  const double rtols[] = {1e-6, 1e-9};
  for (int k = 0; k < 2; k++) {
    if (run(&o, 10, rtols[k], true, path, &st)) return 1;
    printf("%-8.0e %12.0f %14.4f", rtols[k], st.steps / o.orbits, st.cpu_seconds / o.orbits);
    print_split(&st);
    printf("\n");
  }
  const int Ns[] = {10, 30, 100, 300, 1000};
  for (int tilted = 1; tilted >= 0; tilted--) {
    printf("\nscaling at rtol %g, %s (%s):\n%-6s %12s %14s %16s%s\n", o.rtol,
           tilted ? "5 deg start" : "start at the relative equilibrium", tb_integrator_name(st.integrator), "beads",
           "steps/orbit", "CPU s/orbit", "CPU ms/step", split);
    double x[5], ys[5], yo[5];
    int n = 0;
    for (int k = 0; k < 5 && Ns[k] <= (tilted ? o.nmax_tilted : o.nmax); k++) {
      if (run(&o, Ns[k], o.rtol, tilted, path, &st)) return 1;
      printf("%-6d %12.0f %14.4f %16.4f", Ns[k], st.steps / o.orbits, st.cpu_seconds / o.orbits,
             1e3 * st.cpu_seconds / (double)(st.steps > 0 ? st.steps : 1));
      print_split(&st);
      printf("\n");
      fflush(stdout);
      x[n] = log(Ns[k]);
      ys[n] = log(st.cpu_seconds / (double)(st.steps > 0 ? st.steps : 1));
      yo[n] = log(st.cpu_seconds / o.orbits);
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
