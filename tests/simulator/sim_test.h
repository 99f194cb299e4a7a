/* sim_test.h - helpers shared by the simulator's unit tests. */
#ifndef SIM_TEST_H
#define SIM_TEST_H

#include <criterion/criterion.h>
#include <float.h>
#include <stdbool.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tb_simulator.h"

/* Earth, as in docs/DESIGN section 3. */
#define T_MU 3.986004418e14
#define T_RE 6378137.0
#define T_J2 1.08262668e-3
#define T_J3 -2.53265649e-6
#define T_J4 -1.61962159e-6
#define T_R300 (T_RE + 300e3)

/* value <= bound; NaN never passes. `what` says what is bounded. */
#define assert_le(what, value, bound)                                                             \
  do {                                                                                            \
    const double v_ = (value), b_ = (bound);                                                      \
    cr_assert(v_ <= b_, "%s = %.6e exceeds %.6e", (what), v_, b_);                               \
  } while (0)

/* value >= bound; NaN never passes. */
#define assert_ge(what, value, bound)                                                             \
  do {                                                                                            \
    const double v_ = (value), b_ = (bound);                                                      \
    cr_assert(v_ >= b_, "%s = %.6e is below %.6e", (what), v_, b_);                              \
  } while (0)

/* |actual - expected| <= tol |expected|; NaN never passes. */
#define assert_rel(actual, expected, tol)                                                         \
  do {                                                                                            \
    const double a_ = (actual), e_ = (expected), t_ = (tol);                                      \
    cr_assert(fabs(a_ - e_) <= t_ * fabs(e_), "%s = %.17g, expected %.17g (rel %.3g > %.3g)",     \
              #actual, a_, e_, fabs(a_ - e_) / fabs(e_), t_);                                     \
  } while (0)

/* A call returning a status, with the system's message on mismatch. */
#define assert_sim(sys, call, expected)                                                           \
  do {                                                                                            \
    const int s_ = (call);                                                                        \
    cr_assert_eq(s_, (expected), "%s returned %d, expected %d (%s)", #call, s_, (expected),       \
                 tb_system_error(sys));                                                           \
  } while (0)

static inline double norm3(const double *a) { return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

static inline double diff3(const double *a, const double *b)
{
  const double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  return norm3(d);
}

/* A fresh scratch directory per test (Criterion runs tests in separate
 * processes; ctest may run several test programs at once). */
typedef struct {
  char dir[512];
} scratch_dir;

static inline void scratch_make(scratch_dir *s)
{
  const char *base = getenv("TMPDIR");
  snprintf(s->dir, sizeof s->dir, "%s/tb_simtest_XXXXXX", base && *base ? base : "/tmp");
  cr_assert_not_null(mkdtemp(s->dir), "mkdtemp(%s) failed", s->dir);
}

static inline void scratch_path(const scratch_dir *s, const char *name, char *out, size_t n)
{
  snprintf(out, n, "%s/%s", s->dir, name);
}

/* A call fails with the given status and exact message. */
#define assert_error(sys, call, status, message)                                                 \
  do {                                                                                            \
    const int s_ = (call);                                                                        \
    cr_assert_eq(s_, (status), "%s returned %d, expected %d", #call, s_, (status));               \
    cr_assert_str_eq(tb_system_error(sys), (message), "%s: message", #call);                     \
  } while (0)

#endif
