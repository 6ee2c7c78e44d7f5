#pragma once
// Trained skills on disk: the run directory that `skillbridge train-skill` writes, and the
// skills library (robots/<robot>/skills/<task>/, the committed copies) that HRL training and
// `skillbridge eval/collect` load frozen primitives from.
//
// A skill directory holds
//   config.toml          the resolved run configuration (RunConfig below; written once, at start)
//   latest.sbck          the latest trainer checkpoint (rl/checkpoint.h); the policy, its
//                        observation normaliser and the task's spec are taken from it
//   progress.csv         (run directories) one line per iteration
//   initiation_set.sbis  (optional) the states `skillbridge collect` saved (hrl/initiation_set.h)
//
// config.toml is the TOML subset of env/config_parse.h, one `key = value` per line:
//   kind = "skill"          "skill" for train-skill runs; other kinds (HRL runs) name their own
//   task = "walker-forward" the registered task
//   reward = "sparse"       sparse | dense (complex tasks only; primitives are always dense)
//   task.<key> = <value>    task config overrides (TaskOptions::overrides), in order
//   start.<key> = <value>   (only when set) skill starts, hrl/skill_starts.h
//   <trainer key> = <value> every TrainerConfig field (trainer_config.h Visit), all listed
#include <optional>
#include <string>
#include <vector>

#include "env/config_parse.h"
#include "env/env.h"
#include "hrl/skill_starts.h"
#include "rl/actor_critic.h"
#include "rl/trainer_config.h"

namespace sb::hrl {

inline constexpr char kRunConfigFile[] = "config.toml";
inline constexpr char kLatestCheckpointFile[] = "latest.sbck";
inline constexpr char kInitiationSetFile[] = "initiation_set.sbis";
inline constexpr char kSkillKind[] = "skill";

struct RunConfig {
  std::string kind = kSkillKind;
  std::string task;
  std::string reward = "sparse";                    // sparse | dense
  std::vector<env::ConfigOverride> task_overrides;  // keys without the "task." prefix
  rl::TrainerConfig trainer;
  // the checkpoint a warm-started run took its first policy from (train-skill --init-from);
  // empty for a run from scratch. Recorded, not compared on resume.
  std::string init_from;
  // train-skill --init-logstd: every log sigma of the warm-started policy set to this value
  // (e.g. a narrower Gaussian than the one the checkpoint's training ended with); unset keeps
  // the checkpoint's. Recorded beside init_from, and like it not compared on resume.
  std::optional<double> init_logstd;
  // start.* keys (hrl/skill_starts.h): other skills act first in a share of the training's
  // resets. Compared on resume, since they change the training.
  SkillStarts start;
};

// A "task.KEY = value" item as the task override "KEY = value" (source and line kept); nullopt
// for any other key.
std::optional<env::ConfigOverride> TaskOverrideOf(const env::ConfigOverride& item);
// Task overrides as "key=value,key=value" (empty for none), in order.
std::string OverridesText(const std::vector<env::ConfigOverride>& overrides);
// The config.toml text (every field, trainer fields in Visit order, a comment header).
std::string FormatRunConfig(const RunConfig& config);
// Parses config.toml text from `source`. Unknown trainer keys, a missing task, or a missing or
// unknown kind are InputErrors naming source:line and key. Trainer fields not listed keep their
// defaults.
RunConfig ParseRunConfig(const std::string& source, const std::string& text);
// Reads dir/config.toml.
RunConfig ReadRunConfig(const std::string& dir);
// Only the `kind` of dir/config.toml (for dispatching a run directory to its evaluator):
// "skill", or what another trainer wrote. Throws InputError if the file or key is missing.
std::string ReadRunKind(const std::string& dir);

// Every key whose value differs between a and b, as "key: 'a' vs 'b'" (kind, task, reward, the
// task overrides as one key "task.*", then the trainer fields); empty when they agree.
std::vector<std::string> RunConfigDifferences(const RunConfig& a, const RunConfig& b);

// The default library of a robot: <repo>/robots/<robot>/skills.
std::string DefaultSkillsDir(const std::string& robot);
// skills_dir/<task>.
std::string SkillDir(const std::string& skills_dir, const std::string& task);

struct Skill {
  std::string dir;         // where it was loaded from
  std::string checkpoint;  // dir/latest.sbck
  RunConfig config;        // dir/config.toml
  rl::ActorCritic policy;  // networks, log-std and observation normaliser, frozen
};

// Loads the skill in `dir` for an env with `spec` (the primitive's own spec). Throws InputError
// naming the path when the directory, config.toml or latest.sbck is missing, when the config is
// for another task or kind, or when the checkpoint does not match spec (task, version,
// observation layout, network shapes; Trainer::LoadPolicy).
Skill LoadSkillFromDir(const std::string& dir, const env::EnvSpec& spec);
// LoadSkillFromDir(SkillDir(skills_dir, spec.task), spec); a missing skill's message lists the
// skills the library does hold.
Skill LoadSkill(const std::string& skills_dir, const env::EnvSpec& spec);
// The task names with a skill directory (one holding latest.sbck) in skills_dir, sorted.
std::vector<std::string> ListSkills(const std::string& skills_dir);

}  // namespace sb::hrl
