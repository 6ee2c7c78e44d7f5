// The demonstration controllers of `skillbridge bc` (cli/demo_controllers.h) on the real
// jaco-pick env with the training's randomisation: successful, seeded demonstrations with actions
// in the control range; stateless-pick depends on the observation only; a controller refuses
// other tasks by name.
#include <doctest/doctest.h>

#include "cli/demo_controllers.h"
#include "common/error.h"
#include "rl/demonstrations.h"
#include "tasks/registry.h"

namespace sb::cli {
namespace {

TEST_CASE("bc: scripted-pick demonstrations on jaco-pick are successful and seeded") {
  auto env = tasks::MakeTask("jaco-pick", {});
  const rl::DemoController pick = MakeDemoController("scripted-pick", "jaco-pick", *env);
  const rl::DemoOptions options{.episodes = 3, .seed = 1};
  const rl::Demonstrations a = rl::CollectDemonstrations(env.get(), pick, options);
  MESSAGE("kept " << a.kept << " of " << a.attempted);
  CHECK(a.kept >= 2);
  CHECK(a.obs.rows() == 49);
  CHECK(a.actions.rows() == 9);
  CHECK(a.actions.cwiseAbs().maxCoeff() <= 1.0);
  // a second env and controller, the same seed: the same demonstrations
  auto env2 = tasks::MakeTask("jaco-pick", {});
  const rl::Demonstrations b = rl::CollectDemonstrations(
      env2.get(), MakeDemoController("scripted-pick", "jaco-pick", *env2), options);
  CHECK(a.obs == b.obs);
  CHECK(a.actions == b.actions);
}

TEST_CASE("bc: stateless-pick is a function of the observation and picks") {
  auto env = tasks::MakeTask("jaco-pick", {});
  const rl::DemoController pick = MakeDemoController("stateless-pick", "jaco-pick", *env);
  const rl::Demonstrations d =
      rl::CollectDemonstrations(env.get(), pick, {.episodes = 5, .seed = 1});
  MESSAGE("kept " << d.kept << " of " << d.attempted);
  CHECK(d.kept >= 3);
  REQUIRE(d.size() > 100);
  // the recorded action of any step is what a fresh controller returns for that observation,
  // whatever it saw before
  const rl::DemoController fresh = MakeDemoController("stateless-pick", "jaco-pick", *env);
  for (int j : {100, 0, d.size() - 1, 100}) {
    CAPTURE(j);
    CHECK(fresh.act(d.obs.col(j)) == d.actions.col(j));
  }
}

TEST_CASE("bc: a demonstration controller is refused for a task it does not drive") {
  auto env = tasks::MakeTask("walker-forward", {});
  CHECK_THROWS_WITH_AS(MakeDemoController("scripted-pick", "walker-forward", *env),
                       doctest::Contains("no demonstration controller for task 'walker-forward'"),
                       InputError);
  CHECK_THROWS_WITH_AS(MakeDemoController("scripted-walk", "walker-forward", *env),
                       doctest::Contains("'scripted-walk': no such demonstration controller"),
                       InputError);
}

}  // namespace
}  // namespace sb::cli
