// URDF loading in two passes. A strict pass over the XML (tinyxml, which urdfdom itself uses)
// gives every error a file, line and element, reads skillbridge's extensions, and fixes the file
// order of joints; urdfdom then parses the standard elements, and its model is what we build
// from. See urdf_loader.h for the extension elements.
#include "physics/urdf_loader.h"

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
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

// Where an element is, for messages: "walker.urdf:42: link 'thigh'".
class Where {
 public:
  Where(const std::string& file, const TiXmlElement* element, const std::string& what)
      : text_(file + ":" + std::to_string(element ? element->Row() : 0) + ": " + what) {}
  [[noreturn]] void Fail(const std::string& problem) const {
    throw InputError(text_ + ": " + problem);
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
    where.Fail("field '" + field + "': value '" + text + "': not a finite number");
  return value;
}

std::vector<double> ParseNumbers(const std::string& text, size_t count, const Where& where,
                                 const std::string& field) {
  std::istringstream in(text);
  std::vector<double> values;
  std::string token;
  while (in >> token) values.push_back(ParseNumber(token, where, field));
  if (values.size() != count)
    where.Fail("field '" + field + "': value '" + text + "': expected " + std::to_string(count) +
               " numbers, got " + std::to_string(values.size()));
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

ShapeXml ReadShapeXml(const TiXmlElement* e, const std::string& source_name,
                      const std::string& link_name, const std::string& base_dir,
                      const std::string& kind) {
  const Where where(source_name, e, "link '" + link_name + "' " + kind);
  ShapeXml shape;
  CheckNumbers(e->FirstChildElement("origin"), where, {{"xyz", 3}, {"rpy", 3}});
  const TiXmlElement* geometry = e->FirstChildElement("geometry");
  if (!geometry) where.Fail("missing <geometry>");
  const TiXmlElement* g = geometry->FirstChildElement();
  if (!g) where.Fail("empty <geometry>");
  const std::string type = g->Value();
  if (type == "box") {
    if (!Attr(g, "size")) where.Fail("box: missing field 'size'");
    CheckNumbers(g, where, {{"size", 3}});
  } else if (type == "sphere") {
    if (!Attr(g, "radius")) where.Fail("sphere: missing field 'radius'");
    CheckNumbers(g, where, {{"radius", 1}});
  } else if (type == "cylinder") {
    if (!Attr(g, "radius") || !Attr(g, "length"))
      where.Fail("cylinder: needs fields 'radius' and 'length'");
    CheckNumbers(g, where, {{"radius", 1}, {"length", 1}});
  } else if (type == "mesh") {
    const char* filename = Attr(g, "filename");
    if (!filename) where.Fail("mesh: missing field 'filename'");
    CheckNumbers(g, where, {{"scale", 3}});
    shape.mesh_path = ResolveMesh(filename, base_dir, where);
    if (!std::filesystem::exists(shape.mesh_path))
      where.Fail("mesh '" + std::string(filename) + "': file '" + shape.mesh_path +
                 "' does not exist");
  } else {
    where.Fail("unknown geometry '" + type + "' (expected box, sphere, cylinder or mesh)");
  }
  if (const char* s = e->Attribute(ExtName("shape").c_str())) {
    if (std::string(s) != "capsule")
      where.Fail("field 'skillbridge:shape': value '" + std::string(s) + "': expected 'capsule'");
    if (type != "cylinder")
      where.Fail("skillbridge:shape=\"capsule\" needs a <cylinder> geometry, got <" + type + ">");
    shape.capsule = true;
  }
  return shape;
}

bool ParseBool(const char* text, const Where& where, const std::string& field) {
  const std::string v(text);
  if (v == "true" || v == "1") return true;
  if (v == "false" || v == "0") return false;
  where.Fail("field '" + field + "': value '" + v + "': expected true or false");
}

double ChildValue(const TiXmlElement* parent, const char* child, const Where& where,
                  double fallback) {
  const TiXmlElement* c = parent ? parent->FirstChildElement(child) : nullptr;
  if (!c) return fallback;
  const char* v = c->Attribute("value");
  if (!v) where.Fail(std::string("<") + child + ">: missing field 'value'");
  return ParseNumber(v, where, std::string(child) + ".value");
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

}  // namespace

RobotModel LoadUrdfString(const std::string& xml, const std::string& source_name,
                          const std::string& base_dir) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error())
    throw InputError(source_name + ":" + std::to_string(doc.ErrorRow()) +
                     ": malformed XML: " + doc.ErrorDesc());
  const TiXmlElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Value()) != "robot")
    throw InputError(source_name + ": root element must be <robot>");
  const Where robot_where(source_name, robot, "robot");

  RobotModel model;
  model.source_path = source_name;
  if (const char* v = robot->Attribute(ExtName("self_collision").c_str()))
    model.self_collision = ParseBool(v, robot_where, "skillbridge:self_collision");

  // strict pass: links
  std::map<std::string, LinkXml> link_xml;
  for (const TiXmlElement* e = robot->FirstChildElement("link"); e;
       e = e->NextSiblingElement("link")) {
    const char* name = e->Attribute("name");
    if (!name || !*name) Where(source_name, e, "link").Fail("missing field 'name'");
    const Where where(source_name, e, std::string("link '") + name + "'");
    if (link_xml.count(name)) where.Fail("duplicate link name");
    LinkXml info;
    info.line = e->Row();
    const TiXmlElement* inertial = e->FirstChildElement("inertial");
    if (std::string(name) != "world") {
      if (!inertial)
        where.Fail("missing <inertial> (a virtual link states <mass value=\"0\"/> explicitly)");
      const TiXmlElement* mass = inertial->FirstChildElement("mass");
      if (!mass || !mass->Attribute("value")) where.Fail("<inertial>: missing <mass value=...>");
      if (ParseNumber(mass->Attribute("value"), where, "mass.value") < 0)
        where.Fail("field 'mass': negative");
      CheckNumbers(inertial->FirstChildElement("origin"), where, {{"xyz", 3}, {"rpy", 3}});
      const TiXmlElement* inertia = inertial->FirstChildElement("inertia");
      if (!inertia) where.Fail("<inertial>: missing <inertia>");
      for (const char* f : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) {
        const char* v = inertia->Attribute(f);
        if (!v) where.Fail(std::string("<inertia>: missing field '") + f + "'");
        ParseNumber(v, where, std::string("inertia.") + f);
      }
    }
    for (const TiXmlElement* v = e->FirstChildElement("visual"); v;
         v = v->NextSiblingElement("visual"))
      info.visuals.push_back(ReadShapeXml(v, source_name, name, base_dir, "visual"));
    for (const TiXmlElement* c = e->FirstChildElement("collision"); c;
         c = c->NextSiblingElement("collision"))
      info.collisions.push_back(ReadShapeXml(c, source_name, name, base_dir, "collision"));
    if (const TiXmlElement* contact = e->FirstChildElement("contact")) {
      info.surface.friction = ChildValue(contact, "lateral_friction", where, info.surface.friction);
      info.surface.rolling_friction = ChildValue(contact, "rolling_friction", where, 0.0);
      info.surface.spinning_friction = ChildValue(contact, "spinning_friction", where, 0.0);
      info.surface.restitution = ChildValue(contact, "restitution", where, 0.0);
      info.surface.contact_stiffness = ChildValue(contact, "stiffness", where, 0.0);
      info.surface.contact_damping = ChildValue(contact, "damping", where, 0.0);
      info.surface.friction_anchor = contact->FirstChildElement("friction_anchor") != nullptr;
      if (info.surface.friction < 0) where.Fail("field 'lateral_friction': negative");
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
    const char* type = e->Attribute("type");
    if (!type) where.Fail("missing field 'type'");
    const std::string t(type);
    if (t == "floating" || t == "planar")
      where.Fail("joint type '" + t +
                 "' is not supported; build it from prismatic and revolute joints");
    if (t != "fixed" && t != "revolute" && t != "continuous" && t != "prismatic")
      where.Fail("field 'type': value '" + t +
                 "': unknown joint type (expected fixed, revolute, continuous or prismatic)");
    for (const char* end : {"parent", "child"}) {
      const TiXmlElement* pe = e->FirstChildElement(end);
      const char* link = Attr(pe, "link");
      if (!link) where.Fail(std::string("missing <") + end + " link=...>");
      if (!link_xml.count(link))
        where.Fail(std::string("<") + end + ">: unknown link '" + link + "'");
    }
    CheckNumbers(e->FirstChildElement("origin"), where, {{"xyz", 3}, {"rpy", 3}});
    CheckNumbers(e->FirstChildElement("axis"), where, {{"xyz", 3}});
    CheckNumbers(e->FirstChildElement("limit"), where,
                 {{"lower", 1}, {"upper", 1}, {"effort", 1}, {"velocity", 1}});
    JointXml info;
    info.name = name;
    info.line = e->Row();
    if (const char* v = e->Attribute(ExtName("limited").c_str()))
      info.limited = ParseBool(v, where, "skillbridge:limited");
    if (const TiXmlElement* dyn = e->FirstChildElement("dynamics")) {
      CheckNumbers(dyn, where, {{"damping", 1}, {"friction", 1}});
      if (const char* v = dyn->Attribute(ExtName("armature").c_str()))
        info.armature = ParseNumber(v, where, "dynamics.skillbridge:armature");
      if (const char* v = dyn->Attribute(ExtName("ref").c_str()))
        info.ref = ParseNumber(v, where, "dynamics.skillbridge:ref");
      if (info.armature < 0) where.Fail("field 'skillbridge:armature': negative");
    }
    if (const TiXmlElement* act = e->FirstChildElement(ExtName("actuator").c_str())) {
      if (t == "fixed") where.Fail("a fixed joint cannot have an actuator");
      ActuatorSpec a;
      if (const char* v = act->Attribute("gear")) a.gear = ParseNumber(v, where, "actuator.gear");
      if (const char* v = act->Attribute("ctrl_range")) {
        const auto range = ParseNumbers(v, 2, where, "actuator.ctrl_range");
        a.ctrl_min = range[0];
        a.ctrl_max = range[1];
        if (a.ctrl_min > a.ctrl_max)
          where.Fail("field 'actuator.ctrl_range': value '" + std::string(v) +
                     "': lower bound above upper");
      }
      info.actuator = a;
    }
    joint_xml.push_back(std::move(info));
  }

  // urdfdom: the standard elements and the tree
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(xml);
  if (!urdf)
    throw InputError(source_name + ": urdfdom rejected the model (its message is printed above)");
  model.name = urdf->getName();
  const urdf::LinkConstSharedPtr root = urdf->getRoot();
  model.fixed_base = root->name == "world";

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
    const Where where(source_name, nullptr, "link '" + link->name + "'");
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
    for (const Shape& shape : spec.collisions)
      if (shape.type == ShapeType::kMesh)
        LoadMeshVertices(shape.mesh_path, shape.mesh_scale,
                         source_name + ":" + std::to_string(info.line) + ": link '" + link->name +
                             "' collision");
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
    if (spec.type != JointType::kFixed) {
      if (spec.axis_J.norm() < 1e-9)
        throw InputError(source_name + ":" + std::to_string(info.line) + ": joint '" + info.name +
                         "': zero axis");
      spec.axis_J.normalize();
    }
    spec.limited =
        (spec.type == JointType::kRevolute || spec.type == JointType::kPrismatic) && info.limited;
    if (spec.limited && joint->limits) {
      spec.lower = joint->limits->lower;
      spec.upper = joint->limits->upper;
      if (spec.lower > spec.upper)
        throw InputError(source_name + ":" + std::to_string(info.line) + ": joint '" + info.name +
                         "': limit lower above upper");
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
  if (model.fixed_base &&
      link_xml.at("world").visuals.size() + link_xml.at("world").collisions.size() > 0)
    throw InputError(source_name + ": link 'world' is the fixed world and cannot carry geometry");
  return model;
}

RobotModel LoadUrdfFile(const std::string& path) {
  std::string xml;
  try {
    xml = ReadFile(path);
  } catch (const InputError&) {
    throw InputError(path + ": cannot open URDF file");
  }
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  return LoadUrdfString(xml, path, base_dir.empty() ? "." : base_dir);
}

}  // namespace sb::physics
