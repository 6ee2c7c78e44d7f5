#pragma once
// Episode drivers for trained policies, for `skillbridge render --run DIR` and the training
// videos (app/training_video.h):
//   PolicyDriver     one trained policy on its task (a `train-skill` run, kind "skill": a
//                    primitive skill, or a flat ppo/trpo baseline on a complex task);
//   CompositeDriver  the composite controller of an HRL run (kind "hrl"): the task's meta-policy
//                    picks primitives, transition policies bridge them; the annotation names the
//                    primitive or "transition -> <primitive>" and carries the target's proximity
//                    P(s) during transitions.
// Both act deterministically (mean action; argmax termination) unless told to sample. Every
// random draw of an episode comes from the episode seed: the env's reset from the seed itself,
// sampled actions from Rng(MixSeed(seed, kActionStream)).
#include <cstdint>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "app/episode_driver.h"
#include "app/hrl_run.h"
#include "common/rng.h"
#include "env/env.h"
#include "hrl/composite_rollout.h"
#include "hrl/hrl_trainer.h"
#include "hrl/skill_library.h"
#include "rl/actor_critic.h"
#include "tasks/task.h"

namespace sb::app {

inline constexpr uint64_t kActionStream = 0xac7;

class PolicyDriver : public SingleEnvDriver {
 public:
  // env must be a tasks::SimulatedTask (InputError naming the task otherwise). controller: the
  // overlay's caption (the skill's task name, or "flat ppo").
  PolicyDriver(std::unique_ptr<env::Env> env, std::shared_ptr<const rl::ActorCritic> policy,
               bool deterministic, std::string controller, std::string description);

  void Reset(uint64_t seed) override;
  env::StepResult Step() override;
  std::string description() const override { return description_; }

 private:
  std::unique_ptr<env::Env> env_;
  std::shared_ptr<const rl::ActorCritic> policy_;
  bool deterministic_;
  std::string description_;
  Rng rng_;
  rl::ActorCritic::ActWorkspace ws_;
  Eigen::VectorXd obs_, action_;
};

class CompositeDriver : public SingleEnvDriver {
 public:
  // parts.env must be a tasks::SimulatedTask. models: transitions and predictors as the method
  // needs them (empty for no-tp). options.deterministic_transitions chooses mean/argmax.
  CompositeDriver(hrl::CompositeWorkerParts parts, hrl::HrlModelSet models,
                  const hrl::CompositeOptions& options, std::string description);

  void Reset(uint64_t seed) override;
  env::StepResult Step() override;
  std::string description() const override { return description_; }
  const hrl::CompositeController& controller() const { return *controller_; }

 private:
  void Annotate();

  hrl::CompositeWorkerParts parts_;
  hrl::HrlModelSet models_;
  std::string description_;
  Rng rng_;
  std::unique_ptr<hrl::CompositeController> controller_;
};

// The task options a skill run (train-skill, kind "skill") trained with: its reward and task.*
// overrides, randomised unless no_noise.
tasks::TaskOptions SkillRunOptions(const hrl::RunConfig& config, bool no_noise = false);

// What to render from a run directory, or (method no-tp, no run) from a skills directory.
struct TrainedRunArgs {
  std::string run{};         // a run directory (config.toml kind "skill" or "hrl"); may be empty
                             // only with method "no-tp"
  std::string method{};      // empty: the run's; otherwise must be the run's (trpo | ppo for a
                             // skill run; tp-dense | tp-sparse | tp-task | no-tp for an HRL run)
  std::string task{};        // empty: the run's; otherwise must be the run's
  std::string skills{};      // no-tp without a run: the primitives (default robots/<robot>/skills);
                             // an hrl run: another library than its own (empty: the run's)
  std::string checkpoint{};  // empty: run/latest.sbck
  bool sampled = false;      // sample actions / transitions instead of the mean / argmax
  bool no_noise = false;     // TaskOptions::randomize = false
};

struct ResolvedRun {
  std::string kind;  // "skill" | "hrl" | "skills" (no-tp from a skills directory)
  std::string task;
  std::string method;
};
// Reads the run's config.toml and checks args against it, each failure an InputError naming
// the option, its value and the run's: --method contradicting the run's method, --task another
// task than the run's, --skills with a skill run, --checkpoint without one, a missing or unknown
// run.
ResolvedRun ResolveTrainedRun(const TrainedRunArgs& args);
// ResolveTrainedRun, then loads the policies and models.
std::unique_ptr<EpisodeDriver> MakeTrainedRunDriver(const TrainedRunArgs& args);

}  // namespace sb::app
