/* Shared pieces of the rcpack command line (see cli_common.h). */
#define _POSIX_C_SOURCE 200809L

#include "cli_common.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "psd_file.h"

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

void json_components(FILE *out, const struct cli_options *opt) {
    fputc('[', out);
    for (size_t i = 0; i < opt->n_components; ++i) {
        const struct cli_component *c = &opt->components[i];
        if (c->psd_path) {
            fprintf(out, "%s{\"kind\": \"psd\", \"file\": ", i ? ", " : "");
            json_string(out, c->psd_path);
            fprintf(out, ", \"volume\": %s}", num(c->volume).s);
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

void tol_not_reached(double tol, int64_t n, double err, const char *printed) {
    fprintf(stderr, "rcpack: --tol %g: not reached with N up to -n %lld (error estimate %.2g); %s\n", tol,
            (long long)n, err, printed);
}

int exit_status_of(int s) {
    return s == RCP_ERANGE || s == RCP_EINVAL || s == RCP_EEMPTY || s == RCP_EN_RANGE ? EXIT_USAGE : EXIT_FAILED;
}

const char *component_option(const struct cli_component *c) {
    return c->psd_path ? "--psd" : c->from_range ? "--range" : c->mono ? "--mono" : "--lognormal";
}

/* --psd FILE: read and add (issue 8). 0 on success, else the exit status. */
static int add_psd(rcp_dist *d, const struct cli_component *c) {
    struct psd_data data;
    char err[PSD_ERROR_SIZE];
    if (psd_read(c->psd_path, &data, err) != 0) {
        fprintf(stderr, "rcpack: --psd: %s\n", err);
        return EXIT_USAGE;
    }
    const int s = psd_add(d, &data, c->volume);
    psd_free(&data);
    if (s == RCP_SUCCESS) return 0;
    char shown[CLI_SHOWN_SIZE];
    fprintf(stderr, "rcpack: --psd '%s': %s\n", cli_printable(c->psd_path, shown, sizeof shown), rcp_strerror(s));
    return s == RCP_ENOMEM ? EXIT_FAILED : EXIT_USAGE;
}

int build_distribution(const struct cli_options *opt, rcp_dist **out) {
    rcp_dist *d = NULL;
    int s = rcp_dist_create(&d);
    if (s != RCP_SUCCESS) {
        fprintf(stderr, "rcpack: %s\n", rcp_strerror(s));
        return EXIT_FAILED;
    }
    for (size_t i = 0; i < opt->n_components; ++i) {
        const struct cli_component *c = &opt->components[i];
        if (c->psd_path) {
            const int status = add_psd(d, c);
            if (status != 0) {
                rcp_dist_destroy(d);
                return status;
            }
            continue;
        }
        s = rcp_dist_add_lognormal(d, c->d43, c->sigma, c->volume);
        if (s != RCP_SUCCESS) {
            fprintf(stderr, "rcpack: %s '%s': %s%s\n", component_option(c), c->text, rcp_strerror(s),
                    s == RCP_ERANGE ? " (sigma <= 6, d43 ratios <= 1e12)" : "");
            rcp_dist_destroy(d);
            return exit_status_of(s);
        }
    }
    *out = d;
    return 0;
}
