/*
 * system_impl.h - internal: the structures shared by the simulator's
 * sources and the functions each layer offers the ones above it.
 *
 * Layers, each calling only the layers listed before it (no cycles):
 *
 *   status.c        tb_sim_strerror; depends on nothing.
 *   model.c         the prepared model's geometry (tb_model): the reference
 *                   configuration's turn, the reference point, body offsets,
 *                   segment vectors, their stretch and tension. Pure
 *                   functions of a tb_model and the state; physics only.
 *   dynamics.c      the state equations, the Jacobian's block pattern and
 *                   its values (model.c). Status codes, never messages.
 *   equilibrium.c   the relative equilibrium as a pure function of the
 *                   bodies, segments, gravity, orbit and attitude, written
 *                   into the caller's arrays; it says which segment would be
 *                   compressed (physics only).
 *   system.c        the handle: builder, setters, validation, messages,
 *                   prepare (the initial state), the internal entry points
 *                   (equilibrium.c, dynamics.c).
 *   output.c        the CSV: metadata, rows, atomic files; the initial body
 *                   state and the output size (model.c, system.c).
 *   run.c           the SUNDIALS integration and progress (dynamics.c,
 *                   output.c, system.c).
 *   linear_modes.c  the linearised model's modes (equilibrium.c, model.c,
 *                   system.c).
 *
 * The tb_system structure is data every layer above model.c may read; only
 * system.c (the builder and prepare) writes the builder's fields and the
 * prepared model, and every layer writes messages only through tb_fail.
 * The functions declared here are hidden: not part of the shared library's
 * interface (tests reach the state equations through
 * tb_simulator_internal.h).
 */
#ifndef TB_SYSTEM_IMPL_H
#define TB_SYSTEM_IMPL_H

#include <math.h>
#include <stdbool.h>
#include <stdio.h>

#include "tb_analytic.h"
#include "tb_physics.h"
#include "tb_simulator.h"

#define TB_HIDDEN __attribute__((visibility("hidden")))

typedef struct {
  char *name;
  double mass;
  double inv_mass; /* 0 for an infinite mass */
  double cd_area;  /* drag coefficient times area, m^2 (tb_system_set_body_drag) */
} tb_body;

typedef struct {
  char *name;
  int lower, upper;       /* body indices */
  double length;          /* unstretched, m */
  double EA;              /* N */
  double damping;         /* N s */
  /* A crawl (tb_system_set_crawl): l0(t) = length + crawl_factor * dl(t - crawl_start);
   * crawl is the role: 1 lengthens (factor 1), -1 shortens (factor -1),
   * 2 balances (tb_system_set_crawl_balance: its own factor) or 0 (fixed length). */
  int crawl;
  double crawl_factor;
  double crawl_start;     /* s: the law's t = 0 */
  tb_crawl_law law;
  /* A crawling piece of a longer tether (tb_system_set_crawl_tether):
   * segments span_first .. span_last, named span_name, whose crawl columns
   * describe the whole tether; span_name NULL: the segment is the tether. */
  int span_first, span_last;
  char *span_name;
  /* A longitudinal damper (tb_system_set_damper): a spring damper_k (N/m) in
   * series with a dashpot damper_c (N s/m), the pair in parallel with the
   * segment. Its state is the dashpot's elongation z, y[damper] (assigned by
   * prepare; -1: none): force k (l - l0 - z), z' = k (l - l0 - z) / c.
   * damper_series (tb_system_set_series_damper): instead a unit, spring
   * damper_k in parallel with dashpot damper_c, in series with the tether;
   * z is the unit's deformation, the tether's own stretch l - l0 - z:
   * T = EA (l - l0 - z)/l0 (>= 0), c z' = T - k z. */
  double damper_k, damper_c;
  int damper;
  bool damper_series;
  /* Its temperature's state y[thermal] (the environment's thermal model;
   * assigned by prepare, after the dampers'; -1: none). */
  int thermal;
  /* The CM feedback's state y[control] (tb_system_set_crawl_feedback; the
   * last state, assigned by prepare; -1: none): the feedback's part z of the
   * balancing segment's unstretched length, l0 = length + f dl(t - start) + z. */
  int control;
  /* Tests only (tb_system_set_tension_only_off): the segment pushes when
   * compressed, as a simulator that ignores the tension-only law would. */
  bool pushes;
  /* Tests only (tb_system_set_series_sign_error): a series unit's c z' = kd z - T. */
  bool series_flipped;
} tb_segment;

