// Walker2dBackward-v1 (tasks.md 4.2; paper appendix C): run backward at 3 m/s, upright.
#include "tasks/walker_locomotion.h"

namespace sb::tasks {

constinit const PrimitiveFactory kWalkerBackwardTask = internal::LocomotionFactory<-1>();

}  // namespace sb::tasks
