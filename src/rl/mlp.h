#pragma once
// A small multilayer perceptron with every weight and bias in one flat vector, after Drake's
// systems/primitives/multilayer_perceptron.h: each layer's W and b are Eigen::Map views into
// params_, a batch is a set of columns, inputs are Eigen::Ref<const>, and the caller owns the
// workspace, so a forward pass of a size already seen allocates nothing.
//
// Layer l computes a_{l+1} = act_l(W_l a_l + b_l), W_l (size_{l+1} x size_l), b_l (size_{l+1}).
// Flat layout: W_0 (column-major), b_0, W_1, b_1, ... Adam, TRPO's conjugate gradient and the
// checkpoints all see this one vector.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/rng.h"

namespace sb::rl {

enum class Activation { kIdentity, kTanh, kRelu };

// "identity" | "tanh" | "relu".
const char* ActivationName(Activation activation);
// Throws InputError naming `field` for an unknown name.
Activation ParseActivation(const std::string& name, const std::string& field);

// A contiguous slice of a flat parameter vector: one tensor (a W or a b). Per-tensor gradient
// clipping (algorithms.md 1.6) walks these.
struct ParamSegment {
  int offset = 0;
  int size = 0;
};

class Mlp {
 public:
  // Buffers of one batch size; reused across calls (resized only when the batch size changes).
  struct Workspace {
    std::vector<Eigen::MatrixXd> a;        // a[0] the input, a[l+1] layer l's output (size x B)
    std::vector<Eigen::MatrixXd> delta;    // backward: dLoss/d(pre-activation) of layer l
    std::vector<Eigen::MatrixXd> tangent;  // forward mode: d a[l] along a parameter direction
    std::vector<Eigen::MatrixXd> w_t;      // backward: W_l transposed (rl/small_gemm.h's layout)
  };

  Mlp() = default;
  // layer_sizes = {input, hidden..., output}; activations[l] follows dense layer l, so
  // activations.size() == layer_sizes.size() - 1. Parameters start at zero.
  Mlp(std::vector<int> layer_sizes, std::vector<Activation> activations);

  int num_layers() const { return static_cast<int>(activations_.size()); }
  int input_size() const { return layer_sizes_.front(); }
  int output_size() const { return layer_sizes_.back(); }
  int num_params() const { return static_cast<int>(params_.size()); }
  const std::vector<int>& layer_sizes() const { return layer_sizes_; }
  const std::vector<Activation>& activations() const { return activations_; }

  const Eigen::VectorXd& params() const { return params_; }
  Eigen::VectorXd& mutable_params() { return params_; }
  void SetParams(const Eigen::Ref<const Eigen::VectorXd>& params);

  Eigen::Map<const Eigen::MatrixXd> W(int layer) const;
  Eigen::Map<const Eigen::VectorXd> b(int layer) const;
  Eigen::Map<Eigen::MatrixXd> mutable_W(int layer);
  Eigen::Map<Eigen::VectorXd> mutable_b(int layer);
  // Views of the same layout into any vector of num_params() entries (e.g. a gradient).
  static Eigen::Map<Eigen::MatrixXd> WIn(const Mlp& shape, int layer,
                                         Eigen::Ref<Eigen::VectorXd> v);
  static Eigen::Map<Eigen::VectorXd> BIn(const Mlp& shape, int layer,
                                         Eigen::Ref<Eigen::VectorXd> v);

  // W_0, b_0, W_1, b_1, ... as slices of params(), shifted by `base`.
  std::vector<ParamSegment> Tensors(int base = 0) const;

  // normc(sigma_l) (algorithms.md 1.1): every W_l entry N(0, 1), then each output unit's weight
  // vector (a row of W_l) rescaled to L2 norm sigma[l]; biases 0. sigma.size() == num_layers().
  void InitNormc(const std::vector<double>& sigma, Rng* rng);
  // Glorot/Xavier uniform: W_l ~ U(-r, r), r = sqrt(6 / (fan_in + fan_out)); biases 0.
  void InitXavierUniform(Rng* rng);

  // Sizes ws's activations for batches of `batch` columns (a no-op when already so); delta and
  // tangent are sized by the first Backward or Jvp.
  void ResizeWorkspace(int batch, Workspace* ws) const;
  // Runs the network on the columns of X (input_size x B); returns the outputs (output_size x B),
  // which stay in ws until the next call.
  const Eigen::MatrixXd& Forward(const Eigen::Ref<const Eigen::MatrixXd>& X, Workspace* ws) const;
  // After Forward on ws: given dY = dLoss/dOutputs (output_size x B), writes dLoss/dparams into
  // grad (num_params) and, if dX is not null, dLoss/dX (input_size x B) into *dX. dY may be
  // ws->delta.back() itself (it is copied there otherwise).
  void Backward(const Eigen::Ref<const Eigen::MatrixXd>& dY, Workspace* ws,
                Eigen::Ref<Eigen::VectorXd> grad, Eigen::MatrixXd* dX = nullptr) const;
  // After Forward on ws: the directional derivative of the outputs along the parameter
  // direction dparams (exact forward mode), output_size x B.
  const Eigen::MatrixXd& Jvp(const Eigen::Ref<const Eigen::VectorXd>& dparams, Workspace* ws) const;

 private:
  int WeightOffset(int layer) const { return offsets_[layer]; }
  int BiasOffset(int layer) const {
    return offsets_[layer] + layer_sizes_[layer + 1] * layer_sizes_[layer];
  }

  std::vector<int> layer_sizes_;
  std::vector<Activation> activations_;
  std::vector<int> offsets_;  // start of W_l in params_
  Eigen::VectorXd params_;
};

}  // namespace sb::rl
