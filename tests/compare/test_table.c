/*
 * test_table.c - the uniform CSV reader against docs/output-format.md:
 * round trips, tolerated variants, the exact message of every rejection, the
 * size limits (tb_table_limits), escaping of file text in messages, parsing
 * from memory against loading a file, tables built from arrays, and NULL
 * arguments.
 */
#include "compare_test.h"
#include "tb_compare.h"

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#ifndef TB_COMPARE_DATA_DIR
#error "TB_COMPARE_DATA_DIR must name tests/compare/data"
#endif

/* AddressSanitizer reserves terabytes of address space: RLIMIT_AS cannot be
 * used under it (the memory bounds are then checked without the limit). */
#if defined(__SANITIZE_ADDRESS__)
#define TB_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TB_ASAN 1
#endif
#endif
#ifndef TB_ASAN
#define TB_ASAN 0
#endif

/* A fresh directory per test (tests may run in parallel processes). */
typedef struct {
  char dir[512];
  char path[600];
} scratch;

static void scratch_open(scratch *s, const char *name)
{
  const char *base = getenv("TMPDIR");
  snprintf(s->dir, sizeof s->dir, "%s/tb_compare_XXXXXX", base && *base ? base : "/tmp");
  cr_assert_not_null(mkdtemp(s->dir), "mkdtemp(%s) failed", s->dir);
  snprintf(s->path, sizeof s->path, "%s/%s", s->dir, name);
}

static void scratch_write(const scratch *s, const char *content, size_t len)
{
  FILE *f = fopen(s->path, "wb");
  cr_assert_not_null(f, "cannot write %s", s->path);
  cr_assert_eq(fwrite(content, 1, len, f), len);
  cr_assert_eq(fclose(f), 0);
}

static void scratch_close(const scratch *s)
{
  unlink(s->path);
  rmdir(s->dir);
}

static tb_table *new_table(const tb_table_limits *limits)
{
  tb_table *t = tb_table_create();
  cr_assert_not_null(t);
  if (limits) cr_assert_eq(tb_table_set_limits(t, limits), TB_COMPARE_OK, "%s", tb_table_error(t));
  return t;
}

static void assert_empty(const tb_table *t, const char *what)
{
  cr_assert_eq(tb_table_rows(t), 0, "%s: rows %zu after a failure", what, tb_table_rows(t));
  cr_assert_eq(tb_table_columns(t), 0, "%s: columns %zu after a failure", what, tb_table_columns(t));
  cr_assert_eq(tb_table_meta_count(t), 0, "%s: metadata left after a failure", what);
  cr_assert_null(tb_table_column(t, "t"));
}

/* The two tables hold the same thing: names, values (bit for bit), row
 * lines, metadata and metadata lines. */
static void assert_same_table(const tb_table *a, const tb_table *b)
{
  cr_assert_eq(tb_table_rows(a), tb_table_rows(b));
  cr_assert_eq(tb_table_columns(a), tb_table_columns(b));
  for (size_t j = 0; j < tb_table_columns(a); j++) {
    const char *name = tb_table_column_name(a, j);
    cr_assert_str_eq(name, tb_table_column_name(b, j));
    const double *x = tb_table_column(a, name), *y = tb_table_column(b, name);
    cr_assert(memcmp(x, y, tb_table_rows(a) * sizeof *x) == 0, "column %s differs", name);
  }
  for (size_t i = 0; i < tb_table_rows(a); i++) cr_assert_eq(tb_table_row_line(a, i), tb_table_row_line(b, i));
  cr_assert_eq(tb_table_meta_count(a), tb_table_meta_count(b));
  for (size_t k = 0; k < tb_table_meta_count(a); k++) {
    const char *key = tb_table_meta_key(a, k);
    cr_assert_str_eq(key, tb_table_meta_key(b, k));
    cr_assert_str_eq(tb_table_meta(a, key), tb_table_meta(b, key));
    cr_assert_eq(tb_table_meta_line(a, key), tb_table_meta_line(b, key));
  }
}

/* Writes content to DIR/run.csv and loads it (with limits, NULL: defaults);
 * checks that parsing the same bytes from memory under the name DIR/run.csv
 * gives the same status, message and table. Returns the loaded table; path
 * receives DIR/run.csv (the file is removed). */
static tb_table *load_and_parse(const char *content, size_t len, const tb_table_limits *limits, int *status,
                                char *path, size_t pathlen)
{
  scratch s;
  scratch_open(&s, "run.csv");
  scratch_write(&s, content, len);
  tb_table *t = new_table(limits), *p = new_table(limits);
  *status = tb_table_load(t, s.path);
  const int pstatus = tb_table_parse(p, s.path, content, len);
  cr_assert_eq(pstatus, *status, "parse status %d, load status %d", pstatus, *status);
  cr_assert_str_eq(tb_table_error(p), tb_table_error(t), "parse and load disagree");
  cr_assert_str_eq(tb_table_name(t), s.path);
  cr_assert_str_eq(tb_table_name(p), s.path);
  assert_same_table(t, p);
  tb_table_free(p);
  snprintf(path, pathlen, "%s", s.path);
  scratch_close(&s);
  return t;
}

/* Expects rejection of content with status and the message "DIR/run.csv" +
 * suffix, from the file and from memory, and an empty table, also when the
 * table held another one before. */
static void expect_error_limits(const char *content, size_t len, const tb_table_limits *limits, int status,
                                const char *suffix)
{
  char path[600], expected[2048];
  int got;
  tb_table *t = load_and_parse(content, len, limits, &got, path, sizeof path);
  snprintf(expected, sizeof expected, "%s%s", path, suffix);
  cr_assert_eq(got, status, "status %d, expected %d (%s)", got, status, tb_table_error(t));
  cr_assert_str_eq(tb_table_error(t), expected);
  assert_empty(t, expected);
  /* a table that held rows before is emptied by the failure */
  static const char good[] = "# tetherbench-csv: 1\n# case: x\nt,x\n0,1\n";
  cr_assert_eq(tb_table_parse(t, "good.csv", good, sizeof good - 1), TB_COMPARE_OK);
  cr_assert_eq(tb_table_rows(t), 1);
  cr_assert_eq(tb_table_parse(t, path, content, len), status);
  cr_assert_str_eq(tb_table_error(t), expected);
  assert_empty(t, expected);
  tb_table_free(t);
}

static void expect_error_len(const char *content, size_t len, int status, const char *suffix)
{
  expect_error_limits(content, len, NULL, status, suffix);
}

static void expect_error(const char *content, const char *suffix)
{
  expect_error_len(content, strlen(content), TB_COMPARE_EFORMAT, suffix);
}

/* Loads a valid text (file and memory must agree); the caller frees. */
static tb_table *load_ok(const char *content, size_t len, const tb_table_limits *limits)
{
  char path[600];
  int status;
  tb_table *t = load_and_parse(content, len, limits, &status, path, sizeof path);
  cr_assert_eq(status, TB_COMPARE_OK, "valid file rejected: %s", tb_table_error(t));
  cr_assert_str_eq(tb_table_error(t), "", "message after success");
  return t;
}

#define HEAD "# tetherbench-csv: 1\n"

/* ---- valid files ---- */

/* A file as the simulator writes it, with %.17g values that must come back
 * bit for bit. */
static char *sample_file(const char *eol, double values[][4], size_t rows)
{
  size_t cap = 4096 + rows * 128, len = 0;
  char *buf = malloc(cap);
  cr_assert_not_null(buf);
#define PUT(...) len += (size_t)snprintf(buf + len, cap - len, __VA_ARGS__)
  PUT("# tetherbench-csv: 1%s", eol);
  PUT("# case: libration-in-1km%s", eol);
  PUT("# generator: tetherbench 0.1.0%s", eol);
  PUT("# a comment without the separator%s", eol);
  PUT("%s", eol); /* blank line */
  PUT("# body.orbiter.mass: 100000%s", eol);
  PUT("# note: value: with a colon%s", eol);
  PUT("t,cm.rx,line.theta,sub-sat_2.tension%s", eol);
  for (size_t i = 0; i < rows; i++) {
    PUT("%.17g,%.17g,%.17g,%.17g%s", values[i][0], values[i][1], values[i][2], values[i][3], eol);
    if (i == 1) PUT("%s", eol); /* blank line among the rows */
  }
#undef PUT
  return buf;
}

