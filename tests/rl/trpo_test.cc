#include "rl/trpo.h"

#include <cmath>

#include <doctest/doctest.h>
#include <Eigen/Dense>

#include "finite_difference.h"
#include "point_mass_env.h"
#include "policy_fixtures.h"
#include "rl/conjugate_gradient.h"
#include "rl/gaussian.h"

namespace sb::rl {
namespace {

using testing::kFdTol;
using testing::MaxRelError;
using testing::NumericGradient;

ActorCritic TinyPolicy(int hidden, uint64_t seed) {
  return testing::PointMassPolicy(hidden, seed, 0.3, -0.4);
}

TrainingBatch BatchFor(const ActorCritic& ac, int n, Rng* rng) {
  return testing::RandomBatch(ac, n, rng, 1.0);
}

TEST_CASE("trpo: the surrogate gradient matches central differences") {
  ActorCritic ac = TinyPolicy(5, 3);
  Rng rng(4);
  TrainingBatch b = BatchFor(ac, 20, &rng);
  for (int j = 0; j < b.size(); ++j) b.old_logp[j] += rng.Uniform(-0.3, 0.3);  // ratios != 1
  Eigen::VectorXd g;
  TrpoSurrogate(ac, b, 0.01, &g);
  const Eigen::VectorXd numeric = NumericGradient(
      [&](const Eigen::VectorXd& theta) {
        ActorCritic copy = ac;
        copy.SetPolicyParams(theta);
        return TrpoSurrogate(copy, b, 0.01, nullptr);
      },
      ac.GetPolicyParams());
  CHECK(MaxRelError(g, numeric) < kFdTol);
}

TEST_CASE("trpo: Fisher-vector products equal an explicit Jacobian-based Fisher matrix") {
  ActorCritic ac = TinyPolicy(3, 8);
  Rng rng(9);
  const TrainingBatch b = BatchFor(ac, 7, &rng);
  const int np = ac.pi().num_params();
  const int P = ac.num_policy_params();
  // J_j = d mean(s_j) / d theta_pi by central differences, one (act_dim x np) block per sample
  const double h = 1e-6;
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(P, P);
  const Eigen::VectorXd inv_var = (-2.0 * ac.logstd().array()).exp().matrix();
  std::vector<Eigen::MatrixXd> J(b.size(), Eigen::MatrixXd(ac.act_dim(), np));
  for (int i = 0; i < np; ++i) {
    Mlp plus = ac.pi(), minus = ac.pi();
    plus.mutable_params()[i] += h;
    minus.mutable_params()[i] -= h;
    Mlp::Workspace wp, wm;
    const Eigen::MatrixXd d =
        (plus.Forward(b.inputs, &wp) - minus.Forward(b.inputs, &wm)) / (2 * h);
    for (int j = 0; j < b.size(); ++j) J[j].col(i) = d.col(j);
  }
  for (int j = 0; j < b.size(); ++j)
    F.topLeftCorner(np, np) += J[j].transpose() * inv_var.asDiagonal() * J[j] / b.size();
  F.bottomRightCorner(ac.act_dim(), ac.act_dim()) =
      2.0 * Eigen::MatrixXd::Identity(ac.act_dim(), ac.act_dim());

  Mlp::Workspace ws;
  FisherForward(ac, b, &ws);
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd v(P);
    for (int i = 0; i < P; ++i) v[i] = rng.Uniform(-1.0, 1.0);
    const Eigen::VectorXd fv = FisherVectorProduct(ac, v, b.size(), &ws);
    const Eigen::VectorXd expected = F * v;
    CHECK((fv - expected).cwiseAbs().maxCoeff() <
          1e-7 * std::max(1.0, expected.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("trpo: the Fisher matrix is the Hessian of mean KL(old || new) at theta_old") {
  // second-order check of the KL along a direction: KL(theta_old + t v) ~ t^2/2 v'Fv
  ActorCritic ac = TinyPolicy(4, 12);
  Rng rng(13);
  const TrainingBatch b = BatchFor(ac, 9, &rng);
  Eigen::VectorXd v(ac.num_policy_params());
  for (int i = 0; i < v.size(); ++i) v[i] = rng.Uniform(-1.0, 1.0);
  Mlp::Workspace ws;
  FisherForward(ac, b, &ws);
  const double vfv = v.dot(FisherVectorProduct(ac, v, b.size(), &ws));
  const double t = 1e-3;
  ActorCritic moved = ac;
  moved.SetPolicyParams(ac.GetPolicyParams() + t * v);
  CHECK(MeanKl(moved, b) == doctest::Approx(0.5 * t * t * vfv).epsilon(1e-2));
}

TEST_CASE("conjugate gradient solves a small SPD system") {
  Eigen::MatrixXd A(4, 4);
  A << 4, 1, 0, 0, 1, 3, 1, 0, 0, 1, 2, 0.5, 0, 0, 0.5, 1;
  const Eigen::VectorXd b{{1, 2, 3, 4}};
  const Eigen::VectorXd x =
      ConjugateGradient([&](const Eigen::VectorXd& p) -> Eigen::VectorXd { return A * p; }, b, 10);
  CHECK((A * x - b).norm() < 1e-5);
}

TEST_CASE("trpo: a step respects the KL limit and does not lower the surrogate") {
  ActorCritic ac = TinyPolicy(8, 21);
  Rng rng(22);
  const TrainingBatch b = BatchFor(ac, 500, &rng);
  TrpoConfig config;
  Adam vf_adam(ac.vf().num_params(), config.vf_adam);
  const double before = TrpoSurrogate(ac, b, 0.0, nullptr);
  const UpdateStats s = TrpoUpdate(config, b, &ac, &vf_adam, &rng);
  CHECK(s.step_accepted);
  CHECK(s.kl <= 1.5 * config.max_kl);
  CHECK(s.kl > 0.0);
  CHECK(TrpoSurrogate(ac, b, 0.0, nullptr) >= before);
  CHECK(vf_adam.t() == config.vf_iters * (500 / 64));
}

}  // namespace
}  // namespace sb::rl
