// URDF loading in two passes. A strict pass over the XML (tinyxml, which urdfdom itself uses)
// gives every error a file, line and element, reads skillbridge's extensions and the dialects
// urdfdom does not know (Bullet's <capsule>), refuses what no physics can simulate, and fixes the
// file order of joints; urdfdom then parses the standard elements, and its model is what we build
// from. See urdf_loader.h for the extension elements, docs/physics.md for the dialects.
#include "physics/urdf_loader.h"

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "physics/mesh_loader.h"

namespace sb::physics {
namespace {

constexpr const char* kExt = "skillbridge:";
// Principal moments may break A + B >= C by this fraction of C: CAD exports print 6 digits, and
// a flat plate (A + B = C exactly) then misses by rounding.
constexpr double kTriangleTolerance = 1e-5;

// Where an element is, for messages: "walker.urdf:42: link 'thigh'".
class Where {
 public:
  Where(const std::string& file, int line, const std::string& what)
      : text_(file + ":" + std::to_string(line) + ": " + what) {}
  Where(const std::string& file, const TiXmlElement* element, const std::string& what)
      : Where(file, element ? element->Row() : 0, what) {}
  [[noreturn]] void Fail(const std::string& problem) const {
    throw InputError(text_ + ": " + problem);
  }
  std::string Note(const std::string& text) const { return text_ + ": " + text; }
  // "field 'f': value 'v': problem"
  [[noreturn]] void FailField(const std::string& field, const std::string& value,
                              const std::string& problem) const {
    Fail("field '" + field + "': value '" + value + "': " + problem);
  }

 private:
  std::string text_;
};

double ParseNumber(const std::string& text, const Where& where, const std::string& field) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(*begin))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(end[-1]))) --end;
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end || begin == end || !std::isfinite(value))
    where.FailField(field, text, "not a finite number");
  return value;
}

std::vector<double> ParseNumbers(const std::string& text, size_t count, const Where& where,
                                 const std::string& field) {
  std::istringstream in(text);
  std::vector<double> values;
  std::string token;
  while (in >> token) values.push_back(ParseNumber(token, where, field));
  if (values.size() != count)
    where.FailField(
        field, text,
        "expected " + std::to_string(count) + " numbers, got " + std::to_string(values.size()));
  return values;
}

const char* Attr(const TiXmlElement* e, const char* name) {
  return e ? e->Attribute(name) : nullptr;
}

std::string ExtName(const char* name) { return std::string(kExt) + name; }

// Checks every number-valued attribute of `e` listed in `fields` (count numbers each).
void CheckNumbers(const TiXmlElement* e, const Where& where,
                  std::initializer_list<std::pair<const char*, size_t>> fields) {
  if (!e) return;
  for (const auto& [name, count] : fields)
    if (const char* v = e->Attribute(name))
      ParseNumbers(v, count, where, std::string(e->Value()) + "." + name);
}

// The attribute `name` of `e` as one number, which must be present and positive.
double PositiveSize(const TiXmlElement* e, const char* name, const Where& where) {
  const std::string field = std::string(e->Value()) + "." + name;
  const char* v = e->Attribute(name);
  if (!v) where.Fail(std::string(e->Value()) + ": missing field '" + name + "'");
  const double value = ParseNumber(v, where, field);
  if (value <= 0) where.FailField(field, v, "must be positive");
  return value;
}

// The attribute `name` of `e` as one number, if present; it must not be negative.
std::optional<double> NonNegative(const TiXmlElement* e, const char* name, const Where& where,
                                  const std::string& field) {
  const char* v = Attr(e, name);
  if (!v) return std::nullopt;
  const double value = ParseNumber(v, where, field);
  if (value < 0) where.FailField(field, v, "must not be negative");
  return value;
}

struct ShapeXml {
  bool capsule = false;
  std::string mesh_path;  // resolved
};

struct LinkXml {
  int line = 0;
  std::vector<ShapeXml> visuals, collisions;
  Surface surface;
};

struct JointXml {
  std::string name;
  int line = 0;
  std::string parent, child;
  bool moving = false;
  bool limited = true;
  double armature = 0.0;
  double ref = 0.0;
  std::optional<ActuatorSpec> actuator;
};

