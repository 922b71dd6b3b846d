/* SPDX-License-Identifier: MIT */
/* The one writer of the command line's output files (cli_output.c): phi's
 * --rods and --positions, pack3d's --config and --picture, batch's -o. The
 * same rules for every command:
 *
 *  - "-" is stdout;
 *  - a device, a FIFO, or a path under /dev or /proc (/dev/stdout) is
 *    written where it is, appending: never replaced, truncated or locked;
 *  - anything else is a regular file, reached through its symlinks: a
 *    symlink is written through, never replaced (the file it names is the
 *    one written, created or replaced; a temporary is made beside that
 *    file, in its directory, and renamed onto it);
 *  - a regular file is locked (flock) while it is written, so that two
 *    runs never write one file;
 *  - its first line is written when it is opened, so that a file that
 *    cannot be written is a bad argument found before any computation.
 *
 * The modes say what happens to a file that exists. */
#ifndef RCPACK_CLI_OUTPUT_H
#define RCPACK_CLI_OUTPUT_H

#include <stdio.h>
#include <sys/types.h>

#include "cli_text.h"

enum cli_output_mode {
    /* phi --rods, --positions: everything goes to a temporary, renamed onto
     * the file by cli_output_commit: a run that fails leaves what was there
     * (its permissions too). */
    CLI_OUTPUT_ATOMIC,
    /* batch -o: a new or empty file, written as the rows come (a run killed
     * leaves whole rows); an existing non-empty one is refused. */
    CLI_OUTPUT_NEW,
    /* batch --overwrite: as NEW, but an existing non-empty file is replaced
     * once the first line is written: a temporary renamed onto it, so that
     * a run that cannot start keeps the old file. */
    CLI_OUTPUT_OVERWRITE,
    /* batch --resume: an existing non-empty file is opened to be continued
     * (cli_output_read, cli_output_cut, then written on); else as NEW. */
    CLI_OUTPUT_RESUME
};

struct cli_output_spec {
    const char *command;     /* "phi", "batch": in "another rcpack batch run is writing it" */
    const char *option;      /* "--rods", "-o": names the file in messages */
    const char *path;        /* as given; "-": stdout */
    enum cli_output_mode mode;
    const char *first;       /* the first line(s), written at once; a continued file's are not */
    const char *exists_hint; /* NEW: why an existing file is refused ("--resume continues it, ...") */
};

/* A zeroed struct is a closed one (commit and discard: no-ops). */
struct cli_output {
    int open;               /* opened and not yet committed or discarded */
    struct cli_output_spec spec;
    struct cli_shown shown; /* the path, for messages */
    int fd;                 /* -1: closed */
    FILE *stream;           /* cli_output_stream's (owns fd), or NULL */
    char *dest;             /* the regular file written: the path, its symlinks followed (malloc'd) */
    char *tmp;              /* a temporary beside dest until it is renamed onto it (malloc'd), or NULL */
    int old_fd;             /* an existing file being replaced, locked until then; -1 */
    int in_place;           /* stdout, a device, a FIFO, /dev, /proc: written where it is */
    int resumable;          /* RESUME: an existing non-empty file, to be continued */
    off_t size;             /* bytes written and kept: a failed write is cut back to this */
};

/* Opens as the spec says and writes spec->first. 0, or 2 (the exit status
 * of a bad argument) with a one-line message in err (without "rcpack: "),
 * any existing file as it was. The spec's strings but `first` must
 * outlive o. */
int cli_output_open(struct cli_output *o, const struct cli_output_spec *spec, struct cli_text *err);

/* Writes all of buf: 0, or errno (a regular file is then cut back to the
 * bytes written before, so that it holds whole writes only). */
int cli_output_write(struct cli_output *o, const char *buf, size_t len);

/* A stdio stream onto the file (stdout itself for "-"), for many small
 * writes; NULL if out of memory. Its errors are found by cli_output_commit. */
FILE *cli_output_stream(struct cli_output *o);

/* RESUME: the bytes of the file being continued (malloc'd, NUL-terminated),
 * and cutting it back to keep bytes. 0, or 2 with a message. */
int cli_output_read(struct cli_output *o, char **bytes, size_t *len, struct cli_text *err);
int cli_output_cut(struct cli_output *o, off_t keep, struct cli_text *err);

/* Finishes the file: flushed, closed and, ATOMIC, renamed onto its place.
 * 0, or 1 (the exit status of a failed late write) with a message; the
 * temporary is then removed. */
int cli_output_commit(struct cli_output *o, struct cli_text *err);

/* Closes without finishing: a temporary is removed, the file is left as it
 * was (a file written as it goes keeps what was written). No-op once closed. */
void cli_output_discard(struct cli_output *o);

/* The regular file path names: its symlinks followed, its directory made
 * absolute (malloc'd); NULL with errno if that directory does not resolve
 * or the links loop. Two paths name one file if their destinations are equal. */
char *cli_output_destination(const char *path);

/* 1 if two paths land on one file (./x and x, a symlink and its file). */
int cli_output_same_file(const char *a, const char *b);

#endif
