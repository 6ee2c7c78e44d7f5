#pragma once
// Renders whole episodes of a task into an MP4 (and optionally PNG stills and a contact sheet),
// for `skillbridge render`. An EpisodeDriver chooses the actions and says who is in control; the
// renderer only reads the simulation's visuals, so rendering never changes an episode (tested).
//
//   RenderEpisodeConfig c{.task = "walker-hurdle", .out = "hurdle.mp4"};
//   CheckRenderConfig(c);                    // every input check, before any work
//   RenderSummary s = RenderEpisodes(c, &std::cout);
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/episode_driver.h"
#include "render/camera.h"
#include "render/overlay.h"

namespace sb::app {

struct RenderEpisodeConfig {
  std::string task;               // registered task name; with run: empty = the run's
  std::string policy;             // zero | random (FixedPolicyDriver); empty = zero
  std::string reward;             // complex tasks: sparse | dense; empty = sparse
  std::vector<std::string> sets;  // --set key=value[,key=value] config overrides
  bool no_noise = false;          // TaskOptions::randomize = false
  int episodes = 1;               // >= 1; episode i uses seed + i, all in one video
  uint64_t seed = 0;              // first episode's seed
  std::string out;                // the MP4 to write (must end in .mp4)
  int width = 640;                // px, even, 2..8192 (yuv420p)
  int height = 480;               // px, even, 2..8192
  double fps = 30.0;              // video frame rate (Hz), (0, 1000]; one frame every
                                  // max(1, round(1 / (fps * dt))) env steps
  std::string camera = "auto";    // see camera_arg.h
  int max_steps = 0;              // per episode; 0: the task's own limit
  int png_every = 0;              // > 0: also a PNG of every k-th env step (from step 0)
  std::string contact_sheet;      // a .png to write; empty: none
  int sheet_frames = 12;          // thumbnails on the contact sheet, >= 1
  int supersample = 2;            // RenderOptions::supersample, 1..4
  int crf = 20;                   // x264 quality
  std::string ffmpeg = "ffmpeg";  // the encoder program (tests inject a missing one)
  // Trained runs (app/trained_run_driver.h): a run directory of kind "skill" or "hrl", rendered
  // with its own task configuration (so policy, reward and sets must stay empty), and the
  // method, which must be the run's (empty: the run's). method "no-tp" without a run runs the
  // primitives of `skills` back to back.
  std::string run;
  std::string method;
  std::string skills;      // no-tp without a run; empty = robots/<robot>/skills
  std::string checkpoint;  // with run: empty = run/latest.sbck
  bool sampled = false;    // trained runs: sample actions / transitions (default: mean, argmax)
  // Polled once per env step; when it returns true, RenderEpisodes throws RenderCancelled and
  // leaves no MP4 or contact sheet behind (PNG stills already written stay). Empty: never.
  std::function<bool()> cancelled;
};

// Thrown by RenderEpisodes when config.cancelled() turned true.
struct RenderCancelled : std::runtime_error {
  RenderCancelled() : std::runtime_error("render cancelled") {}
};

// Env steps per video frame for a task step dt (s): max(1, round(1 / (fps * dt))).
int StepsPerFrame(double fps, double dt);

// Every check that can fail, each as an InputError naming the option and value, without building
// a task, starting ffmpeg or creating a file: CheckDriverConfig, then CheckOutputConfig.
void CheckRenderConfig(const RenderEpisodeConfig& config);
// What chooses the episodes: a trained run (ResolveTrainedRun: kind, --task and --method agree
// with it; no --policy, --reward or --set), or the fixed policy, task name, reward, --set keys
// and values (by building the task's spec).
void CheckDriverConfig(const RenderEpisodeConfig& config);
// What is drawn and written: counts, sizes, supersample, the camera string (for robot, used by
// "auto"), the output names, fps and crf, ffmpeg on PATH, and that the output and contact-sheet
// paths can be written.
void CheckOutputConfig(const RenderEpisodeConfig& config, const std::string& robot);

// The task a checked config renders: config.task, or the run's.
std::string RenderedTask(const RenderEpisodeConfig& config);

// The driver for a checked config: MakeTrainedRunDriver for run or method, else the
// fixed-policy driver.
std::unique_ptr<EpisodeDriver> MakeEpisodeDriver(const RenderEpisodeConfig& config);

// The overlay of one frame: the controller caption ("transition -> x" in a transition), step and
// success count, then "<task>  ep <e>  seed <s>"; the proximity bar if the annotation has one.
render::OverlayState MakeFrameOverlay(const StepAnnotation& annotation, int step, int successes,
                                      const std::string& task, int episode, uint64_t seed);

struct EpisodeRecord {
  uint64_t seed = 0;
  int steps = 0;
  double episode_return = 0.0;
  int successes = 0;
  std::string end;                       // terminated | truncated | diverged | max-steps
  int frames = 0;                        // video frames of this episode
  std::vector<std::string> controllers;  // the controller of each segment, in order
  std::vector<int> switch_steps;         // step at which each segment after the first began
};

struct RenderSummary {
  std::vector<EpisodeRecord> episodes;
  int frames = 0;                 // video frames in the MP4
  int steps_per_frame = 1;        // env steps per video frame
  double fps = 0.0;               // video frame rate
  double dt = 0.0;                // env step (s)
  std::vector<std::string> pngs;  // PNG files written
  std::string out;
  std::string contact_sheet;  // empty if none was written
};

// Checks the config (CheckRenderConfig), then renders. The MP4 and the PNGs appear only when
// complete (atomic renames); on a failure no MP4 is left. log (may be null) gets one line per
// episode and a final line.
RenderSummary RenderEpisodes(const RenderEpisodeConfig& config, std::ostream* log = nullptr);

// The same with a driver the caller made (the training videos' drivers on model snapshots):
// only the output fields of config (and cancelled) are used (CheckOutputConfig); task, policy,
// reward, sets, run and method are the driver's business. driver must outlive the call.
RenderSummary RenderEpisodes(const RenderEpisodeConfig& config, EpisodeDriver* driver,
                             std::ostream* log = nullptr);

}  // namespace sb::app
