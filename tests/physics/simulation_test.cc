#include "physics/simulation.h"

#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "common/error.h"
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
  // why: the contact's Baumgarte correction (erp 0.2 per substep) drives a resting box's
  // penetration to ~1e-9 m, and InContact (below) needs the gap below contact_report_distance,
  // so the centre rests within that distance of its half height
  CHECK(std::abs(rest.X_WB.p.z() - 0.1) <= sim.config().contact_report_distance);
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
  // tau = gear * ctrl = 5; I about the axis = Izz + m r^2 + armature. From rest the damping
  // torque is zero, so one semi-implicit substep gives qvel = tau / I * dt exactly, up to rounding.
  const double inertia = 0.02 + 1.0 * 0.25 * 0.25 + 0.01;
  const double qacc = 5.0 / inertia;
  CHECK(std::abs(sim.qacc()[0] - qacc) <= 1e-9 * qacc);
  CHECK(std::abs(sim.qvel()[0] - qacc * sim.config().substep) <= 1e-12 * qacc);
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

TEST_CASE("a hip torque on the walker's leg, torso held, turns it by the closed-form angle") {
  // Every joint but the right hip welded at its reference and no gravity: the leg (thigh, leg,
  // foot) is one rigid body on one hinge, so the joint-space inertia is the scalar
  // I = armature + sum over the leg's links of (a' R Ic R' a + m |r_perp|^2), read from the URDF's
  // inertials (parallel-axis theorem about the hip axis a). The layer's step is then, exactly,
  // v += h (gear u - b v) / I (damping explicit, docs/physics.md) and q += h v (semi-implicit
  // Euler), so the two differ by rounding only.
  RobotModel model = LoadWalker();
  const int hip = model.JointIndex("thigh_joint");
  REQUIRE(hip >= 0);
  for (int j = 0; j < static_cast<int>(model.joints.size()); ++j)
    if (j != hip) {
      model.joints[j].type = JointType::kFixed;
      model.joints[j].actuator.reset();
    }
  model.dof_joints = {hip};
  model.actuator_joints = {hip};
  SimConfig config;
  config.gravity = Vec3::Zero();
  Simulation sim(config);
  sim.AddRobot(model);
  REQUIRE(sim.nq() == 1);
  REQUIRE(sim.nu() == 1);

  const JointSpec& joint = model.joints[hip];
  const int thigh = joint.child_link;
  const Pose X_WT = sim.LinkPose(thigh);
  const Vec3 a = X_WT.q * joint.axis_J;  // -y: the documented flexion axis
  CHECK((a - Vec3(0, -1, 0)).norm() < 1e-12);
  auto in_leg = [&](int l) {  // the thigh or a link below it
    while (l != thigh) {
      if (model.links[l].parent_joint < 0) return false;
      l = model.joints[model.links[l].parent_joint].parent_link;
    }
    return true;
  };
  double inertia = joint.armature;
  for (int l = 0; l < static_cast<int>(model.links.size()); ++l) {
    const LinkSpec& link = model.links[l];
    if (!in_leg(l) || link.mass == 0.0) continue;
    const Mat3 R = (sim.LinkPose(l).q * link.X_LI.q).toRotationMatrix();
    const Vec3 r = sim.LinkComPosition(l) - X_WT.p;
    const Vec3 r_perp = r - r.dot(a) * a;
    inertia += a.dot(R * link.inertia_diag.asDiagonal() * R.transpose() * a) +
               link.mass * r_perp.squaredNorm();
  }
  // the thigh's, leg's and foot's masses on 0.225, 0.7 and 0.95 m arms: about 4.7 kg m^2
  CHECK(inertia > 3.0);
  CHECK(inertia < 6.0);

  const double u = -1.0, h = sim.config().substep;  // flexion: q goes negative, from 0
  const double torque = joint.actuator->gear * u, b = joint.damping;
  sim.SetControl(Eigen::VectorXd::Constant(1, u));
  double q = joint.ref, v = 0.0;
  for (int i = 0; i < 20; ++i) {
    REQUIRE(sim.Substep());
    v += h * (torque - b * v) / inertia;
    q += h * v;
  }
  CHECK(q < -0.01);  // well inside the range [-150 deg, 0]
  CHECK(q > joint.lower + 1.0);
  CHECK(std::abs(sim.qvel()[0] - v) < 1e-9 * std::abs(v));
  CHECK(std::abs(sim.qpos()[0] - q) < 1e-9 * std::abs(q));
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

TEST_CASE("an external force on the torso changes the walker's momentum by F t") {
  // No gravity and no floor: the force is the only external one, so the COM velocity after t is
  // F t / M along the force and 0 across it (joint damping and limits are internal). The COM
  // velocity is read as the last substep's COM displacement / dt, which semi-implicit Euler makes
  // J(q) qvel up to the curvature of the COM map: at most dt L |qvel|^2 with L = 2 m, more than
  // the walker's size.
  SimConfig config;
  config.gravity = Vec3::Zero();
  Simulation sim(config);
  sim.AddRobot(LoadWalker());
  const double dt = sim.config().substep, force = 200.0;
  const int steps = 10;
  auto com_velocity_after = [&](int n) {
    Vec3 before = sim.CenterOfMass();
    for (int i = 0; i < n; ++i) {
      before = sim.CenterOfMass();
      REQUIRE(sim.Substep());
    }
    return Vec3((sim.CenterOfMass() - before) / dt);
  };
  sim.SetExternalWrench(sim.FindBody("torso"), Vec3(force, 0, 0), Vec3::Zero());
  const Vec3 v_com = com_velocity_after(steps);
  const double expected = force * steps * dt / sim.RobotMass();
  const double lag = dt * 2.0 * sim.qvel().squaredNorm();
  CAPTURE(lag);
  CHECK(lag < 0.05 * expected);  // the bound is tight enough to mean something
  CHECK(std::abs(v_com.x() - expected) <= lag);
  CHECK(std::abs(v_com.z()) <= lag);
  // cleared: the momentum stays
  sim.ClearExternalWrenches();
  const Vec3 later = com_velocity_after(steps);
  CHECK(std::abs(later.x() - expected) <= dt * 2.0 * sim.qvel().squaredNorm());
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

namespace {

// The scenery of the reset and restore tests: a 0.1 m ball, free, at (3, 0, 1), and a curb.
const FreeBodySpec kBall = [] {
  FreeBodySpec spec;
  spec.shape.type = ShapeType::kSphere;
  spec.shape.size = Vec3(0.1, 0, 0);
  return spec;
}();
const Pose kBallStart{Vec3(3, 0, 1), Quat::Identity()};
const Vec3 kCurbHalfExtents(0.1, 2, 0.2);
const Pose kCurbStart{Vec3(-5, 0, 0.2), Quat::Identity()};

}  // namespace

TEST_CASE("Reset returns to the model's default state, keeping moved scenery") {
  Simulation sim = MakeWalkerScene();
  const BodyId ball = sim.AddFreeBody("ball", kBall, kBallStart);
  Pose curb_pose = kCurbStart;
  const BodyId curb = sim.AddStaticBox("curb", kCurbHalfExtents, curb_pose, Surface{});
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
  CHECK(sim.GetFreeBodyState(ball).X_WB.p == kBallStart.p);
  CHECK(sim.BodyPose(curb).p.x() == 7.0);
  // and stepping from a reset matches stepping a fresh simulation set to the same scenery
  for (int i = 0; i < 100; ++i) sim.Substep();
  Simulation other = MakeWalkerScene();
  other.AddFreeBody("ball", kBall, kBallStart);
  other.AddStaticBox("curb", kCurbHalfExtents, curb_pose, Surface{});
  for (int i = 0; i < 100; ++i) other.Substep();
  CHECK((sim.qpos().array() == other.qpos().array()).all());
}

namespace {

// Every number of a saved state, bit for bit.
bool SameState(const SimState& a, const SimState& b) {
  auto same = [](const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
    return x.size() == y.size() && (x.array() == y.array()).all();
  };
  if (!same(a.qpos, b.qpos) || !same(a.qvel, b.qvel) || !same(a.qacc, b.qacc) ||
      !same(a.ctrl, b.ctrl) || a.time != b.time || a.free_bodies.size() != b.free_bodies.size() ||
      a.static_poses.size() != b.static_poses.size())
    return false;
  for (size_t i = 0; i < a.free_bodies.size(); ++i)
    if (a.free_bodies[i].X_WB.p != b.free_bodies[i].X_WB.p ||
        a.free_bodies[i].v_WB != b.free_bodies[i].v_WB)
      return false;
  for (size_t i = 0; i < a.static_poses.size(); ++i)
    if (a.static_poses[i].p != b.static_poses[i].p) return false;
  return true;
}

}  // namespace

TEST_CASE("RestoreState refuses any size mismatch and then leaves the simulation as it was") {
  Simulation sim = MakeWalkerScene();
  sim.AddFreeBody("ball", kBall, kBallStart);
  sim.AddStaticBox("curb", kCurbHalfExtents, kCurbStart, Surface{});
  const SimState saved = sim.SaveState();
  for (int i = 0; i < 30; ++i) sim.Substep();
  const SimState now = sim.SaveState();
  // each part in turn has a wrong size; the free body comes first in body order, so a restore
  // that wrote as it validated would have moved it before finding the static poses short
  for (int part = 0; part < 6; ++part) {
    CAPTURE(part);
    SimState bad = saved;
    switch (part) {
      case 0:
        bad.qpos.conservativeResize(bad.qpos.size() - 1);
        break;
      case 1:
        bad.qvel.conservativeResize(bad.qvel.size() + 1);
        break;
      case 2:
        bad.qacc.resize(0);
        break;
      case 3:
        bad.ctrl.resize(0);
        break;
      case 4:
        bad.free_bodies.push_back(bad.free_bodies.back());
        break;
      case 5:
        bad.static_poses.clear();
        break;
    }
    CHECK_THROWS_AS(sim.RestoreState(bad), sb::LogicError);
    CHECK(SameState(sim.SaveState(), now));
  }
  sim.RestoreState(saved);
  CHECK(SameState(sim.SaveState(), saved));
}

TEST_CASE("a scene past the broadphase's capacity is refused with a clear error") {
  Simulation sim = MakeWalkerScene();  // the floor and the walker's colliders
  int added = 0;
  std::string error;
  try {
    for (; added < 1000; ++added)
      sim.AddStaticBox("box" + std::to_string(added), Vec3(0.1, 0.1, 0.1),
                       Pose{Vec3(added, 5, 0.1), Quat::Identity()}, Surface{});
  } catch (const sb::InputError& e) {
    error = e.what();
  }
  CHECK(error.find("fixed capacity of 256") != std::string::npos);
  CHECK(error.find("box" + std::to_string(added)) != std::string::npos);
  // the refused box was not added, and the scene still steps
  CHECK(sim.FindBody("box" + std::to_string(added)) < 0);
  CHECK(added > 200);
  CHECK(sim.Substep());
}

TEST_CASE("divergence: a joint speed at the limit counts (Bullet clamps speeds to it)") {
  SimConfig config;
  config.gravity = Vec3::Zero();
  Simulation sim(config);
  sim.AddRobot(LoadUrdfString(kPendulumUrdf, "pendulum.urdf"));
  Eigen::VectorXd q(1), v(1);
  q << 0.0;
  v << 2.0 * config.divergence_limit;
  sim.SetRobotState(q, v);
  CHECK_FALSE(sim.Substep());
  CHECK(std::abs(sim.qvel()[0]) == config.divergence_limit);  // clamped, and still counted
  CHECK(sim.warnings()[kWarnBadQvel].count == 1);
}
