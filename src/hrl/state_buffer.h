#pragma once
// A FIFO of states in one contiguous float32 ring (paper B.2: "new items are added on one end and
// once a buffer is full, a corresponding number of items are discarded from the opposite end"),
// each row `dim` floats plus an optional float32 label. Storage grows with the contents up to the
// capacity (so a small run never allocates the full 1e6 rows), then the oldest row is overwritten.
//
// Logical row i is the i-th oldest (0 = oldest). Sampling draws logical indices uniformly with
// replacement from an explicit Rng (algorithms.md 5.8).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "common/rng.h"

namespace sb::hrl {

class StateBuffer {
 public:
  StateBuffer() = default;
  // dim >= 1, capacity >= 1.
  StateBuffer(int dim, int64_t capacity, bool labelled);

  int dim() const { return dim_; }
  int64_t capacity() const { return capacity_; }
  int64_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  bool labelled() const { return labelled_; }
  // Bytes of row data at full capacity: capacity * (dim + labelled) * 4.
  int64_t BytesAtCapacity() const;

  // Appends x (its first dim() entries, converted to float32) with its label; when the buffer is
  // full the oldest row is overwritten.
  void Push(const Eigen::Ref<const Eigen::VectorXd>& x, double label = 0.0);
  // The i-th oldest row as doubles.
  void Row(int64_t i, Eigen::Ref<Eigen::VectorXd> out) const;
  // The i-th oldest row's label (0 for an unlabelled buffer).
  double Label(int64_t i) const;
  // Writes n rows drawn uniformly with replacement as the columns of *X (dim x n) and their labels
  // into *v (if not null). SB_CHECKs that the buffer is not empty.
  void Sample(int n, Rng* rng, Eigen::MatrixXd* X, Eigen::VectorXd* v) const;

  // Raw ring for checkpoints: data() holds min(size, capacity) rows in physical order, head() is
  // the physical index of the oldest row (0 until the ring first wraps).
  const std::vector<float>& data() const { return data_; }
  const std::vector<float>& labels() const { return labels_; }
  int64_t head() const { return head_; }
  // Restores a ring saved from a buffer of the same dim/labelling (SB_CHECKs the sizes; the
  // capacity may differ only if size <= capacity and the ring has not wrapped).
  void SetState(std::vector<float> data, std::vector<float> labels, int64_t size, int64_t head);

 private:
  int64_t Physical(int64_t i) const { return size_ < capacity_ ? i : (head_ + i) % capacity_; }

  int dim_ = 0;
  int64_t capacity_ = 0;
  bool labelled_ = false;
  int64_t size_ = 0;
  int64_t head_ = 0;           // oldest row once full; the next write position then
  std::vector<float> data_;    // (rows x dim) row-major
  std::vector<float> labels_;  // (rows) when labelled
};

}  // namespace sb::hrl
