/*
 * runner.c - a case (tetherbench::verify) as a system of the suite's
 * simulator (tetherbench::simulator), run, linearised, and handed back to
 * the engine.
 */
#include "tb_runner.h"

#include "runner_impl.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#define DEFAULT_OUTPUT_LIMIT (1024.0 * 1024.0 * 1024.0)

/* Where each of the simulator's bodies and segments comes from in the case,
 * so that its messages can name the case file's line. */
typedef struct {
  int body_of[TB_CASE_MAX_BODIES * (TB_CASE_MAX_BEADS + 2)];
  int segment_of[TB_CASE_MAX_BODIES * (TB_CASE_MAX_BEADS + 2)];
} origin_map;

struct tb_runner {
  /* room for a case source and two output paths of up to PATH_MAX each
   * (a rename's message), so that the OS reason at the end survives */
  char error[3 * 4096 + 512];
  tb_progress_fn progress;
  void *progress_user;
  double output_limit;
  int max_order;           /* tb_run_options.max_order for every run; 0: the method's own */
  bool time_split;         /* tb_runner_set_time_split */
  int dirk_stages;         /* tb_runner_set_dirk_stages: 0 (8) or 7 */
  origin_map *origin;
};

__attribute__((format(printf, 3, 4))) static int rfail(tb_runner *r, int status, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(r->error, sizeof r->error, fmt, ap);
  va_end(ap);
  return status;
}

const char *tb_runner_strerror(int status)
{
  switch (status) {
  case TB_RUNNER_OK: return "success";
  case TB_RUNNER_EINVAL: return "invalid argument";
  case TB_RUNNER_ECASE: return "the case cannot be simulated as written";
  case TB_RUNNER_ESIM: return "the simulation failed";
  case TB_RUNNER_EIO: return "the output cannot be written";
  case TB_RUNNER_ELIMIT: return "the output would exceed the size limit";
  case TB_RUNNER_ESTOPPED: return "the run was stopped";
  case TB_RUNNER_ENOMEM: return "out of memory";
  default: return "not a status of the tetherbench runner";
  }
}

tb_runner *tb_runner_create(void)
{
  tb_runner *r = calloc(1, sizeof *r);
  if (!r) return NULL;
  r->origin = malloc(sizeof *r->origin);
  if (!r->origin) {
    free(r);
    return NULL;
  }
  r->output_limit = DEFAULT_OUTPUT_LIMIT;
  return r;
}

void tb_runner_free(tb_runner *r)
{
  if (!r) return;
  free(r->origin);
  free(r);
}

const char *tb_runner_error(const tb_runner *r) { return r ? r->error : "no runner (NULL)"; }

int tb_runner_set_progress(tb_runner *r, tb_progress_fn fn, void *user)
{
  if (!r) return TB_RUNNER_EINVAL;
  r->progress = fn;
  r->progress_user = user;
  return TB_RUNNER_OK;
}

int tb_runner_set_output_limit(tb_runner *r, double bytes)
{
  if (!r) return TB_RUNNER_EINVAL;
  if (!(bytes >= 0)) return rfail(r, TB_RUNNER_EINVAL, "output limit: %g bytes is not >= 0", bytes);
  r->output_limit = bytes;
  return TB_RUNNER_OK;
}

int tb_runner_set_max_order(tb_runner *r, int max_order)
{
  if (!r) return TB_RUNNER_EINVAL;
  if (max_order < 0 || max_order > 12)
    return rfail(r, TB_RUNNER_EINVAL, "max order: %d is not in 0 .. 12", max_order);
  r->max_order = max_order;
  return TB_RUNNER_OK;
}

int tb_runner_set_time_split(tb_runner *r, int on)
{
  if (!r) return TB_RUNNER_EINVAL;
  r->time_split = on != 0;
  return TB_RUNNER_OK;
}

int tb_runner_set_dirk_stages(tb_runner *r, int stages)
{
  if (!r) return TB_RUNNER_EINVAL;
  if (stages != 0 && stages != 7 && stages != 8) return rfail(r, TB_RUNNER_EINVAL, "dirk stages: %d is not 7 or 8", stages);
  r->dirk_stages = stages;
  return TB_RUNNER_OK;
}

/* ---- the case as a system ---- */

/* Lumped mass of case body i: node-based segments put half a piece's mass
 * into each end body. */
static double lumped_mass(const tb_case_spec *c, int i)
{
  double m = c->bodies[i].mass;
  for (int k = i - 1; k <= i; k++)
    if (k >= 0 && k < c->nsegments && c->segments[k].mass > 0 &&
        c->segments[k].discretisation == TB_DISCRETISATION_NODE)
      m += 0.5 * c->segments[k].mass / (c->segments[k].beads + 1);
  return m;
}

/*
 * A massive segment of N beads (docs/cases.md, "Modal frequencies of massive
 * tethers"). Between end bodies: node-based, N beads at the interior nodes of
 * N + 1 equal pieces (end half-masses lumped into the bodies); cell-centred,
 * N equal beads at the centres of N cells, half cells to the bodies. Free
 * ends (no bodies): node-based, N beads at the nodes of N - 1 pieces with
 * half-mass end beads; cell-centred, N equal beads, N - 1 pieces. Adds the
 * beads and the pieces between them after body `prev` (-1: none); returns
 * the last bead, or a negative status.
 */
