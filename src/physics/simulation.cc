// The Bullet side of the physics layer. Conventions (docs/physics.md):
// - Bullet's multibody link frame is the link's centre-of-mass frame I (principal axes); the URDF
//   link frame L is recovered as X_WL = X_WI * X_IL.
// - One Substep() is one stepSimulation(dt, 0) call: exactly one internal step, never the
//   accumulator branch. Torques (actuator, damping) are re-applied before every call because
//   Bullet clears applied forces after each step.
// - Friction and restitution combine by MuJoCo's max rule, set in a dispatcher near callback
//   (Bullet multiplies them by default).
#include "physics/simulation.h"

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "common/error.h"
#include "physics/joint_space_terms.h"
#include "physics/mesh_loader.h"

static_assert(sizeof(btScalar) == 8,
              "skillbridge needs Bullet's double-precision build (-float64)");

namespace sb::physics {
namespace {

// --- conversions at the boundary, each naming its frames ---
btVector3 ToBt(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 FromBt(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btQuaternion ToBt(const Quat& q) { return {q.x(), q.y(), q.z(), q.w()}; }
Quat FromBt(const btQuaternion& q) { return Quat(q.w(), q.x(), q.y(), q.z()); }
btTransform ToBt(const Pose& X) { return btTransform(ToBt(X.q), ToBt(X.p)); }
Pose FromBt(const btTransform& X) {
  return {FromBt(X.getOrigin()), FromBt(X.getRotation()).normalized()};
}

// collision filter groups
constexpr int kGroupRobot = 1 << 6;
constexpr int kGroupStatic = 1 << 7;
constexpr int kGroupFree = 1 << 8;

// MuJoCo combines friction by taking the larger coefficient of the two geoms; Bullet multiplies.
// The near callback runs Bullet's narrow phase and then rewrites the combined coefficients.
void MaxRuleNearCallback(btBroadphasePair& pair, btCollisionDispatcher& dispatcher,
                         const btDispatcherInfo& info) {
  btCollisionDispatcher::defaultNearCallback(pair, dispatcher, info);
  if (pair.m_algorithm == nullptr) return;
  btManifoldArray manifolds;
  pair.m_algorithm->getAllContactManifolds(manifolds);
  for (int m = 0; m < manifolds.size(); ++m) {
    btPersistentManifold* manifold = manifolds[m];
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    const double friction = std::max(a->getFriction(), b->getFriction());
    const double rolling = std::max(a->getRollingFriction(), b->getRollingFriction());
    const double spinning = std::max(a->getSpinningFriction(), b->getSpinningFriction());
    const double restitution = std::max(a->getRestitution(), b->getRestitution());
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      btManifoldPoint& point = manifold->getContactPoint(p);
      point.m_combinedFriction = friction;
      point.m_combinedRollingFriction = rolling;
      point.m_combinedSpinningFriction = spinning;
      point.m_combinedRestitution = restitution;
    }
  }
}

// Puts a rigid body in a state, leaving no trace of its previous one.
void WriteFreeBody(const FreeBodyState& state, btRigidBody* rb) {
  rb->setWorldTransform(ToBt(state.X_WB));
  rb->setInterpolationWorldTransform(ToBt(state.X_WB));
  rb->setLinearVelocity(ToBt(state.v_WB));
  rb->setAngularVelocity(ToBt(state.w_WB));
  rb->setInterpolationLinearVelocity(ToBt(state.v_WB));
  rb->setInterpolationAngularVelocity(ToBt(state.w_WB));
  rb->clearForces();
  // why: the world inverse inertia is otherwise left at the previous orientation until the
  // next integration, so the first substep after a set would depend on history
  rb->updateInertiaTensor();
}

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
bool Diverged(double x, double limit) { return !std::isfinite(x) || std::abs(x) >= limit; }

// Bodies whose pose SimState carries in static_poses.
bool IsStaticPosed(BodyKind kind) {
  return kind == BodyKind::kStaticBox || kind == BodyKind::kMarker;
}

// why: btSimpleBroadphase has a fixed proxy array and, past it, returns a null proxy (a crash
// later, with asserts off); every collision object is checked against it when added.
constexpr int kBroadphaseCapacity = 256;

}  // namespace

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
  std::vector<FreeBody> free_bodies;

  // The robot.
  bool has_robot = false;
  RobotModel model;
  std::vector<RobotLink> links;  // per RobotModel link
  std::vector<DofInfo> dofs;
  Eigen::VectorXd qpos, qvel, qacc, qvel_before, ctrl, gear, ctrl_min, ctrl_max;
  std::vector<int> actuator_dof;  // per actuator: index into dofs

  // Scene bodies: bodies[i] (the public description) and body[i] (the simulation's side) are
  // appended together, only by NewBody.
  std::vector<BodyInfo> bodies;
  std::vector<SceneBody> body;
  bool any_wrench = false;

  std::vector<Contact> contacts;
  std::array<WarningStat, kNumWarnings> warnings{};
  double time = 0.0;
  mutable bool kinematics_dirty = true;
  mutable btAlignedObjectArray<btQuaternion> scratch_q;
  mutable btAlignedObjectArray<btVector3> scratch_m;

