#include "rl/small_gemm.h"

#include <cstring>

#include "common/error.h"

// the vector helpers are always inlined, so no vector crosses a call boundary whose ABI could
// differ
#pragma GCC diagnostic ignored "-Wpsabi"

namespace sb::rl {

namespace {

// One register of each level: SSE2 2 doubles, AVX2 4, AVX-512 8. Each level's kernel uses only
// its own width, so GCC keeps the accumulators in registers (a vector type wider than the
// target's registers is split into parts that GCC moves through the stack on every operation:
// three times the instructions); each lane is the same IEEE operation in the same order at
// every width, so every level gives the same bits.
typedef double Vec2 __attribute__((vector_size(16)));
typedef double Vec4 __attribute__((vector_size(32)));
typedef double Vec8 __attribute__((vector_size(64)));

constexpr int kCols = 4;  // columns per block; with 2 registers per column, 8 independent sums
                          // hide the add latency
constexpr int kRegs = 2;  // registers per column in a full block
constexpr int kMaxRows = kRegs * 8;   // the widest block's rows
constexpr int kMaxPackedDepth = 512;  // deeper partial blocks take the scalar path

template <class V>
constexpr int kLanes = sizeof(V) / sizeof(double);

template <class V>
inline __attribute__((always_inline)) V Load(const double* p) {
  V v;
  std::memcpy(&v, p, sizeof(v));
  return v;
}
template <class V>
inline __attribute__((always_inline)) void Store(double* p, const V& v, int rows) {
  if (rows == kLanes<V>)
    std::memcpy(p, &v, sizeof(v));
  else
    std::memcpy(p, &v, sizeof(double) * rows);
}

// C(i0 .. i0+rows, all columns) for a block of R = P lanes-wide registers per column (rows <=
// R); panel(kk) points at X(i0.., kk), R readable doubles (the rows past `rows` are never
// stored). Every C(i, j) is summed over kk in order, from 0 or the old C(i, j).
template <class V, int P, class Panel>
inline __attribute__((always_inline)) void RowBlock(const GemmArgs& a, int i0, int rows,
                                                    Panel panel) {
  constexpr int L = kLanes<V>;
  const std::ptrdiff_t sk = a.y_row_stride, sj = a.y_col_stride;
  // rows held by register r of a column: min(L, rows - r L), at least 0
  int held[P];
#pragma GCC unroll 16
  for (int r = 0; r < P; ++r)
    held[r] = rows - r * L < 0 ? 0 : (rows - r * L > L ? L : rows - r * L);
  int j = 0;
  for (; j + kCols <= a.n; j += kCols) {
    double* c = a.c + i0 + j * a.ldc;
    V acc[kCols][P] = {};
    if (a.accumulate)
#pragma GCC unroll 16
      for (int q = 0; q < kCols; ++q)
#pragma GCC unroll 16
        for (int r = 0; r < P; ++r)
          std::memcpy(&acc[q][r], c + q * a.ldc + r * L, sizeof(double) * held[r]);
    const double* y = a.y + j * sj;
    for (int kk = 0; kk < a.k; ++kk) {
      const double* xk = panel(kk);
      V x[P];
#pragma GCC unroll 16
      for (int r = 0; r < P; ++r) x[r] = Load<V>(xk + r * L);
      const double* yk = y + kk * sk;
#pragma GCC unroll 16
      for (int q = 0; q < kCols; ++q) {
        const double b = yk[q * sj];
#pragma GCC unroll 16
        for (int r = 0; r < P; ++r) acc[q][r] += x[r] * b;
      }
    }
#pragma GCC unroll 16
    for (int q = 0; q < kCols; ++q)
#pragma GCC unroll 16
      for (int r = 0; r < P; ++r)
        if (held[r] > 0) Store(c + q * a.ldc + r * L, acc[q][r], held[r]);
  }
  for (; j < a.n; ++j) {
    double* c = a.c + i0 + j * a.ldc;
    V acc[P] = {};
    if (a.accumulate)
#pragma GCC unroll 16
      for (int r = 0; r < P; ++r) std::memcpy(&acc[r], c + r * L, sizeof(double) * held[r]);
    const double* y = a.y + j * sj;
    for (int kk = 0; kk < a.k; ++kk) {
      const double* xk = panel(kk);
      const double b = y[kk * sk];
#pragma GCC unroll 16
      for (int r = 0; r < P; ++r) acc[r] += Load<V>(xk + r * L) * b;
    }
#pragma GCC unroll 16
    for (int r = 0; r < P; ++r)
      if (held[r] > 0) Store(c + r * L, acc[r], held[r]);
  }
}

// The rows past the last full block, padded with zeros to `R` rows so that the same vector
// loop runs (P registers per column)
template <class V, int P>
inline __attribute__((always_inline)) void PackedBlock(const GemmArgs& a, int i0) {
  constexpr int R = P * kLanes<V>;
  const int rest = a.m - i0;
  alignas(64) double packed[kMaxPackedDepth * kMaxRows];
  for (int kk = 0; kk < a.k; ++kk) {
    double* p = packed + kk * R;
    const double* x = a.x + kk * a.ldx + i0;
    for (int r = 0; r < R; ++r) p[r] = r < rest ? x[r] : 0.0;
  }
  RowBlock<V, P>(a, i0, rest, [&](int kk) { return packed + kk * R; });
}

template <class V>
inline __attribute__((always_inline)) void GemmBody(const GemmArgs& a) {
  constexpr int L = kLanes<V>, R = kRegs * L;
  const int full = a.m / R * R;
  for (int i0 = 0; i0 < full; i0 += R)
    RowBlock<V, kRegs>(a, i0, R, [&](int kk) { return a.x + kk * a.ldx + i0; });
  const int rest = a.m - full;
  if (rest == 0) return;
  if (a.k <= kMaxPackedDepth) {
    // a remainder that fits one register pads to one, not to a full block (the networks' output
    // layers have 1 row)
    if (rest <= L)
      PackedBlock<V, 1>(a, full);
    else
      PackedBlock<V, kRegs>(a, full);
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

void GemmBaseline(const GemmArgs& a) { GemmBody<Vec2>(a); }

#if defined(__x86_64__)
__attribute__((target("avx2"))) void GemmAvx2(const GemmArgs& a) { GemmBody<Vec4>(a); }
__attribute__((target("avx512f"))) void GemmAvx512(const GemmArgs& a) { GemmBody<Vec8>(a); }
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
