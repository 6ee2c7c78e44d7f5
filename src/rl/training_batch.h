#pragma once
// What a policy update sees: the combined segment after the normaliser update, with the
// "old" policy's log-probabilities and means (algorithms.md 1.10: the old twin is a copy of the
// current networks taken after the normaliser update, so they are computed here, once).
#include <vector>

#include <Eigen/Core>

#include "common/rng.h"
#include "rl/actor_critic.h"
#include "rl/parallel_for.h"

namespace sb::rl {

struct TrainingBatch {
  Eigen::MatrixXd inputs;      // (input_dim x N) normalised observations
  Eigen::MatrixXd actions;     // (act_dim x N)
  Eigen::VectorXd advantages;  // (N) normalised for the update
  Eigen::VectorXd returns;     // (N) value targets
  Eigen::VectorXd old_logp;    // (N) log pi_old(a | s)
  Eigen::MatrixXd old_mean;    // (act_dim x N) pi_old's mean
  Eigen::VectorXd old_logstd;  // (act_dim)
  // The batch is W workers' segments concatenated in worker order, rows_per_worker rows each
  // (0 = one worker). Minibatches and the Fisher subsample follow this structure.
  int rows_per_worker = 0;

  int size() const { return static_cast<int>(inputs.cols()); }
  int num_workers() const { return rows_per_worker > 0 ? size() / rows_per_worker : 1; }
  int worker_rows() const { return rows_per_worker > 0 ? rows_per_worker : size(); }
};

// (A - mean(A)) / max(std(A), min_std), std with divisor N. With min_std = 0 (TRPO's "no
// epsilon") a constant A is only centred. why: the reference divides by 0 there.
void NormalizeAdvantages(double min_std, Eigen::VectorXd* advantages);

// Builds the batch from flat observations (obs_dim x N), actions, raw advantages and returns,
// with the current networks of ac as the old policy.
TrainingBatch MakeTrainingBatch(const ActorCritic& ac, const Eigen::Ref<const Eigen::MatrixXd>& obs,
                                const Eigen::Ref<const Eigen::MatrixXd>& actions,
                                const Eigen::Ref<const Eigen::VectorXd>& advantages,
                                const Eigen::Ref<const Eigen::VectorXd>& returns);
// The same, with rows_per_worker set and the normalisation and old-policy pass split into one
// chunk per worker segment on pool (may be null): the same bits with or without the pool. ws
// (may be null) keeps one forward workspace per chunk across calls.
TrainingBatch MakeTrainingBatch(const ActorCritic& ac, const Eigen::Ref<const Eigen::MatrixXd>& obs,
                                const Eigen::Ref<const Eigen::MatrixXd>& actions,
                                const Eigen::Ref<const Eigen::VectorXd>& advantages,
                                const Eigen::Ref<const Eigen::VectorXd>& returns,
                                int rows_per_worker, WorkerPool* pool,
                                std::vector<Mlp::Workspace>* ws = nullptr);

// Fisher-Yates with Rng::UniformInt, so the permutation is the same on every platform.
std::vector<int> RandomPermutation(int n, Rng* rng);

// One epoch's minibatches as the reference's W workers draw them (algorithms.md 1.7, 7.2):
// each worker shuffles its own rows (a fresh permutation per epoch, workers in order), takes
// B = min(minibatch_size, its rows) rows per minibatch and drops its partial batch; minibatch k
// holds the k-th slice of every worker, worker 0 first. One Adam step on a minibatch's mean
// gradient is then MpiAdam's average of the W workers' minibatch gradients.
struct EpochOrder {
  std::vector<int> order;      // row indices; consecutive runs of rows_per_minibatch
  int rows_per_minibatch = 0;  // W * B
  int num_minibatches = 0;     // floor(rows_per_worker / B)
};
EpochOrder ShuffleEpoch(const TrainingBatch& batch, int minibatch_size, Rng* rng);

// Copies the columns order[begin, begin + count) of batch into *out (old_logstd as well).
void GatherMinibatch(const TrainingBatch& batch, const std::vector<int>& order, int begin,
                     int count, TrainingBatch* out);

// Only the inputs and returns of the rows rows[0 .. count): a value fit's minibatch (TRPO's, and
// PPO's value task, gathered apart from the policy's so that the two run concurrently).
void GatherValueTargets(const TrainingBatch& batch, const int* rows, int count,
                        Eigen::MatrixXd* inputs, Eigen::VectorXd* returns);

// Every `stride`-th row of each worker's segment, from its first (TRPO's Fisher subsample);
// rows_per_worker is set to the rows taken from each worker when the batch has it set.
TrainingBatch Subsample(const TrainingBatch& batch, int stride);

}  // namespace sb::rl

namespace sb::rl {

// What one update reports (the CSV columns kl, entropy, value_loss, and more), measured on the
// whole batch after the update.
struct UpdateStats {
  double policy_loss = 0.0;         // PPO: clipped surrogate loss; TRPO: -surrogate
  double value_loss = 0.0;          // mean (V - R)^2
  double entropy = 0.0;             // Gaussian entropy (state-independent)
  double kl = 0.0;                  // mean KL(pi_old || pi)
  double clipfrac = 0.0;            // PPO: share of ratios outside [1 - eps, 1 + eps]
  double explained_variance = 0.0;  // 1 - Var(R - V) / Var(R)
  bool step_accepted = true;        // TRPO: whether the line search took a step
};

// Fills value_loss, entropy, kl and explained_variance from ac's current networks.
void ComputeDiagnostics(const ActorCritic& ac, const TrainingBatch& batch, UpdateStats* stats);

// Buffers of the chunked ComputeDiagnostics, kept across iterations.
struct DiagnosticsWorkspace {
  std::vector<Mlp::Workspace> pi, vf;  // per chunk
  std::vector<double> kl_sum;          // per chunk
  Eigen::VectorXd err;                 // (N) V - R
};
// The same statistics with the passes split into one chunk per worker segment on pool (may be
// null) and the sums added in worker order. If known_kl is not null it is the kl (TRPO's line
// search measured it at the final parameters) and the policy pass is skipped.
void ComputeDiagnostics(const ActorCritic& ac, const TrainingBatch& batch, const double* known_kl,
                        DiagnosticsWorkspace* ws, WorkerPool* pool, UpdateStats* stats);

}  // namespace sb::rl
