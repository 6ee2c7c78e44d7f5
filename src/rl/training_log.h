#pragma once
// One line per iteration of a training run, as CSV. The first ten columns are fixed (the CLI
// and plots read them by name); the rest follow CleanRL's losses/* names.
#include <cstdint>
#include <string>

#include "rl/training_batch.h"

namespace sb::rl {

struct IterationStats {
  int iteration = 0;            // iterations completed, this one included
  int64_t env_steps = 0;        // total env steps so far (all workers)
  double wall_s = 0.0;          // training wall time so far (resumed runs continue the count)
  double steps_per_s = 0.0;     // this iteration's env steps / its wall time
  int episodes = 0;             // episodes that ended in this iteration
  double mean_return = 0.0;     // over those episodes (NaN if none)
  double mean_length = 0.0;     // (NaN if none)
  double success_rate = 0.0;    // share of those episodes with >= 1 success step (NaN if none)
  double mean_successes = 0.0;  // mean success count per episode (NaN if none)
  double lrmult = 1.0;
  int physics_diverged = 0;  // steps whose env reported a physics blow-up
  double iteration_s = 0.0;  // this iteration's wall time (not in the CSV: wall_s sums them)
  double collect_s = 0.0;    // the part of it spent collecting rollouts (not in the CSV)
  double comm_s = 0.0;       // the part spent gathering other ranks' batches (not in the CSV)
  UpdateStats update;
};

// iteration,env_steps,wall_s,steps_per_s,mean_return,mean_length,success_rate,kl,entropy,
// value_loss,policy_loss,clipfrac,explained_variance,episodes,mean_successes,lrmult,
// physics_diverged,step_accepted
std::string CsvHeader();
std::string CsvLine(const IterationStats& s);

}  // namespace sb::rl
