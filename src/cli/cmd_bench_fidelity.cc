// skillbridge bench fidelity: per robot and torque pattern, how far our Bullet joints part from
// MuJoCo 2.2.2 on the reference scene files over the first env steps (src/fidelity), as a table
// or as JSON lines (--json).
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "fidelity/fidelity.h"

namespace sb::cli {
namespace {

struct BenchFidelityArgs {
  std::string robot = "all";  // walker, jaco or all
  int steps = 10;             // env steps per pattern
  std::string mjcf_dir;       // default: fidelity::ReferenceMjcfDir()
  bool json = false;
};

void RunBenchFidelity(const BenchFidelityArgs& args) {
  const std::string dir = args.mjcf_dir.empty() ? fidelity::ReferenceMjcfDir() : args.mjcf_dir;
  std::vector<fidelity::Robot> robots;
  if (args.robot != "jaco") robots.push_back(fidelity::Robot::kWalker);
  if (args.robot != "walker") robots.push_back(fidelity::Robot::kJaco);
  if (!args.json)
    std::cout << "bench fidelity: joint RMS against MuJoCo 2.2.2 on the reference scenes, "
              << args.steps << " env steps from the default pose\n"
              << std::left << std::setw(8) << "robot" << std::setw(15) << "pattern" << std::right
              << std::setw(10) << "rms" << std::setw(10) << "max"
              << "  " << std::left << std::setw(21) << "worst joint" << std::right << std::setw(10)
              << "its rms" << std::setw(12) << "mj limit+" << std::setw(12) << "bt limit+"
              << "\n";
  for (const fidelity::Robot robot : robots) {
    fidelity::Comparison both(robot, dir);
    for (const fidelity::TorquePattern& p : fidelity::StandardPatterns(robot, args.steps)) {
      const fidelity::PatternResult r = both.Run(p);
      const std::string& worst = r.joint_names[r.worst_joint];
      if (args.json) {
        nlohmann::json j = {{"robot", r.robot},
                            {"pattern", r.pattern},
                            {"env_steps", r.env_steps},
                            {"rms", r.rms},
                            {"max_abs", r.max_abs},
                            {"worst_joint", worst},
                            {"worst_joint_rms", r.joint_rms[r.worst_joint]},
                            {"mujoco_limit_overshoot", r.mujoco_limit_overshoot},
                            {"bullet_limit_overshoot", r.bullet_limit_overshoot}};
        nlohmann::json per_joint = nlohmann::json::object();
        for (size_t k = 0; k < r.joint_names.size(); ++k)
          per_joint[r.joint_names[k]] = r.joint_rms[k];
        j["joint_rms"] = per_joint;
        std::cout << j.dump() << "\n";
      } else {
        std::cout << std::left << std::setw(8) << r.robot << std::setw(15) << r.pattern
                  << std::right << std::fixed << std::setprecision(4) << std::setw(10) << r.rms
                  << std::setw(10) << r.max_abs << "  " << std::left << std::setw(21) << worst
                  << std::right << std::setw(10) << r.joint_rms[r.worst_joint] << std::setw(12)
                  << r.mujoco_limit_overshoot << std::setw(12) << r.bullet_limit_overshoot << "\n";
      }
    }
  }
}

}  // namespace

void AddBenchFidelityCommand(CLI::App& bench) {
  auto args = std::make_shared<BenchFidelityArgs>();
  auto* cmd = bench.add_subcommand(
      "fidelity", "Joint trajectories against MuJoCo 2.2.2 on the reference scenes, per pattern");
  cmd->add_option("--robot", args->robot, "walker, jaco or all")
      ->check(CLI::IsMember({"walker", "jaco", "all"}))
      ->capture_default_str();
  cmd->add_option("--steps", args->steps, "Env steps per pattern")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--mjcf-dir", args->mjcf_dir,
                  "Directory of the reference MJCF files (default: $SKILLBRIDGE_REFERENCE_MJCF, "
                  "else ../shared/reference/mjcf next to the repository)");
  cmd->add_flag("--json", args->json, "One JSON object per robot and pattern");
  cmd->callback([args] { RunBenchFidelity(*args); });
}

}  // namespace sb::cli
