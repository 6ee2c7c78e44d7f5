#pragma once
// Where a finished transition's states go (paper Algorithm 2 lines 21-22; algorithms.md 5.7):
// a successful transition's states s_0..s_T go to the success buffer, state s_i with the label of
// its distance T - i to the end (transition_rewards.h ProximityLabel: s_T, where the primitive
// started, gets 1); every state of a failed transition goes to the failure buffer, including the
// episode's final observation when the episode ended during it.
#include <vector>

#include <Eigen/Core>

#include "hrl/composite_rollout.h"
#include "hrl/proximity_buffers.h"
#include "hrl/transition_rewards.h"

namespace sb::hrl {

struct LabelledState {
  const Eigen::VectorXd* state = nullptr;  // into the record
  bool success = false;
  double label = 0.0;  // 0 for failures
};

// In order s_0, s_1, ... (then the final observation of an episode-cut transition).
std::vector<LabelledState> LabelTransition(const TransitionRecord& record,
                                           const ProximityLabelConfig& config);

// Appends LabelTransition's states to buffers (success with label, or failure).
void AddTransitionToBuffers(const TransitionRecord& record, const ProximityLabelConfig& config,
                            ProximityBuffers* buffers);

}  // namespace sb::hrl
