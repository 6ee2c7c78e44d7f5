#pragma once
// The checks of config values that TrainerConfig::Validate and HrlConfig::Validate share, so that
// both word a refusal alike: InputError "config: field '<field>': value '<value>': <why>".
#include <string>
#include <type_traits>

#include "common/error.h"
#include "rl/config_text.h"

namespace sb::rl {

[[noreturn]] inline void FailConfigField(const std::string& field, const std::string& value,
                                         const std::string& why) {
  throw InputError("config: field '" + field + "': value '" + value + "': " + why);
}

// Refuses a value below `min`: "must be >= <min>".
template <class T>
void RequireAtLeast(const std::string& field, const T& value, std::type_identity_t<T> min) {
  if (value < min)
    FailConfigField(field, ConfigValueToText(value), "must be >= " + ConfigValueToText(min));
}

// The fields every trainer config has: the run's size and its PPO's passes.
template <class Config>
void RequireRunFields(const Config& c) {
  RequireAtLeast("num_workers", c.num_workers, 1);
  RequireAtLeast("steps_per_worker", c.steps_per_worker, 1);
  RequireAtLeast("max_iters", c.max_iters, 0);
  RequireAtLeast("save_every", c.save_every, 0);
  RequireAtLeast("ppo.minibatch_size", c.ppo.minibatch_size, 1);
  RequireAtLeast("ppo.epochs", c.ppo.epochs, 0);
}

}  // namespace sb::rl
