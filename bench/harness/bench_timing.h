/* What every native bench harness shares: the clock, the random states and the best-of-rounds
 * timing loop, so that the figures of different harnesses are measured the same way.
 *
 * Times are per-thread CPU time: on a loaded machine the loop is preempted, and wall time would
 * count that. The states are drawn once with a fixed seed (q in [-3, 3] rad, v in [-4, 4] rad/s,
 * a in [-20, 20] rad/s^2) and cycled through, so the branch predictor and caches see the varied
 * inputs of a control loop rather than one repeated state. */
#ifndef SYMREP_BENCH_TIMING_H
#define SYMREP_BENCH_TIMING_H

#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 199309L
#endif
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#define BENCH_STATES 1024 /* a power of two: the state index is k & (BENCH_STATES - 1) */
#define BENCH_ROUNDS 5

static inline double bench_now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

/* Fill `states` rows of n joints (row-major); any of q, v, a may be NULL. */
static inline void bench_fill_states(double *q, double *v, double *a, int states, int n)
{
    int i;
    srand(1);
    for (i = 0; i < states * n; ++i) {
        const double uq = (double)rand() / RAND_MAX, uv = (double)rand() / RAND_MAX,
                     ua = (double)rand() / RAND_MAX;
        if (q) q[i] = 6.0 * uq - 3.0;
        if (v) v[i] = 8.0 * uv - 4.0;
        if (a) a[i] = 40.0 * ua - 20.0;
    }
}

/* best = the fastest of BENCH_ROUNDS runs of `calls` iterations of the statement(s) given last, in ns
 * per iteration (variadic, so a body with commas needs no parentheses); the body sees the state index `s`. */
#define BENCH_BEST_NS(best, calls, ...)                                    \
    do {                                                                   \
        int r_;                                                            \
        (best) = 1e300;                                                    \
        for (r_ = 0; r_ < BENCH_ROUNDS; ++r_) {                            \
            long k_;                                                       \
            const double t0_ = bench_now_ns();                             \
            double per_;                                                   \
            for (k_ = 0; k_ < (calls); ++k_) {                             \
                const int s = (int)(k_ & (BENCH_STATES - 1));              \
                __VA_ARGS__;                                               \
            }                                                              \
            per_ = (bench_now_ns() - t0_) / (double)(calls);               \
            if (per_ < (best)) (best) = per_;                              \
        }                                                                  \
    } while (0)

/* One JSON line per timed function, as the Python drivers read them. */
static inline void bench_report(const char *name, double ns_per_call)
{
    printf("{\"name\": \"%s\", \"ns_per_call\": %.3f}\n", name, ns_per_call);
}

#endif
