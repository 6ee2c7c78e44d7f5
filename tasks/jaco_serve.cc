// JacoServe-v1 (tasks.md 7.7; paper section 4.3 "serving"), in the reference's step order.
// The ball is in the air above 0.07 m, in the hand within 0.10 m of the hand point, touched
// ("hit") within 0.12 m. Toss phase as jaco-toss (guide, pick, release, apex); failures: the
// ball dropped after a pick, carried above 0.7 m, an apex not within 0.1 m of 2 m. Once it
// falls, the toss counts as good (success_toss, latched) if it comes down within 0.1 m of
// (0.4, 0.3) in x and y. Hit phase as jaco-hit: a touch away from 1 m height ends the episode;
// after a good touch the ball reaching 0.2 m from the target is the success (and the end); the
// ball landing after the hit ends it with partial credit.
// Sparse reward (default): subgoal = 1 on the step the target is hit (max 1 per episode; the
// reference's sparse reward also pays 1 on every step after a good toss, docs/tasks_jaco.md).
// Dense (TaskOptions::dense_reward): the reference's twelve terms; the return term is the
// reference's dead code (always 0).
#include "tasks/jaco_serve.h"

#include <algorithm>
#include <cmath>

#include "env/config.h"
#include "tasks/jaco_completion.h"
#include "tasks/jaco_task.h"
#include "tasks/jaco_toss_phase.h"
#include "tasks/task_config.h"

namespace sb::tasks {

namespace {

constexpr int kVersion = 2;
const Eigen::Vector2d kTossSpot(0.4, 0.3);  // m, the ball's nominal start in x, y

JacoServeConfig ResolveConfig(const TaskOptions& options) {
  JacoServeConfig c = ConfigFrom<JacoServeConfig>(options);
  if (!(c.release_height < c.max_height))
    throw InputError("jaco-serve: release_height " + std::to_string(c.release_height) +
                     " must be below max_height " + std::to_string(c.max_height));
  return c;
}

env::EnvSpec JacoServeSpec(const TaskOptions& options) {
  return MakeJacoSpec("jaco-serve", kVersion, ResolveConfig(options).max_episode_steps, false,
                      {"jaco-toss", "jaco-hit"});
}

class JacoServe final : public ConfiguredTask<JacoTask<env::ComplexEnv>, JacoServeConfig> {
 public:
  explicit JacoServe(const TaskOptions& options)
      : ConfiguredTask(ResolveConfig(options), JacoServeSpec(options), JacoScene(JacoXml::kServe),
                       /*with_rot=*/false, options.randomize),
        dense_(options.dense_reward) {
    Reset(0);
  }

  std::vector<std::string> RewardTermNames() const override {
    if (!dense_) return {"subgoal"};
    return {"ctrl",  "guide",  "pick",   "release",       "up",          "pos_stable", "hit",
            "x_vel", "target", "return", "success_bonus", "success_toss"};
  }
  int NextPrimitive(const Eigen::VectorXd& obs, int prev) override {
    return ServeNextPrimitive(toss_.released());
  }
  bool PrimitiveDone(int p, const Eigen::VectorXd& obs, bool init) override {
    SB_CHECK(p == kServeToss || p == kServeHit,
             "jaco-serve: primitive index " << p << " outside [0, 2)");
    if (p == kServeToss) return TossDone(obs, config_.release_height);
    return HitDone(obs, target());
  }
  Eigen::Vector3d target() const { return world_.sim().BodyPose(world_.target()).p; }

