// The physical limit of the call path: the paper's closed loop written
// directly in C over the two FMU shared libraries (dlopen), no Python at all.
// benchmarks/bench_master.py writes the configuration (paths, GUIDs, value
// references, parameters) and compiles and runs this program.
//
//   closed_loop_bench CONFIG [RECORD]  -> prints "seconds <wall time of the stepping loop>"; RECORD: the rows as float64
#define _POSIX_C_SOURCE 200809L
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fmi2Functions.h"

typedef struct {
    void *lib;
    fmi2Component c;
    fmi2GetRealTYPE *getReal;
    fmi2SetRealTYPE *setReal;
    fmi2SetIntegerTYPE *setInteger;
    fmi2DoStepTYPE *doStep;
} Fmu;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    (void)env; (void)category;
    fprintf(stderr, "%s [%d]: %s\n", name, (int)status, message);
}

static void *symbol(void *lib, const char *name) {
    void *p = dlsym(lib, name);
    if (!p) { fprintf(stderr, "missing %s\n", name); exit(2); }
    return p;
}

static const fmi2CallbackFunctions CALLBACKS = { logger, calloc, free, NULL, NULL };

static void load(Fmu *f, const char *path, const char *guid, const char *name) {
    fmi2InstantiateTYPE *instantiate;
    f->lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!f->lib) { fprintf(stderr, "%s\n", dlerror()); exit(2); }
    instantiate = (fmi2InstantiateTYPE *)symbol(f->lib, "fmi2Instantiate");
    f->getReal = (fmi2GetRealTYPE *)symbol(f->lib, "fmi2GetReal");
    f->setReal = (fmi2SetRealTYPE *)symbol(f->lib, "fmi2SetReal");
    f->setInteger = (fmi2SetIntegerTYPE *)symbol(f->lib, "fmi2SetInteger");
    f->doStep = (fmi2DoStepTYPE *)symbol(f->lib, "fmi2DoStep");
    f->c = instantiate(name, fmi2CoSimulation, guid, "", &CALLBACKS, fmi2False, fmi2False);
    if (!f->c) exit(2);
    ((fmi2SetupExperimentTYPE *)symbol(f->lib, "fmi2SetupExperiment"))(f->c, fmi2False, 0, 0, fmi2False, 0);
    ((fmi2EnterInitializationModeTYPE *)symbol(f->lib, "fmi2EnterInitializationMode"))(f->c);
}

typedef struct {
    unsigned pOut[8], cIn[8], pU[4], pRec[64], cRec[64];
    size_t pN, cN;
} Vrs;

// The stepping loop, every call through FMI (callgrind collects this function; floor/floor.c has its twin).
int fmuLoop(const Fmu *p, const Fmu *c, const Vrs *v, long n, double h, double *record);
int fmuLoop(const Fmu *p, const Fmu *c, const Vrs *v, long n, double h, double *record) {
    const size_t width = 1 + v->pN + v->cN;
    double pBuf[64], cBuf[64];
    size_t k;
    for (k = 0; k <= (size_t)n; k++) {
        const double t = (double)k * h;
        int s = p->getReal(p->c, v->pOut, 8, pBuf) | c->setReal(c->c, v->cIn, 8, pBuf);
        s |= c->getReal(c->c, v->cRec, v->cN, cBuf) | p->setReal(p->c, v->pU, 4, cBuf) | p->getReal(p->c, v->pRec, v->pN, pBuf);
        record[k * width] = t;
        memcpy(record + k * width + 1, pBuf, v->pN * sizeof(double));
        memcpy(record + k * width + 1 + v->pN, cBuf, v->cN * sizeof(double));
        if (s > 1) return 1;
        if (k == (size_t)n) break;
        if (p->doStep(p->c, t, h, fmi2True) > 1 || c->doStep(c->c, t, h, fmi2True) > 1) return 1;
    }
    return 0;
}

static void readVrs(FILE *in, unsigned *vr, size_t n) {
    size_t i;
    for (i = 0; i < n; i++) if (fscanf(in, "%u", &vr[i]) != 1) exit(3);
}

int main(int argc, char **argv) {
    Fmu p, c;
    char path[4096], guid[128], key[32];
    Vrs vrs;
    unsigned vr;
    size_t width;
    long n;
    double h, value, pBuf[64], *record;
    struct timespec t0, t1;
    FILE *in = argc > 1 ? fopen(argv[1], "r") : NULL;
    if (!in) { fprintf(stderr, "usage: closed_loop_bench CONFIG\n"); return 2; }
    if (fscanf(in, "%4095s %127s", path, guid) != 2) return 3;
    load(&p, path, guid, "plant");
    if (fscanf(in, "%4095s %127s", path, guid) != 2) return 3;
    load(&c, path, guid, "controller");
    if (fscanf(in, "%ld %lf %zu %zu", &n, &h, &vrs.pN, &vrs.cN) != 4 || vrs.pN > 64 || vrs.cN > 64) return 3;
    readVrs(in, vrs.pOut, 8); readVrs(in, vrs.cIn, 8); readVrs(in, vrs.pU, 4);
    readVrs(in, vrs.pRec, vrs.pN); readVrs(in, vrs.cRec, vrs.cN);
    while (fscanf(in, "%31s %u %lf", key, &vr, &value) == 3) {
        if (strcmp(key, "preal") == 0) p.setReal(p.c, &vr, 1, &value);
        else if (strcmp(key, "pint") == 0) { fmi2Integer i = (fmi2Integer)value; p.setInteger(p.c, &vr, 1, &i); }
        else if (strcmp(key, "creal") == 0) c.setReal(c.c, &vr, 1, &value);
    }
    p.getReal(p.c, vrs.pOut, 8, pBuf);
    c.setReal(c.c, vrs.cIn, 8, pBuf);
    ((fmi2ExitInitializationModeTYPE *)symbol(p.lib, "fmi2ExitInitializationMode"))(p.c);
    ((fmi2ExitInitializationModeTYPE *)symbol(c.lib, "fmi2ExitInitializationMode"))(c.c);
    width = 1 + vrs.pN + vrs.cN;
    record = malloc(sizeof(double) * width * (size_t)(n + 1));
    if (!record) return 4;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    if (fmuLoop(&p, &c, &vrs, n, h, record) != 0) return 5;
    clock_gettime(CLOCK_MONOTONIC, &t1);
    printf("seconds %.6f\nchecksum %.17g\n", (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec),
           record[n * (long)width + 1]);
    if (argc > 2) {
        FILE *out = fopen(argv[2], "wb");
        if (!out || fwrite(record, sizeof(double) * width, (size_t)(n + 1), out) != (size_t)(n + 1)) return 6;
        fclose(out);
    }
    free(record);
    return 0;
}
