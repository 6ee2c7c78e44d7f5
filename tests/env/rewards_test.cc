#include "env/rewards.h"

#include <doctest/doctest.h>

#include <cmath>

#include "common/error.h"

namespace sb::env {

namespace {
constexpr Sigmoid kAll[] = {Sigmoid::kGaussian,   Sigmoid::kHyperbolic, Sigmoid::kLongTail,
                            Sigmoid::kReciprocal, Sigmoid::kCosine,     Sigmoid::kLinear,
                            Sigmoid::kQuadratic,  Sigmoid::kTanhSquared};
// why: value_at_margin is reached through exp/acosh/atanh round trips
constexpr double kTol = 1e-12;
}  // namespace

TEST_CASE("Tolerance: 1 inside the bounds, value_at_margin at the margin, in [0,1], per sigmoid") {
  for (Sigmoid s : kAll) {
    CAPTURE(SigmoidName(s));
    CHECK(Tolerance(0.5, {0.0, 1.0}, 1.0, s, 0.1) == 1.0);
    CHECK(Tolerance(1.0, {0.0, 1.0}, 1.0, s, 0.1) == 1.0);
    CHECK(Tolerance(2.0, {0.0, 1.0}, 1.0, s, 0.1) == doctest::Approx(0.1).epsilon(kTol));
    CHECK(Tolerance(-1.0, {0.0, 1.0}, 1.0, s, 0.1) == doctest::Approx(0.1).epsilon(kTol));
    // monotone decreasing outside, never outside [0, 1]
    double prev = 1.0;
    for (double x = 1.0; x < 20.0; x += 0.25) {
      const double v = Tolerance(x, {0.0, 1.0}, 1.0, s, 0.1);
      CHECK(v >= 0.0);
      CHECK(v <= 1.0);
      CHECK(v <= prev);
      prev = v;
    }
    CHECK(ParseSigmoid(SigmoidName(s)) == s);
  }
}

TEST_CASE("Tolerance: finite-support sigmoids reach 0, others stay positive") {
  CHECK(Tolerance(10.0, {0.0, 0.0}, 1.0, Sigmoid::kLinear, 0.5) == 0.0);
  CHECK(Tolerance(10.0, {0.0, 0.0}, 1.0, Sigmoid::kCosine, 0.5) == 0.0);
  CHECK(Tolerance(10.0, {0.0, 0.0}, 1.0, Sigmoid::kQuadratic, 0.5) == 0.0);
  CHECK(Tolerance(10.0, {0.0, 0.0}, 1.0, Sigmoid::kLongTail, 0.5) > 0.0);
  CHECK(Tolerance(1.5, {0.0, 0.0}, 1.0, Sigmoid::kLinear, 0.0) == 0.0);
  CHECK(Tolerance(0.5, {0.0, 0.0}, 1.0, Sigmoid::kLinear, 0.0) == doctest::Approx(0.5));
}

TEST_CASE("Tolerance: zero margin is an indicator") {
  CHECK(Tolerance(0.5, {0.0, 1.0}) == 1.0);
  CHECK(Tolerance(1.5, {0.0, 1.0}) == 0.0);
}

TEST_CASE("Tolerance validates its arguments") {
  CHECK_THROWS_AS(Tolerance(0.0, {1.0, 0.0}), InputError);
  CHECK_THROWS_AS(Tolerance(0.0, {0.0, 1.0}, -1.0), InputError);
  CHECK_THROWS_AS(Tolerance(0.0, {0.0, 1.0}, 1.0, Sigmoid::kGaussian, 1.0), InputError);
  CHECK_THROWS_AS(Tolerance(0.0, {0.0, 1.0}, 1.0, Sigmoid::kGaussian, 0.0), InputError);
  CHECK_NOTHROW(Tolerance(0.0, {0.0, 1.0}, 1.0, Sigmoid::kLinear, 0.0));
  CHECK_THROWS_AS(Tolerance(std::nan(""), {0.0, 1.0}), InputError);
  CHECK_THROWS_AS(ParseSigmoid("sigmoidal"), InputError);
}

}  // namespace sb::env
