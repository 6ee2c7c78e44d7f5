#pragma once
// TaskOptions from command-line words: --reward sparse|dense, --set k=v (repeatable),
// --no-noise. Shared by the rollout, replay and bench commands.
#include <string>
#include <vector>

#include "common/error.h"
#include "tasks/task.h"

namespace sb::tasks {

inline TaskOptions MakeTaskOptions(const std::string& reward, const std::vector<std::string>& sets,
                                   bool no_noise) {
  TaskOptions o;
  if (reward == "dense")
    o.dense_reward = true;
  else if (reward != "sparse")
    throw InputError("--reward: value '" + reward + "': expected 'sparse' or 'dense'");
  for (const auto& s : sets) {
    const auto items = env::ParseConfigList(s, "--set");
    o.overrides.insert(o.overrides.end(), items.begin(), items.end());
  }
  o.randomize = !no_noise;
  return o;
}

}  // namespace sb::tasks
