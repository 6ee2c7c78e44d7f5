// skillbridge eval: N fresh episodes with the policy of a run directory (or a skill directory of
// robots/<robot>/skills): success rate, return and length (mean and std), and for Walker2d the
// mean forward speed. A run of another kind (its config.toml `kind`) is handed to that trainer's
// evaluator at the marked dispatch point.
//
// --reference-task drops the run's own task.* settings (a curriculum's reset, say) and --set
// task.KEY=VALUE adds settings after them, so one policy can be measured on other resets without
// copying its run directory (docs/learning_results.md: the catch by kind of throw). For an hrl
// run, --skills DIR plays its transition policies between the primitives of another library,
// so one retrained skill can be measured under them without training them again.
//
// Episodes follow rl::Evaluate's protocol: reset seeds and action noise come from
// Rng(MixSeed(seed, 0)); actions are sampled unless --deterministic (algorithms.md 6.1).
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "app/trained_run_driver.h"
#include "cli/commands.h"
#include "cli/eval_hrl.h"
#include "common/error.h"
#include "common/rng.h"
#include "env/config_parse.h"
#include "hrl/skill_library.h"
#include "rl/trainer.h"
#include "tasks/registry.h"
#include "tasks/task_options.h"

namespace sb::cli {
namespace {

struct EvalArgs {
  std::string run_dir;
  std::string checkpoint;  // empty = run_dir/latest.sbck
  int episodes = 50;
  bool deterministic = false;
  uint64_t seed = 1;
  bool json = false;
  bool reference_task = false;    // drop the run's task.* settings
  std::vector<std::string> sets;  // task.KEY=VALUE lists, applied after the run's settings
  std::string skills_dir;         // hrl runs: a skill library other than the run's
};

// The task settings the episodes run under: the run's (unless reference_task), then --set's.
std::vector<env::ConfigOverride> EvalTaskOverrides(const EvalArgs& args,
                                                   const hrl::RunConfig& config) {
  std::vector<env::ConfigOverride> out;
  if (!args.reference_task) out = config.task_overrides;
  for (const auto& s : args.sets)
    for (const env::ConfigOverride& given : env::ParseConfigList(s, "--set")) {
      const std::optional<env::ConfigOverride> task_item = hrl::TaskOverrideOf(given);
      if (!task_item)
        throw InputError(env::OverrideLocation(given) + ": key '" + given.key +
                         "': eval changes only the task's settings (task.KEY=VALUE); the "
                         "policy's training settings are fixed by its checkpoint");
      const env::ConfigOverride& item = *task_item;
      // one entry per key, so the settings line reads as what the episodes ran under
      auto same = std::find_if(out.begin(), out.end(),
                               [&](const env::ConfigOverride& o) { return o.key == item.key; });
      if (same != out.end())
        *same = item;
      else
        out.push_back(item);
    }
  return out;
}

struct MeanStd {
  double mean = 0.0, std = 0.0;
};

MeanStd MeanStdOf(const std::vector<double>& x) {
  MeanStd out;
  if (x.empty()) return {NAN, NAN};
  for (double v : x) out.mean += v;
  out.mean /= x.size();
  for (double v : x) out.std += (v - out.mean) * (v - out.mean);
  out.std = std::sqrt(out.std / x.size());
  return out;
}

void EvaluateSkillRun(const EvalArgs& args) {
  hrl::RunConfig config = hrl::ReadRunConfig(args.run_dir);
  config.task_overrides = EvalTaskOverrides(args, config);
  auto env = tasks::MakeTask(config.task, app::SkillRunOptions(config));
  const env::EnvSpec& spec = env->spec();
  const std::string checkpoint =
      args.checkpoint.empty() ? args.run_dir + "/" + hrl::kLatestCheckpointFile : args.checkpoint;
  const rl::ActorCritic policy = rl::Trainer::LoadPolicy(checkpoint, spec);
  // Walker2d: qpos[0] is the torso's x (m), for the mean forward speed
  const auto* sim_task = dynamic_cast<const tasks::SimulatedTask*>(env.get());
  const bool has_x = spec.robot == "walker2d" && sim_task != nullptr;

  Rng rng(MixSeed(args.seed, 0));
  rl::ActorCritic::ActWorkspace ws;
  Eigen::VectorXd action(policy.act_dim());
  std::vector<double> returns, lengths, successes, speeds;
  int successful = 0, diverged = 0;
  for (int e = 0; e < args.episodes; ++e) {
    Eigen::VectorXd obs = env->Reset(rng.NextU64());
    const double x0 = has_x ? sim_task->simulation().qpos()[0] : 0.0;
    double ret = 0.0;
    int length = 0, count = 0;
    while (true) {
      policy.Act(obs, args.deterministic, &rng, &ws, action);
      env::StepResult r = env->Step(action);
      ret += r.reward;
      ++length;
      count += r.info.success ? 1 : 0;
      diverged += r.info.physics_diverged ? 1 : 0;
      if (r.terminated || r.truncated) break;
      obs = std::move(r.obs);
    }
    if (has_x) speeds.push_back((sim_task->simulation().qpos()[0] - x0) / (length * spec.dt));
    returns.push_back(ret);
    lengths.push_back(length);
    successes.push_back(count);
    successful += count > 0 ? 1 : 0;
  }
  const MeanStd ret = MeanStdOf(returns), len = MeanStdOf(lengths), succ = MeanStdOf(successes),
                speed = MeanStdOf(speeds);
  const double rate = static_cast<double>(successful) / args.episodes;
  if (args.json) {
    nlohmann::json j{
        {"task", spec.task},         {"checkpoint", checkpoint},
        {"episodes", args.episodes}, {"deterministic", args.deterministic},
        {"seed", args.seed},         {"task_settings", hrl::OverridesText(config.task_overrides)},
        {"success_rate", rate},      {"mean_successes", succ.mean},
        {"std_successes", succ.std}, {"mean_return", ret.mean},
        {"std_return", ret.std},     {"mean_length", len.mean},
        {"std_length", len.std},     {"physics_diverged_steps", diverged}};
    if (has_x) {
      j["mean_forward_speed"] = speed.mean;
      j["std_forward_speed"] = speed.std;
    }
    std::cout << j.dump() << "\n";
    return;
  }
  std::cout << "eval: task " << spec.task << " v" << spec.version << ", " << checkpoint << ", "
            << args.episodes << " episodes, " << (args.deterministic ? "mean" : "sampled")
            << " actions, seed " << args.seed << "\n"
            << "  task settings     "
            << (config.task_overrides.empty() ? "the reference's"
                                              : hrl::OverridesText(config.task_overrides))
            << "\n"
            << std::fixed << std::setprecision(3) << "  success rate      " << rate << "  ("
            << successful << "/" << args.episodes << " episodes with a success; mean count "
            << succ.mean << " +- " << succ.std << ")\n"
            << "  return            " << ret.mean << " +- " << ret.std << "\n"
            << std::setprecision(1) << "  length            " << len.mean << " +- " << len.std
            << "\n";
  if (has_x)
    std::cout << std::setprecision(3) << "  forward speed     " << speed.mean << " +- " << speed.std
              << " m/s (x displacement / episode time)\n";
  if (diverged > 0) std::cout << "  physics diverged  " << diverged << " steps\n";
}

void RunEval(const EvalArgs& args) {
  const std::string kind = hrl::ReadRunKind(args.run_dir);
  if (kind == hrl::kSkillKind) {
    if (!args.skills_dir.empty())
      throw InputError(args.run_dir + "/" + hrl::kRunConfigFile +
                       ": key 'kind': value 'skill': --skills applies to hrl runs only (a skill "
                       "run is one policy; evaluate the other skill's directory instead)");
    return EvaluateSkillRun(args);
  }
  // dispatch point: one line per other run kind (config.toml `kind`)
  if (kind == kHrlKind) {
    if (args.reference_task || !args.sets.empty())
      throw InputError(args.run_dir + "/" + hrl::kRunConfigFile +
                       ": key 'kind': value 'hrl': --set and --reference-task apply to skill "
                       "runs only (an hrl run's task has no curriculum settings)");
    return EvaluateHrlRun({args.run_dir, args.checkpoint, args.episodes, args.seed, args.json,
                           args.deterministic, args.skills_dir});
  }
  throw InputError(args.run_dir + "/" + hrl::kRunConfigFile + ": key 'kind': value '" + kind +
                   "': no evaluator for this kind of run (known: skill, hrl)");
}

}  // namespace

void AddEvalCommand(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  auto* cmd = app.add_subcommand("eval", "Evaluate the policy of a run or skill directory");
  cmd->add_option("--run", args->run_dir, "Run directory (config.toml + latest.sbck)")->required();
  cmd->add_option("--checkpoint", args->checkpoint, "A checkpoint other than DIR/latest.sbck");
  cmd->add_option("--episodes", args->episodes, "Fresh episodes")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--deterministic", args->deterministic, "Act with the Gaussian mean");
  cmd->add_option("--seed", args->seed, "Evaluation seed")->capture_default_str();
  cmd->add_flag("--json", args->json, "One JSON object on stdout");
  cmd->add_flag("--reference-task", args->reference_task,
                "Drop the run's task.* settings: episodes on the task's reference settings");
  cmd->add_option("--set", args->sets,
                  "task.KEY=VALUE[,...] after the run's settings (repeatable)");
  cmd->add_option("--skills", args->skills_dir,
                  "hrl runs: primitives from this skill library instead of the run's (e.g. one "
                  "retrained skill under the trained transition policies)");
  cmd->callback([args] { RunEval(*args); });
}

}  // namespace sb::cli
