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

/* Seconds on the monotonic clock. */
double cli_now(void);

/* The shortest "%.Ng" that reads back as v (v finite): 0.7654, not
 * 0.76539999999999997. */
struct num {
    char s[32];
};
struct num num(double v);

/* A JSON string, or null for NULL. */
void json_string(FILE *out, const char *s);
/* "[{...}, ...]": the components as parsed (kind, sizes, volume), and for
 * each --psd what was read (infos: one per component, or NULL). */
void json_components(FILE *out, const struct cli_options *opt, const rcp_psd_info *infos);
/* "\"library_version\": \"a.b.c\"" */
void json_version(FILE *out);

/* Room for a path shown in a message (cli_printable of cli_text.h). */
#define CLI_SHOWN_SIZE 208

/* The option a component came from: "--lognormal", "--mono" or "--psd". */
const char *component_option(const struct cli_component *c);
/* A component for a message, into buf: "--lognormal '1,0.3,0.5'" (the
 * command line), or "components[2] (psd)" (a batch job). Returns buf. */
const char *component_name(const struct cli_component *c, char *buf, size_t size);

/* The reader's options of a psd component (format, unit, value column,
 * decimal mark), into *po. */
void cli_psd_options(const struct cli_component *c, rcp_psd_options *po);

/* Room for a one-line message about a job or a component. */
#define CLI_MESSAGE_SIZE 1024

/* A distribution of the parsed components (--psd files read here, by
 * rcp_dist_add_psd_file_opt; infos, if not NULL, has one entry per component
 * and receives what each --psd read). Returns 0 with *out set (destroy with
 * rcp_dist_destroy), or an exit status after a message on stderr naming
 * the component. */
int build_distribution(const struct cli_options *opt, rcp_dist **out, rcp_psd_info *infos);
/* The same, with the message in msg instead of on stderr (batch jobs). */
int build_distribution_msg(const struct cli_options *opt, rcp_dist **out, rcp_psd_info *infos,
                           char msg[CLI_MESSAGE_SIZE]);

/* phi of a distribution as the options ask: the N -> infinity limit
 * (opt->tol > 0, opt->n the cap or RCPACK_N_AUTO) or phi at fixed N =
 * opt->n, with a warning on stderr (and in warnings[]) for each component
 * of at least CLI_RESOLVED_VOLUME of the volume that gets fewer than
 * CLI_RESOLVED_RODS rods (on stderr unless opt->quiet). */
#define CLI_RESOLVED_VOLUME 1e-3
#define CLI_RESOLVED_RODS 100
#define CLI_MAX_WARNINGS 64
#define CLI_WARNING_SIZE 320
struct phi_result {
    double phi, err;   /* err: the limit's error bar (+inf: none); 0 at fixed N */
    int64_t n;         /* fixed N, or the largest N the ladder used */
    int64_t n_start, n_first_error, n_cap; /* the limit's ladder (rcp_phi_converged_plan) */
    int limit, converged;
    double seconds;    /* wall time of the computation */
    int n_warnings;
    char warnings[CLI_MAX_WARNINGS][CLI_WARNING_SIZE];
};
/* rods: NULL, or at fixed N room for opt->n rods, which are then computed
 * and packed (rcp_rods, rcp_pack) and kept. Returns the library status
 * (RCP_ENOTCONV is success with converged = 0). */
int compute_phi(const rcp_dist *d, const struct cli_options *opt, struct progress *progress, double *rods,
                struct phi_result *r);

/* "0.80138 +- 0.000031": phi to the digits its error bar supports. */
void print_estimate(FILE *out, double phi, double err);

/* "\"warnings\": [...]" */
void json_warnings(FILE *out, const struct phi_result *r);

/* The exit status for a library status: 2 for what the arguments caused. */
int exit_status_of(int rcp_status);

/* Flushes stdout: 0, or EXIT_FAILED after a message if writing failed. */
int flush_stdout(void);

/* phi_RP (of what: "phi", "phi_max") failed with status s at -n n: the
 * message, and the exit status: EXIT_USAGE for an empty distribution (every
 * VOLUME 0), else otherwise. */
int phi_failed(int s, const char *what, int64_t n, int otherwise);

/* The tolerance was not reached: which N, how much memory and roughly how
 * long reaching it would take; printed: what stdout shows instead. */
void tol_not_reached(const struct cli_options *opt, const struct phi_result *r, const char *printed);
/* Its text (without "rcpack: "), into out. */
void tol_not_reached_text(const struct cli_options *opt, const struct phi_result *r, const char *printed, char *out,
                          size_t size);

#endif
