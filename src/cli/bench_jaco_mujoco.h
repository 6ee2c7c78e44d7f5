#pragma once
// The MuJoCo baseline of `skillbridge bench env` for the Jaco tasks: the task's scene (our
// URDF exported to MJCF with its collision primitives, the cube or ball as a free body, the wall
// of hit/serve, the reference's options of tasks.md 5.2) stepped by MuJoCo 2.2.2, next to the
// same scene in our Bullet simulation (JacoWorld) without the task layer, and the full task env.
// The scenes start from the task's first reset state, take the same actions for 4 substeps of
// 0.002 s per env step, and restart from that state every episode limit; the env resets itself
// at its episode ends. The three alternate repeat by repeat and are timed in thread CPU time.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "cli/bench_physics.h"

namespace sb::cli {

struct JacoBaseline {
  std::string task;
  // env steps (4 substeps each) per thread-CPU second, over the repeats
  Spread env{0, 0, 0};           // the task env (Bullet)
  Spread bullet_scene{0, 0, 0};  // the Bullet scene alone (no task layer)
  Spread mujoco{0, 0, 0};        // the MuJoCo scene (our model exported)
  // MuJoCo on the authors' own scene file (mesh collision geometry), when
  // ../shared/reference/mjcf is there (reference_file empty otherwise)
  std::string reference_file;
  Spread mujoco_reference{0, 0, 0};
  double mujoco_contacts = 0;  // mean active contacts per substep
  double bullet_contacts = 0;  // mean active contacts after each env step's last substep
  int mujoco_warnings = 0;     // MuJoCo warnings raised over all repeats (instabilities)
  int mujoco_nq = 0, mujoco_ngeom = 0;
};

// True for a task whose robot is the Jaco.
bool IsJacoTask(const std::string& task);

// Times both scenes; `actions` has at least warmup + steps rows of the task's act_dim.
// Throws InputError when built without MuJoCo or for a task that is not a Jaco task.
JacoBaseline BenchJacoBaseline(const std::string& task, const std::vector<Eigen::VectorXd>& actions,
                               int warmup, int steps, int repeats, uint64_t seed);

// Text lines under bench env's, with the ratios to MuJoCo.
void PrintJacoBaseline(const JacoBaseline& b, std::ostream& out);
// The same as JSON fields (prefixed jaco_), added to `out`.
void AddJacoBaseline(const JacoBaseline& b, nlohmann::json* out);

}  // namespace sb::cli
