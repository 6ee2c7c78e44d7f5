// skillbridge replay: steps a task with actions read from a CSV file and writes the trajectory,
// one row per step: step,time,qpos0..,qvel0..,reward,<each reward term>,success,terminated,
// truncated. time = step * dt (s since the reset). Output is written atomically.
#include <charconv>
#include <iostream>
#include <sstream>

#include "app/action_csv.h"
#include "cli/commands.h"
#include "common/atomic_file.h"
#include "tasks/registry.h"
#include "tasks/task_options.h"

namespace sb::cli {
namespace {

struct ReplayArgs {
  std::string task;
  uint64_t seed = 0;
  std::string actions;
  std::string out;
  std::string reward = "sparse";
  std::vector<std::string> sets;
  bool no_noise = false;
};

std::string Num(double v) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, ptr);
}

void RunReplay(const ReplayArgs& args) {
  auto env =
      tasks::MakeTask(args.task, tasks::MakeTaskOptions(args.reward, args.sets, args.no_noise));
  const auto& task = dynamic_cast<const tasks::SimulatedTask&>(*env);
  const env::EnvSpec& spec = env->spec();
  const std::vector<Eigen::VectorXd> actions = app::ReadActionCsv(args.actions, spec.act_dim);
  CheckWritable(args.out);

  const auto& sim = task.simulation();
  std::ostringstream csv;
  csv << "step,time";
  for (int i = 0; i < sim.nq(); ++i) csv << ",qpos" << i;
  for (int i = 0; i < sim.nv(); ++i) csv << ",qvel" << i;
  csv << ",reward";
  for (const auto& name : task.RewardTermNames()) csv << "," << name;
  csv << ",success,terminated,truncated\n";

  env->Reset(args.seed);
  size_t used = 0;
  int successes = 0;
  double ret = 0.0;
  std::string end = "actions exhausted";
  for (const Eigen::VectorXd& a : actions) {
    const env::StepResult r = env->Step(a);
    ++used;
    csv << env->elapsed_steps() << "," << Num(env->elapsed_steps() * spec.dt);
    for (int i = 0; i < sim.nq(); ++i) csv << "," << Num(sim.qpos()[i]);
    for (int i = 0; i < sim.nv(); ++i) csv << "," << Num(sim.qvel()[i]);
    csv << "," << Num(r.reward);
    for (const auto& [name, value] : r.info.reward_terms) csv << "," << Num(value);
    csv << "," << int(r.info.success) << "," << int(r.terminated) << "," << int(r.truncated)
        << "\n";
    ret += r.reward;
    successes += r.info.success;
    if (r.terminated || r.truncated) {
      end = r.info.physics_diverged ? "physics diverged"
                                    : (r.terminated ? "terminated" : "truncated");
      break;
    }
  }
  WriteFileAtomic(args.out, csv.str());
  std::cout << "replay: " << spec.task << " seed " << args.seed
            << (args.no_noise ? " (no noise)" : "") << ": " << used << " steps, return " << Num(ret)
            << ", success count " << successes << ", " << end << "; wrote " << args.out << "\n";
  if (used < actions.size())
    std::cerr << "skillbridge: note: the episode ended after " << used << " of " << actions.size()
              << " actions; the rest were not used\n";
}

}  // namespace

void AddReplayCommand(CLI::App& app) {
  auto args = std::make_shared<ReplayArgs>();
  auto* cmd = app.add_subcommand(
      "replay", "Step a task with actions from a CSV file; write the trajectory CSV");
  cmd->add_option("--task", args->task, "Task name (see `skillbridge tasks`)")->required();
  cmd->add_option("--seed", args->seed, "Episode seed")->capture_default_str();
  cmd->add_option("--actions", args->actions,
                  "CSV, one row of act_dim numbers per step (optional header)")
      ->required();
  cmd->add_option("--out", args->out, "Trajectory CSV to write")->required();
  cmd->add_option("--reward", args->reward, "Complex tasks: sparse | dense")->capture_default_str();
  cmd->add_option("--set", args->sets, "Config override key=value[,key=value] (repeatable)");
  cmd->add_flag("--no-noise", args->no_noise,
                "Start from the model's default pose: no noise, no random pre-steps or forces");
  cmd->callback([args] { RunReplay(*args); });
}

}  // namespace sb::cli
