#include "rl/rollout.h"

#include "common/error.h"

namespace sb::rl {

RolloutWorker::RolloutWorker(int index, std::unique_ptr<env::Env> env, uint64_t seed)
    : index_(index), env_(std::move(env)), rng_(seed) {
  SB_CHECK(env_ != nullptr, "worker " << index << ": the env factory returned null");
}

void RolloutWorker::StartEpisode() {
  episode_seed_ = rng_.NextU64();
  obs_ = env_->Reset(episode_seed_);
  episode_actions_.clear();
  episode_ = EpisodeRecord{};
  started_ = true;
}

void RolloutWorker::Collect(const ActorCritic& policy, int steps, Segment* out) {
  const env::EnvSpec& spec = env_->spec();
  SB_CHECK(policy.obs_dim() == spec.obs_dim && policy.act_dim() == spec.act_dim,
           "policy shape does not match " << spec.task);
  if (!started_) StartEpisode();
  out->obs.resize(spec.obs_dim, steps);
  out->actions.resize(spec.act_dim, steps);
  GaeInput& g = out->gae;
  g.rewards.resize(steps);
  g.values.resize(steps);
  g.terminated.assign(steps, false);
  g.truncated.assign(steps, false);
  g.bootstrap_values = Eigen::VectorXd::Zero(steps);
  out->episodes.clear();
  out->physics_diverged = 0;
  action_.resize(spec.act_dim);

  for (int t = 0; t < steps; ++t) {
    out->obs.col(t) = obs_;
    g.values[t] = policy.Act(obs_, /*deterministic=*/false, &rng_, &ws_, action_);
    // the learning's action is the Gaussian's own (a residual policy's base is not learned)
    out->actions.col(t) = policy.has_base() ? ws_.policy_action : action_;
    env::StepResult r = env_->Step(action_);
    episode_actions_.insert(episode_actions_.end(), action_.data(),
                            action_.data() + action_.size());
    g.rewards[t] = r.reward;
    episode_.episode_return += r.reward;
    episode_.length += 1;
    if (r.info.success) episode_.successes += 1;
    if (r.info.physics_diverged) out->physics_diverged += 1;
    if (r.terminated || r.truncated) {
      g.terminated[t] = r.terminated;
      g.truncated[t] = r.truncated && !r.terminated;
      if (g.truncated[t]) g.bootstrap_values[t] = policy.Value(r.obs, &ws_);
      out->episodes.push_back(episode_);
      StartEpisode();
    } else {
      obs_ = std::move(r.obs);
    }
  }
  // V of the observation the next segment starts from
  g.last_value = policy.Value(obs_, &ws_);
}

RolloutWorker::State RolloutWorker::GetState() const {
  State s;
  s.rng = rng_.GetState();
  s.started = started_;
  s.episode_seed = episode_seed_;
  s.actions = episode_actions_;
  s.episode = episode_;
  s.obs = obs_;
  return s;
}

void RolloutWorker::Restore(const State& state, const std::string& source) {
  rng_.SetState(state.rng);
  started_ = state.started;
  episode_seed_ = state.episode_seed;
  episode_actions_ = state.actions;
  episode_ = state.episode;
  if (!started_) {
    obs_.resize(0);
    return;
  }
  const int act_dim = env_->spec().act_dim;
  const std::string where = source + ": worker " + std::to_string(index_) + ": ";
  if (static_cast<int>(state.actions.size()) % act_dim != 0)
    throw InputError(where + "field 'actions': " + std::to_string(state.actions.size()) +
                     " values is not a multiple of act_dim " + std::to_string(act_dim));
  // replay the episode in progress
  obs_ = env_->Reset(episode_seed_);
  const int n = static_cast<int>(state.actions.size()) / act_dim;
  Eigen::VectorXd a(act_dim);
  for (int t = 0; t < n; ++t) {
    for (int i = 0; i < act_dim; ++i) a[i] = state.actions[static_cast<size_t>(t) * act_dim + i];
    env::StepResult r = env_->Step(a);
    if (r.terminated || r.truncated)
      throw InputError(where + "field 'actions': replay ended the episode at step " +
                       std::to_string(t + 1) + " of " + std::to_string(n) +
                       " (is the environment deterministic?)");
    obs_ = std::move(r.obs);
  }
  if (obs_.size() != state.obs.size() || obs_ != state.obs)
    throw InputError(where +
                     "field 'obs': the replayed observation differs from the saved one "
                     "(a different or non-deterministic environment)");
}

std::vector<std::unique_ptr<RolloutWorker>> MakeWorkers(const EnvFactory& factory, int num_workers,
                                                        uint64_t seed) {
  return MakeWorkers(factory, 0, num_workers, seed);
}

std::vector<std::unique_ptr<RolloutWorker>> MakeWorkers(const EnvFactory& factory, int first,
                                                        int count, uint64_t seed) {
  SB_CHECK(count >= 1 && first >= 0, "need at least one worker");
  std::vector<std::unique_ptr<RolloutWorker>> workers;
  for (int w = first; w < first + count; ++w)
    workers.push_back(std::make_unique<RolloutWorker>(w, factory(w), MixSeed(seed, w)));
  return workers;
}

void CollectParallel(const ActorCritic& policy, int steps,
                     const std::vector<std::unique_ptr<RolloutWorker>>& workers,
                     std::vector<Segment>* segments, WorkerPool* pool) {
  segments->resize(workers.size());
  // why a pool: starting W - 1 threads every iteration costs more than handing them a job
  ParallelFor(pool, static_cast<int>(workers.size()),
              [&](int w) { workers[w]->Collect(policy, steps, &(*segments)[w]); });
}

}  // namespace sb::rl
