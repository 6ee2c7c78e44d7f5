// skillbridge train: the paper's method and its baselines on a complex task.
//   --method tp-dense | tp-sparse | tp-task: transition policies (and, for tp-dense/tp-sparse,
//     proximity predictors) trained between the frozen primitives of --skills (rl/hrl_trainer.h),
//     into a run directory (cli/eval_hrl.h) that `skillbridge eval --run DIR` evaluates;
//   --method no-tp: nothing to train; writes the run directory so `eval` runs the primitives back
//     to back;
//   --method ppo | trpo: the flat baselines, which are `train-skill` on the complex task with
//     --reward dense; this command re-executes the binary as that command, so both run the same
//     code (PPO with the reference scripts' learning rate 3e-4).
// --video-every K: every K iterations one evaluation episode of the current transition policies
// (deterministic) through the composite controller into DIR/videos/iter_NNNNN.mp4, recorded on a
// background thread (app/training_video.h; passed on to train-skill for ppo | trpo).
// SIGINT/SIGTERM finish the iteration in progress, write a checkpoint and exit 0; --resume
// continues from DIR/latest.sbck (buffers included unless the run was started with
// --no-buffers-in-checkpoint, in which case they restart empty).
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/training_video.h"
#include "cli/commands.h"
#include "cli/eval_hrl.h"
#include "cli/stop_signals.h"
#include "cli/video_args.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "env/config_parse.h"
#include "rl/hrl_trainer.h"
#include "rl/run_dir.h"
#include "rl/skill_library.h"
#include "tasks/registry.h"

