#pragma once
// A scripted picking controller for the Jaco tasks: inverse kinematics for a hand pose plus joint
// PD with gravity compensation, in five phases (travel to a pre-grasp pose behind the cube,
// insert, close the fingers, lift to the reference's hold target, hold). It reads only the 49-d
// observation of tasks.md 6 and returns an action in [-1, 1]^9, so it drives jaco-pick exactly as a
// policy would. Used by the grasp tests and as a demonstration; not part of any reward.
#include <cmath>

#include <Eigen/Core>

#include "tasks/jaco_kinematics.h"
#include "tasks/jaco_scripted.h"

namespace sb::tasks {

struct ScriptedPickConfig {
  double grip = 0.5;      // finger control while closed (of [-1, 1])
  double preshape = 0.0;  // rad, finger angle held while approaching
  // why: the fingers reach 8-9 cm below the hand point at any closure, so a top-down grasp of a
  // cube resting on the ground holds it about 6 cm from the hand point, at the reference's
  // in-hand limit; the hand therefore comes from the side (pitch pi/2: fingers horizontal,
  // closing across the cube's y faces) and the cube ends 3-4 cm from the hand point
  double pitch = M_PI / 2;  // rad, 0 = fingers pointing down, pi/2 = pointing along +x
  // the hand point relative to the cube centre, in the hand frame, while grasping
  double grasp_dx = 0.0157;     // m (the cube centred between the finger bases)
  double grasp_dy = -0.027;     // m (the palm clears the ground)
  double grasp_dz = 0.02;       // m (the cube 3 mm in front of the palm)
  double approach_dist = 0.10;  // m, pre-grasp back-off along the hand's +z axis
  double safe_height = 0.25;    // m, minimum hand-point height while travelling
  double lift_height = 0.3;     // m, cube centre height to lift to (the Pick hold target)
  int travel_steps = 30;        // env steps of each leg of the travel to the pre-grasp
  int insert_steps = 25;        // env steps of the straight-line move from pre-grasp to grasp
  int close_steps = 20;         // env steps with the fingers closing in place
  int lift_steps = 50;          // env steps of the straight-line lift
  double gain_scale = 1.0;      // multiplies the per-joint PD gains (see .cc)
};

class ScriptedPick : ScriptedJacoController<ScriptedPickConfig, 49> {
 public:
  enum Phase { kTravel, kInsert, kClose, kLift, kHold };

  ScriptedPick(const JacoKinematics& kinematics, const ScriptedPickConfig& config = {});

  // Starts a pick of the cube seen in `obs` (49-d); the plan is fixed from this observation.
  void Reset(const Eigen::VectorXd& obs);
  // The action for this observation (49-d); advances the phase clock by one env step.
  Eigen::VectorXd Act(const Eigen::VectorXd& obs);
  Phase phase() const { return clock_.phase(); }

 private:
  PhaseClock<Phase> clock_{kTravel};
  Eigen::Vector3d cube0_ = Eigen::Vector3d::Zero();
  double yaw_ = 0.0;
};

}  // namespace sb::tasks
