/*
 * check_power - what each built-in check detects: the suite's own record of
 * each case, perturbed the way a wrong simulator would differ, and the
 * smallest error of each kind that makes the check fail (docs/cases.md,
 * "What the checks detect").
 *
 * Perturbations (size e):
 *   frequency       the clock runs fast by e: t -> t/(1+e) (every line's
 *                   frequency up by e; the case's run and sampling shrink with it)
 *   amplitude       the checked column scaled by 1+e
 *   velocity-drift  every body's velocity offset scaled by 1 + e t/t_end
 *   plane-offset    every body moved e L0 t/t_end along the orbit normal
 *   decay           the checked column's oscillation decays faster by e of the
 *                   expected rate
 *   mu              the case's mu (the physics checked against) scaled by 1+e,
 *                   the record's gravity metadata dropped
 *
 * usage: check_power [--controls] [CASE ...]
 *   default: the table of smallest detected errors (Markdown), every case;
 *   --controls: only each check's own negative control (its case file's
 *   `control:`): the unperturbed record must pass, the control must fail;
 *   exit 1 otherwise (the ctest test negative_controls).
 */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tb_runner.h"

typedef enum { FREQUENCY, AMPLITUDE, VELOCITY_DRIFT, PLANE_OFFSET, DECAY, MU, NKINDS } kind;
static const char *const kind_names[NKINDS] = {"frequency", "amplitude", "velocity-drift", "plane-offset", "decay", "mu"};

static kind kind_of(const char *name)
{
  for (int k = 0; k < NKINDS; k++)
    if (!strcmp(name, kind_names[k])) return (kind)k;
  return NKINDS;
}

/* The kinds a measure can see (the vocabulary's rule, tb_control_applies). */
static bool sees(tb_measure m, kind k)
{
  switch (k) {
  case FREQUENCY:
    return m == TB_MEASURE_FREQUENCY || m == TB_MEASURE_PEAK_TIME || m == TB_MEASURE_CROSSING_TIME ||
           m == TB_MEASURE_SLACK_INTERVALS;
  case AMPLITUDE:
    return m == TB_MEASURE_AMPLITUDE || m == TB_MEASURE_MAX_DEVIATION || m == TB_MEASURE_PEAK ||
           m == TB_MEASURE_MEAN_CHANGE || m == TB_MEASURE_MAX_CHANGE || m == TB_MEASURE_BAND_AMPLITUDE ||
           m == TB_MEASURE_MEAN || m == TB_MEASURE_SLOPE || m == TB_MEASURE_BAND_JUMP;
  case VELOCITY_DRIFT:
    return m == TB_MEASURE_ENERGY_DRIFT || m == TB_MEASURE_AXIAL_MOMENTUM_DRIFT || m == TB_MEASURE_JACOBI_DRIFT ||
           m == TB_MEASURE_ENERGY_INCREASE;
  case PLANE_OFFSET: return m == TB_MEASURE_MAX_OUT_OF_PLANE;
  case DECAY: return m == TB_MEASURE_DECAY_RATE;
  case MU: return true;
  default: return false;
  }
}

/* A copy of record t perturbed by e of kind k for check `ck` of case c,
 * and the case to check it against (a copy of c, possibly changed). */
