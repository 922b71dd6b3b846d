/* rcpack optimize and rcpack viscosity: rcp_optimize_shares and
 * rcp_kd_viscosity from the command line. */
#define _POSIX_C_SOURCE 200809L

#include "cmd_design.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_common.h"
#include "rcpack.h"

int cmd_optimize(const struct cli_options *opt) {
    const int k = (int)opt->n_components; /* <= RCPACK_OPT_MAX_COMPONENTS (cli_parse) */
    double d43[RCPACK_OPT_MAX_COMPONENTS], sigma[RCPACK_OPT_MAX_COMPONENTS], shares[RCPACK_OPT_MAX_COMPONENTS];
    for (int i = 0; i < k; ++i) {
        d43[i] = opt->components[i].d43;
        sigma[i] = opt->components[i].sigma;
    }
    double phi = 0.0, simplex = 0.0;
    int64_t evaluations = 0;
    struct progress progress;
    progress_start(&progress);
    progress_stage(&progress, "optimizing the shares");
    const int s = rcp_optimize_shares(k, d43, sigma, opt->lower, opt->upper, opt->n, shares, &phi, &evaluations,
                                      &simplex);
    progress_stop(&progress);
    if (s != RCP_SUCCESS) {
        if (s == RCP_ERANGE || s == RCP_EINVAL) {
            /* A component out of range: adding them as for phi names the
             * option that gave it. */
            rcp_dist *d = NULL;
            const int status = build_distribution(opt, &d, NULL);
            if (status != 0) return status;
            rcp_dist_destroy(d);
        }
        if (s == RCP_EINVAL && (opt->lower || opt->upper))
            fprintf(stderr, "rcpack: --lower/--upper: %s (lower <= upper for each component, sum of lower <= 1 <= "
                            "sum of upper)\n", rcp_strerror(s));
        else if (s == RCP_ERANGE)
            fprintf(stderr, "rcpack: optimize: %s (sigma <= 6, d43 ratios <= 1e12)\n", rcp_strerror(s));
        else
            fprintf(stderr, "rcpack: optimize with -n %lld: %s\n", (long long)opt->n, rcp_strerror(s));
        return s == RCP_EUNSUPPORTED ? EXIT_FAILED : exit_status_of(s);
    }
    if (opt->json) {
        printf("{\"phi\": %s, \"n\": %lld, \"f\": %s, \"evaluations\": %lld, \"simplex_size\": %s, \"components\": [",
               num(phi).s, (long long)opt->n, num(RCPACK_GAP_FRACTION).s, (long long)evaluations, num(simplex).s);
        for (int i = 0; i < k; ++i)
            printf("%s{\"kind\": \"%s\", \"d43\": %s, \"sigma\": %s, \"share\": %s, \"lower\": %s, \"upper\": %s}",
                   i ? ", " : "", opt->components[i].mono ? "mono" : "lognormal", num(d43[i]).s, num(sigma[i]).s,
                   num(shares[i]).s, num(opt->lower ? opt->lower[i] : 0.0).s,
                   num(opt->upper ? opt->upper[i] : 1.0).s);
        printf("], ");
        json_version(stdout);
        printf("}\n");
    } else {
        printf("phi = %.12f  (best shares; N = %lld rods, f = %g; %lld evaluations, final simplex size %.2g)\n", phi,
               (long long)opt->n, RCPACK_GAP_FRACTION, (long long)evaluations, simplex);
        printf("%-10s %-14s %-8s %s\n", "kind", "d43", "sigma", "share");
        for (int i = 0; i < k; ++i)
            printf("%-10s %-14.10g %-8.6g %.9f\n", opt->components[i].mono ? "mono" : "lognormal", d43[i], sigma[i],
                   shares[i]);
    }
    return flush_stdout();
}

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

