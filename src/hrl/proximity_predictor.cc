#include "hrl/proximity_predictor.h"

#include <algorithm>

#include "common/error.h"

namespace sb::hrl {

ProximityPredictor::ProximityPredictor(int input_dim, const ProximityConfig& config, Rng* init_rng)
    : normalizer_(input_dim) {
  SB_CHECK(input_dim >= 1 && config.hidden_layers >= 1 && config.hidden_size >= 1,
           "proximity predictor: input " << input_dim << ", " << config.hidden_layers << " x "
                                         << config.hidden_size);
  std::vector<int> sizes{input_dim};
  std::vector<rl::Activation> acts;
  for (int l = 0; l < config.hidden_layers; ++l) {
    sizes.push_back(config.hidden_size);
    acts.push_back(rl::Activation::kRelu);
  }
  sizes.push_back(1);
  acts.push_back(rl::Activation::kIdentity);
  net_ = rl::Mlp(sizes, acts);
  net_.InitXavierUniform(init_rng);
}

double ProximityPredictor::Raw(const Eigen::Ref<const Eigen::VectorXd>& obs, Workspace* ws) const {
  SB_CHECK(obs.size() >= input_dim(),
           "proximity predictor: observation of " << obs.size() << ", need " << input_dim());
  ws->input.resize(input_dim());
  normalizer_.Normalize(obs.head(input_dim()), ws->input);
  return net_.Forward(ws->input, &ws->mlp)(0, 0);
}

double ProximityPredictor::Proximity(const Eigen::Ref<const Eigen::VectorXd>& obs,
                                     Workspace* ws) const {
  return std::clamp(Raw(obs, ws), 0.0, 1.0);
}

void ProximityPredictor::NormalizeBatch(const Eigen::Ref<const Eigen::MatrixXd>& states,
                                        Eigen::MatrixXd* out) const {
  SB_CHECK(states.rows() >= input_dim(), "proximity predictor: states of " << states.rows());
  out->resize(input_dim(), states.cols());
  for (Eigen::Index j = 0; j < states.cols(); ++j)
    normalizer_.Normalize(states.col(j).head(input_dim()), out->col(j));
}

ProximityLossTerms ProximityLoss(const ProximityPredictor& predictor,
                                 const Eigen::Ref<const Eigen::MatrixXd>& success_states,
                                 const Eigen::Ref<const Eigen::VectorXd>& success_labels,
                                 const Eigen::Ref<const Eigen::MatrixXd>& failure_states,
                                 ProximityPredictor::Workspace* ws, Eigen::VectorXd* grad) {
  const int ns = static_cast<int>(success_states.cols());
  const int nf = static_cast<int>(failure_states.cols());
  SB_CHECK(ns > 0 && nf > 0 && success_labels.size() == ns,
           "proximity loss: " << ns << " success rows, " << success_labels.size() << " labels, "
                              << nf << " failure rows");
  // one forward pass over [success | failure], normalised straight into the workspace
  const int dim = predictor.input_dim();
  SB_CHECK(success_states.rows() >= dim && failure_states.rows() >= dim,
           "proximity loss: states of " << success_states.rows() << " and " << failure_states.rows()
                                        << " values, need " << dim);
  ws->inputs.resize(dim, ns + nf);
  for (int j = 0; j < ns; ++j)
    predictor.normalizer().Normalize(success_states.col(j).head(dim), ws->inputs.col(j));
  for (int j = 0; j < nf; ++j)
    predictor.normalizer().Normalize(failure_states.col(j).head(dim), ws->inputs.col(ns + j));
  const Eigen::MatrixXd& f = predictor.net().Forward(ws->inputs, &ws->mlp);
  ProximityLossTerms out;
  // dL/df goes straight into the network's last delta, which Backward then uses in place
  Eigen::MatrixXd& dY = ws->mlp.delta.back();
  dY.resize(1, ns + nf);
  for (int j = 0; j < ns; ++j) {
    const double e = f(0, j) - success_labels[j];
    out.success += 0.5 * e * e / ns;
    out.mean_f_success += f(0, j) / ns;
    dY(0, j) = e / ns;
  }
  for (int j = 0; j < nf; ++j) {
    const double y = f(0, ns + j);
    out.failure += 0.5 * y * y / nf;
    out.mean_f_failure += y / nf;
    dY(0, ns + j) = y / nf;
  }
  out.total = out.success + out.failure;
  if (grad != nullptr) {
    grad->resize(predictor.net().num_params());
    predictor.net().Backward(dY, &ws->mlp, *grad);
  }
  return out;
}

rl::Adam MakeProximityAdam(const ProximityPredictor& predictor, const ProximityConfig& config) {
  rl::AdamConfig c;
  c.beta1 = config.beta1;
  c.grad_clip = config.grad_clip;
  return rl::Adam(predictor.net().num_params(), c);
}

}  // namespace sb::hrl
