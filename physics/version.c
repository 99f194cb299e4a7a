/* version.c - the version of the installed libraries. */
#include "tb_physics.h"

const char *tb_version(void) { return TB_VERSION_STRING; }
