#include "render/camera.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "common/error.h"

namespace sb::render {

namespace {
double DegToRad(double deg) { return deg * std::numbers::pi / 180.0; }
}  // namespace

Camera ToCamera(const OrbitCamera& orbit) {
  if (!(orbit.distance > 0.0) || !std::isfinite(orbit.distance)) {
    std::ostringstream msg;
    msg << "orbit camera field 'distance': value '" << orbit.distance << "': must be > 0";
    throw InputError(msg.str());
  }
  const double az = DegToRad(orbit.azimuth_deg);
  const double el = DegToRad(orbit.elevation_deg);
  const Vec3 forward(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const Vec3 up(-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el));
  Camera camera;
  camera.target_W = orbit.lookat;
  camera.position_W = orbit.lookat - orbit.distance * forward;
  camera.up_W = up;
  camera.fovy_deg = orbit.fovy_deg;
  return camera;
}

Camera ResolveCamera(const OrbitCamera& orbit, const std::vector<physics::VisualInstance>& scene) {
  OrbitCamera tracked = orbit;
  if (!orbit.track_body.empty()) {
    Vec3 sum = Vec3::Zero();
    int count = 0;
    for (const auto& instance : scene) {
      if (instance.body != orbit.track_body) continue;
      sum += instance.X_WS.p;
      ++count;
    }
    if (count == 0) {
      throw InputError("camera: tracked body '" + orbit.track_body +
                       "' has no visual shape in the scene");
    }
    const Vec3 p_WB = sum / count;
    if (orbit.track_x) tracked.lookat.x() = p_WB.x();
    if (orbit.track_y) tracked.lookat.y() = p_WB.y();
    if (orbit.track_z) tracked.lookat.z() = p_WB.z();
  }
  return ToCamera(tracked);
}

namespace {

// The default orbit camera moved to look at `lookat` from `distance` (m) at these angles (deg).
OrbitCamera Orbit(double distance, double azimuth_deg, double elevation_deg, const Vec3& lookat) {
  OrbitCamera camera;
  camera.distance = distance;
  camera.azimuth_deg = azimuth_deg;
  camera.elevation_deg = elevation_deg;
  camera.lookat = lookat;
  return camera;
}

}  // namespace

OrbitCamera WalkerCamera() {
  OrbitCamera camera = Orbit(8.0, 60.0, -10.0, Vec3(0.0, 0.0, 1.0));
  camera.track_body = "torso";
  camera.track_x = true;
  return camera;
}

OrbitCamera JacoCamera() { return Orbit(2.1, 200.0, -20.0, Vec3(0.5, 0.0, 0.5)); }

void CheckCamera(const Camera& camera) {
  auto fail = [](const std::string& field, const std::string& problem) {
    throw InputError("camera field '" + field + "': " + problem);
  };
  if (!camera.position_W.allFinite()) fail("position_W", "not finite");
  if (!camera.target_W.allFinite()) fail("target_W", "not finite");
  if (!camera.up_W.allFinite()) fail("up_W", "not finite");
  if (!(camera.fovy_deg > 0.0 && camera.fovy_deg < 180.0)) {
    fail("fovy_deg", "value '" + std::to_string(camera.fovy_deg) + "': must be in (0, 180)");
  }
  const Vec3 view = camera.target_W - camera.position_W;
  if (view.norm() < 1e-9) fail("target_W", "equals position_W");
  if (view.normalized().cross(camera.up_W).norm() < 1e-9) fail("up_W", "parallel to the view");
}

}  // namespace sb::render
