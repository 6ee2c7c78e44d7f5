#include "rl/normalizer.h"

#include <algorithm>

#include "common/error.h"

namespace sb::rl {

RunningMeanStd::RunningMeanStd(int dim)
    : sum_(Eigen::VectorXd::Zero(dim)), sumsq_(Eigen::VectorXd::Constant(dim, kInitialSumsq)) {
  Recompute();
}

void RunningMeanStd::Update(const Eigen::Ref<const Eigen::MatrixXd>& X) {
  SB_CHECK(X.rows() == dim(), "normaliser: expected " << dim() << " rows, got " << X.rows());
  for (Eigen::Index j = 0; j < X.cols(); ++j) {
    sum_ += X.col(j);
    sumsq_.array() += X.col(j).array().square();
  }
  count_ += static_cast<double>(X.cols());
  Recompute();
}

void RunningMeanStd::SetState(const Eigen::Ref<const Eigen::VectorXd>& sum,
                              const Eigen::Ref<const Eigen::VectorXd>& sumsq, double count) {
  SB_CHECK(sum.size() == dim() && sumsq.size() == dim(), "normaliser state has the wrong size");
  sum_ = sum;
  sumsq_ = sumsq;
  count_ = count;
  Recompute();
}

void RunningMeanStd::Recompute() {
  mean_ = sum_ / count_;
  std_ = (sumsq_.array() / count_ - mean_.array().square()).max(kVarianceFloor).sqrt().matrix();
}

void RunningMeanStd::Normalize(const Eigen::Ref<const Eigen::VectorXd>& x,
                               Eigen::Ref<Eigen::VectorXd> out) const {
  out = ((x - mean_).array() / std_.array()).max(-kClip).min(kClip).matrix();
}

ObsNormalizer::ObsNormalizer(const env::EnvSpec& spec, const std::vector<std::string>& groups)
    : obs_dim_(spec.obs_dim) {
  for (const std::string& name : groups) {
    const env::ObsGroup* g = spec.FindGroup(name);
    if (g == nullptr) {
      std::string known;
      for (const auto& h : spec.obs_groups) known += (known.empty() ? "" : ", ") + h.name;
      throw InputError(spec.task + ": observation group '" + name +
                       "' does not exist (groups: " + known + ")");
    }
    SB_CHECK(g->start >= 0 && g->start + g->size <= spec.obs_dim, "group outside the observation");
    groups_.push_back(*g);
    stats_.emplace_back(g->size);
    input_dim_ += g->size;
  }
}

void ObsNormalizer::Update(const Eigen::Ref<const Eigen::MatrixXd>& obs) {
  SB_CHECK(obs.rows() == obs_dim_, "observations: expected " << obs_dim_ << " rows");
  for (size_t k = 0; k < groups_.size(); ++k)
    stats_[k].Update(obs.middleRows(groups_[k].start, groups_[k].size));
}

void ObsNormalizer::Normalize(const Eigen::Ref<const Eigen::VectorXd>& obs,
                              Eigen::Ref<Eigen::VectorXd> input) const {
  SB_CHECK(obs.size() == obs_dim_ && input.size() == input_dim_,
           "observation of " << obs.size() << " values, expected " << obs_dim_);
  int at = 0;
  for (size_t k = 0; k < groups_.size(); ++k) {
    const int n = groups_[k].size;
    stats_[k].Normalize(obs.segment(groups_[k].start, n), input.segment(at, n));
    at += n;
  }
}

Eigen::MatrixXd ObsNormalizer::NormalizeBatch(const Eigen::Ref<const Eigen::MatrixXd>& obs) const {
  Eigen::MatrixXd out(input_dim_, obs.cols());
  for (Eigen::Index j = 0; j < obs.cols(); ++j) Normalize(obs.col(j), out.col(j));
  return out;
}

std::vector<std::string> DefaultInputGroups(const env::EnvSpec& spec,
                                            const std::vector<std::string>& exclude) {
  std::vector<std::string> out;
  for (const auto& g : spec.obs_groups)
    if (std::find(exclude.begin(), exclude.end(), g.name) == exclude.end()) out.push_back(g.name);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace sb::rl
