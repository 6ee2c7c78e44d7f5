#pragma once
// One line per HRL iteration, as CSV: run-wide columns, then per primitive p (named by its task)
// "<task>/<column>".
#include <cstdint>
#include <string>
#include <vector>

#include "hrl/transition_ppo.h"

namespace sb::hrl {

struct PrimitiveIterationStats {
  std::string name;
  int transitions = 0;          // transitions to this primitive in the iteration
  double success_rate = 0.0;    // share labelled success (NaN if none)
  double mean_length = 0.0;     // env steps per transition (NaN if none)
  double mean_reward = 0.0;     // sum of the transition rewards per transition (NaN if none)
  double predictor_loss = 0.0;  // mean equation-1 loss over the update's steps (NaN if none)
  double mean_p_success = 0.0;  // mean raw f on the success rows of those steps (NaN if none)
  double mean_p_failure = 0.0;  // mean raw f on the failure rows (NaN if none)
  int64_t success_buffer = 0, failure_buffer = 0, initiation_set = 0;  // rows
  TransitionUpdateStats update;
};

struct HrlIterationStats {
  int iteration = 0;
  int64_t env_steps = 0;
  double wall_s = 0.0;
  double steps_per_s = 0.0;
  int episodes = 0;
  double mean_successes = 0.0;  // success count per episode (NaN if none)
  double std_successes = 0.0;
  double mean_return = 0.0;
  double mean_length = 0.0;
  int physics_diverged = 0;
  double lrmult = 1.0;
  double comm_s = 0.0;  // seconds spent exchanging with the other ranks (0 in one process)
  // wall seconds of this iteration's rollout and of its updates (not in the CSV: they vary
  // from run to run; `train --json` sums them, scripts/bench_method.sh reads them)
  double collect_s = 0.0, update_s = 0.0;
  std::vector<PrimitiveIterationStats> primitives;
};

std::string HrlCsvHeader(const std::vector<std::string>& primitive_names);
std::string HrlCsvLine(const HrlIterationStats& s);
// A one-line human summary for the terminal.
std::string HrlSummaryLine(const HrlIterationStats& s);

}  // namespace sb::hrl
