#pragma once
// Simulation: one robot (from a RobotModel) and its scene, stepped by Bullet's Featherstone
// btMultiBody at a fixed substep. The only public face of Bullet in skillbridge; the
// implementation (simulation.cc, simulation_build.cc and their simulation_impl.h) is the only
// place that includes Bullet headers.
//
// State vectors follow MuJoCo's layout: qpos (nq x 1) and qvel (nv x 1) hold the moving joints
// in RobotModel::dof_joints order (for a floating base, a 7-vector pose (x y z qw qx qy qz)
// and a 6-vector (v_W, w_W) come first). Everything is in the world frame W unless named.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "physics/robot_model.h"
#include "physics/types.h"

namespace sb::physics {

struct SimConfig {
  double substep = 0.002;         // s, one Bullet internal step
  Vec3 gravity{0.0, 0.0, -9.81};  // m/s^2
  // Sequential-impulse iterations per substep (Bullet's default, 10), an upper bound; see
  // solver_residual_threshold. The Jaco tasks use 20 for grasping.
  int solver_iterations = 10;
  // The solver stops early once its least-squares residual falls below this (0: never).
  double solver_residual_threshold = 1e-6;
  // Bullet contact constraint mixing (see docs/physics.md).
  double contact_erp = 0.2;
  double friction_erp = 0.2;
  double linear_slop = 0.0;
  double collision_margin = 0.001;  // m, for boxes, cylinders and hulls
  bool friction_anchors = true;     // Bullet's per-contact anchor for static friction
  // Warm start of multibody contact rows from the previous substep's impulses, as a fraction
  // (Bullet's SOLVER_USE_ARTICULATED_WARMSTARTING; 0 = off). Friction rows are never warm started.
  double articulated_warmstart = 0.0;
  // true: Bullet's implicit friction cone for the two tangent rows of a multibody contact;
  // false: a friction box (SOLVER_DISABLE_IMPLICIT_CONE_FRICTION), MuJoCo's pyramid-like limit.
  bool cone_friction = true;
  double global_cfm = 0.0;  // Bullet's m_globalCfm: regularises every constraint row
  // Sort the broadphase pairs before every narrow phase (m_deterministicOverlappingPairs). why:
  // removing and re-adding pairs on a restore reorders Bullet's pair array, so with several
  // resting contacts (the Jaco's object on the ground) the solver order, and the result, would
  // depend on the history of resets.
  bool deterministic_pairs = false;
  // Contacts within this distance count as touching. why: Bullet's solver leaves resting
  // contacts at about +-1e-9 m, so a strict "penetrating" test flickers (docs/physics.md).
  double contact_report_distance = 1e-4;  // m
  // A qpos, qvel or free-body position/velocity component whose magnitude reaches this (>=), or
  // is non-finite, counts as divergence; joint speeds are also clamped to it (docs/physics.md).
  double divergence_limit = 1e5;
  // MuJoCo's Euler integrator treats joint damping implicitly: the step solves with
  // M + armature + h * damping on the joint-space diagonal. false: explicit, as MuJoCo's RK4
  // (the walker's reference). The damping torque -b qdot is applied either way (docs/physics.md).
  bool implicit_damping = false;
  // MuJoCo's soft joint limits (solref 0.02 1, solimp 0.9 0.95 0.001: its defaults, and the
  // reference scenes'), which a joint can pass under load; false: Bullet's hard limit
  // constraints (docs/physics.md).
  bool soft_limits = true;
};

// Bodies of a simulation: robot links and scene objects share one index space.
using BodyId = int;
enum class BodyKind { kRobotLink, kPlane, kStaticBox, kFreeBody, kMarker };

struct BodyInfo {
  std::string name;
  BodyKind kind = BodyKind::kStaticBox;
  int link = -1;  // robot link index for kRobotLink
};

struct FreeBodySpec {
  Shape shape;        // kBox or kSphere, centred on the body frame
  double mass = 1.0;  // kg; inertia follows from the shape (uniform density)
  Surface surface;
  Eigen::Vector4d rgba{0.8, 0.3, 0.2, 1.0};
};

struct FreeBodyState {
  Pose X_WB;
  Vec3 v_WB = Vec3::Zero();  // linear velocity of the COM (m/s)
  Vec3 w_WB = Vec3::Zero();  // angular velocity (rad/s)
};

struct Contact {
  BodyId body_a = -1, body_b = -1;
  Vec3 p_W = Vec3::Zero();      // point on body b's surface
  Vec3 n_W = Vec3::Zero();      // normal from b towards a
  double depth = 0.0;           // m, negative when penetrating
  double normal_impulse = 0.0;  // N*s over the last substep
};

enum WarningKind { kWarnBadQpos = 0, kWarnBadQvel, kWarnBadFreeBody, kNumWarnings };
struct WarningStat {
  int count = 0;
  int last_index = -1;  // dof (or free body) index of the last occurrence
};

// Everything needed to put a simulation back exactly: restoring a saved state and stepping gives
// the same numbers as a fresh simulation set to that state (contact caches are cleared on both).
struct SimState {
  Eigen::VectorXd qpos, qvel, qacc, ctrl;
  std::vector<FreeBodyState> free_bodies;
  std::vector<Pose> static_poses;  // one per kStaticBox/kMarker body, in body order
  double time = 0.0;
};

// Not thread-safe, not even for const calls: the pose queries (LinkPose, BodyPose,
// LinkComPosition, CenterOfMass, CollectVisuals) refresh a lazily computed kinematics cache in
// place. One simulation per thread; share none without a lock.
//
// Size contract: every state vector handed in (SetRobotState, SetControl, RestoreState) must have
// exactly this simulation's size; a mismatch throws LogicError (SB_CHECK) and changes nothing.
// A scene holds at most 256 collision objects (the broadphase's fixed capacity); an Add* call
// past it throws InputError before adding anything.
class Simulation {
 public:
  explicit Simulation(const SimConfig& config = {});
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // --- building the scene (before or between episodes) ---
  // Adds the robot; only one per simulation. Its joints start at their `ref` positions.
  void AddRobot(const RobotModel& model, const Pose& X_WBase = {});
  BodyId AddPlane(const std::string& name, const Surface& surface,
                  const Eigen::Vector4d& rgba = {0.9, 0.9, 0.9, 1.0});
  BodyId AddStaticBox(const std::string& name, const Vec3& half_extents, const Pose& X_WB,
                      const Surface& surface, const Eigen::Vector4d& rgba = {0.6, 0.5, 0.4, 1.0});
  BodyId AddFreeBody(const std::string& name, const FreeBodySpec& spec, const Pose& X_WB);
  // A visual-only body: never collides, never moves unless told (targets, markers).
  BodyId AddMarker(const std::string& name, const Shape& shape, const Pose& X_WB);
  // Moves a static box or marker (a model edit in MuJoCo's terms; survives Reset()).
  void SetStaticPose(BodyId body, const Pose& X_WB);

