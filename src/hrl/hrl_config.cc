#include "hrl/hrl_config.h"

#include "common/error.h"
#include "rl/config_checks.h"
#include "rl/config_text.h"

namespace sb::hrl {

void HrlConfig::Validate() const {
  Method();
  rl::RequireRunFields(*this);
  rl::RequireAtLeast("max_env_steps", max_env_steps, 0);
  if (!transition.network.base_controller.empty())
    rl::FailConfigField("transition.network.base_controller", transition.network.base_controller,
                        "transition policies take no base controller (primitives only)");
  transition.OnehotPrevious();  // names transition.onehot when it is neither value
  rl::RequireAtLeast("buffer_capacity", buffer_capacity, 1);
  rl::RequireAtLeast("max_decisions", max_decisions, 1);
  rl::RequireAtLeast("ppo.max_steps", ppo.max_steps, 0);
  rl::RequireAtLeast("proximity.batch_size", proximity.batch_size, 2);
  rl::RequireAtLeast("proximity.steps", proximity.steps, 0);
  for (const auto& [field, delta] :
       {std::pair{"label.exp_delta", label.exp_delta}, {"label.linear_delta", label.linear_delta}})
    if (!(delta > 0.0 && delta <= 1.0))
      rl::FailConfigField(field, rl::ConfigValueToText(delta), "must be in (0, 1]");
}

std::vector<std::pair<std::string, std::string>> HrlConfigToStrings(const HrlConfig& config) {
  return rl::ConfigFieldsToText(config);
}

void SetHrlConfigField(const std::string& source, const std::string& name, const std::string& text,
                       HrlConfig* config) {
  rl::SetConfigFieldFromText(source, name, text, config);
}

}  // namespace sb::hrl
