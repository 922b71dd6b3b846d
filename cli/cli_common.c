/* Shared pieces of the rcpack command line (see cli_common.h). */
#define _POSIX_C_SOURCE 200809L

#include "cli_common.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <math.h>
#include <stdarg.h>

/* ---- Progress line: a thread that, once a run has taken a second, shows
 * the current stage and the elapsed time on stderr (a terminal only). ---- */

static double seconds_since(const struct timespec *t0) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)(t.tv_sec - t0->tv_sec) + 1e-9 * (double)(t.tv_nsec - t0->tv_nsec);
}

static void *progress_main(void *arg) {
    struct progress *p = arg;
    pthread_mutex_lock(&p->lock);
    while (!p->done) {
        struct timespec until;
        clock_gettime(CLOCK_REALTIME, &until);
        until.tv_nsec += 250000000L;
        if (until.tv_nsec >= 1000000000L) {
            until.tv_sec += 1;
            until.tv_nsec -= 1000000000L;
        }
        pthread_cond_timedwait(&p->wake, &p->lock, &until);
        if (p->done) break;
        const double s = seconds_since(&p->start);
        if (s >= 1.0) {
            fprintf(stderr, "\rrcpack: %s ... %.1f s\033[K", p->stage, s);
            fflush(stderr);
            p->shown = 1;
        }
    }
    pthread_mutex_unlock(&p->lock);
    return NULL;
}

void progress_start(struct progress *p) {
    memset(p, 0, sizeof *p);
    p->stage = "starting";
    clock_gettime(CLOCK_MONOTONIC, &p->start);
    if (!isatty(STDERR_FILENO)) return;
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->wake, NULL);
    p->running = pthread_create(&p->thread, NULL, progress_main, p) == 0;
}

void progress_stage(struct progress *p, const char *stage) {
    if (!p->running) return;
    pthread_mutex_lock(&p->lock);
    p->stage = stage;
    pthread_mutex_unlock(&p->lock);
}

void progress_stop(struct progress *p) {
    if (!p->running) return;
    pthread_mutex_lock(&p->lock);
    p->done = 1;
    pthread_cond_signal(&p->wake);
    pthread_mutex_unlock(&p->lock);
    pthread_join(p->thread, NULL);
    if (p->shown) {
        fprintf(stderr, "\rrcpack: done in %.1f s\033[K\n", seconds_since(&p->start));
        fflush(stderr);
    }
    p->running = 0;
}

/* ---- Output ---- */

struct num num(double v) {
    struct num n;
    for (int digits = 15; digits <= 17; ++digits) {
        snprintf(n.s, sizeof n.s, "%.*g", digits, v);
        if (strtod(n.s, NULL) == v) break;
    }
    return n;
}

void json_string(FILE *out, const char *s) {
    if (!s) {
        fputs("null", out);
        return;
    }
    fputc('"', out);
    for (const unsigned char *p = (const unsigned char *)s; *p; ++p) {
        if (*p == '"' || *p == '\\')
            fprintf(out, "\\%c", *p);
        else if (*p < 0x20)
            fprintf(out, "\\u%04x", *p);
        else
            fputc(*p, out);
    }
    fputc('"', out);
}

/* A character as a JSON string ("."), or null for 0. */
static void json_mark(FILE *out, int mark) {
    if (mark > 0x20 && mark < 0x7f) {
        const char s[2] = {(char)mark, '\0'};
        json_string(out, s);
    } else {
        fputs("null", out);
    }
}

static const char *encoding_name(int encoding) {
    return encoding == RCP_TEXT_UTF16LE ? "utf-16le" : encoding == RCP_TEXT_UTF16BE ? "utf-16be" : "utf-8";
}

/* The version-2 fields of what a psd file read: ", \"lines_after\": ...". */
static void json_psd_info_v2(FILE *out, const rcp_psd_info *r) {
    fprintf(out, ", \"lines_after\": %lld, \"value_column\": %d, \"value_columns\": %d, \"value_name\": ",
            (long long)r->lines_after, r->value_column, r->value_columns);
    /* cut by the library to RCPACK_PSD_NAME_SIZE bytes: made valid UTF-8 */
    char name[RCPACK_PSD_NAME_SIZE + 4];
    char raw[RCPACK_PSD_NAME_SIZE + 1];
    memcpy(raw, r->value_name, RCPACK_PSD_NAME_SIZE);
    raw[RCPACK_PSD_NAME_SIZE] = '\0';
    json_string(out, raw[0] ? cli_printable(raw, name, sizeof name) : NULL);
    fprintf(out, ", \"horizontal\": %s, \"encoding\": \"%s\", \"decimal_mark\": ", r->horizontal ? "true" : "false",
            encoding_name(r->encoding));
    json_mark(out, r->decimal_mark);
    fputs(", \"thousands_mark\": ", out);
    json_mark(out, r->thousands_mark);
}

