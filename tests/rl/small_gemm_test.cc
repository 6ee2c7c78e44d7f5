// rl/small_gemm.h: every variant this CPU has gives the bits of the one-at-a-time sum in the
// documented order, for the shapes of the networks and the edge cases around the blocking.
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <Eigen/Core>

#include "common/rng.h"
#include "rl/small_gemm.h"

namespace sb::rl {
namespace {

struct Case {
  int m, n, k;
  bool y_transposed, accumulate;
  int x_pad = 0, c_pad = 0;  // extra rows of X's and C's storage (ldx = m + x_pad, ...)
};

// C(i, j) = ((c0 + X(i,0) Y(0,j)) + X(i,1) Y(1,j)) + ..., each step rounded on its own
void Reference(const GemmArgs& a) {
  for (int j = 0; j < a.n; ++j)
    for (int i = 0; i < a.m; ++i) {
      double s = a.accumulate ? a.c[i + j * a.ldc] : 0.0;
      for (int kk = 0; kk < a.k; ++kk) {
        const double p = a.x[i + kk * a.ldx] * a.y[kk * a.y_row_stride + j * a.y_col_stride];
        s = s + p;
      }
      a.c[i + j * a.ldc] = s;
    }
}

TEST_CASE("small gemm: each variant equals the documented summation order bit for bit") {
  std::vector<Case> cases;
  // m around every level's register (2, 4, 8 rows) and block (4, 8, 16 rows), n around the
  // 4-column block
  for (const int m : {1, 2, 3, 4, 5, 6, 7, 8, 9, 12, 15, 16, 17, 20, 24, 31, 32, 33})
    for (const int n : {1, 3, 4, 5, 7, 8, 9, 64})
      for (const int k : {1, 2, 17, 32})
        for (const bool yt : {false, true}) cases.push_back({m, n, k, yt, (m + n + k) % 2 == 0});
  // the proximity predictors' products at W = 2 (2 x 96 ReLU, 256 columns, an input of 23):
  // forward, the output layer, dW = delta a^T and W^T delta
  for (const bool acc : {false, true}) {
    cases.push_back({96, 256, 23, false, acc});
    cases.push_back({1, 256, 96, false, acc});
    cases.push_back({96, 96, 256, true, acc});
    cases.push_back({1, 96, 256, true, acc});
    cases.push_back({96, 256, 96, false, acc, 5, 3});
  }
  cases.push_back({6, 5, 600, false, true});       // deeper than the packed panel: the scalar rows
  cases.push_back({13, 9, 20, true, true, 3, 2});  // sub-blocks of larger storage
  cases.push_back({0, 4, 3, false, false});
  cases.push_back({4, 0, 3, false, false});
  cases.push_back({4, 3, 0, false, true});  // k = 0: C stays (accumulate)

  Rng rng(5);
  int checked_variants = 0;
  for (const Case& c : cases) {
    CAPTURE(c.m);
    CAPTURE(c.n);
    CAPTURE(c.k);
    CAPTURE(c.y_transposed);
    CAPTURE(c.accumulate);
    const int ldx = c.m + c.x_pad, ldc = c.m + c.c_pad;
    std::vector<double> x(static_cast<size_t>(ldx) * c.k + 1),
        y(static_cast<size_t>(c.k) * c.n + 1), c0(static_cast<size_t>(ldc) * c.n + 1);
    for (double& v : x) v = rng.Uniform(-2.0, 2.0);
    for (double& v : y) v = rng.Normal();
    for (double& v : c0) v = rng.Uniform(-1.0, 1.0);
    GemmArgs a;
    a.m = c.m;
    a.n = c.n;
    a.k = c.k;
    a.x = x.data();
    a.ldx = ldx;
    a.y = y.data();
    a.y_row_stride = c.y_transposed ? c.n : 1;
    a.y_col_stride = c.y_transposed ? 1 : c.k;
    a.ldc = ldc;
    a.accumulate = c.accumulate;
    std::vector<double> expected = c0;
    a.c = expected.data();
    Reference(a);
    for (const SimdLevel v : {SimdLevel::kBaseline, SimdLevel::kAvx2, SimdLevel::kAvx512}) {
      if (!SimdLevelSupported(v)) continue;
      CAPTURE(std::string(SimdLevelName(v)));
      std::vector<double> got = c0;
      a.c = got.data();
      SmallGemmAt(v, a);
      CHECK(got == expected);  // including C's padding rows and the element past the end
      ++checked_variants;
    }
    std::vector<double> active = c0;
    a.c = active.data();
    SmallGemm(a);
    CHECK(active == expected);
  }
  CHECK(checked_variants >= static_cast<int>(cases.size()));
  MESSAGE("SmallGemm runs " << std::string(SimdLevelName(ActiveSimdLevel())) << " here");
}

TEST_CASE("small gemm: equals Eigen's product to rounding") {
  Rng rng(6);
  Eigen::MatrixXd X(32, 17), Y(17, 64);
  for (int i = 0; i < X.size(); ++i) X.data()[i] = rng.Uniform(-1.0, 1.0);
  for (int i = 0; i < Y.size(); ++i) Y.data()[i] = rng.Uniform(-1.0, 1.0);
  Eigen::MatrixXd C(32, 64);
  GemmArgs a;
  a.m = 32;
  a.n = 64;
  a.k = 17;
  a.x = X.data();
  a.ldx = 32;
  a.y = Y.data();
  a.y_row_stride = 1;
  a.y_col_stride = 17;
  a.c = C.data();
  a.ldc = 32;
  SmallGemm(a);
  const Eigen::MatrixXd eigen = X * Y;
  CHECK((C - eigen).cwiseAbs().maxCoeff() < 1e-13);
}

TEST_CASE("simd level: an unsupported level is refused with its name; a supported one runs") {
  int refused = 0;
  for (const SimdLevel v : {SimdLevel::kAvx2, SimdLevel::kAvx512}) {
    CAPTURE(std::string(SimdLevelName(v)));
    GemmArgs a;  // an empty product: valid at every level
    if (SimdLevelSupported(v)) {
      CHECK_NOTHROW(SmallGemmAt(v, a));
    } else {
      CHECK_THROWS_WITH(SmallGemmAt(v, a), doctest::Contains(SimdLevelName(v)));
      ++refused;
    }
  }
  if (refused == 0)
    MESSAGE(
        "this CPU has every SIMD level: the refusal is not exercised here (a CPU without "
        "AVX2 or AVX-512F exercises it)");
  CHECK(SimdLevelSupported(SimdLevel::kBaseline));
  CHECK(SimdLevelSupported(ActiveSimdLevel()));
}

}  // namespace
}  // namespace sb::rl
