#pragma once
// One primitive's transition policy (paper 3.2, B.5; algorithms.md 2.2).
//
// Input: the groups of the primitive's own env, alphabetical, acc included, each read as the
// complex task's whole group of that name, normalised by its own running mean/std and clipped to
// [-5, 5], then a one-hot of K entries (not normalised) appended: the policy's own primitive (the
// reference's constant input), or with transition.onehot = "previous" the primitive whose run
// ended before the transition (none: all zero).
// Networks (parameters in this order, one flat vector):
//   trunk  input -> 2 x 32 tanh (normc 1.0)
//   mean   trunk -> act_dim, linear (normc 0.01);   logstd: a free vector starting at 0
//   term   trunk -> 2 logits, linear (normc 0.01); class 1 = terminate (P ~ 0.5 at first)
//   logstd (act_dim)
//   vf     input -> 2 x 32 tanh (normc 1.0) -> 1 (normc 1.0), its own trunk
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/rng.h"
#include "env/env.h"
#include "rl/actor_critic.h"
#include "rl/mlp.h"
#include "rl/normalizer.h"
#include "rl/visit_nested.h"

namespace sb::hrl {

struct TransitionNetworkConfig {
  rl::NetworkConfig network;  // hidden layers, size, activation, normc of trunk/mean/value
  double term_normc = 0.01;   // the termination head
  // initial bias of the "terminate" logit ("continue" keeps 0): P(terminate) at the start is
  // about 1 / (1 + exp(-term_bias)). 0 is the reference's (about 0.5 at every step); negative
  // values start with longer transitions (docs/method.md, "Hyperparameters")
  double term_bias = 0.0;
  // start each transition policy's trunk, mean head, logstd and input statistics from its
  // target primitive's trained policy (TransitionPolicy::StartFromSkill); false is the
  // reference's (fresh weights). A project key (docs/method.md, "Hyperparameters")
  bool init_from_skill = false;
  // what the K one-hot inputs say: "target" (the policy's own primitive, a constant: the
  // reference's) or "previous" (the primitive run before this transition, so one policy can
  // act differently after each predecessor). A project key (docs/method.md, "Hyperparameters")
  std::string onehot = "target";

  bool OnehotPrevious() const;  // InputError naming transition.onehot for other values

  template <class V>
  void Visit(V& v) {
    rl::VisitNested(v, "network.", network);
    v("term_normc", term_normc);
    v("term_bias", term_bias);
    v("init_from_skill", init_from_skill);
    v("onehot", onehot);
  }
};

class TransitionPolicy {
 public:
  struct ActWorkspace {
    Eigen::VectorXd input;
    rl::Mlp::Workspace trunk, mean, term, vf;
  };
  // Decision at one state.
  struct Decision {
    double value = 0.0;
    int terminate = 0;             // 1 = terminate
    Eigen::Vector2d logits{0, 0};  // termination head
  };

  TransitionPolicy() = default;
  // complex_spec: the complex task's spec (the policy reads its observation); groups: the input
  // groups in feeding order (names of complex_spec's groups); primitive in [0, num_primitives).
  TransitionPolicy(const env::EnvSpec& complex_spec, const std::vector<std::string>& groups,
                   int primitive, int num_primitives, const TransitionNetworkConfig& config,
                   Rng* init_rng);

  int primitive() const { return primitive_; }
  int num_primitives() const { return num_primitives_; }
  int input_dim() const { return normalizer_.input_dim() + num_primitives_; }
  int act_dim() const { return static_cast<int>(logstd_.size()); }
  const std::vector<std::string>& input_groups() const { return input_groups_; }
  const rl::ObsNormalizer& normalizer() const { return normalizer_; }
  rl::ObsNormalizer& mutable_normalizer() { return normalizer_; }
  const rl::Mlp& trunk() const { return trunk_; }
  const rl::Mlp& mean_head() const { return mean_; }
  const rl::Mlp& term_head() const { return term_; }
  const rl::Mlp& vf() const { return vf_; }
  const Eigen::VectorXd& logstd() const { return logstd_; }

  int num_params() const;
  Eigen::VectorXd GetParams() const;
  void SetParams(const Eigen::Ref<const Eigen::VectorXd>& theta);
  // Every W, b and logstd as slices of the GetParams() layout (per-tensor clipping).
  std::vector<rl::ParamSegment> Tensors() const;

  bool onehot_previous() const { return onehot_previous_; }
  // Network input of one flat complex observation (input_dim): normalised groups, then the
  // one-hot. previous: the primitive run before the transition (-1: none); read only when the
  // one-hot is the previous primitive's.
  void MakeInput(const Eigen::Ref<const Eigen::VectorXd>& obs, int previous,
                 Eigen::Ref<Eigen::VectorXd> input) const;
  // Column j from obs.col(j) and previous[j] (previous: one per column, or empty for none).
  Eigen::MatrixXd MakeInputs(const Eigen::Ref<const Eigen::MatrixXd>& obs,
                             const std::vector<int>& previous) const;

  // transition.init_from_skill: the policy acts as `skill` (its target primitive's trained
  // policy) from the start. The trunk's and mean head's weights and the logstd are the skill's;
  // the first layer reads each of the skill's input groups where this policy has it, and the
  // groups the skill does not read (acc) and the one-hot start at zero weight; those groups'
  // statistics are copied with them. The termination head and the value network keep their
  // fresh weights. InputError naming the key and `skill_name` when the networks' shapes
  // differ, a group differs in size, or the skill is a residual policy.
  void StartFromSkill(const rl::ActorCritic& skill, const std::string& skill_name);

  // Samples (or, deterministic: the mean and the argmax) an action and a termination decision,
  // in that order from rng; returns V and the decision.
  Decision Act(const Eigen::Ref<const Eigen::VectorXd>& obs, int previous, bool deterministic,
               Rng* rng, ActWorkspace* ws, Eigen::Ref<Eigen::VectorXd> action) const;

 private:
  int primitive_ = 0;
  int num_primitives_ = 1;
  bool onehot_previous_ = false;
  std::vector<std::string> input_groups_;
  rl::ObsNormalizer normalizer_;
  rl::Mlp trunk_, mean_, term_, vf_;
  Eigen::VectorXd logstd_;
};

}  // namespace sb::hrl
