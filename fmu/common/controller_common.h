// What every controller FMU of this project shares (RiseController,
// PidController, SmcController): their modelDescriptions have the same nominal
// airframe (m, l, Jx, Jy, Jz, yaw_uses_l), the same reference (reference,
// ref_*, x_d_in, x_d_dot_in), the same measurements (x, xdot), alpha1, h_int
// and the same input limits (limit_u, u_min, u_max), so these functions read
// them from any controller's ModelVariables (anti_windup.h: those with an integral). Include after model_api.h.
#ifndef CONTROLLER_COMMON_H
#define CONTROLLER_COMMON_H

#include <math.h>
#include <stdio.h>

#include "quadrotor.h"

static inline Airframe ctrlAirframe(const ModelVariables *p) {
    const Airframe a = { p->m, p->l, p->Jx, p->Jy, p->Jz, p->yaw_uses_l };
    return a;
}

static inline Reference39 ctrlReference39(const ModelVariables *p) {
    const Reference39 r = { p->ref_offset, p->ref_rate, p->ref_amp, p->ref_omega, p->ref_phase };
    return r;
}

// x_d and x_d_dot at t: Eq. (39) from the ref_* parameters, or the inputs (reference = 1).
static inline void ctrlReference(const ModelVariables *p, double t, double xd[N_DOF], double xdDot[N_DOF]) {
    int i;
    if (p->reference == 1) {
        for (i = 0; i < N_DOF; i++) {
            xd[i] = p->x_d_in[i];
            xdDot[i] = p->x_d_dot_in[i];
        }
    } else {
        const Reference39 r = ctrlReference39(p);
        quadReference(&r, t, xd, xdDot);
    }
}

// e1 and e2 = e1dot + alpha1 e1 against the reference at t, from the held
// measurements (alpha1 = 0 gives e1dot).
static inline void ctrlErrors(const ModelVariables *p, double t, const double alpha1[N_DOF],
                              double e1[N_DOF], double e2[N_DOF]) {
    double xd[N_DOF], xdDot[N_DOF];
    ctrlReference(p, t, xd, xdDot);
    quadErrors(p->x, p->xdot, xd, xdDot, alpha1, e1, e2);
}

// The diagonal of the nominal g_o(x) at the measured attitude.
static inline void ctrlNominalGain(const ModelVariables *p, double go[N_DOF]) {
    const Airframe a = ctrlAirframe(p);
    quadInputGain(&a, p->x[PHI], p->x[THETA], go);
}

static inline double ctrlClamp(const ModelVariables *p, int i, double u) {
    if (!p->limit_u) return u;
    return u < p->u_min[i] ? p->u_min[i] : u > p->u_max[i] ? p->u_max[i] : u;
}

static inline int ctrlPositive(const Logger *log, const char *name, double value, const char *unit) {
    if (value > 0) return 1;
    logError(log, "Parameter %s = %g %s is not allowed: it must be > 0.", name, value, unit);
    return 0;
}

static inline int ctrlNonNegative(const Logger *log, const char *name, double value, const char *unit) {
    if (value >= 0) return 1;
    logError(log, "Parameter %s = %g %s is not allowed: it must be >= 0.", name, value, unit);
    return 0;
}

// Element i (0-based) of array `base` is > 0 (or >= 0 when zeroAllowed).
static inline int ctrlElementAtLeast(const Logger *log, const char *base, int i, double value, const char *unit,
                                     int zeroAllowed) {
    char name[48];    // room for any int: -Wformat-truncation at -O1 counts it
    snprintf(name, sizeof name, "%s[%d]", base, i + 1);
    return zeroAllowed ? ctrlNonNegative(log, name, value, unit) : ctrlPositive(log, name, value, unit);
}

// u_min <= u_max per channel (used when limit_u).
static inline int ctrlCheckLimits(const ModelVariables *p, const Logger *log) {
    int ok = 1, i;
    for (i = 0; i < N_DOF; i++) {
        if (!(p->u_min[i] <= p->u_max[i])) {
            logError(log, "Parameters u_min[%d] = %g N and u_max[%d] = %g N are not allowed: u_min must be <= u_max.",
                     i + 1, p->u_min[i], i + 1, p->u_max[i]);
            ok = 0;
        }
    }
    return ok;
}

// The nominal airframe and the internal step.
static inline int ctrlCheckAirframe(const ModelVariables *p, const Logger *log) {
    int ok = 1;
    ok &= ctrlPositive(log, "m", p->m, "kg");
    ok &= ctrlPositive(log, "l", p->l, "m");
    ok &= ctrlPositive(log, "Jx", p->Jx, "kg m2");
    ok &= ctrlPositive(log, "Jy", p->Jy, "kg m2");
    ok &= ctrlPositive(log, "Jz", p->Jz, "kg m2");
    ok &= checkPeriod(log, "h_int", p->h_int);
    return ok;
}

// SPEC Assumption 1 on the measured attitude: g_o(x) is singular at |phi| or |theta| = pi/2.
static inline fmi2Status ctrlCheckAttitude(const ModelVariables *p, const Logger *log) {
    const double phi = p->x[PHI], theta = p->x[THETA];
    if (fabs(phi) < PI / 2 && fabs(theta) < PI / 2) return fmi2OK;
    logError(log, "Input %s = %g rad violates Assumption 1 (|phi|, |theta| < pi/2): g_o(x) is singular there.",
             fabs(phi) < PI / 2 ? "x[3] (theta)" : "x[2] (phi)", fabs(phi) < PI / 2 ? theta : phi);
    return fmi2Error;
}

#endif
