// Deterministic Gaussian numbers for the disturbance: a counter-based
// generator (no stream state to carry, so FMU states, resets and step sizes
// never change a sample) built only from integer arithmetic, +, *, / and
// sqrt, all exactly rounded in IEEE 754: a seed gives the same bits on every
// machine, whatever its libm.
#ifndef NOISE_H
#define NOISE_H

#include <stdint.h>

// Standard normal sample number `index` of channel `channel` of stream `stream`.
double gaussianSample(uint64_t seed, uint32_t stream, uint32_t channel, uint64_t index);

// Natural logarithm from frexp, a series and exactly rounded operations only.
double deterministicLog(double x);

#endif
