/* Runs Controller.fmu's library from C on given inputs and writes every stimulation
 * output: the cross-platform check of tests/platforms.rs (linux64, win64 under Wine,
 * aarch64-linux under qemu; the same program and inputs everywhere).
 *
 *   controller_run GUID RESOURCE_URI OUT.csv
 *
 * The reflex is on (kp 0.3, kd 0.05 s, delay 50 ms) against resources/reference.csv;
 * 1 ms communication steps for 1 s. The measured l_CE, v_CE of each muscle are made of
 * sums and products of short binary fractions (no libm, whose last bits differ between
 * C libraries), so every platform feeds the controller the same bits. Each row: the time,
 * then u, u_open and u_closed of the 6 muscles, printed with 17 digits. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "fmi2Functions.h"

#define N 6

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list ap;
    (void)env;
    fprintf(stderr, "[%s %d %s] ", instance ? instance : "?", (int)status,
            category ? category : "");
    va_start(ap, message);
    vfprintf(stderr, message, ap);
    va_end(ap);
    fputc('\n', stderr);
}

/* A triangle wave of period 256 steps in [0, 1], phase-shifted per muscle. */
static double wave(int k, int i) {
    int p = (k + 37 * i) % 256;
    return (p < 128 ? p : 256 - p) / 128.0;
}

int main(int argc, char **argv) {
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    const fmi2ValueReference gains[3] = {410, 411, 412}; /* kp, kd, delay */
    const fmi2Real gain_values[3] = {0.3, 0.05, 0.05};
    fmi2ValueReference inputs[2 * N], outputs[3 * N];
    fmi2Real in[2 * N], out[3 * N];
    FILE *csv;
    fmi2Component c;
    int k, i, failed = 0;

    if (argc != 4) {
        fprintf(stderr, "usage: controller_run GUID RESOURCE_URI OUT.csv\n");
        return 2;
    }
    for (i = 0; i < N; i++) {
        inputs[i] = 100 + (fmi2ValueReference)i;     /* <m>.l_CE */
        inputs[N + i] = 110 + (fmi2ValueReference)i; /* <m>.v_CE */
        outputs[i] = 200 + (fmi2ValueReference)i;         /* <m>.u */
        outputs[N + i] = 210 + (fmi2ValueReference)i;     /* <m>.u_open */
        outputs[2 * N + i] = 220 + (fmi2ValueReference)i; /* <m>.u_closed */
    }
    c = fmi2Instantiate("controller", fmi2CoSimulation, argv[1], argv[2], &cb, fmi2False,
                        fmi2False);
    if (c == NULL) {
        fprintf(stderr, "fmi2Instantiate failed\n");
        return 1;
    }
    if (fmi2SetReal(c, gains, 3, gain_values) != fmi2OK ||
        fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 1.0) != fmi2OK ||
        fmi2EnterInitializationMode(c) != fmi2OK || fmi2ExitInitializationMode(c) != fmi2OK) {
        fprintf(stderr, "initialization failed\n");
        fmi2FreeInstance(c);
        return 1;
    }
    csv = fopen(argv[3], "w");
    if (csv == NULL) {
        fprintf(stderr, "cannot write %s\n", argv[3]);
        fmi2FreeInstance(c);
        return 1;
    }
    fprintf(csv, "time");
    for (i = 0; i < 3 * N; i++) {
        fprintf(csv, ",vr%u", (unsigned)outputs[i]);
    }
    fprintf(csv, "\n");
    for (k = 0; k < 1000 && !failed; k++) {
        double t = k * 1e-3;
        for (i = 0; i < N; i++) {
            in[i] = 0.0625 + 0.015625 * wave(k, i);
            in[N + i] = (k + 37 * i) % 256 < 128 ? 0.125 : -0.125;
        }
        failed |= fmi2SetReal(c, inputs, 2 * N, in) != fmi2OK;
        failed |= fmi2DoStep(c, t, 1e-3, fmi2True) != fmi2OK;
        failed |= fmi2GetReal(c, outputs, 3 * N, out) != fmi2OK;
        fprintf(csv, "%.3f", t + 1e-3);
        for (i = 0; i < 3 * N; i++) {
            fprintf(csv, ",%.17g", out[i]);
        }
        fprintf(csv, "\n");
    }
    fclose(csv);
    failed |= fmi2Terminate(c) != fmi2OK;
    fmi2FreeInstance(c);
    if (failed) {
        fprintf(stderr, "the controller failed at step %d\n", k);
        return 1;
    }
    printf("elbow flexor u %.6f, u_closed %.6f after 1 s; wrote %s\n", out[2], out[2 * N + 2],
           argv[3]);
    return 0;
}
