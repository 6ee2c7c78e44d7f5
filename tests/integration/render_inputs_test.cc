// Bad inputs to `skillbridge render` fail with a message naming the problem, before any work and
// before any file is created.
#include <doctest/doctest.h>

#include <functional>

#include "app/render_episode.h"
#include "common/error.h"
#include "integration_fixtures.h"

namespace sb::app {
namespace {

struct BadCase {
  const char* what;
  std::function<void(RenderEpisodeConfig*, const std::string& dir)> spoil;
  const char* message;  // a substring of the error
};

TEST_CASE("bad render inputs are rejected before any file is created") {
  const std::vector<BadCase> cases = {
      {"missing ffmpeg", [](auto* c, auto&) { c->ffmpeg = "sb-no-such-ffmpeg"; },
       "not found on PATH: install the Debian package ffmpeg"},
      {"output directory missing", [](auto* c, auto& d) { c->out = d + "/no/such/dir/a.mp4"; },
       "does not exist"},
      {"output is a directory", [](auto* c, auto& d) { c->out = d + "/sub.mp4"; },
       "is a directory"},
      {"output not .mp4", [](auto* c, auto& d) { c->out = d + "/a.avi"; }, "must end in .mp4"},
      {"odd width", [](auto* c, auto&) { c->width = 641; }, "--width: value 641"},
      {"zero height", [](auto* c, auto&) { c->height = 0; }, "--height: value 0"},
      {"negative width", [](auto* c, auto&) { c->width = -2; }, "--width: value -2"},
      {"unknown task", [](auto* c, auto&) { c->task = "walker-hurdel"; }, "walker-hurdle"},
      {"unknown camera", [](auto* c, auto&) { c->camera = "top"; }, "--camera: value 'top'"},
      {"orbit with 5 numbers", [](auto* c, auto&) { c->camera = "orbit:3,90,-20,0,0"; },
       "5 numbers, expected 6"},
      {"orbit with a word", [](auto* c, auto&) { c->camera = "orbit:3,east,-20,0,0,1"; },
       "'east' is not a number"},
      {"orbit distance 0", [](auto* c, auto&) { c->camera = "orbit:0,90,-20,0,0,1"; },
       "distance must be > 0"},
      {"bad policy", [](auto* c, auto&) { c->policy = "expert"; }, "--policy: value 'expert'"},
      {"bad reward", [](auto* c, auto&) { c->reward = "shaped"; }, "--reward: value 'shaped'"},
      {"unknown --set key", [](auto* c, auto&) { c->sets = {"no_such_key=1"}; }, "no_such_key"},
      {"zero episodes", [](auto* c, auto&) { c->episodes = 0; }, "--episodes: value 0"},
      {"zero fps", [](auto* c, auto&) { c->fps = 0; }, "fps"},
      {"negative max steps", [](auto* c, auto&) { c->max_steps = -1; }, "--max-steps"},
      {"contact sheet not .png", [](auto* c, auto& d) { c->contact_sheet = d + "/s.jpg"; },
       "must end in .png"},
      {"contact sheet directory missing",
       [](auto* c, auto& d) { c->contact_sheet = d + "/none/s.png"; }, "does not exist"},
      {"--run of a directory that is not a run", [](auto* c, auto& d) { c->run = d; },
       "config.toml: missing"},
      {"--method without --run", [](auto* c, auto&) { c->method = "tp"; }, "needs --run DIR"},
  };
  for (const BadCase& bad : cases) {
    CAPTURE(bad.what);
    const testing::TestDir dir("inputs");
    std::filesystem::create_directory(dir.path + "/sub.mp4");
    RenderEpisodeConfig c = testing::SmallRender(dir.path + "/out.mp4", 64, 48, 3);
    c.task = "walker-hurdle";
    bad.spoil(&c, dir.path);
    CHECK_THROWS_WITH_AS(CheckRenderConfig(c), doctest::Contains(bad.message), InputError);
    CHECK_THROWS_AS(RenderEpisodes(c), InputError);
    CHECK(testing::Listing(dir.path) == std::vector<std::string>{"sub.mp4"});
  }
}

TEST_CASE("the unspoilt configuration of the bad-input test does render") {
  const testing::TestDir dir("inputs_ok");
  RenderEpisodeConfig c = testing::SmallRender(dir.path + "/out.mp4", 64, 48, 3);
  c.task = "walker-hurdle";
  CHECK_NOTHROW(CheckRenderConfig(c));
  CHECK(RenderEpisodes(c).frames == 2);  // steps 0 and 3 (the final state), stride 4
  CHECK(testing::Listing(dir.path) == std::vector<std::string>{"out.mp4"});
}

}  // namespace
}  // namespace sb::app
