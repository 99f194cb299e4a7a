/* Internal to the CLI: `tetherbench analytic NAME key=value ...`. */
#ifndef TB_ANALYTIC_CMD_H
#define TB_ANALYTIC_CMD_H

#include <stdbool.h>
#include <stdio.h>

/* Runs the command; returns the exit status (0, or 2 for bad usage). */
int tb_analytic_command(int argc, char **argv, bool json);
/* Lists the solutions and their keys (for `list` and `--help`). */
void tb_analytic_list(FILE *f, bool json_array_items, void *json);

#endif
