// skillbridge bench env: env steps per second of a task under precomputed smooth-noise actions
// (never constant), next to the raw physics rate of the same robot on a bare floor from the same
// run (bench physics' loop, expressed per env step = 4 substeps).
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli/bench_jaco_mujoco.h"
#include "cli/bench_physics.h"
#include "cli/commands.h"
#include "common/paths.h"
#include "physics/urdf_loader.h"
#include "tasks/registry.h"
#include "tasks/task_options.h"

namespace sb::cli {
namespace {

constexpr int kSubstepsPerEnvStep = 4;

struct BenchEnvArgs {
  std::string task = "walker-forward";
  int steps = 5000;  // timed env steps per repeat
  int repeats = 5;
  int warmup = 200;  // env steps before timing
  uint64_t seed = 1;
  std::string reward = "sparse";
  int threads = 1;  // > 1: that many envs stepped at once, one per thread
  bool json = false;
};

// One repeat on one env: warm-up, then the timed steps; returns seconds, counts resets.
double TimeSteps(env::Env* env, const std::vector<Eigen::VectorXd>& actions, int warmup, int steps,
                 uint64_t episode_seed, int* resets) {
  env->Reset(episode_seed);
  for (int i = 0; i < warmup; ++i) {
    const env::StepResult s = env->Step(actions[i]);
    if (s.terminated || s.truncated) env->Reset(++episode_seed);
  }
  *resets = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int i = warmup; i < warmup + steps; ++i) {
    const env::StepResult s = env->Step(actions[i]);
    if (s.terminated || s.truncated) {
      env->Reset(++episode_seed);  // inside the timed loop, as a learner would see it
      ++*resets;
    }
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct ThreadedRates {
  std::vector<double> slowest;  // all threads' steps over the slowest thread's time (a barrier)
  std::vector<double> sum;      // the sum of the threads' own rates (no barrier)
};

// Env steps per second of `threads` envs stepped at once in one process (each its own env and
// episode seeds), per repeat.
ThreadedRates MeasureThreaded(const BenchEnvArgs& args,
                              const std::vector<Eigen::VectorXd>& actions) {
  std::vector<std::unique_ptr<env::Env>> envs;
  for (int t = 0; t < args.threads; ++t)
    envs.push_back(tasks::MakeTask(args.task, tasks::MakeTaskOptions(args.reward, {}, false)));
  ThreadedRates rates;
  for (int r = 0; r < args.repeats; ++r) {
    std::vector<double> seconds(args.threads);
    std::vector<int> resets(args.threads);
    std::vector<std::thread> pool;
    for (int t = 0; t < args.threads; ++t)
      pool.emplace_back([&, t] {
        const uint64_t seed = args.seed * 1000 + static_cast<uint64_t>(r) * 100 + 50 * t;
        seconds[t] = TimeSteps(envs[t].get(), actions, args.warmup, args.steps, seed, &resets[t]);
      });
    for (std::thread& th : pool) th.join();
    rates.slowest.push_back(args.threads * args.steps /
                            *std::max_element(seconds.begin(), seconds.end()));
    double sum = 0.0;
    for (const double s : seconds) sum += args.steps / s;
    rates.sum.push_back(sum);
  }
  return rates;
}

void RunBenchEnv(const BenchEnvArgs& args) {
  auto env = tasks::MakeTask(args.task, tasks::MakeTaskOptions(args.reward, {}, false));
  const env::EnvSpec& spec = env->spec();
  const auto actions = SmoothNoiseControls(args.warmup + args.steps, spec.act_dim, 1, args.seed);

  std::vector<double> rates;
  int resets = 0;
  for (int r = 0; r < args.repeats; ++r) {
    const uint64_t episode_seed = args.seed * 1000 + static_cast<uint64_t>(r) * 100;
    rates.push_back(args.steps /
                    TimeSteps(env.get(), actions, args.warmup, args.steps, episode_seed, &resets));
  }
  const Spread env_rate = SpreadOf(rates);
  const ThreadedRates threaded_rates =
      args.threads > 1 ? MeasureThreaded(args, actions) : ThreadedRates{rates, rates};
  const Spread threaded = SpreadOf(threaded_rates.slowest);
  const Spread threaded_sum = SpreadOf(threaded_rates.sum);

  PhysicsBenchConfig pc;
  pc.substeps = args.steps * kSubstepsPerEnvStep;
  pc.repeats = args.repeats;
  pc.warmup = args.warmup * kSubstepsPerEnvStep;
  pc.hold = kSubstepsPerEnvStep;
  pc.seed = args.seed;
  const physics::RobotModel model =
      physics::LoadUrdfFile(RepoPath("robots/" + spec.robot + "/" + spec.robot + ".urdf"));
  const PhysicsBenchResult phys = BenchBullet(model, pc);
  const double physics_env_rate = phys.substeps_per_s_median / kSubstepsPerEnvStep;
  // Jaco tasks: the reference-equivalent scene in MuJoCo, same actions (bench_jaco_mujoco.h)
  const bool jaco_baseline = IsJacoTask(spec.task) && HaveMujoco();
  const JacoBaseline jaco = jaco_baseline
                                ? BenchJacoBaseline(spec.task, actions, args.warmup, args.steps,
                                                    args.repeats, args.seed * 1000)
                                : JacoBaseline{};

  if (args.json) {
    nlohmann::json j{{"task", spec.task},
                     {"env_steps_per_s", env_rate.median},
                     {"env_steps_per_s_min", env_rate.min},
                     {"env_steps_per_s_max", env_rate.max},
                     {"physics_env_steps_per_s", physics_env_rate},
                     {"substeps_per_env_step", kSubstepsPerEnvStep},
                     {"env_over_physics", env_rate.median / physics_env_rate},
                     {"resets_in_last_repeat", resets},
                     {"steps", args.steps},
                     {"repeats", args.repeats},
                     {"threads", args.threads},
                     {"precision", "double"}};
    if (args.threads > 1) {
      j["threaded_env_steps_per_s"] = threaded.median;
      j["threaded_over_one_thread"] = threaded.median / env_rate.median;
      j["threaded_sum_of_thread_rates"] = threaded_sum.median;
    }
    if (jaco_baseline) AddJacoBaseline(jaco, &j);
    std::cout << j.dump() << "\n";
    return;
  }
  std::cout << "bench env: task " << spec.task << ", " << args.steps << " env steps x "
            << args.repeats << " repeats, one thread, smooth-noise actions (seed " << args.seed
            << "), resets inside the timed loop (" << resets << " in the last repeat)\n";
  std::cout << std::fixed << std::setprecision(0) << "  env steps/s            " << env_rate.median
            << "  (min " << env_rate.min << ", max " << env_rate.max
            << "; = " << env_rate.median * kSubstepsPerEnvStep << " substeps/s, 4 per env step)\n"
            << "  physics env steps/s    " << physics_env_rate << "  ("
            << phys.substeps_per_s_median << " substeps/s / 4; bare robot on a floor)\n"
            << std::setprecision(2) << "  env / physics          "
            << env_rate.median / physics_env_rate << "\n";
  if (args.threads > 1)
    std::cout << std::setprecision(0) << "  " << args.threads << " threads at once    "
              << threaded.median << " env steps/s in all  (min " << threaded.min << ", max "
              << threaded.max << "; slowest thread's time) = " << std::setprecision(2)
              << threaded.median / env_rate.median << " x one thread; the threads' own rates add "
              << std::setprecision(0) << "up to " << threaded_sum.median << "\n";
  if (jaco_baseline) PrintJacoBaseline(jaco, std::cout);
}

}  // namespace

void AddBenchEnvCommand(CLI::App& bench) {
  auto args = std::make_shared<BenchEnvArgs>();
  auto* cmd =
      bench.add_subcommand("env", "Env steps per second of a task, next to the raw physics rate");
  cmd->add_option("--task", args->task, "Task name")->capture_default_str();
  cmd->add_option("--steps", args->steps, "Timed env steps per repeat")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--repeats", args->repeats, "Repeats (min/median/max)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", args->seed, "Seed of the action noise and episodes")
      ->capture_default_str();
  cmd->add_option("--reward", args->reward, "Complex tasks: sparse | dense")->capture_default_str();
  cmd->add_option("--threads", args->threads,
                  "Also step this many envs at once, one per thread (in-process scaling)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--json", args->json, "One JSON object");
  cmd->callback([args] { RunBenchEnv(*args); });
}

}  // namespace sb::cli
