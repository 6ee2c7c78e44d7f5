#pragma once
// URDF to RobotModel. urdfdom parses the standard elements; skillbridge's extensions (namespace
// prefix "skillbridge:") carry what URDF lacks. The extensions, documented in docs/physics.md:
//   <robot skillbridge:self_collision="false" skillbridge:fixed_base="true|false">
//   <collision|visual skillbridge:shape="capsule"> with a <cylinder radius length>: a capsule whose
//       cylindrical part has that length (hemispherical caps added beyond it)
//   <dynamics damping="0.1" skillbridge:armature="0.01" skillbridge:ref="1.25"/>
//   <joint ...><skillbridge:actuator gear="100" ctrl_range="-1 1"/></joint>
//   <link ...><contact><lateral_friction value="1.9"/><restitution value="0"/></contact></link>
//       (PyBullet's element names)
// Other dialects read (docs/physics.md, "URDF dialects"): Bullet's <capsule radius length>; links
// without <inertial> are massless frames; a massless root is welded to the world (PyBullet's rule)
// unless skillbridge:fixed_base or UrdfOptions::fixed_base says otherwise. A root named "world" is
// the world itself.
#include <optional>
#include <string>

#include "physics/robot_model.h"

namespace sb::physics {

struct UrdfOptions {
  // Overrides the base rule (and the file's skillbridge:fixed_base): true welds the root link to
  // the world, false lets it float (the root then needs mass). Unset: the file decides.
  std::optional<bool> fixed_base;
};

// Throws InputError "file:line: element 'name': field 'f': value 'v': problem" for every input no
// physics can simulate or we cannot read: missing file, bad XML, unknown joint type, non-positive
// sizes or inertias, negative damping or friction, zero joint axes, loops or several roots,
// unreadable or empty meshes, non-numeric values. What it reads but does not simulate is listed in
// RobotModel::warnings.
RobotModel LoadUrdfFile(const std::string& path, const UrdfOptions& options = {});

// Same, from a string; `source_name` stands for the file name in messages, and relative mesh
// paths resolve against `base_dir`.
RobotModel LoadUrdfString(const std::string& xml, const std::string& source_name,
                          const std::string& base_dir = ".", const UrdfOptions& options = {});

}  // namespace sb::physics
