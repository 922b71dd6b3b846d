/* SPDX-License-Identifier: MIT */
/* Inside the argument parser (cli_args.c, cli_options.c, cli_batch_args.c):
 * the state of one cli_parse() call, and the functions of the option table
 * that take an option's value. Not for the commands. */
#ifndef RCPACK_CLI_PARSE_H
#define RCPACK_CLI_PARSE_H

#include "cli_args.h"
#include "cli_text.h"

struct cli_verb;

/* The --psd-format, --psd-unit, --psd-column and --psd-decimal given so
 * far: they apply to the --psd files after them (like gcc -x). Zero:
 * RCP_PSD_AUTO, RCP_UNIT_NONE, no column, the decimal mark of the file. */
struct cli_psd_state {
    int format, unit, column, decimal;
    const char *column_name; /* points into argv */
    const char *pending;     /* the last of them, if no --psd has followed it yet */
};

struct cli_parse {
    struct cli_options *opt;
    const struct cli_verb *verb;
    size_t cap;               /* components allocated */
    size_t n_lower, n_upper;  /* values of --lower, --upper */
    int have_phi_max, have_intrinsic;
    struct cli_psd_state psd;
    const char *psd_dir;      /* batch --psd-dir (points into argv) */
};

/* What a take function returns. */
enum { CLI_TAKE_BAD = 0, CLI_TAKE_OK = 1, CLI_TAKE_STOP = 2 /* --help: the rest is not read */ };

/* A function of the option table: takes option `name` (as given) with
 * value (NULL for a flag); CLI_TAKE_BAD after a message in err. */
typedef int cli_take(struct cli_parse *p, const char *name, const char *value, struct cli_text *err);

/* phi, optimize, viscosity (cli_options.c) */
cli_take cli_take_component, cli_take_psd, cli_take_psd_format, cli_take_psd_unit, cli_take_psd_column,
    cli_take_psd_decimal, cli_take_range, cli_take_n, cli_take_tol, cli_take_bounds, cli_take_phis,
    cli_take_phi_max, cli_take_intrinsic, cli_take_output_file, cli_take_json, cli_take_help;
/* batch (cli_batch_args.c; -j is pack3d's too) */
cli_take cli_take_input, cli_take_output, cli_take_table_format, cli_take_threads, cli_take_resume,
    cli_take_overwrite, cli_take_no_progress, cli_take_psd_dir;
/* pack3d (cli_options.c) */
cli_take cli_take_spheres, cli_take_packings, cli_take_seed, cli_take_phi_init, cli_take_growth_rate,
    cli_take_pack3d_file;

/* The checks once every option is read: 1, or 0 after a message. */
typedef int cli_check(struct cli_parse *p, struct cli_text *err);
cli_check cli_check_phi, cli_check_optimize, cli_check_viscosity, cli_check_batch, cli_check_pack3d;

/* The default of n and tol once every option is read (phi, viscosity,
 * batch): the limit to CLI_DEFAULT_TOL unless -n alone asks for a fixed N;
 * without -n, the library chooses the largest N. */
void cli_default_n_tol(struct cli_options *opt);

#endif
