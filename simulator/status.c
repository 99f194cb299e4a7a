/* status.c - printable names of the simulator's status codes. */
#include "tb_simulator.h"

const char *tb_sim_strerror(int status)
{
  switch (status) {
  case TB_SIM_OK: return "success";
  case TB_SIM_EINVAL: return "invalid argument";
  case TB_SIM_ENOMEM: return "out of memory";
  case TB_SIM_EINTEGRATE: return "the integration failed";
  case TB_SIM_EIO: return "the output file could not be written";
  case TB_SIM_EEQUILIBRIUM: return "no relative equilibrium to start from";
  case TB_SIM_ESTOPPED: return "stopped by the progress callback";
  default: return "not a status of the tetherbench simulator";
  }
}
