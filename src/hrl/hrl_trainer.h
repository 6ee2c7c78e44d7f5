#pragma once
// Transition policies and proximity predictors trained jointly (paper Algorithm 1; algorithms.md
// 5.10). Per iteration:
//   1. each of W workers collects whole composite episodes (composite_rollout.h) until it has
//      taken steps_per_worker env steps, with the current transition policies and predictors;
//   2. the transitions are labelled, their states go to primitive p's success buffer (with the
//      proximity label of each state) or failure buffer, and their advantages are computed
//      (transition_returns.h), normalised per worker and per primitive;
//   3. for p = 0..K-1: the predictor's normaliser sees p's new states; Adam steps on equation 1
//      with batches from the buffers (proximity_buffers.h);
//   4. for p = 0..K-1: the transition policy's normalisers see p's entries; one PPO update
//      (transition_ppo.h).
// Everything random comes from explicit streams: worker w's episodes and transition sampling
// from Rng(MixSeed(seed, w)), network initialisation from MixSeed(seed, kInitStream), PPO
// shuffles from MixSeed(seed, kUpdateStream), predictor p's buffer sampling from
// MixSeed(MixSeed(seed, kPredictorStream), p); so a run is reproducible for a given (seed, W), and
// a checkpoint (which holds every state, the buffers included) resumes it bit for bit.
//
// Over N ranks (a Collective, docs/distributed.md) config.num_workers is the run's total: rank r
// hosts workers r*W .. r*W + W - 1 (W = num_workers / N). Every rank gathers all workers'
// segments in worker order (segment_bytes.h), so the transition policies' PPO, the predictors'
// normalisers and the statistics are the single process's, on every rank. The replay buffers
// stay with their rank, as in the reference: each rank adds its own workers' states, draws its
// predictor batches (its own stream, MixSeed(..., p) on rank 0 as in one process) and the ranks
// average their predictor gradients in rank order before one Adam step (MpiAdam's scheme), so
// the parameters stay identical on every rank. SaveCheckpoint and Run are then collective; rank 0
// writes the checkpoint, each rank its own buffers and streams beside it (hrl_rank_state.cc).
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "env/env.h"
#include "hrl/composite_primitive.h"
#include "hrl/composite_rollout.h"
#include "hrl/hrl_config.h"
#include "hrl/hrl_log.h"
#include "hrl/proximity_buffers.h"
#include "hrl/proximity_predictor.h"
#include "hrl/transition_policy.h"
#include "rl/adam.h"
#include "rl/checkpoint.h"
#include "rl/collective.h"
#include "rl/parallel_for.h"

namespace sb::hrl {

// What a worker runs: its own complex env and its own primitives (in spec().primitives order).
struct CompositeWorkerParts {
  std::unique_ptr<env::ComplexEnv> env;
  std::vector<std::unique_ptr<Primitive>> primitives;
};
using CompositeFactory = std::function<CompositeWorkerParts(int worker)>;

// Transition inputs of primitive_spec's groups (alphabetical, minus `exclude`), which must exist
// in complex_spec (InputError naming the group otherwise).
std::vector<std::string> TransitionInputGroups(const env::EnvSpec& complex_spec,
                                               const env::EnvSpec& primitive_spec,
                                               const std::vector<std::string>& exclude);

class HrlTrainer {
 public:
  static constexpr uint64_t kInitStream = 2000001;
  static constexpr uint64_t kUpdateStream = 2000002;
  static constexpr uint64_t kPredictorStream = 2000003;

  struct RunOptions {
    std::string out_dir;  // progress.csv, checkpoint_NNNNN.sbck, latest.sbck; empty = none
    std::function<void(const HrlIterationStats&)> on_iteration;
    const std::atomic<bool>* stop = nullptr;
    int max_iterations = -1;  // at most this many in this call
  };

  // initiation_sets: per primitive, states as columns (at least the primitive's obs_dim rows),
  // or an empty matrix for none. Validates config. A no-tp trainer trains nothing (Finished() is
  // true); its checkpoint records the run for evaluation. collective: the ranks the run spans
  // (not owned; must outlive the trainer); null = one process. Throws InputError when
  // num_workers is not a multiple of the rank count.
  HrlTrainer(const HrlConfig& config, const CompositeFactory& factory,
             const std::vector<Eigen::MatrixXd>& initiation_sets,
             rl::Collective* collective = nullptr);
  ~HrlTrainer();

