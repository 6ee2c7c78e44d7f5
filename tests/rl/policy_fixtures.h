#pragma once
// Small policies and batches for the PPO/TRPO loss and update tests.
#include <cstdint>

#include "point_mass_env.h"
#include "rl/actor_critic.h"
#include "rl/gaussian.h"
#include "rl/training_batch.h"

namespace sb::rl::testing {

// The point-mass task's policy with `hidden` units, log-stds (s0, s1) and output weights U(-1, 1)
// rather than normc(0.01), so the mean depends visibly on every parameter.
inline ActorCritic PointMassPolicy(int hidden, uint64_t seed, double s0, double s1) {
  PointMassEnv env;
  NetworkConfig c;
  c.hidden_size = hidden;
  Rng rng(seed);
  ActorCritic ac(env.spec(), DefaultInputGroups(env.spec()), c, &rng);
  ac.mutable_logstd() << s0, s1;
  for (int i = 0; i < ac.pi().W(2).size(); ++i)
    ac.mutable_pi().mutable_W(2).data()[i] = rng.Uniform(-1, 1);
  return ac;
}

// n inputs U(-2, 2) with actions drawn from the policy; old_logp is theirs, each shifted by
// U(shift_lo, shift_hi) when that range is not empty (to spread the ratios); advantages
// U(+-advantage_bound), returns U(+-1).
inline TrainingBatch RandomBatch(const ActorCritic& ac, int n, Rng* rng, double advantage_bound,
                                 double shift_lo = 0.0, double shift_hi = 0.0) {
  TrainingBatch b;
  b.inputs.resize(ac.input_dim(), n);
  for (int k = 0; k < b.inputs.size(); ++k) b.inputs.data()[k] = rng->Uniform(-2.0, 2.0);
  Mlp::Workspace ws;
  b.old_mean = ac.pi().Forward(b.inputs, &ws);
  b.old_logstd = ac.logstd();
  b.actions = b.old_mean;
  for (int k = 0; k < b.actions.size(); ++k) b.actions.data()[k] += rng->Normal();
  b.old_logp = GaussianLogProb(b.old_mean, b.old_logstd, b.actions);
  if (shift_lo < shift_hi)
    for (int j = 0; j < n; ++j) b.old_logp[j] += rng->Uniform(shift_lo, shift_hi);
  b.advantages.resize(n);
  b.returns.resize(n);
  for (int j = 0; j < n; ++j) {
    b.advantages[j] = rng->Uniform(-advantage_bound, advantage_bound);
    b.returns[j] = rng->Uniform(-1.0, 1.0);
  }
  return b;
}

}  // namespace sb::rl::testing
