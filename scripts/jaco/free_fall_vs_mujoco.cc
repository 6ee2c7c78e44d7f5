// The free Jaco arm falling from qpos = 0 under gravity with zero controls, no floor, no
// contact: skillbridge's Bullet simulation vs MuJoCo 2.2.2 stepping the same RobotModel exported
// to MJCF (physics/mjcf_export.h), Euler, 0.002 s. Prints the largest joint-angle difference
// every 10 substeps, for the URDF's armature (0.01 kg m^2) and for overrides given on the command
// line. A pure dynamics check: with no contacts the two should agree to integrator differences.
//
// Not part of the CMake build (from the repository root, after building sb_physics):
//   g++ -std=c++20 -O2 -Isrc -I/usr/include/eigen3 $(pkg-config --cflags bullet-float64) \
//     scripts/jaco/free_fall_vs_mujoco.cc BUILD/libsb_physics.a BUILD/libsb_common.a \
//     $(pkg-config --libs bullet-float64 urdfdom tinyxml) -lassimp -lmujoco -o /tmp/free_fall
//   /tmp/free_fall robots/jaco/jaco.urdf [ARMATURE ...]
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "physics/mjcf_export.h"
#include "physics/simulation.h"
#include "physics/urdf_loader.h"

namespace sp = sb::physics;

int Run(const std::string& urdf, double armature, bool override_armature) {
  sp::RobotModel m = sp::LoadUrdfFile(urdf);
  if (override_armature)
    for (sp::JointSpec& j : m.joints)
      if (j.type != sp::JointType::kFixed) j.armature = armature;
  sp::MjcfOptions o;
  o.add_floor = false;
  const std::string path = (std::filesystem::temp_directory_path() / "free_fall.xml").string();
  std::ofstream(path) << sp::ExportMjcf(m, o);
  char error[1000] = "";
  mjModel* mm = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  std::filesystem::remove(path);
  if (!mm) {
    std::printf("MuJoCo: %s\n", error);
    return 1;
  }
  mjData* d = mj_makeData(mm);
  sp::SimConfig c;  // Bullet: the default substep 0.002 s
  sp::Simulation sim(c);
  sim.AddRobot(m);
  std::printf(
      "| armature (kg m^2) | substep | t (s) | max abs joint difference (rad) | at joint (1-9) | "
      "joint 2: MuJoCo | "
      "Bullet |\n"
      "|---|---|---|---|---|---|---|\n");
  for (int i = 1; i <= 40; ++i) {
    mj_step(mm, d);
    if (!sim.Substep()) {
      std::printf("| %.3g | %d | | Bullet diverged | | | |\n", override_armature ? armature : 0.01,
                  i);
      break;
    }
    if (i % 10 == 0) {
      double e = 0;
      int worst = 0;
      for (int k = 0; k < mm->nq; ++k)
        if (std::abs(d->qpos[k] - sim.qpos()[k]) > e) {
          e = std::abs(d->qpos[k] - sim.qpos()[k]);
          worst = k;
        }
      std::printf("| %.3g | %d | %.3f | %.2e | %d | %.6f | %.6f |\n",
                  override_armature ? armature : m.joints[m.dof_joints[0]].armature, i, d->time, e,
                  worst + 1, d->qpos[1], sim.qpos()[1]);
    }
  }
  std::printf("\n");
  mj_deleteData(d);
  mj_deleteModel(mm);
  return 0;
}

int main(int argc, char** argv) {
  const std::string urdf = argc > 1 ? argv[1] : "robots/jaco/jaco.urdf";
  int rc = Run(urdf, 0.0, false);
  for (int a = 2; a < argc; ++a) rc |= Run(urdf, std::atof(argv[a]), true);
  return rc;
}