static int add_beads(tb_runner *r, tb_system *sys, const tb_case_spec *c, int k, int prev, bool free_ends, int *piece)
{
  const tb_case_segment *s = &c->segments[k];
  const int N = s->beads;
  const bool node = s->discretisation == TB_DISCRETISATION_NODE;
  char name[2 * TB_NAME_MAX + 16];
  for (int b = 1; b <= N; b++) {
    double m, len;
    if (free_ends) {
      m = node ? s->mass / (N - 1) * ((b == 1 || b == N) ? 0.5 : 1.0) : s->mass / N;
      len = node ? s->length / (N - 1) : s->length / N;
    } else {
      m = node ? s->mass / (N + 1) : s->mass / N;
      len = node ? s->length / (N + 1) : (b == 1 ? 0.5 : 1.0) * s->length / N;
    }
    snprintf(name, sizeof name, "%s.b%d", s->name, b);
    r->origin->body_of[tb_system_body_count(sys)] = -1 - k; /* a bead of segment k (set first: a refusal names it) */
    const int idx = tb_system_add_body(sys, name, m);
    if (idx < 0) return idx;
    if (prev >= 0) {
      snprintf(name, sizeof name, "%s.s%d", s->name, ++*piece);
      r->origin->segment_of[tb_system_segment_count(sys)] = k;
      const int st = tb_system_add_segment(sys, name, prev, len, s->EA, s->damping);
      if (st < 0) return st;
    }
    prev = idx;
  }
  return prev;
}

/* The simulator's message, placed at the case line it is about. */
static int sim_fail(tb_runner *r, const tb_case_spec *c, tb_system *sys, int status)
{
  const int max = TB_CASE_MAX_BODIES * (TB_CASE_MAX_BEADS + 2);
  int b = tb_system_error_body(sys), s = tb_system_error_segment(sys);
  if (b >= max || b > tb_system_body_count(sys)) b = -1;
  if (s >= max || s > tb_system_segment_count(sys)) s = -1;
  int line = 1;
  char field[64] = "case";
  if (b >= 0) {
    const int o = r->origin->body_of[b];
    if (o >= 0) line = c->bodies[o].line, snprintf(field, sizeof field, "bodies[%d]", o);
    else line = c->segments[-1 - o].line, snprintf(field, sizeof field, "tether[%d]", -1 - o);
  } else if (s >= 0) {
    const int o = r->origin->segment_of[s];
    line = c->segments[o].line;
    snprintf(field, sizeof field, "tether[%d]", o);
  } else if (status == TB_SIM_EEQUILIBRIUM || status == TB_SIM_EINVAL) {
    line = c->initial_line > 1 ? c->initial_line : c->orbit_line;
    snprintf(field, sizeof field, "%s", c->initial_line > 1 ? "initial" : "orbit");
  }
  const int rs = status == TB_SIM_ENOMEM ? TB_RUNNER_ENOMEM : TB_RUNNER_ECASE;
  return rfail(r, rs, "%s:%d: %s: %s", c->source, line, field, tb_system_error(sys));
}

static int integrator_of(tb_runner *r, const tb_case_spec *c, tb_integrator *out)
{
  const int i = tb_integrator_parse(c->run.integrator);
  if (i < 0) {
    if (c->integrator_line > 0)
      return rfail(r, TB_RUNNER_ECASE, "%s:%d: run.integrator: '%s' is not one of %s", c->source,
                   c->integrator_line, c->run.integrator, TB_INTEGRATOR_NAMES);
    return rfail(r, TB_RUNNER_EINVAL, "integrator: '%s' is not one of %s", c->run.integrator, TB_INTEGRATOR_NAMES);
  }
  *out = (tb_integrator)i;
  return 0;
}

