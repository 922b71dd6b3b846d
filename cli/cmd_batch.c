/* SPDX-License-Identifier: MIT */
/* rcpack batch: jobs from JSON Lines or CSV, rows out in input order (see
 * docs/batch.md). The whole input is read and parsed first (one process,
 * or rank 0, which broadcasts it so that every rank parses the same jobs);
 * jobs that expand into columns are expanded by one plan, made by rank 0;
 * then the jobs run (batch_pool.c) and rank 0 writes their rows onto the
 * output (batch_output.c). */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "batch_jobs.h"
#include "batch_output.h"
#include "batch_pool.h"
#include "batch_rows.h"
#include "cli_commands.h"
#include "cli_common.h"

#if RCPACK_WITH_MPI
#include <mpi.h>
#endif

/* One run of the command. */
struct batch_command {
    const struct cli_options *opt;
    struct batch_ranks ranks;
    char *bytes; /* the input (every rank) */
    size_t len;
    enum batch_format in_format, out_format;
    struct batch_defaults defaults;
    struct batch_input in;
    char *head; /* rank 0: the output's first line(s) */
    struct cli_output out;
    size_t start, failed_before; /* --resume: the jobs done before, and of them those not ok */
};

/* ---- ranks ---- */

#if RCPACK_WITH_MPI
static int under_mpi_launcher(void) {
    return getenv("OMPI_COMM_WORLD_SIZE") || getenv("PMIX_RANK") || getenv("PMI_RANK") || getenv("PMI_SIZE");
}
#endif

/* Under mpirun or srun: MPI, and this rank's place. 0, or 1 after a message. */
static int start_ranks(struct batch_ranks *r) {
    r->rank = 0;
    r->size = r->local_size = 1;
    r->mpi = 0;
#if RCPACK_WITH_MPI
    if (!under_mpi_launcher()) return 0;
    int provided = 0;
    MPI_Init_thread(NULL, NULL, MPI_THREAD_FUNNELED, &provided);
    r->mpi = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &r->rank);
    MPI_Comm_size(MPI_COMM_WORLD, &r->size);
    MPI_Comm node;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
    MPI_Comm_size(node, &r->local_size);
    MPI_Comm_free(&node);
    if (provided >= MPI_THREAD_FUNNELED) return 0;
    if (r->rank == 0) fprintf(stderr, "rcpack: batch: the MPI library gives no MPI_THREAD_FUNNELED\n");
    return EXIT_FAILED;
#else
    return 0;
#endif
}

/* Rank 0's status (and, if it is 0, its *len bytes of *bytes) to every
 * rank; the others allocate theirs. Returns the status. */
static int broadcast(const struct batch_ranks *r, int status, char **bytes, size_t *len) {
#if RCPACK_WITH_MPI
    if (r->size == 1) return status;
    long long shared[2] = {status, len ? (long long)*len : 0};
    MPI_Bcast(shared, 2, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
    status = (int)shared[0];
    if (status != 0 || !bytes) return status;
    *len = (size_t)shared[1];
    if (r->rank != 0 && !(*bytes = calloc(*len + 1, 1))) MPI_Abort(MPI_COMM_WORLD, EXIT_FAILED);
    for (size_t off = 0; off < *len; off += 1 << 30) {
        const size_t chunk = *len - off < (1u << 30) ? *len - off : (1u << 30);
        MPI_Bcast(*bytes + off, (int)chunk, MPI_CHAR, 0, MPI_COMM_WORLD);
    }
#else
    (void)r, (void)bytes, (void)len;
#endif
    return status;
}

/* ---- the input ---- */

/* The whole of a file ("-": stdin). 0, or EXIT_USAGE after a message. */
static int read_all(const char *path, char **bytes, size_t *len) {
    const struct cli_shown shown = cli_shown(path);
    FILE *f = strcmp(path, "-") ? fopen(path, "rb") : stdin;
    struct stat st;
    if (!f) {
        fprintf(stderr, "rcpack: batch: input '%s': cannot open: %s\n", shown.s, strerror(errno));
        return EXIT_USAGE;
    }
    if (fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
        fclose(f);
        fprintf(stderr, "rcpack: batch: input '%s': is a directory\n", shown.s);
        return EXIT_USAGE;
    }
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap + 1);
    while (buf && (n += fread(buf + n, 1, cap - n, f)) == cap) {
        char *bigger = realloc(buf, 2 * cap + 1);
        if (!bigger) free(buf);
        buf = bigger;
        cap *= 2;
    }
    const int failed = !buf || ferror(f), e = errno;
    if (f != stdin) fclose(f);
    if (failed) {
        fprintf(stderr, "rcpack: batch: input '%s': cannot read: %s\n", shown.s, buf ? strerror(e) : "out of memory");
        free(buf);
        return EXIT_USAGE;
    }
    buf[n] = '\0';
    *bytes = buf;
    *len = n;
    return 0;
}

