/*
 * fuzz_csv.c - fuzz target for the uniform CSV reader (compare/table.c).
 *
 * Each input is a file's bytes. Besides running the reader under the
 * sanitizers and touching every accessor, the target checks properties that
 * must hold for any input, and aborts (a crash, for libFuzzer) when one does
 * not:
 *   1. limits only cut: a parse under tight limits that does not stop at a
 *      limit (status other than TB_COMPARE_ELIMIT) gives the same status,
 *      message and table as a parse under the fuzzing limits;
 *   2. tb_table_load of a file with the same bytes (a memfd) gives the same
 *      status, message and table as tb_table_parse;
 *   3. a table that was read, written back in the format (%.17g values,
 *      "\r\n" line ends so a value's own trailing '\r' survives) and read
 *      again is the same table, bit for bit;
 *   4. every message is printable ASCII (file text is escaped).
 * The fuzzing limits (1 MiB lines, 1e6 cells) keep huge inputs from slowing
 * the fuzzer; the tight ones (256-byte lines, 64 columns, 4096 cells) let
 * inputs of a few hundred bytes reach every limit.
 */
#define _GNU_SOURCE /* memfd_create */
#include "tb_compare.h"

#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static const tb_table_limits fuzz_limits = {.max_line_bytes = (size_t)1 << 20, .max_cells = 1000000};
static const tb_table_limits tight_limits = {.max_line_bytes = 256, .max_columns = 64, .max_cells = 4096};

__attribute__((format(printf, 1, 2), noreturn)) static void broken(const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  fprintf(stderr, "fuzz_csv: property violated: ");
  vfprintf(stderr, fmt, ap);
  fprintf(stderr, "\n");
  va_end(ap);
  abort();
}

static tb_table *new_table(const tb_table_limits *limits)
{
  tb_table *t = tb_table_create();
  if (!t) broken("tb_table_create failed");
  if (limits && tb_table_set_limits(t, limits) != TB_COMPARE_OK) broken("set_limits: %s", tb_table_error(t));
  return t;
}

static void check_message(const tb_table *t, int status)
{
  const char *m = tb_table_error(t);
  if (!m) broken("NULL message");
  if ((status == TB_COMPARE_OK) != (m[0] == '\0')) broken("status %d with message '%s'", status, m);
  for (const unsigned char *p = (const unsigned char *)m; *p; p++)
    if (*p < 0x20 || *p >= 0x7f) broken("raw byte 0x%02x in message", *p);
  if (!tb_compare_strerror(status)) broken("no strerror for %d", status);
}

static volatile double sink;

/* Every accessor, in and out of range. set_meta_ok: metadata may have no
 * line (tb_table_set_meta was used). */
static void touch_(const tb_table *t, int set_meta_ok)
{
  const size_t rows = tb_table_rows(t), cols = tb_table_columns(t);
  if (!tb_table_name(t)) broken("NULL name");
  if ((rows == 0) != (cols == 0)) broken("%zu rows, %zu columns", rows, cols);
  double sum = 0.0;
  for (size_t j = 0; j < cols; j++) {
    const char *name = tb_table_column_name(t, j);
    if (!name) broken("column %zu has no name", j);
    const double *x = tb_table_column(t, name);
    if (!x) broken("column '%s' not found by its name", name);
    for (size_t i = 0; i < rows; i++) sum += x[i];
  }
  if (tb_table_column_name(t, cols)) broken("a name past the last column");
  size_t last = 0;
  for (size_t i = 0; i < rows; i++) {
    const size_t line = tb_table_row_line(t, i);
    if (!(line > last)) broken("row %zu on line %zu after line %zu", i, line, last);
    last = line;
  }
  if (tb_table_row_line(t, rows)) broken("a line for a row past the last");
  const size_t nmeta = tb_table_meta_count(t);
  for (size_t k = 0; k < nmeta; k++) {
    const char *key = tb_table_meta_key(t, k);
    if (!key || !tb_table_meta(t, key)) broken("metadata %zu unreadable", k);
    if (tb_table_meta_line(t, key) == 0 && !set_meta_ok) broken("metadata '%s' without a line", key);
  }
  if (tb_table_meta_key(t, nmeta)) broken("a key past the last");
  sink = sum;
}

static void touch(const tb_table *t) { touch_(t, 0); }

