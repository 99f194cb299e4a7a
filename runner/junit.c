/*
 * junit.c - check results (tetherbench::verify) as a JUnit XML report
 * (tb_runner.h, "JUnit XML reports"; docs/user-guide.md, "CI integration:
 * JUnit XML"), written atomically through runner_impl.h.
 */
#include "tb_runner.h"

#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "runner_impl.h"

/* ---- escaping ---- */

/* Length of the well-formed UTF-8 sequence at s that is an XML 1.0 Char
 * (no surrogates, overlongs, U+FFFE/U+FFFF or code points past U+10FFFF),
 * or 0. */
static size_t utf8_char(const unsigned char *s)
{
  unsigned cp;
  size_t n;
  if (s[0] < 0x80) return 1;
  if (s[0] >= 0xc2 && s[0] <= 0xdf) cp = s[0] & 0x1fu, n = 2;
  else if (s[0] >= 0xe0 && s[0] <= 0xef) cp = s[0] & 0x0fu, n = 3;
  else if (s[0] >= 0xf0 && s[0] <= 0xf4) cp = s[0] & 0x07u, n = 4;
  else return 0;
  for (size_t i = 1; i < n; i++) {
    if ((s[i] & 0xc0) != 0x80) return 0; /* also stops at the terminating NUL */
    cp = cp << 6 | (s[i] & 0x3fu);
  }
  if ((n == 3 && cp < 0x800) || (n == 4 && (cp < 0x10000 || cp > 0x10ffff))) return 0;
  if ((cp >= 0xd800 && cp <= 0xdfff) || cp == 0xfffe || cp == 0xffff) return 0;
  return n;
}

size_t tb_junit_escape(char *out, size_t size, const char *text)
{
  size_t o = 0;
#define PUT(str, len)                                                                                                 \
  do {                                                                                                                \
    for (size_t q_ = 0; q_ < (len); q_++, o++)                                                                        \
      if (out && o + 1 < size) out[o] = (str)[q_];                                                                    \
  } while (0)
  const unsigned char *s = (const unsigned char *)(text ? text : "");
  while (*s) {
    const unsigned char c = *s;
    const char *e = NULL;
    char hex[8];
    switch (c) {
    case '&': e = "&amp;"; break;
    case '<': e = "&lt;"; break;
    case '>': e = "&gt;"; break;
    case '"': e = "&quot;"; break;
    case '\'': e = "&apos;"; break;
    case '\t': e = "&#9;"; break;  /* as references: attribute values keep them */
    case '\n': e = "&#10;"; break;
    case '\r': e = "&#13;"; break;
    default: break;
    }
    if (e) {
      PUT(e, strlen(e));
      s++;
      continue;
    }
    const size_t n = c < 0x20 || c == 0x7f ? 0 : utf8_char(s);
    if (n == 0) {
      /* not allowed in XML 1.0 (a control character) or not UTF-8: shown
       * as \xHH, as the command shows such bytes on a terminal */
      snprintf(hex, sizeof hex, "\\x%02x", c);
      PUT(hex, 4);
      s++;
      continue;
    }
    PUT((const char *)s, n);
    s += n;
  }
#undef PUT
  if (out && size) out[o < size ? o : size - 1] = 0;
  return o;
}

/* ---- a growing string ---- */

typedef struct {
  char *s;
  size_t n, cap;
  bool nomem;
} strbuf;

static void sb_append(strbuf *b, const char *s, size_t n)
{
  if (b->nomem) return;
  if (b->n + n + 1 > b->cap) {
    size_t cap = b->cap ? b->cap : 1024;
    while (cap < b->n + n + 1) cap *= 2;
    char *p = realloc(b->s, cap);
    if (!p) {
      b->nomem = true;
      return;
    }
    b->s = p;
    b->cap = cap;
  }
  memcpy(b->s + b->n, s, n);
  b->n += n;
  b->s[b->n] = 0;
}

__attribute__((format(printf, 2, 3))) static void sb_printf(strbuf *b, const char *fmt, ...)
{
  char small[512];
  va_list ap;
  va_start(ap, fmt);
  const int n = vsnprintf(small, sizeof small, fmt, ap);
  va_end(ap);
  if (n < 0) return;
  if ((size_t)n < sizeof small) {
    sb_append(b, small, (size_t)n);
    return;
  }
  char *big = malloc((size_t)n + 1);
  if (!big) {
    b->nomem = true;
    return;
  }
  va_start(ap, fmt);
  vsnprintf(big, (size_t)n + 1, fmt, ap);
  va_end(ap);
  sb_append(b, big, (size_t)n);
  free(big);
}

