#include "physics/urdf_loader.h"

#include <doctest/doctest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "common/error.h"
#include "support/input_error.h"
#include "test_util.h"

using sb::InputError;
using namespace sb::physics;
using sb::physics::testing::LoadWalker;
using sb::physics::testing::RepoPath;

namespace {

using sb::testing::InputErrorOf;

bool Near(double a, double b, double rel = 1e-3) {
  return std::abs(a - b) <= rel * std::max(std::abs(b), 1e-12);
}

}  // namespace

TEST_CASE("walker2d: link masses, inertias, joints and gears match the reference") {
  const RobotModel walker = LoadWalker();
  // compiled by MuJoCo 2.2.2 from walker_v2.xml (docs/reference tasks.md 2.3)
  struct Expected {
    const char* link;
    double mass;
    Vec3 inertia;  // principal moments
  };
  const Expected expected[] = {
      {"torso", 3.66519, {0.0692459, 0.0692459, 0.00445059}},
      {"thigh", 4.05789, {0.0932988, 0.0932988, 0.00494146}},
      {"leg", 2.78136, {0.0723025, 0.0723025, 0.00218219}},
      {"foot", 3.16673, {0.0239977, 0.0239977, 0.00537439}},
      {"thigh_left", 4.05789, {0.0932988, 0.0932988, 0.00494146}},
      {"leg_left", 2.78136, {0.0723025, 0.0723025, 0.00218219}},
      {"foot_left", 3.16673, {0.0239977, 0.0239977, 0.00537439}},
  };
  for (const auto& e : expected) {
    CAPTURE(e.link);
    const int i = walker.LinkIndex(e.link);
    REQUIRE(i >= 0);
    CHECK(Near(walker.links[i].mass, e.mass));
    Vec3 got = walker.links[i].inertia_diag;
    Vec3 want = e.inertia;
    std::sort(got.data(), got.data() + 3);
    std::sort(want.data(), want.data() + 3);
    for (int k = 0; k < 3; ++k) CHECK(Near(got[k], want[k]));
  }
  CHECK(Near(walker.TotalMass(), 23.6771));
  CHECK(walker.nq() == 9);
  CHECK(walker.nu() == 6);
  const char* dof_names[] = {"rootx",
                             "rootz",
                             "rooty",
                             "thigh_joint",
                             "leg_joint",
                             "foot_joint",
                             "thigh_left_joint",
                             "leg_left_joint",
                             "foot_left_joint"};
  for (int d = 0; d < 9; ++d) CHECK(walker.joints[walker.dof_joints[d]].name == dof_names[d]);
  for (int a = 0; a < 6; ++a) {
    const JointSpec& j = walker.joints[walker.actuator_joints[a]];
    CHECK(j.name == dof_names[3 + a]);
    CHECK(j.actuator->gear == 100.0);
    CHECK(j.actuator->ctrl_min == -1.0);
    CHECK(j.actuator->ctrl_max == 1.0);
    CHECK(j.damping == 0.1);
    CHECK(j.armature == 0.01);
    CHECK(j.limited);
  }
  const double deg = M_PI / 180.0;
  for (const char* name : {"thigh_joint", "leg_joint", "thigh_left_joint", "leg_left_joint"}) {
    const JointSpec& j = walker.joints[walker.JointIndex(name)];
    CHECK(Near(j.lower, -150 * deg));
    CHECK(j.upper == 0.0);
  }
  for (const char* name : {"foot_joint", "foot_left_joint"}) {
    const JointSpec& j = walker.joints[walker.JointIndex(name)];
    CHECK(Near(j.lower, -45 * deg));
    CHECK(Near(j.upper, 45 * deg));
  }
  CHECK(walker.joints[walker.JointIndex("rootz")].ref == 1.25);
  CHECK_FALSE(walker.joints[walker.JointIndex("rootx")].limited);
  CHECK(walker.links[walker.LinkIndex("foot_left")].surface.friction == 1.9);
  CHECK(walker.links[walker.LinkIndex("foot")].surface.friction == 0.9);
  CHECK(walker.fixed_base);
  CHECK_FALSE(walker.self_collision);
  // capsules carry MuJoCo's (radius, half-length) convention
  const Shape& torso = walker.links[walker.LinkIndex("torso")].collisions.at(0);
  CHECK(torso.type == ShapeType::kCapsule);
  CHECK(torso.size.x() == 0.05);
  CHECK(Near(torso.size.y(), 0.2));
}

