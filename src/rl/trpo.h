#pragma once
// TRPO (algorithms.md 3.4). The policy parameters theta = [pi MLP; logstd] take one natural
// gradient step per iteration:
//   L(theta) = mean(exp(log pi(a|s) - log pi_old(a|s)) A) - entropy_coef H (maximised),
//   g = dL/dtheta at theta_old; s = CG(F + damping I, g) with F the Fisher matrix of the
//   Gaussian policy on every fvp_subsample-th sample; full step = s / sqrt(s'Fs / (2 max_kl));
//   backtracking: step sizes 1, 1/2, ... (line_search_steps tries), accept the first with
//   finite values, mean KL <= kl_accept_factor max_kl and L - L_old >= 0, else keep theta_old.
// The value network is then fitted by Adam (vf_iters epochs of minibatches of 64 rows per
// worker). Gradients, surrogate and KL are means over the whole batch, which equals the
// reference's average of per-worker means because every worker holds the same number of rows.
//
// Fisher-vector products are exact: at theta = theta_old the Hessian of mean KL(pi_old || pi)
// is F = mean_j J_j' diag(1/sigma^2) J_j on the mean network (J_j = dmu(s_j)/dtheta) plus 2 I on
// logstd, evaluated with one forward-mode (Jvp) and one reverse-mode pass per product.
//
// Data parallelism (docs/learning_results.md, throughput): every full-batch pass (surrogate,
// gradient, KL, Fisher products, value diagnostics) is split into one chunk per worker segment
// and the chunks' sums are added in worker order, and each value-fit step computes each
// worker's minibatch gradient separately and averages them in worker order (as MpiAdam). The
// chunks run on a WorkerPool when one is given; the result is the same bits with or without it.
// With a single worker segment the policy step and the value fit run side by side on the pool
// instead (they touch disjoint parameters; the value fit alone draws from rng).
#include <vector>

#include <Eigen/Core>

#include "common/rng.h"
#include "rl/actor_critic.h"
#include "rl/adam.h"
#include "rl/parallel_for.h"
#include "rl/training_batch.h"
#include "rl/visit_nested.h"

namespace sb::rl {

struct TrpoConfig {
  double max_kl = 0.01;
  int cg_iters = 10;
  double cg_damping = 0.1;
  int fvp_subsample = 5;          // Fisher products on every 5th sample
  int line_search_steps = 10;     // halvings of the step size
  double kl_accept_factor = 1.5;  // accept only mean KL <= this * max_kl
  double entropy_coef = 0.0;      // entcoeff
  double gae_lambda = 0.98;       // hard-coded in the reference
  double vf_stepsize = 1e-3;      // value Adam learning rate, constant
  int vf_iters = 5;               // value epochs
  int vf_minibatch_size = 64;     // rows per worker per value Adam step
  AdamConfig vf_adam;

  template <class V>
  void Visit(V& v) {
    v("max_kl", max_kl);
    v("cg_iters", cg_iters);
    v("cg_damping", cg_damping);
    v("fvp_subsample", fvp_subsample);
    v("line_search_steps", line_search_steps);
    v("kl_accept_factor", kl_accept_factor);
    v("entropy_coef", entropy_coef);
    v("gae_lambda", gae_lambda);
    v("vf_stepsize", vf_stepsize);
    v("vf_iters", vf_iters);
    v("vf_minibatch_size", vf_minibatch_size);
    VisitNested(v, "vf_adam.", vf_adam);
  }
};

// L(theta) at ac's current policy parameters; grad (num_policy_params) if not null.
double TrpoSurrogate(const ActorCritic& ac, const TrainingBatch& batch, double entropy_coef,
                     Eigen::VectorXd* grad);

// Mean KL(pi_old || pi) over the batch at ac's current parameters.
double MeanKl(const ActorCritic& ac, const TrainingBatch& batch);

// F v (without damping) at ac's current parameters on batch's inputs, v in the policy
// parameter layout. ws must hold a forward pass of ac.pi() on batch.inputs (FisherForward).
Eigen::VectorXd FisherVectorProduct(const ActorCritic& ac, const Eigen::VectorXd& v,
                                    int num_samples, Mlp::Workspace* ws);
void FisherForward(const ActorCritic& ac, const TrainingBatch& batch, Mlp::Workspace* ws);

// Buffers of one chunk (worker segment) of TRPO's passes; kept across iterations so that no
// pass allocates once the sizes have been seen.
struct TrpoChunk {
  Mlp::Workspace pi;          // forward at the parameters being evaluated
  Mlp::Workspace fisher;      // forward at theta_old on the chunk's Fisher subsample
  Mlp::Workspace vf;          // value network (fit minibatches, diagnostics)
  Eigen::MatrixXd d_mean;     // dL/dmean of the chunk, or the weighted J v
  Eigen::VectorXd d_logstd;   // dL/dlogstd of the chunk
  Eigen::VectorXd grad;       // the chunk's share of the gradient or of F v (pi's parameters)
  Eigen::VectorXd vf_grad;    // the chunk's value minibatch gradient
  Eigen::MatrixXd mb_inputs;  // the chunk's value minibatch
  Eigen::VectorXd mb_returns;
  Eigen::ArrayXd inv_std, var_old, inv_2var;  // per action dimension
  double surrogate_sum = 0.0;                 // sum_j r_j A_j over the chunk
  double kl_sum = 0.0;                        // sum_j KL_j over the chunk
};
struct TrpoWorkspace {
  std::vector<TrpoChunk> chunks;  // one per worker segment
  DiagnosticsWorkspace diagnostics;
};

struct SurrogateKl {
  double surrogate = 0.0;  // L(theta)
  double kl = 0.0;         // mean KL(pi_old || pi_theta)
};
// L and mean KL from one forward pass per chunk, plus grad (num_policy_params) if not null:
// the same quantities as TrpoSurrogate and MeanKl, to rounding. pool may be null.
SurrogateKl TrpoSurrogateAndKl(const ActorCritic& ac, const TrainingBatch& batch,
                               double entropy_coef, Eigen::VectorXd* grad, TrpoWorkspace* ws,
                               WorkerPool* pool);

// One TRPO iteration on batch (advantages already normalised): policy step, then the value
// fit with vf_adam (spanning ac.vf().num_params()) and rng for the minibatch shuffles. ws and
// pool may be null (then a local workspace, serially; the same result).
UpdateStats TrpoUpdate(const TrpoConfig& config, const TrainingBatch& batch, ActorCritic* ac,
                       Adam* vf_adam, Rng* rng, TrpoWorkspace* ws = nullptr,
                       WorkerPool* pool = nullptr);

}  // namespace sb::rl
