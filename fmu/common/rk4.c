#include "rk4.h"

void rk4Step(DerivativeFunction f, const void *ctx, double t, double h, double *x, int n) {
    double k1[RK4_MAX_STATES], k2[RK4_MAX_STATES], k3[RK4_MAX_STATES], k4[RK4_MAX_STATES];
    double xs[RK4_MAX_STATES];
    int i;

    f(ctx, t, x, k1);
    for (i = 0; i < n; i++) xs[i] = x[i] + 0.5 * h * k1[i];
    f(ctx, t + 0.5 * h, xs, k2);
    for (i = 0; i < n; i++) xs[i] = x[i] + 0.5 * h * k2[i];
    f(ctx, t + 0.5 * h, xs, k3);
    for (i = 0; i < n; i++) xs[i] = x[i] + h * k3[i];
    f(ctx, t + h, xs, k4);
    for (i = 0; i < n; i++) x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}
