#include "rl/actor_critic.h"

#include <doctest/doctest.h>

#include "alloc_counter.h"
#include "point_mass_env.h"

namespace sb::rl {
namespace {

TEST_CASE("actor-critic: shapes and initialisation follow algorithms.md 2.1") {
  testing::PointMassEnv env;
  Rng rng(1);
  const ActorCritic ac(env.spec(), DefaultInputGroups(env.spec()), NetworkConfig{}, &rng);
  CHECK(ac.input_dim() == 4);  // goal + joint; acc excluded
  CHECK(ac.pi().layer_sizes() == std::vector<int>{4, 32, 32, 2});
  CHECK(ac.vf().layer_sizes() == std::vector<int>{4, 32, 32, 1});
  CHECK(ac.logstd().isZero());
  CHECK(ac.pi().W(2).row(0).norm() == doctest::Approx(0.01));  // mean head normc(0.01)
  CHECK(ac.vf().W(2).row(0).norm() == doctest::Approx(1.0));   // value head normc(1.0)
  CHECK(ac.pi().activations()[0] == Activation::kTanh);
}

TEST_CASE("actor-critic: the parameter layouts round-trip and the tensors tile the vector") {
  testing::PointMassEnv env;
  Rng rng(2);
  ActorCritic ac(env.spec(), DefaultInputGroups(env.spec()), NetworkConfig{}, &rng);
  Eigen::VectorXd theta = ac.GetParams();
  theta[ac.pi().num_params()] = 0.7;  // first logstd
  ac.SetParams(theta);
  CHECK(ac.logstd()[0] == 0.7);
  CHECK(ac.GetParams() == theta);
  CHECK(ac.GetPolicyParams() == theta.head(ac.num_policy_params()));
  int at = 0;
  for (const ParamSegment& s : ac.Tensors()) {
    CHECK(s.offset == at);
    at += s.size;
  }
  CHECK(at == ac.num_params());
}

TEST_CASE("actor-critic: Act is the mean when deterministic and allocates nothing once warm") {
  testing::PointMassEnv env;
  Rng rng(3);
  const ActorCritic ac(env.spec(), DefaultInputGroups(env.spec()), NetworkConfig{}, &rng);
  ActorCritic::ActWorkspace ws;
  Eigen::VectorXd obs = env.Reset(5), a(2), b(2);
  const double v = ac.Act(obs, true, &rng, &ws, a);
  CHECK(v == ac.Value(obs, &ws));
  Eigen::VectorXd input(4);
  ac.normalizer().Normalize(obs, input);
  Mlp::Workspace mws;
  CHECK(a == ac.pi().Forward(input, &mws).col(0));
  testing::g_malloc_count = 0;
  testing::g_counting = true;
  for (int k = 0; k < 50; ++k) ac.Act(obs, false, &rng, &ws, b);
  testing::g_counting = false;
  CHECK(testing::g_malloc_count.load() == 0);
  CHECK(b != a);
}

}  // namespace
}  // namespace sb::rl
