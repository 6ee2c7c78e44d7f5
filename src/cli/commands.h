#pragma once
// Each subcommand lives in its own cmd_<name>.cc and adds itself to the app through one of these
// functions; main.cc calls them in the order they appear in --help.
#include <CLI/CLI.hpp>

namespace sb::cli {

void AddRobotsCommand(CLI::App& app);
void AddBenchCommand(CLI::App& app);
void AddTasksCommand(CLI::App& app);
void AddRolloutCommand(CLI::App& app);
void AddReplayCommand(CLI::App& app);
// `bench env`, added by AddBenchCommand to its `bench` subcommand (cmd_bench_env.cc).
void AddBenchEnvCommand(CLI::App& bench);
void AddRenderCommand(CLI::App& app);
// `bench render` (cmd_bench_render.cc), added by AddBenchCommand.
void AddBenchRenderCommand(CLI::App& bench);
// `bench fidelity` (cmd_bench_fidelity.cc), added by AddBenchCommand.
void AddBenchFidelityCommand(CLI::App& bench);
// Skill training, evaluation and initiation sets (cmd_train_skill.cc, cmd_eval.cc, cmd_collect.cc).
void AddTrainSkillCommand(CLI::App& app);
void AddEvalCommand(CLI::App& app);
void AddCollectCommand(CLI::App& app);
// Behaviour cloning from a scripted controller, the start of a warm-started run (cmd_bc.cc).
void AddBcCommand(CLI::App& app);
// Transition policies and the baselines on complex tasks (cmd_train.cc).
void AddTrainCommand(CLI::App& app);

}  // namespace sb::cli
