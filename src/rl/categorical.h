#pragma once
// Categorical distribution from logits (algorithms.md 1.4): logits are (K x B), one column per
// sample. Everything is computed on max-shifted logits, so large logits do not overflow.
#include <vector>

#include <Eigen/Core>

#include "common/rng.h"

namespace sb::rl {

// log softmax(l)[label] per column (B); labels[j] in [0, K).
Eigen::VectorXd CategoricalLogProb(const Eigen::Ref<const Eigen::MatrixXd>& logits,
                                   const std::vector<int>& labels);

// d log p(label) / d logits = onehot(label) - softmax(l), (K x B).
Eigen::MatrixXd CategoricalLogProbGrad(const Eigen::Ref<const Eigen::MatrixXd>& logits,
                                       const std::vector<int>& labels);

// -sum_k p_k log p_k per column (B).
Eigen::VectorXd CategoricalEntropy(const Eigen::Ref<const Eigen::MatrixXd>& logits);

// KL(p || q) = sum_k p_k (log p_k - log q_k) per column (B).
Eigen::VectorXd CategoricalKl(const Eigen::Ref<const Eigen::MatrixXd>& logits_p,
                              const Eigen::Ref<const Eigen::MatrixXd>& logits_q);

// Gumbel-max: argmax_k (l_k - log(-log U_k)), U_k ~ Uniform(0, 1), drawn in index order.
int CategoricalSample(const Eigen::Ref<const Eigen::VectorXd>& logits, Rng* rng);

// The deterministic choice: argmax_k l_k (the first on ties).
int CategoricalMode(const Eigen::Ref<const Eigen::VectorXd>& logits);

}  // namespace sb::rl
