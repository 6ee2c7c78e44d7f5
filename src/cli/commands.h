#pragma once
// Each subcommand lives in its own cmd_<name>.cc and adds itself to the app through one of these
// functions; main.cc calls them in the order they appear in --help.
#include <CLI/CLI.hpp>

namespace sb::cli {

void AddRobotsCommand(CLI::App& app);
void AddBenchCommand(CLI::App& app);

}  // namespace sb::cli
