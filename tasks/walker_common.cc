#include "tasks/walker_common.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "common/paths.h"
#include "physics/urdf_loader.h"

namespace sb::tasks {

using physics::BodyId;
using physics::Pose;
using physics::Vec3;

std::string WalkerUrdfPath() {
  return RequiredRepoFile("robots/walker2d/walker2d.urdf", "walker URDF");
}

WalkerMotion ComputeMotion(const WalkerFrames& before, const WalkerFrames& after,
                           double y_vel_limit) {
  WalkerMotion m;
  m.v = (after.x - before.x) / kWalkerDt;
  m.height = after.height;
  m.nz = std::cos(after.pitch);
  m.delta_h = after.delta_h();
  m.foot_vel = std::abs(after.ankle - before.ankle) / kWalkerDt +
               std::abs(after.ankle_left - before.ankle_left) / kWalkerDt;
  m.y_vel = std::clamp((after.height - before.height) / kWalkerDt, -y_vel_limit, y_vel_limit);
  return m;
}

namespace {

int RequireLink(const physics::RobotModel& model, const std::string& name) {
  const int link = model.LinkIndex(name);
  if (link < 0) throw InputError(model.source_path + ": walker URDF has no link '" + name + "'");
  return link;
}

Pose At(double x, double z) {
  Pose X;
  X.p = Vec3(x, 0.0, z);
  return X;
}

}  // namespace

WalkerWorld::WalkerWorld(const WalkerSceneSpec& scene) : scene_(scene) {
  const physics::RobotModel model = physics::LoadUrdfFile(WalkerUrdfPath());
  if (model.nq() != kWalkerNq || model.nu() != kWalkerNu)
    throw InputError(model.source_path + ": walker URDF has nq " + std::to_string(model.nq()) +
                     ", nu " + std::to_string(model.nu()) + "; expected 9 and 6");
  sim_.AddRobot(model);
  torso_link_ = RequireLink(model, "torso");
  foot_frame_link_ = RequireLink(model, "foot_frame");
  foot_left_frame_link_ = RequireLink(model, "foot_left_frame");
  // body order of the reference (tasks.md 2.3): world, torso, thigh, leg, foot, thigh_left,
  // leg_left, foot_left; the world entry (-1) takes no wrench
  const char* names[] = {"torso", "thigh", "leg", "foot", "thigh_left", "leg_left", "foot_left"};
  wrench_bodies_[0] = -1;
  for (int i = 0; i < 7; ++i) wrench_bodies_[i + 1] = sim_.LinkBody(RequireLink(model, names[i]));

  physics::Surface floor;
  floor.friction = scene.floor_friction;
  sim_.AddPlane("floor", floor);
  physics::Surface box;  // walker_v2.xml geom default friction 0.7
  box.friction = 0.7;
  if (scene.obstacles) {
    for (int i = 0; i < kNumCurbs; ++i)
      curbs_.push_back(sim_.AddStaticBox("curb" + std::to_string(i + 1),
                                         Vec3(0.1, 2.0, scene.curb_half_height),
                                         At(-5.0, scene.curb_half_height), box));
    for (int i = 0; i < 2; ++i)
      ceilings_.push_back(sim_.AddStaticBox("ceiling" + std::to_string(i + 1),
                                            Vec3(scene.ceiling_half_length, 2.0, 0.1),
                                            At(-10.0, 1.0), box, {0.5, 0.5, 0.6, 1.0}));
    ceiling_long_ =
        sim_.AddStaticBox("ceiling_long", Vec3(scene.ceiling_long_half_length, 2.0, 0.1),
                          At(-10.0, 1.0), box, {0.5, 0.5, 0.6, 1.0});
    all_ceilings_ = {ceilings_[0], ceilings_[1], ceiling_long_};
  } else {
    physics::Shape marker;
    marker.type = physics::ShapeType::kBox;
    marker.size = Vec3(0.1, 0.25, 0.01);
    marker.rgba = {0.2, 0.8, 0.2, 1.0};
    target_forward_ = sim_.AddMarker("target_forward", marker, At(0.0, 0.0));
    marker.rgba = {0.8, 0.2, 0.2, 1.0};
    target_backward_ = sim_.AddMarker("target_backward", marker, At(0.0, 0.0));
  }
  initial_ = sim_.SaveState();
  qpos0_ = initial_.qpos;
}

void WalkerWorld::ResetModel() {
  sim_.RestoreState(initial_);
  sim_.ClearExternalWrenches();
  sim_.ClearWarnings();
}

void WalkerWorld::AddResetNoise(Rng* rng, double r) {
  Eigen::VectorXd qpos = qpos0_;
  Eigen::VectorXd qvel = Eigen::VectorXd::Zero(kWalkerNq);
  for (int i = 0; i < kWalkerNq; ++i) qpos[i] += rng->Uniform(-r, r);
  for (int i = 0; i < kWalkerNq; ++i) qvel[i] += rng->Uniform(-r, r);
  sim_.SetRobotState(qpos, qvel);
}

void WalkerWorld::SetState(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel) {
  sim_.SetRobotState(qpos, qvel);
}

bool WalkerWorld::Simulate(const Eigen::VectorXd& ctrl, int substeps) {
  sim_.SetControl(ctrl);
  for (int i = 0; i < substeps; ++i)
    if (!sim_.Substep()) return false;
  return true;
}

void WalkerWorld::ApplyRandomWrench(Rng* rng, double magnitude) {
  const int idx = static_cast<int>(rng->UniformInt(wrench_bodies_.size()));
  double w[6];
  for (double& c : w) c = rng->Uniform(-magnitude, magnitude);
  if (wrench_bodies_[idx] < 0) return;  // the world body: the reference's wasted draw
  sim_.SetExternalWrench(wrench_bodies_[idx], Vec3(w[0], w[1], w[2]), Vec3(w[3], w[4], w[5]));
}

void WalkerWorld::MaybeApplyRandomWrench(Rng* rng, double probability, double magnitude) {
  if (probability <= 0.0) return;  // why: p = 0 draws nothing, so complex tasks keep their stream
  if (rng->Uniform() < probability) ApplyRandomWrench(rng, magnitude);
}

void WalkerWorld::ClearWrenches() { sim_.ClearExternalWrenches(); }

WalkerFrames WalkerWorld::Frames() const {
  const Eigen::VectorXd& q = sim_.qpos();
  WalkerFrames f;
  f.x = q[0];
  f.height = q[1];
  f.pitch = q[2];
  f.ankle = q[5];
  f.ankle_left = q[8];
  f.p_WTorso = sim_.LinkPose(torso_link_).p;
  f.p_WFoot = sim_.LinkPose(foot_frame_link_).p;
  f.p_WFootLeft = sim_.LinkPose(foot_left_frame_link_).p;
  return f;
}

void WalkerWorld::BaseObservation(Eigen::Ref<Eigen::VectorXd> out) const {
  SB_CHECK(out.size() == kWalkerBaseObs, "base observation needs 26 slots, got " << out.size());
  const Eigen::VectorXd& q = sim_.qpos();
  const Eigen::VectorXd& v = sim_.qvel();
  const Eigen::VectorXd& a = sim_.qacc();
  out.segment(0, 8) = q.segment(1, 8);
  out.segment(8, 9) = v.cwiseMax(-kWalkerQvelClip).cwiseMin(kWalkerQvelClip);
  out.segment(17, 9) = a;
}

void WalkerWorld::Place(BodyId body, double x, double z) { sim_.SetStaticPose(body, At(x, z)); }

bool WalkerWorld::TouchesAny(const std::vector<BodyId>& bodies) const {
  for (const auto& c : sim_.contacts())
    for (BodyId b : bodies)
      if (c.body_a == b || c.body_b == b) return true;
  return false;
}

}  // namespace sb::tasks
