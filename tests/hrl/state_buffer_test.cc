// The float32 FIFO ring of the replay buffers.
#include <doctest/doctest.h>

#include "hrl/state_buffer.h"

namespace sb::hrl {
namespace {

Eigen::VectorXd Row(double a) { return Eigen::Vector2d(a, -a); }

TEST_CASE("state buffer: rows come back in FIFO order, converted to float32") {
  StateBuffer b(2, 5, /*labelled=*/true);
  CHECK(b.empty());
  for (int i = 0; i < 3; ++i) b.Push(Row(0.1 * i), i);
  CHECK(b.size() == 3);
  Eigen::VectorXd out(2);
  for (int i = 0; i < 3; ++i) {
    b.Row(i, out);
    CHECK(out[0] == static_cast<double>(static_cast<float>(0.1 * i)));
    CHECK(out[1] == static_cast<double>(static_cast<float>(-0.1 * i)));
    CHECK(b.Label(i) == i);
  }
  CHECK(b.head() == 0);
}

TEST_CASE("state buffer: when full the oldest rows are evicted first") {
  StateBuffer b(2, 4, /*labelled=*/true);
  for (int i = 0; i < 10; ++i) b.Push(Row(i), 100 + i);
  CHECK(b.size() == 4);
  // rows 6, 7, 8, 9 remain, oldest first
  Eigen::VectorXd out(2);
  for (int i = 0; i < 4; ++i) {
    b.Row(i, out);
    CHECK(out[0] == 6 + i);
    CHECK(b.Label(i) == 106 + i);
  }
  CHECK(b.head() == 10 % 4);
  // storage never exceeds the capacity
  CHECK(b.data().size() == 8);
  CHECK(b.BytesAtCapacity() == 4 * 3 * 4);
}

TEST_CASE("state buffer: unlabelled rows read label 0; only the first dim entries are kept") {
  StateBuffer b(1, 3, /*labelled=*/false);
  b.Push(Eigen::Vector3d(7, 8, 9), 5.0);
  Eigen::VectorXd out(1);
  b.Row(0, out);
  CHECK(out[0] == 7);
  CHECK(b.Label(0) == 0.0);
  CHECK(b.labels().empty());
}

TEST_CASE("state buffer: sampling is uniform with replacement and reproducible") {
  StateBuffer b(1, 4, /*labelled=*/true);
  for (int i = 0; i < 4; ++i) b.Push(Eigen::VectorXd::Constant(1, i), i);
  Rng r1(3), r2(3);
  Eigen::MatrixXd X1, X2;
  Eigen::VectorXd v1, v2;
  b.Sample(4000, &r1, &X1, &v1);
  b.Sample(4000, &r2, &X2, &v2);
  CHECK(X1 == X2);
  CHECK(v1 == v2);
  int counts[4] = {0, 0, 0, 0};
  for (int j = 0; j < 4000; ++j) {
    CHECK(X1(0, j) == v1[j]);  // a row and its label travel together
    ++counts[static_cast<int>(X1(0, j))];
  }
  for (int c : counts) CHECK(std::abs(c - 1000) < 150);  // ~5 sigma
}

TEST_CASE("state buffer: SetState restores a wrapped ring exactly") {
  StateBuffer a(2, 3, true);
  for (int i = 0; i < 5; ++i) a.Push(Row(i), i);
  StateBuffer b(2, 3, true);
  b.SetState(a.data(), a.labels(), a.size(), a.head());
  Eigen::VectorXd x(2), y(2);
  for (int i = 0; i < 3; ++i) {
    a.Row(i, x);
    b.Row(i, y);
    CHECK(x == y);
    CHECK(a.Label(i) == b.Label(i));
  }
  a.Push(Row(9), 9);
  b.Push(Row(9), 9);
  a.Row(0, x);
  b.Row(0, y);
  CHECK(x == y);
  CHECK(x[0] == 3);
}

}  // namespace
}  // namespace sb::hrl
