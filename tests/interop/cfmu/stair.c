/* A Stair-like FMI 2.0 Co-Simulation FMU (issue 14, item 4): what the Modelica Reference FMU `Stair`
 * does, to test how a master ends a run that an FMU asks to end.
 *
 *   counter(0) = 1, and counter += 1 at every whole second, on an internal fixed step of 0.2 s;
 *   in the internal step that brings counter to 10 (t = 9 s) fmi2DoStep returns fmi2Discard, with
 *   fmi2GetBooleanStatus(fmi2Terminated) = terminate and fmi2GetRealStatus(fmi2LastSuccessfulTime)
 *   = 9 (the internal time). So a master stepping by 0.2 s sees the Discard in its step from 8.8 s.
 *
 * Value references: 0 counter (Integer output), 1 terminate (Boolean parameter; true, the default,
 * is Stair's behaviour; false gives the same fmi2Discard without the request to terminate).
 * Time: the internal time is t0 + n/5 from the integer step count n; a communication step does
 * every internal step that ends in it (or within 1e-9 relative of its end), like Stair, so steps
 * shorter than 0.2 s just wait. After the fmi2Discard the instance is in stepFailed (FMI 2.0
 * §4.2.4): getters, status getters, fmi2Terminate and fmi2FreeInstance are allowed, setters and
 * fmi2DoStep return fmi2Error with a log line.
 *
 * Model description: stair.xml. master/tests/cfmu_runs.rs builds it with cc against
 * master/tests/c/fmi2_min.h; it also builds against the FMI 2.0 headers FMPy ships (fmpy/c-code)
 * with -std=c99 -Wall -Wextra -Werror, as accumulator.c does.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "fmi2Functions.h"
#include "stubs.h"

#define GUID "{5a1c2e0b-7d3f-4e61-9c2a-57a1e0000014}"

typedef enum { INSTANTIATED, INITIALIZATION, STEP_COMPLETE, STEP_FAILED, TERMINATED } State;

typedef struct {
    fmi2CallbackFunctions cb;
    char *name;
    State state;
    int counter;
    fmi2Boolean terminate, terminated;
    double t0, comm; /* start time; next communication point */
    long n;          /* internal steps of 0.2 s done */
} Instance;

static const char *STATE_NAMES[] = {"instantiated", "initialization mode", "stepComplete",
                                    "stepFailed", "terminated"};

static double now(const Instance *i) { return i->t0 + (double)i->n / 5.0; }

static int close_to(double a, double b) {
    return fabs(a - b) <= 1e-9 * fmax(1.0, fmax(fabs(a), fabs(b)));
}

#define LOG(i, status, category, ...) \
    do { if ((i)->cb.logger) (i)->cb.logger((i)->cb.componentEnvironment, (i)->name, status, category, __VA_ARGS__); } while (0)

/* fmi2Error unless the instance is in one of the states in `mask` (1 << State). */
static int refused(Instance *i, const char *function, unsigned mask) {
    if (mask & (1u << i->state)) return 0;
    LOG(i, fmi2Error, "logStatusError", "%s: illegal call in state %s", function, STATE_NAMES[i->state]);
    return 1;
}
#define SETTABLE (1u << INSTANTIATED | 1u << INITIALIZATION)
#define READABLE (1u << INITIALIZATION | 1u << STEP_COMPLETE | 1u << STEP_FAILED | 1u << TERMINATED)
#define STATUS (1u << STEP_COMPLETE | 1u << STEP_FAILED | 1u << TERMINATED)

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String location,
                              const fmi2CallbackFunctions *cb, fmi2Boolean visible, fmi2Boolean logging) {
    (void)location; (void)visible; (void)logging;
    if (!cb || type != fmi2CoSimulation || !guid || strcmp(guid, GUID) != 0) return NULL;
    Instance *i = calloc(1, sizeof *i);
    if (!i) return NULL;
    i->cb = *cb;
    i->name = malloc(strlen(name ? name : "") + 1);
    strcpy(i->name, name ? name : "");
    i->state = INSTANTIATED;
    i->counter = 1;
    i->terminate = fmi2True;
    return i;
}