static void sb_puts(strbuf *b, const char *s) { sb_append(b, s, strlen(s)); }

/* text, escaped (as an attribute value) */
static void sb_escaped(strbuf *b, const char *text)
{
  const size_t n = tb_junit_escape(NULL, 0, text);
  char *e = malloc(n + 1);
  if (!e) {
    b->nomem = true;
    return;
  }
  tb_junit_escape(e, n + 1, text);
  sb_append(b, e, n);
  free(e);
}

/* text, escaped as character data: newlines and tabs as themselves */
static void sb_text(strbuf *b, const char *text)
{
  const char *p = text;
  while (*p) {
    const size_t n = strcspn(p, "\n\t");
    char *piece = strndup(p, n);
    if (!piece) {
      b->nomem = true;
      return;
    }
    sb_escaped(b, piece);
    free(piece);
    p += n;
    if (*p) sb_append(b, p++, 1);
  }
}

static void sb_free(strbuf *b)
{
  free(b->s);
  *b = (strbuf){0};
}

/* ---- the report ---- */

typedef struct {
  int tests, failures, errors, skipped;
  double seconds;
} counts;

struct tb_junit {
  char error[4096 + 512];
  char *name;
  strbuf body;          /* the finished testsuites */
  strbuf props, cases;  /* the open testsuite's properties and testcases */
  char *suite;          /* the open testsuite's name, NULL: none open */
  counts all, now;
};

__attribute__((format(printf, 3, 4))) static int jfail(tb_junit *j, int status, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(j->error, sizeof j->error, fmt, ap);
  va_end(ap);
  return status;
}

tb_junit *tb_junit_create(const char *name)
{
  tb_junit *j = calloc(1, sizeof *j);
  if (!j) return NULL;
  j->name = strdup(name ? name : "tetherbench");
  if (!j->name) {
    free(j);
    return NULL;
  }
  return j;
}

void tb_junit_free(tb_junit *j)
{
  if (!j) return;
  sb_free(&j->body);
  sb_free(&j->props);
  sb_free(&j->cases);
  free(j->suite);
  free(j->name);
  free(j);
}

const char *tb_junit_error(const tb_junit *j) { return j ? j->error : "no JUnit report (NULL)"; }

int tb_junit_check_path(tb_junit *j, const char *path)
{
  if (!j) return TB_RUNNER_EINVAL;
  j->error[0] = 0;
  if (!path) return jfail(j, TB_RUNNER_EINVAL, "tb_junit_check_path: no path");
  char msg[sizeof j->error];
  if (tb_atomic_check(path, msg, sizeof msg)) return jfail(j, TB_RUNNER_EIO, "%s", msg);
  return TB_RUNNER_OK;
}

static void put_attribute(strbuf *b, const char *name, const char *value)
{
  sb_printf(b, " %s=\"", name);
  sb_escaped(b, value);
  sb_puts(b, "\"");
}

static void put_seconds(strbuf *b, double s) { sb_printf(b, " time=\"%.3f\"", isfinite(s) && s > 0 ? s : 0.0); }

static void put_counts(strbuf *b, const counts *c)
{
  sb_printf(b, " tests=\"%d\" failures=\"%d\" errors=\"%d\" skipped=\"%d\"", c->tests, c->failures, c->errors,
            c->skipped);
  put_seconds(b, c->seconds);
}

int tb_junit_begin_suite(tb_junit *j, const char *name)
{
  if (!j) return TB_RUNNER_EINVAL;
  j->error[0] = 0;
  if (!name) return jfail(j, TB_RUNNER_EINVAL, "tb_junit_begin_suite: no name");
  if (j->suite) return jfail(j, TB_RUNNER_EINVAL, "tb_junit_begin_suite: testsuite %s is still open", j->suite);
  if (!(j->suite = strdup(name))) return jfail(j, TB_RUNNER_ENOMEM, "out of memory");
  j->now = (counts){0};
  return TB_RUNNER_OK;
}

static int need_suite(tb_junit *j, const char *what)
{
  if (!j) return TB_RUNNER_EINVAL;
  j->error[0] = 0;
  if (!j->suite) return jfail(j, TB_RUNNER_EINVAL, "%s: no testsuite open (tb_junit_begin_suite)", what);
  return TB_RUNNER_OK;
}

