#include "tasks/jaco_world.h"

#include <cmath>

#include "common/error.h"
#include "common/paths.h"
#include "physics/urdf_loader.h"

namespace sb::tasks {

using physics::BodyId;
using physics::Pose;
using physics::Quat;
using physics::Vec3;

std::string JacoUrdfPath() { return RequiredRepoFile("robots/jaco/jaco.urdf", "Jaco URDF"); }

JacoSceneSpec JacoScene(JacoXml xml) {
  JacoSceneSpec s;  // jaco_pick.xml: the cube at (0.5, 0.2, 1.03)
  if (xml == JacoXml::kPick) return s;
  s.object = JacoObject::kBall;
  s.object_pos = {0.4, 0.3, xml == JacoXml::kHit ? 2.0 : 0.04};
  s.markers = xml != JacoXml::kHit;
  s.target_and_wall = xml != JacoXml::kToss;
  s.bouncy_ground = true;
  return s;
}

JacoXml JacoXmlOf(const std::string& task) {
  if (task == "jaco-pick" || task == "jaco-catch" || task == "jaco-repetitive-pick" ||
      task == "jaco-repetitive-catch")
    return JacoXml::kPick;
  if (task == "jaco-toss") return JacoXml::kToss;
  if (task == "jaco-hit") return JacoXml::kHit;
  if (task == "jaco-serve") return JacoXml::kServe;
  throw InputError("'" + task + "' is not a Jaco task");
}

physics::SimConfig JacoSimConfig() {
  physics::SimConfig c;
  c.substep = 0.002;  // MuJoCo's timestep in the reference
  c.friction_anchors = true;
  c.deterministic_pairs = true;
  c.solver_iterations = 20;   // why: the grasp was tuned and tested at 20 (the walker runs 10)
  c.implicit_damping = true;  // the Jaco scenes run MuJoCo's default Euler integrator
  return c;
}

namespace {

physics::RobotModel LoadJaco() {
  physics::RobotModel m = physics::LoadUrdfFile(JacoUrdfPath());
  if (m.nq() != 9 || m.nu() != kJacoNu)
    throw InputError(m.source_path + ": Jaco URDF has nq " + std::to_string(m.nq()) + ", nu " +
                     std::to_string(m.nu()) + "; expected 9 and 9");
  return m;
}

int RequireLink(const physics::RobotModel& m, const std::string& name) {
  const int link = m.LinkIndex(name);
  if (link < 0) throw InputError(m.source_path + ": Jaco URDF has no link '" + name + "'");
  return link;
}

Pose At(const Vec3& p) {
  Pose X;
  X.p = p;
  return X;
}

physics::Shape Sphere(double r, const Eigen::Vector4d& rgba) {
  physics::Shape s;
  s.type = physics::ShapeType::kSphere;
  s.size = Vec3(r, 0, 0);
  s.rgba = rgba;
  return s;
}

}  // namespace

JacoWorld::JacoWorld(const JacoSceneSpec& scene)
    : scene_(scene), model_(LoadJaco()), kinematics_(model_), sim_(JacoSimConfig()) {
  const double ratio = kJacoDt / sim_.config().substep;
  substeps_ = static_cast<int>(std::lround(ratio));
  SB_CHECK(std::abs(ratio - substeps_) < 1e-9, "substep must divide the env step");
  sim_.AddRobot(model_);
  for (const char* name :
       {"hand_point_hand", "hand_point_finger_1", "hand_point_finger_2", "hand_point_finger_3"})
    hand_point_links_.push_back(RequireLink(model_, name));
  base_point_link_ = RequireLink(model_, "base_point");

  // ground: friction (1, 0.005, 0.0001); toss/hit/serve solref (0.02, 0.1) bounces the ball
  physics::Surface ground;
  ground.friction = 1.0;
  if (scene.bouncy_ground) ground.restitution = 0.73;  // exp(-pi z / sqrt(1 - z^2)), z = 0.1
  sim_.AddPlane("ground", ground, {0.55, 0.55, 0.55, 1.0});

  physics::FreeBodySpec object;
  if (scene.object == JacoObject::kCube) {
    object.shape.type = physics::ShapeType::kBox;
    object.shape.size = Vec3::Constant(kCubeHalfSize);
    object.mass = kCubeMass;
    object.surface.friction = 1.0;
  } else {
    object.shape.type = physics::ShapeType::kSphere;
    object.shape.size = Vec3(kBallRadius, 0, 0);
    object.mass = kBallMass;
    object.surface.friction = 5.0;
  }
  // why: Bullet's friction anchor holds static friction at a persistent contact point; without
  // it a squeezed cube creeps out of the fingers (docs/tasks_jaco.md)
  object.surface.friction_anchor = true;
  object.rgba = {0.8, 0.2, 0.2, 1.0};
  object_ = sim_.AddFreeBody("box", object, At(scene.object_pos));

  if (scene.markers) {
    release_point_ =
        sim_.AddMarker("release_point", Sphere(0.1, {0.6, 0.3, 0.3, 0.5}), At(Vec3(0.1, 0.1, 0.7)));
    max_point_ =
        sim_.AddMarker("max_point", Sphere(0.1, {0.6, 0.3, 0.3, 0.5}), At(Vec3(0.1, 0.1, 2.0)));
  }
  if (scene.target_and_wall) {
    target_ = sim_.AddMarker("target", Sphere(0.2, {0.6, 0.3, 0.3, 0.5}), At(Vec3(0.4, 2.0, 1.0)));
    physics::Surface wall;
    wall.friction = 1.0;
    wall.restitution = 0.73;  // solref (0.02, 0.1)
    wall_ = sim_.AddStaticBox("wall", Vec3(2.0, 0.1, 1.0), At(Vec3(0.0, 2.1, 1.0)), wall,
                              {0.8, 0.8, 0.8, 1.0});
  }
  initial_ = sim_.SaveState();
  qpos0_ = qpos();
  object_before_ = sim_.GetFreeBodyState(object_);
}

void JacoWorld::ResetModel() {
  sim_.RestoreState(initial_);
  sim_.ClearExternalWrenches();
  sim_.ClearWarnings();
  object_before_ = sim_.GetFreeBodyState(object_);
}

Eigen::VectorXd JacoWorld::qpos() const {
  Eigen::VectorXd q(kJacoNq);
  q.head(9) = sim_.qpos();
  const physics::FreeBodyState s = sim_.GetFreeBodyState(object_);
  q.segment<3>(9) = s.X_WB.p;
  q.segment<4>(12) << s.X_WB.q.w(), s.X_WB.q.x(), s.X_WB.q.y(), s.X_WB.q.z();
  return q;
}

Eigen::VectorXd JacoWorld::qvel() const {
  Eigen::VectorXd v(kJacoNv);
  v.head(9) = sim_.qvel();
  const physics::FreeBodyState s = sim_.GetFreeBodyState(object_);
  v.segment<3>(9) = s.v_WB;
  v.segment<3>(12) = s.X_WB.q.conjugate() * s.w_WB;  // MuJoCo: free-joint rate in body frame
  return v;
}

Eigen::VectorXd JacoWorld::qacc() const {
  Eigen::VectorXd a(kJacoNv);
  a.head(9) = sim_.qacc();
  const physics::FreeBodyState now = sim_.GetFreeBodyState(object_);
  const double h = sim_.config().substep;
  a.segment<3>(9) = (now.v_WB - object_before_.v_WB) / h;
  a.segment<3>(12) = (now.X_WB.q.conjugate() * now.w_WB -
                      object_before_.X_WB.q.conjugate() * object_before_.w_WB) /
                     h;
  return a;
}

void JacoWorld::SetState(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel) {
  SB_CHECK(qpos.size() == kJacoNq && qvel.size() == kJacoNv,
           "Jaco SetState sizes " << qpos.size() << ", " << qvel.size());
  sim_.SetRobotState(qpos.head(9), qvel.head(9));
  physics::FreeBodyState s;
  s.X_WB.p = qpos.segment<3>(9);
  Quat q(qpos[12], qpos[13], qpos[14], qpos[15]);
  s.X_WB.q = q.norm() > 0 ? q.normalized() : Quat::Identity();
  s.v_WB = qvel.segment<3>(9);
  s.w_WB = s.X_WB.q * Vec3(qvel.segment<3>(12));
  sim_.SetFreeBodyState(object_, s);
  object_before_ = s;
}

bool JacoWorld::Simulate(const Eigen::VectorXd& ctrl) {
  sim_.SetControl(ctrl);
  for (int i = 0; i < substeps_; ++i) {
    object_before_ = sim_.GetFreeBodyState(object_);
    if (!sim_.Substep()) return false;
  }
  return true;
}

bool JacoWorld::Throw(Rng* rng, double dx, double dy) {
  const Vec3 d = BasePoint() + Vec3(dx, dy, 1.0) - ObjectPos();
  sim_.SetExternalWrench(object_, kCatchThrowForce * d.normalized(), Vec3::Zero());
  Eigen::VectorXd a = Eigen::VectorXd::Zero(kJacoNu);
  if (rng)
    for (int i = 0; i < kJacoNu; ++i) a[i] = rng->Uniform(-1.0, 1.0);
  const bool ok = Simulate(a);
  sim_.SetExternalWrench(object_, Vec3::Zero(), Vec3::Zero());
  return ok;
}

Vec3 JacoWorld::HandPos() const {
  Vec3 p = Vec3::Zero();
  for (int link : hand_point_links_) p += sim_.LinkPose(link).p / 4.0;
  return p;
}

Vec3 JacoWorld::ObjectPos() const { return sim_.GetFreeBodyState(object_).X_WB.p; }

Vec3 JacoWorld::BasePoint() const { return sim_.LinkPose(base_point_link_).p; }

void JacoWorld::Observe(bool with_rot, Eigen::Ref<Eigen::VectorXd> out) const {
  const Eigen::VectorXd q = qpos(), v = qvel(), a = qacc();
  const Eigen::VectorXd vc = v.cwiseMax(-kJacoQvelClip).cwiseMin(kJacoQvelClip);
  if (with_rot) {
    SB_CHECK(out.size() == 49, "with_rot observation needs 49 slots, got " << out.size());
    out << q, vc, a, HandPos();
  } else {
    SB_CHECK(out.size() == 39, "observation needs 39 slots, got " << out.size());
    out << q.head(12), vc.head(12), a.head(12), HandPos();
  }
}

double JacoWorld::ControlPenalty(const Eigen::VectorXd& a, double ctrl_reward) const {
  return -ctrl_reward * a.squaredNorm() - ctrl_reward * ctrl_reward * qvel().cwiseAbs().mean() -
         ctrl_reward * ctrl_reward * qacc().cwiseAbs().mean();
}

}  // namespace sb::tasks
