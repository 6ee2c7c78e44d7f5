#include "rl/gae.h"

#include <doctest/doctest.h>

namespace sb::rl {
namespace {

// gamma 0.9, lambda 0.8 (gamma lambda = 0.72); step 1 is truncated (bootstrap V = 10), step 3
// terminated, step 4 is cut by the segment end (last V = 7). By hand:
//   t=4: delta = 5 + 0.9*7 - 2.5 = 8.8                     A = 8.8
//   t=3: delta = 4 + 0 - 2.0 = 2.0 (terminal)               A = 2.0
//   t=2: delta = 3 + 0.9*2.0 - 1.5 = 3.3                    A = 3.3 + 0.72*2.0 = 4.74
//   t=1: delta = 2 + 0.9*10 - 1.0 = 10.0 (truncated)        A = 10.0
//   t=0: delta = 1 + 0.9*1.0 - 0.5 = 1.4                    A = 1.4 + 0.72*10 = 8.6
GaeInput HandInput() {
  GaeInput in;
  in.rewards = Eigen::VectorXd{{1, 2, 3, 4, 5}};
  in.values = Eigen::VectorXd{{0.5, 1.0, 1.5, 2.0, 2.5}};
  in.terminated = {false, false, false, true, false};
  in.truncated = {false, true, false, false, false};
  in.bootstrap_values = Eigen::VectorXd{{0, 10, 0, 0, 0}};
  in.last_value = 7.0;
  return in;
}

TEST_CASE("gae: hand-computed sequence with a truncation, a termination and a segment cut") {
  const GaeOutput out = ComputeGae(HandInput(), 0.9, 0.8, /*bootstrap_truncation=*/true);
  const double expected[5] = {8.6, 10.0, 4.74, 2.0, 8.8};
  for (int t = 0; t < 5; ++t) {
    CHECK(out.advantages[t] == doctest::Approx(expected[t]).epsilon(1e-14));
    CHECK(out.returns[t] == doctest::Approx(expected[t] + HandInput().values[t]).epsilon(1e-14));
  }
}

TEST_CASE("gae: reference mode treats the time limit as terminal (no bootstrap)") {
  const GaeOutput out = ComputeGae(HandInput(), 0.9, 0.8, /*bootstrap_truncation=*/false);
  // t=1: delta = 2 - 1.0 = 1.0; t=0: 1.4 + 0.72 * 1.0 = 2.12; the rest unchanged
  CHECK(out.advantages[1] == doctest::Approx(1.0));
  CHECK(out.advantages[0] == doctest::Approx(2.12));
  CHECK(out.advantages[2] == doctest::Approx(4.74));
}

TEST_CASE("gae: lambda = 1 and no ends gives discounted returns minus values") {
  GaeInput in;
  in.rewards = Eigen::VectorXd{{1, 1, 1}};
  in.values = Eigen::VectorXd::Zero(3);
  in.terminated.assign(3, false);
  in.truncated.assign(3, false);
  in.bootstrap_values = Eigen::VectorXd::Zero(3);
  in.last_value = 0.0;
  const GaeOutput out = ComputeGae(in, 0.5, 1.0, true);
  CHECK(out.returns[0] == doctest::Approx(1.75));
  CHECK(out.returns[2] == doctest::Approx(1.0));
}

}  // namespace
}  // namespace sb::rl