int tb_junit_property(tb_junit *j, const char *name, const char *value)
{
  int status = need_suite(j, "tb_junit_property");
  if (status) return status;
  if (!name || !value) return jfail(j, TB_RUNNER_EINVAL, "tb_junit_property: no name or no value");
  sb_puts(&j->props, "      <property");
  put_attribute(&j->props, "name", name);
  put_attribute(&j->props, "value", value);
  sb_puts(&j->props, "/>\n");
  return TB_RUNNER_OK;
}

/* A property "prefix.key" with a number at 17 significant digits. */
static void number_property(tb_junit *j, const char *prefix, const char *key, double v)
{
  char name[3 * TB_NAME_MAX + 64], value[32]; /* a column name (2 TB_NAME_MAX) and a suffix */
  snprintf(name, sizeof name, "%s.%s", prefix, key);
  snprintf(value, sizeof value, "%.17g", v);
  tb_junit_property(j, name, value);
}

static void text_property(tb_junit *j, const char *prefix, const char *key, const char *v)
{
  char name[3 * TB_NAME_MAX + 64];
  snprintf(name, sizeof name, "%s.%s", prefix, key);
  tb_junit_property(j, name, v);
}

/* <testcase ...> with one child element of kind (NULL: none). */
static void put_testcase(tb_junit *j, const char *name, const char *kind, const char *message, const char *type,
                         const char *text)
{
  strbuf *b = &j->cases;
  sb_puts(b, "    <testcase");
  put_attribute(b, "classname", j->suite);
  put_attribute(b, "name", name);
  put_seconds(b, 0);
  j->now.tests++;
  if (!kind) {
    sb_puts(b, "/>\n");
    return;
  }
  sb_printf(b, ">\n      <%s", kind);
  put_attribute(b, "message", message);
  if (type) put_attribute(b, "type", type);
  if (text && *text) {
    sb_puts(b, ">");
    sb_text(b, text);
    sb_printf(b, "</%s>\n", kind);
  } else {
    sb_puts(b, "/>\n");
  }
  sb_puts(b, "    </testcase>\n");
  if (!strcmp(kind, "failure")) j->now.failures++;
  else if (!strcmp(kind, "error")) j->now.errors++;
  else j->now.skipped++;
}

int tb_junit_add_verification(tb_junit *j, const tb_verification *v)
{
  int status = need_suite(j, "tb_junit_add_verification");
  if (status) return status;
  if (!v) return jfail(j, TB_RUNNER_EINVAL, "tb_junit_add_verification: no verification");
  for (int i = 0; i < tb_verification_count(v); i++) {
    const tb_check_result *r = tb_verification_result(v, i);
    const char *result = !r->applicable ? "n/a" : r->passed ? "pass" : "fail";
    number_property(j, r->name, "measured", r->measured);
    number_property(j, r->name, "expected", r->expected);
    number_property(j, r->name, "error", r->rel_error);
    number_property(j, r->name, "tolerance", r->tolerance);
    text_property(j, r->name, "result", result);
  }
  for (int i = 0; i < tb_verification_count(v); i++) {
    const tb_check_result *r = tb_verification_result(v, i);
    const char *reason = r->reason ? r->reason : "";
    if (!r->applicable) {
      put_testcase(j, r->name, "skipped", *r->hint ? r->hint : "the check does not apply to this record", NULL, NULL);
    } else if (r->passed) {
      put_testcase(j, r->name, NULL, NULL, NULL, NULL);
    } else {
      char message[1024];
      snprintf(message, sizeof message,
               "measured %.17g, expected %.17g: error %.3g against a tolerance of %.3g (tolerance: %s)", r->measured,
               r->expected, r->rel_error, r->tolerance, reason);
      strbuf text = {0};
      sb_printf(&text, "measured  %.17g\nexpected  %.17g\nerror     %.17g\ntolerance %.17g\n", r->measured,
                r->expected, r->rel_error, r->tolerance);
      sb_printf(&text, "tolerance: %s\n", reason);
      if (*r->hint) sb_printf(&text, "likely cause: %s\n", r->hint);
      if (text.nomem) j->cases.nomem = true;
      put_testcase(j, r->name, "failure", message, "tolerance", text.s);
      sb_free(&text);
    }
  }
  return TB_RUNNER_OK;
}

