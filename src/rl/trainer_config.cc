#include "rl/trainer_config.h"

#include "common/error.h"
#include "rl/config_checks.h"
#include "rl/config_text.h"

namespace sb::rl {

void TrainerConfig::Validate() const {
  if (algorithm != "trpo" && algorithm != "ppo")
    FailConfigField("algorithm", algorithm, "expected trpo or ppo");
  RequireRunFields(*this);
  if (!(gamma >= 0.0 && gamma <= 1.0))
    FailConfigField("gamma", ConfigValueToText(gamma), "must be in [0, 1]");
  if (update_threads < 0)
    FailConfigField("update_threads", std::to_string(update_threads),
                    "must be >= 0 (0 = automatic)");
  RequireAtLeast("trpo.vf_minibatch_size", trpo.vf_minibatch_size, 1);
  RequireAtLeast("trpo.fvp_subsample", trpo.fvp_subsample, 1);
  if (!(trpo.max_kl > 0.0))
    FailConfigField("trpo.max_kl", ConfigValueToText(trpo.max_kl), "must be > 0");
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
