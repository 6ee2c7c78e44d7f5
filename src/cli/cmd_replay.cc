// skillbridge replay: steps a task with actions read from a CSV file and writes the trajectory,
// one row per step: step,time,qpos0..,qvel0..,reward,<each reward term>,success,terminated,
// truncated. time = step * dt (s since the reset). Output is written atomically.
#include <charconv>
#include <cmath>
#include <iostream>
#include <sstream>

#include "cli/commands.h"
#include "common/atomic_file.h"
#include "common/error.h"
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

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> SplitCommas(std::string_view line) {
  std::vector<std::string_view> out;
  size_t pos = 0;
  while (true) {
    const size_t comma = line.find(',', pos);
    out.push_back(Trim(
        line.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos)));
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  return out;
}

bool ParseDouble(std::string_view s, double* v) {
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), *v);
  return ec == std::errc() && ptr == s.data() + s.size();
}

// Rows of exactly `dim` finite numbers; blank lines and '#' comments are skipped, and a first
// row whose first field is not a number is taken as a header.
std::vector<Eigen::VectorXd> ReadActions(const std::string& path, int dim) {
  const std::string text = ReadFile(path);
  std::vector<Eigen::VectorXd> rows;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  bool first = true;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string_view trimmed = Trim(line);
    if (trimmed.empty() || trimmed.front() == '#') continue;
    const auto fields = SplitCommas(trimmed);
    double probe = 0.0;
    if (first && !ParseDouble(fields[0], &probe)) {
      first = false;
      continue;  // a header
    }
    first = false;
    const std::string where = path + ":" + std::to_string(line_no);
    if (static_cast<int>(fields.size()) != dim)
      throw InputError(where + ": expected " + std::to_string(dim) + " action values, got " +
                       std::to_string(fields.size()));
    Eigen::VectorXd a(dim);
    for (int c = 0; c < dim; ++c) {
      const std::string col =
          where + ": column " + std::to_string(c + 1) + ": value '" + std::string(fields[c]) + "'";
      if (!ParseDouble(fields[c], &a[c])) throw InputError(col + ": not a number");
      if (!std::isfinite(a[c])) throw InputError(col + ": not finite");
    }
    rows.push_back(a);
  }
  if (rows.empty()) throw InputError(path + ": no action rows");
  return rows;
}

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
  const std::vector<Eigen::VectorXd> actions = ReadActions(args.actions, spec.act_dim);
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
