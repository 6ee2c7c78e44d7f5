#include "hrl/state_buffer.h"

#include <algorithm>

#include "common/error.h"

namespace sb::hrl {

StateBuffer::StateBuffer(int dim, int64_t capacity, bool labelled)
    : dim_(dim), capacity_(capacity), labelled_(labelled) {
  SB_CHECK(dim >= 1 && capacity >= 1, "state buffer: dim " << dim << ", capacity " << capacity);
}

int64_t StateBuffer::BytesAtCapacity() const {
  return capacity_ * (dim_ + (labelled_ ? 1 : 0)) * static_cast<int64_t>(sizeof(float));
}

void StateBuffer::Push(const Eigen::Ref<const Eigen::VectorXd>& x, double label) {
  SB_CHECK(x.size() >= dim_, "state buffer: row of " << x.size() << " values, need " << dim_);
  int64_t at;
  if (size_ < capacity_) {
    // grow geometrically but never beyond the capacity
    const size_t need = static_cast<size_t>((size_ + 1) * dim_);
    if (need > data_.capacity()) {
      const int64_t rows = std::min<int64_t>(capacity_, std::max<int64_t>(1024, 2 * size_));
      data_.reserve(static_cast<size_t>(rows * dim_));
      if (labelled_) labels_.reserve(static_cast<size_t>(rows));
    }
    data_.resize(need);
    if (labelled_) labels_.resize(static_cast<size_t>(size_ + 1));
    at = size_++;
  } else {
    at = head_;
    head_ = (head_ + 1) % capacity_;
  }
  float* row = data_.data() + at * dim_;
  for (int k = 0; k < dim_; ++k) row[k] = static_cast<float>(x[k]);
  if (labelled_) labels_[static_cast<size_t>(at)] = static_cast<float>(label);
}

void StateBuffer::Row(int64_t i, Eigen::Ref<Eigen::VectorXd> out) const {
  SB_CHECK(i >= 0 && i < size_, "state buffer: row " << i << " of " << size_);
  const float* row = data_.data() + Physical(i) * dim_;
  for (int k = 0; k < dim_; ++k) out[k] = row[k];
}

double StateBuffer::Label(int64_t i) const {
  SB_CHECK(i >= 0 && i < size_, "state buffer: row " << i << " of " << size_);
  return labelled_ ? labels_[static_cast<size_t>(Physical(i))] : 0.0;
}

void StateBuffer::Sample(int n, Rng* rng, Eigen::MatrixXd* X, Eigen::VectorXd* v) const {
  SB_CHECK(size_ > 0, "state buffer: sampling from an empty buffer");
  X->resize(dim_, n);
  if (v != nullptr) v->resize(n);
  for (int j = 0; j < n; ++j) {
    // uniform over rows; the physical index is as good as the logical one for uniform draws, but
    // the logical one keeps the meaning independent of the ring's head
    const int64_t i = static_cast<int64_t>(rng->UniformInt(static_cast<uint64_t>(size_)));
    const int64_t p = Physical(i);
    const float* row = data_.data() + p * dim_;
    for (int k = 0; k < dim_; ++k) (*X)(k, j) = row[k];
    if (v != nullptr) (*v)[j] = labelled_ ? labels_[static_cast<size_t>(p)] : 0.0;
  }
}

void StateBuffer::SetState(std::vector<float> data, std::vector<float> labels, int64_t size,
                           int64_t head) {
  SB_CHECK(size >= 0 && static_cast<int64_t>(data.size()) == size * dim_,
           "state buffer: " << data.size() << " floats for " << size << " rows of " << dim_);
  SB_CHECK(!labelled_ || static_cast<int64_t>(labels.size()) == size,
           "state buffer: " << labels.size() << " labels for " << size << " rows");
  SB_CHECK(size <= capacity_ && head >= 0 && (head == 0 || (size == capacity_ && head < size)),
           "state buffer: size " << size << ", head " << head << ", capacity " << capacity_);
  data_ = std::move(data);
  labels_ = labelled_ ? std::move(labels) : std::vector<float>{};
  size_ = size;
  head_ = head;
}

}  // namespace sb::hrl
