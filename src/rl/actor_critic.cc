#include "rl/actor_critic.h"

#include "common/error.h"
#include "rl/gaussian.h"

namespace sb::rl {

namespace {

Mlp MakeMlp(int in, int out, const NetworkConfig& c) {
  std::vector<int> sizes{in};
  std::vector<Activation> acts;
  const Activation hidden = ParseActivation(c.activation, "network.activation");
  for (int l = 0; l < c.hidden_layers; ++l) {
    sizes.push_back(c.hidden_size);
    acts.push_back(hidden);
  }
  sizes.push_back(out);
  acts.push_back(Activation::kIdentity);
  return Mlp(sizes, acts);
}

std::vector<double> Sigmas(int hidden_layers, double hidden, double out) {
  std::vector<double> s(hidden_layers, hidden);
  s.push_back(out);
  return s;
}

}  // namespace

ActorCritic::ActorCritic(const env::EnvSpec& spec, const std::vector<std::string>& groups,
                         const NetworkConfig& config, Rng* init_rng)
    : input_groups_(groups), normalizer_(spec, groups) {
  if (config.hidden_layers < 0 || config.hidden_size <= 0)
    throw InputError(
        "network: field 'hidden_size'/'hidden_layers': need hidden_layers >= 0 and "
        "hidden_size > 0");
  SB_CHECK(spec.act_dim > 0, spec.task << ": act_dim must be positive");
  pi_ = MakeMlp(input_dim(), spec.act_dim, config);
  vf_ = MakeMlp(input_dim(), 1, config);
  pi_.InitNormc(Sigmas(config.hidden_layers, config.pi_hidden_normc, config.pi_out_normc),
                init_rng);
  vf_.InitNormc(Sigmas(config.hidden_layers, config.vf_hidden_normc, config.vf_out_normc),
                init_rng);
  logstd_ = Eigen::VectorXd::Constant(spec.act_dim, config.init_logstd);
  if (!config.base_controller.empty()) {
    std::string offered;
    for (const env::NamedActionPrior& p : spec.action_priors) {
      if (p.name == config.base_controller) {
        base_name_ = p.name;
        base_ = p.make();
      }
      offered += (offered.empty() ? "" : ", ") + p.name;
    }
    if (base_ == nullptr)
      throw InputError("network: field 'base_controller': value '" + config.base_controller +
                       "': task '" + spec.task + "' offers " +
                       (offered.empty() ? std::string("none") : offered));
  }
}

Eigen::VectorXd ActorCritic::GetPolicyParams() const {
  Eigen::VectorXd theta(num_policy_params());
  theta << pi_.params(), logstd_;
  return theta;
}

void ActorCritic::SetPolicyParams(const Eigen::Ref<const Eigen::VectorXd>& theta) {
  SB_CHECK(theta.size() == num_policy_params(), "policy parameters have the wrong size");
  pi_.SetParams(theta.head(pi_.num_params()));
  logstd_ = theta.tail(act_dim());
}

Eigen::VectorXd ActorCritic::GetParams() const {
  Eigen::VectorXd theta(num_params());
  theta << pi_.params(), logstd_, vf_.params();
  return theta;
}

void ActorCritic::SetParams(const Eigen::Ref<const Eigen::VectorXd>& theta) {
  SB_CHECK(theta.size() == num_params(), "parameters have the wrong size");
  SetPolicyParams(theta.head(num_policy_params()));
  vf_.SetParams(theta.tail(vf_.num_params()));
}

std::vector<ParamSegment> ActorCritic::Tensors() const {
  std::vector<ParamSegment> out = pi_.Tensors(0);
  out.push_back({pi_.num_params(), act_dim()});
  for (const ParamSegment& s : vf_.Tensors(num_policy_params())) out.push_back(s);
  return out;
}

double ActorCritic::Act(const Eigen::Ref<const Eigen::VectorXd>& obs, bool deterministic, Rng* rng,
                        ActWorkspace* ws, Eigen::Ref<Eigen::VectorXd> action) const {
  if (ws->input.size() != input_dim()) ws->input.resize(input_dim());
  normalizer_.Normalize(obs, ws->input);
  const Eigen::MatrixXd& mean = pi_.Forward(ws->input, &ws->pi);
  if (base_ == nullptr) {
    if (deterministic)
      action = mean.col(0);
    else
      GaussianSample(mean.col(0), logstd_, rng, action);
  } else {
    ws->base.resize(act_dim());
    ws->policy_action.resize(act_dim());
    base_->Act(obs, ws->base);
    if (deterministic)
      ws->policy_action = mean.col(0);
    else
      GaussianSample(mean.col(0), logstd_, rng, ws->policy_action);
    action = ws->base + ws->policy_action;
  }
  return vf_.Forward(ws->input, &ws->vf)(0, 0);
}

double ActorCritic::Value(const Eigen::Ref<const Eigen::VectorXd>& obs, ActWorkspace* ws) const {
  if (ws->input.size() != input_dim()) ws->input.resize(input_dim());
  normalizer_.Normalize(obs, ws->input);
  return vf_.Forward(ws->input, &ws->vf)(0, 0);
}

}  // namespace sb::rl
