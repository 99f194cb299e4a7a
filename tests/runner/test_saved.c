/*
 * test_saved.c - verdicts and study resolutions as bytes (tb_verify.h:
 * tb_verification_save/restore, tb_study_resolution_save/restore), the
 * form in which results travel from the process that ran them to process
 * 0 of an MPI job: restored, they are what was saved, down to the bit, and
 * bytes of another case, another resolution or a cut message are refused.
 */
#include <stdlib.h>
#include <string.h>

#include "tb_runner.h"
#include "tb_test.h"

static tb_case *load(const char *id)
{
  tb_case *c = tb_case_create();
  cr_assert_eq(tb_case_load(c, id), TB_VERIFY_OK, "%s", tb_case_error(c));
  return c;
}

/* The suite's verdict on case id, run by its own simulator. */
static tb_verification *verdict(tb_runner *r, const tb_case *c)
{
  tb_table *t = tb_table_create();
  char message[1024] = "";
  cr_assert_eq(tb_runner_provide_record(c, t, r, message, sizeof message), 0, "%s", message);
  tb_verification *v = tb_verification_create();
  tb_verification_set_linear_modes(v, tb_runner_provide_modes, r);
  cr_assert_eq(tb_verification_run(v, c, t), TB_VERIFY_OK, "%s", tb_verification_error(v));
  tb_table_free(t);
  return v;
}

Test(saved, verdict_round_trip)
{
  tb_runner *r = tb_runner_create();
  tb_case *c = load("libration-in-1km");
  tb_verification *v = verdict(r, c);
  void *bytes = NULL;
  size_t size = 0;
  cr_assert_eq(tb_verification_save(v, c, &bytes, &size), TB_VERIFY_OK);
  /* the same case, read again (as process 0 does): another copy of its reasons */
  tb_case *again = load("libration-in-1km");
  tb_verification *w = tb_verification_create();
  cr_assert_eq(tb_verification_restore(w, again, bytes, size), TB_VERIFY_OK, "%s", tb_verification_error(w));
  cr_assert_eq(tb_verification_count(w), tb_verification_count(v));
  cr_assert_gt(tb_verification_count(w), 1, "a case with several checks");
  cr_assert_eq(tb_verification_passed(w), tb_verification_passed(v));
  for (int i = 0; i < tb_verification_count(v); i++) {
    const tb_check_result *a = tb_verification_result(v, i), *b = tb_verification_result(w, i);
    cr_assert_str_eq(b->name, a->name);
    cr_assert_eq(memcmp(&b->measured, &a->measured, sizeof a->measured), 0, "%s: measured, bit for bit", a->name);
    cr_assert_eq(memcmp(&b->expected, &a->expected, sizeof a->expected), 0, "%s: expected", a->name);
    cr_assert_eq(memcmp(&b->rel_error, &a->rel_error, sizeof a->rel_error), 0, "%s: error", a->name);
    cr_assert_eq(b->tolerance, a->tolerance);
    cr_assert_eq(b->passed, a->passed);
    cr_assert_eq(b->applicable, a->applicable);
    cr_assert_str_eq(b->reason, a->reason);
    /* the reason is the restoring process's own copy, not a pointer from elsewhere */
    cr_assert(b->reason >= (const char *)tb_case_get(again) &&
                  b->reason < (const char *)tb_case_get(again) + sizeof(tb_case_spec),
              "%s: the reason points into the case restored against", a->name);
    cr_assert_str_eq(b->hint, a->hint);
  }
  /* negative controls: a cut message, another magic, a case with fewer checks */
  tb_verification *x = tb_verification_create();
  cr_assert_eq(tb_verification_restore(x, again, bytes, size - 1), TB_VERIFY_EINVAL);
  cr_assert_eq(tb_verification_count(x), 0, "nothing restored from refused bytes");
  ((char *)bytes)[0] ^= 1;
  cr_assert_eq(tb_verification_restore(x, again, bytes, size), TB_VERIFY_EINVAL);
  ((char *)bytes)[0] ^= 1;
  tb_case *other = load("planar-equatorial-j3");
  cr_assert_lt(tb_case_get(other)->nchecks, tb_case_get(c)->nchecks, "the control needs fewer checks");
  cr_assert_eq(tb_verification_restore(x, other, bytes, size), TB_VERIFY_EINVAL, "a verdict on another case");
  free(bytes);
  tb_verification_free(x);
  tb_verification_free(w);
  tb_verification_free(v);
  tb_case_free(other);
  tb_case_free(again);
  tb_case_free(c);
  tb_runner_free(r);
}

