#pragma once
// What the composite rollout runs as a primitive skill: anything that maps the complex task's
// observation to an action (paper appendix A: "a pre-trained neural network, inverse kinematics
// module, or hard-coded policy"). A frozen trained policy (PolicyPrimitive) and scripted
// controllers both implement it; rl never sees a particular task.
//
// A Primitive belongs to one rollout worker (it may keep state between calls); the composite
// rollout calls Reset() before each execution and Act() once per env step of it.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "env/env.h"
#include "rl/actor_critic.h"

namespace sb::hrl {

class Primitive {
 public:
  virtual ~Primitive() = default;
  // The primitive's own environment: its name (spec().task), observation groups and size. The
  // transition policy reads these groups (acc included) from the complex observation, and the
  // proximity predictor the first spec().obs_dim entries of it.
  virtual const env::EnvSpec& spec() const = 0;
  // Called before every execution.
  virtual void Reset() = 0;
  // complex_obs: the complex task's flat observation; writes act_dim values.
  virtual void Act(const Eigen::VectorXd& complex_obs, Eigen::Ref<Eigen::VectorXd> action) = 0;
  // The trained network behind it (transition.init_from_skill starts the transition policy
  // from it); nullptr for a scripted controller.
  virtual const rl::ActorCritic* trained_policy() const { return nullptr; }
};

// Builds a primitive's own flat observation from the complex task's (algorithms.md 2.1 "In
// HRL"): each of the primitive's groups is the last k entries of the complex group of the same
// name, k its size there. Throws InputError naming the group if the complex task lacks it or has
// it smaller.
class ObservationAdapter {
 public:
  ObservationAdapter() = default;
  ObservationAdapter(const env::EnvSpec& complex_spec, const env::EnvSpec& primitive_spec);
  int obs_dim() const { return obs_dim_; }
  void Map(const Eigen::Ref<const Eigen::VectorXd>& complex_obs,
           Eigen::Ref<Eigen::VectorXd> primitive_obs) const;

 private:
  struct Copy {
    int from = 0, to = 0, size = 0;
  };
  std::vector<Copy> copies_;
  int obs_dim_ = 0;
};

// A frozen policy acting deterministically (its mean; algorithms.md 2.1), with its own frozen
// normalisers.
class PolicyPrimitive final : public Primitive {
 public:
  PolicyPrimitive(std::shared_ptr<const rl::ActorCritic> policy, env::EnvSpec primitive_spec,
                  const env::EnvSpec& complex_spec);
  const env::EnvSpec& spec() const override { return spec_; }
  void Reset() override {}
  void Act(const Eigen::VectorXd& complex_obs, Eigen::Ref<Eigen::VectorXd> action) override;
  const rl::ActorCritic* trained_policy() const override { return policy_.get(); }

 private:
  std::shared_ptr<const rl::ActorCritic> policy_;
  env::EnvSpec spec_;
  ObservationAdapter adapter_;
  Eigen::VectorXd obs_;
  rl::ActorCritic::ActWorkspace ws_;
};

}  // namespace sb::hrl
