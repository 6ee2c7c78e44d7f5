#include "rl/gaussian.h"

#include <cmath>

#include <doctest/doctest.h>

#include "finite_difference.h"

namespace sb::rl {
namespace {

using testing::kFdTol;
using testing::MaxRelError;
using testing::NumericGradient;

struct Fixture {
  Eigen::MatrixXd mean{{0.3, -1.0, 0.0}, {1.2, 0.5, -0.4}};
  Eigen::VectorXd logstd{{-0.5, 0.4}};
  Eigen::MatrixXd actions{{0.1, -0.2, 1.5}, {0.9, 0.0, -1.1}};
};

// the product of two 1-D normal densities, written out
double ClosedFormLogProb(double a0, double a1, double m0, double m1, double s0, double s1) {
  const double p0 = std::exp(-0.5 * std::pow((a0 - m0) / s0, 2)) / (s0 * std::sqrt(2 * M_PI));
  const double p1 = std::exp(-0.5 * std::pow((a1 - m1) / s1, 2)) / (s1 * std::sqrt(2 * M_PI));
  return std::log(p0 * p1);
}

TEST_CASE("gaussian: log-prob equals the closed form") {
  Fixture f;
  const Eigen::VectorXd lp = GaussianLogProb(f.mean, f.logstd, f.actions);
  for (int j = 0; j < 3; ++j)
    CHECK(lp[j] == doctest::Approx(ClosedFormLogProb(f.actions(0, j), f.actions(1, j), f.mean(0, j),
                                                     f.mean(1, j), std::exp(f.logstd[0]),
                                                     std::exp(f.logstd[1])))
                       .epsilon(1e-13));
}

TEST_CASE("gaussian: entropy equals the closed form 1/2 log((2 pi e)^d det Sigma)") {
  const Eigen::VectorXd logstd{{-0.5, 0.4, 1.0}};
  const double det = std::exp(2 * (-0.5 + 0.4 + 1.0));
  CHECK(GaussianEntropy(logstd) ==
        doctest::Approx(0.5 * std::log(std::pow(2 * M_PI * M_E, 3) * det)).epsilon(1e-14));
}

TEST_CASE("gaussian: KL equals the closed form, is zero for equal arguments, and is positive") {
  Fixture f;
  const Eigen::MatrixXd mean_q = f.mean.array() + 0.3;
  const Eigen::VectorXd logstd_q{{0.1, -0.2}};
  const Eigen::VectorXd kl = GaussianKl(f.mean, f.logstd, mean_q, logstd_q);
  for (int j = 0; j < 3; ++j) {
    // sum over dims of the 1-D formula log(s_q/s_p) + (s_p^2 + (m_p - m_q)^2) / (2 s_q^2) - 1/2
    double expected = 0.0;
    for (int i = 0; i < 2; ++i) {
      const double sp = std::exp(f.logstd[i]), sq = std::exp(logstd_q[i]);
      expected += std::log(sq / sp) +
                  (sp * sp + std::pow(f.mean(i, j) - mean_q(i, j), 2)) / (2 * sq * sq) - 0.5;
    }
    CHECK(kl[j] == doctest::Approx(expected).epsilon(1e-13));
    CHECK(kl[j] > 0.0);
  }
  CHECK(GaussianKl(f.mean, f.logstd, f.mean, f.logstd).cwiseAbs().maxCoeff() < 1e-15);
}

TEST_CASE("gaussian: KL matches a Monte Carlo estimate E_p[log p - log q]") {
  const Eigen::VectorXd mp{{0.2, -0.1}}, lsp{{-0.3, 0.2}}, mq{{0.5, 0.3}}, lsq{{0.0, -0.1}};
  Rng rng(9);
  const int n = 200000;
  Eigen::MatrixXd a(2, n);
  for (int j = 0; j < n; ++j) GaussianSample(mp, lsp, &rng, a.col(j));
  const Eigen::MatrixXd Mp = mp.replicate(1, n), Mq = mq.replicate(1, n);
  const double mc = (GaussianLogProb(Mp, lsp, a) - GaussianLogProb(Mq, lsq, a)).mean();
  const double exact = GaussianKl(mp, lsp, mq, lsq)[0];
  // standard error of the estimate is ~ std(log ratio) / sqrt(n) ~ 2e-3
  CHECK(std::abs(mc - exact) < 1e-2);
}

TEST_CASE("gaussian: log-prob gradients w.r.t. mean and log-std match central differences") {
  Fixture f;
  Eigen::MatrixXd d_mean, d_logstd;
  GaussianLogProbGrad(f.mean, f.logstd, f.actions, &d_mean, &d_logstd);
  for (int j = 0; j < 3; ++j) {
    const Eigen::VectorXd num_mean = NumericGradient(
        [&](const Eigen::VectorXd& m) { return GaussianLogProb(m, f.logstd, f.actions.col(j))[0]; },
        f.mean.col(j));
    CHECK(MaxRelError(d_mean.col(j), num_mean) < kFdTol);
    const Eigen::VectorXd num_ls = NumericGradient(
        [&](const Eigen::VectorXd& ls) {
          return GaussianLogProb(f.mean.col(j), ls, f.actions.col(j))[0];
        },
        f.logstd);
    CHECK(MaxRelError(d_logstd.col(j), num_ls) < kFdTol);
  }
}

TEST_CASE("gaussian: samples have the right moments and depend only on the seed") {
  const Eigen::VectorXd mean{{1.0, -2.0}}, logstd{{std::log(0.5), std::log(2.0)}};
  Rng rng(3);
  const int n = 100000;
  Eigen::MatrixXd a(2, n);
  for (int j = 0; j < n; ++j) GaussianSample(mean, logstd, &rng, a.col(j));
  const Eigen::VectorXd m = a.rowwise().mean();
  CHECK(m[0] == doctest::Approx(1.0).epsilon(0.01));
  CHECK(m[1] == doctest::Approx(-2.0).epsilon(0.01));
  const Eigen::MatrixXd c = a.colwise() - m;
  CHECK(std::sqrt(c.row(0).squaredNorm() / n) == doctest::Approx(0.5).epsilon(0.01));
  CHECK(std::sqrt(c.row(1).squaredNorm() / n) == doctest::Approx(2.0).epsilon(0.01));
  Rng r1(42), r2(42);
  Eigen::VectorXd x1(2), x2(2);
  GaussianSample(mean, logstd, &r1, x1);
  GaussianSample(mean, logstd, &r2, x2);
  CHECK(x1 == x2);
}

}  // namespace
}  // namespace sb::rl
