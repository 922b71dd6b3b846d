/* SPDX-License-Identifier: MIT */
/* rcpack phi: phi_RP of a mixture, by default its N -> infinity limit; at a
 * fixed N, optionally the rods (--rods) and the packed line (--positions). */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli_commands.h"
#include "cli_common.h"
#include "cli_output.h"

/* What the limit's error bar is, and is not (the text's note line, and
 * --json's "note"). */
static const char limit_note[] =
    "+- is the numerical error of the RP limit, not the model's distance from 3-D packings (see rcpack pack3d)";
static const char fixed_note[] =
    "phi is the rod model's phi_RP at N rods; its distance from 3-D packings: see rcpack pack3d";

/* One run of the command: what it holds until it ends. */
struct phi_run {
    const struct cli_options *opt;
    struct cli_output rods_file, positions_file;
    rcp_dist *d;
    rcp_psd_info *infos; /* one per component */
    double *rods, *left; /* at fixed N with --rods or --positions */
    double line_length;
    struct phi_result res;
    struct progress progress;
    struct cli_text msg; /* why it failed */
};

/* An output file with its first line (which names N). */
static int open_file(struct cli_output *f, const char *option, const char *path, const char *first, int64_t n,
                     struct cli_text *msg) {
    if (!path) return 0;
    const int len = snprintf(NULL, 0, first, (long long)n);
    char *line = len > 0 ? malloc((size_t)len + 1) : NULL;
    if (!line) {
        cli_text_add(msg, "out of memory");
        return EXIT_FAILED;
    }
    snprintf(line, (size_t)len + 1, first, (long long)n);
    const struct cli_output_spec spec = {"phi", option, path, CLI_OUTPUT_ATOMIC, line, NULL};
    const int status = cli_output_open(f, &spec, msg);
    free(line);
    return status;
}

/* The output files, opened before any computation: one that cannot be
 * written is a bad argument. */
static int open_files(struct phi_run *run) {
    const struct cli_options *opt = run->opt;
    if (opt->rods_path && opt->positions_path && cli_output_same_file(opt->rods_path, opt->positions_path)) {
        cli_text_add(&run->msg, "--rods and --positions name the same file '%s'", cli_shown(opt->positions_path).s);
        return EXIT_USAGE;
    }
    int status = open_file(&run->rods_file, "--rods", opt->rods_path,
                           "# rcpack rods (Eq. 24): N = %lld, longest first\n", opt->n, &run->msg);
    if (status == 0)
        status = open_file(&run->positions_file, "--positions", opt->positions_path,
                           "# rcpack positions: N = %lld rods, longest first (the order of --rods)\n", opt->n,
                           &run->msg);
    return status;
}

/* Room for the rods (and left ends) the files need. */
static int allocate_rods(struct phi_run *run) {
    const struct cli_options *opt = run->opt;
    if (!opt->rods_path && !opt->positions_path) return 0;
    run->rods = malloc((size_t)opt->n * sizeof *run->rods); /* fixed N (cli_parse made sure) */
    if (opt->positions_path) run->left = malloc((size_t)opt->n * sizeof *run->left);
    if (run->rods && (run->left || !opt->positions_path)) return 0;
    cli_text_add(&run->msg, "-n %lld: out of memory for the rods", (long long)opt->n);
    return EXIT_FAILED;
}

/* The distribution, phi, and the packed line if asked. */
static int compute(struct phi_run *run) {
    const struct cli_options *opt = run->opt;
    int status = build_distribution_read(opt, &run->d, &run->infos, &run->msg);
    if (status != 0) return status;
    progress_start(&run->progress);
    if ((status = allocate_rods(run)) != 0) return status;
    int s = compute_phi(run->d, opt, &run->progress, run->rods, &run->res);
    if (s == RCP_SUCCESS && opt->positions_path) {
        double phi_positions;
        progress_stage(&run->progress, "placing the rods");
        s = rcp_pack_positions(opt->n, run->rods, RCPACK_GAP_FRACTION, run->left, &run->line_length, &phi_positions);
    }
    return s == RCP_SUCCESS ? 0 : phi_failure(opt, s, "phi", EXIT_FAILED, &run->msg);
}

static void write_rods(struct phi_run *run, FILE *f) {
    progress_stage(&run->progress, "writing the rods");
    for (int64_t i = 0; i < run->opt->n; ++i) fprintf(f, "%s\n", num(run->rods[i]).s);
}

