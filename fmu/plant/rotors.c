#include "rotors.h"

void rotorMix(double kappa, const double u[N_ROTORS], double F[N_ROTORS]) {
    // The sums F1 + F3 and F2 + F4 follow from u_z and the yaw difference Y.
    const double quarter = 0.25 * u[0], yaw = 0.25 * u[3] / kappa;
    F[0] = quarter + yaw - 0.5 * u[2];
    F[1] = quarter - yaw + 0.5 * u[1];
    F[2] = quarter + yaw + 0.5 * u[2];
    F[3] = quarter - yaw - 0.5 * u[1];
}

void rotorUnmix(double kappa, const double F[N_ROTORS], double u[N_ROTORS]) {
    u[0] = F[0] + F[1] + F[2] + F[3];
    u[1] = F[1] - F[3];
    u[2] = F[2] - F[0];
    u[3] = kappa * (F[0] - F[1] + F[2] - F[3]);
}
