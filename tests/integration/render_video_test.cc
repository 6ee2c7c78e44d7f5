// `skillbridge render`'s work on a real task: the MP4 as ffprobe sees it, the PNG stills and the
// contact sheet.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "app/render_episode.h"
#include "common/atomic_file.h"
#include "integration_fixtures.h"

namespace sb::app {
namespace {

namespace fs = std::filesystem;

// Video frames of an episode of `steps` steps at one frame every `stride` steps: the reset
// state, every stride-th step, and the final state if it is not on that grid.
int ExpectedFrames(int steps, int stride) { return 1 + steps / stride + (steps % stride != 0); }

RenderEpisodeConfig SmallConfig(const std::string& dir) {
  RenderEpisodeConfig c = testing::SmallRender(dir + "/forward.mp4", 160, 120, 30);
  c.task = "walker-forward";
  c.no_noise = true;
  c.fps = 30;
  return c;
}

TEST_CASE("a short render of walker-forward is an H.264 yuv420p MP4 of the right shape") {
  const testing::TestDir dir("video");
  const RenderEpisodeConfig c = SmallConfig(dir.path);
  std::ostringstream log;
  const RenderSummary s = RenderEpisodes(c, &log);
  REQUIRE(s.episodes.size() == 1);
  const EpisodeRecord& ep = s.episodes[0];
  CHECK(ep.steps == 30);  // a zero action does not topple the walker within 0.24 s
  CHECK(ep.end == "max-steps");
  CHECK(s.steps_per_frame == 4);  // dt 0.008 s: round(1 / (30 * 0.008)) = 4
  CHECK(ep.frames == ExpectedFrames(30, 4));
  CHECK(s.frames == 9);
  CHECK(ep.controllers == std::vector<std::string>{"walker-forward"});
  CHECK(log.str().find("wrote " + c.out) != std::string::npos);

  const auto probe = testing::Probe(c.out);
  CHECK(probe.at("codec_name") == "h264");
  CHECK(probe.at("pix_fmt") == "yuv420p");
  CHECK(probe.at("width") == "160");
  CHECK(probe.at("height") == "120");
  CHECK(std::stoi(probe.at("nb_read_frames")) == s.frames);
  CHECK(std::stod(probe.at("duration")) == doctest::Approx(s.frames / c.fps).epsilon(0.02));
  // nothing but the video is left beside it (no temporary or log file)
  CHECK(testing::Listing(dir.path) == std::vector<std::string>{"forward.mp4"});
}

TEST_CASE("two episodes go into one video; PNG stills and a contact sheet beside it") {
  const testing::TestDir dir("stills");
  RenderEpisodeConfig c = SmallConfig(dir.path);
  c.task = "walker-hurdle";
  c.episodes = 2;
  c.max_steps = 12;
  c.fps = 125;  // the env step rate: every step is a frame
  c.png_every = 5;
  c.contact_sheet = dir.path + "/sheet.png";
  c.sheet_frames = 6;
  c.sets = {"first_curb_x=3.5"};  // a curb in sight from the start: forward completes at once
  const RenderSummary s = RenderEpisodes(c);
  CHECK(s.steps_per_frame == 1);
  REQUIRE(s.episodes.size() == 2);
  for (const EpisodeRecord& ep : s.episodes) {
    CHECK(ep.steps == 12);
    CHECK(ep.frames == 13);
    // the meta-policy: forward first, then jump once the curb is detected
    REQUIRE(ep.controllers.size() >= 2);
    CHECK(ep.controllers[0] == "walker-forward");
    CHECK(ep.controllers[1] == "walker-jump");
    CHECK(ep.switch_steps.front() == 1);
  }
  CHECK(std::stoi(testing::Probe(c.out).at("nb_read_frames")) == 26);
  const std::vector<std::string> pngs = {
      dir.path + "/forward-ep0-step00000.png", dir.path + "/forward-ep0-step00005.png",
      dir.path + "/forward-ep0-step00010.png", dir.path + "/forward-ep1-step00000.png",
      dir.path + "/forward-ep1-step00005.png", dir.path + "/forward-ep1-step00010.png"};
  CHECK(s.pngs == pngs);
  for (const auto& p : pngs) CHECK(ReadFile(p).substr(1, 3) == "PNG");
  REQUIRE(s.contact_sheet == c.contact_sheet);
  CHECK(ReadFile(c.contact_sheet).substr(1, 3) == "PNG");
}

}  // namespace
}  // namespace sb::app
