/* rcpack batch: jobs from JSON Lines or CSV, rows out in input order (see
 * cmd_batch.h and docs/command-line.md).
 *
 * How it runs: the whole input is read and parsed first (one process, or
 * rank 0, which broadcasts it so that every rank parses the same jobs).
 * Worker threads take jobs by index; each job builds its own distribution,
 * so jobs share nothing. The main thread writes row i as soon as rows 0..i
 * are done, each with one write(2) of the whole row, so a run killed at any
 * moment leaves only whole rows. Under MPI, rank 0 deals job indices to the
 * other ranks on request (one at a time, as their threads free up) and
 * writes the rows they send back; only main threads call MPI
 * (MPI_THREAD_FUNNELED). */
#define _GNU_SOURCE /* sched_getaffinity, CPU_COUNT */

#include "cmd_batch.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <pthread.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "batch_jobs.h"
#include "batch_rows.h"
#include "cli_common.h"
#include "rcpack.h"

#if RCPACK_WITH_MPI
#include <mpi.h>
#endif

const char batch_usage[] =
    "usage: rcpack batch INPUT [-o OUTPUT] [--output-format csv|jsonl]\n"
    "                    [--input-format jsonl|csv] [-j THREADS]\n"
    "                    [--resume | --overwrite] [-n N] [--tol TOL]\n"
    "                    [--psd-dir DIR] [--no-progress]\n"
    "\n"
    "phi (or the best shares) of many distributions: one job a line of INPUT\n"
    "('-': stdin), one row a job in OUTPUT (default stdout), in input order,\n"
    "each row written whole as soon as the rows before it are.\n"
    "  INPUT          JSON Lines, one job a line, e.g.\n"
    "                 {\"id\": \"lot-7\", \"components\": [{\"kind\": \"lognormal\",\n"
    "                 \"d43\": 1, \"sigma\": 0.3, \"volume\": 0.5}, {\"kind\": \"mono\",\n"
    "                 \"d\": 2, \"volume\": 0.5}, {\"kind\": \"psd\", \"path\": \"lot-7.csv\"}],\n"
    "                 \"n\": N, \"tol\": TOL}; \"task\": \"optimize\" for the best shares;\n"
    "                 a psd component takes \"format\", \"unit\", \"column\" (NAME or\n"
    "                 INDEX) and \"decimal\" as rcpack phi's --psd-*, or \"columns\":\n"
    "                 \"each\": a job (rows ID#K) for each sample column K of its file;\n"
    "                 or CSV with a header: id,d43,sigma[,volume] (a lognormal a\n"
    "                 row) or id,d43_1,sigma_1,volume_1,d43_2,... (a mixture),\n"
    "                 optionally n and tol columns. The format: --input-format,\n"
    "                 else the name (.jsonl, .ndjson, .json; .csv), else '{' first\n"
    "  n, tol         as rcpack phi's -n and --tol; a job naming neither gets\n"
    "                 the batch's -n/--tol (default: the limit to 1e-4)\n"
    "  -o OUTPUT      CSV (a '#' line naming the run, then id,line,status,phi,\n"
    "                 err,n_used,mode,shares,warnings,message) or JSON Lines\n"
    "                 (--output-format jsonl, or a .jsonl name); '-': stdout.\n"
    "                 An existing OUTPUT is refused unless\n"
    "  --resume       continues it (if it is an earlier output of the same\n"
    "                 input, psd files and options: its rows kept, the rest run)\n"
    "  --overwrite    replaces it\n"
    "  -j THREADS     jobs at once (default: every core; under MPI, a node's\n"
    "                 cores shared among its ranks)\n"
    "  --psd-dir DIR  where relative psd paths are (default: INPUT's directory)\n"
    "  --no-progress  no progress line (else shown when stderr is a terminal)\n"
    "\n"
    "A job that fails gets a row with its status (bad_job, failed,\n"
    "not_converged) and message; the batch runs on. Exit status: 0 every job\n"
    "ok, 1 some job not, 2 bad arguments, an INPUT that cannot be read, an\n"
    "OUTPUT that cannot be written or resumed (an existing one left as it was).\n"
    "Built with MPI, 'mpirun -np K rcpack batch ...' shares the jobs among K\n"
    "ranks; rank 0 reads INPUT and writes OUTPUT.\n";

struct batch_args {
    const char *input, *output;
    int output_format, input_format; /* -1: not given */
    int threads;                     /* 0: not given */
    int resume, overwrite, progress;
    int have_n, have_tol;
    struct batch_defaults defaults;
    char *psd_dir; /* malloc'd */
};

static int usage_error(const char *fmt, const char *arg) {
    char shown[CLI_SHOWN_SIZE];
    fprintf(stderr, "rcpack: batch: ");
    fprintf(stderr, fmt, arg ? cli_printable(arg, shown, sizeof shown) : "");
    fprintf(stderr, " (try 'rcpack batch --help')\n");
    return EXIT_USAGE;
}

