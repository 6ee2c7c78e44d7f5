// skillbridge bc: behaviour cloning from a scripted controller as the start of RL (issue 13).
// Collects demonstrations on the task env with the training's randomisation, keeps the
// successful episodes, fits the networks train-skill would build for this task and
// configuration (rl/behaviour_cloning.h), writes them as a trainer checkpoint (iteration 0) that
// `train-skill --init-from` takes, and evaluates the cloned policy on fresh episodes
// (rl::Evaluate's protocol, as `skillbridge eval`: mean actions and sampled).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/demo_controllers.h"
#include "common/error.h"
#include "common/rng.h"
#include "hrl/skill_library.h"
#include "rl/behaviour_cloning.h"
#include "rl/evaluate.h"
#include "rl/trainer.h"
#include "tasks/registry.h"
#include "tasks/task_options.h"

namespace sb::cli {
namespace {

namespace fs = std::filesystem;

// the DAgger rounds' episodes: Rng streams apart from the demonstrations' and evaluation's
constexpr uint64_t kDaggerStream = 3000000;
constexpr uint64_t kValidationStream = 4000000;

struct BcArgs {
  std::string task;
  std::string demo;
  std::vector<std::string> teachers;  // --demo catch-experts and policy: checkpoints
  int episodes = 200;
  uint64_t seed = 1;
  std::string out;
  bool force = false;
  std::string algo = "trpo";  // recorded in the checkpoint's config; --init-from takes either
  int workers = 2;
  std::vector<std::string> sets;  // trainer keys or task.<key>, as train-skill's --set
  double demo_noise = 0.0;
  // `bc` gives its clones a skill-like normaliser count by default (behaviour_cloning.h, step 5)
  rl::BcConfig bc = [] {
    rl::BcConfig c;
    c.normalizer_count = 1e7;
    return c;
  }();
  int dagger_rounds = 0;  // each: the clone acts, the controller labels, re-fit on everything
  int dagger_episodes = 50;
  double dagger_beta = 0.0;  // share of DAgger steps on which the controller acts
  bool no_value = false;
  int eval_episodes = 50;
  int val_episodes = 20;  // held-out demonstrations: the fit's loss on episodes it never saw
  uint64_t eval_seed = 1;
  bool json = false;
  bool quiet = false;
};

hrl::RunConfig ResolveConfig(const BcArgs& args) {
  hrl::RunConfig config;
  config.task = args.task;
  config.trainer.algorithm = args.algo;
  config.trainer.num_workers = args.workers;
  config.trainer.seed = args.seed;
  for (const auto& s : args.sets)
    for (const auto& item : env::ParseConfigList(s, "--set")) {
      if (auto task_item = hrl::TaskOverrideOf(item)) {
        config.task_overrides.push_back(*task_item);
      } else if (item.key == "task" || item.key == "kind" || item.key == "reward") {
        throw InputError(env::OverrideLocation(item) + ": key '" + item.key +
                         "': set it with --task, not with --set");
      } else {
        rl::SetConfigField(env::OverrideLocation(item), item.key, item.value, &config.trainer);
      }
    }
  config.trainer.Validate();
  return config;
}

nlohmann::json NumberOrNull(double x) { return std::isfinite(x) ? nlohmann::json(x) : nullptr; }

nlohmann::json EvalJson(const rl::EvalResult& r) {
  return {{"episodes", r.episodes},
          {"success_rate", r.success_rate},
          {"mean_return", r.mean_return},
          {"std_return", r.std_return},
          {"mean_length", r.mean_length}};
}

void RunBc(const BcArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  if (args.algo != "trpo" && args.algo != "ppo")
    throw InputError("--algo: value '" + args.algo + "': expected 'trpo' or 'ppo'");
  if (args.episodes < 1) throw InputError("--episodes: need at least 1");
  if (args.eval_episodes < 0) throw InputError("--eval-episodes: must be >= 0");
  if (args.val_episodes < 0) throw InputError("--val-episodes: must be >= 0");
  if (args.dagger_rounds < 0 || args.dagger_episodes < 1)
    throw InputError("--dagger-rounds/--dagger-episodes: need rounds >= 0 and episodes >= 1");
  if (fs::exists(args.out) && !args.force)
    throw InputError(args.out + ": already exists; pass --force to replace it");
  const hrl::RunConfig config = ResolveConfig(args);
  if (tasks::FindTask(config.task).complex)
    throw InputError("--task: value '" + config.task + "': behaviour cloning is for primitives");
  // the training's task options: reference reward and randomisation
  tasks::TaskOptions options = tasks::MakeTaskOptions("sparse", {}, false);
  options.overrides = config.task_overrides;
  std::unique_ptr<env::Env> env = tasks::MakeTask(config.task, options);
  const rl::DemoController controller =
      MakeDemoController(args.demo, config.task, *env, args.teachers);
  rl::BcConfig bc = args.bc;
  bc.seed = args.seed;
  bc.fit_value = !args.no_value;

  // 1. demonstrations
  const auto log = [&](const std::string& line) {
    if (!args.quiet) std::cerr << line << std::flush;
  };
  int successes = 0;
  const rl::Demonstrations demos = rl::CollectDemonstrations(
      env.get(), controller,
      {.episodes = args.episodes,
       .seed = args.seed,
       .gamma = config.trainer.gamma,
       .action_noise = args.demo_noise},
      [&](const rl::DemoEpisode& e) {
        successes += e.success;
        if ((e.index + 1) % 20 == 0 || e.index + 1 == args.episodes) {
          char line[160];
          std::snprintf(line, sizeof(line), "bc: demos %d/%d episodes, %d successful (%.2f)\n",
                        e.index + 1, args.episodes, successes,
                        static_cast<double>(successes) / (e.index + 1));
          log(line);
        }
      });
  if (demos.kept == 0)
    throw InputError("--demo " + args.demo + ": 0 of " + std::to_string(demos.attempted) +
                     " demonstration episodes on " + config.task + " succeeded; nothing to clone");
  double demo_return = 0.0;
  for (double r : demos.episode_returns) demo_return += r;
  demo_return /= demos.kept;
  log("bc: kept " + std::to_string(demos.kept) + " of " + std::to_string(demos.attempted) +
      " episodes, " + std::to_string(demos.size()) + " steps\n");

  // held-out demonstrations (other reset seeds): how well the fit generalises across episodes
  const rl::Demonstrations validation =
      args.val_episodes > 0
          ? rl::CollectDemonstrations(env.get(), controller,
                                      {.episodes = args.val_episodes,
                                       .seed = MixSeed(args.seed, kValidationStream),
                                       .gamma = config.trainer.gamma})
          : rl::Demonstrations{};
  const auto held_out_loss = [&](const rl::ActorCritic& policy) {
    return validation.size() > 0 ? rl::BcPolicyLoss(policy, validation) : NAN;
  };

  // 2. the networks train-skill builds for this configuration, cloned
  rl::Trainer trainer(config.trainer, [&](int) { return tasks::MakeTask(config.task, options); });
  const auto on_epoch = [&](const rl::BcEpoch& e) {
    if (e.epoch % 50 != 0 && e.epoch != 1 && e.epoch != bc.epochs) return;
    char line[160];
    std::snprintf(line, sizeof(line), "bc: epoch %d/%d  policy loss %.6f  value loss %.4f\n",
                  e.epoch, bc.epochs, e.policy_loss, e.value_loss);
    log(line);
  };
  rl::ActorCritic ac = trainer.policy();
  // why: the clone fits the network's mean to the demonstrator's whole action
  if (ac.has_base())
    throw InputError("network.base_controller: value '" + ac.base_controller() +
                     "': bc clones a policy without a base controller");
  rl::BcResult fit = rl::BehaviourClone(bc, demos, &ac, on_epoch);
  const auto log_held_out = [&]() {
    char line[160];
    std::snprintf(line, sizeof(line), "bc: held-out policy loss %.6f (%d steps of %d episodes)\n",
                  held_out_loss(ac), validation.size(), validation.kept);
    log(line);
  };
  log_held_out();
  // DAgger: the clone's mean acts, the controller labels, and a fresh copy of the initial
  // networks is fitted to all data so far (the normaliser sees each observation once)
  rl::Demonstrations data = demos;
  nlohmann::json rounds = nlohmann::json::array();
  for (int round = 1; round <= args.dagger_rounds; ++round) {
    rl::ActorCritic::ActWorkspace ws;
    Eigen::VectorXd mean(ac.act_dim());
    const rl::DemoActor actor = [&](const Eigen::VectorXd& obs) -> Eigen::VectorXd {
      ac.Act(obs, /*deterministic=*/true, nullptr, &ws, mean);
      return mean;
    };
    int clone_successes = 0;
    const rl::Demonstrations more = rl::CollectLabelledByController(
        env.get(), controller, actor,
        {.episodes = args.dagger_episodes,
         .seed = MixSeed(args.seed, kDaggerStream + round),
         .gamma = config.trainer.gamma,
         .action_noise = args.demo_noise,
         .expert_share = args.dagger_beta},
        [&](const rl::DemoEpisode& e) { clone_successes += e.success; });
    rl::AppendDemonstrations(more, &data);
    char line[200];
    std::snprintf(line, sizeof(line),
                  "bc: DAgger round %d/%d: the clone's mean (with the controller on a share %.2f "
                  "of steps) succeeded in %d of %d episodes; %d labelled steps in all\n",
                  round, args.dagger_rounds, args.dagger_beta, clone_successes,
                  args.dagger_episodes, data.size());
    log(line);
    ac = trainer.policy();
    fit = rl::BehaviourClone(bc, data, &ac, on_epoch);
    log_held_out();
    rounds.push_back(
        {{"round", round},
         {"clone_success_rate", static_cast<double>(clone_successes) / args.dagger_episodes},
         {"steps", data.size()},
         {"policy_loss", fit.epochs.back().policy_loss},
         {"held_out_policy_loss", NumberOrNull(held_out_loss(ac))}});
  }
  trainer.SetInitialPolicy(ac);
  if (const fs::path parent = fs::path(args.out).parent_path(); !parent.empty())
    fs::create_directories(parent);
  trainer.SaveCheckpoint(args.out);
  log("bc: wrote " + args.out + "\n");

  // 3. the clone on fresh episodes
  nlohmann::json eval = nullptr;
  if (args.eval_episodes > 0) {
    const rl::EvalResult det =
        rl::Evaluate(ac, env.get(), args.eval_episodes, /*deterministic=*/true, args.eval_seed);
    const rl::EvalResult sampled =
        rl::Evaluate(ac, env.get(), args.eval_episodes, /*deterministic=*/false, args.eval_seed);
    char line[200];
    std::snprintf(line, sizeof(line),
                  "bc: clone on %d fresh episodes (seed %llu): success %.2f deterministic, %.2f "
                  "sampled (logstd %.2f)\n",
                  args.eval_episodes, static_cast<unsigned long long>(args.eval_seed),
                  det.success_rate, sampled.success_rate, bc.logstd);
    log(line);
    eval = {
        {"seed", args.eval_seed}, {"deterministic", EvalJson(det)}, {"sampled", EvalJson(sampled)}};
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (args.json) {
    const rl::BcEpoch& last = fit.epochs.back();
    std::cout
        << nlohmann::json{{"task", config.task},
                          {"demo", args.demo},
                          {"seed", args.seed},
                          {"demo_episodes", demos.attempted},
                          {"demo_kept", demos.kept},
                          {"demo_success_rate", static_cast<double>(demos.kept) / demos.attempted},
                          {"demo_mean_return_kept", demo_return},
                          {"demo_steps", demos.size()},
                          {"demo_noise", args.demo_noise},
                          {"dagger_rounds", rounds},
                          {"train_steps", data.size()},
                          {"epochs", bc.epochs},
                          {"initial_policy_loss", fit.initial_policy_loss},
                          {"policy_loss", last.policy_loss},
                          {"held_out_policy_loss", NumberOrNull(held_out_loss(ac))},
                          {"held_out_steps", validation.size()},
                          {"value_fitted", bc.fit_value},
                          {"initial_value_loss",
                           bc.fit_value ? nlohmann::json(fit.initial_value_loss) : nullptr},
                          {"value_loss", bc.fit_value ? nlohmann::json(last.value_loss) : nullptr},
                          {"logstd", bc.logstd},
                          {"normalizer_count", bc.normalizer_count},
                          {"checkpoint", args.out},
                          {"eval", eval},
                          {"wall_s", wall}}
               .dump()
        << "\n";
  }
}

}  // namespace

void AddBcCommand(CLI::App& app) {
  auto args = std::make_shared<BcArgs>();
  auto* cmd =
      app.add_subcommand("bc",
                         "Behaviour cloning from a scripted controller: a trainer checkpoint for "
                         "train-skill --init-from");
  cmd->add_option("--task", args->task, "Primitive task (see `skillbridge tasks`)")->required();
  std::string demo_names;
  for (const auto& c : DemoControllers()) demo_names += (demo_names.empty() ? "" : ", ") + c.name;
  cmd->add_option("--demo", args->demo, "Demonstration controller (" + demo_names + ")")
      ->required();
  cmd->add_option("--teachers", args->teachers,
                  "--demo policy: one checkpoint of the task, whose mean acts (distillation into "
                  "another network, src/cli/policy_teacher.h); --demo catch-experts: two "
                  "jaco-catch checkpoints, A,B; A's mean acts on the reference's throws, B's on "
                  "still throws (src/cli/catch_teachers.h)")
      ->delimiter(',');
  cmd->add_option("--episodes", args->episodes, "Demonstration episodes attempted")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed,
                  "Seed of the demonstrations, the networks' initialisation and the shuffles")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Checkpoint to write (.sbck)")->required();
  cmd->add_flag("--force", args->force, "Replace --out if it exists");
  cmd->add_option("--algo", args->algo, "trpo | ppo, recorded in the checkpoint's config")
      ->capture_default_str();
  cmd->add_option("--workers", args->workers, "W, recorded in the checkpoint's config")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--set", args->sets,
                  "Override key=value[,key=value] (trainer keys, e.g. network.hidden_size, or "
                  "task.<key>), as train-skill's");
  cmd->add_option("--demo-noise", args->demo_noise,
                  "Std of Gaussian noise on the executed demo action (the label stays clean)")
      ->capture_default_str();
  cmd->add_option("--dagger-rounds", args->dagger_rounds,
                  "DAgger rounds after the first fit: the clone acts, the controller labels, "
                  "re-fit on all data")
      ->capture_default_str();
  cmd->add_option("--dagger-episodes", args->dagger_episodes, "Episodes per DAgger round")
      ->capture_default_str();
  cmd->add_option("--dagger-beta", args->dagger_beta,
                  "Share of DAgger steps (drawn per step) on which the controller acts instead")
      ->capture_default_str();
  cmd->add_option("--epochs", args->bc.epochs, "Passes over the demonstrations")
      ->capture_default_str();
  cmd->add_option("--minibatch", args->bc.minibatch, "Rows per Adam step")->capture_default_str();
  cmd->add_option("--lr", args->bc.lr, "Adam step size of the policy mean")->capture_default_str();
  cmd->add_option("--value-lr", args->bc.value_lr, "Adam step size of the value network")
      ->capture_default_str();
  cmd->add_option("--logstd", args->bc.logstd, "Policy log-std after cloning (every action)")
      ->capture_default_str();
  cmd->add_option("--normalizer-count", args->bc.normalizer_count,
                  "Samples the clone's observation statistics count as, so that RL from it moves "
                  "its inputs slowly (0: the demonstrations' own count)")
      ->capture_default_str();
  cmd->add_flag("--no-value", args->no_value,
                "Leave the value network as initialised (no fit to the demos' returns)");
  cmd->add_option("--eval-episodes", args->eval_episodes,
                  "Fresh episodes to evaluate the clone on, per mode (0: none)")
      ->capture_default_str();
  cmd->add_option("--val-episodes", args->val_episodes,
                  "Held-out demonstration episodes for the fit's validation loss (0: none)")
      ->capture_default_str();
  cmd->add_option("--eval-seed", args->eval_seed, "Seed of the evaluation (as eval --seed)")
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "Print one JSON summary on stdout at the end");
  cmd->add_flag("--quiet", args->quiet, "No progress lines on stderr");
  cmd->callback([args] { RunBc(*args); });
}

}  // namespace sb::cli
