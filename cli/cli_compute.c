/* phi and the optimizer as the commands and batch jobs run them, and their
 * failures in the caller's words (see cli_common.h). */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli_common.h"
#include "cli_values.h"

/* ---- phi: fixed N or the limit ---- */

static void add_warning(struct phi_result *r, int quiet, struct cli_text *text) {
    char **more = realloc(r->warnings, (r->n_warnings + 1) * sizeof *more);
    char *w = more ? cli_text_take(text) : NULL;
    if (more) r->warnings = more;
    if (!w) return; /* out of memory: the warning is lost, not the result */
    r->warnings[r->n_warnings++] = w;
    if (!quiet) fprintf(stderr, "rcpack: warning: %s\n", w);
}

/* "N >= 10000101": the N that gives a component fine[i] of RCPACK_MAX_RODS
 * rods CLI_RESOLVED_RODS of them. */
static void add_resolving_n(struct cli_text *t, int64_t fine) {
    if (fine > 0)
        cli_text_add(t, "N >= %.0f", ceil(CLI_RESOLVED_RODS * (double)RCPACK_MAX_RODS / (double)fine));
    else
        cli_text_add(t, "N > %.2g", (double)RCPACK_MAX_RODS * CLI_RESOLVED_RODS);
}

/* At fixed N: each component with at least CLI_RESOLVED_VOLUME of the
 * volume and fewer than CLI_RESOLVED_RODS rods, named with the N that
 * would give it that many. */
static void warn_under_resolved(const rcp_dist *d, const struct cli_options *opt, struct phi_result *r) {
    const size_t k = opt->n_components;
    int64_t *counts = malloc(2 * k * sizeof *counts);
    if (!counts) return;
    int64_t *fine = counts + k;
    double vsum = 0.0;
    for (size_t i = 0; i < k; ++i) vsum += opt->components[i].volume;
    if (rcp_component_rods(d, opt->n, counts) == RCP_SUCCESS &&
        rcp_component_rods(d, RCPACK_MAX_RODS, fine) == RCP_SUCCESS) {
        for (size_t i = 0; i < k; ++i) {
            const struct cli_component *c = &opt->components[i];
            if (!(c->volume >= CLI_RESOLVED_VOLUME * vsum) || counts[i] >= CLI_RESOLVED_RODS) continue;
            struct cli_text w = CLI_TEXT_INIT;
            cli_text_add(&w, "component %zu (", i + 1);
            cli_text_add_component(&w, c);
            cli_text_add(&w, ", %.3g of the volume) gets %lld of the %lld rods, fewer than %d: phi is under-resolved; ",
                         c->volume / vsum, (long long)counts[i], (long long)opt->n, CLI_RESOLVED_RODS);
            add_resolving_n(&w, fine[i]);
            cli_text_add(&w, " would resolve it, or leave out -n for the N -> infinity limit");
            add_warning(r, opt->quiet, &w);
            cli_text_free(&w);
        }
    }
    free(counts);
}

/* The N -> infinity limit to opt->tol, opt->n the cap. */
static int limit_phi(const rcp_dist *d, const struct cli_options *opt, struct progress *progress,
                     struct phi_result *r) {
    r->limit = 1;
    progress_stage(progress, "extrapolating phi to N -> infinity");
    int s = rcp_phi_converged_plan(d, opt->n, &r->n_start, &r->n_first_error, &r->n_cap);
    if (s == RCP_SUCCESS) s = rcp_phi_converged(d, opt->tol, opt->n, &r->phi, &r->err, &r->n);
    r->converged = s == RCP_SUCCESS;
    return s == RCP_ENOTCONV ? RCP_SUCCESS : s;
}

/* phi at N = opt->n (through rods, kept, if given). */
static int fixed_phi(const rcp_dist *d, const struct cli_options *opt, struct progress *progress, double *rods,
                     struct phi_result *r) {
    int s;
    if (rods) {
        progress_stage(progress, "computing the rods");
        s = rcp_rods(d, opt->n, rods);
        if (s == RCP_SUCCESS) {
            progress_stage(progress, "packing");
            s = rcp_pack(opt->n, rods, RCPACK_GAP_FRACTION, &r->phi);
        }
    } else {
        progress_stage(progress, "computing phi");
        s = rcp_phi(d, opt->n, &r->phi);
    }
    r->n = opt->n;
    r->converged = 1;
    if (s == RCP_SUCCESS) warn_under_resolved(d, opt, r);
    return s;
}

int compute_phi(const rcp_dist *d, const struct cli_options *opt, struct progress *progress, double *rods,
                struct phi_result *r) {
    memset(r, 0, sizeof *r);
    const double t0 = cli_now();
    const int s = opt->tol > 0.0 ? limit_phi(d, opt, progress, r) : fixed_phi(d, opt, progress, rods, r);
    r->seconds = cli_now() - t0;
    return s;
}

void phi_result_free(struct phi_result *r) {
    for (size_t i = 0; i < r->n_warnings; ++i) free(r->warnings[i]);
    free(r->warnings);
    r->warnings = NULL;
    r->n_warnings = 0;
}

int phi_failure(const struct cli_options *opt, int s, const char *what, int otherwise, struct cli_text *msg) {
    const int batch = opt->words == CLI_WORDS_BATCH;
    if (s == RCP_EEMPTY) {
        if (batch) cli_text_add(msg, "every component's volume is 0");
        else cli_text_add(msg, "--lognormal/--mono: %s (every VOLUME is 0)", rcp_strerror(s));
        return EXIT_USAGE;
    }
    if (!batch)
        cli_text_add(msg, "%s with -n %lld: %s", what, (long long)opt->n, rcp_strerror(s));
    else if (opt->tol > 0.0)
        cli_text_add(msg, "%s (the N -> infinity limit to tol %g): %s", what, opt->tol, rcp_strerror(s));
    else
        cli_text_add(msg, "%s at N = %lld: %s", what, (long long)opt->n, rcp_strerror(s));
    return otherwise;
}

