// skillbridge tasks: every registered task with its robot, observation groups, action size,
// episode limit and primitives (a table, or --json); --describe T lists T's config fields.
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "tasks/registry.h"

namespace sb::cli {
namespace {

struct TasksArgs {
  bool json = false;
  std::string describe;
};

std::string GroupsText(const env::EnvSpec& spec) {
  std::ostringstream out;
  for (size_t i = 0; i < spec.obs_groups.size(); ++i)
    out << (i ? ", " : "") << spec.obs_groups[i].name << " " << spec.obs_groups[i].size;
  return out.str();
}

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out.empty() ? "-" : out;
}

void Describe(const std::string& name, bool json) {
  const tasks::TaskEntry& entry = tasks::FindTask(name);
  const auto env = entry.make({});
  const auto& task = dynamic_cast<const tasks::SimulatedTask&>(*env);
  const auto fields = task.DescribeConfig();
  if (json) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& f : fields) j.push_back({{"key", f.name}, {"value", f.value}, {"doc", f.doc}});
    std::cout << nlohmann::json{{"task", name},
                                {"config", j},
                                {"reward_terms", task.RewardTermNames()}}
                     .dump(2)
              << "\n";
    return;
  }
  std::cout << name << " (version " << entry.version << ") config, as --set key=value:\n";
  for (const auto& f : fields)
    std::cout << "  " << std::left << std::setw(26) << f.name << std::setw(10) << f.value << f.doc
              << "\n";
  std::cout << "reward terms (sparse default for complex tasks): " << Join(task.RewardTermNames())
            << "\n";
  if (entry.complex) {
    tasks::TaskOptions dense;
    dense.dense_reward = true;
    const auto denv = entry.make(dense);
    std::cout << "reward terms with --reward dense: "
              << Join(dynamic_cast<const tasks::SimulatedTask&>(*denv).RewardTermNames()) << "\n";
  }
}

void RunTasks(const TasksArgs& args) {
  if (!args.describe.empty()) return Describe(args.describe, args.json);
  if (args.json) {
    nlohmann::json all = nlohmann::json::array();
    for (const auto& e : tasks::TaskTable()) {
      const env::EnvSpec spec = e.spec({});
      nlohmann::json groups = nlohmann::json::array();
      for (const auto& g : spec.obs_groups)
        groups.push_back({{"name", g.name}, {"start", g.start}, {"size", g.size}});
      all.push_back({{"name", e.name},
                     {"version", e.version},
                     {"robot", e.robot},
                     {"tags", e.tags},
                     {"complex", e.complex},
                     {"obs_dim", spec.obs_dim},
                     {"obs_groups", groups},
                     {"act_dim", spec.act_dim},
                     {"act_low", spec.act_low},
                     {"act_high", spec.act_high},
                     {"max_episode_steps", spec.max_episode_steps},
                     {"dt", spec.dt},
                     {"primitives", spec.primitives}});
    }
    std::cout << all.dump(2) << "\n";
    return;
  }
  std::cout << std::left << std::setw(24) << "task" << std::setw(4) << "v" << std::setw(10)
            << "robot" << std::setw(10) << "kind" << std::setw(30) << "observation" << std::setw(5)
            << "act" << std::setw(7) << "limit"
            << "primitives\n";
  for (const auto& e : tasks::TaskTable()) {
    const env::EnvSpec spec = e.spec({});
    std::cout << std::left << std::setw(24) << e.name << std::setw(4) << e.version << std::setw(10)
              << e.robot << std::setw(10) << (e.complex ? "complex" : "primitive") << std::setw(30)
              << (std::to_string(spec.obs_dim) + " (" + GroupsText(spec) + ")") << std::setw(5)
              << spec.act_dim << std::setw(7) << spec.max_episode_steps << Join(spec.primitives)
              << "\n";
  }
  std::cout << "(env step = 4 substeps of 0.002 s; `skillbridge tasks --describe <task>` lists its "
               "config)\n";
}

}  // namespace

void AddTasksCommand(CLI::App& app) {
  auto args = std::make_shared<TasksArgs>();
  auto* cmd = app.add_subcommand("tasks", "List the registered tasks and their specs");
  cmd->add_flag("--json", args->json, "JSON instead of a table");
  cmd->add_option("--describe", args->describe, "Print one task's config fields and reward terms");
  cmd->callback([args] { RunTasks(*args); });
}

}  // namespace sb::cli
