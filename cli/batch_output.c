/* SPDX-License-Identifier: MIT */
/* rcpack batch's output file (see batch_output.h). */
#define _POSIX_C_SOURCE 200809L

#include "batch_output.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "batch_rows.h"
#include "cli_common.h"

/* -o names the input itself (a run would read what it overwrites). */
static int is_the_input(const struct cli_batch_options *b) {
    struct stat out, in;
    return b->output && strcmp(b->input, "-") && stat(b->output, &out) == 0 && stat(b->input, &in) == 0 &&
           out.st_dev == in.st_dev && out.st_ino == in.st_ino;
}

static void say(const char *what, const struct cli_shown *path, const struct cli_text *why) {
    fprintf(stderr, "rcpack: batch: %s '%s': %s\n", what, path->s, cli_text_str(why));
}

/* --resume of a file with rows: they must be the first jobs' rows of this
 * run; a row cut short at the end (a failed write) is dropped. */
static int continue_output(struct cli_output *o, const char *head, enum batch_format format,
                           const struct batch_input *in, size_t *start, size_t *failed_before) {
    char *old = NULL;
    size_t len = 0, keep = 0;
    struct cli_text err = CLI_TEXT_INIT;
    int status = cli_output_read(o, &old, &len, &err);
    if (status != 0) {
        fprintf(stderr, "rcpack: batch: %s\n", cli_text_str(&err));
    } else if ((status = batch_resume_point(old, len, head, format, in, start, &keep, failed_before, &err)) != 0) {
        cli_text_add(&err, "; the file is left as it was");
        say("--resume", &o->shown, &err);
    } else if (keep < len) {
        fprintf(stderr, "rcpack: batch: --resume '%s': dropping a row cut short at its end (%zu bytes)\n", o->shown.s,
                len - keep);
        if ((status = cli_output_cut(o, (off_t)keep, &err)) != 0)
            fprintf(stderr, "rcpack: batch: %s\n", cli_text_str(&err));
    }
    free(old);
    cli_text_free(&err);
    return status;
}

int batch_open_output(const struct cli_options *opt, const char *head, enum batch_format format,
                      const struct batch_input *in, struct cli_output *o, size_t *start, size_t *failed_before) {
    const struct cli_batch_options *b = &opt->batch;
    *start = *failed_before = 0;
    if (is_the_input(b)) {
        fprintf(stderr, "rcpack: batch: -o '%s' is the input file\n", cli_shown(b->output).s);
        return EXIT_USAGE;
    }
    const struct cli_output_spec spec = {
        "batch", "-o", b->output ? b->output : "-",
        b->resume ? CLI_OUTPUT_RESUME : b->overwrite ? CLI_OUTPUT_OVERWRITE : CLI_OUTPUT_NEW, head,
        "--resume continues it, --overwrite replaces it"};
    struct cli_text err = CLI_TEXT_INIT;
    int status = cli_output_open(o, &spec, &err);
    if (status != 0) fprintf(stderr, "rcpack: batch: %s\n", cli_text_str(&err));
    else if (o->resumable) status = continue_output(o, head, format, in, start, failed_before);
    if (status != 0) cli_output_discard(o);
    cli_text_free(&err);
    return status;
}
