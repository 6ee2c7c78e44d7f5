#pragma once
// The scripted demonstration controllers `skillbridge bc` clones, by name, each with the tasks
// it drives. Header-only so the tests can use the same wiring as the command.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cli/catch_teachers.h"
#include "cli/policy_teacher.h"
#include "common/error.h"
#include "env/env.h"
#include "rl/demonstrations.h"
#include "tasks/jaco_kinematics.h"
#include "tasks/jaco_scripted_catch.h"
#include "tasks/jaco_scripted_hit.h"
#include "tasks/jaco_scripted_pick.h"
#include "tasks/jaco_scripted_toss.h"
#include "tasks/jaco_stateless_catch.h"
#include "tasks/jaco_stateless_hit.h"
#include "tasks/jaco_stateless_pick.h"
#include "tasks/jaco_stateless_toss.h"
#include "tasks/task.h"

namespace sb::cli {

struct DemoControllerInfo {
  std::string name;
  std::vector<std::string> tasks;  // the tasks it is written for; empty: every primitive
};

inline std::vector<DemoControllerInfo> DemoControllers() {
  return {
      {"scripted-pick", {"jaco-pick"}},   {"stateless-pick", {"jaco-pick"}},
      {"scripted-catch", {"jaco-catch"}}, {"stateless-catch", {"jaco-catch"}},
      {"scripted-toss", {"jaco-toss"}},   {"stateless-toss", {"jaco-toss"}},
      {"stateless-hit", {"jaco-hit"}},    {"scripted-hit", {"jaco-hit"}},
      {"catch-experts", {"jaco-catch"}},  {"policy", {}},
  };
}

// A scripted controller built on its own kinematics of `model`, shared by the returned
// functions; kResets: whether it is told of each episode's first observation.
template <class Controller, bool kResets>
rl::DemoController OnOwnKinematics(const std::string& name, const physics::RobotModel& model) {
  struct State {
    explicit State(const physics::RobotModel& m) : kin(m), controller(kin) {}
    tasks::JacoKinematics kin;
    Controller controller;  // holds a pointer to kin: State is never moved
  };
  auto state = std::make_shared<State>(model);
  std::function<void(const Eigen::VectorXd&)> reset = [](const Eigen::VectorXd&) {};
  if constexpr (kResets)
    reset = [state](const Eigen::VectorXd& obs) { state->controller.Reset(obs); };
  return {name, reset, [state](const Eigen::VectorXd& obs) { return state->controller.Act(obs); }};
}

// The controller `name` for an env of `task` (which must outlive it); `teachers`: the policy
// checkpoints of catch-experts and policy, which only they take. InputError for an unknown name, a
// task the controller does not drive, or teachers given to a scripted controller.
inline rl::DemoController MakeDemoController(const std::string& name, const std::string& task,
                                             env::Env& env,
                                             const std::vector<std::string>& teachers = {}) {
  const DemoControllerInfo* info = nullptr;
  const std::vector<DemoControllerInfo> all = DemoControllers();
  std::string names;
  for (const auto& c : all) {
    names += (names.empty() ? "" : ", ") + c.name;
    if (c.name == name) info = &c;
  }
  if (info == nullptr)
    throw InputError("--demo: value '" + name +
                     "': no such demonstration controller (known: " + names + ")");
  bool drives = info->tasks.empty();
  std::string tasks;
  for (const auto& t : info->tasks) {
    drives |= t == task;
    tasks += (tasks.empty() ? "" : ", ") + t;
  }
  if (!drives)
    throw InputError("--demo: value '" + name + "': no demonstration controller for task '" + task +
                     "' (" + name + " drives: " + tasks + ")");
  if (name == "catch-experts") return CatchExperts(teachers, env);
  if (name == "policy") return PolicyTeacher(teachers, env);
  if (!teachers.empty())
    throw InputError("--teachers: --demo " + name + " is scripted and takes no checkpoints");
  const auto* sim = dynamic_cast<const tasks::SimulatedTask*>(&env);
  SB_CHECK(sim != nullptr, task << " is not a simulated task");
  const physics::RobotModel& model = sim->simulation().robot();
  // a function of the observation: reset has nothing to do
  if (name == "stateless-pick") return OnOwnKinematics<tasks::StatelessPick, false>(name, model);
  if (name == "stateless-toss") return OnOwnKinematics<tasks::StatelessToss, false>(name, model);
  if (name == "stateless-hit") return OnOwnKinematics<tasks::StatelessHit, false>(name, model);
  if (name == "stateless-catch") return OnOwnKinematics<tasks::StatelessCatch, false>(name, model);
  // a plan made at reset from the first observation (the throw's flight)
  if (name == "scripted-catch") return OnOwnKinematics<tasks::ScriptedCatch, true>(name, model);
  if (name == "scripted-toss") return OnOwnKinematics<tasks::ScriptedToss, true>(name, model);
  if (name == "scripted-hit") return OnOwnKinematics<tasks::ScriptedHit, true>(name, model);
  // scripted-pick: IK + joint PD on the env's own robot model, with a phase clock
  return OnOwnKinematics<tasks::ScriptedPick, true>(name, model);
}

}  // namespace sb::cli
