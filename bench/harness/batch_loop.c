/* The C-only floor of a batch: scara_dynamics over N contiguous states, as the extension's batch
 * loop calls it (row pointers into (N, 2) inputs and (N, 2, 2), (N, 2, 2), (N, 2) outputs).
 * Driven by bench/bench_python_calls.py; prints {"ns_per_state": ...} (best of ROUNDS).
 * Clock and states: bench_timing.h. */
#include "bench_timing.h"

#include "scara.h"

#define STATES 10000
#define ROUNDS 200

int main(void)
{
    static double q[STATES][2], v[STATES][2], M[STATES][4], C[STATES][4], g[STATES][2];
    double best = 1e300, sink = 0.0;
    int i, r;
    bench_fill_states(&q[0][0], &v[0][0], NULL, STATES, 2);
    for (r = 0; r < ROUNDS; ++r) {
        double t0 = bench_now_ns(), t1;
        for (i = 0; i < STATES; ++i) {
            if (scara_dynamics(q[i], v[i], M[i], C[i], g[i]) != SYMREP_OK) {
                return 1;
            }
        }
        t1 = bench_now_ns();
        sink += M[r % STATES][0];
        if ((t1 - t0) / STATES < best) {
            best = (t1 - t0) / STATES;
        }
    }
    printf("{\"ns_per_state\": %.3f, \"sink\": %.3f}\n", best, sink);
    return 0;
}
