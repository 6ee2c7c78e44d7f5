// skillbridge: one executable, one subcommand per job. Only main() catches exceptions: it prints
// the message and exits non-zero.
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "build_info.h"
#include "cli/commands.h"
#include "cli/train_skill.h"

int main(int argc, char** argv) {
  CLI::App app{"skillbridge: composing robot skills with learned transition policies, on Bullet"};
  app.set_version_flag("--version", std::string("skillbridge ") + sb::kVersion + " (" +
                                        sb::kBuildFlavor + " build)");
  app.require_subcommand(1);
  sb::cli::AddRobotsCommand(app);
  sb::cli::AddBenchCommand(app);
  sb::cli::AddTasksCommand(app);
  sb::cli::AddRolloutCommand(app);
  sb::cli::AddReplayCommand(app);
  sb::cli::AddRenderCommand(app);
  sb::cli::AddTrainSkillCommand(app);
  sb::cli::AddEvalCommand(app);
  sb::cli::AddCollectCommand(app);
  sb::cli::AddBcCommand(app);
  sb::cli::AddTrainCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const sb::cli::SilentFailure&) {
    return 1;  // another MPI rank has reported the error
  } catch (const std::exception& e) {
    std::cerr << "skillbridge: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
