/* compare_test.h - helpers shared by the comparator's unit tests. */
#ifndef COMPARE_TEST_H
#define COMPARE_TEST_H

#include <criterion/criterion.h>
#include <criterion/logging.h>
#include <math.h>

#include "tb_test.h" /* assert_le, assert_ge, assert_rel */

/* Relative error |a - e| / |e|. */
static inline double rel_err(double a, double e) { return fabs(a - e) / fabs(e); }

/* Angle difference wrapped to [0, pi]. */
static inline double phase_err(double a, double e) { return fabs(remainder(a - e, 2.0 * 3.14159265358979323846)); }

#endif
