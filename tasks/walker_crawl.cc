// Walker2dCrawl-v1 (tasks.md 4.5; paper appendix C): crawl under a low ceiling.
// Reward = x_vel * vclip(v) + collision + angle * cos(pitch) - ctrl * |a|^2 + alive
//          - foot * ankle speed (no height term).
// Terminated below min_height (0.3 m) or on a ceiling contact; success = surviving the episode.
// The observation has no ceiling information (26 numbers).
#include "tasks/walker_crawl.h"

#include "env/config.h"
#include "tasks/task_config.h"
#include "tasks/walker_task.h"

namespace sb::tasks {

namespace {

constexpr int kVersion = 3;

WalkerSceneSpec Scene() {
  WalkerSceneSpec s;
  s.obstacles = true;
  return s;
}

env::EnvSpec WalkerCrawlSpec(const TaskOptions& options) {
  return WalkerSpecOf<WalkerCrawlConfig>("walker-crawl", kVersion, options);
}

class WalkerCrawl final : public ConfiguredTask<WalkerTask<env::Env>, WalkerCrawlConfig> {
 public:
  explicit WalkerCrawl(const TaskOptions& options)
      : ConfiguredTask(ConfigFrom<WalkerCrawlConfig>(options), WalkerCrawlSpec(options), Scene(),
                       options.randomize) {
    Reset(0);
  }

  std::vector<std::string> RewardTermNames() const override {
    return {"x_vel", "collision", "angle", "ctrl", "alive", "foot"};
  }

 private:
  bool DoReset() override {
    collided_ = false;
    // ceiling_long spans [ceil_start, ceil_start + 12] m, fixed
    world_.Place(world_.ceiling_long(),
                 config_.ceil_start + world_.scene().ceiling_long_half_length, config_.ceil_height);
    AddCommonNoise(config_.init_randomness);
    return PreSteps(config_.random_steps);
  }

  void DoStep(const Eigen::VectorXd& a, StepOutcome* out) override {
    WalkerStep s;
    if (!SimulateWithPush(a, config_, out, &s)) return;
    const WalkerMotion& m = s.m;
    double collision = 0.0;
    if (world_.TouchesAny(world_.all_ceilings())) {
      collided_ = true;
      collision = -config_.collision_penalty;
    }
    out->terms = {
        {"x_vel", config_.x_vel_reward * VClip(m.v, config_.x_vel_limit)},
        {"collision", collision},
        {"angle", config_.angle_reward * m.nz},
        {"ctrl", -config_.ctrl_reward * ActionSquaredNorm(a)},
        {"alive", config_.alive_reward},
        {"foot", -config_.foot_reward * m.foot_vel},
    };
    out->terminated = m.height < config_.min_height || (config_.done_when_collide && collided_);
    out->success = !out->terminated && clock_.steps() >= spec_.max_episode_steps;
  }

  bool collided_ = false;
};

}  // namespace

constinit const PrimitiveFactory kWalkerCrawlTask = FactoryOf<WalkerCrawl>(WalkerCrawlSpec);

}  // namespace sb::tasks