int tb_runner_build(tb_runner *r, const tb_case *cs, tb_system **out)
{
  if (!r) return TB_RUNNER_EINVAL;
  if (out) *out = NULL;
  const tb_case_spec *c = tb_case_get(cs);
  if (!c || !out) return rfail(r, TB_RUNNER_EINVAL, "tb_runner_build: no case or no output pointer");
  tb_system *sys = tb_system_create();
  if (!sys) return rfail(r, TB_RUNNER_ENOMEM, "%s: out of memory", c->source);
  const tb_orbit orbit = {c->radius, c->eccentricity, c->inclination};
  const tb_attitude a = {c->initial.theta, c->initial.phi, c->initial.theta_rate, c->initial.phi_rate,
                         c->initial.stretch, c->initial.unstretched};
  int status = tb_system_set_id(sys, c->id);
  if (!status) status = tb_system_set_gravity(sys, &c->gravity);
  if (!status) status = tb_system_set_orbit(sys, &orbit);
  if (!status) status = tb_system_set_attitude(sys, &a);
  for (int k = 0; !status && k < c->initial.nrings; k++) {
    static const tb_ring_direction dir[] = {TB_RING_LONGITUDINAL, TB_RING_LONGITUDINAL, TB_RING_IN_PLANE,
                                            TB_RING_OUT_OF_PLANE};
    status = tb_system_set_ring(sys, dir[c->initial.rings[k].direction], c->initial.rings[k].terms,
                                c->initial.rings[k].coeffs);
  }

  int piece = 0;
  if (!status && c->nbodies == 0) {
    const int last = add_beads(r, sys, c, 0, -1, true, &piece);
    if (last < 0) status = last;
  }
  /* The chain in order: body, the beads of the segment above it, body, ... */
  int prev = -1, impulse_index = -1;
  for (int i = 0; !status && i < c->nbodies; i++) {
    const int kb = i - 1;
    const tb_case_segment *below = i > 0 ? &c->segments[kb] : NULL;
    piece = 0;
    if (below && below->mass > 0) {
      prev = add_beads(r, sys, c, kb, prev, false, &piece);
      if (prev < 0) {
        status = prev;
        break;
      }
    }
    r->origin->body_of[tb_system_body_count(sys)] = i;
    const int idx = tb_system_add_body(sys, c->bodies[i].name, lumped_mass(c, i));
    if (idx < 0) {
      status = idx;
      break;
    }
    if (below) {
      char name[2 * TB_NAME_MAX + 16];
      double len = below->length;
      if (below->mass > 0) {
        const bool node = below->discretisation == TB_DISCRETISATION_NODE;
        len = node ? below->length / (below->beads + 1) : 0.5 * below->length / below->beads;
        snprintf(name, sizeof name, "%s.s%d", below->name, piece + 1);
      } else {
        snprintf(name, sizeof name, "%s", below->name);
      }
      r->origin->segment_of[tb_system_segment_count(sys)] = kb;
      const int st = tb_system_add_segment(sys, name, prev, len, below->EA, below->damping);
      if (st < 0) status = st;
      else if (below->damper_stiffness > 0) /* massless (case.c) */
        status = below->damper_series
                   ? tb_system_set_series_damper(sys, st, below->damper_stiffness, below->damper_dashpot)
                   : tb_system_set_damper(sys, st, below->damper_stiffness, below->damper_dashpot);
    }
    if (i == c->initial.impulse_body) impulse_index = idx;
    prev = idx;
  }
  if (!status && impulse_index >= 0) status = tb_system_set_impulse(sys, impulse_index, c->initial.impulse);
  if (!status && c->crawl.active) {
    /* Case segment k is the simulator's segments first[k] .. last[k] (one
     * when massless). A massive segment's beads stay at their material
     * coordinates: only its piece next to the crawler crawls (the lengthening
     * segment's and the shortening one's on the crawler's side), and a
     * balancing segment's next to the body above it (docs/elevator-scenarios.md). */
    const int ns = tb_system_segment_count(sys);
    const int kl = c->crawl.lengthens, ksh = c->crawl.shortens, kb = c->crawl.balances;
    int first[3] = {-1, -1, -1}, last[3] = {-1, -1, -1};
    const int ks[3] = {kl, ksh, kb};
    for (int j = 0; j < 3; j++)
      for (int q = 0; ks[j] >= 0 && q < ns; q++)
        if (r->origin->segment_of[q] == ks[j]) {
          if (first[j] < 0) first[j] = q;
          last[j] = q;
        }
    /* lengthens below shortens: the crawler is the top of one and the bottom of the other */
    const bool up = kl >= 0 && ksh >= 0 && kl < ksh;
    const int sim[3] = {kl < 0 ? -1 : up ? last[0] : first[0], ksh < 0 ? -1 : up ? first[1] : last[1], last[2]};
    status = tb_system_set_crawl_pass_gap(sys, c->crawl.pass_gap);
    if (!status) status = tb_system_set_crawl(sys, sim[0], sim[1], &c->crawl.law, c->crawl.start);
    if (!status && kb >= 0) status = tb_system_set_crawl_balance(sys, sim[2], c->crawl.balance_factor);
    if (!status && c->crawl.feedback_body >= 0) {
      int held = -1; /* the case's body among the simulator's */
      for (int q = 0; q < tb_system_body_count(sys); q++)
        if (r->origin->body_of[q] == c->crawl.feedback_body) held = q;
      status = tb_system_set_crawl_feedback(sys, sim[2], held, c->crawl.feedback_gain, c->crawl.feedback_lead,
                                            c->crawl.feedback_lag);
    }
    for (int j = 0; !status && j < 3; j++)
      if (ks[j] >= 0 && last[j] > first[j])
        status = tb_system_set_crawl_tether(sys, sim[j], first[j], last[j], c->segments[ks[j]].name);
  }
  if (!status && c->environment.active) {
    const tb_environment env = {.drag = c->environment.drag,
                                .density = c->environment.density,
                                .altitude = c->environment.altitude,
                                .scale_height = c->environment.scale_height,
                                .harris_priester = c->environment.harris_priester,
                                .hp_exponent = c->environment.hp_exponent,
                                .earth_rate = c->environment.earth_rate,
                                .tether_cd = c->environment.tether_cd,
                                .tether_diameter = c->environment.tether_diameter,
                                .thermal = c->environment.thermal,
                                .tether_density = c->environment.tether_density,
                                .heat_capacity = c->environment.heat_capacity,
                                .absorptivity = c->environment.absorptivity,
                                .emissivity = c->environment.emissivity,
                                .expansion = c->environment.expansion,
                                .temperature0 = c->environment.temperature0,
                                .solar_constant = c->environment.solar_constant,
                                .earth_ir = c->environment.earth_ir,
                                .albedo = c->environment.albedo,
                                .epoch_jd = c->environment.epoch_jd,
                                .raan = c->environment.raan};
    status = tb_system_set_environment(sys, &env);
    /* the case's bodies: every simulator body of that name (beads have none) */
    for (int q = 0; !status && env.drag && q < tb_system_body_count(sys); q++) {
      const int i = r->origin->body_of[q];
      if (i >= 0 && c->bodies[i].cd > 0) status = tb_system_set_body_drag(sys, q, c->bodies[i].cd, c->bodies[i].area);
    }
  }
  if (!status) status = tb_system_prepare(sys);
  if (status) {
    const int rs = sim_fail(r, c, sys, status);
    tb_system_free(sys);
    return rs;
  }
  *out = sys;
  return TB_RUNNER_OK;
}

int tb_runner_fix_integrator(tb_runner *r, tb_case *c, char *picked, size_t length)
{
  if (!r) return TB_RUNNER_EINVAL;
  const tb_case_spec *s = tb_case_get(c);
  if (!s) return rfail(r, TB_RUNNER_EINVAL, "tb_runner_fix_integrator: no case");
  if (strcmp(s->run.integrator, "auto")) {
    if (picked && length) snprintf(picked, length, "%s", s->run.integrator);
    return TB_RUNNER_OK;
  }
  tb_system *sys = NULL;
  int status = tb_runner_build(r, c, &sys);
  if (status) return status;
  const char *name = tb_integrator_name(tb_system_choose_integrator(sys, s->run.rtol, s->run.t_end, s->run.dt_out));
  tb_system_free(sys);
  if (tb_case_set_run(c, name, NAN, NAN, NAN))
    return rfail(r, TB_RUNNER_EINVAL, "%s: %s", s->id, tb_case_error(c));
  if (picked && length) snprintf(picked, length, "%s", name);
  return TB_RUNNER_OK;
}

