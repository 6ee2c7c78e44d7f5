#pragma once
// The form in which every task header declares its task: one factory, the task's spec (built
// without the physics) and the task itself, which the registry's table lists (tasks/registry.cc).
#include <memory>
#include <type_traits>

#include "env/env.h"
#include "tasks/task.h"

namespace sb::tasks {

template <class Env>  // env::Env for a primitive, env::ComplexEnv for a complex task
struct TaskFactory {
  env::EnvSpec (*spec)(const TaskOptions&);
  std::unique_ptr<Env> (*make)(const TaskOptions&);
  std::unique_ptr<env::Env> (*make_env)(const TaskOptions&);  // make, as the registry's env::Env
};
using PrimitiveFactory = TaskFactory<env::Env>;
using ComplexFactory = TaskFactory<env::ComplexEnv>;

// The factory of `Task` (constructed from its TaskOptions) with the spec function `spec`; a
// constant expression, so the factories need no initialisation order.
template <class Task>
constexpr auto FactoryOf(env::EnvSpec (*spec)(const TaskOptions&)) {
  using Env =
      std::conditional_t<std::is_base_of_v<env::ComplexEnv, Task>, env::ComplexEnv, env::Env>;
  return TaskFactory<Env>{spec,
                          [](const TaskOptions& options) -> std::unique_ptr<Env> {
                            return std::make_unique<Task>(options);
                          },
                          [](const TaskOptions& options) -> std::unique_ptr<env::Env> {
                            return std::make_unique<Task>(options);
                          }};
}

}  // namespace sb::tasks
