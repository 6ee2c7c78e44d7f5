// JacoPick (tasks.md 7.1): the scripted IK + PD controller picks the cube out of the reset
// distribution in Bullet and holds it, with no finger passing through the cube; reward terms
// and rules on constructed states.
#include <doctest/doctest.h>

#include <cmath>

#include "env/reward_terms.h"
#include "physics/simulation.h"
#include "physics/urdf_loader.h"
#include "tasks/jaco_kinematics.h"
#include "tasks/jaco_pick.h"
#include "tasks/jaco_scripted_pick.h"
#include "tasks/jaco_stateless_pick.h"
#include "tasks/jaco_world.h"
#include "tests/tasks/task_test_util.h"

namespace sb::tasks {
namespace {

using physics::Vec3;
using testing::Options;
using testing::Sim;
using testing::Term;

// true if p_W lies inside one of the link's collision boxes (shrunk by `margin`)
bool InsideLinkBoxes(const physics::Simulation& sim, int link, const Vec3& p_W, double margin) {
  const physics::LinkSpec& spec = sim.robot().links[link];
  const physics::Pose X_WL = sim.LinkPose(link);
  for (const physics::Shape& s : spec.collisions) {
    if (s.type != physics::ShapeType::kBox) continue;
    const Vec3 p_S = (X_WL * s.X_BS).Inverse() * p_W;
    if ((p_S.cwiseAbs() - s.size).maxCoeff() < -margin) return true;
  }
  return false;
}

struct PickRun {
  bool success = false;
  int success_step = -1;
  double deepest = 0.0;           // m, deepest cube contact over the episode
  bool centre_in_finger = false;  // the cube centre ever inside a finger box
  double reward_sum_error = 0.0;
};

PickRun RunScriptedPick(env::Env& e, uint64_t seed) {
  PickRun run;
  const physics::Simulation& sim = Sim(e).simulation();
  const physics::RobotModel& model = sim.robot();
  const JacoKinematics kin(model);
  ScriptedPick pick(kin);
  Eigen::VectorXd obs = e.Reset(seed);
  pick.Reset(obs);
  const physics::BodyId box = sim.FindBody("box");
  int fingers[3];
  for (int f = 0; f < 3; ++f)
    fingers[f] = model.LinkIndex("jaco_link_finger_" + std::to_string(f + 1));
  for (int t = 0; t < e.spec().max_episode_steps; ++t) {
    const env::StepResult r = e.Step(pick.Act(obs));
    obs = r.obs;
    run.reward_sum_error =
        std::max(run.reward_sum_error, std::abs(r.reward - env::SumInOrder(r.info.reward_terms)));
    for (const physics::Contact& c : sim.contacts())
      if (c.body_a == box || c.body_b == box) run.deepest = std::min(run.deepest, c.depth);
    const Vec3 centre = sim.BodyPose(box).p;
    for (int f : fingers) run.centre_in_finger |= InsideLinkBoxes(sim, f, centre, 0.0);
    if (r.info.success) {
      run.success = true;
      run.success_step = t + 1;
    }
    if (r.terminated || r.truncated) break;
  }
  return run;
}

TEST_CASE("jaco-pick: the scripted controller picks and holds the cube in >= 9 of 10 seeds") {
  auto e = kJacoPickTask.make(Options());
  int successes = 0;
  for (uint64_t seed = 0; seed < 10; ++seed) {
    CAPTURE(seed);
    const PickRun run = RunScriptedPick(*e, seed);
    MESSAGE("seed " << seed << ": success " << run.success << " at step " << run.success_step
                    << ", deepest contact " << -run.deepest << " m");
    successes += run.success;
    // never through a finger: no deep contact, the centre never inside a finger's shapes
    CHECK(run.deepest > -0.005);
    CHECK_FALSE(run.centre_in_finger);
    CHECK(run.reward_sum_error == 0.0);
  }
  CHECK(successes >= 9);
}

// The box's position and quaternion in the first observation (obs = qpos first: arm 0-8, box
// 9-15), and whether the random-action reset steps moved it more than 2 mm from `placed` (the
// position it was put at, unknown here: the first draw's) or turned it.
bool Disturbed(const Eigen::VectorXd& obs, const Eigen::Vector2d& square_lo) {
  const Eigen::Vector4d quat = obs.segment<4>(12);
  const bool off_square = (obs.segment<2>(9) - square_lo).minCoeff() < -0.002 ||
                          (obs.segment<2>(9) - square_lo).maxCoeff() > 0.1 + 0.002;
  return off_square || std::abs(obs[11] - 0.03) > 0.002 || std::abs(quat[0]) / quat.norm() < 0.999;
}

TEST_CASE("jaco-pick: disturbed_start_prob redraws resets until the random steps moved the box") {
  const Eigen::Vector2d square_lo(0.5, 0.2);
  auto reference = kJacoPickTask.make(Options());
  auto disturbed = kJacoPickTask.make(Options("disturbed_start_prob=1"));
  auto off = kJacoPickTask.make(Options("disturbed_start_prob=0"));
  int reference_disturbed = 0, curriculum_disturbed = 0;
  const int n = 60;
  for (uint64_t seed = 0; seed < n; ++seed) {
    const Eigen::VectorXd a = reference->Reset(seed);
    // the key at 0 is the reference: the same resets, bit for bit
    CHECK((off->Reset(seed).array() == a.array()).all());
    reference_disturbed += Disturbed(a, square_lo);
    curriculum_disturbed += Disturbed(disturbed->Reset(seed), square_lo);
  }
  MESSAGE("disturbed boxes: reference " << reference_disturbed << " of " << n
                                        << ", disturbed_start_prob=1 " << curriculum_disturbed);
  // the reference disturbs a few in a hundred, the curriculum every one (56 of 60 by this
  // test's reading, which misses a box slid a few mm within its square, flat and untilted)
  CHECK(reference_disturbed < n / 4);
  CHECK(curriculum_disturbed >= 3 * n / 4);
}

TEST_CASE("stateless pick: the yaw of a cube on its side comes from its level axis") {
  const physics::RobotModel model = physics::LoadUrdfFile(JacoUrdfPath());
  const JacoKinematics kin(model);
  StatelessPickConfig original;
  original.yaw_from_level_axis = false;
  const StatelessPick level(kin), old(kin, original);
  auto env = kJacoPickTask.make(Options("random_steps=0"));
  Eigen::VectorXd obs = env->Reset(4);
  // an upright cube (its x axis level): both read the same yaw, bit for bit
  CHECK(level.Act(obs) == old.Act(obs));
  // the same cube turned 30 degrees about z, then a quarter turn about its y axis: its x axis
  // points up, its y axis stays level at 30 degrees, so the grasp is that of an upright cube
  // at 30 degrees
  const physics::Quat yaw30(Eigen::AngleAxisd(M_PI / 6, physics::Vec3::UnitZ()));
  const physics::Quat side =
      yaw30 * physics::Quat(Eigen::AngleAxisd(-M_PI / 2, physics::Vec3::UnitY()));
  const auto with_box = [&](const physics::Quat& q) {
    Eigen::VectorXd o = obs;
    o[12] = q.w(), o[13] = q.x(), o[14] = q.y(), o[15] = q.z();
    return o;
  };
  CHECK((level.Act(with_box(side)) - level.Act(with_box(yaw30))).norm() < 1e-9);
  CHECK((old.Act(with_box(side)) - old.Act(with_box(yaw30))).norm() > 1e-3);
}

}  // namespace
}  // namespace sb::tasks