static void check_round_trip(const char *eol)
{
  double v[5][4];
  for (int i = 0; i < 5; i++) {
    v[i][0] = 10.0 * i + 0.1;
    v[i][1] = 6678137.0 * cos(0.001 * i) + 1.0 / 3.0;
    v[i][2] = (i % 2 ? -1 : 1) * 1e-300 * (i + 1);
    v[i][3] = i == 3 ? -0.0 : 4.9e-324 * i; /* a subnormal and a signed zero */
  }
  char *text = sample_file(eol, v, 5);
  tb_table *t = load_ok(text, strlen(text), NULL);
  cr_assert_eq(tb_table_rows(t), 5);
  cr_assert_eq(tb_table_columns(t), 4);
  const char *names[4] = {"t", "cm.rx", "line.theta", "sub-sat_2.tension"};
  for (size_t j = 0; j < 4; j++) {
    cr_assert_str_eq(tb_table_column_name(t, j), names[j]);
    const double *col = tb_table_column(t, names[j]);
    cr_assert_not_null(col);
    for (size_t i = 0; i < 5; i++)
      cr_assert(memcmp(&col[i], &v[i][j], sizeof(double)) == 0, "row %zu col %s: %.17g != %.17g (bits)", i,
                names[j], col[i], v[i][j]);
  }
  cr_assert_null(tb_table_column_name(t, 4));
  cr_assert_null(tb_table_column(t, "cm.ry"));
  cr_assert_str_eq(tb_table_meta(t, "tetherbench-csv"), "1");
  cr_assert_str_eq(tb_table_meta(t, "case"), "libration-in-1km");
  cr_assert_str_eq(tb_table_meta(t, "generator"), "tetherbench 0.1.0");
  cr_assert_str_eq(tb_table_meta(t, "body.orbiter.mass"), "100000");
  /* the key runs to the first ": " */
  cr_assert_str_eq(tb_table_meta(t, "note"), "value: with a colon");
  cr_assert_null(tb_table_meta(t, "Case"), "keys are case-sensitive");
  cr_assert_null(tb_table_meta(t, "a comment without the separator"));
  cr_assert_null(tb_table_meta(t, "mu"));
  /* metadata in file order, with its lines (comments and blanks count) */
  const char *keys[5] = {"tetherbench-csv", "case", "generator", "body.orbiter.mass", "note"};
  const size_t meta_lines[5] = {1, 2, 3, 6, 7};
  cr_assert_eq(tb_table_meta_count(t), 5);
  for (size_t k = 0; k < 5; k++) {
    cr_assert_str_eq(tb_table_meta_key(t, k), keys[k]);
    cr_assert_eq(tb_table_meta_line(t, keys[k]), meta_lines[k], "%s on line %zu", keys[k],
                 tb_table_meta_line(t, keys[k]));
  }
  cr_assert_null(tb_table_meta_key(t, 5));
  cr_assert_eq(tb_table_meta_line(t, "mu"), 0);
  /* rows on lines 9, 10, (blank 11), 12, 13, 14 */
  const size_t row_lines[5] = {9, 10, 12, 13, 14};
  for (size_t i = 0; i < 5; i++)
    cr_assert_eq(tb_table_row_line(t, i), row_lines[i], "row %zu on line %zu", i, tb_table_row_line(t, i));
  cr_assert_eq(tb_table_row_line(t, 5), 0, "no such row");
  tb_table_free(t);
  free(text);
}

Test(table, round_trip_lf) { check_round_trip("\n"); }

Test(table, round_trip_crlf) { check_round_trip("\r\n"); }

Test(table, no_final_newline_and_only_t)
{
  const char *text = HEAD "t\n-1\n1e-400\n0.5";
  tb_table *t = load_ok(text, strlen(text), NULL);
  cr_assert_eq(tb_table_rows(t), 3);
  cr_assert_eq(tb_table_columns(t), 1);
  const double *c = tb_table_column(t, "t");
  cr_assert_eq(c[0], -1.0);
  /* 1e-400 underflows (ERANGE) to 0: accepted, it is the nearest double */
  cr_assert_eq(c[1], 0.0);
  cr_assert_eq(c[2], 0.5);
  cr_assert_eq(tb_table_row_line(t, 2), 5);
  tb_table_free(t);
}

Test(table, long_lines)
{
  /* 20000 columns: lines of ~250 kB, across the reader's 64 KiB chunks */
  const size_t cols = 20000;
  size_t cap = 64 + cols * 16 * 3, len = 0;
  char *buf = malloc(cap);
  cr_assert_not_null(buf);
  len += (size_t)snprintf(buf + len, cap - len, HEAD "t");
  for (size_t j = 1; j < cols; j++) len += (size_t)snprintf(buf + len, cap - len, ",body%zu.x", j);
  len += (size_t)snprintf(buf + len, cap - len, "\n");
  for (int r = 0; r < 2; r++) {
    len += (size_t)snprintf(buf + len, cap - len, "%d", r);
    for (size_t j = 1; j < cols; j++) len += (size_t)snprintf(buf + len, cap - len, ",%.17g", (double)j + 0.25 * r);
    len += (size_t)snprintf(buf + len, cap - len, "\n");
  }
  tb_table *t = load_ok(buf, len, NULL);
  cr_assert_eq(tb_table_columns(t), cols);
  cr_assert_eq(tb_table_rows(t), 2);
  cr_assert_str_eq(tb_table_column_name(t, cols - 1), "body19999.x");
  const double *c = tb_table_column(t, "body19999.x");
  cr_assert_not_null(c);
  cr_assert_eq(c[0], 19999.0);
  cr_assert_eq(c[1], 19999.25);
  /* every column is found by its name (the sorted index) */
  for (size_t j = 0; j < cols; j++) {
    const char *name = tb_table_column_name(t, j);
    const double *col = tb_table_column(t, name);
    cr_assert_not_null(col, "column %zu '%s' not found", j, name);
    cr_assert_eq(col[1], j ? (double)j + 0.25 : 1.0, "column %zu '%s'", j, name);
  }
  cr_assert_null(tb_table_column(t, "body20000.x"));
  cr_assert_null(tb_table_column(t, "body1"));
  cr_assert_null(tb_table_column(t, ""));
  tb_table_free(t);
  free(buf);
}

Test(table, many_rows)
{
  /* growth of the column arrays past their first allocation */
  const size_t rows = 5000;
  size_t cap = 64 + rows * 48, len = 0;
  char *buf = malloc(cap);
  cr_assert_not_null(buf);
  len += (size_t)snprintf(buf + len, cap - len, HEAD "t,x\n");
  for (size_t i = 0; i < rows; i++) len += (size_t)snprintf(buf + len, cap - len, "%zu,%.17g\n", i, sqrt((double)i));
  tb_table *t = load_ok(buf, len, NULL);
  cr_assert_eq(tb_table_rows(t), rows);
  const double *x = tb_table_column(t, "x");
  for (size_t i = 0; i < rows; i++) {
    cr_assert_eq(x[i], sqrt((double)i), "row %zu", i);
    cr_assert_eq(tb_table_row_line(t, i), i + 3, "row %zu", i);
  }
  tb_table_free(t);
  free(buf);
}

Test(table, example_from_the_format_doc)
{
  tb_table *t = new_table(NULL);
  cr_assert_eq(tb_table_load(t, TB_COMPARE_DATA_DIR "/example.csv"), TB_COMPARE_OK, "%s", tb_table_error(t));
  cr_assert_str_eq(tb_table_error(t), "");
  cr_assert_str_eq(tb_table_name(t), TB_COMPARE_DATA_DIR "/example.csv");
  cr_assert_eq(tb_table_rows(t), 3);
  cr_assert_eq(tb_table_columns(t), 13);
  cr_assert_str_eq(tb_table_meta(t, "case"), "libration-in-1km");
  cr_assert_str_eq(tb_table_meta(t, "body.subsatellite.mass"), "500");
  cr_assert_str_eq(tb_table_meta(t, "orbit_rate"), "0.0011589538536026591");
  cr_assert_eq(tb_table_meta_line(t, "orbit_rate"), 6);
  cr_assert_eq(tb_table_meta_count(t), 6);
  cr_assert_eq(tb_table_column(t, "cm.rx")[0], 6678137.0);
  cr_assert_eq(tb_table_column(t, "cm.vy")[0], 7725.76);
  cr_assert_eq(tb_table_column(t, "t")[2], 20.0);
  cr_assert_eq(tb_table_column(t, "line.phi")[2], -2.5e-05);
  cr_assert_eq(tb_table_row_line(t, 0), 8);
  cr_assert_eq(tb_table_row_line(t, 2), 10);

  /* the same bytes from memory: the same table */
  FILE *f = fopen(TB_COMPARE_DATA_DIR "/example.csv", "rb");
  cr_assert_not_null(f);
  char text[8192];
  const size_t len = fread(text, 1, sizeof text, f);
  cr_assert(len > 0 && len < sizeof text);
  fclose(f);
  tb_table *p = new_table(NULL);
  cr_assert_eq(tb_table_parse(p, "example.csv", text, len), TB_COMPARE_OK, "%s", tb_table_error(p));
  cr_assert_str_eq(tb_table_name(p), "example.csv");
  assert_same_table(t, p);
  tb_table_free(p);
  tb_table_free(t);
}

Test(table, parse_takes_length_bytes)
{
  /* only the first `length` bytes count: no NUL terminator needed, and the
   * rest of the buffer is ignored */
  const char text[] = HEAD "t,x\n0,1\n1,2\n2,garbage";
  const size_t len = sizeof text - 1 - strlen("2,garbage");
  tb_table *t = new_table(NULL);
  cr_assert_eq(tb_table_parse(t, "mem.csv", text, len), TB_COMPARE_OK, "%s", tb_table_error(t));
  cr_assert_eq(tb_table_rows(t), 2);
  cr_assert_eq(tb_table_column(t, "x")[1], 2.0);
  /* cut inside a field: "1,2" becomes "1," */
  cr_assert_eq(tb_table_parse(t, "mem.csv", text, len - 2), TB_COMPARE_EFORMAT);
  cr_assert_str_eq(tb_table_error(t), "mem.csv:4: x: not a number: ''");
  tb_table_free(t);
}