void fmi2FreeInstance(fmi2Component c) {
    Instance *i = c;
    if (!i) return;
    free(i->name);
    free(i);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tolDef, fmi2Real tol, fmi2Real start,
                               fmi2Boolean stopDef, fmi2Real stop) {
    Instance *i = c;
    (void)tolDef; (void)tol; (void)stopDef; (void)stop;
    if (refused(i, "fmi2SetupExperiment", 1u << INSTANTIATED)) return fmi2Error;
    i->t0 = start;
    i->comm = start;
    return fmi2OK;
}
fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    Instance *i = c;
    if (refused(i, "fmi2EnterInitializationMode", 1u << INSTANTIATED)) return fmi2Error;
    i->state = INITIALIZATION;
    return fmi2OK;
}
fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Instance *i = c;
    if (refused(i, "fmi2ExitInitializationMode", 1u << INITIALIZATION)) return fmi2Error;
    i->state = STEP_COMPLETE;
    return fmi2OK;
}
fmi2Status fmi2Terminate(fmi2Component c) {
    Instance *i = c;
    if (refused(i, "fmi2Terminate", 1u << STEP_COMPLETE | 1u << STEP_FAILED)) return fmi2Error;
    i->state = TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
    Instance *i = c;
    (void)vr; (void)v;
    if (n == 0) return fmi2OK;
    LOG(i, fmi2Error, "logStatusError", "fmi2GetReal: no Real variable (valueReference %u)", vr[0]);
    return fmi2Error;
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) {
    Instance *i = c;
    if (refused(i, "fmi2GetInteger", READABLE | SETTABLE)) return fmi2Error;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] != 0) {
            LOG(i, fmi2Error, "logStatusError", "fmi2GetInteger: no Integer variable with valueReference %u", vr[k]);
            return fmi2Error;
        }
        v[k] = i->counter;
    }
    return fmi2OK;
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) {
    Instance *i = c;
    if (refused(i, "fmi2GetBoolean", READABLE | SETTABLE)) return fmi2Error;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] != 1) {
            LOG(i, fmi2Error, "logStatusError", "fmi2GetBoolean: no Boolean variable with valueReference %u", vr[k]);
            return fmi2Error;
        }
        v[k] = i->terminate;
    }
    return fmi2OK;
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) {
    Instance *i = c;
    (void)vr; (void)v;
    if (n == 0) return fmi2OK;
    LOG(i, fmi2Error, "logStatusError", "fmi2GetString: no String variable (valueReference %u)", vr[0]);
    return fmi2Error;
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) {
    Instance *i = c;
    (void)v;
    if (refused(i, "fmi2SetReal", SETTABLE | 1u << STEP_COMPLETE)) return fmi2Error;
    if (n == 0) return fmi2OK;
    LOG(i, fmi2Error, "logStatusError", "fmi2SetReal: no Real variable (valueReference %u)", vr[0]);
    return fmi2Error;
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) {
    Instance *i = c;
    (void)v;
    if (refused(i, "fmi2SetInteger", SETTABLE | 1u << STEP_COMPLETE)) return fmi2Error;
    if (n == 0) return fmi2OK;
    LOG(i, fmi2Error, "logStatusError", "fmi2SetInteger: counter (valueReference %u) is an output", vr[0]);
    return fmi2Error;
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) {
    Instance *i = c;
    if (refused(i, "fmi2SetBoolean", SETTABLE | 1u << STEP_COMPLETE)) return fmi2Error;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] != 1 || i->state == STEP_COMPLETE) {
            LOG(i, fmi2Error, "logStatusError", "fmi2SetBoolean: valueReference %u is not a parameter settable now", vr[k]);
            return fmi2Error;
        }
        i->terminate = v[k] ? fmi2True : fmi2False;
    }
    return fmi2OK;
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[]) {
    Instance *i = c;
    (void)v;
    if (refused(i, "fmi2SetString", SETTABLE | 1u << STEP_COMPLETE)) return fmi2Error;
    if (n == 0) return fmi2OK;
    LOG(i, fmi2Error, "logStatusError", "fmi2SetString: no String variable (valueReference %u)", vr[0]);
    return fmi2Error;
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean noSetPrior) {
    Instance *i = c;
    (void)noSetPrior;
    if (refused(i, "fmi2DoStep", 1u << STEP_COMPLETE)) return fmi2Error;
    if (!close_to(t, i->comm)) {
        LOG(i, fmi2Error, "logStatusError", "fmi2DoStep: expected currentCommunicationPoint = %.16g but was %.16g",
            i->comm, t);
        return fmi2Error;
    }
    if (!(h > 0)) {
        LOG(i, fmi2Error, "logStatusError", "fmi2DoStep: communication step size must be > 0 but was %g", h);
        return fmi2Error;
    }
    const double end = t + h;
    i->comm = end;
    for (;;) {
        const double next = i->t0 + (double)(i->n + 1) / 5.0;
        if (next > end && !close_to(next, end)) break;
        i->n++;
        if (i->n % 5 == 0) i->counter++;
        if (i->counter >= 10) {
            i->terminated = i->terminate;
            i->state = STEP_FAILED;
            LOG(i, fmi2Discard, "logStatusDiscard", "counter reached %d at t = %g s%s", i->counter, now(i),
                i->terminate ? ": terminateSimulation" : "");
            return fmi2Discard;
        }
    }
    return fmi2OK;
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind k, fmi2Real *v) {
    Instance *i = c;
    if (refused(i, "fmi2GetRealStatus", STATUS)) return fmi2Error;
    if (k != fmi2LastSuccessfulTime) return fmi2Discard;
    *v = now(i);
    return fmi2OK;
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind k, fmi2Boolean *v) {
    Instance *i = c;
    if (refused(i, "fmi2GetBooleanStatus", STATUS)) return fmi2Error;
    if (k != fmi2Terminated) return fmi2Discard;
    *v = i->terminated;
    return fmi2OK;
}
