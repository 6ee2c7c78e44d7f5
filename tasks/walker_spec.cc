#include "env/observation.h"
#include "tasks/walker_task.h"

namespace sb::tasks {

env::EnvSpec MakeWalkerSpec(const std::string& task, int version, int max_episode_steps,
                            const std::vector<std::pair<std::string, int>>& extra,
                            const std::vector<std::string>& primitives) {
  if (max_episode_steps <= 0)
    throw InputError(task + ": max_episode_steps " + std::to_string(max_episode_steps) +
                     " must be positive");
  env::EnvSpec spec;
  spec.task = task;
  spec.version = version;
  spec.robot = "walker2d";
  env::ObsLayout layout;
  layout.Add("joint", 17).Add("acc", 9);
  for (const auto& [name, size] : extra) layout.Add(name, size);
  layout.WriteTo(&spec);
  spec.act_dim = kWalkerNu;
  spec.act_low = -1.0;
  spec.act_high = 1.0;
  spec.max_episode_steps = max_episode_steps;
  spec.dt = kWalkerDt;
  spec.primitives = primitives;
  return spec;
}

}  // namespace sb::tasks
