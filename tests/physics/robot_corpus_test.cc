// The project's own test robots (tests/data/robots), in the styles real descriptions use, loaded
// and checked against numbers worked out by hand from their files: DOFs, masses, limits, base,
// mesh extents. Each is then simulated briefly, so Bullet accepts what the loader produced.
#include <doctest/doctest.h>

#include <algorithm>

#include <cmath>
#include <string>
#include <vector>

#include "physics/mesh_loader.h"
#include "physics/simulation.h"
#include "physics/urdf_loader.h"
#include "test_util.h"

using namespace sb::physics;
using sb::physics::testing::RepoPath;

namespace {

RobotModel LoadTestRobot(const std::string& name) {
  return LoadUrdfFile(RepoPath("tests/data/robots/" + name + "/" + name + ".urdf"));
}

std::vector<std::string> DofNames(const RobotModel& m) {
  std::vector<std::string> names;
  for (int d : m.dof_joints) names.push_back(m.joints[d].name);
  return names;
}

const JointSpec& Joint(const RobotModel& m, const std::string& name) {
  const int j = m.JointIndex(name);
  REQUIRE_MESSAGE(j >= 0, name);
  return m.joints[j];
}

const LinkSpec& Link(const RobotModel& m, const std::string& name) {
  const int i = m.LinkIndex(name);
  REQUIRE_MESSAGE(i >= 0, name);
  return m.links[i];
}

// Axis-aligned bounds of a mesh shape's vertices, as the physics reads them.
std::pair<Vec3, Vec3> Bounds(const Shape& shape) {
  REQUIRE(shape.type == ShapeType::kMesh);
  const std::vector<Vec3> v = LoadMeshVertices(shape.mesh_path, shape.mesh_scale, "test");
  Vec3 lo = v.at(0), hi = v.at(0);
  for (const Vec3& p : v) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo, hi};
}

void CheckBounds(const Shape& shape, const Vec3& lo, const Vec3& hi) {
  const auto [got_lo, got_hi] = Bounds(shape);
  CAPTURE(shape.mesh_path);
  // meshes store single-precision floats
  CHECK((got_lo - lo).cwiseAbs().maxCoeff() < 1e-6);
  CHECK((got_hi - hi).cwiseAbs().maxCoeff() < 1e-6);
}

constexpr double kDeg = M_PI / 180.0;

// Steps a robot placed 5 m up with no floor, each limited joint moved into its range (a joint
// zero outside it would be pushed back by the soft limit). A floating robot falls freely: with no
// contact and uniform gravity its joints stay still, and semi-implicit Euler moves the centre of
// mass by g dt^2 n (n + 1) / 2 after n substeps. A fixed base stays where it was put.
void CheckSimulates(const RobotModel& model) {
  Simulation sim;
  Pose X_WBase;
  X_WBase.p = Vec3(0, 0, 5);
  sim.AddRobot(model, X_WBase);
  Eigen::VectorXd q = sim.qpos();  // the joints in dof_joints order
  for (size_t d = 0; d < model.dof_joints.size(); ++d) {
    const JointSpec& j = model.joints[model.dof_joints[d]];
    if (j.limited) q[d] = std::clamp(q[d], j.lower, j.upper);
  }
  sim.SetRobotState(q, Eigen::VectorXd::Zero(sim.nv()));
  const Vec3 com0 = sim.CenterOfMass();
  const int n = 100;
  for (int k = 0; k < n; ++k) REQUIRE(sim.Substep());
  CHECK(sim.qpos().allFinite());
  const double dt = sim.config().substep;
  if (model.fixed_base) {
    CHECK(sim.LinkPose(0).p == X_WBase.p);
  } else {
    const double drop = 9.81 * dt * dt * n * (n + 1) / 2.0;
    const Vec3 com = sim.CenterOfMass();
    CHECK(com.z() == doctest::Approx(com0.z() - drop).epsilon(1e-9));
    CHECK(std::abs(com.x() - com0.x()) < 1e-9);
    CHECK(sim.qvel().cwiseAbs().maxCoeff() < 1e-9);
  }
}

}  // namespace

