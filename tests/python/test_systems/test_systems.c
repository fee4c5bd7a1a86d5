/* Test FMUs (FMI 2.0 Co-Simulation) of small systems whose branches of cycles are known, for
 * the continuation's tests. One source, one system per build: -DNORMAL_FORM or -DROSSLER.
 *
 * NORMAL_FORM: the Hopf normal form with a quintic term,
 *
 *     x' = x g - omega y,   y' = y g + omega x,   g = p + a r^2 - r^4,   r^2 = x^2 + y^2.
 *
 *   In polar form r' = r g, theta' = omega: the equilibrium has the eigenvalues p +/- i omega
 *   (a Hopf point at p = 0), every cycle is a circle r^2 = u with p = u^2 - a u, of period
 *   2 pi / omega and non-trivial Floquet multiplier exp(2 u (a - 2 u) T). For a > 0 the
 *   Hopf point is subcritical and the branch folds at p = -a^2 / 4, u = a / 2; for a < 0 it
 *   is supercritical. fmi2DoStep integrates u' = 2 u g(u) by classical Runge-Kutta in
 *   sub-steps of at most 1e-3 (error ~1e-15 here) and turns theta by omega h exactly.
 *
 * ROSSLER: Rossler's system x' = -y - z, y' = x + a y, z' = b + z (x - c). For b = 2, c = 4
 *   the inner equilibrium has a Hopf point at a = 1/8 exactly, and the cycle born there
 *   doubles its period as a grows. fmi2DoStep: classical Runge-Kutta in sub-steps of at
 *   most 1e-3 (the cycles' period is ~6: error ~1e-13 a period).
 *
 * Only what the continuation calls is implemented; the other FMI 2.0 functions exist (fmpy
 * loads them all) and return fmi2Error. */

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

/* Value references, as in the system's XML: the states from 1, their derivatives, the
 * parameters, the states' start values. */
#if defined(NORMAL_FORM)
#define GUID "{normal-form-hopf-quintic}"
#define N 2
enum { P = 2 * N + 1, A, OMEGA, N_PARAMETERS = 3 };
static const double DEFAULTS[N_PARAMETERS] = {-0.1, 1.0, 6.283185307179586};
#elif defined(ROSSLER)
#define GUID "{rossler-period-doubling}"
#define N 3
enum { A = 2 * N + 1, B, C, N_PARAMETERS = 3 };
static const double DEFAULTS[N_PARAMETERS] = {0.2, 2.0, 4.0};
#else
#error "build with -DNORMAL_FORM or -DROSSLER"
#endif
#define FIRST_PARAMETER (2 * N + 1)
#define N_REFS (FIRST_PARAMETER + N_PARAMETERS + N)
#define START (FIRST_PARAMETER + N_PARAMETERS) /* the start value of state i: START + i */

typedef struct {
    double value[N_REFS];
    int initialised;
    fmi2CallbackFunctions cb;
} Instance;

static double *state(Instance *m) { return &m->value[1]; }
static double *rate(Instance *m) { return &m->value[1 + N]; }

#if defined(NORMAL_FORM)
static double growth(const Instance *m, double u) {
    return m->value[P] + m->value[A] * u - u * u;
}

static void field(const Instance *m, const double *x, double *f) {
    double g = growth(m, x[0] * x[0] + x[1] * x[1]), w = m->value[OMEGA];
    f[0] = x[0] * g - w * x[1];
    f[1] = x[1] * g + w * x[0];
}

static void jacobian(const Instance *m, const double *x, double j[N][N]) {
    double u = x[0] * x[0] + x[1] * x[1], g = growth(m, u), w = m->value[OMEGA];
    double dg = 2 * m->value[A] - 4 * u; /* d g / d x_i = dg * x_i */
    j[0][0] = g + dg * x[0] * x[0];
    j[0][1] = dg * x[0] * x[1] - w;
    j[1][0] = dg * x[0] * x[1] + w;
    j[1][1] = g + dg * x[1] * x[1];
}

