/*
 * test_junit.c - the JUnit XML report (tb_runner.h, "JUnit XML reports"):
 * tb_junit_escape on markup, control characters and (in)valid UTF-8, the
 * exact document of a small report, misuse, and the atomic write (an
 * existing file replaced, a directory refused, nothing left behind).
 */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "tb_runner.h"
#include "tb_test.h"

static void assert_escape(const char *in, const char *want)
{
  char out[256];
  const size_t n = tb_junit_escape(out, sizeof out, in);
  cr_assert_str_eq(out, want, "escape of [%s]", in);
  cr_assert_eq(n, strlen(want));
}

Test(junit_escape, markup)
{
  assert_escape("plain text 1.5e-07", "plain text 1.5e-07");
  assert_escape("a<b>&c", "a&lt;b&gt;&amp;c");
  assert_escape("\"double\" 'single'", "&quot;double&quot; &apos;single&apos;");
  assert_escape("&amp;", "&amp;amp;"); /* an entity in the text is text */
  assert_escape("]]>", "]]&gt;");
  assert_escape("", "");
  assert_escape(NULL, "");
}

/* Tab, newline and carriage return are XML characters: kept as character
 * references (an attribute value would turn them into spaces). Every other
 * C0 control character and DEL is not allowed in XML 1.0: shown as \xHH. */
Test(junit_escape, control_characters)
{
  assert_escape("a\tb\nc\rd", "a&#9;b&#10;c&#13;d");
  assert_escape("\x01\x02\x08\x0b\x0c\x1b[0m\x1f\x7f", "\\x01\\x02\\x08\\x0b\\x0c\\x1b[0m\\x1f\\x7f");
  char all[32];
  for (int c = 1; c < 32; c++) all[c - 1] = (char)c;
  all[31] = 0;
  char out[256];
  tb_junit_escape(out, sizeof out, all);
  for (const char *p = out; *p; p++) cr_assert((unsigned char)*p >= 0x20, "raw control byte 0x%02x", *p);
}

/* Well-formed UTF-8 is kept; a byte that is not (a Latin-1 byte, an
 * overlong form, a surrogate, a truncated sequence) and the non-characters
 * U+FFFE/U+FFFF, which XML 1.0 excludes, are shown as \xHH. */
Test(junit_escape, utf8)
{
  assert_escape("caf\xc3\xa9 \xce\xbc \xe2\x82\xac \xf0\x9f\x9b\xb0", "caf\xc3\xa9 \xce\xbc \xe2\x82\xac \xf0\x9f\x9b\xb0");
  assert_escape("caf\xe9", "caf\\xe9");
  assert_escape("\xc0\xaf", "\\xc0\\xaf");
  assert_escape("\xed\xa0\x80", "\\xed\\xa0\\x80");
  assert_escape("\xef\xbf\xbe|\xef\xbf\xbf", "\\xef\\xbf\\xbe|\\xef\\xbf\\xbf");
  assert_escape("\xf4\x90\x80\x80", "\\xf4\\x90\\x80\\x80"); /* past U+10FFFF */
  assert_escape("end\xe2\x82", "end\\xe2\\x82");
  assert_escape("\xc2\x85", "\xc2\x85"); /* U+0085: allowed (a C1 control) */
}

/* As snprintf: the whole length returned, at most size - 1 written. */
Test(junit_escape, truncation)
{
  char out[5];
  cr_assert_eq(tb_junit_escape(out, sizeof out, "a&b"), 7);
  cr_assert_str_eq(out, "a&am");
  cr_assert_eq(tb_junit_escape(NULL, 0, "<>"), 8);
}

/* A fresh directory under the build tree's TMPDIR or /tmp. */
static char *fresh_dir(void)
{
  const char *t = getenv("TMPDIR");
  char *d = malloc(4096);
  cr_assert_not_null(d);
  snprintf(d, 4096, "%s/test_junit-XXXXXX", t && *t ? t : "/tmp");
  cr_assert_not_null(mkdtemp(d));
  return d;
}

static char *read_all(const char *path)
{
  FILE *f = fopen(path, "rb");
  cr_assert_not_null(f, "cannot open %s", path);
  char *s = calloc(1, 1 << 16);
  cr_assert_not_null(s);
  const size_t n = fread(s, 1, (1 << 16) - 1, f);
  s[n] = 0;
  fclose(f);
  return s;
}

static int entries(const char *dir)
{
  DIR *d = opendir(dir);
  cr_assert_not_null(d);
  int n = 0;
  for (struct dirent *e; (e = readdir(d));) n += strcmp(e->d_name, ".") && strcmp(e->d_name, "..");
  closedir(d);
  return n;
}

