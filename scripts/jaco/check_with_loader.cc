// Loads robots/jaco/jaco.urdf with skillbridge's own URDF loader and Bullet simulation, prints
// the RobotModel (links, masses, joints, actuators and the skillbridge extensions) and runs a
// pinch test: the arm held at qpos = 0 by a PD law on its six arm actuators, a 0.06 m, 0.216 kg
// cube placed between the open fingers (centred between the finger bases, its top 10 mm below
// the palm, axis-aligned with the hand). Gravity is off while the three finger actuators close
// (ctrl = +1 from t = 0); from t = 0.3 s the cube's weight (0.216 kg * 9.81 m/s^2, world -z) is
// applied to it as an external force, and from t = 1.2 s three times its weight. The cube must
// stay in the hand: within 0.06 m of the hand point (the reference's in_hand test, tasks.md
// 7.1) at t = 2 s, with all three fingers touching it.
// The contact settings are the Jaco tasks' (tasks/jaco_world.cc, docs/tasks_jaco.md): friction
// anchors on the cube (JACO_CUBE_ANCHOR=0 turns them off: the cube then slips out, the failure
// this README used to report), arm PD damping 0.02 (JACO_ARM_KD; 0.2 is at the explicit-damping
// stability limit of the wrist and shakes the cube loose).
// `sweep` as the second argument runs the 9 placements x grips of docs/tasks_jaco.md instead.
//
// Not part of the CMake build. Build the two libraries first, then (from the repository root):
//   cmake -S . -B build-jaco -DCMAKE_BUILD_TYPE=Release
//   cmake --build build-jaco --target sb_physics -j2
//   g++ -std=c++20 -O2 -Isrc -I/usr/include/eigen3 $(pkg-config --cflags bullet-float64) \
//     scripts/jaco/check_with_loader.cc build-jaco/libsb_physics.a \
//     build-jaco/libsb_common.a $(pkg-config --libs bullet-float64 urdfdom tinyxml) \
//     -lassimp -o /tmp/check_loader
//   /tmp/check_loader robots/jaco/jaco.urdf [DROP CTRL_FINGER_1 CTRL_FINGERS_2_3 | sweep]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "common/enum_names.h"
#include "physics/simulation.h"
#include "physics/urdf_loader.h"

namespace sp = sb::physics;

