#pragma once
// The transition policies' PPO (algorithms.md 5.9, paper B.5), per minibatch:
//   rho_a   = log pi(a|s) - log pi_old(a|s)                       (Gaussian, summed over dims)
//   rho_tau = log pi(tau|s) - clip(log pi_old(tau|s), -20, 20)     (termination head)
//   log r   = m_a rho_a + m_tau rho_tau
//   L = -mean(min(r A, clip(r, 1 - eps, 1 + eps) A)) - entropy_coef H(Gaussian)
//       + value_coef mean (V - R)^2
// m_a = 1 when the action was executed (not on a termination entry) and m_tau = 1 when the
// policy itself chose tau; a forced stop at the decision limit has m_tau = 0.
// why: the reference trains forced stops and episode-cut ends as if "terminate" had been sampled
// (algorithms.md 9.3 item 8); here only decisions the policy took enter the ratio
// (docs/method.md).
// One Adam over every parameter (trunk, heads, logstd, value) with per-tensor clipping.
#include <vector>

#include <Eigen/Core>

#include "common/rng.h"
#include "hrl/transition_policy.h"
#include "rl/adam.h"
#include "rl/training_batch.h"

namespace sb::hrl {

struct TransitionPpoConfig {
  double clip_param = 0.2;      // eps (x lrmult)
  int epochs = 10;              // optim_epochs
  int minibatch_size = 64;      // rows per worker; a minibatch holds W x 64 pooled rows
  int max_steps = 1570;         // Adam steps per iteration at most (10 x 157)
  double learning_rate = 1e-4;  // optim_stepsize (x lrmult)
  double entropy_coef = 1e-3;   // trans_entcoeff (Gaussian entropy only)
  double value_coef = 1.0;
  double gamma = 0.99;
  double lambda = 0.98;
  double adv_min_std = 1e-6;
  double grad_clip = 10.0;  // per-tensor (trans_max_grad_norm)
  double beta1 = 0.9;
  bool lr_decay = false;  // the scripts pass --lr_decay False for every transition method
  double old_term_logp_clip = 20.0;

  template <class V>
  void Visit(V& v) {
    v("clip_param", clip_param);
    v("epochs", epochs);
    v("minibatch_size", minibatch_size);
    v("max_steps", max_steps);
    v("learning_rate", learning_rate);
    v("entropy_coef", entropy_coef);
    v("value_coef", value_coef);
    v("gamma", gamma);
    v("lambda", lambda);
    v("adv_min_std", adv_min_std);
    v("grad_clip", grad_clip);
    v("beta1", beta1);
    v("lr_decay", lr_decay);
    v("old_term_logp_clip", old_term_logp_clip);
  }
};

// Transition entries for one policy's update (columns).
struct TransitionBatch {
  Eigen::MatrixXd inputs;        // (input_dim x N) network inputs (normalised + one-hot)
  Eigen::MatrixXd actions;       // (act_dim x N)
  std::vector<int> terms;        // (N) stored termination class (1 = terminate)
  Eigen::VectorXd action_mask;   // (N) m_a
  Eigen::VectorXd term_mask;     // (N) m_tau
  Eigen::VectorXd advantages;    // (N) normalised for the update
  Eigen::VectorXd returns;       // (N)
  Eigen::VectorXd old_logp_a;    // (N)
  Eigen::VectorXd old_logp_tau;  // (N) unclipped; the loss clips it

  int size() const { return static_cast<int>(inputs.cols()); }
};

// Fills inputs from flat observations (and each column's previous primitive, for a one-hot of
// the previous primitive; empty: none) and the old log-probabilities from policy's current
// networks (after its normaliser update). Other fields must already be set.
void FillTransitionBatch(const TransitionPolicy& policy,
                         const Eigen::Ref<const Eigen::MatrixXd>& obs,
                         const std::vector<int>& previous, TransitionBatch* batch);

struct TransitionLossTerms {
  double total = 0.0, policy = 0.0, value = 0.0, entropy = 0.0, clipfrac = 0.0;
};

// The loss at policy's parameters on the minibatch columns `rows` of batch. If grad is not null
// it receives dL/d(all parameters) (TransitionPolicy::GetParams layout).
TransitionLossTerms TransitionLoss(const TransitionPolicy& policy, const TransitionBatch& batch,
                                   const std::vector<int>& rows, double clip,
                                   const TransitionPpoConfig& config, Eigen::VectorXd* grad);

struct TransitionUpdateStats {
  int rows = 0;
  int adam_steps = 0;
  double policy_loss = 0.0, value_loss = 0.0, entropy = 0.0, clipfrac = 0.0;  // last epoch
};

// One update: epochs over shuffled minibatches of B = min(minibatch_size * workers, N) rows
// (partial batch dropped), stopping after max_steps Adam steps.
TransitionUpdateStats TransitionPpoUpdate(const TransitionPpoConfig& config, double lrmult,
                                          int workers, const TransitionBatch& batch,
                                          TransitionPolicy* policy, rl::Adam* adam, Rng* rng);

// The Adam of a transition policy (beta1 from config, per-tensor clipping).
rl::Adam MakeTransitionAdam(const TransitionPolicy& policy, const TransitionPpoConfig& config);

}  // namespace sb::hrl
