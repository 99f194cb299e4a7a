/*
 * test_table.c - the uniform CSV reader against docs/output-format.md:
 * round trips, tolerated variants and the exact message of every rejection.
 */
#include "compare_test.h"
#include "tb_compare.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef TB_COMPARE_DATA_DIR
#error "TB_COMPARE_DATA_DIR must name tests/compare/data"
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

/* Writes content to DIR/run.csv, expects rejection with "DIR/run.csv" + suffix
 * and the given status. */
static void expect_error_len(const char *content, size_t len, int status, const char *suffix)
{
  scratch s;
  scratch_open(&s, "run.csv");
  scratch_write(&s, content, len);
  char err[1024] = "", expected[1024];
  tb_table *t = (tb_table *)1;
  const int got = tb_table_load(s.path, &t, err, sizeof err);
  snprintf(expected, sizeof expected, "%s%s", s.path, suffix);
  cr_assert_eq(got, status, "status %d, expected %d (%s)", got, status, err);
  cr_assert_null(t, "table must be NULL on failure");
  cr_assert_str_eq(err, expected);
  /* tb_table_read gives the same message and NULL */
  char err2[1024] = "";
  cr_assert_null(tb_table_read(s.path, err2, sizeof err2));
  cr_assert_str_eq(err2, expected);
  scratch_close(&s);
}

static void expect_error(const char *content, const char *suffix)
{
  expect_error_len(content, strlen(content), TB_COMPARE_EFORMAT, suffix);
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
  scratch s;
  scratch_open(&s, "run.csv");
  scratch_write(&s, text, strlen(text));
  char err[512] = "";
  tb_table *t = tb_table_read(s.path, err, sizeof err);
  cr_assert_not_null(t, "valid file rejected: %s", err);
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
  tb_table_free(t);
  scratch_close(&s);
  free(text);
}

Test(table, round_trip_lf) { check_round_trip("\n"); }

Test(table, round_trip_crlf) { check_round_trip("\r\n"); }

Test(table, no_final_newline_and_only_t)
{
  scratch s;
  scratch_open(&s, "run.csv");
  const char *text = HEAD "t\n-1\n1e-400\n0.5";
  scratch_write(&s, text, strlen(text));
  char err[256] = "";
  tb_table *t = tb_table_read(s.path, err, sizeof err);
  cr_assert_not_null(t, "%s", err);
  cr_assert_eq(tb_table_rows(t), 3);
  cr_assert_eq(tb_table_columns(t), 1);
  const double *c = tb_table_column(t, "t");
  cr_assert_eq(c[0], -1.0);
  /* 1e-400 underflows (ERANGE) to 0: accepted, it is the nearest double */
  cr_assert_eq(c[1], 0.0);
  cr_assert_eq(c[2], 0.5);
  tb_table_free(t);
  scratch_close(&s);
}

Test(table, long_lines)
{
  /* 20000 columns: lines of ~250 kB (no fixed line-length limit) */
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
  scratch s;
  scratch_open(&s, "run.csv");
  scratch_write(&s, buf, len);
  char err[256] = "";
  tb_table *t = tb_table_read(s.path, err, sizeof err);
  cr_assert_not_null(t, "%s", err);
  cr_assert_eq(tb_table_columns(t), cols);
  cr_assert_eq(tb_table_rows(t), 2);
  cr_assert_str_eq(tb_table_column_name(t, cols - 1), "body19999.x");
  const double *c = tb_table_column(t, "body19999.x");
  cr_assert_not_null(c);
  cr_assert_eq(c[0], 19999.0);
  cr_assert_eq(c[1], 19999.25);
  tb_table_free(t);
  scratch_close(&s);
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
  scratch s;
  scratch_open(&s, "run.csv");
  scratch_write(&s, buf, len);
  tb_table *t = tb_table_read(s.path, NULL, 0);
  cr_assert_not_null(t);
  cr_assert_eq(tb_table_rows(t), rows);
  const double *x = tb_table_column(t, "x");
  for (size_t i = 0; i < rows; i++) cr_assert_eq(x[i], sqrt((double)i), "row %zu", i);
  tb_table_free(t);
  scratch_close(&s);
  free(buf);
}

Test(table, example_from_the_format_doc)
{
  char err[512] = "";
  tb_table *t = tb_table_read(TB_COMPARE_DATA_DIR "/example.csv", err, sizeof err);
  cr_assert_not_null(t, "%s", err);
  cr_assert_eq(tb_table_rows(t), 3);
  cr_assert_eq(tb_table_columns(t), 13);
  cr_assert_str_eq(tb_table_meta(t, "case"), "libration-in-1km");
  cr_assert_str_eq(tb_table_meta(t, "body.subsatellite.mass"), "500");
  cr_assert_str_eq(tb_table_meta(t, "orbit_rate"), "0.0011589538536026591");
  cr_assert_eq(tb_table_column(t, "cm.rx")[0], 6678137.0);
  cr_assert_eq(tb_table_column(t, "cm.vy")[0], 7725.76);
  cr_assert_eq(tb_table_column(t, "t")[2], 20.0);
  cr_assert_eq(tb_table_column(t, "line.phi")[2], -2.5e-05);
  tb_table_free(t);
}

Test(table, free_null) { tb_table_free(NULL); /* must not crash */ cr_assert(1); }

Test(table, null_table_accessors)
{
  cr_assert_eq(tb_table_rows(NULL), 0);
  cr_assert_eq(tb_table_columns(NULL), 0);
  cr_assert_null(tb_table_column_name(NULL, 0));
  cr_assert_null(tb_table_column(NULL, "t"));
  cr_assert_null(tb_table_meta(NULL, "case"));
}

/* ---- rejections: exact messages ---- */

Test(table, missing_file)
{
  char err[512] = "";
  tb_table *t = (tb_table *)1;
  cr_assert_eq(tb_table_load("/nonexistent/run.csv", &t, err, sizeof err), TB_COMPARE_EIO);
  cr_assert_null(t);
  cr_assert_str_eq(err, "/nonexistent/run.csv: cannot open: No such file or directory");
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
}

Test(table, crlf_errors_keep_line_numbers)
{
  expect_error("# tetherbench-csv: 1\r\nt,x\r\n0,1\r\n1,abc\r\n", ":4: x: not a number: 'abc'");
}
