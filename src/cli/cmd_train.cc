// skillbridge train: the paper's method and its baselines on a complex task.
//   --method tp-dense | tp-sparse | tp-task: transition policies (and, for tp-dense/tp-sparse,
//     proximity predictors) trained between the frozen primitives of --skills (hrl/hrl_trainer.h),
//     into a run directory (cli/eval_hrl.h) that `skillbridge eval --run DIR` evaluates;
//   --method no-tp: nothing to train; writes the run directory so `eval` runs the primitives back
//     to back;
//   --method ppo | trpo: the flat baselines, which are `train-skill` on the complex task with
//     --reward dense (cli/train_skill.h, run in this process: both run the same code; PPO with
//     the reference scripts' learning rate 3e-4). They train no transitions, so --skills,
//     --buffer-capacity and --no-buffers-in-checkpoint are refused rather than ignored.
// --video-every K: every K iterations one evaluation episode of the current transition policies
// (deterministic) through the composite controller into DIR/videos/iter_NNNNN.mp4, recorded on a
// background thread (app/training_video.h; passed on to train-skill for ppo | trpo).
// SIGINT/SIGTERM finish the iteration in progress, write a checkpoint and exit 0; --resume
// continues from DIR/latest.sbck (buffers included unless the run was started with
// --no-buffers-in-checkpoint, in which case they restart empty).
// Under mpirun -np N every method but no-tp runs over the ranks (docs/distributed.md): --workers
// is per rank and the run has N x W workers; the ranks exchange their segments so the transition
// policies' PPO is the whole run's, while each rank keeps its own replay buffers and the ranks
// average their predictor gradients (hrl/hrl_trainer.h). Rank 0 writes config.toml, progress.csv,
// the checkpoint and the videos and prints; each rank writes its buffers beside the checkpoint
// (DIR/ranks/). The ranks must agree on the configuration, task version and binary and share the
// run directory; a run with per-rank buffers resumes only on its own rank count.
#include <atomic>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/training_video.h"
#include "cli/commands.h"
#include "cli/eval_hrl.h"
#include "cli/run_on_ranks.h"
#include "cli/stop_signals.h"
#include "cli/train_skill.h"
#include "cli/video_args.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/paths.h"
#include "dist/rank_checks.h"
#include "env/config_parse.h"
#include "hrl/hrl_trainer.h"
#include "hrl/skill_library.h"
#include "rl/collective.h"
#include "rl/run_dir.h"
#include "tasks/registry.h"

namespace sb::cli {
namespace {

namespace fs = std::filesystem;

struct TrainArgs : RunArgs {
  std::string method = "tp-dense";
  std::string skills_dir;       // empty = robots/<robot>/skills
  int64_t buffer_capacity = 0;  // 0 = the config's (1e6)
  bool no_buffers_in_checkpoint = false;
  // the flags given on the command line that only the transition methods use (by name)
  std::vector<std::string> hrl_only_flags;

