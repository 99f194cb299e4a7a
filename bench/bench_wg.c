/* CPU seconds and steps per orbit of the Working Group's massive cases
 * (wg1-out-of-plane-massive, wg2-bowed-tether, wg3-impulse) at N node
 * beads, against the chain's
 * fastest mode: with a piece's stiffness k = EA / l and a bead's mass m
 * the top longitudinal mode of the chain is below 2 sqrt(k / m); h
 * omega_max, the mean step times it, says
 * whether a method follows that mode (h omega_max < 1, resolved) or steps
 * over it (A-stable methods only). Prints figures; no pass/fail.
 * usage: bench_wg [--beads N] [--rtol X] [--orbits X] [--integrators A,B,...] [CASE ...]
 *   defaults: 64 beads, rtol 1e-8, 1 orbit, the three massive cases, each
 *   with bdf, adams, erk and dirk */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tb_runner.h"

/* 2 sqrt(k / m) of the case's massive segment at its bead count: k = EA
 * over one piece's unstretched length, m = one bead's mass. */
static double chain_omega_max(const tb_case_spec *s)
{
  for (int k = 0; k < s->nsegments; k++) {
    const tb_case_segment *g = &s->segments[k];
    if (!(g->mass > 0) || g->beads < 1) continue;
    /* node beads: N beads, N + 1 pieces, the end beads' halves on the bodies */
    const double piece = g->length / (g->beads + 1), bead = g->mass / (g->beads + 1);
    return 2.0 * sqrt(g->EA / piece / bead);
  }
  return NAN;
}

int main(int argc, char **argv)
{
  int beads = 64;
  double rtol = 1e-8, orbits = 1;
  const char *cases[16], *integrators[8];
  int ncases = 0, nintegrators = 0;
  char list[128] = "bdf,adams,erk,dirk";
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--beads") && i + 1 < argc) beads = atoi(argv[++i]);
    else if (!strcmp(argv[i], "--rtol") && i + 1 < argc) rtol = atof(argv[++i]);
    else if (!strcmp(argv[i], "--orbits") && i + 1 < argc) orbits = atof(argv[++i]);
    else if (!strcmp(argv[i], "--integrators") && i + 1 < argc) snprintf(list, sizeof list, "%s", argv[++i]);
    else if (argv[i][0] != '-' && ncases < 16) cases[ncases++] = argv[i];
    else {
      fprintf(stderr, "usage: bench_wg [--beads N] [--rtol X] [--orbits X] [--integrators A,B,...] [CASE ...]\n");
      return 2;
    }
  }
  if (!ncases) {
    cases[ncases++] = "wg1-out-of-plane-massive";
    cases[ncases++] = "wg2-bowed-tether";
    cases[ncases++] = "wg3-impulse";
  }
  for (char *save = NULL, *tok = strtok_r(list, ",", &save); tok && nintegrators < 8; tok = strtok_r(NULL, ",", &save))
    integrators[nintegrators++] = tok;
  char path[] = "/tmp/bench-wg-XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) return perror("mkstemp"), 2;
  close(fd);
  printf("| case | N | integrator | rtol | steps per orbit | CPU s per orbit | mean step h, s | omega_max, rad/s | h omega_max |\n");
  printf("|---|---|---|---|---|---|---|---|---|\n");
  int status = 0;
  for (int c = 0; c < ncases; c++)
    for (int k = 0; k < nintegrators; k++) {
      tb_case *cs = tb_case_create();
      tb_runner *r = tb_runner_create();
      tb_run_stats st = {0};
      if (!cs || !r || tb_case_load(cs, cases[c]) || tb_case_set_beads(cs, beads) ||
          tb_case_set_run(cs, integrators[k], rtol, orbits * tb_case_get(cs)->run.period, NAN)) {
        fprintf(stderr, "%s\n", cs ? tb_case_error(cs) : "out of memory");
        status = 2;
      } else if (tb_runner_simulate(r, cs, path, &st)) {
        fprintf(stderr, "%s\n", tb_runner_error(r));
        status = 2;
      } else {
        const tb_case_spec *s = tb_case_get(cs);
        const double w = chain_omega_max(s), h = s->run.t_end / (double)st.steps;
        printf("| %s | %d | %s | %.0e | %.0f | %.2f | %.3g | %.3g | %.2f |\n", s->id, beads, integrators[k], rtol,
               (double)st.steps / orbits, st.cpu_seconds / orbits, h, w, h * w);
        fflush(stdout);
      }
      tb_runner_free(r);
      tb_case_free(cs);
    }
  remove(path);
  return status;
}
