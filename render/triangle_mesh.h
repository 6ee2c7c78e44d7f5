#pragma once
// Indexed triangle meshes on the CPU: the unit primitives the renderer scales per shape, and
// meshes read from disk through assimp (cached by path).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace sb::render {

struct TriangleMesh {
  std::vector<float> positions;   // (nvertex x 3) in the mesh frame (m for unit primitives)
  std::vector<float> normals;     // (nvertex x 3) unit vertex normals
  std::vector<uint32_t> indices;  // (ntriangle x 3), counter-clockwise seen from outside

  size_t vertex_count() const { return positions.size() / 3; }
  size_t triangle_count() const { return indices.size() / 3; }
};

// Unit primitives, centred at the origin. Cylinders and capsule parts lie along z.
TriangleMesh MakeUnitCube();                            // [-1, 1]^3, flat-shaded faces
TriangleMesh MakeUnitSphere(int slices, int stacks);    // radius 1
TriangleMesh MakeUnitCylinderSide(int slices);          // radius 1, z in [-1, 1], no caps
TriangleMesh MakeUnitDisk(int slices, bool facing_up);  // radius 1 at z = 0, normal +z or -z
TriangleMesh MakeUnitHemisphere(int slices, int stacks, bool upper);  // radius 1, z >= 0 or <= 0

// Reads any format assimp reads (OBJ, STL, DAE, ...): all meshes of the file, node transforms
// applied, triangulated, with smooth normals where the file has none. Throws InputError naming
// the file if it cannot be read or holds no triangles.
TriangleMesh LoadMeshFile(const std::string& path);

// Loads each path once; later lookups return the cached mesh. Not thread-safe: one per renderer.
class MeshCache {
 public:
  const TriangleMesh& Get(const std::string& path);
  size_t size() const { return meshes_.size(); }

 private:
  std::map<std::string, TriangleMesh> meshes_;
};

}  // namespace sb::render
