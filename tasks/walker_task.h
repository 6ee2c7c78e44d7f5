#pragma once
// The Walker tasks' base: SimTask's bookkeeping (tasks/sim_task.h) on a WalkerWorld, with the
// Walker's observation (the base 26 numbers, then the task's own), its reset noise, pre-steps and
// random pushes (tasks.md 3.3, 1.7).
#include "tasks/sim_task.h"
#include "tasks/task_config.h"
#include "tasks/walker_common.h"
#include "tasks/walker_config.h"

namespace sb::tasks {

template <class Interface>
class WalkerTask : public SimTask<Interface, WalkerWorld> {
  using Base = SimTask<Interface, WalkerWorld>;

 public:
  void SetRobotState(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel) final {
    SB_CHECK(qpos.size() == kWalkerNq && qvel.size() == kWalkerNq,
             this->spec_.task << ": SetRobotState sizes " << qpos.size() << ", " << qvel.size());
    SB_CHECK(qpos.allFinite() && qvel.allFinite(), this->spec_.task << ": non-finite state");
    this->world_.SetState(qpos, qvel);
  }

 protected:
  WalkerTask(env::EnvSpec spec, const WalkerSceneSpec& scene, bool randomize)
      : Base(std::move(spec), scene, randomize) {}

  // The task's observation after the base 26 numbers (none by default).
  virtual void WriteExtraObservation(Eigen::Ref<Eigen::VectorXd> extra) const {}

  // The common reset of tasks.md 3.3 (noise, then task placement by the caller, then pre-steps).
  void AddCommonNoise(double init_randomness) {
    if (this->randomize_) this->world_.AddResetNoise(&this->rng_, init_randomness);
  }
  // The goal markers (drawn only) at x = forward_x and backward_x on the floor.
  void PlaceTargets(double forward_x, double backward_x) {
    this->world_.Place(this->world_.target_forward(), forward_x, 0.0);
    this->world_.Place(this->world_.target_backward(), backward_x, 0.0);
  }
  // The reset of a primitive without obstacles (tasks.md 3.3): the noise, the goal markers, then
  // the random-action pre-steps. False if they diverged.
  bool ResetPrimitive(const WalkerPrimitiveConfig& c, double forward_x, double backward_x) {
    AddCommonNoise(c.init_randomness);
    PlaceTargets(forward_x, backward_x);
    return this->PreSteps(c.random_steps);
  }
  // Random disturbance of tasks.md 1.7 (never when !randomize).
  void MaybeDisturb(double probability, double magnitude) {
    if (this->randomize_) this->world_.MaybeApplyRandomWrench(&this->rng_, probability, magnitude);
  }
  // After a step's simulation: the last push ends and the next is drawn from the config's
  // apply_force and prob_apply_force; it acts during the next step's simulation only.
  void RedrawPush(const WalkerConfigBase& c) {
    this->world_.ClearWrenches();
    MaybeDisturb(c.prob_apply_force, c.apply_force);
  }

  // One step's readings: the frames around its simulation and the motion between them.
  struct WalkerStep {
    WalkerFrames before, after;
    WalkerMotion m;
  };
  // The step up to a task's own terms: `a` simulated between two frame readings, then the next
  // push drawn from `c` (RedrawPush) and the motion. False if the simulation diverged (`out` is
  // marked, as by RunSimulation).
  bool SimulateWithPush(const Eigen::VectorXd& a, const WalkerConfigBase& c, StepOutcome* out,
                        WalkerStep* s, double y_vel_limit = kDefaultYVelLimit) {
    s->before = this->world_.Frames();
    if (!this->RunSimulation(a, out)) return false;
    s->after = this->world_.Frames();
    RedrawPush(c);
    s->m = ComputeMotion(s->before, s->after, y_vel_limit);
    return true;
  }

 private:
  void WriteObservation(Eigen::Ref<Eigen::VectorXd> obs) const final {
    this->world_.BaseObservation(obs.head(kWalkerBaseObs));
    if (obs.size() > kWalkerBaseObs)
      WriteExtraObservation(obs.segment(kWalkerBaseObs, obs.size() - kWalkerBaseObs));
  }
};

}  // namespace sb::tasks

namespace sb::tasks {

// The spec of a Walker task: groups joint 17 and acc 9, then `extra` (if any), 6 actions in
// [-1, 1], dt 0.008 s.
env::EnvSpec MakeWalkerSpec(const std::string& task, int version, int max_episode_steps,
                            const std::vector<std::pair<std::string, int>>& extra = {},
                            const std::vector<std::string>& primitives = {});
// The same with the episode limit of the task's Config under the options' overrides.
template <class Config>
env::EnvSpec WalkerSpecOf(const std::string& task, int version, const TaskOptions& options,
                          const std::vector<std::pair<std::string, int>>& extra = {},
                          const std::vector<std::string>& primitives = {}) {
  return MakeWalkerSpec(task, version, ConfigFrom<Config>(options).max_episode_steps, extra,
                        primitives);
}

}  // namespace sb::tasks
