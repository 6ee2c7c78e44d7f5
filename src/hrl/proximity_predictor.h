#pragma once
// One primitive's proximity predictor (paper 3.3, B.4; algorithms.md 2.3): the first N entries of
// the complex task's flat observation (N = the primitive's own observation size, acc included),
// one running mean/std normaliser over all N, clipped to [-5, 5], then 2 x 96 ReLU (Xavier
// uniform, zero biases) and one linear output f(x). P(x) = clip(f(x), 0, 1) is the reward signal;
// the loss uses f.
//
// Loss, the paper's equation 1 per sample:
//   L = 1/2 mean_{(s, v) in success batch} (f(s) - v)^2 + 1/2 mean_{s in failure batch} f(s)^2.
// why: the reference broadcasts a [B x 1] output against [B] labels, which regresses every success
// state to the batch-mean label (algorithms.md 9.1); docs/method.md.
#include <Eigen/Core>

#include "common/rng.h"
#include "rl/adam.h"
#include "rl/mlp.h"
#include "rl/normalizer.h"

namespace sb::hrl {

struct ProximityConfig {
  int hidden_layers = 2;
  int hidden_size = 96;
  double learning_rate = 1e-4;  // constant (never decayed)
  double beta1 = 0.5;           // Adam beta1
  double grad_clip = 10.0;      // per-tensor L2 clip (proximity_max_grad_norm)
  int steps = 785;              // Adam steps per iteration (5 x 157, algorithms.md 5.8)
  int batch_size = 64;          // success rows and failure rows per step, per worker

  template <class V>
  void Visit(V& v) {
    v("hidden_layers", hidden_layers);
    v("hidden_size", hidden_size);
    v("learning_rate", learning_rate);
    v("beta1", beta1);
    v("grad_clip", grad_clip);
    v("steps", steps);
    v("batch_size", batch_size);
  }
};

class ProximityPredictor {
 public:
  ProximityPredictor() = default;
  // input_dim = N; draws the weights from init_rng.
  ProximityPredictor(int input_dim, const ProximityConfig& config, Rng* init_rng);

  int input_dim() const { return normalizer_.dim(); }
  const rl::RunningMeanStd& normalizer() const { return normalizer_; }
  rl::RunningMeanStd& mutable_normalizer() { return normalizer_; }
  const rl::Mlp& net() const { return net_; }
  rl::Mlp& mutable_net() { return net_; }

  struct Workspace {
    Eigen::VectorXd input;
    Eigen::MatrixXd inputs;
    rl::Mlp::Workspace mlp;
  };
  // f(x) on the first input_dim() entries of obs.
  double Raw(const Eigen::Ref<const Eigen::VectorXd>& obs, Workspace* ws) const;
  // clip(f(x), 0, 1).
  double Proximity(const Eigen::Ref<const Eigen::VectorXd>& obs, Workspace* ws) const;
  // Normalised network inputs of the columns of states (input_dim x B).
  void NormalizeBatch(const Eigen::Ref<const Eigen::MatrixXd>& states, Eigen::MatrixXd* out) const;

 private:
  rl::RunningMeanStd normalizer_;
  rl::Mlp net_;
};

struct ProximityLossTerms {
  double total = 0.0;
  double success = 0.0;         // 1/2 mean (f - v)^2
  double failure = 0.0;         // 1/2 mean f^2
  double mean_f_success = 0.0;  // mean raw output on the success rows
  double mean_f_failure = 0.0;  // mean raw output on the failure rows
};

// The loss above on raw states (columns, at least input_dim rows) with success labels v. If grad
// is not null it receives dL/d(net params).
ProximityLossTerms ProximityLoss(const ProximityPredictor& predictor,
                                 const Eigen::Ref<const Eigen::MatrixXd>& success_states,
                                 const Eigen::Ref<const Eigen::VectorXd>& success_labels,
                                 const Eigen::Ref<const Eigen::MatrixXd>& failure_states,
                                 ProximityPredictor::Workspace* ws, Eigen::VectorXd* grad);

// The Adam of a predictor: beta1 from config, beta2 0.999, eps 1e-8, per-tensor clip.
rl::Adam MakeProximityAdam(const ProximityPredictor& predictor, const ProximityConfig& config);

}  // namespace sb::hrl
