/* A hostile C master with both FMU libraries loaded in one process, as every bogie
 * co-simulation has them: it hands FMU states and components of one library to the other,
 * frees handles twice, keeps states it never frees and lets fmi2FreeInstance take them,
 * deserializes into memory that is not a state, and calls a freed instance. Each must be
 * refused with fmi2Error (or be harmless for the void fmi2FreeInstance) without reading
 * through the pointer: run under valgrind --error-exitcode and under AddressSanitizer by
 * tests/python/test_memory.py (defects 1, 2 and 9 of issue 9).
 *
 * usage: hostile WHEELSET_LIBRARY WHEELSET_GUID FRAME_LIBRARY FRAME_GUID ROUNDS */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "wheelset_hunting.h"
#include "counting_logger.h"

/* The functions this master uses, from one library. */
typedef struct {
    __typeof__(&fmi2Instantiate) instantiate;
    __typeof__(&fmi2FreeInstance) free_instance;
    __typeof__(&fmi2EnterInitializationMode) enter_init;
    __typeof__(&fmi2ExitInitializationMode) exit_init;
    __typeof__(&fmi2DoStep) do_step;
    __typeof__(&fmi2GetFMUstate) get_state;
    __typeof__(&fmi2SetFMUstate) set_state;
    __typeof__(&fmi2FreeFMUstate) free_state;
    __typeof__(&fmi2SerializedFMUstateSize) state_size;
    __typeof__(&fmi2SerializeFMUstate) serialize;
    __typeof__(&fmi2DeSerializeFMUstate) deserialize;
    const char *guid;
} Fmu;

static int load(Fmu *f, const char *path, const char *guid) {
    void *lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 0; }
#define SYM(field, name) f->field = (__typeof__(f->field))dlsym(lib, #name); \
    if (!f->field) { fprintf(stderr, "missing %s\n", #name); return 0; }
    SYM(instantiate, fmi2Instantiate) SYM(free_instance, fmi2FreeInstance)
    SYM(enter_init, fmi2EnterInitializationMode) SYM(exit_init, fmi2ExitInitializationMode)
    SYM(do_step, fmi2DoStep) SYM(get_state, fmi2GetFMUstate) SYM(set_state, fmi2SetFMUstate)
    SYM(free_state, fmi2FreeFMUstate) SYM(state_size, fmi2SerializedFMUstateSize)
    SYM(serialize, fmi2SerializeFMUstate) SYM(deserialize, fmi2DeSerializeFMUstate)
#undef SYM
    f->guid = guid;
    return 1;
}

static fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

static fmi2Component started(const Fmu *f) {
    fmi2Component c = f->instantiate("hostile", fmi2CoSimulation, f->guid, NULL, &callbacks,
                                     fmi2False, fmi2False);
    if (c && (f->enter_init(c) != fmi2OK || f->exit_init(c) != fmi2OK)) return NULL;
    return c;
}

static int failures;
#define EXPECT(call, status) do { fmi2Status got_ = (call); if (got_ != (status)) { \
    fprintf(stderr, "line %d: %s gave %d, expected %d\n", __LINE__, #call, got_, status); \
    failures++; } } while (0)

int main(int argc, char **argv) {
    if (argc != 6) {
        fprintf(stderr, "usage: hostile WHEELSET_LIBRARY WHEELSET_GUID FRAME_LIBRARY "
                        "FRAME_GUID ROUNDS\n");
        return 2;
    }
    Fmu w, f;
    if (!load(&w, argv[1], argv[2]) || !load(&f, argv[3], argv[4])) return 2;
    long rounds = atol(argv[5]);
    for (long i = 0; i < rounds; i++) {
        fmi2Component ws = started(&w), fr = started(&f);
        if (!ws || !fr) { fprintf(stderr, "instantiation failed\n"); return 1; }
        EXPECT(w.do_step(ws, 0.0, 1e-3, fmi2True), fmi2OK);

        /* 1: a state of the other library, and a handle freed twice. */
        fmi2FMUstate theirs = NULL, mine = NULL, copy;
        EXPECT(f.get_state(fr, &theirs), fmi2OK);
        EXPECT(w.set_state(ws, theirs), fmi2Error);
        size_t size = 0;
        EXPECT(w.state_size(ws, theirs, &size), fmi2Error);
        EXPECT(w.get_state(ws, &mine), fmi2OK);
        copy = mine;
        EXPECT(w.free_state(ws, &mine), fmi2OK);
        EXPECT(w.free_state(ws, &copy), fmi2Error);
        EXPECT(w.set_state(ws, copy), fmi2Error);
        EXPECT(f.free_state(fr, &theirs), fmi2OK);

        /* 9: deserialization into memory that is not a live state of this instance. */
        fmi2FMUstate s = NULL;
        EXPECT(w.get_state(ws, &s), fmi2OK);
        EXPECT(w.state_size(ws, s, &size), fmi2OK);
        char *bytes = malloc(size);
        EXPECT(w.serialize(ws, s, bytes, size), fmi2OK);
        char *not_a_state = malloc(64);
        memset(not_a_state, 0x5a, 64);
        fmi2FMUstate slot = not_a_state;
        EXPECT(w.deserialize(ws, bytes, size, &slot), fmi2Error);
        for (int k = 0; k < 64; k++) failures += not_a_state[k] != 0x5a;
        free(not_a_state);
        /* An address inside a live state is not a handle either. (A freed handle may be
         * live again: the allocator reuses addresses, as for any C FMU.) */
        slot = (char *)s + 8;
        EXPECT(w.deserialize(ws, bytes, size, &slot), fmi2Error);
        EXPECT(w.set_state(ws, slot), fmi2Error);
        /* The frame library does not take the wheelset's bytes either. */
        fmi2FMUstate elsewhere = NULL;
        EXPECT(f.deserialize(fr, bytes, size, &elsewhere), fmi2Error);
        free(bytes);

        /* 2: states never freed by the master go with the instance. */
        for (int k = 0; k < 5; k++) {
            fmi2FMUstate kept = NULL;
            EXPECT(w.get_state(ws, &kept), fmi2OK);
            fmi2FMUstate frame_kept = NULL;
            EXPECT(f.get_state(fr, &frame_kept), fmi2OK);
        }

        /* Components of the other library, and freed ones. */
        EXPECT(w.do_step(fr, 0.0, 1e-3, fmi2True), fmi2Error);
        EXPECT(f.do_step(ws, 1e-3, 1e-3, fmi2True), fmi2Error);
        w.free_instance(ws);
        f.free_instance(fr);
        EXPECT(w.do_step(ws, 1e-3, 1e-3, fmi2True), fmi2Error);
        EXPECT(w.get_state(ws, &s), fmi2Error);
        w.free_instance(ws); /* twice */
        f.free_instance(fr);
    }
    printf("%ld rounds, %d unexpected results, %d log messages\n", rounds, failures, messages);
    return failures == 0 ? 0 : 1;
}
