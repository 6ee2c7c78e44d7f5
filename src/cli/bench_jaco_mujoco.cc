// bench env's Jaco baseline: the task's scene in MuJoCo 2.2.2 and in our Bullet simulation,
// same start, same actions, same substep (bench_jaco_mujoco.h).
#include "cli/bench_jaco_mujoco.h"

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>

#include "common/error.h"
#include "fidelity/fidelity.h"
#include "physics/mjcf_export.h"
#include "tasks/jaco_world.h"
#include "tasks/registry.h"

#ifdef SB_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace sb::cli {
namespace {

#ifdef SB_HAVE_MUJOCO
// why: the machine is shared; the thread's CPU time does not count the time other processes
// hold the cores, which wall-clock time does (the engines still share caches)
double ThreadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The task's first reset state in MuJoCo's layout (tasks.md 5.3): joints, object pose.
Eigen::VectorXd StartQpos(const std::string& task, uint64_t seed) {
  auto env = tasks::MakeTask(task);
  const Eigen::VectorXd ob = env->Reset(seed);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(tasks::kJacoNq);
  q.head(12) = ob.head(12);  // joints 9, object position 3 (both layouts)
  if (ob.size() == 49)
    q.segment<4>(12) = ob.segment<4>(12);
  else
    q[12] = 1.0;  // the 39-d layout drops the ball's orientation: identity
  return q;
}

// The reference-equivalent MJCF of the scene (tasks.md 5.2, 5.5).
std::string SceneMjcf(const tasks::JacoWorld& world, const Eigen::VectorXd& q0) {
  const tasks::JacoSceneSpec& scene = world.scene();
  physics::MjcfOptions o;
  o.integrator = "Euler";
  o.timestep = world.sim().config().substep;
  o.impratio = 2.0;
  o.geom_margin = 0.001;
  o.floor_friction = 1.0;
  o.nconmax = 500;  // fingers flat on the floor: 6 boxes x 4 contacts each
  o.njmax = 3000;
  if (scene.bouncy_ground) o.floor_solref = {0.02, 0.1};
  physics::MjcfSceneBody object;
  object.name = "box";
  if (scene.object == tasks::JacoObject::kCube) {
    object.shape.type = physics::ShapeType::kBox;
    object.shape.size = physics::Vec3::Constant(tasks::kCubeHalfSize);
    object.mass = tasks::kCubeMass;
    object.friction = 1.0;
  } else {
    object.shape.type = physics::ShapeType::kSphere;
    object.shape.size = physics::Vec3(tasks::kBallRadius, 0, 0);
    object.mass = tasks::kBallMass;
    object.friction = 5.0;
    object.solref = {0.02, 0.1};
  }
  object.X_WB.p = q0.segment<3>(9);
  object.X_WB.q = physics::Quat(q0[12], q0[13], q0[14], q0[15]).normalized();
  o.scene.push_back(object);
  if (scene.target_and_wall) {
    physics::MjcfSceneBody wall;
    wall.name = "wall";
    wall.shape.type = physics::ShapeType::kBox;
    wall.shape.size = physics::Vec3(2.0, 0.1, 1.0);
    wall.solref = {0.02, 0.1};
    wall.X_WB.p = physics::Vec3(0.0, 2.1, 1.0);
    o.scene.push_back(wall);
  }
  return physics::ExportMjcf(world.model(), o);
}

// The full task, reset when an episode ends (as bench env's own loop).
class EnvScene {
 public:
  EnvScene(const std::string& task, uint64_t seed) : env_(tasks::MakeTask(task)), seed_(seed) {}
  void Start() {
    if (!fresh_) env_->Reset(seed_);
    fresh_ = true;
  }
  double Step(const Eigen::VectorXd& a) {
    const env::StepResult r = env_->Step(a);
    fresh_ = false;
    if (r.terminated || r.truncated) {
      env_->Reset(++seed_);
      fresh_ = true;
    }
    return 0.0;  // contacts are not counted here
  }

 private:
  std::unique_ptr<env::Env> env_;
  uint64_t seed_;
  bool fresh_ = false;
};

// The Bullet scene: the task's JacoWorld without the task layer.
class BulletScene {
 public:
  BulletScene(const tasks::JacoSceneSpec& scene, const Eigen::VectorXd& q0)
      : world_(scene), q0_(q0) {}
  void Start() {
    world_.ResetModel();
    world_.SetState(q0_, Eigen::VectorXd::Zero(tasks::kJacoNv));
  }
  // one env step; returns the active contacts after its last substep
  double Step(const Eigen::VectorXd& a) {
    if (!world_.Simulate(a)) Start();  // a diverged episode restarts
    return static_cast<double>(world_.sim().contacts().size());
  }

