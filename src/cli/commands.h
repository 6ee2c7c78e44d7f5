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

}  // namespace sb::cli
