#include "json.h"

#include <math.h>

void tb_json_begin(tb_json *j, FILE *f)
{
  j->f = f;
  j->depth = 0;
  j->need_comma[0] = false;
}

void tb_json_end(tb_json *j) { fputc('\n', j->f); }

static void put_string(FILE *f, const char *s)
{
  fputc('"', f);
  for (; *s; s++) {
    unsigned char c = (unsigned char)*s;
    if (c == '"' || c == '\\') fprintf(f, "\\%c", c);
    else if (c == '\n') fputs("\\n", f);
    else if (c < 0x20) fprintf(f, "\\u%04x", c);
    else fputc(c, f);
  }
  fputc('"', f);
}

static void prefix(tb_json *j, const char *key)
{
  if (j->need_comma[j->depth]) fputc(',', j->f);
  j->need_comma[j->depth] = true;
  if (key) {
    put_string(j->f, key);
    fputc(':', j->f);
  }
}

static void open(tb_json *j, const char *key, char c)
{
  prefix(j, key);
  fputc(c, j->f);
  if (j->depth < 31) j->depth++;
  j->need_comma[j->depth] = false;
}

void tb_json_object(tb_json *j, const char *key) { open(j, key, '{'); }
void tb_json_array(tb_json *j, const char *key) { open(j, key, '['); }

void tb_json_close_object(tb_json *j)
{
  j->depth--;
  fputc('}', j->f);
}

void tb_json_close_array(tb_json *j)
{
  j->depth--;
  fputc(']', j->f);
}

void tb_json_number(tb_json *j, const char *key, double v)
{
  prefix(j, key);
  if (isfinite(v)) fprintf(j->f, "%.17g", v);
  else fputs("null", j->f);
}

void tb_json_string(tb_json *j, const char *key, const char *s)
{
  prefix(j, key);
  put_string(j->f, s);
}

void tb_json_bool(tb_json *j, const char *key, bool v)
{
  prefix(j, key);
  fputs(v ? "true" : "false", j->f);
}