 private:
  tasks::JacoWorld world_;
  Eigen::VectorXd q0_;
};

// A MuJoCo scene: the exported MJCF (xml text) or a scene file (path).
class MujocoScene {
 public:
  struct FromFile {
    std::string path;
  };
  MujocoScene(const std::string& xml, const Eigen::VectorXd& q0, int substeps)
      : q0_(q0), substeps_(substeps) {
    const std::string path =
        (std::filesystem::temp_directory_path() / "skillbridge_bench_jaco_scene.xml").string();
    std::ofstream(path) << xml;
    Load(path);
    std::remove(path.c_str());
  }
  MujocoScene(const FromFile& file, const Eigen::VectorXd& q0, int substeps)
      : q0_(q0), substeps_(substeps) {
    Load(file.path);
  }
  void Load(const std::string& path) {
    char error[1024] = "";
    m_ = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
    if (!m_) throw InputError(std::string("bench env: MuJoCo rejected the Jaco scene: ") + error);
    d_ = mj_makeData(m_);
    SB_CHECK(m_->nq == q0_.size() && m_->nu == tasks::kJacoNu,
             "bench env: exported Jaco scene has nq " << m_->nq << ", nu " << m_->nu);
  }
  ~MujocoScene() {
    mj_deleteData(d_);
    mj_deleteModel(m_);
  }
  MujocoScene(const MujocoScene&) = delete;
  MujocoScene& operator=(const MujocoScene&) = delete;

  void Start() {
    for (int w = 0; w < mjNWARNING; ++w) warnings_ += d_->warning[w].number;
    mj_resetData(m_, d_);
    for (int i = 0; i < m_->nq; ++i) d_->qpos[i] = q0_[i];
    mj_forward(m_, d_);
  }
  // one env step; returns the mean active contacts over its substeps
  double Step(const Eigen::VectorXd& a) {
    for (int u = 0; u < m_->nu; ++u) d_->ctrl[u] = a[u];
    double contacts = 0;
    for (int s = 0; s < substeps_; ++s) {
      mj_step(m_, d_);
      contacts += d_->ncon;
    }
    return contacts / substeps_;
  }
  int warnings() const { return warnings_; }
  int nq() const { return m_->nq; }
  int ngeom() const { return m_->ngeom; }

 private:
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  Eigen::VectorXd q0_;
  int substeps_;
  int warnings_ = 0;
};

// One timed repeat: warm up, restart, `steps` env steps restarting every `episode`; returns
// env steps per CPU second of this thread and sets *contacts to the mean contacts.
// why: noinline keeps one symbol per scene, whose inclusive instruction count callgrind reports
// (scripts/jaco/bench_jaco_callgrind.sh)
template <class Scene>
[[gnu::noinline]] double TimeRepeat(Scene& scene, const std::vector<Eigen::VectorXd>& actions,
                                    int warmup, int steps, int episode, double* contacts) {
  scene.Start();
  for (int i = 0; i < warmup; ++i) scene.Step(actions[i]);
  scene.Start();
  double n = 0;
  const double start = ThreadSeconds();
  for (int i = 0; i < steps; ++i) {
    if (i > 0 && i % episode == 0) scene.Start();
    n += scene.Step(actions[warmup + i]);
  }
  const double rate = steps / (ThreadSeconds() - start);
  *contacts = n / steps;
  return rate;
}
#endif

}  // namespace

bool IsJacoTask(const std::string& task) { return tasks::FindTask(task).robot == "jaco"; }

