#include "rl/mlp.h"

#include <cmath>
#include <utility>

#include "common/enum_names.h"
#include "common/error.h"
#include "rl/fast_tanh.h"
#include "rl/small_gemm.h"

namespace sb::rl {

namespace {

// act'(z) expressed through the activation's output y = act(z), which is what the workspace
// keeps: tanh' = 1 - y^2, relu' = [y > 0], identity' = 1.
void MultiplyByDerivative(Activation act, const Eigen::MatrixXd& y, Eigen::MatrixXd* m) {
  switch (act) {
    case Activation::kIdentity:
      return;
    case Activation::kTanh:
      m->array() *= 1.0 - y.array().square();
      return;
    case Activation::kRelu:
      m->array() *= (y.array() > 0.0).cast<double>();
      return;
  }
}

void Apply(Activation act, Eigen::MatrixXd* z) {
  switch (act) {
    case Activation::kIdentity:
      return;
    case Activation::kTanh:
      // why not std::tanh: glibc's scalar tanh is ~3x slower and its bits depend on the libm
      // version (rl/fast_tanh.h)
      TanhInPlace(z->data(), z->size());
      return;
    case Activation::kRelu:
      z->array() = z->array().max(0.0);
      return;
  }
}

// C (= or +=) X Y for column-major Eigen matrices X (m x k) and Y (k x n) with contiguous
// columns; Y may be given transposed (y_transposed: y holds Y^T, n x k).
void Product(const double* x, int m, int k, std::ptrdiff_t ldx, const double* y, int n,
             bool y_transposed, double* c, bool accumulate) {
  GemmArgs a;
  a.m = m;
  a.n = n;
  a.k = k;
  a.x = x;
  a.ldx = ldx;
  a.y = y;
  a.y_row_stride = y_transposed ? n : 1;
  a.y_col_stride = y_transposed ? 1 : k;
  a.c = c;
  a.ldc = m;
  a.accumulate = accumulate;
  SmallGemm(a);
}

}  // namespace

constexpr EnumName<Activation> kActivationNames[] = {
    {Activation::kIdentity, "identity"}, {Activation::kTanh, "tanh"}, {Activation::kRelu, "relu"}};

const char* ActivationName(Activation activation) { return NameOf(kActivationNames, activation); }

Activation ParseActivation(const std::string& name, const std::string& field) {
  if (const auto a = ValueOf(kActivationNames, name)) return *a;
  throw InputError("field '" + field + "': value '" + name + "': expected one of " +
                   NameList(kActivationNames));
}

Mlp::Mlp(std::vector<int> layer_sizes, std::vector<Activation> activations)
    : layer_sizes_(std::move(layer_sizes)), activations_(std::move(activations)) {
  SB_CHECK(layer_sizes_.size() >= 2, "an MLP needs an input and an output size");
  SB_CHECK(activations_.size() + 1 == layer_sizes_.size(),
           "need one activation per dense layer: " << activations_.size() << " for "
                                                   << layer_sizes_.size() - 1 << " layers");
  int total = 0;
  for (int l = 0; l < num_layers(); ++l) {
    SB_CHECK(layer_sizes_[l] > 0 && layer_sizes_[l + 1] > 0, "layer sizes must be positive");
    offsets_.push_back(total);
    total += layer_sizes_[l + 1] * layer_sizes_[l] + layer_sizes_[l + 1];
  }
  params_ = Eigen::VectorXd::Zero(total);
}

void Mlp::SetParams(const Eigen::Ref<const Eigen::VectorXd>& params) {
  SB_CHECK(params.size() == params_.size(),
           "expected " << params_.size() << " parameters, got " << params.size());
  params_ = params;
}

Eigen::Map<const Eigen::MatrixXd> Mlp::W(int layer) const {
  return {params_.data() + WeightOffset(layer), layer_sizes_[layer + 1], layer_sizes_[layer]};
}
Eigen::Map<const Eigen::VectorXd> Mlp::b(int layer) const {
  return {params_.data() + BiasOffset(layer), layer_sizes_[layer + 1]};
}
Eigen::Map<Eigen::MatrixXd> Mlp::mutable_W(int layer) {
  return {params_.data() + WeightOffset(layer), layer_sizes_[layer + 1], layer_sizes_[layer]};
}
Eigen::Map<Eigen::VectorXd> Mlp::mutable_b(int layer) {
  return {params_.data() + BiasOffset(layer), layer_sizes_[layer + 1]};
}
Eigen::Map<Eigen::MatrixXd> Mlp::WIn(const Mlp& shape, int layer, Eigen::Ref<Eigen::VectorXd> v) {
  SB_CHECK(v.size() == shape.num_params(), "vector has the wrong size for this MLP");
  return {v.data() + shape.WeightOffset(layer), shape.layer_sizes_[layer + 1],
          shape.layer_sizes_[layer]};
}
Eigen::Map<Eigen::VectorXd> Mlp::BIn(const Mlp& shape, int layer, Eigen::Ref<Eigen::VectorXd> v) {
  SB_CHECK(v.size() == shape.num_params(), "vector has the wrong size for this MLP");
  return {v.data() + shape.BiasOffset(layer), shape.layer_sizes_[layer + 1]};
}

std::vector<ParamSegment> Mlp::Tensors(int base) const {
  std::vector<ParamSegment> out;
  for (int l = 0; l < num_layers(); ++l) {
    out.push_back({base + WeightOffset(l), layer_sizes_[l + 1] * layer_sizes_[l]});
    out.push_back({base + BiasOffset(l), layer_sizes_[l + 1]});
  }
  return out;
}

void Mlp::InitNormc(const std::vector<double>& sigma, Rng* rng) {
  SB_CHECK(static_cast<int>(sigma.size()) == num_layers(), "one sigma per layer");
  for (int l = 0; l < num_layers(); ++l) {
    auto w = mutable_W(l);
    // draw in storage order, then rescale each output unit's weights
    for (int k = 0; k < w.size(); ++k) w.data()[k] = rng->Normal();
    for (int i = 0; i < w.rows(); ++i) w.row(i) *= sigma[l] / w.row(i).norm();
    mutable_b(l).setZero();
  }
}

void Mlp::InitXavierUniform(Rng* rng) {
  for (int l = 0; l < num_layers(); ++l) {
    auto w = mutable_W(l);
    const double r = std::sqrt(6.0 / (layer_sizes_[l] + layer_sizes_[l + 1]));
    for (int k = 0; k < w.size(); ++k) w.data()[k] = rng->Uniform(-r, r);
    mutable_b(l).setZero();
  }
}

void Mlp::ResizeWorkspace(int batch, Workspace* ws) const {
  const size_t n = layer_sizes_.size();
  if (ws->a.size() != n) {
    ws->a.assign(n, Eigen::MatrixXd());
    ws->delta.assign(n, Eigen::MatrixXd());
    ws->tangent.assign(n, Eigen::MatrixXd());
    ws->w_t.assign(n, Eigen::MatrixXd());
  }
  // only the activations: Backward and Jvp size delta and tangent on first use, so a
  // forward-only workspace holds a third of the memory
  for (size_t l = 0; l < n; ++l)
    if (ws->a[l].rows() != layer_sizes_[l] || ws->a[l].cols() != batch)
      ws->a[l].resize(layer_sizes_[l], batch);
}

const Eigen::MatrixXd& Mlp::Forward(const Eigen::Ref<const Eigen::MatrixXd>& X,
                                    Workspace* ws) const {
  SB_CHECK(X.rows() == input_size(),
           "MLP input: expected " << input_size() << " rows, got " << X.rows());
  ResizeWorkspace(static_cast<int>(X.cols()), ws);
  ws->a[0] = X;
  for (int l = 0; l < num_layers(); ++l) {
    Eigen::MatrixXd& z = ws->a[l + 1];
    const int out = layer_sizes_[l + 1], in = layer_sizes_[l];
    Product(params_.data() + WeightOffset(l), out, in, out, ws->a[l].data(),
            static_cast<int>(z.cols()), false, z.data(), false);
    z.colwise() += b(l);
    Apply(activations_[l], &z);
  }
  return ws->a.back();
}

void Mlp::Backward(const Eigen::Ref<const Eigen::MatrixXd>& dY, Workspace* ws,
                   Eigen::Ref<Eigen::VectorXd> grad, Eigen::MatrixXd* dX) const {
  SB_CHECK(grad.size() == num_params(), "gradient has the wrong size");
  SB_CHECK(dY.rows() == output_size() && dY.cols() == ws->a.back().cols(),
           "dY must match the last forward pass");
  const int L = num_layers();
  // delta[l+1] holds dLoss/d(pre-activation of layer l)
  if (dY.data() != ws->delta[L].data()) ws->delta[L] = dY;  // callers may pass delta[L] itself
  const int B = static_cast<int>(dY.cols());
  for (int l = L - 1; l >= 0; --l) {
    Eigen::MatrixXd& d = ws->delta[l + 1];
    const int out = layer_sizes_[l + 1], in = layer_sizes_[l];
    MultiplyByDerivative(activations_[l], ws->a[l + 1], &d);
    // dW = d a^T: the sum over the batch's columns
    Product(d.data(), out, B, out, ws->a[l].data(), in, true, grad.data() + WeightOffset(l), false);
    BIn(*this, l, grad) = d.rowwise().sum();
    if (l == 0 && dX == nullptr) break;
    Eigen::MatrixXd& w_t = ws->w_t[l];
    w_t = W(l).transpose();
    Eigen::MatrixXd& below = l > 0 ? ws->delta[l] : *dX;
    below.resize(in, B);
    Product(w_t.data(), in, out, in, d.data(), B, false, below.data(), false);
  }
}

const Eigen::MatrixXd& Mlp::Jvp(const Eigen::Ref<const Eigen::VectorXd>& dparams,
                                Workspace* ws) const {
  SB_CHECK(dparams.size() == num_params(), "direction has the wrong size");
  // the direction viewed as per-layer (dW, db), read-only; tangent[0] (the input's) is 0 and
  // never read
  const double* base = dparams.data();
  for (int l = 0; l < num_layers(); ++l) {
    Eigen::Map<const Eigen::MatrixXd> dW(base + WeightOffset(l), layer_sizes_[l + 1],
                                         layer_sizes_[l]);
    Eigen::Map<const Eigen::VectorXd> db(base + BiasOffset(l), layer_sizes_[l + 1]);
    Eigen::MatrixXd& t = ws->tangent[l + 1];
    const int out = layer_sizes_[l + 1], in = layer_sizes_[l];
    const int B = static_cast<int>(ws->a[l].cols());
    t.resize(out, B);
    Product(dW.data(), out, in, out, ws->a[l].data(), B, false, t.data(), false);
    if (l > 0)
      Product(params_.data() + WeightOffset(l), out, in, out, ws->tangent[l].data(), B, false,
              t.data(), true);
    t.colwise() += db;
    MultiplyByDerivative(activations_[l], ws->a[l + 1], &t);
  }
  return ws->tangent.back();
}

}  // namespace sb::rl
