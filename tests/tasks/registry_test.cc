// Registry-wide checks (style.md 3.11 layer 3): spec, determinism, reward sums, truncation,
// bad input, for every task in the table.
#include "tasks/registry.h"

#include <doctest/doctest.h>

#include <cmath>

#include "common/error.h"
#include "env/observation.h"
#include "env/reward_terms.h"
#include "tests/tasks/task_test_util.h"

namespace sb::tasks {
namespace {

using testing::Options;

// The reference's sizes (tasks.md 8, algorithms.md 0.1).
int ExpectedObsDim(const std::string& name) {
  if (name == "walker-jump" || name == "walker-hurdle" || name == "walker-obstacle-course")
    return 28;
  if (name == "walker-patrol") return 27;
  return 26;
}
int ExpectedLimit(const std::string& name) {
  if (name == "walker-patrol") return 10000;
  if (name == "walker-hurdle" || name == "walker-obstacle-course") return 5000;
  return 1000;
}

TEST_CASE("registry: every task's spec matches the reference and what the env reports") {
  REQUIRE(TaskTable().size() == 8);
  for (const TaskEntry& entry : TaskTable()) {
    CAPTURE(entry.name);
    const env::EnvSpec spec = entry.spec({});
    CHECK(spec.task == entry.name);
    CHECK(spec.version == entry.version);
    CHECK(spec.robot == entry.robot);
    CHECK(spec.obs_dim == ExpectedObsDim(entry.name));
    CHECK(spec.act_dim == 6);
    CHECK(spec.act_low == -1.0);
    CHECK(spec.act_high == 1.0);
    CHECK(spec.dt == 0.008);
    CHECK(spec.max_episode_steps == ExpectedLimit(entry.name));
    CHECK_NOTHROW(env::CheckGroupsTile(spec));
    REQUIRE(spec.FindGroup("joint"));
    CHECK(spec.FindGroup("joint")->start == 0);
    CHECK(spec.FindGroup("joint")->size == 17);
    REQUIRE(spec.FindGroup("acc"));
    CHECK(spec.FindGroup("acc")->start == 17);
    CHECK(spec.FindGroup("acc")->size == 9);
    if (spec.obs_dim == 28) CHECK(spec.FindGroup("curb")->size == 2);
    if (spec.obs_dim == 27) CHECK(spec.FindGroup("distance")->size == 1);
    CHECK(entry.complex == !spec.primitives.empty());
    for (const auto& p : spec.primitives) CHECK_NOTHROW(FindTask(p));

    auto e = entry.make({});
    CHECK(e->spec().obs_dim == spec.obs_dim);
    CHECK(e->spec().obs_groups.size() == spec.obs_groups.size());
    CHECK(e->spec().primitives == spec.primitives);
    CHECK(e->spec().max_episode_steps == spec.max_episode_steps);
    CHECK((dynamic_cast<env::ComplexEnv*>(e.get()) != nullptr) == entry.complex);
    const Eigen::VectorXd obs = e->Reset(3);
    CHECK(obs.size() == spec.obs_dim);
    CHECK(obs.allFinite());
    CHECK(e->elapsed_steps() == 0);
  }
}

TEST_CASE("registry: unknown names give an InputError listing the closest names") {
  CHECK_THROWS_WITH_AS(MakeTask("walker-hurdel"),
                       doctest::Contains("unknown task 'walker-hurdel' (closest: walker-hurdle"),
                       InputError);
  CHECK_THROWS_AS(MakeComplexTask("walker-forward"), InputError);
  CHECK_NOTHROW(MakeComplexTask("walker-patrol"));
  CHECK_THROWS_WITH_AS(MakeTask("walker-forward", Options("x_vel_rewrd=2")),
                       doctest::Contains("unknown key 'x_vel_rewrd'"), InputError);
}

TEST_CASE("registry: same seed gives a bit-identical episode; different seeds differ") {
  for (const TaskEntry& entry : TaskTable()) {
    for (bool dense : {false, true}) {
      if (dense && !entry.complex) continue;
      CAPTURE(entry.name);
      CAPTURE(dense);
      auto a = entry.make(Options("", dense));
      auto b = entry.make(Options("", dense));
      const auto ra = testing::RunEpisode(*a, 11, 150);
      // b runs another episode first, so nothing may leak between episodes
      testing::RunEpisode(*b, 99, 20);
      const auto rb = testing::RunEpisode(*b, 11, 150);
      REQUIRE(ra.obs.size() == rb.obs.size());
      for (size_t t = 0; t < ra.obs.size(); ++t)
        CHECK((ra.obs[t].array() == rb.obs[t].array()).all());
      CHECK(ra.rewards == rb.rewards);
      CHECK(ra.terminated == rb.terminated);
      const auto rc = testing::RunEpisode(*b, 12, 1);
      CHECK_FALSE((rc.obs[0].array() == ra.obs[0].array()).all());
    }
  }
}

TEST_CASE("registry: without randomisation every seed gives the same start, the default pose") {
  for (const TaskEntry& entry : TaskTable()) {
    CAPTURE(entry.name);
    auto e = entry.make(Options("", false, false));
    const Eigen::VectorXd o1 = e->Reset(1);
    const Eigen::VectorXd o2 = e->Reset(2);
    CHECK((o1.array() == o2.array()).all());
    CHECK(o1[0] == 1.25);  // torso height of qpos0
    CHECK(o1.segment(1, 16).isZero(0.0));
  }
}

TEST_CASE("registry: reward equals the in-order sum of its named terms, exactly") {
  for (const TaskEntry& entry : TaskTable()) {
    for (bool dense : {false, true}) {
      CAPTURE(entry.name);
      auto e = entry.make(Options("", dense));
      const auto names = testing::Sim(*e).RewardTermNames();
      e->Reset(5);
      Rng rng(3);
      for (int t = 0; t < 100; ++t) {
        Eigen::VectorXd a(6);
        for (int i = 0; i < 6; ++i) a[i] = rng.Uniform(-1.5, 1.5);
        const env::StepResult r = e->Step(a);
        REQUIRE(r.info.reward_terms.size() == names.size());
        for (size_t i = 0; i < names.size(); ++i) CHECK(r.info.reward_terms[i].first == names[i]);
        CHECK(r.reward == env::SumInOrder(r.info.reward_terms));
        CHECK(std::isfinite(r.reward));
        CHECK(r.obs.allFinite());
        CHECK_FALSE(r.info.physics_diverged);
        if (r.terminated || r.truncated) break;
      }
    }
  }
}

TEST_CASE("registry: the episode limit gives truncated, not terminated") {
  for (const TaskEntry& entry : TaskTable()) {
    CAPTURE(entry.name);
    std::string set = "max_episode_steps=25,min_height=-100";
    if (entry.name == "walker-obstacle-course") set += ",min_height_near_ceiling=-100";
    auto e = entry.make(Options(set));
    CHECK(e->spec().max_episode_steps == 25);
    e->Reset(1);
    env::StepResult r;
    for (int t = 0; t < 25; ++t) {
      r = e->Step(Eigen::VectorXd::Zero(6));
      CHECK(r.truncated == (t == 24));
      CHECK_FALSE(r.terminated);
    }
    CHECK(e->elapsed_steps() == 25);
    // a primitive that survives the whole episode succeeds on its last step
    if (entry.name == "walker-forward" || entry.name == "walker-backward" ||
        entry.name == "walker-balance" || entry.name == "walker-crawl")
      CHECK(r.info.success);
    CHECK_THROWS_AS(e->Step(Eigen::VectorXd::Zero(6)), LogicError);
    e->Reset(2);
    CHECK(e->elapsed_steps() == 0);
    CHECK_NOTHROW(e->Step(Eigen::VectorXd::Zero(6)));
  }
}

TEST_CASE("registry: bad actions are InputErrors and change nothing") {
  for (const TaskEntry& entry : TaskTable()) {
    CAPTURE(entry.name);
    auto e = entry.make({});
    e->Reset(4);
    e->Step(Eigen::VectorXd::Constant(6, 0.1));
    const physics::SimState before = testing::Sim(*e).simulation().SaveState();
    const int steps = e->elapsed_steps();
    Eigen::VectorXd bad = Eigen::VectorXd::Zero(6);
    bad[2] = std::nan("");
    CHECK_THROWS_WITH_AS(e->Step(bad), (entry.name + ": action[2] is nan").c_str(), InputError);
    bad[2] = -INFINITY;
    CHECK_THROWS_WITH_AS(e->Step(bad), (entry.name + ": action[2] is infinite").c_str(),
                         InputError);
    CHECK_THROWS_WITH_AS(e->Step(Eigen::VectorXd::Zero(5)),
                         (entry.name + ": action: expected 6 values, got 5").c_str(), InputError);
    const physics::SimState after = testing::Sim(*e).simulation().SaveState();
    CHECK(e->elapsed_steps() == steps);
    CHECK((before.qpos.array() == after.qpos.array()).all());
    CHECK((before.qvel.array() == after.qvel.array()).all());
    CHECK(before.time == after.time);
  }
}

}  // namespace
}  // namespace sb::tasks

