#pragma once
// malloc counter for allocation-free checks (defined in mlp_test.cc, which interposes malloc).
#include <atomic>

namespace sb::rl::testing {
extern std::atomic<long> g_malloc_count;
extern std::atomic<bool> g_counting;
}  // namespace sb::rl::testing
