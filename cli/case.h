/* Internal to the CLI: case files (YAML) and what they describe. */
#ifndef TB_CASE_H
#define TB_CASE_H

#include <stdbool.h>
#include <stddef.h>

#include "tb_simulator.h"

#define TB_CASE_MAX_BODIES 16
#define TB_CASE_MAX_CHECKS 8
#define TB_NAME_MAX 64
#define TB_CASE_MAX_BEADS 1024

typedef enum {
  TB_MEASURE_FREQUENCY,        /* a spectral line's frequency */
  TB_MEASURE_AMPLITUDE,        /* a spectral line's amplitude */
  TB_MEASURE_MAX_DEVIATION,    /* max |column - expected(t)| over the record, / max |expected| */
  TB_MEASURE_MAX_OUT_OF_PLANE, /* max distance of any body from the initial orbit plane, / L0 */
  TB_MEASURE_ENERGY_DRIFT,     /* max |E - E0| / |E0| */
  TB_MEASURE_AXIAL_MOMENTUM_DRIFT, /* max |Hz - Hz0| / |Hz0|, z the planet's axis */
  TB_MEASURE_JACOBI_DRIFT,     /* max |J - J0| / |J0|, J = E - n z0.H */
  TB_MEASURE_ENERGY_INCREASE,  /* max (E[k+1] - E[k]) / |E0|, or 0 */
  TB_MEASURE_DECAY_RATE        /* decay rate of a column's line, from its two halves */
} tb_measure;

typedef struct {
  char name[TB_NAME_MAX];
  tb_measure measure;
  char column[TB_NAME_MAX];
  char expected[TB_NAME_MAX]; /* "solution.result", see checks.c */
  double tolerance;
  char reason[256];           /* why this tolerance */
  bool every_n;               /* converge: must hold at every bead count */
  int line;                   /* of the check in its file, for messages */
} tb_check_spec;

typedef struct {
  char name[TB_NAME_MAX];
  double mass;
} tb_case_body;

typedef enum { TB_DISCRETISATION_NODE = 0, TB_DISCRETISATION_CELL = 1 } tb_discretisation;

typedef struct {
  char name[TB_NAME_MAX];
  double length, EA, damping;
  double mass;                 /* tether mass, kg; 0: massless */
  int beads;                   /* beads the mass is split into (mass > 0) */
  tb_discretisation discretisation;
} tb_case_segment;

typedef struct {
  char source[256];          /* file name used in messages */
  char id[128];
  char description[512];
  tb_gravity gravity;
  tb_orbit orbit;
  tb_attitude attitude;
  double theta_rate_n, phi_rate_n; /* rates given in units of the orbit rate */
  int nbodies, nsegments;
  tb_case_body bodies[TB_CASE_MAX_BODIES];
  tb_case_segment segments[TB_CASE_MAX_BODIES];  /* one massive segment with no bodies: a free tether */
  tb_ring_direction ring_direction;
  int ring_terms;
  double ring[TB_RING_MAX_TERMS];
  tb_run_options run;
  double orbits;             /* run length in orbits, when t_end is not given */
  int nchecks;
  tb_check_spec checks[TB_CASE_MAX_CHECKS];
} tb_case;

/* Parse a case from YAML text; `source` names it in messages. On error
 * returns -1 with "source:line: field: problem" in err. */
int tb_case_parse(const char *source, const char *text, size_t len, tb_case *c, char *err, size_t errlen);
/* Load a case by built-in id or file path. */
int tb_case_load(const char *id_or_path, tb_case *c, char *err, size_t errlen);

/* Sets the bead count of every massive segment (convergence studies). */
void tb_case_set_beads(tb_case *c, int beads);
/* The case's tether mass in total and its massive segment, if exactly one. */
const tb_case_segment *tb_case_massive_segment(const tb_case *c);

/* Nominal orbit rate sqrt(mu / R^3) of the case's initial radius. */
double tb_case_nominal_rate(const tb_case *c);

/* Builds the simulator system the case describes (caller frees). Run options
 * in c->run get t_end resolved from `orbits`. */
tb_system *tb_case_build(tb_case *c, char *err, size_t errlen);

/* Built-in cases, generated from the testcases folder at build time. */
typedef struct {
  const char *id;
  const char *text;
} tb_builtin_case;
extern const tb_builtin_case tb_builtin_cases[];
extern const int tb_builtin_case_count;

#endif
