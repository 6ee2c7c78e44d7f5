// The Jaco tasks (tasks.md 5-7): model numbers (masses, COMs, inertia tensors, object inertias),
// the hand point, observation layouts, reset ranges of every task, the Catch throw's arc and aim,
// completion rules and the repetitive tasks' sequencing, scenes, determinism and bad actions.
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
  if (name == "jaco-pick") return kJacoPickTask.make(o);
  if (name == "jaco-catch") return kJacoCatchTask.make(o);
  if (name == "jaco-toss") return kJacoTossTask.make(o);
  if (name == "jaco-hit") return kJacoHitTask.make(o);
  if (name == "jaco-repetitive-pick") return kJacoKeepPickTask.make(o);
  return kJacoKeepCatchTask.make(o);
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
  // the reset box placement happens before the 10 random steps; check the observation right
  // after a reset without them
  auto quiet = kJacoPickTask.make(Options("random_steps=0"));
  for (uint64_t seed = 0; seed < 5; ++seed) {
    const Eigen::VectorXd ob = quiet->Reset(seed);
    CHECK(ob[9] >= 0.5);
    CHECK(ob[9] <= 0.6);
    CHECK(ob[10] >= 0.2);
    CHECK(ob[10] <= 0.3);
    // set to the cube's half size and read straight back: no physics step in between
    CHECK(std::abs(ob[11] - 0.03) <= 1e-12);
  }
}

TEST_CASE("jaco-catch: the thrown cube flies the 110 N push's ballistic arc") {
  // no noise, no random steps, aim offsets (0.45, 0.35): the cube starts at rest at (0, 2, 1.5)
  auto e = kJacoCatchTask.make(Options("", false, false));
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
  auto keep = kJacoKeepPickTask.make({});
  CHECK(keep->NextPrimitive(keep->Reset(0), -1) == 0);
  CHECK(keep->spec().primitives == std::vector<std::string>{"jaco-pick"});
}

TEST_CASE(
    "jaco-repetitive-pick: sparse by default, the reference's dense terms behind the switch") {
  auto sparse = kJacoKeepPickTask.make({});
  sparse->Reset(0);
  CHECK(sparse->Step(Eigen::VectorXd::Zero(9)).info.reward_terms.size() == 1);
  auto dense = kJacoKeepPickTask.make(Options("", true));
  dense->Reset(0);
  const env::StepResult r = dense->Step(Eigen::VectorXd::Zero(9));
  CHECK(r.info.reward_terms.size() == 5);
  // the zero action leaves only the speed and acceleration penalty, -1e-8 (mean |qvel| + mean
  // |qacc|) at ctrl_reward 1e-4: negative, and tiny
  CHECK(testing::Term(r, "ctrl") < 0.0);
  CHECK(testing::Term(r, "ctrl") > -1e-5);
}

}  // namespace
}  // namespace sb::tasks

