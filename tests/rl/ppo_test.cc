#include "rl/ppo.h"

#include <cmath>

#include <doctest/doctest.h>

#include "finite_difference.h"
#include "point_mass_env.h"
#include "policy_fixtures.h"
#include "rl/gaussian.h"
#include "rl/value_loss.h"

namespace sb::rl {
namespace {

using testing::kFdTol;
using testing::MaxRelError;
using testing::NumericGradient;

NetworkConfig SmallNet() {
  NetworkConfig c;
  c.hidden_size = 6;
  return c;
}

// A batch whose ratios spread over [0.55, 1.5], so with clip 0.2 some are clipped on each side.
TrainingBatch RandomBatch(const ActorCritic& ac, int n, Rng* rng) {
  return testing::RandomBatch(ac, n, rng, 1.5, -0.4, 0.6);
}

TEST_CASE("ppo: the loss gradient (surrogate, entropy, value) matches central differences") {
  testing::PointMassEnv env;
  Rng rng(17);
  ActorCritic ac(env.spec(), DefaultInputGroups(env.spec()), SmallNet(), &rng);
  ac.mutable_logstd() << 0.2, -0.3;
  const TrainingBatch mb = RandomBatch(ac, 24, &rng);
  const double clip = 0.2, ent = 0.01, vcoef = 0.5;

  // the ratios must keep away from the clip kinks by more than the FD step can move them
  const Eigen::VectorXd logp = GaussianLogProb(mb.old_mean, ac.logstd(), mb.actions);
  int clipped = 0;
  for (int j = 0; j < mb.size(); ++j) {
    const double r = std::exp(logp[j] - mb.old_logp[j]);
    REQUIRE(std::abs(std::abs(r - 1.0) - clip) > 1e-4);
    if (std::abs(r - 1.0) > clip) ++clipped;
  }
  CHECK(clipped > 0);
  CHECK(clipped < mb.size());

  PpoWorkspace ws;
  Eigen::VectorXd grad;
  const PpoLossTerms terms = PpoLoss(ac, mb, clip, ent, vcoef, &ws, &grad);
  CHECK(terms.clipfrac > 0.0);
  CHECK(terms.total == doctest::Approx(terms.policy - ent * terms.entropy + vcoef * terms.value));
  const Eigen::VectorXd numeric = NumericGradient(
      [&](const Eigen::VectorXd& theta) {
        ActorCritic copy = ac;
        copy.SetParams(theta);
        PpoWorkspace w;
        return PpoLoss(copy, mb, clip, ent, vcoef, &w, nullptr).total;
      },
      ac.GetParams());
  CHECK(MaxRelError(grad, numeric) < kFdTol);
}

TEST_CASE("value loss: the gradient matches central differences") {
  testing::PointMassEnv env;
  Rng rng(23);
  ActorCritic ac(env.spec(), DefaultInputGroups(env.spec()), SmallNet(), &rng);
  const TrainingBatch mb = RandomBatch(ac, 10, &rng);
  Mlp::Workspace ws;
  Eigen::VectorXd grad;
  const double loss = ValueLoss(ac.vf(), mb.inputs, mb.returns, &ws, &grad);
  CHECK(loss > 0.0);
  const Eigen::VectorXd numeric = NumericGradient(
      [&](const Eigen::VectorXd& theta) {
        Mlp copy = ac.vf();
        copy.SetParams(theta);
        Mlp::Workspace w;
        return ValueLoss(copy, mb.inputs, mb.returns, &w, nullptr);
      },
      ac.vf().params());
  CHECK(MaxRelError(grad, numeric) < kFdTol);
}

TEST_CASE("ppo: an update on a fixed batch lowers the loss and reports its statistics") {
  testing::PointMassEnv env;
  Rng rng(31);
  ActorCritic ac(env.spec(), DefaultInputGroups(env.spec()), SmallNet(), &rng);
  TrainingBatch batch = RandomBatch(ac, 256, &rng);
  batch.old_logp = GaussianLogProb(batch.old_mean, batch.old_logstd, batch.actions);  // r = 1
  PpoConfig config;
  config.learning_rate = 1e-3;
  Adam adam(ac.num_params(), config.adam);
  PpoWorkspace ws;
  const double before = PpoLoss(ac, batch, 0.2, 0.0, 1.0, &ws, nullptr).total;
  const UpdateStats stats = PpoUpdate(config, 1.0, batch, &ac, &adam, &rng);
  const double after = PpoLoss(ac, batch, 0.2, 0.0, 1.0, &ws, nullptr).total;
  CHECK(after < before);
  CHECK(stats.kl > 0.0);
  CHECK(adam.t() == config.epochs * (256 / 64));  // partial minibatches dropped
}

}  // namespace
}  // namespace sb::rl
