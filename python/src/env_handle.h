#pragma once
// One environment as Python sees it, without any Python type: Gymnasium's episode life cycle on
// top of env::Env (reset before step, no step after the episode's end or after close) and its
// seeding rule. Shared by the single env and each sub-env of the vectorised env, so both seed and
// fail alike.
//
// Seeding (docs/python.md): Reset(seed) starts the episode with exactly env::Env::Reset(seed), as
// the C++ commands do, and reseeds a stream Rng(MixSeed(seed, kSeedStream)) from which each later
// Reset(nullopt) draws its episode seed; before any seed the stream comes from the OS's entropy
// (Gymnasium's rule for reset(seed=None)).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/rng.h"
#include "env/env.h"
#include "tasks/task.h"

namespace sb::py {

// What make() takes besides the task name.
struct MakeOptions {
  std::string reward = "sparse";  // sparse | dense
  // config={...}: keys and values as text (the Python side formats them), applied in order
  std::vector<std::pair<std::string, std::string>> config;
  bool randomize = true;  // false: TaskOptions::randomize (no reset noise; the seed is moot)
};

// TaskOptions from MakeOptions; InputError for a bad reward word. Unknown config keys fail when
// the task is built (or its spec asked for), naming the key and the valid ones.
tasks::TaskOptions ToTaskOptions(const MakeOptions& options);

class EnvHandle {
 public:
  static constexpr uint64_t kSeedStream = 0x5eedULL;

  EnvHandle(const std::string& task, const MakeOptions& options);

  const env::EnvSpec& spec() const { return spec_; }
  // Every reward term's name, in StepInfo order (fixed for the task and options).
  const std::vector<std::string>& reward_term_names() const { return term_names_; }

  // Starts an episode (see the seeding rule above) and returns its first observation.
  const Eigen::VectorXd& Reset(std::optional<uint64_t> seed);
  // One step. InputError if closed, never reset, or the episode has ended; and the env's own
  // InputError for a wrong-size or non-finite action (the state is then untouched).
  const env::StepResult& Step(const Eigen::VectorXd& action);
  void Close();

  bool closed() const { return env_ == nullptr; }
  bool episode_over() const { return over_; }
  bool started() const { return started_; }
  uint64_t episode_seed() const { return episode_seed_; }
  const Eigen::VectorXd& obs() const { return obs_; }
  const env::StepResult& last() const { return last_; }

  // The simulation-backed view (physics access, rendering) and the complex-task interface;
  // InputError naming what is missing when the task has none or the env is closed.
  tasks::SimulatedTask& simulated();
  env::ComplexEnv& complex();
  bool is_complex() const { return complex_ != nullptr; }
  // Raw access for callers that have already checked the life cycle.
  env::Env& env() { return *env_; }

 private:
  void CheckOpen(const char* what) const;

  std::unique_ptr<env::Env> env_;
  env::EnvSpec spec_;  // kept after close, so the spaces can still be read
  std::vector<std::string> term_names_;
  tasks::SimulatedTask* simulated_ = nullptr;
  env::ComplexEnv* complex_ = nullptr;
  Rng seeds_;
  bool started_ = false, over_ = false;
  uint64_t episode_seed_ = 0;
  Eigen::VectorXd obs_;
  env::StepResult last_;
};

}  // namespace sb::py
