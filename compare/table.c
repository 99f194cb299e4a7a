/*
 * table.c - the uniform CSV format (docs/output-format.md) as a table of
 * columns: the reader (tb_table_load, tb_table_parse) and tables built from a
 * program's arrays (tb_table_add_column, tb_table_set_meta), and the writer
 * (tb_table_write).
 *
 * Reading. Both entry points feed the same line assembler: tb_table_load
 * reads the FILE in fread chunks, tb_table_parse hands over its buffer as one
 * chunk, and the assembler copies each line into a buffer that never exceeds
 * the table's max_line_bytes (so a device, a pipe or a line without end
 * cannot exhaust memory). Every byte is checked as it is taken: a NUL fails
 * the line at once (/dev/zero fails on its first byte), and the first byte
 * past the limit fails it with TB_COMPARE_ELIMIT. Which check fires depends
 * only on the byte sequence, never on where a chunk ends, so a file and a
 * buffer with the same bytes give the same table or the same message.
 *
 * Storage. Columns are separate arrays (tb_table_column hands out a
 * contiguous series), grown by doubling from a small first allocation (at
 * most 16 rows, fewer for wide tables) and never past max_cells; the header
 * is checked against max_columns before anything per column is allocated.
 *
 * Messages. Every rejection names the table (file name), the 1-based line,
 * the field (a column name, or tetherbench-csv / header / row / line) and the
 * problem; tables built from arrays have no line. File contents quoted in a
 * message (names, field text, metadata) are shortened to QUOTE_MAX bytes and
 * every byte that is not printable ASCII is written as \xHH, so a file cannot
 * put terminal escape sequences into a message.
 */
#include "tb_compare.h"
#include "tb_stream.h"

#include <errno.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#if defined(__GNUC__)
#define PRINTF_LIKE(f, a) __attribute__((format(printf, f, a)))
#else
#define PRINTF_LIKE(f, a)
#endif

#define MAGIC_KEY "tetherbench-csv"
#define MAGIC_LINE "# tetherbench-csv: 1"
/* Offending text longer than this (in bytes of the file) is shortened in
 * messages, with "..." appended. */
#define QUOTE_MAX 60
/* A quoted text: QUOTE_MAX bytes, each at most 4 characters (\xHH), "...". */
#define QUOTE_BUF (4 * QUOTE_MAX + 4)
/* Name of a table built from arrays until it has another. */
#define ARRAYS_NAME "(arrays)"

#define DEFAULT_MAX_LINE ((size_t)16 << 20)
#define DEFAULT_MAX_COLUMNS ((size_t)100000)
#define DEFAULT_MAX_CELLS ((size_t)150000000)
/* Smallest accepted max_line_bytes: the first line must fit. */
#define MIN_MAX_LINE (sizeof MAGIC_LINE - 1)
/* fread chunk of tb_table_load. */
#define CHUNK ((size_t)1 << 16)
/* First allocation of the column arrays: at most 16 rows, and at most
 * FIRST_CELLS cells in all, so a wide table does not reserve rows it may
 * never have. */
#define FIRST_ROWS ((size_t)16)
#define FIRST_CELLS ((size_t)1 << 16)

/* A column name and its index, for the sorted index of the columns. */
typedef struct {
  const char *name;
  size_t column;
} named;

struct tb_table {
  /* contents */
  size_t rows, cols, cap;
  char **names;      /* cols names */
  named *index;      /* cols entries sorted by name (tb_table_column, duplicates) */
  double **data;     /* cols arrays of cap values */
  size_t *row_line;  /* cap file lines of the rows; NULL when built from arrays */
  size_t nmeta;
  char **keys;       /* nmeta keys */
  char **values;     /* nmeta values */
  size_t *meta_line; /* nmeta lines (0: set with tb_table_set_meta) */
  size_t header_line; /* file line of the header; 0 when built from arrays */
  /* the handle */
  char *name;        /* NULL: ARRAYS_NAME */
  char *msg;         /* last failure's message; NULL or "" after success */
  size_t msgcap;
  const char *msg_static; /* used instead of msg when formatting it ran out of memory */
  tb_table_limits limits; /* effective (no zero fields) */
  bool accept_plain; /* tb_table_set_accept_plain */
  bool plain;        /* the last read file had no magic line */
};

/* ---- messages ---- */

PRINTF_LIKE(2, 0)
static void vset_msg(tb_table *t, const char *fmt, va_list ap)
{
  va_list aq;
  va_copy(aq, ap);
  const int n = vsnprintf(NULL, 0, fmt, aq);
  va_end(aq);
  t->msg_static = NULL;
  if (n < 0) {
    t->msg_static = "(message could not be formatted)";
    return;
  }
  if ((size_t)n + 1 > t->msgcap) {
    char *m = realloc(t->msg, (size_t)n + 1);
    if (!m) {
      t->msg_static = "out of memory";
      return;
    }
    t->msg = m;
    t->msgcap = (size_t)n + 1;
  }
  vsnprintf(t->msg, (size_t)n + 1, fmt, ap);
}

