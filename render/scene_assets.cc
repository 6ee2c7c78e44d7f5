#include "render/scene_assets.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace sb::render {

namespace {
constexpr int kFloorTexels = 64;  // texture covers 2 x 2 checker cells
}  // namespace

physics::Vec3 SkyColor(const physics::Vec3& horizon, const physics::Vec3& zenith, double z) {
  return horizon + (zenith - horizon) * std::pow(std::clamp(z, 0.0, 1.0), 0.6);
}

GpuMesh UploadSky(const physics::Vec3& horizon, const physics::Vec3& zenith) {
  const TriangleMesh sphere = MakeUnitSphere(48, 24);
  std::vector<float> colors;
  for (size_t i = 0; i < sphere.vertex_count(); ++i) {
    const double z = sphere.positions[3 * i + 2];
    const physics::Vec3 c = SkyColor(horizon, zenith, z);
    colors.insert(colors.end(), {static_cast<float>(c.x()), static_cast<float>(c.y()),
                                 static_cast<float>(c.z())});
  }
  return UploadMesh(sphere, colors);
}

GpuMesh UploadFloor(double extent, double period) {
  const int tiles =
      std::max(2, static_cast<int>(std::ceil(2.0 * extent / std::max(period, extent / 30.0))));
  const double tile = 2.0 * extent / tiles;
  TriangleMesh grid;
  std::vector<float> texcoords;
  for (int i = 0; i <= tiles; ++i) {
    for (int j = 0; j <= tiles; ++j) {
      const double x = -extent + j * tile, y = -extent + i * tile;
      grid.positions.insert(grid.positions.end(),
                            {static_cast<float>(x), static_cast<float>(y), 0.0f});
      grid.normals.insert(grid.normals.end(), {0.0f, 0.0f, 1.0f});
      texcoords.insert(texcoords.end(),
                       {static_cast<float>(x / period), static_cast<float>(y / period)});
    }
  }
  const uint32_t row = tiles + 1;
  for (int i = 0; i < tiles; ++i) {
    for (int j = 0; j < tiles; ++j) {
      const uint32_t a = i * row + j, b = a + 1, c = a + row, d = c + 1;
      grid.indices.insert(grid.indices.end(), {a, b, d, a, d, c});
    }
  }
  return UploadMesh(grid, {}, texcoords);
}

// the mipmap chain is built here by 2x2 averaging: no GLU, no extension needed
unsigned MakeFloorTexture(double anisotropy) {
  std::vector<uint8_t> level(kFloorTexels * kFloorTexels * 3);
  const int cell = kFloorTexels / 2;
  for (int y = 0; y < kFloorTexels; ++y) {
    for (int x = 0; x < kFloorTexels; ++x) {
      const bool light = ((x / cell) + (y / cell)) % 2 == 0;
      const bool edge = (x % cell) == 0 || (y % cell) == 0;
      const uint8_t v = edge ? 150 : (light ? 255 : 205);
      for (int k = 0; k < 3; ++k) level[(y * kFloorTexels + x) * 3 + k] = v;
    }
  }
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  int size = kFloorTexels;
  for (int lod = 0; size >= 1; ++lod) {
    glTexImage2D(GL_TEXTURE_2D, lod, GL_RGB8, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE,
                 level.data());
    if (size == 1) break;
    const int half = size / 2;
    std::vector<uint8_t> next(half * half * 3);
    for (int y = 0; y < half; ++y) {
      for (int x = 0; x < half; ++x) {
        for (int k = 0; k < 3; ++k) {
          const int sum = level[((2 * y) * size + 2 * x) * 3 + k] +
                          level[((2 * y) * size + 2 * x + 1) * 3 + k] +
                          level[((2 * y + 1) * size + 2 * x) * 3 + k] +
                          level[((2 * y + 1) * size + 2 * x + 1) * 3 + k];
          next[(y * half + x) * 3 + k] = static_cast<uint8_t>((sum + 2) / 4);
        }
      }
    }
    level = std::move(next);
    size = half;
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  // anisotropic filtering keeps the far floor crisp, at a high cost on llvmpipe
  const char* extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  if (anisotropy > 1.0 && extensions != nullptr &&
      std::strstr(extensions, "GL_EXT_texture_filter_anisotropic")) {
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, static_cast<float>(anisotropy));
  }
  return texture;
}

}  // namespace sb::render
