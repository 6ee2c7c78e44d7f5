#pragma once
// HRL run directories (`skillbridge train --method tp-*|no-tp`) and their evaluation, which
// `skillbridge eval --run DIR` reaches through its dispatch point for kind "hrl".
//
// A run directory holds
//   config.toml   kind = "hrl", task, skills (the skills directory the primitives come from),
//                 then every HrlConfig field (rl/hrl_config.h Visit order)
//   latest.sbck, checkpoint_NNNNN.sbck   HrlTrainer checkpoints (rl/hrl_checkpoint.cc)
//   progress.csv  one line per iteration (rl/hrl_log.h)
// The complex task always runs with its sparse reward (the paper's setting).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/rng.h"
#include "env/env.h"
#include "rl/actor_critic.h"
#include "rl/composite_rollout.h"
#include "rl/hrl_config.h"
#include "rl/hrl_trainer.h"

namespace sb::cli {

inline constexpr char kHrlKind[] = "hrl";

struct HrlRunConfig {
  std::string task;
  std::string skills_dir;
  rl::HrlConfig hrl;
};
std::string FormatHrlRunConfig(const HrlRunConfig& config);
// Reads dir/config.toml (kind must be "hrl"); InputError naming file, line and key otherwise.
HrlRunConfig ReadHrlRunConfig(const std::string& dir);

// The frozen primitives of a complex task, loaded once from a skills directory
// (rl/skill_library.h), with their initiation sets when asked for and present.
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
// One worker's env (sparse reward) and primitives.
rl::CompositeWorkerParts MakeHrlWorkerParts(const std::string& task, const LoadedSkills& skills);

// Everything needed to run episodes of a trained HRL run (evaluation, rendering): the env and
// primitives, the models, the options, and a controller on them.
struct HrlEpisodeRig {
  rl::CompositeWorkerParts parts;
  rl::HrlModelSet models;
  rl::CompositeOptions options;
  Rng rng;  // the controller's transition sampling
  std::unique_ptr<rl::CompositeController> controller;
};
// checkpoint empty = run_dir/latest.sbck.
std::unique_ptr<HrlEpisodeRig> LoadHrlEpisodeRig(const std::string& run_dir,
                                                 const std::string& checkpoint, uint64_t seed);

struct HrlEvalArgs {
  std::string run_dir;
  std::string checkpoint;  // empty = run_dir/latest.sbck
  int episodes = 50;
  uint64_t seed = 1;
  bool json = false;
  bool deterministic = false;  // transitions take the mean action and the argmax termination
};
// Prints the success count's mean and std over the episodes (the paper's table entries) and per
// primitive the transitions' count, success rate, length and final proximity; --json: one object.
void EvaluateHrlRun(const HrlEvalArgs& args);

}  // namespace sb::cli
