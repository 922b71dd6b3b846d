/* SPDX-License-Identifier: MIT */
/* rcpack pack3d: 3-D packings of a mixture's spheres (the library's
 * Lubachevsky-Stillinger / KTS packer, rcp_pack3d_many) beside the rod
 * model's phi_RP limit, to see the model's distance from 3-D packings;
 * optionally each packing in extended XYZ (--config) and a picture of the
 * first (--picture). */
#define _POSIX_C_SOURCE 200809L

#include <inttypes.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "batch_pool.h" /* batch_cores: -j's default is rcpack batch's */
#include "cli_commands.h"
#include "cli_common.h"
#include "cli_output.h"
#include "cli_png.h"
#include "cli_xyz.h"

/* The note of the text output and of --json: what the two error bars are. */
static const char note[] =
    "phi_RP's +- is the numerical error of the RP limit, not the model's distance from 3-D packings; RP - 3D is "
    "that distance for this 3-D protocol, and phi_3D's +- the spread of its packings";

/* What the progress callback updates (from the packings' threads). */
struct watch {
    struct progress *progress;
    int k;
};

/* One run of the command: what it holds until it ends. */
struct pack3d_run {
    const struct cli_options *opt;
    int threads;
    char **config_names;           /* k, each --config with {seed} replaced (malloc'd) */
    struct cli_output *configs;    /* k, or NULL without --config */
    struct cli_output picture;
    rcp_dist *d;
    rcp_psd_info *infos;           /* one per component */
    struct pack3d_outcome out;
    struct progress progress;
    struct watch watch;
    struct cli_text msg;           /* why it failed */
};

/* The progress line: the packing last heard from. Called from the
 * packings' threads, at once when several run: progress_text copies under
 * the progress line's lock, and nothing else is shared. */
static int on_progress(void *user, const rcp_pack3d_progress *p) {
    const struct watch *w = user;
    char text[160];
    snprintf(text, sizeof text, "packing %d of %d (seed %" PRIu64 ") %s: %" PRId64 " collisions, phi %.5f, reduced "
             "pressure %.3g",
             p->packing + 1, w->k, p->seed, p->phase == 0 ? "growing to phi_init" : "compressing", p->collisions,
             p->phi, p->reduced_pressure);
    progress_text(w->progress, text);
    return 0;
}

/* ---- the files ---- */

/* template with every {seed} replaced by seed (malloc'd; NULL if out of memory). */
static char *with_seed(const char *template, uint64_t seed) {
    char digits[24];
    snprintf(digits, sizeof digits, "%" PRIu64, seed);
    const size_t ph = strlen(CLI_SEED_PLACEHOLDER);
    size_t len = 0;
    for (const char *p = template; *p;) {
        const int at = !strncmp(p, CLI_SEED_PLACEHOLDER, ph);
        len += at ? strlen(digits) : 1;
        p += at ? ph : 1;
    }
    char *out = malloc(len + 1), *w = out;
    if (!out) return NULL;
    for (const char *p = template; *p;) {
        if (!strncmp(p, CLI_SEED_PLACEHOLDER, ph)) {
            memcpy(w, digits, strlen(digits));
            w += strlen(digits);
            p += ph;
        } else {
            *w++ = *p++;
        }
    }
    *w = '\0';
    return out;
}

/* The output files, opened (their first line written) before any
 * computation: one that cannot be written is a bad argument. */