Test(table, load_replaces_contents)
{
  tb_table *t = new_table(NULL);
  const char a[] = HEAD "# case: a\n# mu: 1\nt,x,y\n0,1,2\n1,3,4\n";
  const char b[] = HEAD "# case: b\nt,z\n5,6\n";
  cr_assert_eq(tb_table_parse(t, "a.csv", a, sizeof a - 1), TB_COMPARE_OK);
  cr_assert_eq(tb_table_parse(t, "b.csv", b, sizeof b - 1), TB_COMPARE_OK);
  cr_assert_str_eq(tb_table_name(t), "b.csv");
  cr_assert_eq(tb_table_rows(t), 1);
  cr_assert_eq(tb_table_columns(t), 2);
  cr_assert_null(tb_table_column(t, "x"));
  cr_assert_eq(tb_table_column(t, "z")[0], 6.0);
  cr_assert_str_eq(tb_table_meta(t, "case"), "b");
  cr_assert_null(tb_table_meta(t, "mu"));
  cr_assert_eq(tb_table_meta_count(t), 2);
  /* a failure empties it and keeps the message until the next success */
  cr_assert_eq(tb_table_load(t, "/nonexistent/c.csv"), TB_COMPARE_EIO);
  assert_empty(t, "missing file");
  cr_assert_str_eq(tb_table_name(t), "/nonexistent/c.csv");
  cr_assert_str_eq(tb_table_error(t), "/nonexistent/c.csv: cannot open: No such file or directory");
  cr_assert_str_eq(tb_table_error(t), "/nonexistent/c.csv: cannot open: No such file or directory");
  cr_assert_eq(tb_table_parse(t, "a.csv", a, sizeof a - 1), TB_COMPARE_OK);
  cr_assert_str_eq(tb_table_error(t), "");
  cr_assert_eq(tb_table_rows(t), 2);
  tb_table_free(t);
}

Test(table, own_name_as_the_path)
{
  /* the path (or name) may be the table's own tb_table_name */
  tb_table *t = new_table(NULL);
  cr_assert_eq(tb_table_load(t, TB_COMPARE_DATA_DIR "/example.csv"), TB_COMPARE_OK);
  cr_assert_eq(tb_table_load(t, tb_table_name(t)), TB_COMPARE_OK, "%s", tb_table_error(t));
  cr_assert_str_eq(tb_table_name(t), TB_COMPARE_DATA_DIR "/example.csv");
  cr_assert_eq(tb_table_rows(t), 3);
  const char text[] = HEAD "t\n0\n";
  cr_assert_eq(tb_table_parse(t, tb_table_name(t), text, sizeof text - 1), TB_COMPARE_OK);
  cr_assert_str_eq(tb_table_name(t), TB_COMPARE_DATA_DIR "/example.csv");
  /* and a failure names it too */
  cr_assert_eq(tb_table_parse(t, tb_table_name(t), "x", 1), TB_COMPARE_EFORMAT);
  cr_assert_str_eq(tb_table_error(t), TB_COMPARE_DATA_DIR
                   "/example.csv:1: tetherbench-csv: first line must be '# tetherbench-csv: 1'");
  cr_assert_eq(tb_table_set_name(t, tb_table_name(t)), TB_COMPARE_OK);
  cr_assert_str_eq(tb_table_name(t), TB_COMPARE_DATA_DIR "/example.csv");
  tb_table_free(t);
}

Test(table, fifo_is_read_as_a_stream)
{
  scratch s;
  scratch_open(&s, "pipe.csv");
  cr_assert_eq(mkfifo(s.path, 0600), 0, "mkfifo: %s", strerror(errno));
  const pid_t pid = fork();
  cr_assert(pid >= 0);
  if (pid == 0) {
    FILE *f = fopen(s.path, "w");
    if (!f) _exit(1);
    fputs(HEAD "t,x\n", f);
    for (int i = 0; i < 100000; i++) fprintf(f, "%d,%d\n", i, 2 * i);
    _exit(fclose(f) == 0 ? 0 : 1);
  }
  tb_table *t = new_table(NULL);
  const int status = tb_table_load(t, s.path);
  int wstatus;
  cr_assert_eq(waitpid(pid, &wstatus, 0), pid);
  cr_assert(WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0, "writer failed");
  cr_assert_eq(status, TB_COMPARE_OK, "%s", tb_table_error(t));
  cr_assert_eq(tb_table_rows(t), 100000);
  cr_assert_eq(tb_table_column(t, "x")[99999], 199998.0);
  tb_table_free(t);
  scratch_close(&s);
}

/* A FIFO whose writer leaves without writing: read as an empty file, at
 * once (open(2) used to block on a FIFO until a writer came, for ever when
 * none did; now the reader opens without blocking and waits in poll(2) for
 * data or the writer's hang-up, at most TB_STREAM_FIFO_WAIT s). */
Test(table, fifo_whose_writer_leaves_is_an_empty_file)
{
  scratch s;
  scratch_open(&s, "empty-pipe.csv");
  cr_assert_eq(mkfifo(s.path, 0600), 0, "mkfifo: %s", strerror(errno));
  const pid_t pid = fork();
  cr_assert(pid >= 0);
  if (pid == 0) {
    FILE *f = fopen(s.path, "w"); /* waits for the reader, then leaves */
    _exit(f && fclose(f) == 0 ? 0 : 1);
  }
  tb_table *t = new_table(NULL);
  const int status = tb_table_load(t, s.path);
  int wstatus;
  cr_assert_eq(waitpid(pid, &wstatus, 0), pid);
  cr_assert_eq(status, TB_COMPARE_EFORMAT);
  char want[sizeof s.path + 128];
  snprintf(want, sizeof want, "%s:1: tetherbench-csv: empty file, first line must be '# tetherbench-csv: 1'", s.path);
  cr_assert_str_eq(tb_table_error(t), want);
  tb_table_free(t);
  scratch_close(&s);
}

/* ---- rejections: exact messages ---- */

Test(table, missing_file)
{
  tb_table *t = new_table(NULL);
  cr_assert_eq(tb_table_load(t, "/nonexistent/run.csv"), TB_COMPARE_EIO);
  assert_empty(t, "missing file");
  cr_assert_str_eq(tb_table_error(t), "/nonexistent/run.csv: cannot open: No such file or directory");
  tb_table_free(t);
}

Test(table, read_error)
{
  /* a directory opens but cannot be read */
  tb_table *t = new_table(NULL);
  cr_assert_eq(tb_table_load(t, TB_COMPARE_DATA_DIR), TB_COMPARE_EIO);
  assert_empty(t, "directory");
  cr_assert_str_eq(tb_table_error(t), TB_COMPARE_DATA_DIR ":1: read error: Is a directory");
  tb_table_free(t);
}

Test(table, first_line)
{
  expect_error("t,x\n0,1\n", ":1: tetherbench-csv: first line must be '# tetherbench-csv: 1'");
  expect_error("\n" HEAD "t\n0\n", ":1: tetherbench-csv: first line must be '# tetherbench-csv: 1'");
  expect_error("# case: x\n" HEAD "t\n0\n", ":1: tetherbench-csv: first line must be '# tetherbench-csv: 1'");
  expect_error("# tetherbench-csv: 2\nt\n0\n", ":1: tetherbench-csv: unsupported version '2' (this reader reads 1)");
}

Test(table, empty_file)
{
  expect_error("", ":1: tetherbench-csv: empty file, first line must be '# tetherbench-csv: 1'");
}

Test(table, no_header_no_rows)
{
  expect_error(HEAD "# case: x\n\n", ":3: header: missing: end of file after the metadata");
  expect_error(HEAD "# case: x\nt,x\n\n", ":3: header: no data rows after the header");
}

Test(table, header_errors)
{
  expect_error(HEAD "x,t\n0,1\n", ":2: header: first column must be 't', found 'x'");
  expect_error(HEAD "time,x\n0,1\n", ":2: header: first column must be 't', found 'time'");
  expect_error(HEAD "# c: d\nt,x,y,x\n0,1,2,3\n", ":3: header: duplicate column 'x'");
  expect_error(HEAD "t,x,,y\n0,1,2,3\n", ":2: header: empty column name (column 3)");
  expect_error(HEAD "t,x,\n0,1,2\n", ":2: header: empty column name (column 3)");
  expect_error(HEAD "t,cm rx\n0,1\n", ":2: header: column name 'cm rx' contains a space or a quote");
  expect_error(HEAD "t,\"x\"\n0,1\n", ":2: header: column name '\"x\"' contains a space or a quote");
  /* several duplicates: the first in sorted order is named */
  expect_error(HEAD "t,b,a,b,a\n0,1,2,3,4\n", ":2: header: duplicate column 'a'");
}

Test(table, field_count)
{
  /* 13 columns, 12 fields on line 5 */
  expect_error(HEAD "# case: x\nt,a,b,c,d,e,f,g,h,i,j,k,l\n0,1,2,3,4,5,6,7,8,9,10,11,12\n1,1,2,3,4,5,6,7,8,9,10,11\n",
               ":5: row: 12 fields, header has 13");
  expect_error(HEAD "t,x\n0,1,2\n", ":3: row: 3 fields, header has 2");
  expect_error(HEAD "t,x\n0\n", ":3: row: 1 field, header has 2");
}

Test(table, bad_numbers)
{
  const char *head = HEAD "# case: x\n# generator: y\nt,cm.rx\n0,1\n1,2\n";
  char text[256];
  struct {
    const char *field, *suffix;
  } cases[] = {
      {"abc", ":7: cm.rx: not a number: 'abc'"},
      {"", ":7: cm.rx: not a number: ''"},
      {"1.5x", ":7: cm.rx: not a number: '1.5x'"},
      {" 1.5", ":7: cm.rx: not a number: ' 1.5'"},
      {"1.5 ", ":7: cm.rx: not a number: '1.5 '"},
      {"1,5", ":7: row: 3 fields, header has 2"},
      {"nan", ":7: cm.rx: not finite: 'nan'"},
      {"-inf", ":7: cm.rx: not finite: '-inf'"},
      {"1e999", ":7: cm.rx: out of range: '1e999'"},
      {"0x1p3", ":7: cm.rx: not a decimal number: '0x1p3'"},
      {"-0X10", ":7: cm.rx: not a decimal number: '-0X10'"},
  };
  for (size_t k = 0; k < sizeof cases / sizeof *cases; k++) {
    snprintf(text, sizeof text, "%s2,%s\n", head, cases[k].field);
    expect_error(text, cases[k].suffix);
  }
  /* a long offending field is shortened in the message */
  char longtext[512];
  snprintf(longtext, sizeof longtext, "%s2,%s\n", head,
           "abcdefghijabcdefghijabcdefghijabcdefghijabcdefghijabcdefghijabcdefghij");
  expect_error(longtext, ":7: cm.rx: not a number: 'abcdefghijabcdefghijabcdefghijabcdefghijabcdefghijabcdefghij...'");
  /* the error is in the t column itself */
  expect_error(HEAD "t,x\nzero,1\n", ":3: t: not a number: 'zero'");
}

