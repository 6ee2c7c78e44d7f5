#pragma once
// Every setting of transition-policy training (algorithms.md 5.13, paper appendix B), listed
// once in Visit (style.md rule 6): the trainer, checkpoints and `skillbridge train --set` all use
// this list.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "hrl/hrl_method.h"
#include "hrl/proximity_predictor.h"
#include "hrl/transition_policy.h"
#include "hrl/transition_ppo.h"
#include "hrl/transition_rewards.h"
#include "rl/visit_nested.h"

namespace sb::hrl {

struct HrlConfig {
  std::string method = "tp-dense";  // tp-dense | tp-sparse | tp-task | no-tp
  uint64_t seed = 123;
  int num_workers = 4;           // W rollout threads
  int steps_per_worker = 10000;  // per iteration each worker collects whole episodes until this
  int max_iters = 3001;          // "ours" on Walker (run_walker.sh)
  int64_t max_env_steps = 0;     // also stop once this many env steps were taken; 0 = no limit
  int save_every = 25;           // iterations between checkpoints (algorithms.md 5.1)
  bool buffers_in_checkpoint = true;
  int64_t buffer_capacity = 1000000;     // rows per FIFO (success, failure), per primitive
  int max_decisions = 100;               // trans_duration
  bool transition_at_start = false;      // trans_apply_first_time_step
  bool transition_between_same = false;  // use_trans_between_same_policy (forced on for K = 1)
  // Transition inputs: the primitive's groups minus these (comma-separated); "" keeps acc.
  std::string transition_exclude_groups;
  TransitionNetworkConfig transition;
  TransitionPpoConfig ppo;
  ProximityConfig proximity;
  ProximityLabelConfig label;

  HrlMethod Method() const { return ParseHrlMethod(method, "config: field 'method'"); }

  template <class V>
  void Visit(V& v) {
    v("method", method);
    v("seed", seed);
    v("num_workers", num_workers);
    v("steps_per_worker", steps_per_worker);
    v("max_iters", max_iters);
    v("max_env_steps", max_env_steps);
    v("save_every", save_every);
    v("buffers_in_checkpoint", buffers_in_checkpoint);
    v("buffer_capacity", buffer_capacity);
    v("max_decisions", max_decisions);
    v("transition_at_start", transition_at_start);
    v("transition_between_same", transition_between_same);
    v("transition_exclude_groups", transition_exclude_groups);
    rl::VisitNested(v, "transition.", transition);
    rl::VisitNested(v, "ppo.", ppo);
    rl::VisitNested(v, "proximity.", proximity);
    rl::VisitNested(v, "label.", label);
  }

  // Throws InputError "config: field 'x': value 'v': problem" for values no run can use.
  void Validate() const;
};

// Every field as (name, text), in Visit order; doubles with 17 significant digits.
std::vector<std::pair<std::string, std::string>> HrlConfigToStrings(const HrlConfig& config);
// Sets field `name` from text; InputError "<source>: field '<name>': ..." otherwise.
void SetHrlConfigField(const std::string& source, const std::string& name, const std::string& text,
                       HrlConfig* config);

}  // namespace sb::hrl
