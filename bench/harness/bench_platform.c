/*
 * Timing harness of bench/bench_platform.py: ns per call of the generated 6-UPS inverse
 * kinematics and of the warm-started forward kinematics of the Stewart platform (stewart_6ups).
 * Poses: a smooth 6-DOF trajectory sampled at 1 kHz inside the declared range; the FK of each
 * sample starts from the previous sample's pose (warm start), as in a control loop.
 * Prints "name value" lines.
 */
#include "bench_timing.h" /* clock: per-thread CPU time, robust to a loaded machine */

#include <math.h>

#include "stewart_6ups.h"
#include "stewart_6ups_solve.h"

#define SAMPLES 4000
#define REPEATS 50

static void trajectory(int k, double *pose)
{
    /* amplitudes within the declared box (0.06 m, 1.0 +- 0.06 m, 6 deg) */
    double t = 1e-3 * (double)k;
    pose[0] = 0.05 * sin(2.0 * 3.14159265358979 * 0.5 * t);
    pose[1] = 0.05 * sin(2.0 * 3.14159265358979 * 0.3 * t + 1.0);
    pose[2] = 1.0 + 0.05 * sin(2.0 * 3.14159265358979 * 0.7 * t);
    pose[3] = 0.09 * sin(2.0 * 3.14159265358979 * 0.4 * t + 0.5);
    pose[4] = 0.09 * sin(2.0 * 3.14159265358979 * 0.6 * t + 2.0);
    pose[5] = 0.09 * sin(2.0 * 3.14159265358979 * 0.2 * t);
}

int main(void)
{
    static double poses[SAMPLES][6], lengths[SAMPLES][6], out[6], info[2];
    double start, sink = 0.0, worst = 0.0, iterations = 0.0;
    int k, r, i, failures = 0;
    for (k = 0; k < SAMPLES; ++k) {
        trajectory(k, poses[k]);
        if (stewart_6ups_inverse_kinematics(poses[k], lengths[k]) != SYMREP_OK) {
            ++failures;
        }
    }
    start = bench_now_ns();
    for (r = 0; r < REPEATS; ++r) {
        for (k = 0; k < SAMPLES; ++k) {
            failures += stewart_6ups_inverse_kinematics(poses[k], out) != SYMREP_OK;
            sink += out[0];
        }
    }
    printf("ik_ns %.3f\n", (bench_now_ns() - start) / ((double)REPEATS * SAMPLES));
    /* floor of the IK: the sin and cos of its three angles alone, same poses, same loop */
    start = bench_now_ns();
    for (r = 0; r < REPEATS; ++r) {
        for (k = 0; k < SAMPLES; ++k) {
            for (i = 3; i < 6; ++i) {
                sink += sin(poses[k][i]) + cos(poses[k][i]);
            }
        }
    }
    printf("trig_ns %.3f\n", (bench_now_ns() - start) / ((double)REPEATS * SAMPLES));
    start = bench_now_ns();
    for (r = 0; r < REPEATS; ++r) {
        for (k = 1; k < SAMPLES; ++k) {
            failures += stewart_6ups_forward_kinematics(lengths[k], poses[k - 1], out, info) != SYMREP_OK;
            sink += out[0];
        }
    }
    printf("fk_warm_ns %.3f\n", (bench_now_ns() - start) / ((double)REPEATS * (SAMPLES - 1)));
    for (k = 1; k < SAMPLES; ++k) {
        stewart_6ups_forward_kinematics(lengths[k], poses[k - 1], out, info);
        iterations += info[0];
        for (i = 0; i < 6; ++i) {
            worst = fabs(out[i] - poses[k][i]) > worst ? fabs(out[i] - poses[k][i]) : worst;
        }
    }
    printf("fk_warm_iterations %.3f\n", iterations / (SAMPLES - 1));
    printf("fk_round_trip_error %.3e\n", worst);
    printf("failures %d\n", failures);
    printf("sink %.3f\n", sink);
    return failures != 0;
}