namespace sb::tasks {
namespace {

TEST_CASE("registry: a diverging simulation terminates with physics_diverged and zero terms") {
  for (const TaskEntry& entry : TaskTable()) {
    CAPTURE(entry.name);
    auto e = entry.make(Options("", false, false));
    e->Reset(0);
    Eigen::VectorXd q = testing::Sim(*e).simulation().qpos();
    Eigen::VectorXd v = Eigen::VectorXd::Zero(9);
    v[0] = 1e7;  // beyond SimConfig::divergence_limit
    testing::Sim(*e).SetRobotState(q, v);
    const env::StepResult r = e->Step(Eigen::VectorXd::Zero(6));
    CHECK(r.info.physics_diverged);
    CHECK(r.terminated);
    CHECK_FALSE(r.info.success);
    CHECK(r.reward == 0.0);
    for (const auto& [name, value] : r.info.reward_terms) CHECK(value == 0.0);
    CHECK(r.obs.allFinite());
    CHECK_THROWS_AS(e->Step(Eigen::VectorXd::Zero(6)), LogicError);
    // a reset recovers
    e->Reset(1);
    CHECK_FALSE(e->Step(Eigen::VectorXd::Zero(6)).info.physics_diverged);
  }
}

}  // namespace
}  // namespace sb::tasks
