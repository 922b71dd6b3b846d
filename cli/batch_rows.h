/* SPDX-License-Identifier: MIT */
/* rcpack batch: a job run, and its row of the output (batch_rows.c); the
 * output's first lines, and the check that an existing output is an earlier
 * run of the same input (--resume). No file I/O: rows are strings the
 * caller writes. */
#ifndef RCPACK_BATCH_ROWS_H
#define RCPACK_BATCH_ROWS_H

#include <stddef.h>
#include <stdint.h>

#include "batch_jobs.h"

/* A finished job: its row, one line ending in '\n' (malloc'd), and whether
 * the job succeeded (status "ok"). */
struct batch_row {
    char *text;
    size_t len;
    int ok;
};

/* Runs the job (builds its distribution, reads its psd files, computes phi)
 * and formats its row. Never fails but for memory: 0, or -1 with row empty.
 * Thread-safe: jobs share nothing. */
int batch_run_job(const struct batch_job *job, enum batch_format output, struct batch_row *row);

/* The plan of batch_expand_columns (batch_jobs.h): for each job that
 * expands, the candidate value columns of its "columns": "each" file
 * (rcp_psd_file_columns, with the component's format, unit and decimal
 * mark), or why the file cannot be read. Reads those files. malloc'd, *len
 * bytes (NULL if out of memory). */
char *batch_columns_plan(const struct batch_input *in, size_t *len);

/* What the output starts with: a line that identifies the run (rcpack's
 * version, the input's FNV-1a hash, size and number of jobs, the defaults,
 * and if psd_files > 0 the hash of the psd files' paths and contents), then
 * for CSV the column names. Equal for equal inputs and options, whatever
 * the threads or ranks. malloc'd. */
char *batch_output_head(enum batch_format output, const char *input_bytes, size_t input_len, size_t n_jobs,
                        const struct batch_defaults *defaults, unsigned long long psd_hash, size_t psd_files);

/* FNV-1a (64 bits) of n bytes, continuing from h (BATCH_FNV_START to begin). */
#define BATCH_FNV_START 14695981039346656037ULL
unsigned long long batch_fnv1a64(const char *p, size_t n, unsigned long long h);

/* --resume: checks that text (an existing output's content, len bytes) is
 * head followed by the rows of the first k jobs, in order (a row's id and
 * line must be the job's). Returns 0 with *k, *keep (the bytes to keep:
 * up to the last complete row; a partial row after it is dropped) and
 * *failed (rows kept whose status is not ok), or 2 with a message added to err. */
int batch_resume_point(const char *text, size_t len, const char *head, enum batch_format output,
                       const struct batch_input *in, size_t *k, size_t *keep, size_t *failed, struct cli_text *err);

/* The column names of a CSV output (its second line, without '\n'). */
extern const char batch_csv_columns[];

#endif
