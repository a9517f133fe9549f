/* A minimal FMI 2.0 Co-Simulation importer in C, for the platform tests (issue 17).
 *
 * One program, built three ways by `cargo xtask test` (docs/platforms.md): natively for linux64,
 * with mingw-w64 for win64 (run under wine64) and with aarch64-linux-gnu-gcc for aarch64-linux
 * (run under qemu-aarch64). Each build loads the binaries of its own platform, extracted from the
 * shipped .fmu files, so the three result files can be compared value by value.
 *
 *   driver PLAN RESULTS
 *
 * PLAN has one case per line (xtask writes it), fields separated by spaces:
 *
 *   case NAME LIBRARY GUID H STEPS FATAL_AT SETS INTS OUTS
 *
 * H is the communication step size, SETS "vr:bits,..." Real start values set before
 * initialisation (bits: the IEEE 754 double as 16 hex digits, so no decimal conversion of any
 * C runtime is involved), INTS "vr:value,..." Integer start values, OUTS "vr,..." the Reals
 * recorded after initialisation and after every step; "-" for an empty list. With FATAL_AT = 0,
 * the case makes STEPS steps of H from t = 0 (t = k H, never accumulated) and every call must
 * return fmi2OK. With FATAL_AT = k > 0, step k must return fmi2Fatal (an FMU that caught its own
 * panic) and the case ends there.
 *
 * RESULTS gets, per case, "case NAME", one line per communication point (the time and the
 * outputs as 16 hex digits each), then "end NAME" or "fatal NAME k". Any other outcome is a
 * message on stderr naming the case and the FMI function, and exit code 1.
 *
 * Every one of the 34 FMI 2.0 Co-Simulation functions must resolve by name from the library.
 */
#include <inttypes.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2FunctionTypes.h"

#ifdef _WIN32
#include <windows.h>
typedef HMODULE Lib;
static Lib lib_open(const char *path) { return LoadLibraryA(path); }
static void *lib_sym(Lib lib, const char *name) { return (void *)GetProcAddress(lib, name); }
static void lib_error(char *buf, size_t n) { snprintf(buf, n, "Windows error %lu", GetLastError()); }
#else
#include <dlfcn.h>
typedef void *Lib;
static Lib lib_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *lib_sym(Lib lib, const char *name) { return dlsym(lib, name); }
static void lib_error(char *buf, size_t n) {
    const char *e = dlerror();
    snprintf(buf, n, "%s", e ? e : "unknown dlopen error");
}
#endif

#define MAX_VARS 256
#define LINE 16384

static const char *const FUNCTIONS[] = {
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate",
    "fmi2FreeInstance", "fmi2SetupExperiment", "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset", "fmi2GetReal", "fmi2GetInteger",
    "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean",
    "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives",
    "fmi2DoStep", "fmi2CancelStep", "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus", "fmi2GetStringStatus",
};
#define N_FUNCTIONS (sizeof FUNCTIONS / sizeof FUNCTIONS[0])

static const char *current = "(no case yet)";

static void die(const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "driver: case %s: ", current);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    exit(1);
}

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env;
    va_list ap;
    va_start(ap, message);
    fprintf(stderr, "driver: [%s] %s (status %d, %s): ", current, instance ? instance : "?",
            (int)status, category ? category : "");
    vfprintf(stderr, message ? message : "", ap);
    fputc('\n', stderr);
    va_end(ap);
}

static uint64_t bits_of(double x) {
    uint64_t b;
    memcpy(&b, &x, sizeof b);
    return b;
}

static double double_of(const char *hex) {
    char *end;
    uint64_t b = strtoull(hex, &end, 16);
    if (end == hex || (*end != '\0' && *end != ',')) die("bad hex double `%s`", hex);
    double x;
    memcpy(&x, &b, sizeof x);
    return x;
}

/* "vr:value,vr:value" or "-": the value references into vrs, the text after each ':' into vals. */
static size_t pairs(char *list, unsigned *vrs, char **vals) {
    size_t n = 0;
    if (strcmp(list, "-") == 0) return 0;
    for (char *item = strtok(list, ","); item; item = strtok(NULL, ",")) {
        char *colon = strchr(item, ':');
        if (n == MAX_VARS) die("too many values");
        if (vals) {
            if (!colon) die("`%s` is not vr:value", item);
            *colon = '\0';
            vals[n] = colon + 1;
        }
        vrs[n++] = (unsigned)strtoul(item, NULL, 10);
    }
    return n;
}

static void check(fmi2Status s, const char *func, double t) {
    if (s != fmi2OK) die("%s returned status %d at t = %.17g", func, (int)s, t);
}

static void record(FILE *out, double t, const fmi2Real *v, size_t n) {
    fprintf(out, "%016" PRIx64, bits_of(t));
    for (size_t i = 0; i < n; i++) fprintf(out, " %016" PRIx64, bits_of(v[i]));
    fputc('\n', out);
}

