#pragma once
// A static triangle mesh in OpenGL buffer objects (GL 1.5), drawn with glDrawElements under the
// fixed-function pipeline. why: display lists of immediate-mode geometry made Mesa allocate and
// page-fault on every replay (measured: about 4x slower frames); static buffers do not.
// Every function needs the owning context current; buffers die with the context.
#include <vector>

#include "render/triangle_mesh.h"

namespace sb::render {

struct GpuMesh {
  unsigned positions = 0;  // buffer names; 0 when absent
  unsigned normals = 0;
  unsigned colors = 0;     // (nvertex x 3) RGB in [0, 1], optional
  unsigned texcoords = 0;  // (nvertex x 2), optional
  unsigned indices = 0;
  int index_count = 0;
};

// Uploads a mesh with optional per-vertex colours and texture coordinates.
GpuMesh UploadMesh(const TriangleMesh& mesh, const std::vector<float>& colors = {},
                   const std::vector<float>& texcoords = {});

// Draws it with the current matrices, colour and state; arrays it lacks stay disabled.
void DrawMesh(const GpuMesh& mesh);

}  // namespace sb::render