int tb_runner_simulate(tb_runner *r, const tb_case *cs, const char *csv_path, tb_run_stats *stats)
{
  if (!r) return TB_RUNNER_EINVAL;
  const tb_case_spec *c = tb_case_get(cs);
  if (!c || !csv_path) return rfail(r, TB_RUNNER_EINVAL, "tb_runner_simulate: no case or no output path");
  /* not a case problem: the simulator's EINVAL would be placed on a case line */
  if (!*csv_path) return rfail(r, TB_RUNNER_EIO, "the output path is empty");
  tb_run_options o = {TB_INTEGRATOR_BDF, c->run.rtol, c->run.t_end, c->run.dt_out, r->max_order};
  int status = integrator_of(r, c, &o.integrator);
  if (status) return status;
  /* the runner's setting, not the case's: said before anything is built */
  const int top = tb_integrator_max_order(o.integrator);
  if (o.max_order > top && top)
    return rfail(r, TB_RUNNER_EINVAL, "max order %d: %s takes 1 to %d", o.max_order, tb_integrator_name(o.integrator),
                 top);
  if (o.max_order > top)
    return rfail(r, TB_RUNNER_EINVAL, "max order %d: %s", o.max_order,
                 o.integrator == TB_INTEGRATOR_AUTO ? "auto chooses the method and its order (give bdf or adams)"
                                                    : "only bdf and adams take a max order");
  tb_system *sys;
  if ((status = tb_runner_build(r, cs, &sys))) return status;
  long rows;
  double bytes;
  if (tb_system_output_size(sys, &o, &rows, &bytes) == TB_SIM_OK && r->output_limit > 0 && bytes > r->output_limit) {
    tb_system_free(sys);
    /* about the run's settings and the limit, not a line of the case file */
    return rfail(r, TB_RUNNER_ELIMIT, "the output would be %.3g MB (%ld rows every %g s over %g s): above the limit of %.4g MB",
                 bytes / 1e6, rows, o.dt_out, o.t_end, r->output_limit / 1e6);
  }
  tb_system_set_time_split(sys, r->time_split);
  tb_system_set_dirk_stages(sys, r->dirk_stages);
  const int s = tb_system_run(sys, &o, csv_path, r->progress, r->progress_user, stats);
  if (s != TB_SIM_OK) {
    status = s == TB_SIM_EIO       ? TB_RUNNER_EIO
             : s == TB_SIM_ESTOPPED ? TB_RUNNER_ESTOPPED
             : s == TB_SIM_ENOMEM   ? TB_RUNNER_ENOMEM
             : s == TB_SIM_EINTEGRATE ? TB_RUNNER_ESIM
                                      : TB_RUNNER_ECASE;
    if (status == TB_RUNNER_ECASE) sim_fail(r, c, sys, s);
    /* the output file's own problem: its message names the path, the case file is not at fault */
    else if (status == TB_RUNNER_EIO) rfail(r, status, "%s", tb_system_error(sys));
    else rfail(r, status, "%s: %s", c->source, tb_system_error(sys));
  }
  tb_system_free(sys);
  return status;
}

int tb_runner_linear_modes(tb_runner *r, const tb_case *cs, int max_modes, double *omega)
{
  if (!r) return TB_RUNNER_EINVAL;
  const tb_case_spec *c = tb_case_get(cs);
  if (!c || (max_modes > 0 && !omega)) return rfail(r, TB_RUNNER_EINVAL, "tb_runner_linear_modes: bad arguments");
  tb_system *sys;
  int status = tb_runner_build(r, cs, &sys);
  if (status) return status;
  const int n = tb_system_linear_modes(sys, max_modes, omega);
  if (n < 0) status = rfail(r, n == TB_SIM_ENOMEM ? TB_RUNNER_ENOMEM : TB_RUNNER_ECASE, "%s: %s", c->source,
                            tb_system_error(sys));
  tb_system_free(sys);
  return n < 0 ? status : n;
}

int tb_runner_provide_modes(const tb_case *c, int max_modes, double *omega, void *runner, char *message, size_t length)
{
  tb_runner *r = runner;
  const int n = tb_runner_linear_modes(r, c, max_modes, omega);
  if (n < 0 && message && length) snprintf(message, length, "%s", tb_runner_error(r));
  return n;
}

/* A temporary file for a run (its path into path). */
static int temp_csv(tb_runner *r, char *path, size_t n)
{
  const char *dir = getenv("TMPDIR");
  snprintf(path, n, "%s/tetherbench-XXXXXX", dir && *dir ? dir : "/tmp");
  const int fd = mkstemp(path);
  if (fd < 0) return rfail(r, TB_RUNNER_EIO, "%s: cannot create a temporary file: %s", path, strerror(errno));
  close(fd);
  return TB_RUNNER_OK;
}

int tb_runner_provide_record(const tb_case *c, tb_table *out, void *runner, char *message, size_t length)
{
  tb_runner *r = runner;
  char path[4096];
  int status = temp_csv(r, path, sizeof path);
  if (status) {
    if (message && length) snprintf(message, length, "%s", tb_runner_error(r));
    return status;
  }
  status = tb_runner_simulate(r, c, path, NULL);
  if (status) {
    if (message && length) snprintf(message, length, "%s", tb_runner_error(r));
  } else if (tb_table_load(out, path) != TB_COMPARE_OK) {
    if (message && length) snprintf(message, length, "%s", tb_table_error(out));
    status = TB_RUNNER_EIO;
  }
  remove(path);
  return status;
}

