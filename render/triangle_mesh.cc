#include "render/triangle_mesh.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "common/error.h"

namespace sb::render {

namespace {

constexpr double kPi = std::numbers::pi;

void AddVertex(TriangleMesh* mesh, double x, double y, double z, double nx, double ny, double nz) {
  mesh->positions.insert(mesh->positions.end(),
                         {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)});
  mesh->normals.insert(mesh->normals.end(),
                       {static_cast<float>(nx), static_cast<float>(ny), static_cast<float>(nz)});
}

void AddTriangle(TriangleMesh* mesh, uint32_t a, uint32_t b, uint32_t c) {
  mesh->indices.insert(mesh->indices.end(), {a, b, c});
}

// A (slices + 1) x (stacks + 1) grid of sphere vertices with polar angle in [theta0, theta1].
TriangleMesh SphereBand(int slices, int stacks, double theta0, double theta1) {
  SB_CHECK(slices >= 3 && stacks >= 1, "slices " << slices << " stacks " << stacks);
  TriangleMesh mesh;
  for (int i = 0; i <= stacks; ++i) {
    const double theta = theta0 + (theta1 - theta0) * i / stacks;  // from +z
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2.0 * kPi * j / slices;
      const double x = std::sin(theta) * std::cos(phi);
      const double y = std::sin(theta) * std::sin(phi);
      const double z = std::cos(theta);
      AddVertex(&mesh, x, y, z, x, y, z);
    }
  }
  const uint32_t row = slices + 1;
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const uint32_t a = i * row + j, b = a + 1, c = a + row, d = c + 1;
      AddTriangle(&mesh, a, c, b);
      AddTriangle(&mesh, b, c, d);
    }
  }
  return mesh;
}

}  // namespace

TriangleMesh MakeUnitCube() {
  TriangleMesh mesh;
  // one quad per face: normal n, in-face axes u and v with u x v = n
  const int faces[6][9] = {{1, 0, 0, 0, 1, 0, 0, 0, 1}, {-1, 0, 0, 0, 0, 1, 0, 1, 0},
                           {0, 1, 0, 0, 0, 1, 1, 0, 0}, {0, -1, 0, 1, 0, 0, 0, 0, 1},
                           {0, 0, 1, 1, 0, 0, 0, 1, 0}, {0, 0, -1, 0, 1, 0, 1, 0, 0}};
  for (const auto& f : faces) {
    const uint32_t base = static_cast<uint32_t>(mesh.vertex_count());
    const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corners) {
      AddVertex(&mesh, f[0] + c[0] * f[3] + c[1] * f[6], f[1] + c[0] * f[4] + c[1] * f[7],
                f[2] + c[0] * f[5] + c[1] * f[8], f[0], f[1], f[2]);
    }
    AddTriangle(&mesh, base, base + 1, base + 2);
    AddTriangle(&mesh, base, base + 2, base + 3);
  }
  return mesh;
}

TriangleMesh MakeUnitSphere(int slices, int stacks) { return SphereBand(slices, stacks, 0.0, kPi); }

TriangleMesh MakeUnitHemisphere(int slices, int stacks, bool upper) {
  return upper ? SphereBand(slices, stacks, 0.0, kPi / 2)
               : SphereBand(slices, stacks, kPi / 2, kPi);
}

TriangleMesh MakeUnitCylinderSide(int slices) {
  SB_CHECK(slices >= 3, "slices " << slices);
  TriangleMesh mesh;
  for (int j = 0; j <= slices; ++j) {
    const double phi = 2.0 * kPi * j / slices;
    const double x = std::cos(phi), y = std::sin(phi);
    AddVertex(&mesh, x, y, 1.0, x, y, 0.0);
    AddVertex(&mesh, x, y, -1.0, x, y, 0.0);
  }
  for (int j = 0; j < slices; ++j) {
    const uint32_t top = 2 * j, bottom = top + 1, next_top = top + 2, next_bottom = top + 3;
    AddTriangle(&mesh, top, bottom, next_bottom);
    AddTriangle(&mesh, top, next_bottom, next_top);
  }
  return mesh;
}

TriangleMesh MakeUnitDisk(int slices, bool facing_up) {
  SB_CHECK(slices >= 3, "slices " << slices);
  TriangleMesh mesh;
  const double nz = facing_up ? 1.0 : -1.0;
  AddVertex(&mesh, 0, 0, 0, 0, 0, nz);
  for (int j = 0; j <= slices; ++j) {
    const double phi = 2.0 * kPi * j / slices;
    AddVertex(&mesh, std::cos(phi), std::sin(phi), 0, 0, 0, nz);
  }
  for (int j = 1; j <= slices; ++j) {
    if (facing_up) {
      AddTriangle(&mesh, 0, j, j + 1);
    } else {
      AddTriangle(&mesh, 0, j + 1, j);
    }
  }
  return mesh;
}

TriangleMesh LoadMeshFile(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError("mesh '" + path + "': file does not exist");
  }
  Assimp::Importer importer;
  // why: as the physics' mesh loader (src/physics/mesh_loader.cc) and Bullet's and ROS's readers,
  // keep a Z_UP COLLADA file's axes; assimp would turn it into its Y-up convention, and the
  // picture would no longer show the collision shape
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices |
                aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError("mesh '" + path + "': cannot read: " + importer.GetErrorString());
  }
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    if (!(part->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    const uint32_t base = static_cast<uint32_t>(mesh.vertex_count());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      const aiVector3D n = part->mNormals ? part->mNormals[v] : aiVector3D(0, 0, 1);
      mesh.positions.insert(mesh.positions.end(), {p.x, p.y, p.z});
      mesh.normals.insert(mesh.normals.end(), {n.x, n.y, n.z});
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;
      AddTriangle(&mesh, base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]);
    }
  }
  if (mesh.indices.empty()) throw InputError("mesh '" + path + "': holds no triangles");
  return mesh;
}

const TriangleMesh& MeshCache::Get(const std::string& path) {
  auto it = meshes_.find(path);
  if (it == meshes_.end()) it = meshes_.emplace(path, LoadMeshFile(path)).first;
  return it->second;
}

}  // namespace sb::render
