#include "render/gpu_mesh.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include "common/error.h"

namespace sb::render {

namespace {

GLuint Upload(GLenum target, const void* data, size_t bytes) {
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(target, buffer);
  glBufferData(target, static_cast<GLsizeiptr>(bytes), data, GL_STATIC_DRAW);
  glBindBuffer(target, 0);
  return buffer;
}

}  // namespace

GpuMesh UploadMesh(const TriangleMesh& mesh, const std::vector<float>& colors,
                   const std::vector<float>& texcoords) {
  const size_t n = mesh.vertex_count();
  SB_CHECK(mesh.normals.size() == 3 * n, "normals " << mesh.normals.size() << " for " << n);
  SB_CHECK(colors.empty() || colors.size() == 3 * n, "colors " << colors.size() << " for " << n);
  SB_CHECK(texcoords.empty() || texcoords.size() == 2 * n,
           "texcoords " << texcoords.size() << " for " << n);
  GpuMesh gpu;
  gpu.positions = Upload(GL_ARRAY_BUFFER, mesh.positions.data(), mesh.positions.size() * 4);
  gpu.normals = Upload(GL_ARRAY_BUFFER, mesh.normals.data(), mesh.normals.size() * 4);
  if (!colors.empty()) gpu.colors = Upload(GL_ARRAY_BUFFER, colors.data(), colors.size() * 4);
  if (!texcoords.empty()) {
    gpu.texcoords = Upload(GL_ARRAY_BUFFER, texcoords.data(), texcoords.size() * 4);
  }
  gpu.indices = Upload(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.data(), mesh.indices.size() * 4);
  gpu.index_count = static_cast<int>(mesh.indices.size());
  return gpu;
}

void DrawMesh(const GpuMesh& mesh) {
  glEnableClientState(GL_VERTEX_ARRAY);
  glBindBuffer(GL_ARRAY_BUFFER, mesh.positions);
  glVertexPointer(3, GL_FLOAT, 0, nullptr);
  glEnableClientState(GL_NORMAL_ARRAY);
  glBindBuffer(GL_ARRAY_BUFFER, mesh.normals);
  glNormalPointer(GL_FLOAT, 0, nullptr);
  if (mesh.colors != 0) {
    glEnableClientState(GL_COLOR_ARRAY);
    glBindBuffer(GL_ARRAY_BUFFER, mesh.colors);
    glColorPointer(3, GL_FLOAT, 0, nullptr);
  }
  if (mesh.texcoords != 0) {
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glBindBuffer(GL_ARRAY_BUFFER, mesh.texcoords);
    glTexCoordPointer(2, GL_FLOAT, 0, nullptr);
  }
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.indices);
  glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}

}  // namespace sb::render