/* ---- reference outputs ---- */

/* Largest |a - b| over rows / largest |a|. */
static double relative_difference(const double *a, const double *b, size_t rows)
{
  double d = 0, m = 0;
  for (size_t i = 0; i < rows; i++) {
    d = fmax(d, fabs(a[i] - b[i]));
    m = fmax(m, fabs(a[i]));
  }
  return m > 0 ? d / m : d;
}

/* A continuum reference's own metadata (NULL for the bead model's). */
typedef struct {
  const double *orders, *order_errors; /* per column: the observed order in beads and its standard error */
} continuum_meta;

static int write_reference(tb_runner *r, const tb_case_spec *s, const char *integrator, const tb_table *fine,
                           const char *const *columns, int ncolumns, const double *errors, double coarse_rtol,
                           const continuum_meta *cm, const char *path)
{
  /* the uniform writer (tb_table_write: atomic, regular files only) on a
   * table of the fine run's t and reference columns, with the metadata */
  tb_table *out = tb_table_create();
  if (!out) return rfail(r, TB_RUNNER_ENOMEM, "out of memory");
  char value[64], key[2 * TB_NAME_MAX + 32];
  const size_t rows = tb_table_rows(fine);
  int st = tb_table_add_column(out, "t", tb_table_column(fine, "t"), rows);
  for (int k = 0; !st && k < ncolumns; k++) st = tb_table_add_column(out, columns[k], tb_table_column(fine, columns[k]), rows);
  if (!st) st = tb_table_set_meta(out, "case", s->id);
  if (!st) st = tb_table_set_meta(out, "generator", "tetherbench " TB_VERSION_STRING);
  if (!st) st = tb_table_set_meta(out, "reference.integrator", integrator);
  snprintf(value, sizeof value, "%.17g", s->run.rtol);
  if (!st) st = tb_table_set_meta(out, "reference.rtol", value);
  snprintf(value, sizeof value, "%.17g", coarse_rtol);
  if (!st) st = tb_table_set_meta(out, "reference.compared_rtol", value);
  char regenerate[2 * sizeof s->id + 64];
  snprintf(regenerate, sizeof regenerate, "tetherbench reference %s -o reference/%s/reference.csv", s->id, s->id);
  if (!st) st = tb_table_set_meta(out, "regenerate", regenerate);
  if (cm) {
    if (!st) st = tb_table_set_meta(out, "reference.model", "continuum");
    int n = 0;
    for (int i = 0; i < s->reference.nbeads; i++)
      n += snprintf(value + n, sizeof value - (size_t)n, "%s%d", i ? "," : "", s->reference.beads[i]);
    if (!st) st = tb_table_set_meta(out, "reference.beads", value);
  }
  for (int k = 0; !st && k < ncolumns; k++) {
    snprintf(key, sizeof key, "error_estimate.%s", columns[k]);
    snprintf(value, sizeof value, "%.3g", errors[k]);
    st = tb_table_set_meta(out, key, value);
    if (cm && !st) {
      snprintf(key, sizeof key, "observed_order.%s", columns[k]);
      if (isnan(cm->order_errors[k])) snprintf(value, sizeof value, "%.3f", cm->orders[k]);
      else snprintf(value, sizeof value, "%.3f +- %.3f", cm->orders[k], cm->order_errors[k]);
      st = tb_table_set_meta(out, key, value);
    }
  }
  if (!st) st = tb_table_write(out, path);
  const int status = st ? rfail(r, TB_RUNNER_EIO, "%s", tb_table_error(out)) : TB_RUNNER_OK;
  tb_table_free(out);
  return status;
}

/* A run of a copy of case c at `beads` (every massive segment; 0: as it
 * is), bdf where c names auto, at rtol (NAN: the case's), loaded into out. */
static int reference_run(tb_runner *r, const tb_case *c, int beads, double rtol, tb_table *out, tb_run_stats *st)
{
  tb_case *copy = tb_case_create();
  if (!copy || tb_case_copy(copy, c)) {
    tb_case_free(copy);
    return rfail(r, TB_RUNNER_ENOMEM, "out of memory");
  }
  const bool by_auto = !strcmp(tb_case_get(copy)->run.integrator, "auto");
  int status = TB_RUNNER_OK;
  if ((beads > 0 && tb_case_set_beads(copy, beads)) || tb_case_set_run(copy, by_auto ? "bdf" : NULL, rtol, NAN, NAN))
    status = rfail(r, TB_RUNNER_EINVAL, "%s", tb_case_error(copy));
  char path[4096];
  if (!status) status = temp_csv(r, path, sizeof path);
  if (!status) {
    status = tb_runner_simulate(r, copy, path, st);
    if (!status && tb_table_load(out, path)) status = rfail(r, TB_RUNNER_EIO, "%s", tb_table_error(out));
    remove(path);
  }
  tb_case_free(copy);
  return status;
}

/* The continuum reference (reference/README.md): the finest bead count's
 * run, each column's error the Richardson estimate of that run's departure
 * from the continuum, d / ((N_f / N_p)^(p - s) - 1) from the finest
 * difference d with the observed order p less its standard error s (p alone
 * from three counts), plus its rtol error (the run against one at 10 rtol). */
