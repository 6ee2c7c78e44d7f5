#include "app/hrl_run.h"

#include <filesystem>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/paths.h"
#include "env/config_parse.h"
#include "hrl/initiation_set.h"
#include "hrl/skill_library.h"
#include "rl/config_text.h"
#include "tasks/registry.h"

namespace sb::app {

namespace fs = std::filesystem;

std::string FormatHrlRunConfig(const HrlRunConfig& config) {
  std::ostringstream out;
  out << "# skillbridge train: transition policies (hrl/hrl_config.h); resolved configuration\n"
      << "kind = \"" << kHrlKind << "\"\n"
      << "task = \"" << config.task << "\"\n"
      << "skills = \"" << ToStoredPath(config.skills_dir) << "\"\n";
  for (const auto& [key, value] : hrl::HrlConfigToStrings(config.hrl)) {
    const bool text = rl::IsTextField<hrl::HrlConfig>(key);
    out << key << " = " << (text ? "\"" + value + "\"" : value) << "\n";
  }
  return out.str();
}

HrlRunConfig ReadHrlRunConfig(const std::string& dir) {
  const std::string path = dir + "/" + hrl::kRunConfigFile;
  if (!fs::exists(path)) throw InputError(path + ": missing (is '" + dir + "' a run directory?)");
  HrlRunConfig config;
  bool kind = false;
  for (const env::ConfigOverride& item : env::ParseConfigText(ReadFile(path), path)) {
    const std::string where = env::OverrideLocation(item);
    if (item.key == "kind") {
      if (item.value != kHrlKind)
        throw InputError(where + ": key 'kind': value '" + item.value + "': expected 'hrl'");
      kind = true;
    } else if (item.key == "task") {
      config.task = item.value;
    } else if (item.key == "skills") {
      config.skills_dir = FromStoredPath(item.value);  // repository-relative when inside it
    } else {
      hrl::SetHrlConfigField(where, item.key, item.value, &config.hrl);
    }
  }
  if (!kind) throw InputError(path + ": key 'kind': missing");
  if (config.task.empty()) throw InputError(path + ": key 'task': missing");
  config.hrl.Validate();
  return config;
}

LoadedSkills LoadSkillsFor(const env::EnvSpec& complex_spec, const std::string& skills_dir,
                           bool with_initiation_sets) {
  LoadedSkills out;
  for (const std::string& name : complex_spec.primitives) {
    const env::EnvSpec spec = tasks::FindTask(name).spec(tasks::TaskOptions{});
    // the predictor reads the first obs_dim entries of the task's observation as this
    // primitive's observation, so its groups must sit at the same offsets
    if (const env::ObsGroup* g = complex_spec.GroupPlacedElsewhere(spec))
      throw InputError(name + ": observation group '" + g->name + "' [" + std::to_string(g->start) +
                       ", " + std::to_string(g->start + g->size) +
                       ") is not at the same place in '" + complex_spec.task + "'");
    hrl::Skill skill = hrl::LoadSkill(skills_dir, spec);
    out.notes.push_back(name + ": policy " + skill.checkpoint);
    out.policies.push_back(std::make_shared<const rl::ActorCritic>(std::move(skill.policy)));
    Eigen::MatrixXd states(spec.obs_dim, 0);
    const std::string set_path = skill.dir + "/" + hrl::kInitiationSetFile;
    if (with_initiation_sets) {
      if (fs::exists(set_path)) {
        const hrl::InitiationSet set = hrl::ReadInitiationSet(set_path, spec);
        states = set.StatesAsDouble();
        std::ostringstream note;
        note << name << ": initiation set " << set_path << " (" << set.num_states()
             << " states from " << set.episode_rows.size() << " of " << set.episodes_run
             << " episodes, portion [" << set.portion_start << ", " << set.portion_end << "))";
        out.notes.push_back(note.str());
      } else {
        out.notes.push_back(name + ": no initiation set (" + set_path +
                            " missing; `skillbridge collect` makes it); success batches then "
                            "come from online successes only");
      }
    }
    out.initiation_sets.push_back(std::move(states));
    out.specs.push_back(spec);
  }
  return out;
}

hrl::CompositeWorkerParts MakeHrlWorkerParts(const std::string& task, const LoadedSkills& skills,
                                             const tasks::TaskOptions& options) {
  hrl::CompositeWorkerParts parts;
  parts.env = tasks::MakeComplexTask(task, options);  // sparse reward by default
  for (size_t p = 0; p < skills.specs.size(); ++p)
    parts.primitives.push_back(std::make_unique<hrl::PolicyPrimitive>(
        skills.policies[p], skills.specs[p], parts.env->spec()));
  return parts;
}

hrl::CompositeOptions CompositeOptionsOf(const hrl::HrlConfig& config) {
  hrl::CompositeOptions options;
  options.method = config.Method();
  options.max_decisions = config.max_decisions;
  options.transition_at_start = config.transition_at_start;
  options.transition_between_same = config.transition_between_same;
  return options;
}

void HrlEpisodeRig::MakeController() {
  std::vector<hrl::Primitive*> prims;
  for (auto& p : parts.primitives) prims.push_back(p.get());
  controller = std::make_unique<hrl::CompositeController>(parts.env.get(), prims, models.models(),
                                                          options, &rng);
}

std::unique_ptr<HrlEpisodeRig> LoadHrlEpisodeRig(const std::string& run_dir,
                                                 const std::string& checkpoint, uint64_t seed,
                                                 const tasks::TaskOptions& options,
                                                 const std::string& skills_dir) {
  const HrlRunConfig config = ReadHrlRunConfig(run_dir);
  const std::string path =
      checkpoint.empty() ? run_dir + "/" + hrl::kLatestCheckpointFile : checkpoint;
  auto rig = std::make_unique<HrlEpisodeRig>();
  const env::EnvSpec spec = tasks::FindTask(config.task).spec(tasks::TaskOptions{});
  rig->skills_dir = skills_dir.empty() ? config.skills_dir : skills_dir;
  const LoadedSkills skills = LoadSkillsFor(spec, rig->skills_dir, false);
  rig->parts = MakeHrlWorkerParts(config.task, skills, options);
  rig->models = hrl::LoadHrlModels(path, rig->parts.env->spec(), skills.specs);
  rig->options = CompositeOptionsOf(rig->models.config);
  rig->rng = Rng(MixSeed(seed, 0));
  rig->MakeController();
  return rig;
}

}  // namespace sb::app
