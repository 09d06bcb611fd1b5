// PidController's internal state: each channel's integral term.
#ifndef PID_MODEL_H
#define PID_MODEL_H

#include "quadrotor.h"

typedef struct {
    double I[N_DOF];        // integral term in the v domain: Ki integral(e1) (plus the anti-windup's correction)
} ModelState;

#endif
