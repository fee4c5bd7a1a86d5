/* A C master that loads the FMU's shared library with dlopen, as a C tool would, and runs
 * N sessions (instantiate, set up, initialise, step, read, a few illegal calls, terminate,
 * free); every 100th session also takes, serializes, restores and frees FMU states, asks for
 * directional and output derivatives, and runs a Model Exchange instance. Run under valgrind
 * by tests/python/test_memory.py, for each FMU of the workspace: the value references come
 * from the command line (the test reads them from the modelDescription).
 *
 * usage: cycles LIBRARY GUID N INPUT POSITIVE_PARAMETER OUTPUT OUTPUT2 CALCULATED NX NZ
 *   INPUT: an input (set to NaN: refused), POSITIVE_PARAMETER: a parameter that must be > 0
 *   (set to 0: refused), OUTPUT, OUTPUT2: outputs read every session, CALCULATED: a
 *   calculated parameter read every 1000th, NX, NZ: numbers of states and event indicators. */
#include <dlfcn.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "wheelset_hunting.h"
#include "counting_logger.h"

#define LOAD(name) name##_t name = (name##_t)dlsym(lib, #name); \
    if (!name) { fprintf(stderr, "missing %s\n", #name); return 2; }

typedef __typeof__(&fmi2Instantiate) fmi2Instantiate_t;
typedef __typeof__(&fmi2FreeInstance) fmi2FreeInstance_t;
typedef __typeof__(&fmi2SetupExperiment) fmi2SetupExperiment_t;
typedef __typeof__(&fmi2EnterInitializationMode) fmi2EnterInitializationMode_t;
typedef __typeof__(&fmi2ExitInitializationMode) fmi2ExitInitializationMode_t;
typedef __typeof__(&fmi2DoStep) fmi2DoStep_t;
typedef __typeof__(&fmi2GetReal) fmi2GetReal_t;
typedef __typeof__(&fmi2SetReal) fmi2SetReal_t;
typedef __typeof__(&fmi2Terminate) fmi2Terminate_t;
typedef __typeof__(&fmi2GetFMUstate) fmi2GetFMUstate_t;
typedef __typeof__(&fmi2SetFMUstate) fmi2SetFMUstate_t;
typedef __typeof__(&fmi2FreeFMUstate) fmi2FreeFMUstate_t;
typedef __typeof__(&fmi2SerializedFMUstateSize) fmi2SerializedFMUstateSize_t;
typedef __typeof__(&fmi2SerializeFMUstate) fmi2SerializeFMUstate_t;
typedef __typeof__(&fmi2DeSerializeFMUstate) fmi2DeSerializeFMUstate_t;
typedef __typeof__(&fmi2GetDirectionalDerivative) fmi2GetDirectionalDerivative_t;
typedef __typeof__(&fmi2SetRealInputDerivatives) fmi2SetRealInputDerivatives_t;
typedef __typeof__(&fmi2GetRealOutputDerivatives) fmi2GetRealOutputDerivatives_t;
typedef __typeof__(&fmi2EnterContinuousTimeMode) fmi2EnterContinuousTimeMode_t;
typedef __typeof__(&fmi2SetContinuousStates) fmi2SetContinuousStates_t;
typedef __typeof__(&fmi2GetDerivatives) fmi2GetDerivatives_t;
typedef __typeof__(&fmi2GetEventIndicators) fmi2GetEventIndicators_t;
typedef __typeof__(&fmi2SetTime) fmi2SetTime_t;

int main(int argc, char **argv) {
    if (argc != 11) {
        fprintf(stderr, "usage: cycles LIBRARY GUID N INPUT POSITIVE_PARAMETER OUTPUT OUTPUT2 "
                        "CALCULATED NX NZ\n");
        return 2;
    }
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    LOAD(fmi2Instantiate) LOAD(fmi2FreeInstance) LOAD(fmi2SetupExperiment)
    LOAD(fmi2EnterInitializationMode) LOAD(fmi2ExitInitializationMode) LOAD(fmi2DoStep)
    LOAD(fmi2GetReal) LOAD(fmi2SetReal) LOAD(fmi2Terminate)
    LOAD(fmi2GetFMUstate) LOAD(fmi2SetFMUstate) LOAD(fmi2FreeFMUstate)
    LOAD(fmi2SerializedFMUstateSize) LOAD(fmi2SerializeFMUstate) LOAD(fmi2DeSerializeFMUstate)
    LOAD(fmi2GetDirectionalDerivative) LOAD(fmi2SetRealInputDerivatives)
    LOAD(fmi2GetRealOutputDerivatives) LOAD(fmi2EnterContinuousTimeMode)
    LOAD(fmi2SetContinuousStates) LOAD(fmi2GetDerivatives) LOAD(fmi2GetEventIndicators)
    LOAD(fmi2SetTime)

    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    long n = atol(argv[3]);
    const fmi2ValueReference input = (fmi2ValueReference)atol(argv[4]);
    const fmi2ValueReference positive = (fmi2ValueReference)atol(argv[5]);
    const fmi2ValueReference refs[] = {(fmi2ValueReference)atol(argv[6]),
                                       (fmi2ValueReference)atol(argv[7]),
                                       (fmi2ValueReference)atol(argv[8])};
    const size_t nx = (size_t)atol(argv[9]), nz = (size_t)atol(argv[10]);
    if (nx < 1 || nx > 64 || nz > 64) { fprintf(stderr, "NX, NZ out of range\n"); return 2; }
    double out[3], last_y = 0.0;
    int failures = 0;
    for (long i = 0; i < n; i++) {
        fmi2Component c = fmi2Instantiate("w", fmi2CoSimulation, argv[2], NULL, &callbacks,
                                          fmi2False, i % 100 == 0);
        if (!c) { fprintf(stderr, "instantiate failed at cycle %ld\n", i); return 1; }
        double nan = NAN, zero = 0.0, huge = 1e300;
        failures += fmi2DoStep(c, 0.0, 1e-3, fmi2True) != fmi2Error;      /* too early */
        failures += fmi2SetReal(c, &input, 1, &nan) != fmi2Error;         /* NaN input */
        failures += fmi2SetReal(c, &positive, 1, &zero) != fmi2Error;     /* zero mass */
        failures += fmi2SetReal(c, &positive, 1, &huge) != fmi2Error;     /* beyond its range */
        failures += fmi2SetupExperiment(c, fmi2True, 1e-8, 0.0, fmi2False, 0.0) != fmi2OK;
        failures += fmi2EnterInitializationMode(c) != fmi2OK;
        failures += fmi2ExitInitializationMode(c) != fmi2OK;
        failures += fmi2DoStep(c, 0.0, 1e-3, fmi2True) != fmi2OK;
        failures += fmi2GetReal(c, refs, i % 1000 == 0 ? 3 : 2, out) != fmi2OK;
        if (i % 100 == 0) {
            /* FMU states: take, serialize, restore from bytes, free; damaged bytes refused. */
            fmi2FMUstate state = NULL, copy = NULL;
            size_t size = 0;
            failures += fmi2GetFMUstate(c, &state) != fmi2OK;
            failures += fmi2SerializedFMUstateSize(c, state, &size) != fmi2OK;
            char *bytes = malloc(size);
            failures += fmi2SerializeFMUstate(c, state, bytes, size) != fmi2OK;
            failures += fmi2DeSerializeFMUstate(c, bytes, size - 1, &copy) != fmi2Error;
            bytes[size / 2] ^= 1;
            failures += fmi2DeSerializeFMUstate(c, bytes, size, &copy) != fmi2Error;
            bytes[size / 2] ^= 1;
            failures += fmi2DeSerializeFMUstate(c, bytes, size, &copy) != fmi2OK;
            failures += fmi2DoStep(c, 1e-3, 1e-3, fmi2True) != fmi2OK;
            failures += fmi2SetFMUstate(c, copy) != fmi2OK;
            failures += fmi2FreeFMUstate(c, &state) != fmi2OK;
            failures += fmi2FreeFMUstate(c, &copy) != fmi2OK;
            free(bytes);
            /* Derivatives. */
            const fmi2Integer first = 1;
            double one = 1.0, rate = -2.0, dout = 0.0, dy = 0.0;
            failures += fmi2GetDirectionalDerivative(c, refs, 1, &input, 1, &one, &dout) != fmi2OK;
            failures += fmi2SetRealInputDerivatives(c, &input, 1, &first, &rate) != fmi2OK;
            failures += fmi2DoStep(c, 1e-3, 1e-3, fmi2True) != fmi2OK;
            failures += fmi2GetRealOutputDerivatives(c, refs, 1, &first, &dy) != fmi2OK;
            failures += !isfinite(dout) || !isfinite(dy);
            /* A Model Exchange instance beside it. */
            fmi2Component me = fmi2Instantiate("me", fmi2ModelExchange, argv[2], NULL, &callbacks,
                                               fmi2False, fmi2False);
            double x[64] = {0.002, 0.01}, dx[64], z[64];
            failures += me == NULL;
            failures += fmi2EnterInitializationMode(me) != fmi2OK;
            failures += fmi2ExitInitializationMode(me) != fmi2OK;
            failures += fmi2EnterContinuousTimeMode(me) != fmi2OK;
            failures += fmi2SetTime(me, 0.5) != fmi2OK;
            failures += fmi2SetContinuousStates(me, x, nx) != fmi2OK;
            failures += fmi2SetContinuousStates(me, x, nx - 1) != fmi2Error;
            failures += fmi2GetDerivatives(me, dx, nx) != fmi2OK;
            failures += fmi2GetEventIndicators(me, z, nz) != fmi2OK;
            /* States far beyond any motion overflow the forces: never returned with OK. */
            double far[64];
            for (int k = 0; k < nx; k++) far[k] = 1e307;
            failures += fmi2SetContinuousStates(me, far, nx) != fmi2OK;
            failures += fmi2GetDerivatives(me, dx, nx) != fmi2Discard;
            failures += fmi2Terminate(me) != fmi2OK;
            fmi2FreeInstance(me);
        }
        failures += fmi2Terminate(c) != fmi2OK;
        last_y = out[0];
        fmi2FreeInstance(c);
    }
    dlclose(lib);
    printf("%ld cycles, %d unexpected statuses, %d log messages, last y = %.9g\n", n, failures,
           messages, last_y);
    return failures == 0 && isfinite(last_y) ? 0 : 1;
}
