// Rendering never changes a simulation: the same seeded rollout with and without a frame drawn
// after every step gives bit-identical states, observations and rewards.
#include <doctest/doctest.h>

#include <cstring>
#include <set>

#include "app/episode_driver.h"
#include "app/render_episode.h"
#include "integration_fixtures.h"
#include "render/scene_renderer.h"
#include "tasks/registry.h"

namespace sb::app {
namespace {

bool SameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

bool SameBits(const physics::Pose& a, const physics::Pose& b) {
  return std::memcmp(a.p.data(), b.p.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(a.q.coeffs().data(), b.q.coeffs().data(), 4 * sizeof(double)) == 0;
}

bool SameBits(const physics::SimState& a, const physics::SimState& b) {
  if (!SameBits(a.qpos, b.qpos) || !SameBits(a.qvel, b.qvel) || !SameBits(a.qacc, b.qacc) ||
      !SameBits(a.ctrl, b.ctrl) || !SameBits(a.time, b.time))
    return false;
  if (a.free_bodies.size() != b.free_bodies.size() ||
      a.static_poses.size() != b.static_poses.size())
    return false;
  for (size_t i = 0; i < a.free_bodies.size(); ++i) {
    const auto& fa = a.free_bodies[i];
    const auto& fb = b.free_bodies[i];
    if (!SameBits(fa.X_WB, fb.X_WB) ||
        std::memcmp(fa.v_WB.data(), fb.v_WB.data(), 3 * sizeof(double)) != 0 ||
        std::memcmp(fa.w_WB.data(), fb.w_WB.data(), 3 * sizeof(double)) != 0)
      return false;
  }
  for (size_t i = 0; i < a.static_poses.size(); ++i)
    if (!SameBits(a.static_poses[i], b.static_poses[i])) return false;
  return true;
}

FixedPolicyDriver MakeDriver(const std::string& task) {
  return FixedPolicyDriver(tasks::MakeTask(task), FixedPolicy::kRandom);
}

TEST_CASE("a rollout drawn after every step stays bit-identical to one never drawn") {
  render::Renderer renderer({.width = 96, .height = 72, .supersample = 1});
  for (const std::string task : {"walker-forward", "walker-hurdle"}) {
    CAPTURE(task);
    FixedPolicyDriver plain = MakeDriver(task);
    FixedPolicyDriver drawn = MakeDriver(task);
    plain.Reset(11);
    drawn.Reset(11);
    REQUIRE(SameBits(plain.simulation().SaveState(), drawn.simulation().SaveState()));
    std::vector<physics::VisualInstance> scene;
    render::Image frame;
    int steps = 0;
    uint64_t pixel_sum = 0;  // the frames are real: they change along the episode
    std::set<uint64_t> distinct;
    for (; steps < 120; ++steps) {
      drawn.simulation().CollectVisuals(&scene);
      const render::OverlayState overlay =
          MakeFrameOverlay(drawn.annotation(), steps, 0, task, 0, 11);
      renderer.RenderInto(scene, render::ResolveCamera(render::WalkerCamera(), scene), &overlay,
                          &frame);
      pixel_sum = 0;
      for (uint8_t v : frame.rgb) pixel_sum = pixel_sum * 31 + v;
      distinct.insert(pixel_sum);
      const env::StepResult a = plain.Step();
      const env::StepResult b = drawn.Step();
      REQUIRE(SameBits(a.obs, b.obs));
      REQUIRE(SameBits(a.reward, b.reward));
      REQUIRE(a.terminated == b.terminated);
      REQUIRE(a.truncated == b.truncated);
      REQUIRE(SameBits(plain.simulation().SaveState(), drawn.simulation().SaveState()));
      REQUIRE(plain.annotation() == drawn.annotation());
      if (a.terminated || a.truncated) break;
    }
    CHECK(steps > 10);
    CHECK(distinct.size() > 5);
  }
}

TEST_CASE("RenderEpisodes reports the episodes an unrendered run gives, to the bit") {
  const testing::TestDir dir("determinism");
  RenderEpisodeConfig c = testing::SmallRender(dir.path + "/ep.mp4", 96, 72, 60);
  c.task = "walker-hurdle";
  c.policy = "random";
  c.episodes = 2;
  c.seed = 5;
  const RenderSummary summary = RenderEpisodes(c);
  REQUIRE(summary.episodes.size() == 2);
  FixedPolicyDriver plain = MakeDriver(c.task);
  for (int ep = 0; ep < 2; ++ep) {
    plain.Reset(c.seed + ep);
    double ret = 0.0;
    int steps = 0, successes = 0;
    while (steps < c.max_steps) {
      const env::StepResult r = plain.Step();
      ++steps;
      ret += r.reward;
      successes += r.info.success;
      if (r.terminated || r.truncated) break;
    }
    const EpisodeRecord& rec = summary.episodes[ep];
    CHECK(rec.seed == c.seed + ep);
    CHECK(rec.steps == steps);
    CHECK(SameBits(rec.episode_return, ret));
    CHECK(rec.successes == successes);
  }
}

}  // namespace
}  // namespace sb::app
