#pragma once
// Evaluation videos during training (`skillbridge train|train-skill --video-every K`): every K
// iterations one episode of the current policy goes into <run>/videos/iter_NNNNN.mp4, recorded
// by ONE background thread so that training never waits for it.
//
//   TrainingVideoRecorder video(options, &std::cerr);   // checks ffmpeg and the directory
//   on_iteration = [&](const IterationStats& s) {
//     video.OnIteration(s.iteration, [&] { return SnapshotPolicy(trainer.policy(), ...); });
//   };
//   ... trainer.Run(...) ...
//   stopped ? video.Cancel() : video.Finish();
//
// The snapshot (a copy of the models) is taken on the training thread inside the callback, and
// only when the recorder is idle; everything else (env, primitives, controller, renderer with its
// own OSMesa context, ffmpeg) lives on the recorder thread. A video due while the previous one is
// still being made is skipped (and logged). The recorder reads nothing the trainer writes, so
// training with and without videos is bit-identical (tested). Each file appears only when
// complete (the encoder writes a temporary file and renames it); Cancel() discards the video in
// progress. Episode i's seed is MixSeed(MixSeed(run seed, kVideoStream), iteration), and
// sampled draws (if any) follow from it (app/trained_run_driver.h).
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "app/episode_driver.h"
#include "app/hrl_run.h"
#include "hrl/hrl_trainer.h"
#include "rl/actor_critic.h"
#include "tasks/task_options.h"

namespace sb::app {

inline constexpr int kDefaultVideoEvery = 50;  // iterations, for a bare --video-every
inline constexpr uint64_t kVideoStream = 0x71de0;
inline constexpr char kVideoDir[] = "videos";

struct TrainingVideoOptions {
  int every = 0;        // iterations between videos (iteration % every == 0); 0 = off
  std::string dir;      // where the videos go (<run>/videos); created
  uint64_t seed = 0;    // the run's seed
  int width = 320;      // px, even
  int height = 240;     // px, even
  double fps = 15.0;    // Hz; walker (dt 0.008 s): a frame every 8 env steps, real time
  int supersample = 1;  // 1..4
  int crf = 26;         // x264 quality
  // per video episode (0 = the task's limit): the cost is per frame, and walker-patrol's
  // 10000-step episodes would cost ~10x a walker-forward video (docs/render_notes.md)
  int max_steps = 2000;
  std::string camera = "auto";    // app/camera_arg.h
  std::string ffmpeg = "ffmpeg";  // encoder program (tests inject a missing one)
  // niceness added to the recorder thread (and its ffmpeg); 0 by default, as a niced recorder on
  // a machine loaded by others is starved and the last video then delays the end of training
  int nice = 0;
  // LP_NUM_THREADS for llvmpipe unless the environment sets it: one raster thread (measured:
  // 0, raster on the calling thread, cost more CPU; docs/render_notes.md); "" leaves it alone
  std::string llvmpipe_threads = "1";
};

// dir/iter_NNNNN.mp4 (five digits at least).
std::string TrainingVideoPath(const std::string& dir, int iteration);
// The episode seed of the video of `iteration`.
uint64_t TrainingVideoSeed(uint64_t run_seed, int iteration);

// Builds the episode driver on the recorder thread from a snapshot of the models.
using DriverMaker = std::function<std::unique_ptr<EpisodeDriver>()>;

// A copy of policy, run on task (built with options) with mean actions; caption: controller.
DriverMaker SnapshotPolicy(const rl::ActorCritic& policy, const std::string& task,
                           const tasks::TaskOptions& options, const std::string& controller);
// A copy of the trainer's transition policies and predictors, run through the composite
// controller over task's sparse-reward env and the frozen skills (shared, read only), with
// deterministic transitions.
DriverMaker SnapshotHrlModels(const hrl::HrlTrainer& trainer, const std::string& task,
                              const LoadedSkills& skills);

class TrainingVideoRecorder {
 public:
  struct Stats {
    int started = 0, written = 0, skipped = 0, failed = 0, cancelled = 0;
  };

  // With options.every > 0: checks the output options, that ffmpeg is on PATH and that
  // options.dir can be created and written, each as an InputError naming the option and value
  // (before any training); creates the directory, removes temporary files a killed recorder
  // left there, and starts the thread. With every == 0 it does nothing. log may be null.
  TrainingVideoRecorder(const TrainingVideoOptions& options, std::ostream* log);
  // Cancel() if neither Finish() nor Cancel() ran.
  ~TrainingVideoRecorder();
  TrainingVideoRecorder(const TrainingVideoRecorder&) = delete;
  TrainingVideoRecorder& operator=(const TrainingVideoRecorder&) = delete;

  bool enabled() const { return options_.every > 0; }
  bool Due(int iteration) const { return enabled() && iteration % options_.every == 0; }
  // Never blocks on the recorder. If a video is due at this iteration: when the recorder is
  // idle, calls snapshot() here (on the caller's thread) and hands its maker to the recorder;
  // when busy, skips this video and logs it. Returns whether a video was started.
  bool OnIteration(int iteration, const std::function<DriverMaker()>& snapshot);
  // Waits for the video in progress, then stops the thread.
  void Finish();
  // Discards the video in progress (no file is left) and stops the thread.
  void Cancel();
  bool busy() const { return busy_.load(); }
  Stats stats() const;
  const TrainingVideoOptions& options() const { return options_; }

 private:
  void Run();
  void Record(int iteration, const DriverMaker& make);
  void Log(const std::string& line);
  void LogFailure(const std::string& line);  // also when there is no log
  void Stop(bool cancel);

  TrainingVideoOptions options_;
  std::ostream* log_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  DriverMaker job_;
  int job_iteration_ = -1;
  bool quit_ = false;
  std::atomic<bool> busy_{false};
  std::atomic<bool> cancel_{false};
  Stats stats_;
  std::thread thread_;  // last: starts after the rest exists
};

}  // namespace sb::app
