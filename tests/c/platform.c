/* A C master for every platform the FMUs are built for: the same source is compiled by gcc
 * (linux64), MinGW (win64, run under wine) and gcc-aarch64-linux-gnu (run under qemu), and
 * loads the FMU's library at run time as a tool on that platform would. Run by
 * tests/python/test_platforms.py, which compares the outputs of the platforms.
 *
 * usage: platform LIBRARY GUID OUTPUT_VR OUT [START_VR START_VALUE]
 *   1. The default case: 20 s at 1 ms communication steps, tolerance 1e-8, stop time 20 s
 *      (with the start value set first, if given); OUTPUT_VR is read after every step and written to OUT,
 *      one value per line, with 17 significant digits (exact round trip).
 *   2. Three cycles of instantiate, 1 s of steps, fmi2GetFMUstate, 1 s more, fmi2SetFMUstate,
 *      the same second again (it must repeat bit for bit), the state serialized and
 *      deserialized (the same again), states freed, instance freed.
 * Prints "default case: N steps" and "cycles: 3 ok", and returns 0 when all went well. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "loader.h"
#include "wheelset_hunting.h"

#define FMI(name) static __typeof__(&name) p_##name;
#define LOAD(name) LOAD_AS(name, __typeof__(&name))
#define FUNCTIONS(X) X(fmi2Instantiate) X(fmi2FreeInstance) X(fmi2SetupExperiment)        \
    X(fmi2EnterInitializationMode) X(fmi2ExitInitializationMode) X(fmi2DoStep)            \
    X(fmi2GetReal) X(fmi2SetReal) X(fmi2GetFMUstate) X(fmi2SetFMUstate) X(fmi2FreeFMUstate) \
    X(fmi2SerializedFMUstateSize) X(fmi2SerializeFMUstate) X(fmi2DeSerializeFMUstate)
FUNCTIONS(FMI)

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env; (void)instance; (void)category;
    if (status >= fmi2Warning) fprintf(stderr, "FMU: %s\n", message);
}

static const char *guid;
static int have_start;
static fmi2ValueReference start_vr;
static double start_value;

/* A started Co-Simulation instance, or NULL. */
static fmi2Component start(void) {
    static fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    fmi2Component c = p_fmi2Instantiate("platform", fmi2CoSimulation, guid, "", &callbacks,
                                        fmi2False, fmi2False);
    if (!c) return NULL;
    int bad = have_start && p_fmi2SetReal(c, &start_vr, 1, &start_value) != fmi2OK;
    bad |= p_fmi2SetupExperiment(c, fmi2True, 1e-8, 0.0, fmi2True, 20.0) != fmi2OK;
    bad |= p_fmi2EnterInitializationMode(c) != fmi2OK;
    bad |= p_fmi2ExitInitializationMode(c) != fmi2OK;
    if (bad) { p_fmi2FreeInstance(c); return NULL; }
    return c;
}

/* Steps n times 1 ms from step k, reading vr into out (if not NULL); 0 on success. The
   cycles restore earlier states, so no step sets noSetFMUStatePriorToCurrentPoint. */
static int steps(fmi2Component c, long k, long n, fmi2ValueReference vr, double *out) {
    for (long i = 0; i < n; i++) {
        double y;
        if (p_fmi2DoStep(c, (k + i) * 1e-3, 1e-3, fmi2False) != fmi2OK) return 1;
        if (p_fmi2GetReal(c, &vr, 1, &y) != fmi2OK) return 1;
        if (out) out[i] = y;
    }
    return 0;
}

int main(int argc, char **argv) {
    if (argc != 5 && argc != 7) {
        fprintf(stderr, "usage: platform LIBRARY GUID OUTPUT_VR OUT [START_VR START_VALUE]\n");
        return 2;
    }
    void *lib = OPEN(argv[1]);
    if (!lib) { fprintf(stderr, "cannot load %s\n", argv[1]); return 2; }
    FUNCTIONS(LOAD)
    guid = argv[2];
    fmi2ValueReference vr = (fmi2ValueReference)strtoul(argv[3], NULL, 10);
    if (argc == 7) {
        have_start = 1;
        start_vr = (fmi2ValueReference)strtoul(argv[5], NULL, 10);
        start_value = strtod(argv[6], NULL);
    }

    enum { N = 20000, SECOND = 1000 };
    static double y[N], again[SECOND], first[SECOND];
    fmi2Component c = start();
    if (!c || steps(c, 0, N, vr, y)) { fprintf(stderr, "default case failed\n"); return 1; }
    p_fmi2FreeInstance(c);
    if (write_default_case(argv[4], y, N)) return 2;

    int ok = 0;
    for (int cycle = 0; cycle < 3; cycle++) {
        fmi2FMUstate state = NULL, copy = NULL;
        size_t size = 0;
        c = start();
        if (!c || steps(c, 0, SECOND, vr, NULL)) break;
        if (p_fmi2GetFMUstate(c, &state) != fmi2OK) break;
        if (steps(c, SECOND, SECOND, vr, first)) break;
        if (p_fmi2SetFMUstate(c, state) != fmi2OK) break;
        if (steps(c, SECOND, SECOND, vr, again)) break;
        if (memcmp(first, again, sizeof first)) { fprintf(stderr, "restored run differs\n"); break; }
        if (p_fmi2SerializedFMUstateSize(c, state, &size) != fmi2OK) break;
        char *bytes = malloc(size);
        int bad = !bytes || p_fmi2SerializeFMUstate(c, state, bytes, size) != fmi2OK
                  || p_fmi2DeSerializeFMUstate(c, bytes, size, &copy) != fmi2OK;
        free(bytes);
        if (bad || p_fmi2SetFMUstate(c, copy) != fmi2OK) break;
        if (steps(c, SECOND, SECOND, vr, again)) break;
        if (memcmp(first, again, sizeof first)) { fprintf(stderr, "deserialized run differs\n"); break; }
        if (p_fmi2FreeFMUstate(c, &state) != fmi2OK || p_fmi2FreeFMUstate(c, &copy) != fmi2OK) break;
        p_fmi2FreeInstance(c);
        ok++;
    }
    printf("cycles: %d ok\n", ok);
    return ok == 3 ? 0 : 1;
}
