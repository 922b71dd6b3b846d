/* SPDX-License-Identifier: MIT */
/* phi, the optimizer and the 3-D packings as the commands and batch jobs
 * run them, and their failures in the caller's words (see cli_common.h). */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli_common.h"
#include "cli_values.h"

/* ---- phi: fixed N or the limit ---- */

/* A warning appended to a result's list (phi's or the packings'), and shown. */
static void add_warning_to(char ***warnings, size_t *n_warnings, int quiet, struct cli_text *text) {
    char **more = realloc(*warnings, (*n_warnings + 1) * sizeof *more);
    char *w = more ? cli_text_take(text) : NULL;
    if (more) *warnings = more;
    if (!w) return; /* out of memory: the warning is lost, not the result */
    (*warnings)[(*n_warnings)++] = w;
    if (!quiet) fprintf(stderr, "rcpack: warning: %s\n", w);
}

static void add_warning(struct phi_result *r, int quiet, struct cli_text *text) {
    add_warning_to(&r->warnings, &r->n_warnings, quiet, text);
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

static const double pi = 3.14159265358979323846;

/* ---- 3-D packings: their warnings ---- */

static void add_pack3d_warning(struct pack3d_outcome *o, int quiet, struct cli_text *text) {
    add_warning_to(&o->warnings, &o->n_warnings, quiet, text);
}

/* An option in the words of the front end: --phi-init (option), or
 * "phi_init" (field). */
static const char *option_name(const struct cli_options *opt, const char *option, const char *field, char *buf,
                               size_t size) {
    if (opt->words == CLI_WORDS_BATCH) snprintf(buf, size, "\"%s\"", field);
    else snprintf(buf, size, "--%s", option);
    return buf;
}

/* A component with spheres but fewer than RCPACK_PACK3D_FEW_SPHERES of
 * them: named, with its count and the N that would give it that many (in
 * proportion: the counts are shares of N). */
static void warn_few_spheres(const struct cli_options *opt, struct pack3d_outcome *o) {
    char name[24];
    for (size_t i = 0; i < opt->n_components; ++i) {
        const int64_t c = o->counts[i];
        if (c >= RCPACK_PACK3D_FEW_SPHERES || (c == 0 && !(opt->components[i].volume > 0.0))) continue;
        struct cli_text w = CLI_TEXT_INIT;
        cli_text_add(&w, "component %zu (", i + 1);
        cli_text_add_component(&w, &opt->components[i]);
        cli_text_add(&w, ") has %lld of the %lld spheres, fewer than %d: the packing represents it poorly", (long long)c,
                     (long long)o->n, RCPACK_PACK3D_FEW_SPHERES);
        if (c > 0)
            cli_text_add(&w, "; %s %.0f would give it about %d", option_name(opt, "spheres", "spheres", name, sizeof name),
                         ceil((double)o->n * RCPACK_PACK3D_FEW_SPHERES / (double)c), RCPACK_PACK3D_FEW_SPHERES);
        add_pack3d_warning(o, opt->quiet, &w);
        cli_text_free(&w);
    }
}

/* The largest sphere above a quarter of the box side at phi = 0.74. */
static void warn_finite_size(const struct cli_options *opt, struct pack3d_outcome *o) {
    double volume = 0.0, largest = 0.0;
    for (int64_t i = 0; i < o->n; ++i) {
        volume += pi / 6.0 * o->diameters[i] * o->diameters[i] * o->diameters[i];
        if (o->diameters[i] > largest) largest = o->diameters[i];
    }
    const double side = cbrt(volume / RCPACK_PACK3D_PHI_LIMIT);
    char name[24];
    struct cli_text w = CLI_TEXT_INIT;
    cli_text_add(&w,
                 "finite size: the largest sphere (D = %.4g) is above a quarter of the box side at phi %g (L = %.4g): "
                 "phi_3D depends on the box; raise %s",
                 largest, RCPACK_PACK3D_PHI_LIMIT, side, option_name(opt, "spheres", "spheres", name, sizeof name));
    add_pack3d_warning(o, opt->quiet, &w);
    cli_text_free(&w);
}

/* Each packing that is partly ordered, or that a cap stopped. */
static void warn_packings(const struct cli_options *opt, struct pack3d_outcome *o) {
    for (int j = 0; j < o->k; ++j) {
        const rcp_pack3d_result *r = &o->results[j];
        struct cli_text w = CLI_TEXT_INIT;
        if (r->warnings & RCPACK_PACK3D_WARN_ORDERED) {
            cli_text_add(&w, "packing seed %llu: q6 = %.3f above 0.1: crystallisation has begun (the packing is "
                             "partly ordered, not random)",
                         (unsigned long long)r->seed, r->q6);
            add_pack3d_warning(o, opt->quiet, &w);
        }
        if (!r->jammed) {
            const char *cap = r->stop == RCP_PACK3D_COLLISION_CAP ? "the collision cap (max_collisions)"
                              : r->stop == RCP_PACK3D_WALL_CAP    ? "the wall-time cap (max_wall_seconds)"
                              : r->stop == RCP_PACK3D_TIME_CAP    ? "the time cap (max_time)"
                                                                  : "a cap";
            cli_text_add(&w, "packing seed %llu: stopped by %s at reduced pressure %.3g, below %.3g: not jammed, its "
                             "phi is below the jammed one",
                         (unsigned long long)r->seed, cap, r->reduced_pressure, o->protocol.pressure_max);
            add_pack3d_warning(o, opt->quiet, &w);
        }
        cli_text_free(&w);
    }
}

/* ---- 3-D packings: which component each sphere is ---- */

/* rcp_spheres gives the spheres component by component, counts[i] of
 * component i: the component (from 1) of each sphere. */
static int *component_of_spheres(const struct cli_options *opt, const struct pack3d_outcome *o) {
    int *species = malloc((size_t)o->n * sizeof *species);
    if (!species) return NULL;
    int64_t j = 0;
    for (size_t i = 0; i < opt->n_components; ++i)
        for (int64_t c = 0; c < o->counts[i] && j < o->n; ++c) species[j++] = (int)i + 1;
    return species;
}

/* ---- 3-D packings ---- */

/* rcp_spheres refused: the message. */
static int spheres_failure(const struct cli_options *opt, int s, int64_t n_min, struct cli_text *msg) {
    char name[24];
    option_name(opt, "spheres", "spheres", name, sizeof name);
    if (s == RCP_EEMPTY) return phi_failure(opt, s, "pack3d", EXIT_USAGE, msg);
    if (s == RCP_EN_RANGE && n_min > 0 && n_min <= CLI_MAX_SPHERES) {
        cli_text_add(msg,
                     "%s %lld: too few spheres for this distribution: %lld give every component a sphere and a box "
                     "that holds the largest (at most %g of the box side at phi 1)",
                     name, (long long)opt->pack3d.spheres, (long long)n_min, RCPACK_PACK3D_LARGEST_DIAMETER);
        return EXIT_USAGE;
    }
    if (s == RCP_EN_RANGE) {
        cli_text_add(msg, "%s %lld: too few spheres for this distribution, and no N up to %lld is enough (every "
                          "component needs a sphere, the largest at most %g of the box side at phi 1)",
                     name, (long long)opt->pack3d.spheres, (long long)CLI_MAX_SPHERES, RCPACK_PACK3D_LARGEST_DIAMETER);
        return EXIT_USAGE;
    }
    cli_text_add(msg, "pack3d: the spheres of the distribution: %s", rcp_strerror(s));
    return exit_status_of(s);
}

/* rcp_pack3d_many refused: the message. */
static int packing_failure(const struct cli_options *opt, int s, double phi_init, struct cli_text *msg) {
    char name[24];
    if (s == RCP_ENOTCONV) {
        cli_text_add(msg, "pack3d: the random start could not place every sphere at phi_init %g: lower %s",
                     phi_init, option_name(opt, "phi-init", "phi_init", name, sizeof name));
        return EXIT_USAGE;
    }
    cli_text_add(msg, "pack3d: %s", rcp_strerror(s));
    return s == RCP_EINVAL ? EXIT_USAGE : EXIT_FAILED;
}

/* The protocol: the library's defaults, then what the options set. */
static int read_protocol(const struct cli_options *opt, struct pack3d_outcome *o, struct cli_text *msg) {
    memset(&o->protocol, 0, sizeof o->protocol);
    o->protocol.struct_size = sizeof o->protocol;
    const int s = rcp_pack3d_defaults(&o->protocol);
    if (s != RCP_SUCCESS) {
        cli_text_add(msg, "pack3d: the library's defaults: %s", rcp_strerror(s));
        return EXIT_FAILED;
    }
    const struct cli_pack3d_options *p = &opt->pack3d;
    o->protocol.spheres = p->spheres;
    o->protocol.seed = p->seed;
    if (p->phi_init > 0.0) o->protocol.phi_init = p->phi_init;
    if (p->growth_rate > 0.0) o->protocol.growth_rate = p->growth_rate;
    o->n = p->spheres;
    o->k = p->packings;
    o->max_collisions = o->protocol.max_collisions > 0 ? o->protocol.max_collisions : 100000 * o->n;
    return 0;
}

/* The packings' mean phi and sample sd. */
static void statistics(struct pack3d_outcome *o) {
    double sum = 0.0;
    for (int j = 0; j < o->k; ++j) sum += o->results[j].phi;
    o->mean = sum / o->k;
    double ss = 0.0;
    for (int j = 0; j < o->k; ++j) ss += (o->results[j].phi - o->mean) * (o->results[j].phi - o->mean);
    o->sd = o->k > 1 ? sqrt(ss / (o->k - 1)) : NAN;
}

int pack3d_compute(const rcp_dist *d, const struct cli_options *opt, int threads, int keep_positions,
                   int (*callback)(void *, const rcp_pack3d_progress *), void *user, struct progress *stage,
                   struct pack3d_outcome *out, struct cli_text *msg) {
    memset(out, 0, sizeof *out);
    int status = read_protocol(opt, out, msg);
    if (status != 0) return status;
    out->protocol.progress = callback;
    out->protocol.user = user;
    out->threads = threads < out->k ? threads : out->k;
    const size_t n = (size_t)out->n, k = (size_t)out->k;
    out->diameters = malloc(n * sizeof *out->diameters);
    out->counts = calloc(opt->n_components ? opt->n_components : 1, sizeof *out->counts);
    out->results = calloc(k, sizeof *out->results);
    if (keep_positions) {
        out->positions = malloc(3 * n * k * sizeof *out->positions);
        out->radii = malloc(n * k * sizeof *out->radii);
    }
    if (!out->diameters || !out->counts || !out->results || (keep_positions && (!out->positions || !out->radii))) {
        cli_text_add(msg, "pack3d: out of memory for %lld spheres", (long long)out->n);
        return EXIT_FAILED;
    }
    /* The spheres first: a distribution that N cannot hold is refused before anything runs. */
    progress_stage(stage, "choosing the spheres");
    int64_t n_min = 0;
    int s = rcp_spheres(d, out->n, out->diameters, out->counts, &out->sphere_warnings, &n_min);
    if (s != RCP_SUCCESS) return spheres_failure(opt, s, n_min, msg);
    /* phi_RP as rcpack phi gives it by default: the limit to CLI_DEFAULT_TOL, the library's cap. */
    struct cli_options rp = *opt;
    rp.tol = CLI_DEFAULT_TOL;
    rp.n = RCPACK_N_AUTO;
    rp.have_n = rp.have_tol = 0;
    s = compute_phi(d, &rp, stage, NULL, &out->rp);
    if (s != RCP_SUCCESS) return phi_failure(&rp, s, "phi_RP", exit_status_of(s), msg);
    progress_stage(stage, "packing");
    for (size_t j = 0; j < k; ++j) out->results[j].struct_size = sizeof out->results[j];
    s = rcp_pack3d_many(d, &out->protocol, out->k, out->threads, out->results, out->positions, out->radii);
    out->protocol.progress = NULL; /* not to be called again, nor shown */
    out->protocol.user = NULL;
    if (s != RCP_SUCCESS) return packing_failure(opt, s, out->protocol.phi_init, msg);
    statistics(out);
    warn_few_spheres(opt, out);
    if (out->sphere_warnings & RCPACK_PACK3D_WARN_FINITE_SIZE) warn_finite_size(opt, out);
    warn_packings(opt, out);
    if (!(out->species = component_of_spheres(opt, out))) {
        cli_text_add(msg, "pack3d: out of memory for %lld spheres", (long long)out->n);
        return EXIT_FAILED;
    }
    return 0;
}

double pack3d_difference_error(const struct pack3d_outcome *o) {
    if (o->k < 2 || !(o->rp.err >= 0.0) || isinf(o->rp.err)) return NAN;
    return sqrt(o->sd * o->sd / o->k + o->rp.err * o->rp.err);
}

void pack3d_outcome_free(struct pack3d_outcome *o) {
    free(o->diameters);
    free(o->counts);
    free(o->species);
    free(o->results);
    free(o->positions);
    free(o->radii);
    phi_result_free(&o->rp);
    for (size_t i = 0; i < o->n_warnings; ++i) free(o->warnings[i]);
    free(o->warnings);
    memset(o, 0, sizeof *o);
}

const char *pack3d_stop_name(int stop) {
    switch (stop) {
        case RCP_PACK3D_JAMMED: return "jammed";
        case RCP_PACK3D_COLLISION_CAP: return "collision_cap";
        case RCP_PACK3D_WALL_CAP: return "wall_cap";
        case RCP_PACK3D_TIME_CAP: return "time_cap";
        default: return "unknown";
    }
}

/* ---- stdout, stderr ---- */

int flush_stdout(void) {
    if (fflush(stdout) == 0 && !ferror(stdout)) return 0;
    fprintf(stderr, "rcpack: writing to stdout failed: %s\n", strerror(errno));
    return EXIT_FAILED;
}

void cli_say(const struct cli_text *msg) { fprintf(stderr, "rcpack: %s\n", cli_text_str(msg)); }
