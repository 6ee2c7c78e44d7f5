#include "rl/normalizer.h"

#include <cmath>

#include <doctest/doctest.h>

#include "common/error.h"
#include "point_mass_env.h"

namespace sb::rl {
namespace {

TEST_CASE("normalizer: starts at mean 0, std 1 (sum 0, sumsq 0.01, count 0.01)") {
  RunningMeanStd rms(3);
  CHECK(rms.mean().isZero());
  CHECK((rms.std().array() == 1.0).all());
  CHECK(rms.count() == 0.01);
  CHECK((rms.sumsq().array() == 0.01).all());
}

TEST_CASE("normalizer: statistics follow algorithms.md 1.2 exactly") {
  RunningMeanStd rms(2);
  Eigen::MatrixXd X{{1.0, 3.0, 5.0}, {2.0, 4.0, 6.0}};
  rms.Update(X);
  const double count = 3.01;
  CHECK(rms.count() == count);
  const double sum0 = 9.0, sumsq0 = 0.01 + 1 + 9 + 25;
  const double sum1 = 12.0, sumsq1 = 0.01 + 4 + 16 + 36;
  CHECK(rms.mean()[0] == sum0 / count);
  CHECK(rms.mean()[1] == sum1 / count);
  CHECK(rms.std()[0] ==
        doctest::Approx(std::sqrt(sumsq0 / count - std::pow(sum0 / count, 2))).epsilon(1e-14));
  CHECK(rms.std()[1] ==
        doctest::Approx(std::sqrt(sumsq1 / count - std::pow(sum1 / count, 2))).epsilon(1e-14));
  // a second update adds to the same accumulators
  rms.Update(X);
  CHECK(rms.count() == doctest::Approx(6.01));
  CHECK(rms.sum()[0] == 18.0);
}

TEST_CASE("normalizer: std never falls below 0.1; normalised values are clipped to [-5, 5]") {
  RunningMeanStd rms(1);
  rms.Update(Eigen::MatrixXd::Constant(1, 1000, 2.0));
  CHECK(rms.std()[0] == doctest::Approx(0.1));
  Eigen::VectorXd out(1);
  rms.Normalize(Eigen::VectorXd::Constant(1, 100.0), out);
  CHECK(out[0] == 5.0);
  rms.Normalize(Eigen::VectorXd::Constant(1, -100.0), out);
  CHECK(out[0] == -5.0);
  rms.Normalize(Eigen::VectorXd::Constant(1, 2.05), out);
  CHECK(out[0] == doctest::Approx((2.05 - rms.mean()[0]) / 0.1));
}

TEST_CASE("normalizer: groups are fed in the given order, each with its own statistics") {
  testing::PointMassEnv env;
  const std::vector<std::string> groups = DefaultInputGroups(env.spec());
  REQUIRE(groups == std::vector<std::string>{"goal", "joint"});  // alphabetical, no acc
  ObsNormalizer norm(env.spec(), groups);
  CHECK(norm.input_dim() == 4);
  Eigen::MatrixXd obs(6, 2);
  obs << 1, 3, 2, 4, 10, 30, 20, 40, 7, 7, 8, 8;  // joint=(1,2),(3,4) goal=(10,20),(30,40)
  norm.Update(obs);
  Eigen::VectorXd in(4);
  norm.Normalize(obs.col(0), in);
  // goal first: its own mean (40 / 2.01), not the joint group's
  const RunningMeanStd& goal = norm.stats()[0];
  CHECK(goal.mean()[0] == 40.0 / 2.01);
  CHECK(in[0] == std::clamp((10.0 - goal.mean()[0]) / goal.std()[0], -5.0, 5.0));
  const RunningMeanStd& joint = norm.stats()[1];
  CHECK(in[2] == std::clamp((1.0 - joint.mean()[0]) / joint.std()[0], -5.0, 5.0));
  CHECK(norm.NormalizeBatch(obs).col(0) == in);
}

TEST_CASE("normalizer: an unknown group is an InputError naming it") {
  testing::PointMassEnv env;
  CHECK_THROWS_WITH_AS(ObsNormalizer(env.spec(), {"joint", "curb"}),
                       doctest::Contains("observation group 'curb' does not exist"), InputError);
}

}  // namespace
}  // namespace sb::rl
