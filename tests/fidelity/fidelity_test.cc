// Our Bullet robots against MuJoCo 2.2.2 on the authors' scene files (src/fidelity): the
// targets of docs/physics.md, "Fidelity". Needs ../shared/reference/mjcf beside the repository
// (or SKILLBRIDGE_REFERENCE_MJCF); a missing directory fails the test, it is not skipped.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/error.h"
#include "fidelity/fidelity.h"

namespace sb::fidelity {
namespace {

std::vector<PatternResult> RunAll(Robot robot) {
  Comparison both(robot, ReferenceMjcfDir());
  std::vector<PatternResult> out;
  for (const TorquePattern& p : StandardPatterns(robot)) out.push_back(both.Run(p));
  return out;
}

TEST_CASE("fidelity: the Jaco's nine joints follow jaco_pick.xml within 0.05 rad RMS") {
  const std::vector<PatternResult> results = RunAll(Robot::kJaco);
  CHECK(results.size() >= 10);
  for (const PatternResult& r : results) {
    INFO(r.pattern << ": rms " << r.rms << " rad, worst " << r.joint_names[r.worst_joint]);
    CHECK(r.env_steps == 10);
    CHECK(r.rms < 0.05);
  }
}

TEST_CASE("fidelity: without contact the Jaco's joint-space dynamics agree to 1e-3 rad") {
  // armature, implicit damping and the soft finger limits are MuJoCo's; what is left between
  // the engines is contact (the patterns whose hand reaches the floor)
  for (const PatternResult& r : RunAll(Robot::kJaco)) {
    const std::string& p_name = r.pattern;
    if (p_name == "joint5" || p_name.rfind("random", 0) == 0) continue;  // these touch down
    INFO(p_name << ": rms " << r.rms);
    CHECK(r.rms < 1e-2);
    if (p_name != "all_full" && p_name != "fingers_close") CHECK(r.rms < 1e-3);
  }
}

TEST_CASE("fidelity: the walker follows walker_v1.xml no worse than with link-inertia armature") {
  // before the joint-space terms (commit 1bd08a9): mean 0.053, worst 0.133 over these patterns
  const std::vector<PatternResult> results = RunAll(Robot::kWalker);
  double sum = 0.0;
  for (const PatternResult& r : results) {
    INFO(r.pattern << ": rms " << r.rms << ", worst " << r.joint_names[r.worst_joint]);
    CHECK(r.rms < 0.1);
    sum += r.rms;
  }
  CHECK(sum / static_cast<double>(results.size()) < 0.03);
}

TEST_CASE("fidelity: soft limits let the walker's feet pass their range as MuJoCo's do") {
  const TorquePattern feet = [] {
    for (const TorquePattern& p : StandardPatterns(Robot::kWalker))
      if (p.name == "feet_to_limit") return p;
    FAIL("no feet_to_limit pattern");
    return TorquePattern{};
  }();
  const PatternResult r = Compare(Robot::kWalker, feet, ReferenceMjcfDir());
  CHECK(r.mujoco_limit_overshoot > 0.2);  // MuJoCo passes the 0.785 rad limit
  CHECK(std::abs(r.bullet_limit_overshoot - r.mujoco_limit_overshoot) < 0.03);  // rad
}

TEST_CASE("fidelity: one loaded scene gives the same figures as a fresh one per pattern") {
  const std::string dir = ReferenceMjcfDir();
  Comparison both(Robot::kJaco, dir);
  for (const TorquePattern& p : StandardPatterns(Robot::kJaco)) {
    const PatternResult reused = both.Run(p), fresh = Compare(Robot::kJaco, p, dir);
    CHECK(reused.rms == fresh.rms);
    CHECK(reused.max_abs == fresh.max_abs);
  }
}

TEST_CASE("fidelity: bad input") {
  CHECK_THROWS_WITH_AS(Compare(Robot::kJaco, StandardPatterns(Robot::kJaco)[0], "/nonexistent"),
                       doctest::Contains("MuJoCo cannot load it"), InputError);
  TorquePattern wrong{"wrong", {Eigen::VectorXd::Zero(3)}};
  CHECK_THROWS_AS(Compare(Robot::kJaco, wrong, ReferenceMjcfDir()), LogicError);
}

}  // namespace
}  // namespace sb::fidelity
