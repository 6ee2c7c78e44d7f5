#pragma once
// Renderer throughput, for `skillbridge bench render`: frames per second with and without MP4
// encoding, for a given scene. Returns numbers; prints nothing.
#include <string>
#include <vector>

#include "physics/types.h"
#include "render/camera.h"
#include "render/ffmpeg_encoder.h"

namespace sb::render {

struct RenderBenchOptions {
  int width = 640;                      // frame width (px), even
  int height = 480;                     // frame height (px), even
  int supersample = 2;                  // RenderOptions::supersample
  int frames = 60;                      // timed frames per mode, >= 1
  int warmup = 3;                       // untimed frames first
  bool overlay = true;                  // draw the status overlay and proximity bar on every frame
  bool encode = true;                   // also time the two encoding modes (needs ffmpeg)
  OrbitCamera camera = WalkerCamera();  // azimuth sweeps 90 deg over the frames
  double fps = 30.0;                    // video frame rate written into the file
  std::string preset = "veryfast";      // x264 preset
  std::string ffmpeg = "ffmpeg";
  std::string video_dir;  // where the throw-away videos go; empty: the system temp directory
};

struct RenderBenchResult {
  int width = 0, height = 0, supersample = 0, frames = 0;
  double render_fps = 0;     // render + read-back + overlay, no encoding
  double render_ms_min = 0;  // per-frame time over the timed frames (ms)
  double render_ms_median = 0;
  double render_ms_max = 0;
  double encode_sync_fps = 0;        // render, then FfmpegEncoder::AddFrame on the same thread,
                                     // including ffmpeg's start and Finish(); 0 if !encode
  double encode_background_fps = 0;  // render, then VideoWriter::Push, including Close(); 0 if
                                     // !encode
  int background_max_queued = 0;     // deepest VideoWriter queue seen
};

RenderBenchResult BenchmarkRender(const std::vector<physics::VisualInstance>& scene,
                                  const RenderBenchOptions& options = {});

}  // namespace sb::render
