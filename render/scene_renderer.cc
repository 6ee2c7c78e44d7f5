#include "render/scene_renderer.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <sstream>

#include "common/error.h"
#include "render/gpu_mesh.h"
#include "render/scene_assets.h"

namespace sb::render {

using physics::Pose;
using physics::ShapeType;
using physics::VisualInstance;

struct Renderer::Meshes {
  GpuMesh cube, sphere, cylinder_side, disk_up, disk_down, hemi_up, hemi_down, sky, floor;
};

namespace {

// Column-major 4x4 of a pose, as glMultMatrixd wants.
void PoseMatrix(const Pose& X, double m[16]) {
  const Eigen::Matrix3d R = X.q.normalized().toRotationMatrix();
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) m[c * 4 + r] = R(r, c);
    m[c * 4 + 3] = 0.0;
  }
  m[12] = X.p.x();
  m[13] = X.p.y();
  m[14] = X.p.z();
  m[15] = 1.0;
}

std::string ShapeLabel(const VisualInstance& instance) {
  return "body '" + instance.body + "' shape '" + instance.shape.name + "'";
}

// Rejects sizes that would draw garbage: non-finite or negative extents, non-finite poses.
void CheckInstance(const VisualInstance& instance) {
  const auto& s = instance.shape;
  if (!instance.X_WS.p.allFinite() || !instance.X_WS.q.coeffs().allFinite() ||
      instance.X_WS.q.norm() < 1e-9) {
    throw InputError("render: " + ShapeLabel(instance) + ": pose X_WS is not finite");
  }
  if (s.type == ShapeType::kPlane) return;
  const Vec3 size = s.type == ShapeType::kMesh ? s.mesh_scale : s.size;
  if (!size.allFinite() || (size.array() < 0.0).any()) {
    std::ostringstream msg;
    msg << "render: " << ShapeLabel(instance) << " field '"
        << (s.type == ShapeType::kMesh ? "mesh_scale" : "size") << "': value '" << size.transpose()
        << "': must be finite and >= 0";
    throw InputError(msg.str());
  }
  if (!s.rgba.allFinite())
    throw InputError("render: " + ShapeLabel(instance) + ": rgba not finite");
}

Eigen::Vector4d Tinted(const VisualInstance& instance, const OverlayState* overlay) {
  Eigen::Vector4d rgba = instance.shape.rgba.cwiseMax(0.0).cwiseMin(1.0);
  if (overlay != nullptr && overlay->transition && overlay->transition_tint_robot &&
      instance.is_robot) {
    const Rgb8 c = overlay->transition_color;
    rgba.head<3>() = 0.45 * rgba.head<3>() + 0.55 * Eigen::Vector3d(c.r, c.g, c.b) / 255.0;
  }
  return rgba;
}

}  // namespace

void CheckRenderOptions(const RenderOptions& o) {
  auto fail = [](const std::string& field, double value, const std::string& problem) {
    std::ostringstream msg;
    msg << "render options field '" << field << "': value '" << value << "': " << problem;
    throw InputError(msg.str());
  };
  if (o.width < 1 || o.width > 8192) fail("width", o.width, "must be in [1, 8192]");
  if (o.height < 1 || o.height > 8192) fail("height", o.height, "must be in [1, 8192]");
  if (o.supersample < 1 || o.supersample > 4) fail("supersample", o.supersample, "must be 1..4");
  if (!(o.znear > 0.0)) fail("znear", o.znear, "must be > 0");
  if (!(o.zfar > o.znear)) fail("zfar", o.zfar, "must be > znear");
  if (!(o.floor_cell > 0.0)) fail("floor_cell", o.floor_cell, "must be > 0");
  if (!(o.floor_extent > 0.0)) fail("floor_extent", o.floor_extent, "must be > 0");
  if (!(o.floor_anisotropy >= 1.0 && o.floor_anisotropy <= 16.0)) {
    fail("floor_anisotropy", o.floor_anisotropy, "must be in [1, 16]");
  }
  if (o.slices < 3 || o.slices > 256) fail("slices", o.slices, "must be in [3, 256]");
  if (!(o.to_light_W.norm() > 0.0)) fail("to_light_W", o.to_light_W.norm(), "must be non-zero");
  if (!(o.shadow_alpha >= 0.0 && o.shadow_alpha <= 1.0)) {
    fail("shadow_alpha", o.shadow_alpha, "must be in [0, 1]");
  }
}