  const HrlConfig& config() const { return config_; }
  const env::EnvSpec& spec() const { return spec_; }
  int num_primitives() const { return static_cast<int>(primitive_specs_.size()); }
  const std::vector<env::EnvSpec>& primitive_specs() const { return primitive_specs_; }
  const std::vector<TransitionPolicy>& transitions() const { return transitions_; }
  const std::vector<ProximityPredictor>& predictors() const { return predictors_; }
  // this rank's buffers (the run's, in one process)
  const std::vector<ProximityBuffers>& buffers() const { return buffers_; }
  int ranks() const { return comm().size(); }
  CompositeModels models() const;
  int iteration() const { return iteration_; }
  int64_t env_steps() const { return env_steps_; }
  // Free-form provenance kept in checkpoints (e.g. the skills directory).
  void set_metadata(std::vector<std::pair<std::string, std::string>> m) {
    metadata_ = std::move(m);
  }
  const std::vector<std::pair<std::string, std::string>>& metadata() const { return metadata_; }

  HrlIterationStats RunIteration();
  int Run(const RunOptions& options);
  bool Finished() const;

  // with_buffers: include the replay buffers (when config().buffers_in_checkpoint). Run() writes
  // them into latest.sbck only; the numbered checkpoint_NNNNN.sbck files hold everything but the
  // buffers, so keeping them costs kilobytes, not the buffers' hundreds of megabytes each.
  // Over ranks with predictors it is collective: every rank writes its buffers and predictor
  // streams to its own file (RankStatePath), then rank 0 the checkpoint that names them.
  void SaveCheckpoint(const std::string& path, bool with_buffers = true) const;
  // Restores a checkpoint written for this task, primitives, method and W; InputError naming the
  // file and field otherwise. Without stored buffers the buffers are left empty. Over ranks each
  // rank reads the checkpoint and its own rank file (no collective); a run with per-rank state
  // resumes only on its own rank count.
  void LoadCheckpoint(const std::string& path);
  static HrlConfig ReadCheckpointConfig(const std::string& path);
  // The rank count a checkpoint's per-rank state was written for: 1 when it has none (one
  // process, or a method without predictors, whose checkpoint any split of its workers resumes).
  static int ReadCheckpointRanks(const std::string& path);
  // Where rank `rank` keeps its part of the checkpoint `path` at `iteration`:
  // <dir>/ranks/<stem>.rank<R>.<iteration>.sbck.
  static std::string RankStatePath(const std::string& path, int rank, int iteration);
  // Why a run whose checkpoint has per-rank state for `stored` ranks cannot resume on `have`.
  static std::string RanksMismatch(int stored, int have);

 private:
  struct Worker {
    int index = 0;
    CompositeWorkerParts parts;
    Rng rng;
    std::unique_ptr<CompositeController> controller;
    CompositeSegment segment;
  };
  // One primitive's share of an iteration, gathered over the workers in order.
  struct PrimitiveBatch {
    std::vector<const TransitionEntry*> rows;  // its PPO rows (entries of its transitions)
    std::vector<int> previous;                 // per row: the primitive run before its transition
    std::vector<double> advantages, returns;   // per row; advantages normalised per worker
    std::vector<Eigen::VectorXd> new_states;   // labelled states, for its predictor's normaliser
    int successes = 0;                         // over its transitions
    double length_sum = 0.0, reward_sum = 0.0;
  };

  rl::Collective& comm() const { return collective_ != nullptr ? *collective_ : single_; }
  bool PerRankState() const { return ranks() > 1 && UsesPredictors(method_); }