/* The closed-loop CM control on a balancing segment (tb_system_set_crawl_feedback,
 * docs/elevator-scenarios.md "Tether 1's CM feedback"): with the error
 * e = ex.(d_body - d_cm) - e0 (ex the CM's local vertical; e0 its value at
 * t = 0: the output's B.x less its start),
 *   lag z' = -z - (gain / plant) (e + lead e').
 * segment -1: none. */
typedef struct {
  int segment, body;
  double gain, lead, lag;
  double plant; /* de/dz quasi-static: the mass below the segment over the whole (prepare) */
  double e0;    /* the error's offset at the start (prepare) */
} tb_cm_feedback;

/* Unstretched length of segment s at time t and its rate (rate may be NULL). */
TB_HIDDEN double tb_segment_l0(const tb_segment *s, double t, double *rate);
/* The same with the CM feedback's part y[control] (y NULL: none, as at t = 0);
 * the rate is the feed-forward's alone (the feedback's z' enters where the
 * Kelvin-Voigt damping would use it only, and a segment with feedback has
 * none: tb_system_set_crawl_feedback). */
static inline double tb_segment_l0_y(const tb_segment *s, double t, const double *y, double *rate)
{
  return tb_segment_l0(s, t, rate) + (s->control >= 0 && y ? y[s->control] : 0.0);
}

/* ---- dynamics.c: the Jacobian's block pattern ---- */

/* One 3x3 block of the sparse Jacobian: entry (r, c) of the block lives at
 * data[base + c * stride + r] of the CSC arrays. */
typedef struct {
  int row_block, col_block;
  int base, stride;
} tb_block;

/* Block ids the Jacobian fill writes, per body and per segment. */
typedef struct {
  int dd, dv, vd, vv;
  /* With the CM feedback: the controller's row in this body's position
   * columns (entry c at cd + c * cd_stride) and velocity columns (cv
   * likewise); -1 without it. */
  int cd, cd_stride, cv, cv_stride;
} tb_body_blocks;
typedef struct {
  int va_db, vb_da, va_vb, vb_va;
  /* A damped segment's scalar entries: row z (its dashpot state) in the
   * columns of d_a and d_b, entry c at za + c * za_stride (zb likewise), and
   * column z: rows v_a (3), v_b (3), z (1) from zcol on; -1 without a damper. */
  int za, za_stride, zb, zb_stride, zcol;
  /* Its temperature's column: rows v_a (3), v_b (3), z (1, with a damper),
   * T (1) from tcol on; -1 without the thermal model. */
  int tcol;
  /* The CM feedback's column (its balancing segment only): rows v_a (3),
   * v_b (3), the controller (1) from ccol on; -1 otherwise. */
  int ccol;
} tb_segment_blocks;

typedef struct {
  int nblocks, cap;
  tb_block *blocks;
  int nnz;
  int *colptr;   /* state_size + 1 */
  int *rowind;   /* nnz */
  tb_body_blocks *body_blocks;       /* per body */
  tb_segment_blocks *segment_blocks; /* per segment */
} tb_pattern;

/* ---- the prepared model (filled by tb_system_prepare) ---- */

