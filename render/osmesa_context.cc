#include "render/osmesa_context.h"

#include <GL/osmesa.h>

#include <string>

#include "common/error.h"

namespace sb::render {

OsMesaContext::OsMesaContext(int width, int height) {
  SB_CHECK(width > 0 && height > 0, "context size " << width << "x" << height);
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         8,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_COMPAT_PROFILE,
                         0};
  context_ = OSMesaCreateContextAttribs(attribs, nullptr);
  if (context_ == nullptr) {
    throw InputError(
        "OSMesa: cannot create an off-screen OpenGL context (is libosmesa6 installed?)");
  }
  MakeCurrent(width, height);
}

OsMesaContext::~OsMesaContext() {
  if (context_ != nullptr) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OsMesaContext::MakeCurrent(int width, int height) {
  SB_CHECK(width > 0 && height > 0, "context size " << width << "x" << height);
  GLint max_size[2] = {0, 0};
  if (width != width_ || height != height_) {
    buffer_.assign(static_cast<size_t>(width) * height * 4, 0);
    width_ = width;
    height_ = height;
  }
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE,
                         width_, height_)) {
    throw InputError("OSMesa: cannot bind a " + std::to_string(width) + "x" +
                     std::to_string(height) + " buffer (too large for this Mesa build?)");
  }
  // row 0 of buffer_ is the top of the image, so read-back needs no flip
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_size);
  if (width > max_size[0] || height > max_size[1]) {
    throw InputError("OSMesa: " + std::to_string(width) + "x" + std::to_string(height) +
                     " exceeds the maximum viewport " + std::to_string(max_size[0]) + "x" +
                     std::to_string(max_size[1]));
  }
}

}  // namespace sb::render
