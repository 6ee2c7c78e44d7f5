#pragma once
#include <cmath>
#include <string>

#include <Eigen/Core>

#include "common/error.h"

namespace sb::env {

// Gymnasium's action check, with the values in the message: "walker-forward: action: expected
// 6 values, got 7" or "...: action[3] is nan".
inline void ValidateAction(const std::string& task, int act_dim, const Eigen::VectorXd& action) {
  if (action.size() != act_dim)
    throw InputError(task + ": action: expected " + std::to_string(act_dim) + " values, got " +
                     std::to_string(action.size()));
  for (int i = 0; i < act_dim; ++i)
    if (!std::isfinite(action[i]))
      throw InputError(task + ": action[" + std::to_string(i) + "] is " +
                       (std::isnan(action[i]) ? "nan" : "infinite"));
}

}  // namespace sb::env
