/* Native timing of one robot's generated functions (symrep), compiled with -DROBOT=<name>
 * -DNQ=<joints> against generated c/<name>.c. Driven by bench/bench_serial_robots.py.
 * Clock, states and loop: bench_timing.h (as bench_pinocchio_robot.cpp and bench_casadi_robot.c).
 * Prints one JSON object per function: {"name": ..., "ns_per_call": ...}. */
#include "bench_timing.h"

#define STR2(x) #x
#define STR(x) STR2(x)
#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
#define FN(suffix) CAT(ROBOT, suffix)
#define HEADER(x) STR(x.h)
#include HEADER(ROBOT)

static double q[BENCH_STATES][NQ], v[BENCH_STATES][NQ], a[BENCH_STATES][NQ];
static double out1[NQ * NQ], out2[NQ * NQ];
static double sink;

#define TIME(label, call)                                                  \
    do {                                                                   \
        double best;                                                       \
        BENCH_BEST_NS(best, calls, sink += (double)(call) + out1[0]);      \
        bench_report(label, best);                                         \
    } while (0)

int main(int argc, char **argv)
{
    long calls = argc > 1 ? atol(argv[1]) : 200000L;
    bench_fill_states(&q[0][0], &v[0][0], &a[0][0], BENCH_STATES, NQ);
    TIME("inverse_dynamics", FN(_inverse_dynamics)(q[s], v[s], a[s], out1));
    TIME("mass_matrix", FN(_mass_matrix)(q[s], out1));
    TIME("bias", FN(_bias)(q[s], v[s], out1));
    TIME("forward_dynamics", FN(_forward_dynamics)(q[s], v[s], a[s], out1));
    TIME("inverse_dynamics_derivatives", FN(_inverse_dynamics_derivatives)(q[s], v[s], a[s], out1, out2));
    fprintf(stderr, "checksum %g\n", sink);
    return 0;
}