TEST_CASE("corpus: a xacro-style arm with COLLADA and STL meshes and a massless base") {
  const RobotModel m = LoadTestRobot("arm6");
  CHECK(m.name == "arm6");
  CHECK(m.nq() == 6);
  CHECK(m.nu() == 0);
  CHECK(DofNames(m) == std::vector<std::string>{"shoulder_pan_joint", "shoulder_lift_joint",
                                                "elbow_joint", "wrist_1_joint", "wrist_2_joint",
                                                "wrist_3_joint"});
  CHECK(m.links.size() == 9);
  // 3.7 + 8.393 + 2.275 + 1.219 + 1.219 + 0.1879
  CHECK(m.TotalMass() == doctest::Approx(16.9939).epsilon(1e-12));
  // base_link has no <inertial>: massless, so welded to the world, and said so
  CHECK(m.fixed_base);
  CHECK(Link(m, "base_link").mass == 0.0);
  CHECK(Link(m, "tool0").mass == 0.0);
  REQUIRE(m.warnings.size() == 2);
  CHECK(m.warnings[0].find("arm6.urdf:56: joint 'shoulder_lift_joint'") != std::string::npos);
  CHECK(m.warnings[0].find("dynamics.friction 0.2") != std::string::npos);
  CHECK(m.warnings[1].find("link 'base_link'") != std::string::npos);
  CHECK(m.warnings[1].find("welded to the world") != std::string::npos);
  const double pi = 3.14159265;  // as the file rounds it
  const struct {
    const char* joint;
    double lower, upper;
  } limits[] = {{"shoulder_pan_joint", -pi, pi},
                {"shoulder_lift_joint", -2.0, 2.0},
                {"elbow_joint", -2.8, 2.8},
                {"wrist_1_joint", -pi, pi},
                {"wrist_3_joint", -2 * pi, 2 * pi}};
  for (const auto& l : limits) {
    CAPTURE(l.joint);
    const JointSpec& j = Joint(m, l.joint);
    CHECK(j.type == JointType::kRevolute);
    CHECK(j.limited);
    CHECK(j.lower == doctest::Approx(l.lower).epsilon(1e-8));
    CHECK(j.upper == doctest::Approx(l.upper).epsilon(1e-8));
  }
  CHECK(Joint(m, "wrist_2_joint").type == JointType::kContinuous);
  CHECK_FALSE(Joint(m, "wrist_2_joint").limited);
  CHECK(Joint(m, "elbow_joint").damping == 0.5);
  // STL in millimetres, scaled 0.001: a 100 x 100 x 425 mm box from the joint up
  const LinkSpec& upper = Link(m, "upper_arm_link");
  REQUIRE(upper.collisions.size() == 1);
  CheckBounds(upper.collisions[0], Vec3(-0.05, -0.05, 0), Vec3(0.05, 0.05, 0.425));
  // COLLADA in centimetres (<unit meter="0.01">), a 12 cm cube whose node is moved 4 cm up:
  // the unit and the node transform apply, the Z_UP axis stays up
  const LinkSpec& shoulder = Link(m, "shoulder_link");
  REQUIRE(shoulder.collisions.size() == 1);
  CheckBounds(shoulder.collisions[0], Vec3(-0.06, -0.06, -0.02), Vec3(0.06, 0.06, 0.10));
  CHECK(shoulder.visuals.at(0).mesh_path == shoulder.collisions[0].mesh_path);  // file:// too
  CheckSimulates(m);
}

TEST_CASE("corpus: a wheeled base with virtual sensor frames") {
  const RobotModel m = LoadTestRobot("rover");
  CHECK(m.nq() == 2);
  CHECK(DofNames(m) == std::vector<std::string>{"left_wheel_joint", "right_wheel_joint"});
  for (const char* wheel : {"left_wheel_joint", "right_wheel_joint"}) {
    CHECK(Joint(m, wheel).type == JointType::kContinuous);
    CHECK_FALSE(Joint(m, wheel).limited);
    CHECK(Joint(m, wheel).damping == 0.01);
  }
  CHECK(m.links.size() == 8);
  CHECK(m.TotalMass() == doctest::Approx(20 + 2 + 2 + 0.5).epsilon(1e-12));
  CHECK_FALSE(m.fixed_base);  // the chassis is the root and has mass
  CHECK(m.warnings.empty());
  for (const char* frame : {"imu_link", "laser_frame", "camera_link", "camera_optical_frame"})
    CHECK(Link(m, frame).mass == 0.0);
  // a 20 kg box 0.5 x 0.4 x 0.2 m: m (b^2 + c^2) / 12 and so on
  const Vec3 box = Link(m, "base_link").inertia_diag;
  CHECK(box.x() == doctest::Approx(20.0 / 12 * (0.16 + 0.04)).epsilon(1e-8));
  CHECK(box.y() == doctest::Approx(20.0 / 12 * (0.25 + 0.04)).epsilon(1e-8));
  CHECK(box.z() == doctest::Approx(20.0 / 12 * (0.25 + 0.16)).epsilon(1e-8));
  const Shape& wheel = Link(m, "left_wheel").collisions.at(0);
  CHECK(wheel.type == ShapeType::kCylinder);
  CHECK(wheel.size.x() == 0.1);
  CHECK(wheel.size.y() == 0.025);
  CheckSimulates(m);
}

