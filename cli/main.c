/* SPDX-License-Identifier: MIT */
/* rcpack: the command line of librcpack. Uses only include/rcpack.h. The
 * arguments are read by cli_parse (cli_args.c: the command table, a verb a
 * row); each verb's command is in its own file, bound to it here. */
#include <stdio.h>

#include "cli_args.h"
#include "cli_commands.h"
#include "cli_common.h"

static int print_usage(const struct cli_options *opt) {
    for (const char *const *part = opt->usage; *part; ++part) fputs(*part, stdout);
    return flush_stdout();
}

/* Whether the library loaded has the optimizer: without GSL
 * rcp_optimize_shares returns RCP_EUNSUPPORTED whatever its arguments; with
 * GSL it checks them first (RCP_ENULL here), so the call computes nothing. */
static int library_has_optimizer(void) {
    return rcp_optimize_shares(0, NULL, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL) != RCP_EUNSUPPORTED;
}

/* The version, and which terms the build is under (LICENSE, NOTICE): GSL
 * (GPL-3.0-or-later) makes a build that links it GPL as a whole. */
static int print_version(const struct cli_options *opt) {
    (void)opt;
    int a = 0, b = 0, c = 0;
    rcp_version(&a, &b, &c);
    printf("rcpack %d.%d.%d\n", a, b, c);
    puts(library_has_optimizer()
             ? "optimizer: yes (linked with GSL: this build is distributed under GPL-3.0-or-later as a whole; "
               "the rcpack sources are MIT)"
             : "optimizer: no (built without GSL: MIT)");
    return flush_stdout();
}

typedef int command(const struct cli_options *opt);

/* What each action of cli_parse runs. */
static command *const commands[CLI_N_ACTIONS] = {
    [CLI_PHI] = cmd_phi,           [CLI_OPTIMIZE] = cmd_optimize, [CLI_VISCOSITY] = cmd_viscosity,
    [CLI_BATCH] = cmd_batch,       [CLI_HELP] = print_usage,      [CLI_VERSION] = print_version,
    [CLI_PACK3D] = cmd_pack3d,
};

int main(int argc, char **argv) {
    struct cli_options opt;
    struct cli_text err = CLI_TEXT_INIT;
    if (cli_parse(argc, argv, &opt, &err) != 0) {
        cli_say(&err);
        cli_text_free(&err);
        return EXIT_USAGE;
    }
    const int status = commands[opt.action](&opt);
    cli_free(&opt);
    return status;
}
