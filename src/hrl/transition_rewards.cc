#include "hrl/transition_rewards.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace sb::hrl {

HrlMethod ParseHrlMethod(const std::string& name, const std::string& field) {
  if (name == "tp-dense") return HrlMethod::kTpDense;
  if (name == "tp-sparse") return HrlMethod::kTpSparse;
  if (name == "tp-task") return HrlMethod::kTpTask;
  if (name == "no-tp") return HrlMethod::kNoTp;
  throw InputError(field + ": value '" + name +
                   "': expected one of tp-dense, tp-sparse, tp-task, no-tp");
}

const char* HrlMethodName(HrlMethod method) {
  switch (method) {
    case HrlMethod::kTpDense:
      return "tp-dense";
    case HrlMethod::kTpSparse:
      return "tp-sparse";
    case HrlMethod::kTpTask:
      return "tp-task";
    case HrlMethod::kNoTp:
      return "no-tp";
  }
  return "?";
}

std::vector<double> TransitionRewards(HrlMethod method, const std::vector<double>& proximity,
                                      const std::vector<double>& env_rewards,
                                      bool ended_by_episode) {
  const int n = static_cast<int>(env_rewards.size());
  SB_CHECK(n >= 1, "transition with no entries");
  const int steps = ended_by_episode ? n : n - 1;  // env-step entries
  std::vector<double> r(n, 0.0);
  switch (method) {
    case HrlMethod::kTpTask:
      for (int i = 0; i < steps; ++i) r[i] = env_rewards[i];
      return r;
    case HrlMethod::kNoTp:
      SB_CHECK(false, "no-tp has no transitions");
    case HrlMethod::kTpDense:
    case HrlMethod::kTpSparse:
      break;
  }
  SB_CHECK(static_cast<int>(proximity.size()) == steps + 1,
           "transition: " << proximity.size() << " proximities for " << steps << " env steps");
  if (method == HrlMethod::kTpDense)
    for (int i = 0; i < steps; ++i) r[i] = proximity[i + 1] - proximity[i];
  r[n - 1] += proximity[steps];  // P(s_T), the paper's final term
  return r;
}

double ProximityLabel(const ProximityLabelConfig& config, int steps) {
  SB_CHECK(steps >= 0, "proximity label for " << steps << " steps");
  if (config.linear) return std::max(1.0 - config.linear_delta * steps, 0.0);
  return std::pow(config.exp_delta, steps);
}

}  // namespace sb::hrl
