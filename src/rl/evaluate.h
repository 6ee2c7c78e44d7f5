#pragma once
// Evaluation helper (algorithms.md 6): run N fresh episodes with a fixed policy and report
// success rate, mean/std return and length. Episode reset seeds and (stochastic) action noise
// come from Rng(MixSeed(seed, 0)), so an evaluation is reproducible.
#include <cstdint>

#include "env/env.h"
#include "rl/actor_critic.h"

namespace sb::rl {

struct EvalResult {
  int episodes = 0;
  double success_rate = 0.0;    // share of episodes with >= 1 success step
  double mean_successes = 0.0;  // mean success count (the paper's metric for complex tasks)
  double mean_return = 0.0, std_return = 0.0;  // std with divisor N
  double mean_length = 0.0, std_length = 0.0;
};

// deterministic: act with the Gaussian mean; otherwise sample (the reference's evaluation mode
// for primitives and flat RL).
EvalResult Evaluate(const ActorCritic& policy, env::Env* env, int episodes, bool deterministic,
                    uint64_t seed);

}  // namespace sb::rl
