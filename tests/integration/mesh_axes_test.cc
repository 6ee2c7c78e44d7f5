// The renderer and the physics read a mesh file in the same axes: a Z_UP COLLADA file of the
// test corpus gives the same vertex bounds through render::LoadMeshFile and
// physics::LoadMeshVertices (assimp would otherwise turn Z_UP into Y-up for one of them).
#include <doctest/doctest.h>

#include <algorithm>
#include <limits>
#include <string>

#include "physics/mesh_loader.h"
#include "render/triangle_mesh.h"

namespace sb {
namespace {

TEST_CASE("a Z_UP COLLADA mesh has the same bounds for the renderer and the physics") {
  for (const char* file : {"base.dae", "shoulder.dae"}) {
    const std::string path = std::string(SB_SOURCE_DIR) + "/tests/data/robots/arm6/meshes/" + file;
    CAPTURE(path);
    const render::TriangleMesh drawn = render::LoadMeshFile(path);
    const std::vector<physics::Vec3> collided =
        physics::LoadMeshVertices(path, physics::Vec3::Ones(), "test");
    REQUIRE(drawn.vertex_count() > 0);
    REQUIRE(!collided.empty());
    for (int axis = 0; axis < 3; ++axis) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (size_t v = 0; v < drawn.vertex_count(); ++v) {
        lo = std::min(lo, double(drawn.positions[3 * v + axis]));
        hi = std::max(hi, double(drawn.positions[3 * v + axis]));
      }
      double plo = std::numeric_limits<double>::infinity(), phi = -plo;
      for (const physics::Vec3& p : collided) {
        plo = std::min(plo, p[axis]);
        phi = std::max(phi, p[axis]);
      }
      CAPTURE(axis);
      // float positions in the renderer: agreement to a micrometre
      CHECK(std::abs(lo - plo) < 1e-6);
      CHECK(std::abs(hi - phi) < 1e-6);
    }
  }
}

}  // namespace
}  // namespace sb