  explicit Impl(const SimConfig& c) : config(c) {
    SB_CHECK(config.substep > 0, "substep must be positive, got " << config.substep);
    collision_config = std::make_unique<btDefaultCollisionConfiguration>();
    dispatcher = std::make_unique<btCollisionDispatcher>(collision_config.get());
    dispatcher->setNearCallback(MaxRuleNearCallback);
    // why: the simple broadphase keeps proxies in insertion order, so pair order (and with it
    // the solver's order) depends only on the scene, never on history (docs/physics.md).
    broadphase = std::make_unique<btSimpleBroadphase>(kBroadphaseCapacity);
    solver = std::make_unique<JointSpaceConstraintSolver>();
    world = std::make_unique<JointSpaceDynamicsWorld>(dispatcher.get(), broadphase.get(),
                                                      solver.get(), collision_config.get());
    world->setGravity(ToBt(config.gravity));
    btContactSolverInfo& info = world->getSolverInfo();
    info.m_numIterations = config.solver_iterations;
    info.m_leastSquaresResidualThreshold = config.solver_residual_threshold;
    info.m_erp2 = config.contact_erp;
    info.m_frictionERP = config.friction_erp;
    info.m_linearSlop = config.linear_slop;
    info.m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
    // why: by default a multibody contact gets one friction direction (along the sliding
    // velocity), so a grasped object slips sideways; MuJoCo's pyramid has both tangents.
    info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
    if (!config.cone_friction) info.m_solverMode |= SOLVER_DISABLE_IMPLICIT_CONE_FRICTION;
    if (config.articulated_warmstart > 0) {
      info.m_solverMode |= SOLVER_USE_ARTICULATED_WARMSTARTING;
      info.m_articulatedWarmstartingFactor = config.articulated_warmstart;
    }
    info.m_globalCfm = config.global_cfm;
    world->getDispatchInfo().m_deterministicOverlappingPairs = config.deterministic_pairs;
  }

  ~Impl() {
    if (!world) return;
    for (auto& c : limits) world->removeMultiBodyConstraint(c.get());
    for (auto& b : free_bodies) world->removeRigidBody(b.rb.get());
    for (auto& o : static_objects) world->removeCollisionObject(o.get());
    for (auto& c : link_colliders) world->removeCollisionObject(c.get());
    if (multibody) world->removeMultiBody(multibody.get());
    limits.clear();
    free_bodies.clear();
    static_objects.clear();
    link_colliders.clear();
    multibody.reset();
    world.reset();
  }

  BodyId NewBody(const std::string& name, BodyKind kind, int link = -1) {
    for (const auto& b : bodies)
      if (b.name == name) throw LogicError("simulation: duplicate body name '" + name + "'");
    bodies.push_back({name, kind, link});
    body.emplace_back();
    return static_cast<BodyId>(bodies.size() - 1);
  }

  // Throws InputError, before anything is added, when `more` collision objects would exceed the
  // broadphase's capacity.
  void CheckBroadphaseRoom(int more, const std::string& what) const {
    const int total = world->getNumCollisionObjects() + more;
    if (total > kBroadphaseCapacity)
      throw InputError("simulation: " + what + ": the scene would have " + std::to_string(total) +
                       " collision objects, more than the broadphase's fixed capacity of " +
                       std::to_string(kBroadphaseCapacity));
  }

  btCollisionShape* MakeShape(const Shape& shape) {
    std::unique_ptr<btCollisionShape> made;
    switch (shape.type) {
      case ShapeType::kBox:
        made = std::make_unique<btBoxShape>(ToBt(shape.size));
        break;
      case ShapeType::kSphere:
        made = std::make_unique<btSphereShape>(shape.size.x());
        break;
      case ShapeType::kCylinder:
        made = std::make_unique<btCylinderShapeZ>(
            btVector3(shape.size.x(), shape.size.x(), shape.size.y()));
        break;
      case ShapeType::kCapsule:
        made = std::make_unique<btCapsuleShapeZ>(shape.size.x(), 2.0 * shape.size.y());
        break;
      case ShapeType::kPlane:
        made = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0);
        break;
      case ShapeType::kMesh: {
        const std::string key = shape.mesh_path + "|" + std::to_string(shape.mesh_scale.x()) + "," +
                                std::to_string(shape.mesh_scale.y()) + "," +
                                std::to_string(shape.mesh_scale.z());
        if (auto it = hull_cache.find(key); it != hull_cache.end()) return it->second;
        auto hull = std::make_unique<btConvexHullShape>();
        for (const Vec3& v : LoadMeshVertices(shape.mesh_path, shape.mesh_scale, "collision mesh"))
          hull->addPoint(ToBt(v), false);
        hull->recalcLocalAabb();
        hull->optimizeConvexHull();
        made = std::move(hull);
        made->setMargin(config.collision_margin);
        hull_cache[key] = made.get();
        break;
      }
    }
    if (shape.type == ShapeType::kBox || shape.type == ShapeType::kCylinder)
      made->setMargin(config.collision_margin);
    shapes.push_back(std::move(made));
    return shapes.back().get();
  }

