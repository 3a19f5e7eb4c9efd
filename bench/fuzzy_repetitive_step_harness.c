/*
 * Timing harness for bench_fuzzy_repetitive_step.py (hand-written, not generated): ns per call of the
 * generated fuzzy_repetitive_step for each built-in configuration, and of a named baseline, the bare
 * repetitive recurrence u(k) = u(k - N) + k_r e(k - N + N2) over a ring buffer (no G_f, no checks,
 * no tuner), measured in the same process. Prints one line per measurement: "<name> <ns/step>".
 * Without a plant the repetitive memory integrates its input period after period, so the state is
 * reset every RESET_EVERY steps (10 periods) to keep it finite; the reset is included in the time.
 */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <time.h>

#include "fuzzy_repetitive_controller.h"

#define INPUTS 1024
#define RESET_EVERY 1000

static double now_ns(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}

static double inputs[INPUTS];

static double bench_config(const char *name, const fuzzy_repetitive_config *cfg, long steps, double *sink)
{
    fuzzy_repetitive_state s;
    double u = 0.0, start, stop;
    long k;
    if (fuzzy_repetitive_init(&s, cfg) != SYMREP_OK) {
        fprintf(stderr, "%s: init failed\n", name);
        return -1.0;
    }
    start = now_ns();
    for (k = 0; k < steps; ++k) {
        if (k % RESET_EVERY == 0 && fuzzy_repetitive_reset(&s) != SYMREP_OK) {
            return -1.0;
        }
        if (fuzzy_repetitive_step(&s, inputs[k & (INPUTS - 1)], &u) != SYMREP_OK) {
            fprintf(stderr, "%s: step failed\n", name);
            return -1.0;
        }
        *sink += u;
    }
    stop = now_ns();
    return (stop - start) / (double)steps;
}

static double bench_bare(long steps, double *sink)
{
    static double u_ring[101], e_ring[101];
    double start, stop;
    long k;
    int pos = 0, i;
    start = now_ns();
    for (k = 0; k < steps; ++k) {
        int old, back;
        double u;
        if (k % RESET_EVERY == 0) {
            for (i = 0; i < 101; ++i) {
                u_ring[i] = 0.0;
                e_ring[i] = 0.0;
            }
        }
        old = pos + 1 >= 101 ? 0 : pos + 1;          /* slot of k - N (N = 100, ring N + 1) */
        back = pos - 99 < 0 ? pos - 99 + 101 : pos - 99;   /* slot of k - N + N2 (N2 = 1) */
        e_ring[pos] = inputs[k & (INPUTS - 1)];
        u = u_ring[old] + 0.3 * e_ring[back];
        u_ring[pos] = u;
        pos = old;
        *sink += u;
    }
    stop = now_ns();
    return (stop - start) / (double)steps;
}

int main(void)
{
    const long steps = 5000000;
    double sink = 0.0;
    int i;
    for (i = 0; i < INPUTS; ++i) {
        inputs[i] = 0.01 * (double)((i * 7919) % 200 - 100) / 100.0;
    }
    printf("baseline_bare_recurrence %.3f\n", bench_bare(steps, &sink));
    printf("exact_fixed %.3f\n", bench_config("exact_fixed", &fuzzy_repetitive_exact_fixed, steps, &sink));
    printf("exact_fuzzy %.3f\n", bench_config("exact_fuzzy", &fuzzy_repetitive_exact_fuzzy, steps, &sink));
    printf("perturbed_fixed %.3f\n", bench_config("perturbed_fixed", &fuzzy_repetitive_perturbed_fixed, steps, &sink));
    printf("perturbed_fuzzy %.3f\n", bench_config("perturbed_fuzzy", &fuzzy_repetitive_perturbed_fuzzy, steps, &sink));
    fprintf(stderr, "checksum %g\n", sink);
    return 0;
}