  // The named steps of RunIteration, in order.
  void Collect();
  // Every worker's segment in worker order: this rank's, and (over ranks) the others' gathered
  // into *remote; returns the seconds spent in the gather.
  double AllSegments(std::vector<CompositeSegment>* remote,
                     std::vector<const CompositeSegment*>* segments) const;
  int64_t SummariseEpisodes(const std::vector<const CompositeSegment*>& segments,
                            HrlIterationStats* stats) const;  // returns the env steps
  void GatherRows(const CompositeSegment& segment, std::vector<PrimitiveBatch>* batches) const;
  // local: the segment is this rank's, so its states go to this rank's buffers
  void LabelTransitions(const CompositeSegment& segment, bool local, HrlIterationStats* stats,
                        std::vector<PrimitiveBatch>* batches);
  void SummarisePrimitives(const std::vector<PrimitiveBatch>& batches,
                           HrlIterationStats* stats) const;
  void TrainPredictor(int p, const PrimitiveBatch& batch, PrimitiveIterationStats* stats);
  // Over ranks, with predictors: every predictor's Adam steps, each on the mean of the ranks'
  // gradients on their own batches, summed in rank order, and the transition policies' PPO;
  // each task computed by one rank and its result sent to the others (hrl_rank_predictors.cc).
  // Returns the seconds spent in collectives.
  double TrainOnRanks(const std::vector<PrimitiveBatch>& batches, HrlIterationStats* stats);
  // Task t's result (t < K: predictor t; t = K: the transition policies) to and from the bytes
  // that the ranks exchange.
  void PutUpdate(int task, const HrlIterationStats& stats, rl::CheckpointWriter* out) const;
  void GetUpdate(const rl::CheckpointReader& in, int task, HrlIterationStats* stats);
  void TrainTransitions(const std::vector<PrimitiveBatch>& batches, HrlIterationStats* stats);
  // The counters and timings that end RunIteration (t0 its start, collected the rollout's end).
  HrlIterationStats FinishIteration(std::chrono::steady_clock::time_point t0,
                                    std::chrono::steady_clock::time_point collected, int64_t steps,
                                    HrlIterationStats* stats);
  int local_workers() const { return static_cast<int>(workers_.size()); }
  double LrMult() const;

  // The checkpoint's per-rank part (hrl_rank_state.cc): this rank's predictor streams and buffers.
  void SaveRankState(const std::string& path, bool with_buffers) const;
  void LoadRankState(const std::string& path, int iteration, std::vector<Rng::State>* rngs,
                     std::vector<ProximityBuffers>* buffers) const;
  // Every worker's stream in worker order (collective over ranks).
  std::vector<Rng::State> AllWorkerRngs() const;
  // Rank 0's part of SaveCheckpoint.
  void WriteMainCheckpoint(const std::string& path, bool with_buffers,
                           const std::vector<Rng::State>& worker_rngs) const;
  // Removes this rank's files of `path` other than the current iteration's.
  void RemoveOlderRankStates(const std::string& path) const;

  HrlConfig config_;
  HrlMethod method_;
  rl::Collective* collective_ = nullptr;
  mutable rl::SingleProcess single_;
  int first_worker_ = 0;  // this rank's first worker
  env::EnvSpec spec_;
  std::vector<env::EnvSpec> primitive_specs_;
  std::vector<std::unique_ptr<Worker>> workers_;
  std::vector<TransitionPolicy> transitions_;
  std::vector<rl::Adam> transition_adam_;
  std::vector<ProximityPredictor> predictors_;
  std::vector<rl::Adam> predictor_adam_;
  std::vector<ProximityBuffers> buffers_;
  std::vector<int64_t> initiation_rows_;
  std::vector<uint32_t> initiation_crc_;
  Rng update_rng_;
  std::vector<Rng> predictor_rngs_;       // one per primitive: the predictors train in parallel
  std::unique_ptr<rl::WorkerPool> pool_;  // W threads: collection, update; none when W = 1
  // one thread per update task (K predictors and the transition policies) when W > 1 in one
  // process: the tasks take unequal times, and W threads would leave one core idle while another
  // trains a second predictor; with a thread each, the OS shares the cores among them
  std::unique_ptr<rl::WorkerPool> update_pool_;
  int iteration_ = 0;
  int64_t env_steps_ = 0;
  double wall_s_ = 0.0;
  std::vector<std::pair<std::string, std::string>> metadata_;
};

// A trained run's models, for evaluation and rendering (no buffers, no optimiser state).
struct HrlModelSet {
  HrlConfig config;
  std::vector<std::pair<std::string, std::string>> metadata;
  std::vector<TransitionPolicy> transitions;   // empty for no-tp
  std::vector<ProximityPredictor> predictors;  // empty without predictors
  CompositeModels models() const;
};
// Reads the models of an HRL checkpoint for complex_spec and its primitives' specs; InputError
// naming the file and field if it was written for another task or primitives.
HrlModelSet LoadHrlModels(const std::string& path, const env::EnvSpec& complex_spec,
                          const std::vector<env::EnvSpec>& primitive_specs);
// Whether path holds an HRL checkpoint (kind "hrl-trainer"); false for any other or bad file.
bool IsHrlCheckpoint(const std::string& path);

}  // namespace sb::hrl
