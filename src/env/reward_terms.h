#pragma once
// Named reward terms: each task adds every term (already weighted) in a fixed order, and the
// reward is their sum computed by this one loop, so reward == SumInOrder(info.reward_terms)
// holds bit for bit (Gymnasium's test_reward_sum).
#include <string>
#include <utility>
#include <vector>

namespace sb::env {

using RewardTerms = std::vector<std::pair<std::string, double>>;

inline double SumInOrder(const RewardTerms& terms) {
  double total = 0.0;
  for (const auto& [name, value] : terms) total += value;
  return total;
}

}  // namespace sb::env
