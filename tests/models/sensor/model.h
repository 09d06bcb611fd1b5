// BiasSensor (a test model) has no internal state; C wants one member.
#ifndef SENSOR_MODEL_H
#define SENSOR_MODEL_H

typedef struct {
    int none;
} ModelState;

#endif
