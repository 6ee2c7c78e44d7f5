// JacoToss-v1 (tasks.md 7.3) and JacoHit-v1 (7.4), in the reference's step order.
// Toss reward = ctrl + guide + pick + release + up + pos_stable + success; the ball is in the
// air above 0.07 m and in hand within 0.10 m of the hand point. Failures (terminated): the ball
// dropped after a pick, carried above 0.7 m in the hand, or an apex not within 0.1 m of 2 m.
// The end: the ball falls back below 0.7 m; success if within 0.1 m of (0.4, 0.3) in x and y.
// Hit reward = ctrl + hit + x_vel + target + return + success; the touch is proximity (< 0.12 m):
// at a wrong height (|z - 1| >= 0.1) it ends the episode; success at 0.2 m from the target.
// The return reward is the reference's dead code (always 0 here).
#include "tasks/jaco_toss.h"

#include <algorithm>
#include <cmath>

#include "env/config.h"
#include "tasks/jaco_task.h"

namespace sb::tasks {

namespace {

constexpr int kVersion = 2;

template <class Config>
Config Resolve(const TaskOptions& options) {
  Config c;
  env::ApplyOverrides(options.overrides, &c);
  return c;
}

physics::Pose At(const Eigen::Vector3d& p) {
  physics::Pose X;
  X.p = p;
  return X;
}

class JacoToss final : public JacoTask<env::Env> {
 public:
  explicit JacoToss(const TaskOptions& options)
      : JacoTask(JacoTossSpec(options), JacoScene(JacoXml::kToss), false, options.randomize),
        config_(Resolve<JacoTossConfig>(options)) {
    Reset(0);
  }
  std::vector<std::string> RewardTermNames() const override {
    return {"ctrl", "guide", "pick", "release", "up", "pos_stable", "success_bonus"};
  }
  std::vector<env::ConfigField> DescribeConfig() const override {
    return env::DescribeConfig(config_);
  }

 private:
  bool DoReset() override {
    AddInitNoise(config_.init_randomness);
    world_.sim().SetStaticPose(world_.release_point(), At({0.1, 0.1, config_.release_height}));
    world_.sim().SetStaticPose(world_.max_point(), At({0.1, 0.1, config_.max_height}));
    Eigen::VectorXd q = world_.qpos(), v = world_.qvel();
    q[9] = 0.4 + Uniform(-config_.random_box, config_.random_box);
    q[10] = 0.3 + Uniform(-config_.random_box, config_.random_box);
    q[11] = kBallRadius;
    for (int i = 9; i < 12; ++i) v[i] += Uniform(-config_.init_randomness, config_.init_randomness);
    world_.SetState(q, v);
    boxtop_ = q.segment<3>(9) + Eigen::Vector3d(0, 0, kBallRadius);
    prev_d_ = (world_.HandPos() - boxtop_).norm();
    picked_ = released_ = falling_ = false;
    pick_height_ = max_h_ = 0.0;
    return true;
  }

  void DoStep(const Eigen::VectorXd& a, JacoStepOutcome* out) override {
    if (!RunSimulation(a, out)) return;
    const JacoTossConfig& c = config_;
    const Eigen::Vector3d ball = world_.ObjectPos();
    const double z = ball.z();
    const bool in_air = z > kBallRadius + 0.03, in_hand = (ball - world_.HandPos()).norm() < 0.10;
    const double d_top = (world_.HandPos() - boxtop_).norm();
    double guide = 0, pick = 0, release = 0, up = 0, stable = 0, success_term = 0;
    bool done = false, success = false;
    if (!picked_ && !(in_hand && in_air)) {
      guide = c.guide_reward * (prev_d_ - d_top);
      prev_d_ = d_top;
    }
    if (in_hand && !released_ && pick_height_ < std::min(z, c.release_height)) {
      pick = c.pick_reward * (std::min(z, c.release_height) - pick_height_);
      picked_ = true;
      pick_height_ = z;
    }
    if (picked_ && !in_hand && !in_air) done = true;
    if (!released_ && z > c.release_height) {
      if (in_hand) {
        done = true;
      } else {
        release = c.release_reward;
        released_ = true;
      }
    }
    if (picked_)
      stable = -c.pos_stable_reward * (std::abs(ball.x() - 0.4) + std::abs(ball.y() - 0.3) - 0.5);
    if (released_) {
      if (max_h_ < z) {
        max_h_ = z;
      } else if (!falling_) {
        up = c.up_reward * (1.0 - std::abs(c.max_height - z) / c.max_height);
        if (std::abs(z - c.max_height) < 0.1) {
          up += c.up_reward;
          falling_ = true;
        } else {
          done = true;
        }
      }
    }
    if (falling_ && z < c.release_height) {
      done = true;
      success = std::abs(ball.x() - 0.4) < 0.1 && std::abs(ball.y() - 0.3) < 0.1;
      if (success) success_term = c.success_reward;
    }
    out->terms = {{"ctrl", world_.ControlPenalty(a, c.ctrl_reward)},
                  {"guide", guide},
                  {"pick", pick},
                  {"release", release},
                  {"up", up},
                  {"pos_stable", stable},
                  {"success_bonus", success_term}};
    out->success = success;
    out->terminated = done;
  }

