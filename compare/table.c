/*
 * table.c - reader of the uniform CSV format, docs/output-format.md.
 *
 * The file is read line by line with getline (no line-length limit). Every
 * rejection names the file, the 1-based line, the field (a column name, or
 * tetherbench-csv / header / row / line) and the problem. Columns are stored
 * as separate arrays so that tb_table_column hands out a contiguous series.
 */
#include "tb_compare.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>

#define MAGIC_KEY "tetherbench-csv"
#define MAGIC_LINE "# tetherbench-csv: 1"
/* Offending field text longer than this is shortened in messages. */
#define QUOTE_MAX 60

struct tb_table {
  size_t rows, cols, cap;
  char **names;   /* cols names */
  double **data;  /* cols arrays of cap values */
  size_t nmeta;
  char **keys;    /* nmeta keys */
  char **values;  /* nmeta values */
  size_t *meta_line;
};

static void set_err(char *err, size_t errlen, const char *fmt, ...)
{
  if (!err || errlen == 0) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(err, errlen, fmt, ap);
  va_end(ap);
}

static char *dup_string(const char *s, size_t len)
{
  char *d = malloc(len + 1);
  if (d) {
    memcpy(d, s, len);
    d[len] = '\0';
  }
  return d;
}

void tb_table_free(tb_table *table)
{
  if (!table) return;
  for (size_t j = 0; j < table->cols; j++) {
    free(table->names[j]);
    free(table->data ? table->data[j] : NULL);
  }
  free(table->names);
  free(table->data);
  for (size_t k = 0; k < table->nmeta; k++) {
    free(table->keys[k]);
    free(table->values[k]);
  }
  free(table->keys);
  free(table->values);
  free(table->meta_line);
  free(table);
}

/* Parsing state shared by the helpers below (one per call: no globals). */
typedef struct {
  const char *path;
  size_t line;
  char *err;
  size_t errlen;
  tb_table *t;
} reader;