Test(table, t_not_increasing)
{
  /* line numbers count metadata, comments and blank lines */
  expect_error(HEAD "# case: x\n# comment\nt,x\n0,1\n10,1\n\n20,1\n20,2\n", ":9: t: not strictly increasing");
  expect_error(HEAD "t,x\n0,1\n-1,1\n", ":4: t: not strictly increasing");
  /* -0 equals 0: not increasing */
  expect_error(HEAD "t,x\n0,1\n-0,1\n", ":4: t: not strictly increasing");
}

Test(table, hash_line_after_header)
{
  expect_error(HEAD "t,x\n0,1\n# late: 1\n1,1\n",
               ":4: row: '#' line after the header (metadata and comments go before it)");
}

Test(table, duplicate_metadata_key)
{
  expect_error(HEAD "# mu: 1\n# case: x\n# mu: 2\nt\n0\n", ":4: mu: duplicate metadata key (first on line 2)");
  expect_error(HEAD "# tetherbench-csv: 1\nt\n0\n",
               ":2: tetherbench-csv: duplicate metadata key (first on line 1)");
}

Test(table, nul_byte)
{
  const char text[] = HEAD "t,x\n0,1\n1,\0\n";
  expect_error_len(text, sizeof text - 1, TB_COMPARE_EFORMAT, ":4: line: contains a NUL byte");
  /* anywhere in a line, also in metadata and before the line is complete */
  const char meta[] = HEAD "# case: a\0b\nt\n0\n";
  expect_error_len(meta, sizeof meta - 1, TB_COMPARE_EFORMAT, ":2: line: contains a NUL byte");
  const char first[] = "\0# tetherbench-csv: 1\n";
  expect_error_len(first, sizeof first - 1, TB_COMPARE_EFORMAT, ":1: line: contains a NUL byte");
}

Test(table, crlf_errors_keep_line_numbers)
{
  expect_error("# tetherbench-csv: 1\r\nt,x\r\n0,1\r\n1,abc\r\n", ":4: x: not a number: 'abc'");
}

/* ---- hardening: devices, size limits, escapes ---- */

static double seconds_since(const struct timespec *t0)
{
  struct timespec t1;
  clock_gettime(CLOCK_MONOTONIC, &t1);
  return (double)(t1.tv_sec - t0->tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0->tv_nsec);
}

Test(table, dev_zero_fails_at_once)
{
  /* an endless device: the first byte is a NUL, the reader stops there
   * (getline would have grown its buffer until memory ran out) */
  tb_table *t = new_table(NULL);
  struct timespec t0;
  clock_gettime(CLOCK_MONOTONIC, &t0);
  cr_assert_eq(tb_table_load(t, "/dev/zero"), TB_COMPARE_EFORMAT);
  const double elapsed = seconds_since(&t0);
  cr_assert_str_eq(tb_table_error(t), "/dev/zero:1: line: contains a NUL byte");
  assert_empty(t, "/dev/zero");
  cr_log_info("/dev/zero rejected in %.1e s", elapsed);
  /* one 64 KiB read: microseconds; 2 s only guards against reading on */
  assert_le("seconds to reject /dev/zero", elapsed, 2.0);
  /* the same bytes from memory */
  static const char zeros[1 << 16];
  cr_assert_eq(tb_table_parse(t, "/dev/zero", zeros, sizeof zeros), TB_COMPARE_EFORMAT);
  cr_assert_str_eq(tb_table_error(t), "/dev/zero:1: line: contains a NUL byte");
  tb_table_free(t);
}

/* HEAD "t,x\n" then the row "0," + digits (row_bytes in all) + eol. */
static char *row_of_length(size_t row_bytes, const char *eol, size_t *len)
{
  const size_t cap = 64 + row_bytes;
  char *buf = malloc(cap);
  cr_assert_not_null(buf);
  size_t n = (size_t)snprintf(buf, cap, HEAD "t,x\n0,");
  memset(buf + n, '1', row_bytes - 2);
  n += row_bytes - 2;
  n += (size_t)snprintf(buf + n, cap - n, "%s", eol);
  *len = n;
  return buf;
}

Test(table, line_longer_than_the_limit)
{
  const tb_table_limits small = {.max_line_bytes = 64};
  size_t len;
  char *text;
  /* exactly 64 bytes: accepted, with "\n", "\r\n" or at the end of the input */
  const char *eols[] = {"\n", "\r\n", ""};
  for (int k = 0; k < 3; k++) {
    text = row_of_length(64, eols[k], &len);
    tb_table *t = load_ok(text, len, &small);
    /* the 62 digits after "0," */
    cr_assert_eq(tb_table_column(t, "x")[0], strtod(text + strlen(HEAD "t,x\n0,"), NULL));
    cr_assert_eq(tb_table_row_line(t, 0), 3);
    tb_table_free(t);
    free(text);
  }
  /* 65 bytes: rejected, whatever ends the line */
  for (int k = 0; k < 3; k++) {
    text = row_of_length(65, eols[k], &len);
    expect_error_limits(text, len, &small, TB_COMPARE_ELIMIT, ":3: line: longer than 64 bytes");
    free(text);
  }
  /* a '\r' at the limit that does not end the line */
  text = row_of_length(64, "\rx\n", &len);
  expect_error_limits(text, len, &small, TB_COMPARE_ELIMIT, ":3: line: longer than 64 bytes");
  free(text);
  /* the first offending byte decides: a NUL at the limit, a NUL past it */
  text = row_of_length(64, "\0\n", &len);
  len += 2; /* snprintf stopped at the NUL */
  memcpy(text + len - 2, "\0\n", 2);
  expect_error_limits(text, len, &small, TB_COMPARE_EFORMAT, ":3: line: contains a NUL byte");
  free(text);
  text = row_of_length(65, "", &len);
  text[len++] = '\0';
  expect_error_limits(text, len, &small, TB_COMPARE_ELIMIT, ":3: line: longer than 64 bytes");
  free(text);
  /* a line without end (1 MiB, no newline) stops at the limit */
  text = row_of_length((size_t)1 << 20, "", &len);
  expect_error_limits(text, len, &small, TB_COMPARE_ELIMIT, ":3: line: longer than 64 bytes");
  free(text);
}

Test(table, line_limit_default_16_mib)
{
  /* parsed from memory only: the file would be the same 16 MiB */
  const size_t limit = (size_t)16 << 20;
  size_t len;
  char *text = row_of_length(limit + 1, "\n", &len);
  tb_table *t = new_table(NULL);
  cr_assert_eq(tb_table_parse(t, "big.csv", text, len), TB_COMPARE_ELIMIT);
  cr_assert_str_eq(tb_table_error(t), "big.csv:3: line: longer than 16777216 bytes");
  free(text);
  /* exactly 16 MiB is read (and then rejected for what it is, a bad number) */
  text = row_of_length(limit, "\n", &len);
  cr_assert_eq(tb_table_parse(t, "big.csv", text, len), TB_COMPARE_EFORMAT);
  cr_assert_str_eq(tb_table_error(t), "big.csv:3: x: out of range: "
                                      "'111111111111111111111111111111111111111111111111111111111111...'");
  free(text);
  tb_table_free(t);
}

Test(table, line_at_the_limit_across_chunks)
{
  /* a line of exactly the limit whose "\r\n" straddles the reader's 64 KiB
   * chunks (the '\r' is the last byte of the first chunk) */
  const size_t L = 1000, chunk = (size_t)1 << 16;
  const tb_table_limits lim = {.max_line_bytes = L};
  char *buf = malloc(2 * chunk);
  cr_assert_not_null(buf);
  for (int variant = 0; variant < 2; variant++) {
    size_t n = (size_t)snprintf(buf, 2 * chunk, HEAD);
    const size_t start = chunk - 1 - L; /* the long line starts here */
    size_t lines = 1;
    while (n < start) { /* filler comments of at most L bytes (or a blank line) */
      size_t k = start - n - 1;
      if (k > L - 1) k = L - 1;
      if (k > 0) {
        buf[n] = '#';
        memset(buf + n + 1, 'f', k - 1);
      }
      buf[n + k] = '\n';
      n += k + 1;
      lines++;
    }
    cr_assert_eq(n, start);
    buf[n++] = '#';
    memset(buf + n, 'c', L - 1);
    n += L - 1;
    cr_assert_eq(n, chunk - 1);
    lines++;
    if (variant == 0) {
      n += (size_t)sprintf(buf + n, "\r\nt,x\n0,1\n");
      tb_table *t = load_ok(buf, n, &lim);
      cr_assert_eq(tb_table_row_line(t, 0), lines + 2);
      tb_table_free(t);
    } else {
      n += (size_t)sprintf(buf + n, "\ryt,x\n0,1\n");
      char suffix[64];
      snprintf(suffix, sizeof suffix, ":%zu: line: longer than 1000 bytes", lines);
      expect_error_limits(buf, n, &lim, TB_COMPARE_ELIMIT, suffix);
    }
  }
  free(buf);
}

/* HEAD + a header of `cols` columns (t,c1,c2,...) + `rows` rows of zeros
 * (t = row index); returns the text and its length. */
