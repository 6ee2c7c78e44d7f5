// skillbridge bench: throughput figures, printed as a table or as JSON lines (--json).
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/bench_physics.h"
#include "cli/commands.h"
#include "common/paths.h"
#include "physics/urdf_loader.h"

namespace sb::cli {
namespace {

struct BenchPhysicsArgs {
  std::string robot = "walker2d";
  PhysicsBenchConfig config;
  bool json = false;
  bool no_mujoco = false;
  std::string engine = "all";  // all | bullet | mujoco-euler | mujoco-rk4
};

void RunBenchPhysics(const BenchPhysicsArgs& args) {
  const physics::RobotModel model =
      physics::LoadUrdfFile(RepoPath("robots/" + args.robot + "/" + args.robot + ".urdf"));
  std::vector<PhysicsBenchResult> results{BenchBullet(model, args.config)};
  if (!args.no_mujoco && HaveMujoco())
    for (const char* integrator : {"Euler", "RK4"})
      results.push_back(BenchMujoco(model, integrator, args.config));
  const double bullet = results.front().substeps_per_s_median;
  if (args.json) {
    for (const auto& r : results)
      std::cout << nlohmann::json{{"robot", r.robot},
                                  {"engine", r.engine},
                                  {"integrator", r.integrator},
                                  {"substep_s", r.substep_s},
                                  {"substeps_per_s", r.substeps_per_s_median},
                                  {"substeps_per_s_min", r.substeps_per_s_min},
                                  {"substeps_per_s_max", r.substeps_per_s_max},
                                  {"us_per_substep", 1e6 / r.substeps_per_s_median},
                                  {"contacts_per_substep", r.contacts_per_substep},
                                  {"bullet_ratio",
                                   bullet > 0 ? nlohmann::json(bullet / r.substeps_per_s_median)
                                              : nlohmann::json()},
                                  {"threads", 1},
                                  {"precision", "double"},
                                  {"substeps", args.config.substeps},
                                  {"repeats", args.config.repeats}}
                       .dump()
                << "\n";
    return;
  }
  std::cout << "bench physics: robot " << args.robot << ", " << args.config.substeps
            << " substeps x " << args.config.repeats
            << " repeats, one thread, double precision, smooth-noise controls (seed "
            << args.config.seed << ")\n";
  std::cout << std::left << std::setw(8) << "engine" << std::setw(22) << "integrator" << std::right
            << std::setw(14) << "substeps/s" << std::setw(12) << "min" << std::setw(12) << "max"
            << std::setw(10) << "us/sub" << std::setw(10) << "contacts" << std::setw(16)
            << "bullet/this"
            << "\n";
  for (const auto& r : results)
    std::cout << std::left << std::setw(8) << r.engine << std::setw(22) << r.integrator
              << std::right << std::fixed << std::setprecision(0) << std::setw(14)
              << r.substeps_per_s_median << std::setw(12) << r.substeps_per_s_min << std::setw(12)
              << r.substeps_per_s_max << std::setprecision(2) << std::setw(10)
              << 1e6 / r.substeps_per_s_median << std::setw(10) << r.contacts_per_substep
              << std::setw(16) << bullet / r.substeps_per_s_median << "\n";
  if (!HaveMujoco()) std::cout << "(MuJoCo not available in this build: no baseline)\n";
}

}  // namespace

void AddBenchCommand(CLI::App& app) {
  auto* bench = app.add_subcommand(
      "bench", "Benchmarks: throughput (physics, env, render) and fidelity against MuJoCo");
  bench->require_subcommand(1);
  auto args = std::make_shared<BenchPhysicsArgs>();
  auto* physics =
      bench->add_subcommand("physics", "Robot substeps per second on Bullet, next to MuJoCo 2.2.2");
  physics->add_option("--robot", args->robot, "Robot under robots/")->capture_default_str();
  physics->add_option("--substeps", args->config.substeps, "Timed substeps per repeat")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  physics->add_option("--repeats", args->config.repeats, "Repeats (min/median/max)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  physics->add_option("--seed", args->config.seed, "Seed of the control noise")
      ->capture_default_str();
  physics->add_flag("--json", args->json, "One JSON object per engine and integrator");
  physics->add_flag("--no-mujoco", args->no_mujoco, "Skip the MuJoCo baseline");
  physics->add_option("--engine", args->engine, "Run one engine only")
      ->check(CLI::IsMember({"all", "bullet", "mujoco-euler", "mujoco-rk4"}))
      ->capture_default_str();
  physics->callback([args] { RunBenchPhysics(*args); });
  AddBenchEnvCommand(*bench);
  AddBenchRenderCommand(*bench);
  AddBenchFidelityCommand(*bench);
}

}  // namespace sb::cli