static int format_error(reader *r, const char *field, const char *fmt, ...)
{
  if (r->err && r->errlen > 0) {
    char problem[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(problem, sizeof problem, fmt, ap);
    va_end(ap);
    snprintf(r->err, r->errlen, "%s:%zu: %s: %s", r->path, r->line, field, problem);
  }
  return TB_COMPARE_EFORMAT;
}

static int nomem(reader *r)
{
  set_err(r->err, r->errlen, "%s:%zu: out of memory", r->path, r->line);
  return TB_COMPARE_ENOMEM;
}

static int is_blank(const char *s)
{
  for (; *s; s++)
    if (*s != ' ' && *s != '\t') return 0;
  return 1;
}

/* Splits a '#' line into key and value. Returns 0 for a comment (no ": "
 * or an empty key). The key runs from the first non-space after '#' to the
 * first ": "; the value is the rest without surrounding spaces/tabs. */
static int split_meta(char *line, char **key, char **value)
{
  char *k = line + 1;
  while (*k == ' ' || *k == '\t') k++;
  char *sep = strstr(k, ": ");
  if (!sep || sep == k) return 0;
  *sep = '\0';
  char *v = sep + 2;
  while (*v == ' ' || *v == '\t') v++;
  char *end = v + strlen(v);
  while (end > v && (end[-1] == ' ' || end[-1] == '\t')) *--end = '\0';
  *key = k;
  *value = v;
  return 1;
}

static int add_meta(reader *r, char *key, char *value)
{
  tb_table *t = r->t;
  for (size_t k = 0; k < t->nmeta; k++)
    if (strcmp(t->keys[k], key) == 0)
      return format_error(r, key, "duplicate metadata key (first on line %zu)", t->meta_line[k]);
  char **keys = realloc(t->keys, (t->nmeta + 1) * sizeof *keys);
  if (!keys) return nomem(r);
  t->keys = keys;
  char **values = realloc(t->values, (t->nmeta + 1) * sizeof *values);
  if (!values) return nomem(r);
  t->values = values;
  size_t *lines = realloc(t->meta_line, (t->nmeta + 1) * sizeof *lines);
  if (!lines) return nomem(r);
  t->meta_line = lines;
  char *kd = dup_string(key, strlen(key)), *vd = dup_string(value, strlen(value));
  if (!kd || !vd) {
    free(kd);
    free(vd);
    return nomem(r);
  }
  t->keys[t->nmeta] = kd;
  t->values[t->nmeta] = vd;
  t->meta_line[t->nmeta] = r->line;
  t->nmeta++;
  return TB_COMPARE_OK;
}

/* Number of comma-separated fields of line. */
static size_t count_fields(const char *line)
{
  size_t n = 1;
  for (; *line; line++)
    if (*line == ',') n++;
  return n;
}

static int by_name(const void *a, const void *b)
{
  const char *const *x = a, *const *y = b;
  const int c = strcmp(*x, *y);
  /* tie-break on address = column order, so the later duplicate is reported */
  return c ? c : (*x > *y) - (*x < *y);
}

static int parse_header(reader *r, char *line)
{
  tb_table *t = r->t;
  const size_t cols = count_fields(line);
  t->names = calloc(cols, sizeof *t->names);
  t->data = calloc(cols, sizeof *t->data);
  if (!t->names || !t->data) return nomem(r);
  char *field = line;
  for (size_t j = 0; j < cols; j++) {
    char *comma = strchr(field, ',');
    if (comma) *comma = '\0';
    if (j == 0 && strcmp(field, "t") != 0)
      return format_error(r, "header", "first column must be 't', found '%.*s'", QUOTE_MAX, field);
    if (*field == '\0') return format_error(r, "header", "empty column name (column %zu)", j + 1);
    if (strpbrk(field, " \t\"'"))
      return format_error(r, "header", "column name '%.*s' contains a space or a quote", QUOTE_MAX, field);
    t->names[j] = dup_string(field, strlen(field));
    if (!t->names[j]) return nomem(r);
    t->cols = j + 1;
    field = comma ? comma + 1 : field + strlen(field);
  }
  /* duplicates: sort the name pointers (O(c log c) for wide bead models) */
  char **sorted = malloc(cols * sizeof *sorted);
  if (!sorted) return nomem(r);
  memcpy(sorted, t->names, cols * sizeof *sorted);
  qsort(sorted, cols, sizeof *sorted, by_name);
  int status = TB_COMPARE_OK;
  for (size_t j = 1; j < cols && status == TB_COMPARE_OK; j++)
    if (strcmp(sorted[j - 1], sorted[j]) == 0)
      status = format_error(r, "header", "duplicate column '%.*s'", QUOTE_MAX, sorted[j]);
  free(sorted);
  return status;
}

/* Parses one field as a finite decimal number (strtod syntax, the whole
 * field, no surrounding spaces). */
static int parse_number(reader *r, const char *name, const char *field, double *out)
{
  const char *dots = strlen(field) > QUOTE_MAX ? "..." : "";
  if (*field == '\0' || *field == ' ' || *field == '\t')
    return format_error(r, name, "not a number: '%.*s%s'", QUOTE_MAX, field, dots);
  const char *p = field;
  if (*p == '+' || *p == '-') p++;
  if (p[0] == '0' && (p[1] == 'x' || p[1] == 'X'))
    return format_error(r, name, "not a decimal number: '%.*s%s'", QUOTE_MAX, field, dots);
  char *end;
  errno = 0;
  const double v = strtod(field, &end);
  if (end == field || *end != '\0')
    return format_error(r, name, "not a number: '%.*s%s'", QUOTE_MAX, field, dots);
  if (errno == ERANGE && isinf(v))
    return format_error(r, name, "out of range: '%.*s%s'", QUOTE_MAX, field, dots);
  if (!isfinite(v)) return format_error(r, name, "not finite: '%.*s%s'", QUOTE_MAX, field, dots);
  /* ERANGE on underflow leaves a tiny or zero value: accepted */
  *out = v;
  return TB_COMPARE_OK;
}

static int grow(reader *r)
{
  tb_table *t = r->t;
  const size_t cap = t->cap ? 2 * t->cap : 1024;
  for (size_t j = 0; j < t->cols; j++) {
    double *d = realloc(t->data[j], cap * sizeof *d);
    if (!d) return nomem(r);
    t->data[j] = d;
  }
  t->cap = cap;
  return TB_COMPARE_OK;
}

static int parse_row(reader *r, char *line)
{
  tb_table *t = r->t;
  const size_t fields = count_fields(line);
  if (fields != t->cols)
    return format_error(r, "row", "%zu field%s, header has %zu", fields, fields == 1 ? "" : "s", t->cols);
  if (t->rows == t->cap) {
    const int status = grow(r);
    if (status) return status;
  }
  char *field = line;
  for (size_t j = 0; j < t->cols; j++) {
    char *comma = strchr(field, ',');
    if (comma) *comma = '\0';
    double v = 0.0;
    const int status = parse_number(r, t->names[j], field, &v);
    if (status) return status;
    if (j == 0 && t->rows > 0 && !(v > t->data[0][t->rows - 1]))
      return format_error(r, "t", "not strictly increasing");
    t->data[j][t->rows] = v;
    field = comma ? comma + 1 : field + strlen(field);
  }
  t->rows++;
  return TB_COMPARE_OK;
}

int tb_table_load(const char *path, tb_table **table, char *err, size_t errlen)
{
  if (table) *table = NULL;
  if (!path || !table) {
    set_err(err, errlen, "tb_table_load: NULL argument");
    return TB_COMPARE_EINVAL;
  }
  FILE *f = fopen(path, "r");
  if (!f) {
    set_err(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    return TB_COMPARE_EIO;
  }
  reader r = {path, 0, err, errlen, calloc(1, sizeof(tb_table))};
  int status = r.t ? TB_COMPARE_OK : nomem(&r);
  char *buf = NULL;
  size_t bufcap = 0;
  int have_header = 0;
  size_t header_line = 0;
  while (status == TB_COMPARE_OK) {
    errno = 0;
    const ssize_t len = getline(&buf, &bufcap, f);
    if (len < 0) {
      if (ferror(f)) {
        set_err(err, errlen, "%s:%zu: read error: %s", path, r.line + 1, strerror(errno));
        status = TB_COMPARE_EIO;
      } else if (errno == ENOMEM) {
        status = nomem(&r);
      }
      break;
    }
    r.line++;
    size_t n = (size_t)len;
    if (memchr(buf, '\0', n)) {
      status = format_error(&r, "line", "contains a NUL byte");
      break;
    }
    if (n > 0 && buf[n - 1] == '\n') buf[--n] = '\0';
    if (n > 0 && buf[n - 1] == '\r') buf[--n] = '\0';

    if (r.line == 1) {
      char *key, *value;
      if (buf[0] == '#' && split_meta(buf, &key, &value) && strcmp(key, MAGIC_KEY) == 0) {
        if (strcmp(value, "1") != 0)
          status = format_error(&r, MAGIC_KEY, "unsupported version '%.*s' (this reader reads 1)",
                                QUOTE_MAX, value);
        else
          status = add_meta(&r, key, value);
      } else {
        status = format_error(&r, MAGIC_KEY, "first line must be '" MAGIC_LINE "'");
      }
      continue;
    }
    if (is_blank(buf)) continue;
    if (!have_header) {
      if (buf[0] == '#') {
        char *key, *value;
        if (split_meta(buf, &key, &value)) status = add_meta(&r, key, value);
        continue; /* else a comment */
      }
      status = parse_header(&r, buf);
      have_header = 1;
      header_line = r.line;
      continue;
    }
    if (buf[0] == '#') {
      status = format_error(&r, "row", "'#' line after the header (metadata and comments go before it)");
      break;
    }
    status = parse_row(&r, buf);
  }
  free(buf);
  fclose(f);
  if (status == TB_COMPARE_OK) {
    if (r.line == 0) {
      r.line = 1;
      status = format_error(&r, MAGIC_KEY, "empty file, first line must be '" MAGIC_LINE "'");
    } else if (!have_header) {
      status = format_error(&r, "header", "missing: end of file after the metadata");
    } else if (r.t->rows == 0) {
      r.line = header_line;
      status = format_error(&r, "header", "no data rows after the header");
    }
  }
  if (status != TB_COMPARE_OK) {
    tb_table_free(r.t);
    return status;
  }
  *table = r.t;
  return TB_COMPARE_OK;
}

tb_table *tb_table_read(const char *path, char *err, size_t errlen)
{
  tb_table *t;
  return tb_table_load(path, &t, err, errlen) == TB_COMPARE_OK ? t : NULL;
}

size_t tb_table_rows(const tb_table *table) { return table ? table->rows : 0; }

size_t tb_table_columns(const tb_table *table) { return table ? table->cols : 0; }

const char *tb_table_column_name(const tb_table *table, size_t index)
{
  return table && index < table->cols ? table->names[index] : NULL;
}

const double *tb_table_column(const tb_table *table, const char *name)
{
  if (!table || !name) return NULL;
  for (size_t j = 0; j < table->cols; j++)
    if (strcmp(table->names[j], name) == 0) return table->data[j];
  return NULL;
}

const char *tb_table_meta(const tb_table *table, const char *key)
{
  if (!table || !key) return NULL;
  for (size_t k = 0; k < table->nmeta; k++)
    if (strcmp(table->keys[k], key) == 0) return table->values[k];
  return NULL;
}
