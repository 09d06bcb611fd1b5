// A small FMI 2.0 Co-Simulation importer for Windows: it loads each FMU's
// binaries/win64 DLL with LoadLibrary/GetProcAddress, as a Windows tool does,
// and runs a fixed-step loop that a plan file describes (tools/wine_importer.py
// writes it from a scenario). It makes the calls of cosim's master
// (cosim/master.py) in the same order with the same arguments, so that under
// Wine its trajectory can be compared bit for bit with the linux64 run.
//
//     fmi2_importer.exe PLAN OUT.csv
//
// The plan is one directive per line; every real is its IEEE-754 bit pattern
// in 16 hex digits, so that no decimal conversion of either C runtime can
// change a value on the way in:
//
//     fmu NAME MODEL_IDENTIFIER GUID UNZIPDIR         (UNZIPDIR: the rest of the line)
//     time START STOP STEP STEPS
//     real|integer|boolean FMU VR VALUE               (a parameter, set in initialisation mode)
//     initial FMU VR FMU VR                           (copied once, in initialisation mode)
//     connect FMU VR FMU VR                           (copied at each communication point, in order)
//     record FMU VR COLUMN                            (read after the exchange, one CSV column)
//     input FMU VR                                    (an input signal: one more column of the rows)
//     row TIME VALUE...                               (the input signals at TIME, linear between rows)
//
// The inputs are set in initialisation mode at START and, at each
// communication point, after the row is written and before the doSteps (as
// fmpy's simulate_fmu and tools/cross_check.py apply an _in.csv).
//
// OUT.csv has "time" and the recorded columns, one row per communication
// point, printed with 17 significant digits by mingw-w64's own printf (exact
// to the bit). Exit status 0 when the run ends well, 1 when an FMU refuses a
// call (its message on stderr, the rows before it kept), 2 for a bad plan.
#define __USE_MINGW_ANSI_STDIO 1
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#define WIN32_LEAN_AND_MEAN
#include <windows.h>

#include "fmi2Functions.h"

enum { MAX_FMUS = 8, MAX_LINKS = 256, MAX_VALUES = 1024, MAX_RECORDED = 512, MAX_INPUTS = 64, MAX_ROWS = 4096,
       LINE = 4096 };

typedef struct {
    char name[64], identifier[128], guid[128], unzipdir[LINE];
    HMODULE library;
    fmi2Component component;
    fmi2InstantiateTYPE *instantiate;
    fmi2FreeInstanceTYPE *freeInstance;
    fmi2SetupExperimentTYPE *setupExperiment;
    fmi2EnterInitializationModeTYPE *enterInitializationMode;
    fmi2ExitInitializationModeTYPE *exitInitializationMode;
    fmi2TerminateTYPE *terminate;
    fmi2GetRealTYPE *getReal;
    fmi2SetRealTYPE *setReal;
    fmi2SetIntegerTYPE *setInteger;
    fmi2SetBooleanTYPE *setBoolean;
    fmi2DoStepTYPE *doStep;
} Fmu;

typedef struct {
    int from, to;
    fmi2ValueReference fromVr, toVr;
} Link;

typedef struct {
    char type;   // 'r', 'i', 'b'
    int fmu;
    fmi2ValueReference vr;
    double real;
    int integer;
} Value;

typedef struct {
    int fmu;
    fmi2ValueReference vr;
    char column[128];
} Recorded;

typedef struct {
    Fmu fmus[MAX_FMUS];
    Link initial[MAX_LINKS], connect[MAX_LINKS];
    Value values[MAX_VALUES];
    Recorded recorded[MAX_RECORDED];
    Recorded inputs[MAX_INPUTS];
    double rows[MAX_ROWS][MAX_INPUTS + 1];   // time, then one value per input
    int nFmus, nInitial, nConnect, nValues, nRecorded, nInputs, nRows;
    double start, stop, step;
    long steps;
} Plan;

// ---------------------------------------------------------------- the plan

static int badPlan(const char *path, int line, const char *what) {
    fprintf(stderr, "%s:%d: %s\n", path, line, what);
    return 0;
}

static int parseReal(const char *hex, double *value) {
    char *end;
    uint64_t bits = strtoull(hex, &end, 16);
    if (strlen(hex) != 16 || *end != '\0') return 0;
    memcpy(value, &bits, sizeof *value);
    return 1;
}

static int validFmu(const Plan *plan, int k) {
    return k >= 0 && k < plan->nFmus;
}

static int parseLink(const Plan *plan, const char *rest, Link *link) {
    unsigned a, b;
    if (sscanf(rest, "%d %u %d %u", &link->from, &a, &link->to, &b) != 4) return 0;
    link->fromVr = a;
    link->toVr = b;
    return validFmu(plan, link->from) && validFmu(plan, link->to);
}

