#pragma once
// The Forward/Backward class (tasks.md 4.1, 4.2): Backward is Forward with v replaced by -v.
// Reward = x_vel * vclip(+-v) + angle * cos(pitch) - height * |1.1 - delta_h| - ctrl * |a|^2
//          + alive - foot * ankle speed.
// Terminated when the torso falls below min_height; success = surviving the whole episode.
#include <string>

#include "env/config.h"
#include "tasks/task_config.h"
#include "tasks/walker_forward.h"
#include "tasks/walker_task.h"

namespace sb::tasks::internal {

inline constexpr int kLocomotionVersion = 3;

class WalkerLocomotion final : public ConfiguredTask<WalkerTask<env::Env>, WalkerForwardConfig> {
 public:
  WalkerLocomotion(const std::string& name, double direction, const TaskOptions& options)
      : ConfiguredTask(ConfigFrom<WalkerForwardConfig>(options),
                       MakeWalkerSpec(name, kLocomotionVersion,
                                      ConfigFrom<WalkerForwardConfig>(options).max_episode_steps),
                       WalkerSceneSpec{}, options.randomize),
        direction_(direction) {
    Reset(0);
  }

  std::vector<std::string> RewardTermNames() const override {
    return {"x_vel", "angle", "height", "ctrl", "alive", "foot"};
  }

 private:
  bool DoReset() override {
    AddCommonNoise(config_.init_randomness);
    world_.Place(world_.target_forward(), 10.0, 0.0);
    world_.Place(world_.target_backward(), -10.0, 0.0);
    return PreSteps(config_.random_steps);
  }

  void DoStep(const Eigen::VectorXd& a, StepOutcome* out) override {
    WalkerStep s;
    if (!SimulateWithPush(a, config_, out, &s)) return;
    const WalkerMotion& m = s.m;
    const double v = direction_ * m.v;
    out->terms = {
        {"x_vel", config_.x_vel_reward * VClip(v, config_.x_vel_limit)},
        {"angle", config_.angle_reward * m.nz},
        {"height", -config_.height_reward * std::abs(kTargetDeltaH - m.delta_h)},
        {"ctrl", -config_.ctrl_reward * ActionSquaredNorm(a)},
        {"alive", config_.alive_reward},
        {"foot", -config_.foot_reward * m.foot_vel},
    };
    out->terminated = m.height < config_.min_height;
    out->success = !out->terminated && clock_.steps() >= spec_.max_episode_steps;
  }

  double direction_;  // +1 forward, -1 backward
};

}  // namespace sb::tasks::internal