static char *wide_file(size_t cols, size_t rows, size_t *len)
{
  const size_t cap = 64 + cols * 10 + rows * (2 * cols + 16);
  char *buf = malloc(cap);
  cr_assert_not_null(buf);
  size_t n = (size_t)snprintf(buf, cap, HEAD "t");
  for (size_t j = 1; j < cols; j++) n += (size_t)snprintf(buf + n, cap - n, ",c%zu", j);
  buf[n++] = '\n';
  for (size_t i = 0; i < rows; i++) {
    n += (size_t)snprintf(buf + n, cap - n, "%zu", i);
    for (size_t j = 1; j < cols; j++) {
      buf[n++] = ',';
      buf[n++] = '0';
    }
    buf[n++] = '\n';
  }
  *len = n;
  return buf;
}

typedef struct {
  int status;
  size_t rows, cols;
  char message[256];
  int rlimit; /* 1: ran under RLIMIT_AS */
} child_result;

/* Loads path in a child process whose address space is limited to its
 * current size + budget (not under ASan), and returns what it saw. Were the
 * reader to allocate more (the old one took 8 GB for 1e6 columns), the load
 * would fail with ENOMEM or the child would die. */
static child_result load_in_limited_child(const char *path, const tb_table_limits *limits, size_t budget)
{
  int fds[2];
  cr_assert_eq(pipe(fds), 0);
  const pid_t pid = fork();
  cr_assert(pid >= 0);
  if (pid == 0) {
    close(fds[0]);
    child_result r = {0};
    if (!TB_ASAN) {
      /* the current size: first field of /proc/self/statm, in pages */
      unsigned long pages = 0;
      FILE *f = fopen("/proc/self/statm", "r");
      if (!f || fscanf(f, "%lu", &pages) != 1) _exit(3);
      fclose(f);
      const rlim_t size = (rlim_t)pages * (rlim_t)sysconf(_SC_PAGESIZE) + (rlim_t)budget;
      const struct rlimit rl = {size, size};
      if (setrlimit(RLIMIT_AS, &rl) != 0) _exit(4);
      r.rlimit = 1;
    }
    tb_table *t = tb_table_create();
    if (!t || (limits && tb_table_set_limits(t, limits) != TB_COMPARE_OK)) _exit(5);
    r.status = tb_table_load(t, path);
    r.rows = tb_table_rows(t);
    r.cols = tb_table_columns(t);
    snprintf(r.message, sizeof r.message, "%s", tb_table_error(t));
    tb_table_free(t);
    if (write(fds[1], &r, sizeof r) != (ssize_t)sizeof r) _exit(6);
    _exit(0);
  }
  close(fds[1]);
  child_result r;
  const ssize_t got = read(fds[0], &r, sizeof r);
  close(fds[0]);
  int wstatus;
  cr_assert_eq(waitpid(pid, &wstatus, 0), pid);
  cr_assert(WIFEXITED(wstatus), "the loading child died (signal %d)", WIFSIGNALED(wstatus) ? WTERMSIG(wstatus) : 0);
  cr_assert_eq(WEXITSTATUS(wstatus), 0, "the loading child failed (%d)", WEXITSTATUS(wstatus));
  cr_assert_eq(got, (ssize_t)sizeof r);
  return r;
}

Test(table, a_million_columns)
{
  const size_t cols = 1000000;
  size_t len;
  char *text = wide_file(cols, 1, &len);
  scratch s;
  scratch_open(&s, "wide.csv");
  scratch_write(&s, text, len);
  char expected[700];
  /* default limits: refused at the header, before anything per column */
  child_result r = load_in_limited_child(s.path, NULL, (size_t)512 << 20);
  snprintf(expected, sizeof expected, "%s:2: header: 1000000 columns, more than the limit of 100000", s.path);
  cr_assert_eq(r.status, TB_COMPARE_ELIMIT, "status %d (%s)", r.status, r.message);
  cr_assert_str_eq(r.message, expected);
  cr_assert_eq(r.rows, 0);
  cr_assert_eq(r.cols, 0);
  cr_log_info("1e6 columns refused%s", r.rlimit ? " under RLIMIT_AS = current + 512 MiB" : " (ASan: no RLIMIT_AS)");
  /* from memory, the same */
  tb_table *t = new_table(NULL);
  cr_assert_eq(tb_table_parse(t, s.path, text, len), TB_COMPARE_ELIMIT);
  cr_assert_str_eq(tb_table_error(t), expected);
  tb_table_free(t);
  /* with the limit raised the file loads, in far less than the 8 GB that a
   * 1024-row first allocation per column would take */
  const tb_table_limits wide = {.max_columns = cols};
  r = load_in_limited_child(s.path, &wide, (size_t)512 << 20);
  cr_assert_eq(r.status, TB_COMPARE_OK, "status %d (%s)", r.status, r.message);
  cr_assert_eq(r.rows, 1);
  cr_assert_eq(r.cols, cols);
  scratch_close(&s);
  free(text);
}

Test(table, max_columns)
{
  const tb_table_limits lim = {.max_columns = 3};
  tb_table *t = load_ok(HEAD "t,a,b\n0,1,2\n", strlen(HEAD "t,a,b\n0,1,2\n"), &lim);
  cr_assert_eq(tb_table_columns(t), 3);
  tb_table_free(t);
  const char *text = HEAD "# case: x\nt,a,b,c\n0,1,2,3\n";
  expect_error_limits(text, strlen(text), &lim, TB_COMPARE_ELIMIT, ":3: header: 4 columns, more than the limit of 3");
}

Test(table, max_cells)
{
  const tb_table_limits lim = {.max_cells = 10};
  const char *ok = HEAD "t,a,b\n0,1,2\n1,1,2\n2,1,2\n";
  tb_table *t = load_ok(ok, strlen(ok), &lim); /* 9 cells */
  cr_assert_eq(tb_table_rows(t), 3);
  tb_table_free(t);
  const char *text = HEAD "t,a,b\n0,1,2\n1,1,2\n\n2,1,2\n3,1,2\n";
  expect_error_limits(text, strlen(text), &lim, TB_COMPARE_ELIMIT,
                      ":7: row: 4 rows of 3 columns, more than the limit of 10 cells");
  /* a limit that falls between two doublings of the column arrays */
  const tb_table_limits hundred = {.max_cells = 100};
  size_t len;
  char *many = wide_file(1, 100, &len);
  t = load_ok(many, len, &hundred);
  cr_assert_eq(tb_table_rows(t), 100);
  cr_assert_eq(tb_table_column(t, "t")[99], 99.0);
  tb_table_free(t);
  free(many);
  many = wide_file(1, 101, &len);
  expect_error_limits(many, len, &hundred, TB_COMPARE_ELIMIT,
                      ":103: row: 101 rows of 1 column, more than the limit of 100 cells");
  free(many);
  /* a header wider than max_cells: the first row is refused */
  const tb_table_limits two = {.max_cells = 2};
  expect_error_limits(HEAD "t,a,b\n0,1,2\n", strlen(HEAD "t,a,b\n0,1,2\n"), &two, TB_COMPARE_ELIMIT,
                      ":3: row: 1 row of 3 columns, more than the limit of 2 cells");
}

Test(table, set_limits_validates)
{
  tb_table *t = new_table(NULL);
  const tb_table_limits small = {.max_line_bytes = 20};
  cr_assert_eq(tb_table_set_limits(t, &small), TB_COMPARE_OK);
  cr_assert_str_eq(tb_table_error(t), "");
  /* 20 bytes: the first line fits, a longer one does not */
  const char text[] = HEAD "t,x\n0,1\n1,1234567890123456789\n";
  cr_assert_eq(tb_table_parse(t, "l.csv", text, sizeof text - 1), TB_COMPARE_ELIMIT);
  cr_assert_str_eq(tb_table_error(t), "l.csv:4: line: longer than 20 bytes");
  char expected[256];
  const tb_table_limits too_small = {.max_line_bytes = 19};
  cr_assert_eq(tb_table_set_limits(t, &too_small), TB_COMPARE_EINVAL);
  snprintf(expected, sizeof expected, "tb_table_set_limits: max_line_bytes = 19, must be 0 (default) or 20 to %zu",
           SIZE_MAX / 4);
  cr_assert_str_eq(tb_table_error(t), expected);
  const tb_table_limits huge_line = {.max_line_bytes = SIZE_MAX};
  cr_assert_eq(tb_table_set_limits(t, &huge_line), TB_COMPARE_EINVAL);
  const tb_table_limits huge_cols = {.max_columns = SIZE_MAX};
  cr_assert_eq(tb_table_set_limits(t, &huge_cols), TB_COMPARE_EINVAL);
  snprintf(expected, sizeof expected, "tb_table_set_limits: max_columns = %zu, must be at most %zu", SIZE_MAX,
           SIZE_MAX / (4 * sizeof(char *)));
  cr_assert_str_eq(tb_table_error(t), expected);
  const tb_table_limits huge_cells = {.max_cells = SIZE_MAX};
  cr_assert_eq(tb_table_set_limits(t, &huge_cells), TB_COMPARE_EINVAL);
  snprintf(expected, sizeof expected, "tb_table_set_limits: max_cells = %zu, must be at most %zu", SIZE_MAX,
           SIZE_MAX / (4 * sizeof(double)));
  cr_assert_str_eq(tb_table_error(t), expected);
  /* a refused set keeps the previous limits */
  cr_assert_eq(tb_table_parse(t, "l.csv", text, sizeof text - 1), TB_COMPARE_ELIMIT);
  /* zero fields: the defaults again */
  const tb_table_limits defaults = {0};
  cr_assert_eq(tb_table_set_limits(t, &defaults), TB_COMPARE_OK);
  cr_assert_eq(tb_table_parse(t, "l.csv", text, sizeof text - 1), TB_COMPARE_OK, "%s", tb_table_error(t));
  tb_table_free(t);
}

