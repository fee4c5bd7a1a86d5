/* Compile-time proof that include/wheelset_hunting.h declares every FMI 2.0 function of the
 * common, Co-Simulation and Model Exchange interfaces with the standard's signature.
 *
 * The standard's types are written here in plain C (fmi2TypesPlatform.h: fmi2Component is
 * void*, fmi2Real double, fmi2Integer and fmi2Boolean int, fmi2String const char*, ...), and
 * each exported function is checked against the function type the standard declares in
 * fmi2FunctionTypes.h. Built with -fsyntax-only by tests/generated_files.rs. */
#include <stddef.h>
#include "wheelset_hunting.h"

#define SAME_TYPE(a, b) __builtin_types_compatible_p(a, b)
#define CHECK(function, type) \
    _Static_assert(SAME_TYPE(__typeof__(function), type), \
                   #function " does not have the signature of the FMI 2.0 standard")

/* Scalar types. */
_Static_assert(SAME_TYPE(fmi2Component, void *), "fmi2Component");
_Static_assert(SAME_TYPE(fmi2ComponentEnvironment, void *), "fmi2ComponentEnvironment");
_Static_assert(SAME_TYPE(fmi2FMUstate, void *), "fmi2FMUstate");
_Static_assert(SAME_TYPE(fmi2ValueReference, unsigned int), "fmi2ValueReference");
_Static_assert(SAME_TYPE(fmi2Real, double), "fmi2Real");
_Static_assert(SAME_TYPE(fmi2Integer, int), "fmi2Integer");
_Static_assert(SAME_TYPE(fmi2Boolean, int), "fmi2Boolean");
_Static_assert(SAME_TYPE(fmi2Char, char), "fmi2Char");
_Static_assert(SAME_TYPE(fmi2String, const char *), "fmi2String");
_Static_assert(SAME_TYPE(fmi2Byte, char), "fmi2Byte");

/* Enumerations: the standard's values, and the standard's enum types are the integer types
 * this header uses for the enumerations a master passes in. */
typedef enum { std_fmi2ModelExchange, std_fmi2CoSimulation } std_fmi2Type;
typedef enum {
    std_fmi2DoStepStatus,
    std_fmi2PendingStatus,
    std_fmi2LastSuccessfulTime,
    std_fmi2Terminated
} std_fmi2StatusKind;
_Static_assert(SAME_TYPE(std_fmi2Type, fmi2Type), "fmi2Type");
_Static_assert(SAME_TYPE(std_fmi2StatusKind, fmi2StatusKind), "fmi2StatusKind");
_Static_assert(fmi2ModelExchange == 0 && fmi2CoSimulation == 1, "fmi2Type values");
_Static_assert(fmi2DoStepStatus == 0 && fmi2PendingStatus == 1 && fmi2LastSuccessfulTime == 2 &&
                   fmi2Terminated == 3, "fmi2StatusKind values");
_Static_assert(fmi2OK == 0 && fmi2Warning == 1 && fmi2Discard == 2 && fmi2Error == 3 &&
                   fmi2Fatal == 4 && fmi2Pending == 5, "fmi2Status values");
_Static_assert(sizeof(fmi2Status) == sizeof(int), "fmi2Status is an int-sized enum");
_Static_assert(fmi2True == 1 && fmi2False == 0, "fmi2Boolean values");

/* fmi2CallbackFunctions: five members in the standard's order and types. */
typedef struct {
    void (*logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} std_callbacks;
/* Member m of the header's struct ours is where and what it is in the standard's theirs. */
#define SAME_MEMBER(ours, theirs, m) \
    _Static_assert(offsetof(ours, m) == offsetof(theirs, m) && \
                       SAME_TYPE(__typeof__(((ours *)0)->m), __typeof__(((theirs *)0)->m)), \
                   #ours "." #m)
SAME_MEMBER(fmi2CallbackFunctions, std_callbacks, logger);
SAME_MEMBER(fmi2CallbackFunctions, std_callbacks, allocateMemory);
SAME_MEMBER(fmi2CallbackFunctions, std_callbacks, freeMemory);
SAME_MEMBER(fmi2CallbackFunctions, std_callbacks, stepFinished);
SAME_MEMBER(fmi2CallbackFunctions, std_callbacks, componentEnvironment);
_Static_assert(sizeof(fmi2CallbackFunctions) == sizeof(std_callbacks), "fmi2CallbackFunctions size");

/* Common functions. */
CHECK(fmi2GetTypesPlatform, const char *(void));
CHECK(fmi2GetVersion, const char *(void));
CHECK(fmi2SetDebugLogging, fmi2Status(void *, int, size_t, const char *const[]));
CHECK(fmi2Instantiate, void *(const char *, std_fmi2Type, const char *, const char *,
                              const fmi2CallbackFunctions *, int, int));
CHECK(fmi2FreeInstance, void(void *));
CHECK(fmi2SetupExperiment, fmi2Status(void *, int, double, double, int, double));
CHECK(fmi2EnterInitializationMode, fmi2Status(void *));
CHECK(fmi2ExitInitializationMode, fmi2Status(void *));
CHECK(fmi2Terminate, fmi2Status(void *));
CHECK(fmi2Reset, fmi2Status(void *));
CHECK(fmi2GetReal, fmi2Status(void *, const unsigned int[], size_t, double[]));
CHECK(fmi2GetInteger, fmi2Status(void *, const unsigned int[], size_t, int[]));
CHECK(fmi2GetBoolean, fmi2Status(void *, const unsigned int[], size_t, int[]));
CHECK(fmi2GetString, fmi2Status(void *, const unsigned int[], size_t, const char *[]));
CHECK(fmi2SetReal, fmi2Status(void *, const unsigned int[], size_t, const double[]));
CHECK(fmi2SetInteger, fmi2Status(void *, const unsigned int[], size_t, const int[]));
CHECK(fmi2SetBoolean, fmi2Status(void *, const unsigned int[], size_t, const int[]));
CHECK(fmi2SetString, fmi2Status(void *, const unsigned int[], size_t, const char *const[]));
CHECK(fmi2GetFMUstate, fmi2Status(void *, void **));
CHECK(fmi2SetFMUstate, fmi2Status(void *, void *));
CHECK(fmi2FreeFMUstate, fmi2Status(void *, void **));
CHECK(fmi2SerializedFMUstateSize, fmi2Status(void *, void *, size_t *));
CHECK(fmi2SerializeFMUstate, fmi2Status(void *, void *, char[], size_t));
CHECK(fmi2DeSerializeFMUstate, fmi2Status(void *, const char[], size_t, void **));
CHECK(fmi2GetDirectionalDerivative,
      fmi2Status(void *, const unsigned int[], size_t, const unsigned int[], size_t,
                 const double[], double[]));

/* Co-Simulation functions. */
CHECK(fmi2SetRealInputDerivatives,
      fmi2Status(void *, const unsigned int[], size_t, const int[], const double[]));
CHECK(fmi2GetRealOutputDerivatives,
      fmi2Status(void *, const unsigned int[], size_t, const int[], double[]));
CHECK(fmi2DoStep, fmi2Status(void *, double, double, int));
CHECK(fmi2CancelStep, fmi2Status(void *));
CHECK(fmi2GetStatus, fmi2Status(void *, const std_fmi2StatusKind, fmi2Status *));
CHECK(fmi2GetRealStatus, fmi2Status(void *, const std_fmi2StatusKind, double *));
CHECK(fmi2GetIntegerStatus, fmi2Status(void *, const std_fmi2StatusKind, int *));
CHECK(fmi2GetBooleanStatus, fmi2Status(void *, const std_fmi2StatusKind, int *));
CHECK(fmi2GetStringStatus, fmi2Status(void *, const std_fmi2StatusKind, const char **));

/* fmi2EventInfo: five fmi2Booleans and an fmi2Real, in the standard's order. */
typedef struct {
    int newDiscreteStatesNeeded;
    int terminateSimulation;
    int nominalsOfContinuousStatesChanged;
    int valuesOfContinuousStatesChanged;
    int nextEventTimeDefined;
    double nextEventTime;
} std_event_info;
SAME_MEMBER(fmi2EventInfo, std_event_info, newDiscreteStatesNeeded);
SAME_MEMBER(fmi2EventInfo, std_event_info, terminateSimulation);
SAME_MEMBER(fmi2EventInfo, std_event_info, nominalsOfContinuousStatesChanged);
SAME_MEMBER(fmi2EventInfo, std_event_info, valuesOfContinuousStatesChanged);
SAME_MEMBER(fmi2EventInfo, std_event_info, nextEventTimeDefined);
SAME_MEMBER(fmi2EventInfo, std_event_info, nextEventTime);
_Static_assert(sizeof(fmi2EventInfo) == sizeof(std_event_info), "fmi2EventInfo size");

/* Model Exchange functions. */
CHECK(fmi2EnterEventMode, fmi2Status(void *));
CHECK(fmi2NewDiscreteStates, fmi2Status(void *, fmi2EventInfo *));
CHECK(fmi2EnterContinuousTimeMode, fmi2Status(void *));
CHECK(fmi2CompletedIntegratorStep, fmi2Status(void *, int, int *, int *));
CHECK(fmi2SetTime, fmi2Status(void *, double));
CHECK(fmi2SetContinuousStates, fmi2Status(void *, const double[], size_t));
CHECK(fmi2GetDerivatives, fmi2Status(void *, double[], size_t));
CHECK(fmi2GetEventIndicators, fmi2Status(void *, double[], size_t));
CHECK(fmi2GetContinuousStates, fmi2Status(void *, double[], size_t));
CHECK(fmi2GetNominalsOfContinuousStates, fmi2Status(void *, double[], size_t));
