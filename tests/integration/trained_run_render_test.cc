// `skillbridge render --run DIR`: a train-skill run renders its policy, an HRL run renders its
// composite controller (who acts, transitions marked, the proximity bar), --method and --task
// must agree with the run, and rendering never changes the episode.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>

#include "app/render_episode.h"
#include "app/trained_run_driver.h"
#include "common/error.h"
#include "integration_fixtures.h"
#include "support/input_error.h"
#include "tiny_runs.h"

namespace sb::app {
namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

std::string ErrorOf(const RenderEpisodeConfig& c) {
  return sb::testing::InputErrorOf([&] { CheckRenderConfig(c); });
}

// A test directory with skills for walker-hurdle's primitives (DIR/skills) and a tp-dense HRL
// run over them (DIR/run).
struct HurdleRun {
  testing::TestDir dir;
  std::string skills = dir.path + "/skills";
  std::string run = dir.path + "/run";

  explicit HurdleRun(const std::string& name) : dir(name) {
    testing::WriteTinySkillsFor(skills, "walker-hurdle");
    testing::WriteTinyHrlRun(run, "walker-hurdle", skills, "tp-dense");
  }
};

// What an unrendered run of a driver gives, step by step.
struct Plain {
  int steps = 0;
  double ret = 0.0;
  std::vector<StepAnnotation> annotations;  // before each step, and after the last
};
Plain RunPlain(EpisodeDriver* driver, uint64_t seed, int max_steps) {
  Plain p;
  driver->Reset(seed);
  p.annotations.push_back(driver->annotation());
  while (p.steps < max_steps) {
    const env::StepResult r = driver->Step();
    ++p.steps;
    p.ret += r.reward;
    p.annotations.push_back(driver->annotation());
    if (r.terminated || r.truncated) break;
  }
  return p;
}

RenderEpisodeConfig SmallVideo(const std::string& out) {
  RenderEpisodeConfig c = testing::SmallRender(out, 96, 72, 80);
  c.seed = 9;
  return c;
}

TEST_CASE("a train-skill run renders its policy, to the bit of an unrendered run") {
  const testing::TestDir dir("render_skill_run");
  const std::string run = testing::WriteTinySkill(dir.path + "/skills", "walker-forward");
  RenderEpisodeConfig c = SmallVideo(dir.path + "/skill.mp4");
  c.run = run;  // --task taken from the run
  CHECK(RenderedTask(c) == "walker-forward");
  const RenderSummary s = RenderEpisodes(c);
  REQUIRE(s.episodes.size() == 1);
  CHECK(s.episodes[0].controllers == std::vector<std::string>{"walker-forward"});
  CHECK(std::filesystem::file_size(c.out) > 0);

  for (const bool sampled : {false, true}) {
    CAPTURE(sampled);
    TrainedRunArgs args{.run = run, .sampled = sampled};
    const std::unique_ptr<EpisodeDriver> plain = MakeTrainedRunDriver(args);
    const Plain p = RunPlain(plain.get(), c.seed, c.max_steps);
    if (!sampled) {
      CHECK(s.episodes[0].steps == p.steps);
      CHECK(SameBits(s.episodes[0].episode_return, p.ret));
    }
    // the same seed gives the same episode again (sampled draws come from the seed)
    const Plain again = RunPlain(plain.get(), c.seed, c.max_steps);
    CHECK(again.steps == p.steps);
    CHECK(SameBits(again.ret, p.ret));
  }
}

TEST_CASE("an HRL run renders through its composite controller, transitions and P(s) shown") {
  const HurdleRun hurdle("render_hrl_run");
  const testing::TestDir& dir = hurdle.dir;
  const std::string& run = hurdle.run;

  // untrained termination heads stop at once about half the time, so sample them, from an
  // episode seed whose first transition takes env steps
  const std::unique_ptr<EpisodeDriver> plain = MakeTrainedRunDriver({.run = run, .sampled = true});
  uint64_t seed = 0;
  for (plain->Reset(seed); !plain->annotation().in_transition && seed < 50;) plain->Reset(++seed);
  REQUIRE(plain->annotation().in_transition);

  RenderEpisodeConfig c = SmallVideo(dir.path + "/hrl.mp4");
  c.run = run;
  c.method = "tp-dense";
  c.task = "walker-hurdle";
  c.sampled = true;
  c.seed = seed;
  c.contact_sheet = dir.path + "/hrl.png";
  c.sheet_frames = 6;
  const RenderSummary s = RenderEpisodes(c);
  REQUIRE(s.episodes.size() == 1);
  const EpisodeRecord& e = s.episodes[0];
  // transition_at_start: the episode opens with the transition into walker-forward
  REQUIRE(!e.controllers.empty());
  CHECK(e.controllers[0] == "transition -> walker-forward");
  CHECK(std::filesystem::exists(c.contact_sheet));

  const Plain p = RunPlain(plain.get(), c.seed, c.max_steps);
  CHECK(e.steps == p.steps);
  CHECK(SameBits(e.episode_return, p.ret));
  // the annotation the overlay draws: the target, the transition flag, P(s) in [0, 1]
  const StepAnnotation& first = p.annotations.front();
  CHECK(first.controller == "walker-forward");
  CHECK(first.in_transition);
  REQUIRE(first.proximity.has_value());
  CHECK(*first.proximity >= 0.0);
  CHECK(*first.proximity <= 1.0);
  const render::OverlayState overlay = MakeFrameOverlay(first, 0, 0, "walker-hurdle", 0, c.seed);
  CHECK(overlay.lines[0] == "transition -> walker-forward");
  REQUIRE(overlay.proximity.has_value());
  // the rendered record switches controller exactly where the plain run does
  std::vector<int> switches;
  for (size_t i = 1; i < p.annotations.size(); ++i)
    if (p.annotations[i].controller != p.annotations[i - 1].controller ||
        p.annotations[i].in_transition != p.annotations[i - 1].in_transition)
      switches.push_back(static_cast<int>(i));
  CHECK(e.switch_steps == switches);
  for (const StepAnnotation& a : p.annotations)
    if (!a.in_transition) CHECK(!a.proximity.has_value());
}

TEST_CASE("tp-task has no predictor, so no proximity bar; no-tp runs the skills back to back") {
  const testing::TestDir dir("render_hrl_methods");
  const std::string skills = dir.path + "/skills";
  testing::WriteTinySkillsFor(skills, "walker-hurdle");
  testing::WriteTinyHrlRun(dir.path + "/task", "walker-hurdle", skills, "tp-task");
  const std::unique_ptr<EpisodeDriver> tp_task =
      MakeTrainedRunDriver({.run = dir.path + "/task", .sampled = true});
  int transitions = 0;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    tp_task->Reset(seed);
    transitions += tp_task->annotation().in_transition ? 1 : 0;
    CHECK(!tp_task->annotation().proximity.has_value());
  }
  CHECK(transitions > 0);

