/* Native timing of one robot's generated functions (symrep), compiled with -DROBOT=<name>
 * -DNQ=<joints> against generated c/<name>.c. Driven by bench/bench_serial_robots.py.
 * Times are per-thread CPU time, as in bench_pinocchio_robot.cpp (a loaded machine preempts the
 * loop; wall time would count that).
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
#define HEADER(x) STR(x.h)
#include HEADER(ROBOT)

#define STATES 1024
#define ROUNDS 5

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static double q[STATES][NQ], v[STATES][NQ], a[STATES][NQ];
static double out1[NQ * NQ], out2[NQ * NQ];
static double sink;

#define TIME(label, call)                                                   \
    do {                                                                    \
        double best = 1e300;                                                \
        int r;                                                              \
        for (r = 0; r < ROUNDS; ++r) {                                      \
            long k;                                                         \
            double t0 = now_ns(), t1;                                       \
            for (k = 0; k < calls; ++k) {                                   \
                const int s = (int)(k & (STATES - 1));                      \
                sink += (double)(call) + out1[0];                           \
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
    TIME("inverse_dynamics", FN(_inverse_dynamics)(q[s], v[s], a[s], out1));
    TIME("mass_matrix", FN(_mass_matrix)(q[s], out1));
    TIME("bias", FN(_bias)(q[s], v[s], out1));
    TIME("forward_dynamics", FN(_forward_dynamics)(q[s], v[s], a[s], out1));
    TIME("inverse_dynamics_derivatives", FN(_inverse_dynamics_derivatives)(q[s], v[s], a[s], out1, out2));
    fprintf(stderr, "checksum %g\n", sink);
    return 0;
}
