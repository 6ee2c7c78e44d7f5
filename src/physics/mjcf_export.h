#pragma once
// RobotModel to MuJoCo MJCF text, for side-by-side runs against MuJoCo (bench, parity checks).
// Plain text generation: no MuJoCo or Bullet dependency. Virtual links (mass 0, no geometry)
// whose child joint starts at their origin are folded into the child body, so the walker's
// slide-x, slide-z, hinge-y chain becomes one body with three joints, as in the reference.
#include <string>

#include "physics/robot_model.h"

namespace sb::physics {

struct MjcfOptions {
  std::string integrator = "Euler";  // "Euler" | "RK4"
  double timestep = 0.002;           // s
  bool add_floor = true;             // a plane at z = 0 that the robot collides with
  double floor_friction = 0.7;
};

std::string ExportMjcf(const RobotModel& model, const MjcfOptions& options = {});

}  // namespace sb::physics
