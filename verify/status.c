/* status.c - printable messages for the engine's status codes, and the
 * message sanitiser. */
#include "verify_impl.h"

#include <stdio.h>

const char *tb_verify_strerror(int status)
{
  switch (status) {
  case TB_VERIFY_OK: return "success";
  case TB_VERIFY_EINVAL: return "invalid argument";
  case TB_VERIFY_ECASE: return "the case is malformed or inconsistent";
  case TB_VERIFY_ERECORD: return "the record cannot be checked against the case";
  case TB_VERIFY_ENOMEM: return "out of memory";
  case TB_VERIFY_EPROVIDER: return "a simulator callback is missing or failed";
  case TB_VERIFY_EIO: return "a case file cannot be read";
  default: return "not a status of the tetherbench verification engine";
  }
}

void tb_sanitize(char *out, size_t n, const char *text)
{
  if (!n) return;
  size_t o = 0;
  for (const unsigned char *s = (const unsigned char *)text; *s && o + 1 < n; s++) {
    if (*s >= 0x20 && *s < 0x7f) {
      out[o++] = (char)*s;
    } else {
      if (o + 5 >= n) break;
      snprintf(out + o, 5, "\\x%02x", *s);
      o += 4;
    }
  }
  out[o] = 0;
}

int tb_case_builtin_count(void) { return tb_builtin_case_count; }

const char *tb_case_builtin_id(int i) { return i >= 0 && i < tb_builtin_case_count ? tb_builtin_cases[i].id : NULL; }

const char *tb_case_builtin_text(int i)
{
  return i >= 0 && i < tb_builtin_case_count ? tb_builtin_cases[i].text : NULL;
}
