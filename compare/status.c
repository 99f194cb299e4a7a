/* status.c - printable messages for the comparator's status codes. */
#include "tb_compare.h"

const char *tb_compare_strerror(int status)
{
  switch (status) {
  case TB_COMPARE_OK: return "success";
  case TB_COMPARE_EINVAL: return "invalid argument";
  case TB_COMPARE_EIO: return "file cannot be opened or read";
  case TB_COMPARE_EFORMAT: return "not a valid uniform CSV file";
  case TB_COMPARE_ENOMEM: return "out of memory";
  case TB_COMPARE_ENOTFOUND: return "no such column or metadata key";
  case TB_COMPARE_ELIMIT: return "input exceeds a size limit";
  default: return "not a status of the tetherbench comparator";
  }
}
