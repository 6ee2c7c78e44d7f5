#include "app/camera_arg.h"

#include <doctest/doctest.h>

#include "common/error.h"

namespace sb::app {
namespace {

TEST_CASE("camera words: presets, auto by robot, and a fixed orbit camera") {
  CHECK(ParseCameraArg("walker", "jaco").track_body == "torso");
  CHECK(ParseCameraArg("jaco", "walker2d").distance == render::JacoCamera().distance);
  CHECK(ParseCameraArg("auto", "walker2d").track_body == "torso");
  CHECK(ParseCameraArg("auto", "jaco").azimuth_deg == render::JacoCamera().azimuth_deg);
  const render::OrbitCamera o = ParseCameraArg("orbit:4.5,120,-15,1,-0.5,0.75", "walker2d");
  CHECK(o.distance == 4.5);
  CHECK(o.azimuth_deg == 120);
  CHECK(o.elevation_deg == -15);
  CHECK(o.lookat == physics::Vec3(1, -0.5, 0.75));
  CHECK(o.track_body.empty());
}

TEST_CASE("bad camera words name --camera and the value") {
  for (const char* bad :
       {"", "orbit", "orbit:", "orbit:1,2,3,4,5,6,7", "orbit:1,2,3,4,5,", "orbit:-1,0,0,0,0,0",
        "orbit:1,0,0,0,0,inf", "orbit:1,0,0,0,0,nan", "Walker", "orbit:1;0;0;0;0;0"}) {
    CAPTURE(bad);
    CHECK_THROWS_WITH_AS(ParseCameraArg(bad, "walker2d"), doctest::Contains("--camera: value"),
                         InputError);
  }
  CHECK_THROWS_WITH_AS(ParseCameraArg("auto", "cartpole"), doctest::Contains("cartpole"),
                       InputError);
}

}  // namespace
}  // namespace sb::app
