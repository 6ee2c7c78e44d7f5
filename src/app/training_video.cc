#include "app/training_video.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <ostream>

#include "app/render_episode.h"
#include "app/trained_run_driver.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "render/ffmpeg_encoder.h"
#include "tasks/registry.h"

namespace sb::app {
namespace {

namespace fs = std::filesystem;

// "iter_00050.mp4.tmp.XXXXXX" / ".log.XXXXXX": what FfmpegEncoder leaves if the process dies.
bool IsEncoderLeftover(const std::string& name) {
  return name.rfind("iter_", 0) == 0 && (name.find(".mp4.tmp.") != std::string::npos ||
                                         name.find(".mp4.log.") != std::string::npos);
}

}  // namespace

std::string TrainingVideoPath(const std::string& dir, int iteration) {
  char name[32];
  std::snprintf(name, sizeof(name), "iter_%05d.mp4", iteration);
  return (fs::path(dir) / name).string();
}

uint64_t TrainingVideoSeed(uint64_t run_seed, int iteration) {
  return MixSeed(MixSeed(run_seed, kVideoStream), static_cast<uint64_t>(iteration));
}

DriverMaker SnapshotPolicy(const rl::ActorCritic& policy, const std::string& task,
                           const tasks::TaskOptions& options, const std::string& controller) {
  auto copy = std::make_shared<const rl::ActorCritic>(policy);  // the snapshot
  return [copy, task, options, controller] {
    return std::make_unique<PolicyDriver>(tasks::MakeTask(task, options), copy,
                                          /*deterministic=*/true, controller,
                                          "training snapshot, mean actions");
  };
}

DriverMaker SnapshotHrlModels(const hrl::HrlTrainer& trainer, const std::string& task,
                              const LoadedSkills& skills) {
  auto models = std::make_shared<hrl::HrlModelSet>();  // the snapshot
  models->config = trainer.config();
  models->transitions = trainer.transitions();
  models->predictors = trainer.predictors();
  // the frozen primitives are shared read only; the initiation sets are not needed
  LoadedSkills frozen;
  frozen.specs = skills.specs;
  frozen.policies = skills.policies;
  return [models, task, frozen] {
    hrl::CompositeOptions options = CompositeOptionsOf(models->config);
    options.deterministic_transitions = true;
    return std::make_unique<CompositeDriver>(
        MakeHrlWorkerParts(task, frozen), *models, options,
        "training snapshot, method " + models->config.method + ", mean transitions");
  };
}

TrainingVideoRecorder::TrainingVideoRecorder(const TrainingVideoOptions& options, std::ostream* log)
    : options_(options), log_(log) {
  if (options_.every < 0)
    throw InputError("--video-every: value " + std::to_string(options_.every) +
                     ": must be >= 0 (0: no videos)");
  if (options_.every == 0) return;
  render::VideoOptions v{.path = TrainingVideoPath(options_.dir, 0),
                         .width = options_.width,
                         .height = options_.height,
                         .fps = options_.fps,
                         .crf = options_.crf,
                         .ffmpeg = options_.ffmpeg};
  render::CheckVideoOptions(v);
  if (options_.supersample < 1 || options_.supersample > 4)
    throw InputError("video supersample: value " + std::to_string(options_.supersample) +
                     ": must be in [1, 4]");
  if (render::FindProgram(options_.ffmpeg).empty())
    throw InputError("--video-every: " + options_.ffmpeg +
                     " not found on PATH: install the Debian package ffmpeg, or train without "
                     "--video-every");
  std::error_code ec;
  fs::create_directories(options_.dir, ec);
  if (ec || !fs::is_directory(options_.dir))
    throw InputError("--video-every: cannot create the video directory '" + options_.dir + "'" +
                     (ec ? ": " + ec.message() : std::string()));
  if (::access(options_.dir.c_str(), W_OK) != 0)
    throw InputError("--video-every: the video directory '" + options_.dir + "' is not writable");
  for (const auto& entry : fs::directory_iterator(options_.dir, ec))
    if (entry.is_regular_file() && IsEncoderLeftover(entry.path().filename().string()))
      fs::remove(entry.path(), ec);
  // llvmpipe reads this once, when the first GL context of the process is made (the recorder's)
  if (!options_.llvmpipe_threads.empty())
    ::setenv("LP_NUM_THREADS", options_.llvmpipe_threads.c_str(), /*overwrite=*/0);
  thread_ = std::thread([this] { Run(); });
}

TrainingVideoRecorder::~TrainingVideoRecorder() { Stop(/*cancel=*/true); }

bool TrainingVideoRecorder::OnIteration(int iteration,
                                        const std::function<DriverMaker()>& snapshot) {
  if (!Due(iteration) || !thread_.joinable()) return false;
  if (busy_.load()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++stats_.skipped;
    }
    Log("video: iteration " + std::to_string(iteration) +
        " skipped (the recorder is still making the previous video)");
    return false;
  }
  DriverMaker make = snapshot();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = std::move(make);
    job_iteration_ = iteration;
    ++stats_.started;
    busy_.store(true);
  }
  wake_.notify_one();
  return true;
}

