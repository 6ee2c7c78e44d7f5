#pragma once
// The Jaco tasks' base: SimTask's bookkeeping (tasks/sim_task.h) on a JacoWorld, with the
// observation of tasks.md 6 and the reset noise of tasks.md 7.1.
#include <optional>

#include "tasks/demo_start.h"
#include "tasks/jaco_completion.h"
#include "tasks/jaco_kinematics.h"
#include "tasks/jaco_world.h"
#include "tasks/sim_task.h"
#include "tasks/task_config.h"

namespace sb::tasks {

using JacoStepOutcome = StepOutcome;

template <class Interface>
class JacoTask : public SimTask<Interface, JacoWorld> {
  using Base = SimTask<Interface, JacoWorld>;

 public:
  const JacoWorld& world() const { return this->world_; }

  // qpos (16) and qvel (15) in MuJoCo's layout, or the robot's 9 and 9 (object untouched).
  void SetRobotState(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel) final {
    const std::string& task = this->spec_.task;
    SB_CHECK(qpos.allFinite() && qvel.allFinite(), task << ": non-finite state");
    if (qpos.size() == kJacoNq && qvel.size() == kJacoNv) {
      this->world_.SetState(qpos, qvel);
      return;
    }
    SB_CHECK(qpos.size() == 9 && qvel.size() == 9, task << ": SetRobotState sizes " << qpos.size()
                                                        << ", " << qvel.size()
                                                        << " (expected 16, 15 or 9, 9)");
    Eigen::VectorXd q = this->world_.qpos(), v = this->world_.qvel();
    q.head(9) = qpos;
    v.head(9) = qvel;
    this->world_.SetState(q, v);
  }

 protected:
  JacoTask(env::EnvSpec spec, const JacoSceneSpec& scene, bool with_rot, bool randomize)
      : Base(std::move(spec), scene, randomize), with_rot_(with_rot) {}

  // qpos = qpos0 + U(+-r)^16 and qvel = U(+-r)^15 (tasks.md 7.1 reset step 1), then set.
  void AddInitNoise(double r) {
    Eigen::VectorXd q = this->world_.qpos0(), v = Eigen::VectorXd::Zero(kJacoNv);
    for (int i = 0; i < kJacoNq; ++i) q[i] += this->Uniform(-r, r);
    for (int i = 0; i < kJacoNv; ++i) v[i] += this->Uniform(-r, r);
    this->world_.SetState(q, v);
  }

  // A demonstration start (docs/tasks_jaco.md): `demo`, a scripted controller with Reset(obs)
  // and Act(obs), run from the current state for `steps` env steps; `stop()` is asked before
  // each step and `ended()` after it, either ends the run when it holds. False if the
  // simulation diverged.
  template <class Demo, class Stop, class Ended>
  bool RunDemonstration(Demo& demo, int steps, Stop&& stop, Ended&& ended) {
    Eigen::VectorXd obs = this->Observe(false);
    demo.Reset(obs);
    for (int s = 0; s < steps && !stop(); ++s) {
      if (!this->world_.Simulate(demo.Act(obs))) return false;
      obs = this->Observe(false);
      if (ended()) break;
    }
    return true;
  }

  bool with_rot_ = true;

 private:
  void WriteObservation(Eigen::Ref<Eigen::VectorXd> obs) const final {
    this->world_.Observe(with_rot_, obs);
  }
};

// A Jaco primitive with a demonstration-start curriculum (jaco-pick, -catch, -toss, -hit): its
// Config, a DemoStartConfig, and the kinematics that its scripted controller plans on.
template <class Config>
class JacoDemoTask : public ConfiguredTask<JacoTask<env::Env>, Config> {
 protected:
  JacoDemoTask(Config config, env::EnvSpec spec, const JacoSceneSpec& scene, bool with_rot,
               bool randomize)
      : ConfiguredTask<JacoTask<env::Env>, Config>(std::move(config), std::move(spec), scene,
                                                   with_rot, randomize),
        kinematics_(this->world_.sim().robot()) {}

  enum class DemoStart { kNone, kStarted, kDiverged };
  // The curriculum at the end of a reset (tasks/demo_start.h): when it is on (demo_start_prob > 0
  // and randomize) one draw decides whether a Demo runs, as RunDemonstration with `stop` and
  // `ended`. Nothing is drawn when it is off, so the reference's reset keeps its stream.
  template <class Demo, class Stop, class Ended>
  DemoStart MaybeStartAlongDemo(Stop&& stop, Ended&& ended) {
    const DemoStartKeys keys = this->config_.demo_start_keys();
    if (!(keys.prob > 0.0 && this->randomize_)) return DemoStart::kNone;
    const std::optional<int> steps = DrawDemoStartSteps(this->rng_, keys);
    if (!steps) return DemoStart::kNone;
    Demo demo(kinematics_);
    return this->RunDemonstration(demo, *steps, stop, ended) ? DemoStart::kStarted
                                                             : DemoStart::kDiverged;
  }

  JacoKinematics kinematics_;  // the scripted controller's
};

// A Jaco complex task that repeats one primitive (jaco-repetitive-pick and -catch, tasks.md 7.5,
// 7.6): the meta-policy that always picks it, its hold completion test, the successes so far and
// the sparse-or-dense choice. The observation has the object's rotation.
template <class Config>
class JacoRepetitiveTask : public ConfiguredTask<JacoTask<env::ComplexEnv>, Config> {
 public:
  int NextPrimitive(const Eigen::VectorXd& obs, int prev) override { return 0; }
  bool PrimitiveDone(int p, const Eigen::VectorXd& obs, bool init) override {
    SB_CHECK(p == 0, this->spec_.task << ": primitive index " << p << " outside [0, 1)");
    return done_.Update(obs, init);
  }
  int success_count() const { return success_count_; }

 protected:
  JacoRepetitiveTask(Config config, env::EnvSpec spec, const JacoSceneSpec& scene,
                     const TaskOptions& options, HoldCompletion::Kind kind)
      : ConfiguredTask<JacoTask<env::ComplexEnv>, Config>(std::move(config), std::move(spec), scene,
                                                          /*with_rot=*/true, options.randomize),
        dense_(options.dense_reward),
        done_(kind, this->config_.hold_duration) {}

  bool dense_;
  HoldCompletion done_;
  int success_count_ = 0;
};

// The spec of a Jaco task (tasks.md 6, algorithms.md 0.1): with_rot joint 31, acc 15, hand 3
// (49); else joint 24, acc 12, hand 3 (39); 9 actions in [-1, 1]; dt 0.008 s.
env::EnvSpec MakeJacoSpec(const std::string& task, int version, int max_episode_steps,
                          bool with_rot, const std::vector<std::string>& primitives = {});

}  // namespace sb::tasks
