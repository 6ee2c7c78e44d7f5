// skillbridge robots: the robots under robots/, or any URDF file (--urdf), with their joints,
// masses, limits, base and the loader's warnings. A broken file is reported and the others are
// still listed.
#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "common/error.h"
#include "common/paths.h"
#include "physics/urdf_loader.h"

namespace sb::cli {
namespace {

std::vector<std::string> RobotFiles() {
  std::vector<std::string> files;
  const std::filesystem::path dir = RepoPath("robots");
  if (!std::filesystem::is_directory(dir))
    throw InputError(dir.string() + ": robots directory not found (set SKILLBRIDGE_ROOT)");
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
    if (entry.path().extension() == ".urdf") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

nlohmann::json Describe(const physics::RobotModel& m) {
  nlohmann::json robot = {{"name", m.name},
                          {"file", m.source_path},
                          {"nq", m.nq()},
                          {"nu", m.nu()},
                          {"total_mass_kg", m.TotalMass()},
                          {"fixed_base", m.fixed_base},
                          {"root_link", m.links.at(0).name},
                          {"self_collision", m.self_collision},
                          {"warnings", m.warnings}};
  for (const auto& link : m.links)
    robot["links"].push_back(
        {{"name", link.name},
         {"mass_kg", link.mass},
         {"inertia_diag", {link.inertia_diag.x(), link.inertia_diag.y(), link.inertia_diag.z()}},
         {"friction", link.surface.friction}});
  robot["joints"] = nlohmann::json::array();
  for (int d : m.dof_joints) {
    const auto& j = m.joints[d];
    nlohmann::json joint = {{"name", j.name},         {"type", physics::JointTypeName(j.type)},
                            {"limited", j.limited},   {"damping", j.damping},
                            {"armature", j.armature}, {"ref", j.ref}};
    if (j.limited) joint["range"] = {j.lower, j.upper};
    if (j.actuator)
      joint["actuator"] = {{"gear", j.actuator->gear},
                           {"ctrl_range", {j.actuator->ctrl_min, j.actuator->ctrl_max}}};
    robot["joints"].push_back(joint);
  }
  return robot;
}

void PrintTable(const physics::RobotModel& m) {
  std::cout << m.name << "  (" << m.source_path << ")\n"
            << "  nq " << m.nq() << ", nu " << m.nu() << ", total mass " << std::fixed
            << std::setprecision(4) << m.TotalMass() << " kg, "
            << (m.fixed_base ? "fixed base" : "floating base") << " (root link '"
            << m.links.at(0).name << "')"
            << (m.self_collision ? ", self-collision on" : ", self-collision off") << "\n";
  std::cout << "  joints (qpos order):\n";
  std::cout << "    " << std::left << std::setw(20) << "name" << std::setw(12) << "type"
            << std::setw(22) << "range" << std::setw(9) << "damping" << std::setw(10) << "armature"
            << "gear\n";
  for (int d : m.dof_joints) {
    const auto& j = m.joints[d];
    std::ostringstream range;
    if (j.limited)
      range << std::setprecision(4) << "[" << j.lower << ", " << j.upper << "]";
    else
      range << "unlimited";
    std::cout << "    " << std::setw(20) << j.name << std::setw(12)
              << physics::JointTypeName(j.type) << std::setw(22) << range.str() << std::setw(9)
              << std::setprecision(3) << j.damping << std::setw(10) << j.armature
              << (j.actuator ? std::to_string(static_cast<int>(j.actuator->gear)) : "-") << "\n";
  }
  std::cout << "  links with mass:\n";
  for (const auto& link : m.links)
    if (link.mass > 0)
      std::cout << "    " << std::setw(20) << link.name << std::setprecision(5) << link.mass
                << " kg  inertia " << link.inertia_diag.transpose() << "\n";
  std::cout << std::right;
  if (!m.warnings.empty()) {
    std::cout << "  warnings:\n";
    for (const auto& w : m.warnings) std::cout << "    " << w << "\n";
  }
}

void Print(const physics::RobotModel& m, bool json) {
  if (json)
    std::cout << Describe(m).dump() << "\n";
  else
    PrintTable(m);
}

struct RobotsArgs {
  bool json = false;
  std::string robot;
  std::string urdf;
  bool fixed_base = false;
  bool floating_base = false;
};

void RunRobots(const RobotsArgs& args) {
  physics::UrdfOptions options;
  if (args.fixed_base) options.fixed_base = true;
  if (args.floating_base) options.fixed_base = false;
  if (!args.urdf.empty()) {
    Print(physics::LoadUrdfFile(args.urdf, options), args.json);
    return;
  }
  const std::vector<std::string> files = RobotFiles();
  std::vector<std::string> broken;
  bool found = false;
  for (const auto& file : files) {
    std::optional<physics::RobotModel> m;
    try {
      m = physics::LoadUrdfFile(file, options);
    } catch (const InputError& e) {
      broken.push_back(e.what());
      if (args.json && args.robot.empty())
        std::cout << nlohmann::json{{"file", file}, {"error", e.what()}}.dump() << "\n";
      continue;
    }
    if (!args.robot.empty() && m->name != args.robot) continue;
    found = true;
    Print(*m, args.json);
  }
  for (const auto& error : broken) std::cerr << "robots: does not load: " << error << "\n";
  if (!args.robot.empty() && !found)
    throw InputError("robots: no robot named '" + args.robot + "' loads under " +
                     RepoPath("robots"));
  if (args.robot.empty() && !broken.empty())
    throw InputError("robots: " + std::to_string(broken.size()) + " of " +
                     std::to_string(files.size()) + " files under " + RepoPath("robots") +
                     " do not load (listed above)");
}

}  // namespace

void AddRobotsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "robots",
      "List the robots under robots/ (or inspect any URDF file) with their joints, masses, "
      "limits, base and warnings");
  auto args = std::make_shared<RobotsArgs>();
  cmd->add_flag("--json", args->json, "One JSON object per robot");
  auto* robot = cmd->add_option("--robot", args->robot, "Only this robot (e.g. walker2d)");
  cmd->add_option("--urdf", args->urdf, "Inspect this URDF file instead of robots/")
      ->check(CLI::ExistingFile)
      ->excludes(robot);
  auto* fixed = cmd->add_flag("--fixed-base", args->fixed_base,
                              "Weld the root link to the world, whatever the file says");
  cmd->add_flag("--floating-base", args->floating_base,
                "Let the root link float, whatever the file says")
      ->excludes(fixed);
  cmd->callback([args] { RunRobots(*args); });
}

}  // namespace sb::cli