  // A compound of the link's collision shapes, placed in the COM frame I.
  btCollisionShape* MakeLinkShape(const LinkSpec& link, const Pose& X_IL_link) {
    auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false);
    for (const Shape& s : link.collisions)
      compound->addChildShape(ToBt(X_IL_link * s.X_BS), MakeShape(s));
    shapes.push_back(std::move(compound));
    return shapes.back().get();
  }

  void ApplySurface(btCollisionObject* object, const Surface& surface) {
    object->setFriction(surface.friction);
    object->setRollingFriction(surface.rolling_friction);
    object->setSpinningFriction(surface.spinning_friction);
    object->setRestitution(surface.restitution);
    if (surface.contact_stiffness > 0)
      object->setContactStiffnessAndDamping(surface.contact_stiffness, surface.contact_damping);
    if (surface.friction_anchor && config.friction_anchors)
      object->setCollisionFlags(object->getCollisionFlags() |
                                btCollisionObject::CF_HAS_FRICTION_ANCHOR);
  }

  // A static body (the floor, a curb; `what` names it in the capacity error): a collision object
  // with its shape at X_WB in the static group, colliding with the robot and the free bodies,
  // owned by static_objects.
  BodyId AddStaticBody(const std::string& name, const std::string& what, BodyKind kind,
                       const Shape& shape, const Pose& X_WB, const Surface& surface) {
    CheckBroadphaseRoom(1, what);
    const BodyId id = NewBody(name, kind);
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(MakeShape(shape));
    object->setCollisionFlags(btCollisionObject::CF_STATIC_OBJECT);
    object->setWorldTransform(ToBt(X_WB));
    ApplySurface(object.get(), surface);
    object->setUserIndex(id);
    world->addCollisionObject(object.get(), kGroupStatic, kGroupRobot | kGroupFree);
    body[id].object = object.get();
    body[id].shape = shape;
    body[id].static_pose = X_WB;
    static_objects.push_back(std::move(object));
    return id;
  }

  void EnsureKinematics() const {
    if (!kinematics_dirty || !multibody) return;
    multibody->forwardKinematics(scratch_q, scratch_m);
    kinematics_dirty = false;
  }

  Pose ComPose(int link) const {
    if (links[link].folded_into >= 0) {
      const int parent = links[link].folded_into;
      return ComPose(parent) * links[parent].X_IL *
             model.joints[model.links[link].parent_joint].X_PJ * model.links[link].X_LI;
    }
    EnsureKinematics();
    const int bt = links[link].bt;
    if (bt < 0) return FromBt(multibody->getBaseWorldTransform());
    return FromBt(multibody->getLink(bt).m_cachedWorldTransform);
  }

  // Robot state vectors from Bullet.
  void ReadRobotState() {
    for (size_t i = 0; i < dofs.size(); ++i) {
      qpos[i] = multibody->getJointPos(dofs[i].bt_link);
      qvel[i] = multibody->getJointVel(dofs[i].bt_link);
    }
  }

  void WriteRobotState() {
    for (size_t i = 0; i < dofs.size(); ++i) {
      multibody->setJointPos(dofs[i].bt_link, qpos[i]);
      multibody->setJointVel(dofs[i].bt_link, qvel[i]);
    }
    multibody->clearForcesAndTorques();
    multibody->forwardKinematics(scratch_q, scratch_m);
    multibody->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
    kinematics_dirty = false;
  }

  // Drops every cached contact (warm-start impulses, manifolds), so what follows depends only on
  // the state; then recomputes contacts for the new state, as mj_forward would.
  void ResetContactCaches() {
    btOverlappingPairCache* pairs = world->getBroadphase()->getOverlappingPairCache();
    btCollisionObjectArray& objects = world->getCollisionObjectArray();
    for (int i = 0; i < objects.size(); ++i) {
      world->updateSingleAabb(objects[i]);
      pairs->cleanProxyFromPairs(objects[i]->getBroadphaseHandle(), dispatcher.get());
      pairs->removeOverlappingPairsContainingProxy(objects[i]->getBroadphaseHandle(),
                                                   dispatcher.get());
    }
    world->performDiscreteCollisionDetection();
    GatherContacts();
  }

  void GatherContacts() {
    contacts.clear();
    const int n = dispatcher->getNumManifolds();
    for (int m = 0; m < n; ++m) {
      const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        const btManifoldPoint& point = manifold->getContactPoint(p);
        if (point.getDistance() > config.contact_report_distance) continue;
        Contact c;
        c.body_a = manifold->getBody0()->getUserIndex();
        c.body_b = manifold->getBody1()->getUserIndex();
        c.p_W = FromBt(point.m_positionWorldOnB);
        c.n_W = FromBt(point.m_normalWorldOnB);
        c.depth = point.getDistance();
        c.normal_impulse = point.getAppliedImpulse();
        contacts.push_back(c);
      }
    }
  }

  // --- AddRobot's steps, in the order AddRobot calls them (the order fixes Bullet's object,
  // constraint and shape order, so it is part of the simulation's numbers) ---

  // Numbers the robot's links for Bullet. why: a massless, collision-free leaf on a fixed joint
  // (a named frame such as the walker's foot_frame) only adds cost to every O(links) pass of
  // Featherstone; its pose follows from its parent's, so it is folded and gets no Bullet link.
  // Returns the number of Bullet links.
  int NumberLinks() {
    const int num_links = static_cast<int>(model.links.size());
    links.assign(num_links, RobotLink{});
    for (int i = 1; i < num_links; ++i) {
      const LinkSpec& link = model.links[i];
      const JointSpec& joint = model.joints[link.parent_joint];
      bool leaf = true;
      for (const JointSpec& j : model.joints) leaf = leaf && j.parent_link != i;
      if (leaf && joint.type == JointType::kFixed && link.mass == 0.0 && link.collisions.empty())
        links[i].folded_into = joint.parent_link;
    }
    int num_bt_links = 0;
    for (int i = 1; i < num_links; ++i)
      if (links[i].folded_into < 0) links[i].bt = num_bt_links++;  // topological order is kept
    for (int i = 0; i < num_links; ++i) links[i].X_IL = model.links[i].X_LI.Inverse();
    return num_bt_links;
  }

  // The btMultiBody with one Bullet link per unfolded link, added to the world.
  void BuildMultibody(int num_bt_links, const Pose& X_WBase) {
    const LinkSpec& root = model.links[0];
    const double base_mass = model.fixed_base ? 0.0 : root.mass;
    multibody = std::make_unique<btMultiBody>(num_bt_links, base_mass, ToBt(root.inertia_diag),
                                              model.fixed_base, /*canSleep=*/false);
    multibody->setBaseWorldTransform(ToBt(X_WBase * root.X_LI));
    for (size_t i = 1; i < model.links.size(); ++i) {
      if (links[i].folded_into >= 0) continue;
      const LinkSpec& link = model.links[i];
      const JointSpec& joint = model.joints[link.parent_joint];
      const LinkSpec& parent = model.links[joint.parent_link];
      // X_{Ip J}: the joint frame in the parent's COM frame; the child frame C equals J at q = 0.
      const Pose X_IpJ = parent.X_LI.Inverse() * joint.X_PJ;
      const Pose X_IcC = link.X_LI.Inverse();
      const btQuaternion rot_parent_to_this = ToBt(X_IcC.q) * ToBt(X_IpJ.q).inverse();
      const btVector3 axis_Ic = ToBt(X_IcC.q * joint.axis_J);
      const btVector3 pivot_in_parent = ToBt(X_IpJ.p);
      const btVector3 pivot_to_com = ToBt(link.X_LI.q.conjugate() * link.X_LI.p);
      const btVector3 inertia = ToBt(link.inertia_diag);
      const int bt = links[i].bt;
      const int bt_parent = links[joint.parent_link].bt;
      switch (joint.type) {
        case JointType::kFixed:
          multibody->setupFixed(bt, link.mass, inertia, bt_parent, rot_parent_to_this,
                                pivot_in_parent, pivot_to_com);
          break;
        case JointType::kPrismatic:
          multibody->setupPrismatic(bt, link.mass, inertia, bt_parent, rot_parent_to_this, axis_Ic,
                                    pivot_in_parent, pivot_to_com,
                                    /*disableParentCollision=*/true);
          break;
        case JointType::kRevolute:
        case JointType::kContinuous:
          multibody->setupRevolute(bt, link.mass, inertia, bt_parent, rot_parent_to_this, axis_Ic,
                                   pivot_in_parent, pivot_to_com,
                                   /*disableParentCollision=*/true);
          break;
      }
    }
    multibody->finalizeMultiDof();
    // why: Bullet's defaults damp every body (0.04) and clamp joint speeds at 100; MuJoCo does
    // neither, and the reference's damping is applied per joint in Substep().
    multibody->setLinearDamping(0.0);
    multibody->setAngularDamping(0.0);
    multibody->setMaxCoordinateVelocity(config.divergence_limit);
    multibody->setMaxAppliedImpulse(1e9);
    multibody->setHasSelfCollision(model.self_collision);
    multibody->setUseGyroTerm(true);
    world->addMultiBody(multibody.get());
  }

  // One DofInfo per moving joint, and Bullet's hard limit constraints when soft limits are off.
  void AddDofsAndHardLimits() {
    dofs.clear();
    for (int j : model.dof_joints) {
      const JointSpec& joint = model.joints[j];
      const int bt = links[joint.child_link].bt;
      dofs.push_back({j, bt, joint.damping, joint.type == JointType::kPrismatic});
      if (joint.limited && !config.soft_limits) {
        auto limit = std::make_unique<btMultiBodyJointLimitConstraint>(multibody.get(), bt,
                                                                       joint.lower, joint.upper);
        limit->setMaxAppliedImpulse(1e9);
        world->addMultiBodyConstraint(limit.get());
        limits.push_back(std::move(limit));
      }
    }
  }

  // why: Bullet has no armature, implicit damping or soft limits; they act in joint space, as in
  // MuJoCo (joint_space_terms.h). Installed only when some dof has one.
  void AddJointSpaceTerms() {
    std::vector<JointSpaceDof> terms;
    for (const DofInfo& dof : dofs) {
      const JointSpec& joint = model.joints[dof.joint];
      JointSpaceDof d;
      d.index = 6 + multibody->getLink(dof.bt_link).m_dofOffset;
      d.link = dof.bt_link;
      d.diagonal = joint.armature + (config.implicit_damping ? config.substep * dof.damping : 0.0);
      d.limited = joint.limited && config.soft_limits;
      d.lower = joint.lower;
      d.upper = joint.upper;
      if (d.diagonal > 0 || d.limited) terms.push_back(d);
    }
    if (terms.empty()) return;
    joint_terms =
        std::make_unique<JointSpaceTerms>(multibody.get(), std::move(terms), config.substep);
    world->SetTerms(joint_terms.get());
    solver->SetTerms(joint_terms.get());
  }

  // Gear, control range and dof of each actuator; zero controls.
  void AddActuators() {
    const int nu = model.nu();
    gear.resize(nu);
    ctrl_min.resize(nu);
    ctrl_max.resize(nu);
    actuator_dof.clear();
    for (int a = 0; a < nu; ++a) {
      const JointSpec& joint = model.joints[model.actuator_joints[a]];
      gear[a] = joint.actuator->gear;
      ctrl_min[a] = joint.actuator->ctrl_min;
      ctrl_max[a] = joint.actuator->ctrl_max;
      const auto it =
          std::find(model.dof_joints.begin(), model.dof_joints.end(), model.actuator_joints[a]);
      actuator_dof.push_back(static_cast<int>(it - model.dof_joints.begin()));
    }
    ctrl = Eigen::VectorXd::Zero(nu);
  }

  // One body per link, and a collider for each link with collision shapes.
  void AddLinkBodies() {
    const int robot_mask = kGroupStatic | kGroupFree | (model.self_collision ? kGroupRobot : 0);
    for (size_t i = 0; i < model.links.size(); ++i) {
      const LinkSpec& link = model.links[i];
      const BodyId id = NewBody(link.name, BodyKind::kRobotLink, static_cast<int>(i));
      links[i].body = id;
      if (link.collisions.empty()) continue;
      auto collider = std::make_unique<btMultiBodyLinkCollider>(multibody.get(), links[i].bt);
      collider->setCollisionShape(MakeLinkShape(link, links[i].X_IL));
      ApplySurface(collider.get(), link.surface);
      collider->setUserIndex(id);
      world->addCollisionObject(collider.get(), kGroupRobot, robot_mask);
      if (links[i].bt < 0)
        multibody->setBaseCollider(collider.get());
      else
        multibody->getLink(links[i].bt).m_collider = collider.get();
      body[id].object = collider.get();
      link_colliders.push_back(std::move(collider));
    }
  }

  // why: Bullet solves a multibody's joint limits within the island of one of its colliders and
  // silently skips them when it has none (and its unsplit-island path drops them for everyone),
  // so a robot without collision geometry gets an inert, never-colliding collider.
  void AddInertColliderIfNeeded(int num_bt_links) {
    if (!link_colliders.empty() || num_bt_links == 0 || limits.empty()) return;
    CheckBroadphaseRoom(1, "robot '" + model.name + "'");
    auto inert = std::make_unique<btMultiBodyLinkCollider>(multibody.get(), 0);
    shapes.push_back(std::make_unique<btCompoundShape>(false));
    inert->setCollisionShape(shapes.back().get());
    inert->setUserIndex(-1);
    world->addCollisionObject(inert.get(), 0, 0);
    multibody->getLink(0).m_collider = inert.get();
    link_colliders.push_back(std::move(inert));
  }

  // Joints at their ref positions, at rest; kinematics and contacts for that state.
  void SetRobotAtRef() {
    qpos = Eigen::VectorXd::Zero(model.nq());
    qvel = Eigen::VectorXd::Zero(model.nv());
    qacc = Eigen::VectorXd::Zero(model.nv());
    for (int d = 0; d < model.nq(); ++d) qpos[d] = model.joints[model.dof_joints[d]].ref;
    WriteRobotState();
    ResetContactCaches();
  }
};