static int parseFmu(Plan *plan, const char *rest) {
    Fmu *f;
    int used = 0;
    if (plan->nFmus == MAX_FMUS) return 0;
    f = &plan->fmus[plan->nFmus];
    memset(f, 0, sizeof *f);
    if (sscanf(rest, "%63s %127s %127s %n", f->name, f->identifier, f->guid, &used) != 3 || !rest[used]) return 0;
    strncpy(f->unzipdir, rest + used, sizeof f->unzipdir - 1);
    f->unzipdir[strcspn(f->unzipdir, "\r\n")] = '\0';
    plan->nFmus++;
    return 1;
}

static int parseTime(Plan *plan, const char *rest) {
    char a[32], b[32], c[32];
    return sscanf(rest, "%31s %31s %31s %ld", a, b, c, &plan->steps) == 4 && parseReal(a, &plan->start)
        && parseReal(b, &plan->stop) && parseReal(c, &plan->step) && plan->steps > 0;
}

static int parseValue(Plan *plan, char type, const char *rest) {
    Value *v;
    unsigned vr;
    char text[32];
    if (plan->nValues == MAX_VALUES) return 0;
    v = &plan->values[plan->nValues];
    v->type = type;
    if (sscanf(rest, "%d %u %31s", &v->fmu, &vr, text) != 3 || !validFmu(plan, v->fmu)) return 0;
    v->vr = vr;
    if (type == 'r' && !parseReal(text, &v->real)) return 0;
    if (type != 'r') v->integer = atoi(text);
    plan->nValues++;
    return 1;
}

static int parseRecorded(Plan *plan, const char *rest) {
    Recorded *r;
    unsigned vr;
    if (plan->nRecorded == MAX_RECORDED) return 0;
    r = &plan->recorded[plan->nRecorded];
    if (sscanf(rest, "%d %u %127s", &r->fmu, &vr, r->column) != 3 || !validFmu(plan, r->fmu)) return 0;
    r->vr = vr;
    plan->nRecorded++;
    return 1;
}

static int parseInput(Plan *plan, const char *rest) {
    Recorded *r;
    unsigned vr;
    if (plan->nInputs == MAX_INPUTS || plan->nRows > 0) return 0;   // inputs are declared before the rows
    r = &plan->inputs[plan->nInputs];
    if (sscanf(rest, "%d %u", &r->fmu, &vr) != 2 || !validFmu(plan, r->fmu)) return 0;
    r->vr = vr;
    plan->nInputs++;
    return 1;
}

static int parseRow(Plan *plan, const char *rest) {
    double *row;
    char text[32];
    int i, used = 0;
    if (plan->nRows == MAX_ROWS) return 0;
    row = plan->rows[plan->nRows];
    for (i = 0; i <= plan->nInputs; i++) {
        if (sscanf(rest, "%31s %n", text, &used) != 1 || !parseReal(text, &row[i])) return 0;
        rest += used;
    }
    if (*rest || (plan->nRows > 0 && !(row[0] > plan->rows[plan->nRows - 1][0]))) return 0;   // times increase
    plan->nRows++;
    return 1;
}

static int parseDirective(Plan *plan, const char *word, const char *rest) {
    if (!strcmp(word, "fmu")) return parseFmu(plan, rest);
    if (!strcmp(word, "time")) return parseTime(plan, rest);
    if (!strcmp(word, "real")) return parseValue(plan, 'r', rest);
    if (!strcmp(word, "integer")) return parseValue(plan, 'i', rest);
    if (!strcmp(word, "boolean")) return parseValue(plan, 'b', rest);
    if (!strcmp(word, "record")) return parseRecorded(plan, rest);
    if (!strcmp(word, "input")) return parseInput(plan, rest);
    if (!strcmp(word, "row")) return parseRow(plan, rest);
    if (!strcmp(word, "initial"))
        return plan->nInitial < MAX_LINKS && parseLink(plan, rest, &plan->initial[plan->nInitial++]);
    if (!strcmp(word, "connect"))
        return plan->nConnect < MAX_LINKS && parseLink(plan, rest, &plan->connect[plan->nConnect++]);
    return 0;
}

static int readPlan(const char *path, Plan *plan) {
    char line[LINE], word[16];
    int number = 0, used = 0, ok = 1;
    FILE *file = fopen(path, "r");
    if (!file) return badPlan(path, 0, "cannot be opened");
    while (ok && fgets(line, sizeof line, file)) {
        number++;
        if (line[0] == '#' || line[strspn(line, " \t\r\n")] == '\0') continue;
        if (sscanf(line, "%15s %n", word, &used) != 1 || !parseDirective(plan, word, line + used))
            ok = badPlan(path, number, "not a valid directive (see fmi2_importer.c)");
    }
    fclose(file);
    if (ok && (plan->nFmus == 0 || plan->steps == 0)) ok = badPlan(path, number, "needs fmu and time directives");
    if (ok && plan->nInputs > 0 && plan->nRows == 0) ok = badPlan(path, number, "declares inputs but gives no row");
    return ok;
}