typedef struct {
  int nbodies, nsegments;
  const tb_body *bodies;       /* the system's own arrays */
  const tb_segment *segments;
  tb_gravity gravity;      /* the pole tilted by the inclination (computation frame) */
  double radius;           /* radius of the reference circle, m */
  double inclination;      /* rad, to turn the output back to the planet's axes */
  double orbit_rate;       /* n of the relative equilibrium */
  double frame_rate;       /* rate of the orbital frame at the start */
  double n2_excess;        /* n^2 - g0/R: the equilibrium rate's departure from the point's own */
  double node_zonal;       /* radial zonal acceleration at the start point, m/s^2 */
  double *eq_length;       /* per segment: stretched length at equilibrium, m */
  double *eq_offset;       /* per body: equilibrium offset from the CM along x, m */
  tb_pattern pattern;
  const tb_environment *env; /* NULL: none (the system's copy) */
  double eq_to_comp[9];    /* the equatorial axes to the computation's (row-major) */
  const tb_cm_feedback *feedback; /* NULL: none (the system's) */
  int control;             /* the feedback's state, or -1 */
} tb_model;

struct tb_system {
  char id[128];
  char *error;             /* the last failure's message (owned), or NULL */
  const char *error_fixed; /* used instead when no message could be allocated */
  int error_body, error_segment;
  tb_gravity gravity;      /* as set (pole ignored) */
  tb_orbit orbit;
  tb_attitude attitude;
  int ring_terms[3];        /* per tb_ring_direction */
  double ring[3][TB_RING_MAX_TERMS];
  double *impulse;          /* 3 per body: velocity increments at t = 0 (ORF axes), or NULL */
  bool named_temporary;    /* output through mkstemp even where O_TMPFILE works (tests) */
  bool erk_table_as_shipped; /* erk without the FSAL workaround (tests) */
  bool no_slack_roots;       /* runs step over slack/taut transitions (tests) */
  bool normal_atol_floored;  /* out-of-plane atol floored as the in-plane (tests) */
  bool time_split;           /* tb_system_set_time_split */
  int dirk_stages;           /* tb_system_set_dirk_stages: 7, or 8 (0: 8) */
  int newton_matrix;         /* tb_system_set_newton_matrix (tests): 0 reduced where it applies, 1 full, -1 reduced with a sign error */
  double pass_gap;           /* tb_system_set_crawl_pass_gap: m; 0: the crawl passes no bead */
  tb_cm_feedback feedback;   /* tb_system_set_crawl_feedback; segment -1: none */

  int nbodies, cap_bodies;
  tb_body *bodies;
  int nsegments, cap_segments;
  tb_segment *segments;
  int ndampers;            /* segments with a damper: one state each */
  bool has_env;
  tb_environment env;

  /* Filled by tb_system_prepare. */
  bool prepared;
  tb_model model;
  double length_scale;     /* stretched end-to-end length, for tolerances */
  double atol_length;      /* absolute tolerance scale of the offsets, m (before rtol) */
  double atol_normal;      /* the same for the out-of-plane (z) offsets, m; 0: as in plane */
  double *y0;              /* initial state */
};

/* ---- system.c ---- */

/* Records a failure: its message and the body and segment it is about (or
 * -1); returns status. */
TB_HIDDEN int tb_fail(tb_system *sys, int status, int body, int segment, const char *fmt, ...)
  __attribute__((format(printf, 5, 6)));
/* Clears the last failure (each entry point starts with it). */
TB_HIDDEN void tb_clear_error(tb_system *sys);
/* The message of a failed equilibrium solve, as prepare writes it. */
struct tb_equilibrium_result;
TB_HIDDEN int tb_fail_equilibrium(tb_system *sys, int status, const struct tb_equilibrium_result *eq, const char *prefix);
/* Drops the prepared model (the next use prepares again). */
TB_HIDDEN void tb_unprepare(tb_system *sys);
/* Checks run options; TB_SIM_EINVAL with the message otherwise. */
TB_HIDDEN int tb_check_run_options(tb_system *sys, const tb_run_options *options);
/* Output rows of a run: t = k dt_out, k = 0 .. tb_output_last_row(options). */
TB_HIDDEN long tb_output_last_row(const tb_run_options *options);

