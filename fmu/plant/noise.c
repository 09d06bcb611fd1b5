#include <float.h>
#include <math.h>
#include <string.h>

#include "noise.h"

// The bits are the same everywhere only if each + and * is rounded on its own:
// no fused multiply-add, whatever flags `fmpy compile` or another build uses.
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif
#if FLT_EVAL_METHOD != 0
#error "noise.c needs double arithmetic evaluated in double (FLT_EVAL_METHOD == 0, e.g. SSE2 or NEON)"
#endif

// SplitMix64's finaliser: a bijective mix with full avalanche.
static uint64_t mix64(uint64_t z) {
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    return z ^ (z >> 31);
}

// A draw's bits are mix64(mix64(mix64(mix64(seed + C) ^ (stream, channel)) ^ index) ^ draw):
// the seed's part is shared by every sample and the sample's part by its
// draws, so each is computed once (the same integer operations: the same bits).
static uint64_t seedKey(uint64_t seed) { return mix64(seed + UINT64_C(0x9E3779B97F4A7C15)); }

static uint64_t sampleKey(uint64_t seedPart, uint32_t stream, uint32_t channel, uint64_t index) {
    return mix64(mix64(seedPart ^ (((uint64_t)stream << 32) | channel)) ^ index);
}

static uint64_t drawBits(uint64_t samplePart, uint32_t draw) { return mix64(samplePart ^ draw); }

// One multiply-rotate per word and one finaliser: cheap next to a draw, and
// any change of one word changes the digest (it guards against stale copies
// and corrupt images, not against an adversary).
uint64_t digestWords(const uint64_t *words, int n) {
    uint64_t h = UINT64_C(0x9E3779B97F4A7C15);
    int i;
    for (i = 0; i < n; i++) {
        h = (h ^ words[i]) * UINT64_C(0xBF58476D1CE4E5B9);
        h = (h << 29) | (h >> 35);
    }
    return mix64(h);
}

// Uniform on [-1, 1) from the top 53 bits (-1 is harmless: the polar method rejects r2 >= 1).
static double uniformSymmetric(uint64_t bits) {
    return (double)(bits >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

// frexp(x, e) (exact, as frexp is) from the bits of a positive normal x, without a libm call.
static double split(double x, int *e) {
    uint64_t b;
    int biased;
    memcpy(&b, &x, sizeof b);
    biased = (int)((b >> 52) & 0x7FFu);
    if (b >> 63 || biased == 0 || biased == 0x7FF) return frexp(x, e);   // zero, subnormal, negative, inf, nan
    *e = biased - 1022;
    b = (b & UINT64_C(0x800FFFFFFFFFFFFF)) | (UINT64_C(1022) << 52);
    memcpy(&x, &b, sizeof x);
    return x;
}

double deterministicLog(double x) {
    static const double LN2_HI = 6.93147180369123816490e-01;
    static const double LN2_LO = 1.90821492927058770002e-10;
    int e;
    double m = split(x, &e), s, s2, term, sum;
    int k;
    if (m < 0.70710678118654752440) {
        m *= 2.0;
        e -= 1;
    }
    // log(m) = 2 atanh(s), s = (m - 1)/(m + 1), |s| < 0.1716: 12 terms reach 1e-19.
    s = (m - 1.0) / (m + 1.0);
    s2 = s * s;
    term = s;
    sum = 0.0;
    for (k = 0; k < 12; k++) {
        sum += term / (double)(2 * k + 1);
        term *= s2;
    }
    return (double)e * LN2_HI + ((double)e * LN2_LO + 2.0 * sum);
}

// Marsaglia's polar method; each rejected pair draws the next pair of the same key.
static double polar(uint64_t samplePart) {
    uint32_t draw;
    for (draw = 0;; draw += 2) {
        double a = uniformSymmetric(drawBits(samplePart, draw));
        double b = uniformSymmetric(drawBits(samplePart, draw + 1));
        double r2 = a * a + b * b;
        if (r2 > 0.0 && r2 < 1.0) return a * sqrt(-2.0 * deterministicLog(r2) / r2);
    }
}

double gaussianSample(uint64_t seed, uint32_t stream, uint32_t channel, uint64_t index) {
    return polar(sampleKey(seedKey(seed), stream, channel, index));
}

void gaussianSamples(uint64_t seed, uint32_t stream, uint64_t index, uint64_t channels, int n, double out[]) {
    const uint64_t seedPart = seedKey(seed);
    int c;
    for (c = 0; c < n; c++) out[c] = (channels >> c & 1u) ? polar(sampleKey(seedPart, stream, (uint32_t)c, index)) : 0.0;
}
