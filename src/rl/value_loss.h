#pragma once
// The value regression loss of every value function here (algorithms.md 2.5, 3.4 step 10):
// mean_j (V(x_j) - R_j)^2, with no value clipping.
#include <Eigen/Core>

#include "rl/mlp.h"

namespace sb::rl {

// Loss on inputs X (input_dim x B) and targets R (B). When grad is not null it receives
// dLoss/d(vf params) (vf.num_params()).
double ValueLoss(const Mlp& vf, const Eigen::Ref<const Eigen::MatrixXd>& X,
                 const Eigen::Ref<const Eigen::VectorXd>& R, Mlp::Workspace* ws,
                 Eigen::VectorXd* grad);
// The same loss, with the gradient of scale * loss written into grad (vf.num_params() entries,
// e.g. a segment of a larger parameter vector). Uses only ws.
double ValueLoss(const Mlp& vf, const Eigen::Ref<const Eigen::MatrixXd>& X,
                 const Eigen::Ref<const Eigen::VectorXd>& R, double scale, Mlp::Workspace* ws,
                 Eigen::Ref<Eigen::VectorXd> grad);

}  // namespace sb::rl
