/* SPDX-License-Identifier: MIT */
/* rcpack batch's output file (batch_output.c), through the command line's
 * one writer (cli_output.h): -o as a new file, --overwrite, or --resume of
 * an earlier run's output, checked row by row against the input. */
#ifndef RCPACK_BATCH_OUTPUT_H
#define RCPACK_BATCH_OUTPUT_H

#include <stddef.h>

#include "batch_jobs.h"
#include "cli_args.h"
#include "cli_output.h"

/* Opens the output (-o, else stdout) and, unless continuing it, writes its
 * head; on --resume, checks the rows already there, drops one cut short,
 * and sets *start (the jobs done) and *failed_before (of them, those not
 * ok). 0, or 2 after a message on stderr, an existing file as it was. */
int batch_open_output(const struct cli_options *opt, const char *head, enum batch_format format,
                      const struct batch_input *in, struct cli_output *o, size_t *start, size_t *failed_before);

#endif
