#pragma once
// `skillbridge train-skill` as a function (cmd_train_skill.cc), so that `train --method
// ppo|trpo`, the flat baselines, runs the same code in the same process.
#include <optional>
#include <string>

#include "cli/run_args.h"

namespace sb::cli {

struct TrainSkillArgs : RunArgs {
  std::string algo = "trpo";
  std::string config_file;
  std::string init_from;  // warm start: a checkpoint whose policy the new run starts from
  std::optional<double> init_logstd;  // and every log sigma of that policy set to this
  std::string reward = "sparse";
};

// Thrown on MPI ranks other than 0 when every rank stopped on the same error, which rank 0
// prints: main() exits 1 without printing it again.
struct SilentFailure {};

// Trains (or resumes) the run args describe; InputError for bad arguments or a run directory
// that holds another configuration. Under mpirun the run spans the ranks (docs/distributed.md).
void RunTrainSkill(const TrainSkillArgs& args);

}  // namespace sb::cli
