// RiseController: the RISE law of Eq. (16) in the integral form of Remark 4,
// which needs only x, xdot, x_d and x_d_dot (SPEC section 2):
//   v(t) = v(0) - (k1+1)(e2(t) - e2(0)) - integral_0^t ((k1+1) alpha2 e2 + beta sgn(e2)) dtau
//   u(t) = g_o(x(t))^-1 v(t)
// Discretisation: the integral advances once per internal step h (at most
// h_int, a doStep of any length is split) by the left rectangle rule with the
// inputs sampled at the step's start: I += h ((k1+1) alpha2 e2 + beta sgn(e2)).
// That is exactly what a sampled controller with a zero-order hold computes,
// and it is exact for the sgn term while e2 keeps its sign over the step.
// x and xdot are held over the whole doStep (they are inputs), so splitting it
// into steps of h_int refines only the reference's part: the discrete law
// converges to the continuous one as the communication step goes to 0.
//
// Beyond the paper (off by default): limit_u clamps u to [u_min, u_max] per
// channel, and anti_windup keeps the integral I from running on while a
// channel is clamped, in the v domain (v = g_o u, I enters v with a minus):
//   1, conditional integration: channel i's I is frozen over a step that
//      starts with u_i above u_max and an integrand q_i < 0 (which would raise
//      v further), or below u_min and q_i > 0;
//   2, back-calculation: I += h (q + k_aw (v - g_o u_clamped)), which bleeds
//      the excess of v over its clamped value at rate k_aw.
#include <math.h>
#include <stdio.h>

#include "model_api.h"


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

// The input limits and the anti-windup (beyond the paper).
static int checkLimits(const ModelVariables *p, const Logger *log) {
    int ok = 1, i;
    if (p->anti_windup < 0 || p->anti_windup > 2) {
        logError(log, "Parameter anti_windup = %d is not allowed: it must be in 0..2 "
                 "(0 none, 1 conditional integration, 2 back-calculation).", (int)p->anti_windup);
        ok = 0;
    }
    if (!(p->k_aw >= 0)) {
        logError(log, "Parameter k_aw = %g 1/s is not allowed: it must be >= 0.", p->k_aw);
        ok = 0;
    }
    for (i = 0; i < N_DOF; i++) {
        if (!(p->u_min[i] <= p->u_max[i])) {
            logError(log, "Parameters u_min[%d] = %g N and u_max[%d] = %g N are not allowed: u_min must be <= u_max.",
                     i + 1, p->u_min[i], i + 1, p->u_max[i]);
            ok = 0;
        }
    }
    return ok;
}