Simulation::Simulation(const SimConfig& config) : impl_(std::make_unique<Impl>(config)) {}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

void Simulation::AddRobot(const RobotModel& model, const Pose& X_WBase) {
  Impl& s = *impl_;
  SB_CHECK(!s.has_robot, "simulation: only one robot per simulation");
  SB_CHECK(!model.links.empty(), "simulation: robot '" << model.name << "' has no links");
  const auto colliders = std::count_if(model.links.begin(), model.links.end(),
                                       [](const LinkSpec& l) { return !l.collisions.empty(); });
  s.CheckBroadphaseRoom(static_cast<int>(colliders), "robot '" + model.name + "'");
  s.has_robot = true;
  s.model = model;
  const int num_bt_links = s.NumberLinks();
  s.BuildMultibody(num_bt_links, X_WBase);
  s.AddDofsAndHardLimits();
  s.AddJointSpaceTerms();
  s.AddActuators();
  s.AddLinkBodies();
  s.AddInertColliderIfNeeded(num_bt_links);
  s.SetRobotAtRef();
}

BodyId Simulation::AddPlane(const std::string& name, const Surface& surface,
                            const Eigen::Vector4d& rgba) {
  Shape shape;
  shape.type = ShapeType::kPlane;
  shape.rgba = rgba;
  return impl_->AddStaticBody(name, "plane '" + name + "'", BodyKind::kPlane, shape, Pose{},
                              surface);
}

