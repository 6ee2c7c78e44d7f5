#include "env/observation.h"

#include <doctest/doctest.h>

#include <cmath>

#include "common/error.h"
#include "env/reward_terms.h"
#include "env/validate.h"

namespace sb::env {

TEST_CASE("ObsLayout tiles groups in order") {
  ObsLayout layout;
  layout.Add("joint", 17).Add("acc", 9).Add("curb", 2);
  EnvSpec spec;
  spec.task = "demo";
  layout.WriteTo(&spec);
  CHECK(spec.obs_dim == 28);
  REQUIRE(spec.FindGroup("curb"));
  CHECK(spec.FindGroup("curb")->start == 26);
  CHECK_NOTHROW(CheckGroupsTile(spec));
  Eigen::VectorXd obs = Eigen::VectorXd::LinSpaced(28, 0, 27);
  CHECK(GroupSlice(obs, *spec.FindGroup("acc"))[0] == 17.0);
  CHECK_THROWS_AS(layout.Add("acc", 1), LogicError);
  spec.obs_groups[1].start = 18;
  CHECK_THROWS_AS(CheckGroupsTile(spec), LogicError);
}

TEST_CASE("SumInOrder adds terms in their order") {
  const RewardTerms terms = {{"a", 0.1}, {"b", 0.2}, {"c", -0.3}};
  CHECK(SumInOrder(terms) == (0.1 + 0.2) + -0.3);
}

TEST_CASE("ValidateAction messages") {
  Eigen::VectorXd a = Eigen::VectorXd::Zero(7);
  CHECK_THROWS_WITH_AS(ValidateAction("walker-forward", 6, a),
                       "walker-forward: action: expected 6 values, got 7", InputError);
  a = Eigen::VectorXd::Zero(6);
  a[3] = std::nan("");
  CHECK_THROWS_WITH_AS(ValidateAction("t", 6, a), "t: action[3] is nan", InputError);
  a[3] = INFINITY;
  CHECK_THROWS_WITH_AS(ValidateAction("t", 6, a), "t: action[3] is infinite", InputError);
}

}  // namespace sb::env
