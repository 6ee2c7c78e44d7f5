#pragma once
// A task's Config from its TaskOptions (the defaults with the overrides applied), and the task
// base that keeps it.
#include <utility>
#include <vector>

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

// A task on its robot's base (WalkerTask<...>, JacoTask<...>) with its resolved Config: config_
// for the task to read, and SimulatedTask::DescribeConfig from it. The base's constructor
// arguments follow the config.
template <class Base, class Config>
class ConfiguredTask : public Base {
 public:
  std::vector<env::ConfigField> DescribeConfig() const override {
    return env::DescribeConfig(config_);
  }

 protected:
  template <class... BaseArgs>
  explicit ConfiguredTask(Config config, BaseArgs&&... base_args)
      : Base(std::forward<BaseArgs>(base_args)...), config_(std::move(config)) {}

  Config config_;
};

}  // namespace sb::tasks
