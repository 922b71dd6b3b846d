/* SPDX-License-Identifier: MIT */
/* The one writer of the command line's output files (see cli_output.h). */
#define _XOPEN_SOURCE 700 /* realpath, mkstemp, fchmod, readlink, pread */
#define _DEFAULT_SOURCE   /* flock */

#include "cli_output.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli_common.h"
#include "cli_values.h"

enum { MAX_LINKS = 40 }; /* as the kernel's ELOOP */

/* ---- where a path leads ---- */

/* dir joined with name (dir "/" without a second slash); malloc'd. */
static char *join(const char *dir, size_t dir_len, const char *name) {
    const int slash = dir_len > 0 && dir[dir_len - 1] != '/';
    char *out = malloc(dir_len + slash + strlen(name) + 1);
    if (!out) return NULL;
    memcpy(out, dir, dir_len);
    if (slash) out[dir_len] = '/';
    strcpy(out + dir_len + slash, name);
    return out;
}

/* What the symlink at path points to, relative to its directory (malloc'd). */
static char *link_target(const char *path) {
    for (size_t size = 256;; size *= 2) {
        char *buf = malloc(size);
        if (!buf) return NULL;
        const ssize_t n = readlink(path, buf, size);
        if (n < 0) {
            free(buf);
            return NULL;
        }
        if ((size_t)n < size) {
            buf[n] = '\0';
            if (buf[0] == '/') return buf;
            const char *slash = strrchr(path, '/');
            char *out = slash ? join(path, (size_t)(slash - path) + 1, buf) : buf;
            if (out != buf) free(buf);
            return out;
        }
        free(buf);
    }
}

/* path with the symlinks of its last component followed (malloc'd). */
static char *follow_links(const char *path) {
    char *p = cli_strdup(path);
    struct stat st;
    for (int hops = 0; p && lstat(p, &st) == 0 && S_ISLNK(st.st_mode); ++hops) {
        char *next = hops < MAX_LINKS ? link_target(p) : NULL;
        if (hops >= MAX_LINKS) errno = ELOOP;
        free(p);
        p = next;
    }
    return p;
}

char *cli_output_destination(const char *path) {
    char *p = follow_links(path);
    if (!p) return NULL;
    const char *slash = strrchr(p, '/');
    const char *base = slash ? slash + 1 : p;
    char *dir = slash ? strndup(p, slash == p ? 1 : (size_t)(slash - p)) : cli_strdup(".");
    char *real = dir ? realpath(dir, NULL) : NULL;
    char *out = real ? join(real, strlen(real), base) : NULL;
    const int e = errno;
    free(p);
    free(dir);
    free(real);
    errno = e;
    return out;
}

int cli_output_same_file(const char *a, const char *b) {
    char *x = cli_output_destination(a), *y = cli_output_destination(b);
    const int same = x && y && !strcmp(x, y);
    free(x);
    free(y);
    return same;
}

/* ---- writing ---- */

