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

constexpr double kLog2Pi = 1.8378770664093454836;  // log(2 pi), as rl/gaussian.cc

void SizeChunks(const TrainingBatch& batch, TrpoWorkspace* ws) {
  if (static_cast<int>(ws->chunks.size()) != batch.num_workers())
    ws->chunks.resize(batch.num_workers());
}

// One chunk's surrogate sum, KL sum and (want_grad) gradient share, from one forward pass, in
// the formulas of rl/gaussian.cc: z = (a - mu) / sigma, log p = -z.z / 2 - d log(2 pi) / 2 -
// sum log sigma, r = exp(log p - log p_old); dL/dmu = z / sigma * r A / n, dL/dlogstd =
// (z^2 - 1) r A / n; KL_j = sum_i [log sigma_i - log sigma_old,i + (sigma_old,i^2 +
// (mu_old - mu)^2) / (2 sigma_i^2)] - d / 2.
void EvaluateChunk(const ActorCritic& ac, const TrainingBatch& b, int begin, int count,
                   bool want_grad, TrpoChunk* c) {
  const Eigen::MatrixXd& mean = ac.pi().Forward(b.inputs.middleCols(begin, count), &c->pi);
  const Eigen::VectorXd& ls = ac.logstd();
  const int d = static_cast<int>(ls.size());
  c->inv_std = (-ls.array()).exp();
  c->var_old = (2.0 * b.old_logstd.array()).exp();
  c->inv_2var = 0.5 * (-2.0 * ls.array()).exp();
  const double logp_const = -0.5 * d * kLog2Pi - ls.sum();
  const double log_ratio = (ls - b.old_logstd).sum();
  const double inv_n = 1.0 / b.size();
  if (want_grad) {
    c->d_mean.resize(d, count);
    c->d_logstd.setZero(d);
  }
  double surrogate = 0.0, kl = 0.0;
  for (int j = 0; j < count; ++j) {
    const int col = begin + j;
    double quad = 0.0, kl_j = 0.0;
    for (int i = 0; i < d; ++i) {
      const double z = (b.actions(i, col) - mean(i, j)) * c->inv_std[i];
      quad += z * z;
      const double diff = b.old_mean(i, col) - mean(i, j);
      kl_j += (c->var_old[i] + diff * diff) * c->inv_2var[i];
    }
    const double ratio = std::exp(-0.5 * quad + logp_const - b.old_logp[col]);
    surrogate += ratio * b.advantages[col];
    kl += log_ratio + kl_j - 0.5 * d;
    if (want_grad) {
      const double w = ratio * b.advantages[col] * inv_n;
      for (int i = 0; i < d; ++i) {
        const double z = (b.actions(i, col) - mean(i, j)) * c->inv_std[i];
        c->d_mean(i, j) = z * c->inv_std[i] * w;
        c->d_logstd[i] += (z * z - 1.0) * w;
      }
    }
  }
  c->surrogate_sum = surrogate;
  c->kl_sum = kl;
  if (want_grad) {
    c->grad.resize(ac.pi().num_params());
    ac.pi().Backward(c->d_mean, &c->pi, c->grad);
  }
}

// F v on the Fisher subsample `sub`, one chunk per worker (the chunks' fisher workspaces hold
// the forward pass at theta_old), summed in worker order.
void ChunkedFisherProduct(const ActorCritic& ac, const TrainingBatch& sub, const Eigen::VectorXd& v,
                          TrpoWorkspace* ws, WorkerPool* pool, Eigen::VectorXd* out) {
  const int np = ac.pi().num_params();
  const int chunks = sub.num_workers();
  const double inv_samples = 1.0 / sub.size();
  ParallelFor(pool, chunks, [&](int k) {
    TrpoChunk& c = ws->chunks[k];
    const Eigen::MatrixXd& jv = ac.pi().Jvp(v.head(np), &c.fisher);
    c.d_mean.resize(jv.rows(), jv.cols());
    for (int i = 0; i < jv.rows(); ++i)
      c.d_mean.row(i) = (std::exp(-2.0 * ac.logstd()[i]) * inv_samples) * jv.row(i);
    c.grad.resize(np);
    ac.pi().Backward(c.d_mean, &c.fisher, c.grad);
  });
  out->resize(v.size());
  out->head(np) = ws->chunks[0].grad;
  for (int k = 1; k < chunks; ++k) out->head(np) += ws->chunks[k].grad;
  out->tail(ac.act_dim()) = 2.0 * v.tail(ac.act_dim());
}

