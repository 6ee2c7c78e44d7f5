#pragma once
// The Forward/Backward class (tasks.md 4.1, 4.2): Backward is Forward with v replaced by -v.
// Reward = x_vel * vclip(+-v) + angle * cos(pitch) - height * |1.1 - delta_h| - ctrl * |a|^2
//          + alive - foot * ankle speed.
// Terminated when the torso falls below min_height; success = surviving the whole episode.
#include <memory>
#include <string>

#include "env/config.h"
#include "tasks/task_config.h"
#include "tasks/walker_forward.h"
#include "tasks/walker_task.h"

namespace sb::tasks::internal {

inline constexpr int kLocomotionVersion = 3;

class WalkerLocomotion final : public ConfiguredTask<WalkerTask<env::Env>, WalkerForwardConfig> {
 public:
  WalkerLocomotion(int direction, const TaskOptions& options)
      : ConfiguredTask(ConfigFrom<WalkerForwardConfig>(options), Spec(direction, options),
                       WalkerSceneSpec{}, options.randomize),
        direction_(direction) {
    Reset(0);
  }
  static env::EnvSpec Spec(int direction, const TaskOptions& options) {
    return WalkerSpecOf<WalkerForwardConfig>(direction > 0 ? "walker-forward" : "walker-backward",
                                             kLocomotionVersion, options);
  }

  std::vector<std::string> RewardTermNames() const override {
    return {"x_vel", "angle", "height", "ctrl", "alive", "foot"};
  }

 private:
  bool DoReset() override { return ResetPrimitive(config_, 10.0, -10.0); }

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

// walker-forward's factory (kDirection +1) or walker-backward's (-1).
template <int kDirection>
constexpr PrimitiveFactory LocomotionFactory() {
  auto make = [](const TaskOptions& options) -> std::unique_ptr<env::Env> {
    return std::make_unique<WalkerLocomotion>(kDirection, options);
  };
  return {[](const TaskOptions& options) { return WalkerLocomotion::Spec(kDirection, options); },
          make, make};
}

}  // namespace sb::tasks::internal