BodyId Simulation::AddStaticBox(const std::string& name, const Vec3& half_extents, const Pose& X_WB,
                                const Surface& surface, const Eigen::Vector4d& rgba) {
  Shape shape;
  shape.type = ShapeType::kBox;
  shape.size = half_extents;
  shape.rgba = rgba;
  shape.name = name;
  return impl_->AddStaticBody(name, "static box '" + name + "'", BodyKind::kStaticBox, shape, X_WB,
                              surface);
}

BodyId Simulation::AddFreeBody(const std::string& name, const FreeBodySpec& spec,
                               const Pose& X_WB) {
  Impl& s = *impl_;
  SB_CHECK(spec.shape.type == ShapeType::kBox || spec.shape.type == ShapeType::kSphere,
           "free body '" << name << "': shape must be a box or a sphere");
  SB_CHECK(spec.mass > 0, "free body '" << name << "': mass must be positive, got " << spec.mass);
  s.CheckBroadphaseRoom(1, "free body '" + name + "'");
  const BodyId id = s.NewBody(name, BodyKind::kFreeBody);
  Shape shape = spec.shape;
  shape.rgba = spec.rgba;
  shape.name = name;
  btCollisionShape* collision = s.MakeShape(shape);
  btVector3 inertia(0, 0, 0);
  collision->calculateLocalInertia(spec.mass, inertia);
  if (shape.type == ShapeType::kBox) {
    // why: btBoxShape's inertia includes the margin; use the exact solid-box moments.
    const Vec3 e = 2.0 * shape.size;
    inertia = btVector3(spec.mass / 12.0 * (e.y() * e.y() + e.z() * e.z()),
                        spec.mass / 12.0 * (e.x() * e.x() + e.z() * e.z()),
                        spec.mass / 12.0 * (e.x() * e.x() + e.y() * e.y()));
  }
  btRigidBody::btRigidBodyConstructionInfo info(spec.mass, nullptr, collision, inertia);
  info.m_startWorldTransform = ToBt(X_WB);
  info.m_linearDamping = 0.0;
  info.m_angularDamping = 0.0;
  auto body = std::make_unique<btRigidBody>(info);
  s.ApplySurface(body.get(), spec.surface);
  body->setActivationState(DISABLE_DEACTIVATION);
  body->setUserIndex(id);
  s.world->addRigidBody(body.get(), kGroupFree, kGroupRobot | kGroupStatic | kGroupFree);
  s.body[id].object = body.get();
  s.body[id].shape = shape;
  s.body[id].free_index = static_cast<int>(s.free_bodies.size());
  s.free_bodies.push_back({std::move(body), {X_WB, Vec3::Zero(), Vec3::Zero()}});
  return id;
}

