#pragma once
// Running mean/std normaliser, exactly as algorithms.md 1.2: per-dimension accumulators
// sum = 0, sumsq = 0.01, count = 0.01 (so the initial mean is 0 and std 1);
// mean = sum / count, std = sqrt(max(sumsq / count - mean^2, 0.01)) (never below 0.1); an input
// becomes clip((x - mean) / std, -5, 5).
//
// ObsNormalizer builds a network input from a flat observation: one RunningMeanStd per
// observation group, the groups taken in the order given (alphabetical by default), each group
// normalised and clipped, then concatenated.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "env/env.h"

namespace sb::rl {

class RunningMeanStd {
 public:
  static constexpr double kInitialSumsq = 0.01;
  static constexpr double kInitialCount = 0.01;
  static constexpr double kVarianceFloor = 0.01;  // std >= 0.1
  static constexpr double kClip = 5.0;

  RunningMeanStd() = default;
  explicit RunningMeanStd(int dim);

  int dim() const { return static_cast<int>(sum_.size()); }
  // Adds the columns of X (dim x N): sum += sum_j x_j, sumsq += sum_j x_j^2, count += N. The
  // column sums run in column order, so the result does not depend on threading.
  void Update(const Eigen::Ref<const Eigen::MatrixXd>& X);

  const Eigen::VectorXd& mean() const { return mean_; }
  const Eigen::VectorXd& std() const { return std_; }
  const Eigen::VectorXd& sum() const { return sum_; }
  const Eigen::VectorXd& sumsq() const { return sumsq_; }
  double count() const { return count_; }
  // Restores the accumulators (checkpoints); recomputes mean and std.
  void SetState(const Eigen::Ref<const Eigen::VectorXd>& sum,
                const Eigen::Ref<const Eigen::VectorXd>& sumsq, double count);

  // clip((x - mean) / std, -5, 5), elementwise; out may not alias x.
  void Normalize(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> out) const;

 private:
  void Recompute();

  Eigen::VectorXd sum_, sumsq_;
  double count_ = kInitialCount;
  Eigen::VectorXd mean_, std_;  // cached from the accumulators
};

class ObsNormalizer {
 public:
  ObsNormalizer() = default;
  // groups: names of spec's observation groups to feed, in feeding order. Throws InputError
  // naming the group if the spec has no such group.
  ObsNormalizer(const env::EnvSpec& spec, const std::vector<std::string>& groups);

  int obs_dim() const { return obs_dim_; }
  int input_dim() const { return input_dim_; }
  const std::vector<env::ObsGroup>& groups() const { return groups_; }
  const std::vector<RunningMeanStd>& stats() const { return stats_; }
  std::vector<RunningMeanStd>& mutable_stats() { return stats_; }

  // Updates each group's statistics with the columns of flat observations (obs_dim x N).
  void Update(const Eigen::Ref<const Eigen::MatrixXd>& obs);
  // One flat observation (obs_dim) to one network input (input_dim); allocates nothing.
  void Normalize(const Eigen::Ref<const Eigen::VectorXd>& obs,
                 Eigen::Ref<Eigen::VectorXd> input) const;
  // Columns of flat observations (obs_dim x N) to network inputs (input_dim x N).
  Eigen::MatrixXd NormalizeBatch(const Eigen::Ref<const Eigen::MatrixXd>& obs) const;

 private:
  int obs_dim_ = 0;
  int input_dim_ = 0;
  std::vector<env::ObsGroup> groups_;  // copies of the spec's groups, in feeding order
  std::vector<RunningMeanStd> stats_;  // one per group
};

// The reference's default input groups (algorithms.md 2.1): every group of the spec except
// those named in `exclude`, sorted alphabetically by name.
std::vector<std::string> DefaultInputGroups(const env::EnvSpec& spec,
                                            const std::vector<std::string>& exclude = {"acc"});

}  // namespace sb::rl
