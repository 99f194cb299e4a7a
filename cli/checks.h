/* Internal to the CLI: a case's checks, evaluated on a uniform-format table
 * (the suite's own output or a third party's: the same code path). */
#ifndef TB_CHECKS_H
#define TB_CHECKS_H

#include <stdbool.h>

#include "case.h"
#include "tb_compare.h"

typedef struct {
  char name[TB_NAME_MAX];
  double measured, expected, rel_error, tolerance;
  bool passed;
  const char *reason;
} tb_check_result;

/* Evaluates every check of c on table. Returns 0 with results filled
 * (c->nchecks of them), or -1 with a message when the table lacks what a
 * check needs (a column, uniform sampling, ...). */
int tb_checks_evaluate(const tb_case *c, const tb_table *table, const char *table_name,
                       tb_check_result *results, char *err, size_t errlen);

/* The analytic value a check names ("solution.result") for case c; -1 with
 * a message when the name is unknown or does not apply to the case. */
int tb_checks_expected(const tb_case *c, const char *name, double t, double *value, double *omega_hint,
                       char *err, size_t errlen);

#endif
