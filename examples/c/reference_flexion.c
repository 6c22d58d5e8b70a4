/* Runs the reference flexion through the Arm26 library from C and writes a CSV.
 *
 *   cc -std=c11 -Iinclude -Iinclude/fmi2 examples/c/reference_flexion.c \
 *      -Ltarget/release -larm26 -Wl,-rpath,target/release -o reference_flexion
 *   ./reference_flexion out.csv
 *
 * Shoulder locked at 30 deg, no gravity, elbow from 60 deg; stimulation switching at
 * 0.1, 0.2 and 0.7 s (src/reference.rs); 1 ms communication steps. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "arm26.h"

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

static const double PHASES[4][6] = {
    {0.05, 0.05, 0.0581938922, 0.1, 0.1, 0.1},
    {0.05, 0.05, 0.12, 0.005, 0.12, 0.005},
    {0.05, 0.05, 0.0756026199, 0.05, 0.05, 0.05},
    {0.05, 0.05, 0.1573068077, 0.1, 0.1, 0.1},
};

static int phase(int step) { /* step k covers [k, k+1) ms */
    return (step >= 100) + (step >= 200) + (step >= 700);
}

int main(int argc, char **argv) {
    const char *out = argc > 1 ? argv[1] : "reference_flexion.csv";
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    fmi2ValueReference stim[6];
    const fmi2ValueReference outputs[3] = {
        ARM26_VR_ANGLE + ARM26_JOINT_ELBOW,
        ARM26_VR_MUSCLE_OUTPUTS + ARM26_MUSCLE_ELBOW_FLEXOR * ARM26_VR_MUSCLE_STRIDE + ARM26_MUSCLE_F_MTU,
        ARM26_VR_CONSTRAINT_FORCE + ARM26_JOINT_ELBOW,
    };
    fmi2Real values[3];
    FILE *csv;
    fmi2Component c;
    int k, i, failed = 0;

    for (i = 0; i < 6; i++) {
        stim[i] = ARM26_VR_STIMULATION + (fmi2ValueReference)i;
    }
    c = fmi2Instantiate("c-example", fmi2CoSimulation, ARM26_GUID, NULL, &cb, fmi2False, fmi2False);
    if (c == NULL) {
        fprintf(stderr, "fmi2Instantiate failed\n");
        return 1;
    }
    if (fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 1.0) != fmi2OK ||
        fmi2EnterInitializationMode(c) != fmi2OK || fmi2ExitInitializationMode(c) != fmi2OK) {
        fprintf(stderr, "initialization failed\n");
        fmi2FreeInstance(c);
        return 1;
    }
    csv = fopen(out, "w");
    if (csv == NULL) {
        fprintf(stderr, "cannot write %s\n", out);
        fmi2FreeInstance(c);
        return 1;
    }
    fprintf(csv, "time,elbow_angle,elbow_flexor_F_MTU,elbow_constraint_force\n");
    for (k = 0; k < 1000 && !failed; k++) {
        double t = k * 1e-3;
        failed |= fmi2SetReal(c, stim, 6, PHASES[phase(k)]) > fmi2Warning;
        failed |= fmi2DoStep(c, t, 1e-3, fmi2True) != fmi2OK;
        failed |= fmi2GetReal(c, outputs, 3, values) != fmi2OK;
        fprintf(csv, "%.3f,%.17g,%.17g,%.17g\n", t + 1e-3, values[0], values[1], values[2]);
    }
    fclose(csv);
    failed |= fmi2Terminate(c) != fmi2OK;
    fmi2FreeInstance(c);
    if (failed) {
        fprintf(stderr, "simulation failed at step %d\n", k);
        return 1;
    }
    printf("elbow %.3f deg after 1 s; wrote %s\n", values[0] * 180.0 / 3.14159265358979323846, out);
    return 0;
}
