#include "tasks/registry.h"

#include <initializer_list>
#include <type_traits>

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

// The rows of `factories`' tasks, tagged "primitive" or "complex" and `family`; each row's name,
// version and robot are its spec's.
template <class Env>
void AddRows(const char* family, std::initializer_list<const TaskFactory<Env>*> factories,
             std::vector<TaskEntry>* table) {
  constexpr bool kComplex = std::is_same_v<Env, env::ComplexEnv>;
  for (const TaskFactory<Env>* f : factories) {
    const env::EnvSpec spec = f->spec({});
    table->push_back({spec.task,
                      spec.version,
                      spec.robot,
                      {kComplex ? "complex" : "primitive", family},
                      f->spec,
                      f->make_env,
                      kComplex});
  }
}

}  // namespace

const std::vector<TaskEntry>& TaskTable() {
  static const std::vector<TaskEntry> kTable = [] {
    std::vector<TaskEntry> t;
    AddRows("walker",
            {&kWalkerForwardTask, &kWalkerBackwardTask, &kWalkerBalanceTask, &kWalkerJumpTask,
             &kWalkerCrawlTask},
            &t);
    AddRows("walker", {&kWalkerPatrolTask, &kWalkerHurdleTask, &kWalkerObstacleCourseTask}, &t);
    AddRows("jaco", {&kJacoPickTask, &kJacoCatchTask, &kJacoTossTask, &kJacoHitTask}, &t);
    AddRows("jaco", {&kJacoKeepPickTask, &kJacoKeepCatchTask, &kJacoServeTask}, &t);
    return t;
  }();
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
