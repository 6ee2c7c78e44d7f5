#include "tasks/registry.h"

#include "common/error.h"
#include "env/closest_names.h"
#include "tasks/jaco_catch.h"
#include "tasks/jaco_pick.h"
#include "tasks/jaco_serve.h"
#include "tasks/jaco_toss.h"
#include "tasks/walker_balance.h"
#include "tasks/walker_crawl.h"
#include "tasks/walker_forward.h"
#include "tasks/walker_hurdle.h"
#include "tasks/walker_jump.h"
#include "tasks/walker_obstacle_course.h"
#include "tasks/walker_patrol.h"

namespace sb::tasks {

namespace {

template <std::unique_ptr<env::ComplexEnv> (*Make)(const TaskOptions&)>
std::unique_ptr<env::Env> AsEnv(const TaskOptions& options) {
  return Make(options);
}

}  // namespace

const std::vector<TaskEntry>& TaskTable() {
  // name, version, robot, tags, spec, factory, complex
  static const std::vector<TaskEntry> kTable = {
      {"walker-forward",
       3,
       "walker2d",
       {"primitive", "walker"},
       WalkerForwardSpec,
       MakeWalkerForward,
       false},
      {"walker-backward",
       3,
       "walker2d",
       {"primitive", "walker"},
       WalkerBackwardSpec,
       MakeWalkerBackward,
       false},
      {"walker-balance",
       3,
       "walker2d",
       {"primitive", "walker"},
       WalkerBalanceSpec,
       MakeWalkerBalance,
       false},
      {"walker-jump",
       3,
       "walker2d",
       {"primitive", "walker"},
       WalkerJumpSpec,
       MakeWalkerJump,
       false},
      {"walker-crawl",
       3,
       "walker2d",
       {"primitive", "walker"},
       WalkerCrawlSpec,
       MakeWalkerCrawl,
       false},
      {"walker-patrol",
       3,
       "walker2d",
       {"complex", "walker"},
       WalkerPatrolSpec,
       AsEnv<MakeWalkerPatrol>,
       true},
      {"walker-hurdle",
       3,
       "walker2d",
       {"complex", "walker"},
       WalkerHurdleSpec,
       AsEnv<MakeWalkerHurdle>,
       true},
      {"walker-obstacle-course",
       3,
       "walker2d",
       {"complex", "walker"},
       WalkerObstacleCourseSpec,
       AsEnv<MakeWalkerObstacleCourse>,
       true},
      {"jaco-pick", 2, "jaco", {"primitive", "jaco"}, JacoPickSpec, MakeJacoPick, false},
      {"jaco-catch", 2, "jaco", {"primitive", "jaco"}, JacoCatchSpec, MakeJacoCatch, false},
      {"jaco-toss", 2, "jaco", {"primitive", "jaco"}, JacoTossSpec, MakeJacoToss, false},
      {"jaco-hit", 2, "jaco", {"primitive", "jaco"}, JacoHitSpec, MakeJacoHit, false},
      {"jaco-repetitive-pick",
       2,
       "jaco",
       {"complex", "jaco"},
       JacoKeepPickSpec,
       AsEnv<MakeJacoKeepPick>,
       true},
      {"jaco-repetitive-catch",
       2,
       "jaco",
       {"complex", "jaco"},
       JacoKeepCatchSpec,
       AsEnv<MakeJacoKeepCatch>,
       true},
      {"jaco-serve", 2, "jaco", {"complex", "jaco"}, JacoServeSpec, AsEnv<MakeJacoServe>, true},
  };
  return kTable;
}

std::vector<std::string> TaskNames() {
  std::vector<std::string> names;
  for (const auto& e : TaskTable()) names.push_back(e.name);
  return names;
}

const TaskEntry& FindTask(const std::string& name) {
  for (const auto& e : TaskTable())
    if (e.name == name) return e;
  throw InputError("unknown task '" + name +
                   "' (closest: " + env::JoinNames(env::ClosestNames(name, TaskNames())) +
                   "; run `skillbridge tasks` for the list)");
}

std::unique_ptr<env::Env> MakeTask(const std::string& name, const TaskOptions& options) {
  return FindTask(name).make(options);
}

std::unique_ptr<env::ComplexEnv> MakeComplexTask(const std::string& name,
                                                 const TaskOptions& options) {
  const TaskEntry& e = FindTask(name);
  if (!e.complex) throw InputError("task '" + name + "' is a primitive, not a complex task");
  std::unique_ptr<env::Env> env = e.make(options);
  return std::unique_ptr<env::ComplexEnv>(static_cast<env::ComplexEnv*>(env.release()));
}

}  // namespace sb::tasks
