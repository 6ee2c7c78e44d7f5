#pragma once
// `bc --demo catch-experts`: two trained jaco-catch policies as one teacher, for distilling
// them into a single policy (Rusu et al. 2016, policy distillation, with DAgger's labels).
// jaco-catch's reference throw comes after 10 random-action steps in which the box falls; a
// still throw (task.still_throw_prob, the throws of jaco-repetitive-catch) starts from rest.
// No policy trained here has caught both (docs/learning_results.md), but one policy per kind
// has: the first checkpoint acts on the reference's throws, the second on still ones.
//
// The kind of throw is read from the episode's first observation: the box's vertical velocity
// just after the throw is -1.21 to -1.18 m/s for the reference's and -0.51 to -0.47 m/s for a
// still throw (30 resets each), so the teacher is a function of what the student sees.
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

// the 49-d Jaco observation: [qpos 16 (arm 9, box pos 3, quat 4), qvel 15 (arm 9, box lin 3,
// ang 3), ...]; the box's vertical velocity is qvel's 12th entry
inline constexpr int kCatchBoxVzIndex = 16 + 9 + 2;
inline constexpr double kStillThrowMinVz = -0.85;  // m/s, between the two kinds' ranges

// Index of the teacher for an episode whose first observation is `first_obs`: 0 for the
// reference's throw, 1 for a still throw.
inline int CatchTeacherIndex(const Eigen::VectorXd& first_obs) {
  return first_obs[kCatchBoxVzIndex] < kStillThrowMinVz ? 0 : 1;
}

// The teacher over `env`'s spec from the checkpoints {reference's throws, still throws}; each
// acts with its Gaussian mean, as primitives act in the method. InputError when there are not
// two checkpoints or one does not fit the task.
inline rl::DemoController CatchExperts(const std::vector<std::string>& checkpoints,
                                       const env::Env& env) {
  if (checkpoints.size() != 2)
    throw InputError(
        "--teachers: catch-experts needs two checkpoints (the reference's throws, "
        "then still throws), got " +
        std::to_string(checkpoints.size()));
  struct State {
    std::vector<rl::ActorCritic> experts;
    rl::ActorCritic::ActWorkspace ws;
    Eigen::VectorXd mean;
    int active = 0;
  };
  auto state = std::make_shared<State>();
  for (const auto& path : checkpoints)
    state->experts.push_back(rl::Trainer::LoadPolicy(path, env.spec(), false));
  state->mean.resize(state->experts[0].act_dim());
  return {"catch-experts",
          [state](const Eigen::VectorXd& obs) { state->active = CatchTeacherIndex(obs); },
          [state](const Eigen::VectorXd& obs) -> Eigen::VectorXd {
            state->experts[state->active].Act(obs, /*deterministic=*/true, nullptr, &state->ws,
                                              state->mean);
            return state->mean;
          }};
}

}  // namespace sb::cli