  TrainArgs() { workers = 4; }
};

// ppo | trpo: `skillbridge train-skill ... --reward dense`, with this command's flags.
void RunFlatBaseline(const TrainArgs& args) {
  if (!args.hrl_only_flags.empty())
    throw InputError(args.hrl_only_flags.front() + ": not used by --method " + args.method +
                     " (a flat baseline trains one policy on the task: no skills, no replay " +
                     "buffers)");
  TrainSkillArgs flat;
  static_cast<RunArgs&>(flat) = args;  // the run's task, budget, directory and output
  flat.algo = args.method;
  flat.reward = "dense";
  flat.sets.clear();
  if (args.method == "ppo") flat.sets.push_back("ppo.learning_rate=3e-4");
  flat.sets.insert(flat.sets.end(), args.sets.begin(), args.sets.end());
  RunTrainSkill(flat);
}

// ranks: --workers is per rank, num_workers the run's total (docs/distributed.md).
HrlRunConfig ResolveConfig(const TrainArgs& args, const env::EnvSpec& spec, int ranks) {
  HrlRunConfig c;
  c.task = args.task;
  c.skills_dir = args.skills_dir.empty() ? hrl::DefaultSkillsDir(spec.robot) : args.skills_dir;
  c.skills_dir = fs::absolute(c.skills_dir).lexically_normal().string();
  c.hrl.method = args.method;
  c.hrl.num_workers = args.workers * ranks;
  c.hrl.seed = args.seed;
  if (args.buffer_capacity > 0) c.hrl.buffer_capacity = args.buffer_capacity;
  if (args.no_buffers_in_checkpoint) c.hrl.buffers_in_checkpoint = false;
  if (args.checkpoint_every > 0) c.hrl.save_every = args.checkpoint_every;
  for (const std::string& s : args.sets)
    for (const env::ConfigOverride& item : env::ParseConfigList(s, "--set"))
      hrl::SetHrlConfigField(env::OverrideLocation(item), item.key, item.value, &c.hrl);
  if (args.steps > 0) {
    c.hrl.max_env_steps = args.steps;
    c.hrl.max_iters = std::numeric_limits<int>::max();
  }
  c.hrl.Validate();
  return c;
}

std::string Differences(const HrlRunConfig& a, const HrlRunConfig& b) {
  std::string out;
  const auto cmp = [&](const std::string& k, const std::string& x, const std::string& y) {
    // the budget may be extended on resume
    if (x != y && k != "max_env_steps" && k != "max_iters")
      out += "\n  " + k + ": '" + x + "' vs '" + y + "'";
  };
  cmp("task", a.task, b.task);
  cmp("skills", a.skills_dir, b.skills_dir);
  const auto fa = hrl::HrlConfigToStrings(a.hrl), fb = hrl::HrlConfigToStrings(b.hrl);
  for (size_t i = 0; i < fa.size(); ++i) cmp(fa[i].first, fa[i].second, fb[i].second);
  return out;
}

// The run's configuration: this command's for a new run, checked against the stored one (and
// keeping its budget unless --steps is given) for --resume.
HrlRunConfig ResolveRunConfig(const TrainArgs& args, const env::EnvSpec& spec, bool has_checkpoint,
                              int ranks) {
  HrlRunConfig config = ResolveConfig(args, spec, ranks);
  const std::string config_path = args.run_dir + "/" + hrl::kRunConfigFile;
  if (!args.resume && (has_checkpoint || fs::exists(config_path)))
    throw InputError(args.run_dir + ": already holds a run; pass --resume to continue it, or " +
                     "choose another --run directory");
  if (args.resume && fs::exists(config_path)) {
    const HrlRunConfig stored = ReadHrlRunConfig(args.run_dir);
    RequireWorkerSplit(config_path, stored.hrl.num_workers, ranks, args.workers);
    const std::string diffs = Differences(stored, config);
    if (!diffs.empty())
      throw InputError(config_path + ": --resume with a different configuration (key: run's " +
                       "value vs this command's):" + diffs);
    if (args.steps == 0) {  // keep the run's budget
      config.hrl.max_env_steps = stored.hrl.max_env_steps;
      config.hrl.max_iters = stored.hrl.max_iters;
    }
  }
  return config;
}

void PrintStart(const HrlRunConfig& config, const env::EnvSpec& spec, const LoadedSkills& skills,
                const hrl::HrlTrainer& trainer, const std::string& run_dir, int ranks) {
  const hrl::HrlConfig& c = config.hrl;
  if (!hrl::UsesTransitions(c.Method()))
    std::cerr << "train: no-tp trains nothing; this writes the run for `skillbridge eval`\n";
  std::cerr << "train: task " << spec.task << " v" << spec.version << ", method " << c.method
            << ", W = " << c.num_workers
            << (ranks > 1 ? " (" + std::to_string(ranks) + " MPI ranks x " +
                                std::to_string(c.num_workers / ranks) + ")"
                          : std::string())
            << " x >= " << c.steps_per_worker << " steps per iteration, budget "
            << (c.max_env_steps > 0 ? std::to_string(c.max_env_steps) + " env steps"
                                    : std::to_string(c.max_iters) + " iterations")
            << ", seed " << c.seed << ", buffers " << c.buffer_capacity << " rows per FIFO"
            << (c.buffers_in_checkpoint ? "" : " (not checkpointed)") << ", run " << run_dir
            << (trainer.iteration() > 0
                    ? ", resumed at iteration " + std::to_string(trainer.iteration())
                    : std::string())
            << "\n";
  for (const std::string& n : skills.notes) std::cerr << "  " << n << "\n";
}

// Finishes the video in progress (or discards it after a signal) and reports the videos.
void FinishVideos(app::TrainingVideoRecorder* video, bool stopped, bool quiet) {
  if (!video->enabled()) return;
  if (!quiet && video->busy())
    std::cerr << "train: " << (stopped ? "discarding" : "finishing") << " the video in progress\n";
  stopped ? video->Cancel() : video->Finish();
  const app::TrainingVideoRecorder::Stats v = video->stats();
  if (!quiet)
    std::cerr << "train: videos in " << video->options().dir << ": " << v.written << " written, "
              << v.skipped << " skipped (recorder busy), " << v.failed << " failed, " << v.cancelled
              << " discarded\n";
}

struct HrlRunResult {
  int ran = 0;  // iterations in this call
  hrl::HrlIterationStats last;
  double comm_s = 0.0;
  double collect_s = 0.0, update_s = 0.0;  // the rollouts' and the updates' wall seconds
};

void PrintJsonSummary(const env::EnvSpec& spec, const HrlRunConfig& config,
                      const hrl::HrlTrainer& trainer, const HrlRunResult& r, bool stopped) {
  nlohmann::json summary{{"task", spec.task},
                         {"method", config.hrl.method},
                         {"iterations", trainer.iteration()},
                         {"iterations_this_call", r.ran},
                         {"env_steps", trainer.env_steps()},
                         {"mean_successes", r.ran > 0 && std::isfinite(r.last.mean_successes)
                                                ? nlohmann::json(r.last.mean_successes)
                                                : nlohmann::json(nullptr)},
                         {"stopped_by_signal", stopped},
                         {"collect_wall_s_this_call", r.collect_s},
                         {"update_wall_s_this_call", r.update_s}};
  if (trainer.ranks() > 1) {
    summary["ranks"] = trainer.ranks();
    summary["comm_wall_s_this_call"] = r.comm_s;
  }
  std::cout << summary.dump() << "\n";
}

// Over ranks, before any work: the same binary, task and command on every rank, one run
// directory that every rank sees, and a checkpoint whose per-rank buffers fit the rank count.
void RequireRunSpansRanks(rl::Collective& comm, const TrainArgs& args, const HrlRunConfig& config,
                          const env::EnvSpec& spec, bool has_checkpoint) {
  std::ostringstream flags;
  flags << FormatHrlRunConfig(config) << "\nrun=" << args.run_dir << " resume=" << args.resume
        << " max_iterations=" << args.max_iterations << " video_every=" << args.video.every;
  dist::RequireRanksAgree(
      comm, dist::ThisRankIdentity(flags.str(), spec.task, spec.version),
      "digest of config.toml's text and --run, --resume, --max-iterations, --video-every");
  dist::RequireSharedRunDir(comm, args.run_dir);
  if (!args.resume || !has_checkpoint) return;
  const std::string latest = args.run_dir + "/" + hrl::kLatestCheckpointFile;
  Agreed(comm, [&] {
    const int stored = hrl::HrlTrainer::ReadCheckpointRanks(latest);
    if (stored != comm.size() && (stored > 1 || hrl::UsesPredictors(config.hrl.Method())))
      throw InputError(latest +
                       ": field 'ranks': " + hrl::HrlTrainer::RanksMismatch(stored, comm.size()));
  });
}

std::string LatestCheckpoint(const TrainArgs& args) {
  return args.run_dir + "/" + hrl::kLatestCheckpointFile;
}

// What every rank agrees on before any work: the task, the run's configuration and whether the
// run directory holds a checkpoint.
struct HrlRunStart {
  env::EnvSpec spec;
  HrlRunConfig config;
  bool has_checkpoint = false;
};

HrlRunStart ResolveHrlRun(const TrainArgs& args, rl::Collective& comm) {
  const int ranks = comm.size();
  HrlRunStart run;
  Agreed(comm, [&] {
    // why refused: no-tp trains nothing, so there is nothing to spread over ranks
    if (ranks > 1 && !hrl::UsesTransitions(hrl::ParseHrlMethod(args.method, "--method")))
      throw InputError(
          "--method no-tp: trains nothing (it writes the run for `skillbridge "
          "eval`); run it without mpirun");
    const tasks::TaskEntry& entry = tasks::FindTask(args.task);
    if (!entry.complex)
      throw InputError("--task: value '" + args.task + "': a primitive; `train` takes a " +
                       "complex task (train primitives with `train-skill`)");
    run.spec = entry.spec(tasks::TaskOptions{});
    run.has_checkpoint = fs::exists(LatestCheckpoint(args));
    run.config = ResolveRunConfig(args, run.spec, run.has_checkpoint, ranks);
  });
  if (ranks > 1) RequireRunSpansRanks(comm, args, run.config, run.spec, run.has_checkpoint);
  return run;
}

// Loads the primitives (and their initiation sets) once into `skills`, which the trainer's
// workers share (each gets its own env and wrappers): skills and run outlive the trainer.
std::unique_ptr<hrl::HrlTrainer> MakeHrlTrainer(const HrlRunStart& run, LoadedSkills* skills,
                                                rl::Collective& comm) {
  const HrlRunConfig& config = run.config;
  const bool predictors = hrl::UsesPredictors(config.hrl.Method());
  Agreed(comm, [&] { *skills = LoadSkillsFor(run.spec, config.skills_dir, predictors); });
  std::unique_ptr<hrl::HrlTrainer> trainer;
  Agreed(comm, [&] {
    trainer = std::make_unique<hrl::HrlTrainer>(
        config.hrl, [&config, skills](int) { return MakeHrlWorkerParts(config.task, *skills); },
        predictors ? skills->initiation_sets : std::vector<Eigen::MatrixXd>{}, &comm);
  });
  trainer->set_metadata({{"skills", ToStoredPath(config.skills_dir)}});  // no machine paths
  return trainer;
}

// Rank 0 writes config.toml and clears what a killed run left; --resume continues from the
// checkpoint, a new run starts its progress log afresh.
void PrepareRunDir(const TrainArgs& args, const HrlRunStart& run, bool quiet,
                   hrl::HrlTrainer* trainer, rl::Collective& comm) {
  const bool lead = comm.rank() == 0;
  const std::string progress = args.run_dir + "/progress.csv";
  if (lead) {
    fs::create_directories(args.run_dir);
    WriteFileAtomic(args.run_dir + "/" + hrl::kRunConfigFile, FormatHrlRunConfig(run.config));
  }
  if (args.resume && lead)
    for (const std::string& dir : {args.run_dir, args.run_dir + "/ranks"})
      if (const int stale = RemoveStaleTempFiles(dir); stale > 0 && !quiet)
        std::cerr << "removed " << stale << " temporary file(s) that a killed run left in " << dir
                  << "\n";
  if (args.resume && run.has_checkpoint) {
    Agreed(comm, [&] { trainer->LoadCheckpoint(LatestCheckpoint(args)); });
    if (lead) rl::TrimProgressCsv(progress, trainer->iteration());
  } else if (lead && fs::exists(progress)) {
    fs::remove(progress);  // killed before its first checkpoint
  }
}

// Trains until the budget, --max-iterations or `stop`; a progress line per iteration unless quiet,
// and the video of the iterations it falls on.
HrlRunResult TrainIterations(const TrainArgs& args, const HrlRunConfig& config,
                             const LoadedSkills& skills, bool quiet, hrl::HrlTrainer* trainer,
                             app::TrainingVideoRecorder* video, const std::atomic<bool>* stop) {
  const bool many_ranks = trainer->ranks() > 1;
  HrlRunResult r;
  r.ran = trainer->Run({.out_dir = args.run_dir,
                        .on_iteration =
                            [&](const hrl::HrlIterationStats& s) {
                              r.last = s;
                              r.comm_s += s.comm_s;
                              r.collect_s += s.collect_s;
                              r.update_s += s.update_s;
                              video->OnIteration(s.iteration, [&] {
                                return app::SnapshotHrlModels(*trainer, config.task, skills);
                              });
                              if (quiet) return;
                              std::cerr << hrl::HrlSummaryLine(s);
                              if (many_ranks) std::cerr << "\n    comm " << s.comm_s << " s";
                              std::cerr << "\n" << std::flush;
                            },
                        .stop = stop,
                        .max_iterations = args.max_iterations});
  return r;
}

void RunHrlTrain(const TrainArgs& args, rl::Collective& comm) {
  const bool lead = comm.rank() == 0;  // writes files and prints
  const bool quiet = args.quiet || !lead;
  const HrlRunStart run = ResolveHrlRun(args, comm);
  const HrlRunConfig& config = run.config;
  // ffmpeg and DIR/videos are checked before the primitives load or anything is written
  app::TrainingVideoRecorder video({.every = lead ? args.video.every : 0,
                                    .dir = (fs::path(args.run_dir) / app::kVideoDir).string(),
                                    .seed = config.hrl.seed,
                                    .max_steps = args.video.max_steps},
                                   quiet ? nullptr : &std::cerr);
  LoadedSkills skills;
  const std::unique_ptr<hrl::HrlTrainer> trainer = MakeHrlTrainer(run, &skills, comm);
  PrepareRunDir(args, run, quiet, trainer.get(), comm);
  if (!quiet) PrintStart(config, run.spec, skills, *trainer, args.run_dir, comm.size());

  std::atomic<bool> stop{false};
  ScopedStopSignals signals(&stop);
  const HrlRunResult r = TrainIterations(args, config, skills, quiet, trainer.get(), &video, &stop);
  FinishVideos(&video, stop.load(), quiet);
  if (!quiet)
    std::cerr << "train: " << (stop.load() ? "stopped by signal" : "done") << " after "
              << trainer->iteration() << " iterations, " << trainer->env_steps()
              << " env steps; checkpoint " << LatestCheckpoint(args) << "\n";
  if (args.json && lead) PrintJsonSummary(run.spec, config, *trainer, r, stop.load());
}

void RunTrain(const TrainArgs& args) {
  if (args.method == "ppo" || args.method == "trpo") {
    RunFlatBaseline(args);
    return;
  }
  hrl::ParseHrlMethod(args.method, "--method");
  RunOnRanks([&](rl::Collective& comm) { RunHrlTrain(args, comm); });
}

}  // namespace

void AddTrainCommand(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  auto* cmd = app.add_subcommand(
      "train",
      "Train transition policies between a complex task's primitives (or a flat baseline)");
  cmd->add_option("--task", args->task, "Complex task (see `skillbridge tasks`)")->required();
  cmd->add_option("--method", args->method, "tp-dense | tp-sparse | tp-task | no-tp | ppo | trpo")
      ->capture_default_str();
  cmd->add_option("--skills", args->skills_dir,
                  "Skills directory with the primitives (default robots/<robot>/skills)");
  AddRunOptions(cmd, args.get(), "Total env-step budget (0: the config's max_iters)",
                "W rollout threads (per rank under mpirun)");
  cmd->add_flag("--resume", args->resume, "Continue from DIR/latest.sbck");
  cmd->add_option("--buffer-capacity", args->buffer_capacity,
                  "Rows per success/failure FIFO per primitive (default 1000000)");
  cmd->add_flag("--no-buffers-in-checkpoint", args->no_buffers_in_checkpoint,
                "Leave the replay buffers out of checkpoints (smaller files; resume restarts "
                "them empty)");
  cmd->add_option("--set", args->sets, "Override key=value[,key=value] (hrl/hrl_config.h keys)");
  AddIterationOptions(cmd, args.get(), 25);
  cmd->add_flag("--json", args->json, "One JSON summary on stdout at the end");
  AddVideoOptions(cmd, &args->video, "deterministic");
  cmd->callback([args, cmd] {
    for (const char* flag : {"--skills", "--buffer-capacity", "--no-buffers-in-checkpoint"})
      if (cmd->count(flag) > 0) args->hrl_only_flags.emplace_back(flag);
    RunTrain(*args);
  });
}

}  // namespace sb::cli
