// The transition policy's networks, its termination head and its PPO loss.
#include <doctest/doctest.h>

#include <cmath>

#include "common/error.h"
#include "hrl/transition_policy.h"
#include "hrl/transition_ppo.h"
#include "rl/categorical.h"
#include "rl/gaussian.h"
#include "tests/rl/finite_difference.h"
#include "two_skill_env.h"

namespace sb::hrl {
namespace {

using testing::TwoSkillEnv;

TransitionPolicy MakePolicy(uint64_t seed, int primitive = 1) {
  TwoSkillEnv env;
  Rng rng(seed);
  return TransitionPolicy(env.spec(), {"acc", "pos"}, primitive, 2, TransitionNetworkConfig{},
                          &rng);
}

TEST_CASE("transition policy: input is the normalised groups then the primitive's one-hot") {
  const TransitionPolicy pi = MakePolicy(1);
  CHECK(pi.input_dim() == 4 + 2);
  Eigen::VectorXd obs(4), in(6);
  obs << 1.0, -2.0, 0.5, 0.25;            // pos, acc
  pi.MakeInput(obs, /*previous=*/0, in);  // read only for a one-hot of the previous
  // fresh normalisers: mean 0, std 1, so the groups pass through in feeding order (acc, pos)
  CHECK(in[0] == doctest::Approx(0.5));
  CHECK(in[1] == doctest::Approx(0.25));
  CHECK(in[2] == doctest::Approx(1.0));
  CHECK(in[3] == doctest::Approx(-2.0));
  CHECK(in[4] == 0.0);
  CHECK(in[5] == 1.0);
  // parameter count: trunk 6-32-32, mean 32-2, term 32-2, logstd 2, value 6-32-32-1
  CHECK(pi.num_params() == (6 * 32 + 32 + 32 * 32 + 32) + (32 * 2 + 2) + (32 * 2 + 2) + 2 +
                               (6 * 32 + 32 + 32 * 32 + 32 + 32 + 1));
  const auto tensors = pi.Tensors();
  int covered = 0;
  for (const auto& t : tensors) covered += t.size;
  CHECK(covered == pi.num_params());
}

TEST_CASE(
    "transition policy: transition.onehot = previous feeds the previous primitive's one-hot") {
  TwoSkillEnv env;
  TransitionNetworkConfig config;
  config.onehot = "previous";
  Rng r0(1), r1(1);
  const TransitionPolicy target(env.spec(), {"acc", "pos"}, 1, 2, TransitionNetworkConfig{}, &r0);
  const TransitionPolicy pi(env.spec(), {"acc", "pos"}, 1, 2, config, &r1);
  CHECK(pi.onehot_previous());
  CHECK(pi.input_dim() == target.input_dim());
  // the same draws: the networks start alike, only the one-hot's meaning differs
  CHECK((pi.GetParams().array() == target.GetParams().array()).all());
  Eigen::VectorXd obs(4), in(6), same(6);
  obs << 1.0, -2.0, 0.5, 0.25;
  pi.MakeInput(obs, 0, in);
  CHECK(in[4] == 1.0);
  CHECK(in[5] == 0.0);
  pi.MakeInput(obs, -1, in);  // no previous primitive: all zero
  CHECK(in.tail(2).isZero());
  target.MakeInput(obs, 0, same);  // the reference's: its own index whatever came before
  CHECK(same[5] == 1.0);
  CHECK(same.head(4) == in.head(4));
  // after different predecessors the same state gives different actions
  TransitionPolicy::ActWorkspace ws;
  Eigen::VectorXd a0(2), a1(2);
  pi.Act(obs, 0, true, nullptr, &ws, a0);
  pi.Act(obs, 1, true, nullptr, &ws, a1);
  CHECK((a0 - a1).cwiseAbs().maxCoeff() > 0.0);
  // batches take a predecessor per column
  const Eigen::MatrixXd batch = pi.MakeInputs(obs.replicate(1, 2), {1, -1});
  CHECK(batch(5, 0) == 1.0);
  CHECK(batch.col(1).tail(2).isZero());
  CHECK_THROWS_AS(pi.MakeInputs(obs.replicate(1, 2), {1}), std::exception);
  // other values are refused by name
  config.onehot = "next";
  Rng r2(1);
  CHECK_THROWS_WITH_AS(TransitionPolicy(env.spec(), {"acc", "pos"}, 1, 2, config, &r2),
                       doctest::Contains("transition.onehot': value 'next'"), InputError);
}

TEST_CASE("transition policy: the termination head starts near P(terminate) = 0.5") {
  const TransitionPolicy pi = MakePolicy(2);
  TransitionPolicy::ActWorkspace ws;
  Rng rng(5);
  Eigen::VectorXd a(2), obs = Eigen::Vector4d(1.0, 0.5, 0.0, 0.0);
  int stops = 0;
  for (int i = 0; i < 2000; ++i) stops += pi.Act(obs, -1, false, &rng, &ws, a).terminate;
  CHECK(std::abs(stops - 1000) < 120);
  const auto d = pi.Act(obs, -1, false, &rng, &ws, a);
  const double p1 = std::exp(rl::CategoricalLogProb(d.logits, {1})[0]);
  CHECK(p1 == doctest::Approx(0.5).epsilon(0.05));
  // deterministic: the mean action and the argmax
  Eigen::VectorXd m(2);
  const auto det = pi.Act(obs, -1, true, nullptr, &ws, m);
  CHECK(det.terminate == rl::CategoricalMode(det.logits));
}

TEST_CASE("transition policy: term_bias sets the starting P(terminate), and 0 changes nothing") {
  TwoSkillEnv env;
  TransitionNetworkConfig biased;
  biased.term_bias = -2.0;
  Rng r0(3), r1(3);
  const TransitionPolicy plain(env.spec(), {"acc", "pos"}, 1, 2, TransitionNetworkConfig{}, &r0);
  const TransitionPolicy pi(env.spec(), {"acc", "pos"}, 1, 2, biased, &r1);
  // the same draws: only the "terminate" bias differs
  const Eigen::VectorXd diff = pi.GetParams() - plain.GetParams();
  CHECK((diff.array() != 0.0).count() == 1);
  CHECK(diff.cwiseAbs().maxCoeff() == 2.0);
  TransitionPolicy::ActWorkspace ws;
  Rng rng(5);
  Eigen::VectorXd a(2), obs = Eigen::Vector4d(1.0, 0.5, 0.0, 0.0);
  const auto d = pi.Act(obs, -1, false, &rng, &ws, a);
  const double p1 = std::exp(rl::CategoricalLogProb(d.logits, {1})[0]);
  CHECK(p1 == doctest::Approx(1.0 / (1.0 + std::exp(2.0))).epsilon(0.05));
}

// A trained-looking skill on TwoSkillEnv reading `groups`: random weights of every size and
// input statistics away from the fresh ones.
rl::ActorCritic MakeSkill(const std::vector<std::string>& groups, int hidden_size = 32) {
  TwoSkillEnv env;
  Rng rng(11);
  rl::NetworkConfig config;
  config.hidden_size = hidden_size;
  rl::ActorCritic skill(env.spec(), groups, config, &rng);
  Eigen::VectorXd theta = skill.GetParams();
  for (Eigen::Index i = 0; i < theta.size(); ++i) theta[i] = 0.4 * rng.Normal();
  skill.SetParams(theta);
  Eigen::MatrixXd seen(4, 50);
  for (Eigen::Index j = 0; j < seen.cols(); ++j)
    seen.col(j) << rng.Uniform(1, 3), rng.Uniform(-4, 0), rng.Uniform(0, 1), rng.Uniform(-1, 1);
  skill.mutable_normalizer().Update(seen);
  return skill;
}

TEST_CASE("transition policy: init_from_skill starts it as its target skill's policy") {
  const rl::ActorCritic skill = MakeSkill({"pos"});  // acc is the transition's alone
  TransitionPolicy pi = MakePolicy(4);
  const TransitionPolicy fresh = MakePolicy(4);
  pi.StartFromSkill(skill, "s");
  CHECK((pi.logstd().array() == skill.logstd().array()).all());
  // the termination head and the value network keep their fresh weights
  CHECK((pi.term_head().params().array() == fresh.term_head().params().array()).all());
  CHECK((pi.vf().params().array() == fresh.vf().params().array()).all());
  // the mean action is the skill's, on observations unlike the fresh statistics
  TransitionPolicy::ActWorkspace ws;
  rl::ActorCritic::ActWorkspace skill_ws;
  Rng rng(6);
  Eigen::VectorXd mine(2), theirs(2), obs(4);
  for (int i = 0; i < 20; ++i) {
    obs << rng.Uniform(0, 4), rng.Uniform(-5, 1), rng.Uniform(-3, 3), rng.Uniform(-3, 3);
    pi.Act(obs, -1, true, nullptr, &ws, mine);
    skill.Act(obs, true, nullptr, &skill_ws, theirs);
    for (int k = 0; k < 2; ++k) CHECK(mine[k] == doctest::Approx(theirs[k]).epsilon(1e-12));
    CHECK(std::abs(theirs[0]) + std::abs(theirs[1]) > 1e-3);  // a test that can fail
  }
  // shapes that do not fit are refused by name
  CHECK_THROWS_WITH_AS(pi.StartFromSkill(MakeSkill({"pos"}, 64), "wide"),
                       doctest::Contains("transition.init_from_skill: skill 'wide': its policy "
                                         "network is not this transition network's shape"),
                       InputError);
  TwoSkillEnv env;
  Rng r(3);
  TransitionPolicy pos_only(env.spec(), {"pos"}, 1, 2, TransitionNetworkConfig{}, &r);
  CHECK_THROWS_WITH_AS(pos_only.StartFromSkill(MakeSkill({"acc", "pos"}), "both"),
                       doctest::Contains("skill 'both': reads group 'acc', which this policy "
                                         "does not"),
                       InputError);
}

// A batch of 4 entries: two env steps ("continue"), one termination entry the policy chose, and a
// forced stop at the decision limit.
TransitionBatch MakeBatch(const TransitionPolicy& pi, Eigen::MatrixXd* obs_out) {
  Rng rng(9);
  Eigen::MatrixXd obs(4, 4);
  for (int j = 0; j < 4; ++j)
    obs.col(j) << rng.Uniform(0, 2), rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1);
  TransitionBatch b;
  b.actions = Eigen::MatrixXd::Random(2, 4);
  b.terms = {0, 0, 1, 1};
  b.action_mask = Eigen::Vector4d(1, 1, 0, 0);
  b.term_mask = Eigen::Vector4d(1, 1, 1, 0);
  b.advantages = Eigen::Vector4d(1.0, -0.5, 2.0, 0.7);
  b.returns = Eigen::Vector4d(0.3, -0.2, 1.0, 0.1);
  FillTransitionBatch(pi, obs, {}, &b);
  *obs_out = obs;
  return b;
}

TEST_CASE("termination entries: the ratio is the termination head's alone") {
  TransitionPolicy pi = MakePolicy(3);
  Eigen::MatrixXd obs;
  TransitionBatch b = MakeBatch(pi, &obs);
  // the stored old log-probabilities are the head's: log softmax(logits)[tau]
  rl::Mlp::Workspace w1, w2;
  const Eigen::MatrixXd h = pi.trunk().Forward(b.inputs, &w1);
  const Eigen::MatrixXd logits = pi.term_head().Forward(h, &w2);
  for (int j = 0; j < 4; ++j) {
    const double l0 = logits(0, j), l1 = logits(1, j);
    const double lse = std::log(std::exp(l0) + std::exp(l1));
    CHECK(b.old_logp_tau[j] == doctest::Approx((b.terms[j] == 1 ? l1 : l0) - lse));
  }
  // move the parameters; then r_j = exp(m_a rho_a + m_tau rho_tau) per entry
  Eigen::VectorXd theta = pi.GetParams();
  Rng rng(4);
  for (Eigen::Index i = 0; i < theta.size(); ++i) theta[i] += 0.05 * rng.Normal();
  pi.SetParams(theta);
  TransitionPpoConfig cfg;
  const Eigen::MatrixXd h2 = pi.trunk().Forward(b.inputs, &w1);
  const Eigen::VectorXd logp_tau = rl::CategoricalLogProb(pi.term_head().Forward(h2, &w2), b.terms);
  rl::Mlp::Workspace w3;
  const Eigen::VectorXd logp_a =
      rl::GaussianLogProb(pi.mean_head().Forward(h2, &w3), pi.logstd(), b.actions);
  const double clip = 1e9;  // no clipping: the surrogate is -mean(r A)
  std::vector<int> one(1);
  for (int j = 0; j < 4; ++j) {
    one[0] = j;
    const TransitionLossTerms t = TransitionLoss(pi, b, one, clip, cfg, nullptr);
    double logr = 0.0;
    if (j < 2) logr = (logp_a[j] - b.old_logp_a[j]) + (logp_tau[j] - b.old_logp_tau[j]);
    if (j == 2) logr = logp_tau[j] - b.old_logp_tau[j];  // the action is ignored
    // j == 3: a forced stop is not a decision: ratio 1
    CHECK(t.policy == doctest::Approx(-std::exp(logr) * b.advantages[j]));
  }
}

TEST_CASE("transition loss: gradient matches central finite differences") {
  TransitionPolicy pi = MakePolicy(7);
  Eigen::MatrixXd obs;
  TransitionBatch b = MakeBatch(pi, &obs);
  Eigen::VectorXd theta = pi.GetParams();
  Rng rng(8);
  for (Eigen::Index i = 0; i < theta.size(); ++i) theta[i] += 0.02 * rng.Normal();
  pi.SetParams(theta);
  TransitionPpoConfig cfg;
  cfg.entropy_coef = 0.01;
  const std::vector<int> rows = {0, 1, 2, 3};
  const double clip = 10.0;  // wide, so no ratio sits on a kink
  Eigen::VectorXd grad;
  TransitionLoss(pi, b, rows, clip, cfg, &grad);
  TransitionPolicy probe = pi;
  const auto f = [&](const Eigen::VectorXd& x) {
    probe.SetParams(x);
    return TransitionLoss(probe, b, rows, clip, cfg, nullptr).total;
  };
  CHECK(rl::testing::MaxRelError(grad, rl::testing::NumericGradient(f, theta)) <
        rl::testing::kFdTol);
}

TEST_CASE("transition PPO: steps per epoch and the step cap") {
  TransitionPolicy pi = MakePolicy(11);
  Rng data(2);
  const int n = 300;
  Eigen::MatrixXd obs = Eigen::MatrixXd::Random(4, n);
  TransitionBatch b;
  b.actions = Eigen::MatrixXd::Random(2, n);
  b.terms.assign(n, 0);
  b.action_mask = Eigen::VectorXd::Ones(n);
  b.term_mask = Eigen::VectorXd::Ones(n);
  b.advantages = Eigen::VectorXd::Random(n);
  b.returns = Eigen::VectorXd::Random(n);
  FillTransitionBatch(pi, obs, {}, &b);
  TransitionPpoConfig cfg;
  rl::Adam adam = MakeTransitionAdam(pi, cfg);
  Rng rng(1);
  // W = 1: B = 64, 4 minibatches per epoch, 10 epochs
  CHECK(TransitionPpoUpdate(cfg, 1.0, 1, b, &pi, &adam, &rng).adam_steps == 40);
  // W = 2: B = 128, 2 per epoch; cap at 15
  cfg.max_steps = 15;
  CHECK(TransitionPpoUpdate(cfg, 1.0, 2, b, &pi, &adam, &rng).adam_steps == 15);
  // fewer rows than a minibatch: one batch of all rows per epoch
  cfg.max_steps = 1570;
  TransitionBatch small = b;
  CHECK(TransitionPpoUpdate(cfg, 1.0, 8, small, &pi, &adam, &rng).adam_steps == 10);
}

}  // namespace
}  // namespace sb::hrl
