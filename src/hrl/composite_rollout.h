#pragma once
// The composite rollout (paper Algorithm 2; algorithms.md 5.2) as a step-wise controller, so the
// trainer's collection, the evaluation and the renderer run the same code:
//
//   meta-step: the task's meta-policy picks primitive c (ComplexEnv::NextPrimitive);
//              if a transition runs, c's transition policy acts until it chooses "terminate" or
//              reaches its decision limit (100); the termination decision is an entry with no
//              env step;
//              then c runs until its completion test (ComplexEnv::PrimitiveDone) or the end of
//              the episode.
//   A transition runs unless it is the episode's first meta-step or c is the primitive that just
//   ran (both as the reference; options below). A transition is labelled success iff the
//   execution of c that follows (with any immediate repeats of c) completes, or the episode ends
//   with info.success during it; an episode that ends during the transition fails it.
//
// Step() takes exactly one env step. After Reset() and after every Step() that did not end the
// episode, the next action is already chosen, and annotation() says who chose it (built when
// asked: training never reads it, so no step pays for its text).
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/rng.h"
#include "env/env.h"
#include "hrl/composite_primitive.h"
#include "hrl/hrl_method.h"
#include "hrl/proximity_predictor.h"
#include "hrl/transition_policy.h"
#include "hrl/transition_returns.h"
#include "hrl/transition_rewards.h"
#include "rl/rollout.h"

namespace sb::hrl {

// The learned parts, read only (shared by all workers). Empty vectors = none.
struct CompositeModels {
  std::vector<const TransitionPolicy*> transitions;   // K, or empty (no-tp)
  std::vector<const ProximityPredictor*> predictors;  // K, or empty (tp-task, no-tp)
};

struct CompositeOptions {
  HrlMethod method = HrlMethod::kTpDense;
  int max_decisions = 100;                 // entries per transition (<= 99 env steps + the stop)
  bool transition_at_start = false;        // reference trans_apply_first_time_step
  bool transition_between_same = false;    // reference use_trans_between_same_policy (K = 1: on)
  bool deterministic_transitions = false;  // the reference samples even in evaluation
};

// Who chose the action the next Step() takes (for overlays).
struct CompositeAnnotation {
  int primitive = -1;      // the primitive acting, or the transition's target
  std::string controller;  // "walker-jump" or "transition -> walker-jump"
  bool in_transition = false;
  // The target's proximity predictor, clip(f(s), 0, 1), at the state the action is taken in;
  // NaN outside transitions or without predictors.
  double proximity = std::numeric_limits<double>::quiet_NaN();
};

// One entry of a transition (algorithms.md 5.2, "per-entry fields").
struct TransitionEntry {
  Eigen::VectorXd obs;        // complex flat observation the decision was taken in
  Eigen::VectorXd action;     // as sampled (not executed on a termination entry)
  int terminate = 0;          // the termination class stored for the head (1 = terminate)
  bool action_taken = false;  // an env step followed (m_a)
  bool decided = false;       // the policy chose `terminate` itself (m_tau)
  double value = 0.0;         // V(obs)
  double proximity = std::numeric_limits<double>::quiet_NaN();  // P(obs) if predictors
  double env_reward = 0.0;
  double reward = 0.0;  // the method's transition reward (transition_rewards.h)
  bool done = false;    // the episode ended at this entry's env step
};

struct TransitionRecord {
  int primitive = -1, previous = -1;
  std::vector<TransitionEntry> entries;
  bool ended_by_episode = false;  // the episode ended during the transition
  Eigen::VectorXd final_obs;      // that episode's last observation (ended_by_episode only)
  double final_proximity = std::numeric_limits<double>::quiet_NaN();
  bool resolved = false;  // label known
  bool success = false;
  int env_steps() const {
    return ended_by_episode ? static_cast<int>(entries.size())
                            : static_cast<int>(entries.size()) - 1;
  }
  double RewardSum() const;
};

// What a worker records in one segment (whole episodes).
struct CompositeSegment {
  std::vector<TransitionRecord> transitions;
  std::vector<TimelineRow> timeline;  // entries (transition >= 0) and primitive steps, in order
  std::vector<std::pair<int, int>> timeline_entry;  // (transition, entry) per row; (-1, -1)
  std::vector<rl::EpisodeRecord> episodes;
  int64_t env_steps = 0;
  int physics_diverged = 0;
  void Clear();
};

class CompositeController {
 public:
  // None of the pointers is owned; all must outlive the controller. primitives: K, in the order
  // of env->spec().primitives. rng: transition sampling (the caller's stream).
  CompositeController(env::ComplexEnv* env, std::vector<Primitive*> primitives,
                      const CompositeModels& models, const CompositeOptions& options, Rng* rng);

  // Records transitions, the timeline and episodes into *segment (nullptr: none).
  void set_recorder(CompositeSegment* segment) { record_ = segment; }

  // Starts an episode and chooses the first action.
  void Reset(uint64_t seed);
  // Takes the chosen action; on a continuing episode chooses the next one.
  env::StepResult Step();
  bool done() const { return done_; }
  const Eigen::VectorXd& obs() const { return obs_; }
  CompositeAnnotation annotation() const;
  const rl::EpisodeRecord& episode() const { return episode_; }
  const env::ComplexEnv& env() const { return *env_; }

 private:
  enum class Phase { kChoose, kTransition, kPrimitive, kDone };
  void Advance();
  void BeginPrimitive();
  void FinishTransition();
  void Resolve(bool success);
  void AnnotatePrimitive();
  double ProximityOf(int p, const Eigen::VectorXd& obs);

  env::ComplexEnv* env_;
  std::vector<Primitive*> primitives_;
  CompositeModels models_;
  CompositeOptions options_;
  Rng* rng_;
  CompositeSegment* record_ = nullptr;

  Phase phase_ = Phase::kDone;
  bool done_ = true;
  Eigen::VectorXd obs_;
  Eigen::VectorXd action_;
  int current_ = -1, previous_ = -1;
  int decisions_ = 0;                // entries of the running transition
  TransitionRecord running_;         // the running transition
  TransitionEntry pending_entry_;    // the decision whose action Step() executes
  int awaiting_label_ = -1;          // index in record_->transitions of the transition to label
  bool awaiting_completed_ = false;  // its primitive's last execution completed
  rl::EpisodeRecord episode_;
  // who chose the pending action: what annotation() reports, without its text
  struct Acting {
    int primitive = -1;
    bool in_transition = false;
    double proximity = std::numeric_limits<double>::quiet_NaN();
  };
  Acting acting_;
  TransitionPolicy::ActWorkspace tp_ws_;
  ProximityPredictor::Workspace pp_ws_;
  std::vector<std::string> names_;
};

// Runs one whole episode; on_step (if set) sees, for every env step, the annotation of the
// controller that chose its action and the step's result.
using CompositeStepCallback =
    std::function<void(const CompositeAnnotation&, const env::StepResult&)>;
rl::EpisodeRecord RunCompositeEpisode(CompositeController* controller, uint64_t seed,
                                      const CompositeStepCallback& on_step = {});

}  // namespace sb::hrl
