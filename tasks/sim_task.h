#pragma once
// The bookkeeping every simulated task shares (WalkerTask and JacoTask build on it), around a
// task's own DoReset/DoStep: the seeded Rng, action validation before any state changes, the
// episode clock (truncated at the limit, apart from terminated), the reward as the in-order sum
// of named terms, and divergence (terminated + info.physics_diverged, with zero terms and a
// sanitised observation; tasks.md 1.2 resets instead, see docs/tasks.md).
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

namespace sb::tasks {

// What a task's DoStep reports.
struct StepOutcome {
  env::RewardTerms terms;  // weighted, in RewardTermNames() order
  bool terminated = false;
  bool success = false;
  bool diverged = false;  // set by RunSimulation; the task stops computing when it is
  // if set, returned instead of the post-step observation (KeepPick's pre-teleport view)
  Eigen::VectorXd obs_override;
};

// Interface: env::Env or env::ComplexEnv. World: the robot's scene (WalkerWorld, JacoWorld),
// built from its Scene spec, with sim(), ResetModel() and Simulate(ctrl).
template <class Interface, class World>
class SimTask : public Interface, public SimulatedTask {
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
    if (out.diverged) {
      world_ok_ = false;
      out.terms.clear();
      for (const auto& n : term_names_) out.terms.push_back({n, 0.0});
      out.terminated = true;
      out.success = false;
    }
    CheckTermNames(out.terms);
    env::StepResult r;
    r.obs = out.obs_override.size() ? out.obs_override : Observe(out.diverged);
    r.reward = env::SumInOrder(out.terms);
    r.terminated = out.terminated;
    r.truncated = at_limit;
    r.info.success = out.success;
    r.info.physics_diverged = out.diverged;
    r.info.reward_terms = std::move(out.terms);
    if (r.terminated || r.truncated) clock_.End();
    return r;
  }

 protected:
  template <class Scene>
  SimTask(env::EnvSpec spec, const Scene& scene, bool randomize)
      : spec_(std::move(spec)),
        world_(scene),
        clock_(spec_.max_episode_steps),
        randomize_(randomize) {}

  // Places objects, adds noise, runs pre-steps; false if the simulation diverged.
  virtual bool DoReset() = 0;
  // One env step; call RunSimulation for every simulation and return early when it fails.
  virtual void DoStep(const Eigen::VectorXd& action, StepOutcome* out) = 0;
  // The task's observation of the current state (spec().obs_dim numbers).
  virtual void WriteObservation(Eigen::Ref<Eigen::VectorXd> obs) const = 0;

  // Simulates `ctrl` for one env step; on divergence marks `out` and returns false.
  bool RunSimulation(const Eigen::VectorXd& ctrl, StepOutcome* out) {
    if (world_.Simulate(ctrl)) return true;
    out->diverged = true;
    return false;
  }
  double Uniform(double lo, double hi) {
    return randomize_ ? rng_.Uniform(lo, hi) : 0.5 * (lo + hi);
  }
  // Random-action pre-steps at reset, n env steps of U(-1, 1)^act_dim with no reward and no
  // push (none when !randomize); false if they diverged.
  bool PreSteps(int n) {
    if (!randomize_) return true;
    Eigen::VectorXd a(spec_.act_dim);
    for (int s = 0; s < n; ++s) {
      for (int i = 0; i < a.size(); ++i) a[i] = rng_.Uniform(-1.0, 1.0);
      if (!world_.Simulate(a)) return false;
    }
    return true;
  }

  Eigen::VectorXd Observe(bool sanitize) const {
    Eigen::VectorXd obs(spec_.obs_dim);
    WriteObservation(obs);
    // why: a diverged state is non-finite; learners get zeros there (docs/tasks.md)
    if (sanitize)
      for (int i = 0; i < obs.size(); ++i)
        if (!std::isfinite(obs[i])) obs[i] = 0.0;
    return obs;
  }

  env::EnvSpec spec_;
  World world_;
  env::EpisodeClock clock_;
  Rng rng_;
  bool randomize_ = true;
  bool world_ok_ = true;

 private:
  std::vector<std::string> term_names_;  // RewardTermNames(), cached at the first Step

  void CheckTermNames(const env::RewardTerms& terms) const {
    SB_CHECK(terms.size() == term_names_.size(), spec_.task << ": " << terms.size()
                                                            << " reward terms, expected "
                                                            << term_names_.size());
    for (size_t i = 0; i < term_names_.size(); ++i)
      SB_CHECK(terms[i].first == term_names_[i], spec_.task << ": term " << i << " is '"
                                                            << terms[i].first << "', expected '"
                                                            << term_names_[i] << "'");
  }
};

}  // namespace sb::tasks
