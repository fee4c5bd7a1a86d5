/* The default case as a C tool runs it, for scripts/benchmark.py to time as a whole process:
 * dlopen the FMU's library, instantiate, set up (tolerance 1e-8, stop time STOP), initialise,
 * STEPS fmi2DoStep calls of STOP/STEPS seconds with y read after each, terminate, free.
 * Prints the last y with 17 digits (the benchmark checks it against the scipy run).
 *
 * usage: default_case LIBRARY GUID Y_VR STOP STEPS   (STEPS = 0: load and instantiate only) */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include "wheelset_hunting.h"

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env, (void)instance, (void)category;
    if (status >= fmi2Warning) fprintf(stderr, "FMU: %s\n", message);
}

#define LOAD(name)                                                    \
    __typeof__(&name) p_##name = (__typeof__(&name))dlsym(lib, #name); \
    if (!p_##name) { fprintf(stderr, "missing %s\n", #name); return 2; }

int main(int argc, char **argv) {
    if (argc != 6) {
        fprintf(stderr, "usage: %s LIBRARY GUID Y_VR STOP STEPS\n", argv[0]);
        return 2;
    }
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    LOAD(fmi2Instantiate) LOAD(fmi2SetupExperiment) LOAD(fmi2EnterInitializationMode)
    LOAD(fmi2ExitInitializationMode) LOAD(fmi2DoStep) LOAD(fmi2GetReal) LOAD(fmi2Terminate)
    LOAD(fmi2FreeInstance)
    fmi2ValueReference y_vr = (fmi2ValueReference)strtoul(argv[3], NULL, 10);
    double stop = strtod(argv[4], NULL);
    long steps = strtol(argv[5], NULL, 10);
    static fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    fmi2Component c = p_fmi2Instantiate("bench", fmi2CoSimulation, argv[2], "", &callbacks,
                                        fmi2False, fmi2False);
    if (!c) return 1;
    int bad = p_fmi2SetupExperiment(c, fmi2True, 1e-8, 0.0, fmi2True, stop) != fmi2OK;
    bad |= p_fmi2EnterInitializationMode(c) != fmi2OK;
    bad |= p_fmi2ExitInitializationMode(c) != fmi2OK;
    double y = 0.0, h = steps > 0 ? stop / (double)steps : 0.0;
    for (long i = 0; i < steps && !bad; i++) {
        bad |= p_fmi2DoStep(c, (double)i * h, h, fmi2True) != fmi2OK;
        bad |= p_fmi2GetReal(c, &y_vr, 1, &y) != fmi2OK;
    }
    p_fmi2Terminate(c);
    p_fmi2FreeInstance(c);
    if (bad) return 1;
    printf("%.17g\n", y);
    return 0;
}
