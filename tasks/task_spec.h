#pragma once
// The part of a simulated task's EnvSpec that every robot fills alike.
#include <string>
#include <vector>

#include "env/env.h"
#include "env/observation.h"

namespace sb::tasks {

struct RobotSpecParts {
  const char* robot;  // robots/<robot>
  int act_dim;        // actions, each in [-1, 1]
  double dt;          // s per env step
};

// task's spec: its observation groups, the robot's actions and step, the episode limit (an
// InputError naming the task unless positive) and the primitives of a complex task.
env::EnvSpec MakeTaskSpec(const std::string& task, int version, const RobotSpecParts& robot,
                          const env::ObsLayout& layout, int max_episode_steps,
                          const std::vector<std::string>& primitives);

}  // namespace sb::tasks
