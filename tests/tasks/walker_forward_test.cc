// Walker Forward / Backward / Balance reward terms on hand-set states (tasks.md 4.1-4.3).
#include "tasks/walker_forward.h"

#include <doctest/doctest.h>

#include <cmath>

#include "common/error.h"
#include "tasks/walker_balance.h"
#include "tests/tasks/task_test_util.h"

namespace sb::tasks {
namespace {

using testing::Options;
using testing::SetUpright;
using testing::Term;

// why: over one 8 ms step the free rootx slide keeps its speed up to the small coupling of the
// falling, damped legs; 1e-3 m/s on a 3 m/s peak
constexpr double kSpeedTol = 1e-3;

TEST_CASE("walker-forward: 3 m/s upright gives the velocity term's peak") {
  auto e = kWalkerForwardTask.make(Options("", false, false));
  e->Reset(0);
  SetUpright(*e, 0.0, 1.25, 3.0);
  const env::StepResult r = e->Step(Eigen::VectorXd::Zero(6));
  CHECK(Term(r, "x_vel") == doctest::Approx(3.0).epsilon(kSpeedTol));
  CHECK(Term(r, "alive") == 1.0);
  CHECK(Term(r, "angle") == doctest::Approx(0.1).epsilon(1e-6));
  CHECK(Term(r, "ctrl") == 0.0);
  // delta_h = 1.25 - 0 at the default pose (tasks.md 2.3): -|1.1 - 1.25|. Uniform gravity exerts
  // no internal forces, so the unactuated walker falls rigidly for the step: exact to rounding
  CHECK(std::abs(Term(r, "height") + 0.15) <= 1e-12);
  CHECK_FALSE(r.terminated);
  // faster than the limit is penalised as much as slower
  SetUpright(*e, 0.0, 1.25, 4.0);
  const env::StepResult fast = e->Step(Eigen::VectorXd::Zero(6));
  CHECK(Term(fast, "x_vel") == doctest::Approx(2.0).epsilon(kSpeedTol));
}

TEST_CASE("walker-forward: the control term uses the raw, unclamped action") {
  auto e = kWalkerForwardTask.make(Options("", false, false));
  e->Reset(0);
  const env::StepResult r = e->Step(Eigen::VectorXd::Constant(6, 2.0));
  CHECK(Term(r, "ctrl") == doctest::Approx(-1e-3 * 24.0));
}

TEST_CASE("walker-backward: -3 m/s gives the peak; +3 m/s is penalised") {
  auto e = kWalkerBackwardTask.make(Options("", false, false));
  e->Reset(0);
  SetUpright(*e, 0.0, 1.25, -3.0);
  CHECK(Term(e->Step(Eigen::VectorXd::Zero(6)), "x_vel") ==
        doctest::Approx(3.0).epsilon(kSpeedTol));
  SetUpright(*e, 0.0, 1.25, 3.0);
  CHECK(Term(e->Step(Eigen::VectorXd::Zero(6)), "x_vel") ==
        doctest::Approx(-3.0).epsilon(kSpeedTol));
}

TEST_CASE("walker primitives: falling below 0.8 m terminates") {
  for (auto make : {kWalkerForwardTask.make, kWalkerBackwardTask.make, kWalkerBalanceTask.make}) {
    auto e = make(Options("", false, false));
    CAPTURE(e->spec().task);
    e->Reset(0);
    testing::SetLegsBack(*e, 0.0, 0.79);
    const env::StepResult low = e->Step(Eigen::VectorXd::Zero(6));
    CHECK(low.terminated);
    CHECK_FALSE(low.info.success);
    e->Reset(0);
    testing::SetLegsBack(*e, 0.0, 0.82);
    CHECK_FALSE(e->Step(Eigen::VectorXd::Zero(6)).terminated);
  }
}

TEST_CASE("walker-balance: standing still scores 0 velocity penalty, moving is penalised") {
  auto e = kWalkerBalanceTask.make(Options("", false, false));
  e->Reset(0);
  SetUpright(*e, 0.0, 1.25, 0.0);
  const env::StepResult still = e->Step(Eigen::VectorXd::Zero(6));
  CHECK(Term(still, "x_vel") == doctest::Approx(0.0).epsilon(1e-6));
  CHECK(Term(still, "foot") == 0.0);  // foot_reward = 0
  SetUpright(*e, 0.0, 1.25, -2.0);
  CHECK(Term(e->Step(Eigen::VectorXd::Zero(6)), "x_vel") ==
        doctest::Approx(-2.0).epsilon(kSpeedTol));
}

TEST_CASE(
    "walker-balance: start_speed adds a uniform x velocity after the pre-steps, off by default") {
  auto reference = kWalkerBalanceTask.make(Options());
  auto off = kWalkerBalanceTask.make(Options("start_speed=0"));
  auto moving = kWalkerBalanceTask.make(Options("start_speed=3"));
  int fast = 0;
  for (uint64_t seed = 0; seed < 40; ++seed) {
    const Eigen::VectorXd a = reference->Reset(seed);
    CHECK(
        (off->Reset(seed).array() == a.array()).all());  // the key at 0: the reference, bit for bit
    const Eigen::VectorXd b = moving->Reset(seed);
    // the same noise and pre-steps, then only the root's x velocity (obs[8]) changed
    CHECK((b.head(8).array() == a.head(8).array()).all());
    CHECK((b.segment(9, 8).array() == a.segment(9, 8).array()).all());
    CHECK(std::abs(b[8] - a[8]) <= 3.0);
    fast += std::abs(b[8] - a[8]) > 1.5;
  }
  CHECK(fast >= 10);  // U(+-3): about half beyond 1.5 m/s
  CHECK_THROWS_WITH_AS(kWalkerBalanceTask.make(Options("start_speed=-1")),
                       doctest::Contains("start_speed"), InputError);
}

TEST_CASE("walker-forward: reset noise stays within U(+-0.01) of qpos0 before the pre-steps") {
  auto e = kWalkerForwardTask.make(Options("random_steps=0"));
  for (uint64_t seed = 0; seed < 20; ++seed) {
    e->Reset(seed);
    const auto& sim = testing::Sim(*e).simulation();
    const Eigen::VectorXd q = sim.qpos(), v = sim.qvel();
    CHECK(std::abs(q[0]) <= 0.01);
    CHECK(std::abs(q[1] - 1.25) <= 0.01);
    for (int i = 2; i < 9; ++i) CHECK(std::abs(q[i]) <= 0.01);
    for (int i = 0; i < 9; ++i) CHECK(std::abs(v[i]) <= 0.01);
  }
}

TEST_CASE("walker-forward: the pre-steps move the walker before the first observation") {
  auto with = kWalkerForwardTask.make(Options());
  auto without = kWalkerForwardTask.make(Options("random_steps=0"));
  const Eigen::VectorXd a = with->Reset(8), b = without->Reset(8);
  // 5 random steps (40 ms) of falling and flailing change the velocities well beyond the noise
  CHECK((a.segment(8, 9) - b.segment(8, 9)).cwiseAbs().maxCoeff() > 0.05);
}

}  // namespace
}  // namespace sb::tasks
