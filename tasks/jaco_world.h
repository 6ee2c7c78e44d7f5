#pragma once
// The Jaco world shared by the seven Jaco tasks (tasks.md sections 5 and 6): the arm from
// robots/jaco/jaco.urdf on a ground plane, one free object (the 0.06 m cube of jaco_pick.xml or
// the 0.04 m ball of jaco_toss/hit/serve.xml), and the scene's markers, target and wall. It
// exposes the state in MuJoCo's layout (nq 16, nv 15: nine joints, then the object's free
// joint), the observation of tasks.md 6 (with_rot 49-d or 39-d), the hand point, the control
// penalty, the reset noise, random steps and the Catch throw.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/rng.h"
#include "physics/simulation.h"
#include "tasks/jaco_kinematics.h"

namespace sb::tasks {

inline constexpr int kJacoNu = 9;                  // 6 arm + 3 finger motors
inline constexpr int kJacoNq = 16;                 // 9 joints + free joint (3 + 4)
inline constexpr int kJacoNv = 15;                 // 9 joints + free joint (3 + 3)
inline constexpr double kJacoDt = 0.008;           // s per env step (tasks.md 1.1)
inline constexpr double kJacoQvelClip = 30.0;      // |qvel| bound in the observation
inline constexpr double kCubeHalfSize = 0.03;      // m (jaco_pick.xml)
inline constexpr double kCubeMass = 0.216;         // kg, as compiled (tasks.md 5.4)
inline constexpr double kBallRadius = 0.04;        // m (jaco_toss/hit/serve.xml)
inline constexpr double kBallMass = 0.268083;      // kg, as compiled (tasks.md 5.4)
inline constexpr double kInHandDistance = 0.06;    // m, Pick/Catch in_hand
inline constexpr double kCatchThrowForce = 110.0;  // N (tasks.md 7.2)

// <repo>/robots/jaco/jaco.urdf; throws InputError if missing.
std::string JacoUrdfPath();

enum class JacoObject { kCube, kBall };

// What the scene holds besides the arm and the ground (tasks.md 5.1, 5.5).
struct JacoSceneSpec {
  JacoObject object = JacoObject::kCube;
  physics::Vec3 object_pos{0.5, 0.2, 1.03};  // m, the XML body position (qpos0)
  bool markers = false;                      // release_point and max_point (toss, serve)
  bool target_and_wall = false;              // hit, serve
  bool bouncy_ground = false;                // ground solref (0.02, 0.1): toss, hit, serve
};

// The four scene files of the Jaco tasks (tasks.md 5.1, 5.5).
enum class JacoXml {
  kPick,   // jaco_pick.xml: the cube (pick, catch, repetitive pick and catch)
  kToss,   // jaco_toss.xml: the ball on the table, markers
  kHit,    // jaco_hit.xml: the ball overhead, target and wall
  kServe,  // jaco_serve.xml: toss's ball and markers, hit's target and wall
};
JacoSceneSpec JacoScene(JacoXml xml);
// The scene file a Jaco task loads; InputError for a name that is not a Jaco task.
JacoXml JacoXmlOf(const std::string& task);

// Contact and substep settings that make the Bullet grasp hold (docs/tasks_jaco.md).
physics::SimConfig JacoSimConfig();

class JacoWorld {
 public:
  explicit JacoWorld(const JacoSceneSpec& scene);

  physics::Simulation& sim() { return sim_; }
  const physics::Simulation& sim() const { return sim_; }
  const physics::RobotModel& model() const { return model_; }
  const JacoKinematics& kinematics() const { return kinematics_; }
  const JacoSceneSpec& scene() const { return scene_; }
  int substeps() const { return substeps_; }  // per env step

  // --- state in MuJoCo's layout ---
  // Back to qpos0 (arm at 0, object at its XML position, identity), zero velocity and control.
  void ResetModel();
  Eigen::VectorXd qpos() const;  // (16 x 1): joints, object (x y z qw qx qy qz)
  Eigen::VectorXd qvel() const;  // (15 x 1): joint rates, object v_W, object w in its frame
  Eigen::VectorXd qacc() const;  // (15 x 1): over the last substep
  // Sets the full state; the object quaternion is normalised (MuJoCo normalises it on use).
  void SetState(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel);
  const Eigen::VectorXd& qpos0() const { return qpos0_; }

  // --- stepping ---
  // Holds ctrl (clamped) for one env step; false (and stops) on divergence.
  bool Simulate(const Eigen::VectorXd& ctrl);
  // The Catch throw (tasks.md 7.2): force 110 N toward base_point + (dx, dy, 1) on the object
  // for one env step of a random action (zero if rng is null), then cleared. False on
  // divergence.
  bool Throw(Rng* rng, double dx, double dy);

  // --- readouts ---
  physics::Vec3 HandPos() const;    // mean of the four hand_point_* frames (tasks.md 6)
  physics::Vec3 ObjectPos() const;  // the free body's centre
  physics::Vec3 BasePoint() const;  // the Catch throw's aim (jaco_link_base geom centre)
  physics::BodyId object() const { return object_; }
  physics::BodyId target() const { return target_; }
  physics::BodyId wall() const { return wall_; }
  physics::BodyId release_point() const { return release_point_; }
  physics::BodyId max_point() const { return max_point_; }
  // The observation of tasks.md 6: with_rot 49-d, else 39-d.
  void Observe(bool with_rot, Eigen::Ref<Eigen::VectorXd> out) const;
  // ctrl term of tasks.md 6: -1e-4 |a|^2 - 1e-8 mean|qvel| - 1e-8 mean|qacc| (15 dofs).
  double ControlPenalty(const Eigen::VectorXd& a, double ctrl_reward = 1e-4) const;

 private:
  JacoSceneSpec scene_;
  physics::RobotModel model_;
  JacoKinematics kinematics_;
  physics::Simulation sim_;
  physics::SimState initial_;
  Eigen::VectorXd qpos0_;
  int substeps_ = 4;
  std::vector<int> hand_point_links_;
  int base_point_link_ = -1;
  physics::BodyId object_ = -1, target_ = -1, wall_ = -1, release_point_ = -1, max_point_ = -1;
  physics::FreeBodyState object_before_;  // before the last substep, for qacc
};

}  // namespace sb::tasks
