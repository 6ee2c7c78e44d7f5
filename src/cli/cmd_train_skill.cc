// skillbridge train-skill: trains a primitive skill (or a flat baseline on a complex task with
// --reward dense) with TRPO or PPO (src/rl/trainer.h) into a run directory: config.toml (the
// resolved configuration, hrl/skill_library.h), progress.csv, checkpoint_NNNNN.sbck and
// latest.sbck. SIGINT/SIGTERM set the trainer's stop flag: the iteration in progress finishes, a
// checkpoint is written and the command exits 0. --resume continues from latest.sbck and refuses
// a configuration that differs from the run's, naming the key (except a larger max_iters for a
// TRPO run, which extends it). --video-every K records an evaluation episode of the current
// policy into DIR/videos/iter_NNNNN.mp4 every K iterations on a background thread
// (app/training_video.h); SIGINT/SIGTERM discard the video in progress. Under mpirun the run
// spans the ranks (--workers per rank; docs/distributed.md): rank 0 writes and prints.

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/training_video.h"
#include "cli/commands.h"
#include "cli/run_on_ranks.h"
#include "cli/stop_signals.h"
#include "cli/train_skill.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "dist/rank_checks.h"
#include "hrl/skill_library.h"
#include "hrl/skill_starts.h"
#include "rl/collective.h"
#include "rl/run_dir.h"
#include "rl/trainer.h"
#include "tasks/registry.h"
#include "tasks/task_options.h"

namespace sb::cli {
namespace {

namespace fs = std::filesystem;

// Applies one "key = value" item: trainer fields, or task.<key> task overrides.
void ApplyItem(const env::ConfigOverride& item, hrl::RunConfig* config) {
  if (auto task_item = hrl::TaskOverrideOf(item)) {
    config->task_overrides.push_back(*task_item);
  } else if (item.key == "task" || item.key == "kind" || item.key == "reward") {
    throw InputError(env::OverrideLocation(item) + ": key '" + item.key +
                     "': set it with --task/--reward, not in the config");
  } else if (!hrl::ApplySkillStartItem(item, &config->start)) {
    rl::SetConfigField(env::OverrideLocation(item), item.key, item.value, &config->trainer);
  }
}

// The policies of config.start.skills from robots/<robot>/skills: primitives of the task's own
// robot with its observation layout and action size (hrl/skill_starts.h).
std::vector<std::shared_ptr<const rl::ActorCritic>> LoadStartSkills(const hrl::RunConfig& config,
                                                                    const env::EnvSpec& spec) {
  std::vector<std::shared_ptr<const rl::ActorCritic>> out;
  for (const std::string& name : config.start.skills) {
    const env::EnvSpec start = tasks::FindTask(name).spec(tasks::TaskOptions{});
    const auto fail = [&](const std::string& problem) {
      throw InputError("start.skills: '" + name + "': " + problem);
    };
    if (!start.primitives.empty()) fail("a complex task, not a primitive");
    if (start.robot != spec.robot) fail("a " + start.robot + " skill, not " + spec.robot);
    // sizes: hrl::SkillStartEnv checks them against each loaded policy
    if (const env::ObsGroup* g = spec.GroupPlacedElsewhere(start))
      fail("observation group '" + g->name + "' is not where " + spec.task + " has it");
    hrl::Skill skill = hrl::LoadSkill(hrl::DefaultSkillsDir(spec.robot), start);
    out.push_back(std::make_shared<const rl::ActorCritic>(std::move(skill.policy)));
  }
  return out;
}

// Defaults, then --config, then the flags, then --set items.
// ranks: --workers is per rank, num_workers the run's total (docs/distributed.md).
hrl::RunConfig ResolveConfig(const TrainSkillArgs& args, int ranks) {
  hrl::RunConfig config;
  config.task = args.task;
  config.reward = args.reward;
  config.trainer.algorithm = args.algo;
  if (!args.config_file.empty())
    for (const auto& item : env::ParseConfigText(ReadFile(args.config_file), args.config_file))
      ApplyItem(item, &config);
  // flags win over the file
  config.trainer.algorithm = args.algo;
  config.trainer.num_workers = args.workers * ranks;
  config.trainer.seed = args.seed;
  if (args.checkpoint_every > 0) config.trainer.save_every = args.checkpoint_every;
  for (const auto& s : args.sets)
    for (const auto& item : env::ParseConfigList(s, "--set")) ApplyItem(item, &config);
  if (args.steps > 0) {
    const int64_t per_iter =
        static_cast<int64_t>(config.trainer.num_workers) * config.trainer.steps_per_worker;
    config.trainer.max_iters = static_cast<int>((args.steps + per_iter - 1) / per_iter);
  }
  config.trainer.Validate();
  hrl::CheckSkillStarts("train-skill configuration", config.start);
  return config;
}

tasks::TaskOptions OptionsOf(const hrl::RunConfig& config) {
  tasks::TaskOptions o = tasks::MakeTaskOptions(config.reward, {}, false);
  o.overrides = config.task_overrides;
  return o;
}

std::string FormatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof(buf), "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else
    std::snprintf(buf, sizeof(buf), "%ldm%02lds", s / 60, s % 60);
  return buf;
}

nlohmann::json NumberOrNull(double x) { return std::isfinite(x) ? nlohmann::json(x) : nullptr; }

}  // namespace

