#pragma once
// The Walker primitives' completion tests (the reference's is_terminate; tasks.md 4.1-4.5,
// algorithms.md 0.5), evaluated on the complex task's flat observation. Each call mirrors one
// is_terminate(ob, init) call: `init` = true once before the primitive starts, and that call
// evaluates the observation too.
#include <Eigen/Core>

#include "tasks/completion_count.h"

namespace sb::tasks {

// Forward: 28-d (Hurdle, ObstacleCourse): an obstacle is detected, ob[26] < 5.1.
// 27-d (Patrol): the signed distance to the target went negative, ob[26] < 0. Else never.
bool ForwardDone(const Eigen::VectorXd& ob);
// Backward: ob[26] > 0 (Patrol: past the target at -2). Never for sizes below 27.
bool BackwardDone(const Eigen::VectorXd& ob);

// Balance: ob[0] (torso height) above min_height for `success_length` consecutive calls; once
// the height fails the run can no longer complete.
class BalanceCompletion {
 public:
  explicit BalanceCompletion(int success_length = 100, double min_height = 0.8)
      : upright_(success_length), min_height_(min_height) {}
  bool Update(const Eigen::VectorXd& ob, bool init);
  int count() const { return upright_.count(); }

 private:
  CompletionCount upright_;
  double min_height_;
};

// Jump and Crawl: the obstacle observation ob[26] has been negative (the walker entered the
// obstacle) and is now back at "nothing ahead", ob[26] >= 5.1.
class ObstacleCompletion {
 public:
  bool Update(const Eigen::VectorXd& ob, bool init);
  bool entered() const { return entered_; }

 private:
  bool entered_ = false;
};

}  // namespace sb::tasks