static void write_positions(struct phi_run *run, FILE *f) {
    progress_stage(&run->progress, "writing the positions");
    fprintf(f, "# f %s\n# phi %s\n# line_length %s\n", num(RCPACK_GAP_FRACTION).s, num(run->res.phi).s,
            num(run->line_length).s);
    fprintf(f, "# left_end length   (per rod; the periodic line is [0, line_length))\n");
    for (int64_t i = 0; i < run->opt->n; ++i) fprintf(f, "%s %s\n", num(run->left[i]).s, num(run->rods[i]).s);
}

/* The files written and put in place. */
static int write_files(struct phi_run *run) {
    FILE *rods = run->rods_file.open ? cli_output_stream(&run->rods_file) : NULL;
    FILE *positions = run->positions_file.open ? cli_output_stream(&run->positions_file) : NULL;
    if ((run->rods_file.open && !rods) || (run->positions_file.open && !positions)) {
        progress_stop(&run->progress);
        cli_text_add(&run->msg, "out of memory");
        return EXIT_FAILED;
    }
    if (rods) write_rods(run, rods);
    if (positions) write_positions(run, positions);
    progress_stop(&run->progress);
    const int a = cli_output_commit(&run->rods_file, &run->msg);
    if (a) { /* said now: the other file is still put in place */
        cli_say(&run->msg);
        cli_text_clear(&run->msg);
    }
    const int b = cli_output_commit(&run->positions_file, &run->msg);
    return a ? a : b;
}

static void print_json(const struct phi_run *run) {
    const struct cli_options *opt = run->opt;
    const struct phi_result *res = &run->res;
    if (res->limit)
        printf("{\"phi\": %s, \"err\": %s, \"limit\": true, \"tol\": %s, \"converged\": %s, \"n\": %lld, "
               "\"n_max\": %lld, ",
               num(res->phi).s, isinf(res->err) ? "null" : num(res->err).s, num(opt->tol).s,
               res->converged ? "true" : "false", (long long)res->n, (long long)res->n_cap);
    else
        printf("{\"phi\": %s, \"limit\": false, \"n\": %lld, ", num(res->phi).s, (long long)opt->n);
    printf("\"f\": %s, \"components\": ", num(RCPACK_GAP_FRACTION).s);
    json_components(stdout, opt, run->infos);
    printf(", ");
    json_warnings(stdout, res);
    printf(", \"rods_file\": ");
    json_string(stdout, opt->rods_path);
    printf(", \"positions_file\": ");
    json_string(stdout, opt->positions_path);
    if (opt->positions_path) printf(", \"line_length\": %s", num(run->line_length).s);
    printf(", \"error_kind\": ");
    json_string(stdout, res->limit ? "numerical (RP limit)" : NULL);
    printf(", \"note\": ");
    json_string(stdout, res->limit ? limit_note : fixed_note);
    printf(", ");
    json_version(stdout);
    printf("}\n");
}

static void print_text(const struct phi_run *run) {
    const struct phi_result *res = &run->res;
    if (res->limit) {
        printf("phi = ");
        print_estimate(stdout, res->phi, res->err);
        printf("  (N -> infinity limit, from N up to %lld rods; f = %g)\n", (long long)res->n, RCPACK_GAP_FRACTION);
        printf("note: %s\n", limit_note);
    } else {
        printf("phi = %.12f  (N = %lld rods, f = %g)\n", res->phi, (long long)run->opt->n, RCPACK_GAP_FRACTION);
    }
}

/* The result on stdout; a tolerance not reached fails the run. */
static int report(struct phi_run *run) {
    if (run->opt->json) print_json(run);
    else print_text(run);
    const int status = flush_stdout();
    if (status != 0) return status;
    if (run->res.converged) return 0;
    tol_not_reached(run->opt, &run->res, "the best estimate is printed", &run->msg);
    return EXIT_FAILED;
}

int cmd_phi(const struct cli_options *opt) {
    struct phi_run run;
    memset(&run, 0, sizeof run);
    run.opt = opt;
    int status = open_files(&run);
    if (status == 0) status = compute(&run);
    if (status == 0) status = write_files(&run);
    progress_stop(&run.progress);
    if (status == 0) status = report(&run);
    if (!cli_text_empty(&run.msg)) cli_say(&run.msg);
    cli_output_discard(&run.rods_file); /* a failed run: its temporaries removed, the files as they were */
    cli_output_discard(&run.positions_file);
    free(run.rods);
    free(run.left);
    free(run.infos);
    phi_result_free(&run.res);
    rcp_dist_destroy(run.d);
    cli_text_free(&run.msg);
    return status;
}
