// The anti-windup parameters of the controllers with an integral
// (RiseController, PidController): anti_windup (0 none, 1 conditional
// integration, 2 back-calculation in the v domain) and k_aw. Include after
// controller_common.h.
#ifndef ANTI_WINDUP_H
#define ANTI_WINDUP_H

// anti_windup in 0..2 and k_aw >= 0 (the controllers with an integral).
static inline int ctrlCheckAntiWindup(const ModelVariables *p, const Logger *log) {
    int ok = 1;
    if (p->anti_windup < 0 || p->anti_windup > 2) {
        logError(log, "Parameter anti_windup = %d is not allowed: it must be in 0..2 "
                 "(0 none, 1 conditional integration, 2 back-calculation).", (int)p->anti_windup);
        ok = 0;
    }
    if (!(p->k_aw >= 0)) {
        logError(log, "Parameter k_aw = %g 1/s is not allowed: it must be >= 0.", p->k_aw);
        ok = 0;
    }
    return ok;
}

// The integrand q of the integral term (entering v with a minus) for channel
// i, corrected by the anti-windup while u is clamped: frozen when the clamped
// u_unsat = v / go is pushed further out (1), or bled at rate k_aw (2).
static inline double ctrlAntiWindup(const ModelVariables *p, int i, double q, double v, double go) {
    double u;
    if (!p->limit_u || p->anti_windup == 0) return q;
    u = v / go;
    if (p->anti_windup == 1) {
        const int pushesOut = (u > p->u_max[i] && q < 0) || (u < p->u_min[i] && q > 0);
        return pushesOut ? 0.0 : q;
    }
    return q + p->k_aw * (v - go * ctrlClamp(p, i, u));
}

#endif
