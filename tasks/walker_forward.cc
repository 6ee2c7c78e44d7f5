// Walker2dForward-v1 (tasks.md 4.1; paper appendix C): run forward at 3 m/s, upright.
#include "tasks/walker_locomotion.h"

namespace sb::tasks {

constinit const PrimitiveFactory kWalkerForwardTask = internal::LocomotionFactory<+1>();

}  // namespace sb::tasks
