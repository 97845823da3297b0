/*
 * Robustness driver for the machine FMUs: loads an unpacked FMU's shared
 * library with dlopen, the way importers do, and exercises it through the
 * plain FMI 2.0 C ABI.
 *
 *   fmu_driver MODE FMU_DIR
 *
 * FMU_DIR is an unpacked FMU (modelDescription.xml, binaries/linux64/<id>.so,
 * resources/). MODE:
 *
 *   many     1000 instances alive at once, each initialized and stepped;
 *            every one must give the outputs of a lone instance
 *   threads  8 threads step their own instance (different inputs each);
 *            outputs must be bit-identical to the same runs done serially
 *   cycles   instantiate + initialize + step + free 10,000 times; RSS after
 *            the 1000 warm-up cycles vs after 10,000 must grow <= 2 MB
 *            (ROBUST_INJECT_LEAK=<bytes> leaks that much per cycle on the
 *            driver's side, to show that the check catches a leak)
 *   reload   dlopen, instantiate, step, free, dlclose, 50 times; dlclose
 *            returns 0, the .so is unmapped afterwards, a final run gives
 *            the first run's results (ROBUST_NODELETE=1 opens it with
 *            RTLD_NODELETE, to show that the check catches a library that
 *            stays mapped)
 *   matrix   call-sequence smoke matrix: every FMI function in every
 *            reachable state (illegal -> fmi2Error with a log line), bad
 *            arguments (NULL, unknown value references, NaN, bad steps,
 *            foreign FMU states); after each, fmi2Reset and a rerun must
 *            reproduce a clean run bit-exactly
 *   sim      a full simulation for the memory check (run under valgrind):
 *            0.4 s at 1e-4 s with the pulsation table, a step on
 *            chamber.p_measured, FMU state get/set/serialize/deserialize,
 *            terminate, reset, free, dlclose (ROBUST_INJECT=leak or
 *            overread adds a fault on the driver's side, to show that the
 *            memory check catches one)
 *   statecheck  serialized FMU states edited to hold NaN or out-of-range
 *            values (an output, a parameter, inputs) must be refused by
 *            fmi2DeSerializeFMUstate (fails today: a known fmu-core bug,
 *            run as an expected failure by scripts/robustness.sh)
 *   selftest checks of the driver's own checkers (the logger's '%' check)
 *
 * The logger is a real variadic function: it formats with vsnprintf, and
 * counts messages whose format string holds a '%' that is not part of '%%'
 * (the FMU must escape '%', since the logger is printf-style). Every mode
 * fails if there was such a message.
 *
 * Prints "PASS <mode>: ..." or "FAIL <mode>: ..." and exits 0 or 1.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* ----- FMI 2.0 types (fmi2TypesPlatform.h, fmi2FunctionTypes.h) ------------ */

typedef void *fmi2Component;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef const char *fmi2String;
typedef char fmi2Byte;
typedef int fmi2Status; /* fmi2OK .. fmi2Pending */

enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending };
enum { fmi2ModelExchange, fmi2CoSimulation };
enum { fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated };

typedef void (*fmi2CallbackLogger)(void *env, fmi2String instanceName, fmi2Status status,
                                   fmi2String category, fmi2String message, ...);
typedef struct {
    fmi2CallbackLogger logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

typedef struct {
    fmi2Boolean newDiscreteStatesNeeded, terminateSimulation,
        nominalsOfContinuousStatesChanged, valuesOfContinuousStatesChanged,
        nextEventTimeDefined;
    fmi2Real nextEventTime;
} fmi2EventInfo;

typedef const fmi2ValueReference *VR;

/* All 44 functions of FMI 2.0 (common, Co-Simulation, Model Exchange). */
typedef struct {
    void *lib;
    const char *(*GetTypesPlatform)(void);
    const char *(*GetVersion)(void);
    fmi2Status (*SetDebugLogging)(fmi2Component, fmi2Boolean, size_t, const fmi2String *);
    fmi2Component (*Instantiate)(fmi2String, int, fmi2String, fmi2String,
                                 const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
    void (*FreeInstance)(fmi2Component);
    fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean,
                                  fmi2Real);
    fmi2Status (*EnterInitializationMode)(fmi2Component);
    fmi2Status (*ExitInitializationMode)(fmi2Component);
    fmi2Status (*Terminate)(fmi2Component);
    fmi2Status (*Reset)(fmi2Component);
    fmi2Status (*GetReal)(fmi2Component, VR, size_t, fmi2Real *);
    fmi2Status (*GetInteger)(fmi2Component, VR, size_t, fmi2Integer *);
    fmi2Status (*GetBoolean)(fmi2Component, VR, size_t, fmi2Boolean *);
    fmi2Status (*GetString)(fmi2Component, VR, size_t, fmi2String *);
    fmi2Status (*SetReal)(fmi2Component, VR, size_t, const fmi2Real *);
    fmi2Status (*SetInteger)(fmi2Component, VR, size_t, const fmi2Integer *);
    fmi2Status (*SetBoolean)(fmi2Component, VR, size_t, const fmi2Boolean *);
    fmi2Status (*SetString)(fmi2Component, VR, size_t, const fmi2String *);
    fmi2Status (*GetFMUstate)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*SetFMUstate)(fmi2Component, fmi2FMUstate);
    fmi2Status (*FreeFMUstate)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*SerializedFMUstateSize)(fmi2Component, fmi2FMUstate, size_t *);
    fmi2Status (*SerializeFMUstate)(fmi2Component, fmi2FMUstate, fmi2Byte *, size_t);
    fmi2Status (*DeSerializeFMUstate)(fmi2Component, const fmi2Byte *, size_t, fmi2FMUstate *);
    fmi2Status (*GetDirectionalDerivative)(fmi2Component, VR, size_t, VR, size_t,
                                           const fmi2Real *, fmi2Real *);
    fmi2Status (*SetRealInputDerivatives)(fmi2Component, VR, size_t, const fmi2Integer *,
                                          const fmi2Real *);
    fmi2Status (*GetRealOutputDerivatives)(fmi2Component, VR, size_t, const fmi2Integer *,
                                           fmi2Real *);
    fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
    fmi2Status (*CancelStep)(fmi2Component);
    fmi2Status (*GetStatus)(fmi2Component, int, fmi2Status *);
    fmi2Status (*GetRealStatus)(fmi2Component, int, fmi2Real *);
    fmi2Status (*GetIntegerStatus)(fmi2Component, int, fmi2Integer *);
    fmi2Status (*GetBooleanStatus)(fmi2Component, int, fmi2Boolean *);
    fmi2Status (*GetStringStatus)(fmi2Component, int, fmi2String *);
    fmi2Status (*EnterEventMode)(fmi2Component);
    fmi2Status (*NewDiscreteStates)(fmi2Component, fmi2EventInfo *);
    fmi2Status (*EnterContinuousTimeMode)(fmi2Component);
    fmi2Status (*CompletedIntegratorStep)(fmi2Component, fmi2Boolean, fmi2Boolean *,
                                          fmi2Boolean *);
    fmi2Status (*SetTime)(fmi2Component, fmi2Real);
    fmi2Status (*SetContinuousStates)(fmi2Component, const fmi2Real *, size_t);
    fmi2Status (*GetDerivatives)(fmi2Component, fmi2Real *, size_t);
    fmi2Status (*GetEventIndicators)(fmi2Component, fmi2Real *, size_t);
    fmi2Status (*GetContinuousStates)(fmi2Component, fmi2Real *, size_t);
    fmi2Status (*GetNominalsOfContinuousStates)(fmi2Component, fmi2Real *, size_t);
} Api;

/* ----- failure reporting ------------------------------------------------------ */

static const char *g_mode = "?";
static int g_failed = 0;

#define FAIL(...)                                                                  \
    do {                                                                           \
        fprintf(stdout, "FAIL %s: %s:%d: ", g_mode, __FILE__, __LINE__);           \
        fprintf(stdout, __VA_ARGS__);                                              \
        fputc('\n', stdout);                                                       \
        fflush(stdout);                                                            \
        g_failed = 1;                                                              \
    } while (0)

/* Check a condition; on failure report and return -1 from the function. */
#define CHECK(cond, ...)                                                           \
    do {                                                                           \
        if (!(cond)) {                                                             \
            FAIL(__VA_ARGS__);                                                     \
            return -1;                                                             \
        }                                                                          \
    } while (0)

/* Where the deliberate faults of ROBUST_INJECT_LEAK / ROBUST_INJECT put their
 * pointers (volatile, so that the compiler keeps the allocations). */
static char *volatile g_lost;

