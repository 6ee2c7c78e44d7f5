#pragma once
// "Did you mean" support for unknown names (tasks, config keys).
#include <string>
#include <vector>

namespace sb::env {

// Levenshtein distance between a and b (case-sensitive).
int EditDistance(const std::string& a, const std::string& b);

// Up to `max_count` candidates closest to `name` by edit distance (ties keep candidate order);
// candidates that contain `name` as a substring rank first.
std::vector<std::string> ClosestNames(const std::string& name,
                                      const std::vector<std::string>& candidates,
                                      int max_count = 3);

// "a, b, c"
std::string JoinNames(const std::vector<std::string>& names, const std::string& sep = ", ");

}  // namespace sb::env
