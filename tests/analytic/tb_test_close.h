/* tb_test_close.h - float comparison asserts shared by the analytic tests. */
#ifndef TB_TEST_CLOSE_H
#define TB_TEST_CLOSE_H

#include <criterion/criterion.h>
#include <math.h>

#include "tb_test.h" /* assert_rel, assert_le, assert_ge */

/* |actual - expected| <= tol; NaN never passes. */
#define assert_abs(actual, expected, tol)                                                          \
  do {                                                                                             \
    double a_ = (actual), e_ = (expected), t_ = (tol);                                             \
    cr_assert(fabs(a_ - e_) <= t_, "%s = %.17g, expected %.17g (abs %.3g > %.3g)", #actual, a_,    \
              e_, fabs(a_ - e_), t_);                                                              \
  } while (0)

#define assert_status(call, expected)                                                              \
  do {                                                                                             \
    int s_ = (call);                                                                               \
    cr_assert_eq(s_, (expected), "%s returned %d, expected %d", #call, s_, (expected));            \
  } while (0)

#endif