static tb_table *perturb(const tb_table *t, const tb_case *c, const tb_check_spec *ck, kind k, double e, tb_case *cc)
{
  const tb_case_spec *s = tb_case_get(c);
  tb_case_copy(cc, c);
  const size_t rows = tb_table_rows(t), cols = tb_table_columns(t);
  const double *tt = tb_table_column(t, "t");
  tb_table *p = tb_table_create();
  double *buf = malloc(rows * sizeof *buf);
  if (!p || !buf) {
    free(buf);
    tb_table_free(p);
    return NULL;
  }
  double L0 = 0;
  if (k == PLANE_OFFSET && s->nbodies >= 2) {
    const char *q[3] = {"x", "y", "z"};
    char a[160], b[160];
    for (int j = 0; j < 3; j++) {
      snprintf(a, sizeof a, "%s.%s", s->bodies[0].name, q[j]);
      snprintf(b, sizeof b, "%s.%s", s->bodies[s->nbodies - 1].name, q[j]);
      const double d = tb_table_column(t, b)[0] - tb_table_column(t, a)[0];
      L0 += d * d;
    }
    L0 = sqrt(L0);
  }
  double mean = 0, decay = 0;
  if (k == DECAY) {
    const double *x = tb_table_column(t, ck->column);
    for (size_t i = 0; i < rows; i++) mean += x[i] / (double)rows;
    /* the expected decay rate, as the unperturbed check reports it */
    tb_verification *v = tb_verification_create();
    tb_verification_run(v, c, t);
    for (int i = 0; i < tb_verification_count(v); i++)
      if (!strcmp(tb_verification_result(v, i)->name, ck->name)) decay = tb_verification_result(v, i)->expected;
    tb_verification_free(v);
  }
  const double t_end = s->run.t_end;
  for (size_t j = 0; j < cols; j++) {
    const char *name = tb_table_column_name(t, j);
    const double *x = tb_table_column(t, name);
    memcpy(buf, x, rows * sizeof *buf);
    bool body_velocity = false, body_z = false;
    for (int b = 0; b < s->nbodies; b++) {
      const size_t n = strlen(s->bodies[b].name);
      if (!strncmp(name, s->bodies[b].name, n) && name[n] == '.') {
        body_velocity |= !strcmp(name + n, ".vx") || !strcmp(name + n, ".vy") || !strcmp(name + n, ".vz");
        body_z |= !strcmp(name + n, ".z");
      }
    }
    for (size_t i = 0; i < rows; i++) {
      switch (k) {
      case FREQUENCY:
        if (j == 0) buf[i] = tt[i] / (1 + e);
        break;
      case AMPLITUDE:
        if (!strcmp(name, ck->column)) buf[i] *= 1 + e;
        break;
      case VELOCITY_DRIFT:
        if (body_velocity) buf[i] *= 1 + e * tt[i] / t_end;
        break;
      case PLANE_OFFSET:
        if (body_z) buf[i] += e * L0 * tt[i] / t_end;
        break;
      case DECAY:
        if (!strcmp(name, ck->column)) buf[i] = mean + (x[i] - mean) * exp(-e * decay * tt[i]);
        break;
      default: break;
      }
    }
    if (tb_table_add_column(p, name, buf, rows)) {
      fprintf(stderr, "%s\n", tb_table_error(p));
      free(buf);
      tb_table_free(p);
      return NULL;
    }
  }
  free(buf);
  for (size_t m = 0; m < tb_table_meta_count(t); m++) {
    const char *key = tb_table_meta_key(t, m);
    const bool gravity = !strcmp(key, "mu") || !strcmp(key, "Re") || !strcmp(key, "J2") || !strcmp(key, "J3") ||
                         !strcmp(key, "J4") || !strncmp(key, "body.", 5);
    if (k == MU && gravity) continue;
    tb_table_set_meta(p, key, tb_table_meta(t, key));
  }
  if (k == FREQUENCY) tb_case_set_run(cc, NULL, NAN, t_end / (1 + e), s->run.dt_out / (1 + e));
  if (k == MU) {
    tb_gravity g = s->gravity;
    g.mu *= 1 + e;
    tb_case_set_gravity(cc, &g);
  }
  return p;
}

/* Whether check `ck` passes on record t perturbed by e of kind k: 1 pass,
 * 0 fail, -1 the record could not be checked. */
static int passes(const tb_table *t, const tb_case *c, const tb_check_spec *ck, kind k, double e, tb_runner *r)
{
  tb_case *cc = tb_case_create();
  tb_table *p = perturb(t, c, ck, k, e, cc);
  tb_verification *v = tb_verification_create();
  int result = -1;
  if (p && v) {
    tb_verification_set_linear_modes(v, tb_runner_provide_modes, r);
    if (tb_verification_run(v, cc, p) == TB_VERIFY_OK) {
      for (int i = 0; i < tb_verification_count(v); i++)
        if (!strcmp(tb_verification_result(v, i)->name, ck->name)) result = tb_verification_result(v, i)->passed;
    }
  }
  tb_verification_free(v);
  tb_table_free(p);
  tb_case_free(cc);
  return result;
}

/* The smallest |e| in [1e-14, 1] (to 2 digits) of kind k and the given
 * sign that fails ck; NAN when even 1 passes (or the record stops being
 * checkable first). Signs matter: a simulator already 0.9 tolerance off one
 * way needs 1.9 tolerances the other way to fail. */
static double smallest_detected(const tb_table *t, const tb_case *c, const tb_check_spec *ck, kind k, double sign,
                                tb_runner *r)
{
  double lo = NAN, hi = NAN;
  for (int d = -14; d <= 0; d++) {
    const double e = pow(10.0, d);
    if (sign < 0 && e >= 0.5) break; /* a clock or a mu cannot lose half of itself */
    const int p = passes(t, c, ck, k, sign * e, r);
    if (p == 0) {
      hi = e;
      break;
    }
    if (p < 0) return NAN;
    lo = e;
  }
  if (isnan(hi)) return NAN;
  if (isnan(lo)) return hi;
  while (hi / lo > 1.05) {
    const double mid = sqrt(lo * hi);
    if (passes(t, c, ck, k, sign * mid, r) == 0) hi = mid;
    else lo = mid;
  }
  return hi;
}

