// Registry-wide checks (style.md 3.11 layer 3): spec, determinism, reward sums, truncation,
// bad input, for every task in the table.
#include "tasks/registry.h"

#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/error.h"
#include "env/observation.h"
#include "env/reward_terms.h"
#include "tests/tasks/task_test_util.h"

namespace sb::tasks {
namespace {

using testing::Options;

// The reference's sizes (tasks.md 8, algorithms.md 0.1), one row per task.
struct Expected {
  std::string name;
  int obs_dim, act_dim, limit;
  std::vector<std::pair<std::string, int>> groups;  // in the flat layout's order
  std::vector<std::string> primitives;
};
const std::vector<Expected>& ExpectedTable() {
  using G = std::vector<std::pair<std::string, int>>;
  const G walker = {{"joint", 17}, {"acc", 9}};
  const G curb = {{"joint", 17}, {"acc", 9}, {"curb", 2}};
  const G rot = {{"joint", 31}, {"acc", 15}, {"hand", 3}};
  const G norot = {{"joint", 24}, {"acc", 12}, {"hand", 3}};
  static const std::vector<Expected> kTable = {
      {"walker-forward", 26, 6, 1000, walker, {}},
      {"walker-backward", 26, 6, 1000, walker, {}},
      {"walker-balance", 26, 6, 1000, walker, {}},
      {"walker-jump", 28, 6, 1000, curb, {}},
      {"walker-crawl", 26, 6, 1000, walker, {}},
      {"walker-patrol",
       27,
       6,
       10000,
       {{"joint", 17}, {"acc", 9}, {"distance", 1}},
       {"walker-forward", "walker-backward", "walker-balance"}},
      {"walker-hurdle", 28, 6, 5000, curb, {"walker-forward", "walker-jump"}},
      {"walker-obstacle-course",
       28,
       6,
       5000,
       curb,
       {"walker-forward", "walker-jump", "walker-crawl"}},
      {"jaco-pick", 49, 9, 200, rot, {}},
      {"jaco-catch", 49, 9, 200, rot, {}},
      {"jaco-toss", 39, 9, 200, norot, {}},
      {"jaco-hit", 39, 9, 200, norot, {}},
      {"jaco-repetitive-pick", 49, 9, 1000, rot, {"jaco-pick"}},
      {"jaco-repetitive-catch", 49, 9, 1000, rot, {"jaco-catch"}},
      {"jaco-serve", 39, 9, 300, norot, {"jaco-toss", "jaco-hit"}},
  };
  return kTable;
}
const Expected& ExpectedFor(const std::string& name) {
  for (const Expected& e : ExpectedTable())
    if (e.name == name) return e;
  FAIL("no expectation row for task " << name);
  throw std::logic_error("unreachable");
}
int ActDim(const TaskEntry& entry) { return ExpectedFor(entry.name).act_dim; }
bool IsWalker(const TaskEntry& entry) { return entry.robot == "walker2d"; }

TEST_CASE("registry: every task's spec matches the reference and what the env reports") {
  // the table and the expectations list the same tasks, in the same order
  REQUIRE(TaskTable().size() == ExpectedTable().size());
  for (size_t i = 0; i < TaskTable().size(); ++i)
    CHECK(TaskTable()[i].name == ExpectedTable()[i].name);
  for (const TaskEntry& entry : TaskTable()) {
    CAPTURE(entry.name);
    const Expected& x = ExpectedFor(entry.name);
    const env::EnvSpec spec = entry.spec({});
    CHECK(spec.task == entry.name);
    CHECK(spec.version == entry.version);
    // the versions of docs/tasks.md and docs/tasks_jaco.md: a change is deliberate (checkpoints
    // are refused by version), here too
    CHECK(spec.version == (IsWalker(entry) ? 3 : 2));
    CHECK(spec.robot == entry.robot);
    CHECK(spec.obs_dim == x.obs_dim);
    CHECK(spec.act_dim == x.act_dim);
    CHECK(spec.act_low == -1.0);
    CHECK(spec.act_high == 1.0);
    CHECK(spec.dt == 0.008);
    CHECK(spec.max_episode_steps == x.limit);
    CHECK_NOTHROW(env::CheckGroupsTile(spec));
    REQUIRE(spec.obs_groups.size() == x.groups.size());
    int start = 0;
    for (size_t g = 0; g < x.groups.size(); ++g) {
      CHECK(spec.obs_groups[g].name == x.groups[g].first);
      CHECK(spec.obs_groups[g].start == start);
      CHECK(spec.obs_groups[g].size == x.groups[g].second);
      start += x.groups[g].second;
    }
    CHECK(spec.primitives == x.primitives);
    CHECK(entry.complex == !spec.primitives.empty());
    CHECK(entry.tags.at(0) == (entry.complex ? "complex" : "primitive"));
    for (const auto& p : spec.primitives) {
      CHECK_NOTHROW(FindTask(p));
      // a primitive reads its groups out of the complex task's observation (the last N of
      // each, tasks.md 1.9): every group it has is there, at least as large
      for (const env::ObsGroup& g : FindTask(p).spec({}).obs_groups) {
        CAPTURE(g.name);
        REQUIRE(spec.FindGroup(g.name));
        CHECK(spec.FindGroup(g.name)->size >= g.size);
      }
    }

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
  CHECK_THROWS_WITH_AS(MakeTask("jaco-serv"), doctest::Contains("(closest: jaco-serve"),
                       InputError);
  CHECK_THROWS_AS(MakeComplexTask("jaco-toss"), InputError);
  CHECK_NOTHROW(MakeComplexTask("jaco-serve"));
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
    if (IsWalker(entry)) {
      CHECK(o1[0] == 1.25);  // torso height of qpos0
      CHECK(o1.segment(1, 16).isZero(0.0));
    } else if (entry.name == "jaco-catch") {
      // the throw's one env step (zero action) comes before the first observation
      CHECK(o1.head(9).cwiseAbs().maxCoeff() < 0.01);
    } else {
      CHECK(o1.head(9).isZero(0.0));  // arm and fingers at qpos0
      CHECK(o1.segment(9, 3).allFinite());
    }
  }
}

TEST_CASE("registry: reward equals the in-order sum of its named terms, exactly") {
  for (const TaskEntry& entry : TaskTable()) {
    for (bool dense : {false, true}) {
      CAPTURE(entry.name);
      auto e = entry.make(Options("", dense));
      const auto names = testing::Sim(*e).RewardTermNames();
      // the replay CSV puts the terms among its own columns
      for (const auto& n : names)
        for (const char* column : {"step", "time", "reward", "success", "terminated", "truncated"})
          CHECK(n != column);
      e->Reset(5);
      Rng rng(3);
      for (int t = 0; t < 100; ++t) {
        Eigen::VectorXd a(ActDim(entry));
        for (int i = 0; i < a.size(); ++i) a[i] = rng.Uniform(-1.5, 1.5);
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
    const int nu = ActDim(entry);
    // walkers: no falls; the Jaco tasks do not end in 25 steps of zero torque
    std::string set = "max_episode_steps=25";
    if (IsWalker(entry)) set += ",min_height=-100";
    if (entry.name == "walker-obstacle-course") set += ",min_height_near_ceiling=-100";
    auto e = entry.make(Options(set));
    CHECK(e->spec().max_episode_steps == 25);
    e->Reset(1);
    env::StepResult r;
    for (int t = 0; t < 25; ++t) {
      r = e->Step(Eigen::VectorXd::Zero(nu));
      CHECK(r.truncated == (t == 24));
      CHECK_FALSE(r.terminated);
    }
    CHECK(e->elapsed_steps() == 25);
    // a primitive that survives the whole episode succeeds on its last step
    if (entry.name == "walker-forward" || entry.name == "walker-backward" ||
        entry.name == "walker-balance" || entry.name == "walker-crawl")
      CHECK(r.info.success);
    CHECK_THROWS_AS(e->Step(Eigen::VectorXd::Zero(nu)), LogicError);
    e->Reset(2);
    CHECK(e->elapsed_steps() == 0);
    CHECK_NOTHROW(e->Step(Eigen::VectorXd::Zero(nu)));
  }
}

TEST_CASE("registry: bad actions are InputErrors and change nothing") {
  for (const TaskEntry& entry : TaskTable()) {
    CAPTURE(entry.name);
    const int nu = ActDim(entry);
    auto e = entry.make({});
    e->Reset(4);
    e->Step(Eigen::VectorXd::Constant(nu, 0.1));
    const physics::SimState before = testing::Sim(*e).simulation().SaveState();
    const int steps = e->elapsed_steps();
    Eigen::VectorXd bad = Eigen::VectorXd::Zero(nu);
    bad[2] = std::nan("");
    CHECK_THROWS_WITH_AS(e->Step(bad), (entry.name + ": action[2] is nan").c_str(), InputError);
    bad[2] = -INFINITY;
    CHECK_THROWS_WITH_AS(e->Step(bad), (entry.name + ": action[2] is infinite").c_str(),
                         InputError);
    CHECK_THROWS_WITH_AS(e->Step(Eigen::VectorXd::Zero(nu - 1)),
                         (entry.name + ": action: expected " + std::to_string(nu) +
                          " values, got " + std::to_string(nu - 1))
                             .c_str(),
                         InputError);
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
    const env::StepResult r = e->Step(Eigen::VectorXd::Zero(ActDim(entry)));
    CHECK(r.info.physics_diverged);
    CHECK(r.terminated);
    CHECK_FALSE(r.info.success);
    CHECK(r.reward == 0.0);
    for (const auto& [name, value] : r.info.reward_terms) CHECK(value == 0.0);
    CHECK(r.obs.allFinite());
    CHECK_THROWS_AS(e->Step(Eigen::VectorXd::Zero(ActDim(entry))), LogicError);
    // a reset recovers
    e->Reset(1);
    CHECK_FALSE(e->Step(Eigen::VectorXd::Zero(ActDim(entry))).info.physics_diverged);
  }
}

}  // namespace
}  // namespace sb::tasks