/* The state: per body its departure delta from the reference configuration
 * and the rate of that departure (6 numbers a body), then one dashpot
 * elongation per damped segment, in segment order, then with the thermal
 * model every segment's temperature, in segment order, then the CM
 * feedback's length z (tb_system_set_crawl_feedback). */
static inline int state_size(const tb_system *sys)
{
  return 6 * sys->nbodies + sys->ndampers + (sys->has_env && sys->env.thermal ? sys->nsegments : 0) +
         (sys->feedback.segment >= 0);
}
static inline int body_offset(int i) { return 6 * i; }

/* ---- model.c ---- */

/* The turn of the reference configuration at time t, nt, as its cosine and
 * sine: formed once per evaluation, not once per body. */
typedef struct {
  double n, c, s;
  double t; /* the time itself (the crawl's unstretched lengths) */
} tb_turn;
TB_HIDDEN tb_turn tb_turn_at(const tb_model *m, double t);

/* The reference circle: R_ref = radius (cos nt, sin nt, 0) and its velocity. */
TB_HIDDEN void tb_reference_point(const tb_model *m, const tb_turn *q, double R[3], double V[3]);
/* Body i's offset d from R_ref and its velocity offset v at (t, y). Inline:
 * the state equations' loop over the bodies uses d alone. */
static inline void tb_body_offset(const tb_model *m, const tb_turn *tq, const double *y, int i, double d[3], double v[3])
{
  const double n = tq->n, c = tq->c, s = tq->s, x = m->eq_offset[i];
  const double *q = y + body_offset(i);
  d[0] = x * c + q[0], d[1] = x * s + q[1], d[2] = q[2];
  v[0] = -n * x * s + q[3], v[1] = n * x * c + q[4], v[2] = q[5];
}

/* Tension of a segment from the relative positions and velocities of its
 * ends: unit vector u (lower to upper), length l, tension T >= 0, and whether
 * it is taut (T > 0); a crawling segment at its length at t = 0. */
TB_HIDDEN bool tb_segment_tension(const tb_segment *s, const double *da, const double *va,
                        const double *db, const double *vb, double u[3], double *l,
                        double *T);

/* The CM feedback's error at (t, y) (docs/elevator-scenarios.md): e =
 * rho.ex - e0, rho the held body's offset from the CM, ex the CM's local
 * vertical (as the output's B.x), its rate, and what the Jacobian needs:
 * with w = m_i / M and s = [i is the held body], de/dq_i = de'/dv_i =
 * (s - w) ex + w Prho_A, de'/dq_i = (s - w) PV_A + w G (q_i, v_i body i's
 * departure and its rate; P = I - ex ex^T, A = |R_cm|). */
typedef struct {
  double e, rate;
  double ex[3], Prho_A[3], PV_A[3], G[3];
} tb_feedback_geometry;
TB_HIDDEN void tb_feedback_geometry_at(const tb_model *m, const tb_turn *q, const double *y, tb_feedback_geometry *g);
/* The feedback's z' at (t, y). */
TB_HIDDEN double tb_feedback_rate(const tb_model *m, const tb_turn *q, const double *y);
/* The force of segment s's parallel damper, k (stretch - z), at state y (0
 * without one, or with a series unit: it adds nothing beside the tether):
 * added to the tension, which stays >= 0. */
static inline double tb_damper_force(const tb_segment *s, const double *y, double stretch)
{
  return s->damper >= 0 && !s->damper_series ? s->damper_k * (stretch - y[s->damper]) : 0.0;
}
/* The stretch the tether's own elasticity carries: l - l0, less a series
 * unit's deformation z. */
static inline double tb_elastic_stretch(const tb_segment *s, const double *y, double stretch)
{
  return s->damper >= 0 && s->damper_series ? stretch - y[s->damper] : stretch;
}
/* The output's S.damper_force: the parallel damper's force, or a series
 * unit's spring force k z (its dashpot carries T - k z). */
