#pragma once
// An 8-bit RGB raster, the one frame type of the renderer: rendered frames, overlays, contact
// sheets, PNG stills and video frames all use it. Row 0 is the top row ("right side up").
#include <cstdint>
#include <string>
#include <vector>

namespace sb::render {

struct Rgb8 {
  uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb8&) const = default;
};

struct Image {
  int width = 0;             // pixels
  int height = 0;            // pixels
  std::vector<uint8_t> rgb;  // (height x width x 3), row-major, top row first

  Image() = default;
  Image(int w, int h, Rgb8 fill = {});

  bool empty() const { return width == 0 || height == 0; }
  Rgb8 At(int x, int y) const;  // SB_CHECKs bounds
  void Set(int x, int y, Rgb8 c);
  bool operator==(const Image&) const = default;
};

// Fills the rectangle [x0, x1) x [y0, y1), clipped to the image.
void FillRect(Image* image, int x0, int y0, int x1, int y1, Rgb8 c);

// Blends c over the rectangle with opacity alpha in [0, 1], clipped to the image.
void BlendRect(Image* image, int x0, int y0, int x1, int y1, Rgb8 c, double alpha);

// Box-filters by an integer factor (each output pixel is the mean of factor x factor inputs,
// rounded); width and height must be multiples of factor.
Image Downsample(const Image& image, int factor);

// Area-averaging resize to an arbitrary size (used for contact-sheet thumbnails).
Image Resize(const Image& image, int width, int height);

// Pastes src into dst with its top-left corner at (x, y), clipped.
void Blit(const Image& src, int x, int y, Image* dst);

// Encodes as PNG (stb_image_write) and writes it atomically. Throws InputError naming the path if
// the directory is missing or not writable, or the write fails.
void WritePng(const std::string& path, const Image& image);

// Encodes as PNG into memory.
std::string EncodePng(const Image& image);

}  // namespace sb::render
