#pragma once
// Tiny trained runs on real tasks for the rendering and training-video tests: untrained (or
// barely trained) networks saved the way `skillbridge train-skill` and `skillbridge train` save
// them, so the loaders, drivers and overlays run on the real file formats in well under a second.
#include <filesystem>
#include <string>

#include "app/hrl_run.h"
#include "common/atomic_file.h"
#include "hrl/hrl_trainer.h"
#include "hrl/skill_library.h"
#include "rl/trainer.h"
#include "support/small_run.h"
#include "tasks/registry.h"

namespace sb::testing {

inline rl::TrainerConfig TinyTrainerConfig() {
  rl::TrainerConfig c = SmallRun<rl::TrainerConfig>(
      {.seed = 3, .num_workers = 1, .steps_per_worker = 120, .max_iters = 4, .save_every = 2});
  c.network.hidden_size = 8;
  return c;
}

// A skill directory for `task` (config.toml + latest.sbck of an untrained policy) in skills_dir.
inline std::string WriteTinySkill(const std::string& skills_dir, const std::string& task) {
  const std::string dir = hrl::SkillDir(skills_dir, task);
  std::filesystem::create_directories(dir);
  hrl::RunConfig rc;
  rc.task = task;
  rc.trainer = TinyTrainerConfig();
  WriteFileAtomic(dir + "/" + hrl::kRunConfigFile, hrl::FormatRunConfig(rc));
  rl::Trainer trainer(rc.trainer, [&](int) { return tasks::MakeTask(task); });
  trainer.SaveCheckpoint(dir + "/" + hrl::kLatestCheckpointFile);
  return dir;
}

// Skills for every primitive of a complex task.
inline void WriteTinySkillsFor(const std::string& skills_dir, const std::string& complex_task) {
  for (const std::string& p : tasks::FindTask(complex_task).spec({}).primitives)
    WriteTinySkill(skills_dir, p);
}

inline hrl::HrlConfig TinyHrlConfig(const std::string& method) {
  hrl::HrlConfig c = SmallRun<hrl::HrlConfig>(
      {.seed = 4, .num_workers = 1, .steps_per_worker = 60, .max_iters = 3});
  c.method = method;
  c.buffer_capacity = 2000;
  c.proximity.steps = 5;
  c.transition_at_start = true;  // the first meta-step is a transition: overlays see one at once
  c.transition.network.hidden_size = 8;
  return c;
}

// An HRL run directory (config.toml + latest.sbck of untrained transition policies and
// predictors) of `method` on complex_task over the skills in skills_dir.
inline void WriteTinyHrlRun(const std::string& run_dir, const std::string& complex_task,
                            const std::string& skills_dir, const std::string& method) {
  std::filesystem::create_directories(run_dir);
  app::HrlRunConfig config{
      .task = complex_task, .skills_dir = skills_dir, .hrl = TinyHrlConfig(method)};
  const env::EnvSpec spec = tasks::FindTask(complex_task).spec({});
  const app::LoadedSkills skills = app::LoadSkillsFor(spec, skills_dir, false);
  hrl::HrlTrainer trainer(
      config.hrl, [&](int) { return app::MakeHrlWorkerParts(complex_task, skills); },
      std::vector<Eigen::MatrixXd>{});
  WriteFileAtomic(run_dir + "/" + hrl::kRunConfigFile, app::FormatHrlRunConfig(config));
  trainer.SaveCheckpoint(run_dir + "/" + hrl::kLatestCheckpointFile);
}

}  // namespace sb::testing