fmi2Status modelCheckParameters(const ModelData *md, const Logger *log) {
    const ModelVariables *p = &md->var;
    char name[48];    // room for any two ints: -Wformat-truncation at -O1 counts them
    int ok = 1, i;
    ok &= checkLimits(p, log);
    ok &= positive(log, "m", p->m, "kg");
    ok &= positive(log, "l", p->l, "m");
    ok &= positive(log, "Jx", p->Jx, "kg m2");
    ok &= positive(log, "Jy", p->Jy, "kg m2");
    ok &= positive(log, "Jz", p->Jz, "kg m2");
    ok &= checkPeriod(log, "h_int", p->h_int);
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

// e2(0) comes from the inputs set before fmi2ExitInitializationMode. An
// importer may also set them only after it (legal FMI): then e2(0) stays
// pending and is taken from the first inputs it sets, when u is first
// evaluated after them, at the latest at the first doStep (see
// pendingInitialError); until then u = v(0).
void modelInitialize(ModelData *md) {
    double e1[N_DOF];
    int i;
    filteredError(&md->var, md->time, e1, md->state.e2_0);
    md->state.e2_0_pending = !md->inputsSet;
    for (i = 0; i < N_DOF; i++) md->state.I[i] = 0.0;
}

// While e2(0) is pending it follows the inputs; it is fixed at a step, or at
// an evaluation once an input has been set. Inputs whose e2 overflows are an
// error that leaves it as it was.
static fmi2Status pendingInitialError(ModelData *md, int stepping, const Logger *log) {
    double e1[N_DOF], e2_0[N_DOF];
    int i;
    if (!md->state.e2_0_pending) return fmi2OK;
    filteredError(&md->var, md->time, e1, e2_0);
    for (i = 0; i < N_DOF; i++) {
        if (!isfinite(e2_0[i])) {
            logError(log, "The inputs give e2(0)[%d] = %g, which is not finite: they overflow e2 = xdot - x_d_dot "
                     "+ alpha1 (x - x_d).", i + 1, e2_0[i]);
            return fmi2Error;
        }
    }
    for (i = 0; i < N_DOF; i++) md->state.e2_0[i] = e2_0[i];
    if (stepping || md->inputsSet) md->state.e2_0_pending = 0;
    return fmi2OK;
}

// The diagonal of the nominal g_o(x) of Eq. (4) at the measured attitude.
static void nominalGain(const ModelVariables *p, double go[N_DOF]) {
    const double phi = p->x[1], theta = p->x[2];
    go[0] = cos(theta) * cos(phi) / p->m;
    go[1] = p->l / p->Jx;
    go[2] = p->l / p->Jy;
    go[3] = (p->yaw_uses_l ? p->l : 1.0) / p->Jz;
}

// v of the integral form for channel i with filtered error e2.
static double lawV(const ModelData *md, int i, double e2) {
    const ModelVariables *p = &md->var;
    return p->v0[i] - (p->k1[i] + 1.0) * (e2 - md->state.e2_0[i]) - md->state.I[i];
}

static double clampInput(const ModelVariables *p, int i, double u) {
    if (!p->limit_u) return u;
    return u < p->u_min[i] ? p->u_min[i] : u > p->u_max[i] ? p->u_max[i] : u;
}

fmi2Status modelCalculateValues(ModelData *md, const Logger *log) {
    ModelVariables *p = &md->var;
    const double phi = p->x[1], theta = p->x[2];
    double go[N_DOF];
    int i;
    if (pendingInitialError(md, 0, log) != fmi2OK) return fmi2Error;
    reference(p, md->time, p->x_d, p->x_d_dot);
    errors(p, p->x_d, p->x_d_dot, p->e1, p->e2);
    if (!(fabs(phi) < PI / 2 && fabs(theta) < PI / 2)) {
        logError(log, "Input %s = %g rad violates Assumption 1 (|phi|, |theta| < pi/2): g_o(x) is singular there.",
                 fabs(phi) < PI / 2 ? "x[3] (theta)" : "x[2] (phi)", fabs(phi) < PI / 2 ? theta : phi);
        return fmi2Error;
    }
    nominalGain(p, go);
    for (i = 0; i < N_DOF; i++) {
        p->v[i] = lawV(md, i, p->e2[i]);
        p->u_unsat[i] = p->v[i] / go[i];
        p->u[i] = clampInput(p, i, p->u_unsat[i]);
    }
    return fmi2OK;
}

// The integrand q plus the anti-windup's correction for channel i, with v at the step's start.
static double integrand(const ModelData *md, int i, double e2, const double go[N_DOF]) {
    const ModelVariables *p = &md->var;
    const double q = (p->k1[i] + 1.0) * p->alpha2[i] * e2 + p->beta[i] * sgn(e2);
    double v, u;
    if (!p->limit_u || p->anti_windup == 0) return q;
    v = lawV(md, i, e2);
    u = v / go[i];
    if (p->anti_windup == 1) {
        const int pushesOut = (u > p->u_max[i] && q < 0) || (u < p->u_min[i] && q > 0);
        return pushesOut ? 0.0 : q;
    }
    return q + p->k_aw * (v - go[i] * clampInput(p, i, u));
}

fmi2Status modelStep(ModelData *md, double h, const Logger *log) {
    const ModelVariables *p = &md->var;
    double e1[N_DOF], e2[N_DOF], go[N_DOF] = { 1.0, 1.0, 1.0, 1.0 };
    int i;
    if (pendingInitialError(md, 1, log) != fmi2OK) return fmi2Error;
    filteredError(p, md->time, e1, e2);
    // The paper's law needs no g_o here: its cosines are a step's cost.
    if (p->limit_u) nominalGain(p, go);
    for (i = 0; i < N_DOF; i++) md->state.I[i] += h * integrand(md, i, e2[i], go);
    return fmi2OK;
}

fmi2Status modelCheckState(const ModelData *md, const Logger *log) {
    int i;
    if (md->state.e2_0_pending != 0 && md->state.e2_0_pending != 1) {
        logError(log, "The controller's flag e2_0_pending = %d is not 0 or 1.", md->state.e2_0_pending);
        return fmi2Error;
    }
    for (i = 0; i < N_DOF; i++) {
        if (!isfinite(md->state.I[i]) || !isfinite(md->state.e2_0[i])) {
            logError(log, "The controller's integral I[%d] = %g or e2(0)[%d] = %g is not finite.",
                     i + 1, md->state.I[i], i + 1, md->state.e2_0[i]);
            return fmi2Error;
        }
    }
    return fmi2OK;
}

double modelInternalStep(const ModelData *md) { return md->var.h_int; }

double modelNextEventTime(const ModelData *md) {
    (void)md;
    return INFINITY;
}

double modelEventCount(const ModelData *md, double t0, double t1) {
    (void)md; (void)t0; (void)t1;
    return 0.0;
}