// Over ranks (docs/distributed.md): every rank must run the same binary on the same task and
// configuration; rank 0 compares, and names the first rank that differs.
void RequireRanksAgree(rl::Collective& comm, const hrl::RunConfig& config,
                       const TrainSkillArgs& args, int task_version) {
  std::ostringstream flags;
  flags << hrl::FormatRunConfig(config) << "\nrun=" << args.run_dir << " resume=" << args.resume
        << " init_from=" << args.init_from << " max_iterations=" << args.max_iterations
        << " video_every=" << args.video.every;
  dist::RequireRanksAgree(comm, dist::ThisRankIdentity(flags.str(), config.task, task_version),
                          "digest of config.toml's text and --run, --resume, --init-from, "
                          "--max-iterations, --video-every");
}

struct Prepared {
  hrl::RunConfig config;
  bool has_checkpoint = false;
  bool extend = false;
};

// The checks of a new or resumed run, reading files only. Over ranks every rank runs them on
// the shared run directory and so reaches the same verdict.
Prepared PrepareRun(const TrainSkillArgs& args, const hrl::RunConfig& resolved, int ranks) {
  Prepared p{resolved};
  hrl::RunConfig& config = p.config;
  const std::string config_path = args.run_dir + "/" + hrl::kRunConfigFile;
  const std::string latest = args.run_dir + "/" + hrl::kLatestCheckpointFile;
  // a new run, or a resumed one with the same configuration
  p.has_checkpoint = fs::exists(latest);
  if (!args.resume && (p.has_checkpoint || fs::exists(config_path)))
    throw InputError(args.run_dir + ": already holds a run; pass --resume to continue it, or " +
                     "choose another --run directory");
  if (!args.init_from.empty() && args.resume && p.has_checkpoint)
    throw InputError("--init-from: " + args.run_dir + " already has a checkpoint; a resumed run " +
                     "continues from its own (drop --init-from)");
  if (!args.init_from.empty() && !fs::exists(args.init_from))
    throw InputError("--init-from: " + args.init_from + ": no such checkpoint");
  if (args.init_logstd && args.init_from.empty())
    throw InputError(
        "--init-logstd: only with --init-from (it sets the warm-started policy's "
        "log sigma; a fresh run takes network.init_logstd)");
  if (args.init_logstd && !std::isfinite(*args.init_logstd))
    throw InputError("--init-logstd: value " + std::to_string(*args.init_logstd) +
                     ": expected a finite number");
  if (args.resume && fs::exists(config_path)) {
    hrl::RunConfig stored = hrl::ReadRunConfig(args.run_dir);
    if (config.init_from.empty()) {
      config.init_from = stored.init_from;
      config.init_logstd = stored.init_logstd;
    }
    // TRPO ignores max_iters apart from stopping (lrmult scales only PPO's lr and clip), so a
    // TRPO run may be extended; for PPO it changes the schedule and must match.
    if (stored.trainer.algorithm == "trpo" && config.trainer.algorithm == "trpo" &&
        config.trainer.max_iters > stored.trainer.max_iters) {
      stored.trainer.max_iters = config.trainer.max_iters;
      p.extend = true;
    }
    RequireWorkerSplit(config_path, stored.trainer.num_workers, ranks, args.workers);
    const auto diffs = hrl::RunConfigDifferences(stored, config);
    if (!diffs.empty()) {
      std::string text;
      for (const auto& d : diffs) text += "\n  " + d;
      throw InputError(config_path + ": --resume with a different configuration (key: run's " +
                       "value vs this command's):" + text);
    }
  }
  return p;
}