static int same_double(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* Same columns, values (bits), metadata; row and metadata lines too when
 * lines is set. */
static void assert_same(const tb_table *a, const tb_table *b, int lines, const char *what)
{
  const size_t rows = tb_table_rows(a), cols = tb_table_columns(a);
  if (rows != tb_table_rows(b) || cols != tb_table_columns(b))
    broken("%s: %zu x %zu against %zu x %zu", what, rows, cols, tb_table_rows(b), tb_table_columns(b));
  for (size_t j = 0; j < cols; j++) {
    const char *name = tb_table_column_name(a, j);
    if (strcmp(name, tb_table_column_name(b, j)) != 0) broken("%s: column %zu named differently", what, j);
    const double *x = tb_table_column(a, name), *y = tb_table_column(b, name);
    for (size_t i = 0; i < rows; i++)
      if (!same_double(x[i], y[i])) broken("%s: column %zu row %zu: %.17g against %.17g", what, j, i, x[i], y[i]);
  }
  if (tb_table_meta_count(a) != tb_table_meta_count(b)) broken("%s: metadata count", what);
  for (size_t k = 0; k < tb_table_meta_count(a); k++) {
    const char *key = tb_table_meta_key(a, k);
    if (strcmp(key, tb_table_meta_key(b, k)) != 0) broken("%s: metadata key %zu", what, k);
    if (strcmp(tb_table_meta(a, key), tb_table_meta(b, key)) != 0) broken("%s: metadata value %zu", what, k);
    if (lines && tb_table_meta_line(a, key) != tb_table_meta_line(b, key)) broken("%s: metadata line %zu", what, k);
  }
  if (lines)
    for (size_t i = 0; i < rows; i++)
      if (tb_table_row_line(a, i) != tb_table_row_line(b, i)) broken("%s: line of row %zu", what, i);
}

static void assert_same_result(const tb_table *a, int sa, const tb_table *b, int sb, const char *what)
{
  if (sa != sb) broken("%s: status %d against %d ('%s' / '%s')", what, sa, sb, tb_table_error(a), tb_table_error(b));
  if (strcmp(tb_table_error(a), tb_table_error(b)) != 0)
    broken("%s: messages '%s' against '%s'", what, tb_table_error(a), tb_table_error(b));
  assert_same(a, b, 1, what);
}

/* ---- property 3: write the table back ---- */

typedef struct {
  char *p;
  size_t len, cap;
} text;

static void put(text *s, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void put(text *s, const char *fmt, ...)
{
  for (;;) {
    va_list ap;
    va_start(ap, fmt);
    const int n = vsnprintf(s->p ? s->p + s->len : NULL, s->p ? s->cap - s->len : 0, fmt, ap);
    va_end(ap);
    if (n < 0) broken("vsnprintf");
    if (s->p && s->len + (size_t)n < s->cap) {
      s->len += (size_t)n;
      return;
    }
    const size_t cap = 2 * (s->cap + (size_t)n + 64);
    char *q = realloc(s->p, cap);
    if (!q) broken("out of memory writing the table");
    s->p = q;
    s->cap = cap;
  }
}

static void write_back(const tb_table *t)
{
  text s = {0};
  for (size_t k = 0; k < tb_table_meta_count(t); k++) {
    const char *key = tb_table_meta_key(t, k);
    put(&s, "# %s: %s\r\n", key, tb_table_meta(t, key));
  }
  const size_t rows = tb_table_rows(t), cols = tb_table_columns(t);
  for (size_t j = 0; j < cols; j++) put(&s, "%s%s", j ? "," : "", tb_table_column_name(t, j));
  put(&s, "\r\n");
  const double **c = malloc(cols * sizeof *c);
  if (!c) broken("out of memory");
  for (size_t j = 0; j < cols; j++) c[j] = tb_table_column(t, tb_table_column_name(t, j));
  for (size_t i = 0; i < rows; i++) {
    for (size_t j = 0; j < cols; j++) put(&s, "%s%.17g", j ? "," : "", c[j][i]);
    put(&s, "\r\n");
  }
  free(c);
  tb_table *again = new_table(NULL); /* default limits: the numbers may have grown */
  const int status = tb_table_parse(again, "written.csv", s.p, s.len);
  if (status != TB_COMPARE_OK) broken("the table written back is rejected: %s", tb_table_error(again));
  assert_same(t, again, 0, "written back");
  tb_table_free(again);
  free(s.p);
}

/* ---- property 2: the same bytes as a file ---- */

static void load_as_file(const uint8_t *data, size_t size, const tb_table *parsed, int parsed_status)
{
  const int fd = memfd_create("fuzz_csv", MFD_CLOEXEC);
  if (fd < 0) return; /* no memfd here: property 2 is then the unit tests' job */
  size_t done = 0;
  while (done < size) {
    const ssize_t n = write(fd, data + done, size - done);
    if (n <= 0) broken("write to memfd");
    done += (size_t)n;
  }
  char path[64];
  snprintf(path, sizeof path, "/proc/self/fd/%d", fd);
  tb_table *loaded = new_table(&fuzz_limits), *p = new_table(&fuzz_limits);
  const int ls = tb_table_load(loaded, path);
  const int ps = tb_table_parse(p, path, (const char *)data, size);
  if (ls == TB_COMPARE_EIO) broken("cannot load the memfd: %s", tb_table_error(loaded));
  assert_same_result(loaded, ls, p, ps, "load against parse");
  /* and the parse under another name is the same apart from the name */
  if (ps != parsed_status) broken("parse status depends on the name");
  assert_same(p, parsed, 1, "parse under two names");
  tb_table_free(p);
  tb_table_free(loaded);
  close(fd);
}

/* ---- building on a table that was read ---- */

static void extend(tb_table *t)
{
  const size_t rows = tb_table_rows(t);
  const double *first = tb_table_column(t, "t");
  if (!first) broken("a table without t");
  int status = tb_table_add_column(t, "fuzz.copy", first, rows);
  if (status != TB_COMPARE_OK && !(status == TB_COMPARE_EFORMAT && tb_table_column(t, "fuzz.copy")) &&
      status != TB_COMPARE_ELIMIT)
    broken("add_column: %d %s", status, tb_table_error(t));
  check_message(t, status);
  /* a wrong row count is always refused */
  if (tb_table_add_column(t, "fuzz.short", first, rows - 1) == TB_COMPARE_OK) broken("short column accepted");
  check_message(t, TB_COMPARE_EFORMAT);
  /* text of the file as a column name, a metadata key and a value: whatever
   * the rules say, the table stays consistent */
  const size_t nmeta = tb_table_meta_count(t); /* >= 1: the first line */
  const char *key = tb_table_meta_key(t, nmeta - 1);
  const char *value = tb_table_meta(t, key);
  if (tb_table_set_meta(t, key, "again") != TB_COMPARE_EFORMAT) broken("duplicate key '%s' accepted", key);
  check_message(t, TB_COMPARE_EFORMAT);
  const size_t cols = tb_table_columns(t);
  status = tb_table_add_column(t, value, first, rows);
  check_message(t, status);
  if (status == TB_COMPARE_OK ? !tb_table_column(t, value) || tb_table_columns(t) != cols + 1
                              : tb_table_columns(t) != cols)
    broken("add_column '%s': status %d, %zu columns", value, status, tb_table_columns(t));
  status = tb_table_set_meta(t, "fuzz.key", value);
  if (status != TB_COMPARE_OK && status != TB_COMPARE_EFORMAT) broken("set_meta: %d", status);
  check_message(t, status);
  if (status == TB_COMPARE_OK && strcmp(tb_table_meta(t, "fuzz.key"), value) != 0) broken("set_meta value");
  status = tb_table_set_meta(t, value, "1");
  if (status != TB_COMPARE_OK && status != TB_COMPARE_EFORMAT) broken("set_meta key: %d", status);
  check_message(t, status);
  touch_(t, 1);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  const char *bytes = (const char *)data;
  tb_table *t = new_table(&fuzz_limits);
  const int status = tb_table_parse(t, "fuzz.csv", bytes, size);
  check_message(t, status);
  touch(t);
  if (status != TB_COMPARE_OK && (tb_table_rows(t) || tb_table_columns(t) || tb_table_meta_count(t)))
    broken("a failed parse left contents");

  /* property 1 */
  tb_table *tight = new_table(&tight_limits);
  const int ts = tb_table_parse(tight, "fuzz.csv", bytes, size);
  check_message(tight, ts);
  touch(tight);
  if (ts != TB_COMPARE_ELIMIT) assert_same_result(tight, ts, t, status, "tight limits against fuzzing limits");
  /* parsing again into a used handle replaces its contents */
  if (tb_table_parse(tight, "fuzz.csv", bytes, size) != ts) broken("a second parse differs");

  load_as_file(data, size, t, status); /* property 2 */
  if (status == TB_COMPARE_OK) {
    write_back(t); /* property 3 */
    extend(t);
  }
  tb_table_free(tight);
  tb_table_free(t);
  return 0;
}
