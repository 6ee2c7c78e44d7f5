#include "rl/categorical.h"

#include <cmath>

#include "common/error.h"

namespace sb::rl {

namespace {

// log softmax of one column, from max-shifted logits.
Eigen::ArrayXd LogSoftmax(const Eigen::Ref<const Eigen::VectorXd>& l) {
  const Eigen::ArrayXd shifted = l.array() - l.maxCoeff();
  return shifted - std::log(shifted.exp().sum());
}

void CheckLabels(const Eigen::Ref<const Eigen::MatrixXd>& logits, const std::vector<int>& labels) {
  SB_CHECK(static_cast<Eigen::Index>(labels.size()) == logits.cols(),
           "categorical: " << labels.size() << " labels for " << logits.cols() << " columns");
  for (int label : labels)
    SB_CHECK(label >= 0 && label < logits.rows(),
             "categorical: label " << label << " out of range");
}

}  // namespace

Eigen::VectorXd CategoricalLogProb(const Eigen::Ref<const Eigen::MatrixXd>& logits,
                                   const std::vector<int>& labels) {
  CheckLabels(logits, labels);
  Eigen::VectorXd out(logits.cols());
  for (Eigen::Index j = 0; j < logits.cols(); ++j) out[j] = LogSoftmax(logits.col(j))[labels[j]];
  return out;
}

Eigen::MatrixXd CategoricalLogProbGrad(const Eigen::Ref<const Eigen::MatrixXd>& logits,
                                       const std::vector<int>& labels) {
  CheckLabels(logits, labels);
  Eigen::MatrixXd out(logits.rows(), logits.cols());
  for (Eigen::Index j = 0; j < logits.cols(); ++j) {
    out.col(j) = -LogSoftmax(logits.col(j)).exp().matrix();
    out(labels[j], j) += 1.0;
  }
  return out;
}

Eigen::VectorXd CategoricalEntropy(const Eigen::Ref<const Eigen::MatrixXd>& logits) {
  Eigen::VectorXd out(logits.cols());
  for (Eigen::Index j = 0; j < logits.cols(); ++j) {
    const Eigen::ArrayXd logp = LogSoftmax(logits.col(j));
    out[j] = -(logp.exp() * logp).sum();
  }
  return out;
}

Eigen::VectorXd CategoricalKl(const Eigen::Ref<const Eigen::MatrixXd>& logits_p,
                              const Eigen::Ref<const Eigen::MatrixXd>& logits_q) {
  SB_CHECK(logits_p.rows() == logits_q.rows() && logits_p.cols() == logits_q.cols(),
           "categorical KL: shape mismatch");
  Eigen::VectorXd out(logits_p.cols());
  for (Eigen::Index j = 0; j < logits_p.cols(); ++j) {
    const Eigen::ArrayXd logp = LogSoftmax(logits_p.col(j));
    const Eigen::ArrayXd logq = LogSoftmax(logits_q.col(j));
    out[j] = (logp.exp() * (logp - logq)).sum();
  }
  return out;
}

int CategoricalSample(const Eigen::Ref<const Eigen::VectorXd>& logits, Rng* rng) {
  SB_CHECK(logits.size() > 0, "categorical: no classes");
  int best = 0;
  double best_value = -INFINITY;
  for (Eigen::Index k = 0; k < logits.size(); ++k) {
    double u = rng->Uniform();
    while (u <= 0.0) u = rng->Uniform();
    const double value = logits[k] - std::log(-std::log(u));
    if (value > best_value) {
      best_value = value;
      best = static_cast<int>(k);
    }
  }
  return best;
}

int CategoricalMode(const Eigen::Ref<const Eigen::VectorXd>& logits) {
  SB_CHECK(logits.size() > 0, "categorical: no classes");
  Eigen::Index best = 0;
  logits.maxCoeff(&best);
  return static_cast<int>(best);
}

}  // namespace sb::rl
