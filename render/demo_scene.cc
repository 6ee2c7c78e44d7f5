#include "render/demo_scene.h"

#include <numbers>

namespace sb::render {

using physics::ShapeType;
using physics::Vec3;
using physics::VisualInstance;

VisualInstance MakeVisual(ShapeType type, const Vec3& size, const Vec3& p_W,
                          const Eigen::Vector4d& rgba, const std::string& body, bool is_robot) {
  VisualInstance v;
  v.shape.type = type;
  v.shape.size = size;
  v.shape.rgba = rgba;
  v.shape.name = body + "_geom";
  v.X_WS.p = p_W;
  v.body = body;
  v.is_robot = is_robot;
  return v;
}

std::vector<VisualInstance> MakeDemoScene(double x) {
  // walker_v1.xml's "self" material colour and rough segment sizes (m)
  const Eigen::Vector4d self{0.7, 0.5, 0.3, 1.0};
  std::vector<VisualInstance> scene;
  scene.push_back(
      MakeVisual(ShapeType::kPlane, Vec3::Zero(), Vec3::Zero(), {0.8, 0.9, 0.8, 1.0}, "floor"));
  scene.push_back(
      MakeVisual(ShapeType::kCapsule, {0.05, 0.2, 0}, {x, 0, 1.25}, self, "torso", true));
  for (const double side : {-0.08, 0.08}) {
    const std::string suffix = side < 0 ? "_left" : "";
    scene.push_back(MakeVisual(ShapeType::kCapsule, {0.05, 0.225, 0}, {x, side, 0.825}, self,
                               "thigh" + suffix, true));
    scene.push_back(MakeVisual(ShapeType::kCapsule, {0.04, 0.25, 0}, {x, side, 0.35}, self,
                               "leg" + suffix, true));
    VisualInstance foot = MakeVisual(ShapeType::kCapsule, {0.06, 0.1, 0}, {x + 0.06, side, 0.06},
                                     self, "foot" + suffix, true);
    foot.X_WS.q = physics::Quat(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitY()));
    scene.push_back(foot);
  }
  scene.push_back(MakeVisual(ShapeType::kBox, {0.1, 1.0, 0.25}, {x + 3.0, 0, 0.25},
                             {0.3, 0.5, 0.7, 1}, "hurdle"));
  scene.push_back(
      MakeVisual(ShapeType::kSphere, {0.2, 0, 0}, {x + 1.5, 1.0, 0.2}, {0.6, 0.3, 0.3, 1}, "ball"));
  scene.push_back(MakeVisual(ShapeType::kCylinder, {0.15, 0.3, 0}, {x + 1.5, -1.2, 0.3},
                             {0.3, 0.6, 0.3, 1}, "post"));
  scene.push_back(MakeVisual(ShapeType::kSphere, {0.15, 0, 0}, {x + 0.8, -0.4, 1.2},
                             {0.6, 0.3, 0.3, 0.4}, "target"));
  return scene;
}

}  // namespace sb::render
