/* SPDX-License-Identifier: MIT */
/* The progress line of the command line (see cli_common.h). */
#define _POSIX_C_SOURCE 200809L

#include <string.h>
#include <unistd.h>

#include "cli_common.h"

static double seconds_since(const struct timespec *t0) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)(t.tv_sec - t0->tv_sec) + 1e-9 * (double)(t.tv_nsec - t0->tv_nsec);
}

static void *progress_main(void *arg) {
    struct progress *p = arg;
    pthread_mutex_lock(&p->lock);
    while (!p->done) {
        struct timespec until;
        clock_gettime(CLOCK_REALTIME, &until);
        until.tv_nsec += 250000000L;
        if (until.tv_nsec >= 1000000000L) {
            until.tv_sec += 1;
            until.tv_nsec -= 1000000000L;
        }
        pthread_cond_timedwait(&p->wake, &p->lock, &until);
        if (p->done) break;
        const double s = seconds_since(&p->start);
        if (s >= 1.0) {
            fprintf(stderr, "\rrcpack: %s ... %.1f s\033[K", p->text[0] ? p->text : p->stage, s);
            fflush(stderr);
            p->shown = 1;
        }
    }
    pthread_mutex_unlock(&p->lock);
    return NULL;
}

void progress_start(struct progress *p) {
    memset(p, 0, sizeof *p);
    p->stage = "starting";
    clock_gettime(CLOCK_MONOTONIC, &p->start);
    if (!isatty(STDERR_FILENO)) return;
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->wake, NULL);
    p->running = pthread_create(&p->thread, NULL, progress_main, p) == 0;
}

void progress_stage(struct progress *p, const char *stage) {
    if (!p->running) return;
    pthread_mutex_lock(&p->lock);
    p->stage = stage;
    p->text[0] = '\0';
    pthread_mutex_unlock(&p->lock);
}

void progress_text(struct progress *p, const char *text) {
    if (!p->running) return; /* set before the workers start, unchanged until they are joined */
    pthread_mutex_lock(&p->lock);
    snprintf(p->text, sizeof p->text, "%s", text);
    pthread_mutex_unlock(&p->lock);
}

void progress_stop(struct progress *p) {
    if (!p->running) return;
    pthread_mutex_lock(&p->lock);
    p->done = 1;
    pthread_cond_signal(&p->wake);
    pthread_mutex_unlock(&p->lock);
    pthread_join(p->thread, NULL);
    if (p->shown) {
        fprintf(stderr, "\rrcpack: done in %.1f s\033[K\n", seconds_since(&p->start));
        fflush(stderr);
    }
    p->running = 0;
}

double cli_now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}
