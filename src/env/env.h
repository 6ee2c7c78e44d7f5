#pragma once
// The environment interface: Gymnasium's step contract in C++ (docs/architecture.md).
// src/rl sees only this header (and spec.h); it never sees physics or a particular task.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "env/action_prior.h"

namespace sb::env {

// A named slice of the flat observation vector, e.g. {"joint", 0, 17}.
struct ObsGroup {
  std::string name;
  int start = 0;
  int size = 0;
};

// What an environment is, known before it runs (EnvPool's spec-first rule).
struct EnvSpec {
  std::string task;   // registered name, e.g. "walker-hurdle"
  int version = 1;    // bumped on any change to reward, observation, dynamics
  std::string robot;  // "walker2d" | "jaco" | test robots
  int obs_dim = 0;
  std::vector<ObsGroup> obs_groups;  // in the flat layout's order; they tile [0, obs_dim)
  int act_dim = 0;
  double act_low = -1.0, act_high = 1.0;
  int max_episode_steps = 1000;  // reaching it gives truncated = true
  double dt = 0.008;             // s per environment step
  // For complex tasks: the primitive skills the meta-policy chooses among (task names).
  std::vector<std::string> primitives;
  // Base controllers a residual policy may name (env/action_prior.h); most tasks have none.
  std::vector<NamedActionPrior> action_priors;

  const ObsGroup* FindGroup(const std::string& name) const {
    for (const auto& g : obs_groups)
      if (g.name == name) return &g;
    return nullptr;
  }
  // The first of `part`'s observation groups that this spec lacks or holds at another place
  // (nullptr: every group of part sits here at the same offsets, so part's policy or predictor
  // can read this observation's head).
  const ObsGroup* GroupPlacedElsewhere(const EnvSpec& part) const {
    for (const auto& g : part.obs_groups) {
      const ObsGroup* own = FindGroup(g.name);
      if (own == nullptr || own->start != g.start || own->size != g.size) return &g;
    }
    return nullptr;
  }
};

struct StepInfo {
  bool success = false;           // this step completed a (sub-)goal
  bool physics_diverged = false;  // the simulation blew up; the episode was terminated
  // Every reward term by name, in a fixed order; reward == the sum of values in this order.
  std::vector<std::pair<std::string, double>> reward_terms;
};

struct StepResult {
  Eigen::VectorXd obs;
  double reward = 0.0;
  bool terminated = false;  // a true end (fall, failure, goal): no bootstrapping
  bool truncated = false;   // the time limit: bootstrap from obs
  StepInfo info;
};

class Env {
 public:
  virtual ~Env() = default;
  virtual const EnvSpec& spec() const = 0;
  // Starts an episode. The seed fully determines it (no global RNG anywhere).
  virtual Eigen::VectorXd Reset(uint64_t seed) = 0;
  // Throws InputError for a wrong-size or non-finite action, leaving the state untouched.
  virtual StepResult Step(const Eigen::VectorXd& action) = 0;
  virtual int elapsed_steps() const = 0;
};

// A complex task adds the rule-based meta-policy and the primitives' completion tests
// (the reference's get_next_primitive and is_terminate), evaluated on this env's observation.
class ComplexEnv : public Env {
 public:
  // Index into spec().primitives of the primitive to run next; prev is -1 at episode start.
  // Not a pure query: a task may decide from its own state rather than the arguments and
  // advance that state (the Walker obstacle tasks move their obstacle stage on and remember the
  // stage they decided at), so call it exactly once per decision, as the reference does.
  virtual int NextPrimitive(const Eigen::VectorXd& obs, int prev) = 0;
  // The completion test of primitive p; init = true once before the primitive starts (resets
  // any streak counters it keeps).
  virtual bool PrimitiveDone(int p, const Eigen::VectorXd& obs, bool init) = 0;
};

}  // namespace sb::env