/* 0, -1 for --help, or EXIT_USAGE after a message. */
static int parse_args(int argc, char **argv, struct batch_args *a) {
    memset(a, 0, sizeof *a);
    a->output_format = a->input_format = -1;
    a->progress = 1;
    a->defaults.tol = CLI_DEFAULT_TOL;
    a->defaults.n = RCPACK_N_AUTO;
    const char *psd_dir = NULL;
    int have_output = 0;
    for (int i = 2; i < argc; ++i) {
        const char *arg = argv[i], *value = NULL;
        char name[32];
        const char *eq = !strncmp(arg, "--", 2) ? strchr(arg, '=') : NULL;
        if (eq && (size_t)(eq - arg) < sizeof name) {
            memcpy(name, arg, (size_t)(eq - arg));
            name[eq - arg] = '\0';
            value = eq + 1;
        } else if ((arg[0] == '-' && (arg[1] == 'j' || arg[1] == 'n' || arg[1] == 'o')) && arg[2]) {
            snprintf(name, sizeof name, "-%c", arg[1]);
            value = arg + 2 + (arg[2] == '=');
        } else {
            snprintf(name, sizeof name, "%s", strlen(arg) < sizeof name ? arg : "?");
        }
        if (!strcmp(name, "-h") || !strcmp(name, "--help")) return -1;
        const int flag = !strcmp(name, "--resume") || !strcmp(name, "--overwrite") || !strcmp(name, "--no-progress");
        const int valued = !strcmp(name, "-o") || !strcmp(name, "--output") || !strcmp(name, "--output-format") ||
                           !strcmp(name, "--input-format") || !strcmp(name, "-j") || !strcmp(name, "--threads") ||
                           !strcmp(name, "-n") || !strcmp(name, "--tol") || !strcmp(name, "--psd-dir");
        if (!flag && !valued) {
            if (arg[0] == '-' && arg[1]) return usage_error("unknown option '%s'", arg);
            if (a->input) return usage_error("a second INPUT '%s' (one input a run)", arg);
            a->input = arg;
            continue;
        }
        if (flag) {
            if (value) return usage_error("%s takes no value", name);
            if (name[2] == 'r') a->resume = 1;
            else if (name[2] == 'o') a->overwrite = 1;
            else a->progress = 0;
            continue;
        }
        if (!value) {
            if (i + 1 >= argc) return usage_error("%s: missing value", name);
            value = argv[++i];
        }
        if (!strcmp(name, "-o") || !strcmp(name, "--output")) {
            if (a->output || have_output) return usage_error("%s given twice", name);
            have_output = 1;
            if (!value[0]) return usage_error("%s: empty file name", name);
            a->output = strcmp(value, "-") ? value : NULL; /* '-': stdout */
        } else if (!strcmp(name, "--output-format") || !strcmp(name, "--input-format")) {
            const int k = !strcmp(value, "csv") ? BATCH_CSV : !strcmp(value, "jsonl") ? BATCH_JSONL : -1;
            if (k < 0) return usage_error(name[2] == 'o' ? "--output-format '%s': expected csv or jsonl"
                                                         : "--input-format '%s': expected jsonl or csv",
                                          value);
            *(name[2] == 'o' ? &a->output_format : &a->input_format) = k;
        } else if (!strcmp(name, "-j") || !strcmp(name, "--threads")) {
            char *end;
            errno = 0;
            const long v = strtol(value, &end, 10);
            if (*end || end == value || errno || v < 1 || v > 4096)
                return usage_error("-j '%s': expected a whole number of threads from 1 to 4096", value);
            a->threads = (int)v;
        } else if (!strcmp(name, "-n")) {
            char err[CLI_ERROR_SIZE];
            if (a->have_n) return usage_error("-n given twice%s", NULL);
            if (!cli_parse_n("-n", value, &a->defaults.n, err)) return usage_error("%s", err);
            a->have_n = 1;
        } else if (!strcmp(name, "--tol")) {
            double v;
            if (a->have_tol) return usage_error("--tol given twice%s", NULL);
            if (!cli_parse_number(value, strlen(value), &v) || !(v > 0.0))
                return usage_error("--tol '%s': expected a number > 0", value);
            a->defaults.tol = v;
            a->have_tol = 1;
        } else {
            psd_dir = value;
        }
    }
    if (!a->input) return usage_error("no INPUT given ('-' reads stdin)%s", NULL);
    if (a->resume && a->overwrite) return usage_error("--resume and --overwrite: give one%s", NULL);
    if (a->resume && !a->output) return usage_error("--resume needs -o OUTPUT (a file to continue)%s", NULL);
    if (a->have_n && !a->have_tol) a->defaults.tol = 0.0; /* -n alone: fixed N, as rcpack phi */
    /* Relative psd paths: against INPUT's directory unless --psd-dir. */
    if (psd_dir) {
        a->psd_dir = strdup(psd_dir);
    } else if (strcmp(a->input, "-") != 0 && strrchr(a->input, '/')) {
        const size_t len = (size_t)(strrchr(a->input, '/') - a->input);
        a->psd_dir = malloc(len + 2);
        if (a->psd_dir) snprintf(a->psd_dir, len + 2, "%.*s", (int)(len ? len : 1), len ? a->input : "/");
    }
    a->defaults.psd_dir = a->psd_dir;
    return 0;
}

