#include "physics/simulation.h"

#include <doctest/doctest.h>

#include <cmath>

#include "common/rng.h"
#include "test_util.h"

using namespace sb::physics;
using sb::physics::testing::kLimitedArmUrdf;
using sb::physics::testing::kPendulumUrdf;
using sb::physics::testing::LoadWalker;

namespace {

constexpr double kG = 9.81;

Simulation MakeWalkerScene() {
  Simulation sim;
  sim.AddRobot(LoadWalker());
  Surface floor;
  floor.friction = 0.7;
  sim.AddPlane("floor", floor);
  return sim;
}

// Smooth pseudo-random controls in [-1, 1], precomputed (fixed seed).
std::vector<Eigen::VectorXd> NoiseControls(int steps, int nu, uint64_t seed) {
  sb::Rng rng(seed);
  std::vector<Eigen::VectorXd> out;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(nu);
  for (int t = 0; t < steps; ++t) {
    for (int i = 0; i < nu; ++i)
      u[i] = std::clamp(0.95 * u[i] + 0.3 * rng.Uniform(-1, 1), -1.0, 1.0);
    out.push_back(u);
  }
  return out;
}

}  // namespace

TEST_CASE("free box falls under gravity and comes to rest on the plane") {
  Simulation sim;
  sim.AddPlane("floor", Surface{});
  FreeBodySpec spec;
  spec.shape.type = ShapeType::kBox;
  spec.shape.size = Vec3(0.1, 0.1, 0.1);
  spec.mass = 1.0;
  Pose start;
  start.p = Vec3(0, 0, 1.0);
  const BodyId box = sim.AddFreeBody("box", spec, start);
  const int steps = static_cast<int>(std::round(1.0 / sim.config().substep));
  for (int i = 1; i <= steps; ++i) {
    REQUIRE(sim.Substep());
    const double t = i * sim.config().substep;
    if (t <= 0.35) {
      // semi-implicit Euler is within g*dt*t/2 of the exact parabola
      const double exact = 1.0 - 0.5 * kG * t * t;
      CHECK(std::abs(sim.GetFreeBodyState(box).X_WB.p.z() - exact) <=
            kG * sim.config().substep * t);
    }
  }
  const FreeBodyState rest = sim.GetFreeBodyState(box);
  CHECK(rest.X_WB.p.z() == doctest::Approx(0.1).epsilon(0.02));
  CHECK(rest.v_WB.norm() < 1e-2);
  CHECK(std::abs(rest.X_WB.p.x()) < 5e-3);  // the landing may slide it a little
  CHECK(sim.InContact(box, sim.FindBody("floor")));
}

TEST_CASE("pendulum: energy never grows in a passive swing") {
  Simulation sim;
  sim.AddRobot(LoadUrdfString(kPendulumUrdf, "pendulum.urdf"));
  Eigen::VectorXd q(1), v(1);
  q << M_PI / 2;
  v << 0.0;
  sim.SetRobotState(q, v);
  const double inertia_about_pivot = 0.001 + 1.0 * 1.0;
  auto energy = [&] {
    const double height = sim.LinkComPosition(sim.robot().LinkIndex("bob")).z();
    return 0.5 * inertia_about_pivot * sim.qvel()[0] * sim.qvel()[0] + 1.0 * kG * height;
  };
  const double e0 = energy();
  // Bullet's semi-implicit Euler is symplectic: energy oscillates within O(dt) of E0 and must
  // never drift upward. Compare the peak energy of each 2 s window with the first window's.
  const int window = 1000;
  std::vector<double> window_peak;
  double amplitude = 0.0;
  for (int i = 0; i < 10 * window; ++i) {  // 20 s, about nine periods
    REQUIRE(sim.Substep());
    if (i % window == 0) window_peak.push_back(-1e9);
    window_peak.back() = std::max(window_peak.back(), energy());
    amplitude = std::max(amplitude, std::abs(sim.qpos()[0]));
    CHECK(std::abs(energy() - e0) <= 5e-3 * e0);  // bounded: within 0.5 percent
  }
  for (double peak : window_peak) CHECK(peak <= window_peak.front() + 1e-4);
  CHECK(amplitude <= M_PI / 2 + 1e-3);  // never swings higher than it started
}

