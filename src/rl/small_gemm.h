#pragma once
// The matrix products of the networks (rl/mlp.h), C = X Y or C += X Y, for the shapes they have
// (a few dozen rows, a minibatch of columns), with one summation order on every CPU:
//   C(i, j) = (((c0 + X(i, 0) Y(0, j)) + X(i, 1) Y(1, j)) + ...) + X(i, k-1) Y(k-1, j),
// c0 = 0 or the old C(i, j), every product and sum rounded on its own (no FMA). The kernel is
// vectorised across rows i only, so its bits do not depend on the vector width, and it is
// compiled once per rl/simd_level.h level with the widest the CPU has picked at run time: the
// portable build gets the machine's vector width and keeps its bit-for-bit results on every x86-64
// machine (docs/learning_core.md, point 8).
//
// Why not Eigen's products: their blocking, and so their rounding, follow the vector width the
// build targets and the FMA it may use, so widening them means -march=native and results that
// differ from machine to machine.
#include <cstddef>

#include "rl/simd_level.h"

namespace sb::rl {

// Column-major X (m x k, column stride ldx, rows contiguous); Y(kk, j) = y[kk * y_row_stride +
// j * y_col_stride] (any layout: Y or a transposed view); C column-major (m x n, column stride
// ldc). C must not overlap X or Y.
struct GemmArgs {
  int m = 0, n = 0, k = 0;
  const double* x = nullptr;
  std::ptrdiff_t ldx = 0;
  const double* y = nullptr;
  std::ptrdiff_t y_row_stride = 0, y_col_stride = 0;
  double* c = nullptr;
  std::ptrdiff_t ldc = 0;
  bool accumulate = false;  // C += X Y instead of C = X Y
};

// At ActiveSimdLevel().
void SmallGemm(const GemmArgs& args);
// At a given level, for tests and benchmarks; throws if the CPU lacks it.
void SmallGemmAt(SimdLevel level, const GemmArgs& args);

}  // namespace sb::rl
