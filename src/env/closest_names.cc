#include "env/closest_names.h"

#include <algorithm>
#include <numeric>

namespace sb::env {

int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  std::iota(prev.begin(), prev.end(), 0);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::vector<std::string> ClosestNames(const std::string& name,
                                      const std::vector<std::string>& candidates, int max_count) {
  // rank: substring matches first, then by edit distance; stable in candidate order
  std::vector<std::pair<int, size_t>> ranked;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const bool contains = !name.empty() && candidates[i].find(name) != std::string::npos;
    const int score = contains ? -1 : EditDistance(name, candidates[i]);
    ranked.push_back({score, i});
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<std::string> out;
  for (const auto& [score, i] : ranked) {
    if (static_cast<int>(out.size()) >= max_count) break;
    out.push_back(candidates[i]);
  }
  return out;
}

std::string JoinNames(const std::vector<std::string>& names, const std::string& sep) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i) out += sep;
    out += names[i];
  }
  return out;
}

}  // namespace sb::env