static double now_s(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static long rss_bytes(void) {
    FILE *f = fopen("/proc/self/statm", "r");
    long size = 0, resident = 0;
    if (!f) return -1;
    if (fscanf(f, "%ld %ld", &size, &resident) != 2) resident = -1;
    fclose(f);
    return resident < 0 ? -1 : resident * sysconf(_SC_PAGESIZE);
}

/* ----- the logger ----------------------------------------------------------------- */

/* One sink per instance (so threads never share one). */
typedef struct {
    const char *expect_name; /* the instance name passed to fmi2Instantiate, or NULL */
    long n_msgs;
    long n_errors;       /* status fmi2Error or fmi2Fatal */
    long n_unescaped;    /* format strings with a lone '%' */
    long n_with_percent; /* formatted messages showing a '%' */
    long n_bad_args;     /* NULL strings, wrong instance name, status out of range */
    char last[1024];
    char last_error[1024];
} Sink;

static int g_verbose = 0;

/* Number of '%' in a printf format string that are not part of "%%". */
static int unescaped_percents(const char *fmt) {
    int n = 0;
    for (const char *p = fmt; *p; p++) {
        if (*p == '%') {
            if (p[1] == '%')
                p++;
            else
                n++;
        }
    }
    return n;
}

static void logger(void *env, fmi2String instanceName, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    Sink *s = (Sink *)env;
    char buf[1024];
    if (!s) return;
    s->n_msgs++;
    if (!message || !category || !instanceName || status < fmi2OK || status > fmi2Pending) {
        s->n_bad_args++;
        return;
    }
    if (s->expect_name && strcmp(s->expect_name, instanceName) != 0) s->n_bad_args++;
    if (unescaped_percents(message) > 0) {
        /* Formatting it would read arguments that were never passed. */
        s->n_unescaped++;
        snprintf(buf, sizeof buf, "[UNESCAPED] %s", message);
    } else {
        va_list ap;
        va_start(ap, message);
        vsnprintf(buf, sizeof buf, message, ap);
        va_end(ap);
        if (strchr(buf, '%')) s->n_with_percent++;
    }
    memcpy(s->last, buf, sizeof buf);
    if (status >= fmi2Error) {
        s->n_errors++;
        memcpy(s->last_error, buf, sizeof buf);
    }
    if (g_verbose) fprintf(stderr, "[%s] %d %s: %s\n", instanceName, status, category, buf);
}

/* ----- the unpacked FMU ------------------------------------------------------------- */

#define MAX_VARS 512

typedef struct {
    char name[128];
    unsigned vr;
    char causality[32];
    char type[16];
    double start; /* NAN if none */
} Var;

typedef struct {
    char dir[2048];
    char lib_path[2300];
    char uri[8192];
    char guid[128];
    char model_id[128];
    Var vars[MAX_VARS];
    int nvars;
    /* Real and Integer outputs: what the tests compare */
    fmi2ValueReference out_real[MAX_VARS];
    int n_out_real;
    fmi2ValueReference out_int[MAX_VARS];
    int n_out_int;
    /* inputs and a few other variables by name */
    unsigned vr_speed, vr_pA, vr_pB, vr_pcase, vr_pc, vr_angle, vr_state, vr_table, vr_J;
    /* rated pressure [Pa] and speed [rad/s]: the scenarios scale with them */
    double p_rated, w_rated;
} Fmu;

static char *read_file(const char *path, size_t *len) {
    FILE *f = fopen(path, "rb");
    char *buf;
    long n;
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    buf = malloc((size_t)n + 1);
    if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
        free(buf);
        buf = NULL;
    }
    fclose(f);
    if (buf) {
        buf[n] = 0;
        if (len) *len = (size_t)n;
    }
    return buf;
}

/* Value of attribute `key` inside [tag, end) into out; 0 if found. */
static int attr(const char *tag, const char *end, const char *key, char *out, size_t n) {
    char pat[64];
    const char *p, *q;
    snprintf(pat, sizeof pat, " %s=\"", key);
    p = strstr(tag, pat);
    if (!p || p >= end) return -1;
    p += strlen(pat);
    q = strchr(p, '"');
    if (!q || q > end || (size_t)(q - p) >= n) return -1;
    memcpy(out, p, (size_t)(q - p));
    out[q - p] = 0;
    return 0;
}

static const Var *find_var(const Fmu *f, const char *name) {
    for (int i = 0; i < f->nvars; i++)
        if (strcmp(f->vars[i].name, name) == 0) return &f->vars[i];
    return NULL;
}

/* The value reference of the first of the (NULL-terminated) names found. */
static int find_vr(const Fmu *f, unsigned *vr, const char *name, ...) {
    va_list ap;
    const char *n = name;
    va_start(ap, name);
    for (; n; n = va_arg(ap, const char *)) {
        const Var *v = find_var(f, n);
        if (v) {
            *vr = v->vr;
            va_end(ap);
            return 0;
        }
    }
    va_end(ap);
    FAIL("variable '%s' not in modelDescription.xml", name);
    return -1;
}

/* Start value of a Real variable, or `dflt`. */
static double start_of(const Fmu *f, const char *name, double dflt) {
    const Var *v = find_var(f, name);
    return v && isfinite(v->start) ? v->start : dflt;
}

static void uri_encode(const char *path, char *out, size_t n) {
    static const char hex[] = "0123456789ABCDEF";
    size_t k = 0;
    const char *pre = "file://";
    for (; *pre && k + 1 < n; pre++) out[k++] = *pre;
    for (const unsigned char *p = (const unsigned char *)path; *p && k + 4 < n; p++) {
        unsigned char c = *p;
        if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
            strchr("-._~/", c)) {
            out[k++] = (char)c;
        } else {
            out[k++] = '%';
            out[k++] = hex[c >> 4];
            out[k++] = hex[c & 15];
        }
    }
    out[k] = 0;
}

static int fmu_open(Fmu *f, const char *dir) {
    char path[2300], tmp[2300];
    size_t len;
    char *xml, *p, *root_end;
    memset(f, 0, sizeof *f);
    CHECK(realpath(dir, f->dir) != NULL, "cannot resolve FMU directory '%s': %s", dir,
          strerror(errno));
    snprintf(path, sizeof path, "%s/modelDescription.xml", f->dir);
    xml = read_file(path, &len);
    CHECK(xml != NULL, "cannot read %s", path);
    root_end = strstr(xml, "<fmiModelDescription");
    CHECK(root_end != NULL, "no fmiModelDescription in %s", path);
    p = strchr(root_end, '>');
    CHECK(attr(root_end, p, "guid", f->guid, sizeof f->guid) == 0, "no guid in %s", path);
    p = strstr(xml, "<CoSimulation");
    CHECK(p != NULL, "no CoSimulation element in %s", path);
    CHECK(attr(p, strchr(p, '>'), "modelIdentifier", f->model_id, sizeof f->model_id) == 0,
          "no modelIdentifier in %s", path);
    for (p = strstr(xml, "<ScalarVariable"); p; p = strstr(p + 1, "<ScalarVariable")) {
        char *end = strchr(p, '>'), vrbuf[32];
        Var *v;
        CHECK(end != NULL && f->nvars < MAX_VARS, "bad ScalarVariable in %s", path);
        v = &f->vars[f->nvars];
        CHECK(attr(p, end, "name", v->name, sizeof v->name) == 0 &&
                  attr(p, end, "valueReference", vrbuf, sizeof vrbuf) == 0,
              "ScalarVariable without name or valueReference in %s", path);
        v->vr = (unsigned)strtoul(vrbuf, NULL, 10);
        if (attr(p, end, "causality", v->causality, sizeof v->causality) != 0)
            strcpy(v->causality, "local");
        {
            const char *t = end + 1, *tend;
            char sbuf[64];
            size_t k = 0;
            while (*t && *t != '<') t++;
            if (*t == '<') t++;
            while (t[k] && t[k] != ' ' && t[k] != '/' && t[k] != '>' && k + 1 < sizeof v->type) {
                v->type[k] = t[k];
                k++;
            }
            v->type[k] = 0;
            tend = strchr(t, '>');
            v->start = (tend && attr(t, tend, "start", sbuf, sizeof sbuf) == 0)
                           ? strtod(sbuf, NULL) : NAN;
        }
        if (strcmp(v->causality, "output") == 0) {
            if (strcmp(v->type, "Real") == 0) f->out_real[f->n_out_real++] = v->vr;
            if (strcmp(v->type, "Integer") == 0) f->out_int[f->n_out_int++] = v->vr;
        }
        f->nvars++;
    }
    free(xml);
    CHECK(f->nvars > 0 && f->n_out_real > 0, "no variables in %s", path);
    if (find_vr(f, &f->vr_speed, "shaft_speed", NULL) || find_vr(f, &f->vr_pA, "p_A", NULL) ||
        find_vr(f, &f->vr_pB, "p_B", NULL) || find_vr(f, &f->vr_pcase, "p_case", NULL) ||
        find_vr(f, &f->vr_pc, "chamber_A.p_measured", "chamber.p_measured", NULL) ||
        find_vr(f, &f->vr_angle, "swivel_angle", NULL) ||
        find_vr(f, &f->vr_state, "swivel_state", NULL) ||
        find_vr(f, &f->vr_table, "pulsation.table", NULL) || find_vr(f, &f->vr_J, "swivel.J", NULL))
        return -1;
    f->p_rated = start_of(f, "machine.pressure_rated", 350e5);
    f->w_rated = start_of(f, "machine.speed_rated", 188.49555921538757);
    snprintf(f->lib_path, sizeof f->lib_path, "%s/binaries/linux64/%s.so", f->dir, f->model_id);
    snprintf(tmp, sizeof tmp, "%s/resources", f->dir);
    uri_encode(tmp, f->uri, sizeof f->uri);
    return 0;
}

/* ----- loading the library -------------------------------------------------------- */

