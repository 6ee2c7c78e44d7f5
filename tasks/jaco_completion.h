#pragma once
// The Jaco primitives' completion tests (the reference's is_terminate; tasks.md 7.1-7.4,
// algorithms.md 0.5), evaluated on the complex task's flat observation.
#include <Eigen/Core>

#include "tasks/completion_count.h"

namespace sb::tasks {

// Pick and Catch: the box (ob[9:12]) within 0.06 m of the hand (the last three entries) and
// above 0.05 m for `success_length` calls. Pick loses the chance once the box leaves the hand
// after counting started; Catch once the box is on the ground after counting started.
class HoldCompletion {
 public:
  enum Kind { kPick, kCatch };
  explicit HoldCompletion(Kind kind, int success_length = 50)
      : kind_(kind), held_(success_length) {}
  bool Update(const Eigen::VectorXd& ob, bool init);
  int count() const { return held_.count(); }

 private:
  Kind kind_;
  CompletionCount held_;
};

// Toss: the ball's z (ob[11]) above the release height.
bool TossDone(const Eigen::VectorXd& ob, double release_height = 0.7);
// Hit: the ball (ob[9:12]) within 0.1 m of the target centre.
bool HitDone(const Eigen::VectorXd& ob, const Eigen::Vector3d& target, double radius = 0.1);

}  // namespace sb::tasks
