#pragma once
// The evaluation of HRL run directories (`skillbridge train --method tp-*|no-tp`), which
// `skillbridge eval --run DIR` reaches through its dispatch point for kind "hrl". The run
// directory and its loading (config.toml, skills, models, controller) are app/hrl_run.h.
#include <cstdint>
#include <string>

#include "app/hrl_run.h"

namespace sb::cli {

using app::FormatHrlRunConfig;
using app::HrlEpisodeRig;
using app::HrlRunConfig;
using app::kHrlKind;
using app::LoadedSkills;
using app::LoadHrlEpisodeRig;
using app::LoadSkillsFor;
using app::MakeHrlWorkerParts;
using app::ReadHrlRunConfig;

struct HrlEvalArgs {
  std::string run_dir;
  std::string checkpoint;  // empty = run_dir/latest.sbck
  int episodes = 50;
  uint64_t seed = 1;
  bool json = false;
  bool deterministic = false;  // transitions take the mean action and the argmax termination
  std::string skills_dir;      // empty = the run's own skill library
};
// Prints the success count's mean and std over the episodes (the paper's table entries) and per
// primitive the transitions' count, success rate, length and final proximity; --json: one object.
void EvaluateHrlRun(const HrlEvalArgs& args);

}  // namespace sb::cli
