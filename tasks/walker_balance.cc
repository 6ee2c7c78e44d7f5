// Walker2dBalance-v1 (tasks.md 4.3; paper appendix C): keep the torso up and still.
// Reward = -x_vel * |v| + alive + angle * cos(pitch) - height * |1.1 - delta_h| - ctrl * |a|^2
//          - foot * ankle speed.
// Terminated below min_height; success = surviving the whole episode.
// Disturbance (after the reward): with probability 0.1 a 400 N / N*m wrench, and from the second
// step on one extra 4-substep random-action simulation under it inside the same agent step; the
// wrench then also acts during the next agent step.
#include "tasks/walker_balance.h"

#include "common/error.h"
#include "env/config.h"
#include "tasks/task_config.h"
#include "tasks/walker_task.h"

namespace sb::tasks {

namespace {

constexpr int kVersion = 3;

WalkerBalanceConfig ResolveBalance(const TaskOptions& options) {
  WalkerBalanceConfig c = ConfigFrom<WalkerBalanceConfig>(options);
  if (!(c.start_speed >= 0.0 && c.start_speed <= 20.0))
    throw InputError("walker-balance: start_speed " + std::to_string(c.start_speed) +
                     " must be in [0, 20] m/s");
  return c;
}

env::EnvSpec WalkerBalanceSpec(const TaskOptions& options) {
  return WalkerSpecOf<WalkerBalanceConfig>("walker-balance", kVersion, options);
}

class WalkerBalance final : public ConfiguredTask<WalkerTask<env::Env>, WalkerBalanceConfig> {
 public:
  explicit WalkerBalance(const TaskOptions& options)
      : ConfiguredTask(ResolveBalance(options), WalkerBalanceSpec(options), WalkerSceneSpec{},
                       options.randomize) {
    Reset(0);
  }

  std::vector<std::string> RewardTermNames() const override {
    return {"x_vel", "alive", "angle", "height", "ctrl", "foot"};
  }

 private:
  bool DoReset() override {
    if (!ResetPrimitive(config_, 0.0, 0.0)) return false;
    if (!randomize_ || config_.start_speed <= 0.0) return true;  // no draw: the stream stays
    const physics::Simulation& sim = world_.sim();
    Eigen::VectorXd qvel = sim.qvel();
    qvel[0] += rng_.Uniform(-config_.start_speed, config_.start_speed);
    world_.SetState(sim.qpos(), qvel);
    return true;
  }

  void DoStep(const Eigen::VectorXd& a, StepOutcome* out) override {
    const WalkerFrames before = world_.Frames();
    if (!RunSimulation(a, out)) return;
    const WalkerFrames after = world_.Frames();

    const WalkerMotion m = ComputeMotion(before, after);
    out->terms = {
        {"x_vel", -config_.x_vel_reward * std::abs(m.v)},
        {"alive", config_.alive_reward},
        {"angle", config_.angle_reward * m.nz},
        {"height", -config_.height_reward * std::abs(kTargetDeltaH - m.delta_h)},
        {"ctrl", -config_.ctrl_reward * ActionSquaredNorm(a)},
        {"foot", -config_.foot_reward * m.foot_vel},
    };
    out->terminated = m.height < config_.min_height;
    out->success = !out->terminated && clock_.steps() >= spec_.max_episode_steps;

    // the push, after the reward; from step 2 on it also gets an extra random-action step
    world_.ClearWrenches();
    if (!randomize_ || !(rng_.Uniform() < config_.prob_apply_force)) return;
    world_.ApplyRandomWrench(&rng_, config_.apply_force);
    if (clock_.steps() > 1) {
      Eigen::VectorXd random_action(kWalkerNu);
      for (int i = 0; i < kWalkerNu; ++i) random_action[i] = rng_.Uniform(-1.0, 1.0);
      RunSimulation(random_action, out);
    }
  }
};

}  // namespace

constinit const PrimitiveFactory kWalkerBalanceTask = FactoryOf<WalkerBalance>(WalkerBalanceSpec);

}  // namespace sb::tasks
