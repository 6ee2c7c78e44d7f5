// JacoKinematics::SolveHandPose recomputes only the moved part of the hand's chain for each
// finite difference. The scripted and residual Jaco skills call it on every step, so its bits
// are the shipped skills' bits: it must equal, exactly, the plain solver that runs the whole
// forward kinematics (LinkPoses) for every residual.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "common/rng.h"
#include "tasks/jaco_kinematics.h"
#include "tests/tasks/task_test_util.h"

namespace sb::tasks {
namespace {

using physics::Pose;
using physics::Quat;
using physics::Vec3;

// The same damped Gauss-Newton, written with full forward kinematics.
double PlainSolve(const JacoKinematics& kin, const physics::RobotModel& m, const Vec3& p_W,
                  const Quat& R_W, const Eigen::VectorXd& q_seed, Eigen::VectorXd* q_out,
                  int iterations) {
  std::vector<int> points;
  for (const char* name :
       {"hand_point_hand", "hand_point_finger_1", "hand_point_finger_2", "hand_point_finger_3"})
    points.push_back(m.LinkIndex(name));
  auto residual = [&](const Eigen::VectorXd& qq) {
    const std::vector<Pose> X = kin.LinkPoses(qq);
    Vec3 p = Vec3::Zero();
    for (int link : points) p += X[link].p / 4.0;
    const Eigen::AngleAxisd err(R_W * X[kin.hand_link()].q.conjugate());
    Eigen::Matrix<double, 6, 1> r;
    r.head<3>() = p_W - p;
    r.tail<3>() = 0.1 * err.angle() * err.axis();
    return r;
  };
  Eigen::VectorXd q = q_seed;
  Eigen::Matrix<double, 6, 1> r = residual(q);
  for (int it = 0; it < iterations && r.norm() > 1e-9; ++it) {
    Eigen::Matrix<double, 6, 6> J;
    for (int k = 0; k < 6; ++k) {
      Eigen::VectorXd qk = q;
      qk[k] += 1e-6;
      J.col(k) = (r - residual(qk)) / 1e-6;
    }
    const Eigen::Matrix<double, 6, 1> dq =
        (J.transpose() * J + 1e-4 * Eigen::Matrix<double, 6, 6>::Identity())
            .ldlt()
            .solve(J.transpose() * r);
    q.head(6) += std::min(1.0, 0.5 / dq.cwiseAbs().maxCoeff()) * dq;
    r = residual(q);
  }
  *q_out = q;
  return r.head<3>().norm() + r.tail<3>().norm();
}

TEST_CASE("jaco kinematics: the IK's partial finite differences give the plain solver's bits") {
  auto env = MakeTask("jaco-catch", testing::Options(""));
  const physics::RobotModel& model = testing::Sim(*env).simulation().robot();
  const JacoKinematics kin(model);
  Rng rng(17);
  for (int trial = 0; trial < 40; ++trial) {
    Eigen::VectorXd seed(model.nq());
    for (int i = 0; i < seed.size(); ++i) seed[i] = rng.Uniform(-1.5, 1.5);
    const Vec3 target(rng.Uniform(-0.5, 0.5), rng.Uniform(-0.5, 0.5), rng.Uniform(0.8, 1.6));
    const Quat rotation = Quat(Eigen::AngleAxisd(
        rng.Uniform(-3.0, 3.0), Vec3(rng.Uniform(-1, 1), rng.Uniform(-1, 1), 1).normalized()));
    const int iterations = trial % 2 == 0 ? 30 : 200;
    Eigen::VectorXd fast, plain;
    const double e_fast = kin.SolveHandPose(target, rotation, seed, &fast, iterations);
    const double e_plain = PlainSolve(kin, model, target, rotation, seed, &plain, iterations);
    CHECK(e_fast == e_plain);
    REQUIRE(fast.size() == plain.size());
    CHECK((fast.array() == plain.array()).all());
  }
}

}  // namespace
}  // namespace sb::tasks
