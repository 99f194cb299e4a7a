/* Internal to the verification engine: the case handle and what the
 * engine's sources share. */
#ifndef TB_VERIFY_IMPL_H
#define TB_VERIFY_IMPL_H

#include <stdbool.h>
#include <stddef.h>

#include "tb_verify.h"

struct tb_case {
  tb_case_spec spec;
  bool loaded;
  char error[1024];
};

/* Copies text into out, every byte that is not printable ASCII written as
 * \xHH: messages quote files, and a file's escape sequences must not reach
 * a terminal. */
void tb_sanitize(char *out, size_t n, const char *text);
__attribute__((format(printf, 3, 4))) int tb_case_fail(tb_case *c, int status, const char *fmt, ...);

/* The built-in cases (generated from testcases/ by cmake/EmbedCases.cmake). */
typedef struct {
  const char *id;
  const char *text;
} tb_builtin_case;
extern const tb_builtin_case tb_builtin_cases[];
extern const int tb_builtin_case_count;
/* The built-in data base, testcases/database.yaml (the same script). */
extern const char tb_builtin_database[];

/* ---- the data base: case.c parses it, database.c answers questions ---- */

struct tb_database {
  int norbits, nsystems;
  tb_database_orbit orbits[TB_DATABASE_MAX_ENTRIES];
  tb_database_system systems[TB_DATABASE_MAX_ENTRIES];
  bool loaded;
  char error[1024];
};
/* The reference outputs of cases with no closed form (generated from
 * reference/ID/reference.csv by cmake/EmbedReferences.cmake), by case id. */
extern const tb_builtin_case tb_builtin_references[];
extern const int tb_builtin_reference_count;
/* The reference output of case id, or NULL. */
const char *tb_reference_text(const char *id);

/* ---- vocabulary.c ---- */

int tb_measure_parse(const char *name);
const char *tb_measure_hint(tb_measure m);
bool tb_measure_reads_state(tb_measure m);

/* A parsed `expected`: "zero", a number, or an output (and entry) of a
 * solution, possibly through the linearised bead model. */
typedef struct {
  bool zero, bead_model;
  bool constant;       /* a number, in the column's unit (the case's own stated value) */
  double value;        /* that number */
  bool reference;      /* the case's reference output, column by column */
  const tb_solution *solution;
  int output;          /* index into solution->outputs */
  int index;           /* 1-based entry of a list output */
  tb_output_kind kind;
} tb_expectation;
int tb_expectation_parse(const char *text, tb_expectation *x, char *why, size_t whylen);
/* The closed-form value for case c at time t (series); bead-model: is the
 * caller's (it needs a provider). */
int tb_expectation_value(const tb_expectation *x, const tb_case *c, double t, double *value, char *why, size_t whylen);
/* NULL when a control of this kind can be seen by the measure, else why not. */
const char *tb_control_applies(const char *kind, tb_measure m);
/* Whether check k can be evaluated for case c; else why, and which field
 * ("column", "expected", "measure") is at fault. */
int tb_check_validate(const tb_case_spec *c, const tb_check_spec *k, char *why, size_t whylen, const char **field);

/* The largest value of column x (n >= 8 rows at increasing times t) and its
 * time, between rows too (verification.c: the peak measures); NAN for both
 * when a value is not finite. TB_VERIFY_EINVAL for fewer rows. */
int tb_column_peak(const double *t, const double *x, size_t n, double *value, double *when);
/* The intervals in which tension column x (n rows at times t, increasing)
 * is zero, their start and end times by the slack-intervals rule
 * (docs/cases.md, "Checks"): up to max of them into start[], end[], their
 * number into *count (which may exceed max). TB_VERIFY_EINVAL on NULL or
 * n < 2. */
int tb_column_slack_intervals(const double *t, const double *x, size_t n, double *start, double *end, size_t max,
                              size_t *count);

#endif