static void run_case(char *line, FILE *out) {
    char *f[10];
    size_t nf = 0;
    for (char *tok = strtok(line, " \t\r\n"); tok && nf < 10; tok = strtok(NULL, " \t\r\n"))
        f[nf++] = tok;
    if (nf != 10 || strcmp(f[0], "case") != 0) die("bad plan line (want 10 fields after `case`)");
    static char name[256];
    snprintf(name, sizeof name, "%s", f[1]);
    current = name;
    const char *library = f[2], *guid = f[3];
    double h = double_of(f[4]);
    long steps = strtol(f[5], NULL, 10), fatal_at = strtol(f[6], NULL, 10);
    /* strtok keeps one position: split the three lists after the line is tokenised. */
    char *sets_text = f[7], *ints_text = f[8], *outs_text = f[9];

    Lib lib = lib_open(library);
    if (!lib) {
        char why[512];
        lib_error(why, sizeof why);
        die("cannot load %s: %s", library, why);
    }
    for (size_t i = 0; i < N_FUNCTIONS; i++)
        if (!lib_sym(lib, FUNCTIONS[i])) die("%s does not export %s", library, FUNCTIONS[i]);
#define F(type, name) ((type)lib_sym(lib, name))
    fmi2GetVersionTYPE *get_version = F(fmi2GetVersionTYPE *, "fmi2GetVersion");
    fmi2InstantiateTYPE *instantiate = F(fmi2InstantiateTYPE *, "fmi2Instantiate");
    fmi2SetupExperimentTYPE *setup = F(fmi2SetupExperimentTYPE *, "fmi2SetupExperiment");
    fmi2EnterInitializationModeTYPE *enter = F(fmi2EnterInitializationModeTYPE *, "fmi2EnterInitializationMode");
    fmi2ExitInitializationModeTYPE *exit_init = F(fmi2ExitInitializationModeTYPE *, "fmi2ExitInitializationMode");
    fmi2SetRealTYPE *set_real = F(fmi2SetRealTYPE *, "fmi2SetReal");
    fmi2SetIntegerTYPE *set_integer = F(fmi2SetIntegerTYPE *, "fmi2SetInteger");
    fmi2GetRealTYPE *get_real = F(fmi2GetRealTYPE *, "fmi2GetReal");
    fmi2DoStepTYPE *do_step = F(fmi2DoStepTYPE *, "fmi2DoStep");
    fmi2TerminateTYPE *terminate = F(fmi2TerminateTYPE *, "fmi2Terminate");
    fmi2FreeInstanceTYPE *free_instance = F(fmi2FreeInstanceTYPE *, "fmi2FreeInstance");
#undef F
    if (strcmp(get_version(), "2.0") != 0) die("fmi2GetVersion returned `%s`", get_version());

    unsigned set_vr[MAX_VARS], int_vr[MAX_VARS], out_vr[MAX_VARS];
    char *set_val[MAX_VARS], *int_val[MAX_VARS];
    size_t n_set = pairs(sets_text, set_vr, set_val);
    size_t n_int = pairs(ints_text, int_vr, int_val);
    size_t n_out = pairs(outs_text, out_vr, NULL);

    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    fmi2Component c = instantiate(name, fmi2CoSimulation, guid, "file:///nonexistent/resources",
                                  &cb, fmi2False, fmi2False);
    if (!c) die("fmi2Instantiate returned NULL");
    check(setup(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), "fmi2SetupExperiment", 0.0);
    for (size_t i = 0; i < n_set; i++) {
        fmi2Real v = double_of(set_val[i]);
        check(set_real(c, &set_vr[i], 1, &v), "fmi2SetReal", 0.0);
    }
    for (size_t i = 0; i < n_int; i++) {
        fmi2Integer v = (fmi2Integer)strtol(int_val[i], NULL, 10);
        check(set_integer(c, &int_vr[i], 1, &v), "fmi2SetInteger", 0.0);
    }
    check(enter(c), "fmi2EnterInitializationMode", 0.0);
    check(exit_init(c), "fmi2ExitInitializationMode", 0.0);

    fmi2Real values[MAX_VARS];
    fprintf(out, "case %s\n", name);
    if (n_out) check(get_real(c, out_vr, n_out, values), "fmi2GetReal", 0.0);
    record(out, 0.0, values, n_out);
    for (long k = 1; k <= steps; k++) {
        double t = (double)(k - 1) * h;
        fmi2Status s = do_step(c, t, h, fmi2True);
        if (k == fatal_at) {
            if (s != fmi2Fatal) die("fmi2DoStep number %ld returned %d, expected fmi2Fatal", k, (int)s);
            fprintf(out, "fatal %s %ld\n", name, k);
            free_instance(c);
            return;
        }
        check(s, "fmi2DoStep", t);
        double t1 = (double)k * h;
        if (n_out) check(get_real(c, out_vr, n_out, values), "fmi2GetReal", t1);
        record(out, t1, values, n_out);
    }
    if (fatal_at > 0) die("no fmi2Fatal within %ld steps", steps);
    check(terminate(c), "fmi2Terminate", (double)steps * h);
    free_instance(c);
    fprintf(out, "end %s\n", name);
    /* The library stays loaded: the process ends soon, and no FMU needs unloading to be tested. */
}

int main(int argc, char **argv) {
    if (argc != 3) {
        fprintf(stderr, "usage: driver PLAN RESULTS\n");
        return 2;
    }
    FILE *plan = fopen(argv[1], "r");
    if (!plan) die("cannot open the plan %s", argv[1]);
    FILE *out = fopen(argv[2], "w");
    if (!out) die("cannot create %s", argv[2]);
    static char line[LINE];
    int cases = 0;
    while (fgets(line, sizeof line, plan)) {
        if (line[0] == '#' || line[0] == '\n') continue;
        if (!strchr(line, '\n') && !feof(plan)) die("plan line longer than %d bytes", LINE);
        run_case(line, out);
        fflush(out);
        cases++;
    }
    fclose(plan);
    if (fclose(out) != 0) die("cannot write %s", argv[2]);
    if (cases == 0) die("the plan %s has no case", argv[1]);
    fprintf(stderr, "driver: %d cases done\n", cases);
    return 0;
}
