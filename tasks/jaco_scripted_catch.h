#pragma once
// A scripted catching controller for jaco-catch (tasks.md 7.2): from the first observation after
// the throw it predicts the box's free flight, picks the point where the box falls through
// `intercept_height`, and puts the hand there with its fingers pointing up the flight path, open;
// the fingers close once the box is near the hand (or the box is due). Inverse kinematics plus
// joint PD with gravity compensation (tasks/jaco_joint_pd.h). It reads only the 49-d observation
// of tasks.md 6, so it drives jaco-catch as a policy would. Used as a demonstration (the
// curriculum's starts, `skillbridge bc`) and by the tests; not part of any reward.
#include <Eigen/Core>

#include "tasks/jaco_kinematics.h"
#include "tasks/jaco_scripted.h"

namespace sb::tasks {

struct ScriptedCatchConfig {
  // why: lower intercepts leave the arm more time (the box falls through 0.35 m about 44 env
  // steps after the throw) and a more upward-facing palm; below 0.3 m the hand starts to meet
  // the box near the ground (docs/tasks_jaco.md: how the parameters were chosen).
  double intercept_height = 0.35;  // m, box centre height where the hand meets it
  double gain_scale = 2.0;         // of the PD gains: the hand must travel ~0.5 m in ~40 steps
  int travel_steps = 20;           // env steps of the straight-line move to the intercept
  double preshape = 0.0;           // rad, finger angle held while waiting (open)
  double grip = 1.0;               // finger control once closing
  double close_distance = 0.1;     // m, box-hand distance that starts the closing
  int close_after_steps = 2;       // env steps after the predicted intercept that close anyway
};

class ScriptedCatch : ScriptedJacoController<ScriptedCatchConfig, 49> {
 public:
  ScriptedCatch(const JacoKinematics& kinematics, const ScriptedCatchConfig& config = {});

  // Plans the catch from the observation after the throw (49-d: box position at 9..11 and
  // linear velocity at 25..27).
  void Reset(const Eigen::VectorXd& obs);
  // The action for this observation (49-d); advances the clock by one env step.
  Eigen::VectorXd Act(const Eigen::VectorXd& obs);
  // Env steps from Reset to the planned intercept.
  double intercept_step() const { return intercept_step_; }

 private:
  int steps_ = 0;
  bool closing_ = false;
  double intercept_step_ = 0.0;
  physics::Vec3 target_ = physics::Vec3::Zero();  // hand point at the intercept
  physics::Quat R_ = physics::Quat::Identity();   // hand rotation at the intercept
};

}  // namespace sb::tasks