  const std::unique_ptr<EpisodeDriver> no_tp =
      MakeTrainedRunDriver({.method = "no-tp", .task = "walker-hurdle", .skills = skills});
  const Plain p = RunPlain(no_tp.get(), 3, 200);
  CHECK(p.steps > 0);
  for (const StepAnnotation& a : p.annotations) {
    CHECK(!a.in_transition);
    CHECK(!a.proximity.has_value());
  }
  CHECK(p.annotations.front().controller == "walker-forward");
}

TEST_CASE("--method and --task must agree with the run; trained runs take no --policy") {
  const HurdleRun hurdle("render_run_inputs");
  const testing::TestDir& dir = hurdle.dir;
  const std::string &skills = hurdle.skills, &run = hurdle.run;
  RenderEpisodeConfig c = SmallVideo(dir.path + "/x.mp4");
  c.run = run;
  CHECK(ErrorOf(c).empty());

  // the error of c with one field changed
  const auto error_with = [&](const std::function<void(RenderEpisodeConfig&)>& change) {
    RenderEpisodeConfig changed = c;
    change(changed);
    return ErrorOf(changed);
  };
  std::string e = error_with([](RenderEpisodeConfig& x) { x.method = "tp-sparse"; });
  CHECK(e.find("--method: value 'tp-sparse'") != std::string::npos);
  CHECK(e.find("'tp-dense'") != std::string::npos);
  CHECK(error_with([](RenderEpisodeConfig& x) {
          x.method = "ppo";
        }).find("trained with method 'tp-dense'") != std::string::npos);
  e = error_with([](RenderEpisodeConfig& x) { x.task = "walker-patrol"; });
  CHECK(e.find("--task: value 'walker-patrol'") != std::string::npos);
  CHECK(e.find("'walker-hurdle'") != std::string::npos);
  CHECK(error_with([](RenderEpisodeConfig& x) { x.policy = "random"; }).find("--policy") !=
        std::string::npos);
  // an hrl run plays between another library's primitives when given one (eval --skills too)
  CHECK(error_with([&](RenderEpisodeConfig& x) { x.skills = skills; }).empty());
  CHECK(sb::testing::InputErrorOf([&] {
          MakeTrainedRunDriver({.run = run, .skills = dir.path + "/elsewhere"});
        }).find("no skill for task") != std::string::npos);
  CHECK(error_with([&](RenderEpisodeConfig& x) {
          x.checkpoint = dir.path + "/none.sbck";
        }).find("--checkpoint") != std::string::npos);

  // a skill run: its method is the trainer's algorithm
  const std::string skill = hrl::SkillDir(skills, "walker-forward");
  c.run = skill;
  c.method = "trpo";
  CHECK(ErrorOf(c).empty());
  c.skills = skills;  // one policy: no library to swap
  CHECK(ErrorOf(c).find("--skills: value") != std::string::npos);
  c.skills = "";
  c.method = "tp-dense";
  e = ErrorOf(c);
  CHECK(e.find("--method: value 'tp-dense'") != std::string::npos);
  CHECK(e.find("'trpo'") != std::string::npos);

  // no run
  c.run = "";
  c.task = "walker-hurdle";
  CHECK(ErrorOf(c).find("needs --run") != std::string::npos);
  c.method = "no-tp";
  c.skills = skills;
  CHECK(ErrorOf(c).empty());
  c.task = "walker-forward";
  CHECK(ErrorOf(c).find("a primitive") != std::string::npos);
  c.run = dir.path + "/missing";
  c.method = "";
  c.skills = "";
  c.task = "";
  CHECK(ErrorOf(c).find("not a directory") != std::string::npos);
  c.run = "";
  c.sampled = true;
  c.task = "walker-hurdle";
  CHECK(ErrorOf(c).find("--sampled") != std::string::npos);
}

}  // namespace
}  // namespace sb::app
