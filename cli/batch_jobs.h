/* SPDX-License-Identifier: MIT */
/* rcpack batch: the input read as a list of jobs (batch_jobs.c). JSON Lines
 * (one job object a line) or CSV (a header naming the columns, one
 * lognormal or a mixture of lognormals a row). No I/O but reading nothing:
 * the caller gives the whole input as bytes; every line becomes a job or is
 * blank. A line that is not a job becomes a job with an error, so that the
 * batch runs on and its row names the line. */
#ifndef RCPACK_BATCH_JOBS_H
#define RCPACK_BATCH_JOBS_H

#include <stddef.h>
#include <stdint.h>

#include "cli_args.h"
#include "cli_text.h"

enum batch_format { BATCH_JSONL = CLI_FORMAT_JSONL, BATCH_CSV = CLI_FORMAT_CSV };

/* What a job that names neither n nor tol gets (batch -n, --tol): as for
 * rcpack phi, the limit to tol (1e-4 unless given), with n its cap; -n
 * alone: phi at that fixed N. */
struct batch_defaults {
    double tol;     /* 0: fixed N */
    int64_t n;      /* fixed N, or the cap (RCPACK_N_AUTO: the library's) */
    const char *psd_dir; /* relative psd paths are joined to it (NULL or "": as given) */
};

struct batch_job {
    int64_t line;   /* 1-based line of the input */
    char *id;       /* malloc'd; NULL if none could be read */
    char *error;    /* malloc'd one-line message if the line is not a valid job, else NULL */
    struct cli_options opt; /* components (psd_path malloc'd), n, tol, have_n; quiet set */
    int each_column;  /* made by "columns": "each" (batch_expand_columns): the column it reads, else 0 */
    int each_error;   /* its error is that its "columns": "each" file could not be read (its psd files
                         still count in the run's fingerprint) */
};

struct batch_input {
    struct batch_job *jobs; /* malloc'd, n_jobs of them, in input order */
    size_t n_jobs;
};

/* Splits and parses the input (bytes, len; NUL bytes are an error of their
 * line). Returns 0 and fills *in (free with batch_input_free), or, for an
 * input that cannot be read as jobs at all (a CSV header naming an unknown
 * column, out of memory), 2 with a one-line message added to err. */
int batch_parse(const char *bytes, size_t len, enum batch_format format, const struct batch_defaults *defaults,
                struct batch_input *in, struct cli_text *err);

void batch_input_free(struct batch_input *in);

/* "columns": "each": the job whose component says it (at most one a job)
 * becomes one job per candidate value column of that component's file, in
 * column order, the component reading that column; their ids are ID#K (K
 * the column, as "column": K takes it), their line the job's. Where the
 * columns come from is the plan (batch_columns_plan of batch_rows.h, made
 * where the files are read): one line for each job to expand (no error and
 * an "each" component), in input order, "ok K1 K2 ...\n" or "bad
 * MESSAGE\n" (the job becomes a bad_job with that message). Then, as
 * batch_parse, an id equal to an earlier one is refused. Returns 0, or 2
 * with a message in err (out of memory, or a plan that does not fit the
 * jobs: *in is then as it was, or emptied). No I/O. */
int batch_expand_columns(struct batch_input *in, const char *plan, size_t len, struct cli_text *err);

/* 1 if the job is to be expanded: no error, and a component with "columns": "each" (*component set). */
int batch_job_expands(const struct batch_job *job, size_t *component);

/* The format a file name says (.jsonl, .ndjson, .json; .csv): 1 with
 * *format set, 0 if it says none. */
int batch_format_of_name(const char *name, enum batch_format *format);

/* The format of an input: from its name (.jsonl, .ndjson, .json; .csv),
 * else from its first byte that is not blank ('{': JSON Lines, else CSV). */
enum batch_format batch_guess_format(const char *name, const char *bytes, size_t len);

/* Splits a CSV line into at most max fields (RFC 4180 quotes), trimmed of
 * blanks outside quotes, into buf (strlen(line) + 1 bytes), fields[]
 * pointing into it: the number of fields, max + 1 if there are more, or -1
 * for a quote left open or text after a closing quote. */
int batch_split_csv(const char *line, char *buf, char **fields, int max);

/* Most components a job takes; most bytes of an id. */
#define BATCH_MAX_COMPONENTS 1024
#define BATCH_MAX_ID 256

#endif
