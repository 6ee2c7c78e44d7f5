// Jump, Crawl, Hurdle and ObstacleCourse on hand-set states: curb and ceiling placement,
// observations, passes, collisions (tasks.md 4.4, 4.5, 4.7, 4.8).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "tasks/walker_crawl.h"
#include "tasks/walker_hurdle.h"
#include "tasks/walker_jump.h"
#include "tasks/walker_obstacle_course.h"
#include "tests/tasks/task_test_util.h"

namespace sb::tasks {
namespace {

using testing::Options;
using testing::SetUpright;
using testing::Term;

// why: set upright at rest, the unactuated walker falls rigidly for one step, so x_agent (the
// torso's x) does not move: an obstacle distance after that step is exact up to rounding
constexpr double kAtRestTol = 1e-9;

double BodyX(env::Env& e, const std::string& name) {
  const auto& sim = testing::Sim(e).simulation();
  return sim.BodyPose(sim.FindBody(name)).p.x();
}
double BodyZ(env::Env& e, const std::string& name) {
  const auto& sim = testing::Sim(e).simulation();
  return sim.BodyPose(sim.FindBody(name)).p.z();
}

TEST_CASE("walker-jump: curb1 centre in [5.5, 8.5], the others behind the start") {
  auto e = kWalkerJumpTask.make(Options());
  double lo = 1e9, hi = -1e9;
  for (uint64_t seed = 0; seed < 40; ++seed) {
    const Eigen::VectorXd obs = e->Reset(seed);
    const double x = BodyX(*e, "curb1");
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    CHECK(BodyZ(*e, "curb1") == 0.2);
    for (const char* other : {"curb2", "curb3", "curb4", "curb5"}) CHECK(BodyX(*e, other) == -5.0);
    // the walker starts near x = 0: the curb is observed only when its front is within 5 m
    if (x - 0.1 > 5.1) CHECK(obs[26] == 5.1);
    // x_agent (the torso here) starts within the U(+-0.01) reset noise of 0 and moves by at most
    // a few mm in the 40 ms of random pre-steps
    if (x - 0.1 < 4.9) CHECK(std::abs(obs[26] - (x - 0.1)) <= 0.02);
  }
  CHECK(lo >= 5.5);
  CHECK(hi <= 8.5);
  CHECK(hi - lo > 1.5);  // the draws spread over the range
}

TEST_CASE(
    "walker-jump: the curriculum's focus bands hold the curb; off, the draws are the reference's") {
  auto focus = kWalkerJumpTask.make(
      Options("curb_focus_prob=1,curb_focus_x1=6.0,curb_focus_x3=8.0,curb_focus_width=0.1"));
  int near[2] = {0, 0};
  for (uint64_t seed = 0; seed < 40; ++seed) {
    focus->Reset(seed);
    const double x = BodyX(*focus, "curb1");
    CAPTURE(x);
    CHECK((std::abs(x - 6.0) <= 0.1 || std::abs(x - 8.0) <= 0.1));
    ++near[x < 7.0 ? 0 : 1];
  }
  CHECK(near[0] > 5);  // both bands are drawn
  CHECK(near[1] > 5);
  // bands given but a share of 0: no extra draws, the same episodes as the reference's
  auto reference = kWalkerJumpTask.make(Options());
  auto off = kWalkerJumpTask.make(Options("curb_focus_prob=0,curb_focus_x1=6.0"));
  for (uint64_t seed = 0; seed < 5; ++seed) {
    CHECK(reference->Reset(seed) == off->Reset(seed));
    CHECK(BodyX(*reference, "curb1") == BodyX(*off, "curb1"));
  }
}

TEST_CASE("walker-jump: observation, pass bonus, success and curb collision") {
  auto e = kWalkerJumpTask.make(Options("", false, false));  // curb at 7.0
  e->Reset(0);
  // 5.1 m from the front face: nothing ahead; 4.9 m: relative
  SetUpright(*e, 1.8, 1.25);
  env::StepResult r = e->Step(Eigen::VectorXd::Zero(6));
  CHECK(r.obs[26] == 5.1);
  CHECK(r.obs[27] == 5.2);
  SetUpright(*e, 2.0, 1.25);
  r = e->Step(Eigen::VectorXd::Zero(6));
  CHECK(std::abs(r.obs[26] - 4.9) <= kAtRestTol);
  CHECK(r.obs[27] - r.obs[26] == doctest::Approx(0.2));
  // legs through the curb: collision and termination
  SetUpright(*e, 7.0, 1.25);
  r = e->Step(Eigen::VectorXd::Zero(6));
  CHECK(Term(r, "collision") == -10.0);
  CHECK(r.terminated);

  // crossing the pass stage (1.5 m past the back face) pays 200 once
  e->Reset(0);
  SetUpright(*e, 8.59, 1.25, 3.0);
  r = e->Step(Eigen::VectorXd::Zero(6));
  CHECK(Term(r, "pass") == 200.0);
  CHECK(r.obs[26] == 5.1);
  CHECK_FALSE(r.terminated);
  r = e->Step(Eigen::VectorXd::Zero(6));
  CHECK(Term(r, "pass") == 0.0);
  // beyond x = 15: success
  SetUpright(*e, 15.5, 1.25);
  r = e->Step(Eigen::VectorXd::Zero(6));
  CHECK(r.info.success);
  CHECK(Term(r, "success_bonus") == 100.0);
  CHECK(r.terminated);
}

TEST_CASE("walker-jump: foot crossings of the faces pay 200 k / 3") {
  auto e = kWalkerJumpTask.make(Options("", false, false));
  e->Reset(0);
  // legs swung back: x_agent and foot_x are the rearmost foot, about x - 1.05 + 0.1 ... just
  // put the feet below the front face and move forward fast, above the curb (torso at 1.25 m)
  const auto& sim = testing::Sim(*e).simulation();
  testing::SetLegsBack(*e, 0.0, 1.25);
  const double foot_offset = sim.LinkPose(sim.robot().LinkIndex("foot_frame")).p.x();
  testing::SetLegsBack(*e, 6.9 - foot_offset - 0.01, 1.25, 3.0);
  const env::StepResult r = e->Step(Eigen::VectorXd::Zero(6));
  CHECK(Term(r, "pass") == doctest::Approx(200.0 / 3.0));
}

TEST_CASE("walker-crawl: the ceiling spans x in [2, 14] with its underside at 0.9 m") {
  auto e = kWalkerCrawlTask.make(Options());
  e->Reset(1);
  CHECK(BodyX(*e, "ceiling_long") == 8.0);
  CHECK(BodyZ(*e, "ceiling_long") == 1.0);
  CHECK(e->spec().obs_dim == 26);
}

TEST_CASE("walker-crawl: touching the ceiling ends the episode; 0.3 m is the fall height") {
  auto e = kWalkerCrawlTask.make(Options("", false, false));
  e->Reset(0);
  SetUpright(*e, 5.0, 1.25);  // torso capsule through the ceiling
  env::StepResult r = e->Step(Eigen::VectorXd::Zero(6));
  CHECK(Term(r, "collision") == -10.0);
  CHECK(r.terminated);
  e->Reset(0);
  testing::SetLegsBack(*e, 0.0, 0.5);
  r = e->Step(Eigen::VectorXd::Zero(6));
  CHECK(Term(r, "collision") == 0.0);
  CHECK_FALSE(r.terminated);
}

TEST_CASE("walker-hurdle: five curbs at 8, 18, ..., 48 +- 0.5") {
  auto e = kWalkerHurdleTask.make(Options());
  for (uint64_t seed = 0; seed < 20; ++seed) {
    e->Reset(seed);
    for (int i = 0; i < 5; ++i) {
      const double x = BodyX(*e, "curb" + std::to_string(i + 1));
      CHECK(x >= 8.0 + 10.0 * i - 0.5);
      CHECK(x <= 8.0 + 10.0 * i + 0.5);
    }
  }
}

TEST_CASE("walker-hurdle: a pass is a success (+1 sparse, +200 dense); 4 m detection") {
  for (bool dense : {false, true}) {
    auto e = kWalkerHurdleTask.make(Options("", dense, false));
    Eigen::VectorXd obs = e->Reset(0);
    CHECK(obs[26] == 5.1);  // curb 1 front at 7.9, more than 4 m away
    SetUpright(*e, 3.9, 1.25);
    env::StepResult r = e->Step(Eigen::VectorXd::Zero(6));
    CHECK(std::abs(r.obs[26] - 4.0) <= kAtRestTol);
    CHECK(r.obs[26] < 5.1);
    SetUpright(*e, 9.59, 1.25, 3.0);
    r = e->Step(Eigen::VectorXd::Zero(6));
    CHECK(r.info.success);
    CHECK_FALSE(r.terminated);
    CHECK(r.obs[26] == 5.1);  // curb 2 is 8 m ahead
    if (dense)
      CHECK(Term(r, "pass") == 200.0);
    else
      CHECK(r.reward == 1.0);
    r = e->Step(Eigen::VectorXd::Zero(6));
    CHECK_FALSE(r.info.success);
  }
}

TEST_CASE("walker-hurdle: a slow pass ends the episode (the fixed mean-speed check)") {
  auto e = kWalkerHurdleTask.make(Options("min_interval_speed=1e9", false, false));
  e->Reset(0);
  SetUpright(*e, 9.59, 1.25, 3.0);
  const env::StepResult r = e->Step(Eigen::VectorXd::Zero(6));
  CHECK(r.info.success);  // the pass still counts, as in the reference
  CHECK(r.terminated);
}

TEST_CASE("walker-obstacle-course: 3 curbs and 2 ceilings at 8, 19, ..., 52 +- 0.5") {
  auto e = kWalkerObstacleCourseTask.make(Options());
  bool first_is_ceiling = false, first_is_curb = false;
  for (uint64_t seed = 0; seed < 30; ++seed) {
    e->Reset(seed);
    std::vector<double> xs;
    for (const char* name : {"curb1", "curb2", "curb3", "ceiling1", "ceiling2"}) {
      const double x = BodyX(*e, name);
      bool in_slot = false;
      for (int i = 0; i < 5; ++i) in_slot |= std::abs(x - (8.0 + 11.0 * i)) <= 0.5;
      CHECK(in_slot);
      xs.push_back(x);
    }
    CHECK(BodyZ(*e, "ceiling1") == 1.0);
    CHECK(BodyZ(*e, "curb1") == 0.2);
    CHECK(BodyX(*e, "curb4") == -5.0);
    CHECK(BodyX(*e, "ceiling_long") == -10.0);
    // curbs and ceilings are each used in x order
    CHECK(xs[0] < xs[1]);
    CHECK(xs[1] < xs[2]);
    CHECK(xs[3] < xs[4]);
    const double first = *std::min_element(xs.begin(), xs.end());
    first_is_curb |= first == xs[0];
    first_is_ceiling |= first == xs[3];
  }
  CHECK(first_is_curb);
  CHECK(first_is_ceiling);
}

TEST_CASE("walker-obstacle-course: ceiling observation, crawl under it, fall height near it") {
  // without randomisation: curb, curb, curb, ceiling (41), ceiling (52)
  auto e = kWalkerObstacleCourseTask.make(Options("", true, false));
  e->Reset(0);
  CHECK(BodyX(*e, "ceiling1") == 41.0);
  // fall height 0.8 away from ceilings, 0.3 near them
  testing::SetLegsBack(*e, 0.0, 0.7);
  CHECK(e->Step(Eigen::VectorXd::Zero(6)).terminated);
  e->Reset(0);
  testing::SetLegsBack(*e, 24.5, 0.5);  // beyond curb 3 (30) detection; stage 0 though
  env::StepResult r = e->Step(Eigen::VectorXd::Zero(6));
  CHECK(r.terminated);
  CHECK(Term(r, "height") == 0.0);  // no height term away from ceilings
  e->Reset(0);
  testing::SetLegsBack(*e, 37.0, 0.5);
  r = e->Step(Eigen::VectorXd::Zero(6));
  CHECK_FALSE(r.terminated);
  // near the ceiling: -2 |1.1 - delta_h|, delta_h = torso height over the higher foot frame,
  // read from the simulation after the step
  const double delta_h =
      BodyZ(*e, "torso") - std::max(BodyZ(*e, "foot_frame"), BodyZ(*e, "foot_left_frame"));
  CHECK(delta_h < 0.9);  // legs swung back: the height term is far from its peak
  CHECK(Term(r, "height") == doctest::Approx(-2.0 * std::abs(1.1 - delta_h)));
  CHECK(Term(r, "collision") == 0.0);
}

TEST_CASE("walker-obstacle-course: the ceiling's 'nothing ahead' value is (5.1, 6.0)") {
  // with curbs at the first three slots passed, the current obstacle is the ceiling at 41
  auto e = kWalkerObstacleCourseTask.make(Options("", false, false));
  e->Reset(0);
  for (double x : {9.59, 20.59, 31.59}) {
    SetUpright(*e, x, 1.25, 3.0);
    const env::StepResult r = e->Step(Eigen::VectorXd::Zero(6));
    CHECK(r.info.success);
  }
  SetUpright(*e, 33.0, 1.25);
  env::StepResult r = e->Step(Eigen::VectorXd::Zero(6));
  CHECK(r.obs[26] == 5.1);
  CHECK(r.obs[27] == 6.0);
  CHECK(e->NextPrimitive(r.obs, kCourseForward) == kCourseForward);  // stage changed
  CHECK(e->NextPrimitive(r.obs, kCourseForward) == kCourseCrawl);
  // within 3 m of the ceiling's start (39.5): relative
  SetUpright(*e, 36.6, 1.25);
  r = e->Step(Eigen::VectorXd::Zero(6));
  CHECK(std::abs(r.obs[26] - 2.9) <= kAtRestTol);
  CHECK(r.obs[27] - r.obs[26] == doctest::Approx(3.0));
}

}  // namespace
}  // namespace sb::tasks