PRINTF_LIKE(2, 3)
static void set_msg(tb_table *t, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vset_msg(t, fmt, ap);
  va_end(ap);
}

static void clear_msg(tb_table *t)
{
  t->msg_static = NULL;
  if (t->msg) t->msg[0] = '\0';
}

/* strerror, thread-safe. */
static const char *errno_text(int e, char *buf, size_t len)
{
#if defined(__GLIBC__) && defined(_GNU_SOURCE)
  return strerror_r(e, buf, len);
#else
  if (strerror_r(e, buf, len) != 0) snprintf(buf, len, "error %d", e);
  return buf;
#endif
}

/* Writes at most QUOTE_MAX bytes of s[0..len) into out (QUOTE_BUF long),
 * bytes outside printable ASCII as \xHH, and "..." when shortened. */
static const char *quote_n(char *out, const char *s, size_t len)
{
  static const char hex[] = "0123456789abcdef";
  const size_t n = len > QUOTE_MAX ? QUOTE_MAX : len;
  char *o = out;
  for (size_t i = 0; i < n; i++) {
    const unsigned char c = (unsigned char)s[i];
    if (c < 0x20 || c >= 0x7f) {
      *o++ = '\\';
      *o++ = 'x';
      *o++ = hex[c >> 4];
      *o++ = hex[c & 15];
    } else {
      *o++ = (char)c;
    }
  }
  if (len > QUOTE_MAX) {
    memcpy(o, "...", 3);
    o += 3;
  }
  *o = '\0';
  return out;
}

static const char *quote(char *out, const char *s) { return quote_n(out, s, strlen(s)); }

static const char *table_name(const tb_table *t) { return t->name ? t->name : ARRAYS_NAME; }

/* "name:line: field: problem" (line 0: "name: field: problem"); the field is
 * text of the file and is quoted. Returns status. */
PRINTF_LIKE(5, 0)
static int vfail(tb_table *t, size_t line, int status, const char *field, const char *fmt, va_list ap)
{
  char problem[1024], q[QUOTE_BUF];
  vsnprintf(problem, sizeof problem, fmt, ap);
  if (line > 0)
    set_msg(t, "%s:%zu: %s: %s", table_name(t), line, quote(q, field), problem);
  else
    set_msg(t, "%s: %s: %s", table_name(t), quote(q, field), problem);
  return status;
}

PRINTF_LIKE(5, 6)
static int fail_at(tb_table *t, size_t line, int status, const char *field, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vfail(t, line, status, field, fmt, ap);
  va_end(ap);
  return status;
}

static int nomem_at(tb_table *t, size_t line)
{
  if (line > 0)
    set_msg(t, "%s:%zu: out of memory", table_name(t), line);
  else
    set_msg(t, "%s: out of memory", table_name(t));
  return TB_COMPARE_ENOMEM;
}

static const char *plural(size_t n) { return n == 1 ? "" : "s"; }

/* ---- the handle ---- */

static char *dup_string(const char *s, size_t len)
{
  char *d = malloc(len + 1);
  if (d) {
    memcpy(d, s, len);
    d[len] = '\0';
  }
  return d;
}

static void clear_contents(tb_table *t)
{
  for (size_t j = 0; j < t->cols; j++) {
    free(t->names[j]);
    free(t->data[j]);
  }
  free(t->names);
  free(t->index);
  free(t->data);
  free(t->row_line);
  for (size_t k = 0; k < t->nmeta; k++) {
    free(t->keys[k]);
    free(t->values[k]);
  }
  free(t->keys);
  free(t->values);
  free(t->meta_line);
  t->rows = t->cols = t->cap = t->nmeta = t->header_line = 0;
  t->names = NULL;
  t->index = NULL;
  t->data = NULL;
  t->row_line = NULL;
  t->keys = t->values = NULL;
  t->meta_line = NULL;
}

static const tb_table_limits default_limits = {DEFAULT_MAX_LINE, DEFAULT_MAX_COLUMNS, DEFAULT_MAX_CELLS};

tb_table *tb_table_create(void)
{
  tb_table *t = calloc(1, sizeof *t);
  if (t) t->limits = default_limits;
  return t;
}

void tb_table_free(tb_table *t)
{
  if (!t) return;
  clear_contents(t);
  free(t->name);
  free(t->msg);
  free(t);
}

const char *tb_table_error(const tb_table *t)
{
  if (!t) return "tb_table_error: NULL table";
  if (t->msg_static) return t->msg_static;
  return t->msg ? t->msg : "";
}

int tb_table_set_accept_plain(tb_table *t, int on)
{
  if (!t) return TB_COMPARE_EINVAL;
  t->accept_plain = on != 0;
  return TB_COMPARE_OK;
}

int tb_table_is_plain(const tb_table *t) { return t && t->plain; }

