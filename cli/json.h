/* Internal to the CLI: a minimal streaming JSON writer (numbers at 17
 * significant digits; non-finite numbers become null, as JSON has none). */
#ifndef TB_JSON_H
#define TB_JSON_H

#include <stdbool.h>
#include <stdio.h>

typedef struct {
  FILE *f;
  int depth;
  bool need_comma[32];
} tb_json;

void tb_json_begin(tb_json *j, FILE *f);
void tb_json_end(tb_json *j); /* final newline */
void tb_json_object(tb_json *j, const char *key);  /* key NULL inside arrays / at top */
void tb_json_array(tb_json *j, const char *key);
void tb_json_close_object(tb_json *j);
void tb_json_close_array(tb_json *j);
void tb_json_number(tb_json *j, const char *key, double v);
void tb_json_string(tb_json *j, const char *key, const char *s);
void tb_json_bool(tb_json *j, const char *key, bool v);

#endif
