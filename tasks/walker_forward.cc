// Walker2dForward-v1 (tasks.md 4.1; paper appendix C): run forward at 3 m/s, upright.
#include "tasks/walker_locomotion.h"

namespace sb::tasks {

env::EnvSpec WalkerForwardSpec(const TaskOptions& options) {
  return MakeWalkerSpec("walker-forward", internal::kLocomotionVersion,
                        ConfigFrom<WalkerForwardConfig>(options).max_episode_steps);
}

std::unique_ptr<env::Env> MakeWalkerForward(const TaskOptions& options) {
  return std::make_unique<internal::WalkerLocomotion>("walker-forward", +1.0, options);
}

}  // namespace sb::tasks
