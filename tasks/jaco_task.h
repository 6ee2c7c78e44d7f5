#pragma once
// The bookkeeping every Jaco task shares (the Walker tasks' WalkerTask pattern): the seeded Rng,
// action validation before any state change, the episode clock (truncated at the limit, apart
// from terminated), the reward as the in-order sum of named terms, divergence (terminated +
// info.physics_diverged; tasks.md 1.2 resets instead, see docs/tasks_jaco.md), and the
// observation of tasks.md 6.
#include <cmath>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/rng.h"
#include "env/env.h"
#include "env/episode_clock.h"
#include "env/reward_terms.h"
#include "env/validate.h"
#include "tasks/jaco_world.h"
#include "tasks/task.h"

namespace sb::tasks {

// What a Jaco task's DoStep reports.
struct JacoStepOutcome {
  env::RewardTerms terms;  // weighted, in RewardTermNames() order
  bool terminated = false;
  bool success = false;
  bool diverged = false;  // set by RunSimulation; the task stops computing when it is
  // if set, returned instead of the post-step observation (KeepPick's pre-teleport view)
  Eigen::VectorXd obs_override;
};

template <class Interface>
class JacoTask : public Interface, public SimulatedTask {
 public:
  const env::EnvSpec& spec() const final { return spec_; }
  int elapsed_steps() const final { return clock_.steps(); }
  const physics::Simulation& simulation() const final { return world_.sim(); }
  const JacoWorld& world() const { return world_; }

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
    JacoStepOutcome out;
    if (world_ok_)
      DoStep(action, &out);
    else
      out.diverged = true;
    if (term_names_.empty()) term_names_ = RewardTermNames();
    if (out.diverged) {
      world_ok_ = false;
      out.terms.clear();
      for (const auto& n : term_names_) out.terms.push_back({n, 0.0});
      out.terminated = true;
      out.success = false;
    }
    SB_CHECK(out.terms.size() == term_names_.size(), spec_.task << ": " << out.terms.size()
                                                                << " reward terms, expected "
                                                                << term_names_.size());
    for (size_t i = 0; i < term_names_.size(); ++i)
      SB_CHECK(out.terms[i].first == term_names_[i],
               spec_.task << ": term " << i << " is '" << out.terms[i].first << "', expected '"
                          << term_names_[i] << "'");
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

  // qpos (16) and qvel (15) in MuJoCo's layout, or the robot's 9 and 9 (object untouched).
  void SetRobotState(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel) final {
    SB_CHECK(qpos.allFinite() && qvel.allFinite(), spec_.task << ": non-finite state");
    if (qpos.size() == kJacoNq && qvel.size() == kJacoNv) {
      world_.SetState(qpos, qvel);
      return;
    }
    SB_CHECK(qpos.size() == 9 && qvel.size() == 9, spec_.task << ": SetRobotState sizes "
                                                              << qpos.size() << ", " << qvel.size()
                                                              << " (expected 16, 15 or 9, 9)");
    Eigen::VectorXd q = world_.qpos(), v = world_.qvel();
    q.head(9) = qpos;
    v.head(9) = qvel;
    world_.SetState(q, v);
  }

 protected:
  JacoTask(env::EnvSpec spec, const JacoSceneSpec& scene, bool with_rot, bool randomize)
      : spec_(std::move(spec)),
        world_(scene),
        clock_(spec_.max_episode_steps),
        with_rot_(with_rot),
        randomize_(randomize) {}

  virtual bool DoReset() = 0;
  virtual void DoStep(const Eigen::VectorXd& action, JacoStepOutcome* out) = 0;

  bool RunSimulation(const Eigen::VectorXd& ctrl, JacoStepOutcome* out) {
    if (world_.Simulate(ctrl)) return true;
    out->diverged = true;
    return false;
  }
  double Uniform(double lo, double hi) {
    return randomize_ ? rng_.Uniform(lo, hi) : 0.5 * (lo + hi);
  }
  // qpos = qpos0 + U(+-r)^16 and qvel = U(+-r)^15 (tasks.md 7.1 reset step 1), then set.
  void AddInitNoise(double r) {
    Eigen::VectorXd q = world_.qpos0(), v = Eigen::VectorXd::Zero(kJacoNv);
    for (int i = 0; i < kJacoNq; ++i) q[i] += Uniform(-r, r);
    for (int i = 0; i < kJacoNv; ++i) v[i] += Uniform(-r, r);
    world_.SetState(q, v);
  }
  bool PreSteps(int n) { return randomize_ ? world_.RandomSteps(&rng_, n) : true; }

  Eigen::VectorXd Observe(bool sanitize) const {
    Eigen::VectorXd obs(spec_.obs_dim);
    world_.Observe(with_rot_, obs);
    if (sanitize)
      for (int i = 0; i < obs.size(); ++i)
        if (!std::isfinite(obs[i])) obs[i] = 0.0;
    return obs;
  }

  env::EnvSpec spec_;
  JacoWorld world_;
  env::EpisodeClock clock_;
  Rng rng_;
  bool with_rot_ = true;
  bool randomize_ = true;
  bool world_ok_ = true;

 private:
  std::vector<std::string> term_names_;
};

// The spec of a Jaco task (tasks.md 6, algorithms.md 0.1): with_rot joint 31, acc 15, hand 3
// (49); else joint 24, acc 12, hand 3 (39); 9 actions in [-1, 1]; dt 0.008 s.
env::EnvSpec MakeJacoSpec(const std::string& task, int version, int max_episode_steps,
                          bool with_rot, const std::vector<std::string>& primitives = {});

}  // namespace sb::tasks
