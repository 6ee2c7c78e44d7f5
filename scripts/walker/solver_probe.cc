// Does the walker's contact depend on the solver's iteration count? A crouch-and-extend torque
// profile from the default pose (0.2 s crouch, 0.15 s full extension, then zero torque; the feet
// do not leave the floor) at 5 to 200 iterations: the torso's highest point after the crouch and
// the deepest contact (docs/learning_results.md, "walker-jump: what was found").
// Not part of the CMake build. Build and run from the repository root after scripts/build.sh:
//   g++ -O2 -std=c++20 -DBT_USE_DOUBLE_PRECISION -I src -I . -I build/generated \
//     -I /usr/include/eigen3 -I /usr/include/bullet scripts/walker/solver_probe.cc \
//     build/libsb_physics.a build/libsb_common.a \
//     $(pkg-config --libs bullet-float64 urdfdom tinyxml) -lassimp -o /tmp/solver_probe
//   /tmp/solver_probe robots/walker2d/walker2d.urdf
#include <algorithm>
#include <cstdio>

#include "physics/simulation.h"
#include "physics/urdf_loader.h"
using namespace sb::physics;
int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s WALKER_URDF\n", argv[0]);
    return 2;
  }
  const RobotModel model = LoadUrdfFile(argv[1]);
  for (int iters : {5, 10, 20, 50, 200}) {
    SimConfig c;
    c.solver_iterations = iters;
    Simulation sim(c);
    sim.AddRobot(model);
    Surface floor;
    floor.friction = 0.7;
    sim.AddPlane("floor", floor);
    double zmax = 0, pen = 0;
    for (int t = 0; t < 400; ++t) {
      Eigen::VectorXd u = Eigen::VectorXd::Zero(6);
      // 0-0.2 s crouch (hips flex, knees flex), 0.2-0.35 s extend hard, then hold
      if (t < 100) {
        u << 0.6, -0.9, 0.3, 0.6, -0.9, 0.3;
      } else if (t < 175) {
        u << -1, 1, -1, -1, 1, -1;
      }
      sim.SetControl(u);
      sim.Substep();
      if (t > 100) zmax = std::max(zmax, sim.qpos()[1]);
      for (const Contact& k : sim.contacts()) pen = std::min(pen, k.depth);
    }
    std::printf("iterations %3d: highest torso z %.4f m, deepest contact %.5f m\n", iters, zmax,
                pen);
  }
}
