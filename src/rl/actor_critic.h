#pragma once
// The primitive policy of algorithms.md 2.1: observation groups, each normalised by its own
// running mean/std and clipped to [-5, 5], concatenated; a Gaussian policy (hidden tanh layers
// with normc(1.0), a linear mean head with normc(0.01), a state-independent logstd starting at
// 0) and a separate value network (hidden tanh layers with normc(1.0), a linear output with
// normc(1.0)). The value network shares only the input normalisation with the policy.
//
// Parameter layout: "policy parameters" = [pi MLP params; logstd] (TRPO's vector);
// "all parameters" = [policy parameters; vf MLP params] (PPO's single Adam).
//
// A residual policy (network.base_controller names one of the task's EnvSpec::action_priors)
// acts base(obs) + the Gaussian's sample (or mean): the learning sees only its own part, which
// Act leaves in ActWorkspace::policy_action for the rollout to store; everything else that loads
// the policy gets the full action from Act.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/rng.h"
#include "env/env.h"
#include "rl/mlp.h"
#include "rl/normalizer.h"

namespace sb::rl {

struct NetworkConfig {
  int hidden_layers = 2;            // per network (policy and value alike)
  int hidden_size = 32;             // units per hidden layer
  std::string activation = "tanh";  // identity | tanh | relu, for hidden layers
  double init_logstd = 0.0;         // sigma = exp(init_logstd) = 1
  double pi_hidden_normc = 1.0;
  double pi_out_normc = 0.01;
  double vf_hidden_normc = 1.0;
  double vf_out_normc = 1.0;
  // "" = none; else a base controller of the task (env/action_prior.h) the policy adds to
  std::string base_controller;

  template <class V>
  void Visit(V& v) {
    v("hidden_layers", hidden_layers);
    v("hidden_size", hidden_size);
    v("activation", activation);
    v("init_logstd", init_logstd);
    v("pi_hidden_normc", pi_hidden_normc);
    v("pi_out_normc", pi_out_normc);
    v("vf_hidden_normc", vf_hidden_normc);
    v("vf_out_normc", vf_out_normc);
    v("base_controller", base_controller);
  }
};

class ActorCritic {
 public:
  // Per-caller buffers for single-observation calls; each worker thread owns one.
  struct ActWorkspace {
    Eigen::VectorXd input;
    Mlp::Workspace pi, vf;
    Eigen::VectorXd base;           // a residual policy's base action at the last Act
    Eigen::VectorXd policy_action;  // and the Gaussian's own part of it
  };

  ActorCritic() = default;
  // groups: input observation groups in feeding order (see DefaultInputGroups). Draws the
  // initial weights from init_rng: policy first, then value. InputError if
  // config.base_controller is not one of spec.action_priors.
  ActorCritic(const env::EnvSpec& spec, const std::vector<std::string>& groups,
              const NetworkConfig& config, Rng* init_rng);

  int obs_dim() const { return normalizer_.obs_dim(); }
  int input_dim() const { return normalizer_.input_dim(); }
  int act_dim() const { return static_cast<int>(logstd_.size()); }
  const std::vector<std::string>& input_groups() const { return input_groups_; }
  // "" unless a residual policy
  const std::string& base_controller() const { return base_name_; }
  bool has_base() const { return base_ != nullptr; }

  const ObsNormalizer& normalizer() const { return normalizer_; }
  ObsNormalizer& mutable_normalizer() { return normalizer_; }
  const Mlp& pi() const { return pi_; }
  Mlp& mutable_pi() { return pi_; }
  const Eigen::VectorXd& logstd() const { return logstd_; }
  Eigen::VectorXd& mutable_logstd() { return logstd_; }
  const Mlp& vf() const { return vf_; }
  Mlp& mutable_vf() { return vf_; }

  int num_policy_params() const { return pi_.num_params() + act_dim(); }
  int num_params() const { return num_policy_params() + vf_.num_params(); }
  Eigen::VectorXd GetPolicyParams() const;
  void SetPolicyParams(const Eigen::Ref<const Eigen::VectorXd>& theta);
  Eigen::VectorXd GetParams() const;
  void SetParams(const Eigen::Ref<const Eigen::VectorXd>& theta);
  // Tensors of the "all parameters" layout: pi's W/b, logstd, vf's W/b.
  std::vector<ParamSegment> Tensors() const;

  // One flat observation: writes the action (mean if deterministic, else a Gaussian sample
  // from rng; plus the base action for a residual policy) and returns V(obs). Allocates nothing
  // once ws has seen a call.
  double Act(const Eigen::Ref<const Eigen::VectorXd>& obs, bool deterministic, Rng* rng,
             ActWorkspace* ws, Eigen::Ref<Eigen::VectorXd> action) const;
  double Value(const Eigen::Ref<const Eigen::VectorXd>& obs, ActWorkspace* ws) const;

 private:
  std::vector<std::string> input_groups_;
  ObsNormalizer normalizer_;
  Mlp pi_;                  // input -> action mean
  Eigen::VectorXd logstd_;  // (act_dim)
  Mlp vf_;                  // input -> V
  std::string base_name_;
  std::shared_ptr<const env::ActionPrior> base_;  // shared by copies: it is const and stateless
};

}  // namespace sb::rl
