#pragma once
// The arguments that `train` and `train-skill` share (one training run into a run directory), and
// the options that set them, added once for both commands.
#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/video_args.h"

namespace sb::cli {

struct RunArgs {
  std::string task;
  int64_t steps = 0;  // 0 = the config's max_iters
  int workers = 2;    // rollout threads (per rank under mpirun)
  uint64_t seed = 123;
  std::string run_dir;
  bool resume = false;
  std::vector<std::string> sets;  // the command's config overrides
  int checkpoint_every = 0;       // 0 = the config's save_every
  int max_iterations = -1;        // this invocation only (benchmarks); -1 = no limit
  bool quiet = false;
  bool json = false;
  VideoArgs video;
};

// --steps, --workers, --seed and --run, with the command's help for the first two.
inline void AddRunOptions(CLI::App* cmd, RunArgs* args, const std::string& steps_what,
                          const std::string& workers_what) {
  cmd->add_option("--steps", args->steps, steps_what)->capture_default_str();
  cmd->add_option("--workers", args->workers, workers_what)
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", args->seed, "Run seed")->capture_default_str();
  cmd->add_option("--run", args->run_dir, "Run directory (created)")->required();
}

// --checkpoint-every (`save_every`: the config's default, for the help), --max-iterations and
// --quiet.
inline void AddIterationOptions(CLI::App* cmd, RunArgs* args, int save_every) {
  cmd->add_option("--checkpoint-every", args->checkpoint_every,
                  "Iterations between checkpoints (0: the config's save_every, " +
                      std::to_string(save_every) + ")")
      ->capture_default_str();
  cmd->add_option("--max-iterations", args->max_iterations,
                  "Run at most this many iterations in this call (-1: no limit)")
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "No progress lines on stderr");
}

}  // namespace sb::cli
