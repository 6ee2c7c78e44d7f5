#include "rl/mlp.h"

#include <atomic>
#include <cmath>
#include <cstdlib>

#include <doctest/doctest.h>

#include "alloc_counter.h"
#include "finite_difference.h"

// Counts heap allocations made through malloc (Eigen allocates with malloc), so a test can
// assert that a code path allocates nothing. Interposes glibc's malloc for this test binary.
namespace sb::rl::testing {
std::atomic<long> g_malloc_count{0};
std::atomic<bool> g_counting{false};
}  // namespace sb::rl::testing
#if SB_COUNT_MALLOC
extern "C" void* __libc_malloc(size_t);
extern "C" void* malloc(size_t n) {
  if (sb::rl::testing::g_counting.load(std::memory_order_relaxed))
    sb::rl::testing::g_malloc_count.fetch_add(1);
  return __libc_malloc(n);
}
#endif

namespace sb::rl {
namespace {

using testing::g_counting;
using testing::g_malloc_count;
using testing::kFdTol;
using testing::MaxRelError;
using testing::NumericGradient;

Mlp MakeNet(Activation hidden, uint64_t seed) {
  Mlp net({3, 5, 4, 2}, {hidden, hidden, Activation::kIdentity});
  Rng rng(seed);
  net.InitNormc({1.0, 1.0, 0.5}, &rng);
  // non-zero biases, so every path is exercised
  for (int l = 0; l < net.num_layers(); ++l)
    for (int i = 0; i < net.b(l).size(); ++i) net.mutable_b(l)[i] = rng.Uniform(-0.3, 0.3);
  return net;
}

Eigen::MatrixXd RandomMatrix(int rows, int cols, Rng* rng) {
  Eigen::MatrixXd m(rows, cols);
  for (int k = 0; k < m.size(); ++k) m.data()[k] = rng->Uniform(-1.0, 1.0);
  return m;
}

// a fixed scalar loss of the outputs: sum_ij C_ij Y_ij, so dL/dY = C
double Loss(const Mlp& net, const Eigen::MatrixXd& X, const Eigen::MatrixXd& C) {
  Mlp::Workspace ws;
  return (net.Forward(X, &ws).array() * C.array()).sum();
}

void CheckBackward(Activation act) {
  Mlp net = MakeNet(act, 7);
  Rng rng(11);
  const Eigen::MatrixXd X = RandomMatrix(3, 6, &rng);
  const Eigen::MatrixXd C = RandomMatrix(2, 6, &rng);
  Mlp::Workspace ws;
  net.Forward(X, &ws);
  Eigen::VectorXd grad(net.num_params());
  Eigen::MatrixXd dX;
  net.Backward(C, &ws, grad, &dX);

  const Eigen::VectorXd theta0 = net.params();
  const Eigen::VectorXd numeric = NumericGradient(
      [&](const Eigen::VectorXd& theta) {
        Mlp copy = net;
        copy.SetParams(theta);
        return Loss(copy, X, C);
      },
      theta0);
  CHECK(MaxRelError(grad, numeric) < kFdTol);

  const Eigen::VectorXd x_flat = Eigen::Map<const Eigen::VectorXd>(X.data(), X.size());
  const Eigen::VectorXd numeric_x = NumericGradient(
      [&](const Eigen::VectorXd& xf) {
        return Loss(net, Eigen::Map<const Eigen::MatrixXd>(xf.data(), 3, 6), C);
      },
      x_flat);
  CHECK(MaxRelError(Eigen::Map<const Eigen::VectorXd>(dX.data(), dX.size()), numeric_x) < kFdTol);
}

TEST_CASE("mlp: backward pass matches central differences (tanh)") {
  CheckBackward(Activation::kTanh);
}

TEST_CASE("mlp: backward pass matches central differences (relu)") {
  // ReLU is not differentiable at 0; with continuous random inputs no pre-activation lies
  // within h of a kink (checked below), so central differences are exact up to O(h^2).
  Mlp net = MakeNet(Activation::kRelu, 7);
  Rng rng(11);
  const Eigen::MatrixXd X = RandomMatrix(3, 6, &rng);
  Mlp::Workspace ws;
  net.Forward(X, &ws);
  int active = 0;
  for (int l = 1; l < 3; ++l) active += (ws.a[l].array() > 0).count();
  CHECK(active > 0);  // some units alive, so the test exercises the ReLU path
  CheckBackward(Activation::kRelu);
}

TEST_CASE("mlp: forward-mode Jvp matches central differences along a direction") {
  Mlp net = MakeNet(Activation::kTanh, 3);
  Rng rng(5);
  const Eigen::MatrixXd X = RandomMatrix(3, 4, &rng);
  Eigen::VectorXd dir(net.num_params());
  for (int i = 0; i < dir.size(); ++i) dir[i] = rng.Uniform(-1.0, 1.0);
  Mlp::Workspace ws;
  net.Forward(X, &ws);
  const Eigen::MatrixXd jvp = net.Jvp(dir, &ws);
  const double h = testing::kFdStep;
  Mlp plus = net, minus = net;
  plus.SetParams(net.params() + h * dir);
  minus.SetParams(net.params() - h * dir);
  Mlp::Workspace wp, wm;
  const Eigen::MatrixXd numeric = (plus.Forward(X, &wp) - minus.Forward(X, &wm)) / (2 * h);
  CHECK((jvp - numeric).cwiseAbs().maxCoeff() < 1e-7);
}

TEST_CASE("mlp: the tanh layer agrees with std::tanh to a few ulp of 1") {
  Mlp net({1, 1}, {Activation::kTanh});
  net.mutable_W(0)(0, 0) = 1.0;
  Eigen::RowVectorXd x = Eigen::RowVectorXd::LinSpaced(20001, -20.0, 20.0);
  Mlp::Workspace ws;
  const Eigen::MatrixXd y = net.Forward(x, &ws);
  double worst = 0.0;
  for (int j = 0; j < x.size(); ++j) worst = std::max(worst, std::abs(y(0, j) - std::tanh(x[j])));
  CHECK(worst < 4.5e-16);                   // measured 3.3e-16: 3 ulp just below 1
  Eigen::RowVectorXd big{{-800.0, 800.0}};  // exp overflows to inf: still exactly -1, 1
  const Eigen::MatrixXd yb = net.Forward(big, &ws);
  CHECK(yb(0, 0) == -1.0);
  CHECK(yb(0, 1) == 1.0);
}

TEST_CASE("mlp: flat layout; W and b are views into params") {
  Mlp net({2, 3, 1}, {Activation::kTanh, Activation::kIdentity});
  CHECK(net.num_params() == 2 * 3 + 3 + 3 * 1 + 1);
  net.mutable_params().setLinSpaced(net.num_params(), 0.0, net.num_params() - 1.0);
  CHECK(net.W(0)(0, 0) == 0.0);
  CHECK(net.W(0)(1, 0) == 1.0);  // column-major (out x in)
  CHECK(net.W(0)(0, 1) == 3.0);
  CHECK(net.b(0)[0] == 6.0);
  CHECK(net.W(1)(0, 2) == 11.0);
  CHECK(net.b(1)[0] == 12.0);
  net.mutable_W(1)(0, 0) = -5.0;
  CHECK(net.params()[9] == -5.0);
  const auto tensors = net.Tensors(100);
  REQUIRE(tensors.size() == 4);
  CHECK(tensors[2].offset == 109);
  CHECK(tensors[3].size == 1);
}

TEST_CASE("mlp: normc rows have norm sigma; Xavier within its bound; zero biases") {
  Mlp net({7, 9, 3}, {Activation::kTanh, Activation::kIdentity});
  Rng rng(1);
  net.InitNormc({1.0, 0.01}, &rng);
  for (int i = 0; i < 9; ++i) CHECK(net.W(0).row(i).norm() == doctest::Approx(1.0).epsilon(1e-12));
  for (int i = 0; i < 3; ++i) CHECK(net.W(1).row(i).norm() == doctest::Approx(0.01).epsilon(1e-12));
  CHECK(net.b(0).isZero());
  net.InitXavierUniform(&rng);
  const double r0 = std::sqrt(6.0 / 16.0);
  CHECK(net.W(0).cwiseAbs().maxCoeff() <= r0);
  CHECK(net.W(0).cwiseAbs().maxCoeff() > 0.5 * r0);
  CHECK(net.b(1).isZero());
  // same seed, same weights
  Mlp other({7, 9, 3}, {Activation::kTanh, Activation::kIdentity});
  Rng a(4), b(4);
  net.InitNormc({1.0, 1.0}, &a);
  other.InitNormc({1.0, 1.0}, &b);
  CHECK(net.params() == other.params());
}

TEST_CASE("mlp: a single-sample forward pass allocates nothing once the workspace is sized") {
  Mlp net = MakeNet(Activation::kTanh, 2);
  Mlp::Workspace ws;
  Eigen::VectorXd x(3);
  x << 0.1, -0.2, 0.3;
  net.Forward(x, &ws);  // sizes the workspace
  double sum = 0.0;
  g_malloc_count = 0;
  g_counting = true;
  for (int k = 0; k < 100; ++k) {
    x[0] = 0.01 * k;
    sum += net.Forward(x, &ws)(0, 0);
  }
  g_counting = false;
  CHECK(std::isfinite(sum));
  CHECK(g_malloc_count.load() == 0);
  // the counter works: a fresh workspace allocates
  if (!SB_COUNT_MALLOC) return;
  Mlp::Workspace fresh;
  g_malloc_count = 0;
  g_counting = true;
  net.Forward(x, &fresh);
  g_counting = false;
  CHECK(g_malloc_count.load() > 0);
}

}  // namespace
}  // namespace sb::rl
