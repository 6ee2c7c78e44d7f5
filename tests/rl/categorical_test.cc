#include "rl/categorical.h"

#include <cmath>

#include <doctest/doctest.h>

#include "finite_difference.h"

namespace sb::rl {
namespace {

TEST_CASE("categorical: log-prob, entropy and KL equal their closed forms") {
  Eigen::MatrixXd logits{{0.5, 100.0}, {-1.0, 101.0}, {2.0, 99.0}};  // column 2 tests the max shift
  const Eigen::VectorXd lp = CategoricalLogProb(logits, {2, 0});
  const double z0 = std::exp(0.5) + std::exp(-1.0) + std::exp(2.0);
  CHECK(lp[0] == doctest::Approx(2.0 - std::log(z0)).epsilon(1e-14));
  CHECK(lp[1] ==
        doctest::Approx(-1.0 - std::log(1 + std::exp(-1.0) + std::exp(-2.0))).epsilon(1e-14));
  const Eigen::VectorXd h = CategoricalEntropy(logits);
  double expected = 0.0;
  for (double l : {0.5, -1.0, 2.0}) {
    const double p = std::exp(l) / z0;
    expected -= p * std::log(p);
  }
  CHECK(h[0] == doctest::Approx(expected).epsilon(1e-14));
  CHECK(std::isfinite(h[1]));
  // KL(p || q) by hand on the first column
  Eigen::MatrixXd q = logits;
  q(0, 0) = 0.0;
  const Eigen::VectorXd kl = CategoricalKl(logits, q);
  const double zq = 1.0 + std::exp(-1.0) + std::exp(2.0);
  double kl0 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double p = std::exp(logits(k, 0)) / z0, pq = std::exp(q(k, 0)) / zq;
    kl0 += p * std::log(p / pq);
  }
  CHECK(kl[0] == doctest::Approx(kl0).epsilon(1e-12));
  CHECK(std::abs(kl[1]) < 1e-15);
}

TEST_CASE("categorical: log-prob gradient matches central differences") {
  const Eigen::VectorXd l{{0.3, -0.7, 1.1, 0.0}};
  for (int label = 0; label < 4; ++label) {
    const Eigen::VectorXd g = CategoricalLogProbGrad(l, {label}).col(0);
    const Eigen::VectorXd num = testing::NumericGradient(
        [&](const Eigen::VectorXd& x) { return CategoricalLogProb(x, {label})[0]; }, l);
    CHECK(testing::MaxRelError(g, num) < testing::kFdTol);
  }
}

TEST_CASE("categorical: Gumbel-max sampling follows softmax; mode is argmax") {
  const Eigen::VectorXd l{{0.0, 1.0, -1.0}};
  Rng rng(5);
  int counts[3] = {0, 0, 0};
  const int n = 100000;
  for (int k = 0; k < n; ++k) ++counts[CategoricalSample(l, &rng)];
  const double z = 1.0 + std::exp(1.0) + std::exp(-1.0);
  for (int k = 0; k < 3; ++k)
    CHECK(counts[k] / double(n) == doctest::Approx(std::exp(l[k]) / z).epsilon(0.02));
  CHECK(CategoricalMode(l) == 1);
}

}  // namespace
}  // namespace sb::rl
