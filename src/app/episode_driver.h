#pragma once
// What runs an episode for `skillbridge render` (and later for the evaluation of trained runs):
// an EpisodeDriver owns a task, chooses every action, and says which controller acts, as a
// StepAnnotation the renderer draws. The fixed-policy driver here acts with zero or uniform
// random actions; for a complex task it sequences the primitives with the task's rule-based
// meta-policy exactly as the paper's composite rollout does (algorithms.md 5.2, without the
// transition phase). Issue 6's driver (trained primitives, transition policies, proximity
// predictors) implements the same interface and fills in_transition and proximity.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "common/rng.h"
#include "env/env.h"
#include "physics/simulation.h"

namespace sb::app {

// Who is in control, for the overlay.
struct StepAnnotation {
  std::string controller;           // the primitive acting (task name), or a transition's target
  bool in_transition = false;       // a transition policy acts, heading for `controller`
  std::optional<double> proximity;  // the target's proximity predictor output in [0, 1], if any
  bool operator==(const StepAnnotation&) const = default;
};

class EpisodeDriver {
 public:
  virtual ~EpisodeDriver() = default;
  virtual const env::EnvSpec& spec() const = 0;
  // The task's simulation, read only (for CollectVisuals and tests).
  virtual const physics::Simulation& simulation() const = 0;
  // Starts an episode; the seed determines it and every action choice in it.
  virtual void Reset(uint64_t seed) = 0;
  // Chooses an action, steps the env once and, if the episode goes on, decides who acts next.
  virtual env::StepResult Step() = 0;
  // Who acts from the current state; after the episode's last step, who acted last.
  virtual const StepAnnotation& annotation() const = 0;
  virtual int elapsed_steps() const = 0;
  // What acts, for logs: "policy random", "method <m> from run <dir>".
  virtual std::string description() const = 0;
};

// What every driver of one env exposes of it: spec, simulation, clock, and the annotation that
// its Step keeps up to date.
class SingleEnvDriver : public EpisodeDriver {
 public:
  const env::EnvSpec& spec() const override { return env_->spec(); }
  const physics::Simulation& simulation() const override { return *simulation_; }
  const StepAnnotation& annotation() const override { return annotation_; }
  int elapsed_steps() const override { return env_->elapsed_steps(); }

 protected:
  // env (owned by the derived driver, and outliving this) must be a tasks::SimulatedTask:
  // InputError naming the task otherwise.
  explicit SingleEnvDriver(const env::Env* env);

  StepAnnotation annotation_;

 private:
  const env::Env* env_;
  const physics::Simulation* simulation_;
};

// The meta-policy loop of the composite rollout (algorithms.md 5.2 steps 1 and 3): Choose() at
// the start of a meta-step, Begin() right before the primitive's first action (after a transition,
// if one runs), Completed() after each of its env steps. It calls only NextPrimitive and
// PrimitiveDone, in the reference's order.
class PrimitiveSequencer {
 public:
  explicit PrimitiveSequencer(env::ComplexEnv* env);  // not owned; must outlive this
  void StartEpisode() { current_ = -1; }
  // prev <- current; current <- NextPrimitive(obs, prev), or prev if that is -1 ("None").
  // Returns current. SB_CHECKs the index.
  int Choose(const Eigen::VectorXd& obs);
  // PrimitiveDone(current, obs, init = true): resets the completion test's counters.
  void Begin(const Eigen::VectorXd& obs);
  // After an env step of the current primitive: its completion test, or (done and success).
  bool Completed(const Eigen::VectorXd& obs, bool done, bool success);
  int current() const { return current_; }
  int previous() const { return previous_; }

 private:
  env::ComplexEnv* env_;
  int current_ = -1;
  int previous_ = -1;
};

// Actions that do not depend on the observation.
enum class FixedPolicy {
  kZero,    // all zeros
  kRandom,  // uniform in [act_low, act_high] per element, as `skillbridge rollout --policy random`
};

// "zero" | "random"; anything else is an InputError naming --policy.
FixedPolicy ParseFixedPolicy(const std::string& name);
const char* FixedPolicyName(FixedPolicy policy);

// A task run by a fixed policy. The random policy draws from Rng(MixSeed(seed, 0x5eed)), the
// stream `skillbridge rollout` uses, so both commands give the same episode for the same seed.
class FixedPolicyDriver : public SingleEnvDriver {
 public:
  // env must be a tasks::SimulatedTask (InputError naming the task otherwise).
  FixedPolicyDriver(std::unique_ptr<env::Env> env, FixedPolicy policy);

  void Reset(uint64_t seed) override;
  env::StepResult Step() override;
  std::string description() const override {
    return std::string("policy ") + FixedPolicyName(policy_);
  }

 private:
  void Annotate();

  std::unique_ptr<env::Env> env_;
  env::ComplexEnv* complex_ = nullptr;  // env_ if it is a complex task
  FixedPolicy policy_;
  Rng rng_;
  std::optional<PrimitiveSequencer> sequencer_;
  Eigen::VectorXd action_;
};

}  // namespace sb::app
