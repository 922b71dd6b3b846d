/* SPDX-License-Identifier: MIT */
/* rcpack batch's jobs run on threads and ranks (see batch_pool.h). */
#define _GNU_SOURCE /* sched_getaffinity, CPU_COUNT */

#include "batch_pool.h"

#include <errno.h>
#include <limits.h>
#include <pthread.h>
#include <sched.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "batch_rows.h"
#include "cli_common.h"

#if RCPACK_WITH_MPI
#include <mpi.h>
#endif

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
    fprintf(stderr, "\rrcpack batch: %zu/%zu jobs, %zu not ok, %.1f jobs/s", written, m->total, failed, rate);
    if (!final && rate > 0.0) {
        const double s = (double)(m->total - written) / rate;
        if (s < 120) fprintf(stderr, ", %.0f s left", s);
        else if (s < 7200) fprintf(stderr, ", %.0f min left", s / 60);
        else fprintf(stderr, ", %.1f h left", s / 3600);
    }
    fprintf(stderr, "%s\033[K%s", final ? ", done" : "", final ? "\n" : "");
    fflush(stderr);
}

/* One row onto the output; on failure (the output cut back to the rows
 * before it) the run ends with exit status 2: --resume continues it. */
static void write_row_or_die(struct cli_output *o, const struct batch_row *row) {
    const int e = cli_output_write(o, row->text, row->len);
    if (!e) return;
    if (o->fd == STDOUT_FILENO)
        fprintf(stderr, "\nrcpack: batch: stdout: write failed: %s\n", strerror(e));
    else
        fprintf(stderr, "\nrcpack: batch: -o '%s': write failed: %s; the rows before are kept (--resume continues)\n",
                o->shown.s, strerror(e));
#if RCPACK_WITH_MPI
    int mpi = 0;
    MPI_Initialized(&mpi);
    if (mpi) MPI_Abort(MPI_COMM_WORLD, EXIT_USAGE);
#endif
    _exit(EXIT_USAGE); /* the worker threads may be in a job: no clean-up */
}

/* Writes the rows that are ready, in order, from *written on. */
static void write_ready(struct pool *p, struct cli_output *o, size_t *written, size_t *failed) {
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


/* A rank's row (TAG_ROW: the job's index, ok, the row) into the pool. */
static void receive_row(struct pool *p, const MPI_Status *st) {
    int count = 0;
    MPI_Get_count(st, MPI_CHAR, &count);
    char *buf = malloc((size_t)count + 1);
    if (!buf) {
        fprintf(stderr, "rcpack: batch: out of memory for a row\n");
        MPI_Abort(MPI_COMM_WORLD, EXIT_FAILED);
    }
    MPI_Recv(buf, count, MPI_CHAR, st->MPI_SOURCE, TAG_ROW, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    long long i = -1;
    struct batch_row row = {NULL, 0, 0};
    if ((size_t)count > sizeof i) {
        memcpy(&i, buf, sizeof i);
        row.len = (size_t)count - sizeof i - 1;
        row.ok = buf[sizeof i] != 0;
        row.text = malloc(row.len + 1);
    }
    if (!row.text || i < 0 || (size_t)i >= p->in->n_jobs) {
        fprintf(stderr, "rcpack: batch: a bad row message from rank %d\n", st->MPI_SOURCE);
        MPI_Abort(MPI_COMM_WORLD, EXIT_FAILED);
    }
    memcpy(row.text, buf + sizeof i + 1, row.len);
    row.text[row.len] = '\0';
    free(buf);
    pthread_mutex_lock(&p->lock);
    p->rows[i] = row;
    p->done[i] = 1;
    pthread_mutex_unlock(&p->lock);
}

/* Rank 0: answers a request for a job, counts a rank done, or takes a row.
 * Returns 1 if it handled a message. */
static int serve(struct pool *p, int *ranks_done) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (!flag) return 0;
    if (st.MPI_TAG == TAG_ROW) {
        receive_row(p, &st);
        return 1;
    }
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

/* A rank other than 0: asks for jobs while its threads have room (one
 * request in flight, non-blocking, so that the main thread sleeps instead
 * of spinning in MPI while rank 0 answers), sends each row to rank 0 as it
 * finishes, then says it is done. */
/* A request for a job in flight to rank 0 (non-blocking). */
struct request {
    int asking, dummy;
    long long answer;
    MPI_Request req[2];
};

/* Its answer, if it came: a job for the queue, or none left. 1 if it did. */
static int take_answer(struct pool *p, struct request *r, size_t *outstanding) {
    int flag = 0;
    MPI_Testall(2, r->req, &flag, MPI_STATUSES_IGNORE);
    if (!flag) return 0;
    r->asking = 0;
    pthread_mutex_lock(&p->lock);
    if (r->answer < 0) p->exhausted = 1;
    else p->queue[p->q_tail++] = (size_t)r->answer, ++*outstanding;
    pthread_cond_broadcast(&p->work_wake);
    pthread_mutex_unlock(&p->lock);
    return 1;
}

/* Each row finished since, to rank 0: the job's index, ok, the row. The number sent. */
static size_t send_rows(struct pool *p) {
    size_t sent = 0;
    for (;; ++sent) {
        pthread_mutex_lock(&p->lock);
        const int any = p->f_head < p->f_tail;
        const size_t i = any ? p->finished[p->f_head++] : 0;
        struct batch_row row = any ? p->rows[i] : (struct batch_row){NULL, 0, 0};
        if (any) p->rows[i].text = NULL;
        pthread_mutex_unlock(&p->lock);
        if (!any) return sent;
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
    }
}

static void work_for_rank0(struct pool *p, int threads) {
    size_t outstanding = 0;
    struct request r = {0, 0, 0, {MPI_REQUEST_NULL, MPI_REQUEST_NULL}};
    for (;;) {
        if (!r.asking && !p->exhausted && outstanding < (size_t)threads + 1) {
            MPI_Isend(&r.dummy, 1, MPI_INT, 0, TAG_REQUEST, MPI_COMM_WORLD, &r.req[0]);
            MPI_Irecv(&r.answer, 1, MPI_LONG_LONG, 0, TAG_JOB, MPI_COMM_WORLD, &r.req[1]);
            r.asking = 1;
        }
        int busy = r.asking && take_answer(p, &r, &outstanding);
        const size_t sent = send_rows(p);
        outstanding -= sent;
        busy |= sent > 0;
        if (p->exhausted && outstanding == 0 && !r.asking) break;
        if (!busy) {
            pthread_mutex_lock(&p->lock);
            if (p->f_head == p->f_tail) wait_a_while(p, r.asking ? 0.0005 : 0.05);
            pthread_mutex_unlock(&p->lock);
        }
    }
    MPI_Send(&r.dummy, 1, MPI_INT, 0, TAG_DONE, MPI_COMM_WORLD);
}
#endif

int batch_cores(void) {
    cpu_set_t set;
    if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0) return CPU_COUNT(&set);
    const long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n > 0 ? (int)n : 1;
}

/* The pool's rows, queues and locks for the jobs of in; exits the process
 * if out of memory (nothing has been written yet). */
static void pool_init(struct pool *p, const struct batch_input *in, enum batch_format format, size_t start,
                      int rank) {
    memset(p, 0, sizeof *p);
    p->in = in;
    p->format = format;
    p->next = start;
    p->from_queue = rank != 0;
    const size_t n = in->n_jobs ? in->n_jobs : 1;
    p->rows = calloc(n, sizeof *p->rows);
    p->done = calloc(n, 1);
    p->finished = malloc(n * sizeof *p->finished);
    p->queue = malloc(n * sizeof *p->queue);
    if (!p->rows || !p->done || !p->finished || !p->queue) {
        fprintf(stderr, "rcpack: batch: out of memory for %zu jobs\n", in->n_jobs);
        exit(EXIT_FAILED);
    }
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->main_wake, NULL);
    pthread_cond_init(&p->work_wake, NULL);
}

