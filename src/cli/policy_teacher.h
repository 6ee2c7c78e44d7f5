#pragma once
// `bc --demo policy --teachers CKPT`: one trained policy of the task as the teacher, acting
// with its Gaussian mean, so that a skill can be distilled into a network of another shape
// (for example wider hidden layers) and trained on from there (Rusu et al. 2016, policy
// distillation; with --dagger-rounds the student's own states get the teacher's labels).
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/error.h"
#include "env/env.h"
#include "rl/actor_critic.h"
#include "rl/demonstrations.h"
#include "rl/trainer.h"

namespace sb::cli {

// The teacher over `env`'s spec from the one checkpoint in `checkpoints`. InputError when
// there is not exactly one, or when it does not fit the task.
inline rl::DemoController PolicyTeacher(const std::vector<std::string>& checkpoints,
                                        const env::Env& env) {
  if (checkpoints.size() != 1)
    throw InputError("--teachers: --demo policy needs one checkpoint, got " +
                     std::to_string(checkpoints.size()));
  struct State {
    rl::ActorCritic teacher;
    rl::ActorCritic::ActWorkspace ws;
    Eigen::VectorXd mean;
  };
  auto state = std::make_shared<State>(
      State{rl::Trainer::LoadPolicy(checkpoints[0], env.spec(), false), {}, {}});
  state->mean.resize(state->teacher.act_dim());
  return {"policy", [](const Eigen::VectorXd&) {},
          [state](const Eigen::VectorXd& obs) -> Eigen::VectorXd {
            state->teacher.Act(obs, /*deterministic=*/true, nullptr, &state->ws, state->mean);
            return state->mean;
          }};
}

}  // namespace sb::cli