static inline double tb_damper_output_force(const tb_segment *s, const double *y, double stretch)
{
  return s->damper_series ? s->damper_k * y[s->damper] : tb_damper_force(s, y, stretch);
}
/* Segment k's vector and rate at (t, y), formed as the turned equilibrium
 * segment plus the difference of the ends' departures, and its stretch
 * l - l0 formed from the small quantities alone (no 100 m lengths are
 * subtracted): the tension keeps the precision of the stretch. Returns it;
 * with the thermal model less the thermal strain's l0(t) expansion (T - T0),
 * so that EA stretch / l0 is the thermo-elastic tension. */
TB_HIDDEN double tb_segment_vectors(const tb_model *m, const tb_turn *q, const double *y, int k, double r[3],
                          double w[3]);

/* Everything about segment k at (t, y) that the state equations, their
 * Jacobian and the output use, formed in one pass: l's square root and
 * l0(t) evaluated once. */
typedef struct {
  double r[3], w[3];  /* the vector lower to upper end and its rate (tb_segment_vectors) */
  double u[3];        /* r / l */
  double l;           /* |r| */
  double stretch;     /* l - l0, formed from small quantities (tb_segment_vectors) */
  double l0;          /* the unstretched length at t with the feedback's part (tb_segment_l0_y) */
  double l0_rate;     /* its feed-forward rate */
  double fd;          /* the damper's force (tb_damper_force) */
  double T;           /* the tension EA e + c e' + fd, with strain e = stretch/l0 and its rate
                       * e' = (l' l0 - l l0')/l0^2; 0 while slack */
  bool taut;          /* whether the segment pulls (a tether does not push) */
} tb_segment_state;

/*
 * Segment k's vector r and rate w at (t, y), its length l = |r|, its
 * unstretched length l0(t) (with the feedback's part) and the feed-forward's
 * rate, and its stretch l - l0 (returned): what tb_segment_vectors and
 * tb_segment_eval share, l0(t) formed once for both the stretch and the
 * tension. Inline, as tb_segment_eval: the state equations use them once
 * per segment and evaluation.
 */
static inline double tb_segment_geometry(const tb_model *m, const tb_turn *tq, const double *y, int k, double r[3],
                                         double w[3], double *l_out, double *l0_out, double *l0_rate)
{
  const tb_segment *sg = &m->segments[k];
  const double n = tq->n, c = tq->c, s = tq->s;
  const double dx = m->eq_length[k]; /* = eq_offset[upper] - eq_offset[lower], unrounded */
  const double *qa = y + body_offset(sg->lower), *qb = y + body_offset(sg->upper);
  const double e[3] = {qb[0] - qa[0], qb[1] - qa[1], qb[2] - qa[2]};
  const double r0 = dx * c + e[0], r1 = dx * s + e[1], r2 = e[2];
  r[0] = r0, r[1] = r1, r[2] = r2;
  w[0] = -n * dx * s + (qb[3] - qa[3]), w[1] = n * dx * c + (qb[4] - qa[4]), w[2] = qb[5] - qa[5];
  /* l^2 = dx^2 + 2 dx p + e.e with p = e along the turned segment, so
   * l - dx = (2 dx p + e.e)/(l + dx); dx - l0 is the equilibrium stretch. */
  const double p = c * e[0] + s * e[1], ee = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
  const double l = sqrt(r0 * r0 + r1 * r1 + r2 * r2);
  const double control = sg->control >= 0 ? y[sg->control] : 0.0;
  double l00 = sg->length, dl0 = 0.0 + control, l0 = sg->length + control;
  *l0_rate = 0.0;
  if (sg->crawl) {
    /* A crawling segment: l0(t) - l0(0) is the law's dl, formed apart. */
    const double l0t = tb_segment_l0(sg, tq->t, l0_rate);
    l00 = tb_segment_l0(sg, 0.0, NULL);
    dl0 = (l0t - l00) + control;
    l0 = l0t + control;
  }
  *l_out = l;
  *l0_out = l0;
  const double stretch = (dx - l00) - dl0 + (2.0 * dx * p + ee) / (l + dx);
  if (sg->thermal < 0) return stretch;
  /* the thermal strain lengthens the unstretched segment by l0 alpha (T - T0) */
  return stretch - (l00 + dl0) * m->env->expansion * (y[sg->thermal] - m->env->temperature0);
}

