// Internal to src/physics: the state behind Simulation (simulation.h), shared by simulation.cc
// (state, stepping, queries) and simulation_build.cc (the world, the robot and the scene bodies).
// It includes Bullet, so nothing outside src/physics includes it. Conventions: simulation.cc.
#pragma once

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "physics/joint_space_terms.h"
#include "physics/simulation.h"

static_assert(sizeof(btScalar) == 8,
              "skillbridge needs Bullet's double-precision build (-float64)");

namespace sb::physics {
namespace detail {

// --- conversions at the boundary, each naming its frames ---
inline btVector3 ToBt(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
inline Vec3 FromBt(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
inline btQuaternion ToBt(const Quat& q) { return {q.x(), q.y(), q.z(), q.w()}; }
inline Quat FromBt(const btQuaternion& q) { return Quat(q.w(), q.x(), q.y(), q.z()); }
inline btTransform ToBt(const Pose& X) { return btTransform(ToBt(X.q), ToBt(X.p)); }
inline Pose FromBt(const btTransform& X) {
  return {FromBt(X.getOrigin()), FromBt(X.getRotation()).normalized()};
}

// collision filter groups
constexpr int kGroupRobot = 1 << 6;
constexpr int kGroupStatic = 1 << 7;
constexpr int kGroupFree = 1 << 8;

struct DofInfo {
  int joint = -1;    // RobotModel joint index
  int bt_link = -1;  // Bullet link index
  double damping = 0.0;
  bool prismatic = false;
};

// A robot link as the simulation sees it.
struct RobotLink {
  int bt = -1;           // Bullet link index; -1 = the base, or folded
  int folded_into = -1;  // the parent link it is folded into (no Bullet link), or -1
  Pose X_IL;             // link frame in its COM frame
  BodyId body = -1;
};

// A free body: Bullet's rigid body and the state it was added with (what Reset() restores).
struct FreeBody {
  std::unique_ptr<btRigidBody> rb;
  FreeBodyState initial;
};

// The simulation's side of one body (robot link or scene object).
struct SceneBody {
  btCollisionObject* object = nullptr;  // nullptr for markers and collision-free links
  int free_index = -1;                  // index into Impl::free_bodies, or -1
  Pose static_pose;                     // kStaticBox, kMarker, kPlane
  Shape shape;                          // visual shape of scene objects
  Vec3 wrench_force = Vec3::Zero(), wrench_torque = Vec3::Zero();  // held until cleared
};

// The one divergence rule for every checked number (docs/physics.md, "Divergence"): non-finite,
// or at or beyond the limit. why "at": Bullet clamps joint speeds to exactly +-limit
// (setMaxCoordinateVelocity), so a clamped speed has diverged.
inline bool Diverged(double x, double limit) { return !std::isfinite(x) || std::abs(x) >= limit; }

// Bodies whose pose SimState carries in static_poses.
inline bool IsStaticPosed(BodyKind kind) {
  return kind == BodyKind::kStaticBox || kind == BodyKind::kMarker;
}

// why: btSimpleBroadphase has a fixed proxy array and, past it, returns a null proxy (a crash
// later, with asserts off); every collision object is checked against it when added.
constexpr int kBroadphaseCapacity = 256;

}  // namespace detail

struct Simulation::Impl {
  SimConfig config;
  // Bullet world, in construction order (destroyed in reverse).
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btBroadphaseInterface> broadphase;
  std::unique_ptr<JointSpaceConstraintSolver> solver;
  std::unique_ptr<JointSpaceDynamicsWorld> world;
  // Owned Bullet objects.
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::map<std::string, btCollisionShape*> hull_cache;
  std::unique_ptr<btMultiBody> multibody;
  std::unique_ptr<JointSpaceTerms> joint_terms;  // null when no dof has a joint-space term
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> link_colliders;
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
  std::vector<std::unique_ptr<btCollisionObject>> static_objects;
  std::vector<detail::FreeBody> free_bodies;

  // The robot.
  bool has_robot = false;
  RobotModel model;
  std::vector<detail::RobotLink> links;  // per RobotModel link
  std::vector<detail::DofInfo> dofs;
  Eigen::VectorXd qpos, qvel, qacc, qvel_before, ctrl, gear, ctrl_min, ctrl_max;
  std::vector<int> actuator_dof;  // per actuator: index into dofs

  // Scene bodies: bodies[i] (the public description) and body[i] (the simulation's side) are
  // appended together, only by NewBody.
  std::vector<BodyInfo> bodies;
  std::vector<detail::SceneBody> body;
  bool any_wrench = false;

  std::vector<Contact> contacts;
  std::array<WarningStat, kNumWarnings> warnings{};
  double time = 0.0;
  mutable bool kinematics_dirty = true;
  mutable btAlignedObjectArray<btQuaternion> scratch_q;
  mutable btAlignedObjectArray<btVector3> scratch_m;

  explicit Impl(const SimConfig& c);
  ~Impl();
  BodyId NewBody(const std::string& name, BodyKind kind, int link = -1);
  // Throws InputError, before anything is added, when `more` collision objects would exceed the
  // broadphase's capacity.
  void CheckBroadphaseRoom(int more, const std::string& what) const;
  btCollisionShape* MakeShape(const Shape& shape);
  // A compound of the link's collision shapes, placed in the COM frame I.
  btCollisionShape* MakeLinkShape(const LinkSpec& link, const Pose& X_IL_link);
  void ApplySurface(btCollisionObject* object, const Surface& surface);
  // A static body (the floor, a curb; `what` names it in the capacity error): a collision object
  // with its shape at X_WB in the static group, colliding with the robot and the free bodies,
  // owned by static_objects.
  BodyId AddStaticBody(const std::string& name, const std::string& what, BodyKind kind,
                       const Shape& shape, const Pose& X_WB, const Surface& surface);
  void EnsureKinematics() const;
  Pose ComPose(int link) const;
  // Robot state vectors from Bullet.
  void ReadRobotState();
  void WriteRobotState();
  // Drops every cached contact (warm-start impulses, manifolds), so what follows depends only on
  // the state; then recomputes contacts for the new state, as mj_forward would.
  void ResetContactCaches();
  void GatherContacts();

  // --- AddRobot's steps, in the order AddRobot calls them (the order fixes Bullet's object,
  // constraint and shape order, so it is part of the simulation's numbers) ---

  // Numbers the robot's links for Bullet. why: a massless, collision-free leaf on a fixed joint
  // (a named frame such as the walker's foot_frame) only adds cost to every O(links) pass of
  // Featherstone; its pose follows from its parent's, so it is folded and gets no Bullet link.
  // Returns the number of Bullet links.
  int NumberLinks();
  // The btMultiBody with one Bullet link per unfolded link, added to the world.
  void BuildMultibody(int num_bt_links, const Pose& X_WBase);
  // One DofInfo per moving joint, and Bullet's hard limit constraints when soft limits are off.
  void AddDofsAndHardLimits();
  // why: Bullet has no armature, implicit damping or soft limits; they act in joint space, as in
  // MuJoCo (joint_space_terms.h). Installed only when some dof has one.
  void AddJointSpaceTerms();
  // Gear, control range and dof of each actuator; zero controls.
  void AddActuators();
  // One body per link, and a collider for each link with collision shapes.
  void AddLinkBodies();
  // why: Bullet solves a multibody's joint limits within the island of one of its colliders and
  // silently skips them when it has none (and its unsplit-island path drops them for everyone),
  // so a robot without collision geometry gets an inert, never-colliding collider.
  void AddInertColliderIfNeeded(int num_bt_links);
  // Joints at their ref positions, at rest; kinematics and contacts for that state.
  void SetRobotAtRef();
};

}  // namespace sb::physics
