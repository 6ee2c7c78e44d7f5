#pragma once
// A task's Config from its TaskOptions: the defaults with the overrides applied.
#include "env/config.h"
#include "tasks/task.h"

namespace sb::tasks {

// Config's defaults with options.overrides applied (an unknown key is an InputError); a task
// checks what its own fields must satisfy afterwards.
template <class Config>
Config ConfigFrom(const TaskOptions& options) {
  Config c;
  env::ApplyOverrides(options.overrides, &c);
  return c;
}

}  // namespace sb::tasks
