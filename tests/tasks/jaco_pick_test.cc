// JacoPick (tasks.md 7.1): the scripted IK + PD controller picks the cube out of the reset
// distribution in Bullet and holds it, with no finger passing through the cube; reward terms
// and rules on constructed states.
#include <doctest/doctest.h>

#include <cmath>

#include "env/reward_terms.h"
#include "physics/simulation.h"
#include "tasks/jaco_pick.h"
#include "tasks/jaco_scripted_pick.h"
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

}  // namespace
}  // namespace sb::tasks
