#include "rl/trainer_config.h"

#include "common/error.h"
#include "rl/config_text.h"

namespace sb::rl {

void TrainerConfig::Validate() const {
  const auto fail = [](const std::string& field, const std::string& value, const std::string& why) {
    throw InputError("config: field '" + field + "': value '" + value + "': " + why);
  };
  if (algorithm != "trpo" && algorithm != "ppo")
    fail("algorithm", algorithm, "expected trpo or ppo");
  if (num_workers < 1) fail("num_workers", std::to_string(num_workers), "must be >= 1");
  if (steps_per_worker < 1)
    fail("steps_per_worker", std::to_string(steps_per_worker), "must be >= 1");
  if (max_iters < 0) fail("max_iters", std::to_string(max_iters), "must be >= 0");
  if (!(gamma >= 0.0 && gamma <= 1.0)) fail("gamma", ConfigValueToText(gamma), "must be in [0, 1]");
  if (save_every < 0) fail("save_every", std::to_string(save_every), "must be >= 0");
  if (update_threads < 0)
    fail("update_threads", std::to_string(update_threads), "must be >= 0 (0 = automatic)");
  if (ppo.minibatch_size < 1)
    fail("ppo.minibatch_size", std::to_string(ppo.minibatch_size), "must be >= 1");
  if (ppo.epochs < 0) fail("ppo.epochs", std::to_string(ppo.epochs), "must be >= 0");
  if (trpo.vf_minibatch_size < 1)
    fail("trpo.vf_minibatch_size", std::to_string(trpo.vf_minibatch_size), "must be >= 1");
  if (trpo.fvp_subsample < 1)
    fail("trpo.fvp_subsample", std::to_string(trpo.fvp_subsample), "must be >= 1");
  if (!(trpo.max_kl > 0.0)) fail("trpo.max_kl", ConfigValueToText(trpo.max_kl), "must be > 0");
  ParseActivation(network.activation, "network.activation");
}

std::vector<std::pair<std::string, std::string>> ConfigToStrings(const TrainerConfig& config) {
  return ConfigFieldsToText(config);
}

void SetConfigField(const std::string& source, const std::string& name, const std::string& text,
                    TrainerConfig* config) {
  SetConfigFieldFromText(source, name, text, config);
}

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    std::string piece = text.substr(start, end - start);
    const size_t a = piece.find_first_not_of(" \t");
    const size_t b = piece.find_last_not_of(" \t");
    if (a != std::string::npos) out.push_back(piece.substr(a, b - a + 1));
    start = end + 1;
  }
  return out;
}

}  // namespace sb::rl
