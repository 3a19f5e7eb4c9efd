/* The C-only floor of a batch: scara_dynamics over N contiguous states, as the extension's batch
 * loop calls it (row pointers into (N, 2) inputs and (N, 2, 2), (N, 2, 2), (N, 2) outputs).
 * Driven by bench/bench_python_calls.py; prints {"ns_per_state": ...} (best of ROUNDS). */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "scara.h"

#define STATES 10000
#define ROUNDS 200

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

int main(void)
{
    static double q[STATES][2], v[STATES][2], M[STATES][4], C[STATES][4], g[STATES][2];
    double best = 1e300, sink = 0.0;
    int i, r;
    srand(1);
    for (i = 0; i < STATES; ++i) {
        q[i][0] = 6.0 * rand() / RAND_MAX - 3.0;
        q[i][1] = 6.0 * rand() / RAND_MAX - 3.0;
        v[i][0] = 8.0 * rand() / RAND_MAX - 4.0;
        v[i][1] = 8.0 * rand() / RAND_MAX - 4.0;
    }
    for (r = 0; r < ROUNDS; ++r) {
        double t0 = now_ns(), t1;
        for (i = 0; i < STATES; ++i) {
            if (scara_dynamics(q[i], v[i], M[i], C[i], g[i]) != SYMREP_OK) {
                return 1;
            }
        }
        t1 = now_ns();
        sink += M[r % STATES][0];
        if ((t1 - t0) / STATES < best) {
            best = (t1 - t0) / STATES;
        }
    }
    printf("{\"ns_per_state\": %.3f, \"sink\": %.3f}\n", best, sink);
    return 0;
}
