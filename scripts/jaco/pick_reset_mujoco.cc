// How often the reference's reset of JacoPick (tasks.md 7.1) disturbs the box, in MuJoCo 2.2.2
// on jaco_pick.xml: qpos = qpos0 + U(+-0.01), qvel = U(+-0.01); the box placed at
// (0.5 + U(0, 0.1), 0.2 + U(0, 0.1), 0.03) with quaternion (1, 0, 0, 0) + U(+-0.01)^4 and
// velocity U(+-0.01)^6; then 10 steps of U(-1, 1)^9 actions, 4 substeps each. "Disturbed" is
// scripts/jaco/pick_reset_disturbance.py's rule for skillbridge's reset: the box more than 2 mm
// from where it was placed, or turned (normalised w below 0.999). The random numbers are this
// probe's own (std::mt19937_64), so it gives the rate, not the reference's episodes.
//
// Not part of the CMake build. From the repository root:
//   g++ -O2 -std=c++17 scripts/jaco/pick_reset_mujoco.cc -lmujoco -o /tmp/pick_reset_mujoco
//   /tmp/pick_reset_mujoco ../shared/reference/mjcf/jaco_pick.xml [EPISODES=1000] [SEED=7]
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "mujoco_load.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s jaco_pick.xml [EPISODES] [SEED]\n", argv[0]);
    return 2;
  }
  mjModel* m = LoadOrDie(argv[1]);
  if (m->nq != 16 || m->nv != 15 || m->nu != 9) {
    std::fprintf(stderr, "%s: expected nq 16, nv 15, nu 9 (the arm and the box)\n", argv[1]);
    return 2;
  }
  mjData* d = mj_makeData(m);
  const int episodes = argc > 2 ? std::atoi(argv[2]) : 1000;
  std::mt19937_64 gen(argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 7);
  std::uniform_real_distribution<double> sym(-1.0, 1.0), unit(0.0, 1.0);
  const std::vector<double> qpos0(m->qpos0, m->qpos0 + m->nq);
  int disturbed = 0, moved_1cm = 0;
  for (int e = 0; e < episodes; ++e) {
    mj_resetData(m, d);
    for (int i = 0; i < m->nq; ++i) d->qpos[i] = qpos0[i] + 0.01 * sym(gen);
    for (int i = 0; i < m->nv; ++i) d->qvel[i] = 0.01 * sym(gen);
    const double x0 = 0.5 + 0.1 * unit(gen), y0 = 0.2 + 0.1 * unit(gen);
    d->qpos[9] = x0;
    d->qpos[10] = y0;
    d->qpos[11] = 0.03;
    d->qpos[12] = 1.0 + 0.01 * sym(gen);
    for (int i = 13; i < 16; ++i) d->qpos[i] = 0.01 * sym(gen);
    for (int i = 9; i < 15; ++i) d->qvel[i] = 0.01 * sym(gen);
    mj_forward(m, d);
    for (int step = 0; step < 10; ++step) {
      for (int a = 0; a < m->nu; ++a) d->ctrl[a] = sym(gen);
      for (int k = 0; k < 4; ++k) mj_step(m, d);
    }
    const double dx = d->qpos[9] - x0, dy = d->qpos[10] - y0, dz = d->qpos[11] - 0.03;
    const double moved = std::sqrt(dx * dx + dy * dy + dz * dz);
    double norm = 0.0;
    for (int i = 12; i < 16; ++i) norm += d->qpos[i] * d->qpos[i];
    const bool turned = std::fabs(d->qpos[12]) / std::sqrt(norm) < 0.999;
    disturbed += moved > 0.002 || turned;
    moved_1cm += moved > 0.01;
  }
  std::printf("MuJoCo %s, %d resets: box disturbed %d (%.3f), moved more than 1 cm %d (%.3f)\n",
              argv[1], episodes, disturbed, double(disturbed) / episodes, moved_1cm,
              double(moved_1cm) / episodes);
  mj_deleteData(d);
  mj_deleteModel(m);
}
