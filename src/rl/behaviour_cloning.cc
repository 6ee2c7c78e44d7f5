#include "rl/behaviour_cloning.h"

#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "common/error.h"
#include "common/rng.h"
#include "rl/value_loss.h"

namespace sb::rl {

namespace {

// Mean over the entries of (mu(X) - A)^2; with dY, also its gradient w.r.t. mu.
double MeanSquaredError(const Mlp& pi, const Eigen::Ref<const Eigen::MatrixXd>& X,
                        const Eigen::Ref<const Eigen::MatrixXd>& A, Mlp::Workspace* ws,
                        Eigen::MatrixXd* dY) {
  const Eigen::MatrixXd& mu = pi.Forward(X, ws);
  const Eigen::MatrixXd err = mu - A;
  const double n = static_cast<double>(err.size());
  if (dY != nullptr) *dY = (2.0 / n) * err;
  return err.squaredNorm() / n;
}

void Validate(const BcConfig& c) {
  const auto fail = [](const std::string& field, const std::string& what) {
    throw InputError("behaviour cloning: field '" + field + "': " + what);
  };
  if (c.epochs < 1) fail("epochs", "need at least 1");
  if (c.minibatch < 1) fail("minibatch", "need at least 1");
  if (!(c.lr > 0.0) || !std::isfinite(c.lr)) fail("lr", "must be positive");
  if (!(c.value_lr > 0.0) || !std::isfinite(c.value_lr)) fail("value_lr", "must be positive");
  if (!std::isfinite(c.logstd)) fail("logstd", "must be finite");
  if (!(c.normalizer_count >= 0.0) || !std::isfinite(c.normalizer_count))
    fail("normalizer_count", "must be 0 (the demonstrations' own count) or positive");
}

}  // namespace

double BcPolicyLoss(const ActorCritic& ac, const Demonstrations& demos) {
  Mlp::Workspace ws;
  return MeanSquaredError(ac.pi(), ac.normalizer().NormalizeBatch(demos.obs), demos.actions, &ws,
                          nullptr);
}

BcResult BehaviourClone(const BcConfig& config, const Demonstrations& demos, ActorCritic* ac,
                        const std::function<void(const BcEpoch&)>& on_epoch) {
  Validate(config);
  SB_CHECK(ac != nullptr, "behaviour cloning needs a policy");
  if (demos.size() == 0)
    throw InputError("behaviour cloning: no demonstrations (" + std::to_string(demos.kept) +
                     " of " + std::to_string(demos.attempted) + " episodes kept)");
  SB_CHECK(demos.obs.rows() == ac->obs_dim() && demos.actions.rows() == ac->act_dim() &&
               demos.actions.cols() == demos.size() && demos.returns.size() == demos.size(),
           "demonstrations do not fit the policy (obs " << demos.obs.rows() << " x " << demos.size()
                                                        << ", actions " << demos.actions.rows()
                                                        << ")");
  const int n = demos.size();
  ac->mutable_normalizer().Update(demos.obs);
  const Eigen::MatrixXd X = ac->normalizer().NormalizeBatch(demos.obs);

  Mlp& pi = ac->mutable_pi();
  Mlp& vf = ac->mutable_vf();
  Adam pi_adam(pi.num_params(), config.adam), vf_adam(vf.num_params(), config.adam);
  const std::vector<ParamSegment> pi_tensors = pi.Tensors(), vf_tensors = vf.Tensors();
  // one workspace per network and batch size (a workspace is sized for one network's layers)
  Mlp::Workspace pi_full_ws, vf_full_ws, pi_ws, vf_ws;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto value_loss = [&]() {
    return config.fit_value ? ValueLoss(vf, X, demos.returns, &vf_full_ws, nullptr) : nan;
  };
  BcResult result;
  result.initial_policy_loss = MeanSquaredError(pi, X, demos.actions, &pi_full_ws, nullptr);
  result.initial_value_loss = value_loss();

  Rng rng(MixSeed(config.seed, kBcStream));
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  Eigen::MatrixXd Xmb, Amb, dY;
  Eigen::VectorXd Rmb, pi_grad(pi.num_params()), vf_grad(vf.num_params());
  for (int epoch = 1; epoch <= config.epochs; ++epoch) {
    for (int i = n - 1; i > 0; --i)  // Fisher-Yates on raw engine bits
      std::swap(order[i], order[rng.UniformInt(static_cast<uint64_t>(i) + 1)]);
    for (int start = 0; start < n; start += config.minibatch) {
      const int b = std::min(config.minibatch, n - start);
      Xmb.resize(X.rows(), b);
      Amb.resize(demos.actions.rows(), b);
      Rmb.resize(b);
      for (int k = 0; k < b; ++k) {
        const int j = order[start + k];
        Xmb.col(k) = X.col(j);
        Amb.col(k) = demos.actions.col(j);
        Rmb[k] = demos.returns[j];
      }
      MeanSquaredError(pi, Xmb, Amb, &pi_ws, &dY);
      pi.Backward(dY, &pi_ws, pi_grad);
      pi_adam.Step(pi_grad, config.lr, pi_tensors, pi.mutable_params());
      if (config.fit_value) {
        ValueLoss(vf, Xmb, Rmb, &vf_ws, &vf_grad);
        vf_adam.Step(vf_grad, config.value_lr, vf_tensors, vf.mutable_params());
      }
    }
    const BcEpoch e{epoch, MeanSquaredError(pi, X, demos.actions, &pi_full_ws, nullptr),
                    value_loss()};
    result.epochs.push_back(e);
    if (on_epoch) on_epoch(e);
  }
  ac->mutable_logstd().setConstant(config.logstd);
  if (config.normalizer_count > 0.0)
    SetNormalizerCount(config.normalizer_count, &ac->mutable_normalizer());
  return result;
}

void SetNormalizerCount(double count, ObsNormalizer* normalizer) {
  SB_CHECK(count > 0.0, "normalizer count " << count << " must be positive");
  for (RunningMeanStd& s : normalizer->mutable_stats()) {
    const double scale = count / s.count();
    s.SetState(s.sum() * scale, s.sumsq() * scale, count);
  }
}

}  // namespace sb::rl
