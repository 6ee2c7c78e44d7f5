#pragma once
// URDF to RobotModel. urdfdom parses the standard elements; skillbridge's extensions (namespace
// prefix "skillbridge:") carry what URDF lacks. The extensions, documented in docs/physics.md:
//   <robot skillbridge:self_collision="false">
//   <collision|visual skillbridge:shape="capsule"> with a <cylinder radius length>: a capsule whose
//       cylindrical part has that length (hemispherical caps added beyond it)
//   <dynamics damping="0.1" skillbridge:armature="0.01" skillbridge:ref="1.25"/>
//   <joint ...><skillbridge:actuator gear="100" ctrl_range="-1 1"/></joint>
//   <link ...><contact><lateral_friction value="1.9"/><restitution value="0"/></contact></link>
//       (PyBullet's element names)
// A root link named "world" means a fixed base. Every other link needs an <inertial> with a
// <mass>; virtual links state mass 0 explicitly.
#include <string>

#include "physics/robot_model.h"

namespace sb::physics {

// Throws InputError "file:line: element 'name': problem" for every malformed input: missing
// file, bad XML, unknown joint type, missing inertial, unreadable mesh, non-numeric values.
RobotModel LoadUrdfFile(const std::string& path);

// Same, from a string; `source_name` stands for the file name in messages, and relative mesh
// paths resolve against `base_dir`.
RobotModel LoadUrdfString(const std::string& xml, const std::string& source_name,
                          const std::string& base_dir = ".");

}  // namespace sb::physics
