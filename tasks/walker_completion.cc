#include "tasks/walker_completion.h"

#include "common/error.h"
#include "tasks/walker_common.h"

namespace sb::tasks {

bool ForwardDone(const Eigen::VectorXd& ob) {
  if (ob.size() == 28) return ob[26] < kNoObstacle0;
  if (ob.size() == 27) return ob[26] < 0.0;
  return false;  // the reference returns None
}

bool BackwardDone(const Eigen::VectorXd& ob) {
  if (ob.size() < 27) return false;  // why: the reference would index past the end here
  return ob[26] > 0.0;
}

bool BalanceCompletion::Update(const Eigen::VectorXd& ob, bool init) {
  SB_CHECK(ob.size() >= 1, "empty observation");
  if (init) upright_.Restart();
  if (ob[0] > min_height_)
    upright_.Count();
  else
    upright_.Fail();
  return upright_.Done();
}

bool ObstacleCompletion::Update(const Eigen::VectorXd& ob, bool init) {
  if (init) entered_ = false;
  if (ob.size() < 28) return false;
  if (ob[26] < 0.0) entered_ = true;
  return ob[26] >= kNoObstacle0 && entered_;
}

}  // namespace sb::tasks
