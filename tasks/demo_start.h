#pragma once
// The keys of a demonstration-start curriculum (docs/tasks_jaco.md, "Demonstration starts"),
// shared by the tasks that have one: checking them, and drawing one reset's start.
#include <algorithm>
#include <optional>
#include <string>

#include "common/error.h"
#include "common/rng.h"

namespace sb::tasks {

struct DemoStartKeys {
  double prob = 0.0;  // share of resets that start along the demonstration
  int min_steps = 0;  // fewest demonstration steps before such a start
  int max_steps = 0;  // most, U{min..max}
};

// InputError naming the task and key unless 0 <= prob <= 1 and 0 <= min <= max.
inline void CheckDemoStartKeys(const std::string& task, const DemoStartKeys& k) {
  if (!(k.prob >= 0.0 && k.prob <= 1.0))
    throw InputError(task + ": demo_start_prob " + std::to_string(k.prob) + " must be in [0, 1]");
  if (k.min_steps < 0 || k.max_steps < k.min_steps)
    throw InputError(task + ": demo_start_min_steps " + std::to_string(k.min_steps) +
                     " and demo_start_max_steps " + std::to_string(k.max_steps) +
                     " must satisfy 0 <= min <= max");
}

// One reset's draw: the demonstration steps before the start, or nothing for the reference's
// start. Two draws from rng when it starts along the demonstration, one when not.
inline std::optional<int> DrawDemoStartSteps(Rng& rng, const DemoStartKeys& k) {
  if (rng.Uniform(0.0, 1.0) >= k.prob) return std::nullopt;
  const int lo = k.min_steps, hi = k.max_steps;
  return std::min(hi, lo + static_cast<int>(rng.Uniform(0.0, hi - lo + 1.0)));
}

}  // namespace sb::tasks
