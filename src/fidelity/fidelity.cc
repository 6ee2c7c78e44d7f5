// Bullet against MuJoCo 2.2.2 on the reference scene files (fidelity.h).
#include "fidelity/fidelity.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include "common/error.h"
#include "common/paths.h"
#include "common/rng.h"
#include "tasks/jaco_world.h"
#include "tasks/walker_common.h"

namespace sb::fidelity {
namespace {

constexpr int kCompared = 9;  // walker qpos 9; Jaco arm joints 9

struct MjDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
  void operator()(mjData* d) const { mj_deleteData(d); }
};

std::string SceneFile(Robot robot) {
  return robot == Robot::kWalker ? "walker_v1.xml" : "jaco_pick.xml";
}

// How far a joint at q is past [lower, upper] (0 inside).
double Overshoot(double q, double lower, double upper) {
  return std::max({0.0, q - upper, lower - q});
}

// Our side: a world that steps env steps and reports the compared joints (MuJoCo's layout).
class BulletSide {
 public:
  explicit BulletSide(Robot robot) : robot_(robot) {
    if (robot == Robot::kWalker) {
      walker_ = std::make_unique<tasks::WalkerWorld>(tasks::WalkerSceneSpec{});
      walker_->ResetModel();
    } else {
      jaco_ = std::make_unique<tasks::JacoWorld>(tasks::JacoScene(tasks::JacoXml::kPick));
      jaco_->ResetModel();
    }
  }
  // back to the default pose (a reset is history-free: docs/physics.md, Determinism)
  void Reset() {
    if (walker_)
      walker_->ResetModel();
    else
      jaco_->ResetModel();
  }
  int nu() const { return robot_ == Robot::kWalker ? tasks::kWalkerNu : tasks::kJacoNu; }
  Eigen::VectorXd FullQpos() const { return walker_ ? walker_->sim().qpos() : jaco_->qpos(); }
  Eigen::VectorXd Joints() const { return FullQpos().head(kCompared); }
  bool Step(const Eigen::VectorXd& ctrl) {
    return walker_ ? walker_->Simulate(ctrl) : jaco_->Simulate(ctrl);
  }
  int substeps() const { return walker_ ? tasks::kWalkerSubsteps : jaco_->substeps(); }
  double substep() const { return (walker_ ? walker_->sim() : jaco_->sim()).config().substep; }
  const physics::RobotModel& model() const {
    return (walker_ ? walker_->sim() : jaco_->sim()).robot();
  }
  // Deepest limit overshoot of the compared joints, by our model's limits.
  double LimitOvershoot() const {
    const physics::RobotModel& m = model();
    const Eigen::VectorXd q = sim().qpos();
    double worst = 0.0;
    for (int d = 0; d < static_cast<int>(m.dof_joints.size()); ++d) {
      const physics::JointSpec& j = m.joints[m.dof_joints[d]];
      if (j.limited) worst = std::max(worst, Overshoot(q[d], j.lower, j.upper));
    }
    return worst;
  }

 private:
  const physics::Simulation& sim() const { return walker_ ? walker_->sim() : jaco_->sim(); }
  Robot robot_;
  std::unique_ptr<tasks::WalkerWorld> walker_;
  std::unique_ptr<tasks::JacoWorld> jaco_;
};

}  // namespace

std::string RobotName(Robot robot) { return robot == Robot::kWalker ? "walker" : "jaco"; }

std::vector<TorquePattern> StandardPatterns(Robot robot, int env_steps) {
  const bool jaco = robot == Robot::kJaco;
  const int nu = jaco ? tasks::kJacoNu : tasks::kWalkerNu;
  std::vector<TorquePattern> out;
  auto constant = [&](const std::string& name, const Eigen::VectorXd& u) {
    out.push_back({name, std::vector<Eigen::VectorXd>(env_steps, u)});
  };
  constant("gravity", Eigen::VectorXd::Zero(nu));
  // each joint alone (the wrist probe: joint 5 at 0.3)
  const double single = jaco ? 0.3 : 0.5;
  for (int j = 0; j < (jaco ? 6 : nu); ++j) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(nu);
    u[j] = single;
    constant("joint" + std::to_string(j + 1), u);
  }
  if (jaco) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(nu);
    u.tail(3).setConstant(0.5);
    constant("fingers_close", u);
  } else {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(nu);
    u[2] = u[5] = 1.0;  // both feet driven into their upper limit
    constant("feet_to_limit", u);
  }
  Eigen::VectorXd alternating(nu);
  for (int j = 0; j < nu; ++j) alternating[j] = (j % 2 == 0 ? 1.0 : -1.0);
  constant("all_0.3", 0.3 * alternating);
  constant("all_full", alternating);
  TorquePattern sine{"sine", {}};
  for (int t = 0; t < env_steps; ++t) {
    Eigen::VectorXd u(nu);
    for (int j = 0; j < nu; ++j) u[j] = 0.8 * std::sin(2.0 * M_PI * t / 10.0 + j);
    sine.ctrl.push_back(u);
  }
  out.push_back(sine);
  for (int seed = 1; seed <= 3; ++seed) {
    Rng rng(seed);
    TorquePattern random{"random_s" + std::to_string(seed), {}};
    for (int t = 0; t < env_steps; ++t) {
      Eigen::VectorXd u(nu);
      for (int j = 0; j < nu; ++j) u[j] = rng.Uniform(-1.0, 1.0);
      random.ctrl.push_back(u);
    }
    out.push_back(random);
  }
  return out;
}

