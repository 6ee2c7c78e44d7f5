#pragma once
// The --camera word of `skillbridge render`: a preset or an explicit orbit camera.
//   walker                      render::WalkerCamera() (follows the torso along x)
//   jaco                        render::JacoCamera() (fixed)
//   orbit:dist,azim,elev,lx,ly,lz   a fixed MuJoCo-style orbit camera: distance (m), azimuth and
//                               elevation (deg), lookat point (m)
//   auto                        the preset of the task's robot (walker2d -> walker, jaco -> jaco)
#include <string>

#include "render/camera.h"

namespace sb::app {

// Throws InputError naming --camera and the value for anything else, a wrong count of numbers,
// a non-number, a non-finite value or distance <= 0. robot is used by "auto" only; an unknown
// robot there is an InputError too.
render::OrbitCamera ParseCameraArg(const std::string& text, const std::string& robot);

}  // namespace sb::app
