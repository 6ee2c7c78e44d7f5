#pragma once
// Conjugate gradient for A x = b with A symmetric positive definite, given only x -> A x
// (algorithms.md 1.8): x = 0, r = p = b; up to `iterations` times: z = A p, alpha = r.r / p.z,
// x += alpha p, r -= alpha z, mu = r'.r' / r.r, p = r + mu p; stop once r.r < residual_tol.
#include <functional>

#include <Eigen/Core>

namespace sb::rl {

Eigen::VectorXd ConjugateGradient(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& matrix_vector,
    const Eigen::VectorXd& b, int iterations, double residual_tol = 1e-10);

}  // namespace sb::rl