BodyId Simulation::AddMarker(const std::string& name, const Shape& shape, const Pose& X_WB) {
  Impl& s = *impl_;
  const BodyId id = s.NewBody(name, BodyKind::kMarker);
  s.body[id].shape = shape;
  s.body[id].static_pose = X_WB;
  return id;
}

void Simulation::SetStaticPose(BodyId body, const Pose& X_WB) {
  Impl& s = *impl_;
  SB_CHECK(body >= 0 && body < static_cast<int>(s.bodies.size()), "no body " << body);
  const BodyKind kind = s.bodies[body].kind;
  SB_CHECK(kind == BodyKind::kStaticBox || kind == BodyKind::kMarker,
           "SetStaticPose: body '" << s.bodies[body].name << "' is not a static box or marker");
  s.body[body].static_pose = X_WB;
  if (btCollisionObject* object = s.body[body].object) {
    object->setWorldTransform(ToBt(X_WB));
    s.world->updateSingleAabb(object);
    s.world->getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(
        object->getBroadphaseHandle(), s.dispatcher.get());
  }
}

const SimConfig& Simulation::config() const { return impl_->config; }
const RobotModel& Simulation::robot() const {
  SB_CHECK(impl_->has_robot, "simulation has no robot");
  return impl_->model;
}
int Simulation::nq() const { return static_cast<int>(impl_->qpos.size()); }
int Simulation::nv() const { return static_cast<int>(impl_->qvel.size()); }
int Simulation::nu() const { return static_cast<int>(impl_->ctrl.size()); }
const std::vector<BodyInfo>& Simulation::bodies() const { return impl_->bodies; }
BodyId Simulation::FindBody(const std::string& name) const {
  for (size_t i = 0; i < impl_->bodies.size(); ++i)
    if (impl_->bodies[i].name == name) return static_cast<BodyId>(i);
  return -1;
}
BodyId Simulation::LinkBody(int link) const {
  SB_CHECK(link >= 0 && link < static_cast<int>(impl_->links.size()), "no link " << link);
  return impl_->links[link].body;
}

const Eigen::VectorXd& Simulation::qpos() const { return impl_->qpos; }
const Eigen::VectorXd& Simulation::qvel() const { return impl_->qvel; }
const Eigen::VectorXd& Simulation::qacc() const { return impl_->qacc; }
const Eigen::VectorXd& Simulation::ctrl() const { return impl_->ctrl; }

void Simulation::SetRobotState(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel) {
  Impl& s = *impl_;
  SB_CHECK(qpos.size() == s.qpos.size(),
           "qpos: expected " << s.qpos.size() << " values, got " << qpos.size());
  SB_CHECK(qvel.size() == s.qvel.size(),
           "qvel: expected " << s.qvel.size() << " values, got " << qvel.size());
  s.qpos = qpos;
  s.qvel = qvel;
  s.qacc.setZero();
  s.WriteRobotState();
  s.ReadRobotState();
  s.ResetContactCaches();
}

void Simulation::SetControl(const Eigen::VectorXd& ctrl) {
  Impl& s = *impl_;
  SB_CHECK(ctrl.size() == s.ctrl.size(),
           "ctrl: expected " << s.ctrl.size() << " values, got " << ctrl.size());
  s.ctrl = ctrl.cwiseMax(s.ctrl_min).cwiseMin(s.ctrl_max);
}

void Simulation::SetExternalWrench(BodyId body, const Vec3& force_W, const Vec3& torque_W) {
  Impl& s = *impl_;
  SB_CHECK(body >= 0 && body < static_cast<int>(s.bodies.size()), "no body " << body);
  s.body[body].wrench_force = force_W;
  s.body[body].wrench_torque = torque_W;
  s.any_wrench = true;
}

