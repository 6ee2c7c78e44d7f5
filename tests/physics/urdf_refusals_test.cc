// The loader refuses what no physics can simulate, naming file:line, element, field and value,
// and reads the legal forms other loaders read (docs/physics.md, "URDF dialects").
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/error.h"
#include "physics/urdf_loader.h"
#include "support/input_error.h"
#include "test_util.h"

using sb::InputError;
using namespace sb::physics;
using sb::physics::testing::RepoPath;

namespace {

// Line 1 is <robot>, so the body's first line is line 2.
std::string Robot(const std::string& body) {
  return "<robot name=\"r\" xmlns:skillbridge=\"https://skillbridge.dev/urdf\">\n" + body +
         "\n</robot>";
}

// A link with mass 1 and unit inertia, on one line.
std::string Link(const std::string& name, const std::string& inside = "") {
  return "<link name=\"" + name +
         "\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" "
         "iyz=\"0\" izz=\"1\"/></inertial>" +
         inside + "</link>";
}

std::string Fixed(const std::string& name, const std::string& parent, const std::string& child) {
  return "<joint name=\"" + name + "\" type=\"fixed\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/></joint>";
}

std::string Hinge(const std::string& name, const std::string& parent, const std::string& child,
                  const std::string& inside = "<axis xyz=\"0 0 1\"/>") {
  return "<joint name=\"" + name + "\" type=\"continuous\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/>" + inside + "</joint>";
}

// World, link 'a' and, on line 4, a revolute joint 'j' between them holding `inside`.
std::string RevoluteRobot(const std::string& inside) {
  return Robot("<link name=\"world\"/>\n" + Link("a") +
               "\n<joint name=\"j\" type=\"revolute\"><parent link=\"world\"/><child link=\"a\"/>" +
               inside + "</joint>");
}

std::string ErrorOf(const std::string& xml, const std::string& base_dir = ".",
                    const UrdfOptions& options = {}) {
  return sb::testing::InputErrorOf([&] { LoadUrdfString(xml, "bad.urdf", base_dir, options); });
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Expects the error to name the place, the field and the value.
void CheckError(const std::string& msg, const std::string& where, const std::string& field,
                const std::string& value) {
  CAPTURE(msg);
  CHECK(Has(msg, where));
  CHECK(Has(msg, "field '" + field + "'"));
  CHECK(Has(msg, "value '" + value));
}

std::string WithInertia(const std::string& mass, const std::string& inertia) {
  return Robot("<link name=\"world\"/>\n<link name=\"a\"><inertial><mass value=\"" + mass +
               "\"/>\n<inertia " + inertia + "/></inertial></link>\n" + Fixed("j", "world", "a"));
}

std::string WithGeometry(const std::string& geometry) {
  return Robot("<link name=\"world\"/>\n" +
               Link("a", "\n<collision><geometry>" + geometry + "</geometry></collision>") + "\n" +
               Fixed("j", "world", "a"));
}

// A scratch file removed at scope exit.
struct TempFile {
  explicit TempFile(const std::string& name, const std::string& text)
      : path((std::filesystem::temp_directory_path() / name).string()) {
    std::ofstream(path) << text;
  }
  ~TempFile() { std::filesystem::remove(path); }
  std::string path;
};

}  // namespace

TEST_CASE("urdf refusals: inertia no body can have") {
  SUBCASE("negative diagonal") {
    CheckError(ErrorOf(WithInertia("1", R"(ixx="-1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1")")),
               "bad.urdf:4: link 'a'", "inertia", "ixx=-1 ixy=0");
  }
  SUBCASE("not positive definite (off-diagonal too large)") {
    const std::string msg =
        ErrorOf(WithInertia("1", R"(ixx="1" ixy="1" ixz="0" iyy="1" iyz="0" izz="1")"));
    CheckError(msg, "bad.urdf:4", "inertia", "ixx=1 ixy=1");
    CHECK(Has(msg, "positive definite"));
  }
  SUBCASE("triangle inequality") {
    const std::string msg =
        ErrorOf(WithInertia("1", R"(ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="2.5")"));
    CheckError(msg, "bad.urdf:4", "inertia", "ixx=1 ixy=0 ixz=0 iyy=1 iyz=0 izz=2.5");
    CHECK(Has(msg, "triangle"));
  }
  SUBCASE("a flat plate (A + B = C) is a body") {
    CHECK(ErrorOf(WithInertia("1", R"(ixx="1" ixy="0" ixz="0" iyy="1.5" iyz="0" izz="2.5")")) ==
          "");
  }
  SUBCASE("a massless link with negative inertia") {
    CheckError(ErrorOf(WithInertia("0", R"(ixx="0" ixy="0" ixz="0" iyy="-1" iyz="0" izz="0")")),
               "bad.urdf:4", "inertia", "ixx=0 ixy=0 ixz=0 iyy=-1");
  }
  SUBCASE("a link with mass but no inertia") {
    CheckError(ErrorOf(WithInertia("2", R"(ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0")")),
               "bad.urdf:4", "inertia", "ixx=0");
  }
  SUBCASE("negative mass") {
    CheckError(ErrorOf(WithInertia("-2", R"(ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1")")),
               "bad.urdf:3: link 'a'", "mass.value", "-2");
  }
}

TEST_CASE("urdf refusals: sizes must be positive") {
  CheckError(ErrorOf(WithGeometry(R"(<cylinder radius="-0.1" length="1"/>)")),
             "bad.urdf:4: link 'a' collision", "cylinder.radius", "-0.1");
  CheckError(ErrorOf(WithGeometry(R"(<cylinder radius="0.1" length="0"/>)")), "bad.urdf:4",
             "cylinder.length", "0");
  CheckError(ErrorOf(WithGeometry(R"(<sphere radius="0"/>)")), "bad.urdf:4", "sphere.radius", "0");
  CheckError(ErrorOf(WithGeometry(R"(<box size="1 0 1"/>)")), "bad.urdf:4", "box.size", "1 0 1");
  CheckError(ErrorOf(WithGeometry(R"(<box size="1 1 -2"/>)")), "bad.urdf:4", "box.size", "1 1 -2");
  CheckError(ErrorOf(WithGeometry(R"(<capsule radius="-0.05" length="0.3"/>)")), "bad.urdf:4",
             "capsule.radius", "-0.05");
  CheckError(ErrorOf(WithGeometry(R"(<capsule radius="0.05" length="-1"/>)")), "bad.urdf:4",
             "capsule.length", "-1");
  const std::string msg = ErrorOf(WithGeometry(R"(<capsule radius="0.05"/>)"));
  CHECK(Has(msg, "bad.urdf:4"));
  CHECK(Has(msg, "missing field 'length'"));
  // a real mesh file, so only the scale is wrong
  CheckError(ErrorOf(WithGeometry(R"(<mesh filename="meshes/calf.obj" scale="1 0 1"/>)"),
                     RepoPath("tests/data/robots/quad")),
             "bad.urdf:4", "mesh.scale", "1 0 1");
  CHECK(ErrorOf(WithGeometry(R"(<mesh filename="meshes/calf.obj" scale="1 -1 1"/>)"),
                RepoPath("tests/data/robots/quad")) == "");  // a mirror image is a body
}

TEST_CASE("urdf refusals: negative damping and friction") {
  const std::string dyn_damping =
      Robot("<link name=\"world\"/>\n" + Link("a") + "\n" +
            Hinge("j", "world", "a", "<axis xyz=\"0 0 1\"/><dynamics damping=\"-0.1\"/>"));
  CheckError(ErrorOf(dyn_damping), "bad.urdf:4: joint 'j'", "dynamics.damping", "-0.1");
  const std::string dyn_friction =
      Robot("<link name=\"world\"/>\n" + Link("a") + "\n" +
            Hinge("j", "world", "a", "<axis xyz=\"0 0 1\"/><dynamics friction=\"-2\"/>"));
  CheckError(ErrorOf(dyn_friction), "bad.urdf:4: joint 'j'", "dynamics.friction", "-2");
  const std::string lateral =
      Robot("<link name=\"world\"/>\n" +
            Link("a", "\n<contact><lateral_friction value=\"-0.5\"/></contact>") + "\n" +
            Fixed("j", "world", "a"));
  CheckError(ErrorOf(lateral), "bad.urdf:4: link 'a'", "contact.lateral_friction.value", "-0.5");
  const std::string rolling =
      Robot("<link name=\"world\"/>\n" +
            Link("a", "\n<contact><rolling_friction value=\"-0.01\"/></contact>") + "\n" +
            Fixed("j", "world", "a"));
  CheckError(ErrorOf(rolling), "bad.urdf:4", "contact.rolling_friction.value", "-0.01");
}

TEST_CASE("urdf refusals: joints") {
  SUBCASE("zero axis") {
    CheckError(ErrorOf(Robot("<link name=\"world\"/>\n" + Link("a") + "\n" +
                             Hinge("j", "world", "a", "<axis xyz=\"0 0 0\"/>"))),
               "bad.urdf:4: joint 'j'", "axis.xyz", "0 0 0");
  }
  SUBCASE("lower limit above upper") {
    CheckError(
        ErrorOf(RevoluteRobot("<limit lower=\"1\" upper=\"-1\" effort=\"1\" velocity=\"1\"/>")),
        "bad.urdf:4: joint 'j'", "limit.lower", "1");
  }
  SUBCASE("negative effort") {
    CheckError(
        ErrorOf(RevoluteRobot("<limit lower=\"-1\" upper=\"1\" effort=\"-5\" velocity=\"1\"/>")),
        "bad.urdf:4: joint 'j'", "limit.effort", "-5");
  }
  SUBCASE("a revolute joint without <limit>") {
    const std::string msg = ErrorOf(RevoluteRobot(""));
    CHECK(Has(msg, "bad.urdf:4: joint 'j'"));
    CHECK(Has(msg, "missing <limit>"));
  }
  SUBCASE("duplicate joint name") {
    const std::string msg =
        ErrorOf(Robot("<link name=\"world\"/>\n" + Link("a") + "\n" + Link("b") + "\n" +
                      Fixed("j", "world", "a") + "\n" + Fixed("j", "a", "b")));
    CHECK(Has(msg, "bad.urdf:6: joint 'j'"));
    CHECK(Has(msg, "duplicate joint name (first on line 5)"));
  }
  SUBCASE("a moving joint with nothing massive beyond it") {
    const std::string msg = ErrorOf(Robot("<link name=\"world\"/>\n<link name=\"frame\"/>\n" +
                                          Hinge("spin", "world", "frame")));
    CAPTURE(msg);
    CHECK(Has(msg, "bad.urdf:4: joint 'spin'"));
    CHECK(Has(msg, "moves link 'frame'"));
  }
}

TEST_CASE("urdf refusals: the links must form one tree") {
  SUBCASE("a link with two parents") {
    const std::string msg =
        ErrorOf(Robot("<link name=\"world\"/>\n" + Link("a") + "\n" + Link("b") + "\n" +
                      Fixed("j1", "world", "a") + "\n" + Fixed("j2", "world", "b") + "\n" +
                      Fixed("j3", "a", "b")));
    CAPTURE(msg);
    CHECK(Has(msg, "bad.urdf:7: joint 'j3'"));
    CHECK(Has(msg, "link 'b' is already the child of joint 'j2' (line 6)"));
    CHECK(Has(msg, "kinematic loop"));
  }
  SUBCASE("a loop with no root") {
    const std::string msg = ErrorOf(Robot(Link("a") + "\n" + Link("b") + "\n" +
                                          Fixed("j1", "a", "b") + "\n" + Fixed("j2", "b", "a")));
    CHECK(Has(msg, "bad.urdf"));
    CHECK(Has(msg, "kinematic loop"));
  }
  SUBCASE("a loop beside the tree") {
    const std::string msg = ErrorOf(Robot(
        "<link name=\"world\"/>\n" + Link("a") + "\n" + Link("b") + "\n" + Link("c") + "\n" +
        Fixed("j1", "world", "a") + "\n" + Fixed("j2", "b", "c") + "\n" + Fixed("j3", "c", "b")));
    CAPTURE(msg);
    CHECK(Has(msg, "does not lead to the root"));
    CHECK(Has(msg, "kinematic loop"));
  }
  SUBCASE("a joint from a link to itself") {
    const std::string msg =
        ErrorOf(Robot("<link name=\"world\"/>\n" + Link("a") + "\n" + Fixed("j", "world", "a") +
                      "\n" + Fixed("self", "a", "a")));
    CHECK(Has(msg, "bad.urdf:5: joint 'self'"));
    CHECK(Has(msg, "kinematic loop"));
  }
  SUBCASE("two roots") {
    const std::string msg = ErrorOf(Robot("<link name=\"world\"/>\n" + Link("a") + "\n" +
                                          Link("stray") + "\n" + Fixed("j", "world", "a")));
    CAPTURE(msg);
    CHECK(Has(msg, "bad.urdf:4: link 'stray'"));
    CHECK(Has(msg, "second root link (the first is 'world', line 2)"));
  }
}

TEST_CASE("urdf refusals: meshes assimp cannot read, or empty ones") {
  SUBCASE("unreadable visual mesh") {
    const TempFile mesh("sb_refusal_garbage.dae", "this is no COLLADA\n");
    const std::string msg = ErrorOf(Robot("<link name=\"world\"/>\n" +
                                          Link("a", "\n<visual><geometry><mesh filename=\"" +
                                                        mesh.path + "\"/></geometry></visual>") +
                                          "\n" + Fixed("j", "world", "a")));
    CAPTURE(msg);
    CHECK(Has(msg, "bad.urdf:4: link 'a' visual"));
    CHECK(Has(msg, mesh.path));
    CHECK(Has(msg, "cannot be read"));
  }
  SUBCASE("a device, which would never end") {
    const std::string msg = ErrorOf(WithGeometry(R"(<mesh filename="/dev/zero"/>)"));
    CHECK(Has(msg, "bad.urdf:4: link 'a' collision"));
    CHECK(Has(msg, "'/dev/zero' is not a regular file"));
  }
  SUBCASE("collision meshes that read but hold nothing to collide with") {
    struct Case {
      const char *file, *contents, *where, *why;
    };
    for (const Case& c :
         {Case{"sb_refusal_empty.stl", "solid empty\nendsolid empty\n",
               "bad.urdf:4: link 'a' collision", "no vertices"},
          Case{"sb_refusal_points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "bad.urdf:4", "no faces"}}) {
      const TempFile mesh(c.file, c.contents);
      const std::string msg = ErrorOf(WithGeometry("<mesh filename=\"" + mesh.path + "\"/>"));
      CAPTURE(msg);
      CHECK(Has(msg, c.where));
      CHECK(Has(msg, mesh.path));
      CHECK(Has(msg, c.why));
    }
  }
}

TEST_CASE("urdf dialects: links without <inertial> are massless frames") {
  const RobotModel m =
      LoadUrdfString(Robot("<link name=\"world\"/>\n" + Link("a") + "\n<link name=\"tip\"/>\n" +
                           Hinge("j", "world", "a") + "\n" + Fixed("f", "a", "tip")),
                     "frames.urdf");
  REQUIRE(m.LinkIndex("tip") >= 0);
  const LinkSpec& tip = m.links[m.LinkIndex("tip")];
  CHECK(tip.mass == 0.0);
  CHECK(tip.inertia_diag == Vec3::Zero());
  CHECK(m.nq() == 1);
  CHECK(m.TotalMass() == 1.0);
}

TEST_CASE("urdf dialects: Bullet's <capsule> is skillbridge's capsule") {
  const RobotModel bullet = LoadUrdfString(WithGeometry(R"(<capsule radius="0.05" length="0.3"/>)"),
                                           "bullet_capsule.urdf");
  const RobotModel ours =
      LoadUrdfString(Robot("<link name=\"world\"/>\n" +
                           Link("a",
                                "\n<collision skillbridge:shape=\"capsule\"><geometry>"
                                "<cylinder radius=\"0.05\" length=\"0.3\"/></geometry>"
                                "</collision>") +
                           "\n" + Fixed("j", "world", "a")),
                     "our_capsule.urdf");
  const Shape& a = bullet.links[bullet.LinkIndex("a")].collisions.at(0);
  const Shape& b = ours.links[ours.LinkIndex("a")].collisions.at(0);
  CHECK(a.type == ShapeType::kCapsule);
  CHECK(a.size.x() == 0.05);
  CHECK(a.size.y() == 0.15);  // half the cylindrical part, as btCapsuleShapeZ(r, length)
  CHECK(b.type == ShapeType::kCapsule);
  CHECK(a.size == b.size);
}

TEST_CASE("urdf dialects: the base") {
  const std::string massless_root =
      Robot("<link name=\"base\"/>\n" + Link("arm") + "\n" + Hinge("j", "base", "arm"));
  SUBCASE("a massless root is welded to the world, with a warning (PyBullet's rule)") {
    const RobotModel m = LoadUrdfString(massless_root, "arm.urdf");
    CHECK(m.fixed_base);
    REQUIRE(m.warnings.size() == 1);
    CHECK(Has(m.warnings[0], "arm.urdf:2: link 'base'"));
    CHECK(Has(m.warnings[0], "PyBullet"));
  }
  SUBCASE("a root with mass floats") {
    const RobotModel m = LoadUrdfString(
        Robot(Link("body") + "\n" + Link("arm") + "\n" + Hinge("j", "body", "arm")), "f.urdf");
    CHECK_FALSE(m.fixed_base);
    CHECK(m.warnings.empty());
  }
  SUBCASE("the option overrides the rule") {
    UrdfOptions weld;
    weld.fixed_base = true;
    const RobotModel m =
        LoadUrdfString(Robot(Link("body") + "\n" + Link("arm") + "\n" + Hinge("j", "body", "arm")),
                       "f.urdf", ".", weld);
    CHECK(m.fixed_base);
    UrdfOptions floating;
    floating.fixed_base = false;
    const std::string msg = ErrorOf(massless_root, ".", floating);
    CHECK(Has(msg, "bad.urdf:2: link 'base'"));
    CHECK(Has(msg, "needs mass"));
  }
  SUBCASE("the file can state it") {
    const RobotModel m = LoadUrdfString(
        "<robot name=\"r\" xmlns:skillbridge=\"https://skillbridge.dev/urdf\" "
        "skillbridge:fixed_base=\"true\">\n" +
            Link("body") + "\n" + Link("arm") + "\n" + Hinge("j", "body", "arm") + "\n</robot>",
        "stated.urdf");
    CHECK(m.fixed_base);
    UrdfOptions floating;
    floating.fixed_base = false;  // the caller's option wins over the file
    const RobotModel f = LoadUrdfString(
        "<robot name=\"r\" xmlns:skillbridge=\"https://skillbridge.dev/urdf\" "
        "skillbridge:fixed_base=\"true\">\n" +
            Link("body") + "\n" + Link("arm") + "\n" + Hinge("j", "body", "arm") + "\n</robot>",
        "stated.urdf", ".", floating);
    CHECK_FALSE(f.fixed_base);
    CHECK(Has(ErrorOf("<robot name=\"r\" xmlns:skillbridge=\"https://skillbridge.dev/urdf\" "
                      "skillbridge:fixed_base=\"maybe\">\n" +
                      Link("body") + "\n</robot>"),
              "value 'maybe'"));
  }
  SUBCASE("'world' cannot float") {
    UrdfOptions floating;
    floating.fixed_base = false;
    const std::string msg =
        ErrorOf(Robot("<link name=\"world\"/>\n" + Link("a") + "\n" + Hinge("j", "world", "a")),
                ".", floating);
    CHECK(Has(msg, "bad.urdf:2: link 'world'"));
    CHECK(Has(msg, "cannot float"));
  }
}
