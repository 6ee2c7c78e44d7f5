#pragma once
// Rollouts (algorithms.md 3.1, 7): each worker owns an Env, an Rng seeded by MixSeed(seed,
// worker) and the episode in progress, and steps its env continuously; a segment is exactly
// `steps` env steps, and episodes straddle segments (no reset at a segment boundary). Actions
// are sampled from the Gaussian policy. CollectParallel runs the workers as tasks of the
// trainer's WorkerPool against a read-only policy and returns the segments in worker order, so
// results for a given (seed, W) are identical bit for bit.
//
// For exact resume a worker's state includes the reset seed of its current episode and every
// action taken since; Restore replays them (the Env contract: the seed fully determines the
// episode) and checks that the replayed observation equals the saved one.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "common/rng.h"
#include "env/env.h"
#include "rl/actor_critic.h"
#include "rl/gae.h"
#include "rl/parallel_for.h"

namespace sb::rl {

using EnvFactory = std::function<std::unique_ptr<env::Env>(int worker)>;

struct EpisodeRecord {
  double episode_return = 0.0;
  int length = 0;
  int successes = 0;  // sum over steps of info.success (algorithms.md 0.4)
};

// One worker's steps, in order.
struct Segment {
  Eigen::MatrixXd obs;      // (obs_dim x T) the observation each action was taken in
  Eigen::MatrixXd actions;  // (act_dim x T) as sampled (unclipped; a residual policy's own part)
  GaeInput gae;             // rewards, V(obs), terminated/truncated, bootstrap values, last V
  std::vector<EpisodeRecord> episodes;  // episodes that ended inside this segment
  int physics_diverged = 0;             // steps with info.physics_diverged
};

class RolloutWorker {
 public:
  // What a checkpoint keeps of a worker.
  struct State {
    Rng::State rng{};
    bool started = false;         // whether an episode has begun
    uint64_t episode_seed = 0;    // Reset seed of the episode in progress
    std::vector<double> actions;  // its actions so far, act_dim per step
    EpisodeRecord episode;        // its running return, length, successes
    Eigen::VectorXd obs;          // the current observation (checked after replay)
  };

  RolloutWorker(int index, std::unique_ptr<env::Env> env, uint64_t seed);

  int index() const { return index_; }
  const env::Env& env() const { return *env_; }

  // Collects `steps` steps with policy (sampling); continues the episode in progress.
  void Collect(const ActorCritic& policy, int steps, Segment* out);

  State GetState() const;
  // Restores rng and replays the episode in progress. Throws InputError (prefixed with
  // `source`) if the replay ends the episode early or reaches a different observation.
  void Restore(const State& state, const std::string& source);

 private:
  void StartEpisode();

  int index_;
  std::unique_ptr<env::Env> env_;
  Rng rng_;
  bool started_ = false;
  uint64_t episode_seed_ = 0;
  std::vector<double> episode_actions_;
  EpisodeRecord episode_;
  Eigen::VectorXd obs_;
  ActorCritic::ActWorkspace ws_;
  Eigen::VectorXd action_;
};

// Makes W workers: worker w gets factory(w) and seed MixSeed(seed, w).
std::vector<std::unique_ptr<RolloutWorker>> MakeWorkers(const EnvFactory& factory, int num_workers,
                                                        uint64_t seed);
// Workers first .. first + count - 1 of a run (one rank's share, docs/distributed.md): worker w
// gets factory(w) and MixSeed(seed, w), as in a process that makes them all.
std::vector<std::unique_ptr<RolloutWorker>> MakeWorkers(const EnvFactory& factory, int first,
                                                        int count, uint64_t seed);

// Runs Collect on every worker, one pool task per worker (in order on this thread when pool is
// null or has one thread); (*segments)[w] is worker w's. Each worker owns its env, Rng and
// segment, so which thread runs it does not change a bit. An exception in any worker is
// rethrown here after all have finished (the first in worker order).
void CollectParallel(const ActorCritic& policy, int steps,
                     const std::vector<std::unique_ptr<RolloutWorker>>& workers,
                     std::vector<Segment>* segments, WorkerPool* pool);

}  // namespace sb::rl
