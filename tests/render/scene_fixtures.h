#pragma once
// Scenes, projection and pixel helpers shared by the render tests.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "physics/types.h"
#include "render/camera.h"
#include "render/demo_scene.h"
#include "render/image.h"
#include "support/test_files.h"

namespace sb::render::testing {

using physics::Pose;
using physics::Quat;
using physics::ShapeType;
using physics::Vec3;
using physics::VisualInstance;

// A scratch directory kept under $SB_RENDER_TEST_OUT/<name> if that is set.
class TestDir : public sb::testing::ScratchDir {
 public:
  explicit TestDir(const std::string& name)
      : ScratchDir(name, "SB_RENDER_TEST_OUT", "sb_render_") {}
};

// Pixel bounding box [x0, x1] x [y0, y1] of the pixels that differ from bg; x0 > x1 if none.
struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  bool empty() const { return x1 < x0; }
};

inline Box Silhouette(const Image& image, Rgb8 bg, int tolerance = 0) {
  Box box;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgb8 c = image.At(x, y);
      if (std::abs(c.r - bg.r) <= tolerance && std::abs(c.g - bg.g) <= tolerance &&
          std::abs(c.b - bg.b) <= tolerance) {
        continue;
      }
      box.x0 = std::min(box.x0, x);
      box.x1 = std::max(box.x1, x);
      box.y0 = std::min(box.y0, y);
      box.y1 = std::max(box.y1, y);
    }
  }
  return box;
}

// An independent pinhole projection of p_W to continuous pixel coordinates (x right, y down,
// pixel centres at +0.5), for a camera as render::Camera defines it.
struct Projected {
  double x, y;
};
inline Projected Project(const Camera& camera, int width, int height, const Vec3& p_W) {
  const Vec3 forward = (camera.target_W - camera.position_W).normalized();
  const Vec3 right = forward.cross(camera.up_W).normalized();
  const Vec3 up = right.cross(forward);
  const Vec3 d = p_W - camera.position_W;
  const double depth = d.dot(forward);
  const double tan_half = std::tan(camera.fovy_deg * std::numbers::pi / 360.0);
  const double ndc_x = d.dot(right) / depth / (tan_half * width / height);
  const double ndc_y = d.dot(up) / depth / tan_half;
  return {(ndc_x + 1.0) * width / 2.0, (1.0 - ndc_y) * height / 2.0};
}

// Bounding box of the projected corners of a box shape (a convex solid in front of the camera,
// so its silhouette's bounding box is that of its corners).
inline void ProjectedBoxBounds(const Camera& camera, int width, int height,
                               const VisualInstance& box, double* x0, double* y0, double* x1,
                               double* y1) {
  *x0 = *y0 = 1e9;
  *x1 = *y1 = -1e9;
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner_S((i & 1 ? 1 : -1) * box.shape.size.x(),
                        (i & 2 ? 1 : -1) * box.shape.size.y(),
                        (i & 4 ? 1 : -1) * box.shape.size.z());
    const Projected p = Project(camera, width, height, box.X_WS * corner_S);
    *x0 = std::min(*x0, p.x);
    *x1 = std::max(*x1, p.x);
    *y0 = std::min(*y0, p.y);
    *y1 = std::max(*y1, p.y);
  }
}

// A camera 5 m in front (-y) of the origin, looking at it level, z up.
inline Camera FrontCamera() {
  Camera camera;
  camera.position_W = Vec3(0, -5, 0);
  camera.target_W = Vec3(0, 0, 0);
  camera.up_W = Vec3::UnitZ();
  camera.fovy_deg = 45.0;
  return camera;
}

}  // namespace sb::render::testing
