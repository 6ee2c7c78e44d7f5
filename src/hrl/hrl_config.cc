#include "hrl/hrl_config.h"

#include "common/error.h"
#include "rl/config_text.h"

namespace sb::hrl {

void HrlConfig::Validate() const {
  const auto fail = [](const std::string& field, const std::string& value, const std::string& why) {
    throw InputError("config: field '" + field + "': value '" + value + "': " + why);
  };
  Method();
  if (num_workers < 1) fail("num_workers", rl::ConfigValueToText(num_workers), "must be >= 1");
  if (steps_per_worker < 1)
    fail("steps_per_worker", rl::ConfigValueToText(steps_per_worker), "must be >= 1");
  if (max_iters < 0) fail("max_iters", rl::ConfigValueToText(max_iters), "must be >= 0");
  if (max_env_steps < 0)
    fail("max_env_steps", rl::ConfigValueToText(max_env_steps), "must be >= 0");
  if (save_every < 0) fail("save_every", rl::ConfigValueToText(save_every), "must be >= 0");
  if (buffer_capacity < 1)
    fail("buffer_capacity", rl::ConfigValueToText(buffer_capacity), "must be >= 1");
  if (max_decisions < 1)
    fail("max_decisions", rl::ConfigValueToText(max_decisions), "must be >= 1");
  if (ppo.minibatch_size < 1)
    fail("ppo.minibatch_size", rl::ConfigValueToText(ppo.minibatch_size), "must be >= 1");
  if (ppo.epochs < 0) fail("ppo.epochs", rl::ConfigValueToText(ppo.epochs), "must be >= 0");
  if (ppo.max_steps < 0)
    fail("ppo.max_steps", rl::ConfigValueToText(ppo.max_steps), "must be >= 0");
  if (proximity.batch_size < 2)
    fail("proximity.batch_size", rl::ConfigValueToText(proximity.batch_size), "must be >= 2");
  if (proximity.steps < 0)
    fail("proximity.steps", rl::ConfigValueToText(proximity.steps), "must be >= 0");
  if (!(label.exp_delta > 0.0 && label.exp_delta <= 1.0))
    fail("label.exp_delta", rl::ConfigValueToText(label.exp_delta), "must be in (0, 1]");
  if (!(label.linear_delta > 0.0 && label.linear_delta <= 1.0))
    fail("label.linear_delta", rl::ConfigValueToText(label.linear_delta), "must be in (0, 1]");
}

std::vector<std::pair<std::string, std::string>> HrlConfigToStrings(const HrlConfig& config) {
  return rl::ConfigFieldsToText(config);
}

void SetHrlConfigField(const std::string& source, const std::string& name, const std::string& text,
                       HrlConfig* config) {
  rl::SetConfigFieldFromText(source, name, text, config);
}

}  // namespace sb::hrl
