#pragma once
// A scripted tossing controller for jaco-toss (tasks.md 7.3), and the straight-line throw it
// shares with the scripted hit (tasks/jaco_scripted_hit.h). The toss grasps the ball from the
// side as the scripted pick grasps its cube, lifts it while turning the fingers up so that the
// ball rests on the palm, and throws it straight up, the fingers still closed: the hand
// accelerates to the launch speed for the apex until the ball's free flight promises the apex
// (or the ball is at release_height), then opens the fingers, brakes and backs away, and the
// ball flies on. Inverse kinematics plus joint PD with gravity compensation and rate feed-
// forward (tasks/jaco_joint_pd.h); it reads only the 39-d observation of tasks.md 6, so it
// drives jaco-toss as a policy would. The whole toss must fit the 200-step episode: the ball
// needs about 130 steps from the release to fall back through 0.7 m, so every phase is short
// (docs/tasks_jaco.md). Used as a demonstration (the curriculum's starts, `skillbridge bc`)
// and by the tests; not part of any reward.
#include <cmath>

#include <Eigen/Core>

#include "tasks/jaco_kinematics.h"
#include "tasks/jaco_scripted.h"

namespace sb::tasks {

// A throw of the hand point along a straight line: accelerate, then brake to rest once
// released. The commanded motion is a distance s along `dir` from `start` and its rate.
class ThrowMotion {
 public:
  ThrowMotion() = default;
  ThrowMotion(const physics::Vec3& start, const physics::Vec3& dir, const physics::Quat& R,
              double accel, double max_speed, double brake)
      : start_(start),
        dir_(dir.normalized()),
        R_(R),
        accel_(accel),
        max_speed_(max_speed),
        brake_(brake) {}

  // One env step of the command (released: braking).
  void Advance(double dt, bool released) {
    speed_ =
        released ? std::max(0.0, speed_ - brake_ * dt) : std::min(max_speed_, speed_ + accel_ * dt);
    s_ += speed_ * dt;
  }
  physics::Vec3 target() const { return start_ + s_ * dir_; }
  physics::Vec3 velocity() const { return speed_ * dir_; }
  const physics::Vec3& dir() const { return dir_; }
  const physics::Quat& rotation() const { return R_; }
  double speed() const { return speed_; }

 private:
  physics::Vec3 start_ = physics::Vec3::Zero(), dir_ = physics::Vec3::UnitZ();
  physics::Quat R_ = physics::Quat::Identity();
  double accel_ = 0.0, max_speed_ = 0.0, brake_ = 0.0;
  double s_ = 0.0, speed_ = 0.0;
};

// Joint targets and rates (9 x 1 each) that follow `m` this step, from the IK seed q_ik (updated).
void ThrowJointTargets(const JacoKinematics& kin, const ThrowMotion& m, double dt,
                       Eigen::VectorXd* q_ik, Eigen::VectorXd* q_des, Eigen::VectorXd* qd_des);

// Joints (9 x 1, fingers from q_now) that put the hand at the start of `m`, on a branch from
// which the IK follows the throw's line for `reach` m; tried from q_now and from fixed seeds.
// False if none does (errors above 5 mm).
bool ThrowStartJoints(const JacoKinematics& kin, const ThrowMotion& m, double reach,
                      const Eigen::VectorXd& q_now, Eigen::VectorXd* q_start);

struct ScriptedTossConfig {
  // the side grasp of the scripted pick (tasks/jaco_scripted_pick.h), for the 4 cm ball: the
  // hand point relative to the ball centre in the hand frame while grasping
  double grasp_dx = 0.0157, grasp_dy = -0.027, grasp_dz = 0.01;  // m
  double approach_dist = 0.10;        // m, pre-grasp back-off along the hand's +z axis
  double grip = 1.0;                  // finger control while holding
  double gain_scale = 2.0;            // of the PD gains
  int reach_steps = 16;               // env steps to the pre-grasp
  int insert_steps = 10;              // env steps from the pre-grasp to the grasp
  int close_steps = 5;                // env steps closing in place
  int lift_steps = 18;                // env steps lifting and turning the fingers up
  double throw_start = 0.3;           // m, hand point height where the throw starts
  double throw_pitch = M_PI;          // rad, the fingers' pitch while throwing (pi: pointing up)
  double apex = 2.0;                  // m, the required apex (jaco-toss max_height)
  double land_x = 0.4, land_y = 0.3;  // m, where the ball must come down
  double flight_time = 1.05;          // s, release to falling through 0.7 m, for the lateral aim
  double accel = 60.0;                // m/s^2 of the commanded hand
  double brake = 100.0;               // m/s^2 after the release
  double escape = 0.15;               // m, the hand's sideways retreat after the release
  double release_margin = 0.2;        // m: brakes once the ball's free flight reaches apex - this
  double release_height = 0.5;        // m: or once the ball is this high (out of the hand by 0.7 m)
  double speed_scale = 0.85;          // of the planned launch speed
  double lean_x = 0.95, lean_y = -0.1;  // m, the landing's measured offset from the aim
};

class ScriptedToss : ScriptedJacoController<ScriptedTossConfig, 39> {
 public:
  enum Phase { kReach, kInsert, kClose, kLift, kThrow, kRelease };
  ScriptedToss(const JacoKinematics& kinematics, const ScriptedTossConfig& config = {});

  // Plans the grasp of the ball seen in `obs` (39-d: ball position at 9..11).
  void Reset(const Eigen::VectorXd& obs);
  // The action for this observation (39-d); advances the clock by one env step.
  Eigen::VectorXd Act(const Eigen::VectorXd& obs);
  Phase phase() const { return clock_.phase(); }

 private:
  PhaseClock<Phase> clock_{kReach};
  int release_steps_ = 0;
  physics::Vec3 ball0_ = physics::Vec3::Zero();
  double yaw_ = 0.0;
  ThrowMotion throw_;
};

}  // namespace sb::tasks