void Simulation::ClearExternalWrenches() {
  Impl& s = *impl_;
  for (SceneBody& b : s.body) b.wrench_force = b.wrench_torque = Vec3::Zero();
  s.any_wrench = false;
}

FreeBodyState Simulation::GetFreeBodyState(BodyId body) const {
  const Impl& s = *impl_;
  SB_CHECK(body >= 0 && body < static_cast<int>(s.bodies.size()) && s.body[body].free_index >= 0,
           "body " << body << " is not a free body");
  const btRigidBody& rb = *s.free_bodies[s.body[body].free_index].rb;
  return {FromBt(rb.getWorldTransform()), FromBt(rb.getLinearVelocity()),
          FromBt(rb.getAngularVelocity())};
}

void Simulation::SetFreeBodyState(BodyId body, const FreeBodyState& state) {
  Impl& s = *impl_;
  SB_CHECK(body >= 0 && body < static_cast<int>(s.bodies.size()) && s.body[body].free_index >= 0,
           "body " << body << " is not a free body");
  WriteFreeBody(state, s.free_bodies[s.body[body].free_index].rb.get());
  s.ResetContactCaches();
}

bool Simulation::Substep() {
  Impl& s = *impl_;
  if (s.has_robot) {
    // actuators: torque = gear * ctrl; passive damping, explicit (docs/physics.md)
    for (size_t i = 0; i < s.dofs.size(); ++i)
      if (s.dofs[i].damping != 0.0)
        s.multibody->addJointTorque(s.dofs[i].bt_link, -s.dofs[i].damping * s.qvel[i]);
    for (size_t a = 0; a < s.actuator_dof.size(); ++a)
      s.multibody->addJointTorque(s.dofs[s.actuator_dof[a]].bt_link, s.gear[a] * s.ctrl[a]);
  }
  if (s.any_wrench) {
    for (size_t b = 0; b < s.bodies.size(); ++b) {
      const SceneBody& body = s.body[b];
      if (body.wrench_force.isZero() && body.wrench_torque.isZero()) continue;
      const BodyInfo& info = s.bodies[b];
      if (info.kind == BodyKind::kRobotLink) {
        const int folded_into = s.links[info.link].folded_into;
        const int bt = s.links[folded_into >= 0 ? folded_into : info.link].bt;
        if (bt < 0) {
          if (s.model.fixed_base) continue;
          s.multibody->addBaseForce(ToBt(body.wrench_force));
          s.multibody->addBaseTorque(ToBt(body.wrench_torque));
        } else {
          s.multibody->addLinkForce(bt, ToBt(body.wrench_force));
          s.multibody->addLinkTorque(bt, ToBt(body.wrench_torque));
        }
      } else if (body.free_index >= 0) {
        btRigidBody& rb = *s.free_bodies[body.free_index].rb;
        rb.applyCentralForce(ToBt(body.wrench_force));
        rb.applyTorque(ToBt(body.wrench_torque));
      }
    }
  }
  s.qvel_before = s.qvel;
  s.world->stepSimulation(s.config.substep, 0, s.config.substep);
  s.time += s.config.substep;
  s.kinematics_dirty = true;
  bool ok = true;
  if (s.has_robot) {
    s.ReadRobotState();
    s.qacc = (s.qvel - s.qvel_before) / s.config.substep;
    for (int i = 0; i < s.qpos.size(); ++i) {
      if (Diverged(s.qpos[i], s.config.divergence_limit)) {
        ++s.warnings[kWarnBadQpos].count;
        s.warnings[kWarnBadQpos].last_index = i;
        ok = false;
      }
      if (Diverged(s.qvel[i], s.config.divergence_limit)) {
        ++s.warnings[kWarnBadQvel].count;
        s.warnings[kWarnBadQvel].last_index = i;
        ok = false;
      }
    }
  }
  for (size_t f = 0; f < s.free_bodies.size(); ++f) {
    const btRigidBody& rb = *s.free_bodies[f].rb;
    const Vec3 p = FromBt(rb.getWorldTransform().getOrigin());
    const Vec3 v = FromBt(rb.getLinearVelocity());
    const double limit = s.config.divergence_limit;
    bool diverged = false;
    for (int k = 0; k < 3; ++k)
      diverged = diverged || Diverged(p[k], limit) || Diverged(v[k], limit);
    if (diverged) {
      ++s.warnings[kWarnBadFreeBody].count;
      s.warnings[kWarnBadFreeBody].last_index = static_cast<int>(f);
      ok = false;
    }
  }
  s.GatherContacts();
  return ok;
}

double Simulation::time() const { return impl_->time; }
const std::array<WarningStat, kNumWarnings>& Simulation::warnings() const {
  return impl_->warnings;
}
void Simulation::ClearWarnings() { impl_->warnings = {}; }

Pose Simulation::LinkPose(int link) const {
  const Impl& s = *impl_;
  SB_CHECK(link >= 0 && link < static_cast<int>(s.model.links.size()), "no link " << link);
  return s.ComPose(link) * s.links[link].X_IL;
}

