// Walker2dJump-v1 (tasks.md 4.4; paper appendix C): clear one curb, reach x = 15 m.
// Reward = alive - ctrl * |a|^2 + collision + pass + x_vel * vclip(v) - height * |1.1 - delta_h|
//          + angle * cos(pitch) + success + jump - foot * ankle speed, where pass and jump hold the
//          one-off pass bonus and the per-face crossing bonuses.
// Terminated below min_height, at success, or on a curb contact.
// Observation: base 26 + curb (start - x_agent, end - x_agent), or (5.1, 5.2) when the curb is
// farther than 5 m or already passed (the stage is recomputed from x every call).
#include "tasks/walker_jump.h"

#include <algorithm>

#include "env/config.h"
#include "tasks/task_config.h"
#include "tasks/walker_obstacles.h"
#include "tasks/walker_task.h"

namespace sb::tasks {

namespace {

constexpr int kVersion = 3;
constexpr double kCurbHalfThickness = 0.1;  // m

WalkerSceneSpec Scene(const WalkerJumpConfig& c) {
  WalkerSceneSpec s;
  s.obstacles = true;
  s.curb_half_height = c.curb_height;
  return s;
}

env::EnvSpec WalkerJumpSpec(const TaskOptions& options) {
  return WalkerSpecOf<WalkerJumpConfig>("walker-jump", kVersion, options, {{"curb", 2}});
}

class WalkerJump final : public ConfiguredTask<WalkerTask<env::Env>, WalkerJumpConfig> {
 public:
  explicit WalkerJump(const TaskOptions& options)
      : ConfiguredTask(ConfigFrom<WalkerJumpConfig>(options), WalkerJumpSpec(options),
                       Scene(ConfigFrom<WalkerJumpConfig>(options)), options.randomize) {
    Reset(0);
  }

  std::vector<std::string> RewardTermNames() const override {
    return {"alive",  "ctrl",  "collision",     "pass", "x_vel",
            "height", "angle", "success_bonus", "jump", "foot"};
  }

 private:
  // 1 once x_agent is success_dist_after_curb past the back face (recomputed every call)
  int Stage(double x_agent) const {
    return x_agent > curb_x_ + kCurbHalfThickness + config_.success_dist_after_curb ? 1 : 0;
  }

  // The reference's U(curb_x +- curb_randomness); with the curriculum's focus bands, a share
  // curb_focus_prob of resets in one of them (no extra draws when it is off: same episodes).
  double CurbX() {
    const double bands[] = {config_.curb_focus_x1, config_.curb_focus_x2, config_.curb_focus_x3};
    int num_bands = 0;
    for (const double b : bands) num_bands += b != 0.0;
    if (config_.curb_focus_prob > 0.0 && num_bands > 0 &&
        Uniform(0.0, 1.0) < config_.curb_focus_prob) {
      int pick = std::min(static_cast<int>(Uniform(0.0, num_bands)), num_bands - 1);
      for (const double b : bands) {
        if (b == 0.0) continue;
        if (pick-- == 0) return b + Uniform(-config_.curb_focus_width, config_.curb_focus_width);
      }
    }
    return config_.curb_x + Uniform(-config_.curb_randomness, config_.curb_randomness);
  }

  bool DoReset() override {
    passed_ = false;
    collided_ = false;
    curb_x_ = CurbX();
    world_.Place(world_.curb(0), curb_x_, config_.curb_height);
    AddCommonNoise(config_.init_randomness);
    return PreSteps(config_.random_steps);
  }

  void WriteExtraObservation(Eigen::Ref<Eigen::VectorXd> extra) const override {
    const double x_agent = world_.Frames().x_agent();
    const double start = curb_x_ - kCurbHalfThickness - x_agent;
    const double end = curb_x_ + kCurbHalfThickness - x_agent;
    if (start > config_.curb_detect_dist || Stage(x_agent) == 1)
      extra << kNoObstacle0, kNoCurb1;
    else
      extra << start, end;
  }

  void DoStep(const Eigen::VectorXd& a, StepOutcome* out) override {
    WalkerStep s;
    if (!SimulateWithPush(a, config_, out, &s, config_.y_vel_limit)) return;
    const WalkerFrames &before = s.before, &after = s.after;
    const WalkerMotion& m = s.m;
    const int stage_before = Stage(before.x_agent()), stage_after = Stage(after.x_agent());
    // the one-off pass bonus
    double pass = 0.0, jump = 0.0;
    if (stage_before < stage_after && !passed_) {
      pass = config_.pass_reward;
      passed_ = true;
    }
    double collision = 0.0;
    if (world_.TouchesAny(world_.curbs())) {
      collided_ = true;
      collision = -config_.collision_penalty;
    }
    AddCurbCrossingBonus(curb_x_, kCurbHalfThickness, before.foot_x(), after.foot_x(), before.x,
                         after.x, m.y_vel, config_.pass_reward, config_.jump_reward, &pass, &jump);
    const bool success = after.x_agent() > config_.success_x;
    out->terms = {
        {"alive", config_.alive_reward},
        {"ctrl", -config_.ctrl_reward * ActionSquaredNorm(a)},
        {"collision", collision},
        {"pass", pass},
        {"x_vel", config_.x_vel_reward * VClip(m.v, config_.x_vel_limit)},
        {"height", -config_.height_reward * std::abs(kTargetDeltaH - m.delta_h)},
        {"angle", config_.angle_reward * m.nz},
        {"success_bonus", success ? config_.success_reward : 0.0},
        {"jump", jump},
        {"foot", -config_.foot_reward * m.foot_vel},
    };
    out->success = success;
    out->terminated =
        m.height < config_.min_height || success || (config_.done_when_collide && collided_);
  }

  double curb_x_ = 0.0;  // m, this episode's curb centre
  bool passed_ = false;
  bool collided_ = false;
};

}  // namespace

constinit const PrimitiveFactory kWalkerJumpTask = FactoryOf<WalkerJump>(WalkerJumpSpec);

}  // namespace sb::tasks
