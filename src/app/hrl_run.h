#pragma once
// HRL run directories (`skillbridge train --method tp-*|no-tp`) and what it takes to run their
// episodes: the frozen primitives, one env with its primitives, the models and a controller. The
// evaluator (`skillbridge eval --run DIR`, cli/eval_hrl.h), the renderer and the training videos
// all load runs through here.
//
// A run directory holds
//   config.toml   kind = "hrl", task, skills (the skills directory the primitives come from),
//                 then every HrlConfig field (hrl/hrl_config.h Visit order)
//   latest.sbck, checkpoint_NNNNN.sbck   HrlTrainer checkpoints (hrl/hrl_checkpoint.cc)
//   progress.csv  one line per iteration (hrl/hrl_log.h)
//   videos/       iter_NNNNN.mp4 (train --video-every, app/training_video.h)
// The complex task always runs with its sparse reward (the paper's setting).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/rng.h"
#include "env/env.h"
#include "hrl/composite_rollout.h"
#include "hrl/hrl_config.h"
#include "hrl/hrl_trainer.h"
#include "rl/actor_critic.h"
#include "tasks/task_options.h"

namespace sb::app {

inline constexpr char kHrlKind[] = "hrl";

struct HrlRunConfig {
  std::string task;
  std::string skills_dir;
  hrl::HrlConfig hrl;
};
std::string FormatHrlRunConfig(const HrlRunConfig& config);
// Reads dir/config.toml (kind must be "hrl"); InputError naming file, line and key otherwise.
HrlRunConfig ReadHrlRunConfig(const std::string& dir);

// The frozen primitives of a complex task, loaded once from a skills directory
// (hrl/skill_library.h), with their initiation sets when asked for and present.
struct LoadedSkills {
  std::vector<env::EnvSpec> specs;  // the primitives' own env specs, in spec.primitives order
  std::vector<std::shared_ptr<const rl::ActorCritic>> policies;
  std::vector<Eigen::MatrixXd> initiation_sets;  // (obs_dim x N), N = 0 when there is none
  std::vector<std::string> notes;                // what was loaded from where, for the log
};
// Throws InputError naming the skill when one is missing or does not fit the complex task (its
// observation must be a prefix of the task's: same groups at the same offsets, algorithms.md 2.3).
LoadedSkills LoadSkillsFor(const env::EnvSpec& complex_spec, const std::string& skills_dir,
                           bool with_initiation_sets);
// One worker's env (sparse reward unless options say otherwise) and primitives.
hrl::CompositeWorkerParts MakeHrlWorkerParts(const std::string& task, const LoadedSkills& skills,
                                             const tasks::TaskOptions& options = {});

// Everything needed to run episodes of a trained HRL run (evaluation, rendering): the env and
// primitives, the models, the options, and a controller on them.
struct HrlEpisodeRig {
  hrl::CompositeWorkerParts parts;
  hrl::HrlModelSet models;
  hrl::CompositeOptions options;
  Rng rng;  // the controller's transition sampling
  std::unique_ptr<hrl::CompositeController> controller;
  std::string skills_dir;  // the library the primitives came from
  // Rebuilds the controller on parts, models and options (after a change of options).
  void MakeController();
};
// checkpoint empty = run_dir/latest.sbck. options: the env's (sparse reward by default).
// skills_dir empty = the run's own (config.toml `skills`); another library swaps primitives
// under the trained transition policies, e.g. a retrained skill (same observation and action
// sizes, or LoadHrlModels refuses it).
std::unique_ptr<HrlEpisodeRig> LoadHrlEpisodeRig(const std::string& run_dir,
                                                 const std::string& checkpoint, uint64_t seed,
                                                 const tasks::TaskOptions& options = {},
                                                 const std::string& skills_dir = {});
// The composite options a run's configuration implies (method, decision limit, when
// transitions run); deterministic_transitions stays false.
hrl::CompositeOptions CompositeOptionsOf(const hrl::HrlConfig& config);

}  // namespace sb::app