static int open_files(struct pack3d_run *run) {
    const struct cli_pack3d_options *o = &run->opt->pack3d;
    int status = 0;
    if (o->config_path) {
        run->config_names = calloc((size_t)o->packings, sizeof *run->config_names);
        run->configs = calloc((size_t)o->packings, sizeof *run->configs);
        if (!run->config_names || !run->configs) {
            cli_text_add(&run->msg, "out of memory");
            return EXIT_FAILED;
        }
        char first[24];
        xyz_first_line(o->spheres, first, sizeof first);
        for (int j = 0; j < o->packings && status == 0; ++j) {
            if (!(run->config_names[j] = with_seed(o->config_path, o->seed + (uint64_t)j))) {
                cli_text_add(&run->msg, "out of memory");
                return EXIT_FAILED;
            }
            if (o->picture_path && cli_output_same_file(run->config_names[j], o->picture_path)) {
                cli_text_add(&run->msg, "--config and --picture name the same file '%s'",
                             cli_shown(o->picture_path).s);
                return EXIT_USAGE;
            }
            const struct cli_output_spec spec = {"pack3d", "--config", run->config_names[j], CLI_OUTPUT_ATOMIC,
                                                 first, NULL};
            status = cli_output_open(&run->configs[j], &spec, &run->msg);
        }
    }
    if (status == 0 && o->picture_path) {
        const struct cli_output_spec spec = {"pack3d", "--picture", o->picture_path, CLI_OUTPUT_ATOMIC,
                                             CLI_PNG_SIGNATURE, NULL};
        status = cli_output_open(&run->picture, &spec, &run->msg);
    }
    return status;
}

/* Each packing's --config file. */
static void write_configs(struct pack3d_run *run, FILE *const *streams) {
    const struct pack3d_outcome *out = &run->out;
    progress_stage(&run->progress, "writing the configurations");
    for (int j = 0; j < out->k; ++j) {
        const struct xyz_packing p = {&out->results[j], &out->protocol, out->max_collisions};
        xyz_write_body(streams[j], out->n, out->positions + 3 * (size_t)out->n * (size_t)j,
                       out->radii + (size_t)out->n * (size_t)j, out->species, &p);
    }
}

/* The picture of the first packing. 0, or EXIT_FAILED (memory). */
static int write_picture(struct pack3d_run *run, FILE *f) {
    progress_stage(&run->progress, "drawing the picture");
    const int size = CLI_PICTURE_SIZE;
    unsigned char *rgb = malloc(3 * (size_t)size * (size_t)size);
    if (!rgb) {
        cli_text_add(&run->msg, "--picture: out of memory");
        return EXIT_FAILED;
    }
    picture_draw(rgb, size, run->out.n, run->out.positions, run->out.radii, run->out.results[0].box);
    const int s = png_write_rgb(f, size, size, rgb);
    free(rgb);
    if (s == 0) return 0;
    cli_text_add(&run->msg, "--picture: out of memory");
    return EXIT_FAILED;
}

/* The files written and put in place. */
static int write_files(struct pack3d_run *run) {
    const struct pack3d_outcome *out = &run->out;
    int status = 0;
    if (run->configs) {
        FILE **streams = malloc((size_t)out->k * sizeof *streams);
        for (int j = 0; streams && j < out->k; ++j)
            if (!(streams[j] = cli_output_stream(&run->configs[j]))) {
                free(streams);
                streams = NULL;
            }
        if (!streams) {
            cli_text_add(&run->msg, "out of memory");
            return EXIT_FAILED;
        }
        write_configs(run, streams);
        free(streams);
        for (int j = 0; j < out->k; ++j) {
            const int s = cli_output_commit(&run->configs[j], &run->msg);
            if (s && !status) status = s;
            if (s) { /* said now: the other files are still put in place */
                cli_say(&run->msg);
                cli_text_clear(&run->msg);
            }
        }
    }
    if (run->picture.open) {
        FILE *f = cli_output_stream(&run->picture);
        const int s = f ? write_picture(run, f) : EXIT_FAILED;
        if (!f) cli_text_add(&run->msg, "out of memory");
        if (s) return s;
        const int c = cli_output_commit(&run->picture, &run->msg);
        if (c && !status) status = c;
    }
    return status;
}

/* ---- the run ---- */

static int compute(struct pack3d_run *run) {
    const struct cli_options *opt = run->opt;
    int status = build_distribution_read(opt, &run->d, &run->infos, &run->msg);
    if (status != 0) return status;
    run->watch = (struct watch){&run->progress, opt->pack3d.packings};
    progress_start(&run->progress);
    const int keep = opt->pack3d.config_path || opt->pack3d.picture_path;
    return pack3d_compute(run->d, opt, run->threads, keep, on_progress, &run->watch, &run->progress, &run->out,
                          &run->msg);
}