int tb_table_set_limits(tb_table *t, const tb_table_limits *limits)
{
  if (!t) return TB_COMPARE_EINVAL;
  if (!limits) {
    set_msg(t, "tb_table_set_limits: NULL argument");
    return TB_COMPARE_EINVAL;
  }
  tb_table_limits l = *limits;
  if (l.max_line_bytes == 0) l.max_line_bytes = DEFAULT_MAX_LINE;
  if (l.max_columns == 0) l.max_columns = DEFAULT_MAX_COLUMNS;
  if (l.max_cells == 0) l.max_cells = DEFAULT_MAX_CELLS;
  /* the upper bounds keep every size computed from them (line buffer,
   * column arrays) free of overflow */
  if (l.max_line_bytes < MIN_MAX_LINE || l.max_line_bytes > SIZE_MAX / 4) {
    set_msg(t, "tb_table_set_limits: max_line_bytes = %zu, must be 0 (default) or %zu to %zu", l.max_line_bytes,
            (size_t)MIN_MAX_LINE, SIZE_MAX / 4);
    return TB_COMPARE_EINVAL;
  }
  if (l.max_columns > SIZE_MAX / (4 * sizeof(char *))) {
    set_msg(t, "tb_table_set_limits: max_columns = %zu, must be at most %zu", l.max_columns,
            SIZE_MAX / (4 * sizeof(char *)));
    return TB_COMPARE_EINVAL;
  }
  if (l.max_cells > SIZE_MAX / (4 * sizeof(double))) {
    set_msg(t, "tb_table_set_limits: max_cells = %zu, must be at most %zu", l.max_cells,
            SIZE_MAX / (4 * sizeof(double)));
    return TB_COMPARE_EINVAL;
  }
  t->limits = l;
  clear_msg(t);
  return TB_COMPARE_OK;
}

int tb_table_set_name(tb_table *t, const char *name)
{
  if (!t) return TB_COMPARE_EINVAL;
  if (!name) {
    set_msg(t, "tb_table_set_name: NULL argument");
    return TB_COMPARE_EINVAL;
  }
  char *d = dup_string(name, strlen(name));
  if (!d) return nomem_at(t, 0);
  free(t->name);
  t->name = d;
  clear_msg(t);
  return TB_COMPARE_OK;
}

/* ---- storage shared by the reader and the array builder ---- */

static int by_name(const void *a, const void *b)
{
  const named *x = a, *y = b;
  const int c = strcmp(x->name, y->name);
  return c ? c : (x->column > y->column) - (x->column < y->column);
}

/* The position of name in the sorted index: where it is (*found = 1) or
 * where it would go. */