// ---------------------------------------------------------------- the FMUs

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    va_list args;
    (void)env;
    fprintf(stderr, "[%d] %s (%s): ", (int)status, instance ? instance : "", category ? category : "");
    va_start(args, message);
    vfprintf(stderr, message ? message : "", args);
    va_end(args);
    fputc('\n', stderr);
}

// GetProcAddress returns a FARPROC; its bits are copied into the typed
// pointer at slot (function pointers are all one size on win64).
static int bindSymbol(Fmu *f, void *slot, const char *name) {
    FARPROC p = GetProcAddress(f->library, name);
    if (!p) {
        fprintf(stderr, "%s: the DLL does not export %s\n", f->name, name);
        return 0;
    }
    memcpy(slot, &p, sizeof p);
    return 1;
}

static int load(Fmu *f) {
    char path[LINE + 256];
    snprintf(path, sizeof path, "%s\\binaries\\win64\\%s.dll", f->unzipdir, f->identifier);
    f->library = LoadLibraryA(path);
    if (!f->library) {
        fprintf(stderr, "%s: LoadLibrary(%s) failed with error %lu\n", f->name, path, GetLastError());
        return 0;
    }
    return bindSymbol(f, &f->instantiate, "fmi2Instantiate") && bindSymbol(f, &f->freeInstance, "fmi2FreeInstance")
        && bindSymbol(f, &f->setupExperiment, "fmi2SetupExperiment")
        && bindSymbol(f, &f->enterInitializationMode, "fmi2EnterInitializationMode")
        && bindSymbol(f, &f->exitInitializationMode, "fmi2ExitInitializationMode")
        && bindSymbol(f, &f->terminate, "fmi2Terminate") && bindSymbol(f, &f->getReal, "fmi2GetReal")
        && bindSymbol(f, &f->setReal, "fmi2SetReal") && bindSymbol(f, &f->setInteger, "fmi2SetInteger")
        && bindSymbol(f, &f->setBoolean, "fmi2SetBoolean") && bindSymbol(f, &f->doStep, "fmi2DoStep");
}

static int instantiate(Fmu *f, const fmi2CallbackFunctions *callbacks) {
    char uri[LINE + 64];
    size_t i;
    snprintf(uri, sizeof uri, "file:///%s/resources", f->unzipdir);
    for (i = 0; uri[i]; i++) {
        if (uri[i] == '\\') uri[i] = '/';
    }
    f->component = f->instantiate(f->name, fmi2CoSimulation, f->guid, uri, callbacks, fmi2False, fmi2False);
    if (!f->component) fprintf(stderr, "%s: fmi2Instantiate failed\n", f->name);
    return f->component != NULL;
}

static int ok(const Fmu *f, const char *function, fmi2Status status) {
    if (status > fmi2Warning) fprintf(stderr, "%s: %s returned status %d\n", f->name, function, (int)status);
    return status <= fmi2Warning;
}

static int setValue(Plan *plan, const Value *v) {
    Fmu *f = &plan->fmus[v->fmu];
    fmi2Integer integer = v->integer;
    fmi2Boolean boolean = v->integer ? fmi2True : fmi2False;
    if (v->type == 'r') return ok(f, "fmi2SetReal", f->setReal(f->component, &v->vr, 1, &v->real));
    if (v->type == 'i') return ok(f, "fmi2SetInteger", f->setInteger(f->component, &v->vr, 1, &integer));
    return ok(f, "fmi2SetBoolean", f->setBoolean(f->component, &v->vr, 1, &boolean));
}

static int copy(Plan *plan, const Link *links, int n) {
    int i;
    for (i = 0; i < n; i++) {
        Fmu *from = &plan->fmus[links[i].from], *to = &plan->fmus[links[i].to];
        fmi2Real value;
        if (!ok(from, "fmi2GetReal", from->getReal(from->component, &links[i].fromVr, 1, &value))
            || !ok(to, "fmi2SetReal", to->setReal(to->component, &links[i].toVr, 1, &value)))
            return 0;
    }
    return 1;
}

