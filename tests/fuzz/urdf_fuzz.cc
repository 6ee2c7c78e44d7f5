// libFuzzer harness: the URDF loader, skillbridge extensions and dialects included. Any input must
// load or throw InputError; anything else (a crash, a sanitizer report, another exception, a
// hang) is a bug. Meshes named by relative paths resolve against $SB_FUZZ_MESH_DIR
// (scripts/fuzz.sh points it at the test robots' meshes).
#include <console_bridge/console.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "common/error.h"
#include "physics/urdf_loader.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // urdfdom reports its own rejections on the console; they are expected here
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const char* dir = std::getenv("SB_FUZZ_MESH_DIR");
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    const sb::physics::RobotModel model =
        sb::physics::LoadUrdfString(xml, "fuzz.urdf", dir ? dir : ".");
    // touch what the loader built, so a bad index shows here
    double mass = model.TotalMass();
    for (int d : model.dof_joints) mass += model.links.at(model.joints.at(d).child_link).mass;
    if (mass < 0) std::abort();
  } catch (const sb::InputError&) {
  }
  return 0;
}