namespace sb::tasks {
namespace {

using testing::Options;

// tasks.md 5.3: compiled mass, COM (ipos), principal axes (iquat, w x y z) and moments.
struct RefInertia {
  const char* link;
  double mass;
  Eigen::Vector3d com;
  Eigen::Vector4d iquat;
  Eigen::Vector3d diag;
};
const RefInertia kRefInertia[] = {
    {"jaco_link_base",
     2.75964,
     {-8.96e-09, 0.000128962, -0.0673362},
     {1, -0.000683035, 0, 0},
     {0.0418264, 0.0418151, 0.00259649}},
    {"jaco_link_1",
     0.613151,
     {-1.14317e-06, 0.0102141, -0.0637045},
     {0.702792, 0.0778988, -0.0778994, 0.702813},
     {0.00149348, 0.00144012, 0.000401632}},
    {"jaco_link_2",
     1.85031,
     {0.206657, -1.55187e-07, -0.030675},
     {8.97411e-06, 0.707331, 5.06696e-06, 0.706883},
     {0.0402753, 0.0398125, 0.00121953}},
    {"jaco_link_3",
     0.70372,
     {0.0847979, -1.18469e-07, -0.020283},
     {2.33799e-05, 0.694869, 1.96996e-05, 0.719136},
     {0.00386732, 0.00373181, 0.000358773}},
    {"jaco_link_4",
     0.227408,
     {0.00914824, 4.53141e-08, -0.0370941},
     {0.971237, -1.92989e-05, -0.238115, 3.23646e-05},
     {0.000176463, 0.00017225, 0.000108303}},
    {"jaco_link_5",
     0.227408,
     {0.00914824, 4.53141e-08, -0.0370941},
     {0.971237, -1.92989e-05, -0.238115, 3.23646e-05},
     {0.000176463, 0.00017225, 0.000108303}},
    {"jaco_link_hand",
     0.58074,
     {0.0036132, -6.2241e-05, -0.0583749},
     {0.669114, -0.237618, -0.23799, 0.66271},
     {0.000817146, 0.000671192, 0.000606807}},
    {"jaco_link_finger_1",
     0.0379077,
     {0.0485761, -0.000715511, 2.09499e-08},
     {0.507589, 0.507348, 0.492543, 0.492294},
     {4.00709e-05, 4.00528e-05, 2.156e-06}},
    {"jaco_link_finger_2",
     0.0379077,
     {0.0485761, -0.000715511, 2.09499e-08},
     {0.507589, 0.507348, 0.492543, 0.492294},
     {4.00709e-05, 4.00528e-05, 2.156e-06}},
    {"jaco_link_finger_3",
     0.0379077,
     {0.0485761, -0.000715511, 2.09499e-08},
     {0.507589, 0.507348, 0.492543, 0.492294},
     {4.00709e-05, 4.00528e-05, 2.156e-06}},
};

// The rotational inertia about the COM in the link frame: R diag(I) R^T.
Eigen::Matrix3d LinkFrameInertia(const Eigen::Quaterniond& q, const Eigen::Vector3d& diag) {
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  return R * diag.asDiagonal() * R.transpose();
}

TEST_CASE("jaco model: every link's mass, COM and inertia tensor are the reference's") {
  JacoWorld w(JacoSceneSpec{});
  const physics::RobotModel& m = w.model();
  for (const RefInertia& ref : kRefInertia) {
    CAPTURE(ref.link);
    const int i = m.LinkIndex(ref.link);
    REQUIRE(i >= 0);
    const physics::LinkSpec& l = m.links[i];
    CHECK(l.mass == doctest::Approx(ref.mass).epsilon(1e-5));
    CHECK((l.X_LI.p - ref.com).norm() < 1e-6);
    // the full tensor, so that near-equal moments (finger, base) with swapped axes still agree
    const Eigen::Matrix3d I_ref = LinkFrameInertia(
        Eigen::Quaterniond(ref.iquat[0], ref.iquat[1], ref.iquat[2], ref.iquat[3]), ref.diag);
    const Eigen::Matrix3d I_ours = LinkFrameInertia(l.X_LI.q, l.inertia_diag);
    CHECK((I_ours - I_ref).cwiseAbs().maxCoeff() < 2e-5 * I_ref.maxCoeff());
    CHECK(l.inertia_diag.sum() == doctest::Approx(ref.diag.sum()).epsilon(1e-5));
  }
}

TEST_CASE("jaco objects: a torque spins the cube and the ball as their compiled inertias say") {
  // tasks.md 5.4: cube 1.296e-4, ball 1.71573e-4 kg m^2 on every axis; free flight, no contact
  for (const JacoObject kind : {JacoObject::kCube, JacoObject::kBall}) {
    JacoSceneSpec scene;
    scene.object = kind;
    scene.object_pos = {0.0, -1.0, 1.5};
    JacoWorld w(scene);
    const double inertia = kind == JacoObject::kCube ? 1.296e-4 : 1.71573e-4;
    const Eigen::Vector3d tau(1e-3, -2e-3, 0.5e-3);  // N m
    w.sim().SetExternalWrench(w.object(), Eigen::Vector3d::Zero(), tau);
    REQUIRE(w.Simulate(Eigen::VectorXd::Zero(kJacoNu)));
    // body-frame rate; the rotation over 8 ms at < 0.2 rad/s is negligible
    const Eigen::Vector3d wb = w.qvel().segment<3>(12);
    CHECK((wb - tau * kJacoDt / inertia).norm() < 0.01 * (tau * kJacoDt / inertia).norm());
    // and the weight: free fall of g over the step
    CHECK(w.qvel()[11] == doctest::Approx(-9.81 * kJacoDt).epsilon(1e-6));
  }
}

// Per-axis range of a vector over seeds.
struct Range {
  Eigen::VectorXd lo, hi;
  void Add(const Eigen::VectorXd& x) {
    if (lo.size() == 0) {
      lo = hi = x;
      return;
    }
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
};

TEST_CASE("jaco reset ranges: arm noise, object placement and velocity noise of every task") {
  constexpr int kSeeds = 16;
  SUBCASE("jaco-pick and jaco-repetitive-pick: cube on [0.5, 0.6] x [0.2, 0.3]") {
    for (const bool keep : {false, true}) {
      CAPTURE(keep);
      auto e =
          keep ? MakeTask("jaco-repetitive-pick") : kJacoPickTask.make(Options("random_steps=0"));
      const double r = keep ? 0.005 : 0.01;
      Range arm, box, vel;
      for (int s = 0; s < kSeeds; ++s) {
        const Eigen::VectorXd ob = e->Reset(s);
        arm.Add(ob.head(9));
        box.Add(ob.segment<3>(9));
        vel.Add(ob.segment(16, 15));
        CHECK(ob[11] == doctest::Approx(kCubeHalfSize));
        CHECK(ob.segment<3>(13).cwiseAbs().maxCoeff() <= 1.01 * r);  // quaternion noise
      }
      CHECK(arm.lo.minCoeff() >= -r);
      CHECK(arm.hi.maxCoeff() <= r);
      CHECK(arm.hi.maxCoeff() > 0.5 * r);
      CHECK(box.lo.x() >= 0.5);
      CHECK(box.hi.x() <= 0.6);
      CHECK(box.lo.y() >= 0.2);
      CHECK(box.hi.y() <= 0.3);
      CHECK(box.hi.x() - box.lo.x() > 0.05);
      CHECK(box.hi.y() - box.lo.y() > 0.05);
      CHECK(vel.lo.minCoeff() >= -r);
      CHECK(vel.hi.maxCoeff() <= r);
    }
  }
  SUBCASE("jaco-catch: the throw's aim offsets dx in [0.4, 0.5], dy in [0.3, 0.4]") {
    // no reset noise, so the push alone sets the cube's velocity; the aim is still random
    auto e = kJacoCatchTask.make(Options("random_steps=0,init_randomness=0"));
    const Eigen::Vector3d p0(0.0, 2.0, 1.5), base(0.0, 0.000451919, 0.32707);
    Range aim;
    for (int s = 0; s < kSeeds; ++s) {
      const Eigen::VectorXd ob = e->Reset(s);
      // after the one push step: v = (110 N d / |d| / m + g) 8 ms
      const Eigen::Vector3d v = ob.segment<3>(25);
      const Eigen::Vector3d push = (v / kJacoDt - Eigen::Vector3d(0, 0, -9.81)) * kCubeMass;
      CHECK(push.norm() == doctest::Approx(110.0).epsilon(1e-6));
      // d = base + (dx, dy, 1) - p0, whose z component is known
      const Eigen::Vector3d d = push * ((base.z() + 1.0 - p0.z()) / push.z());
      const Eigen::Vector2d offsets(d.x() - base.x() + p0.x(), d.y() - base.y() + p0.y());
      aim.Add(offsets);
    }
    CHECK(aim.lo[0] >= 0.4 - 1e-6);
    CHECK(aim.hi[0] <= 0.5 + 1e-6);
    CHECK(aim.lo[1] >= 0.3 - 1e-6);
    CHECK(aim.hi[1] <= 0.4 + 1e-6);
    CHECK(aim.hi[0] - aim.lo[0] > 0.05);
    CHECK(aim.hi[1] - aim.lo[1] > 0.05);
  }
  SUBCASE("jaco-repetitive-catch: the first box hangs at (0, 2, 1.5), no throw at reset") {
    auto e = MakeTask("jaco-repetitive-catch");
    Range arm, vel;
    for (int s = 0; s < kSeeds; ++s) {
      const Eigen::VectorXd ob = e->Reset(s);
      CHECK((ob.segment<3>(9) - Eigen::Vector3d(0.0, 2.0, 1.5)).norm() < 1e-12);
      CHECK(ob.segment<3>(13).cwiseAbs().maxCoeff() <= 0.00505);
      arm.Add(ob.head(9));
      vel.Add(ob.segment(16, 15));
    }
    CHECK(arm.lo.minCoeff() >= -0.005);
    CHECK(arm.hi.maxCoeff() <= 0.005);
    CHECK(vel.lo.minCoeff() >= -0.005);
    CHECK(vel.hi.maxCoeff() <= 0.005);
    CHECK(vel.hi.maxCoeff() > 0.0025);
  }
  SUBCASE("jaco-toss: ball at (0.4 +- 0.04, 0.3 +- 0.04, 0.04), velocity noise twice 0.005") {
    auto e = kJacoTossTask.make({});
    Range arm, ball, bv;
    for (int s = 0; s < kSeeds; ++s) {
      const Eigen::VectorXd ob = e->Reset(s);
      arm.Add(ob.head(9));
      ball.Add(ob.segment<3>(9));
      bv.Add(ob.segment<3>(21));
      CHECK(ob[11] == doctest::Approx(kBallRadius));
    }
    CHECK(arm.lo.minCoeff() >= -0.005);
    CHECK(arm.hi.maxCoeff() <= 0.005);
    CHECK(ball.lo.x() >= 0.36);
    CHECK(ball.hi.x() <= 0.44);
    CHECK(ball.lo.y() >= 0.26);
    CHECK(ball.hi.y() <= 0.34);
    CHECK(ball.hi.x() - ball.lo.x() > 0.04);
    CHECK(bv.lo.minCoeff() >= -0.01);
    CHECK(bv.hi.maxCoeff() <= 0.01);
    CHECK(bv.hi.maxCoeff() > 0.005);  // the two draws add up beyond one bound
  }
  SUBCASE("jaco-hit: ball at (0.4, 0.3, 2.0) + U(+-0.1)^3, velocity + U(+-0.1)^3") {
    auto e = kJacoHitTask.make(Options("random_steps=0"));
    Range ball, bv;
    for (int s = 0; s < kSeeds; ++s) {
      const Eigen::VectorXd ob = e->Reset(s);
      ball.Add(ob.segment<3>(9) - Eigen::Vector3d(0.4, 0.3, 2.0));
      bv.Add(ob.segment<3>(21));
      CHECK(ob.head(9).cwiseAbs().maxCoeff() <= 0.005);
    }
    CHECK(ball.lo.minCoeff() >= -0.1);
    CHECK(ball.hi.maxCoeff() <= 0.1);
    CHECK((ball.hi - ball.lo).minCoeff() > 0.1);
    CHECK(bv.lo.minCoeff() >= -0.105);
    CHECK(bv.hi.maxCoeff() <= 0.105);
    CHECK((bv.hi - bv.lo).minCoeff() > 0.1);
    // with its 10 random steps the ball has fallen 0.08 s before the first observation
    auto full = kJacoHitTask.make({});
    const Eigen::VectorXd ob = full->Reset(0);
    CHECK(ob[11] < 1.99);
    CHECK(ob[23] < -0.6);  // about g 0.08 s downward
  }
}

TEST_CASE("jaco repetitive tasks: meta-policy and completion tests on constructed sequences") {
  // a 49-d observation with the box at `box` and the hand at (0.5, 0.2, 0.3)
  auto Ob = [](const Eigen::Vector3d& box) {
    Eigen::VectorXd ob = Eigen::VectorXd::Zero(49);
    ob.segment<3>(9) = box;
    ob.tail<3>() = Eigen::Vector3d(0.5, 0.2, 0.3);
    return ob;
  };
  const Eigen::VectorXd held = Ob({0.5, 0.2, 0.27}), away = Ob({0.5, 0.35, 0.27}),
                        ground = Ob({0.5, 0.35, 0.03});
  for (const char* name : {"jaco-repetitive-pick", "jaco-repetitive-catch"}) {
    CAPTURE(name);
    auto e = MakeComplexTask(name, Options("hold_duration=4"));
    REQUIRE(e->spec().primitives.size() == 1);
    // always the one primitive, whatever came before
    const Eigen::VectorXd ob0 = e->Reset(0);
    CHECK(e->NextPrimitive(ob0, -1) == 0);
    CHECK(e->NextPrimitive(held, 0) == 0);
    CHECK(e->NextPrimitive(ground, 0) == 0);
    // four held observations complete it (hold_duration reaches the completion test)
    CHECK_FALSE(e->PrimitiveDone(0, ob0, true));
    std::vector<bool> done;
    for (int i = 0; i < 5; ++i) done.push_back(e->PrimitiveDone(0, held, false));
    CHECK(done == std::vector<bool>{false, false, false, true, true});
    // init restarts the count
    CHECK_FALSE(e->PrimitiveDone(0, held, true));
    // leaving the hand in mid-air after counting: Pick loses the chance, Catch keeps counting
    const bool pick = std::string(name) == "jaco-repetitive-pick";
    e->PrimitiveDone(0, held, false);
    e->PrimitiveDone(0, held, false);                  // count 3
    CHECK_FALSE(e->PrimitiveDone(0, away, false));     // not counted
    CHECK(e->PrimitiveDone(0, held, false) == !pick);  // count 4 for catch
    // the box on the ground after counting: both lose it until the next init
    e->PrimitiveDone(0, held, true);
    e->PrimitiveDone(0, ground, false);
    for (int i = 0; i < 5; ++i) e->PrimitiveDone(0, held, false);
    CHECK(e->PrimitiveDone(0, held, false) == false);
    CHECK(e->PrimitiveDone(0, held, true) == false);
    for (int i = 0; i < 2; ++i) e->PrimitiveDone(0, held, false);
    CHECK(e->PrimitiveDone(0, held, false));
    CHECK_THROWS_AS(e->PrimitiveDone(1, held, false), LogicError);
  }
}

}  // namespace
}  // namespace sb::tasks

namespace sb::tasks {
namespace {

TEST_CASE("jaco scenes: every registered Jaco task maps to its reference XML's scene") {
  int jaco = 0;
  for (const TaskEntry& e : TaskTable()) {
    if (e.robot != "jaco") {
      CHECK_THROWS_AS(JacoXmlOf(e.name), InputError);
      continue;
    }
    CAPTURE(e.name);
    ++jaco;
    const JacoSceneSpec s = JacoScene(JacoXmlOf(e.name));
    const bool ball = e.name == "jaco-toss" || e.name == "jaco-hit" || e.name == "jaco-serve";
    CHECK((s.object == JacoObject::kBall) == ball);
    CHECK(s.bouncy_ground == ball);
    CHECK(s.markers == (e.name == "jaco-toss" || e.name == "jaco-serve"));
    CHECK(s.target_and_wall == (e.name == "jaco-hit" || e.name == "jaco-serve"));
  }
  CHECK(jaco == 7);
  CHECK(JacoScene(JacoXml::kHit).object_pos.z() == 2.0);
  CHECK(JacoScene(JacoXml::kServe).object_pos.z() == kBallRadius);
}

}  // namespace
}  // namespace sb::tasks
