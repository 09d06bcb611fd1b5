// The master's stepping loop in C, over the FMUs' own fmi2 function pointers.
// fmpy loads, instantiates and parameterises the FMUs; cosim/master.py hands
// this loop the components, the function pointers and its preallocated
// buffers, and it makes exactly the calls of the Python reference loop
// (Loop.run in master.py), in the same order with the same arguments, so
// that both paths give bit-identical trajectories.
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

typedef int (*GetRealFunction)(void *, const unsigned *, size_t, double *);
typedef int (*SetRealFunction)(void *, const unsigned *, size_t, const double *);
typedef int (*DoStepFunction)(void *, double, double, int);

typedef struct {
    void *plant, *controller;
    GetRealFunction plantGet, controllerGet;
    SetRealFunction plantSet, controllerSet;
    DoStepFunction plantStep, controllerStep;
    const unsigned *plantOutputVr;      // 8: x, xdot
    const unsigned *controllerInputVr;  // 8: x, xdot
    const unsigned *plantInputVr;       // 4: u
    const unsigned *plantVr;            // plantN: outputs first
    const unsigned *controllerVr;       // controllerN: u first
    size_t plantN, controllerN;
    double *plantBuffer, *controllerBuffer;
} LoopSpec;

enum { WHO_NONE = 0, WHO_EXCHANGE = 1, WHO_PLANT = 2, WHO_CONTROLLER = 3 };

static void copyRow(double *row, double t, const LoopSpec *s) {
    size_t i;
    row[0] = t;
    for (i = 0; i < s->plantN; i++) row[1 + i] = s->plantBuffer[i];
    for (i = 0; i < s->controllerN; i++) row[1 + s->plantN + i] = s->controllerBuffer[i];
}

// One exchange at t_k: fills the buffers, returns the OR of the statuses.
static int exchange(const LoopSpec *s, int jacobi) {
    int status;
    if (jacobi) {
        status = s->plantGet(s->plant, s->plantOutputVr, 8, s->plantBuffer)
               | s->controllerGet(s->controller, s->controllerVr, s->controllerN, s->controllerBuffer);
        status |= s->plantSet(s->plant, s->plantInputVr, 4, s->controllerBuffer)
               | s->controllerSet(s->controller, s->controllerInputVr, 8, s->plantBuffer);
    } else {
        status = s->plantGet(s->plant, s->plantOutputVr, 8, s->plantBuffer)
               | s->controllerSet(s->controller, s->controllerInputVr, 8, s->plantBuffer);
        status |= s->controllerGet(s->controller, s->controllerVr, s->controllerN, s->controllerBuffer)
               | s->plantSet(s->plant, s->plantInputVr, 4, s->controllerBuffer);
    }
    return status | s->plantGet(s->plant, s->plantVr, s->plantN, s->plantBuffer);
}

// Communication points kBegin <= k < kEnd of a run of n steps (row n has no
// doStep after it). Returns the number of rows written so far (k of the last
// row + 1); *status and *who tell why it stopped early.
__attribute__((visibility("default")))
long cosimLoop(const LoopSpec *s, double t0, double h, long n, long kBegin, long kEnd, int jacobi,
               double *record, int *status, int *who);

long cosimLoop(const LoopSpec *s, double t0, double h, long n, long kBegin, long kEnd, int jacobi,
               double *record, int *status, int *who) {
    const size_t width = 1 + s->plantN + s->controllerN;
    long k;
    *status = 0;
    *who = WHO_NONE;
    for (k = kBegin; k < kEnd && k <= n; k++) {
        const double t = t0 + (double)k * h;
        int st;
        if (exchange(s, jacobi) > 1) {
            *status = 3;
            *who = WHO_EXCHANGE;
            return k;
        }
        copyRow(record + (size_t)k * width, t, s);
        if (k == n) return n + 1;
        st = s->plantStep(s->plant, t, h, 1);
        if (st > 1) {
            *status = st;
            *who = WHO_PLANT;
            return k + 1;
        }
        st = s->controllerStep(s->controller, t, h, 1);
        if (st > 1) {
            *status = st;
            *who = WHO_CONTROLLER;
            return k + 1;
        }
    }
    return k;
}

// The importer's logger for cosim's FMU instances. fmi2CallbackLogger is
// variadic, which ctypes cannot receive, and fmpy's own formatting proxy keeps
// one Python logger per process, so messages of several importers' instances
// would mix. This one formats the message and hands it to the sink stored in
// the instance's own componentEnvironment: no state outside the instance.
typedef void (*LogSink)(void *environment, const char *instance, int status, const char *category,
                        const char *message);

typedef struct {
    LogSink sink;
} LogEnvironment;

__attribute__((visibility("default")))
void cosimLogger(void *environment, const char *instance, int status, const char *category, const char *format, ...);

void cosimLogger(void *environment, const char *instance, int status, const char *category, const char *format, ...) {
    char message[2048];
    va_list args;
    const LogEnvironment *env = (const LogEnvironment *)environment;
    if (!env || !env->sink) return;
    va_start(args, format);
    vsnprintf(message, sizeof message, format ? format : "", args);
    va_end(args);
    env->sink(environment, instance ? instance : "", status, category ? category : "", message);
}
