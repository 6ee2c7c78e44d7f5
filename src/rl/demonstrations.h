#pragma once
// Demonstrations for behaviour cloning: episodes of a scripted controller on a real task env,
// recorded as (observation, action) columns with each step's discounted return. Only episodes
// with at least one success step are kept, so the clone learns from what works. DAgger rounds
// (CollectLabelledByController) let a learner act and the controller label what it visits.
//
// Seeds: episode e resets with the e-th draw of Rng(MixSeed(seed, kDemoStream)); the optional
// executed-action noise (DART-style: the recorded label stays the controller's clean action)
// draws from the same stream. Same env, controller, options and seed: same demonstrations, bit
// for bit.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "env/env.h"

namespace sb::rl {

// A scripted controller seen as a policy: `reset` once with the first observation of an
// episode, then `act` once per step (it may keep a phase clock between calls).
struct DemoController {
  std::string name;
  std::function<void(const Eigen::VectorXd& obs)> reset;
  std::function<Eigen::VectorXd(const Eigen::VectorXd& obs)> act;
};

struct DemoOptions {
  int episodes = 200;  // attempted episodes
  uint64_t seed = 1;
  double gamma = 0.99;  // discount of the recorded returns (the trainer's gamma)
  // std of Gaussian noise added to the executed action (not to the recorded one); 0 = none
  double action_noise = 0.0;
  // DAgger only: the share of steps (drawn per step) on which the controller's own action is
  // executed instead of the actor's (Ross et al.'s beta), so the states stay nearer the
  // controller's; 0 = the actor always acts
  double expert_share = 0.0;
};

struct Demonstrations {
  Eigen::MatrixXd obs;      // obs_dim x N, the kept episodes' steps in episode order
  Eigen::MatrixXd actions;  // act_dim x N, the controller's action at each observation
  // N, sum_k gamma^k r_{t+k} to the episode's end; 0 after the last step whether it terminated
  // or was truncated (a successful jaco-pick episode terminates on success)
  Eigen::VectorXd returns;
  std::vector<int> episode_lengths;  // kept episodes
  std::vector<double> episode_returns;
  int attempted = 0;
  int kept = 0;  // == episode_lengths.size()

  int size() const { return static_cast<int>(obs.cols()); }
};

struct DemoEpisode {
  int index = 0;  // 0-based attempt number
  bool success = false;
  int length = 0;
  double episode_return = 0.0;
};

inline constexpr uint64_t kDemoStream = 2000001;

// Runs options.episodes episodes of controller on env. on_episode (optional) sees each attempt.
// Throws InputError for a controller action of the wrong size or a non-finite one.
Demonstrations CollectDemonstrations(
    env::Env* env, const DemoController& controller, const DemoOptions& options,
    const std::function<void(const DemoEpisode&)>& on_episode = {});

// A learner's action for an observation (e.g. a cloned policy's mean).
using DemoActor = std::function<Eigen::VectorXd(const Eigen::VectorXd& obs)>;

// DAgger (Ross, Gordon and Bagnell 2011): `actor` acts (plus options.action_noise) while
// controller, reset and stepped exactly as in CollectDemonstrations, labels every visited
// observation with its own action. Every episode is kept, successful or not: the states the
// learner drifts into are the ones it needs labels for. Returns are the actor's.
Demonstrations CollectLabelledByController(
    env::Env* env, const DemoController& controller, const DemoActor& actor,
    const DemoOptions& options, const std::function<void(const DemoEpisode&)>& on_episode = {});

// Appends more's steps and episodes to *into (attempted and kept add up).
void AppendDemonstrations(const Demonstrations& more, Demonstrations* into);

}  // namespace sb::rl
