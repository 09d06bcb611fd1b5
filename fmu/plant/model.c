// QuadrotorPlant: xddot = f(x, xdot) + g_o(x) Delta_g u + d(t), SPEC section 1
// (Ton and MacKunis, CDC 2012, Eqs. (1), (3), (4), (10)).
#include <math.h>
#include <stdio.h>

#include "model_api.h"
#include "noise.h"
#include "rk4.h"

#define PI 3.14159265358979323846
#define NOISE_STREAM_DISTURBANCE 0u

static const char *const CHANNEL[N_DOF] = { "z", "phi", "theta", "psi" };

// What the right-hand side needs beyond the state over one internal step.
typedef struct {
    const ModelVariables *p;
    double noise[N_DOF];    // the held Gaussian sample of this step
} StepContext;

static int noiseOn(const ModelVariables *p) {
    int i;
    for (i = 0; i < N_DOF; i++) if (p->sigma_d[i] > 0) return 1;
    return 0;
}

// Index of the noise sample held at time t; the tolerance puts a time that is a
// multiple of T_d up to rounding on the sample that starts there.
static int64_t noiseIndex(const ModelVariables *p, double t) {
    return (int64_t)floor(t / p->T_d + 1e-9);
}

static void heldNoise(const ModelVariables *p, double t, double noise[N_DOF]) {
    int i;
    const int64_t k = noiseIndex(p, t);
    for (i = 0; i < N_DOF; i++) {
        noise[i] = p->sigma_d[i] > 0
            ? p->sigma_d[i] * gaussianSample((uint64_t)(int64_t)p->seed, NOISE_STREAM_DISTURBANCE, (uint32_t)i, (uint64_t)k)
            : 0.0;
    }
}

static double sinusoids(const ModelVariables *p, int i, double t) {
    double sum = 0.0;
    int j;
    for (j = 0; j < 2; j++) {
        if (p->sin_amp[i][j] != 0) sum += p->sin_amp[i][j] * sin(2.0 * PI * p->sin_freq[i][j] * t + p->sin_phase[i][j]);
    }
    return sum;
}

static void disturbance(const StepContext *ctx, double t, double d[N_DOF]) {
    int i;
    for (i = 0; i < N_DOF; i++) d[i] = ctx->noise[i] + sinusoids(ctx->p, i, t);
}

// Accelerations of Eq. (1) at state X with the inputs u held.
static void accelerations(const ModelVariables *p, const double X[N_STATES], const double d[N_DOF], double a[N_DOF]) {
    const double phi = X[1], theta = X[2];
    const double phidot = X[5], thetadot = X[6], psidot = X[7];
    const double yawArm = p->yaw_uses_l ? p->l : 1.0;
    a[0] = -p->g_grav + cos(theta) * cos(phi) / p->m * p->b[0] * p->u[0] + d[0];
    a[1] = thetadot * psidot * (p->Jy - p->Jz) / p->Jx + p->l / p->Jx * p->b[1] * p->u[1] + d[1];
    a[2] = phidot * psidot * (p->Jz - p->Jx) / p->Jy + p->l / p->Jy * p->b[2] * p->u[2] + d[2];
    a[3] = thetadot * phidot * (p->Jx - p->Jy) / p->Jz + yawArm / p->Jz * p->b[3] * p->u[3] + d[3];
}

static void derivatives(const void *context, double t, const double *X, double *dX) {
    const StepContext *ctx = (const StepContext *)context;
    double d[N_DOF];
    int i;
    disturbance(ctx, t, d);
    for (i = 0; i < N_DOF; i++) dX[i] = X[N_DOF + i];
    accelerations(ctx->p, X, d, dX + N_DOF);
}

static int positive(const Logger *log, const char *name, double value, const char *unit) {
    if (value > 0) return 1;
    logError(log, "Parameter %s = %g %s is not physical: it must be > 0.", name, value, unit);
    return 0;
}