namespace {

int failures = 0;

void Expect(bool ok, const std::string& what) {
  if (!ok) {
    ++failures;
    std::printf("**FAIL**: %s\n", what.c_str());
  }
}

constexpr sb::EnumName<sp::ShapeType> kShapeNames[] = {
    {sp::ShapeType::kBox, "box"},           {sp::ShapeType::kSphere, "sphere"},
    {sp::ShapeType::kCylinder, "cylinder"}, {sp::ShapeType::kCapsule, "capsule"},
    {sp::ShapeType::kMesh, "mesh"},         {sp::ShapeType::kPlane, "plane"}};

sp::Vec3 HandPoint(const sp::Simulation& sim, const sp::RobotModel& m) {
  sp::Vec3 p = sp::Vec3::Zero();
  for (const char* name :
       {"hand_point_hand", "hand_point_finger_1", "hand_point_finger_2", "hand_point_finger_3"})
    p += sim.LinkPose(m.LinkIndex(name)).p / 4;
  return p;
}

void PrintModel(const sp::RobotModel& m) {
  std::printf("### RobotModel as skillbridge's loader reads it\n\n");
  std::printf("nq %d, nu %d, links %zu, fixed base %d, self collision %d, total mass %.6f kg\n\n",
              m.nq(), m.nu(), m.links.size(), m.fixed_base, m.self_collision, m.TotalMass());
  std::printf("| link | mass (kg) | collision shapes | friction |\n|---|---|---|---|\n");
  for (const sp::LinkSpec& l : m.links) {
    std::string shapes;
    for (const sp::Shape& s : l.collisions)
      shapes += std::string(sb::NameOf(kShapeNames, s.type)) + " ";
    std::printf("| %s | %.9g | %s| %g |\n", l.name.c_str(), l.mass,
                shapes.empty() ? "- " : shapes.c_str(), l.surface.friction);
  }
  std::printf(
      "\n| actuator | joint | type | range (rad) | damping | armature | ref | gear | ctrl "
      "|\n|---|---|---|---|---|---|---|---|---|\n");
  const char* expected[] = {"jaco_joint_1",        "jaco_joint_2",        "jaco_joint_3",
                            "jaco_joint_4",        "jaco_joint_5",        "jaco_joint_6",
                            "jaco_joint_finger_1", "jaco_joint_finger_2", "jaco_joint_finger_3"};
  const double gears[] = {50, 100, 100, 50, 50, 50, 10, 10, 10};
  Expect(m.nq() == 9 && m.nu() == 9, "nq == nu == 9");
  for (int a = 0; a < m.nu(); ++a) {
    const sp::JointSpec& j = m.joints[m.actuator_joints[a]];
    std::printf(
        "| %d | %s | %s | %s | %g | %g | %g | %g | [%g, %g] |\n", a, j.name.c_str(),
        sp::JointTypeName(j.type),
        j.limited ? ("[" + std::to_string(j.lower) + ", " + std::to_string(j.upper) + "]").c_str()
                  : "unlimited",
        j.damping, j.armature, j.ref, j.actuator->gear, j.actuator->ctrl_min, j.actuator->ctrl_max);
    Expect(j.name == expected[a] && j.actuator->gear == gears[a] && j.damping == 0.2 &&
               j.armature == 0.01 && j.ref == 0 && j.actuator->ctrl_min == -1 &&
               j.actuator->ctrl_max == 1 && j.limited == (a >= 6) &&
               (a < 6 || (j.lower == 0 && j.upper == 0.698132)),
           "actuator " + std::to_string(a));
    Expect(m.dof_joints[a] == m.actuator_joints[a], "qpos order == actuator order");
  }
  std::printf("\n");
}

struct PinchResult {
  bool in_hand = false;  // < 0.06 m from the hand point after 2 s (the tasks' in_hand)
  int touching = 0;      // fingers touching the cube after 2 s
  double deepest = 0.0;  // m, deepest cube contact after 2 s
};

// The pinch test; prints the table and checks if `print`.
PinchResult PinchTest(const sp::RobotModel& m, double drop, double c1, double c23,
                      bool print = true) {
  sp::SimConfig cfg;           // substep 0.002 s, friction anchors on
  cfg.solver_iterations = 20;  // the rest as tasks/jaco_world.cc JacoSimConfig()
  cfg.deterministic_pairs = true;
  cfg.gravity = sp::Vec3::Zero();
  if (const char* v = std::getenv("JACO_SOLVER_ITERATIONS")) cfg.solver_iterations = std::atoi(v);
  if (const char* v = std::getenv("JACO_CONTACT_ERP")) cfg.contact_erp = std::atof(v);
  if (const char* v = std::getenv("JACO_FRICTION_ANCHORS")) cfg.friction_anchors = std::atoi(v);
  sp::Simulation sim(cfg);
  sim.AddRobot(m);
  sp::Surface ground;
  ground.friction = 1.0;
  sim.AddPlane("ground", ground);
  // the cube in the hand frame: centred between the finger bases, top 10 mm below the palm
  // (palm's lowest point z = -0.1113), axis-aligned with the hand
  const int hand = m.LinkIndex("jaco_link_hand");
  const sp::Pose X_WH = sim.LinkPose(hand);
  sp::Pose X_HC;
  X_HC.p = sp::Vec3((-0.03978 + 0.03569) / 2, 0.0, -0.1113 - drop - 0.03);
  sp::FreeBodySpec cube;
  cube.shape.type = sp::ShapeType::kBox;
  cube.shape.size = sp::Vec3(0.03, 0.03, 0.03);
  cube.mass = 0.216;
  cube.surface.friction = 1.0;
  const char* anchor = std::getenv("JACO_CUBE_ANCHOR");
  cube.surface.friction_anchor = anchor ? std::atoi(anchor) != 0 : true;
  const char* kd_env = std::getenv("JACO_ARM_KD");
  const double kd = kd_env ? std::atof(kd_env) : 0.02;  // ctrl per rad/s
  const sp::BodyId cube_id = sim.AddFreeBody("box", cube, X_WH * X_HC);
  if (print) {
    std::printf("### Pinch test in Bullet (skillbridge Simulation)\n\n");
    std::printf(
        "| t (s) | fingers (rad) | cube pos in hand frame (m) | cube - hand point (m) | "
        "finger contacts |\n|---|---|---|---|---|\n");
  }
  PinchResult result;
  const int steps = 1000;  // 2 s at 0.002 s
  const int print_every =
      std::getenv("JACO_PRINT_EVERY") ? std::atoi(std::getenv("JACO_PRINT_EVERY")) : 100;
  Eigen::VectorXd ctrl = Eigen::VectorXd::Zero(9);
  for (int k = 0; k <= steps; ++k) {
    if (k % print_every == 0) {
      int touching = 0;
      for (int f = 1; f <= 3; ++f)
        touching += sim.InContact(
            sim.LinkBody(m.LinkIndex("jaco_link_finger_" + std::to_string(f))), cube_id);
      const sp::Vec3 c = sim.GetFreeBodyState(cube_id).X_WB.p;
      const sp::Vec3 c_H = sim.LinkPose(hand).Inverse() * c;
      const double d = (c - HandPoint(sim, m)).norm();
      if (print)
        std::printf("| %.1f | %.3f %.3f %.3f | (%.4f, %.4f, %.4f) | %.4f | %d |\n", sim.time(),
                    sim.qpos()[6], sim.qpos()[7], sim.qpos()[8], c_H.x(), c_H.y(), c_H.z(), d,
                    touching);
      if (k == steps) {
        result.in_hand = d < 0.06;
        result.touching = touching;
        for (const sp::Contact& c : sim.contacts())
          if (c.body_a == cube_id || c.body_b == cube_id)
            result.deepest = std::max(result.deepest, -c.depth);
      }
      if (k == steps && print) {
        Expect(d < 0.06, "cube in hand (< 0.06 m from the hand point) after 2 s");
        Expect(touching == 3, "all three fingers touch the cube after 2 s");
        Expect(sim.qpos()[6] < 0.69 && sim.qpos()[7] < 0.69 && sim.qpos()[8] < 0.69,
               "fingers stopped by the cube, not by their limit");
      }
    }
    // hold the arm at 0 (PD on the arm actuators, clamped to [-1, 1] by the simulation)
    for (int i = 0; i < 6; ++i) ctrl[i] = -2.0 * sim.qpos()[i] - kd * sim.qvel()[i];
    ctrl[6] = c1;
    ctrl[7] = ctrl[8] = c23;
    sim.SetControl(ctrl);
    const double load = k < 150 ? 0.0 : k < 600 ? 1.0 : 3.0;  // times the cube's weight
    sim.SetExternalWrench(cube_id, sp::Vec3(0, 0, -load * 0.216 * 9.81), sp::Vec3::Zero());
    if (!sim.Substep()) {
      if (print) Expect(false, "simulation diverged");
      return {};
    }
  }
  if (print) std::printf("\n");
  return result;
}

// 3 placements (cube top 1, 10, 20 mm below the palm) x 3 grips (finger ctrl 0.3, 0.6, 1.0).
void Sweep(const sp::RobotModel& m) {
  std::printf(
      "### Pinch sweep in Bullet (after 2 s: in hand or slipped, fingers touching, deepest cube "
      "contact)\n\n| cube top below palm | grip 0.3 | grip 0.6 | grip 1.0 |\n|---|---|---|---|\n");
  int held = 0;
  for (double drop : {0.001, 0.010, 0.020}) {
    std::printf("| %.0f mm |", drop * 1000);
    for (double grip : {0.3, 0.6, 1.0}) {
      const PinchResult r = PinchTest(m, drop, grip, grip, /*print=*/false);
      held += r.in_hand;
      std::printf(" %s, %d, %.1f mm |", r.in_hand ? "held" : "**slipped**", r.touching,
                  1000 * r.deepest);
    }
    std::printf("\n");
  }
  std::printf("\n%d/9 held\n\n", held);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string urdf = argc > 1 ? argv[1] : "robots/jaco/jaco.urdf";
  const sp::RobotModel m = sp::LoadUrdfFile(urdf);
  PrintModel(m);
  if (argc > 2 && std::string(argv[2]) == "sweep") {
    Sweep(m);
    return 0;
  }
  const double drop = argc > 2 ? std::atof(argv[2]) : 0.010;
  const double c1 = argc > 3 ? std::atof(argv[3]) : 1.0;
  const double c23 = argc > 4 ? std::atof(argv[4]) : 1.0;
  PinchTest(m, drop, c1, c23);
  std::printf("%s (%d failed checks)\n", failures == 0 ? "ALL CHECKS PASSED" : "CHECKS FAILED",
              failures);
  return failures == 0 ? 0 : 1;
}
