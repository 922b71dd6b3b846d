/* SPDX-License-Identifier: MIT */
/* rcpack batch's jobs run (batch_pool.c): worker threads take jobs by
 * index; each job builds its own distribution, so jobs share nothing. The
 * main thread writes row i as soon as rows 0..i are done, each with one
 * write(2) of the whole row, so a run killed at any moment leaves only whole
 * rows. Under MPI, rank 0 deals job indices to the other ranks on request
 * (one at a time, as their threads free up) and writes the rows they send
 * back; only main threads call MPI (MPI_THREAD_FUNNELED). */
#ifndef RCPACK_BATCH_POOL_H
#define RCPACK_BATCH_POOL_H

#include <stddef.h>

#include "batch_jobs.h"
#include "cli_output.h"

/* Where a run is: this rank, of size ranks (1: no MPI). */
struct batch_ranks {
    int rank, size;
    int local_size; /* ranks on this node */
    int mpi;        /* MPI was initialised (under a launcher) */
};

/* Runs jobs start.. of in with threads workers; rank 0 (or the only
 * process) writes their rows onto o, in input order, with a progress line
 * if progress. Returns the number of jobs not ok (rank 0). A row that
 * cannot be written ends the process with exit status 2, the rows before it
 * kept. */
size_t batch_run(const struct batch_input *in, enum batch_format format, int threads, size_t start,
                 struct cli_output *o, const struct batch_ranks *ranks, int progress);

/* The cores this process may run on. */
int batch_cores(void);

#endif
