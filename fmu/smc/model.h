// SmcController has no internal state: u depends on the inputs and the time only.
#ifndef SMC_MODEL_H
#define SMC_MODEL_H

#include "quadrotor.h"

typedef struct {
    char none;              // C needs a member; nothing to integrate
} ModelState;

#endif
