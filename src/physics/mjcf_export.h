#pragma once
// RobotModel to MuJoCo MJCF text, for side-by-side runs against MuJoCo (bench, parity checks).
// Plain text generation: no MuJoCo or Bullet dependency. Virtual links (mass 0, no geometry)
// whose child joint starts at their origin are folded into the child body, so the walker's
// slide-x, slide-z, hinge-y chain becomes one body with three joints, as in the reference.
#include <string>
#include <vector>

#include "physics/robot_model.h"

namespace sb::physics {

// A scene object beside the robot: a free body (mass > 0; its free joint follows the robot's
// joints in qpos, position then quaternion) or a static geom (mass 0).
struct MjcfSceneBody {
  std::string name;
  Shape shape;        // kBox or kSphere, centred on the body frame
  double mass = 0.0;  // kg; inertia from the shape at uniform density
  double friction = 1.0;
  Eigen::Vector2d solref{0.02, 1.0};  // MuJoCo's (timeconst s, dampratio)
  Pose X_WB;                          // initial pose in the world
};

struct MjcfOptions {
  std::string integrator = "Euler";  // "Euler" | "RK4"
  double timestep = 0.002;           // s
  bool add_floor = true;             // a plane at z = 0 that the robot collides with
  double floor_friction = 0.7;
  Eigen::Vector2d floor_solref{0.02, 1.0};  // MuJoCo's default
  double impratio = 1.0;                    // MuJoCo's default (the Jaco scenes: 2)
  double geom_margin = 0.0;                 // m, every geom (the Jaco scenes: 0.001)
  // MuJoCo's <size>: contact and constraint-row buffers (0: MuJoCo's default, 100 contacts in
  // 2.2.2, which the Jaco's 35 primitive geoms can exceed on the floor)
  int nconmax = 0;
  int njmax = 0;
  std::vector<MjcfSceneBody> scene;  // after the robot, in this order
};

std::string ExportMjcf(const RobotModel& model, const MjcfOptions& options = {});

}  // namespace sb::physics
