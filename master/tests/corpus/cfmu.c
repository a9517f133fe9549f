/* A tiny FMI 2.0 Co-Simulation FMU for master/tests/corpus.rs, compiled with cc at test time.
 * Variables: u (vr 0, Real input), n (vr 1, Integer input), y (vr 2, Real output = time),
 * m (vr 3, Integer output). Misbehaviour chosen at compile time (-DMODE_...), at t >= 0.3 s. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <stdio.h>
#include <unistd.h>
typedef struct { const fmi2CallbackFunctions *cb; char name[64]; double t, u; int n; } Inst;
#define LOG(i, st, cat, ...) (i)->cb->logger((i)->cb->componentEnvironment, (i)->name, st, cat, __VA_ARGS__)
#define LATE(t) ((t) >= 0.3 - 1e-9)

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String res,
                              const fmi2CallbackFunctions *cb, fmi2Boolean vis, fmi2Boolean log) {
#ifdef MODE_HANG_INSTANTIATE
  for (;;) sleep(1);
#endif
#ifdef MODE_READ_STDIN
  /* Reads stdin as a careless FMU might: it must not see (or eat) mrsim's protocol. */
  char buf[64];
  if (read(0, buf, sizeof buf) > 0) return NULL;
#endif
#ifdef MODE_NULL_INSTANCE
  cb->logger(cb->componentEnvironment, name, fmi2Error, "logStatusError", "no licence for %s", name);
  return NULL;
#endif
  Inst *i = cb->allocateMemory(1, sizeof(Inst));
  i->cb = cb;
  strncpy(i->name, name, 63);
  return i;
}
void fmi2FreeInstance(fmi2Component c) { Inst *i = c; i->cb->freeMemory(i); }
fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean a, double b, double t0, fmi2Boolean d, double e) {
  ((Inst *)c)->t = t0;
  return fmi2OK;
}
fmi2Status fmi2EnterInitializationMode(fmi2Component c) { return fmi2OK; }
fmi2Status fmi2ExitInitializationMode(fmi2Component c) { return fmi2OK; }
fmi2Status fmi2Terminate(fmi2Component c) {
#ifdef MODE_HANG_TERMINATE
  for (;;) sleep(1);
#endif
  return fmi2OK;
}
fmi2Status fmi2Reset(fmi2Component c) { return fmi2OK; }
fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference *vr, size_t n, double *v) {
  Inst *i = c;
  for (size_t k = 0; k < n; k++) {
    v[k] = vr[k] == 0 ? i->u : i->t;
#ifdef MODE_NAN
    if (vr[k] == 2 && LATE(i->t)) v[k] = NAN;
#endif
  }
  return fmi2OK;
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference *vr, size_t n, const double *v) {
  for (size_t k = 0; k < n; k++) if (vr[k] == 0) ((Inst *)c)->u = v[k];
  return fmi2OK;
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference *vr, size_t n, int *v) {
  for (size_t k = 0; k < n; k++) v[k] = ((Inst *)c)->n;
  return fmi2OK;
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference *vr, size_t n, const int *v) {
  for (size_t k = 0; k < n; k++) ((Inst *)c)->n = v[k];
  return fmi2OK;
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference *vr, size_t n, fmi2Boolean *v) {
  for (size_t k = 0; k < n; k++) v[k] = 0;
  return fmi2OK;
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference *vr, size_t n, const fmi2Boolean *v) { return fmi2OK; }
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference *vr, size_t n, fmi2String *v) { return fmi2Error; }
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference *vr, size_t n, const fmi2String *v) { return fmi2OK; }
#ifndef MODE_NO_DOSTEP
fmi2Status fmi2DoStep(fmi2Component c, double t, double h, fmi2Boolean no) {
  Inst *i = c;
  if (LATE(t)) {
#if defined(MODE_DISCARD) || defined(MODE_DISCARD_STATUS_ERROR)
    LOG(i, fmi2Discard, "logStatusDiscard", "cannot step from t=%g", t);
    return fmi2Discard;
#elif defined(MODE_ERROR)
    LOG(i, fmi2Error, "logStatusError", "solver diverged at t=%g", t);
    return fmi2Error;
#elif defined(MODE_FATAL)
    LOG(i, fmi2Fatal, "logStatusFatal", "memory corrupted at t=%g", t);
    return fmi2Fatal;
#elif defined(MODE_SEGV)
    volatile int *p = NULL;
    *p = 1;
#elif defined(MODE_EXIT0)
    exit(0);
#elif defined(MODE_EXIT3)
    exit(3);
#elif defined(MODE_HANG_DOSTEP)
    /* $MRSIM_TEST_MARKER, when set, is created once the hang has begun. */
    const char *mark = getenv("MRSIM_TEST_MARKER");
    FILE *m = mark ? fopen(mark, "w") : NULL;
    if (m) fclose(m);
    for (;;) sleep(1);
#elif defined(MODE_FORK_DIE)
    /* A grandchild keeps every inherited descriptor open for a minute; its pid goes to
     * $MRSIM_TEST_PIDFILE so the test can tell mrsim did not wait for it, then kill it. */
    pid_t pid = fork();
    if (pid == 0) { sleep(60); _exit(0); }
    const char *pf = getenv("MRSIM_TEST_PIDFILE");
    FILE *f = pf ? fopen(pf, "w") : NULL;
    if (f) { fprintf(f, "%d\n", (int)pid); fclose(f); }
    _exit(5);
#endif
  }
  i->t = t + h;
  return fmi2OK;
}
#endif
#ifdef MODE_DISCARD_STATUS_ERROR
/* Asked whether it wants to terminate, it fails: mrsim must take it as not terminated. */
fmi2Status fmi2GetBooleanStatus(fmi2Component c, fmi2StatusKind k, fmi2Boolean *v) {
  Inst *i = c;
  LOG(i, fmi2Error, "logStatusError", "status %d unavailable", (int)k);
  *v = 1;
  return fmi2Error;
}
#endif
