#pragma once
// Generalised advantage estimation over one worker's segment (algorithms.md 3.2), with
// Gymnasium's terminated/truncated distinction:
//   next_t = V_{t+1}                 if step t did not end the episode (V_T = last_value),
//            0                       if step t terminated,
//            bootstrap_value_t       if step t was truncated (V of the final observation),
//   delta_t = r_t + gamma next_t - V_t,
//   A_t = delta_t + gamma lambda (1 - done_t) A_{t+1},  R_t = A_t + V_t.
// why: the reference treats a time-limit end as terminal (next_t = 0); set
// bootstrap_truncation = false to reproduce it (docs/learning_core.md).
#include <vector>

#include <Eigen/Core>

namespace sb::rl {

struct GaeInput {
  Eigen::VectorXd rewards;           // (T)
  Eigen::VectorXd values;            // (T) V(s_t) at collection time
  std::vector<bool> terminated;      // (T)
  std::vector<bool> truncated;       // (T) time limit (and not terminated)
  Eigen::VectorXd bootstrap_values;  // (T) V(final obs) where truncated, otherwise unused
  double last_value = 0.0;           // V(obs after the segment's last step), if it did not end
};

struct GaeOutput {
  Eigen::VectorXd advantages;  // (T)
  Eigen::VectorXd returns;     // (T) value targets A + V
};

GaeOutput ComputeGae(const GaeInput& in, double gamma, double lambda, bool bootstrap_truncation);

}  // namespace sb::rl
