#include "rl/value_loss.h"

#include "common/error.h"

namespace sb::rl {

namespace {

// grad null: the loss only
double Loss(const Mlp& vf, const Eigen::Ref<const Eigen::MatrixXd>& X,
            const Eigen::Ref<const Eigen::VectorXd>& R, double scale, Mlp::Workspace* ws,
            Eigen::Ref<Eigen::VectorXd>* grad) {
  SB_CHECK(vf.output_size() == 1 && X.cols() == R.size() && R.size() > 0,
           "value loss: need a scalar network and one target per column");
  const double n = static_cast<double>(R.size());
  const Eigen::MatrixXd& v = vf.Forward(X, ws);
  // V - R in the workspace's output-gradient buffer (Backward reads dY from there), so that a
  // call of a size already seen allocates nothing
  Eigen::MatrixXd& err = ws->delta.back();
  err = v.row(0) - R.transpose();
  const double loss = err.squaredNorm() / n;
  if (grad != nullptr) {
    err *= 2.0 * scale * (1.0 / n);
    vf.Backward(err, ws, *grad);
  }
  return loss;
}

}  // namespace

double ValueLoss(const Mlp& vf, const Eigen::Ref<const Eigen::MatrixXd>& X,
                 const Eigen::Ref<const Eigen::VectorXd>& R, Mlp::Workspace* ws,
                 Eigen::VectorXd* grad) {
  if (grad == nullptr) return Loss(vf, X, R, 1.0, ws, nullptr);
  grad->resize(vf.num_params());
  Eigen::Ref<Eigen::VectorXd> view(*grad);
  return Loss(vf, X, R, 1.0, ws, &view);
}

double ValueLoss(const Mlp& vf, const Eigen::Ref<const Eigen::MatrixXd>& X,
                 const Eigen::Ref<const Eigen::VectorXd>& R, double scale, Mlp::Workspace* ws,
                 Eigen::Ref<Eigen::VectorXd> grad) {
  return Loss(vf, X, R, scale, ws, &grad);
}

}  // namespace sb::rl
