// JacoCatch-v1 (tasks.md 7.2; paper section 4.3 "catching") and JacoKeepCatch-v1 (7.6).
// Catch reward = ctrl + catch + hold: catch = 100 and hold = 4 * (1 - |(0.5, 0.2, 0.2) - box|)
// on every step with the box in the hand (< 0.06 m) and in the air (> 0.05 m). Success (and the
// end) at the 50th such step; the box on the ground (z <= 0.05) ends the episode as a failure.
// The throw: after 10 random steps, 110 N toward base_point + (0.4 + U(0, 0.1), 0.3 + U(0, 0.1),
// 1) for one env step of a random action.
// KeepCatch: five catches; after each the next box hangs at (0, 2, 1.5) for 49 steps and is
// thrown on the 50th; the hold target is (0, 0.2, 0.2); a drop ends the episode. Sparse reward
// (default): 1 per catch.
#include "tasks/jaco_catch.h"

#include "env/config.h"
#include "tasks/jaco_action_priors.h"
#include "tasks/jaco_completion.h"
#include "tasks/jaco_kinematics.h"
#include "tasks/jaco_scripted_catch.h"
#include "tasks/jaco_task.h"
#include "tasks/task_config.h"

namespace sb::tasks {

namespace {

constexpr int kVersion = 2;
constexpr double kOnGroundHeight = 0.05;  // m, box centre at or below: on the ground (7.2)

const Eigen::Vector3d kThrowStart(0.0, 2.0, 1.5);

// A box that hangs still at its stored pose until its throw (jaco-repetitive-catch's next boxes,
// jaco-catch's still_wait_max): restored before every step's simulation.
struct HangingBox {
  Eigen::VectorXd q, v;  // the box's pose (7) and velocity (6)
  void Store(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel) {
    q = qpos.tail(7);
    v = qvel.tail(6);
  }
  void Restore(JacoWorld& w) const {
    Eigen::VectorXd wq = w.qpos(), wv = w.qvel();
    wq.tail(7) = q;
    wv.tail(6) = v;
    w.SetState(wq, wv);
  }
};

// The Catch throw (tasks.md 7.2) aimed at base_point + (0.4 + U(0, 0.1), 0.3 + U(0, 0.1), 1): the
// middle of those ranges, and no random action, when rng is null. False on divergence.
bool ThrowFromStart(JacoWorld& w, Rng* rng) {
  const double dx = 0.4 + (rng != nullptr ? rng->Uniform(0.0, 0.1) : 0.05);
  const double dy = 0.3 + (rng != nullptr ? rng->Uniform(0.0, 0.1) : 0.05);
  return w.Throw(rng, dx, dy);
}

// in_hand / in_air / on_ground and the catch terms of one step
struct CatchStep {
  bool held = false, on_ground = false;
  double catch_term = 0.0, hold_term = 0.0;
};
CatchStep EvalCatch(const JacoWorld& w, const Eigen::Vector3d& hold_target, double catch_reward,
                    double hold_reward) {
  CatchStep s;
  const Eigen::Vector3d box = w.ObjectPos();
  const bool in_hand = (box - w.HandPos()).norm() < kInHandDistance;
  s.on_ground = box.z() <= kOnGroundHeight;
  s.held = in_hand && !s.on_ground;
  if (s.held) {
    s.catch_term = catch_reward;
    s.hold_term = hold_reward * (1.0 - (hold_target - box).norm());
  }
  return s;
}

JacoCatchConfig ResolveCatch(const TaskOptions& options) {
  JacoCatchConfig c = ConfigFrom<JacoCatchConfig>(options);
  CheckDemoStartKeys("jaco-catch", c.demo_start_keys());
  if (!(c.still_throw_prob >= 0.0 && c.still_throw_prob <= 1.0))
    throw InputError("jaco-catch: still_throw_prob " + std::to_string(c.still_throw_prob) +
                     " must be in [0, 1]");
  if (c.still_wait_max < 0)
    throw InputError("jaco-catch: still_wait_max " + std::to_string(c.still_wait_max) +
                     " must be >= 0");
  if (c.still_wait_max > 0 && c.demo_start_prob > 0.0)
    throw InputError("jaco-catch: still_wait_max " + std::to_string(c.still_wait_max) +
                     " with demo_start_prob " + std::to_string(c.demo_start_prob) +
                     ": the scripted catch starts at the throw; use one of them");
  return c;
}

env::EnvSpec JacoCatchSpec(const TaskOptions& options) {
  env::EnvSpec spec = MakeJacoSpec("jaco-catch", kVersion,
                                   ConfigFrom<JacoCatchConfig>(options).max_episode_steps, true);
  spec.action_priors = JacoCatchActionPriors();
  return spec;
}

env::EnvSpec JacoKeepCatchSpec(const TaskOptions& options) {
  return MakeJacoSpec("jaco-repetitive-catch", kVersion,
                      ConfigFrom<JacoKeepCatchConfig>(options).max_episode_steps, true,
                      {"jaco-catch"});
}

class JacoCatch final : public JacoDemoTask<JacoCatchConfig> {
 public:
  explicit JacoCatch(const TaskOptions& options)
      : JacoDemoTask(ResolveCatch(options), JacoCatchSpec(options), JacoScene(JacoXml::kPick), true,
                     options.randomize) {
    Reset(0);
  }
  std::vector<std::string> RewardTermNames() const override { return {"ctrl", "catch", "hold"}; }

