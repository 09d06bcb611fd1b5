// Classical fourth-order Runge-Kutta step for the models' continuous states.
#ifndef RK4_H
#define RK4_H

#define RK4_MAX_STATES 16

// dx = f(t, x) for a model; ctx is the model's own (constant) data.
typedef void (*DerivativeFunction)(const void *ctx, double t, const double *x, double *dx);

// x(t) -> x(t + h), n <= RK4_MAX_STATES.
void rk4Step(DerivativeFunction f, const void *ctx, double t, double h, double *x, int n);

#endif
