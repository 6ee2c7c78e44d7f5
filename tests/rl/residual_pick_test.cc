// jaco-pick's base controller "stateless-pick" (tasks/jaco_action_priors.h): a residual policy
// whose network adds nothing plays the stateless pick's episodes, action for action.
#include <doctest/doctest.h>

#include "physics/urdf_loader.h"
#include "rl/actor_critic.h"
#include "tasks/jaco_kinematics.h"
#include "tasks/jaco_stateless_pick.h"
#include "tasks/jaco_world.h"
#include "tasks/registry.h"

namespace sb::rl {
namespace {

TEST_CASE("residual pick: with a silent network the policy is the stateless pick") {
  auto env = tasks::MakeTask("jaco-pick", {});
  REQUIRE(env->spec().action_priors.size() == 1);
  CHECK(env->spec().action_priors[0].name == "stateless-pick");
  NetworkConfig n;
  n.base_controller = "stateless-pick";
  Rng init(1);
  ActorCritic residual(env->spec(), DefaultInputGroups(env->spec()), n, &init);
  // the mean head's weights and bias to zero: the network's part of every action is 0
  const int out = residual.pi().num_layers() - 1;
  residual.mutable_pi().mutable_W(out).setZero();
  residual.mutable_pi().mutable_b(out).setZero();

  const physics::RobotModel model = physics::LoadUrdfFile(tasks::JacoUrdfPath());
  const tasks::JacoKinematics kin(model);
  const tasks::StatelessPick pick(kin);
  ActorCritic::ActWorkspace ws;
  Eigen::VectorXd obs = env->Reset(3), a(9);
  int steps = 0, successes = 0;
  for (bool done = false; !done; ++steps) {
    residual.Act(obs, /*deterministic=*/true, nullptr, &ws, a);
    REQUIRE(a == pick.Act(obs));
    env::StepResult r = env->Step(a);
    successes += r.info.success;
    done = r.terminated || r.truncated;
    obs = std::move(r.obs);
  }
  MESSAGE(steps << " steps, " << successes << " success");
  CHECK(steps > 50);
}

}  // namespace
}  // namespace sb::rl
