/* cli_test.h - helpers shared by the CLI's unit tests. */
#ifndef CLI_TEST_H
#define CLI_TEST_H

#include <criterion/criterion.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "case.h"

/* |actual - expected| <= tol |expected|; NaN never passes. */
#define assert_rel(actual, expected, tol)                                                         \
  do {                                                                                            \
    const double a_ = (actual), e_ = (expected), t_ = (tol);                                      \
    cr_assert(fabs(a_ - e_) <= t_ * fabs(e_), "%s = %.17g, expected %.17g (rel %.3g > %.3g)",     \
              #actual, a_, e_, fabs(a_ - e_) / fabs(e_), t_);                                     \
  } while (0)

/* Parses text as source "t.yaml" and expects success. */
static inline void parse_ok(const char *text, tb_case *c)
{
  char err[1024] = "";
  const int s = tb_case_parse("t.yaml", text, strlen(text), c, err, sizeof err);
  cr_assert_eq(s, 0, "parse failed: %s", err);
}

/* Parses text as source "t.yaml" and expects exactly this message. */
#define assert_parse_error(text, message)                                                        \
  do {                                                                                            \
    tb_case c_;                                                                                   \
    char err_[1024] = "";                                                                         \
    const char *t_ = (text);                                                                      \
    const int s_ = tb_case_parse("t.yaml", t_, strlen(t_), &c_, err_, sizeof err_);               \
    cr_assert_eq(s_, -1, "parse must fail (expected '%s')", (message));                          \
    cr_assert_str_eq(err_, (message));                                                            \
  } while (0)

/* The same as a non-fatal expectation: every mismatch of a test is listed. */
#define expect_parse_error(text, message)                                                        \
  do {                                                                                            \
    tb_case c_;                                                                                   \
    char err_[1024] = "";                                                                         \
    const char *t_ = (text);                                                                      \
    const int s_ = tb_case_parse("t.yaml", t_, strlen(t_), &c_, err_, sizeof err_);               \
    cr_expect_eq(s_, -1, "parse must fail (expected '%s')", (message));                          \
    cr_expect_str_eq(err_, (message));                                                            \
  } while (0)

#endif
