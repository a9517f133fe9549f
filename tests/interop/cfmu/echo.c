/* An FMI 2.0 Co-Simulation FMU with String variables (issue 14, item 5): it echoes its String input
 * with a prefix, to test String connections and recording.
 *
 *   y = prefix + u,   length = strlen(y)   (both with direct feedthrough from u; no state)
 *
 * Value references: 0 prefix (String parameter, start "> "), 1 u (String input, start ""),
 * 2 y (String output), 3 length (Integer output). Strings are copied on fmi2SetString; the pointer
 * fmi2GetString hands out stays valid until the next call on the instance. Any step size; a step
 * does nothing but check its start time.
 *
 * Model description: echo.xml. master/tests/cfmu_runs.rs builds it with cc against
 * master/tests/c/fmi2_min.h; it also builds against the FMI 2.0 headers FMPy ships (fmpy/c-code)
 * with -std=c99 -Wall -Wextra -Werror, as accumulator.c does.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "fmi2Functions.h"
#include "stubs.h"

#define GUID "{5a1c2e0b-7d3f-4e61-9c2a-57a1e0000005}"

typedef struct {
    fmi2CallbackFunctions cb;
    char *name;
    char *prefix, *u, *y; /* y: the buffer of the last fmi2GetString */
    double comm;          /* next communication point */
    int initialized;
} Instance;

#define LOG(i, status, category, ...) \
    do { if ((i)->cb.logger) (i)->cb.logger((i)->cb.componentEnvironment, (i)->name, status, category, __VA_ARGS__); } while (0)

static char *copy(const char *s) {
    char *d = malloc(strlen(s) + 1);
    if (d) strcpy(d, s);
    return d;
}

/* prefix + u in a fresh buffer that replaces the previous one. */
static const char *output(Instance *i) {
    const size_t a = strlen(i->prefix), b = strlen(i->u);
    char *y = malloc(a + b + 1);
    if (!y) return NULL;
    memcpy(y, i->prefix, a);
    memcpy(y + a, i->u, b + 1);
    free(i->y);
    i->y = y;
    return y;
}

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String location,
                              const fmi2CallbackFunctions *cb, fmi2Boolean visible, fmi2Boolean logging) {
    (void)location; (void)visible; (void)logging;
    if (!cb || type != fmi2CoSimulation || !guid || strcmp(guid, GUID) != 0) return NULL;
    Instance *i = calloc(1, sizeof *i);
    if (!i) return NULL;
    i->cb = *cb;
    i->name = copy(name ? name : "");
    i->prefix = copy("> ");
    i->u = copy("");
    return i;
}

void fmi2FreeInstance(fmi2Component c) {
    Instance *i = c;
    if (!i) return;
    free(i->name);
    free(i->prefix);
    free(i->u);
    free(i->y);
    free(i);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tolDef, fmi2Real tol, fmi2Real start,
                               fmi2Boolean stopDef, fmi2Real stop) {
    (void)tolDef; (void)tol; (void)stopDef; (void)stop;
    ((Instance *)c)->comm = start;
    return fmi2OK;
}
fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2ExitInitializationMode(fmi2Component c) { ((Instance *)c)->initialized = 1; return fmi2OK; }
fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
    Instance *i = c;
    (void)v;
    if (n == 0) return fmi2OK;
    LOG(i, fmi2Error, "logStatusError", "fmi2GetReal: no Real variable (valueReference %u)", vr[0]);
    return fmi2Error;
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) {
    Instance *i = c;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] != 3) {
            LOG(i, fmi2Error, "logStatusError", "fmi2GetInteger: no Integer variable with valueReference %u", vr[k]);
            return fmi2Error;
        }
        v[k] = (fmi2Integer)(strlen(i->prefix) + strlen(i->u));
    }
    return fmi2OK;
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) {
    Instance *i = c;
    (void)v;
    if (n == 0) return fmi2OK;
    LOG(i, fmi2Error, "logStatusError", "fmi2GetBoolean: no Boolean variable (valueReference %u)", vr[0]);
    return fmi2Error;
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) {
    Instance *i = c;
    /* Several values in one call: each y needs its own buffer, so only one y per call. */
    int ys = 0;
    for (size_t k = 0; k < n; k++) {
        switch (vr[k]) {
        case 0: v[k] = i->prefix; break;
        case 1: v[k] = i->u; break;
        case 2:
            if (ys++) { LOG(i, fmi2Error, "logStatusError", "fmi2GetString: y asked twice in one call"); return fmi2Error; }
            v[k] = output(i);
            if (!v[k]) return fmi2Error;
            break;
        default:
            LOG(i, fmi2Error, "logStatusError", "fmi2GetString: no String variable with valueReference %u", vr[k]);
            return fmi2Error;
        }
    }
    return fmi2OK;
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) {
    Instance *i = c;
    (void)v;
    if (n == 0) return fmi2OK;
    LOG(i, fmi2Error, "logStatusError", "fmi2SetReal: no Real variable (valueReference %u)", vr[0]);
    return fmi2Error;
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) {
    Instance *i = c;
    (void)v;
    if (n == 0) return fmi2OK;
    LOG(i, fmi2Error, "logStatusError", "fmi2SetInteger: length (valueReference %u) is an output", vr[0]);
    return fmi2Error;
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) {
    Instance *i = c;
    (void)v;
    if (n == 0) return fmi2OK;
    LOG(i, fmi2Error, "logStatusError", "fmi2SetBoolean: no Boolean variable (valueReference %u)", vr[0]);
    return fmi2Error;
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[]) {
    Instance *i = c;
    for (size_t k = 0; k < n; k++) {
        char **slot = vr[k] == 0 ? &i->prefix : vr[k] == 1 ? &i->u : NULL;
        if (!slot || (vr[k] == 0 && i->initialized)) {
            LOG(i, fmi2Error, "logStatusError", "fmi2SetString: valueReference %u is not settable now", vr[k]);
            return fmi2Error;
        }
        if (!v[k]) {
            LOG(i, fmi2Error, "logStatusError", "fmi2SetString: NULL value for valueReference %u", vr[k]);
            return fmi2Error;
        }
        char *d = copy(v[k]);
        if (!d) return fmi2Error;
        free(*slot);
        *slot = d;
    }
    return fmi2OK;
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean noSetPrior) {
    Instance *i = c;
    (void)noSetPrior;
    if (fabs(t - i->comm) > 1e-9 * fmax(1.0, fabs(t)) || !(h > 0)) {
        LOG(i, fmi2Error, "logStatusError", "fmi2DoStep: step from %.16g by %g, expected one from %.16g",
            t, h, i->comm);
        return fmi2Error;
    }
    i->comm = t + h;
    return fmi2OK;
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind k, fmi2Real *v) {
    Instance *i = c;
    if (k != fmi2LastSuccessfulTime) return fmi2Discard;
    *v = i->comm;
    return fmi2OK;
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind k, fmi2Boolean *v) {
    (void)c;
    if (k != fmi2Terminated) return fmi2Discard;
    *v = fmi2False;
    return fmi2OK;
}