std::string ResolveMesh(const std::string& filename, const std::string& base_dir,
                        const Where& where) {
  std::string path = filename;
  if (path.rfind("package://", 0) == 0)
    where.Fail("mesh '" + filename +
               "': package:// URIs are not supported; use a path relative to the URDF");
  if (path.rfind("file://", 0) == 0) path = path.substr(7);
  std::filesystem::path p(path);
  if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
  return p.lexically_normal().string();
}

// Reads one <visual> or <collision>. Bullet's <capsule radius length> is renamed <cylinder> in
// place (urdfdom does not know it) and marked as a capsule; `renamed` records that the document
// changed.
ShapeXml ReadShapeXml(TiXmlElement* e, const std::string& source_name, const std::string& link_name,
                      const std::string& base_dir, const std::string& kind, bool* renamed) {
  const Where where(source_name, e, "link '" + link_name + "' " + kind);
  ShapeXml shape;
  CheckNumbers(e->FirstChildElement("origin"), where, {{"xyz", 3}, {"rpy", 3}});
  TiXmlElement* geometry = e->FirstChildElement("geometry");
  if (!geometry) where.Fail("missing <geometry>");
  TiXmlElement* g = geometry->FirstChildElement();
  if (!g) where.Fail("empty <geometry>");
  const std::string type = g->Value();
  if (type == "box") {
    const char* v = g->Attribute("size");
    if (!v) where.Fail("box: missing field 'size'");
    for (double side : ParseNumbers(v, 3, where, "box.size"))
      if (side <= 0) where.FailField("box.size", v, "every side must be positive");
  } else if (type == "sphere") {
    PositiveSize(g, "radius", where);
  } else if (type == "cylinder" || type == "capsule") {
    PositiveSize(g, "radius", where);
    PositiveSize(g, "length", where);
    if (type == "capsule") {
      shape.capsule = true;
      g->SetValue("cylinder");
      *renamed = true;
    }
  } else if (type == "mesh") {
    const char* filename = Attr(g, "filename");
    if (!filename) where.Fail("mesh: missing field 'filename'");
    Vec3 scale = Vec3::Ones();
    if (const char* v = g->Attribute("scale")) {
      const auto s = ParseNumbers(v, 3, where, "mesh.scale");
      if (s[0] == 0 || s[1] == 0 || s[2] == 0)
        where.FailField("mesh.scale", v, "a zero scale flattens the mesh");
      scale = Vec3(s[0], s[1], s[2]);
    }
    shape.mesh_path = ResolveMesh(filename, base_dir, where);
    if (!std::filesystem::exists(shape.mesh_path))
      where.Fail("mesh '" + std::string(filename) + "': file '" + shape.mesh_path +
                 "' does not exist");
    // why: a device or a FIFO (mesh="/dev/zero") would hang the reader
    if (!std::filesystem::is_regular_file(shape.mesh_path))
      where.Fail("mesh '" + std::string(filename) + "': '" + shape.mesh_path +
                 "' is not a regular file");
    // why: an unreadable visual mesh would otherwise fail only when rendering
    LoadMeshVertices(
        shape.mesh_path, scale,
        source_name + ":" + std::to_string(e->Row()) + ": link '" + link_name + "' " + kind);
  } else {
    where.Fail("unknown geometry '" + type + "' (expected box, sphere, cylinder, capsule or mesh)");
  }
  if (const char* s = e->Attribute(ExtName("shape").c_str())) {
    if (std::string(s) != "capsule") where.FailField("skillbridge:shape", s, "expected 'capsule'");
    if (type != "cylinder" && type != "capsule")
      where.Fail("skillbridge:shape=\"capsule\" needs a <cylinder> geometry, got <" + type + ">");
    shape.capsule = true;
  }
  return shape;
}

bool ParseBool(const char* text, const Where& where, const std::string& field) {
  const std::string v(text);
  if (v == "true" || v == "1") return true;
  if (v == "false" || v == "0") return false;
  where.FailField(field, v, "expected true or false");
}

double ChildValue(const TiXmlElement* parent, const char* child, const Where& where,
                  double fallback) {
  const TiXmlElement* c = parent ? parent->FirstChildElement(child) : nullptr;
  if (!c) return fallback;
  const char* v = c->Attribute("value");
  if (!v) where.Fail(std::string("<") + child + ">: missing field 'value'");
  return ParseNumber(v, where, std::string(child) + ".value");
}

