// skillbridge robots: every robot under robots/ with its joints, masses and limits.
#include <filesystem>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "common/error.h"
#include "common/paths.h"
#include "physics/urdf_loader.h"

namespace sb::cli {
namespace {

const char* JointTypeName(physics::JointType t) {
  switch (t) {
    case physics::JointType::kFixed:
      return "fixed";
    case physics::JointType::kRevolute:
      return "revolute";
    case physics::JointType::kContinuous:
      return "continuous";
    case physics::JointType::kPrismatic:
      return "prismatic";
  }
  return "?";
}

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
                          {"self_collision", m.self_collision}};
  for (const auto& link : m.links)
    robot["links"].push_back(
        {{"name", link.name},
         {"mass_kg", link.mass},
         {"inertia_diag", {link.inertia_diag.x(), link.inertia_diag.y(), link.inertia_diag.z()}},
         {"friction", link.surface.friction}});
  for (int d : m.dof_joints) {
    const auto& j = m.joints[d];
    nlohmann::json joint = {{"name", j.name},         {"type", JointTypeName(j.type)},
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
            << (m.fixed_base ? "fixed base" : "floating base")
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
    std::cout << "    " << std::setw(20) << j.name << std::setw(12) << JointTypeName(j.type)
              << std::setw(22) << range.str() << std::setw(9) << std::setprecision(3) << j.damping
              << std::setw(10) << j.armature
              << (j.actuator ? std::to_string(static_cast<int>(j.actuator->gear)) : "-") << "\n";
  }
  std::cout << "  links with mass:\n";
  for (const auto& link : m.links)
    if (link.mass > 0)
      std::cout << "    " << std::setw(20) << link.name << std::setprecision(5) << link.mass
                << " kg  inertia " << link.inertia_diag.transpose() << "\n";
  std::cout << std::right;
}

}  // namespace

void AddRobotsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "robots", "List the robots under robots/ with their joints, masses and limits");
  auto json = std::make_shared<bool>(false);
  auto name = std::make_shared<std::string>();
  cmd->add_flag("--json", *json, "One JSON object per robot");
  cmd->add_option("--robot", *name, "Only this robot (e.g. walker2d)");
  cmd->callback([json, name] {
    bool found = false;
    for (const auto& file : RobotFiles()) {
      const physics::RobotModel m = physics::LoadUrdfFile(file);
      if (!name->empty() && m.name != *name) continue;
      found = true;
      if (*json)
        std::cout << Describe(m).dump() << "\n";
      else
        PrintTable(m);
    }
    if (!found)
      throw InputError("robots: no robot named '" + *name + "' under " + RepoPath("robots"));
  });
}

}  // namespace sb::cli
