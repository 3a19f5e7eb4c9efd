/* Native timing of M + C + g for the SCARA: symrep's generated C against CasADi's generated C for
 * the same expressions. Driven by bench/bench_dynamics.py, which generates cas_scara_dynamics.c.
 * Clock, states and loop: bench_timing.h.
 * Prints one JSON object per implementation: {"name": ..., "ns_per_call": ...}. */
#include "bench_timing.h"

#include "scara.h"
#include "cas_scara_dynamics.h"

int main(int argc, char **argv)
{
    static double q[BENCH_STATES][2], v[BENCH_STATES][2];
    double M[4], C[4], g[2], sink = 0.0, best;
    long calls = argc > 1 ? atol(argv[1]) : 2000000L;
    bench_fill_states(&q[0][0], &v[0][0], NULL, BENCH_STATES, 2);
    BENCH_BEST_NS(best, calls, scara_dynamics(q[s], v[s], M, C, g); sink += M[0] + C[1] + g[0]);
    bench_report("symrep generated C", best);
    BENCH_BEST_NS(best, calls, {
        const casadi_real *arg[2];
        casadi_real *res[3];
        arg[0] = q[s]; arg[1] = v[s];
        res[0] = M; res[1] = C; res[2] = g;
        cas_scara_dynamics(arg, res, 0, 0, 0);
        sink += M[0] + C[1] + g[0];
    });
    bench_report("CasADi generated C", best);
    fprintf(stderr, "checksum %g\n", sink);
    return 0;
}