/* Kelvin-Voigt tension EA e + c e' + the damper's force, with the strain
 * e = stretch/l0 and its rate e' = (l' l0 - l l0')/l0^2, l' = u.w. */
static inline double tb_kelvin_voigt(const tb_segment *s, double l, double stretch, double uw, double l0,
                                     double l0_rate, double damper_force)
{
  const double strain = stretch / l0;
  /* l0' = 0 (a fixed length) leaves u.w as it is: the same bits without the division */
  const double rate = (l0_rate != 0.0 ? uw - l * l0_rate / l0 : uw) / l0;
  return s->EA * strain + s->damping * rate + damper_force;
}

/* Fills st for segment k at (t, y) (q = tb_turn_at(m, t)); returns st->taut. */
static inline bool tb_segment_eval(const tb_model *m, const tb_turn *q, const double *y, int k, tb_segment_state *st)
{
  const tb_segment *sg = &m->segments[k];
  double r[3], w[3], l, l0, l0_rate;
  const double stretch = tb_segment_geometry(m, q, y, k, r, w, &l, &l0, &l0_rate);
  const double u[3] = {r[0] / l, r[1] / l, r[2] / l};
  const double fd = tb_damper_force(sg, y, stretch);
  /* the tether's own stretch: less a series unit's deformation */
  const double elastic = tb_elastic_stretch(sg, y, stretch);
  double T = 0.0;
  bool taut = false;
  /* slack: a tether does not push */
  if (elastic > 0 || sg->pushes) {
    T = tb_kelvin_voigt(sg, l, elastic, u[0] * w[0] + u[1] * w[1] + u[2] * w[2], l0, l0_rate, fd);
    taut = T > 0 || sg->pushes;
    if (!taut) T = 0.0;
  }
  *st = (tb_segment_state){.r = {r[0], r[1], r[2]},
                           .w = {w[0], w[1], w[2]},
                           .u = {u[0], u[1], u[2]},
                           .l = l,
                           .stretch = stretch,
                           .l0 = l0,
                           .l0_rate = l0_rate,
                           .fd = fd,
                           .T = T,
                           .taut = taut};
  return taut;
}

/* ---- dynamics.c ---- */

/* Builds the Jacobian's block pattern of a chain; TB_SIM_OK or
 * TB_SIM_ENOMEM (p is then to be freed). */
TB_HIDDEN int tb_pattern_build(tb_pattern *p, int nbodies, int nsegments, const tb_segment *segments);
/* (the dampers' states, segment[k].damper, are assigned before it) */
TB_HIDDEN void tb_pattern_free(tb_pattern *p);
/* Fills CSC values (pattern.nnz long) of df/dy at (t, y). */
TB_HIDDEN void tb_jacobian_fill(const tb_model *m, double t, const double *y, double *values);
TB_HIDDEN void tb_rhs_eval(const tb_model *m, double t, const double *y, double *ydot);
/* g[k] (N) for each segment: positive while segment k pulls, negative while
 * it is slack (its strain below -1e-13, or its Kelvin-Voigt tension below
 * zero); continuous, so that CVODE's root finding reports every slack/taut
 * transition. */
TB_HIDDEN void tb_slack_functions(const tb_model *m, double t, const double *y, double *g);

/* ---- environment (dynamics.c) ---- */

/* g[k] for each segment with the thermal model: changes sign where its
 * midpoint crosses the cylindrical shadow's edge (positive in sunlight),
 * continuous: rho - Re behind the terminator plane (rho the distance from
 * the shadow's axis), |r| - Re + r.sun in front of it. */
TB_HIDDEN void tb_shadow_functions(const tb_model *m, double t, const double *y, double *g);

