/* tb_test.h - the float assertions every unit test of the project uses
 * (Criterion). NaN never passes any of them. */
#ifndef TB_TEST_H
#define TB_TEST_H

#include <criterion/criterion.h>
#include <math.h>

/* value <= bound. `what` says what is bounded. */
#define assert_le(what, value, bound)                                                             \
  do {                                                                                            \
    const double v_ = (value), b_ = (bound);                                                      \
    cr_assert(v_ <= b_, "%s = %.6e exceeds %.6e", (what), v_, b_);                               \
  } while (0)

/* value >= bound. */
#define assert_ge(what, value, bound)                                                             \
  do {                                                                                            \
    const double v_ = (value), b_ = (bound);                                                      \
    cr_assert(v_ >= b_, "%s = %.6e is below %.6e", (what), v_, b_);                              \
  } while (0)

/* |actual - expected| <= tol |expected|. */
#define assert_rel(actual, expected, tol)                                                         \
  do {                                                                                            \
    const double a_ = (actual), e_ = (expected), t_ = (tol);                                      \
    cr_assert(fabs(a_ - e_) <= t_ * fabs(e_), "%s = %.17g, expected %.17g (rel %.3g > %.3g)",     \
              #actual, a_, e_, fabs(a_ - e_) / fabs(e_), t_);                                     \
  } while (0)

#endif
