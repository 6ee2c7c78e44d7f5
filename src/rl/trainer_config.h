#pragma once
// Every hyperparameter of primitive/flat RL training, with the reference's defaults
// (algorithms.md 3.6, paper appendix B), listed once in Visit (style.md rule 6). A visitor is
// called as v(name, field) for each field; nested configs are visited with a "prefix." name.
#include <cstdint>
#include <string>
#include <vector>

#include "rl/actor_critic.h"
#include "rl/ppo.h"
#include "rl/trpo.h"
#include "rl/visit_nested.h"

namespace sb::rl {

struct TrainerConfig {
  std::string algorithm = "trpo";  // trpo (primitives) | ppo (flat baseline)
  uint64_t seed = 123;
  int num_workers = 4;           // W rollout threads
  int steps_per_worker = 10000;  // num_rollouts: env steps per worker per iteration
  int max_iters = 10001;
  double gamma = 0.99;
  bool bootstrap_truncation = true;  // false = the reference (time limit treated as terminal)
  bool lr_decay = true;              // PPO lr and clip x max(1 - it / max_iters, 0), as trainer_rl
  std::string input_groups;          // comma-separated, in feeding order; empty = alphabetical
  std::string exclude_groups = "acc";  // dropped from the default input groups
  int save_every = 100;                // iterations between checkpoints (0 = only at the end)
  // threads of the update (the caller's included); 0 = max(W, 2) on a machine with two cores or
  // more, else W. The results do not depend on it (rl/parallel_for.h), so a resumed
  // run may change it; 1 keeps a W = 1 run on one core (e.g. many runs side by side). The
  // rollouts run on the same threads, so fewer than W also serialises some collection.
  int update_threads = 0;
  NetworkConfig network;
  PpoConfig ppo;
  TrpoConfig trpo;

  template <class V>
  void Visit(V& v) {
    v("algorithm", algorithm);
    v("seed", seed);
    v("num_workers", num_workers);
    v("steps_per_worker", steps_per_worker);
    v("max_iters", max_iters);
    v("gamma", gamma);
    v("bootstrap_truncation", bootstrap_truncation);
    v("lr_decay", lr_decay);
    v("input_groups", input_groups);
    v("exclude_groups", exclude_groups);
    v("save_every", save_every);
    v("update_threads", update_threads);
    VisitNested(v, "network.", network);
    VisitNested(v, "ppo.", ppo);
    VisitNested(v, "trpo.", trpo);
  }

  // Throws InputError naming the field for values no run can use.
  void Validate() const;
};

// Every field as (name, value text), in Visit order; doubles print with 17 significant digits
// so they read back exactly.
std::vector<std::pair<std::string, std::string>> ConfigToStrings(const TrainerConfig& config);

// Sets the field `name` from text. Throws InputError "<source>: field '<name>': value '<text>':
// <problem>" for an unknown name or a value that does not parse completely.
void SetConfigField(const std::string& source, const std::string& name, const std::string& text,
                    TrainerConfig* config);

// Splits "a,b,c" (empty pieces dropped, whitespace trimmed).
std::vector<std::string> SplitList(const std::string& text);

}  // namespace sb::rl
