#pragma once
// The Walker2d world shared by the eight Walker tasks (tasks.md sections 2 and 3): the robot
// from robots/walker2d/walker2d.urdf on a floor, the v2 scene's curbs and ceilings as static
// boxes, the v1 scene's targets as markers; the 26-number base observation (3.1), the per-step
// quantities (3.2), the common reset (3.3) and the random external wrench (1.7).
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/rng.h"
#include "physics/simulation.h"

namespace sb::tasks {

inline constexpr int kWalkerNq = 9;              // rootx rootz rooty + 6 joints (tasks.md 2.3)
inline constexpr int kWalkerNu = 6;              // motors, gear 100
inline constexpr int kWalkerBaseObs = 26;        // qpos[1:] 8, clip(qvel) 9, qacc 9
inline constexpr int kWalkerSubsteps = 4;        // frame skip
inline constexpr double kWalkerSubstep = 0.002;  // s
inline constexpr double kWalkerDt = kWalkerSubsteps * kWalkerSubstep;  // 0.008 s per env step
inline constexpr double kWalkerQvelClip = 10.0;  // |qvel| bound in the observation
inline constexpr double kTargetDeltaH = 1.1;     // m, torso-over-feet height the height term wants
inline constexpr double kNoObstacle0 = 5.1;      // obstacle observation when nothing is ahead
inline constexpr double kNoCurb1 = 5.2;
inline constexpr double kNoCeiling1 = 6.0;

// <repo>/robots/walker2d/walker2d.urdf, the repo being $SKILLBRIDGE_ROOT or the source tree
// (common/paths.h). Throws InputError if the file is missing.
std::string WalkerUrdfPath();

// The scene around the walker: v1 (targets) or v2 (curbs and ceilings), with box sizes.
struct WalkerSceneSpec {
  bool obstacles = false;                 // v2: five curbs, ceiling1, ceiling2, ceiling_long
  double floor_friction = 0.7;            // walker_v*.xml floor
  double curb_half_height = 0.2;          // m; curbs are 0.2 m thick, 4 m wide
  double ceiling_half_length = 1.5;       // m, ceiling1 and ceiling2 along x
  double ceiling_long_half_length = 6.0;  // m
};

// Robot readouts at one instant, from qpos and the link frames (read after stepping).
struct WalkerFrames {
  double x = 0.0;                                      // qpos[0], rootx (m)
  double height = 0.0;                                 // qpos[1], absolute torso height (m)
  double pitch = 0.0;                                  // qpos[2], rooty (rad)
  double ankle = 0.0;                                  // qpos[5], foot_joint (rad)
  double ankle_left = 0.0;                             // qpos[8]
  Eigen::Vector3d p_WTorso = Eigen::Vector3d::Zero();  // torso body origin
  Eigen::Vector3d p_WFoot = Eigen::Vector3d::Zero();   // foot body frame (tasks.md 2.2)
  Eigen::Vector3d p_WFootLeft = Eigen::Vector3d::Zero();

  double foot_x() const { return std::min(p_WFoot.x(), p_WFootLeft.x()); }
  // The rearmost of torso origin and both foot frames (_get_walker2d_pos).
  double x_agent() const { return std::min(p_WTorso.x(), foot_x()); }
  double delta_h() const { return p_WTorso.z() - std::max(p_WFoot.z(), p_WFootLeft.z()); }
};

// The per-step quantities of tasks.md 3.2.
struct WalkerMotion {
  double v = 0.0;         // (x_after - x_before) / dt (m/s)
  double height = 0.0;    // qpos[1] after (m)
  double nz = 0.0;        // cos(pitch) after
  double delta_h = 0.0;   // after (m)
  double foot_vel = 0.0;  // |d ankle| / dt + |d ankle_left| / dt (rad/s)
  double y_vel = 0.0;     // clip(d height / dt, -y_vel_limit, y_vel_limit) (m/s)
};
inline constexpr double kDefaultYVelLimit = 2.0;  // m/s
WalkerMotion ComputeMotion(const WalkerFrames& before, const WalkerFrames& after,
                           double y_vel_limit = kDefaultYVelLimit);

// vclip(u) = limit - |u - limit|: peaks at `limit` when u = limit, linear without a floor.
inline double VClip(double u, double limit) { return limit - std::abs(u - limit); }
// sum of squares of the raw (unclamped) action
inline double ActionSquaredNorm(const Eigen::VectorXd& a) { return a.squaredNorm(); }

class WalkerWorld {
 public:
  explicit WalkerWorld(const WalkerSceneSpec& scene);