/* Writes all of buf onto fd: 0, or errno. */
static int write_all(int fd, const char *buf, size_t len) {
    while (len > 0) {
        const ssize_t w = write(fd, buf, len);
        if (w < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        if (w == 0) return EIO;
        buf += w;
        len -= (size_t)w;
    }
    return 0;
}

int cli_output_write(struct cli_output *o, const char *buf, size_t len) {
    const int e = write_all(o->fd, buf, len);
    if (!e) {
        o->size += (off_t)len;
        return 0;
    }
    if (!o->in_place && ftruncate(o->fd, o->size) != 0) { /* best effort: what was written before stays */
    }
    return e;
}

/* The spec's first line onto the file. 0, or errno. */
static int write_first(struct cli_output *o) {
    return o->spec.first ? cli_output_write(o, o->spec.first, strlen(o->spec.first)) : 0;
}

static int fail(struct cli_output *o, struct cli_text *err, const char *what, int e) {
    cli_text_add(err, "%s '%s': %s%s%s", o->spec.option, o->shown.s, what, e ? ": " : "", e ? strerror(e) : "");
    return EXIT_USAGE;
}

/* ---- opening, by what is there ---- */

/* An exclusive lock, so that two runs never write one file. 0, or 2 after a message. */
static int lock(struct cli_output *o, int fd, struct cli_text *err) {
    if (flock(fd, LOCK_EX | LOCK_NB) == 0) return 0;
    if (errno != EWOULDBLOCK) return fail(o, err, "cannot lock", errno);
    cli_text_add(err, "%s '%s': another rcpack %s run is writing it", o->spec.option, o->shown.s, o->spec.command);
    return EXIT_USAGE;
}

/* stdout, a device, a FIFO or a path under /dev or /proc: where it is. */
static int open_in_place(struct cli_output *o, int is_stdout, struct cli_text *err) {
    o->in_place = 1;
    if (is_stdout) {
        o->fd = STDOUT_FILENO;
    } else if ((o->fd = open(o->spec.path, O_WRONLY | O_APPEND | O_CREAT, 0666)) < 0) {
        return fail(o, err, "cannot open for writing", errno);
    }
    const int e = write_first(o);
    if (!e) return 0;
    if (is_stdout) {
        cli_text_add(err, "writing to stdout failed: %s", strerror(e));
        return EXIT_USAGE;
    }
    return fail(o, err, "cannot write", e);
}

/* The replacement of an existing file failed (e): it is kept. */
static int fail_keeping(struct cli_output *o, struct cli_text *err, int e) {
    cli_text_add(err, "%s '%s': cannot write a new file next to it: %s; the old one is kept", o->spec.option,
                 o->shown.s, strerror(e));
    return EXIT_USAGE;
}

/* A temporary beside dest, with the first line (and the mode of the file
 * it replaces, else the umask's); OVERWRITE renames it onto dest at once. */
static int open_replacement(struct cli_output *o, const struct stat *existing, struct cli_text *err) {
    o->tmp = malloc(strlen(o->dest) + sizeof ".rcpack-XXXXXX");
    if (o->tmp) {
        strcpy(o->tmp, o->dest);
        strcat(o->tmp, ".rcpack-XXXXXX");
    }
    if (!o->tmp || (o->fd = mkstemp(o->tmp)) < 0) {
        const int e = o->tmp ? errno : ENOMEM;
        free(o->tmp);
        o->tmp = NULL;
        return existing ? fail_keeping(o, err, e) : fail(o, err, "cannot open for writing", e);
    }
    const mode_t mask = umask(0);
    umask(mask);
    if (fchmod(o->fd, existing ? existing->st_mode & 07777 : 0666 & ~mask) != 0) { /* mkstemp made it 0600 */
    }
    int e = lock(o, o->fd, err);
    if (e) return e;
    if (!(e = write_first(o)) && o->spec.mode == CLI_OUTPUT_OVERWRITE && rename(o->tmp, o->dest) != 0) e = errno;
    if (e) return existing ? fail_keeping(o, err, e) : fail(o, err, "cannot write", e);
    if (o->spec.mode == CLI_OUTPUT_OVERWRITE) { /* renamed: the file now */
        free(o->tmp);
        o->tmp = NULL;
    }
    return 0;
}

/* A new file at dest, created (never one that appeared since it was looked
 * for) and written as it goes; removed if its first line fails. */
static int open_new(struct cli_output *o, struct cli_text *err) {
    if ((o->fd = open(o->dest, O_RDWR | O_APPEND | O_CREAT | O_EXCL, 0666)) < 0)
        return fail(o, err, "cannot open for writing", errno);
    int e = lock(o, o->fd, err);
    if (!e && (e = write_first(o)) != 0) e = fail(o, err, "cannot write", e);
    if (e) {
        close(o->fd);
        o->fd = -1;
        unlink(o->dest);
    }
    return e;
}

/* An existing regular file: locked, then replaced, continued, or (empty)
 * written from its start. */
static int open_existing(struct cli_output *o, const struct stat *st, struct cli_text *err) {
    const int replace = o->spec.mode == CLI_OUTPUT_ATOMIC || (o->spec.mode == CLI_OUTPUT_OVERWRITE && st->st_size > 0);
    int fd = open(o->dest, replace ? O_RDONLY : O_RDWR | O_APPEND);
    if (fd < 0 && replace && errno == EACCES) fd = open(o->dest, O_WRONLY);
    if (fd < 0) return fail(o, err, "cannot open", errno);
    *(replace ? &o->old_fd : &o->fd) = fd;
    const int e = lock(o, fd, err);
    if (e) return e;
    if (replace) return open_replacement(o, st, err);
    if (o->spec.mode == CLI_OUTPUT_RESUME && st->st_size > 0) {
        o->resumable = 1;
        o->size = st->st_size;
        return 0;
    }
    const int w = ftruncate(fd, 0) != 0 ? errno : write_first(o);
    if (!w) return 0;
    if (ftruncate(fd, 0) != 0) { /* as it was: empty */
    }
    return fail(o, err, "cannot write", w);
}

/* By what is at the path. */
static int open_by_kind(struct cli_output *o, const struct cli_output_spec *spec, struct cli_text *err) {
    if (!strcmp(spec->path, "-")) return open_in_place(o, 1, err);
    struct stat st;
    const int exists = stat(spec->path, &st) == 0;
    if (exists && S_ISDIR(st.st_mode)) return fail(o, err, "is a directory", 0);
    if ((exists && !S_ISREG(st.st_mode)) || !strncmp(spec->path, "/dev/", 5) || !strncmp(spec->path, "/proc/", 6)) {
        if (spec->mode == CLI_OUTPUT_RESUME) return fail(o, err, "not a regular file (nothing to continue)", 0);
        return open_in_place(o, 0, err);
    }
    if (spec->mode == CLI_OUTPUT_NEW && exists && st.st_size > 0) {
        cli_text_add(err, "%s '%s' exists (%lld bytes): %s", spec->option, o->shown.s, (long long)st.st_size,
                     spec->exists_hint);
        return EXIT_USAGE;
    }
    if (!(o->dest = cli_output_destination(spec->path))) return fail(o, err, "cannot open for writing", errno);
    if (exists) return open_existing(o, &st, err);
    return spec->mode == CLI_OUTPUT_ATOMIC ? open_replacement(o, NULL, err) : open_new(o, err);
}

int cli_output_open(struct cli_output *o, const struct cli_output_spec *spec, struct cli_text *err) {
    memset(o, 0, sizeof *o);
    o->open = 1;
    o->spec = *spec;
    o->fd = o->old_fd = -1;
    o->shown = cli_shown(spec->path);
    const int status = open_by_kind(o, spec, err);
    o->spec.first = NULL; /* written: the caller's string need not outlive the call */
    if (status != 0) cli_output_discard(o);
    return status;
}

/* ---- reading back, finishing ---- */

FILE *cli_output_stream(struct cli_output *o) {
    if (!o->stream) o->stream = o->fd == STDOUT_FILENO ? stdout : fdopen(o->fd, "a");
    return o->stream;
}

int cli_output_read(struct cli_output *o, char **bytes, size_t *len, struct cli_text *err) {
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap + 1);
    for (ssize_t got = 1; buf && got > 0;) {
        if (n == cap) {
            char *bigger = realloc(buf, 2 * cap + 1);
            if (!bigger) break;
            buf = bigger;
            cap *= 2;
        }
        got = pread(o->fd, buf + n, cap - n, (off_t)n);
        if (got < 0 && errno == EINTR) got = 1;
        else if (got < 0) {
            const int e = errno;
            free(buf);
            return fail(o, err, "cannot read", e);
        } else n += (size_t)got;
        if (got == 0) {
            buf[n] = '\0';
            *bytes = buf;
            *len = n;
            return 0;
        }
    }
    free(buf);
    return fail(o, err, "cannot read", ENOMEM);
}