int tb_junit_add_study(tb_junit *j, const tb_study *st, double expect_order, double order_tolerance)
{
  int status = need_suite(j, "tb_junit_add_study");
  if (status) return status;
  if (!st) return jfail(j, TB_RUNNER_EINVAL, "tb_junit_add_study: no study");
  for (int m = 0; m < tb_study_mode_count(st); m++) {
    const tb_study_mode *sm = tb_study_mode_at(st, m);
    text_property(j, sm->name, "expected_from", sm->expected_from);
    if (sm->fitted) {
      number_property(j, sm->name, "order", sm->fit.order);
      number_property(j, sm->name, "order_stderr", sm->fit.order_stderr);
      number_property(j, sm->name, "extrapolated", sm->fit.extrapolated);
      number_property(j, sm->name, "extrapolation_error", sm->fit.extrap_error);
    }
    if (!isnan(expect_order) && !sm->every_n) {
      number_property(j, sm->name, "expected_order", expect_order);
      number_property(j, sm->name, "order_tolerance", order_tolerance);
    }
    for (int q = 0; q < sm->count; q++) {
      char prefix[TB_NAME_MAX + 32];
      snprintf(prefix, sizeof prefix, "%s.N%d", sm->name, sm->beads[q]);
      number_property(j, prefix, "measured", sm->measured[q]);
      number_property(j, prefix, "expected", sm->expected[q]);
      number_property(j, prefix, "error", fabs(sm->measured[q] - sm->expected[q]) / fabs(sm->expected[q]));
      text_property(j, prefix, "result", sm->passed[q] ? "pass" : "fail");
    }
  }
  for (int m = 0; m < tb_study_mode_count(st); m++) {
    const tb_study_mode *sm = tb_study_mode_at(st, m);
    strbuf failed_at = {0};
    for (int q = 0; sm->every_n && q < sm->count; q++)
      if (!sm->passed[q]) sb_printf(&failed_at, "%s%d", failed_at.n ? ", " : "", sm->beads[q]);
    strbuf text = {0};
    if (sm->fitted) {
      if (isnan(sm->fit.order_stderr)) sb_printf(&text, "observed order %.17g (two points)\n", sm->fit.order);
      else sb_printf(&text, "observed order %.17g +- %.17g\n", sm->fit.order, sm->fit.order_stderr);
      sb_printf(&text, "Richardson %.17g +- %.17g\n", sm->fit.extrapolated, sm->fit.extrap_error);
    }
    for (int q = 0; q < sm->count; q++)
      sb_printf(&text, "N = %d: measured %.17g, expected %.17g: %s\n", sm->beads[q], sm->measured[q], sm->expected[q],
                sm->passed[q] ? "pass" : "fail");
    char message[1024];
    if (failed_at.n) {
      snprintf(message, sizeof message, "fails at N = %s (%s must pass at every N)", failed_at.s, sm->name);
      put_testcase(j, sm->name, "failure", message, "every-n", text.s);
    } else if (!sm->order_ok) {
      snprintf(message, sizeof message, "observed order %.3f, expected %g within %g (Richardson: %.17g +- %.3g)",
               sm->fit.order, expect_order, order_tolerance, sm->fit.extrapolated, sm->fit.extrap_error);
      put_testcase(j, sm->name, "failure", message, "order", text.s);
    } else if (!sm->fitted && !sm->every_n && !isnan(expect_order)) {
      /* an order was expected and none could be fitted: not checked */
      snprintf(message, sizeof message, "no order fit: %s", sm->fit.message);
      put_testcase(j, sm->name, "skipped", message, NULL, NULL);
    } else {
      put_testcase(j, sm->name, NULL, NULL, NULL, NULL);
    }
    if (failed_at.nomem || text.nomem) j->cases.nomem = true;
    sb_free(&failed_at);
    sb_free(&text);
  }
  /* A self-convergence study of histories: a testcase per column. */
  for (int h = 0; h < tb_study_history_count(st); h++) {
    const tb_study_history *sh = tb_study_history_at(st, h);
    number_property(j, sh->column, "scale", sh->scale);
    for (int q = 0; q + 1 < sh->count; q++) {
      char prefix[2 * TB_NAME_MAX + 48];
      snprintf(prefix, sizeof prefix, "%s.d%d", sh->column, q + 1);
      number_property(j, prefix, "difference", sh->difference[q]);
    }
    if (sh->fitted) {
      number_property(j, sh->column, "order", sh->fit.order);
      number_property(j, sh->column, "order_stderr", sh->fit.order_stderr);
      number_property(j, sh->column, "error_estimate", sh->fit.extrap_error);
    }
    strbuf text = {0};
    for (int q = 0; q + 1 < sh->count; q++)
      sb_printf(&text, "%.17g to %.17g: max |difference| %.17g\n", sh->level[q], sh->level[q + 1], sh->difference[q]);
    if (sh->fitted)
      sb_printf(&text, "observed order %.17g +- %.17g; the finest run's error %.17g (%.17g .. %.17g)\n", sh->fit.order,
                sh->fit.order_stderr, sh->fit.extrap_error, sh->error_low, sh->error_high);
    char message[1024];
    if (!sh->order_ok) {
      if (sh->fitted)
        snprintf(message, sizeof message, "observed order %.3f, expected %g within %g", sh->fit.order, expect_order,
                 order_tolerance);
      else
        snprintf(message, sizeof message, "no order fit: %s", sh->fit.message);
      put_testcase(j, sh->column, "failure", message, "order", text.s);
    } else {
      put_testcase(j, sh->column, NULL, NULL, NULL, NULL);
    }
    if (text.nomem) j->cases.nomem = true;
    sb_free(&text);
  }
  return TB_RUNNER_OK;
}