void json_components(FILE *out, const struct cli_options *opt, const rcp_psd_info *infos) {
    fputc('[', out);
    for (size_t i = 0; i < opt->n_components; ++i) {
        const struct cli_component *c = &opt->components[i];
        if (c->psd_path) {
            fprintf(out, "%s{\"kind\": \"psd\", \"file\": ", i ? ", " : "");
            json_string(out, c->psd_path);
            fprintf(out, ", \"volume\": %s", num(c->volume).s);
            if (infos) {
                const rcp_psd_info *r = &infos[i];
                fprintf(out,
                        ", \"read\": {\"format\": \"%s\", \"rows\": %lld, \"unit\": \"%s\", \"size_min\": %s, "
                        "\"size_max\": %s, \"value_sum\": %s, \"full_scale\": %s",
                        rcp_psd_kind_name(r->kind), (long long)r->rows, rcp_unit_name(r->unit), num(r->size_min).s,
                        num(r->size_max).s, num(r->value_sum).s, num(r->full_scale).s);
                json_psd_info_v2(out, r);
                fputc('}', out);
            }
            fputc('}', out);
            continue;
        }
        fprintf(out, "%s{\"kind\": \"%s\", \"d43\": %s, \"sigma\": %s, \"volume\": %s}", i ? ", " : "",
                c->mono ? "mono" : "lognormal", num(c->d43).s, num(c->sigma).s, num(c->volume).s);
    }
    fputc(']', out);
}

void json_version(FILE *out) {
    int a = 0, b = 0, c = 0;
    rcp_version(&a, &b, &c);
    fprintf(out, "\"library_version\": \"%d.%d.%d\"", a, b, c);
}

int flush_stdout(void) {
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "rcpack: writing to stdout failed: %s\n", strerror(errno));
        return EXIT_FAILED;
    }
    return 0;
}

int phi_failed(int s, const char *what, int64_t n, int otherwise) {
    if (s == RCP_EEMPTY) {
        fprintf(stderr, "rcpack: --lognormal/--mono: %s (every VOLUME is 0)\n", rcp_strerror(s));
        return EXIT_USAGE;
    }
    fprintf(stderr, "rcpack: %s with -n %lld: %s\n", what, (long long)n, rcp_strerror(s));
    return otherwise;
}

int exit_status_of(int s) {
    return s == RCP_ERANGE || s == RCP_EINVAL || s == RCP_EEMPTY || s == RCP_EN_RANGE ? EXIT_USAGE : EXIT_FAILED;
}

const char *component_option(const struct cli_component *c) {
    return c->psd_path ? "--psd" : c->from_range ? "--range" : c->mono ? "--mono" : "--lognormal";
}

const char *component_name(const struct cli_component *c, char *buf, size_t size) {
    char shown[CLI_SHOWN_SIZE];
    if (c->batch_index > 0)
        snprintf(buf, size, "components[%d] (%s)", c->batch_index - 1,
                 c->psd_path ? "psd" : c->mono ? "mono" : "lognormal");
    else
        snprintf(buf, size, "%s '%s'", component_option(c),
                 cli_printable(c->psd_path ? c->psd_path : c->text, shown, sizeof shown));
    return buf;
}

void cli_psd_options(const struct cli_component *c, rcp_psd_options *po) {
    memset(po, 0, sizeof *po);
    po->struct_size = sizeof *po;
    po->format = c->psd_format;
    po->unit = c->psd_unit;
    po->column = c->psd_column;
    po->decimal_mark = c->psd_decimal;
    po->column_name = c->psd_column_name;
}

/* A psd component: read and add through the library's reader. 0 on
 * success, else the exit status with a one-line message in msg. */
