/* The FMI 3.0 counterpart of platform.c: a C master for every platform of the FMI 3.0 .fmu
 * files (x86_64-linux, x86_64-windows under wine, aarch64-linux under qemu), which loads the
 * FMU's library at run time and resolves the fmi3 functions by name. The function pointer
 * types are the standard's own (fmi3FunctionTypes.h), not the FMU's header, so a mismatch
 * between the two shows up here. Run by tests/python/test_platforms.py.
 *
 * usage: platform3 LIBRARY INSTANTIATION_TOKEN OUTPUT_VR OUT
 *   0. fmi3GetVersion must be "3.0"; fmi3InstantiateCoSimulation with a wrong token must
 *      return NULL (what it logs is printed).
 *   1. The default case, Co-Simulation: tolerance 1e-8, start 0, stop 20, 20000
 *      communication steps of 1 ms; OUTPUT_VR is read with fmi3GetFloat64 after every step
 *      and written to OUT, one value per line, with 17 significant digits (exact round
 *      trip). Every fmi3DoStep must return fmi3OK, no event, no termination, no early
 *      return and lastSuccessfulTime = the end of the step. Then fmi3Terminate and
 *      fmi3FreeInstance.
 *   2. Three cycles of instantiate, 1 s of steps, fmi3GetFMUState, 1 s more, the state
 *      serialized (fmi3SerializedFMUStateSize, fmi3SerializeFMUState) and deserialized
 *      (fmi3DeserializeFMUState), fmi3SetFMUState to the deserialized copy and the same
 *      second again, fmi3SetFMUState to the original and the same second again: both must
 *      repeat it bit for bit, and the copy must serialize to the same bytes. States freed
 *      with fmi3FreeFMUState (which must set them to NULL), fmi3Terminate, fmi3FreeInstance.
 *   3. A Model Exchange smoke: fmi3InstantiateModelExchange, initialization with the same
 *      arguments, fmi3UpdateDiscreteStates until no update is needed,
 *      fmi3EnterContinuousTimeMode, the numbers of continuous states and event indicators,
 *      the states, their derivatives and the event indicators; then one explicit Euler step
 *      of 1 ms (fmi3SetTime, fmi3SetContinuousStates, fmi3CompletedIntegratorStep) and the
 *      derivatives and event indicators again. Printed as "me NAME INDEX VALUE" (%.17g).
 * Every message the FMU logs is printed as "log: [STATUS] CATEGORY: MESSAGE". Prints
 * "default case: N steps", "cycles: 3 ok", "state: N bytes, fnv1a H", "log messages: N" and
 * "model exchange: ok", and returns 0 when all went well. */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fmi3FunctionTypes.h"
#include "loader.h"

#define DECLARE(name) static name##TYPE *p_##name;
#define LOAD(name) LOAD_AS(name, name##TYPE *)
#define FUNCTIONS(X) X(fmi3GetVersion) X(fmi3InstantiateCoSimulation)                       \
    X(fmi3InstantiateModelExchange) X(fmi3FreeInstance) X(fmi3EnterInitializationMode)     \
    X(fmi3ExitInitializationMode) X(fmi3Terminate) X(fmi3DoStep) X(fmi3GetFloat64)         \
    X(fmi3GetFMUState) X(fmi3SetFMUState) X(fmi3FreeFMUState)                              \
    X(fmi3SerializedFMUStateSize) X(fmi3SerializeFMUState) X(fmi3DeserializeFMUState)      \
    X(fmi3UpdateDiscreteStates) X(fmi3EnterContinuousTimeMode)                             \
    X(fmi3GetNumberOfContinuousStates) X(fmi3GetNumberOfEventIndicators)                   \
    X(fmi3GetContinuousStates) X(fmi3GetContinuousStateDerivatives)                        \
    X(fmi3GetEventIndicators) X(fmi3SetTime) X(fmi3SetContinuousStates)                    \
    X(fmi3CompletedIntegratorStep)
FUNCTIONS(DECLARE)

/* The instance environment: the logger checks that the FMU hands it back unchanged. */
struct environment { unsigned magic; long messages; };
enum { MAGIC = 0x464d4933u };
static struct environment environment = {MAGIC, 0};

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                   fmi3String message) {
    static const char *const names[] = {"OK", "Warning", "Discard", "Error", "Fatal"};
    struct environment *e = env;
    if (e != &environment || e->magic != MAGIC) {
        printf("log: the FMU passed a wrong instance environment %p\n", env);
        fflush(stdout);
        abort();
    }
    e->messages++;
    printf("log: [%s] %s: %s\n", (unsigned)status <= fmi3Fatal ? names[status] : "?",
           category ? category : "(null)", message ? message : "(null)");
}

static const char *token;

#define CHECK(call) do { if ((call) != fmi3OK) {                          \
        fprintf(stderr, "%s:%d: %s did not return fmi3OK\n", __FILE__, __LINE__, #call); \
        return 1; } } while (0)

