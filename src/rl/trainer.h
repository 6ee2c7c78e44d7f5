#pragma once
// Primitive-skill (and flat-baseline) training, the reference's trainer_rl.py (algorithms.md
// 3.3): per iteration, lrmult = max(1 - it / max_iters, 0); collect one segment per worker;
// GAE per worker; update the normalisers with all observations; normalise advantages; one TRPO
// or PPO update. Built to be driven by a CLI: Run() takes a progress callback and a stop flag,
// and checkpoints restore every state (parameters, normalisers, optimiser moments, all RNG
// states, the episodes in progress) so a resumed run continues bit-identically.
//
// RNG streams: worker w samples from Rng(MixSeed(seed, w)); network initialisation uses
// Rng(MixSeed(seed, kInitStream)); minibatch shuffles use Rng(MixSeed(seed, kUpdateStream)).
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/error.h"
#include "env/env.h"
#include "rl/actor_critic.h"
#include "rl/adam.h"
#include "rl/rollout.h"
#include "rl/trainer_config.h"
#include "rl/training_log.h"
#include "rl/update_resources.h"

namespace sb::rl {

class Trainer {
 public:
  static constexpr uint64_t kInitStream = 1000001;
  static constexpr uint64_t kUpdateStream = 1000002;

  struct RunOptions {
    std::string out_dir;  // progress.csv and checkpoint_NNNNN.sbck / latest.sbck; empty = none
    std::function<void(const IterationStats&)> on_iteration;  // after each iteration
    const std::atomic<bool>* stop = nullptr;  // checked between iterations (e.g. set on SIGINT)
    int max_iterations = -1;                  // at most this many in this call; -1 = no limit
  };

  // Validates config, makes the W workers from factory and initialises the networks.
  Trainer(const TrainerConfig& config, const EnvFactory& factory);

  const TrainerConfig& config() const { return config_; }
  const env::EnvSpec& spec() const { return spec_; }
  const ActorCritic& policy() const { return ac_; }
  int iteration() const { return iteration_; }
  int64_t env_steps() const { return env_steps_; }

  // One full iteration (collect, GAE, normaliser, update).
  IterationStats RunIteration();
  // Iterates until config().max_iters, the stop flag, or options.max_iterations. Appends to
  // out_dir/progress.csv (header when new), saves a checkpoint every save_every iterations and
  // when it returns. Returns the number of iterations run.
  int Run(const RunOptions& options);

  // Versioned, checksummed, atomic (checkpoint.h); see trainer_checkpoint.cc for the fields.
  void SaveCheckpoint(const std::string& path) const;
  // Restores a checkpoint of this task and shape. Throws InputError naming the file and field
  // for another task, observation layout, network shape, algorithm or worker count, or a
  // damaged file.
  void LoadCheckpoint(const std::string& path);
  // The configuration stored in a checkpoint (to resume with it).
  static TrainerConfig ReadCheckpointConfig(const std::string& path);
  // Only the policy (normalisers, networks, logstd) of a checkpoint, for evaluation or as a
  // frozen primitive. Throws InputError naming the file and field unless the checkpoint was
  // written for spec's task, version and observation layout.
  // any_task_version: as ExpectEnvLayout's any_version (warm starts only).
  static ActorCritic LoadPolicy(const std::string& path, const env::EnvSpec& spec,
                                bool any_task_version = false);
  // A warm start: before the first iteration, takes the policy, value network and normaliser
  // statistics of another run's checkpoint (any algorithm or worker count) for this task.
  // Optimiser moments and RNG streams stay fresh. Throws InputError naming the file and field
  // when the checkpoint is for another task, version or observation layout, or its networks or
  // input groups are not this configuration's.
  void InitPolicyFrom(const std::string& path);
  // Another start in memory (behaviour cloning, rl/behaviour_cloning.h): replaces the networks,
  // log-std and normaliser before the first iteration; ac must have policy()'s shapes.
  void SetInitialPolicy(ActorCritic ac) {
    SB_CHECK(iteration_ == 0, "an initial policy must come before the first iteration");
    SB_CHECK(ac.input_groups() == ac_.input_groups() &&
                 ac.pi().layer_sizes() == ac_.pi().layer_sizes() &&
                 ac.pi().activations() == ac_.pi().activations() &&
                 ac.vf().layer_sizes() == ac_.vf().layer_sizes() &&
                 ac.vf().activations() == ac_.vf().activations(),
             "the initial policy's networks are not this trainer's");
    ac_ = std::move(ac);
  }

 private:
  double LrMult() const;

  TrainerConfig config_;
  env::EnvSpec spec_;
  std::vector<std::unique_ptr<RolloutWorker>> workers_;
  ActorCritic ac_;
  Adam adam_;  // PPO: all parameters; TRPO: the value network
  Rng update_rng_;
  UpdateResources update_;  // thread pool and buffers of the update (not checkpointed)
  int iteration_ = 0;
  int64_t env_steps_ = 0;
  double wall_s_ = 0.0;
};

}  // namespace sb::rl
