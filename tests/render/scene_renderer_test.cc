#include "render/scene_renderer.h"

#include <doctest/doctest.h>

#include <fstream>
#include <tuple>

#include "common/error.h"
#include "scene_fixtures.h"

namespace sb::render {
namespace {

using namespace testing;

constexpr Rgb8 kBg{20, 40, 60};

RenderOptions PlainOptions() {
  RenderOptions options;
  options.width = 320;
  options.height = 240;
  options.sky_gradient = false;
  options.background = kBg;
  return options;
}

VisualInstance RedBox(const Vec3& p_W) {
  return MakeVisual(ShapeType::kBox, {0.5, 0.5, 0.5}, p_W, {0.9, 0.1, 0.1, 1.0}, "box");
}

// |silhouette edge - projected edge| within a pixel and a half: the silhouette is the pixels a
// supersample of the shape touches, the projection is continuous
constexpr double kEdgeTolerancePx = 1.5;

void CheckSilhouetteMatchesProjection(const Image& image, const Camera& camera,
                                      const VisualInstance& box) {
  double x0, y0, x1, y1;
  ProjectedBoxBounds(camera, image.width, image.height, box, &x0, &y0, &x1, &y1);
  const Box s = Silhouette(image, kBg);
  REQUIRE_FALSE(s.empty());
  CHECK(std::abs(s.x0 - x0) <= kEdgeTolerancePx);
  CHECK(std::abs(s.x1 + 1 - x1) <= kEdgeTolerancePx);
  CHECK(std::abs(s.y0 - y0) <= kEdgeTolerancePx);
  CHECK(std::abs(s.y1 + 1 - y1) <= kEdgeTolerancePx);
}

TEST_CASE("one box in front of the camera: background corners, object in the projected region") {
  Renderer renderer(PlainOptions());
  const Camera camera = FrontCamera();
  const VisualInstance box = RedBox(Vec3::Zero());
  const Image image = renderer.Render({box}, camera);
  REQUIRE(image.width == 320);
  REQUIRE(image.height == 240);
  for (const auto& [x, y] : {std::pair{0, 0}, {319, 0}, {0, 239}, {319, 239}}) {
    CHECK(image.At(x, y) == kBg);
  }
  // front face: half extent 0.5 m at 4.5 m, tan(22.5 deg) * 4.5 m = 1.864 m per half height
  const Rgb8 centre = image.At(160, 120);
  CHECK(centre.r > 3 * centre.g);
  CHECK(centre.r > 3 * centre.b);
  CheckSilhouetteMatchesProjection(image, camera, box);
  const Box s = Silhouette(image, kBg);
  CHECK(std::abs((s.x0 + s.x1 + 1) / 2.0 - 160.0) <= 1.0);
  CHECK(std::abs((s.y0 + s.y1 + 1) / 2.0 - 120.0) <= 1.0);
}

TEST_CASE("on the sky background, corners show the sky colour of their view direction") {
  RenderOptions options = PlainOptions();
  options.sky_gradient = true;
  Renderer renderer(options);
  const Camera camera = FrontCamera();
  const Image image = renderer.Render({RedBox(Vec3::Zero())}, camera);
  // the corner pixel's ray: up = tan(22.5 deg), right = up * aspect, forward 1 (camera frame)
  const double tan_half = std::tan(22.5 * std::numbers::pi / 180.0);
  auto expected = [&](double up_sign) {
    const Vec3 ray(tan_half * 320 / 240, 1.0, up_sign * tan_half);  // world: x right, y forward
    const double z = std::max(0.0, ray.normalized().z());
    const Vec3 c =
        options.sky_horizon + (options.sky_zenith - options.sky_horizon) * std::pow(z, 0.6);
    return Vec3(255 * c.x(), 255 * c.y(), 255 * c.z());
  };
  // why 10: the dome is a 48 x 24 tessellation, colours interpolated per vertex
  constexpr double kSkyTolerance = 10.0;
  for (const auto& [x, y, up] :
       {std::tuple{0, 0, 1.0}, {319, 0, 1.0}, {0, 239, -1.0}, {319, 239, -1.0}}) {
    const Rgb8 c = image.At(x, y);
    const Vec3 e = expected(up);
    CHECK(std::abs(c.r - e.x()) <= kSkyTolerance);
    CHECK(std::abs(c.g - e.y()) <= kSkyTolerance);
    CHECK(std::abs(c.b - e.z()) <= kSkyTolerance);
  }
  // the box is still where it projects, and red
  const Rgb8 centre = image.At(160, 120);
  CHECK(centre.r > 3 * centre.g);
  const Rgb8 top = image.At(160, 0);
  CHECK(top.b > top.r);  // zenith side is bluer
}

TEST_CASE("moving the box moves its silhouette the expected way") {
  Renderer renderer(PlainOptions());
  const Camera camera = FrontCamera();
  const Box centre = Silhouette(renderer.Render({RedBox(Vec3::Zero())}, camera), kBg);

  SUBCASE("+x moves it right by the projected amount") {
    const VisualInstance box = RedBox(Vec3(1.0, 0, 0));
    const Image image = renderer.Render({box}, camera);
    const Box s = Silhouette(image, kBg);
    CHECK(s.x0 > centre.x0 + 50);
    CHECK(s.x1 > centre.x1 + 50);
    CHECK(std::abs(s.y0 - centre.y0) <= 12);  // grows a little: the nearer left face shows
    CheckSilhouetteMatchesProjection(image, camera, box);
  }
  SUBCASE("+z moves it up") {
    const VisualInstance box = RedBox(Vec3(0, 0, 0.8));
    const Image image = renderer.Render({box}, camera);
    const Box s = Silhouette(image, kBg);
    CHECK(s.y1 < centre.y1 - 30);
    CHECK(s.y0 < centre.y0 - 30);
    CheckSilhouetteMatchesProjection(image, camera, box);
  }
  SUBCASE("+y (away) shrinks it about its centre") {
    const VisualInstance box = RedBox(Vec3(0, 2.0, 0));
    const Image image = renderer.Render({box}, camera);
    const Box s = Silhouette(image, kBg);
    CHECK(s.x1 - s.x0 < centre.x1 - centre.x0 - 10);
    CheckSilhouetteMatchesProjection(image, camera, box);
  }
  SUBCASE("a rotated box still matches the projection of its corners") {
    VisualInstance box = RedBox(Vec3(-0.5, 0.3, -0.2));
    box.X_WS.q = Quat(Eigen::AngleAxisd(0.6, Vec3(0.3, 1.0, 0.2).normalized()));
    CheckSilhouetteMatchesProjection(renderer.Render({box}, camera), camera, box);
  }
}

TEST_CASE("the same scene renders to identical pixels, twice and in a second renderer") {
  const auto scene = MakeDemoScene(0.3);
  const Camera camera = ResolveCamera(WalkerCamera(), scene);
  OverlayState overlay = MakeStatusOverlay("walker-hurdle", true, 7, 1);
  overlay.proximity = ProximityBar{"proximity", 0.4};
  Renderer a;
  const Image first = a.Render(scene, camera, &overlay);
  const Image second = a.Render(scene, camera, &overlay);
  Renderer b;
  const Image third = b.Render(scene, camera, &overlay);
  CHECK(first == second);
  CHECK(first == third);
  // and the overlay changed something
  CHECK_FALSE(first == a.Render(scene, camera));
}

TEST_CASE("round shapes use MuJoCo's sizes: capsule half_length is the cylindrical part") {
  RenderOptions options = PlainOptions();
  Renderer renderer(options);
  Camera camera = FrontCamera();
  camera.position_W = Vec3(0, -8, 0);
  const double r = 0.2, half_length = 0.6;
  auto vertical_extent = [&](ShapeType type) {
    const VisualInstance v =
        MakeVisual(type, {r, half_length, 0}, Vec3::Zero(), {0.2, 0.8, 0.2, 1}, "s");
    return Silhouette(renderer.Render({v}, camera), kBg);
  };
  // the nearest point of the round surface sits at depth 8 - r; top and bottom edges of the
  // silhouette are the tangent points, within the tolerance at this distance
  auto projected_top = [&](double z) { return Project(camera, 320, 240, Vec3(0, -r, z)).y; };
  const Box capsule = vertical_extent(ShapeType::kCapsule);
  const Box cylinder = vertical_extent(ShapeType::kCylinder);
  const Box sphere = vertical_extent(ShapeType::kSphere);
  CHECK(std::abs(capsule.y0 - projected_top(half_length + r)) <= 2.0);
  CHECK(std::abs(cylinder.y0 - projected_top(half_length)) <= 2.0);
  CHECK(std::abs(sphere.y0 - projected_top(r)) <= 2.0);
  // all three share the radius, so the same width
  CHECK(std::abs((capsule.x1 - capsule.x0) - (sphere.x1 - sphere.x0)) <= 1);
  CHECK(std::abs((cylinder.x1 - cylinder.x0) - (sphere.x1 - sphere.x0)) <= 1);
}

TEST_CASE("shading shows shape: a lit sphere is not flat") {
  Renderer renderer(PlainOptions());
  const VisualInstance sphere =
      MakeVisual(ShapeType::kSphere, {1.0, 0, 0}, Vec3::Zero(), {0.8, 0.8, 0.8, 1}, "ball");
  const Image image = renderer.Render({sphere}, FrontCamera());
  int lo = 255, hi = 0;
  for (int y = 80; y < 160; ++y) {
    for (int x = 120; x < 200; ++x) {
      const int v = image.At(x, y).g;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  CHECK(hi - lo > 40);
}

TEST_CASE("floor plane and sky gradient") {
  RenderOptions options;
  options.width = 320;
  options.height = 240;
  Renderer renderer(options);
  Camera camera;
  camera.position_W = Vec3(0, -6, 1.5);
  camera.target_W = Vec3(0, 0, 1.5);  // level: horizon across the middle
  const Image image = renderer.Render({MakeDemoScene()[0]}, camera);
  const TestDir floor_dir("floor");
  WritePng(floor_dir.path + "/floor.png", image);
  const Rgb8 top = image.At(5, 2);
  const Rgb8 bottom = image.At(5, 237);
  // sky: bluer at the top than near the horizon
  CHECK(top.r + 20 < static_cast<int>(options.sky_horizon.x() * 255));
  CHECK(top.b > top.r);
  // floor below the horizon: checker tones vary along the bottom row
  int lo = 255, hi = 0;
  for (int x = 0; x < 320; ++x) {
    lo = std::min<int>(lo, image.At(x, 230).g);
    hi = std::max<int>(hi, image.At(x, 230).g);
  }
  CHECK(hi - lo > 15);
  CHECK_FALSE(bottom == top);
  // just below the horizon the floor has faded into the horizon (fog) colour
  const Rgb8 far = image.At(160, 121);
  const Rgb8 horizon{static_cast<uint8_t>(options.sky_horizon.x() * 255),
                     static_cast<uint8_t>(options.sky_horizon.y() * 255),
                     static_cast<uint8_t>(options.sky_horizon.z() * 255)};
  CHECK(std::abs(far.r - horizon.r) <= 12);
  CHECK(std::abs(far.b - horizon.b) <= 12);
}

TEST_CASE("shadows darken the floor under a shape") {
  RenderOptions options;
  options.width = 320;
  options.height = 240;
  options.to_light_W = Vec3(0, 0, 1);  // sun straight up: shadow right below
  Camera camera;
  camera.position_W = Vec3(0, -3, 3);
  camera.target_W = Vec3(0, 0, 0);
  const VisualInstance floor = MakeDemoScene()[0];
  const VisualInstance ball =
      MakeVisual(ShapeType::kSphere, {0.3, 0, 0}, Vec3(1.2, 0, 1.0), {0.5, 0.5, 0.9, 1}, "ball");
  const Projected under = Project(camera, 320, 240, Vec3(1.2, 0, 0));
  const int x = static_cast<int>(under.x), y = static_cast<int>(under.y);
  Renderer lit(options);
  const int with = lit.Render({floor, ball}, camera).At(x, y).g;
  options.shadows = false;
  Renderer unlit(options);
  const int without = unlit.Render({floor, ball}, camera).At(x, y).g;
  CHECK(with < without - 30);
}

TEST_CASE("translucent shapes blend with what is behind them") {
  Renderer renderer(PlainOptions());
  VisualInstance ghost = RedBox(Vec3::Zero());
  ghost.shape.rgba = {1.0, 1.0, 1.0, 0.5};
  const Rgb8 c = renderer.Render({ghost}, FrontCamera()).At(160, 120);
  CHECK(c.r > kBg.r + 40);
  CHECK(c.r < 230);
}

TEST_CASE("transition tint changes robot shapes only") {
  Renderer renderer(PlainOptions());
  const Camera camera = FrontCamera();
  VisualInstance robot = RedBox(Vec3(-1.0, 0, 0));
  robot.is_robot = true;
  robot.shape.rgba = {0.3, 0.3, 0.9, 1};
  VisualInstance prop = RedBox(Vec3(1.0, 0, 0));
  OverlayState overlay;
  overlay.transition = true;
  overlay.transition_border = false;
  const Image plain = renderer.Render({robot, prop}, camera);
  const Image tinted = renderer.Render({robot, prop}, camera, &overlay);
  const Projected r = Project(camera, 320, 240, Vec3(-1.0, -0.5, 0));
  const Projected p = Project(camera, 320, 240, Vec3(1.0, -0.5, 0));
  CHECK(tinted.At(static_cast<int>(r.x), 120).r > plain.At(static_cast<int>(r.x), 120).r + 60);
  CHECK(tinted.At(static_cast<int>(p.x), 120) == plain.At(static_cast<int>(p.x), 120));
}

TEST_CASE("meshes load through assimp, are cached by path, and render where posed") {
  const TestDir test_dir("mesh");
  const std::string& dir = test_dir.path;
  // a unit cube [-0.5, 0.5]^3 as OBJ; as ASCII STL the same cube's front face only
  const std::string obj = dir + "/cube.obj";
  {
    std::ofstream out(obj);
    out << "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n"
           "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n"
           "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  }
  const std::string stl = dir + "/face.stl";
  {
    std::ofstream out(stl);
    out << "solid face\n"
           " facet normal 0 -1 0\n  outer loop\n   vertex -0.5 -0.5 -0.5\n   vertex 0.5 -0.5 -0.5\n"
           "   vertex 0.5 -0.5 0.5\n  endloop\n endfacet\n"
           " facet normal 0 -1 0\n  outer loop\n   vertex -0.5 -0.5 -0.5\n   vertex 0.5 -0.5 0.5\n"
           "   vertex -0.5 -0.5 0.5\n  endloop\n endfacet\nendsolid face\n";
  }
  Renderer renderer(PlainOptions());
  const Camera camera = FrontCamera();
  VisualInstance mesh =
      MakeVisual(ShapeType::kMesh, Vec3::Zero(), Vec3(0.7, 0, 0.2), {0.2, 0.7, 0.9, 1}, "link");
  mesh.shape.mesh_path = obj;
  mesh.shape.mesh_scale = Vec3(1.0, 1.0, 2.0);
  const Image image = renderer.Render({mesh}, camera);
  // the same silhouette as a box of half extents scale / 2
  VisualInstance box = MakeVisual(ShapeType::kBox, {0.5, 0.5, 1.0}, mesh.X_WS.p, {1, 1, 1, 1}, "b");
  CheckSilhouetteMatchesProjection(image, camera, box);
  renderer.Render({mesh, mesh}, camera);
  CHECK(renderer.cached_mesh_count() == 1);

  VisualInstance face = mesh;
  face.shape.mesh_path = stl;
  face.shape.mesh_scale = Vec3::Ones();
  face.X_WS.p = Vec3::Zero();
  const Box s = Silhouette(renderer.Render({face}, camera), kBg);
  const Projected corner = Project(camera, 320, 240, Vec3(0.5, -0.5, 0.5));
  CHECK(std::abs(s.x1 + 1 - corner.x) <= kEdgeTolerancePx);
  CHECK(std::abs(s.y0 - corner.y) <= kEdgeTolerancePx);
  CHECK(renderer.cached_mesh_count() == 2);
}

TEST_CASE("a mesh that cannot be read gives an error naming the file") {
  const TestDir test_dir("bad_mesh");
  const std::string& dir = test_dir.path;
  Renderer renderer(PlainOptions());
  VisualInstance mesh =
      MakeVisual(ShapeType::kMesh, Vec3::Zero(), Vec3::Zero(), {1, 1, 1, 1}, "link");
  SUBCASE("missing file") {
    mesh.shape.mesh_path = dir + "/no_such_mesh.stl";
    CHECK_THROWS_WITH_AS(renderer.Render({mesh}, FrontCamera()),
                         doctest::Contains((dir + "/no_such_mesh.stl").c_str()), InputError);
  }
  SUBCASE("garbage content") {
    mesh.shape.mesh_path = dir + "/garbage.stl";
    std::ofstream(mesh.shape.mesh_path) << "this is not a mesh\n\x01\x02\x03";
    CHECK_THROWS_WITH_AS(renderer.Preload({mesh}),
                         doctest::Contains((dir + "/garbage.stl").c_str()), InputError);
  }
  CHECK(renderer.cached_mesh_count() == 0);
}

TEST_CASE("bad options, cameras and shapes are input errors naming the field") {
  RenderOptions options;
  options.width = 0;
  CHECK_THROWS_WITH_AS(Renderer{options}, doctest::Contains("'width'"), InputError);
  options = RenderOptions();
  options.supersample = 9;
  CHECK_THROWS_WITH_AS(Renderer{options}, doctest::Contains("'supersample'"), InputError);

  Renderer renderer(PlainOptions());
  Camera camera = FrontCamera();
  camera.fovy_deg = 0.0;
  CHECK_THROWS_WITH_AS(renderer.Render({}, camera), doctest::Contains("fovy_deg"), InputError);
  camera = FrontCamera();
  camera.up_W = Vec3(0, 1, 0);  // parallel to the view direction
  CHECK_THROWS_WITH_AS(renderer.Render({}, camera), doctest::Contains("up_W"), InputError);

  VisualInstance box = RedBox(Vec3::Zero());
  box.shape.size.x() = -1.0;
  CHECK_THROWS_WITH_AS(renderer.Render({box}, FrontCamera()), doctest::Contains("body 'box'"),
                       InputError);
  box = RedBox(Vec3(NAN, 0, 0));
  CHECK_THROWS_AS(renderer.Render({box}, FrontCamera()), InputError);
}

TEST_CASE("resolution can change between frames") {
  Renderer renderer(PlainOptions());
  renderer.SetResolution(200, 100);
  const Image image = renderer.Render({RedBox(Vec3::Zero())}, FrontCamera());
  CHECK(image.width == 200);
  CHECK(image.height == 100);
  CHECK(image.At(0, 0) == kBg);
  CHECK(image.At(100, 50).r > 100);
  CHECK_THROWS_AS(renderer.SetResolution(-1, 100), InputError);
}

}  // namespace
}  // namespace sb::render
