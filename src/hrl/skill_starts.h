#pragma once
// Skill starts: a training curriculum over a primitive's reset distribution in which other
// skills of the same robot act first. In a share of the training's resets, one of `skills`
// (uniformly drawn) runs its mean action from the task's own reset for a uniform
// min_steps..max_steps env steps, and the learner takes over from wherever that left the robot.
// Why: inside a complex task a primitive starts where another one handed over (walker-balance
// from a walker running at 2-4 m/s in walker-patrol, docs/learning_results.md, session 19), far
// from its own task's reset; this trains it on those states. Training only: `eval`, the
// driver's checks and the complex tasks use the task as it is.
//
// In config.toml (hrl/skill_library.h), written only when `skills` is set:
//   start.skills = "walker-forward+walker-backward"   primitive tasks, '+'-separated (a --set
//                                                      list separates items with ',')
//   start.prob = 0.5        share of the resets that take a skill start
//   start.min_steps = 30    env steps the start skill runs, at least
//   start.max_steps = 200   and at most
// The episode's clock counts the start's steps (the task's own time limit is not extended).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "env/config_parse.h"
#include "env/env.h"
#include "rl/actor_critic.h"

namespace sb::hrl {

struct SkillStarts {
  std::vector<std::string> skills;
  double prob = 0.0;
  int min_steps = 30;
  int max_steps = 200;

  bool active() const { return prob > 0.0 && !skills.empty(); }
};

// Applies a "start.<key>" item (true), or leaves a key of another prefix alone (false). An
// unknown start key or a value of the wrong type is an InputError naming source:line and key.
bool ApplySkillStartItem(const env::ConfigOverride& item, SkillStarts* starts);
// After every item: prob in [0, 1], 1 <= min_steps <= max_steps, prob > 0 only with skills, no
// skill twice. InputError naming `source` and the key otherwise.
void CheckSkillStarts(const std::string& source, const SkillStarts& starts);
// The config.toml lines (empty when no skill is set), and one comparable text for resumes.
std::string FormatSkillStarts(const SkillStarts& starts);

// The env of a primitive with skill starts. starters[i] is the policy of starts.skills[i]; each
// reads inner's observation or its head (a skill without the task's last groups: walker-forward
// starting walker-jump, which adds the curb) and writes its action. Reset(seed) is a function of
// the seed alone: the draws come from their own stream of it, and a start whose skill falls or
// hits the time limit is drawn again from a new reset (up to kMaxAttempts, then the plain
// reset). Step and elapsed_steps are inner's.
class SkillStartEnv final : public env::Env {
 public:
  static constexpr int kMaxAttempts = 8;

  SkillStartEnv(std::unique_ptr<env::Env> inner,
                std::vector<std::shared_ptr<const rl::ActorCritic>> starters,
                const SkillStarts& starts);

  const env::EnvSpec& spec() const override { return inner_->spec(); }
  Eigen::VectorXd Reset(uint64_t seed) override;
  env::StepResult Step(const Eigen::VectorXd& action) override { return inner_->Step(action); }
  int elapsed_steps() const override { return inner_->elapsed_steps(); }

  // Which skill started the last episode (-1: the task's own reset), and for how many steps.
  int last_skill() const { return last_skill_; }
  int last_start_steps() const { return last_steps_; }

 private:
  std::unique_ptr<env::Env> inner_;
  std::vector<std::shared_ptr<const rl::ActorCritic>> starters_;
  SkillStarts starts_;
  rl::ActorCritic::ActWorkspace ws_;
  Eigen::VectorXd action_;
  int last_skill_ = -1, last_steps_ = 0;
};

}  // namespace sb::hrl
