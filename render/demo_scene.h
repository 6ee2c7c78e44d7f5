#pragma once
// A fixed scene with every primitive type (no mesh), for the renderer's tests and benchmark
// without any physics: a walker-like capsule figure with its torso at x, a box hurdle, a sphere,
// a cylinder, a translucent target, on a floor plane. Bodies of the figure are is_robot.
#include <string>
#include <vector>

#include "physics/types.h"

namespace sb::render {

physics::VisualInstance MakeVisual(physics::ShapeType type, const physics::Vec3& size,
                                   const physics::Vec3& p_W, const Eigen::Vector4d& rgba,
                                   const std::string& body, bool is_robot = false);

std::vector<physics::VisualInstance> MakeDemoScene(double torso_x = 0.0);

}  // namespace sb::render