static size_t index_find(const tb_table *t, const char *name, int *found)
{
  size_t lo = 0, hi = t->cols;
  *found = 0;
  while (lo < hi) {
    const size_t mid = lo + (hi - lo) / 2;
    const int c = strcmp(t->index[mid].name, name);
    if (c == 0) {
      *found = 1;
      return mid;
    }
    if (c < 0)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo;
}

static int find_meta(const tb_table *t, const char *key, size_t *index)
{
  for (size_t k = 0; k < t->nmeta; k++)
    if (strcmp(t->keys[k], key) == 0) {
      *index = k;
      return 1;
    }
  return 0;
}

/* Appends metadata (no duplicate check); line 0 for tb_table_set_meta. */
static int push_meta(tb_table *t, const char *key, const char *value, size_t line)
{
  char **keys = realloc(t->keys, (t->nmeta + 1) * sizeof *keys);
  if (!keys) return nomem_at(t, line);
  t->keys = keys;
  char **values = realloc(t->values, (t->nmeta + 1) * sizeof *values);
  if (!values) return nomem_at(t, line);
  t->values = values;
  size_t *lines = realloc(t->meta_line, (t->nmeta + 1) * sizeof *lines);
  if (!lines) return nomem_at(t, line);
  t->meta_line = lines;
  char *kd = dup_string(key, strlen(key)), *vd = dup_string(value, strlen(value));
  if (!kd || !vd) {
    free(kd);
    free(vd);
    return nomem_at(t, line);
  }
  t->keys[t->nmeta] = kd;
  t->values[t->nmeta] = vd;
  t->meta_line[t->nmeta] = line;
  t->nmeta++;
  return TB_COMPARE_OK;
}

/* Makes room for row number t->rows (0-based) within max_cells. */
static int reserve_row(tb_table *t, size_t line)
{
  const size_t cols = t->cols, max_cells = t->limits.max_cells;
  if (t->rows + 1 > max_cells / cols) {
    const size_t r = t->rows + 1;
    return fail_at(t, line, TB_COMPARE_ELIMIT, "row", "%zu row%s of %zu column%s, more than the limit of %zu cells", r,
                   plural(r), cols, plural(cols), max_cells);
  }
  if (t->rows < t->cap) return TB_COMPARE_OK;
  size_t cap;
  if (t->cap == 0) {
    cap = FIRST_CELLS / cols;
    if (cap > FIRST_ROWS) cap = FIRST_ROWS;
    if (cap < 1) cap = 1;
  } else {
    cap = 2 * t->cap;
  }
  if (cap > max_cells / cols) cap = max_cells / cols; /* >= rows + 1, checked above */
  for (size_t j = 0; j < cols; j++) {
    double *d = realloc(t->data[j], cap * sizeof *d);
    if (!d) return nomem_at(t, line);
    t->data[j] = d;
  }
  if (line > 0) {
    size_t *l = realloc(t->row_line, cap * sizeof *l);
    if (!l) return nomem_at(t, line);
    t->row_line = l;
  }
  t->cap = cap;
  return TB_COMPARE_OK;
}

/* ---- reading: the line assembler ---- */

typedef struct {
  tb_table *t;
  size_t line;                /* the line being read or just read (1-based) */
  FILE *f;                    /* tb_table_load; NULL for tb_table_parse */
  const unsigned char *src;   /* the current chunk */
  size_t srclen, srcpos;
  unsigned char *chunk;       /* fread buffer (CHUNK bytes) */
  int eof;
  char *buf;                  /* the current line, without its '\n', NUL-terminated */
  size_t len, cap;
} reader;

PRINTF_LIKE(4, 5)
static int read_fail(reader *r, int status, const char *field, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vfail(r->t, r->line, status, field, fmt, ap);
  va_end(ap);
  return status;
}

static int reserve_line(reader *r, size_t need)
{
  if (need <= r->cap) return TB_COMPARE_OK;
  const size_t limit = r->t->limits.max_line_bytes + 2; /* '\r' past the limit, NUL */
  size_t cap = r->cap ? r->cap : 4096;
  while (cap < need) cap *= 2;
  if (cap > limit) cap = limit;
  char *b = realloc(r->buf, cap);
  if (!b) return nomem_at(r->t, r->line);
  r->buf = b;
  r->cap = cap;
  return TB_COMPARE_OK;
}

/* Appends p[0..n) (no '\n' among them) to the line, byte by byte in effect:
 * the first NUL, or the first byte past max_line_bytes (a '\r' right at the
 * limit is let through: it may be the '\r' of a "\r\n"), fails the line. */
static int append(reader *r, const unsigned char *p, size_t n)
{
  const size_t max = r->t->limits.max_line_bytes;
  size_t ok = r->len < max ? max - r->len : 0;
  if (ok > n) ok = n;
  if (memchr(p, '\0', ok)) return read_fail(r, TB_COMPARE_EFORMAT, "line", "contains a NUL byte");
  if (ok > 0) {
    const int status = reserve_line(r, r->len + ok + 1);
    if (status) return status;
    memcpy(r->buf + r->len, p, ok);
    r->len += ok;
  }
  for (size_t i = ok; i < n; i++) { /* past the limit: at most two bytes */
    if (p[i] == '\0') return read_fail(r, TB_COMPARE_EFORMAT, "line", "contains a NUL byte");
    if (r->len == max && p[i] == '\r') {
      const int status = reserve_line(r, r->len + 2);
      if (status) return status;
      r->buf[r->len++] = '\r';
      continue;
    }
    return read_fail(r, TB_COMPARE_ELIMIT, "line", "longer than %zu bytes", max);
  }
  return TB_COMPARE_OK;
}

/* Reads the next line into r->buf: 1 (a line), 0 (end of input) or a
 * negative status. A last line without '\n' is a line; nothing after the
 * last '\n' is not. */
static int next_line(reader *r)
{
  r->len = 0;
  r->line++;
  int any = 0;
  for (;;) {
    if (r->srcpos == r->srclen) {
      if (r->eof || !r->f) {
        r->eof = 1;
        break;
      }
      errno = 0;
      const size_t n = fread(r->chunk, 1, CHUNK, r->f);
      if (n == 0) {
        if (ferror(r->f)) {
          const int e = errno;
          char reason[256];
          set_msg(r->t, "%s:%zu: read error: %s", table_name(r->t), r->line,
                  errno_text(e ? e : EIO, reason, sizeof reason));
          return TB_COMPARE_EIO;
        }
        r->eof = 1;
        break;
      }
      r->src = r->chunk;
      r->srclen = n;
      r->srcpos = 0;
    }
    const unsigned char *p = r->src + r->srcpos;
    const size_t avail = r->srclen - r->srcpos;
    const unsigned char *nl = memchr(p, '\n', avail);
    const size_t seg = nl ? (size_t)(nl - p) : avail;
    any = 1;
    const int status = append(r, p, seg);
    if (status) return status;
    r->srcpos += seg;
    if (nl) {
      r->srcpos++;
      break;
    }
  }
  if (!any) {
    r->line--;
    return 0;
  }
  if (r->len == 0 && reserve_line(r, 1) != TB_COMPARE_OK) return TB_COMPARE_ENOMEM;
  r->buf[r->len] = '\0';
  return 1;
}

/* ---- reading: the format ---- */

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

static int add_meta(reader *r, const char *key, const char *value)
{
  size_t k;
  if (find_meta(r->t, key, &k))
    return read_fail(r, TB_COMPARE_EFORMAT, key, "duplicate metadata key (first on line %zu)", r->t->meta_line[k]);
  return push_meta(r->t, key, value, r->line);
}

/* Number of comma-separated fields of line. */
static size_t count_fields(const char *line)
{
  size_t n = 1;
  for (; *line; line++)
    if (*line == ',') n++;
  return n;
}


/* The header rules for one name: 0 or a status. line 0: a name from
 * tb_table_add_column, which must also be writable as a header (no comma, no
 * line break; a file's header cannot contain either). */
static int check_name(tb_table *t, size_t line, const char *name, size_t column)
{
  char q[QUOTE_BUF];
  if (column == 1 && strcmp(name, "t") != 0)
    return fail_at(t, line, TB_COMPARE_EFORMAT, "header", "first column must be 't', found '%s'", quote(q, name));
  if (*name == '\0')
    return fail_at(t, line, TB_COMPARE_EFORMAT, "header", "empty column name (column %zu)", column);
  if (strpbrk(name, " \t\"'"))
    return fail_at(t, line, TB_COMPARE_EFORMAT, "header", "column name '%s' contains a space or a quote",
                   quote(q, name));
  if (line > 0) return TB_COMPARE_OK;
  if (strchr(name, ','))
    return fail_at(t, line, TB_COMPARE_EFORMAT, "header", "column name '%s' contains a comma", quote(q, name));
  if (strpbrk(name, "\r\n"))
    return fail_at(t, line, TB_COMPARE_EFORMAT, "header", "column name '%s' contains a line break",
                   quote(q, name));
  return TB_COMPARE_OK;
}

static int columns_limit(tb_table *t, size_t line, size_t cols)
{
  if (cols <= t->limits.max_columns) return TB_COMPARE_OK;
  return fail_at(t, line, TB_COMPARE_ELIMIT, "header", "%zu columns, more than the limit of %zu", cols,
                 t->limits.max_columns);
}

static int parse_header(reader *r, char *line)
{
  tb_table *t = r->t;
  const size_t cols = count_fields(line);
  int status = columns_limit(t, r->line, cols);
  if (status) return status;
  t->names = calloc(cols, sizeof *t->names);
  t->data = calloc(cols, sizeof *t->data);
  if (!t->names || !t->data) return nomem_at(t, r->line);
  char *field = line;
  for (size_t j = 0; j < cols; j++) {
    char *comma = strchr(field, ',');
    if (comma) *comma = '\0';
    status = check_name(t, r->line, field, j + 1);
    if (status) return status;
    t->names[j] = dup_string(field, strlen(field));
    if (!t->names[j]) return nomem_at(t, r->line);
    t->cols = j + 1;
    field = comma ? comma + 1 : field + strlen(field);
  }
  /* the sorted index, which also shows duplicates (O(c log c) for wide bead
   * models); the first duplicate in sorted order is reported */
  t->index = malloc(cols * sizeof *t->index);
  if (!t->index) return nomem_at(t, r->line);
  for (size_t j = 0; j < cols; j++) t->index[j] = (named){t->names[j], j};
  qsort(t->index, cols, sizeof *t->index, by_name);
  char q[QUOTE_BUF];
  for (size_t j = 1; j < cols && status == TB_COMPARE_OK; j++)
    if (strcmp(t->index[j - 1].name, t->index[j].name) == 0)
      status = read_fail(r, TB_COMPARE_EFORMAT, "header", "duplicate column '%s'", quote(q, t->index[j].name));
  return status;
}

/* Parses one field as a finite decimal number (strtod syntax, the whole
 * field, no surrounding spaces). */
static int parse_number(reader *r, const char *name, const char *field, double *out)
{
  char q[QUOTE_BUF];
  if (*field == '\0' || *field == ' ' || *field == '\t')
    return read_fail(r, TB_COMPARE_EFORMAT, name, "not a number: '%s'", quote(q, field));
  const char *p = field;
  if (*p == '+' || *p == '-') p++;
  if (p[0] == '0' && (p[1] == 'x' || p[1] == 'X'))
    return read_fail(r, TB_COMPARE_EFORMAT, name, "not a decimal number: '%s'", quote(q, field));
  char *end;
  errno = 0;
  const double v = strtod(field, &end);
  if (end == field || *end != '\0')
    return read_fail(r, TB_COMPARE_EFORMAT, name, "not a number: '%s'", quote(q, field));
  if (errno == ERANGE && isinf(v))
    return read_fail(r, TB_COMPARE_EFORMAT, name, "out of range: '%s'", quote(q, field));
  if (!isfinite(v)) return read_fail(r, TB_COMPARE_EFORMAT, name, "not finite: '%s'", quote(q, field));
  /* ERANGE on underflow leaves a tiny or zero value: accepted */
  *out = v;
  return TB_COMPARE_OK;
}

static int parse_row(reader *r, char *line)
{
  tb_table *t = r->t;
  const size_t fields = count_fields(line);
  if (fields != t->cols)
    return read_fail(r, TB_COMPARE_EFORMAT, "row", "%zu field%s, header has %zu", fields, plural(fields), t->cols);
  int status = reserve_row(t, r->line);
  if (status) return status;
  char *field = line;
  for (size_t j = 0; j < t->cols; j++) {
    char *comma = strchr(field, ',');
    if (comma) *comma = '\0';
    double v = 0.0;
    status = parse_number(r, t->names[j], field, &v);
    if (status) return status;
    if (j == 0 && t->rows > 0 && !(v > t->data[0][t->rows - 1]))
      return read_fail(r, TB_COMPARE_EFORMAT, "t", "not strictly increasing");
    t->data[j][t->rows] = v;
    field = comma ? comma + 1 : field + strlen(field);
  }
  t->row_line[t->rows] = r->line;
  t->rows++;
  return TB_COMPARE_OK;
}

/* Reads the whole input of r into r->t (already emptied, named). */
static int read_table(reader *r)
{
  int status = TB_COMPARE_OK;
  r->t->plain = false;
  int have_header = 0;
  size_t header_line = 0;
  while (status == TB_COMPARE_OK) {
    const int got = next_line(r);
    if (got < 0) {
      status = got;
      break;
    }
    if (got == 0) break;
    char *buf = r->buf;
    size_t n = r->len;
    if (n > 0 && buf[n - 1] == '\r') buf[--n] = '\0';

    if (r->line == 1) {
      char *key, *value;
      if (buf[0] == '#' && split_meta(buf, &key, &value) && strcmp(key, MAGIC_KEY) == 0) {
        char q[QUOTE_BUF];
        if (strcmp(value, "1") != 0)
          status = read_fail(r, TB_COMPARE_EFORMAT, MAGIC_KEY, "unsupported version '%s' (this reader reads 1)",
                             quote(q, value));
        else
          status = add_meta(r, key, value);
        continue;
      }
      if (!r->t->accept_plain) {
        status = read_fail(r, TB_COMPARE_EFORMAT, MAGIC_KEY, "first line must be '" MAGIC_LINE "'");
        continue;
      }
      r->t->plain = true; /* a plain CSV: this line is its header (or a comment before it) */
    }
    if (is_blank(buf)) continue;
    if (!have_header) {
      if (buf[0] == '#') {
        char *key, *value;
        if (split_meta(buf, &key, &value)) status = add_meta(r, key, value);
        continue; /* else a comment */
      }
      status = parse_header(r, buf);
      have_header = 1;
      header_line = r->line;
      r->t->header_line = header_line;
      continue;
    }
    if (buf[0] == '#') {
      status = read_fail(r, TB_COMPARE_EFORMAT, "row", "'#' line after the header (metadata and comments go before it)");
      break;
    }
    status = parse_row(r, buf);
  }
  if (status == TB_COMPARE_OK) {
    if (r->line == 0) {
      status = fail_at(r->t, 1, TB_COMPARE_EFORMAT, MAGIC_KEY,
                       "empty file, first line must be '" MAGIC_LINE "'");
    } else if (!have_header) {
      status = read_fail(r, TB_COMPARE_EFORMAT, "header", "missing: end of file after the metadata");
    } else if (r->t->rows == 0) {
      status = fail_at(r->t, header_line, TB_COMPARE_EFORMAT, "header", "no data rows after the header");
    }
  }
  free(r->buf);
  r->buf = NULL;
  if (status != TB_COMPARE_OK) {
    clear_contents(r->t);
    return status;
  }
  clear_msg(r->t);
  return TB_COMPARE_OK;
}

/* Empties t and names it (for a load or parse); name may be t's own name or
 * other text of t (it is copied before anything is freed). */
static int start_read(tb_table *t, const char *name)
{
  char *d = dup_string(name, strlen(name));
  clear_contents(t);
  if (!d) return nomem_at(t, 0);
  free(t->name);
  t->name = d;
  return TB_COMPARE_OK;
}


int tb_table_load(tb_table *t, const char *path)
{
  if (!t) return TB_COMPARE_EINVAL;
  if (!path) {
    clear_contents(t);
    set_msg(t, "tb_table_load: NULL argument");
    return TB_COMPARE_EINVAL;
  }
  int status = start_read(t, path);
  if (status) return status;
  path = t->name; /* the copy: path may have been t's own text */
  FILE *f = tb_stream_open(path);
  if (!f) {
    char reason[256];
    const int e = errno;
    set_msg(t, "%s: cannot open: %s", path, errno_text(e, reason, sizeof reason));
    return TB_COMPARE_EIO;
  }
  reader r = {.t = t, .f = f, .chunk = malloc(CHUNK)};
  if (!r.chunk) {
    fclose(f);
    return nomem_at(t, 0);
  }
  status = read_table(&r);
  free(r.chunk);
  fclose(f);
  return status;
}

int tb_table_parse(tb_table *t, const char *name, const char *text, size_t length)
{
  if (!t) return TB_COMPARE_EINVAL;
  if (!name || !text) {
    clear_contents(t);
    set_msg(t, "tb_table_parse: NULL argument");
    return TB_COMPARE_EINVAL;
  }
  const int status = start_read(t, name);
  if (status) return status;
  reader r = {.t = t, .src = (const unsigned char *)text, .srclen = length};
  return read_table(&r);
}

/* ---- tables from arrays ---- */

int tb_table_add_column(tb_table *t, const char *name, const double *values, size_t rows)
{
  if (!t) return TB_COMPARE_EINVAL;
  if (!name || !values) {
    set_msg(t, "tb_table_add_column: NULL argument");
    return TB_COMPARE_EINVAL;
  }
  const size_t column = t->cols + 1;
  char q[QUOTE_BUF];
  int status = check_name(t, 0, name, column);
  if (status) return status;
  int found;
  const size_t at = index_find(t, name, &found);
  if (found) return fail_at(t, 0, TB_COMPARE_EFORMAT, "header", "duplicate column '%s'", quote(q, name));
  if (column == 1 && rows == 0) return fail_at(t, 0, TB_COMPARE_EFORMAT, name, "no rows");
  if (column > 1 && rows != t->rows)
    return fail_at(t, 0, TB_COMPARE_EFORMAT, name, "%zu row%s, the table has %zu", rows, plural(rows), t->rows);
  status = columns_limit(t, 0, column);
  if (status) return status;
  if (rows > t->limits.max_cells / column)
    return fail_at(t, 0, TB_COMPARE_ELIMIT, "row", "%zu row%s of %zu column%s, more than the limit of %zu cells", rows,
                   plural(rows), column, plural(column), t->limits.max_cells);
  for (size_t i = 0; i < rows; i++) {
    if (!isfinite(values[i])) return fail_at(t, 0, TB_COMPARE_EFORMAT, name, "not finite at row %zu", i);
    if (column == 1 && i > 0 && !(values[i] > values[i - 1]))
      return fail_at(t, 0, TB_COMPARE_EFORMAT, name, "not strictly increasing at row %zu", i);
  }
  /* the new column gets the table's capacity, so later rows (none for now)
   * and every column stay alike */
  const size_t cap = column == 1 ? rows : t->cap;
  char **names = realloc(t->names, column * sizeof *names);
  if (!names) return nomem_at(t, 0);
  t->names = names;
  double **data = realloc(t->data, column * sizeof *data);
  if (!data) return nomem_at(t, 0);
  t->data = data;
  named *index = realloc(t->index, column * sizeof *index);
  if (!index) return nomem_at(t, 0);
  t->index = index;
  char *nd = dup_string(name, strlen(name));
  double *d = malloc(cap * sizeof *d);
  if (!nd || !d) {
    free(nd);
    free(d);
    return nomem_at(t, 0);
  }
  memcpy(d, values, rows * sizeof *d);
  t->names[t->cols] = nd;
  t->data[t->cols] = d;
  memmove(t->index + at + 1, t->index + at, (t->cols - at) * sizeof *t->index);
  t->index[at] = (named){nd, t->cols};
  t->cols = column;
  if (column == 1) {
    t->rows = rows;
    t->cap = cap;
  }
  clear_msg(t);
  return TB_COMPARE_OK;
}

int tb_table_set_meta(tb_table *t, const char *key, const char *value)
{
  if (!t) return TB_COMPARE_EINVAL;
  if (!key || !value) {
    set_msg(t, "tb_table_set_meta: NULL argument");
    return TB_COMPARE_EINVAL;
  }
  char q[QUOTE_BUF];
  if (*key == '\0') return fail_at(t, 0, TB_COMPARE_EFORMAT, "metadata", "empty key");
  if (*key == ' ' || *key == '\t')
    return fail_at(t, 0, TB_COMPARE_EFORMAT, "metadata", "key '%s' starts with a space", quote(q, key));
  if (strstr(key, ": "))
    return fail_at(t, 0, TB_COMPARE_EFORMAT, "metadata", "key '%s' contains ': '", quote(q, key));
  if (strpbrk(key, "\r\n"))
    return fail_at(t, 0, TB_COMPARE_EFORMAT, "metadata", "key '%s' contains a line break", quote(q, key));
  if (strpbrk(value, "\r\n"))
    return fail_at(t, 0, TB_COMPARE_EFORMAT, key, "value '%s' contains a line break", quote(q, value));
  size_t k;
  if (find_meta(t, key, &k)) {
    if (t->meta_line[k] > 0)
      return fail_at(t, 0, TB_COMPARE_EFORMAT, key, "duplicate metadata key (first on line %zu)", t->meta_line[k]);
    return fail_at(t, 0, TB_COMPARE_EFORMAT, key, "duplicate metadata key");
  }
  const int status = push_meta(t, key, value, 0);
  if (status) return status;
  clear_msg(t);
  return TB_COMPARE_OK;
}

/* ---- accessors ---- */

const char *tb_table_name(const tb_table *t) { return t ? table_name(t) : NULL; }

size_t tb_table_rows(const tb_table *t) { return t ? t->rows : 0; }

size_t tb_table_columns(const tb_table *t) { return t ? t->cols : 0; }

const char *tb_table_column_name(const tb_table *t, size_t index)
{
  return t && index < t->cols ? t->names[index] : NULL;
}

const double *tb_table_column(const tb_table *t, const char *name)
{
  if (!t || !name) return NULL;
  int found;
  const size_t at = index_find(t, name, &found);
  return found ? t->data[t->index[at].column] : NULL;
}

size_t tb_table_row_line(const tb_table *t, size_t row)
{
  return t && t->row_line && row < t->rows ? t->row_line[row] : 0;
}

const char *tb_table_meta(const tb_table *t, const char *key)
{
  size_t k;
  return t && key && find_meta(t, key, &k) ? t->values[k] : NULL;
}

size_t tb_table_meta_line(const tb_table *t, const char *key)
{
  size_t k;
  return t && key && find_meta(t, key, &k) ? t->meta_line[k] : 0;
}

size_t tb_table_meta_count(const tb_table *t) { return t ? t->nmeta : 0; }

const char *tb_table_meta_key(const tb_table *t, size_t index)
{
  return t && index < t->nmeta ? t->keys[index] : NULL;
}

size_t tb_table_header_line(const tb_table *t) { return t ? t->header_line : 0; }

/* ---- writing ---- */

/* The file's bytes: the format's first line, the metadata in the order it
 * was set, the header and the rows at %.17g (round-trips every double). */
static void write_rows(const tb_table *t, FILE *f)
{
  fputs(MAGIC_LINE "\n", f);
  for (size_t k = 0; k < t->nmeta; k++)
    if (strcmp(t->keys[k], MAGIC_KEY) != 0) fprintf(f, "# %s: %s\n", t->keys[k], t->values[k]);
  for (size_t j = 0; j < t->cols; j++) fprintf(f, "%s%s", j ? "," : "", t->names[j]);
  fputc('\n', f);
  for (size_t i = 0; i < t->rows; i++) {
    for (size_t j = 0; j < t->cols; j++) fprintf(f, "%s%.17g", j ? "," : "", t->data[j][i]);
    fputc('\n', f);
  }
}

int tb_table_write(tb_table *t, const char *path)
{
  if (!t) return TB_COMPARE_EINVAL;
  if (!path || !*path || t->cols == 0) {
    set_msg(t, "tb_table_write: no path, or a table without columns");
    return TB_COMPARE_EINVAL;
  }
  if (!strcmp(path, "-")) {
    errno = 0;
    write_rows(t, stdout);
    if (fflush(stdout) != 0 || ferror(stdout)) {
      set_msg(t, "-: cannot write to standard output: %s", strerror(errno ? errno : EIO));
      return TB_COMPARE_EIO;
    }
    clear_msg(t);
    return TB_COMPARE_OK;
  }
  /* Only a regular file is ever replaced: as root, rename() would put the
   * table in place of /dev/null or a FIFO. */
  struct stat st;
  if (lstat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
    set_msg(t, "%s: exists and is not a regular file: refusing to replace it", path);
    return TB_COMPARE_EIO;
  }
  /* Atomic: a complete temporary file beside the target, renamed into place. */
  const size_t n = strlen(path) + sizeof ".tmpXXXXXX";
  char *tmp = malloc(n);
  if (!tmp) return nomem_at(t, 0);
  snprintf(tmp, n, "%s.tmpXXXXXX", path);
  const int fd = mkstemp(tmp);
  if (fd < 0) {
    set_msg(t, "%s: cannot create a temporary file %s: %s", path, tmp, strerror(errno));
    free(tmp);
    return TB_COMPARE_EIO;
  }
  fchmod(fd, 0644); /* mkstemp's 0600 is for temporaries; this is a data file to share */
  FILE *f = fdopen(fd, "w");
  if (!f) {
    set_msg(t, "%s: cannot open the output stream: %s", path, strerror(errno));
    close(fd);
    unlink(tmp);
    free(tmp);
    return TB_COMPARE_EIO;
  }
  errno = 0;
  write_rows(t, f);
  const bool ok = !ferror(f) && fflush(f) == 0 && fsync(fd) == 0;
  const int err = errno ? errno : EIO;
  if (fclose(f) != 0 || !ok || rename(tmp, path) != 0) {
    set_msg(t, "%s: cannot write: %s", path, strerror(ok ? errno : err));
    unlink(tmp);
    free(tmp);
    return TB_COMPARE_EIO;
  }
  free(tmp);
  clear_msg(t);
  return TB_COMPARE_OK;
}
