/* Internal: the tb_system structure shared by the simulator's sources. */
#ifndef TB_SYSTEM_IMPL_H
#define TB_SYSTEM_IMPL_H

#include <stdbool.h>

#include "gravity.h"
#include "tb_simulator.h"

typedef struct {
  char *name;
  double mass;
  double inv_mass; /* 0 for an infinite mass */
} tb_body;

typedef struct {
  char *name;
  int lower, upper;       /* body indices */
  double length;          /* unstretched, m */
  double EA;              /* N */
  double damping;         /* N s */
} tb_segment;

/* One 3x3 block of the sparse Jacobian: entry (r, c) of the block lives at
 * data[base + c * stride + r] of the CSC arrays. */
typedef struct {
  int row_block, col_block;
  int base, stride;
} tb_block;

typedef struct {
  int nblocks, cap;
  tb_block *blocks;
  int nnz;
  int *colptr;   /* state_size + 1 */
  int *rowind;   /* nnz */
} tb_pattern;

/* Block ids the Jacobian fill writes, per body and per segment. */
typedef struct {
  int dd, dv, vd, vv;
} tb_body_blocks;
typedef struct {
  int va_db, vb_da, va_vb, vb_va;
} tb_segment_blocks;

struct tb_system {
  char id[128];
  char error[512];
  tb_gravity_model gravity;
  tb_orbit orbit;
  tb_attitude attitude;
  tb_ring_direction ring_direction;
  int ring_terms;
  double ring[TB_RING_MAX_TERMS];

  int nbodies, cap_bodies;
  tb_body *bodies;
  int nsegments, cap_segments;
  tb_segment *segments;

  /* Filled by tb_system_prepare. */
  bool prepared;
  double orbit_rate;       /* n of the relative equilibrium */
  double frame_rate;       /* rate of the orbital frame at the start */
  double length_scale;     /* stretched end-to-end length, for tolerances */
  double *eq_length;       /* per segment */
  double *y0;              /* initial state */
  double *eq_offset;       /* per body: equilibrium offset from the CM along x, m */
  double n2_excess;        /* n^2 - g0/R: the equilibrium rate's departure from the point's own */
  double node_zonal;       /* radial zonal acceleration at the start point, m/s^2 */
  double atol_length;      /* absolute tolerance scale of the offsets, m (before rtol) */
  tb_pattern pattern;
  tb_body_blocks *body_blocks;
  tb_segment_blocks *segment_blocks;
};

int tb_fail(tb_system *sys, int status, const char *fmt, ...)
  __attribute__((format(printf, 3, 4)));

/* The state: per body its departure delta from the reference configuration
 * and the rate of that departure (6 numbers a body). */
static inline int state_size(const tb_system *sys) { return 6 * sys->nbodies; }
static inline int body_offset(int i) { return 6 * i; }

/* The turn of the reference configuration at time t, nt, as its cosine and
 * sine: formed once per evaluation, not once per body. */
typedef struct {
  double n, c, s;
} tb_turn;
tb_turn tb_turn_at(const tb_system *sys, double t);

/* The reference circle: R_ref = radius (cos nt, sin nt, 0) and its velocity. */
void tb_reference_point(const tb_system *sys, const tb_turn *q, double R[3], double V[3]);
/* Body i's offset d from R_ref and its velocity offset v at (t, y). */
void tb_body_offset(const tb_system *sys, const tb_turn *q, const double *y, int i, double d[3], double v[3]);

/* Tension of a segment from the relative positions and velocities of its
 * ends: unit vector u (lower to upper), length l, tension T >= 0, and whether
 * it is taut (T > 0). */
bool tb_segment_tension(const tb_segment *s, const double *da, const double *va,
                        const double *db, const double *vb, double u[3], double *l,
                        double *T);

/* The same from the segment's vector r (lower to upper end), its rate w and
 * its stretch l - l0 (given separately: see tb_segment_vectors). */
bool tb_segment_tension_rw(const tb_segment *s, const double r[3], const double w[3], double stretch,
                           double u[3], double *l, double *T);
/* Segment k's vector and rate at (t, y), formed as the turned equilibrium
 * segment plus the difference of the ends' departures, and its stretch
 * l - l0 formed from the small quantities alone (no 100 m lengths are
 * subtracted): the tension keeps the precision of the stretch. Returns it. */
double tb_segment_vectors(const tb_system *sys, const tb_turn *q, const double *y, int k, double r[3],
                          double w[3]);

/* Builds the Jacobian's block pattern (dynamics.c). */
int tb_pattern_build(tb_system *sys);
void tb_pattern_free(tb_pattern *p);
/* Fills CSC values (pattern.nnz long) of df/dy at (t, y). */
void tb_jacobian_fill(const tb_system *sys, double t, const double *y, double *values);
void tb_rhs_eval(const tb_system *sys, double t, const double *y, double *ydot);

#endif
