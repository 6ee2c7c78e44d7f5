#include "hrl/transition_policy.h"

#include <algorithm>

#include "common/error.h"
#include "rl/categorical.h"
#include "rl/config_checks.h"
#include "rl/gaussian.h"

namespace sb::hrl {

bool TransitionNetworkConfig::OnehotPrevious() const {
  if (onehot == "target") return false;
  if (onehot == "previous") return true;
  rl::FailConfigField("transition.onehot", onehot, "must be 'target' or 'previous'");
}

TransitionPolicy::TransitionPolicy(const env::EnvSpec& complex_spec,
                                   const std::vector<std::string>& groups, int primitive,
                                   int num_primitives, const TransitionNetworkConfig& config,
                                   Rng* init_rng)
    : primitive_(primitive),
      num_primitives_(num_primitives),
      onehot_previous_(config.OnehotPrevious()),
      input_groups_(groups),
      normalizer_(complex_spec, groups) {
  const rl::NetworkConfig& c = config.network;
  SB_CHECK(primitive >= 0 && primitive < num_primitives,
           "transition policy " << primitive << " of " << num_primitives);
  if (c.hidden_layers < 1 || c.hidden_size <= 0)
    throw InputError("transition network: need hidden_layers >= 1 and hidden_size > 0");
  const rl::Activation hidden = rl::ParseActivation(c.activation, "transition.network.activation");
  std::vector<int> sizes{input_dim()};
  std::vector<rl::Activation> acts;
  for (int l = 0; l < c.hidden_layers; ++l) {
    sizes.push_back(c.hidden_size);
    acts.push_back(hidden);
  }
  trunk_ = rl::Mlp(sizes, acts);
  std::vector<int> vf_sizes = sizes;
  vf_sizes.push_back(1);
  std::vector<rl::Activation> vf_acts = acts;
  vf_acts.push_back(rl::Activation::kIdentity);
  vf_ = rl::Mlp(vf_sizes, vf_acts);
  mean_ = rl::Mlp({c.hidden_size, complex_spec.act_dim}, {rl::Activation::kIdentity});
  term_ = rl::Mlp({c.hidden_size, 2}, {rl::Activation::kIdentity});
  logstd_ = Eigen::VectorXd::Constant(complex_spec.act_dim, c.init_logstd);
  // initial weights in parameter order: trunk, mean, term, value
  trunk_.InitNormc(std::vector<double>(c.hidden_layers, c.pi_hidden_normc), init_rng);
  mean_.InitNormc({c.pi_out_normc}, init_rng);
  term_.InitNormc({config.term_normc}, init_rng);
  // one layer: W then b in params(), and b(1) is the "terminate" class's
  term_.mutable_params()[term_.num_params() - 1] = config.term_bias;
  std::vector<double> vf_sigma(c.hidden_layers, c.vf_hidden_normc);
  vf_sigma.push_back(c.vf_out_normc);
  vf_.InitNormc(vf_sigma, init_rng);
}

int TransitionPolicy::num_params() const {
  return trunk_.num_params() + mean_.num_params() + term_.num_params() + act_dim() +
         vf_.num_params();
}

Eigen::VectorXd TransitionPolicy::GetParams() const {
  Eigen::VectorXd theta(num_params());
  theta << trunk_.params(), mean_.params(), term_.params(), logstd_, vf_.params();
  return theta;
}

void TransitionPolicy::SetParams(const Eigen::Ref<const Eigen::VectorXd>& theta) {
  SB_CHECK(theta.size() == num_params(), "transition parameters have the wrong size");
  int at = 0;
  for (rl::Mlp* m : {&trunk_, &mean_, &term_}) {
    m->SetParams(theta.segment(at, m->num_params()));
    at += m->num_params();
  }
  logstd_ = theta.segment(at, act_dim());
  at += act_dim();
  vf_.SetParams(theta.segment(at, vf_.num_params()));
}

std::vector<rl::ParamSegment> TransitionPolicy::Tensors() const {
  std::vector<rl::ParamSegment> out;
  int at = 0;
  for (const rl::Mlp* m : {&trunk_, &mean_, &term_}) {
    for (const rl::ParamSegment& s : m->Tensors(at)) out.push_back(s);
    at += m->num_params();
  }
  out.push_back({at, act_dim()});
  at += act_dim();
  for (const rl::ParamSegment& s : vf_.Tensors(at)) out.push_back(s);
  return out;
}

void TransitionPolicy::StartFromSkill(const rl::ActorCritic& skill, const std::string& skill_name) {
  const auto fail = [&](const std::string& problem) {
    throw InputError("transition.init_from_skill: skill '" + skill_name + "': " + problem);
  };
  if (skill.has_base()) fail("a residual policy (its base controller is not a network)");
  if (skill.act_dim() != act_dim())
    fail("writes " + std::to_string(skill.act_dim()) + " actions, the task " +
         std::to_string(act_dim()));
  // the skill's pi: input -> hidden... -> act; here: trunk (input -> hidden...) then mean
  const rl::Mlp& pi = skill.pi();
  const int hidden = trunk_.num_layers();
  const auto& sizes = pi.layer_sizes();
  if (pi.num_layers() != hidden + 1 ||
      !std::equal(sizes.begin() + 1, sizes.end() - 1, trunk_.layer_sizes().begin() + 1) ||
      !std::equal(trunk_.activations().begin(), trunk_.activations().end(),
                  pi.activations().begin()))
    fail("its policy network is not this transition network's shape (transition.network.*)");
  // where each of the skill's input groups sits here, all checked before anything is written
  struct GroupCopy {
    size_t own_group;
    int own_at, skill_at, size;
  };
  std::vector<GroupCopy> copies;
  const auto& own_groups = normalizer_.groups();
  int skill_at = 0;
  for (const env::ObsGroup& sg : skill.normalizer().groups()) {
    int own_at = 0;
    size_t k = 0;
    while (k < own_groups.size() && own_groups[k].name != sg.name) own_at += own_groups[k++].size;
    if (k == own_groups.size()) fail("reads group '" + sg.name + "', which this policy does not");
    if (own_groups[k].size != sg.size)
      fail("group '" + sg.name + "' has " + std::to_string(sg.size) + " values there, " +
           std::to_string(own_groups[k].size) + " here");
    copies.push_back({k, own_at, skill_at, sg.size});
    skill_at += sg.size;
  }
  for (int l = 1; l < hidden; ++l) {
    trunk_.mutable_W(l) = pi.W(l);
    trunk_.mutable_b(l) = pi.b(l);
  }
  mean_.mutable_W(0) = pi.W(hidden);
  mean_.mutable_b(0) = pi.b(hidden);
  logstd_ = skill.logstd();
  // the first layer, group by group; every other input column at zero weight
  trunk_.mutable_W(0).setZero();
  trunk_.mutable_b(0) = pi.b(0);
  for (size_t g = 0; g < copies.size(); ++g) {
    const GroupCopy& c = copies[g];
    trunk_.mutable_W(0).middleCols(c.own_at, c.size) = pi.W(0).middleCols(c.skill_at, c.size);
    const rl::RunningMeanStd& stats = skill.normalizer().stats()[g];
    normalizer_.mutable_stats()[c.own_group].SetState(stats.sum(), stats.sumsq(), stats.count());
  }
}

void TransitionPolicy::MakeInput(const Eigen::Ref<const Eigen::VectorXd>& obs, int previous,
                                 Eigen::Ref<Eigen::VectorXd> input) const {
  const int d = normalizer_.input_dim();
  normalizer_.Normalize(obs, input.head(d));
  input.tail(num_primitives_).setZero();
  if (!onehot_previous_) {
    input[d + primitive_] = 1.0;
  } else if (previous >= 0) {
    SB_CHECK(previous < num_primitives_,
             "transition input: previous primitive " << previous << " of " << num_primitives_);
    input[d + previous] = 1.0;
  }
}

Eigen::MatrixXd TransitionPolicy::MakeInputs(const Eigen::Ref<const Eigen::MatrixXd>& obs,
                                             const std::vector<int>& previous) const {
  SB_CHECK(previous.empty() || static_cast<Eigen::Index>(previous.size()) == obs.cols(),
           "transition inputs: " << previous.size() << " previous primitives for " << obs.cols()
                                 << " columns");
  Eigen::MatrixXd out(input_dim(), obs.cols());
  for (Eigen::Index j = 0; j < obs.cols(); ++j)
    MakeInput(obs.col(j), previous.empty() ? -1 : previous[static_cast<size_t>(j)], out.col(j));
  return out;
}

TransitionPolicy::Decision TransitionPolicy::Act(const Eigen::Ref<const Eigen::VectorXd>& obs,
                                                 int previous, bool deterministic, Rng* rng,
                                                 ActWorkspace* ws,
                                                 Eigen::Ref<Eigen::VectorXd> action) const {
  ws->input.resize(input_dim());
  MakeInput(obs, previous, ws->input);
  const Eigen::MatrixXd& h = trunk_.Forward(ws->input, &ws->trunk);
  const Eigen::MatrixXd& mean = mean_.Forward(h, &ws->mean);
  Decision d;
  d.logits = term_.Forward(h, &ws->term).col(0);
  d.value = vf_.Forward(ws->input, &ws->vf)(0, 0);
  if (deterministic) {
    action = mean.col(0);
    d.terminate = rl::CategoricalMode(d.logits);
  } else {
    rl::GaussianSample(mean.col(0), logstd_, rng, action);
    d.terminate = rl::CategoricalSample(d.logits, rng);
  }
  return d;
}

}  // namespace sb::hrl