// Value fit: vf_iters epochs, each a fresh shuffle into minibatches of min(64, rows) rows per
// worker with the partial batch dropped (the reference's iterbatches with
// include_final_partial_batch = False). Each worker's minibatch gradient is computed on its own
// chunk and the W gradients are averaged in worker order, as MpiAdam does.
void FitValue(const TrpoConfig& config, const TrainingBatch& batch, ActorCritic* ac, Adam* adam,
              Rng* rng, TrpoWorkspace* ws, WorkerPool* pool) {
  const std::vector<ParamSegment> tensors = ac->vf().Tensors(0);
  const int workers = batch.num_workers();
  Eigen::VectorXd grad(ac->vf().num_params());
  for (int epoch = 0; epoch < config.vf_iters; ++epoch) {
    const EpochOrder order = ShuffleEpoch(batch, config.vf_minibatch_size, rng);
    const int rows = order.rows_per_minibatch / std::max(workers, 1);
    for (int k = 0; k < order.num_minibatches; ++k) {
      ParallelFor(pool, workers, [&](int w) {
        TrpoChunk& c = ws->chunks[w];
        GatherValueTargets(batch, order.order.data() + k * order.rows_per_minibatch + w * rows,
                           rows, &c.mb_inputs, &c.mb_returns);
        ValueLoss(ac->vf(), c.mb_inputs, c.mb_returns, &c.vf, &c.vf_grad);
      });
      grad = ws->chunks[0].vf_grad;
      for (int w = 1; w < workers; ++w) grad += ws->chunks[w].vf_grad;
      if (workers > 1) grad /= static_cast<double>(workers);
      adam->Step(grad, config.vf_stepsize, tensors, ac->mutable_vf().mutable_params());
    }
  }
}

}  // namespace

SurrogateKl TrpoSurrogateAndKl(const ActorCritic& ac, const TrainingBatch& batch,
                               double entropy_coef, Eigen::VectorXd* grad, TrpoWorkspace* ws,
                               WorkerPool* pool) {
  const int n = batch.size();
  SB_CHECK(n > 0, "TRPO surrogate on an empty batch");
  SizeChunks(batch, ws);
  const int chunks = batch.num_workers();
  const int R = batch.worker_rows();
  ParallelFor(pool, chunks,
              [&](int c) { EvaluateChunk(ac, batch, c * R, R, grad != nullptr, &ws->chunks[c]); });
  double surrogate = 0.0, kl = 0.0;
  for (int c = 0; c < chunks; ++c) {
    surrogate += ws->chunks[c].surrogate_sum;
    kl += ws->chunks[c].kl_sum;
  }
  SurrogateKl out;
  out.surrogate = surrogate / n - entropy_coef * GaussianEntropy(ac.logstd());
  out.kl = kl / n;
  if (grad != nullptr) {
    const int np = ac.pi().num_params();
    grad->resize(ac.num_policy_params());
    grad->head(np) = ws->chunks[0].grad;
    Eigen::VectorXd d_logstd = ws->chunks[0].d_logstd;
    for (int c = 1; c < chunks; ++c) {
      grad->head(np) += ws->chunks[c].grad;
      d_logstd += ws->chunks[c].d_logstd;
    }
    grad->tail(ac.act_dim()) = d_logstd - Eigen::VectorXd::Constant(ac.act_dim(), entropy_coef);
  }
  return out;
}

