#pragma once
// Mesh vertices through assimp, for convex-hull colliders (and for the renderer's own loader to
// agree on what a readable mesh is).
#include <string>
#include <vector>

#include "physics/types.h"

namespace sb::physics {

// All vertices of every mesh in the file, scaled, in the file's frame: node transforms and a
// COLLADA <unit> applied, a COLLADA up axis ignored (Z up, as Bullet and ROS read it). Throws
// InputError naming the file (and `context`, e.g. "robot.urdf:42: link 'hand'") if assimp cannot
// read it or it has no vertices.
std::vector<Vec3> LoadMeshVertices(const std::string& path, const Vec3& scale,
                                   const std::string& context);

}  // namespace sb::physics
