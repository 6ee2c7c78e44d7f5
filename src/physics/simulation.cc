// The Bullet side of the physics layer: state, stepping and queries (simulation_build.cc builds
// the world; simulation_impl.h holds what both share). Conventions (docs/physics.md):
// - Bullet's multibody link frame is the link's centre-of-mass frame I (principal axes); the URDF
//   link frame L is recovered as X_WL = X_WI * X_IL.
// - One Substep() is one stepSimulation(dt, 0) call: exactly one internal step, never the
//   accumulator branch. Torques (actuator, damping) are re-applied before every call because
//   Bullet clears applied forces after each step.
// - Friction and restitution combine by MuJoCo's max rule, set in a dispatcher near callback
//   (Bullet multiplies them by default).
#include "physics/simulation.h"

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "physics/simulation_impl.h"

namespace sb::physics {
using namespace detail;
namespace {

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

}  // namespace

void Simulation::Impl::EnsureKinematics() const {
  if (!kinematics_dirty || !multibody) return;
  multibody->forwardKinematics(scratch_q, scratch_m);
  kinematics_dirty = false;
}

Pose Simulation::Impl::ComPose(int link) const {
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

void Simulation::Impl::ReadRobotState() {
  for (size_t i = 0; i < dofs.size(); ++i) {
    qpos[i] = multibody->getJointPos(dofs[i].bt_link);
    qvel[i] = multibody->getJointVel(dofs[i].bt_link);
  }
}

void Simulation::Impl::WriteRobotState() {
  for (size_t i = 0; i < dofs.size(); ++i) {
    multibody->setJointPos(dofs[i].bt_link, qpos[i]);
    multibody->setJointVel(dofs[i].bt_link, qvel[i]);
  }
  multibody->clearForcesAndTorques();
  multibody->forwardKinematics(scratch_q, scratch_m);
  multibody->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
  kinematics_dirty = false;
}

void Simulation::Impl::ResetContactCaches() {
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

void Simulation::Impl::GatherContacts() {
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
