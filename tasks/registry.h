#pragma once
// The task registry: an explicit table, one row per task (no static self-registration).
#include <memory>
#include <string>
#include <vector>

#include "env/env.h"
#include "tasks/task.h"

namespace sb::tasks {

struct TaskEntry {
  std::string name;                          // "walker-hurdle"
  int version = 1;                           // equals the spec's version
  std::string robot;                         // "walker2d"
  std::vector<std::string> tags;             // "primitive" | "complex", then "walker" | "jaco"
  env::EnvSpec (*spec)(const TaskOptions&);  // spec-first: no physics built
  std::unique_ptr<env::Env> (*make)(const TaskOptions&);
  bool complex = false;  // make() returns an env::ComplexEnv
};

// Every task, in the order `skillbridge tasks` prints them.
const std::vector<TaskEntry>& TaskTable();
std::vector<std::string> TaskNames();

// Throws InputError "unknown task 'x' (closest: a, b, c)" for a name not in the table.
const TaskEntry& FindTask(const std::string& name);
std::unique_ptr<env::Env> MakeTask(const std::string& name, const TaskOptions& options = {});
// Throws InputError if the task is a primitive.
std::unique_ptr<env::ComplexEnv> MakeComplexTask(const std::string& name,
                                                 const TaskOptions& options = {});

}  // namespace sb::tasks