Renderer::Renderer(const RenderOptions& options) : options_(options) {
  CheckRenderOptions(options_);
  context_ = std::make_unique<OsMesaContext>(options_.width * options_.supersample,
                                             options_.height * options_.supersample);
  gpu_ = std::make_unique<Meshes>();
  const int n = options_.slices;
  gpu_->cube = UploadMesh(MakeUnitCube());
  gpu_->sphere = UploadMesh(MakeUnitSphere(n, n / 2));
  gpu_->cylinder_side = UploadMesh(MakeUnitCylinderSide(n));
  gpu_->disk_up = UploadMesh(MakeUnitDisk(n, true));
  gpu_->disk_down = UploadMesh(MakeUnitDisk(n, false));
  gpu_->hemi_up = UploadMesh(MakeUnitHemisphere(n, n / 4, true));
  gpu_->hemi_down = UploadMesh(MakeUnitHemisphere(n, n / 4, false));
  gpu_->sky = UploadSky(options_.sky_horizon, options_.sky_zenith);
  gpu_->floor = UploadFloor(options_.floor_extent, 2.0 * options_.floor_cell);
  floor_texture_ = MakeFloorTexture(options_.floor_anisotropy);
}

// buffers and textures die with the context
Renderer::~Renderer() = default;

void Renderer::SetResolution(int width, int height) {
  RenderOptions next = options_;
  next.width = width;
  next.height = height;
  CheckRenderOptions(next);
  options_ = next;
}

const GpuMesh& Renderer::MeshBuffers(const std::string& path) {
  auto it = mesh_buffers_.find(path);
  if (it == mesh_buffers_.end())
    it = mesh_buffers_.emplace(path, UploadMesh(meshes_.Get(path))).first;
  return it->second;
}

void Renderer::Preload(const std::vector<VisualInstance>& scene) {
  context_->MakeCurrent(options_.width * options_.supersample,
                        options_.height * options_.supersample);
  for (const auto& instance : scene) {
    if (instance.shape.type == ShapeType::kMesh) MeshBuffers(instance.shape.mesh_path);
  }
}

void Renderer::SetUpFrame(const Camera& camera) {
  const int w = options_.width * options_.supersample;
  const int h = options_.height * options_.supersample;
  glViewport(0, 0, w, h);

  // projection: symmetric perspective frustum
  const double aspect = static_cast<double>(w) / h;
  const double top = options_.znear * std::tan(camera.fovy_deg * std::numbers::pi / 360.0);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-top * aspect, top * aspect, -top, top, options_.znear, options_.zfar);

  // view: rows of the rotation are the camera's right, up and backward axes in W
  const Vec3 f = (camera.target_W - camera.position_W).normalized();
  const Vec3 s = f.cross(camera.up_W).normalized();
  const Vec3 u = s.cross(f);
  const Vec3 axes[3] = {s, u, -f};
  std::fill(std::begin(view_), std::end(view_), 0.0);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) view_[c * 4 + r] = axes[r][c];
    view_[12 + r] = -axes[r].dot(camera.position_W);
  }
  view_[15] = 1.0;
  glMatrixMode(GL_MODELVIEW);
}

void Renderer::DrawSky() {
  // the dome follows the camera's rotation only, so it sits at infinity
  double rotation[16];
  std::copy(std::begin(view_), std::end(view_), rotation);
  rotation[12] = rotation[13] = rotation[14] = 0.0;
  glLoadMatrixd(rotation);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDepthMask(GL_FALSE);
  DrawMesh(gpu_->sky);
  glDepthMask(GL_TRUE);
}

void Renderer::DrawFloor(const VisualInstance& plane, const Vec3& eye_W) {
  // a large square centred under the eye, snapped to the texture period so the checker is fixed
  // in the world; fog hides its edge
  const double period = 2.0 * options_.floor_cell;
  const Vec3 eye_S = plane.X_WS.Inverse() * eye_W;
  const double cx = std::floor(eye_S.x() / period) * period;
  const double cy = std::floor(eye_S.y() / period) * period;
  double m[16];
  PoseMatrix(plane.X_WS, m);
  glLoadMatrixd(view_);
  glMultMatrixd(m);

  const GLfloat no_specular[4] = {0, 0, 0, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, no_specular);
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, floor_texture_);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  const Eigen::Vector4d rgba = plane.shape.rgba.cwiseMax(0.0).cwiseMin(1.0);
  glColor4d(rgba[0], rgba[1], rgba[2], 1.0);

  // the floor marks the stencil with 1 so shadows land on it only
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  // the grid is compiled around the origin; (cx, cy) is a whole number of texture periods, so
  // shifting it leaves texture coordinates unchanged modulo 1
  glTranslated(cx, cy, 0.0);
  DrawMesh(gpu_->floor);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_TEXTURE_2D);
}

