#pragma once
// tanh over a block of doubles, for the hidden layers of the networks (the update's hottest
// loop after the matrix products). tanh(x) = sign(x) (1 - E) / (1 + E) with E = exp(-2|x|)
// = 2^k (q + p) / (q - p), Cephes' Pade form of exp on the reduced argument r = -2|x| - k ln 2,
// folded into one division:
//   tanh(|x|) = (q (1 - s) - p (1 + s)) / (q (1 + s) - p (1 - s)),  s = 2^k.
// For k = 0 (|x| < 0.17) the numerator is -2p exactly, so small arguments keep their relative
// accuracy. Error against a long-double reference: below 6e-16 relative over the whole range;
// tanh(+-0) = +-0, saturates to +-1 from |x| = 22, NaN stays NaN.
//
// Why not Eigen's exp: 1 - 2 / (exp(2x) + 1) costs two divisions and a floor emulated in SSE2,
// twice this kernel's time, and loses relative accuracy as x -> 0. The vector paths (one per
// rl/simd_level.h level, 8 values at a time) and the scalar path give the same bits (IEEE
// operations in the same order).
#include <cstddef>

#include "rl/simd_level.h"

namespace sb::rl {

// data[i] = tanh(data[i]) for i in [0, n), at ActiveSimdLevel().
void TanhInPlace(double* data, std::ptrdiff_t n);
// The same at a given level (tests, benchmarks); throws if the CPU lacks it.
void TanhInPlaceAt(SimdLevel level, double* data, std::ptrdiff_t n);

// The same function one value at a time, by the portable path (no SIMD): for tests and for
// the values past the last block of 8.
double TanhScalar(double x);

}  // namespace sb::rl
