/* Internal to the verification engine: a record (a uniform-format table)
 * as the checks of one case read it. */
#ifndef TB_RECORD_H
#define TB_RECORD_H

#include <stdbool.h>
#include <stddef.h>

#include "tb_verify.h"

typedef struct {
  const tb_case_spec *spec;
  const tb_table *table;
  size_t rows;                              /* rows used: those up to the case's t_end */
  const double *cm[6];                      /* cm.rx .. cm.vz */
  const double *b[TB_CASE_MAX_BODIES][6];   /* B.x .. B.vz */
  const double *len[TB_CASE_MAX_BODIES];    /* S.length */
  const double *damper[TB_CASE_MAX_BODIES]; /* S.damper_force of a damped segment, else NULL */
  char why[1024];                           /* the last failure */
} tb_record;

/* "name:line", or "name" for a table built from arrays (line 0). */
const char *tb_record_at(const tb_table *t, size_t line, char *buf, size_t n);

/* Finds the state columns (and the segments' lengths) and checks that every
 * row defines an orbital frame; -1 with r->why. */
int tb_record_state_columns(tb_record *r, bool lengths);
/* Largest distance of a body from the invariant plane, / L0 (written). */
double tb_record_max_out_of_plane(const tb_record *r, double *L0);
/* The drift measures (energy, axial momentum, Jacobi, energy increase). */
int tb_record_drift(tb_record *r, tb_measure measure, double *value);
/* S = n^2 I0, and the rate n. */
double tb_record_scale(const tb_record *r, double *rate);

#endif
