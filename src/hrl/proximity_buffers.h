#pragma once
// One primitive's replay buffers for its proximity predictor (paper B.2, algorithms.md 5.8):
//   success: a FIFO of (state, proximity label) rows from successful transitions, plus the
//            primitive's initiation set (label 1), kept apart and never evicted;
//   failure: a FIFO of states from failed transitions (label 0, not stored).
// Rows hold the first `dim` entries of the complex task's flat observation (the primitive's own
// observation size, acc included, algorithms.md 2.3).
//
// Batches as the reference draws them: the failure batch is n rows uniform with replacement from
// the failure FIFO; the success batch is n/2 rows from the FIFO and n - n/2 from the initiation
// set when both are non-empty, otherwise n rows from whichever is.
#include <cstdint>

#include <Eigen/Core>

#include "common/rng.h"
#include "hrl/state_buffer.h"

namespace sb::hrl {

class ProximityBuffers {
 public:
  ProximityBuffers() = default;
  ProximityBuffers(int dim, int64_t capacity);

  int dim() const { return success_.dim(); }
  // Replaces the initiation set with the columns of states (at least dim rows; the first dim are
  // kept, as float32), each labelled 1.
  void SetInitiationSet(const Eigen::Ref<const Eigen::MatrixXd>& states);

  void AddSuccess(const Eigen::Ref<const Eigen::VectorXd>& x, double label) {
    success_.Push(x, label);
  }
  void AddFailure(const Eigen::Ref<const Eigen::VectorXd>& x) { failure_.Push(x); }

  // Both a success row (FIFO or initiation set) and a failure row exist.
  bool CanSample() const {
    return !failure_.empty() && (!success_.empty() || !initiation_.empty());
  }
  // n success rows as the columns of *X (dim x n) with labels *v; SB_CHECKs CanSample().
  void SampleSuccess(int n, Rng* rng, Eigen::MatrixXd* X, Eigen::VectorXd* v) const;
  void SampleFailure(int n, Rng* rng, Eigen::MatrixXd* X) const;

  const StateBuffer& success() const { return success_; }
  const StateBuffer& failure() const { return failure_; }
  const StateBuffer& initiation() const { return initiation_; }
  StateBuffer& mutable_success() { return success_; }
  StateBuffer& mutable_failure() { return failure_; }

 private:
  StateBuffer success_;     // labelled FIFO
  StateBuffer failure_;     // unlabelled FIFO
  StateBuffer initiation_;  // labelled (1), sized to the set
};

}  // namespace sb::hrl
