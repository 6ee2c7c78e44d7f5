// Walker2dHurdle-v1 (tasks.md 4.7; paper section 4.2): clear five curbs.
// Dense reward = alive - ctrl * |a|^2 + x_vel * vclip(v) + angle * cos(pitch)
//                - height * |1.1 - delta_h| + pass + collision - foot * ankle speed + jump
//                (the reference's nine terms). Sparse reward (default) = 1 per curb passed.
// A curb is passed when x_agent is 1.5 m beyond its back face (the stage advances); passing
// more slowly than min_interval_speed on average since the last pass ends the episode (but the
// pass still counts). Terminated on a curb contact, below min_height, or at the fifth pass.
#include "tasks/walker_hurdle.h"

#include "env/config.h"
#include "tasks/walker_completion.h"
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
  WalkerHurdleConfig c;
  env::ApplyOverrides(options.overrides, &c);
  if (c.max_success < 1 || c.max_success > 5)
    throw InputError("walker-hurdle: max_success " + std::to_string(c.max_success) +
                     " outside [1, 5] (five curbs)");
  return c;
}

env::EnvSpec SpecOf(const WalkerHurdleConfig& c) {
  return MakeWalkerSpec("walker-hurdle", kVersion, c.max_episode_steps, {{"curb", 2}},
                        {"walker-forward", "walker-jump"});
}

WalkerSceneSpec Scene(const WalkerHurdleConfig& c) {
  WalkerSceneSpec s;
  s.obstacles = true;
  s.curb_half_height = c.curb_height;
  return s;
}

class WalkerHurdle final : public WalkerTask<env::ComplexEnv> {
 public:
  explicit WalkerHurdle(const TaskOptions& options)
      : WalkerHurdle(options, ResolveConfig(options)) {}

  std::vector<std::string> RewardTermNames() const override {
    if (!dense_) return {"subgoal"};
    return ObstacleDenseTermNames();
  }
  std::vector<env::ConfigField> DescribeConfig() const override {
    return env::DescribeConfig(config_);
  }

  // The rule reads the task's own state, not its arguments, and changes it: the curb stage
  // catches up with the walker and the last decided stage is kept (env::ComplexEnv).
  int NextPrimitive(const Eigen::VectorXd& /*obs*/, int /*prev*/) override {
    AdvanceStageToWalker();
    return HurdleNextPrimitive(track_.stage(), &meta_stage_);
  }
  bool PrimitiveDone(int p, const Eigen::VectorXd& obs, bool init) override {
    switch (p) {
      case kHurdleForward:
        return ForwardDone(obs);
      case kHurdleJump:
        return jump_done_.Update(obs, init);
    }
    SB_CHECK(false, "walker-hurdle: primitive index " << p << " outside [0, 2)");
  }

 private:
  // The configuration is resolved (and validated) once, by the public constructor.
  WalkerHurdle(const TaskOptions& options, const WalkerHurdleConfig& config)
      : WalkerTask(SpecOf(config), Scene(config), options.randomize),
        config_(config),
        dense_(options.dense_reward) {
    Reset(0);
  }

  // Advances the curb stage if the walker is past the current curb, as the reference refreshes
  // its curb observation before each meta-policy decision.
  void AdvanceStageToWalker() { track_.Update(world_.Frames().x_agent()); }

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
    track_ = ObstacleTrack(std::move(curbs), WalkerWorld::kNumCurbs, rules);
    passes_.Reset();
    meta_stage_ = -1;
    AddCommonNoise(config_.init_randomness);
    return true;
  }

  void WriteExtraObservation(Eigen::Ref<Eigen::VectorXd> extra) const override {
    extra = track_.Observe(world_.Frames().x_agent());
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
        passes_.Record(stage_before, stage_after, WalkerWorld::kNumCurbs, after.x, kWalkerDt,
                       config_.min_interval_speed, config_.max_success);
    bool terminated = passed.terminates;
    double pass = passed.passed ? config_.pass_reward : 0.0, jump = 0.0;
    double collision = 0.0;
    if (world_.TouchesAny(world_.curbs())) {
      collision = -config_.collision_penalty;
      if (config_.done_when_collide) terminated = true;
    }
    for (const Obstacle& o : track_.obstacles())
      AddCurbCrossingBonus(o.x, kCurbHalfThickness, before.foot_x(), after.foot_x(), before.x,
                           after.x, m.y_vel, config_.pass_reward, config_.jump_reward, &pass,
                           &jump);
    if (m.height < config_.min_height) terminated = true;

    out->terms =
        dense_ ? ObstacleDenseTerms(ObstacleWeightsOf(config_), ActionSquaredNorm(a), m.v, m.nz,
                                    m.foot_vel,
                                    -config_.height_reward * std::abs(kTargetDeltaH - m.delta_h),
                                    pass, collision, jump)
               : env::RewardTerms{{"subgoal", passed.passed ? 1.0 : 0.0}};
    out->success = passed.passed;
    out->terminated = terminated;
  }

  WalkerHurdleConfig config_;
  bool dense_;
  ObstacleTrack track_;
  ObstacleCompletion jump_done_;
  PassLog passes_;
  int meta_stage_ = -1;
};

}  // namespace

env::EnvSpec WalkerHurdleSpec(const TaskOptions& options) { return SpecOf(ResolveConfig(options)); }
std::unique_ptr<env::ComplexEnv> MakeWalkerHurdle(const TaskOptions& options) {
  return std::make_unique<WalkerHurdle>(options);
}

}  // namespace sb::tasks
