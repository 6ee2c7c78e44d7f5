#pragma once
// The renderer's fixed scenery, uploaded once per context: the sky dome, the floor grid and the
// floor's checker texture. Each function needs the owning GL context current.
#include "physics/types.h"
#include "render/gpu_mesh.h"

namespace sb::render {

// Sky colour for a view direction with world z component z: horizon colour for z <= 0, the
// zenith colour at z = 1, blended by z^0.6 between (so most of the sky is light).
physics::Vec3 SkyColor(const physics::Vec3& horizon, const physics::Vec3& zenith, double z);

// A unit sphere with SkyColor per vertex; drawn around the eye without depth, it is the sky.
GpuMesh UploadSky(const physics::Vec3& horizon, const physics::Vec3& zenith);

// The floor as a grid of square tiles in its plane (z = 0) spanning [-extent, extent]^2 (m), with
// texture coordinates in checker periods (m). why: fixed-function GL evaluates fog and lighting
// per vertex, so one huge quad would take the fog of its far corners everywhere; tiles keep the
// interpolation local.
GpuMesh UploadFloor(double extent, double period);

// A 64 x 64 texel checker (2 x 2 cells, light 255 and dark 205, with 150 grey cell edges, as
// MuJoCo's builtin="checker" mark="edge") with its full mipmap chain. anisotropy > 1 enables
// GL_EXT_texture_filter_anisotropic where present. Returns the texture name.
unsigned MakeFloorTexture(double anisotropy);

}  // namespace sb::render
