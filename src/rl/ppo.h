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
#include "rl/visit_nested.h"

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
    VisitNested(v, "adam.", adam);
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
// The policy part uses pi, d_mean, inv_std and d_ls; the value part (rl/value_loss.h) only vf.
struct PpoWorkspace {
  Mlp::Workspace pi, vf;
  Eigen::MatrixXd d_mean;
  Eigen::ArrayXd inv_std;  // (act_dim)
  Eigen::VectorXd d_ls;    // (act_dim) dL/dlogstd
};

// The policy's part of the loss (clipped surrogate - entropy_coef H; total holds that, value 0)
// and, with grad, its gradient with respect to the policy parameters (pi's W/b, then logstd:
// ActorCritic::num_policy_params() entries).
PpoLossTerms PpoPolicyLoss(const ActorCritic& ac, const TrainingBatch& mb, double clip,
                           double entropy_coef, PpoWorkspace* ws);
PpoLossTerms PpoPolicyLoss(const ActorCritic& ac, const TrainingBatch& mb, double clip,
                           double entropy_coef, PpoWorkspace* ws, Eigen::Ref<Eigen::VectorXd> grad);
// The value part, mean (V - R)^2 (unscaled), and, with grad, the gradient of value_coef times it
// with respect to the value network's parameters (rl/value_loss.h). It touches only ws->vf, so
// it may run concurrently with PpoPolicyLoss on the same workspace.
double PpoValueLoss(const ActorCritic& ac, const Eigen::Ref<const Eigen::MatrixXd>& inputs,
                    const Eigen::Ref<const Eigen::VectorXd>& returns, PpoWorkspace* ws);
double PpoValueLoss(const ActorCritic& ac, const Eigen::Ref<const Eigen::MatrixXd>& inputs,
                    const Eigen::Ref<const Eigen::VectorXd>& returns, double value_coef,
                    PpoWorkspace* ws, Eigen::Ref<Eigen::VectorXd> grad);

// The whole loss above on one minibatch at ac's current parameters. If grad is not null it receives
// dL/d(all parameters) in ActorCritic's "all parameters" layout.
PpoLossTerms PpoLoss(const ActorCritic& ac, const TrainingBatch& mb, double clip,
                     double entropy_coef, double value_coef, PpoWorkspace* ws,
                     Eigen::VectorXd* grad);

// One worker's share of a minibatch step, and the buffers for it (kept across iterations).
struct PpoChunk {
  PpoWorkspace ws;
  TrainingBatch mb;           // the worker's rows of the minibatch (policy part)
  Eigen::MatrixXd vf_inputs;  // the same rows' inputs and returns (value part)
  Eigen::VectorXd vf_returns;
  Eigen::VectorXd grad;  // all parameters: the policy part writes the head, value the tail
  PpoLossTerms terms;    // the policy part's
  double value = 0.0;    // the value part's mean (V - R)^2
};
struct PpoUpdateWorkspace {
  std::vector<PpoChunk> chunks;  // one per worker segment
  DiagnosticsWorkspace diagnostics;
};

// One PPO update on batch (advantages already normalised). adam must span ac.num_params().
// Each minibatch step computes every worker's loss and gradient on that worker's rows (one
// chunk each, split into a policy task and a value task, on pool when given) and averages them
// in worker order, as MpiAdam does; ws and pool may be null (a local workspace, serially: the
// same result). With W = 1 a pool of two threads still halves the update's critical path.
UpdateStats PpoUpdate(const PpoConfig& config, double lrmult, const TrainingBatch& batch,
                      ActorCritic* ac, Adam* adam, Rng* rng, PpoUpdateWorkspace* ws = nullptr,
                      WorkerPool* pool = nullptr);

}  // namespace sb::rl
