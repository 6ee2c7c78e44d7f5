#include "physics/mjcf_export.h"

#include <iomanip>
#include <sstream>

#include "common/error.h"

namespace sb::physics {
namespace {

std::string V3(const Vec3& v) {
  std::ostringstream out;
  out << std::setprecision(17) << v.x() << " " << v.y() << " " << v.z();
  return out.str();
}

std::string Q4(const Quat& q) {
  std::ostringstream out;
  out << std::setprecision(17) << q.w() << " " << q.x() << " " << q.y() << " " << q.z();
  return out.str();
}

std::string Num(double x) {
  std::ostringstream out;
  out << std::setprecision(17) << x;
  return out.str();
}

bool IsIdentity(const Pose& X) {
  return X.p.norm() < 1e-15 && std::abs(std::abs(X.q.w()) - 1.0) < 1e-15;
}

class Writer {
 public:
  Writer(const RobotModel& model, const MjcfOptions& options) : model_(model), options_(options) {}

  std::string Run() {
    out_ << std::setprecision(17);
    out_ << "<mujoco model=\"" << model_.name << "\">\n"
         << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
         << "  <option timestep=\"" << options_.timestep << "\" integrator=\""
         << options_.integrator << "\" impratio=\"" << options_.impratio << "\"/>\n"
         << "  <default><geom margin=\"" << options_.geom_margin << "\"/></default>\n";
    if (options_.nconmax > 0 || options_.njmax > 0) {
      out_ << "  <size";
      if (options_.nconmax > 0) out_ << " nconmax=\"" << options_.nconmax << "\"";
      if (options_.njmax > 0) out_ << " njmax=\"" << options_.njmax << "\"";
      out_ << "/>\n";
    }
    out_ << "  <worldbody>\n";
    if (options_.add_floor)
      out_ << "    <geom name=\"floor\" type=\"plane\" size=\"40 40 0.1\" contype=\"1\" "
              "conaffinity=\"1\" friction=\""
           << options_.floor_friction << " 0.1 0.1\" solref=\"" << options_.floor_solref.x() << " "
           << options_.floor_solref.y() << "\"/>\n";
    for (int j : ChildJoints(0)) Body(j, {}, 2);
    for (const MjcfSceneBody& b : options_.scene) SceneBody(b);
    out_ << "  </worldbody>\n  <actuator>\n";
    for (int j : model_.actuator_joints) {
      const ActuatorSpec& a = *model_.joints[j].actuator;
      out_ << "    <motor joint=\"" << model_.joints[j].name << "\" gear=\"" << a.gear
           << "\" ctrllimited=\"true\" ctrlrange=\"" << a.ctrl_min << " " << a.ctrl_max << "\"/>\n";
    }
    // why: a URDF joint's zero is its origin, so its default position (skillbridge:ref) is a
    // keyframe here, not MuJoCo's ref (which would shift the body).
    out_ << "  </actuator>\n  <keyframe>\n    <key name=\"ref\" qpos=\"";
    for (size_t d = 0; d < model_.dof_joints.size(); ++d)
      out_ << (d ? " " : "") << model_.joints[model_.dof_joints[d]].ref;
    for (const MjcfSceneBody& b : options_.scene)
      if (b.mass > 0) out_ << " " << V3(b.X_WB.p) << " " << Q4(b.X_WB.q);
    out_ << "\"/>\n  </keyframe>\n</mujoco>\n";
    return out_.str();
  }

 private:
  std::vector<int> ChildJoints(int link) const {
    std::vector<int> out;
    for (size_t j = 0; j < model_.joints.size(); ++j)
      if (model_.joints[j].parent_link == link) out.push_back(static_cast<int>(j));
    return out;
  }

  bool IsFoldable(int link) const {
    const LinkSpec& l = model_.links[link];
    const auto children = ChildJoints(link);
    return l.mass == 0.0 && l.visuals.empty() && l.collisions.empty() && children.size() == 1 &&
           IsIdentity(model_.joints[children[0]].X_PJ) &&
           model_.joints[l.parent_joint].type != JointType::kFixed;
  }

  void Joint(const JointSpec& j, int indent) {
    if (j.type == JointType::kFixed) return;
    const std::string pad(indent * 2, ' ');
    out_ << pad << "<joint name=\"" << j.name << "\" type=\""
         << (j.type == JointType::kPrismatic ? "slide" : "hinge") << "\" pos=\"0 0 0\" axis=\""
         << V3(j.axis_J) << "\" damping=\"" << j.damping << "\" armature=\"" << j.armature << "\"";
    if (j.limited)
      out_ << " limited=\"true\" range=\"" << j.lower << " " << j.upper << "\"";
    else
      out_ << " limited=\"false\"";
    out_ << "/>\n";
  }

