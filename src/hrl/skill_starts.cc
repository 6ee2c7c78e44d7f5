#include "hrl/skill_starts.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/error.h"
#include "common/rng.h"
#include "rl/config_text.h"

namespace sb::hrl {

namespace {

constexpr char kPrefix[] = "start.";
constexpr char kSkillSeparator = '+';
// the draws' own stream of the reset seed, apart from the task's (any fixed value would do)
constexpr uint64_t kStartStream = 0x536b696c6c5374ULL;

std::vector<std::string> SplitSkills(const std::string& text) {
  std::vector<std::string> out;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, kSkillSeparator)) out.push_back(part);
  if (!text.empty() && text.back() == kSkillSeparator) out.push_back("");
  return out;
}

template <class T>
T ParseValue(const env::ConfigOverride& item, const char* what) {
  T value{};
  if (!rl::ConfigValueFromText(item.value, &value))
    throw InputError(env::OverrideLocation(item) + ": key '" + item.key + "': value '" +
                     item.value + "': expected " + what);
  return value;
}

}  // namespace

bool ApplySkillStartItem(const env::ConfigOverride& item, SkillStarts* starts) {
  if (item.key.rfind(kPrefix, 0) != 0) return false;
  const std::string key = item.key.substr(sizeof(kPrefix) - 1);
  if (key == "skills") {
    starts->skills = item.value.empty() ? std::vector<std::string>{} : SplitSkills(item.value);
    for (const std::string& s : starts->skills)
      if (s.empty())
        throw InputError(env::OverrideLocation(item) + ": key 'start.skills': value '" +
                         item.value + "': an empty skill name ('+' separates them)");
  } else if (key == "prob") {
    starts->prob = ParseValue<double>(item, "a number");
  } else if (key == "min_steps") {
    starts->min_steps = ParseValue<int>(item, "an integer");
  } else if (key == "max_steps") {
    starts->max_steps = ParseValue<int>(item, "an integer");
  } else {
    throw InputError(env::OverrideLocation(item) + ": key '" + item.key +
                     "': unknown (the skill-start keys: start.skills, start.prob, "
                     "start.min_steps, start.max_steps)");
  }
  return true;
}

void CheckSkillStarts(const std::string& source, const SkillStarts& s) {
  const auto fail = [&](const std::string& key, const std::string& problem) {
    throw InputError(source + ": key 'start." + key + "': " + problem);
  };
  if (!(s.prob >= 0.0 && s.prob <= 1.0))
    fail("prob", "value " + rl::ConfigValueToText(s.prob) + ": must be in [0, 1]");
  if (s.min_steps < 1) fail("min_steps", "value " + std::to_string(s.min_steps) + ": at least 1");
  if (s.max_steps < s.min_steps)
    fail("max_steps", "value " + std::to_string(s.max_steps) + ": below start.min_steps " +
                          std::to_string(s.min_steps));
  if (s.prob > 0.0 && s.skills.empty()) fail("skills", "missing, but start.prob is set");
  for (size_t i = 0; i < s.skills.size(); ++i)
    if (std::find(s.skills.begin(), s.skills.begin() + i, s.skills[i]) != s.skills.begin() + i)
      fail("skills", "'" + s.skills[i] + "' listed twice");
}

std::string FormatSkillStarts(const SkillStarts& s) {
  if (s.skills.empty()) return "";
  std::string names;
  for (const std::string& n : s.skills) names += (names.empty() ? "" : "+") + n;
  std::ostringstream out;
  out << kPrefix << "skills = \"" << names << "\"\n"
      << kPrefix << "prob = " << rl::ConfigValueToText(s.prob) << "\n"
      << kPrefix << "min_steps = " << s.min_steps << "\n"
      << kPrefix << "max_steps = " << s.max_steps << "\n";
  return out.str();
}

SkillStartEnv::SkillStartEnv(std::unique_ptr<env::Env> inner,
                             std::vector<std::shared_ptr<const rl::ActorCritic>> starters,
                             const SkillStarts& starts)
    : inner_(std::move(inner)), starters_(std::move(starters)), starts_(starts) {
  SB_CHECK(inner_ != nullptr, "skill starts: no env");
  CheckSkillStarts("skill starts", starts_);
  SB_CHECK(starters_.size() == starts_.skills.size(),
           "skill starts: " << starters_.size() << " policies for " << starts_.skills.size()
                            << " skills");
  const env::EnvSpec& spec = inner_->spec();
  for (size_t i = 0; i < starters_.size(); ++i)
    if (starters_[i]->obs_dim() > spec.obs_dim || starters_[i]->act_dim() != spec.act_dim)
      throw InputError("start.skills: '" + starts_.skills[i] + "' reads " +
                       std::to_string(starters_[i]->obs_dim()) + " observations and writes " +
                       std::to_string(starters_[i]->act_dim()) + " actions; " + spec.task +
                       " has " + std::to_string(spec.obs_dim) + " and " +
                       std::to_string(spec.act_dim) +
                       " (a skill may read the head of the observation, not more)");
  action_.resize(spec.act_dim);
}

Eigen::VectorXd SkillStartEnv::Reset(uint64_t seed) {
  last_skill_ = -1;
  last_steps_ = 0;
  Eigen::VectorXd obs = inner_->Reset(seed);
  Rng rng(MixSeed(seed, kStartStream));
  if (!(rng.Uniform() < starts_.prob)) return obs;  // the task's own reset, bit for bit
  const int span = starts_.max_steps - starts_.min_steps + 1;
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    if (attempt > 0) obs = inner_->Reset(MixSeed(seed, kStartStream + attempt));
    const int skill = static_cast<int>(rng.UniformInt(starters_.size()));
    const int steps = starts_.min_steps + static_cast<int>(rng.UniformInt(span));
    bool ended = false;
    for (int t = 0; t < steps && !ended; ++t) {
      // walker-forward reads walker-jump's observation without its curb group: the head
      starters_[skill]->Act(obs.head(starters_[skill]->obs_dim()), /*deterministic=*/true, nullptr,
                            &ws_, action_);
      env::StepResult r = inner_->Step(action_);
      obs = std::move(r.obs);
      ended = r.terminated || r.truncated;
    }
    if (!ended) {
      last_skill_ = skill;
      last_steps_ = steps;
      return obs;
    }
  }
  return inner_->Reset(seed);  // every attempt fell: the task's own reset
}

}  // namespace sb::hrl