/* ---- the result ---- */

static void print_json(const struct pack3d_run *run) {
    const struct cli_options *opt = run->opt;
    const struct pack3d_outcome *out = &run->out;
    const rcp_pack3d_options *p = &out->protocol;
    printf("{\"phi_3d\": %s, \"phi_3d_sd\": %s, \"spheres\": %" PRId64 ", \"packings\": [", num17(out->mean).s,
           num17(out->sd).s, out->n);
    for (int j = 0; j < out->k; ++j) {
        const rcp_pack3d_result *r = &out->results[j];
        printf("%s{\"seed\": %" PRIu64 ", \"phi\": %s, \"box\": %s, \"collisions\": %" PRId64
               ", \"collisions_init\": %" PRId64 ", \"reduced_pressure\": %s, \"time\": %s, \"seconds\": %s, "
               "\"contacts\": %s, \"rattlers\": %" PRId64 ", \"q6\": %s, \"max_overlap\": %s, \"jammed\": %s, "
               "\"stop\": \"%s\", \"bytes\": %" PRId64 "}",
               j ? ", " : "", r->seed, num17(r->phi).s, num17(r->box).s, r->collisions, r->collisions_init,
               num17(r->reduced_pressure).s, num17(r->time).s, num17(r->seconds).s, num17(r->contacts).s,
               r->rattlers, num17(r->q6).s, num17(r->max_overlap).s, r->jammed ? "true" : "false",
               pack3d_stop_name(r->stop), r->bytes);
    }
    const double diff = out->rp.phi - out->mean;
    printf("], \"phi_rp\": %s, \"phi_rp_err\": %s, \"phi_rp_converged\": %s, \"phi_rp_n\": %lld, \"phi_rp_tol\": %s, "
           "\"rp_minus_3d\": %s, \"rp_minus_3d_err\": %s, \"error_kind\": {\"phi_rp_err\": \"numerical (RP limit)\", "
           "\"phi_3d_sd\": \"spread of the 3-D packings\", \"rp_minus_3d\": \"model (RP against this 3-D protocol)\"}, "
           "\"note\": ",
           num17(out->rp.phi).s, num17(out->rp.err).s, out->rp.converged ? "true" : "false", (long long)out->rp.n,
           num17(CLI_DEFAULT_TOL).s, num17(diff).s, num17(pack3d_difference_error(out)).s);
    json_string(stdout, note);
    printf(", \"protocol\": {\"spheres\": %" PRId64 ", \"phi_init\": %s, \"growth_rate\": %s, \"pressure_max\": %s, "
           "\"renorm_interval\": %s, \"skin\": %s, \"max_collisions\": %" PRId64 ", \"max_time\": %s, "
           "\"max_wall_seconds\": %s, \"seed\": %" PRIu64 ", \"packings\": %d, \"threads\": %d}, \"f\": %s, "
           "\"components\": ",
           out->n, num17(p->phi_init).s, num17(p->growth_rate).s, num17(p->pressure_max).s,
           num17(p->renorm_interval).s, num17(p->skin).s, out->max_collisions, num17(p->max_time).s,
           num17(p->max_wall_seconds).s, p->seed, out->k, out->threads, num17(RCPACK_GAP_FRACTION).s);
    json_components_counted(stdout, opt, run->infos, out->counts);
    printf(", \"species\": \"component\", \"warnings\": [");
    for (size_t i = 0; i < out->n_warnings; ++i) {
        if (i) printf(", ");
        json_string(stdout, out->warnings[i]);
    }
    printf("], \"config_files\": ");
    if (run->config_names) {
        printf("[");
        for (int j = 0; j < out->k; ++j) {
            if (j) printf(", ");
            json_string(stdout, run->config_names[j]);
        }
        printf("]");
    } else {
        printf("null");
    }
    printf(", \"picture_file\": ");
    json_string(stdout, opt->pack3d.picture_path);
    printf(", ");
    json_version(stdout);
    printf("}\n");
}

