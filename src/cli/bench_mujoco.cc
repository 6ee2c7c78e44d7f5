// The MuJoCo side of `skillbridge bench physics`: our URDF, exported to MJCF, stepped by
// Debian's MuJoCo 2.2.2 with the same controls as Bullet.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli/bench_physics.h"
#include "common/error.h"
#include "physics/mjcf_export.h"

#ifdef SB_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace sb::cli {

#ifdef SB_HAVE_MUJOCO
bool HaveMujoco() { return true; }

PhysicsBenchResult BenchMujoco(const physics::RobotModel& model, const std::string& integrator,
                               const PhysicsBenchConfig& config) {
  physics::MjcfOptions options;
  options.integrator = integrator;
  const std::string xml = physics::ExportMjcf(model, options);
  const std::string path =
      (std::filesystem::temp_directory_path() / ("skillbridge_bench_" + model.name + ".xml"))
          .string();
  std::ofstream(path) << xml;
  char error[1024] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  std::remove(path.c_str());
  if (!m)
    throw InputError("bench: MuJoCo rejected the exported model of '" + model.name + "': " + error);
  mjData* d = mj_makeData(m);
  const auto controls =
      SmoothNoiseControls(config.warmup + config.substeps, m->nu, config.hold, config.seed);

  PhysicsBenchResult result{model.name, "mujoco", integrator, m->opt.timestep};
  std::vector<double> rates;
  double contacts = 0;
  for (int r = 0; r < config.repeats; ++r) {
    mj_resetDataKeyframe(m, d, 0);
    for (int i = 0; i < config.warmup; ++i) {
      for (int u = 0; u < m->nu; ++u) d->ctrl[u] = controls[i][u];
      mj_step(m, d);
    }
    contacts = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int i = config.warmup; i < config.warmup + config.substeps; ++i) {
      for (int u = 0; u < m->nu; ++u) d->ctrl[u] = controls[i][u];
      mj_step(m, d);
      contacts += d->ncon;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    rates.push_back(config.substeps / seconds);
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  SetMeasured(rates, contacts / config.substeps, &result);
  return result;
}
#else
bool HaveMujoco() { return false; }
PhysicsBenchResult BenchMujoco(const physics::RobotModel&, const std::string&,
                               const PhysicsBenchConfig&) {
  throw InputError("bench: built without MuJoCo (install libmujoco-dev and rebuild)");
}
#endif

}  // namespace sb::cli