void TrainingVideoRecorder::Finish() { Stop(/*cancel=*/false); }
void TrainingVideoRecorder::Cancel() { Stop(/*cancel=*/true); }

void TrainingVideoRecorder::Stop(bool cancel) {
  if (!thread_.joinable()) return;
  if (cancel) cancel_.store(true);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

TrainingVideoRecorder::Stats TrainingVideoRecorder::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

void TrainingVideoRecorder::Log(const std::string& line) {
  if (log_ == nullptr) return;
  std::lock_guard<std::mutex> lock(mutex_);
  *log_ << line + "\n" << std::flush;
}

void TrainingVideoRecorder::LogFailure(const std::string& line) {
  // why: a quiet run (no log) hides progress, not lost videos
  std::lock_guard<std::mutex> lock(mutex_);
  *(log_ != nullptr ? log_ : &std::cerr) << line + "\n" << std::flush;
}

void TrainingVideoRecorder::Run() {
  if (options_.nice > 0) {
    const pid_t tid = static_cast<pid_t>(::syscall(SYS_gettid));
    const int now = ::getpriority(PRIO_PROCESS, static_cast<id_t>(tid));
    ::setpriority(PRIO_PROCESS, static_cast<id_t>(tid), now + options_.nice);  // best effort
  }
  while (true) {
    DriverMaker make;
    int iteration = -1;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return quit_ || job_ != nullptr; });
      if (job_ == nullptr) return;  // quit with nothing to do
      make = std::move(job_);
      job_ = nullptr;
      iteration = job_iteration_;
    }
    Record(iteration, make);
    busy_.store(false);
  }
}

void TrainingVideoRecorder::Record(int iteration, const DriverMaker& make) {
  const std::string path = TrainingVideoPath(options_.dir, iteration);
  const auto t0 = std::chrono::steady_clock::now();
  try {
    if (cancel_.load()) throw RenderCancelled();
    const std::unique_ptr<EpisodeDriver> driver = make();
    RenderEpisodeConfig c;
    c.episodes = 1;
    c.seed = TrainingVideoSeed(options_.seed, iteration);
    c.out = path;
    c.width = options_.width;
    c.height = options_.height;
    c.fps = options_.fps;
    c.supersample = options_.supersample;
    c.crf = options_.crf;
    c.camera = options_.camera;
    c.max_steps = options_.max_steps;
    c.ffmpeg = options_.ffmpeg;
    c.cancelled = [this] { return cancel_.load(); };
    const RenderSummary s = RenderEpisodes(c, driver.get(), nullptr);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++stats_.written;
    }
    const EpisodeRecord& e = s.episodes.front();
    char line[512];
    std::snprintf(line, sizeof(line),
                  "video: iteration %d -> %s (%d steps, return %.2f, successes %d, %s; %d frames, "
                  "%.1f s)",
                  iteration, path.c_str(), e.steps, e.episode_return, e.successes, e.end.c_str(),
                  s.frames, wall);
    Log(line);
  } catch (const RenderCancelled&) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++stats_.cancelled;
    }
    Log("video: iteration " + std::to_string(iteration) + " discarded (training stopped)");
  } catch (const std::exception& e) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++stats_.failed;
    }
    LogFailure("video: iteration " + std::to_string(iteration) + " failed: " + e.what());
  }
}

}  // namespace sb::app