TEST_CASE("corpus: a quadruped with OBJ meshes and fixed feet") {
  const RobotModel m = LoadTestRobot("quad");
  CHECK(m.nq() == 12);
  std::vector<std::string> names;
  for (const char* leg : {"FL", "FR", "RL", "RR"})
    for (const char* j : {"_hip_joint", "_thigh_joint", "_calf_joint"})
      names.push_back(std::string(leg) + j);
  CHECK(DofNames(m) == names);
  CHECK(m.links.size() == 18);  // trunk, imu, 4 x (hip, thigh, calf, foot)
  CHECK(m.TotalMass() == doctest::Approx(6 + 4 * (0.6 + 1.0 + 0.2 + 0.05)).epsilon(1e-12));
  CHECK_FALSE(m.fixed_base);
  CHECK(m.warnings.empty());
  for (const char* leg : {"FL", "FR", "RL", "RR"}) {
    CAPTURE(leg);
    const std::string l(leg);
    CHECK(Joint(m, l + "_hip_joint").lower == doctest::Approx(-46 * kDeg).epsilon(1e-10));
    CHECK(Joint(m, l + "_hip_joint").upper == doctest::Approx(46 * kDeg).epsilon(1e-10));
    CHECK(Joint(m, l + "_thigh_joint").lower == doctest::Approx(-60 * kDeg).epsilon(1e-10));
    CHECK(Joint(m, l + "_thigh_joint").upper == doctest::Approx(240 * kDeg).epsilon(1e-10));
    CHECK(Joint(m, l + "_calf_joint").lower == doctest::Approx(-154.5 * kDeg).epsilon(1e-10));
    CHECK(Joint(m, l + "_calf_joint").upper == doctest::Approx(-52.5 * kDeg).epsilon(1e-10));
    CHECK(Joint(m, l + "_foot_fixed").type == JointType::kFixed);
    CHECK(Link(m, l + "_foot").mass == 0.05);
  }
  // a full inertia tensor is diagonalised: the trace is kept, the centre of mass too
  const LinkSpec& trunk = Link(m, "trunk");
  CHECK(trunk.inertia_diag.sum() ==
        doctest::Approx(0.0158533 + 0.0377999 + 0.0456542).epsilon(1e-12));
  CHECK((trunk.X_LI.p - Vec3(0.012, 0.002, -0.0005)).norm() < 1e-15);
  CheckBounds(trunk.collisions.at(0), Vec3(-0.19, -0.05, -0.05), Vec3(0.19, 0.05, 0.05));
  CheckBounds(Link(m, "RR_calf").collisions.at(0), Vec3(-0.01, -0.01, -0.2), Vec3(0.01, 0.01, 0));
  CheckSimulates(m);
}

TEST_CASE("corpus: a humanoid of capsules") {
  const RobotModel m = LoadTestRobot("humanoid");
  CHECK(m.nq() == 9);
  CHECK(DofNames(m) == std::vector<std::string>{"abdomen_y", "left_shoulder", "left_elbow",
                                                "right_shoulder", "right_elbow", "left_hip",
                                                "left_knee", "right_hip", "right_knee"});
  CHECK(m.links.size() == 13);
  // 8 + 12 + 3 + 2 x (1.5 + 1 + 5 + 3 + 1)
  CHECK(m.TotalMass() == doctest::Approx(46.0).epsilon(1e-12));
  CHECK_FALSE(m.fixed_base);
  CHECK(m.warnings.empty());
  CHECK(Joint(m, "abdomen_y").lower == -0.7854);
  CHECK(Joint(m, "abdomen_y").upper == 0.5236);
  CHECK(Joint(m, "left_knee").lower == 0.0);
  CHECK(Joint(m, "left_knee").upper == 2.618);
  // <capsule radius length>: size (r, length / 2)
  const Shape& pelvis = Link(m, "pelvis").collisions.at(0);
  CHECK(pelvis.type == ShapeType::kCapsule);
  CHECK(pelvis.size.x() == 0.09);
  CHECK(pelvis.size.y() == 0.07);
  const Shape& torso = Link(m, "torso").collisions.at(0);
  CHECK(torso.size.x() == 0.11);
  CHECK(torso.size.y() == 0.1);
  // the upper arm's visual is skillbridge's form of the same capsule as its Bullet-form collider
  const LinkSpec& arm = Link(m, "left_upper_arm");
  CHECK(arm.visuals.at(0).type == ShapeType::kCapsule);
  CHECK(arm.visuals.at(0).size == arm.collisions.at(0).size);
  CHECK(arm.collisions.at(0).size.y() == 0.1);
  CHECK(Link(m, "head").collisions.at(0).type == ShapeType::kSphere);
  CheckSimulates(m);
}
