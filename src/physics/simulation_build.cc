// The building half of the physics layer (simulation_impl.h): the Bullet world, and the robot,
// static bodies, free bodies and markers added to it. The order of every add is part of the
// simulation's numbers (Bullet's object, constraint and shape order).
#include <algorithm>

#include "common/error.h"
#include "physics/mesh_loader.h"
#include "physics/simulation_impl.h"

namespace sb::physics {
using namespace detail;
namespace {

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

}  // namespace

Simulation::Impl::Impl(const SimConfig& c) : config(c) {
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

Simulation::Impl::~Impl() {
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

BodyId Simulation::Impl::NewBody(const std::string& name, BodyKind kind, int link) {
  for (const auto& b : bodies)
    if (b.name == name) throw LogicError("simulation: duplicate body name '" + name + "'");
  bodies.push_back({name, kind, link});
  body.emplace_back();
  return static_cast<BodyId>(bodies.size() - 1);
}

void Simulation::Impl::CheckBroadphaseRoom(int more, const std::string& what) const {
  const int total = world->getNumCollisionObjects() + more;
  if (total > kBroadphaseCapacity)
    throw InputError("simulation: " + what + ": the scene would have " + std::to_string(total) +
                     " collision objects, more than the broadphase's fixed capacity of " +
                     std::to_string(kBroadphaseCapacity));
}

btCollisionShape* Simulation::Impl::MakeShape(const Shape& shape) {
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

btCollisionShape* Simulation::Impl::MakeLinkShape(const LinkSpec& link, const Pose& X_IL_link) {
  auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false);
  for (const Shape& s : link.collisions)
    compound->addChildShape(ToBt(X_IL_link * s.X_BS), MakeShape(s));
  shapes.push_back(std::move(compound));
  return shapes.back().get();
}

void Simulation::Impl::ApplySurface(btCollisionObject* object, const Surface& surface) {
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

BodyId Simulation::Impl::AddStaticBody(const std::string& name, const std::string& what,
                                       BodyKind kind, const Shape& shape, const Pose& X_WB,
                                       const Surface& surface) {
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

int Simulation::Impl::NumberLinks() {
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

void Simulation::Impl::BuildMultibody(int num_bt_links, const Pose& X_WBase) {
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

void Simulation::Impl::AddDofsAndHardLimits() {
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

void Simulation::Impl::AddJointSpaceTerms() {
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

void Simulation::Impl::AddActuators() {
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

void Simulation::Impl::AddLinkBodies() {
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

void Simulation::Impl::AddInertColliderIfNeeded(int num_bt_links) {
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

void Simulation::Impl::SetRobotAtRef() {
  qpos = Eigen::VectorXd::Zero(model.nq());
  qvel = Eigen::VectorXd::Zero(model.nv());
  qacc = Eigen::VectorXd::Zero(model.nv());
  for (int d = 0; d < model.nq(); ++d) qpos[d] = model.joints[model.dof_joints[d]].ref;
  WriteRobotState();
  ResetContactCaches();
}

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

}  // namespace sb::physics
