#include "hrl/composite_primitive.h"

#include "common/error.h"

namespace sb::hrl {

ObservationAdapter::ObservationAdapter(const env::EnvSpec& complex_spec,
                                       const env::EnvSpec& primitive_spec)
    : obs_dim_(primitive_spec.obs_dim) {
  for (const env::ObsGroup& g : primitive_spec.obs_groups) {
    const env::ObsGroup* c = complex_spec.FindGroup(g.name);
    if (c == nullptr)
      throw InputError(primitive_spec.task + ": observation group '" + g.name + "': the task '" +
                       complex_spec.task + "' has no such group");
    if (c->size < g.size)
      throw InputError(primitive_spec.task + ": observation group '" + g.name + "': size " +
                       std::to_string(g.size) + ", but '" + complex_spec.task + "' has only " +
                       std::to_string(c->size));
    copies_.push_back({c->start + c->size - g.size, g.start, g.size});
  }
}

void ObservationAdapter::Map(const Eigen::Ref<const Eigen::VectorXd>& complex_obs,
                             Eigen::Ref<Eigen::VectorXd> primitive_obs) const {
  for (const Copy& c : copies_)
    primitive_obs.segment(c.to, c.size) = complex_obs.segment(c.from, c.size);
}

PolicyPrimitive::PolicyPrimitive(std::shared_ptr<const rl::ActorCritic> policy,
                                 env::EnvSpec primitive_spec, const env::EnvSpec& complex_spec)
    : policy_(std::move(policy)),
      spec_(std::move(primitive_spec)),
      adapter_(complex_spec, spec_),
      obs_(Eigen::VectorXd::Zero(spec_.obs_dim)) {
  SB_CHECK(policy_ != nullptr, "PolicyPrimitive without a policy");
  if (policy_->obs_dim() != spec_.obs_dim || policy_->act_dim() != complex_spec.act_dim)
    throw InputError(spec_.task + ": policy of obs_dim " + std::to_string(policy_->obs_dim()) +
                     ", act_dim " + std::to_string(policy_->act_dim()) + " for a task of obs_dim " +
                     std::to_string(spec_.obs_dim) + ", act_dim " +
                     std::to_string(complex_spec.act_dim));
}

void PolicyPrimitive::Act(const Eigen::VectorXd& complex_obs, Eigen::Ref<Eigen::VectorXd> action) {
  adapter_.Map(complex_obs, obs_);
  policy_->Act(obs_, /*deterministic=*/true, /*rng=*/nullptr, &ws_, action);
}

}  // namespace sb::hrl