int cmd_viscosity(const struct cli_options *opt) {
    struct phi_result res;
    memset(&res, 0, sizeof res);
    res.phi = opt->phi_max;
    res.n = opt->n;
    res.converged = 1;
    rcp_psd_info *infos = NULL;
    if (opt->n_components > 0) {
        rcp_dist *d = NULL;
        infos = calloc(opt->n_components, sizeof *infos);
        if (!infos) {
            fprintf(stderr, "rcpack: out of memory\n");
            return EXIT_FAILED;
        }
        int status = build_distribution(opt, &d, infos);
        if (status != 0) {
            free(infos);
            return status;
        }
        struct progress progress;
        progress_start(&progress);
        const int s = compute_phi(d, opt, &progress, NULL, &res);
        progress_stop(&progress);
        rcp_dist_destroy(d);
        if (s != RCP_SUCCESS) {
            free(infos);
            return phi_failed(s, "phi_max", opt->n, exit_status_of(s));
        }
    }
    const double phi_max = res.phi;
    double *eta = malloc(2 * opt->n_phis * sizeof *eta);
    if (!eta) {
        free(infos);
        fprintf(stderr, "rcpack: out of memory\n");
        return EXIT_FAILED;
    }
    double *eta_err = eta + opt->n_phis;
    for (size_t i = 0; i < opt->n_phis; ++i) {
        const int s = viscosity_at(opt->phis[i], phi_max, res.limit ? res.err : 0.0, opt->intrinsic, &eta[i], &eta_err[i]);
        if (s != RCP_SUCCESS) {
            if (opt->phis[i] >= phi_max)
                fprintf(stderr, "rcpack: --phi %s: at or above phi_max = %s, where the viscosity diverges\n",
                        num(opt->phis[i]).s, num(phi_max).s);
            else
                fprintf(stderr, "rcpack: --phi %s: %s (eta_r overflows a double: lower --intrinsic)\n",
                        num(opt->phis[i]).s, rcp_strerror(s));
            free(eta);
            free(infos);
            return EXIT_USAGE;
        }
    }
    const char *source = opt->n_components == 0 ? "given" : res.limit ? "rcp_phi_converged" : "rcp_phi";
    if (opt->json) {
        printf("{\"phi_max\": %s, \"phi_max_source\": \"%s\", ", num(phi_max).s, source);
        if (res.limit)
            printf("\"phi_max_err\": %s, \"tol\": %s, \"converged\": %s, ", isinf(res.err) ? "null" : num(res.err).s,
                   num(opt->tol).s, res.converged ? "true" : "false");
        if (opt->n_components > 0) {
            printf("\"n\": %lld, \"components\": ", (long long)res.n);
            json_components(stdout, opt, infos);
            printf(", ");
            json_warnings(stdout, &res);
            printf(", ");
        }
        printf("\"intrinsic_viscosity\": %s, \"points\": [", num(opt->intrinsic).s);
        for (size_t i = 0; i < opt->n_phis; ++i) {
            printf("%s{\"phi\": %s, \"eta_r\": %s", i ? ", " : "", num(opt->phis[i]).s, num(eta[i]).s);
            if (res.limit) printf(", \"eta_r_err\": %s", isinf(eta_err[i]) ? "null" : num(eta_err[i]).s);
            printf("}");
        }
        printf("], ");
        json_version(stdout);
        printf("}\n");
    } else {
        if (opt->n_components == 0) {
            printf("phi_max = %s (given), [eta] = %s\n", num(phi_max).s, num(opt->intrinsic).s);
        } else if (res.limit) {
            printf("phi_max = ");
            print_estimate(stdout, phi_max, res.err);
            printf(" (N -> infinity limit, from N up to %lld rods), [eta] = %s\n", (long long)res.n,
                   num(opt->intrinsic).s);
        } else {
            printf("phi_max = %.12f (phi_RP, N = %lld rods), [eta] = %s\n", phi_max, (long long)res.n,
                   num(opt->intrinsic).s);
        }
        printf("%-10s %s\n", "phi", "eta_r");
        for (size_t i = 0; i < opt->n_phis; ++i) {
            printf("%-10s ", num(opt->phis[i]).s);
            if (res.limit && eta_err[i] > 0.0)
                print_estimate(stdout, eta[i], eta_err[i]);
            else
                printf("%.10g", eta[i]);
            printf("\n");
        }
    }
    free(eta);
    const int status = flush_stdout();
    if (status != 0) {
        free(infos);
        return status;
    }
    if (!res.converged) {
        tol_not_reached(opt, &res, "eta_r from the best estimate of phi_max is printed");
        free(infos);
        return EXIT_FAILED;
    }
    free(infos);
    return 0;
}