  physics::Simulation& sim() { return sim_; }
  const physics::Simulation& sim() const { return sim_; }
  const WalkerSceneSpec& scene() const { return scene_; }

  // --- reset (tasks.md 1.3, 3.3) ---
  // Back to the state right after construction: qpos0, zero velocity and control, no wrenches,
  // time 0, obstacles behind the start (curbs x = -5, ceilings x = -10), targets at 0.
  void ResetModel();
  const Eigen::VectorXd& qpos0() const { return qpos0_; }
  // qpos = qpos0 + U(+-r)^9 and qvel = U(+-r)^9 (qpos draws first), then set.
  void AddResetNoise(Rng* rng, double r);
  void SetState(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel);

  // --- stepping ---
  // Holds `ctrl` for `substeps` substeps; false (and stops) as soon as a substep diverges.
  bool Simulate(const Eigen::VectorXd& ctrl, int substeps = kWalkerSubsteps);
  // tasks.md 1.7: with body index uniform over world + 7 robot bodies (world does nothing), a
  // wrench with each of its 6 components uniform in [-magnitude, magnitude], held until cleared.
  void ApplyRandomWrench(Rng* rng, double magnitude);
  // With probability p (one draw), ApplyRandomWrench.
  void MaybeApplyRandomWrench(Rng* rng, double probability, double magnitude);
  void ClearWrenches();

  // --- readouts ---
  WalkerFrames Frames() const;
  // qpos[1:9], clip(qvel, -10, 10), qacc into out (26 x 1).
  void BaseObservation(Eigen::Ref<Eigen::VectorXd> out) const;

  // --- scene objects (v2 only for curbs and ceilings) ---
  static constexpr int kNumCurbs = 5;
  physics::BodyId curb(int i) const { return curbs_.at(i); }        // i = 0..4 (curb1..curb5)
  physics::BodyId ceiling(int i) const { return ceilings_.at(i); }  // i = 0, 1 (ceiling1, 2)
  physics::BodyId ceiling_long() const { return ceiling_long_; }
  physics::BodyId target_forward() const { return target_forward_; }
  physics::BodyId target_backward() const { return target_backward_; }
  const std::vector<physics::BodyId>& curbs() const { return curbs_; }
  // ceiling1, ceiling2, ceiling_long
  const std::vector<physics::BodyId>& all_ceilings() const { return all_ceilings_; }
  // Moves a static box or marker so its centre is at (x, 0, z).
  void Place(physics::BodyId body, double x, double z);
  // True if any active contact involves one of `bodies` (MuJoCo's collision_detection by name).
  bool TouchesAny(const std::vector<physics::BodyId>& bodies) const;
  // Every robot body a random wrench can land on: world (-1) then the 7 robot bodies.
  const std::array<physics::BodyId, 8>& wrench_bodies() const { return wrench_bodies_; }

 private:
  WalkerSceneSpec scene_;
  physics::Simulation sim_;
  physics::SimState initial_;
  Eigen::VectorXd qpos0_;
  int torso_link_ = -1, foot_frame_link_ = -1, foot_left_frame_link_ = -1;
  std::array<physics::BodyId, 8> wrench_bodies_{};
  std::vector<physics::BodyId> curbs_, ceilings_, all_ceilings_;
  physics::BodyId ceiling_long_ = -1, target_forward_ = -1, target_backward_ = -1;
};

}  // namespace sb::tasks