 private:
  bool DoReset() override {
    const JacoServeConfig& c = config_;
    AddInitNoise(c.init_randomness);
    Eigen::VectorXd q = world_.qpos(), v = world_.qvel();
    q[9] = kTossSpot.x() + Uniform(-c.random_box, c.random_box);
    q[10] = kTossSpot.y() + Uniform(-c.random_box, c.random_box);
    q[11] = kBallRadius;  // no extra velocity noise on the ball (unlike toss)
    world_.SetState(q, v);
    world_.sim().SetStaticPose(world_.release_point(), At({0.1, 0.1, c.release_height}));
    world_.sim().SetStaticPose(world_.max_point(), At({0.1, 0.1, c.max_height}));
    world_.sim().SetStaticPose(world_.target(), At({0.4, 2.0, c.target_height}));
    success_toss_ = hit_box_ = hit_target_ = false;
    // why: the reference computes prev_d from the previous episode's boxtop (tasks.md 9.9);
    // that would carry state across episodes, so this uses the current one
    toss_.Reset(q.segment<3>(9) + Eigen::Vector3d(0, 0, kBallRadius), world_.HandPos());
    min_dist_target_ = 5.0;
    return true;  // no random steps
  }

  void DoStep(const Eigen::VectorXd& a, JacoStepOutcome* out) override {
    const JacoServeConfig& c = config_;
    const double x_before = world_.ObjectPos().x();
    if (!RunSimulation(a, out)) return;
    const Eigen::Vector3d ball = world_.ObjectPos();
    const double z = ball.z();
    const double d = (ball - world_.HandPos()).norm();
    const bool in_air = z > kBallRadius + 0.03, on_ground = z < kBallRadius + 0.03;
    const bool in_hand = d < 0.10, hit = d < 0.12;
    const double x_vel = (ball.x() - x_before) / kJacoDt;
    double stable = 0, hit_term = 0, x_vel_term = 0, target_term = 0, success_term = 0,
           toss_term = 0;
    bool success = false;

    // toss phase: guide, pick, failures, release, apex (as jaco-toss)
    BallState b;
    b.z = z;
    b.in_hand = in_hand;
    b.in_air = in_air;
    b.d_top = (world_.HandPos() - toss_.ball_top()).norm();
    const TossTerms t = toss_.Step(c, b);
    bool done = t.done;
    const bool falling = toss_.falling();
    const double l1 = std::abs(ball.x() - kTossSpot.x()) + std::abs(ball.y() - kTossSpot.y());
    if (toss_.picked() && !hit_box_) stable = -c.pos_stable_reward * (l1 - 0.5);
    // a good toss: re-checked until it holds or the ball is touched
    if (falling && !hit_box_ && !success_toss_ && (z < 0.9 || hit)) {
      success_toss_ =
          std::abs(ball.x() - kTossSpot.x()) < 0.1 && std::abs(ball.y() - kTossSpot.y()) < 0.1;
      if (success_toss_) toss_term = c.success_toss_reward;
    }
    // hit phase (as jaco-hit)
    if (falling && hit && !hit_box_) {
      hit_term = c.hit_reward * (1.0 - std::abs(z - c.hit_height));
      if (std::abs(z - c.hit_height) < c.hit_threshold) {
        hit_box_ = true;
        hit_term += c.hit_reward;
      } else {
        done = true;  // touched at the wrong height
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
    if (hit_box_ && on_ground) {
      done = true;
      if (!hit_target_) target_term = c.target_reward * (2.0 - min_dist_target_) / 2.0;
    }

    if (dense_)
      out->terms = {{"ctrl", world_.ControlPenalty(a, c.ctrl_reward)},
                    {"guide", t.guide},
                    {"pick", t.pick},
                    {"release", t.release},
                    {"up", t.up},
                    {"pos_stable", stable},
                    {"hit", hit_term},
                    {"x_vel", x_vel_term},
                    {"target", target_term},
                    {"return", 0.0},
                    {"success_bonus", success_term},
                    {"success_toss", toss_term}};
    else
      out->terms = {{"subgoal", success ? 1.0 : 0.0}};
    out->success = success;
    out->terminated = done;
  }

  bool dense_;
  TossPhase toss_;
  double min_dist_target_ = 5.0;
  bool success_toss_ = false;
  bool hit_box_ = false, hit_target_ = false;
};

}  // namespace

constinit const ComplexFactory kJacoServeTask = FactoryOf<JacoServe>(JacoServeSpec);

}  // namespace sb::tasks