Test(saved, study_resolution_round_trip)
{
  tb_runner *r = tb_runner_create();
  tb_case *c = load("modes-longitudinal-fixed");
  const int beads[3] = {2, 4, 8};
  /* a: every resolution run here; b: resolution 2 restored from a's bytes */
  tb_study *a = tb_study_create(), *b = tb_study_create();
  cr_assert_eq(tb_study_begin(a, c, beads, 3), TB_VERIFY_OK, "%s", tb_study_error(a));
  cr_assert_eq(tb_study_begin(b, c, beads, 3), TB_VERIFY_OK, "%s", tb_study_error(b));
  for (int i = 0; i < 3; i++)
    cr_assert_eq(tb_study_resolution(a, c, i, tb_runner_provide_record, tb_runner_provide_modes, r), TB_VERIFY_OK,
                 "%s", tb_study_error(a));
  for (int i = 0; i < 2; i++)
    cr_assert_eq(tb_study_resolution(b, c, i, tb_runner_provide_record, tb_runner_provide_modes, r), TB_VERIFY_OK);
  void *bytes = NULL;
  size_t size = 0;
  cr_assert_eq(tb_study_resolution_save(a, 2, &bytes, &size), TB_VERIFY_OK);
  /* negative controls first: another index, a cut message */
  cr_assert_eq(tb_study_resolution_restore(b, 1, bytes, size), TB_VERIFY_EINVAL, "resolution 2's bytes as 1");
  cr_assert_eq(tb_study_resolution_restore(b, 2, bytes, size - 1), TB_VERIFY_EINVAL);
  cr_assert_eq(tb_study_resolution_restore(b, 2, bytes, size), TB_VERIFY_OK, "%s", tb_study_error(b));
  cr_assert_eq(tb_study_end(a, NAN, 0.25), TB_VERIFY_OK, "%s", tb_study_error(a));
  cr_assert_eq(tb_study_end(b, NAN, 0.25), TB_VERIFY_OK, "%s", tb_study_error(b));
  cr_assert_gt(tb_study_mode_count(a), 0);
  cr_assert_eq(tb_study_mode_count(b), tb_study_mode_count(a));
  for (int m = 0; m < tb_study_mode_count(a); m++) {
    const tb_study_mode *x = tb_study_mode_at(a, m), *y = tb_study_mode_at(b, m);
    cr_assert_eq(memcmp(x->measured, y->measured, sizeof x->measured), 0, "%s: measured at every N", x->name);
    cr_assert_eq(memcmp(x->beads, y->beads, sizeof x->beads), 0);
    cr_assert_eq(memcmp(&x->fit.order, &y->fit.order, sizeof x->fit.order), 0, "%s: the same fitted order", x->name);
  }
  /* a study of another case (other checks) refuses the bytes */
  tb_case *other = load("modes-lateral-free");
  tb_study *o = tb_study_create();
  cr_assert_eq(tb_study_begin(o, other, beads, 3), TB_VERIFY_OK, "%s", tb_study_error(o));
  cr_assert_neq(tb_study_mode_count(o), tb_study_mode_count(a), "the control needs another number of checks");
  cr_assert_eq(tb_study_resolution_restore(o, 2, bytes, size), TB_VERIFY_EINVAL);
  free(bytes);
  tb_study_free(o);
  tb_study_free(b);
  tb_study_free(a);
  tb_case_free(other);
  tb_case_free(c);
  tb_runner_free(r);
}

Test(saved, history_level_round_trip)
{
  tb_runner *r = tb_runner_create();
  tb_case *c = load("wg3-massless");
  const double rtol[3] = {1e-6, 1e-7, 1e-8};
  tb_study *a = tb_study_create(), *b = tb_study_create();
  cr_assert_eq(tb_study_histories_begin(a, c, TB_STUDY_IN_RTOL, rtol, 3, NULL, 0), TB_VERIFY_OK, "%s",
               tb_study_error(a));
  cr_assert_eq(tb_study_histories_begin(b, c, TB_STUDY_IN_RTOL, rtol, 3, NULL, 0), TB_VERIFY_OK);
  for (int i = 0; i < 3; i++)
    cr_assert_eq(tb_study_histories_resolution(a, c, i, tb_runner_provide_record, r), TB_VERIFY_OK, "%s",
                 tb_study_error(a));
  for (int i = 1; i < 3; i++) cr_assert_eq(tb_study_histories_resolution(b, c, i, tb_runner_provide_record, r), 0);
  void *bytes = NULL;
  size_t size = 0;
  cr_assert_eq(tb_study_resolution_save(a, 0, &bytes, &size), TB_VERIFY_OK);
  cr_assert_gt(size, 1000 * sizeof(double), "a whole record travels (t and six columns, 1087 rows)");
  /* negative controls: another level, a cut record, a frequency study */
  cr_assert_eq(tb_study_resolution_restore(b, 1, bytes, size), TB_VERIFY_EINVAL);
  cr_assert_eq(tb_study_resolution_restore(b, 0, bytes, size - sizeof(double)), TB_VERIFY_EINVAL);
  tb_study *f = tb_study_create();
  tb_case *modes = load("modes-longitudinal-fixed");
  const int beads[3] = {2, 4, 8};
  cr_assert_eq(tb_study_begin(f, modes, beads, 3), TB_VERIFY_OK);
  cr_assert_eq(tb_study_resolution_restore(f, 0, bytes, size), TB_VERIFY_EINVAL, "a record into a frequency study");
  cr_assert_eq(tb_study_resolution_restore(b, 0, bytes, size), TB_VERIFY_OK, "%s", tb_study_error(b));
  cr_assert_eq(tb_study_histories_end(a, NAN, 0), TB_VERIFY_OK, "%s", tb_study_error(a));
  cr_assert_eq(tb_study_histories_end(b, NAN, 0), TB_VERIFY_OK, "%s", tb_study_error(b));
  cr_assert_eq(tb_study_history_count(a), 6);
  cr_assert_eq(tb_study_history_count(b), 6);
  for (int h = 0; h < 6; h++) {
    const tb_study_history *x = tb_study_history_at(a, h), *y = tb_study_history_at(b, h);
    cr_assert_eq(memcmp(x->difference, y->difference, sizeof x->difference), 0, "%s", x->column);
    cr_assert_gt(x->difference[0], 0, "%s: the levels differ", x->column);
  }
  free(bytes);
  tb_study_free(f);
  tb_study_free(b);
  tb_study_free(a);
  tb_case_free(modes);
  tb_case_free(c);
  tb_runner_free(r);
}
