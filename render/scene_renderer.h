#pragma once
// Headless renderer of a list of physics::VisualInstance (read only; nothing is written back).
// Fixed-function OpenGL 1.x in an OSMesa context (llvmpipe, no display): shaded primitives and
// assimp meshes, an infinite-looking checker floor for each kPlane, a sky gradient, planar
// shadows, and the 2-D overlay of overlay.h.
//
//   sb::render::Renderer renderer({.width = 640, .height = 480});
//   Image frame = renderer.Render(instances, ResolveCamera(WalkerCamera(), instances), &overlay);
//   WritePng("frame.png", frame);
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "physics/types.h"
#include "render/camera.h"
#include "render/gpu_mesh.h"
#include "render/image.h"
#include "render/osmesa_context.h"
#include "render/overlay.h"
#include "render/triangle_mesh.h"

namespace sb::render {

struct RenderOptions {
  int width = 640;                    // output frame width (px), 1..8192
  int height = 480;                   // output frame height (px), 1..8192
  int supersample = 2;                // anti-aliasing: render at this multiple and box-filter, 1..4
  bool sky_gradient = true;           // false: plain `background`
  Rgb8 background{160, 190, 220};     // clear colour when sky_gradient is false
  Vec3 sky_zenith{0.40, 0.60, 0.80};  // sky colour straight up (linear RGB in [0, 1])
  Vec3 sky_horizon{0.86, 0.91, 0.96};  // sky colour at the horizon; also the fog colour
  Vec3 to_light_W{0.35, -0.55, 1.0};   // direction towards the directional ("sun") light
  double ambient = 0.30;               // global ambient intensity
  double sun_diffuse = 0.65;           // sun diffuse intensity
  double headlight_diffuse = 0.25;     // diffuse light from the camera, as MuJoCo's headlight
  double specular = 0.20;              // sun specular intensity on shapes (floor has none)
  bool shadows = true;                 // planar shadows of shapes on each kPlane
  double shadow_alpha = 0.35;          // shadow darkness in [0, 1]
  double floor_cell = 0.5;             // checker cell edge (m)
  double floor_extent = 150.0;         // half size of the drawn floor square around the camera (m)
  double floor_anisotropy = 1.0;       // texture anisotropy, 1..16; > 1 sharpens the far floor but
                                       // costs about 5x the frame time on llvmpipe (measured at 8)
  bool fog = true;                     // fade the floor into the horizon colour
  double fog_start = 25.0;             // eye distance where fog begins (m)
  double fog_end = 120.0;  // eye distance of full fog (m), < floor_extent hides the edge
  double znear = 0.02;     // near clip (m)
  double zfar = 400.0;     // far clip (m)
  int slices = 32;         // tessellation of round shapes around their axis
};

// Throws InputError naming the field unless the options are in range.
void CheckRenderOptions(const RenderOptions& options);

// One Renderer owns one GL context; use it from one thread at a time (OpenGL binds a context to
// the calling thread). Separate Renderers may run on separate threads.
class Renderer {
 public:
  explicit Renderer(const RenderOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws the scene seen by camera, then the overlay if given. The result is options().width x
  // options().height. Throws InputError for a bad camera, a non-finite or negative shape size
  // (naming the body), or an unreadable mesh (naming the file). Deterministic: the same inputs
  // give the same pixels.
  Image Render(const std::vector<physics::VisualInstance>& scene, const Camera& camera,
               const OverlayState* overlay = nullptr);
  // The same into *frame, reusing its storage (no allocation per frame once it has the size).
  void RenderInto(const std::vector<physics::VisualInstance>& scene, const Camera& camera,
                  const OverlayState* overlay, Image* frame);

  // Loads (and caches) every mesh the scene uses, so a bad file fails before a long recording.
  void Preload(const std::vector<physics::VisualInstance>& scene);

  void SetResolution(int width, int height);
  const RenderOptions& options() const { return options_; }
  size_t cached_mesh_count() const { return meshes_.size(); }

 private:
  struct Meshes;  // unit primitives, sky and floor in GL buffers, created with the context
  void SetUpFrame(const Camera& camera);
  void DrawSky();
  void DrawFloor(const physics::VisualInstance& plane, const Vec3& eye_W);
  void DrawGeometry(const physics::VisualInstance& instance);
  void DrawShadows(const std::vector<const physics::VisualInstance*>& casters,
                   const physics::VisualInstance& plane);
  const GpuMesh& MeshBuffers(const std::string& path);

  RenderOptions options_;
  std::unique_ptr<OsMesaContext> context_;
  std::unique_ptr<Meshes> gpu_;
  MeshCache meshes_;
  std::map<std::string, GpuMesh> mesh_buffers_;  // path -> uploaded mesh
  unsigned floor_texture_ = 0;
  double view_[16] = {};  // world-to-eye matrix, column-major
};

}  // namespace sb::render
