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
#include "tasks/walker_completion.h"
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
  WalkerObstacleCourseConfig c;
  env::ApplyOverrides(options.overrides, &c);
  if (c.max_success < 1 || c.max_success > kNumSlots)
    throw InputError("walker-obstacle-course: max_success " + std::to_string(c.max_success) +
                     " outside [1, 5] (five obstacles)");
  return c;
}

env::EnvSpec SpecOf(const WalkerObstacleCourseConfig& c) {
  return MakeWalkerSpec("walker-obstacle-course", kVersion, c.max_episode_steps, {{"curb", 2}},
                        {"walker-forward", "walker-jump", "walker-crawl"});
}

WalkerSceneSpec Scene(const WalkerObstacleCourseConfig& c) {
  WalkerSceneSpec s;
  s.obstacles = true;
  s.curb_half_height = c.curb_height;
  s.ceiling_half_length = c.ceil_size;
  return s;
}

class WalkerObstacleCourse final : public WalkerTask<env::ComplexEnv> {
 public:
  explicit WalkerObstacleCourse(const TaskOptions& options)
      : WalkerObstacleCourse(options, ResolveConfig(options)) {}

  std::vector<std::string> RewardTermNames() const override {
    if (!dense_) return {"subgoal"};
    return ObstacleDenseTermNames();
  }
  std::vector<env::ConfigField> DescribeConfig() const override {
    return env::DescribeConfig(config_);
  }

  // The rule reads the task's own state, not its arguments, and changes it: the obstacle stage
  // catches up with the walker and the last decided stage is kept (env::ComplexEnv).
  int NextPrimitive(const Eigen::VectorXd& /*obs*/, int /*prev*/) override {
    AdvanceStageToWalker();
    return ObstacleCourseNextPrimitive(track_.stage(), track_.current().kind, &meta_stage_);
  }
  bool PrimitiveDone(int p, const Eigen::VectorXd& obs, bool init) override {
    switch (p) {
      case kCourseForward:
        return ForwardDone(obs);
      case kCourseJump:
        return jump_done_.Update(obs, init);
      case kCourseCrawl:
        return crawl_done_.Update(obs, init);
    }
    SB_CHECK(false, "walker-obstacle-course: primitive index " << p << " outside [0, 3)");
  }

 private:
  // The configuration is resolved (and validated) once, by the public constructor.
  WalkerObstacleCourse(const TaskOptions& options, const WalkerObstacleCourseConfig& config)
      : WalkerTask(SpecOf(config), Scene(config), options.randomize),
        config_(config),
        dense_(options.dense_reward) {
    Reset(0);
  }

  // Advances the obstacle stage if the walker is past the current obstacle, as the reference
  // refreshes its obstacle observation before each meta-policy decision.
  void AdvanceStageToWalker() { track_.Update(world_.Frames().x_agent()); }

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
    track_ = ObstacleTrack(std::move(obstacles), kNumSlots, rules);
    passes_.Reset();
    meta_stage_ = -1;
    AddCommonNoise(config_.init_randomness);
    return true;
  }

  void WriteExtraObservation(Eigen::Ref<Eigen::VectorXd> extra) const override {
    extra = track_.Observe(world_.Frames().x_agent());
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
    passes_.Tick();
    const WalkerFrames before = world_.Frames();
    track_.Update(before.x_agent());
    const int stage_before = track_.stage();
    if (!RunSimulation(a, out)) return;
    const WalkerFrames after = world_.Frames();
    track_.Update(after.x_agent());
    const int stage_after = track_.stage();
    world_.ClearWrenches();
    MaybeDisturb(config_.prob_apply_force, config_.apply_force);

    const WalkerMotion m = ComputeMotion(before, after, config_.y_vel_limit);
    const PassLog::Pass passed =
        passes_.Record(stage_before, stage_after, kNumSlots, after.x, kWalkerDt,
                       config_.min_interval_speed, config_.max_success);
    bool terminated = passed.terminates;
    double pass = passed.passed ? config_.pass_reward : 0.0, jump = 0.0;
    double collision = 0.0;
    if (world_.TouchesAny(world_.curbs()) || world_.TouchesAny(world_.all_ceilings())) {
      collision = -config_.collision_penalty;
      if (config_.done_when_collide) terminated = true;
    }
    const bool near_ceiling = NearCeiling(after.x);
    const double height =
        near_ceiling ? -config_.height_reward * std::abs(kTargetDeltaH - m.delta_h) : 0.0;
    const Obstacle& current = track_.current();
    if (current.kind == ObstacleKind::kCurb)
      AddCurbCrossingBonus(current.x, kCurbHalfThickness, before.foot_x(), after.foot_x(), before.x,
                           after.x, m.y_vel, config_.pass_reward, config_.jump_reward, &pass,
                           &jump);
    const double fall_height = near_ceiling ? config_.min_height_near_ceiling : config_.min_height;
    if (m.height < fall_height) terminated = true;

    out->terms = dense_ ? ObstacleDenseTerms(ObstacleWeightsOf(config_), ActionSquaredNorm(a), m.v,
                                             m.nz, m.foot_vel, height, pass, collision, jump)
                        : env::RewardTerms{{"subgoal", passed.passed ? 1.0 : 0.0}};
    out->success = passed.passed;
    out->terminated = terminated;
  }

  WalkerObstacleCourseConfig config_;
  bool dense_;
  ObstacleTrack track_;
  ObstacleCompletion jump_done_, crawl_done_;
  PassLog passes_;
  int meta_stage_ = -1;
};

}  // namespace

env::EnvSpec WalkerObstacleCourseSpec(const TaskOptions& options) {
  return SpecOf(ResolveConfig(options));
}
std::unique_ptr<env::ComplexEnv> MakeWalkerObstacleCourse(const TaskOptions& options) {
  return std::make_unique<WalkerObstacleCourse>(options);
}

}  // namespace sb::tasks
