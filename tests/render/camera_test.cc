#include "render/camera.h"

#include <doctest/doctest.h>

#include "common/error.h"
#include "scene_fixtures.h"

namespace sb::render {
namespace {

using namespace testing;

constexpr double kTol = 1e-12;

TEST_CASE("orbit camera follows MuJoCo's free-camera convention") {
  OrbitCamera orbit;
  orbit.distance = 2.0;
  orbit.lookat = Vec3(1, 2, 3);
  SUBCASE("azimuth 0, elevation 0: looking along +x") {
    orbit.azimuth_deg = 0;
    orbit.elevation_deg = 0;
    const Camera c = ToCamera(orbit);
    CHECK((c.position_W - Vec3(-1, 2, 3)).norm() < kTol);
    CHECK((c.up_W - Vec3::UnitZ()).norm() < kTol);
  }
  SUBCASE("azimuth 90: looking along +y") {
    orbit.azimuth_deg = 90;
    orbit.elevation_deg = 0;
    CHECK((ToCamera(orbit).position_W - Vec3(1, 0, 3)).norm() < 1e-12);
  }
  SUBCASE("negative elevation looks down from above") {
    orbit.azimuth_deg = 0;
    orbit.elevation_deg = -30;
    const Camera c = ToCamera(orbit);
    CHECK(c.position_W.z() == doctest::Approx(3 + 2 * 0.5));
    CHECK(c.position_W.x() == doctest::Approx(1 - 2 * std::sqrt(3.0) / 2));
    // up is perpendicular to the view
    CHECK(std::abs((c.target_W - c.position_W).dot(c.up_W)) < 1e-12);
  }
  orbit.distance = 0;
  CHECK_THROWS_WITH_AS(ToCamera(orbit), doctest::Contains("'distance'"), InputError);
}

TEST_CASE("presets carry the task numbers") {
  const OrbitCamera walker = WalkerCamera();
  CHECK(walker.distance == 8.0);
  CHECK(walker.elevation_deg == -10.0);
  CHECK(walker.azimuth_deg == 60.0);
  CHECK(walker.track_body == "torso");
  const OrbitCamera jaco = JacoCamera();
  CHECK(jaco.distance == 2.1);
  CHECK(jaco.azimuth_deg == 200.0);
  CHECK(jaco.elevation_deg == -20.0);
  CHECK((jaco.lookat - Vec3(0.5, 0, 0.5)).norm() == 0.0);
  CHECK(jaco.track_body.empty());
  // jaco: eye = lookat - 2.1 (cos -20 cos 200, cos -20 sin 200, sin -20)
  const Camera c = ResolveCamera(jaco, {});
  const double el = -20 * M_PI / 180, az = 200 * M_PI / 180;
  CHECK(c.position_W.x() == doctest::Approx(0.5 - 2.1 * std::cos(el) * std::cos(az)));
  CHECK(c.position_W.y() == doctest::Approx(-2.1 * std::cos(el) * std::sin(az)));
  CHECK(c.position_W.z() == doctest::Approx(0.5 - 2.1 * std::sin(el)));
}

TEST_CASE("tracking follows the body's x only, by name") {
  const auto at0 = MakeDemoScene(0.0);
  const auto at5 = MakeDemoScene(5.0);
  const Camera c0 = ResolveCamera(WalkerCamera(), at0);
  const Camera c5 = ResolveCamera(WalkerCamera(), at5);
  CHECK(c5.target_W.x() == doctest::Approx(c0.target_W.x() + 5.0));
  CHECK(c5.target_W.y() == c0.target_W.y());
  CHECK(c5.target_W.z() == c0.target_W.z());
  CHECK((c5.position_W - c0.position_W - Vec3(5, 0, 0)).norm() < 1e-12);
  OrbitCamera missing = WalkerCamera();
  missing.track_body = "pelvis";
  CHECK_THROWS_WITH_AS(ResolveCamera(missing, at0), doctest::Contains("'pelvis'"), InputError);
}

}  // namespace
}  // namespace sb::render
