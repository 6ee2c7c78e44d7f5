#pragma once
// Cameras: an explicit look-at camera, MuJoCo's orbit ("free camera") form, body tracking, and the
// presets for the walker and Jaco tasks. World frame W: z up, as in Bullet and MuJoCo.
#include <string>
#include <vector>

#include "physics/types.h"

namespace sb::render {

using physics::Vec3;

// A pinhole camera looking from position_W at target_W.
struct Camera {
  Vec3 position_W{0.0, -3.0, 1.0};  // eye (m)
  Vec3 target_W{0.0, 0.0, 0.5};     // look-at point (m)
  Vec3 up_W = Vec3::UnitZ();        // world up hint; must not be parallel to the view direction
  double fovy_deg = 45.0;           // vertical field of view (deg), MuJoCo's default
};

// MuJoCo's free camera (mjvCamera with type mjCAMERA_FREE), angles in degrees:
//   forward = (cos(el) cos(az), cos(el) sin(az), sin(el))
//   position = lookat - distance * forward,   up = (-sin(el) cos(az), -sin(el) sin(az), cos(el))
// so azimuth 0 looks along +x, azimuth 90 along +y, and a negative elevation looks down from above.
struct OrbitCamera {
  double distance = 3.0;         // eye to lookat (m), > 0
  double azimuth_deg = 90.0;     // about world z, from +x (deg)
  double elevation_deg = -20.0;  // above (<0: looking down) the horizontal plane (deg)
  Vec3 lookat{0.0, 0.0, 0.5};    // point looked at (m)
  double fovy_deg = 45.0;        // vertical field of view (deg)

  // Tracking: if track_body is non-empty, each tracked axis of lookat is replaced by that axis of
  // the body's position, the mean of the world positions of its visual shapes (so the shapes'
  // centre, not the link frame). Untracked axes keep lookat's value.
  std::string track_body;
  bool track_x = true;
  bool track_y = false;
  bool track_z = false;
};

// The look-at camera of an orbit camera (tracking not applied).
Camera ToCamera(const OrbitCamera& orbit);

// Applies tracking, then ToCamera. Throws InputError naming the body if track_body is set and no
// instance belongs to it.
Camera ResolveCamera(const OrbitCamera& orbit, const std::vector<physics::VisualInstance>& scene);

// Walker tasks: distance 8 m, azimuth 60 deg, elevation -10 deg, following the x of "torso";
// lookat height 1.0 m (the torso stands at about 1.25 m in walker_v1.xml).
OrbitCamera WalkerCamera();

// Jaco tasks: distance 2.1 m, azimuth 200 deg, elevation -20 deg, lookat (0.5, 0, 0.5) m, fixed.
OrbitCamera JacoCamera();

// Throws InputError unless the camera is usable: finite values, fovy in (0, 180), eye != target,
// up not parallel to the view direction.
void CheckCamera(const Camera& camera);

}  // namespace sb::render
