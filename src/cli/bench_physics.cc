#include "cli/bench_physics.h"

#include <algorithm>
#include <chrono>

#include "common/rng.h"
#include "physics/simulation.h"

namespace sb::cli {

std::vector<Eigen::VectorXd> SmoothNoiseControls(int count, int nu, int hold, uint64_t seed) {
  Rng rng(seed);
  std::vector<Eigen::VectorXd> out;
  out.reserve(count);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(nu);
  for (int t = 0; t < count; ++t) {
    if (t % hold == 0)
      for (int i = 0; i < nu; ++i)
        u[i] = std::clamp(0.9 * u[i] + 0.45 * rng.Uniform(-1, 1), -1.0, 1.0);
    out.push_back(u);
  }
  return out;
}

Spread SpreadOf(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return {values.front(), values[values.size() / 2], values.back()};
}

void SetMeasured(const std::vector<double>& rates, double contacts_per_substep,
                 PhysicsBenchResult* result) {
  const Spread s = SpreadOf(rates);
  result->substeps_per_s_min = s.min;
  result->substeps_per_s_median = s.median;
  result->substeps_per_s_max = s.max;
  result->contacts_per_substep = contacts_per_substep;
}

PhysicsBenchResult BenchBullet(const physics::RobotModel& model, const PhysicsBenchConfig& config) {
  physics::Simulation sim;
  sim.AddRobot(model);
  physics::Surface floor;
  floor.friction = 0.7;
  sim.AddPlane("floor", floor);
  const auto controls =
      SmoothNoiseControls(config.warmup + config.substeps, sim.nu(), config.hold, config.seed);
  const physics::SimState initial = sim.SaveState();

  PhysicsBenchResult result{model.name, "bullet", "semi-implicit-euler", sim.config().substep};
  std::vector<double> rates;
  double contacts = 0;
  for (int r = 0; r < config.repeats; ++r) {
    sim.RestoreState(initial);
    for (int i = 0; i < config.warmup; ++i) {
      sim.SetControl(controls[i]);
      sim.Substep();
    }
    contacts = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int i = config.warmup; i < config.warmup + config.substeps; ++i) {
      sim.SetControl(controls[i]);
      sim.Substep();
      contacts += static_cast<double>(sim.contacts().size());
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    rates.push_back(config.substeps / seconds);
  }
  SetMeasured(rates, contacts / config.substeps, &result);
  return result;
}

}  // namespace sb::cli
