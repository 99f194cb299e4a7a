/* A program of a third party's: it links the installed verification engine
 * alone (no simulator), builds a record from its own arrays, and asks for a
 * built-in case's verdict. Exit 0 when the engine says what it must. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <tetherbench/tb_verify.h>

int main(void)
{
  printf("tetherbench %s (compiled against %s)\n", tb_version(), TB_VERSION_STRING);
  if (strcmp(tb_version(), TB_VERSION_STRING) != 0) return 1;
  tb_case *c = tb_case_create();
  /* libration-in-60deg's check is against a closed form (the libration
   * cases' bead-model: checks need the runner's linearised model) */
  if (tb_case_load(c, "libration-in-60deg")) {
    fprintf(stderr, "%s\n", tb_case_error(c));
    return 1;
  }
  const tb_case_spec *s = tb_case_get(c);
  /* the predicted libration frequency at 60 deg, from the engine's own vocabulary */
  const tb_solution *sol = tb_solution_find("libration");
  double keys[TB_SOLUTION_MAX_KEYS];
  unsigned char given[TB_SOLUTION_MAX_KEYS];
  tb_solution_result r;
  if (!sol || tb_solution_keys_of_case(sol, c, keys, NULL, 0)) return 1;
  for (int k = 0; k < sol->nkeys; k++) given[k] = !isnan(keys[k]);
  if (tb_solution_evaluate(sol, keys, given, &r)) return 1;
  double w = NAN;
  for (int i = 0; i < r.count; i++)
    if (!strcmp(r.outputs[i].name, "omega_at_amplitude")) w = r.outputs[i].v[0];
  /* "our simulator": a pure libration line, sampled as the case asks */
  const size_t rows = (size_t)floor(s->run.t_end / s->run.dt_out) + 1;
  double *t = malloc(rows * sizeof *t), *theta = malloc(rows * sizeof *theta);
  for (size_t k = 0; k < rows; k++) {
    t[k] = (double)k * s->run.dt_out;
    theta[k] = s->initial.theta * cos(w * t[k]);
  }
  tb_table *rec = tb_table_create();
  if (tb_table_add_column(rec, "t", t, rows) || tb_table_add_column(rec, "line.theta", theta, rows) ||
      tb_table_set_meta(rec, "case", s->id)) {
    fprintf(stderr, "%s\n", tb_table_error(rec));
    return 1;
  }
  tb_verification *v = tb_verification_create();
  if (tb_verification_run(v, c, rec)) {
    fprintf(stderr, "%s\n", tb_verification_error(v));
    return 1;
  }
  const tb_check_result *res = tb_verification_result(v, 0);
  printf("%s %s: measured %.15g, expected %.15g, %s\n", s->id, res->name, res->measured, res->expected,
         res->passed ? "pass" : "FAIL");
  const int ok = tb_verification_passed(v);
  tb_verification_free(v);
  tb_table_free(rec);
  tb_case_free(c);
  free(t);
  free(theta);
  return ok ? 0 : 1;
}
