// Training videos (app/training_video.h): recording every iteration on the background thread
// leaves training bit-identical (progress.csv's training columns, checkpoint bytes except the
// wall-clock counter), writes complete MP4s only, skips a video while busy, discards on cancel,
// and refuses a missing ffmpeg or an unusable directory before any work.
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <sstream>
#include <thread>

#include "app/episode_driver.h"
#include "app/training_video.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "hrl/hrl_trainer.h"
#include "integration_fixtures.h"
#include "rl/trainer.h"
#include "tasks/registry.h"
#include "tiny_runs.h"

namespace sb::app {
namespace {

namespace fs = std::filesystem;

// progress.csv without the wall-clock columns (wall_s, steps_per_s: the 3rd and 4th).
std::string TrainingColumns(const std::string& path) {
  std::istringstream in(ReadFile(path));
  std::string line, out;
  while (std::getline(in, line)) {
    std::istringstream cells(line);
    std::string cell;
    for (int i = 0; std::getline(cells, cell, ','); ++i)
      if (i != 2 && i != 3) out += cell + ",";
    out += "\n";
  }
  return out;
}

// A checkpoint's bytes with the 8 payload bytes of counters.wall_s and the trailing CRC zeroed.
std::string CheckpointWithoutWallClock(const std::string& path) {
  std::string bytes = ReadFile(path);
  const std::string name = "counters.wall_s";
  const size_t at = bytes.find(name);
  REQUIRE(at != std::string::npos);
  const size_t payload = at + name.size() + 1 + 8;  // u8 type, u64 count
  REQUIRE(payload + 8 + 4 <= bytes.size());
  bytes.replace(payload, 8, 8, '\0');
  bytes.replace(bytes.size() - 4, 4, 4, '\0');
  return bytes;
}

std::vector<std::string> Videos(const std::string& dir) {
  std::vector<std::string> names;
  if (!fs::exists(dir)) return names;
  for (const std::string& n : testing::Listing(dir)) names.push_back(n);
  std::sort(names.begin(), names.end());
  return names;
}

TrainingVideoOptions SmallVideos(const std::string& dir, int every) {
  // nice 0: the test waits for the recorder, which the machine's load would starve at +10
  return {
      .every = every, .dir = dir, .seed = 3, .width = 96, .height = 72, .max_steps = 60, .nice = 0};
}

void TrainSkill(const std::string& out_dir, int video_every) {
  const rl::TrainerConfig config = testing::TinyTrainerConfig();
  const tasks::TaskOptions options;
  TrainingVideoRecorder video(SmallVideos(out_dir + "/videos", video_every), nullptr);
  rl::Trainer trainer(config, [&](int) { return tasks::MakeTask("walker-forward", options); });
  trainer.Run({.out_dir = out_dir, .on_iteration = [&](const rl::IterationStats& s) {
                 video.OnIteration(s.iteration, [&] {
                   return SnapshotPolicy(trainer.policy(), "walker-forward", options,
                                         "walker-forward");
                 });
               }});
  video.Finish();
  if (video_every > 0) {
    const TrainingVideoRecorder::Stats st = video.stats();
    CHECK(st.written >= 1);
    CHECK(st.written + st.skipped == config.max_iters);
    CHECK(st.failed == 0);
  }
}

TEST_CASE("train-skill with a video every iteration is bit-identical to training without") {
  const testing::TestDir dir("video_skill");
  TrainSkill(dir.path + "/plain", 0);
  TrainSkill(dir.path + "/video", 1);
  CHECK(!fs::exists(dir.path + "/plain/videos"));
  CHECK(TrainingColumns(dir.path + "/plain/progress.csv") ==
        TrainingColumns(dir.path + "/video/progress.csv"));
  for (const std::string f : {"latest.sbck", "checkpoint_00002.sbck", "checkpoint_00004.sbck"}) {
    CAPTURE(f);
    CHECK(CheckpointWithoutWallClock(dir.path + "/plain/" + f) ==
          CheckpointWithoutWallClock(dir.path + "/video/" + f));
  }
  const std::vector<std::string> videos = Videos(dir.path + "/video/videos");
  REQUIRE(!videos.empty());
  CHECK(videos.front() == "iter_00001.mp4");
  for (const std::string& v : videos) {
    CAPTURE(v);
    CHECK(v.size() == std::string("iter_00001.mp4").size());  // no temporary or log file
    const auto probe = testing::Probe(dir.path + "/video/videos/" + v);
    CHECK(probe.at("codec_name") == "h264");
    CHECK(probe.at("width") == "96");
  }
}

void TrainHrl(const std::string& out_dir, const std::string& skills_dir, int video_every) {
  const hrl::HrlConfig config = testing::TinyHrlConfig("tp-dense");
  const env::EnvSpec spec = tasks::FindTask("walker-hurdle").spec({});
  const LoadedSkills skills = LoadSkillsFor(spec, skills_dir, false);
  TrainingVideoRecorder video(SmallVideos(out_dir + "/videos", video_every), nullptr);
  hrl::HrlTrainer trainer(config, [&](int) { return MakeHrlWorkerParts("walker-hurdle", skills); },
                          {});
  trainer.Run({.out_dir = out_dir, .on_iteration = [&](const hrl::HrlIterationStats& s) {
                 video.OnIteration(s.iteration, [&] {
                   return SnapshotHrlModels(trainer, "walker-hurdle", skills);
                 });
               }});
  video.Finish();
  if (video_every > 0) CHECK(video.stats().written >= 1);
}

TEST_CASE("train (HRL) with videos is bit-identical to training without") {
  const testing::TestDir dir("video_hrl");
  testing::WriteTinySkillsFor(dir.path + "/skills", "walker-hurdle");
  TrainHrl(dir.path + "/plain", dir.path + "/skills", 0);
  TrainHrl(dir.path + "/video", dir.path + "/skills", 1);
  CHECK(TrainingColumns(dir.path + "/plain/progress.csv") ==
        TrainingColumns(dir.path + "/video/progress.csv"));
  CHECK(CheckpointWithoutWallClock(dir.path + "/plain/latest.sbck") ==
        CheckpointWithoutWallClock(dir.path + "/video/latest.sbck"));
  const std::vector<std::string> videos = Videos(dir.path + "/video/videos");
  REQUIRE(!videos.empty());
  CHECK(testing::Probe(dir.path + "/video/videos/" + videos.front()).at("codec_name") == "h264");
}

// A driver that runs until released (or forever), to hold the recorder busy.
class GateDriver : public EpisodeDriver {
 public:
  explicit GateDriver(std::atomic<int>* steps)
      : inner_(tasks::MakeTask("walker-forward"), FixedPolicy::kZero), steps_(steps) {}
  const env::EnvSpec& spec() const override { return inner_.spec(); }
  const physics::Simulation& simulation() const override { return inner_.simulation(); }
  void Reset(uint64_t seed) override {
    seed_ = seed;
    inner_.Reset(seed);
  }
  env::StepResult Step() override {
    ++*steps_;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    env::StepResult r = inner_.Step();
    if (r.terminated || r.truncated) inner_.Reset(++seed_);  // never ends by itself
    r.terminated = r.truncated = false;
    return r;
  }
  const StepAnnotation& annotation() const override { return inner_.annotation(); }
  int elapsed_steps() const override { return inner_.elapsed_steps(); }
  std::string description() const override { return "gate"; }

