#include "render/overlay.h"

#include <doctest/doctest.h>

#include "render/scene_renderer.h"
#include "scene_fixtures.h"

namespace sb::render {
namespace {

using namespace testing;

constexpr Rgb8 kGrey{100, 100, 100};

int CountColour(const Image& image, Rgb8 c, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) n += image.At(x, y) == c;
  }
  return n;
}

TEST_CASE("captions name the acting controller") {
  CHECK(ControllerCaption("jaco-hit", false) == "jaco-hit");
  CHECK(ControllerCaption("jaco-hit", true) == "transition -> jaco-hit");
  const OverlayState s = MakeStatusOverlay("walker-jump", true, 42, 3);
  REQUIRE(s.lines.size() == 3);
  CHECK(s.lines[0] == "transition -> walker-jump");
  CHECK(s.lines[1] == "step 42");
  CHECK(s.lines[2] == "successes 3");
  CHECK(s.transition);
}

TEST_CASE("text is drawn inside its measured box") {
  Image image(200, 60, kGrey);
  const std::string text = "step 123";
  DrawText(&image, 10, 10, text, 2, {255, 255, 255});
  const Box s = Silhouette(image, kGrey);
  REQUIRE_FALSE(s.empty());
  CHECK(s.x0 >= 10);
  CHECK(s.y0 >= 10);
  CHECK(s.x1 < 10 + TextWidth(text, 2));
  CHECK(s.y1 < 10 + TextHeight(text, 2));
  CHECK(TextWidth(text, 2) == 2 * TextWidth(text, 1));
  // non-printable characters do not crash the font tables
  DrawText(&image, 0, 0, "\x01\x7f\xff", 1, {0, 0, 0});
}

TEST_CASE("proximity bar fill is proportional to the value, clamped") {
  auto fill_px = [](double value) {
    Image image(400, 300, kGrey);
    OverlayState overlay;
    overlay.proximity = ProximityBar{"dist", value};
    DrawOverlay(overlay, &image);
    // the bar sits in the bottom-left; count its row's non-empty (not the dark 60,60,60) pixels
    int best = 0;
    for (int y = 250; y < 300; ++y) {
      int n = 0;
      for (int x = 0; x < 200; ++x) {
        const Rgb8 c = image.At(x, y);
        n += c.b == 40 && (c.r > 100 || c.g > 100);
      }
      best = std::max(best, n);
    }
    return best;
  };
  const int quarter = fill_px(0.25), three_quarters = fill_px(0.75), full = fill_px(1.0);
  CHECK(quarter == doctest::Approx(full * 0.25).epsilon(0.03));
  CHECK(three_quarters == doctest::Approx(full * 0.75).epsilon(0.03));
  CHECK(fill_px(3.0) == full);
  CHECK(fill_px(-1.0) == 0);
  CHECK(fill_px(std::nan("")) == 0);
  CHECK(full == 100);  // width / 4
}

TEST_CASE("transition segments get a border in the transition colour") {
  Image plain(320, 240, kGrey);
  Image marked = plain;
  OverlayState overlay;
  DrawOverlay(overlay, &plain);
  CHECK(plain.At(0, 0) == kGrey);
  overlay.transition = true;
  DrawOverlay(overlay, &marked);
  for (const auto& [x, y] : {std::pair{0, 0}, {319, 0}, {0, 239}, {319, 239}, {160, 1}}) {
    CHECK(marked.At(x, y) == overlay.transition_color);
  }
  CHECK(marked.At(160, 120) == kGrey);
  // the first text line takes the transition colour too
  overlay.lines = {"transition -> jaco-hit"};
  Image text = Image(320, 240, kGrey);
  DrawOverlay(overlay, &text);
  CHECK(CountColour(text, overlay.transition_color, 6, 6, 200, 30) > 50);
}

TEST_CASE("overlay gallery: a status frame for each preset (written under SB_RENDER_TEST_OUT)") {
  const TestDir test_dir("gallery");
  const std::string& dir = test_dir.path;
  Renderer renderer;
  const auto scene = MakeDemoScene(2.0);
  OverlayState acting = MakeStatusOverlay("walker-hurdle", false, 120, 2);
  acting.proximity = ProximityBar{"proximity", 0.3};
  OverlayState transition = MakeStatusOverlay("walker-hurdle", true, 121, 2);
  transition.proximity = ProximityBar{"proximity", 0.8};
  const Image a = renderer.Render(scene, ResolveCamera(WalkerCamera(), scene), &acting);
  const Image b = renderer.Render(scene, ResolveCamera(WalkerCamera(), scene), &transition);
  const Image c = renderer.Render(scene, ResolveCamera(JacoCamera(), scene), &transition);
  WritePng(dir + "/walker_acting.png", a);
  WritePng(dir + "/walker_transition.png", b);
  WritePng(dir + "/jaco_transition.png", c);
  CHECK_FALSE(a == b);
  CHECK(b.At(0, 0) == transition.transition_color);
  CHECK_FALSE(a.At(0, 0) == transition.transition_color);
}

}  // namespace
}  // namespace sb::render