std::string ReferenceMjcfDir() {
  std::string dir;
  if (const char* env = std::getenv("SKILLBRIDGE_REFERENCE_MJCF"); env && *env)
    dir = env;
  else
    dir = (std::filesystem::path(RepoRoot()) / ".." / "shared" / "reference" / "mjcf")
              .lexically_normal()
              .string();
  for (const char* file : {"walker_v1.xml", "jaco_pick.xml"})
    if (!std::filesystem::exists(std::filesystem::path(dir) / file))
      throw InputError(dir + ": reference scene " + file +
                       " not found (set SKILLBRIDGE_REFERENCE_MJCF to the directory of the "
                       "authors' MJCF files)");
  return dir;
}

struct Comparison::Impl {
  Robot robot;
  std::string path;
  std::unique_ptr<mjModel, MjDeleter> m;
  std::unique_ptr<mjData, MjDeleter> d;
  BulletSide ours;
  Impl(Robot r, std::string p, mjModel* model)
      : robot(r), path(std::move(p)), m(model), d(mj_makeData(model)), ours(r) {}
};

Comparison::Comparison(Robot robot, const std::string& mjcf_dir) {
  const std::string path = (std::filesystem::path(mjcf_dir) / SceneFile(robot)).string();
  char error[1000] = "";
  mjModel* model = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  if (!model) throw InputError(path + ": MuJoCo cannot load it: " + error);
  impl_ = std::make_unique<Impl>(robot, path, model);
  const mjModel* m = impl_->m.get();
  const BulletSide& ours = impl_->ours;
  SB_CHECK(m->nu == ours.nu(), path << ": " << m->nu << " actuators, ours " << ours.nu());
  SB_CHECK(std::abs(m->opt.timestep - ours.substep()) < 1e-12,
           path << ": timestep " << m->opt.timestep << ", ours " << ours.substep());
  SB_CHECK(ours.FullQpos().size() == m->nq,
           path << ": nq " << m->nq << ", ours " << ours.FullQpos().size());
}

Comparison::~Comparison() = default;

PatternResult Comparison::Run(const TorquePattern& pattern) {
  const Robot robot = impl_->robot;
  const mjModel* m = impl_->m.get();
  mjData* d = impl_->d.get();
  BulletSide& ours = impl_->ours;
  // the same start: our default pose, written into MuJoCo's layout (which it shares)
  ours.Reset();
  const Eigen::VectorXd q0 = ours.FullQpos();
  mj_resetData(m, d);
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = q0[i];
  mj_forward(m, d);

  PatternResult r;
  r.robot = RobotName(robot);
  r.pattern = pattern.name;
  r.env_steps = static_cast<int>(pattern.ctrl.size());
  for (int j = 0; j < kCompared; ++j)
    r.joint_names.push_back(mj_id2name(m, mjOBJ_JOINT, j) ? mj_id2name(m, mjOBJ_JOINT, j)
                                                          : "joint" + std::to_string(j));
  Eigen::VectorXd sum_sq = Eigen::VectorXd::Zero(kCompared);
  for (const Eigen::VectorXd& u : pattern.ctrl) {
    SB_CHECK(u.size() == m->nu, "pattern '" << pattern.name << "': " << u.size() << " controls");
    for (int a = 0; a < m->nu; ++a) d->ctrl[a] = u[a];
    for (int s = 0; s < ours.substeps(); ++s) mj_step(m, d);
    ours.Step(u);
    const Eigen::VectorXd diff =
        ours.Joints() - Eigen::Map<const Eigen::VectorXd>(d->qpos, kCompared);
    sum_sq += diff.cwiseAbs2();
    r.max_abs = std::max(r.max_abs, diff.cwiseAbs().maxCoeff());
    for (int j = 0; j < m->njnt; ++j)
      if (m->jnt_limited[j])
        r.mujoco_limit_overshoot = std::max(
            r.mujoco_limit_overshoot,
            Overshoot(d->qpos[m->jnt_qposadr[j]], m->jnt_range[2 * j], m->jnt_range[2 * j + 1]));
    r.bullet_limit_overshoot = std::max(r.bullet_limit_overshoot, ours.LimitOvershoot());
  }
  const double n = std::max(1, r.env_steps);
  r.rms = std::sqrt(sum_sq.sum() / (n * kCompared));
  for (int j = 0; j < kCompared; ++j) r.joint_rms.push_back(std::sqrt(sum_sq[j] / n));
  r.worst_joint = static_cast<int>(std::max_element(r.joint_rms.begin(), r.joint_rms.end()) -
                                   r.joint_rms.begin());
  return r;
}

PatternResult Compare(Robot robot, const TorquePattern& pattern, const std::string& mjcf_dir) {
  return Comparison(robot, mjcf_dir).Run(pattern);
}

}  // namespace sb::fidelity
