#include "rl/conjugate_gradient.h"

namespace sb::rl {

Eigen::VectorXd ConjugateGradient(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& matrix_vector,
    const Eigen::VectorXd& b, int iterations, double residual_tol) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(b.size());
  Eigen::VectorXd r = b;
  Eigen::VectorXd p = b;
  double rr = r.squaredNorm();
  for (int i = 0; i < iterations; ++i) {
    const Eigen::VectorXd z = matrix_vector(p);
    const double alpha = rr / p.dot(z);
    x += alpha * p;
    r -= alpha * z;
    const double rr_new = r.squaredNorm();
    p = r + (rr_new / rr) * p;
    rr = rr_new;
    if (rr < residual_tol) break;
  }
  return x;
}

}  // namespace sb::rl
