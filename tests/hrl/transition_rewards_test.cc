// The reward sequence of each method on a constructed transition, and the transitions' advantages.
#include <doctest/doctest.h>

#include <vector>

#include "hrl/transition_returns.h"
#include "hrl/transition_rewards.h"

namespace sb::hrl {
namespace {

// A transition s_0..s_3 ended by the policy: 3 env steps and a termination entry (4 entries).
const std::vector<double> kP = {0.1, 0.3, 0.2, 0.7};  // P(s_0..s_3)
const std::vector<double> kEnv = {0.5, -0.25, 2.0, 0.0};

TEST_CASE("tp-dense: P(s_{i+1}) - P(s_i) per env step, P(s_T) on the termination entry") {
  const std::vector<double> r = TransitionRewards(HrlMethod::kTpDense, kP, kEnv, false);
  REQUIRE(r.size() == 4);
  CHECK(r[0] == doctest::Approx(0.2));
  CHECK(r[1] == doctest::Approx(-0.1));
  CHECK(r[2] == doctest::Approx(0.5));
  CHECK(r[3] == doctest::Approx(0.7));
  // the sum telescopes: P(s_T) - P(s_0) + P(s_T) (paper equation 2 with gamma = 1)
  CHECK(r[0] + r[1] + r[2] + r[3] == doctest::Approx(0.7 - 0.1 + 0.7));
}

TEST_CASE("tp-sparse: only P(s_T), on the last entry") {
  const std::vector<double> r = TransitionRewards(HrlMethod::kTpSparse, kP, kEnv, false);
  CHECK(r == std::vector<double>{0.0, 0.0, 0.0, 0.7});
}

TEST_CASE("tp-task: the env reward on env-step entries, 0 on the termination entry") {
  const std::vector<double> r = TransitionRewards(HrlMethod::kTpTask, {}, kEnv, false);
  CHECK(r == std::vector<double>{0.5, -0.25, 2.0, 0.0});
}

TEST_CASE("an episode ending mid-transition: every entry is an env step; s_T is the final obs") {
  // entries at s_0, s_1, s_2 (3 env steps); the episode's final observation s_3 has P 0.05
  const std::vector<double> p = {0.1, 0.3, 0.2, 0.05};
  const std::vector<double> env = {1.0, 1.0, 3.0};
  const std::vector<double> d = TransitionRewards(HrlMethod::kTpDense, p, env, true);
  REQUIRE(d.size() == 3);
  CHECK(d[0] == doctest::Approx(0.2));
  CHECK(d[1] == doctest::Approx(-0.1));
  CHECK(d[2] == doctest::Approx(0.05 - 0.2 + 0.05));
  CHECK(TransitionRewards(HrlMethod::kTpSparse, p, env, true) ==
        std::vector<double>{0.0, 0.0, 0.05});
  CHECK(TransitionRewards(HrlMethod::kTpTask, {}, env, true) == env);
}

TEST_CASE("a transition that stops at once is one termination entry paid P(s_0)") {
  CHECK(TransitionRewards(HrlMethod::kTpDense, {0.4}, {0.0}, false) == std::vector<double>{0.4});
  CHECK(TransitionRewards(HrlMethod::kTpSparse, {0.4}, {0.0}, false) == std::vector<double>{0.4});
}

TEST_CASE("proximity modes: each transition is its own episode with no bootstrap at its end") {
  const double g = 0.9, l = 0.5;
  // transition 0 (2 entries), two primitive steps, transition 1 (1 entry), one primitive step
  std::vector<TimelineRow> rows = {{0, 1.0, 0.5, false},   {0, 2.0, 0.25, false},
                                   {-1, 10.0, 0.0, false}, {-1, 10.0, 0.0, false},
                                   {1, 3.0, 1.0, false},   {-1, 10.0, 0.0, true}};
  const TransitionReturns out = ComputeTransitionReturns(rows, false, g, l);
  // last entry of transition 0: target r = 2, A = 2 - 0.25
  CHECK(out.advantages[1] == doctest::Approx(1.75));
  // first entry: delta = 1 + 0.9 * 0.25 - 0.5, A = delta + 0.45 * 1.75
  CHECK(out.advantages[0] == doctest::Approx(1.0 + 0.225 - 0.5 + 0.45 * 1.75));
  CHECK(out.returns[0] == doctest::Approx(out.advantages[0] + 0.5));
  CHECK(out.advantages[4] == doctest::Approx(2.0));
  CHECK(out.advantages[2] == 0.0);  // primitive rows carry nothing
}

TEST_CASE("tp-task: a transition's last entry sees the following primitive's discounted reward") {
  const double g = 0.9, l = 0.5;
  std::vector<TimelineRow> rows = {{0, 0.0, 0.5, false},
                                   {-1, 1.0, 0.0, false},
                                   {-1, 2.0, 0.0, false},
                                   {1, 0.0, 4.0, false},
                                   {-1, 5.0, 0.0, true}};
  const TransitionReturns out = ComputeTransitionReturns(rows, true, g, l);
  // g_2 = 2 + 0.9 V_3 = 2 + 3.6; g_1 = 1 + 0.9 g_2; g_0 = 0 + 0.9 g_1
  const double g2 = 2.0 + 0.9 * 4.0, g1 = 1.0 + 0.9 * g2, g0 = 0.9 * g1;
  CHECK(out.returns[0] == doctest::Approx(g0));  // A = g0 - V, R = A + V
  // transition 1: 0 + 0.9 * 5, then the episode ends
  CHECK(out.returns[3] == doctest::Approx(4.5));
}

TEST_CASE("an episode end inside a transition stops bootstrapping and accumulation") {
  std::vector<TimelineRow> rows = {{0, 1.0, 0.5, true}, {1, 2.0, 7.0, false}};
  const TransitionReturns out = ComputeTransitionReturns(rows, false, 0.99, 0.98);
  CHECK(out.advantages[0] == doctest::Approx(0.5));
  const TransitionReturns task = ComputeTransitionReturns(rows, true, 0.99, 0.98);
  CHECK(task.advantages[0] == doctest::Approx(0.5));
}

}  // namespace
}  // namespace sb::hrl