/* Rank 0 reads INPUT and its format; every rank gets both. */
static int read_input(struct batch_command *b) {
    const struct cli_batch_options *o = &b->opt->batch;
    int status = 0;
    long long format = 0;
    if (b->ranks.rank == 0 && (status = read_all(o->input, &b->bytes, &b->len)) == 0)
        format = o->input_format != CLI_FORMAT_UNSET
                     ? o->input_format
                     : (int)batch_guess_format(strcmp(o->input, "-") ? o->input : NULL, b->bytes, b->len);
    status = broadcast(&b->ranks, status, &b->bytes, &b->len);
#if RCPACK_WITH_MPI
    if (b->ranks.size > 1) MPI_Bcast(&format, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
#endif
    b->in_format = (enum batch_format)format;
    return status;
}

/* The jobs of the input, and the output's format (--output-format, else
 * OUTPUT's name, else CSV). */
static int parse_jobs(struct batch_command *b) {
    const struct cli_batch_options *o = &b->opt->batch;
    b->defaults = (struct batch_defaults){b->opt->tol, b->opt->n, o->psd_dir};
    b->out_format = o->output_format != CLI_FORMAT_UNSET ? (enum batch_format)o->output_format : BATCH_CSV;
    if (o->output_format == CLI_FORMAT_UNSET && o->output) batch_format_of_name(o->output, &b->out_format);
    struct cli_text err = CLI_TEXT_INIT;
    const int status = batch_parse(b->bytes, b->len, b->in_format, &b->defaults, &b->in, &err);
    if (status != 0 && b->ranks.rank == 0)
        fprintf(stderr, "rcpack: batch: input '%s' (%s): %s\n", cli_shown(o->input).s,
                b->in_format == BATCH_CSV ? "CSV" : "JSON Lines", cli_text_str(&err));
    cli_text_free(&err);
    return status ? EXIT_USAGE : 0;
}

/* "columns": "each": rank 0 (or the only process) reads the files' columns
 * and every rank expands its jobs by the same plan, so that job indices
 * mean the same jobs everywhere. */
static int expand_columns(struct batch_command *b) {
    char *plan = NULL;
    size_t len = 0;
    int status = b->ranks.rank == 0 && !(plan = batch_columns_plan(&b->in, &len)) ? EXIT_FAILED : 0;
    if (status != 0)
        fprintf(stderr, "rcpack: batch: out of memory reading the columns of the \"columns\": \"each\" files\n");
    status = broadcast(&b->ranks, status, &plan, &len);
    struct cli_text err = CLI_TEXT_INIT;
    if (status == 0 && batch_expand_columns(&b->in, plan, len, &err) != 0) {
        fprintf(stderr, "rcpack: batch: %s\n", cli_text_str(&err));
        status = EXIT_FAILED;
#if RCPACK_WITH_MPI
        if (b->ranks.size > 1) MPI_Abort(MPI_COMM_WORLD, EXIT_FAILED); /* the ranks would disagree on the jobs */
#endif
    }
    cli_text_free(&err);
    free(plan);
    return status;
}

/* ---- the output ---- */

/* The psd files the jobs read, by path and content (a file that cannot be
 * read counts as such): resuming a run whose files changed is refused. */
static unsigned long long psd_fingerprint(const struct batch_input *in, size_t *files) {
    unsigned long long h = BATCH_FNV_START;
    *files = 0;
    char buf[1 << 15]; /* a file is read through it */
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
            for (size_t got; (got = fread(buf, 1, sizeof buf, f)) > 0;) h = batch_fnv1a64(buf, got, h);
            fclose(f);
        }
    }
    return h;
}

/* Rank 0: the head that names the run, and the output opened with it. */
static int open_output(struct batch_command *b) {
    size_t psd_files = 0;
    const unsigned long long psd_hash = psd_fingerprint(&b->in, &psd_files);
    b->head = batch_output_head(b->out_format, b->bytes, b->len, b->in.n_jobs, &b->defaults, psd_hash, psd_files);
    if (!b->head) {
        fprintf(stderr, "rcpack: batch: out of memory\n");
        return EXIT_FAILED;
    }
    return batch_open_output(b->opt, b->head, b->out_format, &b->in, &b->out, &b->start, &b->failed_before);
}

/* ---- running ---- */

/* -j, else this node's cores shared among its ranks; at most a job each. */
static int threads_for(const struct batch_command *b) {
    int threads = b->opt->batch.threads;
    if (threads == 0) threads = batch_cores() / (b->ranks.local_size > 0 ? b->ranks.local_size : 1);
    if ((size_t)threads > b->in.n_jobs && b->in.n_jobs > 0) threads = (int)b->in.n_jobs;
    return threads < 1 ? 1 : threads;
}

/* The jobs run and their rows written: 0 every job ok, 1 some not, 2 the
 * output could not be finished. */
static int run_jobs(struct batch_command *b) {
    const int rank0 = b->ranks.rank == 0;
    const int progress = rank0 && b->opt->batch.progress && isatty(STDERR_FILENO);
    const size_t failed = batch_run(&b->in, b->out_format, threads_for(b), b->start, &b->out, &b->ranks, progress);
    struct cli_text err = CLI_TEXT_INIT;
    if (rank0 && cli_output_commit(&b->out, &err) != 0) {
        fprintf(stderr, "rcpack: batch: %s\n", cli_text_str(&err));
        cli_text_free(&err);
        return EXIT_USAGE;
    }
    return failed + b->failed_before ? EXIT_FAILED : 0;
}

int cmd_batch(const struct cli_options *opt) {
    struct batch_command b;
    memset(&b, 0, sizeof b);
    b.opt = opt;
    int status = start_ranks(&b.ranks);
    if (status == 0) status = read_input(&b);
    if (status == 0) status = parse_jobs(&b);
    if (status == 0) status = expand_columns(&b);
    if (status == 0 && b.ranks.rank == 0) status = open_output(&b);
    status = broadcast(&b.ranks, status, NULL, NULL);
    if (status == 0) status = run_jobs(&b);
    cli_output_discard(&b.out);
    batch_input_free(&b.in);
    free(b.bytes);
    free(b.head);
#if RCPACK_WITH_MPI
    if (b.ranks.mpi) MPI_Finalize();
#endif
    return b.ranks.rank == 0 ? status : 0; /* rank 0's status is the run's */
}
