#pragma once
// What the MuJoCo probes in scripts/jaco share (check_against_mujoco.cc, pinch_mujoco.cc): a
// model file loaded or the probe ended with MuJoCo's reason. Included by path, so each probe
// still builds with its one g++ line.
#include <mujoco/mujoco.h>

#include <cstdio>
#include <cstdlib>
#include <string>

inline mjModel* LoadOrDie(const std::string& path) {
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (m == nullptr) {
    std::fprintf(stderr, "cannot load %s: %s\n", path.c_str(), error);
    std::exit(2);
  }
  return m;
}
