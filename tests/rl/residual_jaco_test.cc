// The Jaco tasks' base controllers (tasks/jaco_action_priors.h), jaco-pick's "stateless-pick",
// jaco-toss's "stateless-toss", jaco-hit's "stateless-hit" and jaco-catch's "stateless-catch": a
// residual policy whose network adds nothing plays the controller's episodes, action for action.
#include <string>

#include <doctest/doctest.h>

#include "physics/urdf_loader.h"
#include "rl/actor_critic.h"
#include "tasks/jaco_kinematics.h"
#include "tasks/jaco_stateless_catch.h"
#include "tasks/jaco_stateless_hit.h"
#include "tasks/jaco_stateless_pick.h"
#include "tasks/jaco_stateless_toss.h"
#include "tasks/jaco_world.h"
#include "tasks/registry.h"

namespace sb::rl {
namespace {

// Steps `task`'s episode of `seed` with a residual policy on `base` whose mean head is zeroed,
// checking every action against controller(obs); returns the episode's length.
template <class Controller>
int SilentResidualEpisode(const std::string& task, const std::string& base, uint64_t seed,
                          const Controller& controller) {
  auto env = tasks::MakeTask(task, {});
  REQUIRE(env->spec().action_priors.size() == 1);
  CHECK(env->spec().action_priors[0].name == base);
  NetworkConfig n;
  n.base_controller = base;
  Rng init(1);
  ActorCritic residual(env->spec(), DefaultInputGroups(env->spec()), n, &init);
  // the mean head's weights and bias to zero: the network's part of every action is 0
  const int out = residual.pi().num_layers() - 1;
  residual.mutable_pi().mutable_W(out).setZero();
  residual.mutable_pi().mutable_b(out).setZero();
  ActorCritic::ActWorkspace ws;
  Eigen::VectorXd obs = env->Reset(seed), a(9);
  int steps = 0;
  for (bool done = false; !done; ++steps) {
    residual.Act(obs, /*deterministic=*/true, nullptr, &ws, a);
    REQUIRE(a == controller.Act(obs));
    env::StepResult r = env->Step(a);
    done = r.terminated || r.truncated;
    obs = std::move(r.obs);
  }
  return steps;
}

TEST_CASE("residual pick: with a silent network the policy is the stateless pick") {
  const physics::RobotModel model = physics::LoadUrdfFile(tasks::JacoUrdfPath());
  const tasks::JacoKinematics kin(model);
  CHECK(SilentResidualEpisode("jaco-pick", "stateless-pick", 3, tasks::StatelessPick(kin)) > 50);
}

TEST_CASE("residual toss: with a silent network the policy is the stateless toss") {
  const physics::RobotModel model = physics::LoadUrdfFile(tasks::JacoUrdfPath());
  const tasks::JacoKinematics kin(model);
  // the toss lasts past its throw (about 70 steps) unless it fails before
  CHECK(SilentResidualEpisode("jaco-toss", "stateless-toss", 3, tasks::StatelessToss(kin)) > 20);
}

TEST_CASE("residual hit: with a silent network the policy is the stateless hit") {
  const physics::RobotModel model = physics::LoadUrdfFile(tasks::JacoUrdfPath());
  const tasks::JacoKinematics kin(model);
  // the catch alone takes about 45 steps
  CHECK(SilentResidualEpisode("jaco-hit", "stateless-hit", 3, tasks::StatelessHit(kin)) > 40);
}

TEST_CASE("residual catch: with a silent network the policy is the stateless catch") {
  const physics::RobotModel model = physics::LoadUrdfFile(tasks::JacoUrdfPath());
  const tasks::JacoKinematics kin(model);
  // a catch holds the box for 50 steps after a flight of about 40
  CHECK(SilentResidualEpisode("jaco-catch", "stateless-catch", 3, tasks::StatelessCatch(kin)) > 80);
}

}  // namespace
}  // namespace sb::rl
