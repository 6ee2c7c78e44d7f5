// Walker2dHurdle-v1 (tasks.md 4.7; paper section 4.2): clear five curbs.
// Dense reward = alive - ctrl * |a|^2 + x_vel * vclip(v) + angle * cos(pitch)
//                - height * |1.1 - delta_h| + pass + collision - foot * ankle speed + jump
//                (the reference's nine terms). Sparse reward (default) = 1 per curb passed.
// A curb is passed when x_agent is 1.5 m beyond its back face (the stage advances); passing
// more slowly than min_interval_speed on average since the last pass ends the episode (but the
// pass still counts). Terminated on a curb contact, below min_height, or at the fifth pass.
#include "tasks/walker_hurdle.h"

#include "env/config.h"
#include "tasks/task_config.h"
#include "tasks/walker_obstacle_line.h"
#include "tasks/walker_obstacles.h"
#include "tasks/walker_task.h"

namespace sb::tasks {

int HurdleNextPrimitive(int stage, int* last_stage) {
  if (stage != *last_stage) {
    *last_stage = stage;
    return kHurdleForward;
  }
  return kHurdleJump;
}

namespace {

constexpr int kVersion = 3;
constexpr double kCurbHalfThickness = 0.1;  // m
constexpr double kSentinelX = 1000.0;       // m, the entry after the last curb
constexpr double kSentinelHalfSize = 1.0;   // m

WalkerHurdleConfig ResolveConfig(const TaskOptions& options) {
  return ResolveObstacleLineConfig<WalkerHurdleConfig>(options, "walker-hurdle", "curbs");
}

env::EnvSpec SpecOf(const WalkerHurdleConfig& c) {
  return MakeWalkerSpec("walker-hurdle", kVersion, c.max_episode_steps, {{"curb", 2}},
                        {"walker-forward", "walker-jump"});
}

env::EnvSpec WalkerHurdleSpec(const TaskOptions& options) { return SpecOf(ResolveConfig(options)); }

class WalkerHurdle final : public ObstacleLineTask<WalkerHurdleConfig> {
 public:
  explicit WalkerHurdle(const TaskOptions& options)
      : WalkerHurdle(options, ResolveConfig(options)) {}

  // The rule reads the task's own state, not its arguments, and changes it: the curb stage
  // catches up with the walker and the last decided stage is kept (env::ComplexEnv).
  int NextPrimitive(const Eigen::VectorXd& /*obs*/, int /*prev*/) override {
    AdvanceStageToWalker();
    return HurdleNextPrimitive(track_.stage(), &meta_stage_);
  }

 private:
  // The configuration is resolved (and validated) once, by the public constructor.
  WalkerHurdle(const TaskOptions& options, const WalkerHurdleConfig& config)
      : ObstacleLineTask(SpecOf(config), ObstacleLineScene(config), options, config) {
    Reset(0);
  }

  bool DoReset() override {
    std::vector<Obstacle> curbs;
    for (int i = 0; i < WalkerWorld::kNumCurbs; ++i) {
      const double x = config_.first_curb_x + config_.curb_spacing * i +
                       Uniform(-config_.curb_randomness, config_.curb_randomness);
      curbs.push_back({x, kCurbHalfThickness, ObstacleKind::kCurb, world_.curb(i)});
      world_.Place(world_.curb(i), x, config_.curb_height);
    }
    curbs.push_back({kSentinelX, kSentinelHalfSize, ObstacleKind::kCurb, -1});
    ObstacleTrackRules rules;
    rules.detect_dist = config_.curb_detect_dist;
    rules.detect_inclusive = true;
    rules.curb_pass_margin = config_.success_dist_after_curb;
    StartLine(ObstacleTrack(std::move(curbs), WalkerWorld::kNumCurbs, rules));
    return true;
  }

  void DoStep(const Eigen::VectorXd& a, StepOutcome* out) override {
    LineStep s;
    if (!StepAlongLine(a, out, &s)) return;
    bool terminated = s.passed.terminates;
    double pass = s.passed.passed ? config_.pass_reward : 0.0, jump = 0.0;
    const double collision = Collision(world_.TouchesAny(world_.curbs()), &terminated);
    for (const Obstacle& o : track_.obstacles())
      AddCurbCrossingBonus(o.x, kCurbHalfThickness, s.before.foot_x(), s.after.foot_x(), s.before.x,
                           s.after.x, s.m.y_vel, config_.pass_reward, config_.jump_reward, &pass,
                           &jump);
    if (s.m.height < config_.min_height) terminated = true;
    const double height = -config_.height_reward * std::abs(kTargetDeltaH - s.m.delta_h);
    Finish(a, s, height, pass, collision, jump, terminated, out);
  }
};

}  // namespace

constinit const ComplexFactory kWalkerHurdleTask = FactoryOf<WalkerHurdle>(WalkerHurdleSpec);

}  // namespace sb::tasks
