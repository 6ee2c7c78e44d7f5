#pragma once
// Dynamics fidelity against the reference: the same start, the same controls, the same substep,
// once in our Bullet world and once in MuJoCo 2.2.2 on the authors' own scene file
// (../shared/reference/mjcf), and how far the joints part (docs/physics.md, "Fidelity").
//
// Robots and scenes: the walker in walker_v1.xml against WalkerWorld (the v1 scene), the Jaco in
// jaco_pick.xml against JacoWorld's pick scene. Both start from the model's default pose (the
// task's reset without noise: qpos0, zero velocity) and hold each env step's control for the
// env step's substeps. The figure of merit is the root mean square of the joint differences over
// every env step and compared joint (the walker's nine qpos, the Jaco's nine arm joints).
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace sb::fidelity {

enum class Robot { kWalker, kJaco };
std::string RobotName(Robot robot);  // "walker", "jaco"

// A control sequence: one control vector per env step, within the control range [-1, 1].
struct TorquePattern {
  std::string name;
  std::vector<Eigen::VectorXd> ctrl;
};

// The patterns `bench fidelity` and the tests run: gravity alone, each joint alone, the fingers
// closing (Jaco), everything at once, sinusoids and seeded uniform random controls.
std::vector<TorquePattern> StandardPatterns(Robot robot, int env_steps = 10);

struct PatternResult {
  std::string robot, pattern;
  int env_steps = 0;
  double rms = 0.0;                      // rad | m, over steps and joints
  std::vector<std::string> joint_names;  // compared joints, MuJoCo's order
  std::vector<double> joint_rms;         // per joint, over steps
  int worst_joint = -1;                  // index into joint_names
  double max_abs = 0.0;                  // largest single difference
  // MuJoCo's limit overshoot: the deepest any limited joint went past its range (rad | m), and
  // ours (Bullet's limits are hard, MuJoCo's soft).
  double mujoco_limit_overshoot = 0.0, bullet_limit_overshoot = 0.0;
};

// The directory holding the reference scene files: $SKILLBRIDGE_REFERENCE_MJCF if set, else
// <repo>/../shared/reference/mjcf. Throws InputError naming the path if jaco_pick.xml or
// walker_v1.xml is not there.
std::string ReferenceMjcfDir();

// Both engines' scenes for one robot, loaded once, for running many patterns.
class Comparison {
 public:
  // Throws InputError if MuJoCo cannot load the scene (its message included).
  Comparison(Robot robot, const std::string& mjcf_dir);
  ~Comparison();
  Comparison(const Comparison&) = delete;
  Comparison& operator=(const Comparison&) = delete;
  // Both from the default pose; LogicError for a pattern of the wrong size.
  PatternResult Run(const TorquePattern& pattern);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Runs one pattern on both engines. Throws InputError if MuJoCo cannot load the scene (its
// message included) and LogicError for a pattern of the wrong size.
PatternResult Compare(Robot robot, const TorquePattern& pattern, const std::string& mjcf_dir);

}  // namespace sb::fidelity
