// libFuzzer harness: the URDF loader, skillbridge extensions and dialects included. Any input must
// load or throw InputError; anything else (a crash, a sanitizer report, another exception, a
// hang) is a bug. Meshes named by relative paths resolve against $SB_FUZZ_MESH_DIR
// (scripts/fuzz.sh points it at the test robots' meshes).
//
// The mesh reader is memoized here, per file: the loader reads every <mesh> through assimp to
// check it, which was most of an execution's time (docs/reliability.md, "Speed"), while the
// mesh files themselves are not what is fuzzed (only the URDF text is mutated) and do not change
// during a run. A file's first read goes through the real reader (src/physics/mesh_loader.cc,
// compiled into this harness under another name); a file it refuses is read again each time,
// so every error is the real one.
#include <console_bridge/console.h>

#include <cstdint>
#include <cstdlib>
#include <map>
#include <string>

#include "fuzz/fuzz_harness.h"
#include "physics/urdf_loader.h"

#define LoadMeshVertices LoadMeshVerticesUncached
#include "physics/mesh_loader.cc"  // NOLINT(bugprone-suspicious-include): the real reader, renamed
#undef LoadMeshVertices

namespace sb::physics {

// Replaces the library's definition at link time (mesh_loader.o is then not taken from the
// archive; a second definition would be a link error, not a silent choice).
std::vector<Vec3> LoadMeshVertices(const std::string& path, const Vec3& scale,
                                   const std::string& context) {
  static std::map<std::string, std::vector<Vec3>> unscaled;  // path -> vertices at scale 1
  auto it = unscaled.find(path);
  if (it == unscaled.end())
    it = unscaled.emplace(path, LoadMeshVerticesUncached(path, Vec3::Ones(), context)).first;
  std::vector<Vec3> vertices;
  vertices.reserve(it->second.size());
  // as the real reader: each coordinate (a float widened exactly) times the scale
  for (const Vec3& v : it->second) vertices.emplace_back(v.cwiseProduct(scale));
  return vertices;
}

}  // namespace sb::physics

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // urdfdom reports its own rejections on the console; they are expected here
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const char* dir = std::getenv("SB_FUZZ_MESH_DIR");
  const std::string xml(reinterpret_cast<const char*>(data), size);
  sb::fuzz::ReadOrRefuse([&] {
    const sb::physics::RobotModel model =
        sb::physics::LoadUrdfString(xml, "fuzz.urdf", dir ? dir : ".");
    // touch what the loader built, so a bad index shows here
    double mass = model.TotalMass();
    for (int d : model.dof_joints) mass += model.links.at(model.joints.at(d).child_link).mass;
    if (mass < 0) std::abort();
  });
  return 0;
}
