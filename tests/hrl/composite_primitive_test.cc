// Frozen primitives inside a complex task: the observation adapter and the deterministic policy.
#include <doctest/doctest.h>

#include "common/error.h"
#include "hrl/composite_primitive.h"
#include "hrl/hrl_trainer.h"

namespace sb::hrl {
namespace {

env::EnvSpec Spec(const std::string& task, std::vector<env::ObsGroup> groups, int act = 2) {
  env::EnvSpec s;
  s.task = task;
  s.obs_groups = std::move(groups);
  s.obs_dim = 0;
  for (const auto& g : s.obs_groups) s.obs_dim += g.size;
  s.act_dim = act;
  return s;
}

TEST_CASE("observation adapter: each group is the last k entries of the task's group") {
  const env::EnvSpec task = Spec("complex", {{"joint", 0, 3}, {"acc", 3, 2}, {"curb", 5, 2}});
  const env::EnvSpec prim = Spec("prim", {{"joint", 0, 2}, {"curb", 2, 2}});
  const ObservationAdapter a(task, prim);
  Eigen::VectorXd obs(7), out(4);
  obs << 10, 11, 12, 20, 21, 30, 31;
  a.Map(obs, out);
  CHECK(out == Eigen::Vector4d(11, 12, 30, 31));
  // a group the task lacks, or has smaller, is an input error naming it
  CHECK_THROWS_WITH_AS(ObservationAdapter(task, Spec("p", {{"hand", 0, 3}})),
                       doctest::Contains("'hand'"), InputError);
  CHECK_THROWS_WITH_AS(ObservationAdapter(task, Spec("p", {{"acc", 0, 3}})),
                       doctest::Contains("'acc'"), InputError);
}

TEST_CASE("policy primitive: the frozen policy's mean on the mapped observation") {
  const env::EnvSpec task = Spec("complex", {{"joint", 0, 3}, {"acc", 3, 2}, {"curb", 5, 2}});
  const env::EnvSpec prim = Spec("prim", {{"joint", 0, 3}, {"acc", 3, 2}});
  Rng rng(4);
  auto policy = std::make_shared<rl::ActorCritic>(prim, std::vector<std::string>{"joint"},
                                                  rl::NetworkConfig{}, &rng);
  PolicyPrimitive p(policy, prim, task);
  CHECK(p.spec().task == "prim");
  Eigen::VectorXd obs(7);
  obs << 0.1, -0.2, 0.3, 5, 6, 7, 8;
  Eigen::VectorXd a(2), expected(2);
  p.Act(obs, a);
  rl::ActorCritic::ActWorkspace ws;
  policy->Act(obs.head(5), true, nullptr, &ws, expected);
  CHECK(a == expected);
  // transition inputs: the primitive's groups, alphabetical, acc included
  CHECK(TransitionInputGroups(task, prim, {}) == std::vector<std::string>{"acc", "joint"});
  CHECK(TransitionInputGroups(task, prim, {"acc"}) == std::vector<std::string>{"joint"});
}

}  // namespace
}  // namespace sb::hrl