Pose Simulation::BodyPose(BodyId body) const {
  const Impl& s = *impl_;
  SB_CHECK(body >= 0 && body < static_cast<int>(s.bodies.size()), "no body " << body);
  const BodyInfo& info = s.bodies[body];
  if (info.kind == BodyKind::kRobotLink) return LinkPose(info.link);
  if (info.kind == BodyKind::kFreeBody)
    return FromBt(s.free_bodies[s.body[body].free_index].rb->getWorldTransform());
  return s.body[body].static_pose;
}

Vec3 Simulation::LinkComPosition(int link) const {
  SB_CHECK(link >= 0 && link < static_cast<int>(impl_->model.links.size()), "no link " << link);
  return impl_->ComPose(link).p;
}

Vec3 Simulation::CenterOfMass() const {
  const Impl& s = *impl_;
  Vec3 weighted = Vec3::Zero();
  double mass = 0.0;
  for (size_t i = 0; i < s.model.links.size(); ++i) {
    weighted += s.model.links[i].mass * s.ComPose(static_cast<int>(i)).p;
    mass += s.model.links[i].mass;
  }
  return mass > 0 ? Vec3(weighted / mass) : Vec3::Zero();
}

double Simulation::RobotMass() const { return impl_->model.TotalMass(); }

const std::vector<Contact>& Simulation::contacts() const { return impl_->contacts; }

bool Simulation::InContact(BodyId a, BodyId b) const {
  for (const Contact& c : impl_->contacts)
    if ((c.body_a == a && c.body_b == b) || (c.body_a == b && c.body_b == a)) return true;
  return false;
}

bool Simulation::InContactWithAny(BodyId a) const {
  for (const Contact& c : impl_->contacts)
    if (c.body_a == a || c.body_b == a) return true;
  return false;
}

SimState Simulation::SaveState() const {
  const Impl& s = *impl_;
  SimState state;
  state.qpos = s.qpos;
  state.qvel = s.qvel;
  state.qacc = s.qacc;
  state.ctrl = s.ctrl;
  state.time = s.time;
  for (size_t b = 0; b < s.bodies.size(); ++b) {
    if (s.body[b].free_index >= 0)
      state.free_bodies.push_back(GetFreeBodyState(static_cast<BodyId>(b)));
    if (IsStaticPosed(s.bodies[b].kind)) state.static_poses.push_back(s.body[b].static_pose);
  }
  return state;
}

void Simulation::Reset() {
  Impl& s = *impl_;
  SimState state = SaveState();
  if (s.has_robot) {
    for (int d = 0; d < s.model.nq(); ++d)
      state.qpos[d] = s.model.joints[s.model.dof_joints[d]].ref;
    state.qvel.setZero();
    state.qacc.setZero();
    state.ctrl.setZero();
  }
  state.free_bodies.clear();
  for (const FreeBody& f : s.free_bodies) state.free_bodies.push_back(f.initial);
  state.time = 0.0;
  ClearExternalWrenches();
  ClearWarnings();
  RestoreState(state);
}

void Simulation::RestoreState(const SimState& state) {
  Impl& s = *impl_;
  // Validate everything first, so a throw leaves the simulation as it was. One rule for every
  // part: its size must be this simulation's, as SaveState() made it.
  auto check_size = [](const char* what, size_t got, size_t expected) {
    SB_CHECK(got == expected, "RestoreState: " << what << ": expected " << expected
                                               << " values, got " << got
                                               << " (a state of another simulation?)");
  };
  check_size("qpos", state.qpos.size(), s.qpos.size());
  check_size("qvel", state.qvel.size(), s.qvel.size());
  check_size("qacc", state.qacc.size(), s.qacc.size());
  check_size("ctrl", state.ctrl.size(), s.ctrl.size());
  size_t num_free = 0, num_static = 0;
  for (size_t b = 0; b < s.bodies.size(); ++b) {
    if (s.body[b].free_index >= 0) ++num_free;
    if (IsStaticPosed(s.bodies[b].kind)) ++num_static;
  }
  check_size("free_bodies", state.free_bodies.size(), num_free);
  check_size("static_poses", state.static_poses.size(), num_static);

  size_t free_index = 0, static_index = 0;
  for (size_t b = 0; b < s.bodies.size(); ++b) {
    if (s.body[b].free_index >= 0)
      WriteFreeBody(state.free_bodies[free_index++], s.free_bodies[s.body[b].free_index].rb.get());
    if (IsStaticPosed(s.bodies[b].kind))
      SetStaticPose(static_cast<BodyId>(b), state.static_poses[static_index++]);
  }
  s.qpos = state.qpos;
  s.qvel = state.qvel;
  s.ctrl = state.ctrl;
  s.time = state.time;
  if (s.has_robot) s.WriteRobotState();
  s.qacc = state.qacc;
  s.ResetContactCaches();
}

void Simulation::CollectVisuals(std::vector<VisualInstance>* out) const {
  const Impl& s = *impl_;
  out->clear();
  for (size_t i = 0; i < s.model.links.size(); ++i) {
    const LinkSpec& link = s.model.links[i];
    if (link.visuals.empty()) continue;
    const Pose X_WL = LinkPose(static_cast<int>(i));
    for (const Shape& shape : link.visuals)
      out->push_back({shape, X_WL * shape.X_BS, link.name, true});
  }
  for (size_t b = 0; b < s.bodies.size(); ++b) {
    if (s.bodies[b].kind == BodyKind::kRobotLink) continue;
    out->push_back({s.body[b].shape, BodyPose(static_cast<BodyId>(b)), s.bodies[b].name, false});
  }
}

}  // namespace sb::physics
