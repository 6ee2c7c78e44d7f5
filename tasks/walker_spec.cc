#include "tasks/task_spec.h"
#include "tasks/walker_task.h"

namespace sb::tasks {

env::EnvSpec MakeWalkerSpec(const std::string& task, int version, int max_episode_steps,
                            const std::vector<std::pair<std::string, int>>& extra,
                            const std::vector<std::string>& primitives) {
  env::ObsLayout layout;
  layout.Add("joint", 17).Add("acc", 9);
  for (const auto& [name, size] : extra) layout.Add(name, size);
  return MakeTaskSpec(task, version, {"walker2d", kWalkerNu, kWalkerDt}, layout, max_episode_steps,
                      primitives);
}

}  // namespace sb::tasks