/* "0.6412 +- 0.0034", or all digits without a spread. */
static void print_value(double v, double err, const char *none) {
    if (isfinite(err) && err > 0.0) print_estimate(stdout, v, err);
    else printf("%.6f (%s)", v, none);
}

static void print_text(const struct pack3d_run *run) {
    const struct pack3d_outcome *out = &run->out;
    printf("phi_3D  = ");
    print_value(out->mean, out->sd, "one packing: no spread");
    printf("  (mean of %d packing%s of %" PRId64 " spheres%s)\n", out->k, out->k == 1 ? "" : "s", out->n,
           out->k > 1 ? ", +- their sample sd" : "");
    printf("phi_RP  = ");
    print_estimate(stdout, out->rp.phi, out->rp.err);
    printf("  (N -> infinity limit, from N up to %lld rods; f = %g)\n", (long long)out->rp.n, RCPACK_GAP_FRACTION);
    printf("RP - 3D = ");
    const double diff_err = pack3d_difference_error(out);
    if (isfinite(diff_err) && diff_err > 0.0) {
        print_estimate(stdout, out->rp.phi - out->mean, diff_err);
        printf("  (+-: the standard error of phi_3D's mean and phi_RP's error)\n");
    } else {
        printf("%.6f  (one packing: no error bar)\n", out->rp.phi - out->mean);
    }
    printf("%-7s %-20s %-18s %-11s %-16s %-8s %-10s %-8s %-10s %s\n", "packing", "seed", "phi", "collisions",
           "reduced_pressure", "seconds", "contacts_Z", "rattlers", "q6", "jammed");
    for (int j = 0; j < out->k; ++j) {
        const rcp_pack3d_result *r = &out->results[j];
        char jammed[32];
        snprintf(jammed, sizeof jammed, "%s", r->jammed ? "yes" : "no");
        if (!r->jammed) snprintf(jammed, sizeof jammed, "no (%s)", pack3d_stop_name(r->stop));
        printf("%-7d %-20" PRIu64 " %-18.15f %-11" PRId64 " %-16.4g %-8.2f %-10.4f %-8" PRId64 " %-10.4f %s\n", j + 1,
               r->seed, r->phi, r->collisions, r->reduced_pressure, r->seconds, r->contacts, r->rattlers, r->q6,
               jammed);
    }
    printf("note: %s\n", note);
}

/* The result on stdout; a limit not converged fails the run. */
static int report(struct pack3d_run *run) {
    if (run->opt->json) print_json(run);
    else print_text(run);
    const int status = flush_stdout();
    if (status != 0) return status;
    if (run->out.rp.converged) return 0;
    struct cli_options rp = *run->opt;
    rp.tol = CLI_DEFAULT_TOL;
    rp.have_n = 0;
    tol_not_reached(&rp, &run->out.rp, "phi_RP is the best estimate", &run->msg);
    return EXIT_FAILED;
}

int cmd_pack3d(const struct cli_options *opt) {
    struct pack3d_run run;
    memset(&run, 0, sizeof run);
    run.opt = opt;
    run.threads = opt->pack3d.threads > 0 ? opt->pack3d.threads : batch_cores();
    if (run.threads < 1) run.threads = 1;
    int status = open_files(&run);
    if (status == 0) status = compute(&run);
    if (status == 0) status = write_files(&run);
    progress_stop(&run.progress);
    if (status == 0) status = report(&run);
    if (!cli_text_empty(&run.msg)) cli_say(&run.msg);
    for (int j = 0; run.configs && j < opt->pack3d.packings; ++j) cli_output_discard(&run.configs[j]);
    cli_output_discard(&run.picture);
    for (int j = 0; run.config_names && j < opt->pack3d.packings; ++j) free(run.config_names[j]);
    free(run.config_names);
    free(run.configs);
    free(run.infos);
    pack3d_outcome_free(&run.out);
    rcp_dist_destroy(run.d);
    cli_text_free(&run.msg);
    return status;
}