/* A Co-Simulation instance in Step Mode, or NULL. */
static fmi3Instance start(void) {
    fmi3Instance c = p_fmi3InstantiateCoSimulation("platform3", token, NULL, fmi3False,
                                                   fmi3False, fmi3False, fmi3False, NULL, 0,
                                                   &environment, logger, NULL);
    if (!c) return NULL;
    if (p_fmi3EnterInitializationMode(c, fmi3True, 1e-8, 0.0, fmi3True, 20.0) != fmi3OK
        || p_fmi3ExitInitializationMode(c) != fmi3OK) {
        p_fmi3FreeInstance(c);
        return NULL;
    }
    return c;
}

/* Steps n times 1 ms from step k, reading vr into out (if not NULL); 0 on success. */
static int steps(fmi3Instance c, long k, long n, fmi3Boolean no_set_prior,
                 fmi3ValueReference vr, double *out) {
    for (long i = 0; i < n; i++) {
        double t = (k + i) * 1e-3, y, reached = -1.0;
        fmi3Boolean event = fmi3True, terminate = fmi3True, early = fmi3True;
        fmi3Status s = p_fmi3DoStep(c, t, 1e-3, no_set_prior, &event, &terminate, &early,
                                    &reached);
        if (s != fmi3OK || event || terminate || early || reached != t + 1e-3) {
            fprintf(stderr, "fmi3DoStep(%.17g, 0.001) = %d, eventHandlingNeeded %d, "
                    "terminateSimulation %d, earlyReturn %d, lastSuccessfulTime %.17g\n",
                    t, (int)s, (int)event, (int)terminate, (int)early, reached);
            return 1;
        }
        CHECK(p_fmi3GetFloat64(c, &vr, 1, &y, 1));
        if (out) out[i] = y;
    }
    return 0;
}

static uint64_t fnv1a(const fmi3Byte *bytes, size_t size) {
    uint64_t h = 14695981039346656037ull;
    for (size_t i = 0; i < size; i++) h = (h ^ bytes[i]) * 1099511628211ull;
    return h;
}

enum { N = 20000, SECOND = 1000 };

/* One cycle of section 2; 0 on success. */
static int cycle(fmi3ValueReference vr, int report) {
    static double first[SECOND], again[SECOND];
    fmi3FMUState state = NULL, copy = NULL;
    size_t size = 0, size2 = 0;
    fmi3Instance c = start();
    if (!c) { fprintf(stderr, "cycle: no instance\n"); return 1; }
    if (steps(c, 0, SECOND, fmi3False, vr, NULL)) return 1;
    CHECK(p_fmi3GetFMUState(c, &state));
    if (!state) { fprintf(stderr, "fmi3GetFMUState gave NULL\n"); return 1; }
    if (steps(c, SECOND, SECOND, fmi3False, vr, first)) return 1;

    CHECK(p_fmi3SerializedFMUStateSize(c, state, &size));
    fmi3Byte *bytes = malloc(size ? size : 1), *bytes2 = NULL;
    if (!bytes) return 1;
    CHECK(p_fmi3SerializeFMUState(c, state, bytes, size));
    CHECK(p_fmi3DeserializeFMUState(c, bytes, size, &copy));
    if (!copy) { fprintf(stderr, "fmi3DeserializeFMUState gave NULL\n"); return 1; }
    CHECK(p_fmi3SerializedFMUStateSize(c, copy, &size2));
    if (size2 != size) { fprintf(stderr, "copy: %zu bytes, not %zu\n", size2, size); return 1; }
    bytes2 = malloc(size ? size : 1);
    if (!bytes2) return 1;
    CHECK(p_fmi3SerializeFMUState(c, copy, bytes2, size));
    if (memcmp(bytes, bytes2, size)) { fprintf(stderr, "copy serializes differently\n"); return 1; }
    if (report) printf("state: %zu bytes, fnv1a %016" PRIx64 "\n", size, fnv1a(bytes, size));
    free(bytes);
    free(bytes2);

    CHECK(p_fmi3SetFMUState(c, copy));
    if (steps(c, SECOND, SECOND, fmi3False, vr, again)) return 1;
    if (memcmp(first, again, sizeof first)) { fprintf(stderr, "deserialized run differs\n"); return 1; }
    CHECK(p_fmi3SetFMUState(c, state));
    if (steps(c, SECOND, SECOND, fmi3False, vr, again)) return 1;
    if (memcmp(first, again, sizeof first)) { fprintf(stderr, "restored run differs\n"); return 1; }

    CHECK(p_fmi3FreeFMUState(c, &state));
    CHECK(p_fmi3FreeFMUState(c, &copy));
    if (state || copy) { fprintf(stderr, "fmi3FreeFMUState left the pointer set\n"); return 1; }
    CHECK(p_fmi3Terminate(c));
    p_fmi3FreeInstance(c);
    return 0;
}

