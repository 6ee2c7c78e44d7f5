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
//
// Over N ranks (a Collective, docs/distributed.md) config.num_workers is the run's total: rank r
// hosts workers r*W .. r*W + W - 1 (W = num_workers / N), every rank gathers all workers'
// batches in worker order and runs the same update, so the ranks keep identical parameters and
// the run is the single-process run of num_workers workers, bit for bit. Run, SaveCheckpoint
// and LoadCheckpoint are then collective (every rank calls them); only rank 0 writes files.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/error.h"
#include "env/env.h"
#include "rl/actor_critic.h"
#include "rl/adam.h"
#include "rl/collective.h"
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

  // Validates config, makes this rank's workers from factory and initialises the networks.
  // collective: the ranks the run spans (not owned; must outlive the trainer); null = one
  // process. Throws InputError when num_workers is not a multiple of the rank count.
  Trainer(const TrainerConfig& config, const EnvFactory& factory, Collective* collective = nullptr);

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
  // Over ranks: gathers every worker's state; rank 0 writes the file.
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
  // statistics of another run's checkpoint (any algorithm or worker count). The checkpoint may
  // be of any version of this task, or of another task of the same robot and action size
  // (rl/widen_inputs.h: the input groups it lacks start at zero weight). Optimiser moments and
  // RNG streams stay fresh. Throws InputError naming the file and field when its robot, hidden
  // layers, activations or base controller are not this run's, or it reads a group this run's
  // policy does not. A given logstd replaces every log sigma of the loaded policy (a warm start
  // with a narrower or wider Gaussian).
  void InitPolicyFrom(const std::string& path, std::optional<double> logstd = std::nullopt);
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
  Collective& comm() const { return collective_ != nullptr ? *collective_ : single_; }
  // Every rank's share of the batch (columns of the first four, this rank's filled) to every
  // rank, in worker order; returns the seconds it took.
  double GatherBatch(std::vector<EpisodeRecord>* episodes, int* physics_diverged,
                     Eigen::MatrixXd* obs, Eigen::MatrixXd* actions, Eigen::VectorXd* advantages,
                     Eigen::VectorXd* returns) const;
  // Every worker's state in worker order (collective over ranks).
  std::vector<RolloutWorker::State> AllWorkerStates() const;

  TrainerConfig config_;
  Collective* collective_ = nullptr;
  mutable SingleProcess single_;
  int first_worker_ = 0;  // this rank's first worker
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
