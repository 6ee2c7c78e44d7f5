// Walker2dPatrol-v1 (tasks.md 4.6; paper section 4.2): patrol between +-2 m, five turns.
// Dense reward = x_vel * vclip(u) + angle * cos(pitch) - height * |1.1 - delta_h| + alive
//                - foot * ankle speed - ctrl * |a|^2 + success (u = direction * v).
// Sparse reward (default) = 1 on each turn.
// A turn happens when direction * x > track_length; it fails (terminated) unless the arrival
// speed gives vclip(u) >= 2, i.e. u in [2, 4] m/s. Terminated below min_height, after 800 steps
// on one leg, or at the fifth turn. Observation: base 26 + distance = direction * 2 - x.
#include "tasks/walker_patrol.h"

#include "env/config.h"
#include "tasks/task_config.h"
#include "tasks/walker_completion.h"
#include "tasks/walker_task.h"

namespace sb::tasks {

int PatrolNextPrimitive(double direction, bool with_balance, bool* balance_period) {
  if (with_balance && *balance_period) {
    *balance_period = false;
    return kPatrolBalance;
  }
  return direction > 0 ? kPatrolForward : kPatrolBackward;
}

namespace {

constexpr int kVersion = 3;

env::EnvSpec WalkerPatrolSpec(const TaskOptions& options) {
  return WalkerSpecOf<WalkerPatrolConfig>("walker-patrol", kVersion, options, {{"distance", 1}},
                                          {"walker-forward", "walker-backward", "walker-balance"});
}

class WalkerPatrol final : public ConfiguredTask<WalkerTask<env::ComplexEnv>, WalkerPatrolConfig> {
 public:
  explicit WalkerPatrol(const TaskOptions& options)
      : ConfiguredTask(ConfigFrom<WalkerPatrolConfig>(options), WalkerPatrolSpec(options),
                       WalkerSceneSpec{}, options.randomize),
        dense_(options.dense_reward),
        balance_(config_.balance_success_length, config_.balance_min_height) {
    Reset(0);
  }

  std::vector<std::string> RewardTermNames() const override {
    if (!dense_) return {"subgoal"};
    return {"x_vel", "angle", "height", "alive", "foot", "ctrl", "success_bonus"};
  }

  int NextPrimitive(const Eigen::VectorXd& obs, int prev) override {
    return PatrolNextPrimitive(direction_, config_.with_balance, &balance_period_);
  }
  bool PrimitiveDone(int p, const Eigen::VectorXd& obs, bool init) override {
    switch (p) {
      case kPatrolForward:
        return ForwardDone(obs);
      case kPatrolBackward:
        return BackwardDone(obs);
      case kPatrolBalance:
        return balance_.Update(obs, init);
    }
    SB_CHECK(false, "walker-patrol: primitive index " << p << " outside [0, 3)");
  }

 private:
  bool DoReset() override {
    AddCommonNoise(config_.init_randomness);
    success_count_ = 0;
    if (randomize_ && config_.random_direction)
      direction_ = rng_.Uniform() > 0.5 ? 1.0 : -1.0;
    else
      direction_ = config_.forward_first ? 1.0 : -1.0;
    // start at the far end of the track
    Eigen::VectorXd qpos = world_.sim().qpos();
    qpos[0] = -direction_ * config_.track_length;
    world_.SetState(qpos, world_.sim().qvel());
    PlaceTargets(config_.track_length, -config_.track_length);
    balance_period_ = false;
    leg_timer_ = config_.one_way_time_limit;
    return true;
  }

  void WriteExtraObservation(Eigen::Ref<Eigen::VectorXd> extra) const override {
    extra[0] = direction_ * config_.track_length - world_.sim().qpos()[0];
  }

  void DoStep(const Eigen::VectorXd& a, StepOutcome* out) override {
    WalkerStep s;
    if (!SimulateWithPush(a, config_, out, &s)) return;
    const WalkerMotion& m = s.m;
    const double u = m.v * direction_;
    bool terminated = m.height < config_.min_height;
    if (--leg_timer_ <= 0) terminated = true;
    // the turn check
    bool success = false;
    if (direction_ * s.after.x > config_.track_length) {
      if (VClip(u, config_.x_vel_limit) < config_.min_turn_vclip) {
        terminated = true;
      } else {
        success = true;
        ++success_count_;
        direction_ = -direction_;
        balance_period_ = true;
        leg_timer_ = config_.one_way_time_limit;
      }
    }
    if (success_count_ >= config_.max_success) terminated = true;

    if (dense_) {
      out->terms = {
          {"x_vel", config_.x_vel_reward * VClip(u, config_.x_vel_limit)},
          {"angle", config_.angle_reward * m.nz},
          {"height", -config_.height_reward * std::abs(kTargetDeltaH - m.delta_h)},
          {"alive", config_.alive_reward},
          {"foot", -config_.foot_reward * m.foot_vel},
          {"ctrl", -config_.ctrl_reward * ActionSquaredNorm(a)},
          {"success_bonus", success ? config_.success_reward : 0.0},
      };
    } else {
      out->terms = {{"subgoal", success ? 1.0 : 0.0}};
    }
    out->success = success;
    out->terminated = terminated;
  }

  bool dense_;
  BalanceCompletion balance_;
  double direction_ = 1.0;  // +1: heading to +track_length
  int success_count_ = 0;
  bool balance_period_ = false;
  int leg_timer_ = 0;
};

}  // namespace

constinit const ComplexFactory kWalkerPatrolTask = FactoryOf<WalkerPatrol>(WalkerPatrolSpec);

}  // namespace sb::tasks
