/* A test FMU (FMI 2.0 Co-Simulation) with a closed-form branch of cycles: the Hopf normal
 * form with a quintic term,
 *
 *     x' = x g - omega y,   y' = y g + omega x,   g = p + a r^2 - r^4,   r^2 = x^2 + y^2.
 *
 * In polar form r' = r g, theta' = omega: the equilibrium has the eigenvalues p +/- i omega
 * (a Hopf point at p = 0), every cycle is a circle r^2 = u with p = u^2 - a u, of period
 * 2 pi / omega and non-trivial Floquet multiplier exp(2 u (a - 2 u) T). For a > 0 the Hopf
 * point is subcritical and the branch folds at p = -a^2 / 4, u = a / 2; for a < 0 it is
 * supercritical. The continuation's tests hold the branch against these formulas.
 *
 * fmi2DoStep integrates u' = 2 u g(u) by classical Runge-Kutta in sub-steps of at most
 * 1e-3 (error ~1e-15 here) and turns theta by omega h exactly. Only what the continuation
 * calls is implemented; the rest of the FMI 2.0 functions exist (fmpy loads them all) and
 * return fmi2Error. */

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char *fmi2String;
typedef char fmi2Byte;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef int fmi2StatusKind;

typedef struct {
    void (*logger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

/* Value references, as in modelDescription.xml. */
enum { X = 1, Y, DER_X, DER_Y, P, A, OMEGA, X0, Y0, N_REFS };

typedef struct {
    double value[N_REFS];
    int initialised;
    fmi2CallbackFunctions cb;
} Instance;

static void say(Instance *m, fmi2Status status, const char *text) {
    if (m->cb.logger)
        m->cb.logger(m->cb.componentEnvironment, "normal_form", status, "logError", "%s", text);
}

static double growth(const Instance *m, double u) {
    return m->value[P] + m->value[A] * u - u * u;
}

static void rates(Instance *m) {
    double x = m->value[X], y = m->value[Y], g = growth(m, x * x + y * y);
    m->value[DER_X] = x * g - m->value[OMEGA] * y;
    m->value[DER_Y] = y * g + m->value[OMEGA] * x;
}

const char *fmi2GetTypesPlatform(void) { return "default"; }
const char *fmi2GetVersion(void) { return "2.0"; }

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid,
                              fmi2String location, const fmi2CallbackFunctions *cb,
                              fmi2Boolean visible, fmi2Boolean logging) {
    (void)name; (void)location; (void)visible; (void)logging;
    if (!cb || type != fmi2CoSimulation || !guid || strcmp(guid, "{normal-form-hopf-quintic}"))
        return NULL;
    Instance *m = calloc(1, sizeof(Instance));
    if (!m)
        return NULL;
    m->cb = *cb;
    m->value[P] = -0.1;
    m->value[A] = 1.0;
    m->value[OMEGA] = 2.0 * M_PI;
    return m;
}

void fmi2FreeInstance(fmi2Component c) { free(c); }

fmi2Status fmi2Reset(fmi2Component c) {
    Instance *m = c;
    fmi2CallbackFunctions cb = m->cb;
    memset(m, 0, sizeof(*m));
    m->cb = cb;
    m->value[P] = -0.1;
    m->value[A] = 1.0;
    m->value[OMEGA] = 2.0 * M_PI;
    return fmi2OK;
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tol_defined, fmi2Real tol,
                               fmi2Real start, fmi2Boolean stop_defined, fmi2Real stop) {
    (void)c; (void)tol_defined; (void)tol; (void)start; (void)stop_defined; (void)stop;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Instance *m = c;
    m->value[X] = m->value[X0];
    m->value[Y] = m->value[Y0];
    rates(m);
    m->initialised = 1;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
    Instance *m = c;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] < X || vr[i] >= N_REFS) {
            say(m, fmi2Error, "fmi2GetReal: unknown value reference");
            return fmi2Error;
        }
        v[i] = m->value[vr[i]];
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                       const fmi2Real v[]) {
    Instance *m = c;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] < P || vr[i] >= N_REFS || !isfinite(v[i])) {
            say(m, fmi2Error, "fmi2SetReal: not a parameter, or not finite");
            return fmi2Error;
        }
        m->value[vr[i]] = v[i];
    }
    return fmi2OK;
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no_prior) {
    Instance *m = c;
    (void)t; (void)no_prior;
    if (!m->initialised || !(h > 0)) {
        say(m, fmi2Error, "fmi2DoStep: not initialised, or a step that is not positive");
        return fmi2Error;
    }
    double x = m->value[X], y = m->value[Y];
    double u = x * x + y * y, theta = atan2(y, x);
    int n = (int)ceil(h / 1e-3);
    double dt = h / n;
    for (int k = 0; k < n; k++) {
        double k1 = 2 * u * growth(m, u);
        double u2 = u + 0.5 * dt * k1, k2 = 2 * u2 * growth(m, u2);
        double u3 = u + 0.5 * dt * k2, k3 = 2 * u3 * growth(m, u3);
        double u4 = u + dt * k3, k4 = 2 * u4 * growth(m, u4);
        u += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    if (!isfinite(u) || u > 1e6) {
        say(m, fmi2Error, "fmi2DoStep: the radius ran away");
        return fmi2Error;
    }
    theta += m->value[OMEGA] * h;
    m->value[X] = sqrt(u) * cos(theta);
    m->value[Y] = sqrt(u) * sin(theta);
    rates(m);
    return fmi2OK;
}

/* d der(x), der(y) / d x, y: the Jacobian of the vector field. */
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference unknown[],
                                        size_t n_unknown, const fmi2ValueReference known[],
                                        size_t n_known, const fmi2Real seed[], fmi2Real out[]) {
    Instance *m = c;
    double x = m->value[X], y = m->value[Y], u = x * x + y * y, w = m->value[OMEGA];
    double g = growth(m, u), dg = 2 * m->value[A] - 4 * u; /* dg/dx = dg * x */
    double jac[2][2] = {{g + dg * x * x, dg * x * y - w}, {dg * x * y + w, g + dg * y * y}};
    double dx = 0, dy = 0;
    for (size_t j = 0; j < n_known; j++) {
        if (known[j] == X) dx += seed[j];
        else if (known[j] == Y) dy += seed[j];
        else { say(m, fmi2Error, "fmi2GetDirectionalDerivative: knowns are x and y"); return fmi2Error; }
    }
    for (size_t i = 0; i < n_unknown; i++) {
        if (unknown[i] != DER_X && unknown[i] != DER_Y) {
            say(m, fmi2Error, "fmi2GetDirectionalDerivative: unknowns are der(x) and der(y)");
            return fmi2Error;
        }
        int r = unknown[i] == DER_X ? 0 : 1;
        out[i] = jac[r][0] * dx + jac[r][1] * dy;
    }
    return fmi2OK;
}

