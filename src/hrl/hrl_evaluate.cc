#include "hrl/hrl_evaluate.h"

#include <cmath>
#include <limits>

#include "common/error.h"

namespace sb::hrl {

HrlEvalResult EvaluateComposite(env::ComplexEnv* env, std::vector<Primitive*> primitives,
                                const CompositeModels& models, const CompositeOptions& options,
                                int episodes, uint64_t seed) {
  SB_CHECK(episodes >= 1, "evaluation needs at least one episode");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const int K = static_cast<int>(primitives.size());
  Rng rng(MixSeed(seed, 0));
  CompositeController controller(env, primitives, models, options, &rng);
  CompositeSegment segment;
  controller.set_recorder(&segment);
  HrlEvalResult out;
  std::vector<double> len_sum(K, 0.0), len_sq(K, 0.0), prox_sum(K, 0.0);
  std::vector<int> succ(K, 0), forced(K, 0), prox_n(K, 0);
  out.transitions.resize(K);
  double ret = 0.0, len = 0.0;
  for (int e = 0; e < episodes; ++e) {
    segment.Clear();
    const rl::EpisodeRecord r = RunCompositeEpisode(&controller, rng.NextU64());
    out.successes.push_back(r.successes);
    ret += r.episode_return;
    len += r.length;
    out.physics_diverged += segment.physics_diverged;
    for (const TransitionRecord& t : segment.transitions) {
      const int p = t.primitive;
      ++out.transitions[p].transitions;
      if (t.success) ++succ[p];
      len_sum[p] += t.env_steps();
      len_sq[p] += static_cast<double>(t.env_steps()) * t.env_steps();
      if (!t.ended_by_episode && !t.entries.back().decided) ++forced[p];
      const double pf = t.ended_by_episode ? t.final_proximity : t.entries.back().proximity;
      if (std::isfinite(pf)) {
        prox_sum[p] += pf;
        ++prox_n[p];
      }
    }
  }
  out.episodes = episodes;
  double s = 0.0, sq = 0.0;
  for (int c : out.successes) {
    s += c;
    sq += static_cast<double>(c) * c;
  }
  out.mean_successes = s / episodes;
  out.std_successes =
      std::sqrt(std::max(sq / episodes - out.mean_successes * out.mean_successes, 0.0));
  out.mean_return = ret / episodes;
  out.mean_length = len / episodes;
  for (int p = 0; p < K; ++p) {
    TransitionEvalStats& t = out.transitions[p];
    t.primitive = primitives[p]->spec().task;
    const double n = t.transitions;
    t.success_rate = n > 0 ? succ[p] / n : nan;
    t.mean_length = n > 0 ? len_sum[p] / n : nan;
    t.std_length =
        n > 0 ? std::sqrt(std::max(len_sq[p] / n - t.mean_length * t.mean_length, 0.0)) : nan;
    t.forced_share = n > 0 ? forced[p] / n : nan;
    t.mean_final_proximity = prox_n[p] > 0 ? prox_sum[p] / prox_n[p] : nan;
  }
  return out;
}

}  // namespace sb::hrl