/* ---- input and output files ---- */

/* The whole of a file ('-': stdin). 0, or EXIT_USAGE after a message. */
static int read_all(const char *path, char **bytes, size_t *len) {
    char shown[CLI_SHOWN_SIZE];
    cli_printable(path, shown, sizeof shown);
    FILE *f = strcmp(path, "-") ? fopen(path, "rb") : stdin;
    struct stat st;
    if (f && fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
        fclose(f);
        fprintf(stderr, "rcpack: batch: input '%s': is a directory\n", shown);
        return EXIT_USAGE;
    }
    if (!f) {
        fprintf(stderr, "rcpack: batch: input '%s': cannot open: %s\n", shown, strerror(errno));
        return EXIT_USAGE;
    }
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap + 1);
    while (buf) {
        const size_t got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (n < cap) break;
        char *bigger = realloc(buf, 2 * cap + 1);
        if (!bigger) {
            free(buf);
            buf = NULL;
            break;
        }
        buf = bigger;
        cap *= 2;
    }
    const int failed = !buf || ferror(f);
    const int e = errno;
    if (f != stdin) fclose(f);
    if (failed) {
        free(buf);
        fprintf(stderr, "rcpack: batch: input '%s': cannot read: %s\n", shown, buf ? strerror(e) : "out of memory");
        return EXIT_USAGE;
    }
    buf[n] = '\0';
    *bytes = buf;
    *len = n;
    return 0;
}

/* The psd files the jobs read, by path and content (a file that cannot be
 * read counts as such): resuming a run whose files changed is refused. */
static unsigned long long psd_fingerprint(const struct batch_input *in, size_t *files) {
    unsigned long long h = BATCH_FNV_START;
    *files = 0;
    char buf[1 << 15];
    for (size_t i = 0; i < in->n_jobs; ++i) {
        const struct batch_job *job = &in->jobs[i];
        if (job->error && !job->each_error) continue;
        for (size_t k = 0; k < job->opt.n_components; ++k) {
            const char *path = job->opt.components[k].psd_path;
            if (!path) continue;
            ++*files;
            h = batch_fnv1a64(path, strlen(path) + 1, h);
            FILE *f = fopen(path, "rb");
            if (!f) {
                h = batch_fnv1a64("\0missing", 8, h);
                continue;
            }
            size_t got;
            while ((got = fread(buf, 1, sizeof buf, f)) > 0) h = batch_fnv1a64(buf, got, h);
            fclose(f);
        }
    }
    return h;
}

/* "columns": "each": rank 0 (or the only process) reads the files' columns
 * and every rank expands its jobs by the same plan, so that job indices
 * mean the same jobs everywhere. Called by every rank. 0, or an exit status
 * after a message. */
