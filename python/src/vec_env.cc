#include "vec_env.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "common/error.h"

namespace sb::py {

VecEnv::VecEnv(const std::string& task, int num_envs, int num_threads, const MakeOptions& options,
               AutoresetMode mode)
    : mode_(mode) {
  if (num_envs < 1)
    throw InputError("num_envs: value " + std::to_string(num_envs) + ": must be >= 1");
  if (num_threads < 1)
    throw InputError("num_threads: value " + std::to_string(num_threads) + ": must be >= 1");
  for (int i = 0; i < num_envs; ++i) {
    envs_.push_back(std::make_unique<EnvHandle>(task, options));
    action_.emplace_back(envs_.back()->spec().act_dim);
  }
  term_names_ = envs_.front()->reward_term_names();
  const int threads = std::min(num_threads, num_envs);
  if (threads > 1) pool_ = std::make_unique<rl::WorkerPool>(threads);
}

template <class F>
void VecEnv::ForEachEnv(F&& step_env) {
  const int n = num_envs();
  if (!pool_) {
    for (int i = 0; i < n; ++i) step_env(i);
    return;
  }
  // why dynamic: on a busy machine one thread may lose its core for a while; the others then
  // take its sub-envs instead of waiting at the end of the step. Which thread steps a sub-env
  // never changes its numbers (it owns its env and writes only its own rows).
  std::atomic<int> next{0};
  pool_->Run(pool_->num_threads(), [&](int) {
    for (int i = next.fetch_add(1); i < n; i = next.fetch_add(1)) step_env(i);
  });
}

void VecEnv::CheckOpen(const char* what) const {
  if (closed_)
    throw InputError(std::string(what) + ": the vector env of task '" + spec().task +
                     "' is closed (make a new one)");
}

void VecEnv::Reset(const std::vector<std::optional<uint64_t>>& seeds, double* obs) {
  CheckOpen("reset");
  SB_CHECK(static_cast<int>(seeds.size()) == num_envs(), "one seed per sub-env");
  const int obs_dim = spec().obs_dim;
  ForEachEnv([&](int i) {
    const Eigen::VectorXd& o = envs_[i]->Reset(seeds[i]);
    std::copy(o.data(), o.data() + obs_dim, obs + static_cast<size_t>(i) * obs_dim);
  });
  started_ = true;
}

void VecEnv::Step(const double* actions, const VecStepOut& out) {
  CheckOpen("step");
  if (!started_) throw InputError("step: call reset() before the first step");
  SB_CHECK(mode_ == AutoresetMode::kNextStep || out.final_obs != nullptr,
           "same-step autoreset needs final_obs");
  const int n = num_envs(), act_dim = spec().act_dim, obs_dim = spec().obs_dim;
  const int num_terms = static_cast<int>(term_names_.size());
  for (int i = 0; i < n; ++i) {
    // an autoreset step ignores its action, so only the others must be finite
    if (envs_[i]->episode_over()) continue;
    for (int j = 0; j < act_dim; ++j)
      if (!std::isfinite(actions[static_cast<size_t>(i) * act_dim + j]))
        throw InputError("step: actions[" + std::to_string(i) + ", " + std::to_string(j) + "] is " +
                         std::to_string(actions[static_cast<size_t>(i) * act_dim + j]) +
                         ": actions must be finite (no sub-env was stepped)");
  }
  ForEachEnv([&](int i) {
    EnvHandle& env = *envs_[i];
    double* obs = out.obs + static_cast<size_t>(i) * obs_dim;
    double* terms = out.terms + static_cast<size_t>(i) * num_terms;
    if (env.episode_over()) {
      const Eigen::VectorXd& o = env.Reset(std::nullopt);
      std::copy(o.data(), o.data() + obs_dim, obs);
      out.reward[i] = 0.0;
      out.terminated[i] = out.truncated[i] = out.success[i] = out.diverged[i] = false;
      out.reset[i] = true;
      std::fill(terms, terms + num_terms, 0.0);
      return;
    }
    Eigen::VectorXd& a = action_[i];
    std::copy(actions + static_cast<size_t>(i) * act_dim,
              actions + static_cast<size_t>(i + 1) * act_dim, a.data());
    const env::StepResult& r = env.Step(a);
    std::copy(r.obs.data(), r.obs.data() + obs_dim, obs);
    out.reward[i] = r.reward;
    out.terminated[i] = r.terminated;
    out.truncated[i] = r.truncated;
    out.success[i] = r.info.success;
    out.diverged[i] = r.info.physics_diverged;
    out.reset[i] = false;
    SB_CHECK(static_cast<int>(r.info.reward_terms.size()) == num_terms,
             "task " << spec().task << ": reward terms changed between steps");
    for (int k = 0; k < num_terms; ++k) terms[k] = r.info.reward_terms[k].second;
    if (mode_ == AutoresetMode::kSameStep && env.episode_over()) {
      std::copy(obs, obs + obs_dim, out.final_obs + static_cast<size_t>(i) * obs_dim);
      const Eigen::VectorXd& o = env.Reset(std::nullopt);
      std::copy(o.data(), o.data() + obs_dim, obs);
      out.reset[i] = true;
    }
  });
}

void VecEnv::Close() {
  for (auto& env : envs_) env->Close();
  pool_.reset();
  closed_ = true;
}

}  // namespace sb::py
