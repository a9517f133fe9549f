/* A minimal FMI 2.0 Co-Simulation FMU in C, for the interop tests (issue 9).
 *
 *   y(0) = x0,  y <- y + h * gain * u   at every fmi2DoStep(t, h)   (forward Euler of y' = gain u)
 *
 * Value references: 0 gain (parameter), 1 x0 (parameter), 2 u (input), 3 y (output), 4 steps
 * (Integer output, the number of completed steps). Built by test_foreign_fmus.py against the FMI
 * 2.0 headers FMPy ships (fmpy/c-code), without FMI2_FUNCTION_PREFIX, as
 * binaries/linux64/accumulator.so. Variable communication step size; no FMU state, no derivatives.
 */
#include <stdlib.h>
#include <string.h>
#include "fmi2Functions.h"

typedef struct {
    double gain, x0, u, y;
    int steps;
    double time;
    fmi2CallbackFunctions cb;
    char *name;
} Instance;

static fmi2Status fail(Instance *c, const char *msg) {
    if (c && c->cb.logger) c->cb.logger(c->cb.componentEnvironment, c->name, fmi2Error, "logStatusError", msg);
    return fmi2Error;
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }
fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cat[]) {
    (void)c; (void)on; (void)n; (void)cat; return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String location,
                              const fmi2CallbackFunctions *cb, fmi2Boolean visible, fmi2Boolean logging) {
    (void)location; (void)visible; (void)logging;
    if (type != fmi2CoSimulation || !guid || strcmp(guid, "{6c1f1c8e-0d1a-4d5e-9b7a-acc0c0ffee02}") != 0)
        return NULL;
    Instance *c = calloc(1, sizeof *c);
    if (!c) return NULL;
    c->gain = 1.0; c->x0 = 0.0; c->u = 0.0; c->y = 0.0;
    if (cb) c->cb = *cb;
    c->name = malloc(strlen(name ? name : "") + 1);
    strcpy(c->name, name ? name : "");
    return c;
}

void fmi2FreeInstance(fmi2Component c) {
    Instance *i = c;
    if (!i) return;
    free(i->name);
    free(i);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tolDef, fmi2Real tol, fmi2Real start,
                               fmi2Boolean stopDef, fmi2Real stop) {
    (void)tolDef; (void)tol; (void)stopDef; (void)stop;
    ((Instance *)c)->time = start;
    return fmi2OK;
}
fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Instance *i = c;
    i->y = i->x0;
    i->steps = 0;
    return fmi2OK;
}
fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2Reset(fmi2Component c) { (void)c; return fmi2Error; }

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
    Instance *i = c;
    for (size_t k = 0; k < n; k++) {
        switch (vr[k]) {
        case 0: v[k] = i->gain; break;
        case 1: v[k] = i->x0; break;
        case 2: v[k] = i->u; break;
        case 3: v[k] = i->y; break; /* setting x0 also sets y, so y = x0 before any step */
        default: return fail(i, "fmi2GetReal: unknown value reference");
        }
    }
    return fmi2OK;
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) {
    Instance *i = c;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] != 4) return fail(i, "fmi2GetInteger: unknown value reference");
        v[k] = i->steps;
    }
    return fmi2OK;
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) {
    (void)vr; (void)v; return n ? fail(c, "fmi2GetBoolean: no Boolean variables") : fmi2OK;
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) {
    (void)vr; (void)v; return n ? fail(c, "fmi2GetString: no String variables") : fmi2OK;
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) {
    Instance *i = c;
    for (size_t k = 0; k < n; k++) {
        switch (vr[k]) {
        case 0: i->gain = v[k]; break;
        case 1: i->x0 = v[k]; i->y = v[k]; break;
        case 2: i->u = v[k]; break;
        default: return fail(i, "fmi2SetReal: not a parameter or input");
        }
    }
    return fmi2OK;
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) {
    (void)vr; (void)v; return n ? fail(c, "fmi2SetInteger: no Integer inputs") : fmi2OK;
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) {
    (void)vr; (void)v; return n ? fail(c, "fmi2SetBoolean: no Boolean variables") : fmi2OK;
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[]) {
    (void)vr; (void)v; return n ? fail(c, "fmi2SetString: no String variables") : fmi2OK;
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)s; return fail(c, "no FMU state"); }
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) { (void)s; return fail(c, "no FMU state"); }
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)s; return fail(c, "no FMU state"); }
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n) {
    (void)s; (void)n; return fail(c, "no FMU state");
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n) {
    (void)s; (void)b; (void)n; return fail(c, "no FMU state");
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s) {
    (void)s; (void)b; (void)n; return fail(c, "no FMU state");
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                        const fmi2ValueReference z[], size_t nz, const fmi2Real dv[],
                                        fmi2Real dz[]) {
    (void)u; (void)nu; (void)z; (void)nz; (void)dv; (void)dz; return fail(c, "no directional derivatives");
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                       const fmi2Integer order[], const fmi2Real v[]) {
    (void)vr; (void)n; (void)order; (void)v; return fail(c, "no input derivatives");
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                        const fmi2Integer order[], fmi2Real v[]) {
    (void)vr; (void)n; (void)order; (void)v; return fail(c, "no output derivatives");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean noSetPrior) {
    Instance *i = c;
    (void)noSetPrior;
    if (!(h > 0)) return fail(i, "fmi2DoStep: step size must be > 0");
    i->y += h * i->gain * i->u;
    i->steps += 1;
    i->time = t + h;
    return fmi2OK;
}
fmi2Status fmi2CancelStep(fmi2Component c) { return fail(c, "fmi2CancelStep: steps are synchronous"); }

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind k, fmi2Status *v) {
    (void)k; (void)v; return fail(c, "fmi2GetStatus: steps are synchronous");
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind k, fmi2Real *v) {
    Instance *i = c;
    if (k != fmi2LastSuccessfulTime) return fail(i, "fmi2GetRealStatus: only fmi2LastSuccessfulTime");
    *v = i->time;
    return fmi2OK;
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind k, fmi2Integer *v) {
    (void)k; (void)v; return fail(c, "fmi2GetIntegerStatus: steps are synchronous");
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind k, fmi2Boolean *v) {
    (void)k; (void)v; return fail(c, "fmi2GetBooleanStatus: steps are synchronous");
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind k, fmi2String *v) {
    (void)k; (void)v; return fail(c, "fmi2GetStringStatus: steps are synchronous");
}
