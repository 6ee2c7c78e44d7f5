#include "hrl/composite_rollout.h"

#include "common/error.h"

namespace sb::hrl {

double TransitionRecord::RewardSum() const {
  double s = 0.0;
  for (const TransitionEntry& e : entries) s += e.reward;
  return s;
}

void CompositeSegment::Clear() {
  transitions.clear();
  timeline.clear();
  timeline_entry.clear();
  episodes.clear();
  env_steps = 0;
  physics_diverged = 0;
}

CompositeController::CompositeController(env::ComplexEnv* env, std::vector<Primitive*> primitives,
                                         const CompositeModels& models,
                                         const CompositeOptions& options, Rng* rng)
    : env_(env), primitives_(std::move(primitives)), models_(models), options_(options), rng_(rng) {
  const env::EnvSpec& spec = env_->spec();
  const int K = static_cast<int>(spec.primitives.size());
  SB_CHECK(static_cast<int>(primitives_.size()) == K,
           spec.task << ": " << primitives_.size() << " primitives for " << K);
  SB_CHECK(!UsesTransitions(options_.method) || static_cast<int>(models_.transitions.size()) == K,
           "composite rollout: " << models_.transitions.size() << " transition policies for " << K);
  SB_CHECK(!UsesPredictors(options_.method) || static_cast<int>(models_.predictors.size()) == K,
           "composite rollout: " << models_.predictors.size() << " predictors for " << K);
  SB_CHECK(options_.max_decisions >= 1, "max_decisions must be >= 1");
  if (K == 1) options_.transition_between_same = true;  // as the reference forces it
  for (Primitive* p : primitives_) names_.push_back(p->spec().task);
  action_ = Eigen::VectorXd::Zero(spec.act_dim);
}

double CompositeController::ProximityOf(int p, const Eigen::VectorXd& obs) {
  if (!UsesPredictors(options_.method)) return std::numeric_limits<double>::quiet_NaN();
  return models_.predictors[p]->Proximity(obs, &pp_ws_);
}

void CompositeController::Reset(uint64_t seed) {
  obs_ = env_->Reset(seed);
  done_ = false;
  phase_ = Phase::kChoose;
  current_ = previous_ = -1;
  awaiting_label_ = -1;
  awaiting_completed_ = false;
  episode_ = rl::EpisodeRecord{};
  Advance();
}

void CompositeController::Resolve(bool success) {
  if (awaiting_label_ >= 0 && record_ != nullptr) {
    TransitionRecord& t = record_->transitions[awaiting_label_];
    t.resolved = true;
    t.success = success;
  }
  awaiting_label_ = -1;
  awaiting_completed_ = false;
}

void CompositeController::BeginPrimitive() {
  env_->PrimitiveDone(current_, obs_, /*init=*/true);
  primitives_[current_]->Reset();
  phase_ = Phase::kPrimitive;
}

void CompositeController::FinishTransition() {
  std::vector<double> proximity, env_rewards;
  for (const TransitionEntry& e : running_.entries) {
    proximity.push_back(e.proximity);
    env_rewards.push_back(e.env_reward);
  }
  if (running_.ended_by_episode) proximity.push_back(running_.final_proximity);
  const std::vector<double> r =
      TransitionRewards(options_.method, proximity, env_rewards, running_.ended_by_episode);
  for (size_t i = 0; i < r.size(); ++i) running_.entries[i].reward = r[i];
  if (running_.ended_by_episode) {
    running_.resolved = true;
    running_.success = false;
  }
  if (record_ == nullptr) return;
  const int index = static_cast<int>(record_->transitions.size());
  // timeline rows of the entries, in order; rewards are final now
  const int first_row = static_cast<int>(record_->timeline.size()) -
                        static_cast<int>(running_.entries.size()) +
                        (running_.ended_by_episode ? 0 : 1);
  // env-step entries were appended at their steps; the termination entry is appended here
  if (!running_.ended_by_episode) {
    const TransitionEntry& e = running_.entries.back();
    record_->timeline.push_back({index, e.reward, e.value, false});
    record_->timeline_entry.emplace_back(index, static_cast<int>(running_.entries.size()) - 1);
  }
  for (size_t i = 0; i < running_.entries.size(); ++i) {
    const int row = first_row + static_cast<int>(i);
    record_->timeline[row].transition = index;
    record_->timeline[row].reward = running_.entries[i].reward;
    record_->timeline_entry[row] = {index, static_cast<int>(i)};
  }
  if (!running_.ended_by_episode) awaiting_label_ = index;
  record_->transitions.push_back(std::move(running_));
  running_ = TransitionRecord{};
}

void CompositeController::AnnotatePrimitive() {
  acting_ = Acting{current_, false, std::numeric_limits<double>::quiet_NaN()};
}

CompositeAnnotation CompositeController::annotation() const {
  CompositeAnnotation a;
  a.primitive = acting_.primitive;
  a.in_transition = acting_.in_transition;
  a.proximity = acting_.proximity;
  if (a.primitive >= 0)
    a.controller = a.in_transition ? "transition -> " + names_[a.primitive] : names_[a.primitive];
  return a;
}

void CompositeController::Advance() {
  while (true) {
    switch (phase_) {
      case Phase::kDone:
        return;
      case Phase::kChoose: {
        previous_ = current_;
        const int c = env_->NextPrimitive(obs_, previous_);
        current_ = c >= 0 ? c : previous_;
        SB_CHECK(current_ >= 0 && current_ < static_cast<int>(primitives_.size()),
                 env_->spec().task << ": NextPrimitive gave " << c << " with prev " << previous_);
        const bool run_transition = UsesTransitions(options_.method) &&
                                    (previous_ != current_ || options_.transition_between_same) &&
                                    (options_.transition_at_start || episode_.length > 0);
        // a transition waiting for its label: its primitive's run ends here with a completion,
        // unless the same primitive runs again straight away (then the repeat decides)
        if (awaiting_completed_ && (run_transition || current_ != previous_)) Resolve(true);
        if (run_transition) {
          running_ = TransitionRecord{};
          running_.primitive = current_;
          running_.previous = previous_;
          decisions_ = 0;
          phase_ = Phase::kTransition;
        } else {
          BeginPrimitive();
        }
        break;
      }
      case Phase::kTransition: {
        const TransitionPolicy& pi = *models_.transitions[current_];
        TransitionEntry e;
        e.obs = obs_;
        e.action.resize(action_.size());
        const TransitionPolicy::Decision d = pi.Act(
            obs_, running_.previous, options_.deterministic_transitions, rng_, &tp_ws_, e.action);
        e.value = d.value;
        e.proximity = ProximityOf(current_, obs_);
        ++decisions_;
        const bool stop = d.terminate == 1 || decisions_ >= options_.max_decisions;
        if (stop) {
          // the termination entry: no env step; the primitive starts from this state
          e.terminate = 1;
          e.action_taken = false;
          e.decided = d.terminate == 1;
          running_.entries.push_back(std::move(e));
          FinishTransition();
          BeginPrimitive();
          break;
        }
        e.terminate = 0;
        e.action_taken = true;
        e.decided = true;
        action_ = e.action;
        acting_ = Acting{current_, true, e.proximity};
        pending_entry_ = std::move(e);
        return;
      }
      case Phase::kPrimitive:
        primitives_[current_]->Act(obs_, action_);
        AnnotatePrimitive();
        return;
    }
  }
}

env::StepResult CompositeController::Step() {
  SB_CHECK(!done_, "CompositeController::Step after the episode ended");
  env::StepResult res = env_->Step(action_);
  const bool done = res.terminated || res.truncated;
  ++episode_.length;
  episode_.episode_return += res.reward;
  if (res.info.success) ++episode_.successes;
  if (record_ != nullptr) {
    ++record_->env_steps;
    if (res.info.physics_diverged) ++record_->physics_diverged;
  }
  if (phase_ == Phase::kTransition) {
    TransitionEntry& e = pending_entry_;
    e.env_reward = res.reward;
    e.done = done;
    if (record_ != nullptr) {
      // transition index and reward are filled in when the transition ends
      record_->timeline.push_back({TimelineRow::kRunningTransition, 0.0, e.value, done});
      record_->timeline_entry.emplace_back(-1, -1);
    }
    running_.entries.push_back(std::move(e));
    if (done) {
      running_.ended_by_episode = true;
      running_.final_obs = res.obs;
      running_.final_proximity = ProximityOf(current_, res.obs);
      FinishTransition();
    }
  } else {
    SB_CHECK(phase_ == Phase::kPrimitive, "step outside a transition or a primitive");
    if (record_ != nullptr) {
      record_->timeline.push_back({TimelineRow::kPrimitiveStep, res.reward, 0.0, done});
      record_->timeline_entry.emplace_back(-1, -1);
    }
    const bool completed =
        env_->PrimitiveDone(current_, res.obs, /*init=*/false) || (done && res.info.success);
    if (completed) {
      awaiting_completed_ = true;
      phase_ = Phase::kChoose;
    }
    if (done) Resolve(completed);
  }
  obs_ = res.obs;
  if (done) {
    done_ = true;
    phase_ = Phase::kDone;
    if (record_ != nullptr) record_->episodes.push_back(episode_);
  } else {
    Advance();
  }
  return res;
}

rl::EpisodeRecord RunCompositeEpisode(CompositeController* controller, uint64_t seed,
                                      const CompositeStepCallback& on_step) {
  controller->Reset(seed);
  if (!on_step) {
    while (!controller->done()) controller->Step();
    return controller->episode();
  }
  while (!controller->done()) {
    const CompositeAnnotation a = controller->annotation();
    const env::StepResult r = controller->Step();
    on_step(a, r);
  }
  return controller->episode();
}

}  // namespace sb::hrl
