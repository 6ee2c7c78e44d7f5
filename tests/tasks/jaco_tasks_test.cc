// The Jaco tasks (tasks.md 5-7): model numbers, the hand point, observation layouts, reset
// ranges, the Catch throw's arc, completion rules, determinism and bad actions.
#include <doctest/doctest.h>

#include <cmath>

#include "common/error.h"
#include "env/observation.h"
#include "tasks/jaco_catch.h"
#include "tasks/jaco_completion.h"
#include "tasks/jaco_pick.h"
#include "tasks/jaco_toss.h"
#include "tasks/jaco_world.h"
#include "tests/tasks/task_test_util.h"

namespace sb::tasks {
namespace {

using testing::Options;

std::unique_ptr<env::Env> Make(const std::string& name, const TaskOptions& o = {}) {
  if (name == "jaco-pick") return MakeJacoPick(o);
  if (name == "jaco-catch") return MakeJacoCatch(o);
  if (name == "jaco-toss") return MakeJacoToss(o);
  if (name == "jaco-hit") return MakeJacoHit(o);
  if (name == "jaco-repetitive-pick") return MakeJacoKeepPick(o);
  return MakeJacoKeepCatch(o);
}
const char* kNames[] = {"jaco-pick", "jaco-catch",           "jaco-toss",
                        "jaco-hit",  "jaco-repetitive-pick", "jaco-repetitive-catch"};

TEST_CASE("jaco model: masses, gears and limits as the reference compiles them") {
  JacoWorld w(JacoSceneSpec{});
  const physics::RobotModel& m = w.model();
  CHECK(m.links[m.LinkIndex("jaco_link_2")].mass == doctest::Approx(1.85031).epsilon(1e-5));
  CHECK(m.links[m.LinkIndex("jaco_link_hand")].mass == doctest::Approx(0.58074).epsilon(1e-5));
  CHECK(m.links[m.LinkIndex("jaco_link_finger_1")].mass ==
        doctest::Approx(0.0379077).epsilon(1e-5));
  const double gears[] = {50, 100, 100, 50, 50, 50, 10, 10, 10};
  for (int a = 0; a < 9; ++a) {
    const physics::JointSpec& j = m.joints[m.actuator_joints[a]];
    CHECK(j.actuator->gear == gears[a]);
    CHECK(j.damping == 0.2);
    CHECK(j.armature == 0.01);
    CHECK(j.limited == (a >= 6));
    if (a >= 6) CHECK(j.upper == doctest::Approx(0.698132));
  }
}

TEST_CASE("jaco world: the hand point at the zero pose is the reference's (within 5 mm)") {
  JacoWorld w(JacoSceneSpec{});
  const Eigen::Vector3d p = w.HandPos();
  CHECK((p - Eigen::Vector3d(0.39632, 0.23454, 0.28153)).norm() < 0.005);
  CHECK((w.kinematics().HandPoint(Eigen::VectorXd::Zero(9)) - p).norm() < 1e-9);
  CHECK((w.BasePoint() - Eigen::Vector3d(0, 0.000451919, 0.32707)).norm() < 1e-6);
}

TEST_CASE("jaco tasks: spec layout, reset, determinism, bad actions") {
  for (const char* name_c : kNames) {
    const std::string name = name_c;
    CAPTURE(name);
    auto e = Make(name);
    const env::EnvSpec& s = e->spec();
    const bool rot =
        name.find("toss") == std::string::npos && name.find("hit") == std::string::npos;
    CHECK(s.obs_dim == (rot ? 49 : 39));
    CHECK(s.act_dim == 9);
    CHECK(s.dt == 0.008);
    CHECK_NOTHROW(env::CheckGroupsTile(s));
    CHECK(s.FindGroup("joint")->size == (rot ? 31 : 24));
    CHECK(s.FindGroup("acc")->size == (rot ? 15 : 12));
    CHECK(s.FindGroup("hand")->size == 3);
    const bool complex = name.find("repetitive") != std::string::npos;
    CHECK(s.max_episode_steps == (complex ? 1000 : 200));
    const testing::Record a = testing::RunEpisode(*e, 5, 30);
    const testing::Record b = testing::RunEpisode(*e, 5, 30);
    REQUIRE(a.obs.size() == b.obs.size());
    int mismatches = 0;
    for (size_t i = 0; i < a.obs.size(); ++i) mismatches += a.obs[i] != b.obs[i];
    CHECK(mismatches == 0);
    CHECK(a.rewards == b.rewards);
    const testing::Record c = testing::RunEpisode(*e, 6, 1);
    CHECK(c.obs[0] != a.obs[0]);
    e->Reset(1);
    CHECK_THROWS_AS(e->Step(Eigen::VectorXd::Zero(8)), InputError);
    Eigen::VectorXd bad = Eigen::VectorXd::Zero(9);
    bad[2] = NAN;
    CHECK_THROWS_AS(e->Step(bad), InputError);
    CHECK(e->elapsed_steps() == 0);
  }
}

TEST_CASE("jaco-pick: the box resets in [0.5, 0.6] x [0.2, 0.3] on the table") {
  auto e = MakeJacoPick({});
  for (uint64_t seed = 0; seed < 5; ++seed) {
    auto& sim = testing::Sim(*e).simulation();
    e->Reset(seed);
    (void)sim;
    // the reset box placement happens before the 10 random steps; check the observation right
    // after a reset without them
    auto quiet = MakeJacoPick(Options("random_steps=0"));
    const Eigen::VectorXd ob = quiet->Reset(seed);
    CHECK(ob[9] >= 0.5);
    CHECK(ob[9] <= 0.6);
    CHECK(ob[10] >= 0.2);
    CHECK(ob[10] <= 0.3);
    CHECK(ob[11] == doctest::Approx(0.03).epsilon(1e-3));
  }
}

TEST_CASE("jaco-catch: the thrown cube flies the 110 N push's ballistic arc") {
  // no noise, no random steps, aim offsets (0.45, 0.35): the cube starts at rest at (0, 2, 1.5)
  auto e = MakeJacoCatch(Options("", false, false));
  Eigen::VectorXd ob = e->Reset(0);
  const Eigen::Vector3d p0(0.0, 2.0, 1.5), g(0, 0, -9.81);
  const Eigen::Vector3d d =
      Eigen::Vector3d(0, 0.000451919, 0.32707) + Eigen::Vector3d(0.45, 0.35, 1.0) - p0;
  const Eigen::Vector3d a = 110.0 * d.normalized() / kCubeMass + g;
  const double tp = 0.008;  // push duration (one env step)
  int steps = 0;
  while (steps < 37) {
    ob = e->Step(Eigen::VectorXd::Zero(9)).obs;
    ++steps;
  }
  const double t = tp + 0.008 * steps;  // 0.304 s after the push began
  const Eigen::Vector3d v1 = a * tp, p1 = p0 + 0.5 * a * tp * tp;
  const Eigen::Vector3d expected = p1 + v1 * (t - tp) + 0.5 * g * (t - tp) * (t - tp);
  MESSAGE("cube at " << ob.segment<3>(9).transpose() << ", arc " << expected.transpose());
  CHECK((ob.segment<3>(9) - expected).norm() < 0.03);
}

TEST_CASE("jaco completion rules on constructed observations") {
  Eigen::VectorXd ob = Eigen::VectorXd::Zero(49);
  ob.tail<3>() = Eigen::Vector3d(0.5, 0.2, 0.3);
  ob.segment<3>(9) = Eigen::Vector3d(0.5, 0.2, 0.28);  // in hand, in the air
  HoldCompletion pick(HoldCompletion::kPick, 3);
  CHECK_FALSE(pick.Update(ob, true));
  CHECK_FALSE(pick.Update(ob, false));
  CHECK(pick.Update(ob, false));
  HoldCompletion pick2(HoldCompletion::kPick, 3);
  pick2.Update(ob, true);
  Eigen::VectorXd away = ob;
  away.segment<3>(9) = Eigen::Vector3d(0.5, 0.4, 0.28);  // out of the hand: chance lost
  CHECK_FALSE(pick2.Update(away, false));
  CHECK_FALSE(pick2.Update(ob, false));
  CHECK_FALSE(pick2.Update(ob, false));
  HoldCompletion c(HoldCompletion::kCatch, 3);
  c.Update(ob, true);
  CHECK_FALSE(c.Update(away, false));  // left the hand in mid-air: still counting
  c.Update(ob, false);
  CHECK(c.Update(ob, false));
  Eigen::VectorXd ball = Eigen::VectorXd::Zero(39);
  ball[11] = 0.71;
  CHECK(TossDone(ball));
  ball.segment<3>(9) = Eigen::Vector3d(0.4, 1.95, 1.2);
  CHECK(HitDone(ball, {0.4, 2.0, 1.2}));
  CHECK_FALSE(HitDone(ball, {0.4, 2.2, 1.2}));
  auto keep = MakeJacoKeepPick({});
  CHECK(keep->NextPrimitive(keep->Reset(0), -1) == 0);
  CHECK(keep->spec().primitives == std::vector<std::string>{"jaco-pick"});
}

TEST_CASE(
    "jaco-repetitive-pick: sparse by default, the reference's dense terms behind the switch") {
  auto sparse = MakeJacoKeepPick({});
  sparse->Reset(0);
  CHECK(sparse->Step(Eigen::VectorXd::Zero(9)).info.reward_terms.size() == 1);
  auto dense = MakeJacoKeepPick(Options("", true));
  dense->Reset(0);
  const env::StepResult r = dense->Step(Eigen::VectorXd::Zero(9));
  CHECK(r.info.reward_terms.size() == 5);
  CHECK(testing::Term(r, "ctrl") < 0.0);
}

}  // namespace
}  // namespace sb::tasks
