#pragma once
// Plain geometric types of the physics layer. Eigen only: nothing above src/physics sees Bullet.
// Units: SI (m, kg, s, rad, N, N*m). Quaternions are Eigen's (w, x, y, z) storage order is x,y,z,w
// internally; use .w()/.x() accessors, never raw coefficients.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace sb::physics {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using Mat3 = Eigen::Matrix3d;

// A rigid transform X_AB: the pose of frame B in frame A.
struct Pose {
  Vec3 p = Vec3::Zero();      // position of B's origin in A (m)
  Quat q = Quat::Identity();  // orientation of B in A

  Vec3 operator*(const Vec3& p_B) const { return p + q * p_B; }
  Pose operator*(const Pose& X_BC) const { return {p + q * X_BC.p, (q * X_BC.q).normalized()}; }
  Pose Inverse() const {
    const Quat qi = q.conjugate();
    return {-(qi * p), qi};
  }
};

enum class ShapeType { kBox, kSphere, kCylinder, kCapsule, kMesh, kPlane };

// A geometric primitive in a body's frame. Cylinders and capsules lie along their local z axis.
struct Shape {
  ShapeType type = ShapeType::kBox;
  // kBox: half extents; kSphere: (r, -, -); kCylinder, kCapsule: (r, half_length, -), where a
  // capsule's half_length is that of its cylindrical segment (MuJoCo's convention); kPlane: unused.
  Vec3 size = Vec3::Zero();
  std::string mesh_path;           // kMesh: absolute path, resolved at load time
  Vec3 mesh_scale = Vec3::Ones();  // kMesh
  Pose X_BS;                       // shape frame S in body frame B
  Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};
  std::string name;
};

// Surface properties of a collider (Bullet's coefficients; see docs/physics.md for the mapping
// from MuJoCo's friction triplet and solref).
struct Surface {
  double friction = 0.7;  // Coulomb coefficient (MuJoCo's sliding friction)
  double rolling_friction = 0.0;
  double spinning_friction = 0.0;
  double restitution = 0.0;
  // Contact softness: if > 0, contact_stiffness (N/m) and contact_damping (N*s/m) replace the
  // rigid contact; used for the springy ball of the Jaco tasks.
  double contact_stiffness = 0.0;
  double contact_damping = 0.0;
  bool friction_anchor = false;  // Bullet's anchored static friction (helps grasping)
};

}  // namespace sb::physics

namespace sb::physics {

// What the renderer needs of one visual shape: its geometry and its pose in the world, plus
// which body it belongs to (robot link or scene object) so overlays can tint or pick it.
struct VisualInstance {
  Shape shape;  // shape.X_BS is ignored here; X_WS is the shape's world pose
  Pose X_WS;
  std::string body;  // link or scene-object name
  bool is_robot = false;
};

}  // namespace sb::physics