/* The rest: present, refused. */
#define REFUSED(name, ...)                                                                  \
    fmi2Status name(__VA_ARGS__) { return fmi2Error; }
REFUSED(fmi2SetDebugLogging, fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cat[])
REFUSED(fmi2GetInteger, fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[])
REFUSED(fmi2GetBoolean, fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[])
REFUSED(fmi2GetString, fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[])
REFUSED(fmi2SetInteger, fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[])
REFUSED(fmi2SetBoolean, fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[])
REFUSED(fmi2SetString, fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[])
REFUSED(fmi2GetFMUstate, fmi2Component c, fmi2FMUstate *s)
REFUSED(fmi2SetFMUstate, fmi2Component c, fmi2FMUstate s)
REFUSED(fmi2FreeFMUstate, fmi2Component c, fmi2FMUstate *s)
REFUSED(fmi2SerializedFMUstateSize, fmi2Component c, fmi2FMUstate s, size_t *n)
REFUSED(fmi2SerializeFMUstate, fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n)
REFUSED(fmi2DeSerializeFMUstate, fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s)
REFUSED(fmi2SetRealInputDerivatives, fmi2Component c, const fmi2ValueReference vr[], size_t n,
        const fmi2Integer order[], const fmi2Real v[])
REFUSED(fmi2GetRealOutputDerivatives, fmi2Component c, const fmi2ValueReference vr[], size_t n,
        const fmi2Integer order[], fmi2Real v[])
REFUSED(fmi2CancelStep, fmi2Component c)
REFUSED(fmi2GetStatus, fmi2Component c, const fmi2StatusKind s, fmi2Status *v)
REFUSED(fmi2GetRealStatus, fmi2Component c, const fmi2StatusKind s, fmi2Real *v)
REFUSED(fmi2GetIntegerStatus, fmi2Component c, const fmi2StatusKind s, fmi2Integer *v)
REFUSED(fmi2GetBooleanStatus, fmi2Component c, const fmi2StatusKind s, fmi2Boolean *v)
REFUSED(fmi2GetStringStatus, fmi2Component c, const fmi2StatusKind s, fmi2String *v)