namespace {

// The natural-gradient step with its line search (algorithms.md 2): changes only ac's policy
// parameters; sets stats->step_accepted and returns the surrogate and KL at the final ones.
SurrogateKl PolicyStep(const TrpoConfig& config, const TrainingBatch& batch, ActorCritic* ac,
                       TrpoWorkspace* ws, WorkerPool* pool, UpdateStats* stats) {
  const Eigen::VectorXd theta_old = ac->GetPolicyParams();
  Eigen::VectorXd g;
  const SurrogateKl before = TrpoSurrogateAndKl(*ac, batch, config.entropy_coef, &g, ws, pool);
  SurrogateKl after = before;  // KL at theta_old: 0 up to rounding
  stats->step_accepted = false;

  // np.allclose(g, 0): every |g_i| <= 1e-8
  if (g.cwiseAbs().maxCoeff() <= 1e-8) return after;
  const TrainingBatch sub = Subsample(batch, config.fvp_subsample);
  const int sub_rows = sub.worker_rows();
  ParallelFor(pool, sub.num_workers(), [&](int c) {
    ac->pi().Forward(sub.inputs.middleCols(c * sub_rows, sub_rows), &ws->chunks[c].fisher);
  });
  Eigen::VectorXd fv;
  const auto damped_fvp = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    ChunkedFisherProduct(*ac, sub, v, ws, pool, &fv);
    return fv + config.cg_damping * v;
  };
  const Eigen::VectorXd step_dir = ConjugateGradient(damped_fvp, g, config.cg_iters);
  const double shs = 0.5 * step_dir.dot(damped_fvp(step_dir));
  if (!(shs > 0.0 && std::isfinite(shs))) return after;
  const double lagrange = std::sqrt(shs / config.max_kl);
  const Eigen::VectorXd full_step = step_dir / lagrange;
  double step_size = 1.0;
  for (int k = 0; k < config.line_search_steps; ++k) {
    ac->SetPolicyParams(theta_old + step_size * full_step);
    // one forward pass gives both the surrogate and the KL
    const SurrogateKl at = TrpoSurrogateAndKl(*ac, batch, config.entropy_coef, nullptr, ws, pool);
    if (std::isfinite(at.surrogate) && std::isfinite(at.kl) &&
        at.kl <= config.kl_accept_factor * config.max_kl &&
        at.surrogate - before.surrogate >= 0.0) {
      stats->step_accepted = true;
      return at;
    }
    step_size *= 0.5;
  }
  ac->SetPolicyParams(theta_old);
  return after;
}

}  // namespace

UpdateStats TrpoUpdate(const TrpoConfig& config, const TrainingBatch& batch, ActorCritic* ac,
                       Adam* vf_adam, Rng* rng, TrpoWorkspace* ws, WorkerPool* pool) {
  SB_CHECK(vf_adam->num_params() == ac->vf().num_params(), "TRPO's value Adam must span vf");
  UpdateStats stats;
  if (batch.size() == 0) return stats;
  TrpoWorkspace local;
  if (ws == nullptr) ws = &local;
  SizeChunks(batch, ws);
  SurrogateKl after;
  if (batch.num_workers() == 1 && pool != nullptr && pool->num_threads() > 1) {
    // one worker segment leaves nothing to split within the passes, but the policy step and
    // the value fit touch disjoint parameters and buffers (TrpoChunk), so they run side by side
    pool->Run(2, [&](int part) {
      if (part == 0)
        after = PolicyStep(config, batch, ac, ws, nullptr, &stats);
      else
        FitValue(config, batch, ac, vf_adam, rng, ws, nullptr);
    });
  } else {
    after = PolicyStep(config, batch, ac, ws, pool, &stats);
    FitValue(config, batch, ac, vf_adam, rng, ws, pool);
  }
  // the policy did not change since after.kl was measured
  ComputeDiagnostics(*ac, batch, &after.kl, &ws->diagnostics, pool, &stats);
  stats.policy_loss = -after.surrogate;
  return stats;
}

}  // namespace sb::rl
