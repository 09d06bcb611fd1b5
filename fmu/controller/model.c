// RiseController: the RISE law of Eq. (16) in the integral form of Remark 4,
// which needs only x, xdot, x_d and x_d_dot (SPEC section 2):
//   v(t) = v(0) - (k1+1)(e2(t) - e2(0)) - integral_0^t ((k1+1) alpha2 e2 + beta sgn(e2)) dtau
//   u(t) = g_o(x(t))^-1 v(t)
// Discretisation: the integral advances once per internal step h (at most
// h_int, a doStep of any length is split) by the left rectangle rule with the
// inputs sampled at the step's start: I += h ((k1+1) alpha2 e2 + beta sgn(e2)).
// That is exactly what a sampled controller with a zero-order hold computes,
// it is exact for the sgn term while e2 keeps its sign over the step, and it
// converges to the continuous law at first order in h.
#include <math.h>
#include <stdio.h>

#include "model_api.h"

#define PI 3.14159265358979323846

static void reference(const ModelVariables *p, double t, double xd[N_DOF], double xdDot[N_DOF]) {
    int i;
    for (i = 0; i < N_DOF; i++) {
        if (p->reference == 1) {
            xd[i] = p->x_d_in[i];
            xdDot[i] = p->x_d_dot_in[i];
        } else {
            const double arg = p->ref_omega[i] * t + p->ref_phase[i];
            xd[i] = p->ref_offset[i] + p->ref_rate[i] * t;
            xdDot[i] = p->ref_rate[i];
            // The trigonometry is most of a step's cost; the paper's z reference has none.
            if (p->ref_amp[i] != 0) {
                xd[i] += p->ref_amp[i] * sin(arg);
                xdDot[i] += p->ref_amp[i] * p->ref_omega[i] * cos(arg);
            }
        }
    }
}

// e1 = x - x_d and e2 = e1dot + alpha1 e1 from the held measurements (Eqs. (5)-(6)).
static void errors(const ModelVariables *p, const double xd[N_DOF], const double xdDot[N_DOF],
                   double e1[N_DOF], double e2[N_DOF]) {
    int i;
    for (i = 0; i < N_DOF; i++) {
        e1[i] = p->x[i] - xd[i];
        e2[i] = p->xdot[i] - xdDot[i] + p->alpha1[i] * e1[i];
    }
}

// The errors against the reference at t.
static void filteredError(const ModelVariables *p, double t, double e1[N_DOF], double e2[N_DOF]) {
    double xd[N_DOF], xdDot[N_DOF];
    reference(p, t, xd, xdDot);
    errors(p, xd, xdDot, e1, e2);
}

static double sgn(double a) { return (a > 0) - (a < 0); }

static int positive(const Logger *log, const char *name, double value, const char *unit) {
    if (value > 0) return 1;
    logError(log, "Parameter %s = %g %s is not allowed: it must be > 0.", name, value, unit);
    return 0;
}

fmi2Status modelCheckParameters(const ModelData *md, const Logger *log) {
    const ModelVariables *p = &md->var;
    char name[48];    // room for any two ints: -Wformat-truncation at -O1 counts them
    int ok = 1, i;
    ok &= positive(log, "m", p->m, "kg");
    ok &= positive(log, "l", p->l, "m");
    ok &= positive(log, "Jx", p->Jx, "kg m2");
    ok &= positive(log, "Jy", p->Jy, "kg m2");
    ok &= positive(log, "Jz", p->Jz, "kg m2");
    ok &= positive(log, "h_int", p->h_int, "s");
    for (i = 0; i < N_DOF; i++) {
        snprintf(name, sizeof name, "k1[%d]", i + 1);
        ok &= positive(log, name, p->k1[i], "1/s");
        snprintf(name, sizeof name, "alpha1[%d]", i + 1);
        ok &= positive(log, name, p->alpha1[i], "1/s");
        snprintf(name, sizeof name, "alpha2[%d]", i + 1);
        ok &= positive(log, name, p->alpha2[i], "1/s");
        if (!(p->beta[i] >= 0)) {
            logError(log, "Parameter beta[%d] = %g is not allowed: it must be >= 0.", i + 1, p->beta[i]);
            ok = 0;
        }
    }
    return ok ? fmi2OK : fmi2Error;
}

void modelInitialize(ModelData *md) {
    double e1[N_DOF];
    int i;
    filteredError(&md->var, md->time, e1, md->state.e2_0);
    for (i = 0; i < N_DOF; i++) md->state.I[i] = 0.0;
}

fmi2Status modelCalculateValues(ModelData *md, const Logger *log) {
    ModelVariables *p = &md->var;
    const double phi = p->x[1], theta = p->x[2];
    const double yawArm = p->yaw_uses_l ? p->l : 1.0;
    double go[N_DOF];
    int i;
    reference(p, md->time, p->x_d, p->x_d_dot);
    errors(p, p->x_d, p->x_d_dot, p->e1, p->e2);
    if (!(fabs(phi) < PI / 2 && fabs(theta) < PI / 2)) {
        logError(log, "Input %s = %g rad violates Assumption 1 (|phi|, |theta| < pi/2): g_o(x) is singular there.",
                 fabs(phi) < PI / 2 ? "x[3] (theta)" : "x[2] (phi)", fabs(phi) < PI / 2 ? theta : phi);
        return fmi2Error;
    }
    go[0] = cos(theta) * cos(phi) / p->m;
    go[1] = p->l / p->Jx;
    go[2] = p->l / p->Jy;
    go[3] = yawArm / p->Jz;
    for (i = 0; i < N_DOF; i++) {
        p->v[i] = p->v0[i] - (p->k1[i] + 1.0) * (p->e2[i] - md->state.e2_0[i]) - md->state.I[i];
        p->u[i] = p->v[i] / go[i];
    }
    return fmi2OK;
}

fmi2Status modelStep(ModelData *md, double h, const Logger *log) {
    const ModelVariables *p = &md->var;
    double e1[N_DOF], e2[N_DOF];
    int i;
    (void)log;
    filteredError(p, md->time, e1, e2);
    for (i = 0; i < N_DOF; i++) {
        md->state.I[i] += h * ((p->k1[i] + 1.0) * p->alpha2[i] * e2[i] + p->beta[i] * sgn(e2[i]));
    }
    return fmi2OK;
}

double modelInternalStep(const ModelData *md) { return md->var.h_int; }

double modelNextEventTime(const ModelData *md) {
    (void)md;
    return INFINITY;
}