  // Emits the body entered through joint j; `pending` are folded joints to put in it first.
  void Body(int j, std::vector<int> pending, int indent) {
    const JointSpec& joint = model_.joints[j];
    const int link = joint.child_link;
    if (IsFoldable(link)) {
      pending.push_back(j);
      Body(ChildJoints(link)[0], pending, indent);
      return;
    }
    const std::string pad(indent * 2, ' ');
    const Pose X = pending.empty() ? joint.X_PJ : model_.joints[pending.front()].X_PJ;
    const LinkSpec& l = model_.links[link];
    out_ << pad << "<body name=\"" << l.name << "\" pos=\"" << V3(X.p) << "\" quat=\"" << Q4(X.q)
         << "\">\n";
    for (int p : pending) Joint(model_.joints[p], indent + 1);
    Joint(joint, indent + 1);
    if (l.mass > 0)
      out_ << pad << "  <inertial pos=\"" << V3(l.X_LI.p) << "\" quat=\"" << Q4(l.X_LI.q)
           << "\" mass=\"" << l.mass << "\" diaginertia=\"" << V3(l.inertia_diag) << "\"/>\n";
    for (const Shape& s : l.collisions) Geom(s, l.surface, indent + 1);
    for (int c : ChildJoints(link)) Body(c, {}, indent + 1);
    out_ << pad << "</body>\n";
  }

  // a free body with a free joint (mass > 0) or a static geom in the world body
  void SceneBody(const MjcfSceneBody& b) {
    SB_CHECK(b.shape.type == ShapeType::kBox || b.shape.type == ShapeType::kSphere,
             "MJCF export: scene body '" << b.name << "' must be a box or a sphere");
    const std::string type = b.shape.type == ShapeType::kBox ? "box" : "sphere";
    out_ << "    <body name=\"" << b.name << "\" pos=\"" << V3(b.X_WB.p) << "\" quat=\""
         << Q4(b.X_WB.q) << "\">\n";
    if (b.mass > 0)
      out_ << "      <freejoint name=\"" << b.name << "\"/>\n"
           << "      <inertial pos=\"0 0 0\" mass=\"" << b.mass << "\" diaginertia=\""
           << V3(UniformInertia(b.shape, b.mass)) << "\"/>\n";
    out_ << "      <geom name=\"" << b.name << "\" type=\"" << type << "\" size=\""
         << (b.shape.type == ShapeType::kBox ? V3(b.shape.size) : Num(b.shape.size.x()))
         << "\" contype=\"1\" conaffinity=\"1\" friction=\"" << b.friction
         << " 0.005 0.0001\" solref=\"" << b.solref.x() << " " << b.solref.y() << "\"/>\n"
         << "    </body>\n";
  }

  // principal moments of a uniform box (half extents) or sphere
  static Vec3 UniformInertia(const Shape& s, double m) {
    if (s.type == ShapeType::kSphere) return Vec3::Constant(0.4 * m * s.size.x() * s.size.x());
    const Vec3 h2 = s.size.cwiseProduct(s.size);
    return m / 3.0 * Vec3(h2.y() + h2.z(), h2.x() + h2.z(), h2.x() + h2.y());
  }

  void Geom(const Shape& s, const Surface& surface, int indent) {
    const std::string pad(indent * 2, ' ');
    out_ << pad << "<geom pos=\"" << V3(s.X_BS.p) << "\" quat=\"" << Q4(s.X_BS.q)
         << "\" contype=\"1\" conaffinity=\"0\" friction=\"" << surface.friction << " 0.1 0.1\"";
    switch (s.type) {
      case ShapeType::kBox:
        out_ << " type=\"box\" size=\"" << V3(s.size) << "\"";
        break;
      case ShapeType::kSphere:
        out_ << " type=\"sphere\" size=\"" << s.size.x() << "\"";
        break;
      case ShapeType::kCylinder:
        out_ << " type=\"cylinder\" size=\"" << s.size.x() << " " << s.size.y() << "\"";
        break;
      case ShapeType::kCapsule:
        out_ << " type=\"capsule\" size=\"" << s.size.x() << " " << s.size.y() << "\"";
        break;
      default:
        out_ << " type=\"sphere\" size=\"0.01\"";
        break;  // meshes: not exported (bench robots use primitives)
    }
    out_ << "/>\n";
  }

  const RobotModel& model_;
  const MjcfOptions& options_;
  std::ostringstream out_;
};

}  // namespace

std::string ExportMjcf(const RobotModel& model, const MjcfOptions& options) {
  return Writer(model, options).Run();
}

}  // namespace sb::physics
