/* rcpack: the command line of librcpack. Uses only include/rcpack.h; the
 * argument parsing is cli_args.c. */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli_args.h"
#include "psd_file.h"
#include "rcpack.h"

enum { EXIT_FAILED = 1, EXIT_USAGE = 2 };

/* ---- Progress line: a thread that, once a run has taken a second, shows
 * the current stage and the elapsed time on stderr (a terminal only). ---- */

struct progress {
    pthread_t thread;
    pthread_mutex_t lock;
    pthread_cond_t wake;
    int running, done, shown;
    const char *stage;
    struct timespec start;
};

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

static void progress_start(struct progress *p) {
    memset(p, 0, sizeof *p);
    p->stage = "starting";
    clock_gettime(CLOCK_MONOTONIC, &p->start);
    if (!isatty(STDERR_FILENO)) return;
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->wake, NULL);
    p->running = pthread_create(&p->thread, NULL, progress_main, p) == 0;
}

static void progress_stage(struct progress *p, const char *stage) {
    if (!p->running) return;
    pthread_mutex_lock(&p->lock);
    p->stage = stage;
    pthread_mutex_unlock(&p->lock);
}

static void progress_stop(struct progress *p) {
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

/* The shortest "%.Ng" that reads back as v (v finite): 0.7654, not
 * 0.76539999999999997. */
struct num {
    char s[32];
};

static struct num num(double v) {
    struct num n;
    for (int digits = 15; digits <= 17; ++digits) {
        snprintf(n.s, sizeof n.s, "%.*g", digits, v);
        if (strtod(n.s, NULL) == v) break;
    }
    return n;
}

static void json_string(FILE *out, const char *s) {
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

struct output_file {
    const char *option, *path;
    FILE *fp;
};

/* Opens the file and writes its first line at once, so that a file that
 * cannot be written (a directory, /dev/full, /proc/version) is reported as a
 * bad argument before any computation. */
static int open_output(struct output_file *f, const char *option, const char *path, const char *first_line,
                       int64_t n) {
    f->option = option;
    f->path = path;
    f->fp = NULL;
    if (!path) return 1;
    f->fp = fopen(path, "w");
    if (!f->fp) {
        fprintf(stderr, "rcpack: %s '%s': cannot open for writing: %s\n", option, path, strerror(errno));
        return 0;
    }
    errno = 0;
    if (fprintf(f->fp, first_line, (long long)n) < 0 || fflush(f->fp) != 0) {
        const int e = errno;
        fclose(f->fp);
        f->fp = NULL;
        remove(path);
        fprintf(stderr, "rcpack: %s '%s': cannot write: %s\n", option, path, strerror(e ? e : EIO));
        return 0;
    }
    return 1;
}

/* Closes; on failure (or if discard) removes the file. */
static int close_output(struct output_file *f, int discard) {
    if (!f->fp) return 1;
    int ok = !ferror(f->fp);
    ok = (fclose(f->fp) == 0) && ok;
    f->fp = NULL;
    if (!ok && !discard) fprintf(stderr, "rcpack: %s '%s': write failed: %s\n", f->option, f->path, strerror(errno));
    if (!ok || discard) remove(f->path);
    return ok;
}

static const char *component_option(const struct cli_component *c) {
    return c->psd_path ? "--psd" : c->mono ? "--mono" : "--lognormal";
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
    fprintf(stderr, "rcpack: --psd '%s': %s\n", c->psd_path, rcp_strerror(s));
    return s == RCP_ENOMEM ? EXIT_FAILED : EXIT_USAGE;
}

int main(int argc, char **argv) {
    struct cli_options opt;
    char err[CLI_ERROR_SIZE];
    if (cli_parse(argc, argv, &opt, err) != 0) {
        fprintf(stderr, "rcpack: %s\n", err);
        return EXIT_USAGE;
    }
    if (opt.action == CLI_HELP) {
        fputs(cli_usage, stdout);
        cli_free(&opt);
        return 0;
    }
    if (opt.action == CLI_VERSION) {
        int a = 0, b = 0, c = 0;
        rcp_version(&a, &b, &c);
        printf("rcpack %d.%d.%d\n", a, b, c);
        cli_free(&opt);
        return 0;
    }

    int status = EXIT_FAILED;
    rcp_dist *d = NULL;
    double *rods = NULL, *left = NULL;
    struct output_file rods_file = {0}, positions_file = {0};
    struct progress progress;
    progress.running = 0;
    int s;

    /* Unwritable files are bad arguments: found before any computation. */
    if (!open_output(&rods_file, "--rods", opt.rods_path, "# rcpack rods (Eq. 24): N = %lld, longest first\n",
                     opt.n) ||
        !open_output(&positions_file, "--positions", opt.positions_path,
                     "# rcpack positions: N = %lld rods, longest first (the order of --rods)\n", opt.n)) {
        status = EXIT_USAGE;
        goto done;
    }
    if ((s = rcp_dist_create(&d)) != RCP_SUCCESS) {
        fprintf(stderr, "rcpack: %s\n", rcp_strerror(s));
        goto done;
    }
    for (size_t i = 0; i < opt.n_components; ++i) {
        const struct cli_component *c = &opt.components[i];
        if (c->psd_path) {
            if ((status = add_psd(d, c)) != 0) goto done;
            status = EXIT_FAILED;
            continue;
        }
        s = rcp_dist_add_lognormal(d, c->d43, c->sigma, c->volume);
        if (s != RCP_SUCCESS) {
            fprintf(stderr, "rcpack: %s '%s': %s%s\n", component_option(c), c->text, rcp_strerror(s),
                    s == RCP_ERANGE ? " (sigma <= 6, d43 ratios <= 1e12)" : "");
            status = s == RCP_ERANGE || s == RCP_EINVAL ? EXIT_USAGE : EXIT_FAILED;
            goto done;
        }
    }

    progress_start(&progress);
    const int need_rods = opt.rods_path || opt.positions_path;
    double phi = 0.0, line_length = 0.0;
    if (need_rods) {
        rods = malloc((size_t)opt.n * sizeof *rods);
        if (opt.positions_path) left = malloc((size_t)opt.n * sizeof *left);
        if (!rods || (opt.positions_path && !left)) {
            progress_stop(&progress);
            fprintf(stderr, "rcpack: -n %lld: out of memory for the rods\n", (long long)opt.n);
            goto done;
        }
        progress_stage(&progress, "computing the rods");
        s = rcp_rods(d, opt.n, rods);
        if (s == RCP_SUCCESS) {
            progress_stage(&progress, "packing");
            s = rcp_pack(opt.n, rods, RCPACK_GAP_FRACTION, &phi);
        }
        if (s == RCP_SUCCESS && opt.positions_path) {
            double phi_positions;
            progress_stage(&progress, "placing the rods");
            s = rcp_pack_positions(opt.n, rods, RCPACK_GAP_FRACTION, left, &line_length, &phi_positions);
        }
    } else {
        progress_stage(&progress, "computing phi");
        s = rcp_phi(d, opt.n, &phi);
    }
    if (s != RCP_SUCCESS) {
        progress_stop(&progress);
        if (s == RCP_EEMPTY) {
            fprintf(stderr, "rcpack: --lognormal/--mono: %s (every VOLUME is 0)\n", rcp_strerror(s));
            status = EXIT_USAGE;
        } else {
            fprintf(stderr, "rcpack: phi with -n %lld: %s\n", (long long)opt.n, rcp_strerror(s));
        }
        goto done;
    }

    if (rods_file.fp) {
        progress_stage(&progress, "writing the rods");
        for (int64_t i = 0; i < opt.n; ++i) fprintf(rods_file.fp, "%s\n", num(rods[i]).s);
    }
    if (positions_file.fp) {
        progress_stage(&progress, "writing the positions");
        FILE *f = positions_file.fp;
        fprintf(f, "# f %s\n# phi %s\n# line_length %s\n", num(RCPACK_GAP_FRACTION).s, num(phi).s,
                num(line_length).s);
        fprintf(f, "# left_end length   (per rod; the periodic line is [0, line_length))\n");
        for (int64_t i = 0; i < opt.n; ++i) fprintf(f, "%s %s\n", num(left[i]).s, num(rods[i]).s);
    }
    progress_stop(&progress);
    const int files_ok = close_output(&rods_file, 0) & close_output(&positions_file, 0);
    if (!files_ok) goto done;

    if (opt.json) {
        printf("{\"phi\": %s, \"n\": %lld, \"f\": %s, \"components\": [", num(phi).s, (long long)opt.n,
               num(RCPACK_GAP_FRACTION).s);
        for (size_t i = 0; i < opt.n_components; ++i) {
            const struct cli_component *c = &opt.components[i];
            if (c->psd_path) {
                printf("%s{\"kind\": \"psd\", \"file\": ", i ? ", " : "");
                json_string(stdout, c->psd_path);
                printf(", \"volume\": %s}", num(c->volume).s);
                continue;
            }
            printf("%s{\"kind\": \"%s\", \"d43\": %s, \"sigma\": %s, \"volume\": %s}", i ? ", " : "",
                   c->mono ? "mono" : "lognormal", num(c->d43).s, num(c->sigma).s, num(c->volume).s);
        }
        printf("], \"rods_file\": ");
        json_string(stdout, opt.rods_path);
        printf(", \"positions_file\": ");
        json_string(stdout, opt.positions_path);
        if (opt.positions_path) printf(", \"line_length\": %s", num(line_length).s);
        int a = 0, b = 0, c = 0;
        rcp_version(&a, &b, &c);
        printf(", \"library_version\": \"%d.%d.%d\"}\n", a, b, c);
    } else {
        printf("phi = %.12f  (N = %lld rods, f = %g)\n", phi, (long long)opt.n, RCPACK_GAP_FRACTION);
    }
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "rcpack: writing to stdout failed: %s\n", strerror(errno));
        goto done;
    }
    status = 0;

done:
    progress_stop(&progress);
    close_output(&rods_file, status != 0);
    close_output(&positions_file, status != 0);
    free(rods);
    free(left);
    rcp_dist_destroy(d);
    cli_free(&opt);
    return status;
}
