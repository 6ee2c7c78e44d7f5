#include "tasks/jaco_completion.h"

#include "common/error.h"

namespace sb::tasks {

bool HoldCompletion::Update(const Eigen::VectorXd& ob, bool init) {
  SB_CHECK(ob.size() >= 15, "HoldCompletion: observation of size " << ob.size());
  if (init) held_.Restart();
  const Eigen::Vector3d box = ob.segment<3>(9);
  const Eigen::Vector3d hand = ob.tail<3>();
  const bool in_hand = (box - hand).norm() < 0.06;
  const bool in_air = box.z() > 0.05;
  if (kind_ == kPick && !in_hand && held_.count() > 0) held_.Fail();
  if (kind_ == kCatch && !in_air && held_.count() > 0) held_.Fail();
  if (in_air && in_hand) held_.Count();
  return held_.Done();
}

bool TossDone(const Eigen::VectorXd& ob, double release_height) {
  SB_CHECK(ob.size() >= 12, "TossDone: observation of size " << ob.size());
  return ob[11] > release_height;
}

bool HitDone(const Eigen::VectorXd& ob, const Eigen::Vector3d& target, double radius) {
  SB_CHECK(ob.size() >= 12, "HitDone: observation of size " << ob.size());
  return (target - ob.segment<3>(9)).norm() < radius;
}

}  // namespace sb::tasks
