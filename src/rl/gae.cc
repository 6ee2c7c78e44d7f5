#include "rl/gae.h"

#include "common/error.h"

namespace sb::rl {

GaeOutput ComputeGae(const GaeInput& in, double gamma, double lambda, bool bootstrap_truncation) {
  const Eigen::Index T = in.rewards.size();
  SB_CHECK(in.values.size() == T && static_cast<Eigen::Index>(in.terminated.size()) == T &&
               static_cast<Eigen::Index>(in.truncated.size()) == T &&
               in.bootstrap_values.size() == T,
           "GAE: every per-step array needs " << T << " entries");
  GaeOutput out;
  out.advantages.resize(T);
  double next_advantage = 0.0;
  for (Eigen::Index t = T - 1; t >= 0; --t) {
    const bool done = in.terminated[t] || in.truncated[t];
    double next_value;
    if (!done)
      next_value = (t + 1 < T) ? in.values[t + 1] : in.last_value;
    else if (in.truncated[t] && !in.terminated[t] && bootstrap_truncation)
      next_value = in.bootstrap_values[t];
    else
      next_value = 0.0;
    const double delta = in.rewards[t] + gamma * next_value - in.values[t];
    next_advantage = delta + gamma * lambda * (done ? 0.0 : 1.0) * next_advantage;
    out.advantages[t] = next_advantage;
  }
  out.returns = out.advantages + in.values;
  return out;
}

}  // namespace sb::rl
