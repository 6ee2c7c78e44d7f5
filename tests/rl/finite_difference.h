#pragma once
// Central finite differences for the backward-pass tests: d f / d x_i ~ (f(x + h e_i) -
// f(x - h e_i)) / 2h, truncation error O(h^2 f''').
#include <functional>

#include <Eigen/Core>

namespace sb::rl::testing {

// h = 1e-6 balances truncation (~1e-12 f''') against rounding (~1e-16 |f| / h ~ 1e-10).
inline constexpr double kFdStep = 1e-6;
// Tolerance on |analytic - numeric| / max(1, |analytic|) for these smooth, O(1) functions.
inline constexpr double kFdTol = 1e-6;

inline Eigen::VectorXd NumericGradient(const std::function<double(const Eigen::VectorXd&)>& f,
                                       const Eigen::VectorXd& x, double h = kFdStep) {
  Eigen::VectorXd g(x.size());
  Eigen::VectorXd xp = x;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    xp[i] = x[i] + h;
    const double fp = f(xp);
    xp[i] = x[i] - h;
    const double fm = f(xp);
    xp[i] = x[i];
    g[i] = (fp - fm) / (2.0 * h);
  }
  return g;
}

// max_i |a_i - b_i| / max(1, |a_i|)
inline double MaxRelError(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    worst = std::max(worst, std::abs(a[i] - b[i]) / std::max(1.0, std::abs(a[i])));
  return worst;
}

}  // namespace sb::rl::testing