static int nonNegative(const Logger *log, const char *name, double value, const char *unit) {
    if (value >= 0) return 1;
    logError(log, "Parameter %s = %g %s is not allowed: it must be >= 0.", name, value, unit);
    return 0;
}

fmi2Status modelCheckParameters(const ModelData *md, const Logger *log) {
    const ModelVariables *p = &md->var;
    char name[48];    // room for any two ints: -Wformat-truncation at -O1 counts them
    int ok = 1, i, j;
    ok &= positive(log, "m", p->m, "kg");
    ok &= positive(log, "l", p->l, "m");
    ok &= positive(log, "Jx", p->Jx, "kg m2");
    ok &= positive(log, "Jy", p->Jy, "kg m2");
    ok &= positive(log, "Jz", p->Jz, "kg m2");
    ok &= positive(log, "g_grav", p->g_grav, "m/s2");
    ok &= positive(log, "h_int", p->h_int, "s");
    ok &= positive(log, "T_d", p->T_d, "s");
    for (i = 0; i < N_DOF; i++) {
        snprintf(name, sizeof name, "b[%d]", i + 1);
        ok &= positive(log, name, p->b[i], "");
        snprintf(name, sizeof name, "sigma_d[%d]", i + 1);
        ok &= nonNegative(log, name, p->sigma_d[i], i == 0 ? "m/s2" : "rad/s2");
        for (j = 0; j < 2; j++) {
            snprintf(name, sizeof name, "sin_freq[%d,%d]", i + 1, j + 1);
            ok &= nonNegative(log, name, p->sin_freq[i][j], "Hz");
        }
    }
    for (i = 1; i <= 2; i++) {
        if (!(fabs(p->x0[i]) < PI / 2)) {
            logError(log, "Parameter x0[%d] = %g rad violates Assumption 1: |%s(0)| must be < pi/2.", i + 1, p->x0[i], CHANNEL[i]);
            ok = 0;
        }
    }
    return ok ? fmi2OK : fmi2Error;
}

void modelInitialize(ModelData *md) {
    int i;
    for (i = 0; i < N_DOF; i++) {
        md->state.X[i] = md->var.x0[i];
        md->state.X[N_DOF + i] = md->var.xdot0[i];
    }
}

fmi2Status modelCalculateValues(ModelData *md, const Logger *log) {
    ModelVariables *p = &md->var;
    StepContext ctx;
    int i;
    (void)log;
    ctx.p = p;
    heldNoise(p, md->time, ctx.noise);
    disturbance(&ctx, md->time, p->d);
    accelerations(p, md->state.X, p->d, p->xddot);
    for (i = 0; i < N_DOF; i++) {
        p->x[i] = md->state.X[i];
        p->xdot[i] = md->state.X[N_DOF + i];
    }
    return fmi2OK;
}

fmi2Status modelStep(ModelData *md, double h, const Logger *log) {
    StepContext ctx;
    double X[N_STATES];
    int i;
    ctx.p = &md->var;
    heldNoise(&md->var, md->time, ctx.noise);
    for (i = 0; i < N_STATES; i++) X[i] = md->state.X[i];
    rk4Step(derivatives, &ctx, md->time, h, X, N_STATES);
    // SPEC Assumption 1: past |phi| or |theta| = pi/2 the model is not the paper's any more.
    for (i = 1; i <= 2; i++) {
        if (!(fabs(X[i]) < PI / 2)) {
            logDiscard(log, "Assumption 1 violated: |%s| reached pi/2 at t = %.6f s (%s = %.6f rad); "
                       "the plant stops at t = %.6f s, its last valid state.",
                       CHANNEL[i], md->time + h, CHANNEL[i], X[i], md->time);
            return fmi2Discard;
        }
    }
    for (i = 0; i < N_STATES; i++) md->state.X[i] = X[i];
    return fmi2OK;
}

double modelInternalStep(const ModelData *md) { return md->var.h_int; }

double modelNextEventTime(const ModelData *md) {
    if (!noiseOn(&md->var)) return INFINITY;
    return (double)(noiseIndex(&md->var, md->time) + 1) * md->var.T_d;
}