static int continuum_reference(tb_runner *r, tb_case *c, const char *path, const char *const *columns, int ncolumns,
                               double *err)
{
  const tb_case_spec *s = tb_case_get(c);
  const int n = s->reference.nbeads;
  tb_table *runs[4] = {NULL}, *coarse = tb_table_create();
  tb_run_stats st = {0};
  const double coarse_rtol = fmin(10 * s->run.rtol, 1e-2);
  int status = coarse ? TB_RUNNER_OK : rfail(r, TB_RUNNER_ENOMEM, "out of memory");
  for (int i = 0; i < n && !status; i++) {
    if (!(runs[i] = tb_table_create())) status = rfail(r, TB_RUNNER_ENOMEM, "out of memory");
    else status = reference_run(r, c, s->reference.beads[i], NAN, runs[i], &st);
  }
  if (!status) status = reference_run(r, c, s->reference.beads[n - 1], coarse_rtol, coarse, NULL);
  double orders[TB_CASE_MAX_CHECKS], order_errors[TB_CASE_MAX_CHECKS];
  for (int k = 0; k < ncolumns && !status; k++) {
    double N[4], d[3], amp = 0;
    const double *fine = tb_table_column(runs[n - 1], columns[k]), *cc = tb_table_column(coarse, columns[k]);
    const size_t rows = tb_table_rows(runs[n - 1]);
    for (int i = 0; i < n && !status; i++) {
      N[i] = s->reference.beads[i];
      if (!tb_table_column(runs[i], columns[k]) || tb_table_rows(runs[i]) != rows)
        status = rfail(r, TB_RUNNER_EINVAL, "%s: the records at %d beads have no column %s, or other rows", s->source,
                       s->reference.beads[i], columns[k]);
    }
    if (status || !cc || tb_table_rows(coarse) != rows) {
      if (!status) status = rfail(r, TB_RUNNER_EINVAL, "%s: the record has no column %s", s->source, columns[k]);
      break;
    }
    for (int i = 0; i + 1 < n; i++) {
      const double *a = tb_table_column(runs[i], columns[k]), *b = tb_table_column(runs[i + 1], columns[k]);
      d[i] = 0;
      for (size_t j = 0; j < rows; j++) d[i] = fmax(d[i], fabs(b[j] - a[j]));
    }
    for (size_t j = 0; j < rows; j++) amp = fmax(amp, fabs(fine[j]));
    tb_convergence fit;
    if (tb_convergence_fit_differences(N, d, n, &fit) != TB_COMPARE_OK || !(fit.order > 0) || isinf(fit.order)) {
      status = rfail(r, TB_RUNNER_EINVAL, "%s: %s does not converge in beads over %d .. %d (%s)", s->source, columns[k],
                     s->reference.beads[0], s->reference.beads[n - 1], fit.message[0] ? fit.message : "order <= 0");
      break;
    }
    const double p = isnan(fit.order_stderr) ? fit.order : fit.order - fit.order_stderr;
    const double beads_error = p > 0 ? d[n - 2] / (pow(N[n - 1] / N[n - 2], p) - 1.0) : INFINITY;
    orders[k] = fit.order, order_errors[k] = fit.order_stderr;
    err[k] = (amp > 0 ? beads_error / amp : beads_error) + relative_difference(fine, cc, rows);
  }
  const continuum_meta cm = {orders, order_errors};
  if (!status)
    status = write_reference(r, s, tb_integrator_name(st.integrator), runs[n - 1], columns, ncolumns, err, coarse_rtol,
                             &cm, path);
  for (int i = 0; i < n; i++) tb_table_free(runs[i]);
  tb_table_free(coarse);
  return status;
}

int tb_runner_reference(tb_runner *r, tb_case *c, const char *path, double *errors, int max_columns)
{
  if (!r) return TB_RUNNER_EINVAL;
  const tb_case_spec *s = tb_case_get(c);
  if (!s || !path) return rfail(r, TB_RUNNER_EINVAL, "tb_runner_reference: no case or no path");
  const char *columns[TB_CASE_MAX_CHECKS];
  int ncolumns = 0;
  for (int k = 0; k < s->nchecks; k++) {
    if (strcmp(s->checks[k].expected, "reference")) continue;
    bool seen = false;
    for (int j = 0; j < ncolumns; j++) seen |= !strcmp(columns[j], s->checks[k].column);
    if (!seen) columns[ncolumns++] = s->checks[k].column;
  }
  if (!ncolumns) return rfail(r, TB_RUNNER_EINVAL, "%s: no check compares with the reference (expected: reference)", s->source);
  if (s->reference.continuum) {
    double err[TB_CASE_MAX_CHECKS];
    const int status = continuum_reference(r, c, path, columns, ncolumns, err);
    for (int k = 0; k < ncolumns && k < max_columns && errors && !status; k++) errors[k] = err[k];
    return status ? status : ncolumns;
  }
  char fine_path[4096], coarse_path[4096];
  int status = temp_csv(r, fine_path, sizeof fine_path);
  if (status) return status;
  if ((status = temp_csv(r, coarse_path, sizeof coarse_path))) {
    remove(fine_path);
    return status;
  }
  const double rtol = s->run.rtol, coarse_rtol = fmin(10 * rtol, 1e-2);
  tb_table *fine = tb_table_create(), *coarse = tb_table_create();
  if (!fine || !coarse) status = rfail(r, TB_RUNNER_ENOMEM, "out of memory");
  /* auto's choice follows the start and the rtol; the error estimate rests
   * on BDF's error falling about as rtol (reference/README.md), so a case
   * that leaves the method to auto has its reference made with bdf */
  const bool by_auto = !strcmp(s->run.integrator, "auto");
  if (!status && by_auto && tb_case_set_run(c, "bdf", NAN, NAN, NAN))
    status = rfail(r, TB_RUNNER_EINVAL, "%s", tb_case_error(c));
  tb_run_stats st = {0};
  if (!status) status = tb_runner_simulate(r, c, fine_path, &st);
  if (!status && tb_case_set_run(c, NULL, coarse_rtol, NAN, NAN))
    status = rfail(r, TB_RUNNER_EINVAL, "%s", tb_case_error(c));
  if (!status) status = tb_runner_simulate(r, c, coarse_path, NULL);
  tb_case_set_run(c, by_auto ? "auto" : NULL, rtol, NAN, NAN); /* as it was */
  if (!status && (tb_table_load(fine, fine_path) || tb_table_load(coarse, coarse_path)))
    status = rfail(r, TB_RUNNER_EIO, "%s%s", tb_table_error(fine), tb_table_error(coarse));
  double err[TB_CASE_MAX_CHECKS];
  for (int k = 0; k < ncolumns && !status; k++) {
    const double *a = tb_table_column(fine, columns[k]), *b = tb_table_column(coarse, columns[k]);
    if (!a || !b || tb_table_rows(fine) != tb_table_rows(coarse))
      status = rfail(r, TB_RUNNER_EINVAL, "%s: the record has no column %s", s->source, columns[k]);
    else
      err[k] = relative_difference(a, b, tb_table_rows(fine));
  }
  if (!status)
    status = write_reference(r, s, tb_integrator_name(st.integrator), fine, columns, ncolumns, err, coarse_rtol, NULL,
                             path);
  for (int k = 0; k < ncolumns && k < max_columns && errors && !status; k++) errors[k] = err[k];
  tb_table_free(fine);
  tb_table_free(coarse);
  remove(fine_path);
  remove(coarse_path);
  return status ? status : ncolumns;
}

