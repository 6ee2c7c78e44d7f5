#pragma once
// The size of a test's training run, the fields that rl::TrainerConfig and hrl::HrlConfig share,
// set in one place for every test that trains.
#include <cstdint>
#include <optional>

namespace sb::testing {

// seed, num_workers and steps_per_worker have no default: every test gives them.
struct RunSize {
  uint64_t seed;
  int num_workers;
  int steps_per_worker;
  std::optional<int> max_iters{};  // absent: the config's default
  int save_every = 0;              // 0: a checkpoint only when the test saves one
};

// A default Config (rl::TrainerConfig or hrl::HrlConfig) of this run size.
template <class Config>
Config SmallRun(const RunSize& size) {
  Config c;
  c.seed = size.seed;
  c.num_workers = size.num_workers;
  c.steps_per_worker = size.steps_per_worker;
  if (size.max_iters) c.max_iters = *size.max_iters;
  c.save_every = size.save_every;
  return c;
}

}  // namespace sb::testing