 private:
  bool DoReset() override {
    AddInitNoise(config_.init_randomness);
    Eigen::VectorXd q = world_.qpos(), v = world_.qvel();
    q.segment<3>(9) = kThrowStart;  // the quaternion keeps its noise
    world_.SetState(q, v);
    hold_ = 0;
    hang_steps_ = 0;
    // drawn only when on, so the reference's reset keeps its stream
    const bool still = config_.still_throw_prob > 0.0 && randomize_ &&
                       Uniform(0.0, 1.0) < config_.still_throw_prob;
    if (!still && !PreSteps(config_.random_steps)) return false;
    // drawn only when on, as above; h hanging steps, then the throw on step h + 1
    const int hanging = still && config_.still_wait_max > 0
                            ? static_cast<int>(rng_.UniformInt(config_.still_wait_max + 1))
                            : 0;
    if (hanging > 0) {
      hang_steps_ = hanging + 1;
      hanging_.Store(world_.qpos(), world_.qvel());
      return true;
    }
    if (!ThrowFromStart(world_, randomize_ ? &rng_ : nullptr)) return false;
    // a box the scripted catch drops is left on the ground: that episode ends at its first step
    return MaybeStartAlongDemo<ScriptedCatch>(
               [this] { return !(world_.ObjectPos().z() > kOnGroundHeight); },
               [] { return false; }) != DemoStart::kDiverged;
  }
  void DoStep(const Eigen::VectorXd& a, JacoStepOutcome* out) override {
    // a hanging box: restored before each of its steps, thrown after the last (as KeepCatch)
    if (hang_steps_ > 0) {
      hanging_.Restore(world_);
      if (--hang_steps_ == 0 && !ThrowFromStart(world_, randomize_ ? &rng_ : nullptr)) {
        out->diverged = true;
        return;
      }
    }
    if (!RunSimulation(a, out)) return;
    const CatchStep s =
        EvalCatch(world_, {0.5, 0.2, 0.2}, config_.catch_reward, config_.hold_reward);
    if (s.held) ++hold_;
    out->success = s.held && hold_ == config_.hold_duration;
    out->terminated = s.on_ground || out->success;
    out->terms = {{"ctrl", world_.ControlPenalty(a, config_.ctrl_reward)},
                  {"catch", s.catch_term},
                  {"hold", s.hold_term}};
  }
  int hold_ = 0;
  int hang_steps_ = 0;  // env steps the box still hangs, the throw's included
  HangingBox hanging_;
};

class JacoKeepCatch final : public JacoRepetitiveTask<JacoKeepCatchConfig> {
 public:
  explicit JacoKeepCatch(const TaskOptions& options)
      : JacoRepetitiveTask(ConfigFrom<JacoKeepCatchConfig>(options), JacoKeepCatchSpec(options),
                           JacoScene(JacoXml::kPick), options, HoldCompletion::kCatch) {
    Reset(0);
  }
  std::vector<std::string> RewardTermNames() const override {
    if (!dense_) return {"subgoal"};
    return {"ctrl", "catch", "hold"};
  }

 private:
  void NewBox() {
    Eigen::VectorXd q = world_.qpos(), v = world_.qvel();
    const double r = config_.init_randomness;
    q.segment<3>(9) = kThrowStart;
    q.segment<4>(12) << 1.0, 0.0, 0.0, 0.0;
    for (int i = 12; i < 16; ++i) q[i] += Uniform(-r, r);
    for (int i = 9; i < 15; ++i) v[i] = randomize_ ? Uniform(-r, r) : 0.0;
    world_.SetState(q, v);
    box_.Store(q, v);
    t_ = 0;
    hold_ = 0;
  }
  bool DoReset() override {
    AddInitNoise(config_.init_randomness);
    NewBox();
    ep_t_ = 0;
    success_count_ = 0;
    return true;  // no throw at reset (7.6)
  }
  void DoStep(const Eigen::VectorXd& a, JacoStepOutcome* out) override {
    ++t_;
    ++ep_t_;
    if (ep_t_ == 1 || (ep_t_ != t_ && t_ == config_.wait)) {
      box_.Restore(world_);
      if (!ThrowFromStart(world_, randomize_ ? &rng_ : nullptr)) {
        out->diverged = true;
        return;
      }
    } else if (ep_t_ != t_ && t_ < config_.wait) {
      box_.Restore(world_);  // the next box hangs still
    }
    if (!RunSimulation(a, out)) return;
    const CatchStep s =
        EvalCatch(world_, {0.0, 0.2, 0.2}, config_.catch_reward, config_.hold_reward);
    bool terminated = s.on_ground, new_box = s.on_ground;
    bool success = false;
    if (s.held && ++hold_ == config_.hold_duration) {
      success = true;
      new_box = true;
      if (++success_count_ >= config_.max_success) terminated = true;
    }
    if (dense_)
      out->terms = {{"ctrl", world_.ControlPenalty(a, config_.ctrl_reward)},
                    {"catch", s.catch_term},
                    {"hold", s.hold_term}};
    else
      out->terms = {{"subgoal", success ? 1.0 : 0.0}};
    out->success = success;
    out->terminated = terminated;
    if (new_box && !terminated) {
      out->obs_override = Observe(false);
      NewBox();
    }
  }
  HangingBox box_;  // the waiting box
  int t_ = 0, ep_t_ = 0, hold_ = 0;
};

}  // namespace

constinit const PrimitiveFactory kJacoCatchTask = FactoryOf<JacoCatch>(JacoCatchSpec);
constinit const ComplexFactory kJacoKeepCatchTask = FactoryOf<JacoKeepCatch>(JacoKeepCatchSpec);

}  // namespace sb::tasks
