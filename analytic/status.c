/* status.c - printable messages for the analytic library's status codes. */
#include "tb_analytic.h"

const char *tb_analytic_strerror(int status) {
  switch (status) {
  case TB_ANALYTIC_OK:
    return "success";
  case TB_ANALYTIC_EDOMAIN:
    return "argument outside the analytic solution's domain of validity";
  case TB_ANALYTIC_ENOCONVERGE:
    return "root or eigenvalue solver did not converge";
  default:
    return "unknown analytic status code";
  }
}
