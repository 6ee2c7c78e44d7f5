// JacoPick-v1 (tasks.md 7.1; paper section 4.3 "picking") and JacoKeepPick-v1 (7.5).
// Pick reward = ctrl + pick + hold + guide + success (the reference's five terms):
//   pick  = 100 * new box height up to 0.3 m while in hand (< 0.06 m) and in the air (> 0.05 m),
//   hold  = 2 * (1 - |(x0, y0, 0.3) - box|) on each such step,
//   guide = 2 * (previous - current hand-box distance) until the first pick,
//   success = 1 * (200 - t) at the 50th held step, which ends the episode (success).
// Terminated when the box leaves the hand after a pick. No other failure (the 200-step limit).
// KeepPick: the same per box; after each success the box reappears at a new random spot (the
// step's observation still shows it in the hand); five picks, a drop, or 200 steps on one box
// end the episode. Sparse reward (default): 1 per pick.
#include "tasks/jaco_pick.h"

#include <algorithm>
#include <cmath>

#include "env/config.h"
#include "tasks/jaco_action_priors.h"
#include "tasks/jaco_completion.h"
#include "tasks/jaco_kinematics.h"
#include "tasks/jaco_pick_logic.h"
#include "tasks/jaco_scripted_pick.h"
#include "tasks/jaco_task.h"
#include "tasks/task_config.h"

namespace sb::tasks {

namespace {

constexpr int kVersion = 2;

template <class Config>
Config Resolve(const TaskOptions& options, const char* task) {
  Config c = ConfigFrom<Config>(options);
  if (c.hold_duration < 1)
    throw InputError(std::string(task) + ": hold_duration " + std::to_string(c.hold_duration) +
                     " must be positive");
  return c;
}

JacoPickConfig ResolvePick(const TaskOptions& options) {
  JacoPickConfig c = Resolve<JacoPickConfig>(options, "jaco-pick");
  CheckDemoStartKeys("jaco-pick", c.demo_start_keys());
  return c;
}

// A Pick or KeepPick config's pick, hold, guide and success terms (box_time_limit: the pick's).
PickRewardConfig PickRewardsOf(const JacoPickRewards& c) {
  PickRewardConfig r;
  static_cast<JacoPickRewards&>(r) = c;
  return r;
}

env::EnvSpec JacoPickSpec(const TaskOptions& options) {
  env::EnvSpec spec =
      MakeJacoSpec("jaco-pick", kVersion, ResolvePick(options).max_episode_steps, true);
  spec.action_priors = JacoPickActionPriors();
  return spec;
}

env::EnvSpec JacoKeepPickSpec(const TaskOptions& options) {
  return MakeJacoSpec(
      "jaco-repetitive-pick", kVersion,
      Resolve<JacoKeepPickConfig>(options, "jaco-repetitive-pick").max_episode_steps, true,
      {"jaco-pick"});
}

class JacoPick final : public JacoDemoTask<JacoPickConfig> {
 public:
  explicit JacoPick(const TaskOptions& options)
      : JacoDemoTask(ResolvePick(options), JacoPickSpec(options), JacoScene(JacoXml::kPick),
                     /*with_rot=*/true, options.randomize) {
    rewards_ = PickRewardsOf(config_);
    Reset(0);
  }

  std::vector<std::string> RewardTermNames() const override {
    return {"ctrl", "pick", "hold", "guide", "success_bonus"};
  }
  const PickTracker& tracker() const { return tracker_; }

 private:
  // redraws per reset before a disturbed_start_prob reset keeps an undisturbed box (at a 5 %
  // rate, 200 draws all miss in about 4e-5 of resets)
  static constexpr int kMaxDisturbedTries = 200;

  // whether the random-action steps moved the box more than 2 mm from where it was placed or
  // turned it (the placement's own quaternion noise keeps w above 0.9998)
  bool BoxDisturbed() const {
    const Eigen::VectorXd q = world_.qpos();
    const Eigen::Vector4d quat = q.segment<4>(12);
    return (q.segment<3>(9) - tracker_.box0()).norm() > 0.002 ||
           std::abs(quat[0]) / quat.norm() < 0.999;
  }

