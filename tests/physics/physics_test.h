/* physics_test.h - helpers of the physics layer's unit tests. */
#ifndef PHYSICS_TEST_H
#define PHYSICS_TEST_H

#include <criterion/criterion.h>

#include "tb_test.h"
#include <float.h>
#include <math.h>
#include <stdbool.h>

/* Earth, as the design brief fixes it (the values are the test's own, not
 * read from the header under test). */
#define T_MU 3.986004418e14
#define T_RE 6378137.0
#define T_J2 1.08262668e-3
#define T_J3 -2.53265649e-6
#define T_J4 -1.61962159e-6

static inline double norm3(const double *a) { return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

static inline double diff3(const double *a, const double *b)
{
  const double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  return norm3(d);
}

#endif
