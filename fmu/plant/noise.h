// Deterministic Gaussian numbers for the disturbance: a counter-based
// generator (no stream state to carry, so FMU states, resets and step sizes
// never change a sample) built only from integer arithmetic, +, *, / and
// sqrt, all exactly rounded in IEEE 754, and frexp (taken from the bits), which is exact: a seed gives
// the same noise samples, bit for bit, on every machine, whatever its libm.
// (A whole run also uses libm's sin and cos, so its last bits may differ.)
#ifndef NOISE_H
#define NOISE_H

#include <stdint.h>

// Standard normal sample number `index` of channel `channel` of stream `stream`.
double gaussianSample(uint64_t seed, uint32_t stream, uint32_t channel, uint64_t index);

// gaussianSample(seed, stream, c, index) for channels c = 0..n-1 whose bit is set in
// `channels` (0.0 for the others), the seed's part of the hash computed once.
void gaussianSamples(uint64_t seed, uint32_t stream, uint64_t index, uint64_t channels, int n, double out[]);

// Natural logarithm of x in (0, 1] (the polar method's r2) from frexp, which is
// exact (from the bits of a normal x), a series and exactly rounded operations only; no libm log.
double deterministicLog(double x);

// A 64-bit digest of n words (SplitMix64's finaliser chained): tags what
// the plant keeps, so that a stale or corrupt copy is told from a valid one.
uint64_t digestWords(const uint64_t *words, int n);

#endif
