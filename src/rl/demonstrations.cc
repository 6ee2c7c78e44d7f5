#include "rl/demonstrations.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "common/rng.h"

namespace sb::rl {

namespace {

// actor empty: the controller acts and only successful episodes are kept; otherwise actor acts,
// the controller labels, and every episode is kept.
Demonstrations Collect(env::Env* env, const DemoController& controller, const DemoActor& actor,
                       const DemoOptions& options,
                       const std::function<void(const DemoEpisode&)>& on_episode) {
  SB_CHECK(env != nullptr && controller.reset && controller.act,
           "demonstrations need an env and a controller with reset and act");
  if (options.episodes < 1)
    throw InputError("demonstrations: field 'episodes': need at least 1, got " +
                     std::to_string(options.episodes));
  if (!(options.expert_share >= 0.0 && options.expert_share <= 1.0))
    throw InputError("demonstrations: field 'expert_share': must be in [0, 1]");
  if (!(options.action_noise >= 0.0))
    throw InputError("demonstrations: field 'action_noise': must be >= 0");
  const env::EnvSpec& spec = env->spec();
  Rng rng(MixSeed(options.seed, kDemoStream));
  // kept steps, appended episode by episode (columns copied into matrices at the end)
  std::vector<Eigen::VectorXd> obs_kept, act_kept;
  std::vector<double> returns_kept;
  Demonstrations out;
  for (int e = 0; e < options.episodes; ++e) {
    std::vector<Eigen::VectorXd> obs_ep, act_ep;
    std::vector<double> rewards;
    bool success = false;
    Eigen::VectorXd obs = env->Reset(rng.NextU64());
    controller.reset(obs);
    while (true) {
      const Eigen::VectorXd action = controller.act(obs);
      if (action.size() != spec.act_dim || !action.allFinite())
        throw InputError("demo controller '" + controller.name + "': action of size " +
                         std::to_string(action.size()) + " (expected " +
                         std::to_string(spec.act_dim) + ", all finite)");
      const bool expert_acts =
          !actor || (options.expert_share > 0.0 && rng.Uniform() < options.expert_share);
      Eigen::VectorXd executed = expert_acts ? action : actor(obs);
      if (executed.size() != spec.act_dim)
        throw InputError("demonstrations: the actor's action has size " +
                         std::to_string(executed.size()) + " (expected " +
                         std::to_string(spec.act_dim) + ")");
      if (options.action_noise > 0.0)
        for (int i = 0; i < executed.size(); ++i)
          executed[i] += options.action_noise * rng.Normal();
      env::StepResult r = env->Step(executed);
      obs_ep.push_back(obs);
      act_ep.push_back(action);
      rewards.push_back(r.reward);
      success |= r.info.success;
      if (r.terminated || r.truncated) break;
      obs = std::move(r.obs);
    }
    double episode_return = 0.0;
    for (double x : rewards) episode_return += x;
    ++out.attempted;
    if (on_episode) on_episode({e, success, static_cast<int>(rewards.size()), episode_return});
    if (!success && !actor) continue;
    std::vector<double> g(rewards.size());
    double acc = 0.0;
    for (size_t t = rewards.size(); t-- > 0;) g[t] = acc = rewards[t] + options.gamma * acc;
    obs_kept.insert(obs_kept.end(), obs_ep.begin(), obs_ep.end());
    act_kept.insert(act_kept.end(), act_ep.begin(), act_ep.end());
    returns_kept.insert(returns_kept.end(), g.begin(), g.end());
    out.episode_lengths.push_back(static_cast<int>(rewards.size()));
    out.episode_returns.push_back(episode_return);
    ++out.kept;
  }
  const int n = static_cast<int>(obs_kept.size());
  out.obs.resize(spec.obs_dim, n);
  out.actions.resize(spec.act_dim, n);
  out.returns.resize(n);
  for (int j = 0; j < n; ++j) {
    out.obs.col(j) = obs_kept[j];
    out.actions.col(j) = act_kept[j];
    out.returns[j] = returns_kept[j];
  }
  return out;
}

}  // namespace

Demonstrations CollectDemonstrations(env::Env* env, const DemoController& controller,
                                     const DemoOptions& options,
                                     const std::function<void(const DemoEpisode&)>& on_episode) {
  return Collect(env, controller, {}, options, on_episode);
}

Demonstrations CollectLabelledByController(
    env::Env* env, const DemoController& controller, const DemoActor& actor,
    const DemoOptions& options, const std::function<void(const DemoEpisode&)>& on_episode) {
  SB_CHECK(actor, "DAgger needs an actor");
  return Collect(env, controller, actor, options, on_episode);
}

void AppendDemonstrations(const Demonstrations& more, Demonstrations* into) {
  SB_CHECK(into->size() == 0 ||
               (into->obs.rows() == more.obs.rows() && into->actions.rows() == more.actions.rows()),
           "demonstrations of different sizes");
  const int n = into->size(), m = more.size();
  Eigen::MatrixXd obs(more.obs.rows(), n + m), actions(more.actions.rows(), n + m);
  Eigen::VectorXd returns(n + m);
  if (n > 0) {
    obs.leftCols(n) = into->obs;
    actions.leftCols(n) = into->actions;
    returns.head(n) = into->returns;
  }
  obs.rightCols(m) = more.obs;
  actions.rightCols(m) = more.actions;
  returns.tail(m) = more.returns;
  into->obs = std::move(obs);
  into->actions = std::move(actions);
  into->returns = std::move(returns);
  into->episode_lengths.insert(into->episode_lengths.end(), more.episode_lengths.begin(),
                               more.episode_lengths.end());
  into->episode_returns.insert(into->episode_returns.end(), more.episode_returns.begin(),
                               more.episode_returns.end());
  into->attempted += more.attempted;
  into->kept += more.kept;
}

}  // namespace sb::rl
