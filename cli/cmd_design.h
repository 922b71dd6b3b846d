/* The commands optimize and viscosity of the rcpack command line
 * (cmd_design.c). Each takes the parsed options and returns the exit status. */
#ifndef RCPACK_CMD_DESIGN_H
#define RCPACK_CMD_DESIGN_H

#include "cli_args.h"

int cmd_optimize(const struct cli_options *opt);
int cmd_viscosity(const struct cli_options *opt);

#endif
