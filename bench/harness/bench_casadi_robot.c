/* Native timing of a peer's CasADi-generated functions for one robot (ADAM's, exported by
 * bench/adam_export.py), compiled with -DROBOT=<name> -DNQ=<joints> -DPEER_HEADER=<header> against
 * the generated C. Clock, states and loop: bench_timing.h, as in bench_serial_robot.c.
 * Prints one JSON object per function: {"name": ..., "ns_per_call": ...}. */
#include "bench_timing.h"

#define STR2(x) #x
#define STR(x) STR2(x)
#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
#define FN(suffix) CAT(ROBOT, suffix)
#include STR(PEER_HEADER)

#define WORK 200000

static double q[BENCH_STATES][NQ], v[BENCH_STATES][NQ], a[BENCH_STATES][NQ];
static double out1[NQ * NQ], out2[NQ * NQ];
static double w[WORK];
static casadi_int iw[WORK];
static double sink;

/* CasADi's work sizes must fit the static buffers. */
static void check_work(int (*work)(casadi_int *, casadi_int *, casadi_int *, casadi_int *))
{
    casadi_int sz_arg, sz_res, sz_iw, sz_w;
    work(&sz_arg, &sz_res, &sz_iw, &sz_w);
    if (sz_w > WORK || sz_iw > WORK || sz_arg > 8 || sz_res > 8) {
        fprintf(stderr, "CasADi work arrays too large\n");
        exit(2);
    }
}

#define TIME(label, fn, ...)                                               \
    do {                                                                    \
        double best;                                                        \
        check_work(FN(CAT(fn, _work)));                                     \
        BENCH_BEST_NS(best, calls, {                                        \
            const double *arg[8] = {__VA_ARGS__};                           \
            double *res[8] = {out1, out2};                                  \
            sink += (double)FN(fn)(arg, res, iw, w, 0) + out1[0];           \
        });                                                                 \
        bench_report(label, best);                                          \
    } while (0)

int main(int argc, char **argv)
{
    long calls = argc > 1 ? atol(argv[1]) : 200000L;
    bench_fill_states(&q[0][0], &v[0][0], &a[0][0], BENCH_STATES, NQ);
    TIME("inverse_dynamics", _inverse_dynamics, q[s], v[s], a[s]);
    TIME("mass_matrix", _mass_matrix, q[s]);
    TIME("bias", _bias, q[s], v[s]);
    TIME("forward_dynamics", _forward_dynamics, q[s], v[s], a[s]);
    TIME("inverse_dynamics_derivatives", _inverse_dynamics_derivatives, q[s], v[s], a[s]);
    fprintf(stderr, "checksum %g\n", sink);
    return 0;
}