static int api_load(Api *a, const Fmu *f) {
    memset(a, 0, sizeof *a);
    /* ROBUST_NODELETE=1: a library that cannot be unloaded (negative
     * control of the reload check) */
    a->lib = dlopen(f->lib_path, RTLD_NOW | RTLD_LOCAL |
                                     (getenv("ROBUST_NODELETE") ? RTLD_NODELETE : 0));
    CHECK(a->lib != NULL, "dlopen(%s) failed: %s", f->lib_path, dlerror());
#define LOAD(field)                                                                \
    do {                                                                           \
        *(void **)(&a->field) = dlsym(a->lib, "fmi2" #field);                      \
        CHECK(a->field != NULL, "fmi2" #field " is not exported by %s", f->lib_path); \
    } while (0)
    LOAD(GetTypesPlatform);
    LOAD(GetVersion);
    LOAD(SetDebugLogging);
    LOAD(Instantiate);
    LOAD(FreeInstance);
    LOAD(SetupExperiment);
    LOAD(EnterInitializationMode);
    LOAD(ExitInitializationMode);
    LOAD(Terminate);
    LOAD(Reset);
    LOAD(GetReal);
    LOAD(GetInteger);
    LOAD(GetBoolean);
    LOAD(GetString);
    LOAD(SetReal);
    LOAD(SetInteger);
    LOAD(SetBoolean);
    LOAD(SetString);
    LOAD(GetFMUstate);
    LOAD(SetFMUstate);
    LOAD(FreeFMUstate);
    LOAD(SerializedFMUstateSize);
    LOAD(SerializeFMUstate);
    LOAD(DeSerializeFMUstate);
    LOAD(GetDirectionalDerivative);
    LOAD(SetRealInputDerivatives);
    LOAD(GetRealOutputDerivatives);
    LOAD(DoStep);
    LOAD(CancelStep);
    LOAD(GetStatus);
    LOAD(GetRealStatus);
    LOAD(GetIntegerStatus);
    LOAD(GetBooleanStatus);
    LOAD(GetStringStatus);
    LOAD(EnterEventMode);
    LOAD(NewDiscreteStates);
    LOAD(EnterContinuousTimeMode);
    LOAD(CompletedIntegratorStep);
    LOAD(SetTime);
    LOAD(SetContinuousStates);
    LOAD(GetDerivatives);
    LOAD(GetEventIndicators);
    LOAD(GetContinuousStates);
    LOAD(GetNominalsOfContinuousStates);
#undef LOAD
    CHECK(strcmp(a->GetVersion(), "2.0") == 0, "fmi2GetVersion() = '%s'", a->GetVersion());
    CHECK(strcmp(a->GetTypesPlatform(), "default") == 0, "fmi2GetTypesPlatform() = '%s'",
          a->GetTypesPlatform());
    return 0;
}

/* 1 if the library's file is mapped into this process. */
static int lib_mapped(const char *lib_path) {
    FILE *m = fopen("/proc/self/maps", "r");
    char line[4096];
    int found = 0;
    if (!m) return -1;
    while (fgets(line, sizeof line, m))
        if (strstr(line, lib_path)) found = 1;
    fclose(m);
    return found;
}

/* ----- instances and scenarios ----------------------------------------------------- */

/* Inputs of one run: constant speed and port pressures, a step of the
 * setting chamber pressure from pc0 to pc1 at step k_step. */
typedef struct {
    double speed, pA, pB, pcase, pc0, pc1;
    int k_step;
} Scenario;

static const double H = 1e-4; /* communication step [s] */

static fmi2Component instantiate(const Api *a, const Fmu *f, const char *name, Sink *sink,
                                 int logging_on) {
    fmi2CallbackFunctions cb = {logger, NULL, NULL, NULL, sink};
    sink->expect_name = name;
    return a->Instantiate(name, fmi2CoSimulation, f->guid, f->uri, &cb, 0, logging_on);
}

static int set_inputs(const Api *a, const Fmu *f, fmi2Component c, const Scenario *s, int k) {
    fmi2ValueReference vr[5] = {f->vr_speed, f->vr_pA, f->vr_pB, f->vr_pcase, f->vr_pc};
    fmi2Real x[5] = {s->speed, s->pA, s->pB, s->pcase, k >= s->k_step ? s->pc1 : s->pc0};
    fmi2Status st = a->SetReal(c, vr, 5, x);
    CHECK(st == fmi2OK, "fmi2SetReal(inputs) = %d at step %d", st, k);
    return 0;
}

/* setupExperiment, initial inputs, initialization: state stepComplete at t = 0. */
static int initialize(const Api *a, const Fmu *f, fmi2Component c, const Scenario *s) {
    fmi2Status st;
    st = a->SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
    CHECK(st == fmi2OK, "fmi2SetupExperiment = %d", st);
    if (set_inputs(a, f, c, s, 0)) return -1;
    st = a->EnterInitializationMode(c);
    CHECK(st == fmi2OK, "fmi2EnterInitializationMode = %d", st);
    st = a->ExitInitializationMode(c);
    CHECK(st == fmi2OK, "fmi2ExitInitializationMode = %d", st);
    return 0;
}

static int n_outputs(const Fmu *f) { return f->n_out_real + f->n_out_int; }

/* Every Real and Integer output into rec[0 .. n_outputs); Reals must be finite. */
static int record(const Api *a, const Fmu *f, fmi2Component c, double *rec) {
    fmi2Integer iv[MAX_VARS];
    fmi2Status st = a->GetReal(c, f->out_real, (size_t)f->n_out_real, rec);
    CHECK(st == fmi2OK, "fmi2GetReal(outputs) = %d", st);
    for (int i = 0; i < f->n_out_real; i++)
        CHECK(isfinite(rec[i]), "output vr %u is %g", f->out_real[i], rec[i]);
    st = a->GetInteger(c, f->out_int, (size_t)f->n_out_int, iv);
    CHECK(st == fmi2OK, "fmi2GetInteger(outputs) = %d", st);
    for (int i = 0; i < f->n_out_int; i++) rec[f->n_out_real + i] = (double)iv[i];
    return 0;
}

/* Steps k0 .. k0+n-1 of the scenario; outputs after each into rec (n rows). */
static int run_steps(const Api *a, const Fmu *f, fmi2Component c, const Scenario *s, int k0,
                     int n, double *rec) {
    for (int k = k0; k < k0 + n; k++) {
        fmi2Status st;
        if (set_inputs(a, f, c, s, k)) return -1;
        st = a->DoStep(c, (double)k * H, H, 1);
        CHECK(st == fmi2OK, "fmi2DoStep(t = %g) = %d", (double)k * H, st);
        if (rec && record(a, f, c, rec + (size_t)(k - k0) * (size_t)n_outputs(f))) return -1;
    }
    return 0;
}

/* A whole run on a fresh instance: instantiate, initialize, n steps, free. */
static int fresh_run(const Api *a, const Fmu *f, const Scenario *s, int n, double *rec,
                     Sink *sink) {
    fmi2Component c = instantiate(a, f, "fresh run", sink, 0);
    int r;
    CHECK(c != NULL, "fmi2Instantiate returned NULL: %s", sink->last_error);
    r = initialize(a, f, c, s) || run_steps(a, f, c, s, 0, n, rec);
    a->FreeInstance(c);
    return r ? -1 : 0;
}

static int sink_clean(const Sink *s) {
    CHECK(s->n_unescaped == 0, "%ld log message(s) with an unescaped '%%' (last: %s)",
          s->n_unescaped, s->last);
    CHECK(s->n_bad_args == 0, "%ld logger call(s) with NULL strings, a wrong instance name "
          "or a bad status", s->n_bad_args);
    return 0;
}

static int same(const double *x, const double *y, size_t n, const char *what) {
    if (memcmp(x, y, n * sizeof(double)) == 0) return 0;
    for (size_t i = 0; i < n; i++)
        if (memcmp(&x[i], &y[i], sizeof(double)) != 0) {
            FAIL("%s: differs at element %zu: %.17g vs %.17g", what, i, x[i], y[i]);
            return -1;
        }
    return -1;
}

/* Scenarios: for the PVplus 360 (350 bar, 1800 rpm rated) p_B 200 bar and a
 * chamber pressure step 30 -> 64 bar, the demo's: the swivel leaves the max
 * stop, overshoots and settles near 7 deg; variants by index, each with its
 * own trajectory. Speed and port pressures scale with the machine's rated
 * values, so that every machine runs inside them. */
static const Fmu *g_fmu; /* the FMU the scenarios are for */

static Scenario scenario(int i) {
    Scenario s;
    const double pr = g_fmu ? g_fmu->p_rated : 350e5, wr = g_fmu ? g_fmu->w_rated : 188.5;
    s.speed = wr * (0.8 + 0.016 * (i % 8));
    s.pA = 1.0e5 + 1.0e4 * (i % 3);
    s.pB = pr * (4.0 / 7.0 + (i % 8) / 70.0);
    s.pcase = 1.0e5 + 1.0e4 * (i % 2);
    s.pc0 = 3.0e6 + 2.0e5 * (i % 5);
    s.pc1 = 6.4e6 + 1.0e5 * (i % 8);
    s.k_step = 5 + (i % 4);
    return s;
}

/* ----- (a) many instances alive at once ------------------------------------------- */

static int mode_many(const Api *a, const Fmu *f) {
    enum { N = 1000, NV = 4, NSTEP = 2 };
    const int no = n_outputs(f);
    double ref[NV][NSTEP][MAX_VARS], got[MAX_VARS];
    fmi2Component *c = calloc(N, sizeof *c);
    Sink *sinks = calloc(N, sizeof *sinks), lone = {0};
    char(*names)[32] = calloc(N, sizeof *names);
    long rss0 = rss_bytes(), rss_alive;
    double t0 = now_s();
    int r = -1;
    for (int v = 0; v < NV; v++) {
        Scenario s = scenario(v);
        double rec[NSTEP * MAX_VARS];
        if (fresh_run(a, f, &s, NSTEP, rec, &lone)) goto out;
        for (int k = 0; k < NSTEP; k++) memcpy(ref[v][k], rec + k * no, (size_t)no * sizeof(double));
    }
    /* 1000 alive; each initialized and stepped once */
    for (int i = 0; i < N; i++) {
        Scenario s = scenario(i % NV);
        snprintf(names[i], sizeof names[i], "many %d%%", i);
        c[i] = instantiate(a, f, names[i], &sinks[i], 0);
        if (!c[i]) {
            FAIL("instance %d: fmi2Instantiate returned NULL: %s", i, sinks[i].last_error);
            goto out;
        }
        if (initialize(a, f, c[i], &s) || run_steps(a, f, c[i], &s, 0, 1, NULL)) goto out;
    }
    rss_alive = rss_bytes();
    /* with all alive: each has the outputs of a lone instance after step 1 ... */
    for (int i = 0; i < N; i++) {
        if (record(a, f, c[i], got) || same(got, ref[i % NV][0], (size_t)no, "instance after 1 step"))
            goto out;
    }
    /* ... and after a second step, taken in reverse order */
    for (int i = N - 1; i >= 0; i--) {
        Scenario s = scenario(i % NV);
        if (run_steps(a, f, c[i], &s, 1, 1, got) ||
            same(got, ref[i % NV][1], (size_t)no, "instance after 2 steps (reverse order)"))
            goto out;
    }
    for (int i = 0; i < N; i++) {
        if (sink_clean(&sinks[i])) goto out;
        if (sinks[i].n_errors) {
            FAIL("instance %d logged an error: %s", i, sinks[i].last_error);
            goto out;
        }
    }
    printf("  %d instances alive at once: RSS %.1f MB -> %.1f MB (%.1f kB per instance), %.2f s\n",
           N, rss0 / 1048576.0, rss_alive / 1048576.0, (rss_alive - rss0) / 1024.0 / N,
           now_s() - t0);
    r = 0;
out:
    for (int i = 0; i < N; i++)
        if (c[i]) a->FreeInstance(c[i]);
    free(c);
    free(sinks);
    free(names);
    if (r == 0)
        printf("PASS many: %d instances alive at once, initialized and stepped twice, outputs "
               "equal to a lone instance's\n", N);
    return r;
}

/* ----- (b) threads --------------------------------------------------------------------- */

enum { NTHREADS = 8, TSTEPS = 20000 };

typedef struct {
    const Api *a;
    const Fmu *f;
    int idx;
    double *rec;
    int rc;
    pthread_barrier_t *barrier;
    Sink sink;
} Job;

static void *thread_main(void *p) {
    Job *j = (Job *)p;
    Scenario s = scenario(j->idx);
    fmi2Component c;
    char name[32];
    snprintf(name, sizeof name, "thread %d", j->idx);
    c = instantiate(j->a, j->f, name, &j->sink, 0);
    j->rc = -1;
    if (j->barrier) pthread_barrier_wait(j->barrier);
    if (!c) {
        FAIL("thread %d: fmi2Instantiate returned NULL", j->idx);
        return NULL;
    }
    if (initialize(j->a, j->f, c, &s) == 0 && run_steps(j->a, j->f, c, &s, 0, TSTEPS, j->rec) == 0)
        j->rc = 0;
    j->a->FreeInstance(c);
    return NULL;
}

static int mode_threads(const Api *a, const Fmu *f) {
    const size_t per = (size_t)TSTEPS * (size_t)n_outputs(f);
    double *serial = calloc(NTHREADS * per, sizeof(double));
    double *parallel = calloc(NTHREADS * per, sizeof(double));
    Job jobs[NTHREADS];
    pthread_t th[NTHREADS];
    pthread_barrier_t barrier;
    double t0, t_serial, t_parallel;
    int r = -1;
    memset(jobs, 0, sizeof jobs);
    t0 = now_s();
    for (int i = 0; i < NTHREADS; i++) {
        jobs[i] = (Job){a, f, i, serial + i * per, -1, NULL, {0}};
        thread_main(&jobs[i]);
        if (jobs[i].rc) goto out;
    }
    t_serial = now_s() - t0;
    pthread_barrier_init(&barrier, NULL, NTHREADS);
    t0 = now_s();
    for (int i = 0; i < NTHREADS; i++) {
        jobs[i] = (Job){a, f, i, parallel + i * per, -1, &barrier, {0}};
        if (pthread_create(&th[i], NULL, thread_main, &jobs[i]) != 0) {
            FAIL("pthread_create failed");
            goto out;
        }
    }
    for (int i = 0; i < NTHREADS; i++) pthread_join(th[i], NULL);
    t_parallel = now_s() - t0;
    pthread_barrier_destroy(&barrier);
    for (int i = 0; i < NTHREADS; i++) {
        char what[64];
        if (jobs[i].rc || sink_clean(&jobs[i].sink)) goto out;
        snprintf(what, sizeof what, "thread %d vs its serial run", i);
        if (same(parallel + i * per, serial + i * per, per, what)) goto out;
        /* the inputs matter: runs with different inputs differ */
        if (i > 0 && memcmp(serial + i * per, serial, per * sizeof(double)) == 0) {
            FAIL("runs 0 and %d gave identical outputs although their inputs differ", i);
            goto out;
        }
    }
    printf("  %d runs x %d steps: serial %.2f s, %d threads %.2f s\n", NTHREADS, TSTEPS,
           t_serial, NTHREADS, t_parallel);
    printf("PASS threads: %d threads stepping their own instances (different inputs) give "
           "bit-identical outputs to the serial runs (%zu values each)\n", NTHREADS, per);
    r = 0;
out:
    free(serial);
    free(parallel);
    return r;
}

/* ----- (c) instantiate/free cycles ---------------------------------------------------- */

static int mode_cycles(const Api *a, const Fmu *f) {
    const char *cycles_env = getenv("ROBUST_CYCLES");
    const int TOTAL = cycles_env ? atoi(cycles_env) : 10000, WARMUP = TOTAL / 10;
    const long limit = 2L * 1024 * 1024;
    const int no = n_outputs(f);
    const char *leak_env = getenv("ROBUST_INJECT_LEAK");
    const size_t leak = leak_env ? (size_t)strtoul(leak_env, NULL, 10) : 0;
    Scenario s = scenario(3);
    double first[MAX_VARS], got[MAX_VARS];
    long rss_warm = 0, rss_end;
    double t0 = now_s();
    Sink sink = {0};
    for (int i = 1; i <= TOTAL; i++) {
        fmi2Component c = instantiate(a, f, "cycle", &sink, 0);
        CHECK(c != NULL, "cycle %d: fmi2Instantiate returned NULL: %s", i, sink.last_error);
        if (initialize(a, f, c, &s) || run_steps(a, f, c, &s, 0, 1, got)) return -1;
        a->FreeInstance(c);
        if (i == 1)
            memcpy(first, got, (size_t)no * sizeof(double));
        else if (same(got, first, (size_t)no, "cycle outputs vs the first cycle's"))
            return -1;
        if (leak) {
            /* a deliberate leak, touched so that it counts in RSS */
            g_lost = malloc(leak);
            if (g_lost) memset((char *)g_lost, (char)i, leak);
        }
        if (i == WARMUP) rss_warm = rss_bytes();
        if (i % (TOTAL / 4) == 0)
            printf("  cycle %5d: RSS %.2f MB\n", i, rss_bytes() / 1048576.0);
    }
    rss_end = rss_bytes();
    if (sink_clean(&sink)) return -1;
    CHECK(sink.n_errors == 0, "an error was logged: %s", sink.last_error);
    printf("  RSS after %d warm-up cycles %ld kB, after %d cycles %ld kB: growth %+ld kB "
           "(limit %ld kB), %.1f s (%.2f ms per cycle)\n",
           WARMUP, rss_warm / 1024, TOTAL, rss_end / 1024, (rss_end - rss_warm) / 1024,
           limit / 1024, now_s() - t0, (now_s() - t0) * 1e3 / TOTAL);
    CHECK(rss_end - rss_warm <= limit, "RSS grew by %ld kB over %d cycles (limit %ld kB)",
          (rss_end - rss_warm) / 1024, TOTAL - WARMUP, limit / 1024);
    printf("PASS cycles: %d x instantiate+initialize+step+free, RSS growth %+ld kB after "
           "warm-up (<= %ld kB)\n", TOTAL, (rss_end - rss_warm) / 1024, limit / 1024);
    return 0;
}

/* ----- (d) unload and reload -------------------------------------------------------------- */

static int mode_reload(const Fmu *f) {
    enum { NSTEP = 20 };
    const char *rounds_env = getenv("ROBUST_RELOAD_ROUNDS");
    const int ROUNDS = rounds_env ? atoi(rounds_env) : 50;
    const size_t per = (size_t)NSTEP * (size_t)n_outputs(f);
    double *first = calloc(per, sizeof(double)), *got = calloc(per, sizeof(double));
    Scenario s = scenario(1);
    int r = -1, still_mapped = 0;
    CHECK(lib_mapped(f->lib_path) == 0, "%s is mapped before the first dlopen", f->lib_path);
    for (int round = 0; round <= ROUNDS; round++) {
        Api a;
        Sink sink = {0};
        int rc;
        if (api_load(&a, f)) goto out;
        CHECK(lib_mapped(f->lib_path) == 1, "%s not in /proc/self/maps after dlopen",
              f->lib_path);
        rc = fresh_run(&a, f, &s, NSTEP, round == 0 ? first : got, &sink);
        if (rc || sink_clean(&sink)) goto out;
        if (round > 0 && same(got, first, per, round == ROUNDS ? "final run vs the first"
                                                                : "run after reload vs the first"))
            goto out;
        rc = dlclose(a.lib);
        if (rc != 0) {
            FAIL("round %d: dlclose returned %d: %s", round, rc, dlerror());
            goto out;
        }
        if (lib_mapped(f->lib_path) != 0) still_mapped++;
    }
    if (still_mapped) {
        FAIL("%s stays mapped after dlclose in %d of %d rounds: the library cannot be unloaded",
             f->lib_path, still_mapped, ROUNDS + 1);
        goto out;
    }
    printf("PASS reload: %d x dlopen/instantiate/%d steps/free/dlclose (dlclose 0, library "
           "unmapped each time), final run bit-identical to the first\n", ROUNDS + 1, NSTEP);
    r = 0;
out:
    free(first);
    free(got);
    return r;
}

/* ----- (e) call-sequence matrix ----------------------------------------------------------- */

enum { S_INST, S_INIT, S_STEP, S_TERM, S_ERROR, N_STATES };
static const char *state_names[N_STATES] = {"instantiated", "initializationMode",
                                            "stepComplete", "terminated", "error"};
#define B(s) (1u << (s))
#define ALL5 (B(S_INST) | B(S_INIT) | B(S_STEP) | B(S_TERM) | B(S_ERROR))
#define GETS (B(S_INIT) | B(S_STEP) | B(S_TERM) | B(S_ERROR))
#define SETS (B(S_INST) | B(S_INIT) | B(S_STEP))
#define STAT (B(S_STEP) | B(S_TERM))

/* What a legal call must return. */
enum { E_OK, E_DISCARD, E_ERROR };

/* Shared context of a matrix cell. */
typedef struct {
    const Api *a;
    const Fmu *f;
    fmi2Component c;
    fmi2FMUstate st; /* a state of c, taken in `instantiated` */
    char *bytes;     /* its serialized form */
    size_t nbytes;
    double t;        /* the instance's time */
} Cell;

typedef fmi2Status (*CallFn)(Cell *);

static fmi2Status c_debug_all(Cell *x) { return x->a->SetDebugLogging(x->c, 1, 0, NULL); }
static fmi2Status c_debug_one(Cell *x) {
    fmi2String cats[1] = {"logCalls"};
    return x->a->SetDebugLogging(x->c, 1, 1, cats);
}
static fmi2Status c_setup(Cell *x) { return x->a->SetupExperiment(x->c, 1, 1e-6, 0.0, 1, 10.0); }
static fmi2Status c_enter(Cell *x) { return x->a->EnterInitializationMode(x->c); }
static fmi2Status c_exit(Cell *x) { return x->a->ExitInitializationMode(x->c); }
static fmi2Status c_terminate(Cell *x) { return x->a->Terminate(x->c); }
static fmi2Status c_reset(Cell *x) { return x->a->Reset(x->c); }
static fmi2Status c_get_real(Cell *x) {
    fmi2Real v[MAX_VARS];
    fmi2Status s = x->a->GetReal(x->c, x->f->out_real, (size_t)x->f->n_out_real, v);
    if (s == fmi2OK)
        for (int i = 0; i < x->f->n_out_real; i++)
            if (!isfinite(v[i])) return 99;
    return s;
}
static fmi2Status c_get_int(Cell *x) {
    fmi2Integer v = -1;
    fmi2Status s = x->a->GetInteger(x->c, &x->f->vr_state, 1, &v);
    return (s == fmi2OK && (v < 0 || v > 3)) ? 99 : s;
}
static fmi2Status c_get_bool(Cell *x) { return x->a->GetBoolean(x->c, NULL, 0, NULL); }
static fmi2Status c_get_string(Cell *x) {
    fmi2String v = NULL;
    fmi2Status s = x->a->GetString(x->c, &x->f->vr_table, 1, &v);
    return (s == fmi2OK && (!v || !strstr(v, ".csv"))) ? 99 : s;
}
static fmi2Status c_set_real(Cell *x) {
    fmi2Real v = 2.0e6;
    return x->a->SetReal(x->c, &x->f->vr_pA, 1, &v);
}
static fmi2Status c_set_int(Cell *x) { return x->a->SetInteger(x->c, NULL, 0, NULL); }
static fmi2Status c_set_bool(Cell *x) { return x->a->SetBoolean(x->c, NULL, 0, NULL); }
static fmi2Status c_set_string(Cell *x) { return x->a->SetString(x->c, NULL, 0, NULL); }
static fmi2Status c_get_state(Cell *x) {
    fmi2FMUstate s = NULL;
    fmi2Status r = x->a->GetFMUstate(x->c, &s);
    return (r == fmi2OK && !s) ? 99 : r;
}
static fmi2Status c_set_state(Cell *x) { return x->a->SetFMUstate(x->c, x->st); }
static fmi2Status c_free_state(Cell *x) { return x->a->FreeFMUstate(x->c, &x->st); }
static fmi2Status c_state_size(Cell *x) {
    size_t n = 0;
    fmi2Status r = x->a->SerializedFMUstateSize(x->c, x->st, &n);
    return (r == fmi2OK && n != x->nbytes) ? 99 : r;
}
static fmi2Status c_serialize(Cell *x) {
    char *buf = malloc(x->nbytes);
    fmi2Status r = x->a->SerializeFMUstate(x->c, x->st, buf, x->nbytes);
    if (r == fmi2OK && memcmp(buf, x->bytes, x->nbytes) != 0) r = 99;
    free(buf);
    return r;
}
static fmi2Status c_deserialize(Cell *x) {
    fmi2FMUstate s = NULL;
    return x->a->DeSerializeFMUstate(x->c, x->bytes, x->nbytes, &s);
}
static fmi2Status c_dir_der(Cell *x) {
    fmi2Real dk = 1.0, du = 0.0;
    return x->a->GetDirectionalDerivative(x->c, &x->f->vr_angle, 1, &x->f->vr_pc, 1, &dk, &du);
}
static fmi2Status c_set_in_der(Cell *x) {
    fmi2Integer order = 1;
    fmi2Real v = 0.0;
    return x->a->SetRealInputDerivatives(x->c, &x->f->vr_pc, 1, &order, &v);
}
static fmi2Status c_get_out_der(Cell *x) {
    fmi2Integer order = 1;
    fmi2Real v = 0.0;
    return x->a->GetRealOutputDerivatives(x->c, &x->f->vr_angle, 1, &order, &v);
}
static fmi2Status c_do_step(Cell *x) { return x->a->DoStep(x->c, x->t, H, 1); }
static fmi2Status c_cancel(Cell *x) { return x->a->CancelStep(x->c); }
/* fmi2GetStatus and fmi2GetIntegerStatus: both write an int. */
typedef fmi2Status (*IntStatusFn)(fmi2Component, int, int *);
static fmi2Status int_status(Cell *x, IntStatusFn f, int kind) {
    int v;
    return f(x->c, kind, &v);
}
static fmi2Status c_status(Cell *x) { return int_status(x, x->a->GetStatus, fmi2DoStepStatus); }
static fmi2Status c_real_status(Cell *x) {
    fmi2Real v = -1;
    fmi2Status r = x->a->GetRealStatus(x->c, fmi2LastSuccessfulTime, &v);
    return (r == fmi2OK && fabs(v - x->t) > 1e-12) ? 99 : r;
}
static fmi2Status c_int_status(Cell *x) {
    return int_status(x, x->a->GetIntegerStatus, fmi2DoStepStatus);
}
static fmi2Status c_bool_status(Cell *x) {
    fmi2Boolean v = -1;
    fmi2Status r = x->a->GetBooleanStatus(x->c, fmi2Terminated, &v);
    return (r == fmi2OK && v != 0) ? 99 : r;
}
static fmi2Status c_string_status(Cell *x) {
    fmi2String v;
    return x->a->GetStringStatus(x->c, fmi2PendingStatus, &v);
}
static fmi2Status c_me1(Cell *x) { return x->a->EnterEventMode(x->c); }
static fmi2Status c_me2(Cell *x) {
    fmi2EventInfo ei;
    return x->a->NewDiscreteStates(x->c, &ei);
}
static fmi2Status c_me3(Cell *x) { return x->a->EnterContinuousTimeMode(x->c); }
static fmi2Status c_me4(Cell *x) {
    fmi2Boolean e, t;
    return x->a->CompletedIntegratorStep(x->c, 1, &e, &t);
}
static fmi2Status c_me5(Cell *x) { return x->a->SetTime(x->c, 0.0); }
static fmi2Status c_me6(Cell *x) {
    fmi2Real v[8] = {0};
    return x->a->SetContinuousStates(x->c, v, 1);
}
/* The Model Exchange functions that fill an fmi2Real array of n. */
typedef fmi2Status (*RealOutFn)(fmi2Component, fmi2Real *, size_t);
static fmi2Status real_out(Cell *x, RealOutFn f, size_t n) {
    fmi2Real v[8];
    return f(x->c, v, n);
}
static fmi2Status c_me7(Cell *x) { return real_out(x, x->a->GetDerivatives, 1); }
static fmi2Status c_me8(Cell *x) { return real_out(x, x->a->GetEventIndicators, 0); }
static fmi2Status c_me9(Cell *x) { return real_out(x, x->a->GetContinuousStates, 1); }
static fmi2Status c_me10(Cell *x) { return real_out(x, x->a->GetNominalsOfContinuousStates, 1); }

/* Legal states after the FMI 2.0 Co-Simulation call-sequence table
 * (section 4.2.4), restricted to the states this matrix reaches. */
typedef struct {
    const char *name;
    CallFn fn;
    unsigned legal;
    int expect; /* when legal */
} Call;

static const Call calls[] = {
    {"fmi2SetDebugLogging(all)", c_debug_all, ALL5, E_OK},
    {"fmi2SetDebugLogging(logCalls)", c_debug_one, ALL5, E_OK},
    {"fmi2SetupExperiment", c_setup, B(S_INST), E_OK},
    {"fmi2EnterInitializationMode", c_enter, B(S_INST), E_OK},
    {"fmi2ExitInitializationMode", c_exit, B(S_INIT), E_OK},
    {"fmi2Terminate", c_terminate, B(S_STEP), E_OK},
    {"fmi2Reset", c_reset, ALL5, E_OK},
    {"fmi2GetReal", c_get_real, GETS, E_OK},
    {"fmi2GetInteger", c_get_int, GETS, E_OK},
    {"fmi2GetBoolean(nvr 0)", c_get_bool, GETS, E_OK},
    {"fmi2GetString", c_get_string, GETS, E_OK},
    {"fmi2SetReal(input)", c_set_real, SETS, E_OK},
    {"fmi2SetInteger(nvr 0)", c_set_int, SETS, E_OK},
    {"fmi2SetBoolean(nvr 0)", c_set_bool, SETS, E_OK},
    {"fmi2SetString(nvr 0)", c_set_string, SETS, E_OK},
    {"fmi2GetFMUstate", c_get_state, ALL5, E_OK},
    {"fmi2SetFMUstate", c_set_state, ALL5, E_OK},
    {"fmi2FreeFMUstate", c_free_state, ALL5, E_OK},
    {"fmi2SerializedFMUstateSize", c_state_size, ALL5, E_OK},
    {"fmi2SerializeFMUstate", c_serialize, ALL5, E_OK},
    {"fmi2DeSerializeFMUstate", c_deserialize, ALL5, E_OK},
    {"fmi2GetDirectionalDerivative", c_dir_der, GETS, E_ERROR},
    {"fmi2SetRealInputDerivatives", c_set_in_der, SETS, E_ERROR},
    {"fmi2GetRealOutputDerivatives", c_get_out_der, B(S_STEP) | B(S_TERM) | B(S_ERROR), E_ERROR},
    {"fmi2DoStep", c_do_step, B(S_STEP), E_OK},
    {"fmi2CancelStep", c_cancel, 0, E_ERROR},
    {"fmi2GetStatus", c_status, STAT, E_DISCARD},
    {"fmi2GetRealStatus(lastSuccessfulTime)", c_real_status, STAT, E_OK},
    {"fmi2GetIntegerStatus", c_int_status, STAT, E_DISCARD},
    {"fmi2GetBooleanStatus(terminated)", c_bool_status, STAT, E_OK},
    {"fmi2GetStringStatus", c_string_status, STAT, E_DISCARD},
    {"fmi2EnterEventMode", c_me1, 0, E_ERROR},
    {"fmi2NewDiscreteStates", c_me2, 0, E_ERROR},
    {"fmi2EnterContinuousTimeMode", c_me3, 0, E_ERROR},
    {"fmi2CompletedIntegratorStep", c_me4, 0, E_ERROR},
    {"fmi2SetTime", c_me5, 0, E_ERROR},
    {"fmi2SetContinuousStates", c_me6, 0, E_ERROR},
    {"fmi2GetDerivatives", c_me7, 0, E_ERROR},
    {"fmi2GetEventIndicators", c_me8, 0, E_ERROR},
    {"fmi2GetContinuousStates", c_me9, 0, E_ERROR},
    {"fmi2GetNominalsOfContinuousStates", c_me10, 0, E_ERROR},
};
#define N_CALLS ((int)(sizeof calls / sizeof calls[0]))

/* The clean run every cell must reproduce after fmi2Reset. */
enum { CLEAN_STEPS = 12 };
static double g_clean[CLEAN_STEPS * MAX_VARS];

static int clean_rerun(Cell *x, const char *after) {
    Scenario s = scenario(2);
    double rec[CLEAN_STEPS * MAX_VARS];
    char what[256];
    fmi2Status st = x->a->Reset(x->c);
    CHECK(st == fmi2OK, "fmi2Reset after %s = %d", after, st);
    if (initialize(x->a, x->f, x->c, &s) || run_steps(x->a, x->f, x->c, &s, 0, CLEAN_STEPS, rec)) {
        FAIL("the rerun after %s and fmi2Reset failed", after);
        return -1;
    }
    snprintf(what, sizeof what, "rerun after %s + fmi2Reset vs a clean run", after);
    return same(rec, g_clean, (size_t)CLEAN_STEPS * (size_t)n_outputs(x->f), what);
}

/* A fresh instance with a state taken in `instantiated`, brought to `state`. */
static int cell_open(Cell *x, const Api *a, const Fmu *f, Sink *sink, int state) {
    Scenario s = scenario(0);
    fmi2Status st;
    memset(x, 0, sizeof *x);
    memset(sink, 0, sizeof *sink);
    x->a = a;
    x->f = f;
    x->c = instantiate(a, f, "matrix 100% %s %d", sink, 1);
    CHECK(x->c != NULL, "fmi2Instantiate returned NULL: %s", sink->last_error);
    CHECK(a->GetFMUstate(x->c, &x->st) == fmi2OK && x->st, "fmi2GetFMUstate failed");
    CHECK(a->SerializedFMUstateSize(x->c, x->st, &x->nbytes) == fmi2OK && x->nbytes > 0,
          "fmi2SerializedFMUstateSize failed");
    x->bytes = malloc(x->nbytes);
    CHECK(a->SerializeFMUstate(x->c, x->st, x->bytes, x->nbytes) == fmi2OK,
          "fmi2SerializeFMUstate failed");
    if (state == S_INST) return 0;
    CHECK(a->SetupExperiment(x->c, 0, 0, 0, 0, 0) == fmi2OK, "fmi2SetupExperiment failed");
    CHECK(a->EnterInitializationMode(x->c) == fmi2OK, "fmi2EnterInitializationMode failed");
    if (state == S_INIT) return 0;
    CHECK(a->ExitInitializationMode(x->c) == fmi2OK, "fmi2ExitInitializationMode failed");
    if (run_steps(a, f, x->c, &s, 0, 3, NULL)) return -1;
    x->t = 3 * H;
    if (state == S_STEP) return 0;
    if (state == S_TERM) {
        CHECK(a->Terminate(x->c) == fmi2OK, "fmi2Terminate failed");
        return 0;
    }
    /* error: a step of negative size */
    st = a->DoStep(x->c, x->t, -1.0, 1);
    CHECK(st == fmi2Error, "fmi2DoStep(h = -1) = %d, expected fmi2Error", st);
    st = a->DoStep(x->c, x->t, H, 1);
    CHECK(st == fmi2Error, "fmi2DoStep in state error = %d, expected fmi2Error", st);
    return 0;
}

static void cell_close(Cell *x) {
    if (x->c) x->a->FreeInstance(x->c); /* frees x->st too, if still owned */
    free(x->bytes);
    x->c = NULL;
    x->bytes = NULL;
}

/* Bad arguments in state stepComplete; each must give fmi2Error. */
typedef fmi2Status (*BadFn)(Cell *);
static fmi2Status b_getreal_null_vr(Cell *x) {
    fmi2Real v;
    return x->a->GetReal(x->c, NULL, 1, &v);
}
static fmi2Status b_getreal_null_val(Cell *x) { return x->a->GetReal(x->c, &x->f->vr_angle, 1, NULL); }
static fmi2Status b_getreal_bad_vr(Cell *x) {
    fmi2ValueReference vr[3] = {x->f->vr_angle, 4000000000u, 0};
    fmi2Real v[3];
    return x->a->GetReal(x->c, vr, 2, v);
}
static fmi2Status b_getreal_int_vr(Cell *x) {
    fmi2Real v;
    return x->a->GetReal(x->c, &x->f->vr_state, 1, &v);
}
static fmi2Status b_getint_real_vr(Cell *x) {
    fmi2Integer v;
    return x->a->GetInteger(x->c, &x->f->vr_angle, 1, &v);
}
static fmi2Status b_getstring_null(Cell *x) { return x->a->GetString(x->c, &x->f->vr_table, 1, NULL); }
static fmi2Status b_setreal_nan(Cell *x) {
    fmi2Real v = NAN;
    return x->a->SetReal(x->c, &x->f->vr_pc, 1, &v);
}
static fmi2Status b_setreal_inf(Cell *x) {
    fmi2Real v = -INFINITY;
    return x->a->SetReal(x->c, &x->f->vr_pB, 1, &v);
}
static fmi2Status b_setreal_output(Cell *x) {
    fmi2Real v = 0.1;
    return x->a->SetReal(x->c, &x->f->vr_angle, 1, &v);
}
static fmi2Status b_setreal_fixed(Cell *x) {
    fmi2Real v = 0.05;
    return x->a->SetReal(x->c, &x->f->vr_J, 1, &v);
}
static fmi2Status b_setreal_bad_vr(Cell *x) {
    fmi2ValueReference vr = 123456u;
    fmi2Real v = 1.0;
    return x->a->SetReal(x->c, &vr, 1, &v);
}
static fmi2Status b_setreal_null_val(Cell *x) { return x->a->SetReal(x->c, &x->f->vr_pA, 1, NULL); }
static fmi2Status b_setstring_null(Cell *x) {
    fmi2String v = NULL;
    return x->a->SetString(x->c, &x->f->vr_table, 1, &v);
}
static fmi2Status b_step_zero(Cell *x) { return x->a->DoStep(x->c, x->t, 0.0, 1); }
static fmi2Status b_step_nan(Cell *x) { return x->a->DoStep(x->c, x->t, NAN, 1); }
static fmi2Status b_step_inf(Cell *x) { return x->a->DoStep(x->c, x->t, INFINITY, 1); }
static fmi2Status b_step_wrong_time(Cell *x) { return x->a->DoStep(x->c, x->t + 1.0, H, 1); }
static fmi2Status b_step_nan_time(Cell *x) { return x->a->DoStep(x->c, NAN, H, 1); }
static fmi2Status b_get_state_null(Cell *x) { return x->a->GetFMUstate(x->c, NULL); }
static fmi2Status b_set_state_null(Cell *x) { return x->a->SetFMUstate(x->c, NULL); }
static fmi2Status b_set_state_foreign(Cell *x) {
    static double not_a_state[64];
    return x->a->SetFMUstate(x->c, not_a_state);
}
static fmi2Status b_serialize_small(Cell *x) {
    char buf[8];
    return x->a->SerializeFMUstate(x->c, x->st, buf, sizeof buf);
}
static fmi2Status b_deserialize_garbage(Cell *x) {
    char *g = malloc(x->nbytes);
    fmi2FMUstate s = NULL;
    fmi2Status r;
    memcpy(g, x->bytes, x->nbytes);
    g[0] ^= 0x5a; /* the format's magic */
    r = x->a->DeSerializeFMUstate(x->c, g, x->nbytes, &s);
    free(g);
    return r;
}
static fmi2Status b_deserialize_trailing(Cell *x) {
    char *g = calloc(x->nbytes + 1, 1);
    fmi2FMUstate s = NULL;
    fmi2Status r;
    memcpy(g, x->bytes, x->nbytes);
    r = x->a->DeSerializeFMUstate(x->c, g, x->nbytes + 1, &s);
    free(g);
    return r;
}
static fmi2Status b_deserialize_truncated(Cell *x) {
    fmi2FMUstate s = NULL;
    return x->a->DeSerializeFMUstate(x->c, x->bytes, x->nbytes / 3, &s);
}
static fmi2Status b_deserialize_null(Cell *x) {
    fmi2FMUstate s = NULL;
    return x->a->DeSerializeFMUstate(x->c, NULL, 10, &s);
}
static fmi2Status b_debug_unknown(Cell *x) {
    fmi2String cats[2] = {"logCalls", "no%sSuchCategory"};
    return x->a->SetDebugLogging(x->c, 1, 2, cats);
}
static fmi2Status b_debug_null(Cell *x) {
    fmi2String cats[1] = {NULL};
    return x->a->SetDebugLogging(x->c, 1, 1, cats);
}
static fmi2Status b_status_null(Cell *x) { return x->a->GetRealStatus(x->c, fmi2LastSuccessfulTime, NULL); }
static fmi2Status b_status_kind(Cell *x) {
    fmi2Real v;
    return x->a->GetRealStatus(x->c, 99, &v);
}
static fmi2Status b_setup_again(Cell *x) { return x->a->SetupExperiment(x->c, 1, -1.0, 0, 0, 0); }

static const struct {
    const char *name;
    BadFn fn;
} bad_calls[] = {
    {"fmi2GetReal(vr NULL)", b_getreal_null_vr},
    {"fmi2GetReal(value NULL)", b_getreal_null_val},
    {"fmi2GetReal(vr 4e9)", b_getreal_bad_vr},
    {"fmi2GetReal(Integer variable)", b_getreal_int_vr},
    {"fmi2GetInteger(Real variable)", b_getint_real_vr},
    {"fmi2GetString(value NULL)", b_getstring_null},
    {"fmi2SetReal(NaN)", b_setreal_nan},
    {"fmi2SetReal(-Inf)", b_setreal_inf},
    {"fmi2SetReal(output)", b_setreal_output},
    {"fmi2SetReal(fixed parameter after init)", b_setreal_fixed},
    {"fmi2SetReal(vr 123456)", b_setreal_bad_vr},
    {"fmi2SetReal(value NULL)", b_setreal_null_val},
    {"fmi2SetString(NULL string)", b_setstring_null},
    {"fmi2DoStep(h 0)", b_step_zero},
    {"fmi2DoStep(h NaN)", b_step_nan},
    {"fmi2DoStep(h Inf)", b_step_inf},
    {"fmi2DoStep(t + 1 s)", b_step_wrong_time},
    {"fmi2DoStep(t NaN)", b_step_nan_time},
    {"fmi2GetFMUstate(NULL)", b_get_state_null},
    {"fmi2SetFMUstate(NULL)", b_set_state_null},
    {"fmi2SetFMUstate(foreign pointer)", b_set_state_foreign},
    {"fmi2SerializeFMUstate(8-byte buffer)", b_serialize_small},
    {"fmi2DeSerializeFMUstate(corrupted magic)", b_deserialize_garbage},
    {"fmi2DeSerializeFMUstate(a trailing byte)", b_deserialize_trailing},
    {"fmi2DeSerializeFMUstate(truncated)", b_deserialize_truncated},
    {"fmi2DeSerializeFMUstate(NULL, 10)", b_deserialize_null},
    {"fmi2SetDebugLogging(unknown category)", b_debug_unknown},
    {"fmi2SetDebugLogging(NULL category)", b_debug_null},
    {"fmi2GetRealStatus(value NULL)", b_status_null},
    {"fmi2GetRealStatus(kind 99)", b_status_kind},
    {"fmi2SetupExperiment(tolerance -1) in stepComplete", b_setup_again},
};
#define N_BAD ((int)(sizeof bad_calls / sizeof bad_calls[0]))

/* After a call that returned fmi2Error: logged, in state error, and only
 * getters, FMU state functions, reset and free are accepted. */
static int check_error_state(Cell *x, Sink *sink, long errors_before, const char *what) {
    fmi2Status st;
    fmi2Real v;
    CHECK(sink->n_errors > errors_before, "%s returned fmi2Error without an error log message", what);
    st = x->a->DoStep(x->c, x->t, H, 1);
    CHECK(st == fmi2Error, "after %s, fmi2DoStep = %d (expected fmi2Error: state error)", what, st);
    st = x->a->GetReal(x->c, &x->f->vr_angle, 1, &v);
    CHECK(st == fmi2OK, "after %s, fmi2GetReal = %d (getters stay legal in state error)", what, st);
    return 0;
}

static int mode_matrix(const Api *a, const Fmu *f) {
    int cells = 0, illegal = 0, bad = 0;
    Sink sink;
    Cell x;
    /* the clean run */
    {
        Scenario s = scenario(2);
        if (fresh_run(a, f, &s, CLEAN_STEPS, g_clean, &sink)) return -1;
    }
    for (int state = 0; state < N_STATES; state++) {
        for (int k = 0; k < N_CALLS; k++) {
            const Call *cl = &calls[k];
            int legal = (cl->legal & B(state)) != 0;
            char what[256];
            long errors_before;
            fmi2Status st;
            snprintf(what, sizeof what, "%s in state %s", cl->name, state_names[state]);
            if (cell_open(&x, a, f, &sink, state)) {
                FAIL("setting up %s", what);
                cell_close(&x);
                return -1;
            }
            errors_before = sink.n_errors;
            st = cl->fn(&x);
            cells++;
            if (st < fmi2OK || st > fmi2Fatal) {
                FAIL("%s returned %d (not a status, or a wrong result)", what, st);
                cell_close(&x);
                return -1;
            }
            if (!legal) {
                illegal++;
                if (st != fmi2Error) {
                    FAIL("%s is illegal but returned %d, expected fmi2Error (3)", what, st);
                    cell_close(&x);
                    return -1;
                }
                if (check_error_state(&x, &sink, errors_before, what)) {
                    cell_close(&x);
                    return -1;
                }
            } else {
                int want = cl->expect == E_OK ? fmi2OK : cl->expect == E_DISCARD ? fmi2Discard
                                                                               : fmi2Error;
                if (st != want) {
                    FAIL("%s returned %d, expected %d (last error: %s)", what, st, want,
                         sink.last_error);
                    cell_close(&x);
                    return -1;
                }
            }
            if (clean_rerun(&x, what) || sink_clean(&sink)) {
                cell_close(&x);
                return -1;
            }
            cell_close(&x);
        }
    }
    for (int k = 0; k < N_BAD; k++) {
        char what[256];
        long errors_before;
        fmi2Status st;
        snprintf(what, sizeof what, "%s in state stepComplete", bad_calls[k].name);
        if (cell_open(&x, a, f, &sink, S_STEP)) {
            cell_close(&x);
            return -1;
        }
        errors_before = sink.n_errors;
        st = bad_calls[k].fn(&x);
        bad++;
        if (st != fmi2Error) {
            FAIL("%s returned %d, expected fmi2Error (3)", what, st);
            cell_close(&x);
            return -1;
        }
        if (check_error_state(&x, &sink, errors_before, what) || clean_rerun(&x, what) ||
            sink_clean(&sink)) {
            cell_close(&x);
            return -1;
        }
        cell_close(&x);
    }
    /* NULL component: fmi2Error from every function taking one */
    {
        Cell n = {0};
        n.a = a;
        n.f = f;
        for (int k = 0; k < N_CALLS; k++) {
            fmi2Status st;
            st = calls[k].fn(&n);
            CHECK(st == fmi2Error, "%s(NULL component) = %d, expected fmi2Error", calls[k].name, st);
        }
        a->FreeInstance(NULL);
    }
    /* failing fmi2Instantiate: NULL, with a log line where there is a logger */
    {
        fmi2CallbackFunctions cb = {logger, NULL, NULL, NULL, &sink};
        char bad_guid[128];
        const char *uri_ok = f->uri;
        struct {
            const char *what;
            const char *name;
            int type;
            const char *guid;
            const char *uri;
        } inst_bad[] = {
            {"wrong GUID", "bad 100%", fmi2CoSimulation, "{00000000-0000-0000-0000-000000000000}", uri_ok},
            {"fmi2ModelExchange", "bad 100%", fmi2ModelExchange, f->guid, uri_ok},
            {"fmuType 7", "bad 100%", 7, f->guid, uri_ok},
            {"NULL GUID", "bad 100%", fmi2CoSimulation, NULL, uri_ok},
            {"NULL resource location", "bad 100%", fmi2CoSimulation, f->guid, NULL},
            {"http resource location", "bad 100%", fmi2CoSimulation, f->guid, "http://example.invalid/r"},
            {"missing resource directory", "bad 100%", fmi2CoSimulation, f->guid, "file:///nonexistent%20dir/%25s/"},
            {"NULL instance name", NULL, fmi2CoSimulation, f->guid, uri_ok},
            {"empty instance name", "", fmi2CoSimulation, f->guid, uri_ok},
        };
        snprintf(bad_guid, sizeof bad_guid, "%s", f->guid);
        for (size_t k = 0; k < sizeof inst_bad / sizeof inst_bad[0]; k++) {
            fmi2Component c;
            long before;
            memset(&sink, 0, sizeof sink);
            sink.expect_name = NULL;
            before = sink.n_errors;
            c = a->Instantiate(inst_bad[k].name, inst_bad[k].type, inst_bad[k].guid,
                               inst_bad[k].uri, &cb, 0, 1);
            if (c) a->FreeInstance(c);
            CHECK(c == NULL, "fmi2Instantiate with %s did not return NULL", inst_bad[k].what);
            CHECK(sink.n_errors > before, "fmi2Instantiate with %s: no error logged",
                  inst_bad[k].what);
            if (sink_clean(&sink)) return -1;
            bad++;
        }
        CHECK(a->Instantiate("x", fmi2CoSimulation, f->guid, f->uri, NULL, 0, 0) == NULL,
              "fmi2Instantiate with functions = NULL did not return NULL");
    }
    /* the '%' check saw messages with '%' in them (paths, instance names, format-like
     * category names): the escaping was exercised, not just vacuously true */
    {
        Sink s2 = {0};
        Cell y;
        if (cell_open(&y, a, f, &s2, S_STEP)) {
            cell_close(&y);
            return -1;
        }
        b_debug_unknown(&y);
        cell_close(&y);
        CHECK(s2.n_with_percent > 0, "no log message contained a '%%': the check of the "
              "escaping was not exercised");
        if (sink_clean(&s2)) return -1;
    }
    printf("PASS matrix: %d (function, state) cells (%d illegal -> fmi2Error), %d bad-argument "
           "calls -> fmi2Error, NULL components; each followed by fmi2Reset and a rerun "
           "bit-identical to a clean run\n", cells, illegal, bad);
    return 0;
}

/* ----- full simulation for the memory check --------------------------------------------- */

static int mode_sim(const Fmu *f) {
    enum { N = 4000, K_STATE = 2000, N_AFTER = 500 };
    Api a;
    Sink sink = {0};
    const int no = n_outputs(f);
    Scenario s = scenario(0);
    double *rec = calloc((size_t)N * (size_t)no, sizeof(double));
    double *again = calloc((size_t)N_AFTER * (size_t)no, sizeof(double));
    fmi2Component c;
    fmi2FMUstate st = NULL, st2 = NULL;
    size_t nbytes = 0;
    char *bytes;
    fmi2String table = NULL;
    fmi2Status r;
    double t0 = now_s();
    s.k_step = 1000; /* chamber pressure step at 0.1 s */
    if (api_load(&a, f)) return -1;
    c = instantiate(&a, f, "sim 100%", &sink, 1);
    CHECK(c != NULL, "fmi2Instantiate returned NULL: %s", sink.last_error);
    CHECK(a.SetDebugLogging(c, 0, 0, NULL) == fmi2OK, "fmi2SetDebugLogging(off)");
    if (initialize(&a, f, c, &s)) return -1;
    CHECK(a.GetString(c, &f->vr_table, 1, &table) == fmi2OK && table && strstr(table, ".csv"),
          "pulsation.table is not a table file: %s", table ? table : "NULL");
    if (run_steps(&a, f, c, &s, 0, K_STATE, rec)) return -1;
    /* FMU state at 0.2 s: get, serialize, deserialize into a second state */
    CHECK(a.GetFMUstate(c, &st) == fmi2OK && st, "fmi2GetFMUstate");
    CHECK(a.SerializedFMUstateSize(c, st, &nbytes) == fmi2OK && nbytes > 0,
          "fmi2SerializedFMUstateSize");
    bytes = malloc(nbytes);
    CHECK(a.SerializeFMUstate(c, st, bytes, nbytes) == fmi2OK, "fmi2SerializeFMUstate");
    CHECK(a.DeSerializeFMUstate(c, bytes, nbytes, &st2) == fmi2OK && st2 && st2 != st,
          "fmi2DeSerializeFMUstate");
    if (run_steps(&a, f, c, &s, K_STATE, N - K_STATE, rec + (size_t)K_STATE * no)) return -1;
    /* back to 0.2 s from the state and from its deserialized copy: same outputs */
    CHECK(a.SetFMUstate(c, st) == fmi2OK, "fmi2SetFMUstate");
    if (run_steps(&a, f, c, &s, K_STATE, N_AFTER, again) ||
        same(again, rec + (size_t)K_STATE * no, (size_t)N_AFTER * no, "rerun from fmi2SetFMUstate"))
        return -1;
    CHECK(a.SetFMUstate(c, st2) == fmi2OK, "fmi2SetFMUstate(deserialized)");
    if (run_steps(&a, f, c, &s, K_STATE, N_AFTER, again) ||
        same(again, rec + (size_t)K_STATE * no, (size_t)N_AFTER * no,
             "rerun from the deserialized state"))
        return -1;
    /* the overwrite form of fmi2GetFMUstate, then free one state explicitly */
    CHECK(a.GetFMUstate(c, &st) == fmi2OK, "fmi2GetFMUstate (overwrite)");
    CHECK(a.FreeFMUstate(c, &st) == fmi2OK && st == NULL, "fmi2FreeFMUstate");
    /* the swivel moved: the pressure step did something */
    {
        double a0 = rec[0], a1 = rec[(size_t)(N - 1) * no];
        int ia = -1;
        for (int i = 0; i < f->n_out_real; i++)
            if (f->out_real[i] == f->vr_angle) ia = i;
        CHECK(ia >= 0, "swivel_angle is not an output");
        a0 = rec[ia];
        a1 = rec[(size_t)(N - 1) * no + ia];
        printf("  swivel angle %.3f deg at t = 1e-4 s, %.3f deg at t = 0.4 s\n", a0 * 57.29578,
               a1 * 57.29578);
        CHECK(fabs(a1 - a0) > 1e-3, "the chamber pressure step did not move the swivel");
    }
    CHECK(a.Terminate(c) == fmi2OK, "fmi2Terminate");
    {
        double v[MAX_VARS];
        CHECK(record(&a, f, c, v) == 0, "getters after fmi2Terminate");
    }
    r = a.Reset(c);
    CHECK(r == fmi2OK, "fmi2Reset = %d", r);
    if (initialize(&a, f, c, &s) || run_steps(&a, f, c, &s, 0, 200, again) ||
        same(again, rec, (size_t)200 * no, "run after fmi2Reset vs the first run"))
        return -1;
    CHECK(a.Terminate(c) == fmi2OK, "fmi2Terminate");
    a.FreeInstance(c); /* frees st2 */
    free(bytes);
    free(rec);
    free(again);
    if (sink_clean(&sink)) return -1;
    CHECK(sink.n_errors == 0, "an error was logged: %s", sink.last_error);
    CHECK(dlclose(a.lib) == 0, "dlclose: %s", dlerror());
    {
        /* ROBUST_INJECT=leak|overread: a fault of the driver's own, to show
         * that the memory check catches it */
        const char *inj = getenv("ROBUST_INJECT");
        if (inj && strcmp(inj, "leak") == 0) {
            g_lost = malloc(4096);
            g_lost = NULL;
        } else if (inj && strcmp(inj, "overread") == 0) {
            g_lost = malloc(16);
            printf("  injected over-read: %d\n", g_lost[16]);
            free(g_lost);
        }
    }
    printf("PASS sim: %d steps of %g s with a chamber pressure step, FMU state get/set/"
           "serialize/deserialize, terminate, reset, free, dlclose (%.2f s)\n", N + 2 * N_AFTER + 200,
           H, now_s() - t0);
    return 0;
}

/* ----- values inside serialized FMU states ------------------------------------------------------ */

/* A serialized state whose bytes were changed so that a variable holds a
 * non-finite or out-of-range value must be refused, as fmi2SetReal refuses
 * such a value: otherwise fmi2SetFMUstate hands a NaN to the next getter or
 * simulates a negative inertia. The value is located in the bytes by the
 * bit pattern of the variable's current value (its first occurrence: the
 * variable values come before the integrator state). */
static int mode_statecheck(const Api *a, const Fmu *f) {
    static const struct {
        const char *name;
        const char *value;
        const char *what;
    } cases[] = {
        {"swivel_angle", "nan", "output = NaN"},
        {"swivel.J", "nan", "parameter = NaN"},
        {"swivel.J", "-5", "parameter below its min 1e-7"},
        {"chamber_A.p_measured", "nan", "input = NaN"},
        {"shaft_speed", "1e300", "input above its max"},
    };
    Scenario s = scenario(0);
    Sink sink = {0};
    int bad = 0, n_cases = 0;
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        const Var *v = find_var(f, cases[k].name);
        fmi2Component c;
        fmi2FMUstate st = NULL, st2 = NULL;
        size_t n = 0, pos = 0;
        char *b;
        double cur = 0, x = strcmp(cases[k].value, "nan") == 0 ? NAN : atof(cases[k].value), got = 0;
        fmi2Status r_de, r_set = -1, r_get = -1;
        int found = 0;
        if (!v) continue;
        c = instantiate(a, f, "statecheck", &sink, 0);
        CHECK(c != NULL, "fmi2Instantiate");
        if (initialize(a, f, c, &s) || run_steps(a, f, c, &s, 0, 1200, NULL)) return -1;
        CHECK(a->GetReal(c, &v->vr, 1, &cur) == fmi2OK, "fmi2GetReal(%s)", v->name);
        CHECK(a->GetFMUstate(c, &st) == fmi2OK && a->SerializedFMUstateSize(c, st, &n) == fmi2OK,
              "fmi2GetFMUstate");
        b = malloc(n);
        CHECK(a->SerializeFMUstate(c, st, b, n) == fmi2OK, "fmi2SerializeFMUstate");
        for (size_t i = 0; i + 8 <= n && !found; i++)
            if (memcmp(b + i, &cur, 8) == 0) {
                pos = i;
                found = 1;
            }
        CHECK(found, "%s = %.17g not found in the serialized state", v->name, cur);
        memcpy(b + pos, &x, 8);
        r_de = a->DeSerializeFMUstate(c, b, n, &st2);
        if (r_de == fmi2OK) {
            r_set = a->SetFMUstate(c, st2);
            if (r_set == fmi2OK) r_get = a->GetReal(c, &v->vr, 1, &got);
        }
        n_cases++;
        if (r_de == fmi2Error) {
            printf("  %-22s %-30s fmi2DeSerializeFMUstate = fmi2Error: refused\n", v->name,
                   cases[k].what);
        } else {
            bad++;
            FAIL("%s %s (byte %zu of %zu) accepted: fmi2DeSerializeFMUstate = %d, fmi2SetFMUstate "
                 "= %d, then fmi2GetReal(%s) = %d with value %g", v->name, cases[k].what, pos, n,
                 r_de, r_set, v->name, r_get, got);
        }
        a->FreeInstance(c);
        free(b);
    }
    CHECK(n_cases > 0, "none of the variables is in this FMU");
    if (bad) return -1;
    printf("PASS statecheck: %d serialized states with a non-finite or out-of-range value refused\n",
           n_cases);
    return 0;
}

/* ----- self-test of the driver's checkers ---------------------------------------------------- */

static void call_logger(Sink *s, const char *msg) { logger(s, "self", fmi2OK, "logCalls", msg); }

static int mode_selftest(void) {
    Sink s = {0};
    s.expect_name = "self";
    CHECK(unescaped_percents("100%% done") == 0, "'100%%%% done' is escaped");
    CHECK(unescaped_percents("100% done") == 1, "'100%% done' is not escaped");
    CHECK(unescaped_percents("%%%") == 1, "'%%%%%%' has one lone '%%'");
    CHECK(unescaped_percents("a %s b %d") == 2, "two conversions");
    call_logger(&s, "file:///tmp/a%%20b");
    CHECK(s.n_unescaped == 0 && s.n_with_percent == 1 && strcmp(s.last, "file:///tmp/a%20b") == 0,
          "an escaped message is formatted to '%s'", s.last);
    call_logger(&s, "file:///tmp/a%20b%s");
    CHECK(s.n_unescaped == 1, "an unescaped message is counted");
    call_logger(&s, "%");
    CHECK(s.n_unescaped == 2, "a lone trailing '%%' is counted");
    s.n_unescaped = 0;
    CHECK(sink_clean(&s) == 0, "sink_clean");
    logger(&s, "other name", fmi2OK, "logCalls", "x");
    CHECK(s.n_bad_args == 1, "a wrong instance name is counted");
    printf("PASS selftest: the logger's '%%' check flags lone '%%' and passes '%%%%'\n");
    return 0;
}

/* ----- main ------------------------------------------------------------------------------------ */

int main(int argc, char **argv) {
    Fmu *f;
    Api a;
    int r = -1;
    setvbuf(stdout, NULL, _IOLBF, 0);
    g_verbose = getenv("ROBUST_VERBOSE") != NULL;
    if (argc >= 2) g_mode = argv[1];
    if (argc == 2 && strcmp(argv[1], "selftest") == 0) return mode_selftest() == 0 && !g_failed ? 0 : 1;
    if (argc != 3) {
        fprintf(stderr, "usage: %s many|threads|cycles|reload|matrix|statecheck|sim|selftest FMU_DIR\n",
                argv[0]);
        return 2;
    }
    f = calloc(1, sizeof *f);
    if (fmu_open(f, argv[2]) != 0) {
        free(f);
        return 1;
    }
    g_fmu = f;
    if (strcmp(g_mode, "reload") == 0) {
        r = mode_reload(f);
    } else if (strcmp(g_mode, "sim") == 0) {
        r = mode_sim(f);
    } else {
        if (api_load(&a, f) != 0) {
            free(f);
            return 1;
        }
        if (strcmp(g_mode, "many") == 0)
            r = mode_many(&a, f);
        else if (strcmp(g_mode, "threads") == 0)
            r = mode_threads(&a, f);
        else if (strcmp(g_mode, "cycles") == 0)
            r = mode_cycles(&a, f);
        else if (strcmp(g_mode, "matrix") == 0)
            r = mode_matrix(&a, f);
        else if (strcmp(g_mode, "statecheck") == 0)
            r = mode_statecheck(&a, f);
        else {
            fprintf(stderr, "unknown mode '%s'\n", g_mode);
            return 2;
        }
        dlclose(a.lib);
    }
    free(f);
    if (r != 0 || g_failed) {
        if (!g_failed) printf("FAIL %s\n", g_mode);
        return 1;
    }
    return 0;
}
