#pragma once
// Behaviour cloning as the start of RL: fits an ActorCritic to demonstrations so that TRPO or
// PPO can begin from a policy that already does the task (issue 13: the Jaco pick, which RL from
// scratch never solves). In order:
//   1. the observation normaliser takes the demonstrations' observations (as one trainer
//      iteration's batch would), so the inputs the networks see are those of the checkpoint;
//   2. the policy mean is fitted by Adam on mean_j mean_i (mu_i(x_j) - a_ij)^2 over shuffled
//      minibatches (a partial last minibatch included);
//   3. optionally, in the same minibatches, the value network on mean_j (V(x_j) - R_j)^2 with R
//      the demonstrations' discounted returns (rl/value_loss.h), by its own Adam, so the first
//      RL iterations do not judge a good policy with an untrained critic;
//   4. log-std is set to config.logstd on every action dimension (exploration RL starts with);
//   5. if config.normalizer_count > 0, the normaliser's statistics are rescaled to count that
//      many samples, mean and std unchanged. Why: RL from the clone updates the normaliser with
//      every batch, and the states a sampled policy visits (drops, flailing) are wider than the
//      demonstrations'. With the demonstrations' own count (~10^5) five TRPO iterations moved
//      jaco-catch's inputs by up to 0.6 std and 2.4x in scale, which no KL bound covers: the
//      clone went from 0.75 to 0.03 success, and back to 0.60 with its own normaliser
//      (docs/learning_results.md, session 10). A count like an RL skill's (~10^7) keeps the drift
//      slow enough for the policy to follow.
// Shuffles draw from Rng(MixSeed(config.seed, kBcStream)): same seed and data, same bits.
#include <cstdint>
#include <functional>
#include <vector>

#include "rl/actor_critic.h"
#include "rl/adam.h"
#include "rl/demonstrations.h"

namespace sb::rl {

struct BcConfig {
  int epochs = 100;
  int minibatch = 256;  // rows per Adam step
  double lr = 1e-3;     // policy mean's Adam
  double logstd = -1.0;
  bool fit_value = true;
  double normalizer_count = 0.0;  // step 5; 0 keeps the demonstrations' own count
  double value_lr = 3e-3;         // value network's Adam
  uint64_t seed = 1;
  AdamConfig adam;  // both optimisers (no clipping by default)
};

struct BcEpoch {
  int epoch = 0;             // 1-based
  double policy_loss = 0.0;  // on all demonstrations, after the epoch
  double value_loss = 0.0;   // NaN when the value network is not fitted
};

struct BcResult {
  double initial_policy_loss = 0.0;  // before the first step (after the normaliser update)
  double initial_value_loss = 0.0;
  std::vector<BcEpoch> epochs;
};

inline constexpr uint64_t kBcStream = 2000002;

// The policy loss (mean squared error per action entry) of ac on all of demos' rows.
double BcPolicyLoss(const ActorCritic& ac, const Demonstrations& demos);

// Rescales every group's accumulators to count `count` samples, keeping mean and std (the
// ratios sum/count and sumsq/count). count must be positive.
void SetNormalizerCount(double count, ObsNormalizer* normalizer);

// Fits *ac in place (see above). Throws InputError when demos is empty or config is invalid.
BcResult BehaviourClone(const BcConfig& config, const Demonstrations& demos, ActorCritic* ac,
                        const std::function<void(const BcEpoch&)>& on_epoch = {});

}  // namespace sb::rl
