/* SPDX-License-Identifier: MIT */
/* The options of rcpack batch: the take functions of the option table
 * (cli_args.c) for its own options, and its checks once all are read. -n
 * and --tol are phi's (cli_options.c): a job naming neither gets them. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_parse.h"
#include "cli_values.h"

/* INPUT: the one bare argument ("-": stdin). */
int cli_take_input(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    (void)name;
    if (p->opt->batch.input) {
        cli_text_add(err, "a second INPUT '%s' (one input a run)", cli_quote(value).s);
        return CLI_TAKE_BAD;
    }
    p->opt->batch.input = value;
    return CLI_TAKE_OK;
}

/* -o OUTPUT, "-": stdout. */
int cli_take_output(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    if (!value[0]) {
        cli_text_add(err, "%s: empty file name", name);
        return CLI_TAKE_BAD;
    }
    p->opt->batch.output = strcmp(value, "-") ? value : NULL;
    return CLI_TAKE_OK;
}

/* --output-format, --input-format: csv or jsonl. */
int cli_take_table_format(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    const int output = !strcmp(name, "--output-format");
    const int k = !strcmp(value, "csv") ? CLI_FORMAT_CSV : !strcmp(value, "jsonl") ? CLI_FORMAT_JSONL : -1;
    if (k < 0) {
        cli_text_add(err, "%s '%s': expected %s", name, cli_quote(value).s, output ? "csv or jsonl" : "jsonl or csv");
        return CLI_TAKE_BAD;
    }
    *(output ? &p->opt->batch.output_format : &p->opt->batch.input_format) = k;
    return CLI_TAKE_OK;
}

/* -j THREADS (batch's jobs at once; pack3d's packings at once) */
int cli_take_threads(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    char *end;
    errno = 0;
    const long v = strtol(value, &end, 10);
    if (*end || end == value || errno || v < 1 || v > CLI_MAX_THREADS) {
        cli_text_add(err, "%s '%s': expected a whole number of threads from 1 to %d", name, cli_quote(value).s,
                     CLI_MAX_THREADS);
        return CLI_TAKE_BAD;
    }
    *(p->opt->action == CLI_PACK3D ? &p->opt->pack3d.threads : &p->opt->batch.threads) = (int)v;
    return CLI_TAKE_OK;
}

int cli_take_resume(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    (void)name, (void)value, (void)err;
    p->opt->batch.resume = 1;
    return CLI_TAKE_OK;
}

int cli_take_overwrite(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    (void)name, (void)value, (void)err;
    p->opt->batch.overwrite = 1;
    return CLI_TAKE_OK;
}

int cli_take_no_progress(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    (void)name, (void)value, (void)err;
    p->opt->batch.progress = 0;
    return CLI_TAKE_OK;
}

int cli_take_psd_dir(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    (void)name, (void)err;
    p->psd_dir = value;
    return CLI_TAKE_OK;
}

/* Where relative psd paths are: --psd-dir, else INPUT's directory (stdin,
 * or a name without one: as given). 0 if out of memory. */
static int set_psd_dir(struct cli_parse *p) {
    struct cli_batch_options *b = &p->opt->batch;
    const char *slash = strcmp(b->input, "-") ? strrchr(b->input, '/') : NULL;
    if (p->psd_dir) {
        b->psd_dir = cli_strdup(p->psd_dir);
    } else if (slash) {
        const size_t len = (size_t)(slash - b->input);
        b->psd_dir = malloc(len + 2);
        if (b->psd_dir) snprintf(b->psd_dir, len + 2, "%.*s", (int)(len ? len : 1), len ? b->input : "/");
    } else {
        return 1;
    }
    return b->psd_dir != NULL;
}

int cli_check_batch(struct cli_parse *p, struct cli_text *err) {
    const struct cli_batch_options *b = &p->opt->batch;
    if (!b->input) {
        cli_text_add(err, "no INPUT given ('-' reads stdin)");
        return 0;
    }
    if (b->resume && b->overwrite) {
        cli_text_add(err, "--resume and --overwrite: give one");
        return 0;
    }
    if (b->resume && !b->output) {
        cli_text_add(err, "--resume needs -o OUTPUT (a file to continue)");
        return 0;
    }
    if (!set_psd_dir(p)) {
        cli_text_add(err, "out of memory");
        return 0;
    }
    cli_default_n_tol(p->opt);
    return 1;
}