// A rigid body's inertia about its centre of mass must be positive definite when it has mass
// (positive semi-definite when massless) and its principal moments must satisfy the triangle
// inequality A + B >= C, or no mass distribution has it.
void CheckInertia(const TiXmlElement* inertia, double mass, const Where& where) {
  double v[6];
  std::string text;
  const char* fields[] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
  for (int k = 0; k < 6; ++k) {
    const char* s = inertia->Attribute(fields[k]);
    if (!s) where.Fail(std::string("<inertia>: missing field '") + fields[k] + "'");
    v[k] = ParseNumber(s, where, std::string("inertia.") + fields[k]);
    text += std::string(k ? " " : "") + fields[k] + "=" + s;
  }
  Mat3 I;
  I << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
  Vec3 moments = Eigen::SelfAdjointEigenSolver<Mat3>(I, Eigen::EigenvaluesOnly).eigenvalues();
  std::sort(moments.data(), moments.data() + 3);
  std::ostringstream principal;
  principal << "principal moments " << moments[0] << ", " << moments[1] << ", " << moments[2];
  const double scale = moments[2];
  if (mass > 0 && moments[0] <= 0)
    where.FailField("inertia", text,
                    "not positive definite (" + principal.str() +
                        "); a link with mass needs "
                        "positive moments");
  if (moments[0] < -kTriangleTolerance * std::abs(scale))
    where.FailField("inertia", text, "not positive semi-definite (" + principal.str() + ")");
  if (moments[0] + moments[1] < (1 - kTriangleTolerance) * moments[2])
    where.FailField("inertia", text,
                    "violates the triangle inequality A + B >= C (" + principal.str() +
                        "): no mass distribution has it");
}

Vec3 ToVec3(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }
Pose ToPose(const urdf::Pose& pose) {
  Pose X;
  X.p = ToVec3(pose.position);
  X.q = Quat(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z).normalized();
  return X;
}

Shape ToShape(const urdf::GeometrySharedPtr& geometry, const urdf::Pose& origin,
              const ShapeXml& xml, const std::string& name) {
  Shape shape;
  shape.X_BS = ToPose(origin);
  shape.name = name;
  switch (geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(*geometry);
      shape.type = ShapeType::kBox;
      shape.size = 0.5 * ToVec3(box.dim);
      break;
    }
    case urdf::Geometry::SPHERE:
      shape.type = ShapeType::kSphere;
      shape.size = Vec3(static_cast<const urdf::Sphere&>(*geometry).radius, 0, 0);
      break;
    case urdf::Geometry::CYLINDER: {
      const auto& cyl = static_cast<const urdf::Cylinder&>(*geometry);
      shape.type = xml.capsule ? ShapeType::kCapsule : ShapeType::kCylinder;
      shape.size = Vec3(cyl.radius, 0.5 * cyl.length, 0);
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(*geometry);
      shape.type = ShapeType::kMesh;
      shape.mesh_path = xml.mesh_path;
      shape.mesh_scale = ToVec3(mesh.scale);
      break;
    }
  }
  return shape;
}

// URDF describes a tree: every link but one (the root) is the child of exactly one joint, and
// following parents from any link reaches the root. Returns the root's name.
std::string CheckTree(const std::map<std::string, LinkXml>& links,
                      const std::vector<JointXml>& joints, const std::string& source_name) {
  std::map<std::string, const JointXml*> parent_joint;
  for (const JointXml& j : joints) {
    const Where where(source_name, j.line, "joint '" + j.name + "'");
    if (j.parent == j.child)
      where.Fail("parent and child are both link '" + j.child + "': a kinematic loop");
    const auto [it, inserted] = parent_joint.emplace(j.child, &j);
    if (!inserted)
      where.Fail("link '" + j.child + "' is already the child of joint '" + it->second->name +
                 "' (line " + std::to_string(it->second->line) +
                 "): a kinematic loop (URDF describes trees)");
  }
  std::vector<std::string> roots;
  for (const auto& [name, info] : links)
    if (!parent_joint.count(name)) roots.push_back(name);
  if (roots.empty())
    throw InputError(source_name +
                     ": every link is the child of a joint: the joints form a kinematic loop");
  if (roots.size() > 1) {
    std::sort(roots.begin(), roots.end(), [&](const std::string& a, const std::string& b) {
      return links.at(a).line < links.at(b).line;
    });
    const LinkXml& second = links.at(roots[1]);
    throw InputError(Where(source_name, second.line, "link '" + roots[1] + "'")
                         .Note("a second root link (the first is '" + roots[0] + "', line " +
                               std::to_string(links.at(roots[0]).line) +
                               "): no joint connects it to the tree"));
  }
  // a link whose parents never reach the root sits on a loop of joints
  for (const auto& [name, info] : links) {
    std::string at = name;
    for (size_t steps = 0; at != roots[0]; ++steps) {
      const JointXml* j = parent_joint.at(at);
      if (steps > links.size())
        throw InputError(Where(source_name, j->line, "joint '" + j->name + "'")
                             .Note("link '" + name +
                                   "' does not lead to the root: the joints form a kinematic "
                                   "loop"));
      at = j->parent;
    }
  }
  return roots[0];
}

}  // namespace

