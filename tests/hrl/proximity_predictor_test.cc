// The proximity predictor: network, clipping and the paper's per-sample loss.
#include <doctest/doctest.h>

#include "hrl/proximity_predictor.h"
#include "tests/rl/finite_difference.h"

namespace sb::hrl {
namespace {

TEST_CASE("proximity predictor: 2 x 96 ReLU on the first N observation entries") {
  Rng rng(1);
  ProximityPredictor p(3, ProximityConfig{}, &rng);
  CHECK(p.net().layer_sizes() == std::vector<int>{3, 96, 96, 1});
  CHECK(p.net().activations() == std::vector<rl::Activation>{rl::Activation::kRelu,
                                                             rl::Activation::kRelu,
                                                             rl::Activation::kIdentity});
  ProximityPredictor::Workspace ws;
  Eigen::VectorXd obs(5);
  obs << 0.3, -0.2, 0.9, 100.0, -100.0;  // entries past N are ignored
  Eigen::VectorXd head = obs.head(3);
  CHECK(p.Raw(obs, &ws) == p.Raw(head, &ws));
  const double f = p.Raw(obs, &ws);
  CHECK(p.Proximity(obs, &ws) == std::clamp(f, 0.0, 1.0));
  // clipping on both sides
  Eigen::VectorXd theta = p.net().params();
  theta.tail(1)[0] += 10.0;  // output bias
  p.mutable_net().SetParams(theta);
  CHECK(p.Raw(obs, &ws) > 1.0);
  CHECK(p.Proximity(obs, &ws) == 1.0);
  theta.tail(1)[0] -= 20.0;
  p.mutable_net().SetParams(theta);
  CHECK(p.Proximity(obs, &ws) == 0.0);
}

TEST_CASE("proximity loss: the paper's equation 1, each success state towards its own label") {
  Rng rng(2);
  ProximityPredictor p(2, ProximityConfig{}, &rng);
  Eigen::MatrixXd S(2, 3), F(2, 2);
  S << 0.1, 0.5, -0.3, 0.2, -0.7, 0.4;
  F << 1.0, -1.0, 0.5, 0.25;
  const Eigen::Vector3d v(1.0, 0.9025, 0.5);
  ProximityPredictor::Workspace ws;
  const ProximityLossTerms t = ProximityLoss(p, S, v, F, &ws, nullptr);
  double ls = 0.0, lf = 0.0;
  for (int j = 0; j < 3; ++j) {
    const double e = p.Raw(S.col(j), &ws) - v[j];
    ls += 0.5 * e * e / 3.0;
  }
  for (int j = 0; j < 2; ++j) {
    const double y = p.Raw(F.col(j), &ws);
    lf += 0.5 * y * y / 2.0;
  }
  CHECK(t.success == doctest::Approx(ls));
  CHECK(t.failure == doctest::Approx(lf));
  CHECK(t.total == doctest::Approx(ls + lf));
  // not the reference's broadcast: permuting the labels changes the loss
  const Eigen::Vector3d perm(0.5, 1.0, 0.9025);
  CHECK(ProximityLoss(p, S, perm, F, &ws, nullptr).success != doctest::Approx(ls));

  // gradient against central differences
  Eigen::VectorXd grad;
  ProximityLoss(p, S, v, F, &ws, &grad);
  ProximityPredictor probe = p;
  const auto f = [&](const Eigen::VectorXd& x) {
    probe.mutable_net().SetParams(x);
    ProximityPredictor::Workspace w;
    return ProximityLoss(probe, S, v, F, &w, nullptr).total;
  };
  CHECK(rl::testing::MaxRelError(grad, rl::testing::NumericGradient(f, p.net().params())) <
        rl::testing::kFdTol);
}

TEST_CASE("proximity predictor: Adam on equation 1 separates success from failure states") {
  Rng rng(3);
  ProximityConfig cfg;
  cfg.learning_rate = 1e-3;
  ProximityPredictor p(1, cfg, &rng);
  rl::Adam adam = MakeProximityAdam(p, cfg);
  CHECK(adam.config().beta1 == 0.5);
  // success states near +1 labelled 1, failure states near -1
  Eigen::MatrixXd S(1, 64), F(1, 64);
  for (int j = 0; j < 64; ++j) {
    S(0, j) = 1.0 + 0.1 * rng.Normal();
    F(0, j) = -1.0 + 0.1 * rng.Normal();
  }
  const Eigen::VectorXd v = Eigen::VectorXd::Ones(64);
  ProximityPredictor::Workspace ws;
  Eigen::VectorXd grad, theta = p.net().params();
  for (int s = 0; s < 500; ++s) {
    ProximityLoss(p, S, v, F, &ws, &grad);
    adam.Step(grad, cfg.learning_rate, p.net().Tensors(), theta);
    p.mutable_net().SetParams(theta);
  }
  const ProximityLossTerms t = ProximityLoss(p, S, v, F, &ws, nullptr);
  CHECK(t.total < 0.01);
  CHECK(p.Proximity(Eigen::VectorXd::Constant(1, 1.0), &ws) > 0.9);
  CHECK(p.Proximity(Eigen::VectorXd::Constant(1, -1.0), &ws) < 0.1);
}

}  // namespace
}  // namespace sb::hrl
