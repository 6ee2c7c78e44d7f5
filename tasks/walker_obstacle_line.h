#pragma once
// What Walker2dHurdle and Walker2dObstacleCourse share around their obstacle line (tasks.md 4.7,
// 4.8): the track, the pass log and the meta-policy's last stage; the stage catching up with the
// walker before a meta decision; the primitives' completion tests; the obstacle observation; the
// step up to the task's own terms; and the reward, the reference's nine dense terms or the sparse
// subgoal per pass.
#include <string>
#include <utility>
#include <vector>

#include "common/error.h"
#include "env/config.h"
#include "tasks/task_config.h"
#include "tasks/walker_completion.h"
#include "tasks/walker_obstacles.h"
#include "tasks/walker_task.h"

namespace sb::tasks {

// The task's config with its overrides, checked: an InputError naming `task` unless
// 1 <= max_success <= 5 (`obstacles` says what the five are, "curbs" or "obstacles").
template <class Config>
Config ResolveObstacleLineConfig(const TaskOptions& options, const std::string& task,
                                 const std::string& obstacles) {
  Config c = ConfigFrom<Config>(options);
  if (c.max_success < 1 || c.max_success > 5)
    throw InputError(task + ": max_success " + std::to_string(c.max_success) +
                     " outside [1, 5] (five " + obstacles + ")");
  return c;
}

// The scene with the obstacles, their curbs c.curb_height (half height) tall.
inline WalkerSceneSpec ObstacleLineScene(const WalkerObstacleLineConfig& c) {
  WalkerSceneSpec s;
  s.obstacles = true;
  s.curb_half_height = c.curb_height;
  return s;
}

template <class Config>
class ObstacleLineTask : public ConfiguredTask<WalkerTask<env::ComplexEnv>, Config> {
  using Base = ConfiguredTask<WalkerTask<env::ComplexEnv>, Config>;

 public:
  std::vector<std::string> RewardTermNames() const override {
    if (!dense_) return {"subgoal"};
    return ObstacleDenseTermNames();
  }
  // The completion tests of the spec's primitives, in its order: walker-forward, walker-jump and
  // (the obstacle course's) walker-crawl.
  bool PrimitiveDone(int p, const Eigen::VectorXd& obs, bool init) override {
    const int n = static_cast<int>(this->spec_.primitives.size());
    SB_CHECK(p >= 0 && p < n,
             this->spec_.task << ": primitive index " << p << " outside [0, " << n << ")");
    if (p == kLineForward) return ForwardDone(obs);
    return (p == kLineJump ? jump_done_ : crawl_done_).Update(obs, init);
  }

 protected:
  using Base::config_;
  using Base::world_;
  using typename Base::WalkerStep;

  ObstacleLineTask(env::EnvSpec spec, const WalkerSceneSpec& scene, const TaskOptions& options,
                   const Config& config)
      : Base(config, std::move(spec), scene, options.randomize), dense_(options.dense_reward) {}

  // Advances the stage if the walker is past the current obstacle, as the reference refreshes
  // its obstacle observation before each meta-policy decision.
  void AdvanceStageToWalker() { track_.Update(world_.Frames().x_agent()); }

  void WriteExtraObservation(Eigen::Ref<Eigen::VectorXd> extra) const override {
    extra = track_.Observe(world_.Frames().x_agent());
  }

  // The end of DoReset: the episode's track, the pass log and the meta stage afresh, the noise.
  void StartLine(ObstacleTrack track) {
    track_ = std::move(track);
    passes_.Reset();
    meta_stage_ = -1;
    this->AddCommonNoise(config_.init_randomness);
  }

  struct LineStep : WalkerStep {
    PassLog::Pass passed;
  };
  // The step up to the task's own terms: the pass clock, the stage before and after the
  // simulation, the next push, the motion and the pass. False if the simulation diverged.
  bool StepAlongLine(const Eigen::VectorXd& a, StepOutcome* out, LineStep* s) {
    passes_.Tick();
    s->before = world_.Frames();
    track_.Update(s->before.x_agent());
    const int stage_before = track_.stage();
    if (!this->RunSimulation(a, out)) return false;
    s->after = world_.Frames();
    track_.Update(s->after.x_agent());
    const int stage_after = track_.stage();
    this->RedrawPush(config_);
    s->m = ComputeMotion(s->before, s->after, config_.y_vel_limit);
    s->passed = passes_.Record(stage_before, stage_after, track_.num_real(), s->after.x, kWalkerDt,
                               config_.min_interval_speed, config_.max_success);
    return true;
  }

  // A contact with `touched` costs the collision penalty and, with done_when_collide, ends the
  // episode.
  double Collision(bool touched, bool* terminated) const {
    if (!touched) return 0.0;
    if (config_.done_when_collide) *terminated = true;
    return -config_.collision_penalty;
  }

  // The step's terms (dense: the nine, with the task's height, pass, collision and jump), success
  // on a pass.
  void Finish(const Eigen::VectorXd& a, const LineStep& s, double height, double pass,
              double collision, double jump, bool terminated, StepOutcome* out) const {
    out->terms = dense_
                     ? ObstacleDenseTerms(ObstacleWeightsOf(config_), ActionSquaredNorm(a), s.m.v,
                                          s.m.nz, s.m.foot_vel, height, pass, collision, jump)
                     : env::RewardTerms{{"subgoal", s.passed.passed ? 1.0 : 0.0}};
    out->success = s.passed.passed;
    out->terminated = terminated;
  }

  bool dense_;
  ObstacleTrack track_;
  PassLog passes_;
  int meta_stage_ = -1;

 private:
  enum { kLineForward = 0, kLineJump = 1 };  // then walker-crawl
  ObstacleCompletion jump_done_, crawl_done_;
};

}  // namespace sb::tasks
