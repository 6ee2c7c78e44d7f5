// Batch composition of the proximity predictor's buffers and the labels a transition's states get.
#include <doctest/doctest.h>

#include <cmath>

#include "hrl/proximity_buffers.h"
#include "hrl/transition_labels.h"

namespace sb::hrl {
namespace {

TEST_CASE("proximity buffers: success batches mix FIFO and initiation set half and half") {
  ProximityBuffers b(1, 100);
  CHECK_FALSE(b.CanSample());
  Eigen::MatrixXd init = Eigen::MatrixXd::Constant(1, 3, 5.0);  // initiation states are 5
  b.SetInitiationSet(init);
  b.AddFailure(Eigen::VectorXd::Constant(1, -1.0));
  CHECK(b.CanSample());
  Rng rng(1);
  Eigen::MatrixXd X;
  Eigen::VectorXd v;
  // only the initiation set: all 64 rows from it, label 1
  b.SampleSuccess(64, &rng, &X, &v);
  CHECK(X.cols() == 64);
  CHECK((X.array() == 5.0).all());
  CHECK((v.array() == 1.0).all());
  // both parts: the first 32 from the FIFO (value 2, label 0.5), the last 32 from the set
  b.AddSuccess(Eigen::VectorXd::Constant(1, 2.0), 0.5);
  b.SampleSuccess(64, &rng, &X, &v);
  CHECK((X.leftCols(32).array() == 2.0).all());
  CHECK((v.head(32).array() == 0.5).all());
  CHECK((X.rightCols(32).array() == 5.0).all());
  CHECK((v.tail(32).array() == 1.0).all());
  // odd sizes: n / 2 from the FIFO, the rest from the set
  b.SampleSuccess(5, &rng, &X, &v);
  CHECK((X.leftCols(2).array() == 2.0).all());
  CHECK((X.rightCols(3).array() == 5.0).all());
  // failure batches come from the failure FIFO only
  b.SampleFailure(64, &rng, &X);
  CHECK((X.array() == -1.0).all());
}

TEST_CASE("proximity buffers: without an initiation set success rows come from the FIFO") {
  ProximityBuffers b(1, 10);
  b.AddSuccess(Eigen::VectorXd::Constant(1, 3.0), 0.25);
  CHECK_FALSE(b.CanSample());  // no failure yet
  b.AddFailure(Eigen::VectorXd::Constant(1, 0.0));
  Rng rng(2);
  Eigen::MatrixXd X;
  Eigen::VectorXd v;
  b.SampleSuccess(8, &rng, &X, &v);
  CHECK((X.array() == 3.0).all());
  CHECK((v.array() == 0.25).all());
}

// A constructed transition: states s_0..s_4 (x = i), T = 4 env steps, then the termination entry.
TransitionRecord MakeTransition(bool success, bool ended_by_episode) {
  TransitionRecord t;
  t.primitive = 1;
  const int entries = 5;
  for (int i = 0; i < entries; ++i) {
    TransitionEntry e;
    e.obs = Eigen::VectorXd::Constant(1, i);
    e.action_taken = ended_by_episode || i < entries - 1;
    t.entries.push_back(e);
  }
  t.ended_by_episode = ended_by_episode;
  if (ended_by_episode) t.final_obs = Eigen::VectorXd::Constant(1, 99.0);
  t.resolved = true;
  t.success = success;
  return t;
}

TEST_CASE("proximity labels on a constructed successful trajectory: exponential and linear") {
  const TransitionRecord t = MakeTransition(true, false);
  CHECK(t.env_steps() == 4);
  ProximityLabelConfig exp_cfg;  // delta 0.95
  const auto e = LabelTransition(t, exp_cfg);
  REQUIRE(e.size() == 5);
  for (int i = 0; i < 5; ++i) {
    CHECK(e[i].success);
    CHECK((*e[i].state)[0] == i);
    CHECK(e[i].label == doctest::Approx(std::pow(0.95, 4 - i)).epsilon(1e-15));
  }
  CHECK(e[4].label == 1.0);  // the state the primitive started from
  CHECK(e[0].label == doctest::Approx(0.81450625));
  ProximityLabelConfig lin_cfg;
  lin_cfg.linear = true;  // delta 0.01
  const auto l = LabelTransition(t, lin_cfg);
  for (int i = 0; i < 5; ++i) CHECK(l[i].label == doctest::Approx(1.0 - 0.01 * (4 - i)));
  // the paper's numbers: 0.35 at 20 steps, 0.07 at 50 (B.3); linear reaches 0 at 100 steps
  CHECK(ProximityLabel(exp_cfg, 20) == doctest::Approx(0.3585).epsilon(1e-3));
  CHECK(ProximityLabel(exp_cfg, 50) == doctest::Approx(0.0769).epsilon(1e-2));
  CHECK(ProximityLabel(lin_cfg, 100) == doctest::Approx(0.0).epsilon(1e-12));
  CHECK(ProximityLabel(lin_cfg, 150) == 0.0);
}

TEST_CASE("failed and episode-cut transitions put every state in the failure buffer") {
  ProximityLabelConfig cfg;
  const auto f = LabelTransition(MakeTransition(false, false), cfg);
  REQUIRE(f.size() == 5);
  for (const auto& s : f) {
    CHECK_FALSE(s.success);
    CHECK(s.label == 0.0);
  }
  const TransitionRecord cut = MakeTransition(false, true);
  CHECK(cut.env_steps() == 5);
  const auto c = LabelTransition(cut, cfg);
  REQUIRE(c.size() == 6);
  CHECK((*c.back().state)[0] == 99.0);  // the episode's final observation
  ProximityBuffers b(1, 100);
  AddTransitionToBuffers(cut, cfg, &b);
  AddTransitionToBuffers(MakeTransition(true, false), cfg, &b);
  CHECK(b.failure().size() == 6);
  CHECK(b.success().size() == 5);
  CHECK(b.success().Label(4) == doctest::Approx(1.0));
  CHECK(b.success().Label(0) == doctest::Approx(std::pow(0.95, 4)));
}

}  // namespace
}  // namespace sb::hrl