void Renderer::DrawGeometry(const VisualInstance& instance) {
  const auto& shape = instance.shape;
  double m[16];
  PoseMatrix(instance.X_WS, m);
  glPushMatrix();
  glMultMatrixd(m);
  const double r = shape.size.x();
  const double half_length = shape.size.y();
  switch (shape.type) {
    case ShapeType::kBox:
      glScaled(shape.size.x(), shape.size.y(), shape.size.z());
      DrawMesh(gpu_->cube);
      break;
    case ShapeType::kSphere:
      glScaled(r, r, r);
      DrawMesh(gpu_->sphere);
      break;
    case ShapeType::kCylinder:
    case ShapeType::kCapsule: {
      const bool capsule = shape.type == ShapeType::kCapsule;
      glPushMatrix();
      glScaled(r, r, half_length);
      DrawMesh(gpu_->cylinder_side);
      glPopMatrix();
      for (const int side : {1, -1}) {
        glPushMatrix();
        glTranslated(0, 0, side * half_length);
        if (capsule) {
          glScaled(r, r, r);
          DrawMesh(side > 0 ? gpu_->hemi_up : gpu_->hemi_down);
        } else {
          glScaled(r, r, 1.0);
          DrawMesh(side > 0 ? gpu_->disk_up : gpu_->disk_down);
        }
        glPopMatrix();
      }
      break;
    }
    case ShapeType::kMesh:
      glScaled(shape.mesh_scale.x(), shape.mesh_scale.y(), shape.mesh_scale.z());
      DrawMesh(MeshBuffers(shape.mesh_path));
      break;
    case ShapeType::kPlane:
      break;  // drawn by DrawFloor
  }
  glPopMatrix();
}

void Renderer::DrawShadows(const std::vector<const VisualInstance*>& casters,
                           const VisualInstance& plane) {
  // project along the sun direction onto the plane z_S = 0: p' = p - (p.z / l.z) l, written as the
  // homogeneous matrix (l.z I - l n^T) with n = (0, 0, 1, 0) and l = (l_S, 0)
  const Vec3 l_S = plane.X_WS.q.normalized().conjugate() * options_.to_light_W.normalized();
  if (l_S.z() < 1e-3) return;  // sun at or below this plane's horizon
  const double shadow[16] = {l_S.z(),  0,        0, 0, 0, l_S.z(), 0, 0,
                             -l_S.x(), -l_S.y(), 0, 0, 0, 0,       0, l_S.z()};
  double to_world[16], to_plane[16];
  PoseMatrix(plane.X_WS, to_world);
  PoseMatrix(plane.X_WS.Inverse(), to_plane);

  glDisable(GL_LIGHTING);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-2.0f, -4.0f);
  // only floor pixels (stencil 1), each darkened once (then 2)
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  glColor4d(0.0, 0.0, 0.0, options_.shadow_alpha);
  glLoadMatrixd(view_);
  glMultMatrixd(to_world);
  glMultMatrixd(shadow);
  glMultMatrixd(to_plane);
  for (const VisualInstance* caster : casters) DrawGeometry(*caster);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glEnable(GL_LIGHTING);
}

Image Renderer::Render(const std::vector<VisualInstance>& scene, const Camera& camera,
                       const OverlayState* overlay) {
  Image frame;
  RenderInto(scene, camera, overlay, &frame);
  return frame;
}

