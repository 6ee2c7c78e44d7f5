// skillbridge rollout: runs a fixed policy (zero or uniform random actions) for N episodes and
// prints each episode's return, length and success count, then a summary.
#include <iomanip>
#include <iostream>

#include "cli/commands.h"
#include "common/rng.h"
#include "tasks/registry.h"
#include "tasks/task_options.h"

namespace sb::cli {
namespace {

struct RolloutArgs {
  std::string task;
  std::string policy = "zero";
  int episodes = 1;
  uint64_t seed = 0;
  std::string reward = "sparse";
  std::vector<std::string> sets;
  bool no_noise = false;
};

void RunRollout(const RolloutArgs& args) {
  if (args.policy != "zero" && args.policy != "random")
    throw InputError("--policy: value '" + args.policy + "': expected 'zero' or 'random'");
  auto env =
      tasks::MakeTask(args.task, tasks::MakeTaskOptions(args.reward, args.sets, args.no_noise));
  const env::EnvSpec& spec = env->spec();
  std::cout << "rollout: task " << spec.task << " v" << spec.version << ", policy " << args.policy
            << ", reward " << (spec.primitives.empty() ? "dense" : args.reward) << ", episodes "
            << args.episodes << ", seeds " << args.seed << ".." << args.seed + args.episodes - 1
            << (args.no_noise ? ", no noise" : "") << "\n";
  std::cout << std::left << std::setw(9) << "episode" << std::setw(8) << "seed" << std::right
            << std::setw(14) << "return" << std::setw(8) << "length" << std::setw(9) << "success"
            << "  end\n";
  double sum_return = 0, sum_length = 0, sum_success = 0;
  int diverged = 0;
  for (int ep = 0; ep < args.episodes; ++ep) {
    const uint64_t seed = args.seed + static_cast<uint64_t>(ep);
    Rng policy_rng(MixSeed(seed, 0x5eed));
    env->Reset(seed);
    Eigen::VectorXd action = Eigen::VectorXd::Zero(spec.act_dim);
    double ret = 0.0;
    int length = 0, successes = 0;
    std::string end = "running";
    while (true) {
      if (args.policy == "random")
        for (int i = 0; i < spec.act_dim; ++i)
          action[i] = policy_rng.Uniform(spec.act_low, spec.act_high);
      const env::StepResult r = env->Step(action);
      ret += r.reward;
      ++length;
      successes += r.info.success ? 1 : 0;
      if (r.info.physics_diverged) {
        ++diverged;
        end = "diverged";
        break;
      }
      if (r.terminated || r.truncated) {
        end = r.terminated ? "terminated" : "truncated";
        break;
      }
    }
    sum_return += ret;
    sum_length += length;
    sum_success += successes;
    std::cout << std::left << std::setw(9) << ep << std::setw(8) << seed << std::right << std::fixed
              << std::setprecision(3) << std::setw(14) << ret << std::setw(8) << length
              << std::setw(9) << successes << "  " << end << "\n";
  }
  const double n = args.episodes;
  std::cout << "summary: mean return " << std::fixed << std::setprecision(3) << sum_return / n
            << ", mean length " << std::setprecision(1) << sum_length / n << ", mean success count "
            << std::setprecision(2) << sum_success / n << ", diverged episodes " << diverged
            << "\n";
}

}  // namespace

void AddRolloutCommand(CLI::App& app) {
  auto args = std::make_shared<RolloutArgs>();
  auto* cmd = app.add_subcommand("rollout", "Run a fixed policy on a task and report returns");
  cmd->add_option("--task", args->task, "Task name (see `skillbridge tasks`)")->required();
  cmd->add_option("--policy", args->policy, "zero | random (uniform in the action bounds)")
      ->capture_default_str();
  cmd->add_option("--episodes", args->episodes, "Episodes; episode i uses seed S + i")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", args->seed, "First episode seed")->capture_default_str();
  cmd->add_option("--reward", args->reward, "Complex tasks: sparse (+1 per sub-goal) | dense")
      ->capture_default_str();
  cmd->add_option("--set", args->sets, "Config override key=value[,key=value] (repeatable)");
  cmd->add_flag("--no-noise", args->no_noise, "Deterministic default start, no random forces");
  cmd->callback([args] { RunRollout(*args); });
}

}  // namespace sb::cli
