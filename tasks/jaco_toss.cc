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
#include "tasks/jaco_action_priors.h"
#include "tasks/jaco_kinematics.h"
#include "tasks/jaco_scripted_hit.h"
#include "tasks/jaco_scripted_toss.h"
#include "tasks/jaco_task.h"
#include "tasks/jaco_toss_phase.h"
#include "tasks/task_config.h"

namespace sb::tasks {

namespace {

constexpr int kVersion = 2;

template <class Config>
Config Resolve(const TaskOptions& options, const std::string& task) {
  Config c = ConfigFrom<Config>(options);
  CheckDemoStartKeys(task, c.demo_start_keys());
  return c;
}

env::EnvSpec JacoTossSpec(const TaskOptions& options) {
  env::EnvSpec spec = MakeJacoSpec("jaco-toss", kVersion,
                                   ConfigFrom<JacoTossConfig>(options).max_episode_steps, false);
  spec.action_priors = JacoTossActionPriors();
  return spec;
}

env::EnvSpec JacoHitSpec(const TaskOptions& options) {
  env::EnvSpec spec = MakeJacoSpec("jaco-hit", kVersion,
                                   ConfigFrom<JacoHitConfig>(options).max_episode_steps, false);
  spec.action_priors = JacoHitActionPriors();
  return spec;
}

class JacoToss final : public JacoDemoTask<JacoTossConfig> {
 public:
  explicit JacoToss(const TaskOptions& options)
      : JacoDemoTask(Resolve<JacoTossConfig>(options, "jaco-toss"), JacoTossSpec(options),
                     JacoScene(JacoXml::kToss), false, options.randomize) {
    Reset(0);
  }
  std::vector<std::string> RewardTermNames() const override {
    return {"ctrl", "guide", "pick", "release", "up", "pos_stable", "success_bonus"};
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
    toss_.Reset(q.segment<3>(9) + Eigen::Vector3d(0, 0, kBallRadius), world_.HandPos());
    // The toss bookkeeping runs along (its terms unpaid), so that a start in flight knows the
    // release and the apex; a demonstration that ends or fails stops there, and the episode
    // ends at its first step.
    return MaybeStartAlongDemo<ScriptedToss>(
               [] { return false; }, [this] { return Evaluate().done; }) != DemoStart::kDiverged;
  }

  struct TossStep {
    TossTerms t;
    double stable = 0.0, success_term = 0.0;
    bool done = false, success = false;
  };
  // The step rule after the simulation; advances the toss bookkeeping.
  TossStep Evaluate() {
    const JacoTossConfig& c = config_;
    const Eigen::Vector3d ball = world_.ObjectPos();
    const double z = ball.z();
    BallState b;
    b.z = z;
    b.in_air = z > kBallRadius + 0.03;
    b.in_hand = (ball - world_.HandPos()).norm() < 0.10;
    b.d_top = (world_.HandPos() - toss_.ball_top()).norm();
    TossStep s;
    s.t = toss_.Step(c, b);
    s.done = s.t.done;
    if (toss_.picked())
      s.stable = -c.pos_stable_reward * (std::abs(ball.x() - 0.4) + std::abs(ball.y() - 0.3) - 0.5);
    if (toss_.falling() && z < c.release_height) {
      s.done = true;
      s.success = std::abs(ball.x() - 0.4) < 0.1 && std::abs(ball.y() - 0.3) < 0.1;
      if (s.success) s.success_term = c.success_reward;
    }
    return s;
  }

  void DoStep(const Eigen::VectorXd& a, JacoStepOutcome* out) override {
    if (!RunSimulation(a, out)) return;
    const TossStep s = Evaluate();
    const TossTerms& t = s.t;
    out->terms = {{"ctrl", world_.ControlPenalty(a, config_.ctrl_reward)},
                  {"guide", t.guide},
                  {"pick", t.pick},
                  {"release", t.release},
                  {"up", t.up},
                  {"pos_stable", s.stable},
                  {"success_bonus", s.success_term}};
    out->success = s.success;
    out->terminated = s.done;
  }

  TossPhase toss_;
};

class JacoHit final : public JacoDemoTask<JacoHitConfig> {
 public:
  explicit JacoHit(const TaskOptions& options)
      : JacoDemoTask(Resolve<JacoHitConfig>(options, "jaco-hit"), JacoHitSpec(options),
                     JacoScene(JacoXml::kHit), false, options.randomize) {
    Reset(0);
  }
  std::vector<std::string> RewardTermNames() const override {
    return {"ctrl", "hit", "x_vel", "target", "return", "success_bonus"};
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
    if (!PreSteps(config_.random_steps)) return false;
    // As jaco-toss's: the hit bookkeeping runs along (its terms unpaid), and a demonstration
    // that ends (the ball at the target, or down) stops there.
    double x_before = 0.0;  // the ball's x before each demonstration step
    return MaybeStartAlongDemo<ScriptedHit>(
               [&] {
                 x_before = world_.ObjectPos().x();
                 return false;
               },
               [&] { return Evaluate(x_before).done; }) != DemoStart::kDiverged;
  }

  struct HitStep {
    double hit_term = 0, x_vel_term = 0, target_term = 0, success_term = 0;
    bool done = false, success = false;
  };
  // The step rule after the simulation (x_before: the ball's x before it); advances the flags.
  HitStep Evaluate(double x_before) {
    const JacoHitConfig& c = config_;
    const Eigen::Vector3d ball = world_.ObjectPos();
    const double x_vel = (ball.x() - x_before) / kJacoDt;
    const bool on_ground = ball.z() < kBallRadius + 0.03;
    const bool hit = (ball - world_.HandPos()).norm() < 0.12;
    HitStep s;
    if (hit && !hit_box_) {
      s.hit_term = c.hit_reward * (1.0 - std::abs(ball.z() - c.hit_height));
      if (std::abs(ball.z() - c.hit_height) < c.hit_threshold) {
        hit_box_ = true;
        s.hit_term += c.hit_reward;
      } else {
        s.done = true;
      }
    }
    if (hit_box_ && !hit_target_) {
      s.x_vel_term = -c.x_vel_reward * std::abs(x_vel);
      const double dist = (target() - ball).norm();
      min_dist_target_ = std::min(min_dist_target_, dist);
      if (dist < c.target_threshold) {
        hit_target_ = true;
        s.target_term = c.target_reward;
        s.success_term = c.success_reward;
        s.success = s.done = true;
      }
    }
    if (on_ground) {
      s.done = true;
      if (hit_box_ && !hit_target_)
        s.target_term = c.target_reward * (2.0 - min_dist_target_) / 2.0;
    }
    return s;
  }

  void DoStep(const Eigen::VectorXd& a, JacoStepOutcome* out) override {
    const double x_before = world_.ObjectPos().x();
    if (!RunSimulation(a, out)) return;
    const HitStep s = Evaluate(x_before);
    out->terms = {{"ctrl", world_.ControlPenalty(a, config_.ctrl_reward)},
                  {"hit", s.hit_term},
                  {"x_vel", s.x_vel_term},
                  {"target", s.target_term},
                  {"return", 0.0},
                  {"success_bonus", s.success_term}};
    out->success = s.success;
    out->terminated = s.done;
  }

  bool hit_box_ = false, hit_target_ = false;
  double min_dist_target_ = 5.0;
};

}  // namespace

constinit const PrimitiveFactory kJacoTossTask = FactoryOf<JacoToss>(JacoTossSpec);
constinit const PrimitiveFactory kJacoHitTask = FactoryOf<JacoHit>(JacoHitSpec);

}  // namespace sb::tasks
