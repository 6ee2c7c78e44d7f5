#pragma once
// A base controller for residual policies: a fixed function of the raw observation that a
// learned policy's action is added to (Silver et al. 2018, "Residual Policy Learning"). A task
// offers its base controllers by name in its EnvSpec; a policy names one in
// network.base_controller (rl/actor_critic.h) and stays one policy for everything that loads it:
// observation in, action = base(observation) + the network's output.
#include <functional>
#include <memory>
#include <string>

#include <Eigen/Core>

namespace sb::env {

class ActionPrior {
 public:
  virtual ~ActionPrior() = default;
  // The base action for obs (act_dim entries). Const and safe to call from several threads at
  // once: the rollout workers share one policy.
  virtual void Act(const Eigen::Ref<const Eigen::VectorXd>& obs,
                   Eigen::Ref<Eigen::VectorXd> action) const = 0;
};

// Built on demand (a controller may load a robot model), once per policy.
struct NamedActionPrior {
  std::string name;
  std::function<std::shared_ptr<const ActionPrior>()> make;
};

}  // namespace sb::env