int tb_junit_add_error(tb_junit *j, const char *name, const char *type, const char *message)
{
  int status = need_suite(j, "tb_junit_add_error");
  if (status) return status;
  if (!name || !message) return jfail(j, TB_RUNNER_EINVAL, "tb_junit_add_error: no name or no message");
  put_testcase(j, name, "error", message, type, message);
  return TB_RUNNER_OK;
}

int tb_junit_end_suite(tb_junit *j, double seconds)
{
  int status = need_suite(j, "tb_junit_end_suite");
  if (status) return status;
  j->now.seconds = seconds;
  strbuf *b = &j->body;
  sb_puts(b, "  <testsuite");
  put_attribute(b, "name", j->suite);
  put_counts(b, &j->now);
  sb_puts(b, ">\n");
  if (j->props.n) {
    sb_puts(b, "    <properties>\n");
    sb_append(b, j->props.s, j->props.n);
    sb_puts(b, "    </properties>\n");
  }
  if (j->cases.n) sb_append(b, j->cases.s, j->cases.n);
  sb_puts(b, "  </testsuite>\n");
  if (j->props.nomem || j->cases.nomem) b->nomem = true;
  j->props.n = j->cases.n = 0;
  j->props.nomem = j->cases.nomem = false;
  j->all.tests += j->now.tests;
  j->all.failures += j->now.failures;
  j->all.errors += j->now.errors;
  j->all.skipped += j->now.skipped;
  if (isfinite(seconds) && seconds > 0) j->all.seconds += seconds;
  free(j->suite);
  j->suite = NULL;
  return TB_RUNNER_OK;
}

int tb_junit_write(tb_junit *j, const char *path)
{
  if (!j) return TB_RUNNER_EINVAL;
  j->error[0] = 0;
  if (!path) return jfail(j, TB_RUNNER_EINVAL, "tb_junit_write: no path");
  if (j->suite) return jfail(j, TB_RUNNER_EINVAL, "tb_junit_write: testsuite %s is still open", j->suite);
  if (j->body.nomem) return jfail(j, TB_RUNNER_ENOMEM, "out of memory");
  tb_atomic_file out;
  char msg[sizeof j->error];
  if (tb_atomic_open(&out, path, msg, sizeof msg)) return jfail(j, TB_RUNNER_EIO, "%s", msg);
  strbuf head = {0};
  sb_puts(&head, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites");
  put_attribute(&head, "name", j->name);
  put_counts(&head, &j->all);
  sb_puts(&head, ">\n");
  if (head.nomem) {
    sb_free(&head);
    tb_atomic_abort(&out);
    return jfail(j, TB_RUNNER_ENOMEM, "out of memory");
  }
  fputs(head.s, out.f);
  if (j->body.n) fwrite(j->body.s, 1, j->body.n, out.f);
  fputs("</testsuites>\n", out.f);
  sb_free(&head);
  if (tb_atomic_commit(&out, msg, sizeof msg)) return jfail(j, TB_RUNNER_EIO, "%s", msg);
  return TB_RUNNER_OK;
}