JacoBaseline BenchJacoBaseline(const std::string& task, const std::vector<Eigen::VectorXd>& actions,
                               int warmup, int steps, int repeats, uint64_t seed) {
#ifdef SB_HAVE_MUJOCO
  SB_CHECK(static_cast<int>(actions.size()) >= warmup + steps, "bench: too few actions");
  const tasks::JacoSceneSpec scene = tasks::JacoScene(tasks::JacoXmlOf(task));
  const int episode = tasks::FindTask(task).spec({}).max_episode_steps;
  const Eigen::VectorXd q0 = StartQpos(task, seed);
  JacoBaseline b;
  b.task = task;
  BulletScene bullet(scene, q0);
  const tasks::JacoWorld world(scene);
  MujocoScene mujoco(SceneMjcf(world, q0), q0, world.substeps());
  // the authors' scene file, as the reference trains on it (mesh collision geometry)
  std::unique_ptr<MujocoScene> reference;
  try {
    static const char* kFiles[] = {"jaco_pick.xml", "jaco_toss.xml", "jaco_hit.xml",
                                   "jaco_serve.xml"};
    b.reference_file = kFiles[static_cast<int>(tasks::JacoXmlOf(task))];
    reference = std::make_unique<MujocoScene>(
        MujocoScene::FromFile{fidelity::ReferenceMjcfDir() + "/" + b.reference_file}, q0,
        world.substeps());
  } catch (const InputError&) {
    b.reference_file.clear();  // no reference files beside the repository: that row is left out
  }
  // why: the repeats alternate between the engines so that load changes on a shared machine
  // hit both alike
  EnvScene env(task, seed);
  std::vector<double> mj_rates, bt_rates, env_rates, ref_rates;
  for (int r = 0; r < repeats; ++r) {
    double unused = 0;
    env_rates.push_back(TimeRepeat(env, actions, warmup, steps, episode, &unused));
    if (reference)
      ref_rates.push_back(TimeRepeat(*reference, actions, warmup, steps, episode, &unused));
    mj_rates.push_back(TimeRepeat(mujoco, actions, warmup, steps, episode, &b.mujoco_contacts));
    bt_rates.push_back(TimeRepeat(bullet, actions, warmup, steps, episode, &b.bullet_contacts));
  }
  b.env = SpreadOf(env_rates);
  mujoco.Start();  // collects the last repeat's warnings
  b.mujoco = SpreadOf(mj_rates);
  b.bullet_scene = SpreadOf(bt_rates);
  b.mujoco_warnings = mujoco.warnings();
  if (reference) b.mujoco_reference = SpreadOf(ref_rates);
  b.mujoco_nq = mujoco.nq();
  b.mujoco_ngeom = mujoco.ngeom();
  return b;
#else
  throw InputError("bench env: built without MuJoCo (install libmujoco-dev and rebuild)");
#endif
}

void PrintJacoBaseline(const JacoBaseline& b, std::ostream& out) {
  auto line = [&](const char* label, const Spread& r) {
    out << std::setprecision(0) << "    " << std::left << std::setw(21) << label << std::right
        << std::setw(6) << r.median << "  (min " << r.min << ", max " << r.max << ")";
  };
  out << std::fixed << std::setprecision(0)
      << "  Jaco scene, env steps per thread-CPU second (repeats interleaved; MuJoCo 2.2.2 on the "
         "exported scene: Euler, impratio 2, margin 0.001, Newton, pyramidal):\n";
  line("task env (Bullet)", b.env);
  out << "\n";
  line("Bullet scene", b.bullet_scene);
  out << std::setprecision(1) << "  " << b.bullet_contacts << " contacts after each env step\n";
  line("MuJoCo scene", b.mujoco);
  out << std::setprecision(1) << "  " << b.mujoco_contacts << " contacts per substep, "
      << b.mujoco_warnings << " warnings\n"
      << std::setprecision(2) << "    task env / MuJoCo     " << b.env.median / b.mujoco.median
      << "\n    Bullet scene / MuJoCo " << b.bullet_scene.median / b.mujoco.median << "\n";
  if (!b.reference_file.empty()) {
    line(("MuJoCo " + b.reference_file).c_str(), b.mujoco_reference);
    out << "  the authors' scene file (mesh collision)\n"
        << std::setprecision(2) << "    task env / MuJoCo " << b.reference_file << " "
        << b.env.median / b.mujoco_reference.median << "\n";
  }
}

void AddJacoBaseline(const JacoBaseline& b, nlohmann::json* out) {
  (*out)["jaco_timing"] = "thread_cpu";
  (*out)["jaco_env_steps_per_cpu_s"] = b.env.median;
  (*out)["jaco_bullet_scene_steps_per_cpu_s"] = b.bullet_scene.median;
  (*out)["jaco_mujoco_steps_per_cpu_s"] = b.mujoco.median;
  (*out)["jaco_mujoco_steps_per_cpu_s_min"] = b.mujoco.min;
  (*out)["jaco_mujoco_steps_per_cpu_s_max"] = b.mujoco.max;
  (*out)["jaco_mujoco_contacts_per_substep"] = b.mujoco_contacts;
  (*out)["jaco_mujoco_warnings"] = b.mujoco_warnings;
  (*out)["jaco_bullet_scene_contacts"] = b.bullet_contacts;
  (*out)["jaco_env_over_mujoco"] = b.env.median / b.mujoco.median;
  (*out)["jaco_bullet_scene_over_mujoco"] = b.bullet_scene.median / b.mujoco.median;
  if (!b.reference_file.empty()) {
    (*out)["jaco_mujoco_reference_file"] = b.reference_file;
    (*out)["jaco_mujoco_reference_steps_per_cpu_s"] = b.mujoco_reference.median;
    (*out)["jaco_env_over_mujoco_reference"] = b.env.median / b.mujoco_reference.median;
  }
}

}  // namespace sb::cli
