// How a transition-policy driver (issue 6) plugs in: any EpisodeDriver passed to RenderEpisodes
// gets its annotations drawn, "transition -> <primitive>" with the proximity bar and the orange
// border while in_transition is set.
#include <doctest/doctest.h>

#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

#include "app/render_episode.h"
#include "integration_fixtures.h"
#include "render/overlay.h"
#include "tasks/registry.h"

namespace sb::app {
namespace {

// A fixed-policy walker-forward episode whose first `transition_steps` steps are announced as a
// transition towards walker-forward, with proximity rising from 0.
class ScriptedTransitionDriver : public EpisodeDriver {
 public:
  explicit ScriptedTransitionDriver(int transition_steps)
      : inner_(tasks::MakeTask("walker-forward"), FixedPolicy::kZero),
        transition_steps_(transition_steps) {}
  const env::EnvSpec& spec() const override { return inner_.spec(); }
  const physics::Simulation& simulation() const override { return inner_.simulation(); }
  void Reset(uint64_t seed) override {
    inner_.Reset(seed);
    Annotate();
  }
  env::StepResult Step() override {
    env::StepResult r = inner_.Step();
    Annotate();
    return r;
  }
  const StepAnnotation& annotation() const override { return annotation_; }
  int elapsed_steps() const override { return inner_.elapsed_steps(); }
  std::string description() const override { return "scripted transition"; }

 private:
  void Annotate() {
    annotation_ = inner_.annotation();
    const int t = inner_.elapsed_steps();
    if (t < transition_steps_) {
      annotation_.in_transition = true;
      annotation_.proximity = static_cast<double>(t) / transition_steps_;
    }
  }
  FixedPolicyDriver inner_;
  int transition_steps_;
  StepAnnotation annotation_;
};

render::Image ReadPng(const std::string& path) {
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 3);
  REQUIRE(data != nullptr);
  render::Image image(w, h);
  std::copy(data, data + static_cast<size_t>(w) * h * 3, image.rgb.begin());
  stbi_image_free(data);
  return image;
}

TEST_CASE("a driver's transition annotations are drawn and reported") {
  const testing::TestDir dir("transition");
  RenderEpisodeConfig c;
  c.out = dir.path + "/t.mp4";
  c.width = 160;
  c.height = 120;
  c.supersample = 1;
  c.max_steps = 12;
  c.png_every = 4;
  c.camera = "walker";
  ScriptedTransitionDriver driver(/*transition_steps=*/6);
  std::ostringstream log;
  const RenderSummary s = RenderEpisodes(c, &driver, &log);
  REQUIRE(s.episodes.size() == 1);
  const EpisodeRecord& ep = s.episodes[0];
  CHECK(ep.controllers ==
        std::vector<std::string>{"transition -> walker-forward", "walker-forward"});
  CHECK(ep.switch_steps == std::vector<int>{6});
  CHECK(log.str().find("scripted transition") != std::string::npos);

  const render::Rgb8 orange = render::OverlayState{}.transition_color;
  const render::Image in_transition = ReadPng(dir.path + "/t-ep0-step00004.png");
  const render::Image after = ReadPng(dir.path + "/t-ep0-step00008.png");
  // the border: every corner and edge midpoint orange during the transition, none after
  for (const auto& [x, y] : {std::pair{0, 0}, {159, 0}, {0, 119}, {159, 119}, {80, 0}, {80, 119}}) {
    CAPTURE(x);
    CAPTURE(y);
    CHECK(in_transition.At(x, y) == orange);
    CHECK_FALSE(after.At(x, y) == orange);
  }
}

TEST_CASE("the frame overlay carries the annotation") {
  const render::OverlayState o =
      MakeFrameOverlay({"walker-jump", true, 0.25}, 40, 2, "walker-hurdle", 1, 9);
  CHECK(o.transition);
  REQUIRE(o.lines.size() == 4);
  CHECK(o.lines[0] == "transition -> walker-jump");
  CHECK(o.lines[1] == "step 40");
  CHECK(o.lines[2] == "successes 2");
  CHECK(o.lines[3] == "walker-hurdle  ep 1  seed 9");
  REQUIRE(o.proximity.has_value());
  CHECK(o.proximity->value == 0.25);
  const render::OverlayState plain = MakeFrameOverlay({"walker-jump", false, {}}, 0, 0, "t", 0, 0);
  CHECK_FALSE(plain.transition);
  CHECK_FALSE(plain.proximity.has_value());
  CHECK(plain.lines[0] == "walker-jump");
}

}  // namespace
}  // namespace sb::app
