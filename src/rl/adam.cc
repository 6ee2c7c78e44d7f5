#include "rl/adam.h"

#include <cmath>

#include "common/error.h"

namespace sb::rl {

void ClipPerTensor(const std::vector<ParamSegment>& tensors, double clip,
                   Eigen::Ref<Eigen::VectorXd> grad) {
  if (clip <= 0.0) return;
  for (const ParamSegment& s : tensors) {
    SB_CHECK(s.offset >= 0 && s.offset + s.size <= grad.size(), "tensor outside the gradient");
    auto g = grad.segment(s.offset, s.size);
    const double norm = g.norm();
    // as tf.clip_by_norm: g * clip / max(norm, clip)
    if (norm > clip) g *= clip / norm;
  }
}

Adam::Adam(int num_params, const AdamConfig& config)
    : config_(config),
      m_(Eigen::VectorXd::Zero(num_params)),
      v_(Eigen::VectorXd::Zero(num_params)) {}

void Adam::Step(Eigen::Ref<Eigen::VectorXd> grad, double lr,
                const std::vector<ParamSegment>& tensors, Eigen::Ref<Eigen::VectorXd> theta) {
  SB_CHECK(grad.size() == m_.size() && theta.size() == m_.size(),
           "Adam over " << m_.size() << " parameters got a gradient of " << grad.size()
                        << " and parameters of " << theta.size());
  ClipPerTensor(tensors, config_.grad_clip, grad);
  ++t_;
  const double td = static_cast<double>(t_);
  const double a =
      lr * std::sqrt(1.0 - std::pow(config_.beta2, td)) / (1.0 - std::pow(config_.beta1, td));
  m_ = config_.beta1 * m_ + (1.0 - config_.beta1) * grad;
  v_ = config_.beta2 * v_ + (1.0 - config_.beta2) * grad.cwiseAbs2();
  theta.array() -= a * m_.array() / (v_.array().sqrt() + config_.epsilon);
}

void Adam::SetState(const Eigen::Ref<const Eigen::VectorXd>& m,
                    const Eigen::Ref<const Eigen::VectorXd>& v, int64_t t) {
  SB_CHECK(m.size() == m_.size() && v.size() == v_.size(), "Adam state has the wrong size");
  m_ = m;
  v_ = v;
  t_ = t;
}

}  // namespace sb::rl
