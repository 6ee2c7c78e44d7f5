#include "hrl/skill_library.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/paths.h"
#include "rl/config_text.h"
#include "rl/trainer.h"

namespace sb::hrl {

namespace {

namespace fs = std::filesystem;

constexpr char kTaskPrefix[] = "task.";

std::string Quote(const std::string& s) { return "\"" + s + "\""; }

}  // namespace

std::optional<env::ConfigOverride> TaskOverrideOf(const env::ConfigOverride& item) {
  if (item.key.rfind(kTaskPrefix, 0) != 0) return std::nullopt;
  env::ConfigOverride o = item;
  o.key = item.key.substr(sizeof(kTaskPrefix) - 1);
  return o;
}

std::string OverridesText(const std::vector<env::ConfigOverride>& overrides) {
  std::string out;
  for (const auto& o : overrides) out += (out.empty() ? "" : ",") + o.key + "=" + o.value;
  return out;
}

std::string FormatRunConfig(const RunConfig& config) {
  std::ostringstream out;
  out << "# skillbridge run configuration (written by the trainer; src/hrl/skill_library.h)\n";
  out << "kind = " << Quote(config.kind) << "\n";
  out << "task = " << Quote(config.task) << "\n";
  out << "reward = " << Quote(config.reward) << "\n";
  for (const auto& o : config.task_overrides)
    out << kTaskPrefix << o.key << " = " << Quote(o.value) << "\n";
  if (!config.init_from.empty()) out << "init_from = " << Quote(config.init_from) << "\n";
  if (config.init_logstd)
    out << "init_logstd = " << rl::ConfigValueToText(*config.init_logstd) << "\n";
  out << FormatSkillStarts(config.start);
  for (const auto& [key, value] : rl::ConfigToStrings(config.trainer))
    out << key << " = " << (rl::IsTextField<rl::TrainerConfig>(key) ? Quote(value) : value) << "\n";
  return out.str();
}

RunConfig ParseRunConfig(const std::string& source, const std::string& text) {
  RunConfig config;
  config.kind.clear();
  for (const env::ConfigOverride& item : env::ParseConfigText(text, source)) {
    const std::string where = env::OverrideLocation(item);
    if (item.key == "kind") {
      config.kind = item.value;
    } else if (item.key == "task") {
      config.task = item.value;
    } else if (item.key == "reward") {
      if (item.value != "sparse" && item.value != "dense")
        throw InputError(where + ": key 'reward': value '" + item.value +
                         "': expected 'sparse' or 'dense'");
      config.reward = item.value;
    } else if (item.key == "init_from") {
      config.init_from = item.value;
    } else if (item.key == "init_logstd") {
      double value = 0.0;
      if (!rl::ConfigValueFromText(item.value, &value) || !std::isfinite(value))
        throw InputError(where + ": key 'init_logstd': value '" + item.value +
                         "': expected a finite number");
      config.init_logstd = value;
    } else if (auto task_item = TaskOverrideOf(item)) {
      config.task_overrides.push_back(*task_item);
    } else if (!ApplySkillStartItem(item, &config.start)) {
      rl::SetConfigField(where, item.key, item.value, &config.trainer);
    }
  }
  CheckSkillStarts(source, config.start);
  if (config.kind.empty()) throw InputError(source + ": key 'kind': missing");
  if (config.kind != kSkillKind)
    throw InputError(source + ": key 'kind': value '" + config.kind + "': expected '" + kSkillKind +
                     "' (a run of another trainer)");
  if (config.task.empty()) throw InputError(source + ": key 'task': missing");
  if (config.init_logstd && config.init_from.empty())
    throw InputError(source +
                     ": key 'init_logstd': set, but no init_from (it acts on a warm start)");
  return config;
}

RunConfig ReadRunConfig(const std::string& dir) {
  const std::string path = dir + "/" + kRunConfigFile;
  if (!fs::exists(path))
    throw InputError(path + ": missing (is '" + dir + "' a train-skill run or a skill directory?)");
  return ParseRunConfig(path, ReadFile(path));
}

std::string ReadRunKind(const std::string& dir) {
  const std::string path = dir + "/" + kRunConfigFile;
  if (!fs::exists(path)) throw InputError(path + ": missing (is '" + dir + "' a run directory?)");
  for (const env::ConfigOverride& item : env::ParseConfigText(ReadFile(path), path))
    if (item.key == "kind") return item.value;
  throw InputError(path + ": key 'kind': missing");
}

std::vector<std::string> RunConfigDifferences(const RunConfig& a, const RunConfig& b) {
  std::vector<std::string> out;
  const auto compare = [&](const std::string& key, const std::string& x, const std::string& y) {
    if (x != y) out.push_back(key + ": '" + x + "' vs '" + y + "'");
  };
  compare("kind", a.kind, b.kind);
  compare("task", a.task, b.task);
  compare("reward", a.reward, b.reward);
  compare("task.*", OverridesText(a.task_overrides), OverridesText(b.task_overrides));
  compare("start.*", FormatSkillStarts(a.start), FormatSkillStarts(b.start));
  const auto fa = rl::ConfigToStrings(a.trainer), fb = rl::ConfigToStrings(b.trainer);
  SB_CHECK(fa.size() == fb.size(), "config field lists differ in length");
  // update_threads changes the speed, never the numbers
  for (size_t i = 0; i < fa.size(); ++i)
    if (fa[i].first != "update_threads") compare(fa[i].first, fa[i].second, fb[i].second);
  return out;
}

std::string DefaultSkillsDir(const std::string& robot) {
  return RepoPath("robots/" + robot + "/skills");
}

std::string SkillDir(const std::string& skills_dir, const std::string& task) {
  return skills_dir + "/" + task;
}

std::vector<std::string> ListSkills(const std::string& skills_dir) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(skills_dir, ec)) return out;
  for (const auto& entry : fs::directory_iterator(skills_dir, ec))
    if (entry.is_directory() && fs::exists(entry.path() / kLatestCheckpointFile))
      out.push_back(entry.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

Skill LoadSkillFromDir(const std::string& dir, const env::EnvSpec& spec) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir + ": skill directory does not exist");
  Skill skill;
  skill.dir = dir;
  skill.checkpoint = dir + "/" + kLatestCheckpointFile;
  skill.config = ReadRunConfig(dir);
  if (skill.config.task != spec.task)
    throw InputError(dir + "/" + kRunConfigFile + ": key 'task': value '" + skill.config.task +
                     "': expected '" + spec.task + "'");
  if (!fs::exists(skill.checkpoint))
    throw InputError(skill.checkpoint + ": missing (the run has not written a checkpoint yet)");
  skill.policy = rl::Trainer::LoadPolicy(skill.checkpoint, spec);
  return skill;
}

Skill LoadSkill(const std::string& skills_dir, const env::EnvSpec& spec) {
  const std::string dir = SkillDir(skills_dir, spec.task);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    std::string have;
    for (const auto& s : ListSkills(skills_dir)) have += (have.empty() ? "" : ", ") + s;
    throw InputError(dir + ": no skill for task '" + spec.task + "' in '" + skills_dir +
                     "' (it holds: " + (have.empty() ? "none" : have) + ")");
  }
  return LoadSkillFromDir(dir, spec);
}

}  // namespace sb::hrl
