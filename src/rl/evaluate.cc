#include "rl/evaluate.h"

#include <cmath>
#include <vector>

#include "common/error.h"

namespace sb::rl {

EvalResult Evaluate(const ActorCritic& policy, env::Env* env, int episodes, bool deterministic,
                    uint64_t seed) {
  SB_CHECK(episodes >= 1, "evaluate at least one episode");
  Rng rng(MixSeed(seed, 0));
  ActorCritic::ActWorkspace ws;
  Eigen::VectorXd action(policy.act_dim());
  std::vector<double> returns, lengths;
  int successful = 0;
  double success_sum = 0.0;
  for (int e = 0; e < episodes; ++e) {
    Eigen::VectorXd obs = env->Reset(rng.NextU64());
    double ret = 0.0;
    int length = 0, successes = 0;
    while (true) {
      policy.Act(obs, deterministic, &rng, &ws, action);
      env::StepResult r = env->Step(action);
      ret += r.reward;
      ++length;
      if (r.info.success) ++successes;
      if (r.terminated || r.truncated) break;
      obs = std::move(r.obs);
    }
    returns.push_back(ret);
    lengths.push_back(length);
    if (successes > 0) ++successful;
    success_sum += successes;
  }
  const auto mean_std = [](const std::vector<double>& x, double* mean, double* std) {
    double s = 0.0;
    for (double v : x) s += v;
    *mean = s / x.size();
    double q = 0.0;
    for (double v : x) q += (v - *mean) * (v - *mean);
    *std = std::sqrt(q / x.size());
  };
  EvalResult out;
  out.episodes = episodes;
  out.success_rate = static_cast<double>(successful) / episodes;
  out.mean_successes = success_sum / episodes;
  mean_std(returns, &out.mean_return, &out.std_return);
  mean_std(lengths, &out.mean_length, &out.std_length);
  return out;
}

}  // namespace sb::rl
