/* SPDX-License-Identifier: MIT */
/* What the commands of the rcpack command line share, each piece in its
 * own file: the progress line (cli_progress.c), numbers and JSON
 * (cli_json.c), a distribution from the parsed components and the words
 * that name them (cli_dist.c), and phi, the optimizer and the 3-D
 * packings run with their failures in the caller's words (cli_compute.c).
 * C11 + POSIX threads; only include/rcpack.h of the library. */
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
    char text[160]; /* progress_text's, shown instead of the stage while not empty */
    struct timespec start;
};
void progress_start(struct progress *p);
void progress_stage(struct progress *p, const char *stage); /* stage: a string literal; clears the text */
/* A stage made as it goes ("packing 2 of 3: ..."), copied (cut to fit).
 * Thread-safe: any thread may call it, and several at once. */
void progress_text(struct progress *p, const char *text);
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
/* "%.17g" of v, every number of rcpack pack3d's JSON to 17 significant
 * digits; "null" if v is not finite. */
struct num num17(double v);

/* A JSON string, or null for NULL. */
void json_string(FILE *out, const char *s);
/* "[{...}, ...]": the components as parsed (kind, sizes, volume), and for
 * each --psd what was read (infos: one per component, or NULL). */
void json_components(FILE *out, const struct cli_options *opt, const rcp_psd_info *infos);
/* The same, with "spheres": counts[i] in component i's object (counts NULL: none). */
void json_components_counted(FILE *out, const struct cli_options *opt, const rcp_psd_info *infos,
                             const int64_t *counts);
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

/* build_distribution with *infos allocated here, one per component (free
 * it; set, possibly to NULL, whatever the result). */
int build_distribution_read(const struct cli_options *opt, rcp_dist **out, rcp_psd_info **infos,
                            struct cli_text *msg);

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

/* 3-D packings of a distribution (rcp_spheres, rcp_pack3d_many) beside its
 * phi_RP limit, as rcpack pack3d and a batch pack3d job run them. */
struct pack3d_outcome {
    rcp_pack3d_options protocol; /* as run: the library's defaults, then the options */
    int64_t max_collisions;      /* the collision cap in force (protocol.max_collisions 0: 100000 N) */
    int64_t n;                   /* spheres */
    int k, threads;              /* packings, threads used */
    double *diameters;           /* n, component by component, each largest first (rcp_spheres) */
    int64_t *counts;             /* spheres of each component, in the order given */
    int64_t sphere_warnings;     /* rcp_spheres' RCPACK_PACK3D_WARN_* */
    int *species;                /* n: the component (from 1) of each sphere */
    rcp_pack3d_result *results;  /* k, in seed order */
    double *positions, *radii;   /* k * 3n and k * n (packing j at j * 3n, j * n), or NULL if not asked */
    double mean, sd;             /* phi_3D: the packings' mean phi and sample sd (NaN for one packing) */
    struct phi_result rp;        /* phi_RP: the N -> infinity limit as rcpack phi computes it by default */
    size_t n_warnings;
    char **warnings;             /* malloc'd, each malloc'd */
};

/* The distribution's packings as opt->pack3d says, on up to threads
 * threads (at most one a packing), with the positions and radii if
 * keep_positions, the progress of each packing (called from its thread)
 * through callback if not NULL, and the stages on stage. Warnings (a
 * component with fewer than RCPACK_PACK3D_FEW_SPHERES spheres, finite size,
 * q6 above 0.1, a packing stopped by a cap) go into out, and on stderr
 * unless opt->quiet. Returns 0 (the limit may not have converged:
 * out->rp.converged), or an exit status with a one-line message in msg, in
 * the words of opt->words. Free out with pack3d_outcome_free. */
int pack3d_compute(const rcp_dist *d, const struct cli_options *opt, int threads, int keep_positions,
                   int (*callback)(void *, const rcp_pack3d_progress *), void *user, struct progress *stage,
                   struct pack3d_outcome *out, struct cli_text *msg);
void pack3d_outcome_free(struct pack3d_outcome *out);

/* phi_RP - phi_3D's standard error: the packings' sd / sqrt(k) and the
 * limit's error bar in quadrature (NaN for one packing or no error bar). */
double pack3d_difference_error(const struct pack3d_outcome *out);

/* "jammed", "collision_cap", "wall_cap", "time_cap" for RCP_PACK3D_*; "unknown" otherwise. */
const char *pack3d_stop_name(int stop);

/* Flushes stdout: 0, or EXIT_FAILED after a message if writing failed. */
int flush_stdout(void);

/* "rcpack: MESSAGE\n" on stderr. */
void cli_say(const struct cli_text *msg);

#endif
