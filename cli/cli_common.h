/* What the commands of the rcpack command line share (cli_common.c): exit
 * statuses, the progress line, number and JSON output, and building a
 * distribution from the parsed components. C11 + POSIX threads; only
 * include/rcpack.h of the library. */
#ifndef RCPACK_CLI_COMMON_H
#define RCPACK_CLI_COMMON_H

#include <pthread.h>
#include <stdio.h>
#include <time.h>

#include "cli_args.h"
#include "cli_text.h"
#include "rcpack.h"

enum { EXIT_FAILED = 1, EXIT_USAGE = 2 };

/* Progress line: a thread that, once a run has taken a second, shows the
 * current stage and the elapsed time on stderr (a terminal only). */
struct progress {
    pthread_t thread;
    pthread_mutex_t lock;
    pthread_cond_t wake;
    int running, done, shown;
    const char *stage;
    struct timespec start;
};
void progress_start(struct progress *p);
void progress_stage(struct progress *p, const char *stage); /* stage: a string literal */
void progress_stop(struct progress *p);                     /* idempotent */

/* The shortest "%.Ng" that reads back as v (v finite): 0.7654, not
 * 0.76539999999999997. */
struct num {
    char s[32];
};
struct num num(double v);

/* A JSON string, or null for NULL. */
void json_string(FILE *out, const char *s);
/* "[{...}, ...]": the components as parsed (kind, sizes, volume). */
void json_components(FILE *out, const struct cli_options *opt);
/* "\"library_version\": \"a.b.c\"" */
void json_version(FILE *out);

/* Room for a path shown in a message (cli_printable of cli_text.h). */
#define CLI_SHOWN_SIZE 208

/* The option a component came from: "--lognormal", "--mono" or "--psd". */
const char *component_option(const struct cli_component *c);

/* A distribution of the parsed components (--psd files read here). Returns
 * 0 with *out set (destroy with rcp_dist_destroy), or an exit status after
 * a message on stderr naming the component. */
int build_distribution(const struct cli_options *opt, rcp_dist **out);

/* The exit status for a library status: 2 for what the arguments caused. */
int exit_status_of(int rcp_status);

/* Flushes stdout: 0, or EXIT_FAILED after a message if writing failed. */
int flush_stdout(void);

/* phi_RP (of what: "phi", "phi_max") failed with status s at -n n: the
 * message, and the exit status: EXIT_USAGE for an empty distribution (every
 * VOLUME 0), else otherwise. */
int phi_failed(int s, const char *what, int64_t n, int otherwise);

/* --tol not reached within -n n (error estimate err); printed: what stdout
 * shows instead. */
void tol_not_reached(double tol, int64_t n, double err, const char *printed);

#endif
