// The scripted-pick demonstration controller of `skillbridge bc` (cli/demo_controllers.h) on the
// real jaco-pick env with the training's randomisation: successful, seeded demonstrations with
// actions in the control range; and the controller refuses other tasks by name.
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
