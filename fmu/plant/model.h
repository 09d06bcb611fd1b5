// QuadrotorPlant's internal state: x and xdot, integrated by RK4.
#ifndef PLANT_MODEL_H
#define PLANT_MODEL_H

#define N_DOF 4
#define N_STATES (2 * N_DOF)

typedef struct {
    double X[N_STATES];     // [z, phi, theta, psi, zdot, phidot, thetadot, psidot]
} ModelState;

#endif
