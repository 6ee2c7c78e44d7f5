#include "render/ffmpeg_encoder.h"

#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>

#include "common/error.h"
#include "render/video_writer.h"
#include "scene_fixtures.h"
#include "support/input_error.h"

namespace sb::render {
namespace {

using namespace testing;
namespace fs = std::filesystem;

using sb::testing::Listing;
using sb::testing::Probe;
using sb::testing::RunCommand;
// Frame i: top half red, bottom half blue, with a white column at x = 4 i.
Image TestFrame(int w, int h, int i) {
  Image image(w, h, {20, 20, 220});
  FillRect(&image, 0, 0, w, h / 2, {220, 20, 20});
  FillRect(&image, 4 * i, 0, 4 * i + 4, h, {255, 255, 255});
  return image;
}

VideoOptions Options(const std::string& path) {
  VideoOptions o;
  o.path = path;
  o.width = 160;
  o.height = 120;
  o.fps = 24;
  return o;
}

TEST_CASE("a short MP4 is H.264, yuv420p, with the right size, frames and duration") {
  const TestDir test_dir("mp4");
  const std::string& dir = test_dir.path;
  const std::string path = dir + "/clip.mp4";
  FfmpegEncoder video(Options(path));
  CHECK(fs::exists(video.temp_path()));
  CHECK_FALSE(fs::exists(path));  // only the temporary file until Finish
  for (int i = 0; i < 12; ++i) video.AddFrame(TestFrame(160, 120, i));
  video.Finish();
  CHECK(video.frames_written() == 12);
  REQUIRE(fs::exists(path));
  CHECK(Listing(dir).size() == 1);  // no temporary or log file left
  auto p = Probe(path);
  CHECK(p["codec_name"] == "h264");
  CHECK(p["pix_fmt"] == "yuv420p");
  CHECK(p["width"] == "160");
  CHECK(p["height"] == "120");
  CHECK(p["nb_read_frames"] == "12");
  CHECK(std::stod(p["duration"]) == doctest::Approx(12.0 / 24.0).epsilon(0.01));

  // decode the first frame: right side up (red on top), colours within H.264's loss
  const std::string raw =
      RunCommand("ffmpeg -v error -i '" + path + "' -frames:v 1 -f rawvideo -pix_fmt rgb24 -");
  REQUIRE(raw.size() == 160 * 120 * 3);
  auto pixel = [&](int x, int y) {
    const size_t i = (static_cast<size_t>(y) * 160 + x) * 3;
    return Rgb8{static_cast<uint8_t>(raw[i]), static_cast<uint8_t>(raw[i + 1]),
                static_cast<uint8_t>(raw[i + 2])};
  };
  CHECK(pixel(80, 20).r > 180);
  CHECK(pixel(80, 20).b < 70);
  CHECK(pixel(80, 100).b > 180);
  CHECK(pixel(80, 100).r < 70);
  CHECK(pixel(1, 60).g > 180);  // the white column of frame 0
}

TEST_CASE("bad video inputs fail clearly before any work") {
  const TestDir test_dir("mp4_bad");
  const std::string& dir = test_dir.path;
  VideoOptions o = Options(dir + "/x.mp4");
  // o with one field spoiled is refused, the message naming the problem
  const auto refused = [&](const std::function<void(VideoOptions&)>& spoil, const char* needle) {
    VideoOptions bad = o;
    spoil(bad);
    CHECK_THROWS_WITH_AS(FfmpegEncoder{bad}, doctest::Contains(needle), InputError);
  };
  SUBCASE("odd size for yuv420p") {
    refused([](VideoOptions& v) { v.width = 161; }, "must be even");
    refused([](VideoOptions& v) { v.height = 0; }, "'height'");
  }
  SUBCASE("fps, crf, preset") {
    refused([](VideoOptions& v) { v.fps = 0; }, "'fps'");
    refused([](VideoOptions& v) { v.crf = 60; }, "'crf'");
    refused([](VideoOptions& v) { v.preset = "quick"; }, "'preset'");
  }
  SUBCASE("unwritable path") {
    refused([&](VideoOptions& v) { v.path = dir + "/no_such_dir/x.mp4"; }, "no_such_dir");
  }
  SUBCASE("missing ffmpeg: an injected program name") {
    o.ffmpeg = "ffmpeg-not-installed-here";
    CHECK_THROWS_WITH_AS(
        FfmpegEncoder{o},
        "ffmpeg-not-installed-here not found on PATH: install the Debian package ffmpeg",
        InputError);
  }
  SUBCASE("missing ffmpeg: a PATH without it") {
    const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
    ::setenv("PATH", dir.c_str(), 1);
    const std::string message = sb::testing::InputErrorOf([&] { FfmpegEncoder encoder(o); });
    ::setenv("PATH", saved.c_str(), 1);
    CHECK(message == "ffmpeg not found on PATH: install the Debian package ffmpeg");
  }
  CHECK(Listing(dir).empty());
}

TEST_CASE("a failure leaves no half file") {
  const TestDir test_dir("mp4_fail");
  const std::string& dir = test_dir.path;
  const std::string path = dir + "/x.mp4";
  SUBCASE("dropped without Finish") {
    {
      FfmpegEncoder video(Options(path));
      for (int i = 0; i < 3; ++i) video.AddFrame(TestFrame(160, 120, i));
    }
  }
  SUBCASE("no frames") {
    FfmpegEncoder video(Options(path));
    CHECK_THROWS_WITH_AS(video.Finish(), doctest::Contains("no frames"), InputError);
  }
  SUBCASE("wrong frame size") {
    FfmpegEncoder video(Options(path));
    CHECK_THROWS_WITH_AS(video.AddFrame(TestFrame(80, 60, 0)),
                         doctest::Contains("frame is 80x60, expected 160x120"), InputError);
  }
  SUBCASE("ffmpeg fails: its message is reported") {
    // a stand-in program that complains and exits without reading its input
    const std::string fake = dir + "/fake-ffmpeg";
    std::ofstream(fake) << "#!/bin/sh\necho 'fake encoder: unsupported' >&2\nexit 3\n";
    fs::permissions(fake, fs::perms::owner_all);
    VideoOptions o = Options(path);
    o.ffmpeg = fake;
    std::string message;
    try {
      FfmpegEncoder video(o);
      for (int i = 0; i < 200; ++i) video.AddFrame(TestFrame(160, 120, i % 30));
      video.Finish();
    } catch (const InputError& e) {
      message = e.what();
    }
    CHECK(message.find("fake encoder: unsupported") != std::string::npos);
    fs::remove(fake);
  }
  CHECK(Listing(dir).empty());
}

TEST_CASE("background VideoWriter encodes every pushed frame") {
  const TestDir test_dir("writer");
  const std::string& dir = test_dir.path;
  const std::string path = dir + "/bg.mp4";
  VideoWriter writer(Options(path), 4);
  for (int i = 0; i < 30; ++i) writer.Push(TestFrame(160, 120, i % 40));
  writer.Close();
  const VideoWriterStats stats = writer.stats();
  CHECK(stats.pushed == 30);
  CHECK(stats.encoded == 30);
  CHECK(stats.dropped == 0);
  CHECK(stats.max_queued <= 4);
  auto p = Probe(path);
  CHECK(p["codec_name"] == "h264");
  CHECK(p["nb_read_frames"] == "30");
  CHECK(Listing(dir).size() == 1);
}

TEST_CASE("VideoWriter TryPush never blocks and accounts for every frame") {
  const TestDir test_dir("writer_try");
  const std::string& dir = test_dir.path;
  const std::string path = dir + "/try.mp4";
  VideoWriter writer(Options(path), 2);
  int accepted = 0;
  for (int i = 0; i < 40; ++i) accepted += writer.TryPush(TestFrame(160, 120, i % 40));
  writer.Close();
  const VideoWriterStats stats = writer.stats();
  CHECK(accepted >= 1);
  CHECK(stats.pushed == accepted);
  CHECK(stats.pushed + stats.dropped == 40);
  CHECK(Probe(path)["nb_read_frames"] == std::to_string(accepted));
}

TEST_CASE("VideoWriter: checks before work, errors surface, no file without Close") {
  const TestDir test_dir("writer_bad");
  const std::string& dir = test_dir.path;
  VideoOptions o = Options(dir + "/w.mp4");
  o.height = 121;
  CHECK_THROWS_WITH_AS(VideoWriter(o, 4), doctest::Contains("must be even"), InputError);
  o.height = 120;
  CHECK_THROWS_WITH_AS(VideoWriter(o, 0), doctest::Contains("queue_capacity"), InputError);
  {
    VideoWriter dropped(o, 4);
    dropped.Push(TestFrame(160, 120, 0));
    CHECK_THROWS_AS(dropped.Push(TestFrame(16, 12, 0)), InputError);
  }
  CHECK(Listing(dir).empty());
  const std::string fake = dir + "/../fake-ffmpeg-writer";
  std::ofstream(fake) << "#!/bin/sh\necho 'fake encoder: broken' >&2\nexit 1\n";
  fs::permissions(fake, fs::perms::owner_all);
  o.ffmpeg = fake;
  std::string message;
  try {
    VideoWriter failing(o, 2);
    for (int i = 0; i < 200; ++i) failing.Push(TestFrame(160, 120, i % 40));
    failing.Close();
  } catch (const InputError& e) {
    message = e.what();
  }
  fs::remove(fake);
  CHECK(message.find("fake encoder: broken") != std::string::npos);
  CHECK(Listing(dir).empty());
}

TEST_CASE("FindProgram searches PATH and accepts paths") {
  CHECK(FindProgram("sh").find("/sh") != std::string::npos);
  CHECK(FindProgram("/bin/sh") == "/bin/sh");
  CHECK(FindProgram("definitely-not-a-program-xyz").empty());
  CHECK(FindProgram("/nonexistent/ffmpeg").empty());
}

}  // namespace
}  // namespace sb::render
