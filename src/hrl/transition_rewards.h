#pragma once
// What the entries of one transition are paid, and the proximity labels of its states.
//
// A transition to primitive p visits s_0 ... s_T. Its entries are the decisions of the transition
// policy: entry i (i < T) is an env step from s_i to s_{i+1}; when the policy stops (or reaches
// its decision limit) at s_T there is one more entry, the termination entry, with no env step.
// When the episode ends during the transition there is no termination entry and s_T is the
// episode's final observation (not an entry).
//
// Rewards (paper equation 2 and B.3; the reference's shifted variant is not used, see
// docs/method.md):
//   tp-dense:  r_i = P(s_{i+1}) - P(s_i) for each env-step entry, and P(s_T) is added to the
//              last entry (the termination entry, or the last env step when the episode ended);
//   tp-sparse: 0 for each env-step entry, P(s_T) on the last entry;
//   tp-task:   the env reward on each env-step entry, 0 on the termination entry.
// P is the predictor's output clipped to [0, 1], computed at collection time.
#include <string>
#include <vector>

#include "hrl/hrl_method.h"

namespace sb::hrl {

// proximity: P(s_0) ... P(s_T), one value per visited state (T + 1 values). env_rewards: one per
// entry. ended_by_episode: the episode ended during the transition, so every entry is an env step
// (entries = T) and proximity has one value more than env_rewards; otherwise the last entry is the
// termination entry (entries = T + 1 = proximity.size()).
std::vector<double> TransitionRewards(HrlMethod method, const std::vector<double>& proximity,
                                      const std::vector<double>& env_rewards,
                                      bool ended_by_episode);

// Proximity labels (paper section 3.3, B.3): the label of a state `steps` env steps before the
// successful transition's end s_T (steps = 0 for s_T, which is in the initiation set):
//   exponential: delta^steps (delta = 0.95);  linear: max(1 - delta * steps, 0) (delta = 0.01).
struct ProximityLabelConfig {
  bool linear = false;
  double exp_delta = 0.95;
  double linear_delta = 0.01;

  template <class V>
  void Visit(V& v) {
    v("linear", linear);
    v("exp_delta", exp_delta);
    v("linear_delta", linear_delta);
  }
};
double ProximityLabel(const ProximityLabelConfig& config, int steps);

}  // namespace sb::hrl
