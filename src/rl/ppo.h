#pragma once
// PPO (algorithms.md 3.5): per minibatch,
//   r = exp(log pi(a|s) - log pi_old(a|s)),
//   L = -mean(min(r A, clip(r, 1 - eps, 1 + eps) A)) - entropy_coef H + value_coef mean (V - R)^2,
// over `epochs` passes of shuffled minibatches (ShuffleEpoch: minibatch_size rows from each
// worker's segment, partial batch dropped), one Adam over all parameters (policy, logstd,
// value). eps and the learning rate are scaled by lrmult.
#include <vector>

#include <Eigen/Core>

#include "common/rng.h"
#include "rl/actor_critic.h"
#include "rl/adam.h"
#include "rl/parallel_for.h"
#include "rl/training_batch.h"

namespace sb::rl {

struct PpoConfig {
  double clip_param = 0.2;      // eps (x lrmult)
  int epochs = 10;              // optim_epochs
  int minibatch_size = 64;      // optim_batchsize; min(64, N) is used
  double learning_rate = 1e-4;  // optim_stepsize (x lrmult); the flat-PPO scripts use 3e-4
  double entropy_coef = 0.0;    // entcoeff
  double value_coef = 1.0;
  double gae_lambda = 0.95;   // hard-coded in the reference
  double adv_min_std = 1e-6;  // advantage normalisation: divide by max(std, this)
  AdamConfig adam;            // no clipping for flat PPO

  template <class V>
  void Visit(V& v) {
    v("clip_param", clip_param);
    v("epochs", epochs);
    v("minibatch_size", minibatch_size);
    v("learning_rate", learning_rate);
    v("entropy_coef", entropy_coef);
    v("value_coef", value_coef);
    v("gae_lambda", gae_lambda);
    v("adv_min_std", adv_min_std);
    v("adam.beta1", adam.beta1);
    v("adam.beta2", adam.beta2);
    v("adam.epsilon", adam.epsilon);
    v("adam.grad_clip", adam.grad_clip);
  }
};

struct PpoLossTerms {
  double total = 0.0;
  double policy = 0.0;   // clipped surrogate loss
  double value = 0.0;    // mean (V - R)^2
  double entropy = 0.0;  // H (not scaled)
  double clipfrac = 0.0;
};

// Buffers for PpoLoss; reused across minibatches.
struct PpoWorkspace {
  Mlp::Workspace pi, vf;
  Eigen::MatrixXd d_mean, d_logstd;
  Eigen::VectorXd grad_pi, grad_vf;
  Eigen::ArrayXd inv_std;  // (act_dim)
  Eigen::VectorXd d_ls;    // (act_dim) dL/dlogstd
  Eigen::MatrixXd err;     // (1 x B) V - R, then dL/dV
};

// The loss above on one minibatch at ac's current parameters. If grad is not null it receives
// dL/d(all parameters) in ActorCritic's "all parameters" layout.
PpoLossTerms PpoLoss(const ActorCritic& ac, const TrainingBatch& mb, double clip,
                     double entropy_coef, double value_coef, PpoWorkspace* ws,
                     Eigen::VectorXd* grad);

// One worker's share of a minibatch step, and the buffers for it (kept across iterations).
struct PpoChunk {
  PpoWorkspace ws;
  TrainingBatch mb;  // the worker's rows of the minibatch
  Eigen::VectorXd grad;
  PpoLossTerms terms;
};
struct PpoUpdateWorkspace {
  std::vector<PpoChunk> chunks;  // one per worker segment
  DiagnosticsWorkspace diagnostics;
};

// One PPO update on batch (advantages already normalised). adam must span ac.num_params().
// Each minibatch step computes every worker's loss and gradient on that worker's rows (one
// chunk each, on pool when given) and averages them in worker order, as MpiAdam does; ws and
// pool may be null (a local workspace, serially: the same result).
UpdateStats PpoUpdate(const PpoConfig& config, double lrmult, const TrainingBatch& batch,
                      ActorCritic* ac, Adam* adam, Rng* rng, PpoUpdateWorkspace* ws = nullptr,
                      WorkerPool* pool = nullptr);

}  // namespace sb::rl
