/* What the commands of the rcpack command line share, each piece in its
 * own file: the progress line (cli_progress.c), numbers and JSON
 * (cli_json.c), a distribution from the parsed components and the words
 * that name them (cli_dist.c), and phi and the optimizer run with their
 * failures in the caller's words (cli_compute.c). C11 + POSIX threads;
 * only include/rcpack.h of the library. */
#ifndef RCPACK_CLI_COMMON_H
#define RCPACK_CLI_COMMON_H

#include <pthread.h>
#include <stdio.h>
#include <time.h>

#include "cli_args.h"
#include "cli_text.h"
#include "rcpack.h"

enum { EXIT_FAILED = 1, EXIT_USAGE = 2 };

/* ---- cli_progress.c ---- */

/* Progress line: a thread that, once a run has taken a second, shows the
 * current stage and the elapsed time on stderr (a terminal only). A zeroed
 * struct is one never started (progress_stage and progress_stop: no-ops). */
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

/* ---- cli_json.c ---- */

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

/* ---- cli_dist.c ---- */

/* A component for a message: "--lognormal '1,0.3,0.5'" (the command line),
 * or "components[2] (psd)" (a batch job). */
void cli_text_add_component(struct cli_text *t, const struct cli_component *c);

/* The reader's options of a psd component (format, unit, value column,
 * decimal mark), into *po. */
void cli_psd_options(const struct cli_component *c, rcp_psd_options *po);

/* A distribution of the parsed components (psd files read here, by
 * rcp_dist_add_psd_file_opt; infos, if not NULL, has one entry per
 * component and receives what each psd file read). Returns 0 with *out set
 * (destroy with rcp_dist_destroy), or an exit status with a one-line
 * message naming the component in msg, in the words of opt->words. */
int build_distribution(const struct cli_options *opt, rcp_dist **out, rcp_psd_info *infos, struct cli_text *msg);

/* The exit status for a library status: 2 for what the arguments caused. */
int exit_status_of(int rcp_status);

/* ---- cli_compute.c ---- */

/* phi of a distribution as the options ask: the N -> infinity limit
 * (opt->tol > 0, opt->n the cap or RCPACK_N_AUTO) or phi at fixed N =
 * opt->n, with a warning for each component of at least CLI_RESOLVED_VOLUME
 * of the volume that gets fewer than CLI_RESOLVED_RODS rods (also on stderr
 * unless opt->quiet). */
#define CLI_RESOLVED_VOLUME 1e-3
#define CLI_RESOLVED_RODS 100
struct phi_result {
    double phi, err;   /* err: the limit's error bar (+inf: none); 0 at fixed N */
    int64_t n;         /* fixed N, or the largest N the ladder used */
    int64_t n_start, n_first_error, n_cap; /* the limit's ladder (rcp_phi_converged_plan) */
    int limit, converged;
    double seconds;    /* wall time of the computation */
    size_t n_warnings;
    char **warnings;   /* malloc'd, each malloc'd: free with phi_result_free */
};
/* rods: NULL, or at fixed N room for opt->n rods, which are then computed
 * and packed (rcp_rods, rcp_pack) and kept. Returns the library status
 * (RCP_ENOTCONV is success with converged = 0); free r with phi_result_free. */
int compute_phi(const rcp_dist *d, const struct cli_options *opt, struct progress *progress, double *rods,
                struct phi_result *r);
void phi_result_free(struct phi_result *r);

/* phi (of what: "phi", "phi_max") failed with library status s: the
 * message, in the words of opt->words; returns the exit status: EXIT_USAGE
 * for an empty distribution (every volume 0), else otherwise. */
int phi_failure(const struct cli_options *opt, int s, const char *what, int otherwise, struct cli_text *msg);

/* The tolerance was not reached: which N, how much memory and roughly how
 * long reaching it would take (no time in a batch row: rows do not depend
 * on the run); printed: what the output shows instead. */
void tol_not_reached(const struct cli_options *opt, const struct phi_result *r, const char *printed,
                     struct cli_text *msg);

/* "0.80138 +- 0.000031": phi to the digits its error bar supports. */
void print_estimate(FILE *out, double phi, double err);

/* "\"warnings\": [...]" */
void json_warnings(FILE *out, const struct phi_result *r);

/* The best shares of components of fixed sizes (rcp_optimize_shares), as
 * rcpack optimize and a batch optimize job run it. */
struct optimize_result {
    double phi, simplex;
    int64_t evaluations;
    double shares[RCPACK_OPT_MAX_COMPONENTS];
};
/* Returns 0, or the exit status with a message (the component out of the
 * supported range named, or the bounds, in the words of opt->words). */
int run_optimize(const struct cli_options *opt, struct progress *progress, struct optimize_result *r,
                 struct cli_text *msg);

/* Flushes stdout: 0, or EXIT_FAILED after a message if writing failed. */
int flush_stdout(void);

/* "rcpack: MESSAGE\n" on stderr. */
void cli_say(const struct cli_text *msg);

#endif
