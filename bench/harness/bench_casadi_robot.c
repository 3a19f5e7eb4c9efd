/* Native timing of a peer's CasADi-generated functions for one robot (ADAM's, exported by
 * bench/adam_export.py), compiled with -DROBOT=<name> -DNQ=<joints> -DPEER_HEADER=<header> against
 * the generated C. Same states, loop and per-thread CPU clock as bench_serial_robot.c.
 * Prints one JSON object per function: {"name": ..., "ns_per_call": ...}. */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#define STR2(x) #x
#define STR(x) STR2(x)
#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
#define FN(suffix) CAT(ROBOT, suffix)
#include STR(PEER_HEADER)

#define STATES 1024
#define ROUNDS 5
#define WORK 200000

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static double q[STATES][NQ], v[STATES][NQ], a[STATES][NQ];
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

#define TIME(label, fn, nargs, nres, ...)                                   \
    do {                                                                    \
        double best = 1e300;                                                \
        int r;                                                              \
        check_work(FN(CAT(fn, _work)));                                     \
        for (r = 0; r < ROUNDS; ++r) {                                      \
            long k;                                                         \
            double t0 = now_ns(), t1;                                       \
            for (k = 0; k < calls; ++k) {                                   \
                const int s = (int)(k & (STATES - 1));                      \
                const double *arg[8] = {__VA_ARGS__};                       \
                double *res[8] = {out1, out2};                              \
                sink += (double)FN(fn)(arg, res, iw, w, 0) + out1[0];       \
            }                                                               \
            t1 = now_ns();                                                  \
            if ((t1 - t0) / calls < best) best = (t1 - t0) / calls;         \
        }                                                                   \
        printf("{\"name\": \"%s\", \"ns_per_call\": %.3f}\n", label, best); \
    } while (0)

int main(int argc, char **argv)
{
    long calls = argc > 1 ? atol(argv[1]) : 200000L;
    int i, j;
    srand(1);
    for (i = 0; i < STATES; ++i) {
        for (j = 0; j < NQ; ++j) {
            q[i][j] = 6.0 * rand() / RAND_MAX - 3.0;
            v[i][j] = 8.0 * rand() / RAND_MAX - 4.0;
            a[i][j] = 40.0 * rand() / RAND_MAX - 20.0;
        }
    }
    TIME("inverse_dynamics", _inverse_dynamics, 3, 1, q[s], v[s], a[s]);
    TIME("mass_matrix", _mass_matrix, 1, 1, q[s]);
    TIME("bias", _bias, 2, 1, q[s], v[s]);
    TIME("forward_dynamics", _forward_dynamics, 3, 1, q[s], v[s], a[s]);
    TIME("inverse_dynamics_derivatives", _inverse_dynamics_derivatives, 3, 2, q[s], v[s], a[s]);
    fprintf(stderr, "checksum %g\n", sink);
    return 0;
}