static int simulate(tb_runner *r, const tb_case *c, tb_table *t)
{
  char msg[1024];
  if (tb_runner_provide_record(c, t, r, msg, sizeof msg)) {
    fprintf(stderr, "%s\n", msg);
    return -1;
  }
  return 0;
}

int main(int argc, char **argv)
{
  bool controls = false;
  int first = 1;
  if (argc > 1 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
    printf("usage: check_power [--controls] [CASE ...]\n"
           "  Markdown table of the smallest error of each kind that each check of each\n"
           "  case (default: every built-in case) detects, found by perturbing the suite's\n"
           "  own record; --controls runs only each check's negative control (exit 1 if\n"
           "  a check fails unperturbed or passes its control).\n");
    return 0;
  }
  if (argc > 1 && !strcmp(argv[1], "--controls")) controls = true, first = 2;
  const int ncases = argc > first ? argc - first : tb_case_builtin_count();
  tb_runner *r = tb_runner_create();
  int bad = 0;
  if (!controls)
    printf("| case | check | measure | tolerance | error kind | smallest error detected (+ and -) | its control |\n"
           "|---|---|---|---|---|---|---|\n");
  for (int i = 0; i < ncases; i++) {
    const char *id = argc > first ? argv[first + i] : tb_case_builtin_id(i);
    tb_case *c = tb_case_create();
    tb_table *t = tb_table_create();
    if (tb_case_load(c, id)) {
      fprintf(stderr, "%s\n", tb_case_error(c));
      return 2;
    }
    if (simulate(r, c, t)) return 2;
    const tb_case_spec *s = tb_case_get(c);
    for (int q = 0; q < s->nchecks; q++) {
      const tb_check_spec *ck = &s->checks[q];
      const kind ctl = kind_of(ck->control_kind);
      if (controls) {
        const int base = passes(t, c, ck, MU, 0.0, r);
        const int ctrl = ctl < NKINDS ? passes(t, c, ck, ctl, ck->control_size, r) : -2;
        const bool ok = base == 1 && ctrl == 0;
        printf("%-30s %-24s unperturbed %-6s control %s %g: %s\n", s->id, ck->name, base == 1 ? "passes" : "FAILS",
               ctl < NKINDS ? kind_names[ctl] : "(none)", ck->control_size,
               ctrl == 0 ? "fails (caught)" : ctrl == 1 ? "PASSES (not caught)" : ctrl == -2 ? "MISSING" : "unreadable");
        bad += !ok;
        continue;
      }
      for (int k = 0; k < NKINDS; k++) {
        if (!sees(ck->measure, (kind)k)) continue;
        /* A reference output is data, not a function of the case's mu: a
         * simulator with a wrong mu is a wrong record, which the amplitude
         * row measures; changing the case's mu changes nothing checked. */
        if (k == MU && !strcmp(ck->expected, "reference")) continue;
        const double e = smallest_detected(t, c, ck, (kind)k, 1.0, r);
        const bool both = k == FREQUENCY || k == AMPLITUDE || k == MU;
        const double em = both ? smallest_detected(t, c, ck, (kind)k, -1.0, r) : NAN;
        char found[64], control[48] = "", up[24], down[24];
        snprintf(up, sizeof up, isnan(e) ? "not below 1" : "%.2g", e);
        snprintf(down, sizeof down, isnan(em) ? "not below 0.5" : "%.2g", em);
        if (both) snprintf(found, sizeof found, "+%s / -%s", up, down);
        else snprintf(found, sizeof found, "%s", up);
        if ((int)ctl == k) snprintf(control, sizeof control, "%g %s", ck->control_size,
                                    !isnan(e) && e <= ck->control_size ? "(caught)" : "(NOT caught)");
        printf("| %s | %s | %s | %g | %s | %s | %s |\n", s->id, ck->name, tb_measure_name(ck->measure), ck->tolerance,
               kind_names[k], found, control);
        fflush(stdout);
      }
    }
    tb_table_free(t);
    tb_case_free(c);
  }
  tb_runner_free(r);
  if (controls) printf("negative controls: %s\n", bad ? "FAILED" : "every check passes unperturbed and fails its control");
  return bad ? 1 : 0;
}