/* The message has no byte outside printable ASCII. */
static void assert_printable(const char *message)
{
  for (const unsigned char *p = (const unsigned char *)message; *p; p++)
    cr_assert(*p >= 0x20 && *p < 0x7f, "raw byte 0x%02x in the message '%s'", *p, message);
}

static void expect_escaped(const char *content, const char *suffix)
{
  expect_error(content, suffix);
  tb_table *t = new_table(NULL);
  cr_assert_eq(tb_table_parse(t, "x.csv", content, strlen(content)), TB_COMPARE_EFORMAT);
  assert_printable(tb_table_error(t));
  tb_table_free(t);
}

Test(table, escapes_in_messages)
{
  /* a column name with a colour sequence, as the field of a number error */
  expect_escaped(HEAD "t,\x1b[31mred\n0,abc\n", ":3: \\x1b[31mred: not a number: 'abc'");
  /* an OSC title sequence in a header name */
  expect_escaped(HEAD "t,x\x1b]0;title\x07 y\n0,1\n",
                 ":2: header: column name 'x\\x1b]0;title\\x07 y' contains a space or a quote");
  expect_escaped(HEAD "x\x9b" "2J,t\n0,1\n", ":2: header: first column must be 't', found 'x\\x9b2J'");
  expect_escaped(HEAD "t,a\x1b,a\x1b\n0,1,2\n", ":2: header: duplicate column 'a\\x1b'");
  /* in a metadata value and a metadata key */
  expect_escaped("# tetherbench-csv: 1\x1b[2J\nt\n0\n",
                 ":1: tetherbench-csv: unsupported version '1\\x1b[2J' (this reader reads 1)");
  expect_escaped(HEAD "# k\x1b[0m: 1\n# k\x1b[0m: 2\nt\n0\n", ":3: k\\x1b[0m: duplicate metadata key (first on line 2)");
  /* in a field: UTF-8, DEL, a bare '\r' inside the line */
  expect_escaped(HEAD "t,x\n0,\xce\xb8\x7f\n", ":3: x: not a number: '\\xce\\xb8\\x7f'");
  expect_escaped(HEAD "t,x\n0,1\r2\n", ":3: x: not a number: '1\\x0d2'");
  /* shortening counts bytes of the file: 60 escapes, then "..." */
  char text[256], suffix[512];
  size_t n = (size_t)snprintf(text, sizeof text, HEAD "t,x\n0,");
  memset(text + n, '\x1b', 70);
  snprintf(text + n + 70, sizeof text - n - 70, "\n");
  n = (size_t)snprintf(suffix, sizeof suffix, ":3: x: not a number: '");
  for (int k = 0; k < 60; k++) n += (size_t)snprintf(suffix + n, sizeof suffix - n, "\\x1b");
  snprintf(suffix + n, sizeof suffix - n, "...'");
  expect_escaped(text, suffix);
  /* a long column name as the field is shortened as well */
  char name[80];
  memset(name, 'n', 70);
  name[70] = '\0';
  snprintf(text, sizeof text, HEAD "t,%s\n0,?\n", name);
  snprintf(suffix, sizeof suffix, ":3: %.60s...: not a number: '?'", name);
  expect_escaped(text, suffix);
  /* the table itself keeps the bytes: only messages are escaped */
  const char ok[] = HEAD "# note: \x1b[1mbold\xce\xb8\nt,\x1b[0m\n0,1\n";
  tb_table *t = load_ok(ok, sizeof ok - 1, NULL);
  cr_assert_str_eq(tb_table_meta(t, "note"), "\x1b[1mbold\xce\xb8");
  cr_assert_str_eq(tb_table_column_name(t, 1), "\x1b[0m");
  tb_table_free(t);
}

/* ---- tables from arrays ---- */

static void expect_build_error(tb_table *t, int got, int status, const char *message)
{
  cr_assert_eq(got, status, "status %d, expected %d (%s)", got, status, tb_table_error(t));
  cr_assert_str_eq(tb_table_error(t), message);
}

Test(table, from_arrays)
{
  double tt[4] = {0.0, 0.5, 1.0, 2.0}, x[4] = {1.0, -2.0, 3.5, 1e300}, y[4] = {-0.0, 4.9e-324, 7.0, 8.0};
  tb_table *t = new_table(NULL);
  cr_assert_str_eq(tb_table_name(t), "(arrays)");
  cr_assert_eq(tb_table_add_column(t, "t", tt, 4), TB_COMPARE_OK, "%s", tb_table_error(t));
  cr_assert_eq(tb_table_add_column(t, "cm.rx", x, 4), TB_COMPARE_OK, "%s", tb_table_error(t));
  cr_assert_eq(tb_table_add_column(t, "sub-sat_2.tension", y, 4), TB_COMPARE_OK, "%s", tb_table_error(t));
  cr_assert_eq(tb_table_set_meta(t, "case", "libration-in-1km"), TB_COMPARE_OK, "%s", tb_table_error(t));
  cr_assert_eq(tb_table_set_meta(t, "note", "value: with a colon"), TB_COMPARE_OK);
  cr_assert_eq(tb_table_set_meta(t, "empty", ""), TB_COMPARE_OK);
  cr_assert_str_eq(tb_table_error(t), "");
  /* copied: changing the arrays afterwards changes nothing */
  const double x2 = x[2];
  x[2] = 99.0;
  cr_assert_eq(tb_table_rows(t), 4);
  cr_assert_eq(tb_table_columns(t), 3);
  cr_assert_str_eq(tb_table_column_name(t, 1), "cm.rx");
  cr_assert_eq(tb_table_column(t, "cm.rx")[2], x2);
  cr_assert_eq(tb_table_column(t, "cm.rx")[3], 1e300);
  cr_assert(signbit(tb_table_column(t, "sub-sat_2.tension")[0]), "-0 kept");
  cr_assert_eq(tb_table_column(t, "sub-sat_2.tension")[1], 4.9e-324);
  cr_assert_eq(tb_table_column(t, "t")[3], 2.0);
  cr_assert_eq(tb_table_row_line(t, 0), 0, "no file lines");
  cr_assert_eq(tb_table_meta_count(t), 3);
  cr_assert_str_eq(tb_table_meta_key(t, 0), "case");
  cr_assert_str_eq(tb_table_meta_key(t, 2), "empty");
  cr_assert_str_eq(tb_table_meta(t, "note"), "value: with a colon");
  cr_assert_str_eq(tb_table_meta(t, "empty"), "");
  cr_assert_eq(tb_table_meta_line(t, "case"), 0);

  /* errors: each leaves the table as it was */
  double bad[4] = {1, 2, 3, 4};
  expect_build_error(t, tb_table_add_column(t, "", bad, 4), TB_COMPARE_EFORMAT,
                     "(arrays): header: empty column name (column 4)");
  expect_build_error(t, tb_table_add_column(t, "cm rx", bad, 4), TB_COMPARE_EFORMAT,
                     "(arrays): header: column name 'cm rx' contains a space or a quote");
  expect_build_error(t, tb_table_add_column(t, "a\tb", bad, 4), TB_COMPARE_EFORMAT,
                     "(arrays): header: column name 'a\\x09b' contains a space or a quote");
  expect_build_error(t, tb_table_add_column(t, "'a'", bad, 4), TB_COMPARE_EFORMAT,
                     "(arrays): header: column name ''a'' contains a space or a quote");
  expect_build_error(t, tb_table_add_column(t, "a,b", bad, 4), TB_COMPARE_EFORMAT,
                     "(arrays): header: column name 'a,b' contains a comma");
  expect_build_error(t, tb_table_add_column(t, "a\nb", bad, 4), TB_COMPARE_EFORMAT,
                     "(arrays): header: column name 'a\\x0ab' contains a line break");
  expect_build_error(t, tb_table_add_column(t, "a\rb", bad, 4), TB_COMPARE_EFORMAT,
                     "(arrays): header: column name 'a\\x0db' contains a line break");
  expect_build_error(t, tb_table_add_column(t, "cm.rx", bad, 4), TB_COMPARE_EFORMAT,
                     "(arrays): header: duplicate column 'cm.rx'");
  expect_build_error(t, tb_table_add_column(t, "t", bad, 4), TB_COMPARE_EFORMAT,
                     "(arrays): header: duplicate column 't'");
  expect_build_error(t, tb_table_add_column(t, "cm.ry", bad, 3), TB_COMPARE_EFORMAT,
                     "(arrays): cm.ry: 3 rows, the table has 4");
  expect_build_error(t, tb_table_add_column(t, "cm.ry", bad, 1), TB_COMPARE_EFORMAT,
                     "(arrays): cm.ry: 1 row, the table has 4");
  bad[3] = NAN;
  expect_build_error(t, tb_table_add_column(t, "cm.ry", bad, 4), TB_COMPARE_EFORMAT,
                     "(arrays): cm.ry: not finite at row 3");
  bad[3] = 4.0;
  bad[0] = -INFINITY;
  expect_build_error(t, tb_table_add_column(t, "cm.ry", bad, 4), TB_COMPARE_EFORMAT,
                     "(arrays): cm.ry: not finite at row 0");
  cr_assert_eq(tb_table_columns(t), 3);
  cr_assert_null(tb_table_column(t, "cm.ry"));

  expect_build_error(t, tb_table_set_meta(t, "", "x"), TB_COMPARE_EFORMAT, "(arrays): metadata: empty key");
  expect_build_error(t, tb_table_set_meta(t, " mu", "x"), TB_COMPARE_EFORMAT,
                     "(arrays): metadata: key ' mu' starts with a space");
  expect_build_error(t, tb_table_set_meta(t, "a: b", "x"), TB_COMPARE_EFORMAT,
                     "(arrays): metadata: key 'a: b' contains ': '");
  expect_build_error(t, tb_table_set_meta(t, "a\nb", "x"), TB_COMPARE_EFORMAT,
                     "(arrays): metadata: key 'a\\x0ab' contains a line break");
  expect_build_error(t, tb_table_set_meta(t, "mu", "1\r\n# x: y"), TB_COMPARE_EFORMAT,
                     "(arrays): mu: value '1\\x0d\\x0a# x: y' contains a line break");
  expect_build_error(t, tb_table_set_meta(t, "case", "other"), TB_COMPARE_EFORMAT,
                     "(arrays): case: duplicate metadata key");
  expect_build_error(t, tb_table_set_meta(t, "k\x1b", "1"), TB_COMPARE_OK, "");
  expect_build_error(t, tb_table_set_meta(t, "k\x1b", "2"), TB_COMPARE_EFORMAT,
                     "(arrays): k\\x1b: duplicate metadata key");
  cr_assert_eq(tb_table_meta_count(t), 4);
  cr_assert_str_eq(tb_table_meta(t, "case"), "libration-in-1km");

  /* columns added out of name order are all found by name */
  const char *more[] = {"z9", "a1", "m5", "b2", "y8"};
  for (int k = 0; k < 5; k++) {
    const double w[4] = {k, k, k, k};
    cr_assert_eq(tb_table_add_column(t, more[k], w, 4), TB_COMPARE_OK, "%s", tb_table_error(t));
  }
  for (int k = 0; k < 5; k++) {
    cr_assert_eq(tb_table_column(t, more[k])[2], (double)k, "%s", more[k]);
    cr_assert_str_eq(tb_table_column_name(t, 3 + (size_t)k), more[k]);
  }
  cr_assert_eq(tb_table_column(t, "cm.rx")[2], x2);
  cr_assert_null(tb_table_column(t, "c"));
  expect_build_error(t, tb_table_add_column(t, "m5", x, 4), TB_COMPARE_EFORMAT,
                     "(arrays): header: duplicate column 'm5'");

  /* the name the messages use */
  cr_assert_eq(tb_table_set_name(t, "simulator output"), TB_COMPARE_OK);
  cr_assert_str_eq(tb_table_name(t), "simulator output");
  expect_build_error(t, tb_table_add_column(t, "cm.rx", x, 4), TB_COMPARE_EFORMAT,
                     "simulator output: header: duplicate column 'cm.rx'");
  tb_table_free(t);
}

