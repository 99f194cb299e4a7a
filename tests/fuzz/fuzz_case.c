/* Fuzz target: case files (verify/case.c) from arbitrary bytes. A case that
 * parses is walked whole (every check's expectation evaluated against its
 * solution, bead counts changed) so that the validation paths run too. */
#include <stddef.h>
#include <stdint.h>

#include "tb_verify.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  tb_case *c = tb_case_create();
  if (!c) return 0;
  if (tb_case_parse(c, "fuzz.yaml", (const char *)data, size) == TB_VERIFY_OK) {
    const tb_case_spec *s = tb_case_get(c);
    volatile double sink = s->run.t_end + s->radius;
    for (int i = 0; i < s->nchecks; i++) sink += s->checks[i].tolerance;
    for (int i = 0; i < tb_solution_count(); i++) {
      double keys[TB_SOLUTION_MAX_KEYS];
      tb_solution_keys_of_case(tb_solution_at(i), c, keys, NULL, 0);
    }
    tb_case *copy = tb_case_create();
    if (copy && tb_case_copy(copy, c) == TB_VERIFY_OK) {
      tb_case_set_beads(copy, 3);
      tb_case_set_run(copy, "bdf", 1e-9, 100.0, 10.0);
    }
    tb_case_free(copy);
    (void)sink;
  }
  (void)tb_case_error(c);
  tb_case_free(c);
  return 0;
}