void Renderer::RenderInto(const std::vector<VisualInstance>& scene, const Camera& camera,
                          const OverlayState* overlay, Image* frame) {
  CheckCamera(camera);
  for (const auto& instance : scene) CheckInstance(instance);
  const int ss = options_.supersample;
  context_->MakeCurrent(options_.width * ss, options_.height * ss);
  // meshes first, so an unreadable file fails before any drawing
  for (const auto& instance : scene) {
    if (instance.shape.type == ShapeType::kMesh) MeshBuffers(instance.shape.mesh_path);
  }
  SetUpFrame(camera);

  const Rgb8 bg = options_.background;
  glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glDisable(GL_CULL_FACE);
  glShadeModel(GL_SMOOTH);
  glDisable(GL_FOG);
  if (options_.sky_gradient) DrawSky();

  // lights: the headlight is fixed in the eye frame, the sun in the world frame
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_NORMALIZE);
  glEnable(GL_LIGHTING);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  const float a = static_cast<float>(options_.ambient);
  const GLfloat ambient[4] = {a, a, a, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  const GLfloat black[4] = {0, 0, 0, 1};
  const float hd = static_cast<float>(options_.headlight_diffuse);
  const GLfloat head_diffuse[4] = {hd, hd, hd, 1.0f};
  const GLfloat head_position[4] = {0, 0, 1, 0};
  glLoadIdentity();
  glEnable(GL_LIGHT1);
  glLightfv(GL_LIGHT1, GL_AMBIENT, black);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, head_diffuse);
  glLightfv(GL_LIGHT1, GL_SPECULAR, black);
  glLightfv(GL_LIGHT1, GL_POSITION, head_position);
  const float sd = static_cast<float>(options_.sun_diffuse);
  const float sp = static_cast<float>(options_.specular);
  const GLfloat sun_diffuse[4] = {sd, sd, sd, 1.0f};
  const GLfloat sun_specular[4] = {sp, sp, sp, 1.0f};
  const Vec3 l = options_.to_light_W.normalized();
  const GLfloat sun_position[4] = {static_cast<float>(l.x()), static_cast<float>(l.y()),
                                   static_cast<float>(l.z()), 0.0f};
  glLoadMatrixd(view_);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_AMBIENT, black);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, sun_diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, sun_specular);
  glLightfv(GL_LIGHT0, GL_POSITION, sun_position);

  if (options_.fog) {
    const GLfloat fog_color[4] = {static_cast<float>(options_.sky_horizon.x()),
                                  static_cast<float>(options_.sky_horizon.y()),
                                  static_cast<float>(options_.sky_horizon.z()), 1.0f};
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogf(GL_FOG_START, static_cast<float>(options_.fog_start));
    glFogf(GL_FOG_END, static_cast<float>(options_.fog_end));
  }

  // floors
  std::vector<const VisualInstance*> planes, opaque, transparent;
  for (const auto& instance : scene) {
    if (instance.shape.type == ShapeType::kPlane) {
      planes.push_back(&instance);
    } else if (instance.shape.rgba[3] >= 0.999) {
      opaque.push_back(&instance);
    } else if (instance.shape.rgba[3] > 0.0) {
      transparent.push_back(&instance);
    }
  }
  for (const VisualInstance* plane : planes) DrawFloor(*plane, camera.position_W);

  // opaque shapes
  const GLfloat shape_specular[4] = {1, 1, 1, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, shape_specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
  glLoadMatrixd(view_);
  for (const VisualInstance* instance : opaque) {
    const Eigen::Vector4d rgba = Tinted(*instance, overlay);
    glColor4d(rgba[0], rgba[1], rgba[2], 1.0);
    DrawGeometry(*instance);
  }

  // shadows of opaque shapes on each floor
  if (options_.shadows) {
    for (const VisualInstance* plane : planes) DrawShadows(opaque, *plane);
  }

  // translucent shapes, far to near, without depth writes
  if (!transparent.empty()) {
    std::stable_sort(transparent.begin(), transparent.end(),
                     [&](const VisualInstance* a, const VisualInstance* b) {
                       return (a->X_WS.p - camera.position_W).squaredNorm() >
                              (b->X_WS.p - camera.position_W).squaredNorm();
                     });
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, shape_specular);
    glLoadMatrixd(view_);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    for (const VisualInstance* instance : transparent) {
      const Eigen::Vector4d rgba = Tinted(*instance, overlay);
      glColor4d(rgba[0], rgba[1], rgba[2], rgba[3]);
      DrawGeometry(*instance);
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
  glFinish();
  const GLenum error = glGetError();
  SB_CHECK(error == GL_NO_ERROR, "OpenGL error 0x" << std::hex << error);

  // read back (the OSMesa buffer is already top row first), drop alpha, box-filter down; into
  // the caller's storage, since fresh large allocations cost page faults every frame
  const int w = options_.width, h = options_.height;
  const int stride = w * ss * 4;
  const std::vector<uint8_t>& rgba = context_->rgba();
  frame->width = w;
  frame->height = h;
  frame->rgb.resize(static_cast<size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y) {
    uint8_t* out = frame->rgb.data() + static_cast<size_t>(y) * w * 3;
    const uint8_t* row = rgba.data() + static_cast<size_t>(y) * ss * stride;
    if (ss == 1) {
      for (int x = 0; x < w; ++x) {
        out[3 * x] = row[4 * x];
        out[3 * x + 1] = row[4 * x + 1];
        out[3 * x + 2] = row[4 * x + 2];
      }
      continue;
    }
    // per channel: the rounded mean of the ss x ss block
    const int n = ss * ss;
    for (int x = 0; x < w; ++x) {
      for (int k = 0; k < 3; ++k) {
        int sum = 0;
        for (int dy = 0; dy < ss; ++dy) {
          const uint8_t* p = row + dy * stride + x * ss * 4 + k;
          for (int dx = 0; dx < ss; ++dx) sum += p[4 * dx];
        }
        out[3 * x + k] = static_cast<uint8_t>((sum + n / 2) / n);
      }
    }
  }
  if (overlay != nullptr) DrawOverlay(*overlay, frame);
}

}  // namespace sb::render
