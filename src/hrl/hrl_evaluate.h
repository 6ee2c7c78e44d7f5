#pragma once
// Evaluation of a composite policy (algorithms.md 6): N fresh episodes; the success count's mean
// and std over them (the paper's tables: "average success count and standard deviation over 50
// runs"), and per primitive the transitions' statistics. As the reference, primitives act
// deterministically and transition policies sample (options.deterministic_transitions to
// change it). Episode seeds and transition sampling come from Rng(MixSeed(seed, 0)).
#include <cstdint>
#include <string>
#include <vector>

#include "env/env.h"
#include "hrl/composite_rollout.h"

namespace sb::hrl {

struct TransitionEvalStats {
  std::string primitive;
  int transitions = 0;
  double success_rate = 0.0;  // share labelled success (NaN if none)
  double mean_length = 0.0;   // env steps (NaN if none)
  double std_length = 0.0;
  double mean_final_proximity = 0.0;  // P(s_T) (NaN if none or no predictor)
  double forced_share = 0.0;          // share that hit the decision limit (NaN if none)
};

struct HrlEvalResult {
  int episodes = 0;
  std::vector<int> successes;                        // per episode
  double mean_successes = 0.0, std_successes = 0.0;  // std with divisor N
  double mean_return = 0.0, mean_length = 0.0;
  int physics_diverged = 0;
  std::vector<TransitionEvalStats> transitions;  // per primitive
};

HrlEvalResult EvaluateComposite(env::ComplexEnv* env, std::vector<Primitive*> primitives,
                                const CompositeModels& models, const CompositeOptions& options,
                                int episodes, uint64_t seed);

}  // namespace sb::hrl
