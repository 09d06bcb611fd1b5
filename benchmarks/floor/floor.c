// The floor of the closed loop's own arithmetic: the paper's plant and
// RiseController stepped exactly as through the FMUs (same model sources,
// same internal steps, same exchange order, every output and local recorded
// each step), but without the FMI layer: no state machine, argument checks,
// value-reference lookups or logging. It reads the configuration of
// closed_loop_bench.c (benchmarks/bench_floor.py writes it) and makes that
// program's loop with direct calls.
//
//   floor CONFIG [RECORD]   -> "seconds <wall time of the stepping loop>"; RECORD: the rows as float64
#define _POSIX_C_SOURCE 200809L
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "floor_model.h"

#define MAX_VRS 128

// The models' sentences (model_api.h); the floor has no importer to hand them to.
typedef struct Logger Logger;
void logError(const Logger *log, const char *fmt, ...);
void logDiscard(const Logger *log, const char *fmt, ...);
int checkPeriod(const Logger *log, const char *name, double value);

static void vsay(const char *fmt, va_list args) {
    vfprintf(stderr, fmt, args);
    fputc('\n', stderr);
}

void logError(const Logger *log, const char *fmt, ...) {
    va_list args;
    (void)log;
    va_start(args, fmt);
    vsay(fmt, args);
    va_end(args);
}

void logDiscard(const Logger *log, const char *fmt, ...) {
    va_list args;
    (void)log;
    va_start(args, fmt);
    vsay(fmt, args);
    va_end(args);
}

int checkPeriod(const Logger *log, const char *name, double value) {
    if (value >= 1e-9) return 1;
    logError(log, "Parameter %s = %g s is not allowed: it must be >= 1e-9 s.", name, value);
    return 0;
}

typedef struct {
    FloorInstance *plant, *controller;
    double *pOut[8], *cIn[8], *pU[4], *pRec[MAX_VRS], *cRec[MAX_VRS];
    unsigned cInVr[8], pUVr[4];
    size_t pN, cN;
} Loop;

static double *realAt(void *address, int isInteger) {
    if (!address || isInteger) { fprintf(stderr, "floor: a recorded or exchanged vr is not a Real\n"); exit(3); }
    return (double *)address;
}

static void readVrs(FILE *in, unsigned *vr, size_t n) {
    size_t i;
    for (i = 0; i < n; i++) if (fscanf(in, "%u", &vr[i]) != 1) exit(3);
}

// The paper's exchange at t (x, xdot -> controller -> u -> plant) and the row of every recorded value.
static int exchange(const Loop *s, double *row) {
    size_t i;
    if (!plant_values(s->plant)) return 0;
    for (i = 0; i < 8; i++) { *s->cIn[i] = *s->pOut[i]; controller_written(s->controller, s->cInVr[i]); }
    if (!controller_values(s->controller)) return 0;
    for (i = 0; i < 4; i++) { *s->pU[i] = *s->cRec[i]; plant_written(s->plant, s->pUVr[i]); }
    if (!plant_values(s->plant)) return 0;
    for (i = 0; i < s->pN; i++) row[1 + i] = *s->pRec[i];
    for (i = 0; i < s->cN; i++) row[1 + s->pN + i] = *s->cRec[i];
    return 1;
}

// The stepping loop of closed_loop_bench.c with direct calls (callgrind collects this function).
long floorLoop(const Loop *s, long n, double h, double *record);
long floorLoop(const Loop *s, long n, double h, double *record) {
    const size_t width = 1 + s->pN + s->cN;
    long k;
    for (k = 0; k <= n; k++) {
        const double t = (double)k * h;
        double *row = record + (size_t)k * width;
        row[0] = t;
        if (!exchange(s, row)) return k;
        if (k == n) break;
        if (!plant_doStep(s->plant, t, h) || !controller_doStep(s->controller, t, h)) return k + 1;
    }
    return n + 1;
}

static void setParameters(FILE *in, Loop *s) {
    char key[32];
    unsigned vr;
    double value;
    int isInteger;
    while (fscanf(in, "%31s %u %lf", key, &vr, &value) == 3) {
        FloorInstance *m = key[0] == 'p' ? s->plant : s->controller;
        void *address = key[0] == 'p' ? plant_address(m, vr, &isInteger) : controller_address(m, vr, &isInteger);
        if (!address) exit(3);
        if (isInteger) *(int *)address = (int)value;
        else *(double *)address = value;
        if (key[0] == 'p') plant_written(m, vr);
        else controller_written(m, vr);
    }
}

static void bind(Loop *s, FILE *in) {
    unsigned pOut[8], cIn[8], pU[4], pRec[MAX_VRS], cRec[MAX_VRS];
    size_t i;
    int isInteger;
    readVrs(in, pOut, 8); readVrs(in, cIn, 8); readVrs(in, pU, 4); readVrs(in, pRec, s->pN); readVrs(in, cRec, s->cN);
    for (i = 0; i < 8; i++) {
        s->pOut[i] = realAt(plant_address(s->plant, pOut[i], &isInteger), isInteger);
        s->cIn[i] = realAt(controller_address(s->controller, cIn[i], &isInteger), isInteger);
        s->cInVr[i] = cIn[i];
    }
    for (i = 0; i < 4; i++) {
        s->pU[i] = realAt(plant_address(s->plant, pU[i], &isInteger), isInteger);
        s->pUVr[i] = pU[i];
    }
    for (i = 0; i < s->pN; i++) s->pRec[i] = realAt(plant_address(s->plant, pRec[i], &isInteger), isInteger);
    for (i = 0; i < s->cN; i++) s->cRec[i] = realAt(controller_address(s->controller, cRec[i], &isInteger), isInteger);
}

int main(int argc, char **argv) {
    Loop s;
    char skip[4096];
    long n, rows;
    double h, *record;
    size_t i, width;
    struct timespec t0, t1;
    FILE *in = argc > 1 ? fopen(argv[1], "r") : NULL;
    if (!in) { fprintf(stderr, "usage: floor CONFIG [RECORD]\n"); return 2; }
    for (i = 0; i < 4; i++) if (fscanf(in, "%4095s", skip) != 1) return 3;   // the FMUs' paths and GUIDs
    if (fscanf(in, "%ld %lf %zu %zu", &n, &h, &s.pN, &s.cN) != 4 || s.pN > MAX_VRS || s.cN > MAX_VRS || s.cN < 4)
        return 3;
    s.plant = plant_new(0.0);
    s.controller = controller_new(0.0);
    if (!s.plant || !s.controller) return 4;
    bind(&s, in);
    setParameters(in, &s);
    fclose(in);
    // The initial exchange in initialization mode, then both leave it (cosim's order).
    if (!plant_values(s.plant)) return 5;
    for (i = 0; i < 8; i++) { *s.cIn[i] = *s.pOut[i]; controller_written(s.controller, s.cInVr[i]); }
    if (!plant_exitInitialization(s.plant) || !controller_exitInitialization(s.controller)) return 5;
    width = 1 + s.pN + s.cN;
    record = malloc(sizeof(double) * width * (size_t)(n + 1));
    if (!record) return 4;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    rows = floorLoop(&s, n, h, record);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    printf("seconds %.6f\nrows %ld\n", (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec), rows);
    if (argc > 2) {
        FILE *out = fopen(argv[2], "wb");
        if (!out || fwrite(record, sizeof(double) * width, (size_t)rows, out) != (size_t)rows) return 6;
        fclose(out);
    }
    free(record);
    plant_free(s.plant);
    controller_free(s.controller);
    return rows == n + 1 ? 0 : 1;
}
