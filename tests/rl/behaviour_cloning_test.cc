// Behaviour cloning (rl/behaviour_cloning.h) and demonstrations (rl/demonstrations.h) on the
// point mass, with a linear expert a = gain * (goal - position); and the cloned policy as a
// trainer checkpoint that a warm start (train-skill --init-from) takes.
#include "rl/behaviour_cloning.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include <doctest/doctest.h>

#include "common/error.h"
#include "point_mass_env.h"
#include "rl/evaluate.h"
#include "rl/trainer.h"
#include "support/small_run.h"

namespace sb::rl {
namespace {

using testing::PointMassEnv;

DemoController LinearExpert(double gain) {
  return {"linear", [](const Eigen::VectorXd&) {},
          [gain](const Eigen::VectorXd& obs) -> Eigen::VectorXd {
            return gain * obs.segment(2, 2);  // the "goal" group: goal - position
          }};
}

Demonstrations Collect(double gain, int episodes, uint64_t seed, double noise = 0.0,
                       double gamma = 0.99) {
  PointMassEnv env;
  return CollectDemonstrations(
      &env, LinearExpert(gain),
      {.episodes = episodes, .seed = seed, .gamma = gamma, .action_noise = noise});
}

ActorCritic FreshPolicy(uint64_t seed = 3) {
  PointMassEnv env;
  Rng rng(seed);
  return ActorCritic(env.spec(), DefaultInputGroups(env.spec(), {"acc"}), NetworkConfig{}, &rng);
}

BcConfig SmallBc() {
  BcConfig c;
  c.epochs = 100;
  c.minibatch = 64;
  c.seed = 5;
  return c;
}

std::string TempFile(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("sb_bc_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

TEST_CASE("demonstrations: only successful episodes are kept, with their discounted returns") {
  // gain 0.5 is too slow for goals far from the start within 50 steps: some episodes fail
  const Demonstrations d = Collect(0.5, 60, 1, 0.0, /*gamma=*/1.0);
  CHECK(d.attempted == 60);
  CHECK(d.kept > 0);
  CHECK(d.kept < d.attempted);
  REQUIRE(static_cast<int>(d.episode_lengths.size()) == d.kept);
  int start = 0, total = 0;
  for (int e = 0; e < d.kept; ++e) {
    // with gamma = 1 the return from an episode's first step is the episode's return
    CHECK(d.returns[start] == doctest::Approx(d.episode_returns[e]).epsilon(1e-12));
    CHECK(d.episode_lengths[e] <= 50);
    start += d.episode_lengths[e];
    total += d.episode_lengths[e];
  }
  CHECK(d.size() == total);
  CHECK(d.obs.rows() == 6);
  CHECK(d.actions.rows() == 2);
}

TEST_CASE("demonstrations: seeded; executed-action noise leaves the recorded labels clean") {
  const Demonstrations a = Collect(0.8, 10, 1), b = Collect(0.8, 10, 1), c = Collect(0.8, 10, 2);
  CHECK(a.obs == b.obs);
  CHECK(a.actions == b.actions);
  CHECK(a.returns == b.returns);
  CHECK(a.obs.cols() != c.obs.cols());  // other goals, other lengths
  const Demonstrations noisy = Collect(0.8, 10, 1, /*noise=*/0.3);
  REQUIRE(noisy.kept > 0);
  CHECK(noisy.obs.cols() != a.obs.cols());
  // each label is the expert's action at the recorded observation
  const Eigen::MatrixXd expert = 0.8 * noisy.obs.middleRows(2, 2);
  CHECK((noisy.actions - expert).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("demonstrations: DAgger keeps every episode the actor runs, labelled by the expert") {
  PointMassEnv env;
  // the actor moves at half the expert's gain: slower, so some episodes time out
  const DemoActor actor = [](const Eigen::VectorXd& obs) -> Eigen::VectorXd {
    return 0.4 * obs.segment(2, 2);
  };
  const Demonstrations d =
      CollectLabelledByController(&env, LinearExpert(0.8), actor, {.episodes = 40, .seed = 3});
  CHECK(d.attempted == 40);
  CHECK(d.kept == 40);
  int timed_out = 0;
  for (int length : d.episode_lengths) timed_out += length == 50;
  CHECK(timed_out > 0);
  CHECK((d.actions - 0.8 * d.obs.middleRows(2, 2)).cwiseAbs().maxCoeff() == 0.0);
  // the visited states are the actor's: replay the first episode by hand
  Rng seeds(MixSeed(3, kDemoStream));
  Eigen::VectorXd obs = env.Reset(seeds.NextU64());
  for (int t = 0; t < d.episode_lengths[0]; ++t) {
    CHECK(d.obs.col(t) == obs);
    obs = env.Step(actor(obs)).obs;
  }
  const Demonstrations own = Collect(0.4, 10, 3);
  REQUIRE(own.kept > 0);
  Demonstrations all = own;
  AppendDemonstrations(d, &all);
  CHECK(all.size() == own.size() + d.size());
  CHECK(all.attempted == 50);
  CHECK(all.kept == own.kept + 40);
  CHECK(all.obs.rightCols(d.size()) == d.obs);
  CHECK(all.returns.head(own.size()) == own.returns);
}

TEST_CASE("demonstrations: DAgger's expert share executes the controller's action") {
  PointMassEnv env;
  const DemoActor idle = [](const Eigen::VectorXd&) -> Eigen::VectorXd {
    return Eigen::VectorXd::Zero(2);
  };
  // share 1: the controller always acts, so the first episode is the controller's own
  const Demonstrations all_expert = CollectLabelledByController(
      &env, LinearExpert(0.8), idle, {.episodes = 1, .seed = 3, .expert_share = 1.0});
  const Demonstrations expert = Collect(0.8, 1, 3);
  REQUIRE(expert.kept == 1);
  CHECK(all_expert.obs == expert.obs);
  // share 0.5: some steps move (the controller's), some do not (the idle actor's)
  const Demonstrations half = CollectLabelledByController(
      &env, LinearExpert(0.8), idle, {.episodes = 1, .seed = 3, .expert_share = 0.5});
  int still = 0, moved = 0;
  for (int j = 0; j + 1 < half.size(); ++j)
    (half.obs.col(j + 1).head(2) == half.obs.col(j).head(2) ? still : moved) += 1;
  CHECK(still > 0);
  CHECK(moved > 0);
  CHECK_THROWS_WITH_AS(CollectLabelledByController(&env, LinearExpert(0.8), idle,
                                                   {.episodes = 1, .expert_share = 1.5}),
                       doctest::Contains("field 'expert_share'"), InputError);
}

TEST_CASE("behaviour cloning: reproduces a linear expert and solves the task") {
  const Demonstrations d = Collect(0.8, 100, 1);
  REQUIRE(d.kept == 100);
  ActorCritic ac = FreshPolicy();
  const double count0 = ac.normalizer().stats()[0].count();
  const BcConfig config = SmallBc();
  std::vector<double> losses;
  const BcResult r =
      BehaviourClone(config, d, &ac, [&](const BcEpoch& e) { losses.push_back(e.policy_loss); });
  REQUIRE(static_cast<int>(r.epochs.size()) == config.epochs);
  CHECK(losses.size() == r.epochs.size());
  MESSAGE("policy loss " << r.initial_policy_loss << " -> " << r.epochs.back().policy_loss);
  CHECK(r.epochs.back().policy_loss < r.initial_policy_loss / 100.0);
  CHECK(r.epochs.back().policy_loss < r.epochs.front().policy_loss);
  CHECK(r.epochs.back().policy_loss == doctest::Approx(BcPolicyLoss(ac, d)).epsilon(1e-12));
  // the normaliser took every demonstration observation, log-std is the configured value
  CHECK(ac.normalizer().stats()[0].count() == doctest::Approx(count0 + d.size()));
  CHECK((ac.logstd().array() == config.logstd).all());
  // on held-out states (other goals), the mean action is the expert's to within 0.05
  const Demonstrations held_out = Collect(0.8, 30, 99);
  ActorCritic::ActWorkspace ws;
  Eigen::VectorXd mu(2);
  double worst = 0.0;
  for (int j = 0; j < held_out.size(); ++j) {
    ac.Act(held_out.obs.col(j), true, nullptr, &ws, mu);
    worst = std::max(worst, (mu - held_out.actions.col(j)).cwiseAbs().maxCoeff());
  }
  MESSAGE("worst held-out action error " << worst);
  CHECK(worst < 0.05);
  PointMassEnv env;
  CHECK(Evaluate(ac, &env, 50, /*deterministic=*/true, 7).success_rate >= 0.95);
}

TEST_CASE("behaviour cloning: same seed and data give the same bits, another seed other bits") {
  const Demonstrations d = Collect(0.8, 20, 1);
  ActorCritic a = FreshPolicy(), b = FreshPolicy(), c = FreshPolicy();
  BcConfig config = SmallBc();
  config.epochs = 5;
  const BcResult ra = BehaviourClone(config, d, &a);
  const BcResult rb = BehaviourClone(config, d, &b);
  CHECK(a.GetParams() == b.GetParams());
  CHECK(a.normalizer().stats()[0].sum() == b.normalizer().stats()[0].sum());
  CHECK(ra.epochs.back().policy_loss == rb.epochs.back().policy_loss);
  CHECK(ra.epochs.back().value_loss == rb.epochs.back().value_loss);
  config.seed = 6;
  BehaviourClone(config, d, &c);
  CHECK(c.GetParams() != a.GetParams());
}

TEST_CASE("behaviour cloning: the value network fits the demonstrations' returns, if asked") {
  const Demonstrations d = Collect(0.8, 50, 1);
  ActorCritic fitted = FreshPolicy(), unfitted = FreshPolicy();
  const Eigen::VectorXd vf0 = unfitted.vf().params();
  BcConfig config = SmallBc();
  const BcResult r = BehaviourClone(config, d, &fitted);
  MESSAGE("value loss " << r.initial_value_loss << " -> " << r.epochs.back().value_loss);
  CHECK(r.epochs.back().value_loss < r.initial_value_loss / 10.0);
  config.fit_value = false;
  const BcResult ru = BehaviourClone(config, d, &unfitted);
  CHECK(unfitted.vf().params() == vf0);
  CHECK(std::isnan(ru.epochs.back().value_loss));
  // the policy part does not depend on the value fit
  CHECK(unfitted.pi().params() == fitted.pi().params());
}

TEST_CASE("behaviour cloning: refuses no demonstrations and bad settings") {
  PointMassEnv env;
  const DemoController idle{
      "idle", [](const Eigen::VectorXd&) {},
      [](const Eigen::VectorXd&) -> Eigen::VectorXd { return Eigen::VectorXd::Zero(2); }};
  const Demonstrations none = CollectDemonstrations(&env, idle, {.episodes = 3, .seed = 1});
  CHECK(none.kept == 0);
  CHECK(none.attempted == 3);
  ActorCritic ac = FreshPolicy();
  CHECK_THROWS_WITH_AS(BehaviourClone(SmallBc(), none, &ac),
                       doctest::Contains("no demonstrations (0 of 3 episodes kept)"), InputError);
  BcConfig bad = SmallBc();
  bad.minibatch = 0;
  CHECK_THROWS_WITH_AS(BehaviourClone(bad, Collect(0.8, 2, 1), &ac),
                       doctest::Contains("field 'minibatch'"), InputError);
  const DemoController wrong{
      "wrong", [](const Eigen::VectorXd&) {},
      [](const Eigen::VectorXd&) -> Eigen::VectorXd { return Eigen::VectorXd::Zero(3); }};
  CHECK_THROWS_WITH_AS(CollectDemonstrations(&env, wrong, {.episodes = 1}),
                       doctest::Contains("demo controller 'wrong': action of size 3"), InputError);
}

TEST_CASE("behaviour cloning: the clone as a trainer checkpoint, taken by InitPolicyFrom") {
  TrainerConfig config =
      sb::testing::SmallRun<TrainerConfig>({.seed = 7, .num_workers = 2, .steps_per_worker = 100});
  config.algorithm = "trpo";
  const EnvFactory factory = [](int) { return std::make_unique<PointMassEnv>(); };
  Trainer bc_trainer(config, factory);
  ActorCritic ac = bc_trainer.policy();
  BehaviourClone(SmallBc(), Collect(0.8, 100, 1), &ac);
  bc_trainer.SetInitialPolicy(ac);
  CHECK(bc_trainer.policy().GetParams() == ac.GetParams());
  const std::string path = TempFile("bc.sbck");
  bc_trainer.SaveCheckpoint(path);

  // another algorithm and worker count, as a fine-tune may use
  TrainerConfig ppo = config;
  ppo.algorithm = "ppo";
  ppo.num_workers = 1;
  Trainer warm(ppo, factory);
  warm.InitPolicyFrom(path);
  CHECK(warm.policy().GetParams() == ac.GetParams());
  CHECK(warm.policy().normalizer().stats()[0].sum() == ac.normalizer().stats()[0].sum());
  CHECK(warm.policy().normalizer().stats()[0].count() == ac.normalizer().stats()[0].count());
  // what eval and render load: the same policy, the same episodes
  PointMassEnv env;
  const ActorCritic loaded = Trainer::LoadPolicy(path, env.spec());
  CHECK(loaded.GetParams() == ac.GetParams());
  const EvalResult from_file = Evaluate(loaded, &env, 20, false, 3);
  const EvalResult in_memory = Evaluate(ac, &env, 20, false, 3);
  CHECK(from_file.mean_return == in_memory.mean_return);
  CHECK(Evaluate(loaded, &env, 20, true, 3).success_rate >= 0.9);
  // RL trains on from there
  const IterationStats s = warm.RunIteration();
  CHECK(s.episodes > 0);
  CHECK(warm.policy().GetParams() != ac.GetParams());

  // a policy of other shapes is refused and the trainer keeps its own
  TrainerConfig narrow = config;
  narrow.network.hidden_size = 16;
  Trainer other(narrow, factory);
  const Eigen::VectorXd before = other.policy().GetParams();
  CHECK_THROWS(other.SetInitialPolicy(ac));
  CHECK(other.policy().GetParams() == before);
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}

TEST_CASE("behaviour cloning: the normaliser's count is set, its mean and std kept") {
  const Demonstrations d = Collect(0.8, 20, 1);
  BcConfig config = SmallBc();
  config.epochs = 2;
  ActorCritic own = FreshPolicy(), weighted = FreshPolicy();
  BehaviourClone(config, d, &own);
  config.normalizer_count = 1e6;
  BehaviourClone(config, d, &weighted);
  const auto& a = own.normalizer().stats();
  const auto& b = weighted.normalizer().stats();
  REQUIRE(a.size() == b.size());
  for (size_t g = 0; g < a.size(); ++g) {
    CHECK(a[g].count() == doctest::Approx(d.size() + 0.01));  // + the initial pseudo-count
    CHECK(b[g].count() == 1e6);
    CHECK((b[g].mean() - a[g].mean()).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((b[g].std() - a[g].std()).cwiseAbs().maxCoeff() < 1e-12);
  }
  // the networks are the same fit: only the later updates' weight differs. One batch of M
  // copies of x moves the mean to (N m + M x) / (N + M)
  CHECK(weighted.pi().params() == own.pi().params());
  ObsNormalizer after = weighted.normalizer();
  const Eigen::MatrixXd batch = Eigen::MatrixXd::Constant(d.obs.rows(), 1000, 3.0);
  after.Update(batch);
  const Eigen::VectorXd expected = (1e6 * b[0].mean().array() + 1000 * 3.0) / (1e6 + 1000);
  CHECK((after.stats()[0].mean() - expected).cwiseAbs().maxCoeff() < 1e-12);
  config.normalizer_count = -1.0;
  CHECK_THROWS_WITH_AS(BehaviourClone(config, d, &own),
                       doctest::Contains("field 'normalizer_count'"), InputError);
}

}  // namespace
}  // namespace sb::rl
