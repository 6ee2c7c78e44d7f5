#include "render/render_bench.h"

#include <doctest/doctest.h>

#include "render/demo_scene.h"

namespace sb::render {
namespace {

TEST_CASE("render benchmark returns positive rates (no timing assertions)") {
  RenderBenchOptions options;
  options.frames = 4;  // few: this checks the plumbing, not the speed
  options.warmup = 1;
  const RenderBenchResult r = BenchmarkRender(MakeDemoScene(), options);
  CHECK(r.width == 640);
  CHECK(r.height == 480);
  CHECK(r.frames == options.frames);
  CHECK(r.render_fps > 0);
  CHECK(r.render_ms_min <= r.render_ms_median);
  CHECK(r.render_ms_median <= r.render_ms_max);
  CHECK(r.encode_sync_fps > 0);
  CHECK(r.encode_background_fps > 0);
}

}  // namespace
}  // namespace sb::render