TEST_CASE("a positive control accelerates the joint in +axis, with the documented inertia") {
  sb::physics::SimConfig config;
  config.gravity = Vec3::Zero();
  Simulation sim(config);
  sim.AddRobot(LoadUrdfString(kLimitedArmUrdf, "arm.urdf"));
  Eigen::VectorXd u(1);
  u << 1.0;
  sim.SetControl(u);
  REQUIRE(sim.Substep());
  // tau = gear * ctrl = 5; I about the axis = Izz + m r^2 + armature
  const double inertia = 0.02 + 1.0 * 0.25 * 0.25 + 0.01;
  CHECK(sim.qvel()[0] > 0.0);
  CHECK(sim.qacc()[0] == doctest::Approx(5.0 / inertia).epsilon(1e-6));
  // control is clamped to its range
  u << 7.0;
  sim.SetControl(u);
  CHECK(sim.ctrl()[0] == 1.0);
}

TEST_CASE("hard joint limits hold under a sustained torque") {
  sb::physics::SimConfig config;
  config.soft_limits = false;
  Simulation sim(config);
  sim.AddRobot(LoadUrdfString(kLimitedArmUrdf, "arm.urdf"));
  for (double direction : {1.0, -1.0}) {
    Eigen::VectorXd u(1);
    u << direction;
    sim.SetControl(u);
    for (int i = 0; i < 1000; ++i) REQUIRE(sim.Substep());
    const double bound = direction > 0 ? 0.5 : -0.5;
    CHECK(std::abs(sim.qpos()[0] - bound) < 0.01);
    CHECK(std::abs(sim.qvel()[0]) < 0.05);
  }
}

TEST_CASE("a soft joint limit settles where MuJoCo's soft constraint balances the torque") {
  // At rest against the limit, the row's force f equals the torque tau and MuJoCo's
  // (A + R) f = a_ref - J a0 leaves R f = -k d pos: the joint rests past the limit by
  // A tau (1 - d) / (k d^2), with A = 1 / I, d = dmax = 0.95, k = 1 / (dmax^2 timeconst^2).
  Simulation sim;  // soft limits are the default
  sim.AddRobot(LoadUrdfString(kLimitedArmUrdf, "arm.urdf"));
  const double inertia = 0.02 + 1.0 * 0.25 * 0.25 + 0.01;  // about the axis, with armature
  const double tau = 5.0, d = 0.95, k = 1.0 / (d * d * 0.02 * 0.02);
  const double overshoot = tau / inertia * (1.0 - d) / (k * d * d);
  for (double direction : {1.0, -1.0}) {
    Eigen::VectorXd u(1);
    u << direction;
    sim.SetControl(u);
    for (int i = 0; i < 1500; ++i) REQUIRE(sim.Substep());
    CHECK(std::abs(sim.qpos()[0] - direction * (0.5 + overshoot)) < 1e-6);
    CHECK(std::abs(sim.qvel()[0]) < 1e-6);
  }
}

// Two links in a row, hinges about y; zero gravity; armature on both joints set by the caller.
std::string TwoLinkUrdf(double armature) {
  std::string urdf = R"(<?xml version="1.0"?>
<robot name="two" xmlns:skillbridge="https://skillbridge.dev/urdf">
  <link name="world"/>
  <link name="upper"><inertial><origin xyz="0.3 0 0"/><mass value="1.5"/>
    <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/></inertial></link>
  <link name="lower"><inertial><origin xyz="0.2 0.05 0"/><mass value="0.4"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.006"/></inertial></link>
  <joint name="shoulder" type="continuous"><parent link="world"/><child link="upper"/>
    <origin xyz="0 0 1"/><axis xyz="0 1 0"/><dynamics damping="0" skillbridge:armature="ARM"/>
    <skillbridge:actuator gear="1" ctrl_range="-1 1"/></joint>
  <joint name="elbow" type="continuous"><parent link="upper"/><child link="lower"/>
    <origin xyz="0.6 0 0" rpy="0.3 0 0"/><axis xyz="0 1 0"/><dynamics damping="0" skillbridge:armature="ARM"/>
    <skillbridge:actuator gear="1" ctrl_range="-1 1"/></joint>
</robot>)";
  urdf.replace(urdf.find("ARM"), 3, std::to_string(armature));
  urdf.replace(urdf.find("ARM"), 3, std::to_string(armature));
  return urdf;
}

// qacc from rest after one substep under the torque u (no gravity, no velocity terms).
Eigen::Vector2d AccelerationFromRest(double armature, const Eigen::Vector2d& u) {
  sb::physics::SimConfig config;
  config.gravity = Vec3::Zero();
  Simulation sim(config);
  sim.AddRobot(LoadUrdfString(TwoLinkUrdf(armature), "two.urdf"));
  sim.SetRobotState(Eigen::Vector2d(0.4, -0.9), Eigen::Vector2d::Zero());
  sim.SetControl(u);
  REQUIRE(sim.Substep());
  return sim.qacc();
}

