#include "rl/trainer.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <doctest/doctest.h>

#include "common/atomic_file.h"
#include "common/error.h"
#include "point_mass_env.h"
#include "rl/checkpoint.h"
#include "rl/evaluate.h"

namespace sb::rl {
namespace {

using testing::PointMassConfig;
using testing::PointMassEnv;

EnvFactory PointMass(const PointMassConfig& c = {}) {
  return [c](int) { return std::make_unique<PointMassEnv>(c); };
}

// A fresh directory under the system temp dir, one root per test process, removed at exit.
const std::filesystem::path& TempRoot() {
  struct Root {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("sb_rl_test_" + std::to_string(::getpid()));
    ~Root() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Root root;
  return root.path;
}

std::string TempDir(const std::string& name) {
  const std::filesystem::path p = TempRoot() / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

TrainerConfig SmallConfig(const std::string& algorithm, int workers, int steps) {
  TrainerConfig c;
  c.algorithm = algorithm;
  c.seed = 7;
  c.num_workers = workers;
  c.steps_per_worker = steps;
  c.max_iters = 1000;
  c.save_every = 0;
  return c;
}

// Iterates until the iteration's mean return reaches target; returns the iterations used or -1.
int IterationsToReach(Trainer* trainer, double target, int budget) {
  for (int it = 1; it <= budget; ++it) {
    const IterationStats s = trainer->RunIteration();
    if (s.episodes > 0 && s.mean_return >= target) return it;
  }
  return -1;
}

// Reaching the goal from the centre gives about 10 * E|goal| + 1 ~ 8.6; a random policy gets ~0.
constexpr double kTargetReturn = 7.5;

TEST_CASE("trainer: PPO learns to reach the goal within a bounded number of iterations") {
  TrainerConfig c = SmallConfig("ppo", 1, 2048);
  c.ppo.learning_rate = 1e-3;
  c.lr_decay = false;
  Trainer trainer(c, PointMass());
  PointMassEnv env;
  const EvalResult before = Evaluate(trainer.policy(), &env, 50, true, 99);
  const int used = IterationsToReach(&trainer, kTargetReturn, 40);
  MESSAGE("PPO reached mean return " << kTargetReturn << " after " << used << " iterations");
  CHECK(used > 0);
  const EvalResult after = Evaluate(trainer.policy(), &env, 50, true, 99);
  MESSAGE("deterministic eval: success " << before.success_rate << " -> " << after.success_rate
                                         << ", return " << before.mean_return << " -> "
                                         << after.mean_return);
  CHECK(after.success_rate >= 0.9);
  CHECK(after.mean_return > before.mean_return + 3.0);
}

TEST_CASE("trainer: TRPO learns to reach the goal within a bounded number of iterations") {
  TrainerConfig c = SmallConfig("trpo", 2, 1024);
  Trainer trainer(c, PointMass());
  const int used = IterationsToReach(&trainer, kTargetReturn, 60);
  MESSAGE("TRPO reached mean return " << kTargetReturn << " after " << used << " iterations");
  CHECK(used > 0);
  PointMassEnv env;
  const EvalResult after = Evaluate(trainer.policy(), &env, 50, true, 99);
  CHECK(after.success_rate >= 0.9);
}

struct RunRecord {
  Eigen::VectorXd params;
  std::vector<RunningMeanStd> stats;
  std::vector<std::string> lines;  // CSV lines without the wall-clock columns
};

std::string LineWithoutTimes(const IterationStats& s) {
  IterationStats copy = s;
  copy.wall_s = 0.0;
  copy.steps_per_s = 0.0;
  return CsvLine(copy);
}

RunRecord Record(const Trainer& t, std::vector<std::string> lines) {
  return {t.policy().GetParams(), t.policy().normalizer().stats(), std::move(lines)};
}

void CheckSame(const RunRecord& a, const RunRecord& b) {
  CHECK(a.params == b.params);  // bit for bit
  REQUIRE(a.stats.size() == b.stats.size());
  for (size_t k = 0; k < a.stats.size(); ++k) {
    CHECK(a.stats[k].sum() == b.stats[k].sum());
    CHECK(a.stats[k].sumsq() == b.stats[k].sumsq());
    CHECK(a.stats[k].count() == b.stats[k].count());
  }
  CHECK(a.lines == b.lines);
}

RunRecord RunFor(const TrainerConfig& c, int iterations) {
  Trainer t(c, PointMass());
  std::vector<std::string> lines;
  for (int i = 0; i < iterations; ++i) lines.push_back(LineWithoutTimes(t.RunIteration()));
  return Record(t, lines);
}

TEST_CASE("trainer: (seed, W = 2) twice gives bit-identical runs; another seed does not") {
  for (const char* algorithm : {"ppo", "trpo"}) {
    CAPTURE(algorithm);
    TrainerConfig c = SmallConfig(algorithm, 2, 300);
    const RunRecord a = RunFor(c, 3);
    const RunRecord b = RunFor(c, 3);
    CheckSame(a, b);
    c.seed = 8;
    CHECK(RunFor(c, 3).params != a.params);
  }
}

TEST_CASE("trainer: the number of update threads changes nothing but the speed") {
  for (const char* algorithm : {"ppo", "trpo"}) {
    for (const int workers : {1, 2}) {
      CAPTURE(algorithm);
      CAPTURE(workers);
      TrainerConfig c = SmallConfig(algorithm, workers, 300);
      c.update_threads = 1;
      const RunRecord one = RunFor(c, 3);
      for (const int threads : {0, 2, 3}) {
        c.update_threads = threads;
        CheckSame(RunFor(c, 3), one);
      }
    }
  }
}

TEST_CASE("trainer: resume from a checkpoint continues bit-identically (W = 1 and 2)") {
  const std::string dir = TempDir("resume");
  for (const std::string algorithm : {"ppo", "trpo"})
    for (int workers : {1, 2}) {
      CAPTURE(algorithm);
      CAPTURE(workers);
      // 130 steps per iteration with 50-step episodes: checkpoints fall inside an episode
      const TrainerConfig c = SmallConfig(algorithm, workers, 130);
      const RunRecord uninterrupted = RunFor(c, 6);

      const std::string path = dir + "/" + algorithm + std::to_string(workers) + ".sbck";
      std::vector<std::string> lines;
      {
        Trainer first(c, PointMass());
        for (int i = 0; i < 3; ++i) lines.push_back(LineWithoutTimes(first.RunIteration()));
        first.SaveCheckpoint(path);
      }
      const TrainerConfig stored = Trainer::ReadCheckpointConfig(path);
      CHECK(ConfigToStrings(stored) == ConfigToStrings(c));
      Trainer resumed(stored, PointMass());
      resumed.LoadCheckpoint(path);
      CHECK(resumed.iteration() == 3);
      CHECK(resumed.env_steps() == 3 * 130 * workers);
      for (int i = 0; i < 3; ++i) lines.push_back(LineWithoutTimes(resumed.RunIteration()));
      CheckSame(Record(resumed, lines), uninterrupted);
    }
}

TEST_CASE("trainer: a checkpoint round trip is exact") {
  const std::string dir = TempDir("roundtrip");
  const TrainerConfig c = SmallConfig("ppo", 2, 77);
  Trainer a(c, PointMass());
  a.RunIteration();
  a.RunIteration();
  a.SaveCheckpoint(dir + "/a.sbck");
  Trainer b(c, PointMass());
  b.LoadCheckpoint(dir + "/a.sbck");
  b.SaveCheckpoint(dir + "/b.sbck");
  CHECK(ReadFile(dir + "/a.sbck") == ReadFile(dir + "/b.sbck"));
  CHECK(a.policy().GetParams() == b.policy().GetParams());
}

TEST_CASE("trainer: wrong-task, wrong-shape, corrupted and truncated checkpoints are refused") {
  const std::string dir = TempDir("reject");
  const std::string path = dir + "/ckpt.sbck";
  const TrainerConfig c = SmallConfig("trpo", 1, 60);
  {
    Trainer t(c, PointMass());
    t.RunIteration();
    t.SaveCheckpoint(path);
  }
  SUBCASE("another task") {
    PointMassConfig other;
    other.task = "point-mass-other";
    Trainer t(c, PointMass(other));
    CHECK_THROWS_WITH_AS(t.LoadCheckpoint(path),
                         (path + ": field 'task': value 'point-mass-reach': expected "
                                 "'point-mass-other'")
                             .c_str(),
                         InputError);
  }
  SUBCASE("another observation layout") {
    PointMassConfig other;
    other.include_acc = false;
    Trainer t(c, PointMass(other));
    CHECK_THROWS_WITH_AS(t.LoadCheckpoint(path),
                         (path + ": field 'obs_dim': value '6': expected '4'").c_str(), InputError);
  }
  SUBCASE("another network shape") {
    TrainerConfig wide = c;
    wide.network.hidden_size = 16;
    Trainer t(wide, PointMass());
    CHECK_THROWS_WITH_AS(t.LoadCheckpoint(path), doctest::Contains("field 'policy.pi.layer_sizes'"),
                         InputError);
  }
  SUBCASE("another algorithm") {
    Trainer t(SmallConfig("ppo", 1, 60), PointMass());
    CHECK_THROWS_WITH_AS(t.LoadCheckpoint(path), doctest::Contains("field 'config.algorithm'"),
                         InputError);
  }
  SUBCASE("corrupted and truncated files") {
    const std::string bytes = ReadFile(path);
    std::string corrupted = bytes;
    corrupted[bytes.size() / 3] ^= 0x01;
    WriteFileAtomic(dir + "/corrupted.sbck", corrupted);
    WriteFileAtomic(dir + "/truncated.sbck", bytes.substr(0, bytes.size() / 2));
    Trainer t(c, PointMass());
    CHECK_THROWS_WITH_AS(t.LoadCheckpoint(dir + "/corrupted.sbck"),
                         doctest::Contains((dir + "/corrupted.sbck: field 'checksum'").c_str()),
                         InputError);
    CHECK_THROWS_WITH_AS(t.LoadCheckpoint(dir + "/truncated.sbck"),
                         doctest::Contains((dir + "/truncated.sbck: field 'checksum'").c_str()),
                         InputError);
    CHECK_THROWS_WITH_AS(t.LoadCheckpoint(dir + "/missing.sbck"),
                         doctest::Contains("missing.sbck: cannot open"), InputError);
    CHECK(t.iteration() == 0);  // a refused load changes nothing
  }
}

TEST_CASE("trainer: Run writes the CSV log and checkpoints, honours the stop flag") {
  const std::string dir = TempDir("run");
  TrainerConfig c = SmallConfig("ppo", 1, 64);
  c.save_every = 2;
  c.max_iters = 5;
  Trainer t(c, PointMass());
  std::atomic<bool> stop{false};
  int seen = 0;
  Trainer::RunOptions options;
  options.out_dir = dir;
  options.stop = &stop;
  options.on_iteration = [&](const IterationStats& s) {
    ++seen;
    CHECK(s.iteration == seen);
    if (seen == 3) stop = true;
  };
  CHECK(t.Run(options) == 3);
  CHECK(std::filesystem::exists(dir + "/checkpoint_00002.sbck"));
  CHECK(std::filesystem::exists(dir + "/checkpoint_00003.sbck"));  // saved on stop
  std::ifstream csv(dir + "/progress.csv");
  std::string header, line;
  std::getline(csv, header);
  CHECK(
      header.rfind("iteration,env_steps,wall_s,steps_per_s,mean_return,mean_length,success_rate,kl,"
                   "entropy,value_loss",
                   0) == 0);
  int lines = 0;
  while (std::getline(csv, line)) ++lines;
  CHECK(lines == 3);
  // resume: continues to max_iters and appends
  Trainer again(c, PointMass());
  again.LoadCheckpoint(dir + "/latest.sbck");
  stop = false;
  seen = 3;
  CHECK(again.Run(options) == 2);
  CHECK(again.iteration() == 5);

  // a progress.csv with other columns is refused before anything is appended
  const std::string other = TempDir("run_other_header");
  {
    std::ofstream f(other + "/progress.csv");
    f << "iteration,env_steps,something_else\n1,64,0\n";
  }
  const auto size_before = std::filesystem::file_size(other + "/progress.csv");
  Trainer fresh(c, PointMass());
  Trainer::RunOptions to_other;
  to_other.out_dir = other;
  CHECK_THROWS_WITH_AS(fresh.Run(to_other), doctest::Contains("progress.csv: its header"),
                       InputError);
  CHECK(fresh.iteration() == 0);
  CHECK(std::filesystem::file_size(other + "/progress.csv") == size_before);
}

TEST_CASE(
    "rollout: time-limit ends are truncations with a bootstrap value; episodes straddle segments") {
  PointMassConfig never;
  never.goal_radius = 0.0;  // never reached
  never.max_episode_steps = 10;
  PointMassEnv spec_env(never);
  Rng init(1);
  const ActorCritic ac(spec_env.spec(), DefaultInputGroups(spec_env.spec()), NetworkConfig{},
                       &init);
  RolloutWorker worker(0, std::make_unique<PointMassEnv>(never), 5);
  Segment s;
  worker.Collect(ac, 25, &s);
  REQUIRE(s.episodes.size() == 2);
  CHECK(s.episodes[0].length == 10);
  for (int t = 0; t < 25; ++t) {
    CHECK(!s.gae.terminated[t]);
    CHECK(s.gae.truncated[t] == (t == 9 || t == 19));
  }
  CHECK(s.gae.bootstrap_values[9] != 0.0);
  CHECK(s.obs.col(10).head(2).isZero());  // a new episode starts at the origin
  // the next segment continues the episode in progress (5 steps in)
  CHECK(worker.GetState().actions.size() == 5 * 2);
  worker.Collect(ac, 5, &s);
  REQUIRE(s.episodes.size() == 1);
  CHECK(s.episodes[0].length == 10);
}

TEST_CASE("trainer config: Visit lists every field once; bad settings are InputErrors") {
  TrainerConfig c;
  const auto fields = ConfigToStrings(c);
  CHECK(fields.size() > 40);
  TrainerConfig d;
  for (const auto& [k, v] : fields) SetConfigField("test", k, v, &d);
  CHECK(ConfigToStrings(d) == fields);
  SetConfigField("run.toml", "ppo.clip_param", "0.1", &d);
  CHECK(d.ppo.clip_param == 0.1);
  CHECK_THROWS_WITH_AS(SetConfigField("run.toml", "ppo.clip", "0.1", &d),
                       "run.toml: field 'ppo.clip': unknown setting", InputError);
  CHECK_THROWS_WITH_AS(SetConfigField("run.toml", "num_workers", "4x", &d),
                       "run.toml: field 'num_workers': value '4x': not a valid integer",
                       InputError);
  d.algorithm = "sac";
  CHECK_THROWS_WITH_AS(d.Validate(), doctest::Contains("field 'algorithm': value 'sac'"),
                       InputError);
}

}  // namespace
}  // namespace sb::rl

namespace sb::rl {
namespace {

TEST_CASE("trainer: LoadPolicy restores the policy of a checkpoint for evaluation") {
  const std::string dir = TempDir("policy");
  Trainer t(SmallConfig("ppo", 1, 100), PointMass());
  t.RunIteration();
  t.SaveCheckpoint(dir + "/p.sbck");
  PointMassEnv env;
  const ActorCritic loaded = Trainer::LoadPolicy(dir + "/p.sbck", env.spec());
  CHECK(loaded.GetParams() == t.policy().GetParams());
  CHECK(loaded.normalizer().stats()[0].sum() == t.policy().normalizer().stats()[0].sum());
  const EvalResult a = Evaluate(loaded, &env, 5, false, 3);
  const EvalResult b = Evaluate(t.policy(), &env, 5, false, 3);
  CHECK(a.mean_return == b.mean_return);
  CHECK(a.std_return >= 0.0);
  PointMassConfig other;
  other.task = "elsewhere";
  CHECK_THROWS_WITH_AS(Trainer::LoadPolicy(dir + "/p.sbck", PointMassEnv(other).spec()),
                       doctest::Contains("field 'task'"), InputError);
  CHECK(CheckpointReader::Open(dir + "/p.sbck").Describe().find("policy.pi.params float64[") !=
        std::string::npos);
}

}  // namespace
}  // namespace sb::rl

namespace sb::rl {
namespace {

// Not run by default (--no-skip runs it): the learner's cost at the reference's sizes, on the
// physics-free point mass, so the figures are rollout bookkeeping plus the update.
TEST_CASE("bench: reference-size iterations (W = 4, 10000 steps per worker)" * doctest::skip()) {
  for (const char* algorithm : {"trpo", "ppo"}) {
    TrainerConfig c;
    c.algorithm = algorithm;
    Trainer t(c, PointMass());
    for (int i = 0; i < 3; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      const IterationStats s = t.RunIteration();
      const double dt =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      MESSAGE(std::string(algorithm)
              << " iteration " << s.iteration << ": " << dt << " s, " << s.steps_per_s
              << " env steps/s, mean return " << s.mean_return << ", kl " << s.update.kl);
    }
  }
}

}  // namespace
}  // namespace sb::rl

namespace sb::rl {
namespace {

TEST_CASE("trainer config: the defaults are the reference's (algorithms.md 3.6, appendix B)") {
  const TrainerConfig c;
  CHECK(c.algorithm == "trpo");  // primitives are trained with TRPO
  CHECK(c.num_workers == 4);
  CHECK(c.steps_per_worker == 10000);
  CHECK(c.max_iters == 10001);
  CHECK(c.gamma == 0.99);
  CHECK(c.lr_decay);
  CHECK(c.exclude_groups == "acc");
  CHECK(c.save_every == 100);
  CHECK(c.network.hidden_layers == 2);
  CHECK(c.network.hidden_size == 32);
  CHECK(c.network.activation == "tanh");
  CHECK(c.ppo.clip_param == 0.2);
  CHECK(c.ppo.epochs == 10);
  CHECK(c.ppo.minibatch_size == 64);
  CHECK(c.ppo.learning_rate == 1e-4);
  CHECK(c.ppo.entropy_coef == 0.0);
  CHECK(c.ppo.gae_lambda == 0.95);
  CHECK(c.ppo.adam.grad_clip == 0.0);
  CHECK(c.trpo.max_kl == 0.01);
  CHECK(c.trpo.cg_iters == 10);
  CHECK(c.trpo.cg_damping == 0.1);
  CHECK(c.trpo.fvp_subsample == 5);
  CHECK(c.trpo.gae_lambda == 0.98);
  CHECK(c.trpo.vf_stepsize == 1e-3);
  CHECK(c.trpo.vf_iters == 5);
  CHECK(c.trpo.vf_minibatch_size == 64);
  CHECK(c.trpo.line_search_steps == 10);
  CHECK(c.trpo.kl_accept_factor == 1.5);
  CHECK(c.trpo.vf_adam.beta1 == 0.9);
}

TEST_CASE("trainer: InitPolicyFrom warm-starts a fresh run from another run's policy") {
  const std::string dir = TempDir("warm");
  Trainer donor(SmallConfig("trpo", 2, 100), PointMass());
  donor.RunIteration();
  donor.SaveCheckpoint(dir + "/donor.sbck");
  // another algorithm and worker count: only the policy, value net and normaliser are taken
  Trainer warm(SmallConfig("ppo", 1, 100), PointMass());
  warm.InitPolicyFrom(dir + "/donor.sbck");
  CHECK(warm.policy().GetParams() == donor.policy().GetParams());
  CHECK(warm.policy().normalizer().stats()[0].count() ==
        donor.policy().normalizer().stats()[0].count());
  CHECK(warm.iteration() == 0);
  warm.RunIteration();  // trains on from there
  CHECK(warm.policy().GetParams() != donor.policy().GetParams());
  // other network settings: refused, naming the field, and the trainer keeps its own policy
  TrainerConfig narrow = SmallConfig("ppo", 1, 100);
  narrow.network.hidden_size = 16;
  Trainer other(narrow, PointMass());
  const Eigen::VectorXd before = other.policy().GetParams();
  CHECK_THROWS_WITH_AS(other.InitPolicyFrom(dir + "/donor.sbck"),
                       doctest::Contains("field 'policy.pi.layer_sizes'"), InputError);
  CHECK(other.policy().GetParams() == before);
}

TEST_CASE("trainer: a warm start with its own log sigma changes only the log sigma") {
  const std::string dir = TempDir("warm-logstd");
  Trainer donor(SmallConfig("trpo", 2, 100), PointMass());
  donor.RunIteration();
  donor.SaveCheckpoint(dir + "/donor.sbck");
  Trainer narrow(SmallConfig("trpo", 2, 100), PointMass());
  narrow.InitPolicyFrom(dir + "/donor.sbck", -2.5);
  CHECK((narrow.policy().logstd().array() == -2.5).all());
  CHECK(narrow.policy().pi().params() == donor.policy().pi().params());
  CHECK(narrow.policy().vf().params() == donor.policy().vf().params());
  CHECK(donor.policy().logstd() != narrow.policy().logstd());
}

TEST_CASE("trainer: a warm start from another task's policy that reads fewer groups") {
  const std::string dir = TempDir("warm-widen");
  // the donor: another task of the same robot, its policy reading only "joint"
  PointMassConfig other_task;
  other_task.task = "point-mass-other";
  TrainerConfig narrow_inputs = SmallConfig("trpo", 2, 100);
  narrow_inputs.input_groups = "joint";
  Trainer donor(narrow_inputs, PointMass(other_task));
  donor.RunIteration();
  donor.SaveCheckpoint(dir + "/donor.sbck");

  Trainer warm(SmallConfig("trpo", 2, 100), PointMass());  // reads goal, joint
  const ActorCritic fresh = warm.policy();
  warm.InitPolicyFrom(dir + "/donor.sbck");
  const ActorCritic& ac = warm.policy();
  REQUIRE(ac.input_groups() == std::vector<std::string>{"goal", "joint"});
  // goal's columns (inputs 0-1) are zero, joint's (2-3) are the donor's
  CHECK(ac.pi().W(0).leftCols(2).isZero(0.0));
  CHECK(ac.vf().W(0).leftCols(2).isZero(0.0));
  CHECK(ac.pi().W(0).rightCols(2) == donor.policy().pi().W(0));
  CHECK(ac.pi().W(1) == donor.policy().pi().W(1));
  CHECK(ac.logstd() == donor.policy().logstd());
  CHECK(ac.normalizer().stats()[1].sum() == donor.policy().normalizer().stats()[0].sum());
  CHECK(ac.normalizer().stats()[0].count() == fresh.normalizer().stats()[0].count());
  // so it acts and values exactly as the donor does, whatever the goal
  ActorCritic::ActWorkspace ws_warm, ws_donor;
  Eigen::VectorXd a_warm(2), a_donor(2);
  for (const double goal : {-0.7, 0.0, 0.9}) {
    Eigen::VectorXd obs(6);
    obs << 0.3, -0.2, goal, -goal, 0.5, 0.5;
    const double v_warm = ac.Act(obs, true, nullptr, &ws_warm, a_warm);
    const double v_donor = donor.policy().Act(obs, true, nullptr, &ws_donor, a_donor);
    CHECK(a_warm == a_donor);
    CHECK(v_warm == v_donor);
  }
  warm.RunIteration();  // and trains on from there
  CHECK(!warm.policy().pi().W(0).leftCols(2).isZero(0.0));

  // a donor reading a group this run's policy does not: refused, naming the field
  Trainer wide_donor(SmallConfig("trpo", 2, 100), PointMass(other_task));
  wide_donor.SaveCheckpoint(dir + "/wide.sbck");
  Trainer joint_only(narrow_inputs, PointMass());
  const Eigen::VectorXd before = joint_only.policy().GetParams();
  CHECK_THROWS_WITH_AS(joint_only.InitPolicyFrom(dir + "/wide.sbck"),
                       doctest::Contains("field 'policy.input_groups'"), InputError);
  CHECK(joint_only.policy().GetParams() == before);
}

}  // namespace
}  // namespace sb::rl
