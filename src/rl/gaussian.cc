#include "rl/gaussian.h"

#include <cmath>

#include "common/error.h"

namespace sb::rl {

namespace {
constexpr double kLog2Pi = 1.8378770664093454836;  // log(2 pi)
}  // namespace

Eigen::VectorXd GaussianLogProb(const Eigen::Ref<const Eigen::MatrixXd>& mean,
                                const Eigen::Ref<const Eigen::VectorXd>& logstd,
                                const Eigen::Ref<const Eigen::MatrixXd>& actions) {
  SB_CHECK(mean.rows() == logstd.size() && actions.rows() == mean.rows() &&
               actions.cols() == mean.cols(),
           "Gaussian log-prob: shape mismatch");
  const Eigen::ArrayXd inv_std = (-logstd.array()).exp();
  const double constant = -0.5 * static_cast<double>(logstd.size()) * kLog2Pi - logstd.sum();
  Eigen::VectorXd out(mean.cols());
  for (Eigen::Index j = 0; j < mean.cols(); ++j) {
    const double quad = ((actions.col(j) - mean.col(j)).array() * inv_std).square().sum();
    out[j] = -0.5 * quad + constant;
  }
  return out;
}

void GaussianLogProbGrad(const Eigen::Ref<const Eigen::MatrixXd>& mean,
                         const Eigen::Ref<const Eigen::VectorXd>& logstd,
                         const Eigen::Ref<const Eigen::MatrixXd>& actions, Eigen::MatrixXd* d_mean,
                         Eigen::MatrixXd* d_logstd) {
  SB_CHECK(mean.rows() == logstd.size() && actions.rows() == mean.rows() &&
               actions.cols() == mean.cols(),
           "Gaussian log-prob gradient: shape mismatch");
  const Eigen::ArrayXd inv_std = (-logstd.array()).exp();
  d_mean->resize(mean.rows(), mean.cols());
  d_logstd->resize(mean.rows(), mean.cols());
  for (Eigen::Index j = 0; j < mean.cols(); ++j) {
    const Eigen::ArrayXd z = (actions.col(j) - mean.col(j)).array() * inv_std;
    d_mean->col(j) = (z * inv_std).matrix();
    d_logstd->col(j) = (z.square() - 1.0).matrix();
  }
}

double GaussianEntropy(const Eigen::Ref<const Eigen::VectorXd>& logstd) {
  return logstd.sum() + 0.5 * static_cast<double>(logstd.size()) * (kLog2Pi + 1.0);
}

Eigen::VectorXd GaussianKl(const Eigen::Ref<const Eigen::MatrixXd>& mean_p,
                           const Eigen::Ref<const Eigen::VectorXd>& logstd_p,
                           const Eigen::Ref<const Eigen::MatrixXd>& mean_q,
                           const Eigen::Ref<const Eigen::VectorXd>& logstd_q) {
  SB_CHECK(mean_p.rows() == mean_q.rows() && mean_p.cols() == mean_q.cols() &&
               logstd_p.size() == mean_p.rows() && logstd_q.size() == mean_p.rows(),
           "Gaussian KL: shape mismatch");
  const Eigen::ArrayXd var_p = (2.0 * logstd_p.array()).exp();
  const Eigen::ArrayXd inv_2var_q = 0.5 * (-2.0 * logstd_q.array()).exp();
  const double log_ratio = (logstd_q - logstd_p).sum();
  Eigen::VectorXd out(mean_p.cols());
  for (Eigen::Index j = 0; j < mean_p.cols(); ++j) {
    const Eigen::ArrayXd diff2 = (mean_p.col(j) - mean_q.col(j)).array().square();
    out[j] =
        log_ratio + ((var_p + diff2) * inv_2var_q).sum() - 0.5 * static_cast<double>(mean_p.rows());
  }
  return out;
}

void GaussianSample(const Eigen::Ref<const Eigen::VectorXd>& mean,
                    const Eigen::Ref<const Eigen::VectorXd>& logstd, Rng* rng,
                    Eigen::Ref<Eigen::VectorXd> action) {
  SB_CHECK(mean.size() == logstd.size() && action.size() == mean.size(),
           "Gaussian sample: shape mismatch");
  for (Eigen::Index i = 0; i < mean.size(); ++i)
    action[i] = mean[i] + std::exp(logstd[i]) * rng->Normal();
}

}  // namespace sb::rl
