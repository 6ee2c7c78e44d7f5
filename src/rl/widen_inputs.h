#pragma once
// A warm start from a policy that reads fewer observation groups than the new run's: for
// example walker-jump (groups curb, joint) from walker-forward (joint). Each group the donor
// reads keeps its first-layer weights and its normaliser statistics; each group it lacks gets
// zero first-layer weights and the fresh run's statistics, so the widened policy and value net
// compute exactly the donor's outputs until training moves the new weights.
#include <functional>
#include <string>

#include "rl/actor_critic.h"

namespace sb::rl {

// fail(field, problem) throws; it is called when donor cannot be widened into fresh's shape:
// a group the donor reads that fresh lacks or sizes differently, other hidden layers, other
// activations, another action size or base controller.
using WidenFailure = std::function<void(const std::string& field, const std::string& problem)>;

// fresh: the new run's own (freshly initialised) networks, which give the shape and the
// statistics of the groups the donor lacks.
ActorCritic WidenInputs(const ActorCritic& donor, const ActorCritic& fresh,
                        const WidenFailure& fail);

}  // namespace sb::rl
