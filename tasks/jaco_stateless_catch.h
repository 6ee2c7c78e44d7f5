#pragma once
// A catching controller for jaco-catch whose action is a function of the 49-d observation alone:
// ScriptedCatch's intercept (tasks/jaco_scripted_catch.h) re-planned from every observation
// instead of once at the throw. Why: a residual policy's base controller
// (network.base_controller = "stateless-catch", tasks/jaco_action_priors.h) sees one
// observation and keeps no state; Act is const, so worker threads share one instance. A free
// flight re-planned from any point of itself gives the same intercept, so the plan holds still
// while the box flies; the scripted catch's 20-step straight-line move becomes the intercept's
// joints as the PD target from the first step, and its clock (close a few steps after the
// planned intercept) becomes the box's place (close once it has passed the intercept).
//
// Phases (first that applies):
//   hold:     the box is within close_distance of the hand: the arm holds its joints, the
//             fingers close;
//   late:     the box has passed the intercept: the hand goes to the box, the fingers close;
//   intercept: the hand goes to where the box's free flight first falls through the intercept
//             height or comes within the intercept radius of the base, the fingers pointing
//             back up the flight path, open.
#include <Eigen/Core>

#include "physics/types.h"
#include "tasks/jaco_kinematics.h"

namespace sb::tasks {

// Defaults: a grid on 200-300 episodes of `bc --seed 1` and `--seed 7` (docs/tasks_jaco.md, "the
// stateless catch"). The scripted catch's 0.35 m intercept gave 0.56 here, without its
// straight-line move 0.83.
struct StatelessCatchConfig {
  double intercept_height = 0.45;  // m, box centre height where the hand meets it
  // m: or where the box comes this near the base horizontally, if that is first. Why: the
  // still throws of jaco-repetitive-catch fall more steeply near the base, where at 0.45 m the
  // arm met 0.74 of them (1.00 with this)
  double intercept_radius = 0.65;
  double gain_scale = 2.0;      // of the PD gains (as scripted)
  double joint_step = 10.0;     // rad (norm over the arm joints) of the target ahead: a
                                // bound that never binds (1 rad gave 0.57, 3 rad 0.83)
  double grip = 1.0;            // finger control once closing
  double close_distance = 0.1;  // m, box-hand distance that closes the fingers
};

class StatelessCatch {
 public:
  enum Phase { kIntercept, kLate, kHold };

  explicit StatelessCatch(const JacoKinematics& kinematics,
                          const StatelessCatchConfig& config = {});

  // The action (9 x 1) for this 49-d observation; keeps no state between calls. phase: where
  // the decision fell, if wanted.
  Eigen::VectorXd Act(const Eigen::VectorXd& obs, Phase* phase = nullptr) const;

 private:
  const JacoKinematics* kin_;
  StatelessCatchConfig c_;
  Eigen::VectorXd seed_q_;  // joints (9 x 1) at a nominal intercept: every IK's seed
};

}  // namespace sb::tasks
