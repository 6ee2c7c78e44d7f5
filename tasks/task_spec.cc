#include "tasks/task_spec.h"

#include "common/error.h"

namespace sb::tasks {

env::EnvSpec MakeTaskSpec(const std::string& task, int version, const RobotSpecParts& robot,
                          const env::ObsLayout& layout, int max_episode_steps,
                          const std::vector<std::string>& primitives) {
  if (max_episode_steps <= 0)
    throw InputError(task + ": max_episode_steps " + std::to_string(max_episode_steps) +
                     " must be positive");
  env::EnvSpec spec;
  spec.task = task;
  spec.version = version;
  spec.robot = robot.robot;
  layout.WriteTo(&spec);
  spec.act_dim = robot.act_dim;
  spec.act_low = -1.0;
  spec.act_high = 1.0;
  spec.max_episode_steps = max_episode_steps;
  spec.dt = robot.dt;
  spec.primitives = primitives;
  return spec;
}

}  // namespace sb::tasks