static void pool_free(struct pool *p) {
    for (size_t i = 0; i < p->in->n_jobs; ++i) free(p->rows[i].text);
    free(p->rows);
    free(p->done);
    free(p->finished);
    free(p->queue);
    pthread_mutex_destroy(&p->lock);
    pthread_cond_destroy(&p->main_wake);
    pthread_cond_destroy(&p->work_wake);
}

/* Rank 0: writes the rows as they are ready (and, under MPI, serves the
 * other ranks) until every row is written. Returns the jobs not ok. */
static size_t write_rows(struct pool *p, struct cli_output *o, size_t start, int size, int progress) {
    const size_t n = p->in->n_jobs;
    size_t written = start, failed = 0;
    struct meter m = {progress, 0, cli_now(), 0.0, start, n};
    int ranks_done = 0;
    for (;;) {
        write_ready(p, o, &written, &failed);
        meter_show(&m, written, failed, 0);
        int handled = 0;
#if RCPACK_WITH_MPI
        if (size > 1)
            while (serve(p, &ranks_done)) handled = 1;
#endif
        if (written == n && ranks_done == size - 1) break;
        if (!handled) {
            pthread_mutex_lock(&p->lock);
            if (!(written < n && p->done[written])) wait_a_while(p, size > 1 ? 0.001 : 0.25);
            pthread_mutex_unlock(&p->lock);
        }
    }
    meter_show(&m, written, failed, 1);
    return failed;
}

size_t batch_run(const struct batch_input *in, enum batch_format format, int threads, size_t start,
                 struct cli_output *o, const struct batch_ranks *ranks, int progress) {
    struct pool p;
    pool_init(&p, in, format, start, ranks->rank);
    pthread_t *tids = malloc((size_t)threads * sizeof *tids);
    int started = 0;
    for (int t = 0; tids && t < threads; ++t)
        if (pthread_create(&tids[started], NULL, worker, &p) == 0) ++started;
    if (started == 0) {
        fprintf(stderr, "rcpack: batch: cannot start a thread\n");
        exit(EXIT_FAILED);
    }
    size_t failed = 0;
#if RCPACK_WITH_MPI
    if (ranks->rank != 0) work_for_rank0(&p, started);
#endif
    if (ranks->rank == 0) failed = write_rows(&p, o, start, ranks->size, progress);
    for (int t = 0; t < started; ++t) pthread_join(tids[t], NULL);
    if (p.out_of_memory) {
        fprintf(stderr, "rcpack: batch: out of memory formatting a row\n");
        failed += 1;
    }
    free(tids);
    pool_free(&p);
    return failed;
}
