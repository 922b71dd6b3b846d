/* SPDX-License-Identifier: MIT */
/* rcpack viscosity: the Krieger-Dougherty relative viscosity
 * (rcp_kd_viscosity) at each volume fraction, phi_max given or that of the
 * components (the same as rcpack phi's: the limit by default). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli_commands.h"
#include "cli_common.h"

/* eta_r at phi for phi_max and, where phi_max has an error bar err, half
 * the spread of eta_r over phi_max +- err (0 if none; +inf where phi_max -
 * err <= phi, so that the viscosity may diverge within the error bar). */
static int viscosity_at(double phi, double phi_max, double err, double intrinsic, double *eta, double *eta_err) {
    const int s = rcp_kd_viscosity(phi, phi_max, intrinsic, eta);
    *eta_err = 0.0;
    if (s != RCP_SUCCESS || !(err > 0.0) || isinf(err)) return s;
    double lo, hi;
    const double top = phi_max + err > 1.0 ? 1.0 : phi_max + err;
    if (rcp_kd_viscosity(phi, top, intrinsic, &lo) != RCP_SUCCESS ||
        rcp_kd_viscosity(phi, phi_max - err, intrinsic, &hi) != RCP_SUCCESS)
        *eta_err = INFINITY;
    else
        *eta_err = 0.5 * (hi - lo);
    return s;
}

/* One run of the command. */
struct viscosity_run {
    const struct cli_options *opt;
    struct phi_result res; /* phi_max: given, or of the components */
    rcp_psd_info *infos;   /* one per component */
    double *eta, *eta_err;
    struct cli_text msg;
};

/* phi_max of the components, as rcpack phi computes it. */
static int components_phi_max(struct viscosity_run *run) {
    const struct cli_options *opt = run->opt;
    rcp_dist *d = NULL;
    const int status = build_distribution_read(opt, &d, &run->infos, &run->msg);
    if (status != 0) return status;
    struct progress progress;
    progress_start(&progress);
    const int s = compute_phi(d, opt, &progress, NULL, &run->res);
    progress_stop(&progress);
    rcp_dist_destroy(d);
    return s == RCP_SUCCESS ? 0 : phi_failure(opt, s, "phi_max", exit_status_of(s), &run->msg);
}

/* eta_r (and its spread) at each --phi. */
static int viscosities(struct viscosity_run *run) {
    const struct cli_options *opt = run->opt;
    const double phi_max = run->res.phi;
    run->eta = malloc(2 * opt->n_phis * sizeof *run->eta);
    if (!run->eta) {
        cli_text_add(&run->msg, "out of memory");
        return EXIT_FAILED;
    }
    run->eta_err = run->eta + opt->n_phis;
    for (size_t i = 0; i < opt->n_phis; ++i) {
        const double phi = opt->phis[i];
        const int s = viscosity_at(phi, phi_max, run->res.limit ? run->res.err : 0.0, opt->intrinsic, &run->eta[i],
                                   &run->eta_err[i]);
        if (s == RCP_SUCCESS) continue;
        if (phi >= phi_max)
            cli_text_add(&run->msg, "--phi %s: at or above phi_max = %s, where the viscosity diverges", num(phi).s,
                         num(phi_max).s);
        else
            cli_text_add(&run->msg, "--phi %s: %s (eta_r overflows a double: lower --intrinsic)", num(phi).s,
                         rcp_strerror(s));
        return EXIT_USAGE;
    }
    return 0;
}

static void print_json(const struct viscosity_run *run) {
    const struct cli_options *opt = run->opt;
    const struct phi_result *res = &run->res;
    const char *source = opt->n_components == 0 ? "given" : res->limit ? "rcp_phi_converged" : "rcp_phi";
    printf("{\"phi_max\": %s, \"phi_max_source\": \"%s\", ", num(res->phi).s, source);
    if (res->limit)
        printf("\"phi_max_err\": %s, \"tol\": %s, \"converged\": %s, ", isinf(res->err) ? "null" : num(res->err).s,
               num(opt->tol).s, res->converged ? "true" : "false");
    if (opt->n_components > 0) {
        printf("\"n\": %lld, \"components\": ", (long long)res->n);
        json_components(stdout, opt, run->infos);
        printf(", ");
        json_warnings(stdout, res);
        printf(", ");
    }
    printf("\"intrinsic_viscosity\": %s, \"points\": [", num(opt->intrinsic).s);
    for (size_t i = 0; i < opt->n_phis; ++i) {
        printf("%s{\"phi\": %s, \"eta_r\": %s", i ? ", " : "", num(opt->phis[i]).s, num(run->eta[i]).s);
        if (res->limit) printf(", \"eta_r_err\": %s", isinf(run->eta_err[i]) ? "null" : num(run->eta_err[i]).s);
        printf("}");
    }
    printf("], ");
    json_version(stdout);
    printf("}\n");
}

static void print_text(const struct viscosity_run *run) {
    const struct cli_options *opt = run->opt;
    const struct phi_result *res = &run->res;
    if (opt->n_components == 0) {
        printf("phi_max = %s (given), [eta] = %s\n", num(res->phi).s, num(opt->intrinsic).s);
    } else if (res->limit) {
        printf("phi_max = ");
        print_estimate(stdout, res->phi, res->err);
        printf(" (N -> infinity limit, from N up to %lld rods), [eta] = %s\n", (long long)res->n,
               num(opt->intrinsic).s);
    } else {
        printf("phi_max = %.12f (phi_RP, N = %lld rods), [eta] = %s\n", res->phi, (long long)res->n,
               num(opt->intrinsic).s);
    }
    printf("%-10s %s\n", "phi", "eta_r");
    for (size_t i = 0; i < opt->n_phis; ++i) {
        printf("%-10s ", num(opt->phis[i]).s);
        if (res->limit && run->eta_err[i] > 0.0) print_estimate(stdout, run->eta[i], run->eta_err[i]);
        else printf("%.10g", run->eta[i]);
        printf("\n");
    }
}

/* The result on stdout; a tolerance not reached fails the run. */
static int report(struct viscosity_run *run) {
    if (run->opt->json) print_json(run);
    else print_text(run);
    const int status = flush_stdout();
    if (status != 0 || run->res.converged) return status;
    tol_not_reached(run->opt, &run->res, "eta_r from the best estimate of phi_max is printed", &run->msg);
    return EXIT_FAILED;
}

int cmd_viscosity(const struct cli_options *opt) {
    struct viscosity_run run;
    memset(&run, 0, sizeof run);
    run.opt = opt;
    run.res.phi = opt->phi_max;
    run.res.n = opt->n;
    run.res.converged = 1;
    int status = opt->n_components > 0 ? components_phi_max(&run) : 0;
    if (status == 0) status = viscosities(&run);
    if (status == 0) status = report(&run);
    if (!cli_text_empty(&run.msg)) cli_say(&run.msg);
    free(run.eta);
    free(run.infos);
    phi_result_free(&run.res);
    cli_text_free(&run.msg);
    return status;
}
