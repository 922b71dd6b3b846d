/* SPDX-License-Identifier: MIT */
/* rcpack optimize: the volume shares of components of fixed sizes that
 * maximise phi_RP (rcp_optimize_shares). */
#include <stdio.h>

#include "cli_commands.h"
#include "cli_common.h"

static void print_json(const struct cli_options *opt, const struct optimize_result *r) {
    printf("{\"phi\": %s, \"n\": %lld, \"f\": %s, \"evaluations\": %lld, \"simplex_size\": %s, \"components\": [",
           num(r->phi).s, (long long)opt->n, num(RCPACK_GAP_FRACTION).s, (long long)r->evaluations, num(r->simplex).s);
    for (size_t i = 0; i < opt->n_components; ++i) {
        const struct cli_component *c = &opt->components[i];
        printf("%s{\"kind\": \"%s\", \"d43\": %s, \"sigma\": %s, \"share\": %s, \"lower\": %s, \"upper\": %s}",
               i ? ", " : "", c->mono ? "mono" : "lognormal", num(c->d43).s, num(c->sigma).s, num(r->shares[i]).s,
               num(opt->lower ? opt->lower[i] : 0.0).s, num(opt->upper ? opt->upper[i] : 1.0).s);
    }
    printf("], ");
    json_version(stdout);
    printf("}\n");
}

static void print_text(const struct cli_options *opt, const struct optimize_result *r) {
    printf("phi = %.12f  (best shares; N = %lld rods, f = %g; %lld evaluations, final simplex size %.2g)\n", r->phi,
           (long long)opt->n, RCPACK_GAP_FRACTION, (long long)r->evaluations, r->simplex);
    printf("%-10s %-14s %-8s %s\n", "kind", "d43", "sigma", "share");
    for (size_t i = 0; i < opt->n_components; ++i) {
        const struct cli_component *c = &opt->components[i];
        printf("%-10s %-14.10g %-8.6g %.9f\n", c->mono ? "mono" : "lognormal", c->d43, c->sigma, r->shares[i]);
    }
}

int cmd_optimize(const struct cli_options *opt) {
    struct optimize_result r;
    struct cli_text msg = CLI_TEXT_INIT;
    struct progress progress;
    progress_start(&progress);
    const int status = run_optimize(opt, &progress, &r, &msg);
    progress_stop(&progress);
    if (status != 0) {
        cli_say(&msg);
        cli_text_free(&msg);
        return status;
    }
    if (opt->json) print_json(opt, &r);
    else print_text(opt, &r);
    return flush_stdout();
}
