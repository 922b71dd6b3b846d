/* rcpack batch (cmd_batch.c): many jobs per command, on threads and, when
 * built with MPI and started by mpirun or srun, on ranks; rows in input
 * order, flushed as they finish; --resume. */
#ifndef RCPACK_CMD_BATCH_H
#define RCPACK_CMD_BATCH_H

/* argv[1] is "batch". Returns the exit status: 0 every job succeeded, 1
 * some job did not, 2 bad arguments, an input that cannot be read, an
 * output that cannot be written or resumed. */
int cmd_batch(int argc, char **argv);

extern const char batch_usage[];

#endif