void TrainOnRanks(const TrainSkillArgs& args, rl::Collective& comm) {
  const int ranks = comm.size();
  const bool lead = comm.rank() == 0;  // writes files and prints
  const bool quiet = args.quiet || !lead;
  hrl::RunConfig config;
  tasks::TaskOptions options;
  int task_version = 0;
  Agreed(comm, [&] {
    if (args.algo != "trpo" && args.algo != "ppo")
      throw InputError("--algo: value '" + args.algo + "': expected 'trpo' or 'ppo'");
    config = ResolveConfig(args, ranks);
    config.init_from = args.init_from;
    config.init_logstd = args.init_logstd;
    options = OptionsOf(config);
    // an unknown task or task key fails here, before the run directory is touched
    task_version = tasks::MakeTask(config.task, options)->spec().version;
  });
  if (ranks > 1) {
    RequireRanksAgree(comm, config, args, task_version);
    dist::RequireSharedRunDir(comm, args.run_dir);
  }
  const std::string config_path = args.run_dir + "/" + hrl::kRunConfigFile;
  const std::string latest = args.run_dir + "/" + hrl::kLatestCheckpointFile;
  Prepared prepared;
  Agreed(comm, [&] { prepared = PrepareRun(args, config, ranks); });
  config = prepared.config;
  const bool has_checkpoint = prepared.has_checkpoint;

  // ffmpeg and DIR/videos are checked before anything is written (rank 0 records)
  app::TrainingVideoRecorder video({.every = lead ? args.video.every : 0,
                                    .dir = (fs::path(args.run_dir) / app::kVideoDir).string(),
                                    .seed = config.trainer.seed,
                                    .max_steps = args.video.max_steps},
                                   quiet ? nullptr : &std::cerr);
  std::unique_ptr<rl::Trainer> trainer_ptr;
  Agreed(comm, [&] {
    const auto starters = config.start.active()
                              ? LoadStartSkills(config, tasks::FindTask(config.task).spec(options))
                              : std::vector<std::shared_ptr<const rl::ActorCritic>>{};
    trainer_ptr = std::make_unique<rl::Trainer>(
        config.trainer,
        [&](int) -> std::unique_ptr<env::Env> {
          auto task = tasks::MakeTask(config.task, options);
          if (starters.empty()) return task;
          return std::make_unique<hrl::SkillStartEnv>(std::move(task), starters, config.start);
        },
        &comm);
  });
  rl::Trainer& trainer = *trainer_ptr;
  if (args.resume && lead)
    if (const int stale = RemoveStaleTempFiles(args.run_dir); stale > 0 && !quiet)
      std::cerr << "removed " << stale << " temporary file(s) that a killed run left in "
                << args.run_dir << "\n";
  if (args.resume && has_checkpoint) {
    Agreed(comm, [&] { trainer.LoadCheckpoint(latest); });
    if (lead) rl::TrimProgressCsv(args.run_dir + "/progress.csv", trainer.iteration());
  } else {
    // validated before the run directory gets its config, so a refused warm start leaves none
    if (!config.init_from.empty())
      Agreed(comm, [&] { trainer.InitPolicyFrom(config.init_from, config.init_logstd); });
    // a run killed before its first checkpoint: start its log again
    if (lead && fs::exists(args.run_dir + "/progress.csv"))
      fs::remove(args.run_dir + "/progress.csv");
  }
  if (lead) {
    fs::create_directories(args.run_dir);
    if (!fs::exists(config_path) || prepared.extend)
      WriteFileAtomic(config_path, hrl::FormatRunConfig(config));
  }
  const env::EnvSpec& spec = trainer.spec();
  const int64_t per_iter =
      static_cast<int64_t>(config.trainer.num_workers) * config.trainer.steps_per_worker;
  if (!quiet)
    std::cerr << "train-skill: task " << spec.task << " v" << spec.version << ", "
              << config.trainer.algorithm << ", W = " << config.trainer.num_workers
              << (ranks > 1 ? " (" + std::to_string(ranks) + " MPI ranks x " +
                                  std::to_string(config.trainer.num_workers / ranks) + ")"
                            : std::string())
              << " x " << config.trainer.steps_per_worker << " steps, " << config.trainer.max_iters
              << " iterations (" << config.trainer.max_iters * per_iter << " env steps), seed "
              << config.trainer.seed << ", checkpoints every " << config.trainer.save_every
              << " iterations, run " << args.run_dir
              << (trainer.iteration() > 0
                      ? ", resumed at iteration " + std::to_string(trainer.iteration())
                      : std::string())
              << "\n";

  std::atomic<bool> stop{false};
  ScopedStopSignals signals(&stop);
  const int start_iteration = trainer.iteration();
  const int64_t start_steps = trainer.env_steps();
  const auto t0 = std::chrono::steady_clock::now();
  rl::IterationStats last;
  // this call's iteration wall time, and the part of it spent collecting rollouts
  double iterations_s = 0.0, collect_s = 0.0, comm_s = 0.0;
  const std::string caption =
      tasks::FindTask(config.task).complex ? "flat " + config.trainer.algorithm : config.task;
  const auto on_iteration = [&](const rl::IterationStats& s) {
    last = s;
    iterations_s += s.iteration_s;
    collect_s += s.collect_s;
    comm_s += s.comm_s;
    video.OnIteration(s.iteration, [&] {
      return app::SnapshotPolicy(trainer.policy(), config.task, options, caption);
    });
    if (quiet) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const int done = s.iteration - start_iteration;
    const double eta = elapsed / done * (config.trainer.max_iters - s.iteration);
    char comm_part[48] = "";
    if (ranks > 1) std::snprintf(comm_part, sizeof(comm_part), "  comm %.3f s", s.comm_s);
    char line[256];
    std::snprintf(line, sizeof(line),
                  "it %d/%d  steps %lld  success %.2f  return %.1f  length %.0f  %.0f steps/s%s  "
                  "ETA %s\n",
                  s.iteration, config.trainer.max_iters, static_cast<long long>(s.env_steps),
                  s.success_rate, s.mean_return, s.mean_length, s.steps_per_s, comm_part,
                  FormatDuration(eta).c_str());
    std::cerr << line << std::flush;
  };
  const int ran = trainer.Run({.out_dir = args.run_dir,
                               .on_iteration = on_iteration,
                               .stop = &stop,
                               .max_iterations = args.max_iterations});
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const int64_t steps_now = trainer.env_steps() - start_steps;
  if (video.enabled()) {
    if (!quiet && video.busy())
      std::cerr << "train-skill: " << (stop.load() ? "discarding" : "finishing")
                << " the video in progress\n";
    stop.load() ? video.Cancel() : video.Finish();
    const app::TrainingVideoRecorder::Stats v = video.stats();
    if (!quiet)
      std::cerr << "train-skill: videos in " << video.options().dir << ": " << v.written
                << " written, " << v.skipped << " skipped (recorder busy), " << v.failed
                << " failed, " << v.cancelled << " discarded\n";
  }
  if (!quiet)
    std::cerr << "train-skill: " << (stop.load() ? "stopped by signal" : "done") << " after "
              << trainer.iteration() << " iterations, " << trainer.env_steps()
              << " env steps; checkpoint " << latest << "\n";
  if (args.json && lead) {
    nlohmann::json summary{{"task", spec.task},
                           {"algorithm", config.trainer.algorithm},
                           {"workers", config.trainer.num_workers},
                           {"env_steps", trainer.env_steps()},
                           {"iterations", trainer.iteration()},
                           {"iterations_this_call", ran},
                           {"env_steps_this_call", steps_now},
                           {"wall_s", wall},
                           {"train_wall_s_total", last.wall_s},
                           {"iterations_wall_s_this_call", iterations_s},
                           {"collect_wall_s_this_call", collect_s},
                           {"env_steps_per_s", wall > 0 ? steps_now / wall : 0.0},
                           {"success_rate", NumberOrNull(ran > 0 ? last.success_rate : NAN)},
                           {"mean_return", NumberOrNull(ran > 0 ? last.mean_return : NAN)},
                           {"stopped_by_signal", stop.load()}};
    if (ranks > 1) {
      summary["ranks"] = ranks;
      summary["comm_wall_s_this_call"] = comm_s;
    }
    std::cout << summary.dump() << "\n";
  }
}

