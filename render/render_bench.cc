#include "render/render_bench.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "common/error.h"
#include "render/scene_renderer.h"
#include "render/video_writer.h"

namespace sb::render {

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

RenderBenchResult BenchmarkRender(const std::vector<physics::VisualInstance>& scene,
                                  const RenderBenchOptions& options) {
  if (options.frames < 1) throw InputError("render bench field 'frames': must be >= 1");
  RenderOptions render_options;
  render_options.width = options.width;
  render_options.height = options.height;
  render_options.supersample = options.supersample;
  Renderer renderer(render_options);
  renderer.Preload(scene);

  // cameras and overlays precomputed outside the timed loops; the view sweeps so that no two
  // frames are the same
  const int total = options.warmup + options.frames;
  std::vector<Camera> cameras;
  std::vector<OverlayState> overlays;
  for (int i = 0; i < total; ++i) {
    OrbitCamera orbit = options.camera;
    orbit.azimuth_deg += 90.0 * i / std::max(1, total - 1);
    cameras.push_back(ResolveCamera(orbit, scene));
    OverlayState overlay = MakeStatusOverlay("bench", i % 20 >= 10, i, i / 20);
    overlay.proximity = ProximityBar{"proximity", static_cast<double>(i % 50) / 49.0};
    overlays.push_back(overlay);
  }
  auto render = [&](int i) {
    return renderer.Render(scene, cameras[i], options.overlay ? &overlays[i] : nullptr);
  };

  RenderBenchResult result;
  result.width = options.width;
  result.height = options.height;
  result.supersample = options.supersample;
  result.frames = options.frames;

  // render only
  for (int i = 0; i < options.warmup; ++i) render(i);
  std::vector<double> ms;
  const auto start = Clock::now();
  for (int i = options.warmup; i < total; ++i) {
    const auto t0 = Clock::now();
    render(i);
    ms.push_back(1e3 * Seconds(t0, Clock::now()));
  }
  result.render_fps = options.frames / Seconds(start, Clock::now());
  std::sort(ms.begin(), ms.end());
  result.render_ms_min = ms.front();
  result.render_ms_median = ms[ms.size() / 2];
  result.render_ms_max = ms.back();
  if (!options.encode) return result;

  namespace fs = std::filesystem;
  const fs::path dir =
      options.video_dir.empty() ? fs::temp_directory_path() : fs::path(options.video_dir);
  VideoOptions video;
  video.width = options.width;
  video.height = options.height;
  video.fps = options.fps;
  video.preset = options.preset;
  video.ffmpeg = options.ffmpeg;

  // render, then encode on the same thread
  video.path = (dir / ("sb_render_bench_sync_" + std::to_string(::getpid()) + ".mp4")).string();
  {
    const auto t0 = Clock::now();
    FfmpegEncoder encoder(video);
    for (int i = options.warmup; i < total; ++i) encoder.AddFrame(render(i));
    encoder.Finish();
    result.encode_sync_fps = options.frames / Seconds(t0, Clock::now());
    std::remove(video.path.c_str());
  }

  // render, then hand the frame to the background writer
  video.path = (dir / ("sb_render_bench_bg_" + std::to_string(::getpid()) + ".mp4")).string();
  {
    const auto t0 = Clock::now();
    VideoWriter writer(video, 16);
    for (int i = options.warmup; i < total; ++i) writer.Push(render(i));
    writer.Close();
    result.encode_background_fps = options.frames / Seconds(t0, Clock::now());
    result.background_max_queued = writer.stats().max_queued;
    std::remove(video.path.c_str());
  }
  return result;
}

}  // namespace sb::render