  // --- sizes and names ---
  const SimConfig& config() const;
  const RobotModel& robot() const;  // throws LogicError if no robot
  int nq() const;
  int nv() const;
  int nu() const;
  const std::vector<BodyInfo>& bodies() const;
  BodyId FindBody(const std::string& name) const;  // -1 if absent
  BodyId LinkBody(int link) const;

  // --- robot state and controls ---
  const Eigen::VectorXd& qpos() const;  // (nq x 1) rad | m
  const Eigen::VectorXd& qvel() const;  // (nv x 1) rad/s | m/s
  const Eigen::VectorXd& qacc()
      const;  // (nv x 1) (qvel_after - qvel_before) / substep, last substep
  const Eigen::VectorXd& ctrl() const;  // (nu x 1) as clamped to the control range
  // Sets the robot's joint state and recomputes kinematics; qacc becomes zero. Throws LogicError
  // on a wrong size.
  void SetRobotState(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel);
  // Sets the controls held for the following substeps; each is clamped to its ctrl range
  // (MuJoCo's ctrllimited). Throws LogicError on a wrong size; NaN is the caller's to reject.
  void SetControl(const Eigen::VectorXd& ctrl);
  // A wrench on a robot link or free body, applied at its centre of mass in W, held for every
  // substep until ClearExternalWrenches() (MuJoCo's xfrc_applied).
  void SetExternalWrench(BodyId body, const Vec3& force_W, const Vec3& torque_W);
  void ClearExternalWrenches();

  // --- free bodies ---
  FreeBodyState GetFreeBodyState(BodyId body) const;
  void SetFreeBodyState(BodyId body, const FreeBodyState& state);

  // --- stepping ---
  // Advances one substep. Returns false if the state diverged (non-finite or at/beyond
  // divergence_limit); the warning is counted and the state is left as Bullet produced it.
  bool Substep();
  double time() const;
  const std::array<WarningStat, kNumWarnings>& warnings() const;
  void ClearWarnings();

  // --- queries (valid after construction, Set* calls and every Substep) ---
  // The pose queries are const but fill the kinematics cache: see the class comment on threads.
  Pose LinkPose(int link) const;         // X_WL: link frame L in W
  Pose BodyPose(BodyId body) const;      // X_WB: link frame, or scene object frame
  Vec3 LinkComPosition(int link) const;  // p_WLcm
  Vec3 CenterOfMass() const;             // robot's total COM, p_WCm
  double RobotMass() const;
  const std::vector<Contact>& contacts() const;  // active contacts after the last substep
  bool InContact(BodyId a, BodyId b) const;
  bool InContactWithAny(BodyId a) const;

  // --- reset ---
  // MuJoCo's mj_resetData: joints at their ref positions with zero velocity, zero controls and
  // wrenches, free bodies back at the poses they were added with, time 0, warnings cleared.
  // Static boxes and markers keep their current poses (model edits survive, as in MuJoCo).
  void Reset();

  // --- whole-state snapshots ---
  SimState SaveState() const;
  // Puts back a state from SaveState() of this simulation (or of one built the same way). The
  // whole state is validated first: qpos, qvel, qacc and ctrl must have this simulation's sizes
  // and free_bodies/static_poses one entry per free body/static box or marker; otherwise it
  // throws LogicError and the simulation is left exactly as it was.
  void RestoreState(const SimState& state);

  // --- for the renderer (read only) ---
  void CollectVisuals(std::vector<VisualInstance>* out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sb::physics