static int add_psd(rcp_dist *d, const struct cli_component *c, rcp_psd_info *info, char msg[CLI_MESSAGE_SIZE]) {
    char shown[CLI_SHOWN_SIZE];
    cli_printable(c->psd_path, shown, sizeof shown);
    if (c->psd_split && access(c->text, F_OK) == 0) {
        char whole[CLI_SHOWN_SIZE];
        snprintf(msg, CLI_MESSAGE_SIZE, "--psd '%s': is the file '%s' (write '%s,1'), or '%s' with VOLUME %.40s?",
                 cli_printable(c->text, whole, sizeof whole), whole, whole, shown, strrchr(c->text, ',') + 1);
        return EXIT_USAGE;
    }
    info->struct_size = sizeof *info;
    rcp_psd_options po;
    cli_psd_options(c, &po);
    const int s = rcp_dist_add_psd_file_opt(d, c->psd_path, &po, c->volume, info);
    if (s == RCP_SUCCESS) return 0;
    char text[RCPACK_PSD_MESSAGE_SIZE + 8], name[CLI_SHOWN_SIZE + 32];
    cli_printable(info->message, text, sizeof text);
    if (c->batch_index > 0)
        snprintf(msg, CLI_MESSAGE_SIZE, "%s '%s': %s", component_name(c, name, sizeof name), shown, text);
    else
        snprintf(msg, CLI_MESSAGE_SIZE, "--psd '%s': %s", shown, text);
    return s == RCP_ENOMEM ? EXIT_FAILED : EXIT_USAGE;
}

int build_distribution_msg(const struct cli_options *opt, rcp_dist **out, rcp_psd_info *infos,
                           char msg[CLI_MESSAGE_SIZE]) {
    rcp_dist *d = NULL;
    msg[0] = '\0';
    int s = rcp_dist_create(&d);
    if (s != RCP_SUCCESS) {
        snprintf(msg, CLI_MESSAGE_SIZE, "%s", rcp_strerror(s));
        return EXIT_FAILED;
    }
    /* A psd in stated units mixed with one whose unit is unknown: the
     * numbers of the second could be in any unit. Known only after reading,
     * so checked after all are read. */
    int unit_known = -1, unit_unknown = -1;
    for (size_t i = 0; i < opt->n_components; ++i) {
        const struct cli_component *c = &opt->components[i];
        if (c->psd_path) {
            rcp_psd_info scratch;
            rcp_psd_info *info = infos ? &infos[i] : &scratch;
            const int status = add_psd(d, c, info, msg);
            if (status != 0) {
                rcp_dist_destroy(d);
                return status;
            }
            if (info->unit == RCP_UNIT_NONE) unit_unknown = (int)i;
            else unit_known = (int)i;
            continue;
        }
        s = rcp_dist_add_lognormal(d, c->d43, c->sigma, c->volume);
        if (s != RCP_SUCCESS) {
            char name[CLI_SHOWN_SIZE + 32];
            snprintf(msg, CLI_MESSAGE_SIZE, "%s: %s%s", component_name(c, name, sizeof name), rcp_strerror(s),
                     s == RCP_ERANGE ? " (sigma <= 6, d43 ratios <= 1e12)" : "");
            rcp_dist_destroy(d);
            return exit_status_of(s);
        }
    }
    if (unit_known >= 0 && unit_unknown >= 0) {
        char a[CLI_SHOWN_SIZE], b[CLI_SHOWN_SIZE];
        const struct cli_component *u = &opt->components[unit_unknown];
        if (u->batch_index > 0)
            snprintf(msg, CLI_MESSAGE_SIZE,
                     "components[%d] (psd '%s') names no unit, but components[%d] (psd '%s') does: give the "
                     "unit of the first with its \"unit\" field",
                     unit_unknown, cli_printable(u->psd_path, a, sizeof a), unit_known,
                     cli_printable(opt->components[unit_known].psd_path, b, sizeof b));
        else
            snprintf(msg, CLI_MESSAGE_SIZE,
                     "--psd '%s' names no unit, but --psd '%s' does: give the unit of the first with "
                     "--psd-unit UNIT before it",
                     cli_printable(u->psd_path, a, sizeof a),
                     cli_printable(opt->components[unit_known].psd_path, b, sizeof b));
        rcp_dist_destroy(d);
        return EXIT_USAGE;
    }
    *out = d;
    return 0;
}

int build_distribution(const struct cli_options *opt, rcp_dist **out, rcp_psd_info *infos) {
    char msg[CLI_MESSAGE_SIZE];
    const int status = build_distribution_msg(opt, out, infos, msg);
    if (status != 0) fprintf(stderr, "rcpack: %s\n", msg);
    return status;
}

/* ---- phi: fixed N or the limit ---- */