namespace sb::cli {
namespace {

namespace fs = std::filesystem;

struct TrainArgs {
  std::string task;
  std::string method = "tp-dense";
  std::string skills_dir;  // empty = robots/<robot>/skills
  int64_t steps = 0;       // 0 = the config's max_iters
  int workers = 4;
  uint64_t seed = 123;
  std::string run_dir;
  bool resume = false;
  int64_t buffer_capacity = 0;  // 0 = the config's (1e6)
  bool no_buffers_in_checkpoint = false;
  std::vector<std::string> sets;
  int checkpoint_every = 0;
  int max_iterations = -1;
  bool quiet = false;
  bool json = false;
  VideoArgs video;
};

// ppo | trpo: become `skillbridge train-skill ... --reward dense`.
[[noreturn]] void ExecFlatBaseline(const TrainArgs& args) {
  std::vector<std::string> argv = {"skillbridge", "train-skill",
                                   "--task",      args.task,
                                   "--algo",      args.method,
                                   "--reward",    "dense",
                                   "--workers",   std::to_string(args.workers),
                                   "--seed",      std::to_string(args.seed),
                                   "--run",       args.run_dir};
  if (args.steps > 0) argv.insert(argv.end(), {"--steps", std::to_string(args.steps)});
  if (args.resume) argv.push_back("--resume");
  if (args.method == "ppo") argv.insert(argv.end(), {"--set", "ppo.learning_rate=3e-4"});
  for (const std::string& s : args.sets) argv.insert(argv.end(), {"--set", s});
  if (args.checkpoint_every > 0)
    argv.insert(argv.end(), {"--checkpoint-every", std::to_string(args.checkpoint_every)});
  if (args.max_iterations >= 0)
    argv.insert(argv.end(), {"--max-iterations", std::to_string(args.max_iterations)});
  if (args.quiet) argv.push_back("--quiet");
  if (args.json) argv.push_back("--json");
  if (args.video.every != 0)
    argv.insert(argv.end(), {"--video-every", std::to_string(args.video.every), "--video-max-steps",
                             std::to_string(args.video.max_steps)});
  std::vector<char*> c;
  for (std::string& a : argv) c.push_back(a.data());
  c.push_back(nullptr);
  std::cout << std::flush;
  std::cerr << std::flush;
  execv("/proc/self/exe", c.data());
  throw InputError(std::string("train: cannot run train-skill (execv /proc/self/exe failed)"));
}

HrlRunConfig ResolveConfig(const TrainArgs& args, const env::EnvSpec& spec) {
  HrlRunConfig c;
  c.task = args.task;
  c.skills_dir = args.skills_dir.empty() ? rl::DefaultSkillsDir(spec.robot) : args.skills_dir;
  c.skills_dir = fs::absolute(c.skills_dir).lexically_normal().string();
  c.hrl.method = args.method;
  c.hrl.num_workers = args.workers;
  c.hrl.seed = args.seed;
  if (args.buffer_capacity > 0) c.hrl.buffer_capacity = args.buffer_capacity;
  if (args.no_buffers_in_checkpoint) c.hrl.buffers_in_checkpoint = false;
  if (args.checkpoint_every > 0) c.hrl.save_every = args.checkpoint_every;
  for (const std::string& s : args.sets)
    for (const env::ConfigOverride& item : env::ParseConfigList(s, "--set"))
      rl::SetHrlConfigField(env::OverrideLocation(item), item.key, item.value, &c.hrl);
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
  const auto fa = rl::HrlConfigToStrings(a.hrl), fb = rl::HrlConfigToStrings(b.hrl);
  for (size_t i = 0; i < fa.size(); ++i) cmp(fa[i].first, fa[i].second, fb[i].second);
  return out;
}

void RunHrlTrain(const TrainArgs& args) {
  const tasks::TaskEntry& entry = tasks::FindTask(args.task);
  if (!entry.complex)
    throw InputError("--task: value '" + args.task + "': a primitive; `train` takes a complex " +
                     "task (train primitives with `train-skill`)");
  const env::EnvSpec spec = entry.spec(tasks::TaskOptions{});
  HrlRunConfig config = ResolveConfig(args, spec);
  const std::string config_path = args.run_dir + "/" + rl::kRunConfigFile;
  const std::string latest = args.run_dir + "/" + rl::kLatestCheckpointFile;
  const bool has_checkpoint = fs::exists(latest);
  if (!args.resume && (has_checkpoint || fs::exists(config_path)))
    throw InputError(args.run_dir + ": already holds a run; pass --resume to continue it, or " +
                     "choose another --run directory");
  if (args.resume && fs::exists(config_path)) {
    const HrlRunConfig stored = ReadHrlRunConfig(args.run_dir);
    const std::string diffs = Differences(stored, config);
    if (!diffs.empty())
      throw InputError(config_path + ": --resume with a different configuration (key: run's " +
                       "value vs this command's):" + diffs);
    if (args.steps == 0) {  // keep the run's budget
      config.hrl.max_env_steps = stored.hrl.max_env_steps;
      config.hrl.max_iters = stored.hrl.max_iters;
    }
  }

  // ffmpeg and DIR/videos are checked before the primitives load or anything is written
  app::TrainingVideoRecorder video({.every = args.video.every,
                                    .dir = (fs::path(args.run_dir) / app::kVideoDir).string(),
                                    .seed = config.hrl.seed,
                                    .max_steps = args.video.max_steps},
                                   args.quiet ? nullptr : &std::cerr);
  // the primitives (and their initiation sets) once; each worker gets its own env and wrappers
  const bool predictors = rl::UsesPredictors(config.hrl.Method());
  const LoadedSkills skills = LoadSkillsFor(spec, config.skills_dir, predictors);
  rl::HrlTrainer trainer(
      config.hrl, [&](int) { return MakeHrlWorkerParts(config.task, skills); },
      predictors ? skills.initiation_sets : std::vector<Eigen::MatrixXd>{});
  trainer.set_metadata({{"skills", config.skills_dir}});
  fs::create_directories(args.run_dir);
  WriteFileAtomic(config_path, FormatHrlRunConfig(config));
  if (args.resume && has_checkpoint) {
    trainer.LoadCheckpoint(latest);
    rl::TrimProgressCsv(args.run_dir + "/progress.csv", trainer.iteration());
  } else if (fs::exists(args.run_dir + "/progress.csv")) {
    fs::remove(args.run_dir + "/progress.csv");  // killed before its first checkpoint
  }

  if (!args.quiet) {
    if (!rl::UsesTransitions(config.hrl.Method()))
      std::cerr << "train: no-tp trains nothing; this writes the run for `skillbridge eval`\n";
    std::cerr << "train: task " << spec.task << " v" << spec.version << ", method "
              << config.hrl.method << ", W = " << config.hrl.num_workers
              << " x >= " << config.hrl.steps_per_worker << " steps per iteration, budget "
              << (config.hrl.max_env_steps > 0
                      ? std::to_string(config.hrl.max_env_steps) + " env steps"
                      : std::to_string(config.hrl.max_iters) + " iterations")
              << ", seed " << config.hrl.seed << ", buffers " << config.hrl.buffer_capacity
              << " rows per FIFO" << (config.hrl.buffers_in_checkpoint ? "" : " (not checkpointed)")
              << ", run " << args.run_dir
              << (trainer.iteration() > 0
                      ? ", resumed at iteration " + std::to_string(trainer.iteration())
                      : std::string())
              << "\n";
    for (const std::string& n : skills.notes) std::cerr << "  " << n << "\n";
  }
  std::atomic<bool> stop{false};
  ScopedStopSignals signals(&stop);
  rl::HrlIterationStats last;
  int ran = 0;
  ran = trainer.Run({.out_dir = args.run_dir,
                     .on_iteration =
                         [&](const rl::HrlIterationStats& s) {
                           last = s;
                           video.OnIteration(s.iteration, [&] {
                             return app::SnapshotHrlModels(trainer, config.task, skills);
                           });
                           if (!args.quiet)
                             std::cerr << rl::HrlSummaryLine(s) << "\n" << std::flush;
                         },
                     .stop = &stop,
                     .max_iterations = args.max_iterations});
  if (video.enabled()) {
    if (!args.quiet && video.busy())
      std::cerr << "train: " << (stop.load() ? "discarding" : "finishing")
                << " the video in progress\n";
    stop.load() ? video.Cancel() : video.Finish();
    const app::TrainingVideoRecorder::Stats v = video.stats();
    if (!args.quiet)
      std::cerr << "train: videos in " << video.options().dir << ": " << v.written << " written, "
                << v.skipped << " skipped (recorder busy), " << v.failed << " failed, "
                << v.cancelled << " discarded\n";
  }
  if (!args.quiet)
    std::cerr << "train: " << (stop.load() ? "stopped by signal" : "done") << " after "
              << trainer.iteration() << " iterations, " << trainer.env_steps()
              << " env steps; checkpoint " << latest << "\n";
  if (args.json)
    std::cout << nlohmann::json{{"task", spec.task},
                                {"method", config.hrl.method},
                                {"iterations", trainer.iteration()},
                                {"iterations_this_call", ran},
                                {"env_steps", trainer.env_steps()},
                                {"mean_successes", ran > 0 && std::isfinite(last.mean_successes)
                                                       ? nlohmann::json(last.mean_successes)
                                                       : nlohmann::json(nullptr)},
                                {"stopped_by_signal", stop.load()}}
                     .dump()
              << "\n";
}

void RunTrain(const TrainArgs& args) {
  if (args.method == "ppo" || args.method == "trpo") ExecFlatBaseline(args);
  rl::ParseHrlMethod(args.method, "--method");
  RunHrlTrain(args);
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
  cmd->add_option("--steps", args->steps, "Total env-step budget (0: the config's max_iters)")
      ->capture_default_str();
  cmd->add_option("--workers", args->workers, "W rollout threads")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", args->seed, "Run seed")->capture_default_str();
  cmd->add_option("--run", args->run_dir, "Run directory (created)")->required();
  cmd->add_flag("--resume", args->resume, "Continue from DIR/latest.sbck");
  cmd->add_option("--buffer-capacity", args->buffer_capacity,
                  "Rows per success/failure FIFO per primitive (default 1000000)");
  cmd->add_flag("--no-buffers-in-checkpoint", args->no_buffers_in_checkpoint,
                "Leave the replay buffers out of checkpoints (smaller files; resume restarts "
                "them empty)");
  cmd->add_option("--set", args->sets, "Override key=value[,key=value] (rl/hrl_config.h keys)");
  cmd->add_option("--checkpoint-every", args->checkpoint_every,
                  "Iterations between checkpoints (0: the config's save_every, 25)");
  cmd->add_option("--max-iterations", args->max_iterations,
                  "Run at most this many iterations in this call (-1: no limit)")
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "No progress lines on stderr");
  cmd->add_flag("--json", args->json, "One JSON summary on stdout at the end");
  AddVideoOptions(cmd, &args->video, "deterministic");
  cmd->callback([args] { RunTrain(*args); });
}

}  // namespace sb::cli
