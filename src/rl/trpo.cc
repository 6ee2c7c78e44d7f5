#include "rl/trpo.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "rl/conjugate_gradient.h"
#include "rl/gaussian.h"
#include "rl/value_loss.h"

namespace sb::rl {

double TrpoSurrogate(const ActorCritic& ac, const TrainingBatch& batch, double entropy_coef,
                     Eigen::VectorXd* grad) {
  const int n = batch.size();
  SB_CHECK(n > 0, "TRPO surrogate on an empty batch");
  Mlp::Workspace ws;
  const Eigen::MatrixXd& mean = ac.pi().Forward(batch.inputs, &ws);
  const Eigen::VectorXd logp = GaussianLogProb(mean, ac.logstd(), batch.actions);
  const Eigen::VectorXd ratio = (logp - batch.old_logp).array().exp().matrix();
  const double entropy = GaussianEntropy(ac.logstd());
  const double surrogate = ratio.dot(batch.advantages) / n - entropy_coef * entropy;
  if (grad == nullptr) return surrogate;

  // dL/dlogp_j = r_j A_j / n
  const Eigen::VectorXd d_logp = ratio.cwiseProduct(batch.advantages) / n;
  Eigen::MatrixXd d_mean, d_logstd;
  GaussianLogProbGrad(mean, ac.logstd(), batch.actions, &d_mean, &d_logstd);
  d_mean = d_mean * d_logp.asDiagonal();
  Eigen::VectorXd grad_pi(ac.pi().num_params());
  ac.pi().Backward(d_mean, &ws, grad_pi);
  grad->resize(ac.num_policy_params());
  *grad << grad_pi, d_logstd * d_logp - Eigen::VectorXd::Constant(ac.act_dim(), entropy_coef);
  return surrogate;
}

double MeanKl(const ActorCritic& ac, const TrainingBatch& batch) {
  Mlp::Workspace ws;
  const Eigen::MatrixXd& mean = ac.pi().Forward(batch.inputs, &ws);
  return GaussianKl(batch.old_mean, batch.old_logstd, mean, ac.logstd()).mean();
}

void FisherForward(const ActorCritic& ac, const TrainingBatch& batch, Mlp::Workspace* ws) {
  ac.pi().Forward(batch.inputs, ws);
}

Eigen::VectorXd FisherVectorProduct(const ActorCritic& ac, const Eigen::VectorXd& v,
                                    int num_samples, Mlp::Workspace* ws) {
  SB_CHECK(v.size() == ac.num_policy_params(), "Fisher product: wrong vector size");
  const int np = ac.pi().num_params();
  // J v on the mean, weighted by 1/sigma^2 and averaged, then J' of that
  const Eigen::MatrixXd& jv = ac.pi().Jvp(v.head(np), ws);
  const Eigen::VectorXd inv_var = (-2.0 * ac.logstd().array()).exp().matrix();
  const Eigen::MatrixXd weighted = (inv_var / num_samples).asDiagonal() * jv;
  Eigen::VectorXd out(v.size());
  ac.pi().Backward(weighted, ws, out.head(np));
  out.tail(ac.act_dim()) = 2.0 * v.tail(ac.act_dim());
  return out;
}

namespace {

// Value fit: vf_iters epochs, each a fresh shuffle into minibatches of min(64, rows) rows per
// worker with the partial batch dropped (the reference's iterbatches with
// include_final_partial_batch = False, averaged over workers by MpiAdam).
void FitValue(const TrpoConfig& config, const TrainingBatch& batch, ActorCritic* ac, Adam* adam,
              Rng* rng) {
  const std::vector<ParamSegment> tensors = ac->vf().Tensors(0);
  Mlp::Workspace ws;
  TrainingBatch mb;
  Eigen::VectorXd grad;
  Eigen::VectorXd theta = ac->vf().params();
  for (int epoch = 0; epoch < config.vf_iters; ++epoch) {
    const EpochOrder order = ShuffleEpoch(batch, config.vf_minibatch_size, rng);
    for (int k = 0; k < order.num_minibatches; ++k) {
      GatherMinibatch(batch, order.order, k * order.rows_per_minibatch, order.rows_per_minibatch,
                      &mb);
      ValueLoss(ac->vf(), mb.inputs, mb.returns, &ws, &grad);
      adam->Step(grad, config.vf_stepsize, tensors, theta);
      ac->mutable_vf().SetParams(theta);
    }
  }
}

}  // namespace

UpdateStats TrpoUpdate(const TrpoConfig& config, const TrainingBatch& batch, ActorCritic* ac,
                       Adam* vf_adam, Rng* rng) {
  SB_CHECK(vf_adam->num_params() == ac->vf().num_params(), "TRPO's value Adam must span vf");
  UpdateStats stats;
  if (batch.size() == 0) return stats;
  const Eigen::VectorXd theta_old = ac->GetPolicyParams();
  Eigen::VectorXd g;
  const double surrogate_before = TrpoSurrogate(*ac, batch, config.entropy_coef, &g);
  double surrogate_after = surrogate_before;
  stats.step_accepted = false;

  // np.allclose(g, 0): every |g_i| <= 1e-8
  if (g.cwiseAbs().maxCoeff() > 1e-8) {
    const TrainingBatch sub = Subsample(batch, config.fvp_subsample);
    Mlp::Workspace fisher_ws;
    FisherForward(*ac, sub, &fisher_ws);
    const auto damped_fvp = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
      return FisherVectorProduct(*ac, v, sub.size(), &fisher_ws) + config.cg_damping * v;
    };
    const Eigen::VectorXd step_dir = ConjugateGradient(damped_fvp, g, config.cg_iters);
    const double shs = 0.5 * step_dir.dot(damped_fvp(step_dir));
    if (shs > 0.0 && std::isfinite(shs)) {
      const double lagrange = std::sqrt(shs / config.max_kl);
      const Eigen::VectorXd full_step = step_dir / lagrange;
      double step_size = 1.0;
      for (int k = 0; k < config.line_search_steps; ++k) {
        ac->SetPolicyParams(theta_old + step_size * full_step);
        const double surrogate = TrpoSurrogate(*ac, batch, config.entropy_coef, nullptr);
        const double kl = MeanKl(*ac, batch);
        if (std::isfinite(surrogate) && std::isfinite(kl) &&
            kl <= config.kl_accept_factor * config.max_kl && surrogate - surrogate_before >= 0.0) {
          stats.step_accepted = true;
          surrogate_after = surrogate;
          break;
        }
        step_size *= 0.5;
      }
      if (!stats.step_accepted) ac->SetPolicyParams(theta_old);
    }
  }

  FitValue(config, batch, ac, vf_adam, rng);
  ComputeDiagnostics(*ac, batch, &stats);
  stats.policy_loss = -surrogate_after;
  return stats;
}

}  // namespace sb::rl