// Input j at time t: linear between the rows around t, the first or last row
// outside them (numpy's interp, which tools/cross_check.py uses).
static double inputAt(const Plan *plan, int j, double t) {
    int i = 0;
    if (t <= plan->rows[0][0]) return plan->rows[0][j + 1];
    if (t >= plan->rows[plan->nRows - 1][0]) return plan->rows[plan->nRows - 1][j + 1];
    while (plan->rows[i + 1][0] <= t) i++;
    {
        const double *a = plan->rows[i], *b = plan->rows[i + 1];
        const double slope = (b[j + 1] - a[j + 1]) / (b[0] - a[0]);
        return slope * (t - a[0]) + a[j + 1];
    }
}

static int applyInputs(Plan *plan, double t) {
    int j;
    for (j = 0; j < plan->nInputs; j++) {
        Fmu *f = &plan->fmus[plan->inputs[j].fmu];
        const fmi2Real value = inputAt(plan, j, t);
        if (!ok(f, "fmi2SetReal", f->setReal(f->component, &plan->inputs[j].vr, 1, &value))) return 0;
    }
    return 1;
}

// cosim's Simulator.prepare: each FMU set up and parameterised in turn, the
// initial exchange, then each leaves initialisation mode.
static int initialize(Plan *plan) {
    int k, i;
    for (k = 0; k < plan->nFmus; k++) {
        Fmu *f = &plan->fmus[k];
        if (!ok(f, "fmi2SetupExperiment", f->setupExperiment(f->component, fmi2False, 0.0, plan->start, fmi2True,
                                                              plan->stop))
            || !ok(f, "fmi2EnterInitializationMode", f->enterInitializationMode(f->component)))
            return 0;
        for (i = 0; i < plan->nValues; i++) {
            if (plan->values[i].fmu == k && !setValue(plan, &plan->values[i])) return 0;
        }
    }
    if (!applyInputs(plan, plan->start) || !copy(plan, plan->initial, plan->nInitial)) return 0;
    for (k = 0; k < plan->nFmus; k++) {
        Fmu *f = &plan->fmus[k];
        if (!ok(f, "fmi2ExitInitializationMode", f->exitInitializationMode(f->component))) return 0;
    }
    return 1;
}

// ---------------------------------------------------------------- the loop

static int writeRow(Plan *plan, FILE *out, double t) {
    int i;
    fprintf(out, "%.17g", t);
    for (i = 0; i < plan->nRecorded; i++) {
        Fmu *f = &plan->fmus[plan->recorded[i].fmu];
        fmi2Real value;
        if (!ok(f, "fmi2GetReal", f->getReal(f->component, &plan->recorded[i].vr, 1, &value))) return 0;
        fprintf(out, ",%.17g", value);
    }
    fputc('\n', out);
    return 1;
}

static int run(Plan *plan, FILE *out) {
    long k;
    int i;
    fprintf(out, "\"time\"");
    for (i = 0; i < plan->nRecorded; i++) fprintf(out, ",\"%s\"", plan->recorded[i].column);
    fputc('\n', out);
    for (k = 0; k <= plan->steps; k++) {
        const double t = plan->start + (double)k * plan->step;
        if (!copy(plan, plan->connect, plan->nConnect) || !writeRow(plan, out, t)) return 0;
        if (k == plan->steps) break;
        if (!applyInputs(plan, t)) return 0;
        for (i = 0; i < plan->nFmus; i++) {
            Fmu *f = &plan->fmus[i];
            if (!ok(f, "fmi2DoStep", f->doStep(f->component, t, plan->step, fmi2True))) return 0;
        }
    }
    return 1;
}

static int terminateAll(Plan *plan) {
    int k, good = 1;
    for (k = 0; k < plan->nFmus; k++) {
        Fmu *f = &plan->fmus[k];
        if (f->component) {
            good = ok(f, "fmi2Terminate", f->terminate(f->component)) && good;
            f->freeInstance(f->component);
        }
        if (f->library) FreeLibrary(f->library);
    }
    return good;
}

static int runPlan(Plan *plan, const char *outPath) {
    const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    FILE *out = fopen(outPath, "w");
    int k, good = 1;
    if (!out) {
        fprintf(stderr, "%s: cannot be written\n", outPath);
        return 2;
    }
    for (k = 0; k < plan->nFmus && good; k++) good = load(&plan->fmus[k]) && instantiate(&plan->fmus[k], &callbacks);
    good = good && initialize(plan) && run(plan, out);
    good = terminateAll(plan) && good;
    fclose(out);
    return good ? 0 : 1;
}

int main(int argc, char **argv) {
    Plan *plan;
    int status;
    if (argc != 3) {
        fprintf(stderr, "usage: fmi2_importer.exe PLAN OUT.csv\n");
        return 2;
    }
    plan = calloc(1, sizeof *plan);
    if (!plan) return 2;
    status = readPlan(argv[1], plan) ? runPlan(plan, argv[2]) : 2;
    free(plan);
    return status;
}
