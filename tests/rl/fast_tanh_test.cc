// rl/fast_tanh.h: accuracy against a long-double reference, the special values, and the SIMD
// and scalar paths giving the same bits.
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "common/rng.h"
#include "rl/fast_tanh.h"

namespace sb::rl {
namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

TEST_CASE("fast tanh: relative error below 1e-15 from 1e-9 to 30, in both signs") {
  Rng rng(5);
  std::vector<double> x(200001);
  for (double& v : x) v = std::ldexp(rng.Uniform(-1.0, 1.0), static_cast<int>(rng.Uniform(-30, 6)));
  x.back() = 0.125;  // an odd count: the scalar tail runs too
  std::vector<double> y = x;
  TanhInPlace(y.data(), static_cast<std::ptrdiff_t>(y.size()));
  double worst = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    const long double ref = std::tanh(static_cast<long double>(x[i]));
    if (ref == 0.0L) continue;
    const double rel = static_cast<double>(std::fabs((y[i] - ref) / ref));
    worst = std::max(worst, rel);
  }
  CAPTURE(worst);
  CHECK(worst < 1e-15);
}

TEST_CASE("fast tanh: zeros keep their sign, large values saturate, NaN stays NaN") {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> v = {0.0,   -0.0,  1e-300, -1e-300, 22.0,
                           -22.0, 700.0, inf,    -inf,    std::numeric_limits<double>::quiet_NaN()};
  TanhInPlace(v.data(), static_cast<std::ptrdiff_t>(v.size()));
  CHECK(SameBits(v[0], 0.0));
  CHECK(SameBits(v[1], -0.0));
  CHECK(v[2] == 1e-300);
  CHECK(v[3] == -1e-300);
  CHECK(v[4] == 1.0);
  CHECK(v[5] == -1.0);
  CHECK(v[6] == 1.0);
  CHECK(v[7] == 1.0);
  CHECK(v[8] == -1.0);
  CHECK(std::isnan(v[9]));
}

TEST_CASE("fast tanh: every vector level and the scalar path give the same bits") {
  Rng rng(9);
  std::vector<double> x(100003);  // not a multiple of 8: the tail takes the scalar path
  for (double& v : x) v = rng.Uniform(-25.0, 25.0) * std::pow(10.0, rng.Uniform(-8.0, 0.0));
  x[5] = std::numeric_limits<double>::quiet_NaN();
  x[6] = -0.0;
  x[7] = std::numeric_limits<double>::infinity();
  for (const SimdLevel level : {SimdLevel::kBaseline, SimdLevel::kAvx2, SimdLevel::kAvx512}) {
    if (!SimdLevelSupported(level)) {
      MESSAGE("this CPU lacks " << SimdLevelName(level) << ": that level is not checked here");
      continue;
    }
    CAPTURE(std::string(SimdLevelName(level)));
    std::vector<double> y = x;
    TanhInPlaceAt(level, y.data(), static_cast<std::ptrdiff_t>(y.size()));
    int differ = 0;
    for (size_t i = 0; i < x.size(); ++i)
      if (!SameBits(y[i], TanhScalar(x[i]))) ++differ;
    CHECK(differ == 0);
  }
  std::vector<double> y = x;
  TanhInPlace(y.data(), static_cast<std::ptrdiff_t>(y.size()));
  int differ = 0;
  for (size_t i = 0; i < x.size(); ++i)
    if (!SameBits(y[i], TanhScalar(x[i]))) ++differ;
  CHECK(differ == 0);
}

}  // namespace
}  // namespace sb::rl
