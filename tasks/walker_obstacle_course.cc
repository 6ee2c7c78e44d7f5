// Walker2dObstacleCourse-v1 (tasks.md 4.8; paper section 4.2): pass three curbs and two
// ceilings.
// Dense reward = alive - ctrl * |a|^2 + x_vel * vclip(v) + angle * cos(pitch) + height + pass
//                + collision - foot * ankle speed + jump, where height = -2 |1.1 - delta_h| only
//                near a ceiling and pass/jump crossing bonuses count only for a current curb.
// Sparse reward (default) = 1 per obstacle passed.
// Terminated on any obstacle contact, below 0.3 m near a ceiling or 0.8 m elsewhere, when a pass
// comes too slowly, or at the fifth pass.
#include "tasks/walker_obstacle_course.h"

#include "env/config.h"
#include "tasks/task_config.h"
#include "tasks/walker_obstacle_line.h"
#include "tasks/walker_task.h"

namespace sb::tasks {

int ObstacleCourseNextPrimitive(int stage, ObstacleKind current, int* last_stage) {
  if (stage != *last_stage) {
    *last_stage = stage;
    return kCourseForward;
  }
  return current == ObstacleKind::kCurb ? kCourseJump : kCourseCrawl;
}

std::array<ObstacleKind, 5> ObstacleKindsFromPermutation(const std::array<int, 5>& permutation) {
  std::array<ObstacleKind, 5> kinds;
  kinds.fill(ObstacleKind::kCurb);
  kinds.at(permutation[3]) = ObstacleKind::kCeiling;
  kinds.at(permutation[4]) = ObstacleKind::kCeiling;
  return kinds;
}

namespace {

constexpr int kVersion = 3;
constexpr int kNumSlots = 5;
constexpr double kCurbHalfThickness = 0.1;  // m
constexpr double kSentinelX = 100.0;        // m, the entry after the last obstacle
constexpr double kSentinelHalfSize = 1.0;   // m

WalkerObstacleCourseConfig ResolveConfig(const TaskOptions& options) {
  return ResolveObstacleLineConfig<WalkerObstacleCourseConfig>(options, "walker-obstacle-course",
                                                               "obstacles");
}

env::EnvSpec SpecOf(const WalkerObstacleCourseConfig& c) {
  return MakeWalkerSpec("walker-obstacle-course", kVersion, c.max_episode_steps, {{"curb", 2}},
                        {"walker-forward", "walker-jump", "walker-crawl"});
}

WalkerSceneSpec Scene(const WalkerObstacleCourseConfig& c) {
  WalkerSceneSpec s = ObstacleLineScene(c);
  s.ceiling_half_length = c.ceil_size;
  return s;
}

env::EnvSpec WalkerObstacleCourseSpec(const TaskOptions& options) {
  return SpecOf(ResolveConfig(options));
}

class WalkerObstacleCourse final : public ObstacleLineTask<WalkerObstacleCourseConfig> {
 public:
  explicit WalkerObstacleCourse(const TaskOptions& options)
      : WalkerObstacleCourse(options, ResolveConfig(options)) {}

  // The rule reads the task's own state, not its arguments, and changes it: the obstacle stage
  // catches up with the walker and the last decided stage is kept (env::ComplexEnv).
  int NextPrimitive(const Eigen::VectorXd& /*obs*/, int /*prev*/) override {
    AdvanceStageToWalker();
    return ObstacleCourseNextPrimitive(track_.stage(), track_.current().kind, &meta_stage_);
  }

 private:
  // The configuration is resolved (and validated) once, by the public constructor.
  WalkerObstacleCourse(const TaskOptions& options, const WalkerObstacleCourseConfig& config)
      : ObstacleLineTask(SpecOf(config), Scene(config), options, config) {
    Reset(0);
  }

  bool DoReset() override {
    // a random permutation (Fisher-Yates from raw engine bits), then the slot centres
    std::array<int, kNumSlots> perm = {0, 1, 2, 3, 4};
    if (randomize_)
      for (int i = kNumSlots - 1; i > 0; --i)
        std::swap(perm[i], perm[rng_.UniformInt(static_cast<uint64_t>(i) + 1)]);
    const std::array<ObstacleKind, kNumSlots> kinds = ObstacleKindsFromPermutation(perm);
    std::vector<Obstacle> obstacles;
    int next_curb = 0, next_ceiling = 0;
    for (int i = 0; i < kNumSlots; ++i) {
      const double x = config_.first_slot_x + config_.slot_spacing * i +
                       Uniform(-config_.obs_randomness, config_.obs_randomness);
      if (kinds[i] == ObstacleKind::kCurb) {
        const physics::BodyId body = world_.curb(next_curb++);
        obstacles.push_back({x, kCurbHalfThickness, ObstacleKind::kCurb, body});
        world_.Place(body, x, config_.curb_height);
      } else {
        const physics::BodyId body = world_.ceiling(next_ceiling++);
        obstacles.push_back({x, config_.ceil_size, ObstacleKind::kCeiling, body});
        world_.Place(body, x, config_.ceil_height);
      }
    }
    obstacles.push_back({kSentinelX, kSentinelHalfSize, ObstacleKind::kCurb, -1});
    ObstacleTrackRules rules;
    rules.detect_dist = config_.ob_detect_dist;
    rules.detect_inclusive = false;
    rules.curb_pass_margin = config_.success_dist_after_curb;
    rules.ceiling_pass_margin = config_.ceiling_pass_margin;
    StartLine(ObstacleTrack(std::move(obstacles), kNumSlots, rules));
    return true;
  }

  bool NearCeiling(double x) const {
    for (const Obstacle& o : track_.obstacles())
      if (o.kind == ObstacleKind::kCeiling &&
          o.x - config_.ceil_size - config_.ob_detect_dist < x &&
          x < o.x + config_.ceil_size + config_.ob_detect_dist)
        return true;
    return false;
  }

  void DoStep(const Eigen::VectorXd& a, StepOutcome* out) override {
    LineStep s;
    if (!StepAlongLine(a, out, &s)) return;
    bool terminated = s.passed.terminates;
    double pass = s.passed.passed ? config_.pass_reward : 0.0, jump = 0.0;
    const double collision = Collision(
        world_.TouchesAny(world_.curbs()) || world_.TouchesAny(world_.all_ceilings()), &terminated);
    const bool near_ceiling = NearCeiling(s.after.x);
    const double height =
        near_ceiling ? -config_.height_reward * std::abs(kTargetDeltaH - s.m.delta_h) : 0.0;
    const Obstacle& current = track_.current();
    if (current.kind == ObstacleKind::kCurb)
      AddCurbCrossingBonus(current.x, kCurbHalfThickness, s.before.foot_x(), s.after.foot_x(),
                           s.before.x, s.after.x, s.m.y_vel, config_.pass_reward,
                           config_.jump_reward, &pass, &jump);
    const double fall_height = near_ceiling ? config_.min_height_near_ceiling : config_.min_height;
    if (s.m.height < fall_height) terminated = true;
    Finish(a, s, height, pass, collision, jump, terminated, out);
  }
};

}  // namespace

constinit const ComplexFactory kWalkerObstacleCourseTask =
    FactoryOf<WalkerObstacleCourse>(WalkerObstacleCourseSpec);

}  // namespace sb::tasks
