#include "hrl/proximity_buffers.h"

#include <algorithm>

#include "common/error.h"

namespace sb::hrl {

ProximityBuffers::ProximityBuffers(int dim, int64_t capacity)
    : success_(dim, capacity, /*labelled=*/true), failure_(dim, capacity, /*labelled=*/false) {}

void ProximityBuffers::SetInitiationSet(const Eigen::Ref<const Eigen::MatrixXd>& states) {
  SB_CHECK(states.rows() >= dim(),
           "initiation set: states of " << states.rows() << " values, need " << dim());
  initiation_ = StateBuffer(dim(), std::max<int64_t>(1, states.cols()), /*labelled=*/true);
  for (Eigen::Index j = 0; j < states.cols(); ++j) initiation_.Push(states.col(j), 1.0);
}

void ProximityBuffers::SampleSuccess(int n, Rng* rng, Eigen::MatrixXd* X,
                                     Eigen::VectorXd* v) const {
  SB_CHECK(CanSample(), "proximity buffers: nothing to sample");
  if (!success_.empty() && !initiation_.empty()) {
    const int from_fifo = n / 2;
    Eigen::MatrixXd Xa, Xb;
    Eigen::VectorXd va, vb;
    success_.Sample(from_fifo, rng, &Xa, &va);
    initiation_.Sample(n - from_fifo, rng, &Xb, &vb);
    X->resize(dim(), n);
    v->resize(n);
    *X << Xa, Xb;
    *v << va, vb;
  } else if (!success_.empty()) {
    success_.Sample(n, rng, X, v);
  } else {
    initiation_.Sample(n, rng, X, v);
  }
}

void ProximityBuffers::SampleFailure(int n, Rng* rng, Eigen::MatrixXd* X) const {
  SB_CHECK(!failure_.empty(), "proximity buffers: the failure buffer is empty");
  failure_.Sample(n, rng, X, nullptr);
}

}  // namespace sb::hrl
