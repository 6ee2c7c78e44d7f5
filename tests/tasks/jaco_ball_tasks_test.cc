// The ball tasks (tasks.md 7.3, 7.4, 7.7): reward terms, failures and successes of jaco-toss,
// jaco-hit and jaco-serve on constructed states (the ball placed by hand before one zero-action
// step), the serve meta-policy and completion tests along a constructed toss-then-hit sequence.
// Expected values are computed from the step's own observation (ball ob[9:12], hand ob[36:39]),
// which are the positions the tasks read.
#include <doctest/doctest.h>

#include <cmath>

#include "common/error.h"
#include "env/reward_terms.h"
#include "tasks/jaco_serve.h"
#include "tasks/jaco_toss.h"
#include "tasks/jaco_world.h"
#include "tests/tasks/task_test_util.h"

namespace sb::tasks {
namespace {

using Eigen::Vector3d;
using testing::Options;
using testing::Sim;
using testing::Term;

// Arm at qpos0 and at rest, the ball at p with velocity v (identity orientation, no spin).
void Place(env::Env& e, const Vector3d& p, const Vector3d& v = Vector3d::Zero()) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(kJacoNq), qd = Eigen::VectorXd::Zero(kJacoNv);
  q.segment<3>(9) = p;
  q[12] = 1.0;
  qd.segment<3>(9) = v;
  Sim(e).SetRobotState(q, qd);
}

// The hand point with the arm at qpos0 (tasks.md 5.3; our model within 5 mm).
const Vector3d& Hand0() {
  static const Vector3d kHand = JacoWorld(JacoSceneSpec{}).HandPos();
  return kHand;
}

Vector3d BallOf(const env::StepResult& r) { return r.obs.segment<3>(9); }
Vector3d HandOf(const env::StepResult& r) { return r.obs.segment<3>(36); }
double Dist(const env::StepResult& r) { return (BallOf(r) - HandOf(r)).norm(); }
const Eigen::VectorXd kZero = Eigen::VectorXd::Zero(kJacoNu);

// A point 7 cm ahead of the hand point, beyond the open fingertips: the ball there touches no
// link, and it is "in hand" (< 0.10 m) and "hit" (< 0.12 m).
Vector3d InHand() { return Hand0() + Vector3d(0.0, 0.07, 0.0); }

// A task from `factory` (overrides `set`, `dense`, no noise) reset, then the ball placed at p
// with velocity v.
template <class Env>
std::unique_ptr<Env> ResetWithBall(const TaskFactory<Env>& factory, const std::string& set,
                                   bool dense, const Vector3d& p,
                                   const Vector3d& v = Vector3d::Zero()) {
  auto e = factory.make(Options(set, dense, false));
  e->Reset(0);
  Place(*e, p, v);
  return e;
}

// From a reset: the ball released upward at up_speed, then at rest at 2 m (its apex), then the
// apex step, after which it is falling.
void TossToFalling(env::Env& e, double up_speed) {
  e.Reset(0);
  Place(e, {0.4, 0.3, 0.8}, {0, 0, up_speed});
  e.Step(kZero);
  Place(e, {0.4, 0.3, 2.0});
  e.Step(kZero);
  e.Step(kZero);  // the apex step: falling
}

TEST_CASE("jaco-toss: guide, pick, position stability and the drop failure") {
  auto e = kJacoTossTask.make(Options("", false, false));
  const Eigen::VectorXd ob0 = e->Reset(0);
  const Vector3d top = ob0.segment<3>(9) + Vector3d(0, 0, kBallRadius);
  CHECK((ob0.segment<3>(9) - Vector3d(0.4, 0.3, 0.04)).norm() < 1e-12);
  // guide: 100 x the hand's approach to the ball's initial top
  env::StepResult r = e->Step(kZero);
  const double prev_d = (ob0.segment<3>(36) - top).norm();
  CHECK(Term(r, "guide") == doctest::Approx(100.0 * (prev_d - (HandOf(r) - top).norm())));
  CHECK(Term(r, "pick") == 0.0);
  CHECK(Term(r, "pos_stable") == 0.0);  // not picked yet
  CHECK_FALSE(r.terminated);
  // the ball in the hand, in the air: pick = 200 x its height (first pick), position term on
  Place(*e, InHand());
  r = e->Step(kZero);
  REQUIRE(Dist(r) < 0.10);
  const Vector3d b = BallOf(r);
  // guide is 0 in hand and in the air. ctrl, for the zero action, is only the speed and
  // acceleration penalty 1e-8 (mean |qvel| + mean |qacc|) of an arm just set at rest: about
  // 4e-8, 0 to the Approx's rounding
  testing::CheckRewardIs(
      r, {{"ctrl", 0.0},
          {"pick", 200.0 * b.z()},
          {"pos_stable", -2.0 * (std::abs(b.x() - 0.4) + std::abs(b.y() - 0.3) - 0.5)}});
  CHECK_FALSE(r.terminated);
  // same height again: no new pick reward
  Place(*e, InHand() - Vector3d(0, 0, 0.01));
  r = e->Step(kZero);
  CHECK(Term(r, "pick") == 0.0);
  // picked, then the ball on the ground out of the hand: the drop ends the episode
  Place(*e, Vector3d(0.8, -0.2, kBallRadius));
  r = e->Step(kZero);
  CHECK(r.terminated);
  CHECK_FALSE(r.info.success);
  CHECK(Term(r, "success_bonus") == 0.0);
}

TEST_CASE("jaco-toss: release, apex and the landing window") {
  auto e = kJacoTossTask.make(Options("", false, false));
  const Vector3d top = e->Reset(0).segment<3>(9) + Vector3d(0, 0, kBallRadius);
  // released: above 0.7 m and out of the hand, rising at 5 m/s
  Place(*e, {0.4, 0.3, 0.8}, {0, 0, 5.0});
  env::StepResult r = e->Step(kZero);
  CHECK(Term(r, "release") == 50.0);
  CHECK(Term(r, "up") == 0.0);  // still rising
  CHECK_FALSE(r.terminated);
  // at rest near 2 m (the new maximum), then the first step down is the apex step:
  // up = 50 (1 - |2 - z| / 2) + 50 within 0.1 m of 2 m, and the ball is falling
  Place(*e, {0.42, 0.31, 1.98});
  r = e->Step(kZero);
  CHECK(Term(r, "up") == 0.0);
  r = e->Step(kZero);
  const double z = BallOf(r).z();
  REQUIRE(std::abs(z - 2.0) < 0.1);
  CHECK(Term(r, "up") == doctest::Approx(50.0 * (1.0 - std::abs(2.0 - z) / 2.0) + 50.0));
  CHECK(Term(r, "release") == 0.0);  // once
  CHECK_FALSE(r.terminated);
  // back below 0.7 m within 0.1 m of (0.4, 0.3): success and the end. The hand, never holding
  // the ball, still earns guide = 100 x its approach to the ball's initial top since last step.
  const double prev_d = (HandOf(r) - top).norm();
  Place(*e, {0.45, 0.25, 0.65}, {0, 0, -5.0});
  r = e->Step(kZero);
  CHECK(r.terminated);
  CHECK(r.info.success);
  testing::CheckRewardIs(r, {{"ctrl", 0.0},
                             {"guide", 100.0 * (prev_d - (HandOf(r) - top).norm())},
                             {"success_bonus", 100.0}});
}

TEST_CASE("jaco-toss: a low apex, a landing off the window, a carried ball are failures") {
  SUBCASE("apex 0.8 m short of 2 m") {
    auto e = ResetWithBall(kJacoTossTask, "", false, {0.4, 0.3, 0.8}, {0, 0, 2.0});
    e->Step(kZero);              // released
    Place(*e, {0.4, 0.3, 1.2});  // at rest: the maximum, then the apex step
    e->Step(kZero);
    const env::StepResult r = e->Step(kZero);
    const double z = BallOf(r).z();
    CHECK(Term(r, "up") == doctest::Approx(50.0 * (1.0 - std::abs(2.0 - z) / 2.0)));
    CHECK(r.terminated);
    CHECK_FALSE(r.info.success);
  }
  SUBCASE("falls back 0.15 m off in x") {
    auto e = kJacoTossTask.make(Options("", false, false));
    TossToFalling(*e, 2.0);
    Place(*e, {0.55, 0.3, 0.6}, {0, 0, -5.0});
    const env::StepResult r = e->Step(kZero);
    CHECK(r.terminated);
    CHECK_FALSE(r.info.success);
    CHECK(Term(r, "success_bonus") == 0.0);
  }
  SUBCASE("carried above the release height in the hand") {
    // release height lowered under the hand point so the ball can be in hand above it
    auto e = ResetWithBall(kJacoTossTask, "release_height=0.2", false, InHand());
    const env::StepResult r = e->Step(kZero);
    REQUIRE(Dist(r) < 0.10);
    REQUIRE(BallOf(r).z() > 0.2);
    CHECK(r.terminated);
    CHECK(Term(r, "release") == 0.0);
    CHECK(Term(r, "pick") == doctest::Approx(200.0 * 0.2));  // capped at the release height
  }
}

TEST_CASE("jaco-hit: a touch at the wrong height fails; a good one, then the target, succeeds") {
  SUBCASE("wrong height") {
    auto e = ResetWithBall(kJacoHitTask, "", false, InHand());
    const env::StepResult r = e->Step(kZero);
    REQUIRE(Dist(r) < 0.12);
    CHECK(Term(r, "hit") == doctest::Approx(100.0 * (1.0 - std::abs(BallOf(r).z() - 1.0))));
    CHECK(r.terminated);
    CHECK_FALSE(r.info.success);
  }
  SUBCASE("good touch (hit height at the hand), x speed penalty, target") {
    auto e = ResetWithBall(kJacoHitTask, "hit_height=0.3", false, InHand(), {0, 2.0, 0});
    env::StepResult r = e->Step(kZero);
    REQUIRE(Dist(r) < 0.12);
    const double z = BallOf(r).z();
    REQUIRE(std::abs(z - 0.3) < 0.1);
    CHECK(Term(r, "hit") == doctest::Approx(100.0 * (1.0 - std::abs(z - 0.3)) + 100.0));
    CHECK_FALSE(r.terminated);
    // flying toward the wall at 1.5 m/s in x: x_vel = -|dx / dt|
    const Vector3d p(0.4, 1.0, 1.0);
    Place(*e, p, {1.5, 3.0, 0.0});
    r = e->Step(kZero);
    CHECK(Term(r, "hit") == 0.0);  // once
    CHECK(Term(r, "x_vel") == doctest::Approx(-std::abs(BallOf(r).x() - p.x()) / 0.008));
    // ballistic and touching nothing: the x speed stays 1.5 m/s over the step, to rounding
    CHECK(std::abs(Term(r, "x_vel") + 1.5) <= 1e-9);
    CHECK(Term(r, "target") == 0.0);
    CHECK_FALSE(r.terminated);
    // within 0.2 m of the target (0.4, 2.0, 1.2): +200, +1000, success, the end
    Place(*e, {0.4, 1.85, 1.2});
    r = e->Step(kZero);
    CHECK(Term(r, "target") == 200.0);
    CHECK(Term(r, "success_bonus") == 1000.0);
    CHECK(Term(r, "return") == 0.0);
    CHECK(r.info.success);
    CHECK(r.terminated);
  }
  SUBCASE("good touch, then landing: partial credit from the closest approach") {
    auto e = ResetWithBall(kJacoHitTask, "hit_height=0.3", false, InHand());
    e->Step(kZero);
    Place(*e, {0.4, 1.0, 1.2});  // 1 m from the target
    env::StepResult r = e->Step(kZero);
    const double d1 = (BallOf(r) - Vector3d(0.4, 2.0, 1.2)).norm();
    Place(*e, {0.4, 0.5, 0.05});  // on the ground, farther away
    r = e->Step(kZero);
    CHECK(r.terminated);
    CHECK_FALSE(r.info.success);
    CHECK(Term(r, "target") == doctest::Approx(200.0 * (2.0 - d1) / 2.0));
  }
}

// The serve episode of tasks.md 7.7, staged: pick, release, apex, good toss, hit, target.
struct ServeStages {
  std::vector<env::StepResult> steps;
  std::vector<int> next;  // NextPrimitive after each step
  std::vector<bool> toss_done, hit_done;
};
ServeStages RunServeStages(env::ComplexEnv& e) {
  ServeStages s;
  // p with a NaN: no placement, the ball flies on
  auto step = [&](const Vector3d& p, const Vector3d& v) {
    if (p.allFinite()) Place(e, p, v);
    s.steps.push_back(e.Step(kZero));
    s.next.push_back(e.NextPrimitive(s.steps.back().obs, s.next.back()));
    s.toss_done.push_back(e.PrimitiveDone(kServeToss, s.steps.back().obs, false));
    s.hit_done.push_back(e.PrimitiveDone(kServeHit, s.steps.back().obs, false));
  };
  const Eigen::VectorXd ob0 = e.Reset(0);
  s.next.push_back(e.NextPrimitive(ob0, -1));
  e.PrimitiveDone(kServeToss, ob0, true);
  step(InHand(), Vector3d::Zero());                 // 0: picked
  step({0.4, 0.3, 0.8}, {0, 0, 5.0});               // 1: released
  step({0.4, 0.3, 1.2}, {0, 0, 3.0});               // 2: rising
  step({0.42, 0.31, 1.98}, Vector3d::Zero());       // 3: at rest near 2 m, the maximum
  step(Vector3d::Constant(NAN), Vector3d::Zero());  // 4: the apex step, falling
  step({0.43, 0.32, 0.85}, {0, 0, -4.0});           // 5: good toss (below 0.9 m over the start)
  step(InHand(), {0, 2.0, 0});                      // 6: good touch (hit_height 0.3)
  step({0.4, 1.0, 1.0}, {0.5, 3.0, 0});             // 7: flying
  step({0.4, 1.93, 1.21}, Vector3d::Zero());        // 8: at the target
  s.next.erase(s.next.begin());
  return s;
}

TEST_CASE("jaco-serve: dense terms along a constructed toss-then-hit episode") {
  auto e = kJacoServeTask.make(Options("hit_height=0.3", true, false));
  const ServeStages s = RunServeStages(*e);
  REQUIRE(s.steps.size() == 9);
  for (size_t i = 0; i < s.steps.size(); ++i) {
    CAPTURE(i);
    CHECK(s.steps[i].reward == env::SumInOrder(s.steps[i].info.reward_terms));
    CHECK(s.steps[i].terminated == (i == 8));
    CHECK(s.steps[i].info.success == (i == 8));
  }
  CHECK(Term(s.steps[0], "pick") == doctest::Approx(200.0 * BallOf(s.steps[0]).z()));
  CHECK(Term(s.steps[1], "release") == 50.0);
  CHECK(Term(s.steps[1], "pick") == 0.0);
  for (int i : {2, 3}) CHECK(Term(s.steps[i], "up") == 0.0);
  const double z4 = BallOf(s.steps[4]).z();
  CHECK(Term(s.steps[4], "up") == doctest::Approx(50.0 * (1 - std::abs(2 - z4) / 2) + 50.0));
  CHECK(Term(s.steps[5], "success_toss") == 100.0);
  const Vector3d b6 = BallOf(s.steps[6]);
  CHECK(Term(s.steps[6], "hit") == doctest::Approx(100.0 * (1 - std::abs(b6.z() - 0.3)) + 100.0));
  CHECK(Term(s.steps[6], "success_toss") == 0.0);  // latched, paid once
  // position stability: while picked and not yet hit (the hit step still pays: the term comes
  // before the hit test in the reference's order)
  for (int i : {0, 1, 2, 3, 4, 5, 6}) CHECK(Term(s.steps[i], "pos_stable") != 0.0);
  for (int i : {7, 8}) CHECK(Term(s.steps[i], "pos_stable") == 0.0);
  CHECK(Term(s.steps[7], "x_vel") ==
        doctest::Approx(-std::abs(BallOf(s.steps[7]).x() - 0.4) / 0.008));
  CHECK(Term(s.steps[8], "target") == 200.0);
  CHECK(Term(s.steps[8], "success_bonus") == 1000.0);
  for (const auto& r : s.steps) CHECK(Term(r, "return") == 0.0);
}

TEST_CASE("jaco-serve: meta-policy toss until the release, then hit; completion tests") {
  auto e = kJacoServeTask.make(Options("hit_height=0.3", false, false));
  const ServeStages s = RunServeStages(*e);
  // 'toss' until the ball is released (stage 1), 'hit' from then on
  CHECK(s.next == std::vector<int>{kServeToss, kServeHit, kServeHit, kServeHit, kServeHit,
                                   kServeHit, kServeHit, kServeHit, kServeHit});
  // toss completes when the ball is above release_height 0.7 (ob[11])
  for (size_t i = 0; i < s.steps.size(); ++i)
    CHECK(s.toss_done[i] == (BallOf(s.steps[i]).z() > 0.7));
  // hit completes within 0.1 m of the target: only the last stage
  CHECK(s.hit_done ==
        std::vector<bool>{false, false, false, false, false, false, false, false, true});
  // sparse: 1 on the target-hit step only (max 1 per episode)
  double total = 0;
  for (size_t i = 0; i < s.steps.size(); ++i) {
    CHECK(s.steps[i].info.reward_terms.size() == 1);
    CHECK(s.steps[i].reward == (i == 8 ? 1.0 : 0.0));
    total += s.steps[i].reward;
  }
  CHECK(total == 1.0);
  CHECK(e->spec().primitives == std::vector<std::string>{"jaco-toss", "jaco-hit"});
  CHECK(ServeNextPrimitive(false) == kServeToss);
  CHECK(ServeNextPrimitive(true) == kServeHit);
  // a new episode starts with 'toss' again
  CHECK(e->NextPrimitive(e->Reset(1), -1) == kServeToss);
}

TEST_CASE("jaco-serve: failures (drop, carried, low apex, touch at the wrong height)") {
  SUBCASE("touch at the wrong height") {
    auto e = kJacoServeTask.make(Options("", true, false));
    TossToFalling(*e, 5.0);
    Place(*e, InHand());
    const env::StepResult r = e->Step(kZero);
    CHECK(Term(r, "hit") == doctest::Approx(100.0 * (1.0 - std::abs(BallOf(r).z() - 1.0))));
    CHECK(r.terminated);
    CHECK_FALSE(r.info.success);
  }
  SUBCASE("a touch before the apex is not a hit") {
    auto e = ResetWithBall(kJacoServeTask, "hit_height=0.3", true, InHand());
    const env::StepResult r = e->Step(kZero);
    CHECK(Term(r, "hit") == 0.0);
    CHECK_FALSE(r.terminated);
  }
  SUBCASE("picked then dropped") {
    auto e = ResetWithBall(kJacoServeTask, "", true, InHand());
    e->Step(kZero);
    Place(*e, {0.8, -0.2, kBallRadius});
    CHECK(e->Step(kZero).terminated);
  }
  SUBCASE("low apex") {
    auto e = ResetWithBall(kJacoServeTask, "", true, {0.4, 0.3, 0.8}, {0, 0, 2.0});
    e->Step(kZero);
    Place(*e, {0.4, 0.3, 1.0});
    e->Step(kZero);  // the maximum
    const env::StepResult r = e->Step(kZero);
    CHECK(r.terminated);
    CHECK(Term(r, "up") > 0.0);
    CHECK_FALSE(r.info.success);
  }
}

TEST_CASE("jaco-serve: reset ranges, episode limit, config errors") {
  auto e = kJacoServeTask.make({});
  CHECK(e->spec().max_episode_steps == 300);
  CHECK(e->spec().obs_dim == 39);
  Vector3d lo = Vector3d::Constant(1e9), hi = Vector3d::Constant(-1e9);
  double joint_max = 0;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    const Eigen::VectorXd ob = e->Reset(seed);
    lo = lo.cwiseMin(ob.segment<3>(9));
    hi = hi.cwiseMax(ob.segment<3>(9));
    joint_max = std::max(joint_max, ob.head(9).cwiseAbs().maxCoeff());
    CHECK(ob[11] == doctest::Approx(kBallRadius));
    // U(+-0.005) on every qvel, the ball's included, and nothing added (toss adds a second draw)
    CHECK(ob.segment(12, 12).cwiseAbs().maxCoeff() <= 0.005);
  }
  CHECK(lo.x() >= 0.36);
  CHECK(hi.x() <= 0.44);
  CHECK(lo.y() >= 0.26);
  CHECK(hi.y() <= 0.34);
  CHECK(hi.x() - lo.x() > 0.04);  // spread over the range, not a constant
  CHECK(hi.y() - lo.y() > 0.04);
  CHECK(joint_max <= 0.005);
  CHECK(joint_max > 0.002);
  CHECK_THROWS_AS(kJacoServeTask.make(Options("release_height=3")), InputError);
  CHECK_THROWS_AS(kJacoServeTask.make(Options("hit_heigt=1")), InputError);
}

}  // namespace
}  // namespace sb::tasks