  JacoTossConfig config_;
  Eigen::Vector3d boxtop_ = Eigen::Vector3d::Zero();  // the ball's initial top, fixed
  double prev_d_ = 0, pick_height_ = 0, max_h_ = 0;
  bool picked_ = false, released_ = false, falling_ = false;
};

class JacoHit final : public JacoTask<env::Env> {
 public:
  explicit JacoHit(const TaskOptions& options)
      : JacoTask(JacoHitSpec(options), JacoScene(JacoXml::kHit), false, options.randomize),
        config_(Resolve<JacoHitConfig>(options)) {
    Reset(0);
  }
  std::vector<std::string> RewardTermNames() const override {
    return {"ctrl", "hit", "x_vel", "target", "return", "success_bonus"};
  }
  std::vector<env::ConfigField> DescribeConfig() const override {
    return env::DescribeConfig(config_);
  }
  Eigen::Vector3d target() const { return world_.sim().BodyPose(world_.target()).p; }

 private:
  bool DoReset() override {
    AddInitNoise(config_.init_randomness);
    Eigen::VectorXd q = world_.qpos(), v = world_.qvel();
    const double r = config_.random_box;
    for (int i = 0; i < 3; ++i) q[9 + i] = world_.scene().object_pos[i] + Uniform(-r, r);
    for (int i = 0; i < 3; ++i) v[9 + i] += Uniform(-r, r);
    world_.SetState(q, v);
    world_.sim().SetStaticPose(world_.target(), At({0.4, 2.0, config_.target_height}));
    hit_box_ = hit_target_ = false;
    min_dist_target_ = 5.0;
    return PreSteps(config_.random_steps);
  }

  void DoStep(const Eigen::VectorXd& a, JacoStepOutcome* out) override {
    const JacoHitConfig& c = config_;
    const double x_before = world_.ObjectPos().x();
    if (!RunSimulation(a, out)) return;
    const Eigen::Vector3d ball = world_.ObjectPos();
    const double x_vel = (ball.x() - x_before) / kJacoDt;
    const bool on_ground = ball.z() < kBallRadius + 0.03;
    const bool hit = (ball - world_.HandPos()).norm() < 0.12;
    double hit_term = 0, x_vel_term = 0, target_term = 0, success_term = 0;
    bool done = false, success = false;
    if (hit && !hit_box_) {
      hit_term = c.hit_reward * (1.0 - std::abs(ball.z() - c.hit_height));
      if (std::abs(ball.z() - c.hit_height) < c.hit_threshold) {
        hit_box_ = true;
        hit_term += c.hit_reward;
      } else {
        done = true;
      }
    }
    if (hit_box_ && !hit_target_) {
      x_vel_term = -c.x_vel_reward * std::abs(x_vel);
      const double dist = (target() - ball).norm();
      min_dist_target_ = std::min(min_dist_target_, dist);
      if (dist < c.target_threshold) {
        hit_target_ = true;
        target_term = c.target_reward;
        success_term = c.success_reward;
        success = done = true;
      }
    }
    if (on_ground) {
      done = true;
      if (hit_box_ && !hit_target_) target_term = c.target_reward * (2.0 - min_dist_target_) / 2.0;
    }
    out->terms = {{"ctrl", world_.ControlPenalty(a, c.ctrl_reward)},
                  {"hit", hit_term},
                  {"x_vel", x_vel_term},
                  {"target", target_term},
                  {"return", 0.0},
                  {"success_bonus", success_term}};
    out->success = success;
    out->terminated = done;
  }

  JacoHitConfig config_;
  bool hit_box_ = false, hit_target_ = false;
  double min_dist_target_ = 5.0;
};

}  // namespace

env::EnvSpec JacoTossSpec(const TaskOptions& options) {
  return MakeJacoSpec("jaco-toss", kVersion, Resolve<JacoTossConfig>(options).max_episode_steps,
                      false);
}
std::unique_ptr<env::Env> MakeJacoToss(const TaskOptions& options) {
  return std::make_unique<JacoToss>(options);
}
env::EnvSpec JacoHitSpec(const TaskOptions& options) {
  return MakeJacoSpec("jaco-hit", kVersion, Resolve<JacoHitConfig>(options).max_episode_steps,
                      false);
}
std::unique_ptr<env::Env> MakeJacoHit(const TaskOptions& options) {
  return std::make_unique<JacoHit>(options);
}

}  // namespace sb::tasks
