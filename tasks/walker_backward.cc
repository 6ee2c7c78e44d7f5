// Walker2dBackward-v1 (tasks.md 4.2; paper appendix C): run backward at 3 m/s, upright.
#include "tasks/walker_locomotion.h"

namespace sb::tasks {

env::EnvSpec WalkerBackwardSpec(const TaskOptions& options) {
  return MakeWalkerSpec("walker-backward", internal::kLocomotionVersion,
                        ConfigFrom<WalkerForwardConfig>(options).max_episode_steps);
}

std::unique_ptr<env::Env> MakeWalkerBackward(const TaskOptions& options) {
  return std::make_unique<internal::WalkerLocomotion>("walker-backward", -1.0, options);
}

}  // namespace sb::tasks
