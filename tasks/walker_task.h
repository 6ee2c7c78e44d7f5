#pragma once
// The bookkeeping every Walker task shares, around a task's own DoReset/DoStep: the seeded Rng,
// action validation (before any state changes), the episode clock (truncated at the limit,
// distinct from terminated), the reward as the in-order sum of named terms, and divergence
// (terminated + info.physics_diverged; tasks.md 1.2 differs, see docs/tasks.md).
#include <cmath>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/rng.h"
#include "env/env.h"
#include "env/episode_clock.h"
#include "env/reward_terms.h"
#include "env/validate.h"
#include "tasks/task.h"
#include "tasks/walker_common.h"

namespace sb::tasks {

// What a task's DoStep reports.
struct StepOutcome {
  env::RewardTerms terms;  // weighted, in RewardTermNames() order
  bool terminated = false;
  bool success = false;
  bool diverged = false;  // set by RunSimulation; the task stops computing when it is
};

template <class Interface>
class WalkerTask : public Interface, public SimulatedTask {
 public:
  const env::EnvSpec& spec() const final { return spec_; }
  int elapsed_steps() const final { return clock_.steps(); }
  const physics::Simulation& simulation() const final { return world_.sim(); }

  Eigen::VectorXd Reset(uint64_t seed) final {
    rng_.Seed(seed);
    clock_.Reset();
    world_.ResetModel();
    world_ok_ = DoReset();
    return Observe(!world_ok_);
  }

  env::StepResult Step(const Eigen::VectorXd& action) final {
    env::ValidateAction(spec_.task, spec_.act_dim, action);
    SB_CHECK(!clock_.over(), spec_.task << ": Step after the episode ended; call Reset");
    const bool at_limit = clock_.Tick();
    StepOutcome out;
    if (world_ok_)
      DoStep(action, &out);
    else
      out.diverged = true;  // the reset itself diverged
    if (term_names_.empty()) term_names_ = RewardTermNames();
    const std::vector<std::string>& names = term_names_;
    if (out.diverged) {
      world_ok_ = false;
      out.terms.clear();
      for (const auto& n : names) out.terms.push_back({n, 0.0});
      out.terminated = true;
      out.success = false;
    }
    SB_CHECK(out.terms.size() == names.size(),
             spec_.task << ": " << out.terms.size() << " reward terms, expected " << names.size());
    for (size_t i = 0; i < names.size(); ++i)
      SB_CHECK(out.terms[i].first == names[i], spec_.task << ": term " << i << " is '"
                                                          << out.terms[i].first << "', expected '"
                                                          << names[i] << "'");
    env::StepResult r;
    r.obs = Observe(out.diverged);
    r.reward = env::SumInOrder(out.terms);
    r.terminated = out.terminated;
    r.truncated = at_limit;
    r.info.success = out.success;
    r.info.physics_diverged = out.diverged;
    r.info.reward_terms = std::move(out.terms);
    if (r.terminated || r.truncated) clock_.End();
    return r;
  }

  void SetRobotState(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel) final {
    SB_CHECK(qpos.size() == kWalkerNq && qvel.size() == kWalkerNq,
             spec_.task << ": SetRobotState sizes " << qpos.size() << ", " << qvel.size());
    SB_CHECK(qpos.allFinite() && qvel.allFinite(), spec_.task << ": non-finite state");
    world_.SetState(qpos, qvel);
  }

 protected:
  WalkerTask(env::EnvSpec spec, const WalkerSceneSpec& scene, bool randomize)
      : spec_(std::move(spec)),
        world_(scene),
        clock_(spec_.max_episode_steps),
        randomize_(randomize) {}

  // Places obstacles, adds noise, runs pre-steps; false if the simulation diverged.
  virtual bool DoReset() = 0;
  // One env step; call RunSimulation for every simulation and return early when it fails.
  virtual void DoStep(const Eigen::VectorXd& action, StepOutcome* out) = 0;
  // The task's observation after the base 26 numbers (none by default).
  virtual void WriteExtraObservation(Eigen::Ref<Eigen::VectorXd> extra) const {}

  // Simulates `ctrl` for one env step; on divergence marks `out` and returns false.
  bool RunSimulation(const Eigen::VectorXd& ctrl, StepOutcome* out) {
    if (world_.Simulate(ctrl)) return true;
    out->diverged = true;
    return false;
  }
  // The common reset of tasks.md 3.3 (noise, then task placement by the caller, then pre-steps).
  void AddCommonNoise(double init_randomness) {
    if (randomize_) world_.AddResetNoise(&rng_, init_randomness);
  }
  bool CommonPreSteps(int random_steps) {
    return randomize_ ? world_.RandomSteps(&rng_, random_steps) : true;
  }
  // Random disturbance of tasks.md 1.7 (never when !randomize).
  void MaybeDisturb(double probability, double magnitude) {
    if (randomize_) world_.MaybeApplyRandomWrench(&rng_, probability, magnitude);
  }
  double Uniform(double lo, double hi) {
    return randomize_ ? rng_.Uniform(lo, hi) : 0.5 * (lo + hi);
  }

  env::EnvSpec spec_;
  WalkerWorld world_;
  env::EpisodeClock clock_;
  Rng rng_;
  bool randomize_ = true;
  bool world_ok_ = true;

 private:
  std::vector<std::string> term_names_;  // RewardTermNames(), cached at the first Step

  Eigen::VectorXd Observe(bool sanitize) const {
    Eigen::VectorXd obs(spec_.obs_dim);
    world_.BaseObservation(obs.head(kWalkerBaseObs));
    if (spec_.obs_dim > kWalkerBaseObs)
      WriteExtraObservation(obs.segment(kWalkerBaseObs, spec_.obs_dim - kWalkerBaseObs));
    // why: a diverged state is non-finite; learners get zeros there (docs/tasks.md)
    if (sanitize)
      for (int i = 0; i < obs.size(); ++i)
        if (!std::isfinite(obs[i])) obs[i] = 0.0;
    return obs;
  }
};

}  // namespace sb::tasks

namespace sb::tasks {

// The spec of a Walker task: groups joint 17 and acc 9, then `extra` (if any), 6 actions in
// [-1, 1], dt 0.008 s.
env::EnvSpec MakeWalkerSpec(const std::string& task, int version, int max_episode_steps,
                            const std::vector<std::pair<std::string, int>>& extra = {},
                            const std::vector<std::string>& primitives = {});

}  // namespace sb::tasks
