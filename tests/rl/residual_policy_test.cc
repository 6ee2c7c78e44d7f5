// Residual policies (network.base_controller): the action is base(obs) + the Gaussian's part,
// the learning sees only that part, and every loader rebuilds the base from the checkpoint.
#include <doctest/doctest.h>

#include <filesystem>
#include <memory>

#include <unistd.h>

#include "common/error.h"
#include "point_mass_env.h"
#include "rl/actor_critic.h"
#include "rl/rollout.h"
#include "rl/trainer.h"

namespace sb::rl {
namespace {

using testing::PointMassConfig;
using testing::PointMassEnv;

// Steers toward the goal: 3 x the observation's goal - position, so it is not a clipped action.
class TowardGoal final : public env::ActionPrior {
 public:
  void Act(const Eigen::Ref<const Eigen::VectorXd>& obs,
           Eigen::Ref<Eigen::VectorXd> action) const override {
    action = 3.0 * obs.segment(2, 2);
  }
};

PointMassConfig WithPrior() {
  PointMassConfig c;
  c.action_priors = {{"toward-goal", [] { return std::make_shared<const TowardGoal>(); }}};
  return c;
}

NetworkConfig Residual() {
  NetworkConfig n;
  n.base_controller = "toward-goal";
  return n;
}

TEST_CASE("residual policy: Act adds the base to the Gaussian's mean or sample") {
  PointMassEnv env(WithPrior());
  Rng init_a(1), init_b(1);
  const ActorCritic plain(env.spec(), DefaultInputGroups(env.spec()), NetworkConfig{}, &init_a);
  const ActorCritic residual(env.spec(), DefaultInputGroups(env.spec()), Residual(), &init_b);
  CHECK_FALSE(plain.has_base());
  REQUIRE(residual.has_base());
  CHECK(residual.base_controller() == "toward-goal");
  CHECK(residual.GetParams() == plain.GetParams());  // the base adds no parameters
  const Eigen::VectorXd obs = env.Reset(4);
  const Eigen::VectorXd base = 3.0 * obs.segment(2, 2);
  ActorCritic::ActWorkspace ws_p, ws_r;
  Eigen::VectorXd a_p(2), a_r(2);
  for (const bool deterministic : {true, false}) {
    Rng rng_p(9), rng_r(9);
    const double v_p = plain.Act(obs, deterministic, &rng_p, &ws_p, a_p);
    const double v_r = residual.Act(obs, deterministic, &rng_r, &ws_r, a_r);
    CHECK(v_r == v_p);
    CHECK(ws_r.policy_action == a_p);  // the same sample from the same stream
    CHECK(ws_r.base == base);
    CHECK(a_r == base + a_p);
  }
}

TEST_CASE("residual policy: an unknown base controller is an InputError naming the field") {
  PointMassEnv with(WithPrior()), without;
  Rng rng(1);
  NetworkConfig n;
  n.base_controller = "nope";
  CHECK_THROWS_WITH_AS(ActorCritic(with.spec(), DefaultInputGroups(with.spec()), n, &rng),
                       doctest::Contains("field 'base_controller': value 'nope': task "
                                         "'point-mass-reach' offers toward-goal"),
                       InputError);
  CHECK_THROWS_WITH_AS(
      ActorCritic(without.spec(), DefaultInputGroups(without.spec()), Residual(), &rng),
      doctest::Contains("offers none"), InputError);
}

TEST_CASE("residual policy: the rollout keeps the Gaussian's part, the env gets the sum") {
  PointMassEnv probe(WithPrior());
  Rng init(2);
  const ActorCritic residual(probe.spec(), DefaultInputGroups(probe.spec()), Residual(), &init);
  RolloutWorker worker(0, std::make_unique<PointMassEnv>(WithPrior()), 5);
  Segment seg;
  worker.Collect(residual, 6, &seg);
  const RolloutWorker::State state = worker.GetState();
  // replay what the env was given from the episode's start: the sums, step by step
  REQUIRE(seg.episodes.empty());
  REQUIRE(static_cast<int>(state.actions.size()) == 2 * 6);
  for (int t = 0; t < 6; ++t) {
    const Eigen::Vector2d given(state.actions[2 * t], state.actions[2 * t + 1]);
    const Eigen::Vector2d base = 3.0 * seg.obs.col(t).segment(2, 2);
    CHECK(given == base + seg.actions.col(t));
  }
}

TEST_CASE("residual policy: checkpoints carry the base; a warm start must match it") {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sb_residual_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  TrainerConfig c;
  c.algorithm = "trpo";
  c.seed = 3;
  c.num_workers = 1;
  c.steps_per_worker = 100;
  c.max_iters = 10;
  c.save_every = 0;
  c.network = Residual();
  const PointMassConfig pc = WithPrior();
  const EnvFactory factory = [pc](int) { return std::make_unique<PointMassEnv>(pc); };
  Trainer t(c, factory);
  t.RunIteration();
  const std::string path = (dir / "r.sbck").string();
  t.SaveCheckpoint(path);
  PointMassEnv env(pc);
  const ActorCritic loaded = Trainer::LoadPolicy(path, env.spec());
  CHECK(loaded.base_controller() == "toward-goal");
  const Eigen::VectorXd obs = env.Reset(11);
  ActorCritic::ActWorkspace ws_a, ws_b;
  Eigen::VectorXd a(2), b(2);
  loaded.Act(obs, true, nullptr, &ws_a, a);
  t.policy().Act(obs, true, nullptr, &ws_b, b);
  CHECK(a == b);
  // a task that does not offer it refuses the checkpoint by name
  CHECK_THROWS_WITH_AS(
      Trainer::LoadPolicy(path, PointMassEnv().spec()),
      doctest::Contains((path + ": config network: field 'base_controller'").c_str()), InputError);
  // a plain run cannot warm-start from a residual one (nor the reverse)
  TrainerConfig plain = c;
  plain.network = NetworkConfig{};
  Trainer other(plain, factory);
  CHECK_THROWS_WITH_AS(other.InitPolicyFrom(path), doctest::Contains("network.base_controller"),
                       InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sb::rl
