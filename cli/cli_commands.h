/* SPDX-License-Identifier: MIT */
/* The commands of rcpack, one a file (cmd_NAME.c), bound to the verbs of
 * the command table (cli_args.c) by main.c. Each takes the parsed options
 * and returns the exit status: 0 success, 1 the computation or a late write
 * failed (or a tolerance was not reached, or a batch job was not ok), 2 a
 * bad argument. */
#ifndef RCPACK_CLI_COMMANDS_H
#define RCPACK_CLI_COMMANDS_H

#include "cli_args.h"

int cmd_phi(const struct cli_options *opt);
int cmd_optimize(const struct cli_options *opt);
int cmd_viscosity(const struct cli_options *opt);
int cmd_batch(const struct cli_options *opt);
int cmd_pack3d(const struct cli_options *opt);

#endif