static int advance(Instance *m, double h) {
    double *x = state(m);
    double u = x[0] * x[0] + x[1] * x[1], theta = atan2(x[1], x[0]);
    int n = (int)ceil(h / 1e-3);
    double dt = h / n;
    for (int k = 0; k < n; k++) {
        double k1 = 2 * u * growth(m, u);
        double u2 = u + 0.5 * dt * k1, k2 = 2 * u2 * growth(m, u2);
        double u3 = u + 0.5 * dt * k2, k3 = 2 * u3 * growth(m, u3);
        double u4 = u + dt * k3, k4 = 2 * u4 * growth(m, u4);
        u += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    theta += m->value[OMEGA] * h;
    x[0] = sqrt(u) * cos(theta);
    x[1] = sqrt(u) * sin(theta);
    return isfinite(u) && u < 1e6;
}
#else
static void field(const Instance *m, const double *x, double *f) {
    f[0] = -x[1] - x[2];
    f[1] = x[0] + m->value[A] * x[1];
    f[2] = m->value[B] + x[2] * (x[0] - m->value[C]);
}

static void jacobian(const Instance *m, const double *x, double j[N][N]) {
    memset(j, 0, sizeof(double) * N * N);
    j[0][1] = -1;
    j[0][2] = -1;
    j[1][0] = 1;
    j[1][1] = m->value[A];
    j[2][0] = x[2];
    j[2][2] = x[0] - m->value[C];
}

static int advance(Instance *m, double h) {
    double *x = state(m), k[4][N], y[N];
    int n = (int)ceil(h / 1e-3);
    double dt = h / n;
    for (int s = 0; s < n; s++) {
        field(m, x, k[0]);
        for (int i = 0; i < N; i++) y[i] = x[i] + 0.5 * dt * k[0][i];
        field(m, y, k[1]);
        for (int i = 0; i < N; i++) y[i] = x[i] + 0.5 * dt * k[1][i];
        field(m, y, k[2]);
        for (int i = 0; i < N; i++) y[i] = x[i] + dt * k[2][i];
        field(m, y, k[3]);
        for (int i = 0; i < N; i++) x[i] += dt / 6 * (k[0][i] + 2 * k[1][i] + 2 * k[2][i] + k[3][i]);
    }
    for (int i = 0; i < N; i++)
        if (!isfinite(x[i]) || fabs(x[i]) > 1e6) return 0;
    return 1;
}
#endif

static void say(Instance *m, fmi2Status status, const char *text) {
    if (m->cb.logger)
        m->cb.logger(m->cb.componentEnvironment, "test_system", status, "logError", "%s", text);
}

static void defaults(Instance *m) {
    memset(m->value, 0, sizeof(m->value));
    memcpy(&m->value[FIRST_PARAMETER], DEFAULTS, sizeof(DEFAULTS));
    m->initialised = 0;
}

const char *fmi2GetTypesPlatform(void) { return "default"; }
const char *fmi2GetVersion(void) { return "2.0"; }

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid,
                              fmi2String location, const fmi2CallbackFunctions *cb,
                              fmi2Boolean visible, fmi2Boolean logging) {
    (void)name; (void)location; (void)visible; (void)logging;
    if (!cb || type != fmi2CoSimulation || !guid || strcmp(guid, GUID))
        return NULL;
    Instance *m = calloc(1, sizeof(Instance));
    if (!m)
        return NULL;
    m->cb = *cb;
    defaults(m);
    return m;
}

void fmi2FreeInstance(fmi2Component c) { free(c); }

fmi2Status fmi2Reset(fmi2Component c) {
    defaults(c);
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
    for (int i = 0; i < N; i++) state(m)[i] = m->value[START + i];
    field(m, state(m), rate(m));
    m->initialised = 1;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
    Instance *m = c;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] < 1 || vr[i] >= N_REFS) {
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
        if (vr[i] < FIRST_PARAMETER || vr[i] >= N_REFS || !isfinite(v[i])) {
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
    if (!advance(m, h)) {
        say(m, fmi2Error, "fmi2DoStep: the state ran away");
        return fmi2Error;
    }
    field(m, state(m), rate(m));
    return fmi2OK;
}

/* The Jacobian of the vector field: d der(x_i) / d x_j, seeded. */
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference unknown[],
                                        size_t n_unknown, const fmi2ValueReference known[],
                                        size_t n_known, const fmi2Real seed[], fmi2Real out[]) {
    Instance *m = c;
    double j[N][N], dx[N] = {0};
    jacobian(m, state(m), j);
    for (size_t k = 0; k < n_known; k++) {
        if (known[k] < 1 || known[k] > N) {
            say(m, fmi2Error, "fmi2GetDirectionalDerivative: the knowns are the states");
            return fmi2Error;
        }
        dx[known[k] - 1] += seed[k];
    }
    for (size_t i = 0; i < n_unknown; i++) {
        if (unknown[i] <= N || unknown[i] > 2 * N) {
            say(m, fmi2Error, "fmi2GetDirectionalDerivative: the unknowns are the derivatives");
            return fmi2Error;
        }
        int r = (int)unknown[i] - N - 1;
        out[i] = 0;
        for (int k = 0; k < N; k++) out[i] += j[r][k] * dx[k];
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