Test(junit, document)
{
  char *dir = fresh_dir(), path[4200];
  snprintf(path, sizeof path, "%s/r.xml", dir);
  tb_junit *j = tb_junit_create("tetherbench <test>");
  cr_assert_not_null(j);
  cr_assert_eq(tb_junit_check_path(j, path), TB_RUNNER_OK, "%s", tb_junit_error(j));
  cr_assert_eq(tb_junit_begin_suite(j, "case-a"), TB_RUNNER_OK);
  cr_assert_eq(tb_junit_property(j, "file", "x&y.csv"), TB_RUNNER_OK);
  cr_assert_eq(tb_junit_add_error(j, "checks", "bad-input", "x&y.csv:5: cm.ry: not a number: 'abc'\x1b"), TB_RUNNER_OK);
  cr_assert_eq(tb_junit_end_suite(j, 1.5), TB_RUNNER_OK);
  cr_assert_eq(tb_junit_begin_suite(j, "case-b"), TB_RUNNER_OK);
  cr_assert_eq(tb_junit_end_suite(j, NAN), TB_RUNNER_OK);
  cr_assert_eq(tb_junit_write(j, path), TB_RUNNER_OK, "%s", tb_junit_error(j));
  char *s = read_all(path);
  cr_assert_str_eq(s,
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<testsuites name=\"tetherbench &lt;test&gt;\" tests=\"1\" failures=\"0\" errors=\"1\" skipped=\"0\" time=\"1.500\">\n"
    "  <testsuite name=\"case-a\" tests=\"1\" failures=\"0\" errors=\"1\" skipped=\"0\" time=\"1.500\">\n"
    "    <properties>\n"
    "      <property name=\"file\" value=\"x&amp;y.csv\"/>\n"
    "    </properties>\n"
    "    <testcase classname=\"case-a\" name=\"checks\" time=\"0.000\">\n"
    "      <error message=\"x&amp;y.csv:5: cm.ry: not a number: &apos;abc&apos;\\x1b\" type=\"bad-input\">"
    "x&amp;y.csv:5: cm.ry: not a number: &apos;abc&apos;\\x1b</error>\n"
    "    </testcase>\n"
    "  </testsuite>\n"
    "  <testsuite name=\"case-b\" tests=\"0\" failures=\"0\" errors=\"0\" skipped=\"0\" time=\"0.000\">\n"
    "  </testsuite>\n"
    "</testsuites>\n");
  struct stat st;
  cr_assert_eq(stat(path, &st), 0);
  cr_assert_eq(st.st_mode & 0777, 0644, "mode %o", (unsigned)(st.st_mode & 0777));
  /* written again: the file replaced, nothing else left in the directory */
  cr_assert_eq(tb_junit_write(j, path), TB_RUNNER_OK, "%s", tb_junit_error(j));
  cr_assert_eq(entries(dir), 1);
  tb_junit_free(j);
  free(s);
  unlink(path);
  rmdir(dir);
  free(dir);
}

Test(junit, misuse)
{
  tb_junit *j = tb_junit_create(NULL);
  cr_assert_not_null(j);
  cr_assert_eq(tb_junit_property(j, "a", "b"), TB_RUNNER_EINVAL);
  cr_assert_str_eq(tb_junit_error(j), "tb_junit_property: no testsuite open (tb_junit_begin_suite)");
  cr_assert_eq(tb_junit_add_error(j, "a", NULL, "m"), TB_RUNNER_EINVAL);
  cr_assert_eq(tb_junit_add_verification(j, NULL), TB_RUNNER_EINVAL);
  cr_assert_eq(tb_junit_end_suite(j, 0), TB_RUNNER_EINVAL);
  cr_assert_eq(tb_junit_begin_suite(j, "s"), TB_RUNNER_OK);
  cr_assert_eq(tb_junit_begin_suite(j, "t"), TB_RUNNER_EINVAL);
  cr_assert_eq(tb_junit_add_verification(j, NULL), TB_RUNNER_EINVAL);
  cr_assert_eq(tb_junit_add_study(j, NULL, NAN, 0), TB_RUNNER_EINVAL);
  cr_assert_eq(tb_junit_write(j, "never.xml"), TB_RUNNER_EINVAL);
  cr_assert_str_eq(tb_junit_error(j), "tb_junit_write: testsuite s is still open");
  cr_assert_eq(access("never.xml", F_OK), -1);
  cr_assert_eq(tb_junit_check_path(j, ""), TB_RUNNER_EIO);
  cr_assert_str_eq(tb_junit_error(j), "the path is empty");
  tb_junit_free(j);
  tb_junit_free(NULL);
  cr_assert_eq(tb_junit_begin_suite(NULL, "s"), TB_RUNNER_EINVAL);
  cr_assert_eq(tb_junit_write(NULL, "x"), TB_RUNNER_EINVAL);
  cr_assert_str_eq(tb_junit_error(NULL), "no JUnit report (NULL)");
}

/* A directory, a missing directory: refused with the path and the reason,
 * and nothing written. */
Test(junit, refused_paths)
{
  char *dir = fresh_dir(), path[4200];
  tb_junit *j = tb_junit_create("t");
  cr_assert_not_null(j);
  cr_assert_eq(tb_junit_check_path(j, dir), TB_RUNNER_EIO);
  char want[4400];
  snprintf(want, sizeof want, "%s: exists and is a directory, not a regular file: refusing to replace it", dir);
  cr_assert_str_eq(tb_junit_error(j), want);
  cr_assert_eq(tb_junit_write(j, dir), TB_RUNNER_EIO);
  cr_assert_str_eq(tb_junit_error(j), want);
  snprintf(path, sizeof path, "%s/no-dir/r.xml", dir);
  cr_assert_eq(tb_junit_write(j, path), TB_RUNNER_EIO);
  snprintf(want, sizeof want, "%s: cannot create the output file in %s/no-dir: No such file or directory", path, dir);
  cr_assert_str_eq(tb_junit_error(j), want);
  cr_assert_eq(entries(dir), 0);
  tb_junit_free(j);
  rmdir(dir);
  free(dir);
}
