#include "physics/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>

#include "common/error.h"

namespace sb::physics {

std::vector<Vec3> LoadMeshVertices(const std::string& path, const Vec3& scale,
                                   const std::string& context) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mNumMeshes == 0)
    throw InputError(context + ": mesh '" + path + "' cannot be read: " +
                     (scene ? std::string("no meshes in file") : importer.GetErrorString()));
  std::vector<Vec3> vertices;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      vertices.emplace_back(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
    }
  }
  if (vertices.empty()) throw InputError(context + ": mesh '" + path + "' has no vertices");
  return vertices;
}

}  // namespace sb::physics