void tol_not_reached(const struct cli_options *opt, const struct phi_result *r, const char *printed,
                     struct cli_text *msg) {
    /* The N that would reach tol: with an error bar, as if the error fell like
     * N^-0.5 (the slowest convergence seen, sigma = 3), so at most about
     * this; without one, the first rung that has an error bar. */
    double need = isinf(r->err) ? (double)r->n_first_error : (double)r->n * (r->err / opt->tol) * (r->err / opt->tol);
    if (need < (double)r->n_first_error) need = (double)r->n_first_error;
    int64_t lwork = 0;
    const double bytes = need <= (double)RCPACK_MAX_RODS && rcp_workspace_size((int64_t)need, &lwork) == RCP_SUCCESS
                             ? 8.0 * (double)lwork
                             : 5.0 * need;
    const int batch = opt->words == CLI_WORDS_BATCH;
    cli_text_add(msg, "%s %g: not reached with N up to %lld (%s; error estimate %.2g); reaching it would take %sN = "
                      "%.2g rods (%.2g GB of memory",
                 batch ? "tol" : "--tol", opt->tol, (long long)r->n_cap,
                 opt->have_n ? (batch ? "the n given" : "the -n given") : "the automatic cap", r->err,
                 isinf(r->err) ? "" : "at most about ", need, bytes / 1e9);
    if (r->seconds > 0.0) /* no time without a timed run: batch rows are the same bytes every run */
        cli_text_add(msg, ", about %.0f s at this run's speed", r->n > 0 ? r->seconds * need / (double)r->n : 0.0);
    cli_text_add(msg, ")%s; %s",
                 need > (double)RCPACK_MAX_RODS ? ", beyond RCPACK_MAX_RODS"
                 : batch                        ? ": raise the cap with n"
                                                : ": raise the cap with -n",
                 printed);
}

void print_estimate(FILE *out, double phi, double err) {
    if (!(err > 0.0) || isinf(err)) {
        fprintf(out, "%.6f (no error bar)", phi);
        return;
    }
    int decimals = 1 - (int)floor(log10(err));
    decimals = decimals < 1 ? 1 : decimals > 15 ? 15 : decimals;
    fprintf(out, "%.*f +- %.*f", decimals, phi, decimals, err);
}

void json_warnings(FILE *out, const struct phi_result *r) {
    fputs("\"warnings\": [", out);
    for (size_t i = 0; i < r->n_warnings; ++i) {
        if (i) fputs(", ", out);
        json_string(out, r->warnings[i]);
    }
    fputc(']', out);
}

/* ---- the optimizer ---- */

/* rcp_optimize_shares failed with s: the component out of range (as for
 * phi, adding them names it), the bounds, or the status. */
static int optimize_failure(const struct cli_options *opt, int s, struct cli_text *msg) {
    const int batch = opt->words == CLI_WORDS_BATCH;
    if (s == RCP_ERANGE || s == RCP_EINVAL) {
        rcp_dist *d = NULL;
        const int status = build_distribution(opt, &d, NULL, msg);
        if (status != 0) return status;
        rcp_dist_destroy(d);
    }
    if (s == RCP_EINVAL && (opt->lower || opt->upper)) {
        cli_text_add(msg, "%s: %s (lower <= upper for each component, sum of lower <= 1 <= sum of upper)",
                     batch ? "lower/upper" : "--lower/--upper", rcp_strerror(s));
    } else if (s == RCP_ERANGE) {
        cli_text_add(msg, "optimize: %s", rcp_strerror(s));
        cli_text_add_supported_range(msg);
    } else {
        cli_text_add(msg, "optimize with %s %lld: %s", batch ? "n" : "-n", (long long)opt->n, rcp_strerror(s));
    }
    return s == RCP_EUNSUPPORTED ? EXIT_FAILED : exit_status_of(s);
}

int run_optimize(const struct cli_options *opt, struct progress *progress, struct optimize_result *r,
                 struct cli_text *msg) {
    const int k = (int)opt->n_components; /* <= RCPACK_OPT_MAX_COMPONENTS (cli_parse, batch_parse) */
    double d43[RCPACK_OPT_MAX_COMPONENTS], sigma[RCPACK_OPT_MAX_COMPONENTS];
    for (int i = 0; i < k; ++i) {
        d43[i] = opt->components[i].d43;
        sigma[i] = opt->components[i].sigma;
    }
    memset(r, 0, sizeof *r);
    progress_stage(progress, "optimizing the shares");
    const int s = rcp_optimize_shares(k, d43, sigma, opt->lower, opt->upper, opt->n, r->shares, &r->phi,
                                      &r->evaluations, &r->simplex);
    return s == RCP_SUCCESS ? 0 : optimize_failure(opt, s, msg);
}

/* ---- stdout, stderr ---- */

int flush_stdout(void) {
    if (fflush(stdout) == 0 && !ferror(stdout)) return 0;
    fprintf(stderr, "rcpack: writing to stdout failed: %s\n", strerror(errno));
    return EXIT_FAILED;
}

void cli_say(const struct cli_text *msg) { fprintf(stderr, "rcpack: %s\n", cli_text_str(msg)); }
