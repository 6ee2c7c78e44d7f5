#pragma once
// Adam over one flat parameter vector, as the reference's MpiAdam (algorithms.md 1.5) with the
// worker average already done by the caller: t += 1; a = lr sqrt(1 - beta2^t) / (1 - beta1^t);
// m = beta1 m + (1 - beta1) g; v = beta2 v + (1 - beta2) g^2; theta -= a m / (sqrt(v) + eps).
// Optional per-tensor clipping (algorithms.md 1.6): each tensor's slice of g is scaled to L2
// norm <= grad_clip separately; the global norm is not clipped.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "rl/mlp.h"

namespace sb::rl {

struct AdamConfig {
  double beta1 = 0.9;  // proximity predictors use 0.5
  double beta2 = 0.999;
  double epsilon = 1e-8;
  double grad_clip = 0.0;  // per-tensor L2 clip; 0 = off (flat PPO/TRPO); transitions use 10

  template <class V>
  void Visit(V& v) {
    v("beta1", beta1);
    v("beta2", beta2);
    v("epsilon", epsilon);
    v("grad_clip", grad_clip);
  }
};

// Scales each tensor's slice of grad to L2 norm <= clip (no-op when clip <= 0).
void ClipPerTensor(const std::vector<ParamSegment>& tensors, double clip,
                   Eigen::Ref<Eigen::VectorXd> grad);

class Adam {
 public:
  Adam() = default;
  Adam(int num_params, const AdamConfig& config);

  const AdamConfig& config() const { return config_; }
  int num_params() const { return static_cast<int>(m_.size()); }

  // One step on theta. grad is clipped in place per tensor when config().grad_clip > 0
  // (tensors must then tile the vector).
  void Step(Eigen::Ref<Eigen::VectorXd> grad, double lr, const std::vector<ParamSegment>& tensors,
            Eigen::Ref<Eigen::VectorXd> theta);

  // State, for checkpoints.
  const Eigen::VectorXd& m() const { return m_; }
  const Eigen::VectorXd& v() const { return v_; }
  int64_t t() const { return t_; }
  void SetState(const Eigen::Ref<const Eigen::VectorXd>& m,
                const Eigen::Ref<const Eigen::VectorXd>& v, int64_t t);

 private:
  AdamConfig config_;
  Eigen::VectorXd m_, v_;
  int64_t t_ = 0;
};

}  // namespace sb::rl
