#pragma once
// The base controllers that Jaco tasks offer residual policies (env/action_prior.h), by name:
//   stateless-pick (jaco-pick): tasks::StatelessPick, the observation-only scripted pick.
#include <vector>

#include "env/action_prior.h"

namespace sb::tasks {

std::vector<env::NamedActionPrior> JacoPickActionPriors();

}  // namespace sb::tasks
