// QuadrotorPlant's internal state: x and xdot, and in rotor mode the four
// lagged rotor thrusts, integrated by RK4.
#ifndef PLANT_MODEL_H
#define PLANT_MODEL_H

#include "quadrotor.h"
#define N_MOTION (2 * N_DOF)
#define N_STATES (N_MOTION + 4)

typedef struct {
    // [z, phi, theta, psi, zdot, phidot, thetadot, psidot, F1..F4 (lagged, saturated, N)]
    double X[N_STATES];
} ModelState;

#endif
