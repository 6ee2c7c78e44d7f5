#pragma once
// malloc counter for allocation-free checks (defined in mlp_test.cc, which interposes malloc).
#include <atomic>

// Sanitizers intercept malloc themselves; there the counter stays at 0 and only the
// "allocates nothing" half of the checks is meaningful.
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
#define SB_COUNT_MALLOC 0
#else
#define SB_COUNT_MALLOC 1
#endif

namespace sb::rl::testing {
extern std::atomic<long> g_malloc_count;
extern std::atomic<bool> g_counting;
}  // namespace sb::rl::testing