TEST_CASE("armature is MuJoCo's: M + diag(a) in joint space, with no coupling") {
  // M from the chain without armature (its unit-torque accelerations are M^-1's columns), then
  // qacc with armature must be (M + aI)^-1 u for any u.
  Eigen::Matrix2d minv;
  minv.col(0) = AccelerationFromRest(0.0, Eigen::Vector2d(1, 0));
  minv.col(1) = AccelerationFromRest(0.0, Eigen::Vector2d(0, 1));
  const Eigen::Matrix2d m = minv.inverse();
  CHECK(std::abs(m(0, 1)) > 0.01);  // the links do couple: the test would see a coupled armature
  const double a = 0.05;
  for (const Eigen::Vector2d& u :
       {Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(0.3, -0.8)}) {
    const Eigen::Vector2d expected = (m + a * Eigen::Matrix2d::Identity()).inverse() * u;
    const Eigen::Vector2d got = AccelerationFromRest(a, u);
    CHECK((got - expected).cwiseAbs().maxCoeff() < 1e-9 * expected.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("determinism: the same state and controls give bit-identical states") {
  const auto controls = NoiseControls(1500, 6, 7);
  auto run = [&](Simulation& sim) {
    std::vector<Eigen::VectorXd> states;
    for (const auto& u : controls) {
      sim.SetControl(u);
      sim.Substep();
      Eigen::VectorXd s(18);
      s << sim.qpos(), sim.qvel();
      states.push_back(s);
    }
    return states;
  };
  Simulation a = MakeWalkerScene();
  Simulation b = MakeWalkerScene();
  const auto sa = run(a);
  const auto sb = run(b);
  REQUIRE(sa.size() == sb.size());
  bool identical = true;
  for (size_t t = 0; t < sa.size(); ++t)
    identical = identical && (sa[t].array() == sb[t].array()).all();
  CHECK(identical);
  // the walker really moved and touched the floor along the way
  CHECK(std::abs(sa.back()[1] - 1.25) > 0.05);

  SUBCASE("restoring a saved state replays exactly, on the same or a fresh simulation") {
    Simulation c = MakeWalkerScene();
    for (int i = 0; i < 300; ++i) {
      c.SetControl(controls[i]);
      c.Substep();
    }
    const SimState saved = c.SaveState();
    auto replay = [&](Simulation& sim) {
      sim.RestoreState(saved);
      std::vector<Eigen::VectorXd> out;
      for (int i = 300; i < 900; ++i) {
        sim.SetControl(controls[i]);
        sim.Substep();
        Eigen::VectorXd s(18);
        s << sim.qpos(), sim.qvel();
        out.push_back(s);
      }
      return out;
    };
    const auto first = replay(c);
    const auto second = replay(c);
    Simulation fresh = MakeWalkerScene();
    const auto third = replay(fresh);
    bool same = true;
    for (size_t t = 0; t < first.size(); ++t)
      same = same && (first[t].array() == second[t].array()).all() &&
             (first[t].array() == third[t].array()).all();
    CHECK(same);
  }
}

TEST_CASE("walker: sizes, mass, initial pose and ground contact") {
  Simulation sim = MakeWalkerScene();
  CHECK(sim.nq() == 9);
  CHECK(sim.nv() == 9);
  CHECK(sim.nu() == 6);
  CHECK(sim.RobotMass() == doctest::Approx(23.6771).epsilon(1e-4));
  CHECK(sim.qpos()[1] == 1.25);
  const RobotModel& m = sim.robot();
  // link frames at qpos0 (world coordinates of walker_v2.xml)
  CHECK(sim.LinkPose(m.LinkIndex("torso")).p.isApprox(Vec3(0, 0, 1.25), 1e-12));
  CHECK(sim.LinkPose(m.LinkIndex("thigh")).p.isApprox(Vec3(0, 0, 1.05), 1e-12));
  CHECK(sim.LinkPose(m.LinkIndex("foot")).p.isApprox(Vec3(0, 0, 0.1), 1e-12));
  // the reference's foot body frame: ground level, 0.2 m ahead of the ankle
  CHECK((sim.LinkPose(m.LinkIndex("foot_frame")).p - Vec3(0.2, 0, 0)).norm() < 1e-12);
  CHECK((sim.LinkPose(m.LinkIndex("foot_left_frame")).p - Vec3(0.2, 0, 0)).norm() < 1e-12);
  // COM of the foot capsule lies at its centre, (0.1, 0, 0.1)
  CHECK((sim.LinkComPosition(m.LinkIndex("foot")) - Vec3(0.1, 0, 0.1)).norm() < 1e-12);
  // drops ~4 cm onto the floor: the feet touch it, the torso does not
  for (int i = 0; i < 100; ++i) REQUIRE(sim.Substep());
  const BodyId floor = sim.FindBody("floor");
  CHECK((sim.InContact(sim.FindBody("foot"), floor) ||
         sim.InContact(sim.FindBody("foot_left"), floor)));
  CHECK_FALSE(sim.InContact(sim.FindBody("torso"), floor));
  CHECK(sim.qpos()[1] < 1.25);
  CHECK(sim.qpos()[1] > 1.15);
}

TEST_CASE("positive control on a walker hip flexes it in the documented direction") {
  Simulation sim = MakeWalkerScene();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(6);
  u[0] = -1.0;  // thigh_joint axis is -y; the joint range is [-150 deg, 0]
  sim.SetControl(u);
  for (int i = 0; i < 20; ++i) REQUIRE(sim.Substep());
  CHECK(sim.qpos()[3] < -0.01);
  CHECK(sim.qpos()[3] >= -2.62);
}

TEST_CASE("divergence is counted and reported, never silently propagated") {
  Simulation sim = MakeWalkerScene();
  Eigen::VectorXd q = sim.qpos(), v = sim.qvel();
  v[4] = std::numeric_limits<double>::quiet_NaN();
  sim.SetRobotState(q, v);
  CHECK_FALSE(sim.Substep());
  CHECK(sim.warnings()[kWarnBadQvel].count + sim.warnings()[kWarnBadQpos].count > 0);
  sim.ClearWarnings();
  CHECK(sim.warnings()[kWarnBadQvel].count == 0);
}

TEST_CASE("external wrench pushes the torso") {
  Simulation sim = MakeWalkerScene();
  const BodyId torso = sim.FindBody("torso");
  sim.SetExternalWrench(torso, Vec3(200, 0, 0), Vec3::Zero());
  for (int i = 0; i < 10; ++i) REQUIRE(sim.Substep());
  CHECK(sim.qvel()[0] > 0.05);
  sim.ClearExternalWrenches();
}

TEST_CASE("static boxes move between episodes and block the walker") {
  Simulation sim = MakeWalkerScene();
  Pose X;
  X.p = Vec3(-5, 0, 0.2);
  const BodyId curb = sim.AddStaticBox("curb1", Vec3(0.1, 2, 0.2), X, Surface{});
  X.p = Vec3(0.0, 0, 0.2);
  sim.SetStaticPose(curb, X);
  CHECK(sim.BodyPose(curb).p.x() == 0.0);
  for (int i = 0; i < 50; ++i) sim.Substep();
  // the shin overlaps the curb, so there is contact with it
  CHECK(sim.InContactWithAny(curb));
}

TEST_CASE("Reset returns to the model's default state, keeping moved scenery") {
  Simulation sim = MakeWalkerScene();
  FreeBodySpec spec;
  spec.shape.type = ShapeType::kSphere;
  spec.shape.size = Vec3(0.1, 0, 0);
  Pose start;
  start.p = Vec3(3, 0, 1);
  const BodyId ball = sim.AddFreeBody("ball", spec, start);
  Pose curb_pose;
  curb_pose.p = Vec3(-5, 0, 0.2);
  const BodyId curb = sim.AddStaticBox("curb", Vec3(0.1, 2, 0.2), curb_pose, Surface{});
  const SimState fresh = sim.SaveState();
  curb_pose.p.x() = 7.0;
  sim.SetStaticPose(curb, curb_pose);
  Eigen::VectorXd u = Eigen::VectorXd::Ones(6);
  sim.SetControl(u);
  sim.SetExternalWrench(sim.FindBody("torso"), Vec3(50, 0, 0), Vec3::Zero());
  for (int i = 0; i < 200; ++i) sim.Substep();
  sim.Reset();
  CHECK((sim.qpos().array() == fresh.qpos.array()).all());
  CHECK(sim.qvel().isZero());
  CHECK(sim.ctrl().isZero());
  CHECK(sim.time() == 0.0);
  CHECK(sim.GetFreeBodyState(ball).X_WB.p == start.p);
  CHECK(sim.BodyPose(curb).p.x() == 7.0);
  // and stepping from a reset matches stepping a fresh simulation set to the same scenery
  for (int i = 0; i < 100; ++i) sim.Substep();
  Simulation other = MakeWalkerScene();
  other.AddFreeBody("ball", spec, start);
  other.AddStaticBox("curb", Vec3(0.1, 2, 0.2), curb_pose, Surface{});
  for (int i = 0; i < 100; ++i) other.Substep();
  CHECK((sim.qpos().array() == other.qpos().array()).all());
}
