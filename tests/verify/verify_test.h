/* verify_test.h - helpers shared by the verification engine's unit tests. */
#ifndef VERIFY_TEST_H
#define VERIFY_TEST_H

#include "tb_test.h"
#include <criterion/criterion.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tb_verify.h"
#include "verify_impl.h"

#ifndef TB_SOURCE_DIR
#error "TB_SOURCE_DIR must name the source tree (tests/verify/CMakeLists.txt sets it)"
#endif

/* The gravity line every small case of the tests carries (Earth). */
#define EARTH "gravity: {mu: 3.986004418e+14, Re: 6378137.0}\n"
#define EARTH_MU 3.986004418e+14
#define EARTH_RE 6378137.0

/* Lines of a text (its '\n's): a check appended to it starts on the next. */
static inline int text_lines(const char *text)
{
  int n = 0;
  for (; *text; text++) n += *text == '\n';
  return n;
}

/* Parses text as source "t.yaml" and expects success; the caller frees the case. */
static inline tb_case *parse_ok(const char *text)
{
  tb_case *c = tb_case_create();
  cr_assert_not_null(c);
  const int s = tb_case_parse(c, "t.yaml", text, strlen(text));
  cr_assert_eq(s, TB_VERIFY_OK, "parse failed (%d): %s", s, tb_case_error(c));
  cr_assert_str_eq(tb_case_error(c), "", "no message after a success");
  cr_assert_not_null(tb_case_get(c));
  return c;
}

/* Parses length bytes of text as "t.yaml"; the status, and the message in err. */
static inline int parse_status(const char *text, size_t length, char *err, size_t errlen)
{
  tb_case *c = tb_case_create();
  cr_assert_not_null(c);
  const int s = tb_case_parse(c, "t.yaml", text, length);
  snprintf(err, errlen, "%s", tb_case_error(c));
  if (s != TB_VERIFY_OK) cr_expect_null(tb_case_get(c), "a failed parse holds no case");
  tb_case_free(c);
  return s;
}

/* Parses text (length bytes) and expects TB_VERIFY_ECASE with exactly this message. */
#define assert_parse_error_n(text, length, message)                                                  \
  do {                                                                                               \
    char e_[1024];                                                                                   \
    const int s_ = parse_status((text), (length), e_, sizeof e_);                                    \
    cr_assert_eq(s_, TB_VERIFY_ECASE, "parse must fail with '%s' (status %d: '%s')", (message), s_, e_); \
    cr_assert_str_eq(e_, (message));                                                                 \
  } while (0)
#define assert_parse_error(text, message)                                                            \
  do {                                                                                               \
    const char *tx_ = (text);                                                                        \
    assert_parse_error_n(tx_, strlen(tx_), message);                                                 \
  } while (0)

/* The same as a non-fatal expectation: every mismatch of a test is listed. */
#define expect_parse_error(text, message)                                                            \
  do {                                                                                               \
    char e_[1024];                                                                                   \
    const char *tx_ = (text);                                                                        \
    const int s_ = parse_status(tx_, strlen(tx_), e_, sizeof e_);                                    \
    cr_expect_eq(s_, TB_VERIFY_ECASE, "parse must fail with '%s' (status %d: '%s')", (message), s_, e_); \
    cr_expect_str_eq(e_, (message));                                                                 \
  } while (0)

/* The same with a formatted message (line numbers computed from the text). */
#define expect_parse_errorf(text, ...)                                                               \
  do {                                                                                               \
    char m_[1024];                                                                                   \
    snprintf(m_, sizeof m_, __VA_ARGS__);                                                            \
    expect_parse_error(text, m_);                                                                    \
  } while (0)

/* The smallest valid case: two bodies on a massless tether, spherical gravity,
 * a circular equatorial orbit. The error tests each change one thing. */
static const char minimal[] =
  "id: t\n"                                  /*  1 */
  EARTH                                      /*  2 */
  "orbit:\n"                                 /*  3 */
  "  altitude: 300.0e+3\n"                   /*  4 */
  "bodies:\n"                                /*  5 */
  "  - {name: a, mass: 1000}\n"              /*  6 */
  "  - {name: b, mass: 500}\n"               /*  7 */
  "tether:\n"                                /*  8 */
  "  - {name: s, length: 1000, EA: 2.0e+4}\n" /*  9 */
  "run:\n"                                   /* 10 */
  "  orbits: 2\n"                            /* 11 */
  "  dt_out: 10\n";                          /* 12 */

/* head followed by one check; its lines, from text_lines(head) + 1: checks,
 * name, measure, column, expected, tolerance, reason, then extra. */
static inline void one_check(char *text, size_t n, const char *head, const char *measure, const char *column,
                             const char *expected, const char *extra)
{
  snprintf(text, n,
           "%schecks:\n"
           "  - name: c\n"
           "    measure: %s\n"
           "    column: %s\n"
           "    expected: %s\n"
           "    tolerance: 1.0e-3\n"
           "    reason: r\n"
           "%s",
           head, measure, column, expected, extra ? extra : "");
}
enum { AT_NAME = 2, AT_MEASURE = 3, AT_COLUMN = 4, AT_EXPECTED = 5, AT_TOLERANCE = 6, AT_EXTRA = 8 };

/* head with that check must parse. */
#define expect_check_ok(head, measure, column, expected, extra)                                      \
  do {                                                                                               \
    char t_[8192], e_[1024];                                                                         \
    one_check(t_, sizeof t_, (head), (measure), (column), (expected), (extra));                      \
    const int s_ = parse_status(t_, strlen(t_), e_, sizeof e_);                                      \
    cr_expect_eq(s_, TB_VERIFY_OK, "%s / %s / %s must be accepted: %s", (measure), (column), (expected), e_); \
  } while (0)

/* head with that check must be refused at checks[0].FIELD, on the line at
 * offset `at` from the check, with exactly the reason why. */
#define expect_check_error(head, measure, column, expected, extra, field, at, why)                   \
  do {                                                                                               \
    char t_[8192];                                                                                   \
    const char *h_ = (head);                                                                         \
    one_check(t_, sizeof t_, h_, (measure), (column), (expected), (extra));                          \
    expect_parse_errorf(t_, "t.yaml:%d: checks[0].%s: %s", text_lines(h_) + (at), (field), (why));   \
  } while (0)

/* Writes length bytes to a fresh temporary file; returns its path (free it, unlink it). */
static inline char *write_temp(const char *text, size_t length)
{
  const char *base = getenv("TMPDIR");
  char *path = malloc(512);
  cr_assert_not_null(path);
  snprintf(path, 512, "%s/tb_verifytest_XXXXXX", base && *base ? base : "/tmp");
  const int fd = mkstemp(path);
  cr_assert_geq(fd, 0, "mkstemp %s", path);
  FILE *f = fdopen(fd, "wb");
  cr_assert_not_null(f);
  cr_assert_eq(fwrite(text, 1, length, f), length);
  cr_assert_eq(fclose(f), 0);
  return path;
}

/* Reads a whole file (NUL-terminated); NULL when it cannot be read. */
static inline char *read_whole(const char *path)
{
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  size_t cap = 4096, n = 0;
  char *buf = malloc(cap);
  for (size_t got; buf && (got = fread(buf + n, 1, cap - n - 1, f)) > 0;) {
    n += got;
    if (cap - n - 1 == 0) {
      char *bigger = realloc(buf, cap * 2);
      if (!bigger) free(buf);
      buf = bigger;
      cap *= 2;
    }
  }
  fclose(f);
  if (buf) buf[n] = 0;
  return buf;
}

#endif
