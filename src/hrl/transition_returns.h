#pragma once
// Advantages and value targets of the transition entries (algorithms.md 5.5), over one worker's
// timeline of rows in collection order: every transition entry and every primitive step.
//
// Proximity methods: each transition is an episode of its own. For a transition entry i,
//   target_i = r_i + gamma V_{i+1} (1 - done_i)  if row i+1 is an entry of the same transition,
//              r_i                                otherwise (its last entry: no bootstrap);
// tp-task: g_j = r_j + gamma V_{j+1} (1 - done_j) if row j+1 is a transition entry, else
//   r_j + gamma g_{j+1} (1 - done_j) (g past the last row = 0), over every row; target_i = g_i.
//   So a transition's last entry also sees the discounted task reward of the primitive
//   execution that follows, bootstrapped by the next transition's first value.
// Then delta_i = target_i - V_i, A_i = delta_i + gamma lambda (1 - done_i) A_{i+1} with A_{i+1}
// taken as 0 unless row i+1 is an entry of the same transition, and R_i = A_i + V_i.
// Episode ends (terminated or truncated) are terminal here, as in the reference.
#include <vector>

#include <Eigen/Core>

namespace sb::hrl {

struct TimelineRow {
  // `transition` of a primitive step
  static constexpr int kPrimitiveStep = -1;
  // `transition` of an entry whose transition is still running: the composite rollout sets the
  // index and the reward when the transition ends, so a finished segment holds no such row
  static constexpr int kRunningTransition = -2;

  int transition = kPrimitiveStep;  // index of the transition this entry belongs to
  double reward = 0.0;  // the entry's transition reward, or the primitive step's env reward
  double value = 0.0;   // V(s) of the acting transition network (entries only)
  bool done = false;    // the episode ended at this row's env step
};

struct TransitionReturns {
  Eigen::VectorXd advantages;  // (rows) 0 on primitive rows
  Eigen::VectorXd returns;     // (rows) 0 on primitive rows
};

TransitionReturns ComputeTransitionReturns(const std::vector<TimelineRow>& rows, bool task_mode,
                                           double gamma, double lambda);

}  // namespace sb::hrl
