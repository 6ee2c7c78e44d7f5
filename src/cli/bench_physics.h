#pragma once
// Physics throughput: one robot on a plane, stepped with precomputed smooth-noise controls
// (never a constant action: testspeed's rule), the same controls for every engine.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "physics/robot_model.h"

namespace sb::cli {

struct PhysicsBenchConfig {
  int substeps = 20000;  // timed substeps per repeat
  int repeats = 5;       // min / median / max over repeats
  int warmup = 2000;     // substeps before timing
  int hold = 4;          // substeps each control is held (one env step)
  uint64_t seed = 1;
};

struct PhysicsBenchResult {
  std::string robot, engine, integrator;
  double substep_s = 0.002;
  double substeps_per_s_median = 0, substeps_per_s_min = 0, substeps_per_s_max = 0;
  double contacts_per_substep = 0;
};

// Controls for `count` substeps in [-1, 1]^nu, smooth (AR(1) noise), held `hold` substeps each.
std::vector<Eigen::VectorXd> SmoothNoiseControls(int count, int nu, int hold, uint64_t seed);

PhysicsBenchResult BenchBullet(const physics::RobotModel& model, const PhysicsBenchConfig& config);

// True when built against Debian's libmujoco (MuJoCo 2.2.2).
bool HaveMujoco();
// The same robot exported to MJCF and stepped by MuJoCo with `integrator` ("Euler" | "RK4").
PhysicsBenchResult BenchMujoco(const physics::RobotModel& model, const std::string& integrator,
                               const PhysicsBenchConfig& config);

// min, median, max of a sample (copied and sorted).
struct Spread {
  double min, median, max;
};
Spread SpreadOf(std::vector<double> values);

// The spread of the substep rates of the repeats, and the contacts per substep, into result.
void SetMeasured(const std::vector<double>& rates, double contacts_per_substep,
                 PhysicsBenchResult* result);

}  // namespace sb::cli