void RunTrainSkill(const TrainSkillArgs& args) {
  RunOnRanks([&](rl::Collective& comm) { TrainOnRanks(args, comm); });
}

void AddTrainSkillCommand(CLI::App& app) {
  auto args = std::make_shared<TrainSkillArgs>();
  auto* cmd = app.add_subcommand(
      "train-skill",
      "Train a primitive skill (or a flat baseline) with TRPO or PPO into a run dir");
  cmd->add_option("--task", args->task, "Task name (see `skillbridge tasks`)")->required();
  cmd->add_option("--algo", args->algo, "trpo | ppo")->capture_default_str();
  AddRunOptions(cmd, args.get(),
                "Total env steps; sets max_iters = ceil(N / (W x steps_per_worker)) "
                "(0: the config's max_iters)",
                "W rollout threads");
  cmd->add_option("--config", args->config_file,
                  "TOML file of trainer keys (trainer_config.h) and task.<key> task overrides");
  cmd->add_flag("--resume", args->resume,
                "Continue from DIR/latest.sbck (the configuration must be the run's)");
  cmd->add_option("--init-from", args->init_from,
                  "Warm start: the new run's first policy, value net and normaliser from this "
                  "checkpoint (a skill's latest.sbck or any run's; any version of this task, or "
                  "another task of the same robot; same hidden layers; input groups the "
                  "checkpoint lacks start at zero weight)");
  cmd->add_option("--init-logstd", args->init_logstd,
                  "With --init-from: set every log sigma of the warm-started policy to this "
                  "(e.g. a narrower Gaussian than the checkpoint's; recorded in config.toml)");
  cmd->add_option("--reward", args->reward, "Complex tasks: sparse | dense (flat baselines)")
      ->capture_default_str();
  cmd->add_option("--set", args->sets, "Override key=value[,key=value] (trainer or task.<key>)");
  cmd->add_flag("--json", args->json, "Print one JSON summary on stdout at the end");
  AddIterationOptions(cmd, args.get(), 100);
  AddVideoOptions(cmd, &args->video, "mean actions");
  cmd->callback([args] { RunTrainSkill(*args); });
}

}  // namespace sb::cli
