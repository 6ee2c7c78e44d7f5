#pragma once
// The methods of the paper's comparison (section 4.1) that train or run transition policies.
// The flat baselines (ppo, trpo) are the primitive trainer on the complex task (`train-skill`
// with --reward dense) and are not listed here.
#include <string>

namespace sb::hrl {

enum class HrlMethod {
  kTpDense,   // "ours": reward P(s_{t+1}) - P(s_t) each step, plus P(s_T) at the end
  kTpSparse,  // only P(s_T) at the end
  kTpTask,    // the task's own (sparse) reward; no proximity predictors
  kNoTp,      // primitives back to back, no transitions (evaluation only)
};

// "tp-dense" | "tp-sparse" | "tp-task" | "no-tp"; anything else is an InputError naming `field`.
HrlMethod ParseHrlMethod(const std::string& name, const std::string& field);
const char* HrlMethodName(HrlMethod method);
// Whether the method trains and uses proximity predictors (and their buffers).
inline bool UsesPredictors(HrlMethod m) {
  return m == HrlMethod::kTpDense || m == HrlMethod::kTpSparse;
}
inline bool UsesTransitions(HrlMethod m) { return m != HrlMethod::kNoTp; }

}  // namespace sb::hrl