RobotModel LoadUrdfString(const std::string& xml, const std::string& source_name,
                          const std::string& base_dir, const UrdfOptions& options) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error())
    throw InputError(source_name + ":" + std::to_string(doc.ErrorRow()) +
                     ": malformed XML: " + doc.ErrorDesc());
  TiXmlElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Value()) != "robot")
    throw InputError(source_name + ": root element must be <robot>");
  const Where robot_where(source_name, robot, "robot");

  RobotModel model;
  model.source_path = source_name;
  if (const char* v = robot->Attribute(ExtName("self_collision").c_str()))
    model.self_collision = ParseBool(v, robot_where, "skillbridge:self_collision");
  std::optional<bool> fixed_base_request;  // the file's, then the caller's, which wins
  if (const char* v = robot->Attribute(ExtName("fixed_base").c_str()))
    fixed_base_request = ParseBool(v, robot_where, "skillbridge:fixed_base");
  if (options.fixed_base) fixed_base_request = options.fixed_base;
  bool renamed = false;  // whether the strict pass rewrote the document for urdfdom

  // strict pass: links
  std::map<std::string, LinkXml> link_xml;
  for (TiXmlElement* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
    const char* name = e->Attribute("name");
    if (!name || !*name) Where(source_name, e, "link").Fail("missing field 'name'");
    const Where where(source_name, e, std::string("link '") + name + "'");
    if (link_xml.count(name)) where.Fail("duplicate link name");
    LinkXml info;
    info.line = e->Row();
    if (const TiXmlElement* inertial = e->FirstChildElement("inertial")) {
      const Where in_where(source_name, inertial, std::string("link '") + name + "'");
      const TiXmlElement* mass = inertial->FirstChildElement("mass");
      if (!mass || !mass->Attribute("value")) in_where.Fail("<inertial>: missing <mass value=...>");
      const double m = ParseNumber(mass->Attribute("value"), in_where, "mass.value");
      if (m < 0) in_where.FailField("mass.value", mass->Attribute("value"), "negative");
      CheckNumbers(inertial->FirstChildElement("origin"), in_where, {{"xyz", 3}, {"rpy", 3}});
      const TiXmlElement* inertia = inertial->FirstChildElement("inertia");
      if (!inertia) in_where.Fail("<inertial>: missing <inertia>");
      CheckInertia(inertia, m, Where(source_name, inertia, std::string("link '") + name + "'"));
    }
    for (TiXmlElement* v = e->FirstChildElement("visual"); v; v = v->NextSiblingElement("visual"))
      info.visuals.push_back(ReadShapeXml(v, source_name, name, base_dir, "visual", &renamed));
    for (TiXmlElement* c = e->FirstChildElement("collision"); c;
         c = c->NextSiblingElement("collision"))
      info.collisions.push_back(
          ReadShapeXml(c, source_name, name, base_dir, "collision", &renamed));
    if (const TiXmlElement* contact = e->FirstChildElement("contact")) {
      const Where c_where(source_name, contact, std::string("link '") + name + "'");
      info.surface.friction =
          ChildValue(contact, "lateral_friction", c_where, info.surface.friction);
      info.surface.rolling_friction = ChildValue(contact, "rolling_friction", c_where, 0.0);
      info.surface.spinning_friction = ChildValue(contact, "spinning_friction", c_where, 0.0);
      info.surface.restitution = ChildValue(contact, "restitution", c_where, 0.0);
      info.surface.contact_stiffness = ChildValue(contact, "stiffness", c_where, 0.0);
      info.surface.contact_damping = ChildValue(contact, "damping", c_where, 0.0);
      info.surface.friction_anchor = contact->FirstChildElement("friction_anchor") != nullptr;
      const std::pair<const char*, double> non_negative[] = {
          {"lateral_friction", info.surface.friction},
          {"rolling_friction", info.surface.rolling_friction},
          {"spinning_friction", info.surface.spinning_friction},
          {"restitution", info.surface.restitution},
          {"stiffness", info.surface.contact_stiffness},
          {"damping", info.surface.contact_damping}};
      for (const auto& [field, value] : non_negative)
        if (value < 0)
          c_where.FailField(std::string("contact.") + field + ".value",
                            contact->FirstChildElement(field)->Attribute("value"),
                            "must not be negative");
    }
    link_xml[name] = std::move(info);
  }
  if (link_xml.empty()) throw InputError(source_name + ": robot has no links");

  // strict pass: joints, in file order
  std::vector<JointXml> joint_xml;
  for (const TiXmlElement* e = robot->FirstChildElement("joint"); e;
       e = e->NextSiblingElement("joint")) {
    const char* name = e->Attribute("name");
    if (!name || !*name) Where(source_name, e, "joint").Fail("missing field 'name'");
    const Where where(source_name, e, std::string("joint '") + name + "'");
    for (const JointXml& other : joint_xml)
      if (other.name == name)
        where.Fail("duplicate joint name (first on line " + std::to_string(other.line) + ")");
    const char* type = e->Attribute("type");
    if (!type) where.Fail("missing field 'type'");
    const std::string t(type);
    if (t == "floating" || t == "planar")
      where.Fail("joint type '" + t +
                 "' is not supported; build it from prismatic and revolute joints");
    if (t != "fixed" && t != "revolute" && t != "continuous" && t != "prismatic")
      where.FailField("type", t,
                      "unknown joint type (expected fixed, revolute, continuous or prismatic)");
    JointXml info;
    info.name = name;
    info.line = e->Row();
    info.moving = t != "fixed";
    for (const char* end : {"parent", "child"}) {
      const TiXmlElement* pe = e->FirstChildElement(end);
      const char* link = Attr(pe, "link");
      if (!link) where.Fail(std::string("missing <") + end + " link=...>");
      if (!link_xml.count(link))
        where.Fail(std::string("<") + end + ">: unknown link '" + link + "'");
      (std::string(end) == "parent" ? info.parent : info.child) = link;
    }
    CheckNumbers(e->FirstChildElement("origin"), where, {{"xyz", 3}, {"rpy", 3}});
    if (const char* v = Attr(e->FirstChildElement("axis"), "xyz")) {
      const auto axis = ParseNumbers(v, 3, where, "axis.xyz");
      if (info.moving && Vec3(axis[0], axis[1], axis[2]).norm() < 1e-9)
        where.FailField("axis.xyz", v, "zero length");
    }
    const TiXmlElement* limit = e->FirstChildElement("limit");
    CheckNumbers(limit, where, {{"lower", 1}, {"upper", 1}, {"effort", 1}, {"velocity", 1}});
    if (!limit && (t == "revolute" || t == "prismatic"))
      where.Fail("missing <limit> (URDF requires it on " + t +
                 " joints; a continuous joint has none)");
    if (limit) {
      const char* lo = limit->Attribute("lower");
      const char* hi = limit->Attribute("upper");
      const double lower = lo ? ParseNumber(lo, where, "limit.lower") : 0.0;
      const double upper = hi ? ParseNumber(hi, where, "limit.upper") : 0.0;
      if (t != "continuous" && lower > upper)
        where.FailField("limit.lower", lo ? lo : "0",
                        "above limit.upper '" + std::string(hi ? hi : "0") + "'");
      NonNegative(limit, "effort", where, "limit.effort");
      NonNegative(limit, "velocity", where, "limit.velocity");
    }
    if (const char* v = e->Attribute(ExtName("limited").c_str()))
      info.limited = ParseBool(v, where, "skillbridge:limited");
    if (const TiXmlElement* dyn = e->FirstChildElement("dynamics")) {
      NonNegative(dyn, "damping", where, "dynamics.damping");
      const double friction = NonNegative(dyn, "friction", where, "dynamics.friction").value_or(0);
      if (friction > 0)
        model.warnings.push_back(where.Note("dynamics.friction " +
                                            std::string(Attr(dyn, "friction")) +
                                            " is read but not simulated (no joint friction)"));
      if (const char* v = dyn->Attribute(ExtName("armature").c_str())) {
        info.armature = ParseNumber(v, where, "dynamics.skillbridge:armature");
        if (info.armature < 0)
          where.FailField("dynamics.skillbridge:armature", v, "must not be negative");
      }
      if (const char* v = dyn->Attribute(ExtName("ref").c_str()))
        info.ref = ParseNumber(v, where, "dynamics.skillbridge:ref");
    }
    if (const TiXmlElement* mimic = e->FirstChildElement("mimic"))
      model.warnings.push_back(where.Note(
          "<mimic joint='" + std::string(Attr(mimic, "joint") ? Attr(mimic, "joint") : "") +
          "'> is not simulated: the joint moves on its own"));
    if (const TiXmlElement* act = e->FirstChildElement(ExtName("actuator").c_str())) {
      if (t == "fixed") where.Fail("a fixed joint cannot have an actuator");
      ActuatorSpec a;
      if (const char* v = act->Attribute("gear")) a.gear = ParseNumber(v, where, "actuator.gear");
      if (const char* v = act->Attribute("ctrl_range")) {
        const auto range = ParseNumbers(v, 2, where, "actuator.ctrl_range");
        a.ctrl_min = range[0];
        a.ctrl_max = range[1];
        if (a.ctrl_min > a.ctrl_max)
          where.FailField("actuator.ctrl_range", v, "lower bound above upper");
      }
      info.actuator = a;
    }
    joint_xml.push_back(std::move(info));
  }
  const std::string root_name = CheckTree(link_xml, joint_xml, source_name);

  // urdfdom: the standard elements and the tree
  std::string urdf_xml;
  if (renamed) {
    TiXmlPrinter printer;
    doc.Accept(&printer);
    urdf_xml = printer.CStr();
  }
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(renamed ? urdf_xml : xml);
  if (!urdf)
    throw InputError(source_name + ": urdfdom rejected the model (its message is printed above)");
  model.name = urdf->getName();
  const urdf::LinkConstSharedPtr root = urdf->getRoot();
  SB_CHECK(root->name == root_name,
           "urdfdom's root '" << root->name << "', ours '" << root_name << "'");

  // links in depth-first order, children in the file order of their joints
  std::map<std::string, int> joint_file_order;
  for (size_t j = 0; j < joint_xml.size(); ++j)
    joint_file_order[joint_xml[j].name] = static_cast<int>(j);
  std::vector<urdf::LinkConstSharedPtr> order;
  std::vector<urdf::LinkConstSharedPtr> stack{root};
  while (!stack.empty()) {
    const urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    order.push_back(link);
    std::vector<urdf::JointSharedPtr> children = link->child_joints;
    std::sort(children.begin(), children.end(), [&](const auto& a, const auto& b) {
      return joint_file_order.at(a->name) > joint_file_order.at(b->name);  // reversed for the stack
    });
    for (const auto& joint : children) stack.push_back(urdf->getLink(joint->child_link_name));
  }
  std::map<std::string, int> link_index;
  for (size_t i = 0; i < order.size(); ++i) link_index[order[i]->name] = static_cast<int>(i);

  for (const auto& link : order) {
    const LinkXml& info = link_xml.at(link->name);
    LinkSpec spec;
    spec.name = link->name;
    spec.surface = info.surface;
    if (link->inertial) {
      spec.mass = link->inertial->mass;
      Mat3 inertia;
      const auto& in = *link->inertial;
      inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      const Pose X_LO = ToPose(in.origin);
      Eigen::SelfAdjointEigenSolver<Mat3> eig(inertia);
      Mat3 axes = eig.eigenvectors();
      if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
      spec.inertia_diag = eig.eigenvalues().cwiseMax(0.0);
      spec.X_LI.p = X_LO.p;
      spec.X_LI.q = (X_LO.q * Quat(axes)).normalized();
      // a rotation that only permutes equal moments is noise; keep the URDF frame when diagonal
      if (std::abs(in.ixy) + std::abs(in.ixz) + std::abs(in.iyz) == 0.0) {
        spec.X_LI.q = X_LO.q;
        spec.inertia_diag = Vec3(in.ixx, in.iyy, in.izz);
      }
    }
    for (size_t v = 0; v < link->visual_array.size(); ++v) {
      const auto& visual = *link->visual_array[v];
      Shape shape = ToShape(visual.geometry, visual.origin, info.visuals.at(v), visual.name);
      if (visual.material) {
        const auto& c = visual.material->color;
        shape.rgba = Eigen::Vector4d(c.r, c.g, c.b, c.a);
      }
      spec.visuals.push_back(shape);
    }
    for (size_t c = 0; c < link->collision_array.size(); ++c) {
      const auto& collision = *link->collision_array[c];
      spec.collisions.push_back(
          ToShape(collision.geometry, collision.origin, info.collisions.at(c), collision.name));
    }
    model.links.push_back(std::move(spec));
  }

  for (const JointXml& info : joint_xml) {
    const urdf::JointConstSharedPtr joint = urdf->getJoint(info.name);
    JointSpec spec;
    spec.name = info.name;
    switch (joint->type) {
      case urdf::Joint::REVOLUTE:
        spec.type = JointType::kRevolute;
        break;
      case urdf::Joint::CONTINUOUS:
        spec.type = JointType::kContinuous;
        break;
      case urdf::Joint::PRISMATIC:
        spec.type = JointType::kPrismatic;
        break;
      default:
        spec.type = JointType::kFixed;
        break;
    }
    spec.parent_link = link_index.at(joint->parent_link_name);
    spec.child_link = link_index.at(joint->child_link_name);
    spec.X_PJ = ToPose(joint->parent_to_joint_origin_transform);
    spec.axis_J = ToVec3(joint->axis);
    if (spec.type != JointType::kFixed) spec.axis_J.normalize();  // non-zero: checked above
    spec.limited =
        (spec.type == JointType::kRevolute || spec.type == JointType::kPrismatic) && info.limited;
    if (spec.limited && joint->limits) {
      spec.lower = joint->limits->lower;
      spec.upper = joint->limits->upper;
    }
    if (joint->dynamics) spec.damping = joint->dynamics->damping;
    spec.armature = info.armature;
    spec.ref = info.ref;
    spec.actuator = info.actuator;
    const int index = static_cast<int>(model.joints.size());
    model.links[spec.child_link].parent_joint = index;
    if (spec.type != JointType::kFixed) model.dof_joints.push_back(index);
    if (spec.actuator) model.actuator_joints.push_back(index);
    model.joints.push_back(spec);
  }

  // A moving joint must move something: with no mass and no inertia beyond it, the articulated
  // inertia about its axis is zero and Featherstone's solve divides by it.
  std::vector<bool> carries_inertia(model.links.size(), false);
  for (size_t i = model.links.size(); i-- > 0;) {
    const LinkSpec& link = model.links[i];
    if (link.mass > 0 || link.inertia_diag.maxCoeff() > 0) carries_inertia[i] = true;
    if (carries_inertia[i] && link.parent_joint >= 0)
      carries_inertia[model.joints[link.parent_joint].parent_link] = true;
  }
  for (const JointXml& info : joint_xml) {
    const JointSpec& spec = model.joints[model.JointIndex(info.name)];
    if (spec.type != JointType::kFixed && !carries_inertia[spec.child_link])
      Where(source_name, info.line, "joint '" + info.name + "'")
          .Fail("moves link '" + info.child +
                "', and nothing beyond it has mass or inertia: give it an <inertial> or make the "
                "joint fixed");
  }

  // the base
  const LinkXml& root_xml = link_xml.at(root_name);
  const Where root_where(source_name, root_xml.line, "link '" + root_name + "'");
  if (root_name == "world") {
    if (fixed_base_request == false)
      root_where.Fail("the root 'world' is the world itself and cannot float");
    if (!root_xml.visuals.empty() || !root_xml.collisions.empty())
      throw InputError(source_name + ": link 'world' is the fixed world and cannot carry geometry");
    model.fixed_base = true;
  } else if (fixed_base_request) {
    model.fixed_base = *fixed_base_request;
    if (!model.fixed_base && model.links[0].mass <= 0)
      root_where.Fail(
          "a floating root link needs mass (it has none); weld it to the world or "
          "make a link with mass the root");
  } else {
    model.fixed_base = model.links[0].mass <= 0;
    if (model.fixed_base)
      model.warnings.push_back(root_where.Note(
          "the root link is massless, so it is welded to the world (PyBullet's rule); state "
          "skillbridge:fixed_base on <robot> to choose"));
  }
  return model;
}

RobotModel LoadUrdfFile(const std::string& path, const UrdfOptions& options) {
  std::string xml;
  try {
    xml = ReadFile(path);
  } catch (const InputError&) {
    throw InputError(path + ": cannot open URDF file");
  }
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  return LoadUrdfString(xml, path, base_dir.empty() ? "." : base_dir, options);
}

}  // namespace sb::physics
