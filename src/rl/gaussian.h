#pragma once
// Diagonal Gaussian over actions with a state-independent log-std (algorithms.md 1.3). Batches
// are columns: mean and actions are (act_dim x B); logstd is (act_dim), shared by every column.
#include <Eigen/Core>

#include "common/rng.h"

namespace sb::rl {

// log p(a) = -1/2 sum_i ((a_i - mu_i) / sigma_i)^2 - d/2 log(2 pi) - sum_i log sigma_i, per
// column (B).
Eigen::VectorXd GaussianLogProb(const Eigen::Ref<const Eigen::MatrixXd>& mean,
                                const Eigen::Ref<const Eigen::VectorXd>& logstd,
                                const Eigen::Ref<const Eigen::MatrixXd>& actions);

// Per-column derivatives of log p(a): d_mean = (a - mu) / sigma^2 (act_dim x B), d_logstd =
// ((a - mu) / sigma)^2 - 1 (act_dim x B).
void GaussianLogProbGrad(const Eigen::Ref<const Eigen::MatrixXd>& mean,
                         const Eigen::Ref<const Eigen::VectorXd>& logstd,
                         const Eigen::Ref<const Eigen::MatrixXd>& actions, Eigen::MatrixXd* d_mean,
                         Eigen::MatrixXd* d_logstd);

// sum_i (log sigma_i + 1/2 log(2 pi e)); its gradient w.r.t. each logstd_i is 1.
double GaussianEntropy(const Eigen::Ref<const Eigen::VectorXd>& logstd);

// KL(p || q) per column: sum_i [log sigma_q - log sigma_p + (sigma_p^2 + (mu_p - mu_q)^2) /
// (2 sigma_q^2) - 1/2].
Eigen::VectorXd GaussianKl(const Eigen::Ref<const Eigen::MatrixXd>& mean_p,
                           const Eigen::Ref<const Eigen::VectorXd>& logstd_p,
                           const Eigen::Ref<const Eigen::MatrixXd>& mean_q,
                           const Eigen::Ref<const Eigen::VectorXd>& logstd_q);

// One stochastic action mu + sigma * N(0, I), drawn from rng in index order; allocates nothing.
void GaussianSample(const Eigen::Ref<const Eigen::VectorXd>& mean,
                    const Eigen::Ref<const Eigen::VectorXd>& logstd, Rng* rng,
                    Eigen::Ref<Eigen::VectorXd> action);

}  // namespace sb::rl
