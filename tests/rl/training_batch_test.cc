#include "rl/training_batch.h"

#include <set>

#include <doctest/doctest.h>

namespace sb::rl {
namespace {

TrainingBatch Rows(int workers, int rows) {
  TrainingBatch b;
  const int n = workers * rows;
  b.inputs.resize(1, n);
  for (int j = 0; j < n; ++j) b.inputs(0, j) = j;
  b.actions = b.inputs;
  b.old_mean = b.inputs;
  b.old_logstd = Eigen::VectorXd::Zero(1);
  b.advantages = b.returns = b.old_logp = b.inputs.row(0).transpose();
  b.rows_per_worker = rows;
  return b;
}

TEST_CASE("training batch: an epoch takes B rows from every worker per minibatch, worker 0 first") {
  const TrainingBatch b = Rows(2, 10);
  Rng rng(1);
  const EpochOrder e = ShuffleEpoch(b, 4, &rng);
  CHECK(e.num_minibatches == 2);  // floor(10 / 4): each worker drops its partial batch
  CHECK(e.rows_per_minibatch == 8);
  REQUIRE(e.order.size() == 16);
  std::set<int> seen;
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 8; ++i) {
      const int row = e.order[k * 8 + i];
      CHECK((i < 4 ? row < 10 : row >= 10));
      CHECK(seen.insert(row).second);  // no row twice in an epoch
    }
  // a fresh permutation each epoch
  CHECK(ShuffleEpoch(b, 4, &rng).order != e.order);
  // fewer rows than B: one minibatch of all rows
  const EpochOrder small = ShuffleEpoch(Rows(1, 5), 64, &rng);
  CHECK(small.num_minibatches == 1);
  CHECK(small.rows_per_minibatch == 5);
}

TEST_CASE("training batch: the Fisher subsample takes every k-th row of each worker") {
  const TrainingBatch s = Subsample(Rows(2, 10), 3);
  const Eigen::RowVectorXd expected{{0, 3, 6, 9, 10, 13, 16, 19}};
  CHECK(s.inputs.row(0) == expected);
}

TEST_CASE("training batch: advantage normalisation") {
  Eigen::VectorXd a{{1.0, 2.0, 3.0, 6.0}};
  NormalizeAdvantages(1e-6, &a);
  CHECK(a.mean() == doctest::Approx(0.0).epsilon(1e-15));
  CHECK(std::sqrt(a.squaredNorm() / 4) == doctest::Approx(1.0));
  Eigen::VectorXd c = Eigen::VectorXd::Constant(3, 2.5);
  NormalizeAdvantages(0.0, &c);  // TRPO: no epsilon; a constant is only centred
  CHECK(c.isZero());
}

}  // namespace
}  // namespace sb::rl