Test(table, from_arrays_first_column)
{
  tb_table *t = new_table(NULL);
  double v[4] = {0, 1, 2, 3};
  expect_build_error(t, tb_table_add_column(t, "x", v, 4), TB_COMPARE_EFORMAT,
                     "(arrays): header: first column must be 't', found 'x'");
  expect_build_error(t, tb_table_add_column(t, "", v, 4), TB_COMPARE_EFORMAT,
                     "(arrays): header: first column must be 't', found ''");
  expect_build_error(t, tb_table_add_column(t, "t", v, 0), TB_COMPARE_EFORMAT, "(arrays): t: no rows");
  v[2] = 1.0;
  expect_build_error(t, tb_table_add_column(t, "t", v, 4), TB_COMPARE_EFORMAT,
                     "(arrays): t: not strictly increasing at row 2");
  v[2] = 0.5;
  expect_build_error(t, tb_table_add_column(t, "t", v, 4), TB_COMPARE_EFORMAT,
                     "(arrays): t: not strictly increasing at row 2");
  const double z[2] = {0.0, -0.0}; /* -0 equals 0 */
  expect_build_error(t, tb_table_add_column(t, "t", z, 2), TB_COMPARE_EFORMAT,
                     "(arrays): t: not strictly increasing at row 1");
  const double n[3] = {0.0, NAN, 2.0};
  expect_build_error(t, tb_table_add_column(t, "t", n, 3), TB_COMPARE_EFORMAT, "(arrays): t: not finite at row 1");
  cr_assert_eq(tb_table_columns(t), 0);
  cr_assert_eq(tb_table_rows(t), 0);
  /* one row is enough */
  cr_assert_eq(tb_table_add_column(t, "t", v, 1), TB_COMPARE_OK, "%s", tb_table_error(t));
  cr_assert_eq(tb_table_rows(t), 1);
  tb_table_free(t);
}

Test(table, from_arrays_limits)
{
  const double v[3] = {0, 1, 2};
  const tb_table_limits cols = {.max_columns = 2};
  tb_table *t = new_table(&cols);
  cr_assert_eq(tb_table_add_column(t, "t", v, 3), TB_COMPARE_OK);
  cr_assert_eq(tb_table_add_column(t, "a", v, 3), TB_COMPARE_OK);
  expect_build_error(t, tb_table_add_column(t, "b", v, 3), TB_COMPARE_ELIMIT,
                     "(arrays): header: 3 columns, more than the limit of 2");
  tb_table_free(t);
  const tb_table_limits cells = {.max_cells = 5};
  t = new_table(&cells);
  cr_assert_eq(tb_table_add_column(t, "t", v, 3), TB_COMPARE_OK);
  expect_build_error(t, tb_table_add_column(t, "a", v, 3), TB_COMPARE_ELIMIT,
                     "(arrays): row: 3 rows of 2 columns, more than the limit of 5 cells");
  tb_table_free(t);
  const tb_table_limits two = {.max_cells = 2};
  t = new_table(&two);
  expect_build_error(t, tb_table_add_column(t, "t", v, 3), TB_COMPARE_ELIMIT,
                     "(arrays): row: 3 rows of 1 column, more than the limit of 2 cells");
  tb_table_free(t);
}

Test(table, columns_added_to_a_file)
{
  const char text[] = HEAD "# case: x\nt,x\n0,1\n\n1,2\n";
  tb_table *t = new_table(NULL);
  cr_assert_eq(tb_table_parse(t, "run.csv", text, sizeof text - 1), TB_COMPARE_OK);
  const double d[2] = {10, 20};
  cr_assert_eq(tb_table_add_column(t, "x.derived", d, 2), TB_COMPARE_OK, "%s", tb_table_error(t));
  cr_assert_eq(tb_table_column(t, "x.derived")[1], 20.0);
  cr_assert_eq(tb_table_row_line(t, 1), 6, "file lines stay");
  expect_build_error(t, tb_table_add_column(t, "y", d, 1), TB_COMPARE_EFORMAT, "run.csv: y: 1 row, the table has 2");
  expect_build_error(t, tb_table_set_meta(t, "case", "y"), TB_COMPARE_EFORMAT,
                     "run.csv: case: duplicate metadata key (first on line 2)");
  cr_assert_eq(tb_table_set_meta(t, "mu", "3.986e14"), TB_COMPARE_OK);
  cr_assert_eq(tb_table_meta_line(t, "mu"), 0);
  cr_assert_eq(tb_table_meta_line(t, "case"), 2);
  tb_table_free(t);
}

/* ---- NULL arguments ---- */

Test(table, null_arguments)
{
  tb_table_free(NULL); /* must not crash */
  cr_assert_not_null(tb_table_error(NULL));
  tb_table *t = new_table(NULL);
  const tb_table_limits lim = {0};
  const double v[1] = {0};
  cr_assert_eq(tb_table_set_limits(NULL, &lim), TB_COMPARE_EINVAL);
  cr_assert_eq(tb_table_set_limits(t, NULL), TB_COMPARE_EINVAL);
  cr_assert_str_eq(tb_table_error(t), "tb_table_set_limits: NULL argument");
  cr_assert_eq(tb_table_set_name(NULL, "x"), TB_COMPARE_EINVAL);
  cr_assert_eq(tb_table_set_name(t, NULL), TB_COMPARE_EINVAL);
  cr_assert_str_eq(tb_table_error(t), "tb_table_set_name: NULL argument");
  cr_assert_eq(tb_table_load(NULL, "x.csv"), TB_COMPARE_EINVAL);
  cr_assert_eq(tb_table_parse(NULL, "x.csv", "", 0), TB_COMPARE_EINVAL);
  cr_assert_eq(tb_table_add_column(NULL, "t", v, 1), TB_COMPARE_EINVAL);
  cr_assert_eq(tb_table_set_meta(NULL, "k", "v"), TB_COMPARE_EINVAL);

  /* a NULL argument other than the table empties it like any failed read */
  const char text[] = HEAD "t\n0\n";
  cr_assert_eq(tb_table_parse(t, "x.csv", text, sizeof text - 1), TB_COMPARE_OK);
  cr_assert_eq(tb_table_load(t, NULL), TB_COMPARE_EINVAL);
  cr_assert_str_eq(tb_table_error(t), "tb_table_load: NULL argument");
  assert_empty(t, "load NULL");
  cr_assert_eq(tb_table_parse(t, "x.csv", text, sizeof text - 1), TB_COMPARE_OK);
  cr_assert_eq(tb_table_parse(t, NULL, text, sizeof text - 1), TB_COMPARE_EINVAL);
  cr_assert_str_eq(tb_table_error(t), "tb_table_parse: NULL argument");
  assert_empty(t, "parse NULL name");
  cr_assert_eq(tb_table_parse(t, "x.csv", NULL, 0), TB_COMPARE_EINVAL);
  cr_assert_str_eq(tb_table_error(t), "tb_table_parse: NULL argument");
  cr_assert_eq(tb_table_add_column(t, NULL, v, 1), TB_COMPARE_EINVAL);
  cr_assert_str_eq(tb_table_error(t), "tb_table_add_column: NULL argument");
  cr_assert_eq(tb_table_add_column(t, "t", NULL, 1), TB_COMPARE_EINVAL);
  cr_assert_str_eq(tb_table_error(t), "tb_table_add_column: NULL argument");
  cr_assert_eq(tb_table_set_meta(t, NULL, "v"), TB_COMPARE_EINVAL);
  cr_assert_str_eq(tb_table_error(t), "tb_table_set_meta: NULL argument");
  cr_assert_eq(tb_table_set_meta(t, "k", NULL), TB_COMPARE_EINVAL);
  cr_assert_str_eq(tb_table_error(t), "tb_table_set_meta: NULL argument");
  cr_assert_eq(tb_table_columns(t), 0);
  cr_assert_eq(tb_table_meta_count(t), 0);

  /* accessors: 0 or NULL */
  cr_assert_null(tb_table_name(NULL));
  cr_assert_eq(tb_table_rows(NULL), 0);
  cr_assert_eq(tb_table_columns(NULL), 0);
  cr_assert_null(tb_table_column_name(NULL, 0));
  cr_assert_null(tb_table_column(NULL, "t"));
  cr_assert_null(tb_table_column(t, NULL));
  cr_assert_eq(tb_table_row_line(NULL, 0), 0);
  cr_assert_null(tb_table_meta(NULL, "case"));
  cr_assert_null(tb_table_meta(t, NULL));
  cr_assert_eq(tb_table_meta_line(NULL, "case"), 0);
  cr_assert_eq(tb_table_meta_line(t, NULL), 0);
  cr_assert_eq(tb_table_meta_count(NULL), 0);
  cr_assert_null(tb_table_meta_key(NULL, 0));
  cr_assert_null(tb_table_column_name(t, 0));
  cr_assert_null(tb_table_meta_key(t, 0));
  tb_table_free(t);
}

