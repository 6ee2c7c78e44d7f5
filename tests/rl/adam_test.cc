#include "rl/adam.h"

#include <cmath>

#include <doctest/doctest.h>

namespace sb::rl {
namespace {

TEST_CASE("adam: the first step moves each parameter by lr against its gradient's sign") {
  Adam adam(2, AdamConfig{});
  Eigen::VectorXd theta{{1.0, -1.0}}, g{{0.5, -2.0}};
  adam.Step(g, 0.1, {}, theta);
  // a = lr sqrt(1 - b2) / (1 - b1); m = 0.1 g; v = 0.001 g^2; step = a m / (sqrt(v) + eps)
  const double a = 0.1 * std::sqrt(1 - 0.999) / (1 - 0.9);
  CHECK(theta[0] == doctest::Approx(1.0 - a * 0.05 / (std::sqrt(0.00025) + 1e-8)).epsilon(1e-15));
  CHECK(theta[0] == doctest::Approx(0.9).epsilon(1e-6));
  CHECK(theta[1] == doctest::Approx(-0.9).epsilon(1e-6));
  CHECK(adam.t() == 1);
}

TEST_CASE("adam: a zero gradient still moves the parameters through the momentum") {
  Adam adam(1, AdamConfig{});
  Eigen::VectorXd theta{{0.0}}, g{{1.0}};
  adam.Step(g, 0.01, {}, theta);
  const double after_first = theta[0];
  Eigen::VectorXd zero{{0.0}};
  adam.Step(zero, 0.01, {}, theta);
  CHECK(theta[0] < after_first);
}

TEST_CASE("adam: beta1 is configurable (0.5 for the proximity predictors)") {
  AdamConfig c;
  c.beta1 = 0.5;
  Adam adam(1, c);
  Eigen::VectorXd theta{{0.0}}, g{{1.0}};
  adam.Step(g, 1.0, {}, theta);
  adam.Step(g, 1.0, {}, theta);
  // t = 2: m = 0.75, v = 0.001999; a = sqrt(1 - 0.999^2) / (1 - 0.25)
  const double a = std::sqrt(1 - 0.999 * 0.999) / 0.75;
  const double v1 = 0.001, v2 = 0.999 * v1 + 0.001;
  CHECK(theta[0] == doctest::Approx(-1.0 * std::sqrt(0.001) / 0.5 * 0.5 / (std::sqrt(v1) + 1e-8) -
                                    a * 0.75 / (std::sqrt(v2) + 1e-8))
                        .epsilon(1e-6));
}

TEST_CASE("adam: per-tensor clipping scales each tensor separately, not the global norm") {
  Eigen::VectorXd g{{3.0, 4.0, 0.5}};
  ClipPerTensor({{0, 2}, {2, 1}}, 1.0, g);
  CHECK(g[0] == doctest::Approx(0.6));
  CHECK(g[1] == doctest::Approx(0.8));
  CHECK(g[2] == 0.5);  // under the clip: unchanged
  Eigen::VectorXd h{{3.0, 4.0}};
  ClipPerTensor({{0, 2}}, 0.0, h);  // 0 = off
  CHECK(h[1] == 4.0);
}

}  // namespace
}  // namespace sb::rl
