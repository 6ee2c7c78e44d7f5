#include "rl/small_gemm.h"

#include <cstring>

#include "common/error.h"

// the Vec8 helpers are always inlined, so no Vec8 crosses a call boundary whose ABI could differ
#pragma GCC diagnostic ignored "-Wpsabi"

namespace sb::rl {

namespace {

// 8 doubles: one AVX-512 register, two AVX2 ones, four SSE2 ones; GCC lowers the vector
// extension to whatever the function's target has, lane by lane in the same IEEE operations
typedef double Vec8 __attribute__((vector_size(64)));
constexpr int kRows = 8;  // rows per block (one Vec8)
constexpr int kCols = 4;  // columns per block: 4 independent accumulators hide the add latency
constexpr int kMaxPackedDepth = 512;  // deeper partial blocks take the scalar path

inline __attribute__((always_inline)) Vec8 Load(const double* p) {
  Vec8 v;
  std::memcpy(&v, p, sizeof(v));
  return v;
}
inline __attribute__((always_inline)) void Store(double* p, const Vec8& v, int rows) {
  std::memcpy(p, &v, sizeof(double) * rows);
}

// One block of `rows` <= 8 rows and all n columns; panel(kk) points at X(i0.., kk), 8
// readable doubles (the rows past `rows` are never stored)
template <class Panel>
inline __attribute__((always_inline)) void RowBlock(const GemmArgs& a, int i0, int rows,
                                                    Panel panel) {
  const std::ptrdiff_t sk = a.y_row_stride, sj = a.y_col_stride;
  int j = 0;
  for (; j + kCols <= a.n; j += kCols) {
    double* c = a.c + i0 + j * a.ldc;
    Vec8 acc0 = {}, acc1 = {}, acc2 = {}, acc3 = {};
    if (a.accumulate) {
      Vec8 old[kCols] = {};
      for (int q = 0; q < kCols; ++q) std::memcpy(&old[q], c + q * a.ldc, sizeof(double) * rows);
      acc0 = old[0], acc1 = old[1], acc2 = old[2], acc3 = old[3];
    }
    const double* y = a.y + j * sj;
    for (int kk = 0; kk < a.k; ++kk) {
      const Vec8 x = Load(panel(kk));
      const double* yk = y + kk * sk;
      acc0 += x * yk[0];
      acc1 += x * yk[sj];
      acc2 += x * yk[2 * sj];
      acc3 += x * yk[3 * sj];
    }
    Store(c, acc0, rows);
    Store(c + a.ldc, acc1, rows);
    Store(c + 2 * a.ldc, acc2, rows);
    Store(c + 3 * a.ldc, acc3, rows);
  }
  for (; j < a.n; ++j) {
    double* c = a.c + i0 + j * a.ldc;
    Vec8 acc = {};
    if (a.accumulate) std::memcpy(&acc, c, sizeof(double) * rows);
    const double* y = a.y + j * sj;
    for (int kk = 0; kk < a.k; ++kk) acc += Load(panel(kk)) * y[kk * sk];
    Store(c, acc, rows);
  }
}

inline __attribute__((always_inline)) void GemmBody(const GemmArgs& a) {
  const int full = a.m / kRows * kRows;
  for (int i0 = 0; i0 < full; i0 += kRows)
    RowBlock(a, i0, kRows, [&](int kk) { return a.x + kk * a.ldx + i0; });
  const int rest = a.m - full;
  if (rest == 0) return;
  if (a.k <= kMaxPackedDepth) {
    // the last rows padded to a full block with zeros, so that the same vector loop runs
    alignas(64) double packed[kMaxPackedDepth * kRows];
    for (int kk = 0; kk < a.k; ++kk) {
      double* p = packed + kk * kRows;
      const double* x = a.x + kk * a.ldx + full;
      for (int r = 0; r < kRows; ++r) p[r] = r < rest ? x[r] : 0.0;
    }
    RowBlock(a, full, rest, [&](int kk) { return packed + kk * kRows; });
    return;
  }
  // the same sums one value at a time
  for (int j = 0; j < a.n; ++j)
    for (int i = full; i < a.m; ++i) {
      double s = a.accumulate ? a.c[i + j * a.ldc] : 0.0;
      for (int kk = 0; kk < a.k; ++kk)
        s += a.x[i + kk * a.ldx] * a.y[kk * a.y_row_stride + j * a.y_col_stride];
      a.c[i + j * a.ldc] = s;
    }
}

void GemmBaseline(const GemmArgs& a) { GemmBody(a); }

#if defined(__x86_64__)
__attribute__((target("avx2"))) void GemmAvx2(const GemmArgs& a) { GemmBody(a); }
__attribute__((target("avx512f"))) void GemmAvx512(const GemmArgs& a) { GemmBody(a); }
#endif

void Dispatch(SimdLevel level, const GemmArgs& args) {
  switch (level) {
#if defined(__x86_64__)
    case SimdLevel::kAvx512:
      GemmAvx512(args);
      return;
    case SimdLevel::kAvx2:
      GemmAvx2(args);
      return;
#endif
    default:
      GemmBaseline(args);
      return;
  }
}

}  // namespace

void SmallGemmAt(SimdLevel level, const GemmArgs& args) {
  SB_CHECK(args.m >= 0 && args.n >= 0 && args.k >= 0, "SmallGemm: negative size");
  RequireSimdLevel(level);
  Dispatch(level, args);
}

void SmallGemm(const GemmArgs& args) { Dispatch(ActiveSimdLevel(), args); }

}  // namespace sb::rl
