// skillbridge collect: the initiation set of a trained primitive (algorithms.md 4). Rolls out N
// episodes with the skill's deterministic policy (mean actions, as the reference's
// --is_collect_state), keeps the successful ones (>= 1 success step) and saves the leading
// portion [0, floor(L * P)) of each one's pre-action observations s_0..s_{L-1} (every group,
// acc included) to an initiation-set file (hrl/initiation_set.h).
//
// The default portion per primitive is the one the reference's scripts give it (algorithms.md
// 4, "Portions used by the scripts"); Forward's 0.2 is the same in every complex task.
#include <iomanip>
#include <iostream>
#include <map>

#include <nlohmann/json.hpp>

#include "app/trained_run_driver.h"
#include "cli/commands.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/rng.h"
#include "hrl/initiation_set.h"
#include "hrl/skill_library.h"
#include "rl/trainer.h"
#include "tasks/registry.h"
#include "tasks/task_options.h"

namespace sb::cli {
namespace {

struct CollectArgs {
  std::string run_dir;
  int episodes = 1000;
  std::string out;      // empty = run_dir/initiation_set.sbis
  double portion = -1;  // < 0 = the primitive's default
  uint64_t seed = 1;
  bool stochastic = false;
  bool json = false;
};

double DefaultPortion(const std::string& task) {
  static const std::map<std::string, double> kPortions = {
      {"walker-forward", 0.2}, {"walker-backward", 0.2}, {"walker-balance", 1.0},
      {"walker-jump", 0.4},    {"walker-crawl", 0.1},    {"jaco-catch", 0.25},
      {"jaco-pick", 0.3},      {"jaco-toss", 0.1},       {"jaco-hit", 0.6}};
  const auto it = kPortions.find(task);
  return it == kPortions.end() ? 1.0 : it->second;
}

void RunCollect(const CollectArgs& args) {
  const hrl::RunConfig config = hrl::ReadRunConfig(args.run_dir);
  auto env = tasks::MakeTask(config.task, app::SkillRunOptions(config));
  const env::EnvSpec& spec = env->spec();
  const hrl::Skill skill = hrl::LoadSkillFromDir(args.run_dir, spec);
  const double portion = args.portion >= 0 ? args.portion : DefaultPortion(spec.task);
  if (!(portion > 0.0 && portion <= 1.0))
    throw InputError("--portion: value '" + std::to_string(portion) + "': expected (0, 1]");
  const std::string out =
      args.out.empty() ? args.run_dir + "/" + hrl::kInitiationSetFile : args.out;
  CheckWritable(out);

  hrl::InitiationSet set = hrl::MakeInitiationSet(spec, 0.0, portion);
  Rng rng(MixSeed(args.seed, 0));
  rl::ActorCritic::ActWorkspace ws;
  Eigen::VectorXd action(spec.act_dim);
  Eigen::MatrixXd episode_obs(spec.obs_dim, spec.max_episode_steps);
  int kept = 0;
  double length_sum = 0.0;
  for (int e = 0; e < args.episodes; ++e) {
    Eigen::VectorXd obs = env->Reset(rng.NextU64());
    int length = 0, successes = 0;
    while (true) {
      if (length >= episode_obs.cols()) episode_obs.conservativeResize(Eigen::NoChange, 2 * length);
      episode_obs.col(length) = obs;
      skill.policy.Act(obs, !args.stochastic, &rng, &ws, action);
      env::StepResult r = env->Step(action);
      ++length;
      successes += r.info.success ? 1 : 0;
      if (r.terminated || r.truncated) break;
      obs = std::move(r.obs);
    }
    length_sum += length;
    if (successes > 0) {
      hrl::AddEpisode(episode_obs.leftCols(length), &set);
      ++kept;
    }
  }
  set.episodes_run = args.episodes;
  hrl::WriteInitiationSet(out, set);
  if (args.json) {
    std::cout
        << nlohmann::json{{"task", spec.task},         {"out", out},
                          {"episodes", args.episodes}, {"successful_episodes", kept},
                          {"portion", portion},        {"states", set.num_states()},
                          {"obs_dim", spec.obs_dim},   {"mean_length", length_sum / args.episodes}}
               .dump()
        << "\n";
    return;
  }
  std::cout << "collect: task " << spec.task << ", " << args.episodes << " episodes ("
            << (args.stochastic ? "sampled" : "mean") << " actions, seed " << args.seed << "), "
            << kept << " successful, mean length " << std::fixed << std::setprecision(1)
            << length_sum / args.episodes << "; kept rows [0, floor(L x " << std::setprecision(2)
            << portion << ")) of each: " << set.num_states() << " states x " << spec.obs_dim
            << " floats -> " << out << "\n";
}

}  // namespace

void AddCollectCommand(CLI::App& app) {
  auto args = std::make_shared<CollectArgs>();
  auto* cmd = app.add_subcommand(
      "collect", "Save a trained skill's initiation set (leading states of successful episodes)");
  cmd->add_option("--run", args->run_dir, "Run or skill directory")->required();
  cmd->add_option("--episodes", args->episodes, "Episodes to roll out")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--out", args->out, "Output file (default DIR/initiation_set.sbis)");
  cmd->add_option("--portion", args->portion,
                  "Leading share of each episode kept (default per primitive: forward/backward "
                  "0.2, balance 1, jump 0.4, crawl 0.1, catch 0.25, pick 0.3, toss 0.1, hit 0.6)");
  cmd->add_option("--seed", args->seed, "Collection seed")->capture_default_str();
  cmd->add_flag("--stochastic", args->stochastic,
                "Sample actions (the reference collects with mean actions)");
  cmd->add_flag("--json", args->json, "One JSON object on stdout");
  cmd->callback([args] { RunCollect(*args); });
}

}  // namespace sb::cli
