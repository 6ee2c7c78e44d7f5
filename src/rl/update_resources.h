#pragma once
// What a Trainer keeps for its updates from one iteration to the next: a pool of W threads
// (the caller's included; two at W = 1 on a machine with two cores) for the data-parallel
// parts of an iteration (the rollouts, GAE and batch assembly per worker, the update's chunked
// passes), and the buffers of those passes, so that the update allocates its large buffers once.
#include <memory>
#include <vector>

#include "rl/parallel_for.h"
#include "rl/ppo.h"
#include "rl/trpo.h"

namespace sb::rl {

struct UpdateResources {
  std::unique_ptr<WorkerPool> pool;   // null for a single thread
  std::vector<Mlp::Workspace> batch;  // MakeTrainingBatch's, one per worker
  TrpoWorkspace trpo;
  PpoUpdateWorkspace ppo;
};

}  // namespace sb::rl
