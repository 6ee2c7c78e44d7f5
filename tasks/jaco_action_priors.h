#pragma once
// The base controllers that Jaco tasks offer residual policies (env/action_prior.h), by name:
//   stateless-pick (jaco-pick): tasks::StatelessPick, the observation-only scripted pick;
//   stateless-toss (jaco-toss): tasks::StatelessToss, the observation-only scripted toss;
//   stateless-hit (jaco-hit): tasks::StatelessHit, the observation-only scripted hit;
//   stateless-catch (jaco-catch): tasks::StatelessCatch, the observation-only scripted catch.
#include <vector>

#include "env/action_prior.h"

namespace sb::tasks {

std::vector<env::NamedActionPrior> JacoPickActionPriors();
std::vector<env::NamedActionPrior> JacoTossActionPriors();
std::vector<env::NamedActionPrior> JacoHitActionPriors();
std::vector<env::NamedActionPrior> JacoCatchActionPriors();

}  // namespace sb::tasks