Test(table, strerror_names_every_status)
{
  cr_assert_str_eq(tb_compare_strerror(TB_COMPARE_OK), "success");
  cr_assert_str_eq(tb_compare_strerror(TB_COMPARE_EINVAL), "invalid argument");
  cr_assert_str_eq(tb_compare_strerror(TB_COMPARE_EIO), "file cannot be opened or read");
  cr_assert_str_eq(tb_compare_strerror(TB_COMPARE_EFORMAT), "not a valid uniform CSV file");
  cr_assert_str_eq(tb_compare_strerror(TB_COMPARE_ENOMEM), "out of memory");
  cr_assert_str_eq(tb_compare_strerror(TB_COMPARE_ENOTFOUND), "no such column or metadata key");
  cr_assert_str_eq(tb_compare_strerror(TB_COMPARE_ELIMIT), "input exceeds a size limit");
  cr_assert_str_eq(tb_compare_strerror(-1), "not a status of the tetherbench comparator");
}

/* A plain CSV (no magic line, a header, rows) is read only when the handle
 * accepts it, says it was plain, and carries no metadata; a file in the
 * format on the same handle is not plain. Off by default: validate needs
 * the format. */
Test(table, plain_csv_only_when_accepted)
{
  static const char plain[] = "# exported by another tool\nt,x\n0,1.5\n1,2.5\n";
  static const char formatted[] = "# tetherbench-csv: 1\n# case: c\nt,x\n0,1\n";
  tb_table *t = tb_table_create();
  cr_assert_not_null(t);
  cr_assert_eq(tb_table_parse(t, "p.csv", plain, sizeof plain - 1), TB_COMPARE_EFORMAT);
  cr_assert_str_eq(tb_table_error(t), "p.csv:1: tetherbench-csv: first line must be '# tetherbench-csv: 1'");
  cr_assert_eq(tb_table_set_accept_plain(t, 1), TB_COMPARE_OK);
  cr_assert_eq(tb_table_parse(t, "p.csv", plain, sizeof plain - 1), TB_COMPARE_OK, "%s", tb_table_error(t));
  cr_assert_eq(tb_table_is_plain(t), 1);
  cr_assert_eq(tb_table_rows(t), 2);
  cr_assert_eq(tb_table_column(t, "x")[1], 2.5);
  cr_assert_eq(tb_table_meta_count(t), 0);
  cr_assert_eq(tb_table_header_line(t), 2);
  cr_assert_eq(tb_table_parse(t, "f.csv", formatted, sizeof formatted - 1), TB_COMPARE_OK);
  cr_assert_eq(tb_table_is_plain(t), 0);
  cr_assert_str_eq(tb_table_meta(t, "case"), "c");
  cr_assert_eq(tb_table_set_accept_plain(NULL, 1), TB_COMPARE_EINVAL);
  cr_assert_eq(tb_table_is_plain(NULL), 0);
  tb_table_free(t);
}

/* ---- tb_table_write ---- */

/* A table built from arrays, written and read back: the same values bit for
 * bit (%.17g round-trips), the metadata in order, the exact bytes; a second
 * write replaces the file whole; no temporary is left. */
Test(table, write_round_trip)
{
  scratch s;
  scratch_open(&s, "w.csv");
  tb_table *t = new_table(NULL);
  const double tv[] = {0, 0.1, 1e-300 + 1}, x[] = {-0.0, 1.0 / 3.0, 6.02214076e23};
  cr_assert_eq(tb_table_add_column(t, "t", tv, 3), TB_COMPARE_OK, "%s", tb_table_error(t));
  cr_assert_eq(tb_table_add_column(t, "a.x", x, 3), TB_COMPARE_OK, "%s", tb_table_error(t));
  cr_assert_eq(tb_table_set_meta(t, "solution", "re-law"), TB_COMPARE_OK);
  cr_assert_eq(tb_table_set_meta(t, "re-law.delay", "1000"), TB_COMPARE_OK);
  cr_assert_eq(tb_table_write(t, s.path), TB_COMPARE_OK, "%s", tb_table_error(t));
  char text[512] = "";
  FILE *f = fopen(s.path, "r");
  cr_assert_not_null(f);
  const size_t n = fread(text, 1, sizeof text - 1, f);
  fclose(f);
  text[n] = 0;
  cr_assert_str_eq(text, "# tetherbench-csv: 1\n# solution: re-law\n# re-law.delay: 1000\nt,a.x\n0,-0\n"
                         "0.10000000000000001,0.33333333333333331\n1,6.0221407599999999e+23\n");
  struct stat st;
  cr_assert_eq(stat(s.path, &st), 0);
  cr_assert_eq(st.st_mode & 0777, 0644, "a data file to share, not mkstemp's 0600");
  tb_table *back = new_table(NULL);
  cr_assert_eq(tb_table_load(back, s.path), TB_COMPARE_OK, "%s", tb_table_error(back));
  cr_assert(memcmp(tb_table_column(back, "a.x"), x, sizeof x) == 0, "values bit for bit");
  cr_assert_str_eq(tb_table_meta(back, "re-law.delay"), "1000");
  /* a table that was read writes its own first line once */
  cr_assert_eq(tb_table_write(back, s.path), TB_COMPARE_OK, "%s", tb_table_error(back));
  f = fopen(s.path, "r");
  char again[512] = "";
  again[fread(again, 1, sizeof again - 1, f)] = 0;
  fclose(f);
  cr_assert_str_eq(again, text);
  tb_table_free(back);
  tb_table_free(t);
  scratch_close(&s); /* rmdir fails if a temporary were left: checked below */
  cr_assert_neq(access(s.dir, F_OK), 0, "%s: nothing but the file was left", s.dir);
}

Test(table, write_refusals)
{
  tb_table *t = new_table(NULL);
  const double tv[] = {0};
  cr_assert_eq(tb_table_write(t, "x.csv"), TB_COMPARE_EINVAL); /* no columns */
  cr_assert_str_eq(tb_table_error(t), "tb_table_write: no path, or a table without columns");
  cr_assert_eq(tb_table_add_column(t, "t", tv, 1), TB_COMPARE_OK);
  cr_assert_eq(tb_table_write(t, ""), TB_COMPARE_EINVAL);
  cr_assert_eq(tb_table_write(NULL, "x.csv"), TB_COMPARE_EINVAL);
  /* what is not a regular file is never replaced (as root, rename() would
   * replace even a device): a directory and a FIFO of a scratch directory,
   * not /dev/null, so that a broken writer cannot damage the machine */
  scratch s;
  scratch_open(&s, "d.csv");
  cr_assert_eq(mkdir(s.path, 0755), 0);
  char want[700];
  snprintf(want, sizeof want, "%s: exists and is not a regular file: refusing to replace it", s.path);
  cr_assert_eq(tb_table_write(t, s.path), TB_COMPARE_EIO);
  cr_assert_str_eq(tb_table_error(t), want);
  cr_assert_eq(rmdir(s.path), 0, "the directory is still a directory");
  cr_assert_eq(mkfifo(s.path, 0644), 0);
  cr_assert_eq(tb_table_write(t, s.path), TB_COMPARE_EIO);
  cr_assert_str_eq(tb_table_error(t), want);
  struct stat st;
  cr_assert(lstat(s.path, &st) == 0 && S_ISFIFO(st.st_mode), "the FIFO is still a FIFO");
  scratch_close(&s);
  /* a directory that does not exist: no temporary can be made */
  cr_assert_eq(tb_table_write(t, "/nonexistent-dir/x.csv"), TB_COMPARE_EIO);
  const char *prefix = "/nonexistent-dir/x.csv: cannot create a temporary file /nonexistent-dir/x.csv.tmp";
  cr_assert(!strncmp(tb_table_error(t), prefix, strlen(prefix)), "%s", tb_table_error(t));
  cr_assert(strstr(tb_table_error(t), ": No such file or directory") != NULL, "%s", tb_table_error(t));
  tb_table_free(t);
}
