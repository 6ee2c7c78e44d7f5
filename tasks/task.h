#pragma once
// What every task factory takes, and the optional simulation view some callers (replay, render,
// bench) need beyond the Env contract.
#include <string>
#include <vector>

#include "env/config.h"
#include "physics/simulation.h"

namespace sb::tasks {

struct TaskOptions {
  // Complex tasks: the reference's dense shaped reward instead of the paper's sparse +1 per
  // sub-goal (tasks.md 4.6-4.8 sparse_reward). Primitives are always dense.
  bool dense_reward = false;
  // false: every episode starts from the model's default pose (qpos0, zero velocity), with no
  // reset noise, no random pre-steps, no random external forces, nominal obstacle positions and
  // fixed choices (Patrol starts forward; the obstacle course is curb, curb, curb, ceiling,
  // ceiling). The seed then changes nothing.
  bool randomize = true;
  // Applied to the task's Config (its Visit list); an unknown key is an InputError.
  std::vector<env::ConfigOverride> overrides;
};

// Implemented by tasks built on a physics::Simulation.
class SimulatedTask {
 public:
  virtual ~SimulatedTask() = default;
  virtual const physics::Simulation& simulation() const = 0;
  // Every Config field with its value, in Visit order.
  virtual std::vector<env::ConfigField> DescribeConfig() const = 0;
  // The names of StepInfo::reward_terms, fixed for the task and its options.
  virtual std::vector<std::string> RewardTermNames() const = 0;
  // Puts the robot in a given joint state mid-episode (Gymnasium's set_state: tests and
  // analysis); qpos (nq) and qvel (nv) must be finite.
  virtual void SetRobotState(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel) = 0;
};

}  // namespace sb::tasks