 private:
  FixedPolicyDriver inner_;
  std::atomic<int>* steps_;
  uint64_t seed_ = 0;
};

TEST_CASE("a video due while the recorder is busy is skipped; cancel leaves no file") {
  const testing::TestDir dir("video_busy");
  std::atomic<int> steps{0};
  TrainingVideoOptions o = SmallVideos(dir.path + "/videos", 2);
  o.max_steps = 0;  // the task's limit (1000 steps, 2 s at least)
  TrainingVideoRecorder video(o, nullptr);
  const auto gate = [&] {
    return DriverMaker([&] { return std::make_unique<GateDriver>(&steps); });
  };
  int snapshots = 0;
  const auto counted = [&] {
    ++snapshots;
    return gate();
  };
  CHECK(!video.OnIteration(1, counted));  // not due
  CHECK(video.OnIteration(2, counted));
  // why a bound: a recorder that never starts would otherwise hang the suite; 20 gate steps
  // take 40 ms, so 30 s is far beyond any load
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (steps.load() < 20 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  // CHECK, not REQUIRE: the test goes on to Cancel(), which stops a recording that did start
  CHECK_MESSAGE(steps.load() >= 20, "the recording never ran 20 steps within 30 s");
  CHECK(video.busy());
  CHECK(!video.OnIteration(4, counted));  // busy: skipped, no snapshot taken
  CHECK(snapshots == 1);
  video.Cancel();
  const TrainingVideoRecorder::Stats st = video.stats();
  CHECK(st.started == 1);
  CHECK(st.skipped == 1);
  CHECK(st.cancelled == 1);
  CHECK(st.written == 0);
  CHECK(Videos(dir.path + "/videos").empty());  // no partial file, temporary or final
}

TEST_CASE("missing ffmpeg or an unusable video directory fail before any work") {
  const testing::TestDir dir("video_inputs");
  TrainingVideoOptions o = SmallVideos(dir.path + "/videos", 5);
  o.ffmpeg = "sb-no-such-ffmpeg";
  CHECK_THROWS_WITH_AS(TrainingVideoRecorder(o, nullptr),
                       doctest::Contains("sb-no-such-ffmpeg not found on PATH"), InputError);
  CHECK(!fs::exists(o.dir));
  WriteFileAtomic(dir.path + "/file", "x");
  o = SmallVideos(dir.path + "/file/videos", 5);
  CHECK_THROWS_WITH_AS(TrainingVideoRecorder(o, nullptr),
                       doctest::Contains("cannot create the video directory"), InputError);
  o = SmallVideos(dir.path + "/videos", -1);
  CHECK_THROWS_WITH_AS(TrainingVideoRecorder(o, nullptr), doctest::Contains("--video-every"),
                       InputError);
  // off: nothing checked or created
  o = SmallVideos(dir.path + "/off", 0);
  o.ffmpeg = "sb-no-such-ffmpeg";
  TrainingVideoRecorder off(o, nullptr);
  CHECK(!off.enabled());
  CHECK(!off.OnIteration(50, [] { return DriverMaker(); }));
  CHECK(!fs::exists(o.dir));
  // a killed recorder's temporary files are removed at start
  fs::create_directories(dir.path + "/videos");
  WriteFileAtomic(dir.path + "/videos/iter_00050.mp4.tmp.AbC123", "partial");
  WriteFileAtomic(dir.path + "/videos/keep.txt", "x");
  TrainingVideoRecorder cleaner(SmallVideos(dir.path + "/videos", 5), nullptr);
  CHECK(Videos(dir.path + "/videos") == std::vector<std::string>{"keep.txt"});
  CHECK(TrainingVideoPath("d", 50) == "d/iter_00050.mp4");
  CHECK(TrainingVideoSeed(3, 50) != TrainingVideoSeed(3, 100));
}

}  // namespace
}  // namespace sb::app
