#pragma once
// `skillbridge train-skill` as a function (cmd_train_skill.cc), so that `train --method
// ppo|trpo`, the flat baselines, runs the same code in the same process.
#include <cstdint>
#include <string>
#include <vector>

#include "cli/video_args.h"

namespace sb::cli {

struct TrainSkillArgs {
  std::string task;
  std::string algo = "trpo";
  int64_t steps = 0;  // 0 = the config's max_iters
  int workers = 2;
  uint64_t seed = 123;
  std::string run_dir;
  std::string config_file;
  bool resume = false;
  std::string init_from;  // warm start: a checkpoint whose policy the new run starts from
  std::string reward = "sparse";
  std::vector<std::string> sets;  // trainer or task.<key> overrides
  bool json = false;
  int checkpoint_every = 0;  // 0 = the config's save_every
  int max_iterations = -1;   // this invocation only (benchmarks); -1 = no limit
  bool quiet = false;
  VideoArgs video;
};

// Thrown on MPI ranks other than 0 when every rank stopped on the same error, which rank 0
// prints: main() exits 1 without printing it again.
struct SilentFailure {};

// Trains (or resumes) the run args describe; InputError for bad arguments or a run directory
// that holds another configuration. Under mpirun the run spans the ranks (docs/distributed.md).
void RunTrainSkill(const TrainSkillArgs& args);

}  // namespace sb::cli