static int expand_columns(struct batch_input *in, int rank, int size) {
    char *plan = NULL;
    size_t len = 0;
    int status = 0;
    if (rank == 0 && !(plan = batch_columns_plan(in, &len))) status = EXIT_FAILED;
#if RCPACK_WITH_MPI
    if (size > 1) {
        long long shared[2] = {status, (long long)len};
        MPI_Bcast(shared, 2, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
        status = (int)shared[0];
        len = (size_t)shared[1];
        if (status == 0 && rank != 0 && !(plan = malloc(len + 1))) MPI_Abort(MPI_COMM_WORLD, EXIT_FAILED);
        for (size_t off = 0; status == 0 && off < len; off += 1 << 30) {
            const size_t chunk = len - off < (1u << 30) ? len - off : (1u << 30);
            MPI_Bcast(plan + off, (int)chunk, MPI_CHAR, 0, MPI_COMM_WORLD);
        }
    }
#else
    (void)size;
#endif
    char err[BATCH_ERROR_SIZE];
    if (status == 0 && batch_expand_columns(in, plan, len, err) != 0) {
        fprintf(stderr, "rcpack: batch: %s\n", err);
        status = EXIT_FAILED;
#if RCPACK_WITH_MPI
        if (size > 1) MPI_Abort(MPI_COMM_WORLD, EXIT_FAILED); /* the ranks would disagree on the jobs */
#endif
    } else if (status != 0 && rank == 0) {
        fprintf(stderr, "rcpack: batch: out of memory reading the columns of the \"columns\": \"each\" files\n");
    }
    free(plan);
    return status;
}

/* Writes all of buf. 0, or errno. */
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

struct output {
    int fd;
    int regular;      /* a regular file: a failed row is truncated away */
    off_t size;       /* bytes of whole rows written so far */
    const char *path; /* NULL: stdout */
};

/* An exclusive lock on an output file, so that two runs never append to
 * one file. 1 if taken. */
static int lock_output(int fd, const char *shown) {
    if (flock(fd, LOCK_EX | LOCK_NB) == 0) return 1;
    if (errno == EWOULDBLOCK)
        fprintf(stderr, "rcpack: batch: -o '%s': another rcpack batch run is writing it\n", shown);
    else
        fprintf(stderr, "rcpack: batch: -o '%s': cannot lock: %s\n", shown, strerror(errno));
    return 0;
}

/* Opens the output and, unless resuming, writes its head; on --resume,
 * checks the existing rows and sets *start. 0, or EXIT_USAGE after a
 * message, an existing file as it was. --overwrite writes the head to a
 * new file next to it and renames that over it, so a failed start keeps
 * the old one. */
static int open_output(const struct batch_args *a, const char *head, enum batch_format format,
                       const struct batch_input *in, struct output *o, size_t *start, size_t *failed_before) {
    char shown[CLI_SHOWN_SIZE];
    memset(o, 0, sizeof *o);
    o->fd = -1;
    o->path = a->output;
    *start = 0;
    *failed_before = 0;
    const size_t head_len = strlen(head);
    if (!a->output) {
        o->fd = STDOUT_FILENO;
        const int e = write_all(o->fd, head, head_len);
        if (e) {
            fprintf(stderr, "rcpack: batch: writing to stdout failed: %s\n", strerror(e));
            return EXIT_USAGE;
        }
        return 0;
    }
    cli_printable(a->output, shown, sizeof shown);
    struct stat st, in_st;
    const int exists = stat(a->output, &st) == 0;
    if (exists && S_ISDIR(st.st_mode)) {
        fprintf(stderr, "rcpack: batch: -o '%s': is a directory\n", shown);
        return EXIT_USAGE;
    }
    if (exists && strcmp(a->input, "-") && stat(a->input, &in_st) == 0 && in_st.st_dev == st.st_dev &&
        in_st.st_ino == st.st_ino) {
        fprintf(stderr, "rcpack: batch: -o '%s' is the input file\n", shown);
        return EXIT_USAGE;
    }
    o->regular = !exists || S_ISREG(st.st_mode);
    if (a->resume && !o->regular) {
        fprintf(stderr, "rcpack: batch: --resume '%s': not a regular file (nothing to continue)\n", shown);
        return EXIT_USAGE;
    }
    if (exists && o->regular && st.st_size > 0 && !a->resume && !a->overwrite) {
        fprintf(stderr,
                "rcpack: batch: -o '%s' exists (%lld bytes): --resume continues it, --overwrite replaces it\n",
                shown, (long long)st.st_size);
        return EXIT_USAGE;
    }
    int old_fd = -1; /* the existing file, locked */
    if (exists && o->regular) {
        old_fd = open(a->output, a->resume ? O_WRONLY | O_APPEND : O_RDONLY);
        if (old_fd < 0) {
            fprintf(stderr, "rcpack: batch: -o '%s': cannot open: %s\n", shown, strerror(errno));
            return EXIT_USAGE;
        }
        if (!lock_output(old_fd, shown)) {
            close(old_fd);
            return EXIT_USAGE;
        }
    }
    if (a->resume && old_fd >= 0) {
        char *old = NULL;
        size_t len = 0, keep = 0;
        int s = read_all(a->output, &old, &len);
        char err[BATCH_ERROR_SIZE];
        if (s == 0) {
            s = batch_resume_point(old, len, head, format, in, start, &keep, failed_before, err);
            if (s != 0)
                fprintf(stderr, "rcpack: batch: --resume '%s': %s; the file is left as it was\n", shown, err);
        }
        free(old);
        if (s == 0 && keep < len && len > 0) {
            fprintf(stderr, "rcpack: batch: --resume '%s': dropping a row cut short at its end (%zu bytes)\n", shown,
                    len - keep);
            if (ftruncate(old_fd, (off_t)keep) != 0) {
                fprintf(stderr, "rcpack: batch: --resume '%s': cannot truncate: %s\n", shown, strerror(errno));
                s = EXIT_USAGE;
            }
        }
        if (s == 0 && len == 0) { /* an empty file: a new run */
            const int e = write_all(old_fd, head, head_len);
            if (e) {
                if (ftruncate(old_fd, 0) != 0) { /* as it was: empty */
                }
                fprintf(stderr, "rcpack: batch: -o '%s': cannot write: %s\n", shown, strerror(e));
                s = EXIT_USAGE;
            }
            keep = head_len;
        }
        if (s != 0) {
            close(old_fd);
            return EXIT_USAGE;
        }
        o->fd = old_fd;
        o->size = (off_t)keep;
        return 0;
    }
    if (old_fd >= 0 && st.st_size > 0) { /* --overwrite: a new file renamed over the old one */
        char *tmp = malloc(strlen(a->output) + sizeof ".rcpack-XXXXXX");
        if (tmp) sprintf(tmp, "%s.rcpack-XXXXXX", a->output);
        const int fd = tmp ? mkstemp(tmp) : -1;
        int e = fd < 0 ? (tmp ? errno : ENOMEM) : 0;
        if (fd >= 0) {
            if (fchmod(fd, st.st_mode & 07777) != 0) { /* mkstemp made it 0600: best effort */
            }
            e = write_all(fd, head, head_len);
            if (!e && (flock(fd, LOCK_EX | LOCK_NB) != 0 || rename(tmp, a->output) != 0)) e = errno;
            if (e) {
                close(fd);
                unlink(tmp);
            }
        }
        free(tmp);
        close(old_fd);
        if (e) {
            fprintf(stderr, "rcpack: batch: -o '%s': cannot write a new file next to it: %s; the old one is kept\n",
                    shown, strerror(e));
            return EXIT_USAGE;
        }
        o->fd = fd;
        o->size = (off_t)head_len;
        return 0;
    }
    if (old_fd >= 0) close(old_fd); /* an empty file: written in place */
    /* A new file (never one that appeared since the stat), an empty one, or
     * a device or pipe, written in place. */
    o->fd = open(a->output, O_WRONLY | O_APPEND | (!exists ? O_CREAT | O_EXCL : 0) | (o->regular ? O_TRUNC : 0), 0666);
    if (o->fd < 0) {
        fprintf(stderr, "rcpack: batch: -o '%s': cannot open for writing: %s\n", shown, strerror(errno));
        return EXIT_USAGE;
    }
    if (o->regular && !lock_output(o->fd, shown)) {
        close(o->fd);
        return EXIT_USAGE;
    }
    const int e = write_all(o->fd, head, head_len);
    if (e) {
        fprintf(stderr, "rcpack: batch: -o '%s': cannot write: %s\n", shown, strerror(e));
        close(o->fd);
        if (!exists) unlink(a->output);
        return EXIT_USAGE;
    }
    o->size = (off_t)head_len;
    return 0;
}

/* One row onto the output; on failure, the partial row is truncated away
 * and the run ends with exit status 2 (the rows before it are kept). */
static void write_row_or_die(struct output *o, const struct batch_row *row) {
    const int e = write_all(o->fd, row->text, row->len);
    if (!e) {
        o->size += (off_t)row->len;
        return;
    }
    if (o->regular && o->path && ftruncate(o->fd, o->size) != 0) { /* best effort: the rows before stay */
    }
    char shown[CLI_SHOWN_SIZE];
    fprintf(stderr, "\nrcpack: batch: %s '%s': write failed: %s; the rows before are kept (--resume continues)\n",
            o->path ? "-o" : "stdout", o->path ? cli_printable(o->path, shown, sizeof shown) : "", strerror(e));
#if RCPACK_WITH_MPI
    int mpi = 0;
    MPI_Initialized(&mpi);
    if (mpi) MPI_Abort(MPI_COMM_WORLD, EXIT_USAGE);
#endif
    _exit(EXIT_USAGE); /* the worker threads may be in a job: no clean-up */
}

/* ---- the pool ---- */

struct pool {
    const struct batch_input *in;
    enum batch_format format;
    pthread_mutex_t lock;
    pthread_cond_t main_wake, work_wake;
    /* Where jobs come from: the counter next..n_jobs (one process, rank 0),
     * or a queue filled by the main thread (other ranks). */
    int from_queue;
    size_t next;
    size_t *queue, q_head, q_tail;
    int exhausted;
    /* Rows: done[i] once job i's row is in rows[i]; finished: the order the
     * jobs finished in (what the other ranks send on). */
    struct batch_row *rows;
    unsigned char *done;
    size_t *finished, f_head, f_tail;
    int out_of_memory;
};

static void *worker(void *arg) {
    struct pool *p = arg;
    for (;;) {
        pthread_mutex_lock(&p->lock);
        size_t i = SIZE_MAX;
        for (;;) {
            if (!p->from_queue) {
                if (p->next < p->in->n_jobs) i = p->next++;
                break;
            }
            if (p->q_head < p->q_tail) {
                i = p->queue[p->q_head++];
                break;
            }
            if (p->exhausted) break;
            pthread_cond_wait(&p->work_wake, &p->lock);
        }
        pthread_mutex_unlock(&p->lock);
        if (i == SIZE_MAX) return NULL;
        struct batch_row row;
        const int s = batch_run_job(&p->in->jobs[i], p->format, &row);
        pthread_mutex_lock(&p->lock);
        if (s != 0) p->out_of_memory = 1;
        p->rows[i] = row;
        p->done[i] = 1;
        p->finished[p->f_tail++] = i;
        pthread_cond_signal(&p->main_wake);
        pthread_mutex_unlock(&p->lock);
    }
}

static void wait_a_while(struct pool *p, double seconds) {
    struct timespec until;
    clock_gettime(CLOCK_REALTIME, &until);
    const long ns = until.tv_nsec + (long)(seconds * 1e9);
    until.tv_sec += ns / 1000000000L;
    until.tv_nsec = ns % 1000000000L;
    pthread_cond_timedwait(&p->main_wake, &p->lock, &until);
}

/* The progress line: jobs done, failed, rate, time left. */
struct meter {
    int on, shown;
    double t0, last;
    size_t start, total;
};

static void meter_show(struct meter *m, size_t written, size_t failed, int final) {
    if (!m->on) return;
    const double t = cli_now();
    if (!final && (t - m->t0 < 1.0 || t - m->last < 0.5)) return;
    if (final && !m->shown) return;
    m->last = t;
    m->shown = 1;
    const double rate = (double)(written - m->start) / (t - m->t0 > 1e-9 ? t - m->t0 : 1e-9);
    char left[48] = "";
    if (!final && rate > 0.0) {
        const double s = (double)(m->total - written) / rate;
        if (s < 120) snprintf(left, sizeof left, ", %.0f s left", s);
        else if (s < 7200) snprintf(left, sizeof left, ", %.0f min left", s / 60);
        else snprintf(left, sizeof left, ", %.1f h left", s / 3600);
    }
    fprintf(stderr, "\rrcpack batch: %zu/%zu jobs, %zu not ok, %.1f jobs/s%s%s\033[K%s", written, m->total, failed,
            rate, left, final ? ", done" : "", final ? "\n" : "");
    fflush(stderr);
}

/* Writes the rows that are ready, in order, from *written on. */
static void write_ready(struct pool *p, struct output *o, size_t *written, size_t *failed) {
    for (;;) {
        pthread_mutex_lock(&p->lock);
        const int ready = *written < p->in->n_jobs && p->done[*written];
        struct batch_row row = ready ? p->rows[*written] : (struct batch_row){NULL, 0, 0};
        if (ready) p->rows[*written].text = NULL;
        pthread_mutex_unlock(&p->lock);
        if (!ready) return;
        if (row.text) {
            write_row_or_die(o, &row);
            free(row.text);
        }
        if (!row.ok) ++*failed;
        ++*written;
    }
}

#if RCPACK_WITH_MPI
enum { TAG_REQUEST = 1, TAG_JOB = 2, TAG_ROW = 3, TAG_DONE = 4 };

static int under_mpi_launcher(void) {
    return getenv("OMPI_COMM_WORLD_SIZE") || getenv("PMIX_RANK") || getenv("PMI_RANK") || getenv("PMI_SIZE");
}

/* Rank 0: answers requests and takes rows from the other ranks. Returns 1
 * if it handled a message. */
static int serve(struct pool *p, int *ranks_done) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (!flag) return 0;
    if (st.MPI_TAG == TAG_REQUEST || st.MPI_TAG == TAG_DONE) {
        int dummy;
        MPI_Recv(&dummy, 1, MPI_INT, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (st.MPI_TAG == TAG_DONE) {
            ++*ranks_done;
            return 1;
        }
        pthread_mutex_lock(&p->lock);
        long long i = p->next < p->in->n_jobs ? (long long)p->next++ : -1;
        pthread_mutex_unlock(&p->lock);
        MPI_Send(&i, 1, MPI_LONG_LONG, st.MPI_SOURCE, TAG_JOB, MPI_COMM_WORLD);
        return 1;
    }
    int count = 0;
    MPI_Get_count(&st, MPI_CHAR, &count);
    char *buf = malloc((size_t)count + 1);
    if (!buf) {
        fprintf(stderr, "rcpack: batch: out of memory for a row\n");
        MPI_Abort(MPI_COMM_WORLD, EXIT_FAILED);
    }
    MPI_Recv(buf, count, MPI_CHAR, st.MPI_SOURCE, TAG_ROW, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    long long i;
    memcpy(&i, buf, sizeof i);
    struct batch_row row = {NULL, (size_t)count - sizeof i - 1, buf[sizeof i] != 0};
    row.text = malloc(row.len + 1);
    if (!row.text || i < 0 || (size_t)i >= p->in->n_jobs) {
        fprintf(stderr, "rcpack: batch: a bad row message from rank %d\n", st.MPI_SOURCE);
        MPI_Abort(MPI_COMM_WORLD, EXIT_FAILED);
    }
    memcpy(row.text, buf + sizeof i + 1, row.len);
    row.text[row.len] = '\0';
    free(buf);
    pthread_mutex_lock(&p->lock);
    p->rows[i] = row;
    p->done[i] = 1;
    pthread_mutex_unlock(&p->lock);
    return 1;
}

/* A rank other than 0: asks for jobs while its threads have room (one
 * request in flight, non-blocking, so that the main thread sleeps instead
 * of spinning in MPI while rank 0 answers), sends each row to rank 0 as it
 * finishes, then says it is done. */
static void work_for_rank0(struct pool *p, int threads) {
    size_t outstanding = 0;
    int asking = 0, dummy = 0;
    long long answer = 0;
    MPI_Request req[2];
    for (;;) {
        int busy = 0;
        if (!asking && !p->exhausted && outstanding < (size_t)threads + 1) {
            MPI_Isend(&dummy, 1, MPI_INT, 0, TAG_REQUEST, MPI_COMM_WORLD, &req[0]);
            MPI_Irecv(&answer, 1, MPI_LONG_LONG, 0, TAG_JOB, MPI_COMM_WORLD, &req[1]);
            asking = 1;
        }
        if (asking) {
            int flag = 0;
            MPI_Testall(2, req, &flag, MPI_STATUSES_IGNORE);
            if (flag) {
                asking = 0;
                busy = 1;
                pthread_mutex_lock(&p->lock);
                if (answer < 0) p->exhausted = 1;
                else p->queue[p->q_tail++] = (size_t)answer, ++outstanding;
                pthread_cond_broadcast(&p->work_wake);
                pthread_mutex_unlock(&p->lock);
            }
        }
        for (;;) {
            pthread_mutex_lock(&p->lock);
            const int any = p->f_head < p->f_tail;
            const size_t i = any ? p->finished[p->f_head++] : 0;
            struct batch_row row = any ? p->rows[i] : (struct batch_row){NULL, 0, 0};
            if (any) p->rows[i].text = NULL;
            pthread_mutex_unlock(&p->lock);
            if (!any) break;
            const size_t len = sizeof(long long) + 1 + row.len;
            char *buf = malloc(len);
            if (!buf || !row.text || len > INT_MAX) {
                fprintf(stderr, "rcpack: batch: out of memory for a row\n");
                MPI_Abort(MPI_COMM_WORLD, EXIT_FAILED);
            }
            const long long li = (long long)i;
            memcpy(buf, &li, sizeof li);
            buf[sizeof li] = (char)row.ok;
            memcpy(buf + sizeof li + 1, row.text, row.len);
            MPI_Send(buf, (int)len, MPI_CHAR, 0, TAG_ROW, MPI_COMM_WORLD);
            free(buf);
            free(row.text);
            --outstanding;
            busy = 1;
        }
        if (p->exhausted && outstanding == 0 && !asking) break;
        if (!busy) {
            pthread_mutex_lock(&p->lock);
            if (p->f_head == p->f_tail) wait_a_while(p, asking ? 0.0005 : 0.05);
            pthread_mutex_unlock(&p->lock);
        }
    }
    MPI_Send(&dummy, 1, MPI_INT, 0, TAG_DONE, MPI_COMM_WORLD);
}
#endif

/* The cores this process may run on. */
static int cores(void) {
    cpu_set_t set;
    if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0) return CPU_COUNT(&set);
    const long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n > 0 ? (int)n : 1;
}

/* Runs jobs start.. with threads workers; rank 0 (or the only process)
 * writes rows onto o. Returns the number of jobs not ok (rank 0). */
static size_t run(const struct batch_input *in, enum batch_format format, int threads, size_t start,
                  struct output *o, int rank, int size, int progress) {
    struct pool p;
    memset(&p, 0, sizeof p);
    p.in = in;
    p.format = format;
    p.next = start;
    p.from_queue = rank != 0;
    const size_t n = in->n_jobs;
    p.rows = calloc(n ? n : 1, sizeof *p.rows);
    p.done = calloc(n ? n : 1, 1);
    p.finished = malloc((n ? n : 1) * sizeof *p.finished);
    p.queue = malloc((n ? n : 1) * sizeof *p.queue);
    pthread_t *tids = malloc((size_t)threads * sizeof *tids);
    if (!p.rows || !p.done || !p.finished || !p.queue || !tids) {
        fprintf(stderr, "rcpack: batch: out of memory for %zu jobs\n", n);
        exit(EXIT_FAILED);
    }
    pthread_mutex_init(&p.lock, NULL);
    pthread_cond_init(&p.main_wake, NULL);
    pthread_cond_init(&p.work_wake, NULL);
    int started = 0;
    for (int t = 0; t < threads; ++t)
        if (pthread_create(&tids[started], NULL, worker, &p) == 0) ++started;
    if (started == 0) {
        fprintf(stderr, "rcpack: batch: cannot start a thread\n");
        exit(EXIT_FAILED);
    }
    size_t written = start, failed = 0;
#if RCPACK_WITH_MPI
    if (rank != 0) {
        work_for_rank0(&p, started);
        written = n;
    }
#else
    (void)size;
#endif
    struct meter m = {progress, 0, cli_now(), 0.0, start, n};
    int ranks_done = 0;
    while (rank == 0) {
        write_ready(&p, o, &written, &failed);
        meter_show(&m, written, failed, 0);
        int handled = 0;
#if RCPACK_WITH_MPI
        if (size > 1)
            while (serve(&p, &ranks_done)) handled = 1;
#endif
        if (written == n && ranks_done == size - 1) break;
        if (!handled) {
            pthread_mutex_lock(&p.lock);
            if (!(written < n && p.done[written])) wait_a_while(&p, size > 1 ? 0.001 : 0.25);
            pthread_mutex_unlock(&p.lock);
        }
    }
    meter_show(&m, written, failed, 1);
    for (int t = 0; t < started; ++t) pthread_join(tids[t], NULL);
    if (p.out_of_memory) {
        fprintf(stderr, "rcpack: batch: out of memory formatting a row\n");
        failed += 1;
    }
    for (size_t i = 0; i < n; ++i) free(p.rows[i].text);
    free(p.rows);
    free(p.done);
    free(p.finished);
    free(p.queue);
    free(tids);
    pthread_mutex_destroy(&p.lock);
    pthread_cond_destroy(&p.main_wake);
    pthread_cond_destroy(&p.work_wake);
    return failed;
}

int cmd_batch(int argc, char **argv) {
    struct batch_args a;
    int status = parse_args(argc, argv, &a);
    if (status == -1) {
        fputs(batch_usage, stdout);
        free(a.psd_dir);
        return flush_stdout();
    }
    if (status != 0) {
        free(a.psd_dir);
        return status;
    }
    int rank = 0, size = 1, local_size = 1;
#if RCPACK_WITH_MPI
    const int mpi = under_mpi_launcher();
    if (mpi) {
        int provided = 0;
        MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
        MPI_Comm_size(MPI_COMM_WORLD, &size);
        MPI_Comm node;
        MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
        MPI_Comm_size(node, &local_size);
        MPI_Comm_free(&node);
        if (provided < MPI_THREAD_FUNNELED) {
            if (rank == 0) fprintf(stderr, "rcpack: batch: the MPI library gives no MPI_THREAD_FUNNELED\n");
            MPI_Finalize();
            return EXIT_FAILED;
        }
    }
#endif
    char *bytes = NULL, *head = NULL;
    size_t len = 0, start = 0, failed_before = 0;
    struct batch_input in = {NULL, 0};
    struct output o = {-1, 0, 0, NULL};
    enum batch_format in_format = BATCH_CSV, out_format = BATCH_CSV;
    long long shared[3] = {0, 0, 0}; /* status, input length, input format */
    if (rank == 0) {
        status = read_all(a.input, &bytes, &len);
        if (status == 0) {
            in_format = a.input_format >= 0 ? (enum batch_format)a.input_format
                                            : batch_guess_format(strcmp(a.input, "-") ? a.input : NULL, bytes, len);
            shared[1] = (long long)len;
            shared[2] = in_format;
        }
    }
#if RCPACK_WITH_MPI
    if (size > 1) {
        shared[0] = status;
        MPI_Bcast(shared, 3, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
        status = (int)shared[0];
        if (status == 0 && rank != 0) {
            len = (size_t)shared[1];
            in_format = (enum batch_format)shared[2];
            bytes = malloc(len + 1);
            if (!bytes) MPI_Abort(MPI_COMM_WORLD, EXIT_FAILED);
            bytes[len] = '\0';
        }
        for (size_t off = 0; status == 0 && off < len; off += 1 << 30) {
            const size_t chunk = len - off < (1u << 30) ? len - off : (1u << 30);
            MPI_Bcast(bytes + off, (int)chunk, MPI_CHAR, 0, MPI_COMM_WORLD);
        }
    }
#endif
    if (status == 0) {
        out_format = a.output_format >= 0 ? (enum batch_format)a.output_format : BATCH_CSV;
        if (a.output_format < 0 && a.output) batch_format_of_name(a.output, &out_format);
        char err[BATCH_ERROR_SIZE];
        if (batch_parse(bytes, len, in_format, &a.defaults, &in, err) != 0) {
            char shown[CLI_SHOWN_SIZE];
            if (rank == 0)
                fprintf(stderr, "rcpack: batch: input '%s' (%s): %s\n", cli_printable(a.input, shown, sizeof shown),
                        in_format == BATCH_CSV ? "CSV" : "JSON Lines", err);
            status = EXIT_USAGE;
        }
    }
    if (status == 0) status = expand_columns(&in, rank, size);
    if (status == 0 && rank == 0) {
        size_t psd_files = 0;
        const unsigned long long psd_hash = psd_fingerprint(&in, &psd_files);
        head = batch_output_head(out_format, bytes, len, in.n_jobs, &a.defaults, psd_hash, psd_files);
        if (!head) {
            fprintf(stderr, "rcpack: batch: out of memory\n");
            status = EXIT_FAILED;
        } else {
            status = open_output(&a, head, out_format, &in, &o, &start, &failed_before);
        }
    }
#if RCPACK_WITH_MPI
    if (size > 1) MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
#endif
    size_t failed = 0;
    if (status == 0) {
        int threads = a.threads;
        if (threads == 0) {
            threads = cores() / (local_size > 0 ? local_size : 1);
            if (threads < 1) threads = 1;
        }
        if ((size_t)threads > in.n_jobs && in.n_jobs > 0) threads = (int)in.n_jobs;
        if (threads < 1) threads = 1;
        const int progress = rank == 0 && a.progress && isatty(STDERR_FILENO);
        failed = run(&in, out_format, threads, start, &o, rank, size, progress);
        if (rank == 0 && o.path && close(o.fd) != 0) {
            char shown[CLI_SHOWN_SIZE];
            fprintf(stderr, "rcpack: batch: -o '%s': %s\n", cli_printable(o.path, shown, sizeof shown),
                    strerror(errno));
            status = EXIT_USAGE;
        }
        if (status == 0) status = failed + failed_before ? EXIT_FAILED : 0;
    }
    batch_input_free(&in);
    free(bytes);
    free(head);
    free(a.psd_dir);
#if RCPACK_WITH_MPI
    if (mpi) MPI_Finalize();
    if (rank != 0) status = 0; /* rank 0's status is the run's */
#endif
    return status;
}
