#pragma once
// The names of a primitive's model records in HRL checkpoints and in the ranks' update exchange
// (hrl_checkpoint.cc, hrl_rank_predictors.cc): tp.<p>.<field> (transition policy p),
// pp.<p>.<field> (proximity predictor p).
#include <string>

namespace sb::hrl {

inline std::string ModelField(const char* kind, int p, const char* field) {
  return std::string(kind) + "." + std::to_string(p) + "." + field;
}

}  // namespace sb::hrl