/* ---- many runs on a pool of worker threads ---- */

int tb_runner_default_threads(void)
{
  const long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n < 1 ? 1 : n > 1024 ? 1024 : (int)n;
}

typedef struct pool pool;

typedef struct {
  pool *p;
  tb_runner *r;       /* the worker's own */
  pthread_t thread;
  double fraction;    /* simulated time reached / final time of its current run (under the pool's lock) */
} worker;

struct pool {
  pthread_mutex_t lock;
  pthread_cond_t changed; /* a job started or finished (the caller's thread waits on it) */
  const tb_jobs *jobs;
  int count;
  int next;               /* the next position in the start order */
  int *status;            /* each job's status from run */
  unsigned char *finished;
  int *started;           /* the jobs in the order they started */
  int nstarted, done, running, failed;
  worker *workers;
  int nworkers;
};

double tb_monotonic_seconds(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int tb_runner_fail(tb_runner *r, int status, const char *fmt, ...)
{
  if (!r) return status;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(r->error, sizeof r->error, fmt, ap);
  va_end(ap);
  return status;
}

void tb_runner_copy_settings(tb_runner *to, const tb_runner *from)
{
  if (to && from) to->output_limit = from->output_limit, to->max_order = from->max_order;
}

/* The runner's progress callback on a worker: how far its run has got, for
 * the estimate of the time left. */
static int worker_progress(const tb_progress *pr, void *user)
{
  worker *w = user;
  pthread_mutex_lock(&w->p->lock);
  w->fraction = pr->t_end > 0 ? fmin(1, fmax(0, pr->t / pr->t_end)) : 0;
  pthread_mutex_unlock(&w->p->lock);
  return 0;
}

static void *worker_main(void *arg)
{
  worker *w = arg;
  pool *p = w->p;
  pthread_mutex_lock(&p->lock);
  while (p->next < p->count) {
    const int i = p->jobs->start_order ? p->jobs->start_order[p->next] : p->next;
    p->next++;
    p->started[p->nstarted++] = i;
    p->running++;
    w->fraction = 0;
    pthread_cond_signal(&p->changed);
    pthread_mutex_unlock(&p->lock);
    const int st = p->jobs->run(i, w->r, p->jobs->user);
    pthread_mutex_lock(&p->lock);
    p->status[i] = st;
    p->finished[i] = 1;
    p->running--;
    p->done++;
    if (st) p->failed++;
    w->fraction = 0;
    pthread_cond_signal(&p->changed);
  }
  pthread_mutex_unlock(&p->lock);
  return NULL;
}

/* Under the lock: the counts and an estimate of the time left. */
static tb_jobs_progress snapshot(const pool *p, double t0)
{
  tb_jobs_progress s = {p->count, p->done, p->running, p->failed, tb_monotonic_seconds() - t0, NAN};
  double f = p->done;
  for (int k = 0; k < p->nworkers; k++) f += p->workers[k].fraction;
  if (p->done == p->count) s.remaining = 0;
  else if (f >= 0.02 && s.elapsed >= 0.5) s.remaining = s.elapsed * (p->count - f) / f;
  return s;
}

double tb_runner_cost_estimate(const tb_case *c)
{
  const tb_case_spec *s = tb_case_get(c);
  if (!s) return 0;
  int masses = s->nbodies;
  for (int k = 0; k < s->nsegments; k++) masses += s->segments[k].mass > 0 ? s->segments[k].beads : 0;
  return s->run.t_end * masses;
}

typedef struct {
  double cost;
  int index;
} costed_job;

static int by_cost(const void *a, const void *b)
{
  const costed_job *x = a, *y = b;
  return x->cost > y->cost ? -1 : x->cost < y->cost ? 1 : x->index - y->index;
}

int *tb_runner_longest_first(const double *cost, int count)
{
  if (!cost || count < 2) return NULL;
  int *order = malloc((size_t)count * sizeof *order);
  costed_job *c = malloc((size_t)count * sizeof *c);
  if (order && c) {
    for (int k = 0; k < count; k++) c[k] = (costed_job){cost[k], k};
    qsort(c, (size_t)count, sizeof *c, by_cost);
    for (int k = 0; k < count; k++) order[k] = c[k].index;
  } else {
    free(order);
    order = NULL;
  }
  free(c);
  return order;
}

int tb_runner_run_many(tb_runner *settings, int count, const tb_jobs *jobs)
{
  if (!jobs || !jobs->run || count < 0 || jobs->threads < 0)
    return settings ? rfail(settings, TB_RUNNER_EINVAL, "tb_runner_run_many: no jobs, count < 0 or threads < 0")
                    : TB_RUNNER_EINVAL;
  if (count == 0) return TB_RUNNER_OK;
  pool p = {.jobs = jobs, .count = count};
  p.status = calloc((size_t)count, sizeof *p.status);
  p.finished = calloc((size_t)count, 1);
  p.started = calloc((size_t)count, sizeof *p.started);
  int nthreads = jobs->threads ? jobs->threads : tb_runner_default_threads();
  if (nthreads > count) nthreads = count;
  p.workers = calloc((size_t)nthreads, sizeof *p.workers);
  int status = p.status && p.finished && p.started && p.workers ? TB_RUNNER_OK : TB_RUNNER_ENOMEM;
  if (status && settings) rfail(settings, status, "out of memory");
  if (!status && jobs->start_order) {
    /* a permutation: each job exactly once (p.finished as the marks, cleared after) */
    for (int k = 0; k < count && !status; k++) {
      const int i = jobs->start_order[k];
      if (i < 0 || i >= count || p.finished[i]) status = TB_RUNNER_EINVAL;
      else p.finished[i] = 1;
    }
    memset(p.finished, 0, (size_t)count);
    if (status && settings) rfail(settings, status, "tb_runner_run_many: start_order is not a permutation of 0 .. %d", count - 1);
  }
  pthread_condattr_t ca;
  bool sync = false;
  if (!status) {
    pthread_condattr_init(&ca);
    pthread_condattr_setclock(&ca, CLOCK_MONOTONIC);
    sync = pthread_mutex_init(&p.lock, NULL) == 0;
    if (sync && pthread_cond_init(&p.changed, &ca) != 0) {
      pthread_mutex_destroy(&p.lock);
      sync = false;
    }
    pthread_condattr_destroy(&ca);
    if (!sync) status = settings ? rfail(settings, TB_RUNNER_ENOMEM, "cannot create a lock") : TB_RUNNER_ENOMEM;
  }
  /* each worker's runner: the template's settings, the pool's progress */
  for (int k = 0; !status && k < nthreads; k++) {
    worker *w = &p.workers[k];
    w->p = &p;
    if (!(w->r = tb_runner_create())) {
      status = settings ? rfail(settings, TB_RUNNER_ENOMEM, "out of memory") : TB_RUNNER_ENOMEM;
      break;
    }
    tb_runner_copy_settings(w->r, settings);
    if (jobs->progress) tb_runner_set_progress(w->r, worker_progress, w);
  }
  if (!status) {
    pthread_attr_t attr;
    const bool attr_ok = pthread_attr_init(&attr) == 0;
    /* as much stack as a main thread usually has (8 MiB), and room for sanitizers */
    if (attr_ok) pthread_attr_setstacksize(&attr, (size_t)16 << 20);
    int err = 0;
    for (int k = 0; k < nthreads && !err; k++)
      if (!(err = pthread_create(&p.workers[k].thread, attr_ok ? &attr : NULL, worker_main, &p.workers[k])))
        p.nworkers++;
    if (attr_ok) pthread_attr_destroy(&attr);
    /* fewer threads than asked: the rest of the jobs go to those that started */
    if (!p.nworkers) status = settings ? rfail(settings, TB_RUNNER_ENOMEM, "cannot start a thread: %s", strerror(err))
                                       : TB_RUNNER_ENOMEM;
  }
  if (!status) {
    const double t0 = tb_monotonic_seconds();
    double last = 0;
    int reported = 0, emitted = 0;
    pthread_mutex_lock(&p.lock);
    while (emitted < count) {
      bool news = false;
      while (reported < p.nstarted) {
        const int i = p.started[reported++];
        news = true;
        if (!jobs->started) continue;
        pthread_mutex_unlock(&p.lock);
        jobs->started(i, jobs->user);
        pthread_mutex_lock(&p.lock);
      }
      while (emitted < count && p.finished[emitted]) {
        const int i = emitted++, st = p.status[i];
        news = true;
        if (!jobs->done) continue;
        pthread_mutex_unlock(&p.lock);
        jobs->done(i, st, jobs->user);
        pthread_mutex_lock(&p.lock);
      }
      const double now = tb_monotonic_seconds();
      if (jobs->progress && (news || now - last >= 0.2)) {
        const tb_jobs_progress snap = snapshot(&p, t0);
        last = now;
        pthread_mutex_unlock(&p.lock);
        jobs->progress(&snap, jobs->user);
        pthread_mutex_lock(&p.lock);
      }
      if (emitted >= count || reported < p.nstarted || p.finished[emitted]) continue;
      if (jobs->progress) {
        struct timespec ts;
        clock_gettime(CLOCK_MONOTONIC, &ts);
        ts.tv_nsec += 200000000L;
        if (ts.tv_nsec >= 1000000000L) ts.tv_sec++, ts.tv_nsec -= 1000000000L;
        pthread_cond_timedwait(&p.changed, &p.lock, &ts);
      } else {
        pthread_cond_wait(&p.changed, &p.lock);
      }
    }
    pthread_mutex_unlock(&p.lock);
  }
  for (int k = 0; k < p.nworkers; k++) pthread_join(p.workers[k].thread, NULL);
  for (int k = 0; p.workers && k < nthreads; k++) tb_runner_free(p.workers[k].r);
  if (sync) {
    pthread_cond_destroy(&p.changed);
    pthread_mutex_destroy(&p.lock);
  }
  free(p.workers);
  free(p.started);
  free(p.finished);
  free(p.status);
  return status;
}