double cli_now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void add_warning(struct phi_result *r, int quiet, const char *fmt, ...) {
    if (r->n_warnings == CLI_MAX_WARNINGS) return;
    va_list ap;
    va_start(ap, fmt);
    cli_vformat(r->warnings[r->n_warnings], CLI_WARNING_SIZE, fmt, ap);
    va_end(ap);
    if (!quiet) fprintf(stderr, "rcpack: warning: %s\n", r->warnings[r->n_warnings]);
    ++r->n_warnings;
}

/* At fixed N: each component with at least 1e-3 of the volume and fewer
 * than 100 rods, named with the N that would give it 100. */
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
            char need[64];
            if (fine[i] > 0)
                snprintf(need, sizeof need, "N >= %.0f", ceil(CLI_RESOLVED_RODS * (double)RCPACK_MAX_RODS / (double)fine[i]));
            else
                snprintf(need, sizeof need, "N > %.2g", (double)RCPACK_MAX_RODS * CLI_RESOLVED_RODS);
            char name[CLI_SHOWN_SIZE + 32];
            add_warning(r, opt->quiet,
                        "component %zu (%s, %.3g of the volume) gets %lld of the %lld rods, fewer than %d: phi is "
                        "under-resolved; %s would resolve it, or leave out -n for the N -> infinity limit",
                        i + 1, component_name(c, name, sizeof name), c->volume / vsum,
                        (long long)counts[i], (long long)opt->n, CLI_RESOLVED_RODS, need);
        }
    }
    free(counts);
}

int compute_phi(const rcp_dist *d, const struct cli_options *opt, struct progress *progress, double *rods,
                struct phi_result *r) {
    memset(r, 0, sizeof *r);
    const double t0 = cli_now();
    int s;
    if (opt->tol > 0.0) {
        r->limit = 1;
        progress_stage(progress, "extrapolating phi to N -> infinity");
        if ((s = rcp_phi_converged_plan(d, opt->n, &r->n_start, &r->n_first_error, &r->n_cap)) == RCP_SUCCESS)
            s = rcp_phi_converged(d, opt->tol, opt->n, &r->phi, &r->err, &r->n);
        r->converged = s == RCP_SUCCESS;
        if (s == RCP_ENOTCONV) s = RCP_SUCCESS;
    } else {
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
    }
    r->seconds = cli_now() - t0;
    return s;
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

void tol_not_reached_text(const struct cli_options *opt, const struct phi_result *r, const char *printed, char *out,
                          size_t size) {
    /* The N that would reach tol: with an error bar, as if the error fell like
     * N^-0.5 (the slowest convergence seen, sigma = 3), so at most about
     * this; without one, the first rung that has an error bar. */
    double need = isinf(r->err) ? (double)r->n_first_error : (double)r->n * (r->err / opt->tol) * (r->err / opt->tol);
    if (need < (double)r->n_first_error) need = (double)r->n_first_error;
    int64_t lwork = 0;
    const double bytes = need <= (double)RCPACK_MAX_RODS && rcp_workspace_size((int64_t)need, &lwork) == RCP_SUCCESS
                             ? 8.0 * (double)lwork
                             : 5.0 * need;
    const double seconds = r->n > 0 ? r->seconds * need / (double)r->n : 0.0;
    char when[64] = ""; /* no time without a timed run: batch rows are the same bytes every run */
    if (r->seconds > 0.0) snprintf(when, sizeof when, ", about %.0f s at this run's speed", seconds);
    const int batch = opt->quiet;
    snprintf(out, size,
             "%s %g: not reached with N up to %lld (%s; error estimate %.2g); reaching it would take %sN = "
             "%.2g rods (%.2g GB of memory%s)%s; %s",
             batch ? "tol" : "--tol", opt->tol, (long long)r->n_cap,
             opt->have_n ? (batch ? "the n given" : "the -n given") : "the automatic cap", r->err,
             isinf(r->err) ? "" : "at most about ", need, bytes / 1e9, when,
             need > (double)RCPACK_MAX_RODS ? ", beyond RCPACK_MAX_RODS"
             : batch                        ? ": raise the cap with n"
                                            : ": raise the cap with -n",
             printed);
}

void tol_not_reached(const struct cli_options *opt, const struct phi_result *r, const char *printed) {
    char text[CLI_MESSAGE_SIZE];
    tol_not_reached_text(opt, r, printed, text, sizeof text);
    fprintf(stderr, "rcpack: %s\n", text);
}

void json_warnings(FILE *out, const struct phi_result *r) {
    fputs("\"warnings\": [", out);
    for (int i = 0; i < r->n_warnings; ++i) {
        if (i) fputs(", ", out);
        json_string(out, r->warnings[i]);
    }
    fputc(']', out);
}
