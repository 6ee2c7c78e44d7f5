#include "env/observation.h"
#include "tasks/jaco_task.h"

namespace sb::tasks {

env::EnvSpec MakeJacoSpec(const std::string& task, int version, int max_episode_steps,
                          bool with_rot, const std::vector<std::string>& primitives) {
  if (max_episode_steps <= 0)
    throw InputError(task + ": max_episode_steps " + std::to_string(max_episode_steps) +
                     " must be positive");
  env::EnvSpec spec;
  spec.task = task;
  spec.version = version;
  spec.robot = "jaco";
  env::ObsLayout layout;
  if (with_rot)
    layout.Add("joint", 31).Add("acc", 15).Add("hand", 3);
  else
    layout.Add("joint", 24).Add("acc", 12).Add("hand", 3);
  layout.WriteTo(&spec);
  spec.act_dim = kJacoNu;
  spec.act_low = -1.0;
  spec.act_high = 1.0;
  spec.max_episode_steps = max_episode_steps;
  spec.dt = kJacoDt;
  spec.primitives = primitives;
  return spec;
}

}  // namespace sb::tasks
