#include "hrl/transition_returns.h"

namespace sb::hrl {

TransitionReturns ComputeTransitionReturns(const std::vector<TimelineRow>& rows, bool task_mode,
                                           double gamma, double lambda) {
  const int n = static_cast<int>(rows.size());
  TransitionReturns out;
  out.advantages = Eigen::VectorXd::Zero(n);
  out.returns = Eigen::VectorXd::Zero(n);
  double g_next = 0.0;  // tp-task: g_{j+1}
  double adv_next = 0.0;
  for (int j = n - 1; j >= 0; --j) {
    const TimelineRow& row = rows[j];
    const bool has_next = j + 1 < n;
    const bool next_is_entry = has_next && rows[j + 1].transition >= 0;
    const bool next_same = next_is_entry && rows[j + 1].transition == row.transition;
    const double cont = row.done ? 0.0 : 1.0;
    double g = row.reward;
    if (task_mode && has_next) g += gamma * cont * (next_is_entry ? rows[j + 1].value : g_next);
    g_next = g;
    if (row.transition < 0) {
      adv_next = 0.0;
      continue;
    }
    double target = row.reward;
    if (task_mode)
      target = g;
    else if (next_same)
      target += gamma * cont * rows[j + 1].value;
    const double delta = target - row.value;
    const double adv = delta + (next_same ? gamma * lambda * cont * adv_next : 0.0);
    out.advantages[j] = adv;
    out.returns[j] = adv + row.value;
    adv_next = adv;
  }
  return out;
}

}  // namespace sb::hrl