int cli_output_cut(struct cli_output *o, off_t keep, struct cli_text *err) {
    if (ftruncate(o->fd, keep) != 0) return fail(o, err, "cannot truncate", errno);
    o->size = keep;
    return 0;
}

/* Closes the stream or the descriptor (never stdout's): 0, or errno. */
static int close_file(struct cli_output *o) {
    int e = 0;
    if (o->stream) {
        const int bad = ferror(o->stream);
        e = o->stream == stdout ? fflush(stdout) : fclose(o->stream);
        e = e != 0 ? (errno ? errno : EIO) : bad ? EIO : 0;
    } else if (o->fd >= 0 && o->fd != STDOUT_FILENO && close(o->fd) != 0) {
        e = errno;
    }
    o->stream = NULL;
    o->fd = -1;
    return e;
}

static void free_names(struct cli_output *o) {
    if (o->old_fd >= 0) close(o->old_fd);
    o->old_fd = -1;
    free(o->dest);
    free(o->tmp);
    o->dest = o->tmp = NULL;
    o->open = 0;
}

int cli_output_commit(struct cli_output *o, struct cli_text *err) {
    if (!o->open) return 0;
    errno = 0;
    int e = close_file(o);
    if (!e && o->tmp && rename(o->tmp, o->dest) != 0) e = errno;
    if (e && o->tmp) unlink(o->tmp);
    free_names(o);
    if (!e) return 0;
    cli_text_add(err, "%s '%s': write failed: %s", o->spec.option, o->shown.s, strerror(e));
    return EXIT_FAILED;
}

void cli_output_discard(struct cli_output *o) {
    if (!o->open) return;
    close_file(o);
    if (o->tmp) unlink(o->tmp);
    free_names(o);
}