  bool DoReset() override {
    // drawn only when on, so that the reference's resets keep their random stream
    const bool want_disturbed = randomize_ && config_.disturbed_start_prob > 0.0 &&
                                rng_.Uniform(0.0, 1.0) < config_.disturbed_start_prob;
    for (int attempt = 0;; ++attempt) {
      if (attempt > 0) world_.ResetModel();
      AddInitNoise(config_.init_randomness);
      tracker_.ResetBox(&world_, randomize_ ? config_.init_randomness : 0.0,
                        [this](double lo, double hi) { return Uniform(lo, hi); });
      // prev_dist is not refreshed after them (7.1)
      if (!PreSteps(config_.random_steps)) return false;
      if (!want_disturbed || BoxDisturbed() || attempt + 1 >= kMaxDisturbedTries) break;
    }
    // a start along the scripted pick begins its counters afresh
    const auto never = [] { return false; };
    const DemoStart start = MaybeStartAlongDemo<ScriptedPick>(never, never);
    if (start == DemoStart::kStarted) tracker_.RestartCounters(world_);
    return start != DemoStart::kDiverged;
  }

  void DoStep(const Eigen::VectorXd& a, JacoStepOutcome* out) override {
    if (!RunSimulation(a, out)) return;
    const PickStep s = tracker_.Step(world_, rewards_);
    out->terms = {{"ctrl", world_.ControlPenalty(a, config_.ctrl_reward)},
                  {"pick", s.pick},
                  {"hold", s.hold},
                  {"guide", s.guide},
                  {"success_bonus", s.success_bonus}};
    out->success = s.success;
    out->terminated = s.success || s.dropped;
  }

  PickRewardConfig rewards_;
  PickTracker tracker_;
};

class JacoKeepPick final : public JacoRepetitiveTask<JacoKeepPickConfig> {
 public:
  explicit JacoKeepPick(const TaskOptions& options)
      : JacoRepetitiveTask(Resolve<JacoKeepPickConfig>(options, "jaco-repetitive-pick"),
                           JacoKeepPickSpec(options), JacoScene(JacoXml::kPick), options,
                           HoldCompletion::kPick) {
    rewards_ = PickRewardsOf(config_);
    rewards_.box_time_limit = config_.box_time_limit;
    Reset(0);
  }

  std::vector<std::string> RewardTermNames() const override {
    if (!dense_) return {"subgoal"};
    return {"ctrl", "pick", "hold", "guide", "success_bonus"};
  }

 private:
  void NewBox() {
    tracker_.ResetBox(&world_, randomize_ ? config_.init_randomness : 0.0,
                      [this](double lo, double hi) { return Uniform(lo, hi); });
  }
  bool DoReset() override {
    AddInitNoise(config_.init_randomness);
    NewBox();
    success_count_ = 0;
    return true;  // no random steps (7.5)
  }

  void DoStep(const Eigen::VectorXd& a, JacoStepOutcome* out) override {
    if (!RunSimulation(a, out)) return;
    const PickStep s = tracker_.Step(world_, rewards_);
    bool terminated = s.dropped || tracker_.t() >= config_.box_time_limit;
    if (s.success && ++success_count_ >= config_.max_success) terminated = true;
    if (dense_)
      out->terms = {{"ctrl", world_.ControlPenalty(a, config_.ctrl_reward)},
                    {"pick", s.pick},
                    {"hold", s.hold},
                    {"guide", s.guide},
                    {"success_bonus", s.success_bonus}};
    else
      out->terms = {{"subgoal", s.success ? 1.0 : 0.0}};
    out->success = s.success;
    out->terminated = terminated;
    if (s.success) {
      out->obs_override = Observe(false);  // the reference observes before the teleport
      NewBox();
    }
  }

  PickRewardConfig rewards_;
  PickTracker tracker_;
};

}  // namespace

constinit const PrimitiveFactory kJacoPickTask = FactoryOf<JacoPick>(JacoPickSpec);
constinit const ComplexFactory kJacoKeepPickTask = FactoryOf<JacoKeepPick>(JacoKeepPickSpec);

}  // namespace sb::tasks