static void print(const char *name, const double *values, size_t n) {
    for (size_t i = 0; i < n; i++) printf("me %s %zu %.17g\n", name, i, values[i]);
}

/* Section 3; 0 on success. */
static int model_exchange(void) {
    enum { MAX = 64 };
    double x[MAX], dx[MAX], z[MAX];
    size_t nx = 0, nz = 0;
    fmi3Boolean update = fmi3True, terminate = fmi3True, nominals, values, timed, enter;
    double next;
    fmi3Instance m = p_fmi3InstantiateModelExchange("platform3-me", token, NULL, fmi3False,
                                                    fmi3False, &environment, logger);
    if (!m) { fprintf(stderr, "fmi3InstantiateModelExchange gave NULL\n"); return 1; }
    CHECK(p_fmi3EnterInitializationMode(m, fmi3True, 1e-8, 0.0, fmi3True, 20.0));
    CHECK(p_fmi3ExitInitializationMode(m));
    for (int i = 0; update; i++) {
        if (i == 100) { fprintf(stderr, "discrete states never settle\n"); return 1; }
        CHECK(p_fmi3UpdateDiscreteStates(m, &update, &terminate, &nominals, &values, &timed,
                                         &next));
        if (terminate) { fprintf(stderr, "the FMU asks to terminate\n"); return 1; }
    }
    CHECK(p_fmi3EnterContinuousTimeMode(m));
    CHECK(p_fmi3GetNumberOfContinuousStates(m, &nx));
    CHECK(p_fmi3GetNumberOfEventIndicators(m, &nz));
    printf("me nx 0 %zu\nme nz 0 %zu\n", nx, nz);
    if (nx > MAX || nz > MAX) { fprintf(stderr, "more than %d states\n", MAX); return 1; }
    CHECK(p_fmi3GetContinuousStates(m, x, nx));
    CHECK(p_fmi3GetContinuousStateDerivatives(m, dx, nx));
    CHECK(p_fmi3GetEventIndicators(m, z, nz));
    print("x0", x, nx);
    print("dx0", dx, nx);
    print("z0", z, nz);

    const double h = 1e-3;
    for (size_t i = 0; i < nx; i++) x[i] += h * dx[i];
    CHECK(p_fmi3SetTime(m, h));
    CHECK(p_fmi3SetContinuousStates(m, x, nx));
    enter = terminate = fmi3True;
    CHECK(p_fmi3CompletedIntegratorStep(m, fmi3True, &enter, &terminate));
    printf("me enterEventMode 0 %d\nme terminateSimulation 0 %d\n", (int)enter, (int)terminate);
    CHECK(p_fmi3GetContinuousStateDerivatives(m, dx, nx));
    CHECK(p_fmi3GetEventIndicators(m, z, nz));
    print("x1", x, nx);
    print("dx1", dx, nx);
    print("z1", z, nz);
    CHECK(p_fmi3Terminate(m));
    p_fmi3FreeInstance(m);
    return 0;
}

int main(int argc, char **argv) {
    if (argc != 5) {
        fprintf(stderr, "usage: platform3 LIBRARY INSTANTIATION_TOKEN OUTPUT_VR OUT\n");
        return 2;
    }
    setvbuf(stdout, NULL, _IOLBF, 1 << 12);
    void *lib = OPEN(argv[1]);
    if (!lib) { fprintf(stderr, "cannot load %s\n", argv[1]); return 2; }
    FUNCTIONS(LOAD)
    token = argv[2];
    fmi3ValueReference vr = (fmi3ValueReference)strtoul(argv[3], NULL, 10);

    const char *version = p_fmi3GetVersion();
    printf("fmi3GetVersion: %s\n", version ? version : "(null)");
    if (!version || strcmp(version, "3.0")) return 1;

    long before = environment.messages;
    fmi3Instance bad = p_fmi3InstantiateCoSimulation("wrong-token", "{not-the-token}", NULL,
                                                     fmi3False, fmi3False, fmi3False,
                                                     fmi3False, NULL, 0, &environment,
                                                     logger, NULL);
    printf("wrong token: %s, %ld log messages\n", bad ? "an instance" : "NULL",
           environment.messages - before);
    if (bad) { p_fmi3FreeInstance(bad); return 1; }

    static double y[N];
    fmi3Instance c = start();
    if (!c || steps(c, 0, N, fmi3True, vr, y)) { fprintf(stderr, "default case failed\n"); return 1; }
    CHECK(p_fmi3Terminate(c));
    p_fmi3FreeInstance(c);
    if (write_default_case(argv[4], y, N)) return 2;

    int ok = 0;
    while (ok < 3 && cycle(vr, ok == 0) == 0) ok++;
    printf("cycles: %d ok\n", ok);
    if (ok != 3) return 1;

    if (model_exchange()) return 1;
    printf("model exchange: ok\n");
    printf("log messages: %ld\n", environment.messages);
    return 0;
}