TEST_CASE("walker2d and jaco load to the same model as before issue 17, bit for bit") {
  // hexfloats printed from the loader at main 1bd08a9, before the loader's checks and dialects
  const RobotModel walker = LoadWalker();
  const LinkSpec& thigh = walker.links[walker.LinkIndex("thigh")];
  CHECK(thigh.mass == 0x1.03b4784230fdp+2);
  CHECK(thigh.X_LI.p.z() == -0x1.ccccccccccccdp-3);
  CHECK(walker.links.size() == 12);
  CHECK(walker.joints.size() == 11);
  CHECK(walker.warnings.empty());
  const RobotModel jaco = LoadUrdfFile(RepoPath("robots/jaco/jaco.urdf"));
  CHECK(jaco.links.size() == 16);
  CHECK(jaco.nq() == 9);
  CHECK(jaco.fixed_base);
  CHECK(jaco.warnings.empty());
  const LinkSpec& link2 = jaco.links[jaco.LinkIndex("jaco_link_2")];
  CHECK(link2.mass == 0x1.d9addc7cdb2c6p+0);
  CHECK(link2.inertia_diag.x() == 0x1.49ef695c87d5fp-5);
  CHECK(link2.inertia_diag.y() == 0x1.4624ef8d62a83p-5);
  CHECK(link2.inertia_diag.z() == 0x1.3fb1497356cdp-10);
  CHECK(link2.X_LI.q.w() == 0x1.2d1f0601b54p-17);
  CHECK(link2.X_LI.q.x() == 0x1.6a2745758a423p-1);
  const LinkSpec& hand = jaco.links[jaco.LinkIndex("jaco_link_hand")];
  CHECK(hand.inertia_diag.x() == 0x1.ac6b77bd76c3fp-11);
  CHECK(hand.X_LI.q.z() == 0x1.534eb2e9c522ep-1);
  const JointSpec& finger = jaco.joints[jaco.JointIndex("jaco_joint_finger_1")];
  CHECK(finger.upper == 0x1.65718eb895076p-1);
  CHECK(finger.armature == 0x1.47ae147ae147bp-7);
}

namespace {

// The error loading, as `file`, a robot of one link 'a' (mass `mass`) on a joint 'j' of `type`
// to the world; the joint stands on line 3.
std::string OneLinkRobotError(const std::string& mass, const std::string& type,
                              const std::string& file) {
  const std::string xml =
      R"(<robot name="r"><link name="world"/>
        <link name="a"><inertial><mass value=")" +
      mass +
      R"("/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
        <joint name="j" type=")" +
      type + R"("><parent link="world"/><child link="a"/></joint></robot>)";
  return InputErrorOf([&] { LoadUrdfString(xml, file); });
}

}  // namespace

TEST_CASE("urdf loader: bad input gives an error naming file and element") {
  SUBCASE("missing file") {
    const std::string msg = InputErrorOf([] { LoadUrdfFile("/nonexistent/robot.urdf"); });
    CHECK(msg.find("/nonexistent/robot.urdf") != std::string::npos);
  }
  SUBCASE("malformed XML") {
    const std::string msg =
        InputErrorOf([] { LoadUrdfString("<robot name='x'><link name='a'>", "bad.urdf"); });
    CHECK(msg.find("bad.urdf") != std::string::npos);
    CHECK(msg.find("malformed XML") != std::string::npos);
  }
  SUBCASE("unknown joint type") {
    const std::string msg = OneLinkRobotError("1", "screw", "screw.urdf");
    CHECK(msg.find("screw.urdf:3") != std::string::npos);
    CHECK(msg.find("joint 'j'") != std::string::npos);
    CHECK(msg.find("'screw'") != std::string::npos);
  }
  SUBCASE("a number that is not a number") {
    const std::string msg = OneLinkRobotError("abc", "fixed", "nan.urdf");
    CHECK(msg.find("link 'a'") != std::string::npos);
    CHECK(msg.find("'abc'") != std::string::npos);
  }
  SUBCASE("a mesh that cannot be read") {
    const std::string path = "/tmp/skillbridge_test_bad_mesh.obj";
    std::ofstream(path) << "this is not a mesh\n";
    const std::string msg = InputErrorOf([&] {
      LoadUrdfString(R"(<robot name="r"><link name="world"/>
        <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
          <collision><geometry><mesh filename=")" +
                         path + R"("/></geometry></collision></link>
        <joint name="j" type="fixed"><parent link="world"/><child link="a"/></joint></robot>)",
                     "mesh.urdf");
    });
    CHECK(msg.find("mesh.urdf") != std::string::npos);
    CHECK(msg.find("link 'a'") != std::string::npos);
    CHECK(msg.find(path) != std::string::npos);
    std::remove(path.c_str());
  }
  SUBCASE("a mesh file that does not exist") {
    const std::string msg = InputErrorOf([] {
      LoadUrdfString(R"(<robot name="r"><link name="world"/>
        <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
          <visual><geometry><mesh filename="missing.stl"/></geometry></visual></link>
        <joint name="j" type="fixed"><parent link="world"/><child link="a"/></joint></robot>)",
                     "missing.urdf", "/tmp");
    });
    CHECK(msg.find("missing.urdf:3") != std::string::npos);
    CHECK(msg.find("missing.stl") != std::string::npos);
  }
  SUBCASE("capsule tag on a box") {
    const std::string msg = InputErrorOf([] {
      LoadUrdfString(
          R"(<robot name="r" xmlns:skillbridge="https://skillbridge.dev/urdf"><link name="world"/>
        <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
          <collision skillbridge:shape="capsule"><geometry><box size="1 1 1"/></geometry></collision></link>
        <joint name="j" type="fixed"><parent link="world"/><child link="a"/></joint></robot>)",
          "caps.urdf");
    });
    CHECK(msg.find("caps.urdf:3") != std::string::npos);
    CHECK(msg.find("cylinder") != std::string::npos);
  }
  SUBCASE("joint naming an unknown link") {
    const std::string msg = InputErrorOf([] {
      LoadUrdfString(R"(<robot name="r"><link name="world"/>
        <joint name="j" type="fixed"><parent link="world"/><child link="ghost"/></joint></robot>)",
                     "ghost.urdf");
    });
    CHECK(msg.find("ghost.urdf:2") != std::string::npos);
    CHECK(msg.find("'ghost'") != std::string::npos);
  }
}
