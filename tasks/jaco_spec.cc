#include "tasks/jaco_task.h"
#include "tasks/task_spec.h"

namespace sb::tasks {

env::EnvSpec MakeJacoSpec(const std::string& task, int version, int max_episode_steps,
                          bool with_rot, const std::vector<std::string>& primitives) {
  env::ObsLayout layout;
  if (with_rot)
    layout.Add("joint", 31).Add("acc", 15).Add("hand", 3);
  else
    layout.Add("joint", 24).Add("acc", 12).Add("hand", 3);
  return MakeTaskSpec(task, version, {"jaco", kJacoNu, kJacoDt}, layout, max_episode_steps,
                      primitives);
}

}  // namespace sb::tasks