/* The Sun's unit vector on the computation's axes at t, and the solar flux
 * there (W/m^2). */
TB_HIDDEN void tb_env_sun(const tb_model *m, double t, double sun[3], double *flux);
/* The aerodynamic force (N, computation axes) on body i itself, and on
 * segment k (all of it: half goes to each end body), at (t, y). */
TB_HIDDEN void tb_env_body_drag(const tb_model *m, const tb_turn *q, const double *y, int i, double F[3]);
TB_HIDDEN void tb_env_segment_drag(const tb_model *m, const tb_turn *q, const double *y, int k, double F[3]);

/* ---- equilibrium.c ---- */

typedef struct tb_equilibrium_result {
  double n2;        /* n^2 of the equilibrium's circular orbit, 1/s^2 */
  double n2_excess; /* n^2 - g0/R, formed without cancellation */
  int compressed;   /* the segment that would be compressed, or -1 */
  double scale;     /* the attitude's tension factor (<= 0: the tilted line is pushed together) */
} tb_equilibrium;

/*
 * The relative equilibrium of a chain (nbodies >= 2; segment k below body
 * i >= 1 for exactly one k; at most one infinite mass, at an end) on the
 * local vertical at the orbit's radius, its stretch that of the attitude's
 * tilted line: writes lengths (per segment, stretched) and offsets (per
 * body, from the CM or the infinite mass, along the vertical). gravity's
 * pole is that of the computation frame. Returns TB_SIM_OK,
 * TB_SIM_EEQUILIBRIUM (out->compressed says which segment, or -1 when the
 * iteration did not converge), TB_SIM_EINVAL (the chain is not as above),
 * TB_SIM_ENOMEM. Writes no message.
 */
TB_HIDDEN int tb_equilibrium_solve(int nbodies, const tb_body *bodies, int nsegments, const tb_segment *segments,
                         const tb_gravity *gravity, const tb_orbit *orbit, const tb_attitude *attitude,
                         double *lengths, double *offsets, tb_equilibrium *out);

/* ---- crawl_pass.c: a crawler passing beads ---- */

/* The time at which the shortening piece next to the crawler reaches the
 * pass gap (or, without one, zero length), or INFINITY: no crawl, a
 * massless shortening segment, or no bead within the law's distance. */
TB_HIDDEN double tb_crawl_next_pass(const tb_system *sys);
/* At that time t, with the prepared model and its state y (changed in
 * place): the bead changes side (the file's comment), the pieces are
 * rewired and the Jacobian's pattern rebuilt. A failure (no pass gap, the
 * end of the tether, a damper) has its message. */
TB_HIDDEN int tb_crawl_pass(tb_system *sys, double t, double *y);
/* Around a run that may pass beads: a copy of the builder's segments
 * (*saved NULL when no pass can happen), and putting it back (the model
 * dropped if a pass rewired it). */
TB_HIDDEN int tb_crawl_pass_begin(tb_system *sys, tb_segment **saved);
TB_HIDDEN void tb_crawl_pass_end(tb_system *sys, tb_segment *saved, bool passed);

/* ---- output.c ---- */

typedef struct {
  FILE *f;
  const char *path;  /* the caller's */
  char *tmp_path;    /* the named temporary file (mkstemp fallback, or the link), or NULL */
  bool to_stdout;
  bool unnamed;      /* O_TMPFILE: nothing to remove on failure */
  double *row;       /* one row's values */
} tb_output;

/* Opens the output: refuses an existing path that is not a regular file,
 * creates the unnamed (or, as a fallback, named) temporary file. */
TB_HIDDEN int tb_output_open(tb_system *sys, tb_output *out, const char *path);
TB_HIDDEN int tb_output_header(tb_system *sys, tb_output *out);
TB_HIDDEN int tb_output_row(tb_system *sys, tb_output *out, double t, const double *y);
/* Completes the file and puts it in place (keep), or discards it. */
TB_HIDDEN int tb_output_close(tb_system *sys, tb_output *out, bool keep);

#endif
