#include "rl/ppo.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "rl/gaussian.h"
#include "rl/value_loss.h"

namespace sb::rl {

namespace {
constexpr double kLog2Pi = 1.8378770664093454836;  // log(2 pi), as rl/gaussian.cc

// grad null: the loss only
PpoLossTerms PolicyLoss(const ActorCritic& ac, const TrainingBatch& mb, double clip,
                        double entropy_coef, PpoWorkspace* ws, Eigen::Ref<Eigen::VectorXd>* grad) {
  const int B = mb.size();
  SB_CHECK(B > 0, "PPO loss on an empty minibatch");
  SB_CHECK(mb.actions.rows() == ac.act_dim() && mb.actions.cols() == B,
           "PPO loss: actions do not match the minibatch");
  const double inv_b = 1.0 / B;
  PpoLossTerms out;

  // clipped surrogate, log pi and its derivatives as rl/gaussian.cc, one column at a time into
  // buffers of ws (no allocation once ws has seen this minibatch size):
  // z = (a - mu) / sigma, log pi = -z.z / 2 - d log(2 pi) / 2 - sum log sigma,
  // dlog pi / dmu = z / sigma, dlog pi / dlogstd = z^2 - 1
  const Eigen::MatrixXd& mean = ac.pi().Forward(mb.inputs, &ws->pi);
  const Eigen::VectorXd& ls = ac.logstd();
  const int d = ac.act_dim();
  ws->inv_std = (-ls.array()).exp();
  const double logp_const = -0.5 * d * kLog2Pi - ls.sum();
  if (grad != nullptr) {
    ws->d_mean.resize(d, B);
    ws->d_ls.setZero(d);
  }
  int clipped = 0;
  for (int j = 0; j < B; ++j) {
    double quad = 0.0;
    for (int i = 0; i < d; ++i) {
      const double z = (mb.actions(i, j) - mean(i, j)) * ws->inv_std[i];
      quad += z * z;
    }
    const double r = std::exp(-0.5 * quad + logp_const - mb.old_logp[j]);
    const double a = mb.advantages[j];
    const double surr1 = r * a;
    const double surr2 = std::clamp(r, 1.0 - clip, 1.0 + clip) * a;
    out.policy -= std::min(surr1, surr2) * inv_b;
    if (std::abs(r - 1.0) > clip) ++clipped;
    if (grad == nullptr) continue;
    // the min takes surr1 (gradient r A) unless the clipped term is smaller, which happens only
    // when r is outside the clip range, where the clipped term is flat
    const double d_logp = surr1 <= surr2 ? -r * a * inv_b : 0.0;  // dL/dlog pi of column j
    for (int i = 0; i < d; ++i) {
      const double z = (mb.actions(i, j) - mean(i, j)) * ws->inv_std[i];
      ws->d_mean(i, j) = z * ws->inv_std[i] * d_logp;
      ws->d_ls[i] += (z * z - 1.0) * d_logp;
    }
  }
  out.clipfrac = static_cast<double>(clipped) * inv_b;
  out.entropy = GaussianEntropy(ls);
  out.total = out.policy - entropy_coef * out.entropy;
  if (grad == nullptr) return out;

  const int np = ac.pi().num_params();
  SB_CHECK(grad->size() == np + d, "PPO policy gradient: expected " << np + d << " entries");
  ws->d_ls.array() -= entropy_coef;
  ac.pi().Backward(ws->d_mean, &ws->pi, grad->head(np));
  grad->tail(d) = ws->d_ls;
  return out;
}

}  // namespace

PpoLossTerms PpoPolicyLoss(const ActorCritic& ac, const TrainingBatch& mb, double clip,
                           double entropy_coef, PpoWorkspace* ws) {
  return PolicyLoss(ac, mb, clip, entropy_coef, ws, nullptr);
}
PpoLossTerms PpoPolicyLoss(const ActorCritic& ac, const TrainingBatch& mb, double clip,
                           double entropy_coef, PpoWorkspace* ws,
                           Eigen::Ref<Eigen::VectorXd> grad) {
  return PolicyLoss(ac, mb, clip, entropy_coef, ws, &grad);
}
double PpoValueLoss(const ActorCritic& ac, const Eigen::Ref<const Eigen::MatrixXd>& inputs,
                    const Eigen::Ref<const Eigen::VectorXd>& returns, PpoWorkspace* ws) {
  return ValueLoss(ac.vf(), inputs, returns, &ws->vf, nullptr);
}
double PpoValueLoss(const ActorCritic& ac, const Eigen::Ref<const Eigen::MatrixXd>& inputs,
                    const Eigen::Ref<const Eigen::VectorXd>& returns, double value_coef,
                    PpoWorkspace* ws, Eigen::Ref<Eigen::VectorXd> grad) {
  return ValueLoss(ac.vf(), inputs, returns, value_coef, &ws->vf, grad);
}

PpoLossTerms PpoLoss(const ActorCritic& ac, const TrainingBatch& mb, double clip,
                     double entropy_coef, double value_coef, PpoWorkspace* ws,
                     Eigen::VectorXd* grad) {
  PpoLossTerms out;
  if (grad == nullptr) {
    out = PpoPolicyLoss(ac, mb, clip, entropy_coef, ws);
    out.value = PpoValueLoss(ac, mb.inputs, mb.returns, ws);
  } else {
    grad->resize(ac.num_params());
    out = PpoPolicyLoss(ac, mb, clip, entropy_coef, ws, grad->head(ac.num_policy_params()));
    out.value =
        PpoValueLoss(ac, mb.inputs, mb.returns, value_coef, ws, grad->tail(ac.vf().num_params()));
  }
  out.total = out.policy - entropy_coef * out.entropy + value_coef * out.value;
  return out;
}

UpdateStats PpoUpdate(const PpoConfig& config, double lrmult, const TrainingBatch& batch,
                      ActorCritic* ac, Adam* adam, Rng* rng, PpoUpdateWorkspace* ws,
                      WorkerPool* pool) {
  SB_CHECK(adam->num_params() == ac->num_params(), "PPO's Adam must span all parameters");
  const int n = batch.size();
  UpdateStats stats;
  if (n == 0) return stats;
  PpoUpdateWorkspace local;
  if (ws == nullptr) ws = &local;
  const int workers = batch.num_workers();
  if (static_cast<int>(ws->chunks.size()) != workers) ws->chunks.resize(workers);
  const int policy_size = ac->num_policy_params(), value_size = ac->vf().num_params();
  for (PpoChunk& c : ws->chunks) c.grad.resize(ac->num_params());
  const double clip = config.clip_param * lrmult;
  const double lr = config.learning_rate * lrmult;
  const std::vector<ParamSegment> tensors = ac->Tensors();
  Eigen::VectorXd grad(ac->num_params()), theta = ac->GetParams();
  double policy_loss_sum = 0.0, clipfrac_sum = 0.0;
  int count = 0;
  for (int epoch = 0; epoch < config.epochs; ++epoch) {
    const EpochOrder epoch_order = ShuffleEpoch(batch, config.minibatch_size, rng);
    const int rows = epoch_order.rows_per_minibatch / workers;
    for (int k = 0; k < epoch_order.num_minibatches; ++k) {
      // two tasks per worker chunk, the policy's loss and gradient and the value function's
      // (independent halves of the parameter vector); ordered so that with two threads each
      // thread gets one of each kind for every two chunks
      ParallelFor(pool, 2 * workers, [&](int t) {
        const int w = t / 2;
        const bool policy_part = ((t ^ w) & 1) == 0;
        PpoChunk& c = ws->chunks[w];
        const int begin = k * epoch_order.rows_per_minibatch + w * rows;
        if (policy_part) {
          GatherMinibatch(batch, epoch_order.order, begin, rows, &c.mb);
          c.terms =
              PpoPolicyLoss(*ac, c.mb, clip, config.entropy_coef, &c.ws, c.grad.head(policy_size));
        } else {
          GatherValueTargets(batch, epoch_order.order.data() + begin, rows, &c.vf_inputs,
                             &c.vf_returns);
          PpoValueLoss(*ac, c.vf_inputs, c.vf_returns, config.value_coef, &c.ws,
                       c.grad.tail(value_size));
        }
      });
      // the mean over workers, in worker order
      grad = ws->chunks[0].grad;
      double policy = ws->chunks[0].terms.policy, clipfrac = ws->chunks[0].terms.clipfrac;
      for (int w = 1; w < workers; ++w) {
        grad += ws->chunks[w].grad;
        policy += ws->chunks[w].terms.policy;
        clipfrac += ws->chunks[w].terms.clipfrac;
      }
      if (workers > 1) {
        grad /= static_cast<double>(workers);
        policy /= workers;
        clipfrac /= workers;
      }
      adam->Step(grad, lr, tensors, theta);
      ac->SetParams(theta);
      if (epoch == config.epochs - 1) {
        policy_loss_sum += policy;
        clipfrac_sum += clipfrac;
        ++count;
      }
    }
  }
  ComputeDiagnostics(*ac, batch, nullptr, &ws->diagnostics, pool, &stats);
  // the last epoch's minibatch means (each measured before its own step)
  stats.policy_loss = count ? policy_loss_sum / count : 0.0;
  stats.clipfrac = count ? clipfrac_sum / count : 0.0;
  return stats;
}

}  // namespace sb::rl
