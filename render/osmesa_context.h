#pragma once
// RAII owner of one off-screen OpenGL context (OSMesa, Mesa's llvmpipe software rasteriser): no
// display, no window system, no global state of ours. The context renders into a buffer it owns.
#include <cstdint>
#include <vector>

namespace sb::render {

class OsMesaContext {
 public:
  // Creates a compatibility-profile RGBA context with a 24-bit depth and 8-bit stencil buffer, of
  // width x height pixels, and makes it current on the calling thread. Throws InputError if OSMesa
  // cannot create it (e.g. the size exceeds the implementation's maximum viewport).
  OsMesaContext(int width, int height);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  // Binds the context to the calling thread, resizing its buffer first if needed. GL calls from
  // this thread then draw into this context. Call before any drawing: another OsMesaContext made
  // current on the same thread replaces this one.
  void MakeCurrent(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }

  // After glFinish(): the colour buffer as RGBA bytes, (height x width x 4), top row first.
  const std::vector<uint8_t>& rgba() const { return buffer_; }

 private:
  void* context_ = nullptr;      // OSMesaContext, kept opaque so this header needs no GL headers
  std::vector<uint8_t> buffer_;  // (height x width x 4)
  int width_ = 0;
  int height_ = 0;
};

}  // namespace sb::render
