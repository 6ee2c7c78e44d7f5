#include "hrl/transition_ppo.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "rl/categorical.h"
#include "rl/gaussian.h"

namespace sb::hrl {

void FillTransitionBatch(const TransitionPolicy& policy,
                         const Eigen::Ref<const Eigen::MatrixXd>& obs,
                         const std::vector<int>& previous, TransitionBatch* batch) {
  const int n = static_cast<int>(obs.cols());
  SB_CHECK(batch->actions.cols() == n && static_cast<int>(batch->terms.size()) == n,
           "transition batch: column counts differ");
  batch->inputs = policy.MakeInputs(obs, previous);
  rl::Mlp::Workspace trunk, mean, term;
  const Eigen::MatrixXd h = policy.trunk().Forward(batch->inputs, &trunk);
  batch->old_logp_a =
      rl::GaussianLogProb(policy.mean_head().Forward(h, &mean), policy.logstd(), batch->actions);
  batch->old_logp_tau = rl::CategoricalLogProb(policy.term_head().Forward(h, &term), batch->terms);
}

TransitionLossTerms TransitionLoss(const TransitionPolicy& policy, const TransitionBatch& batch,
                                   const std::vector<int>& rows, double clip,
                                   const TransitionPpoConfig& config, Eigen::VectorXd* grad) {
  const int B = static_cast<int>(rows.size());
  SB_CHECK(B > 0, "transition loss on an empty minibatch");
  const double inv_b = 1.0 / B;
  Eigen::MatrixXd X(policy.input_dim(), B), A(policy.act_dim(), B);
  std::vector<int> terms(B);
  for (int k = 0; k < B; ++k) {
    X.col(k) = batch.inputs.col(rows[k]);
    A.col(k) = batch.actions.col(rows[k]);
    terms[k] = batch.terms[rows[k]];
  }
  rl::Mlp::Workspace ws_trunk, ws_mean, ws_term, ws_vf;
  const Eigen::MatrixXd& h = policy.trunk().Forward(X, &ws_trunk);
  const Eigen::MatrixXd& mean = policy.mean_head().Forward(h, &ws_mean);
  const Eigen::MatrixXd& logits = policy.term_head().Forward(h, &ws_term);
  const Eigen::VectorXd logp_a = rl::GaussianLogProb(mean, policy.logstd(), A);
  const Eigen::VectorXd logp_tau = rl::CategoricalLogProb(logits, terms);

  TransitionLossTerms out;
  Eigen::VectorXd d_logr(B);  // dL / d log r
  int clipped = 0;
  const double lim = config.old_term_logp_clip;
  for (int k = 0; k < B; ++k) {
    const int j = rows[k];
    const double logr =
        batch.action_mask[j] * (logp_a[k] - batch.old_logp_a[j]) +
        batch.term_mask[j] * (logp_tau[k] - std::clamp(batch.old_logp_tau[j], -lim, lim));
    const double r = std::exp(logr);
    const double adv = batch.advantages[j];
    const double surr1 = r * adv;
    const double surr2 = std::clamp(r, 1.0 - clip, 1.0 + clip) * adv;
    out.policy -= std::min(surr1, surr2) * inv_b;
    d_logr[k] = surr1 <= surr2 ? -r * adv * inv_b : 0.0;
    if (std::abs(r - 1.0) > clip) ++clipped;
  }
  out.clipfrac = clipped * inv_b;
  out.entropy = rl::GaussianEntropy(policy.logstd());
  const Eigen::MatrixXd& v = policy.vf().Forward(X, &ws_vf);
  Eigen::RowVectorXd err(B);
  for (int k = 0; k < B; ++k) err[k] = v(0, k) - batch.returns[rows[k]];
  out.value = err.squaredNorm() * inv_b;
  out.total = out.policy - config.entropy_coef * out.entropy + config.value_coef * out.value;
  if (grad == nullptr) return out;

  // d log r / d log pi(a) = m_a, d log r / d log pi(tau) = m_tau
  Eigen::VectorXd d_logp_a(B), d_logp_tau(B);
  for (int k = 0; k < B; ++k) {
    d_logp_a[k] = d_logr[k] * batch.action_mask[rows[k]];
    d_logp_tau[k] = d_logr[k] * batch.term_mask[rows[k]];
  }
  Eigen::MatrixXd d_mean, d_logstd;
  rl::GaussianLogProbGrad(mean, policy.logstd(), A, &d_mean, &d_logstd);
  d_mean = d_mean * d_logp_a.asDiagonal();
  const Eigen::VectorXd d_ls =
      d_logstd * d_logp_a - Eigen::VectorXd::Constant(policy.act_dim(), config.entropy_coef);
  const Eigen::MatrixXd d_logits =
      rl::CategoricalLogProbGrad(logits, terms) * d_logp_tau.asDiagonal();

  Eigen::VectorXd g_mean(policy.mean_head().num_params()), g_term(policy.term_head().num_params());
  Eigen::VectorXd g_trunk(policy.trunk().num_params()), g_vf(policy.vf().num_params());
  Eigen::MatrixXd dh_mean, dh_term;
  policy.mean_head().Backward(d_mean, &ws_mean, g_mean, &dh_mean);
  policy.term_head().Backward(d_logits, &ws_term, g_term, &dh_term);
  const Eigen::MatrixXd dh = dh_mean + dh_term;
  policy.trunk().Backward(dh, &ws_trunk, g_trunk);
  policy.vf().Backward((2.0 * config.value_coef * inv_b) * err, &ws_vf, g_vf);
  grad->resize(policy.num_params());
  *grad << g_trunk, g_mean, g_term, d_ls, g_vf;
  return out;
}

TransitionUpdateStats TransitionPpoUpdate(const TransitionPpoConfig& config, double lrmult,
                                          int workers, const TransitionBatch& batch,
                                          TransitionPolicy* policy, rl::Adam* adam, Rng* rng) {
  SB_CHECK(adam->num_params() == policy->num_params(), "transition Adam must span all parameters");
  TransitionUpdateStats stats;
  const int n = batch.size();
  stats.rows = n;
  if (n == 0) return stats;
  const double clip = config.clip_param * lrmult;
  const double lr = config.learning_rate * lrmult;
  const int B = std::min(config.minibatch_size * std::max(workers, 1), n);
  const int per_epoch = n / B;
  const std::vector<rl::ParamSegment> tensors = policy->Tensors();
  Eigen::VectorXd theta = policy->GetParams(), grad;
  std::vector<int> rows(B);
  double pl = 0.0, cf = 0.0;
  int counted = 0;
  for (int epoch = 0; epoch < config.epochs && stats.adam_steps < config.max_steps; ++epoch) {
    const std::vector<int> perm = rl::RandomPermutation(n, rng);
    pl = cf = 0.0;
    counted = 0;
    for (int k = 0; k < per_epoch && stats.adam_steps < config.max_steps; ++k) {
      std::copy(perm.begin() + k * B, perm.begin() + (k + 1) * B, rows.begin());
      const TransitionLossTerms t = TransitionLoss(*policy, batch, rows, clip, config, &grad);
      adam->Step(grad, lr, tensors, theta);
      policy->SetParams(theta);
      ++stats.adam_steps;
      pl += t.policy;
      cf += t.clipfrac;
      ++counted;
    }
  }
  stats.policy_loss = counted ? pl / counted : 0.0;
  stats.clipfrac = counted ? cf / counted : 0.0;
  // value loss and entropy on the whole batch after the update
  std::vector<int> all(n);
  for (int j = 0; j < n; ++j) all[j] = j;
  const TransitionLossTerms after = TransitionLoss(*policy, batch, all, clip, config, nullptr);
  stats.value_loss = after.value;
  stats.entropy = after.entropy;
  return stats;
}

rl::Adam MakeTransitionAdam(const TransitionPolicy& policy, const TransitionPpoConfig& config) {
  rl::AdamConfig c;
  c.beta1 = config.beta1;
  c.grad_clip = config.grad_clip;
  return rl::Adam(policy.num_params(), c);
}

}  // namespace sb::hrl
