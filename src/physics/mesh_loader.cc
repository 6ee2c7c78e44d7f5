#include "physics/mesh_loader.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>

#include "common/error.h"

namespace sb::physics {

std::vector<Vec3> LoadMeshVertices(const std::string& path, const Vec3& scale,
                                   const std::string& context) {
  Assimp::Importer importer;
  // why: Bullet's and ROS's readers take a COLLADA file's node transforms and <unit> but keep Z_UP
  // files as they are; assimp would otherwise turn Z_UP into its own Y-up convention.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(path, aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mNumMeshes == 0)
    throw InputError(context + ": mesh '" + path + "' cannot be read: " +
                     (scene ? std::string("no meshes in file") : importer.GetErrorString()));
  size_t vertex_count = 0, face_count = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    vertex_count += scene->mMeshes[m]->mNumVertices;
    face_count += scene->mMeshes[m]->mNumFaces;
  }
  // checked before the node transforms are applied, whose step drops empty meshes with a
  // message about orphaned nodes
  if (vertex_count == 0) throw InputError(context + ": mesh '" + path + "' has no vertices");
  if (face_count == 0)
    throw InputError(context + ": mesh '" + path + "' has no faces (only " +
                     std::to_string(vertex_count) + " loose vertices)");
  scene = importer.ApplyPostProcessing(aiProcess_PreTransformVertices);
  if (scene == nullptr)
    throw InputError(context + ": mesh '" + path +
                     "' cannot be read: " + importer.GetErrorString());
  std::vector<Vec3> vertices;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      vertices.emplace_back(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
    }
  }
  return vertices;
}

}  // namespace sb::physics
